/* Stage 08 · Hierarchical grids: the teapot in a stadium
 *
 * Teaches:   one cell size cannot suit a scene whose items crowd into a
 *            corner; give each crowded cell a grid of its own, recursively,
 *            and walk the sub-grid over the cell's stretch of the ray
 * Slides:    "Hierarchical Grids", "Grid: Issues" (the teapot in a stadium)
 * Builds on: grid.c (grid_resolution, grid_bin, grid_dda_start,
 *            grid_dda_next, mailboxes), common/accel.h
 * New:       hgrid_method
 *
 * Sources: D. Jevans and B. Wyvill, "Adaptive voxel subdivision for ray
 * tracing", Graphics Interface '89, 164-172 (a dense voxel is subdivided
 * into a grid of its own, recursively); E. Haines, "Spline surface
 * rendering, and what's wrong with octrees", Ray Tracing News 1, 1988 (the
 * "teapot in a stadium"); K. Klimaszewski and T. Sederberg, "Faster ray
 * tracing using adaptive grids", IEEE CG&A 17(1), 1997.
 */
#include "hgrid.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>

/* ---------------------------------------------------------------- parameters */

/* Measured (see grid.c's default): on random scenes the hierarchy ties the
 * uniform grid, which rarely has a cell of more than 8 items; on a teapot
 * in a stadium it is several times faster, and a threshold of 8 items was
 * at the flat bottom of thresholds 2 .. 64; a third level of sub-grids
 * gained nothing measurable but costs little. */
hgrid_params hgrid_default_params(void)
{
    return (hgrid_params){.top = grid_default_params(), .max_items_leaf = 8, .max_depth = 3};
}

int hgrid_add_options(cli_option *table, int n, hgrid_params *p)
{
    *p = hgrid_default_params();
    table[n++] = (cli_option){"hgrid-density", OPT_DOUBLE, &p->top.density, "D",
                              "hierarchical grid: the density of every level, by the hetero rule (default 2)",
                              NULL, 0.01, 64};
    table[n++] = (cli_option){"hgrid-leaf", OPT_INT, &p->max_items_leaf, "N",
                              "hierarchical grid: a cell of more than N items gets a sub-grid (default 8)", NULL, 1,
                              1 << 20};
    table[n++] = (cli_option){"hgrid-depth", OPT_INT, &p->max_depth, "N",
                              "hierarchical grid: at most N levels of sub-grids (default 3; 0: a uniform grid)",
                              NULL, 0, 8};
    return n;
}

/* ---------------------------------------------------------------- the structure */

typedef struct {
    grid_frame f;
    long first_cell; /* its cells are cells[first_cell ..], numbered as grid_dda's index */
} hgrid_level;

typedef struct {
    int first, count; /* the items tested in this cell: items[first .. first + count - 1] */
    int child;        /* its sub-grid (an index into grids), or -1 */
} hgrid_cell;

typedef struct {
    hgrid_level *grids;
    hgrid_cell *cells;
    int *items;
    int ngrids, depth;
    long ncells, nitems;
    long cap_grids, cap_cells, cap_items;
} hgrid;

static void hgrid_destroy(void *structure)
{
    hgrid *h = structure;
    if (!h)
        return;
    free(h->grids);
    free(h->cells);
    free(h->items);
    free(h);
}

/* Makes room for `more` elements of `size` bytes in *array (n in use,
 * *cap allocated), doubling; 0, or -1 when out of memory. */
static int reserve(void **array, long n, long more, long *cap, size_t size)
{
    if (n + more <= *cap)
        return 0;
    long c = *cap ? *cap : 64;
    while (c < n + more)
        c *= 2;
    void *p = realloc(*array, (size_t)c * size);
    if (!p)
        return -1;
    *array = p;
    *cap = c;
    return 0;
}

/* ---------------------------------------------------------------- building */

typedef struct {
    hgrid *h;
    const accel_items *items;
    hgrid_params p;
} builder;

static bool contains(aabb outer, aabb inner)
{
    return outer.lo.x <= inner.lo.x && outer.lo.y <= inner.lo.y && outer.lo.z <= inner.lo.z &&
           outer.hi.x >= inner.hi.x && outer.hi.y >= inner.hi.y && outer.hi.z >= inner.hi.z;
}

static aabb intersection(aabb a, aabb b)
{
    return (aabb){v3_max(a.lo, b.lo), v3_min(a.hi, b.hi)};
}

/* Splits a cell's m items: those whose box covers the part of the cell the
 * others occupy go to keep[] (a sub-grid would list them in every sub-cell),
 * the others to rest[].  *sub: the part of the cell the rest occupy, where
 * their sub-grid goes.  Returns how many are in rest[]. */
static int split_cell(const aabb *box, const int *list, int m, aabb cell, int *keep, int *nkeep, int *rest,
                      aabb *sub)
{
    aabb occupied = aabb_empty();
    for (int i = 0; i < m; i++)
        if (!contains(box[list[i]], cell))
            occupied = aabb_union(occupied, box[list[i]]);
    occupied = intersection(occupied, cell);
    int nrest = 0;
    *nkeep = 0;
    *sub = aabb_empty();
    for (int i = 0; i < m; i++) {
        if (aabb_is_empty(occupied) || contains(box[list[i]], occupied)) {
            keep[(*nkeep)++] = list[i];
        } else {
            rest[nrest++] = list[i];
            *sub = aabb_union(*sub, box[list[i]]);
        }
    }
    *sub = intersection(*sub, cell);
    return nrest;
}

/* Appends ids[0 .. n-1] to the item array; their first index, or -1. */
static long append_items(hgrid *h, const int *ids, int n)
{
    if (reserve((void **)&h->items, h->nitems, n, &h->cap_items, sizeof *h->items) != 0)
        return -1;
    long first = h->nitems;
    for (int i = 0; i < n; i++)
        h->items[h->nitems++] = ids[i];
    return first;
}

/* Builds the grid over `box` for items ids[0 .. n-1] at `depth` (0: the
 * top grid) and, recursively, its sub-grids; its index in h->grids, or -1
 * when out of memory. */
static int build_level(builder *b, aabb box, const int *ids, int n, int depth)
{
    hgrid *h = b->h;
    const aabb *boxes = b->items->box;
    int res[3];
    grid_resolution(b->p.top.rule, b->p.top.density, n, box, res);
    for (int k = 0; k < 3; k++)
        res[k] = res[k] > b->p.top.max_cells_axis ? b->p.top.max_cells_axis : res[k];
    long ncells = (long)res[0] * res[1] * res[2];
    if (reserve((void **)&h->grids, h->ngrids, 1, &h->cap_grids, sizeof *h->grids) != 0 ||
        reserve((void **)&h->cells, h->ncells, ncells, &h->cap_cells, sizeof *h->cells) != 0)
        return -1;
    int gi = h->ngrids++;
    hgrid_level *g = &h->grids[gi];
    grid_frame_make(&g->f, box, res);
    g->first_cell = h->ncells;
    h->ncells += ncells;
    if (depth + 1 > h->depth)
        h->depth = depth + 1;
    grid_frame f = g->f; /* h->grids moves when a sub-grid is added */
    long first_cell = g->first_cell;

    grid_cells bins;
    if (grid_bin(&f, boxes, ids, n, &bins) != 0)
        return -1;
    int most = 0;
    for (long c = 0; c < ncells; c++)
        most = bins.start[c + 1] - bins.start[c] > most ? bins.start[c + 1] - bins.start[c] : most;
    int *keep = malloc(sizeof *keep * (size_t)(most ? most : 1));
    int *rest = malloc(sizeof *rest * (size_t)(most ? most : 1));
    int status = keep && rest ? 0 : -1;

    for (long c = 0; c < ncells && status == 0; c++) {
        const int *list = bins.item + bins.start[c];
        int m = bins.start[c + 1] - bins.start[c];
        const int cell[3] = {(int)(c % res[0]), (int)(c / res[0] % res[1]), (int)(c / ((long)res[0] * res[1]))};
        int nkeep = 0, nrest = 0;
        aabb sub = aabb_empty();
        bool subdivide = false;
        if (m > b->p.max_items_leaf && depth < b->p.max_depth) {
            nrest = split_cell(boxes, list, m, grid_cell_box(&f, cell), keep, &nkeep, rest, &sub);
            /* BEGIN SOLUTION 8.4: a sub-grid when the items it would hold are still too many for one cell */
            subdivide = nrest > b->p.max_items_leaf && !aabb_is_empty(sub);
            /* END SOLUTION, stub: subdivide = false; */
        }
        long first = subdivide ? append_items(h, keep, nkeep) : append_items(h, list, m);
        if (first < 0 || first + (subdivide ? nkeep : m) > INT_MAX) {
            status = -1;
            break;
        }
        int child = -1;
        if (subdivide && (child = build_level(b, sub, rest, nrest, depth + 1)) < 0) {
            status = -1;
            break;
        }
        h->cells[first_cell + c] = (hgrid_cell){(int)first, subdivide ? nkeep : m, child};
    }
    free(keep);
    free(rest);
    grid_cells_free(&bins);
    return status == 0 ? gi : -1;
}

static void *hgrid_build(const accel_items *items, const void *params, accel_info *info)
{
    hgrid *h = calloc(1, sizeof *h);
    if (!h)
        return NULL;
    builder b = {h, items, params ? *(const hgrid_params *)params : hgrid_default_params()};
    if (build_level(&b, items->bounds, NULL, items->n, 0) != 0) {
        hgrid_destroy(h);
        return NULL;
    }

    /* Havran's figures */
    long leaves = 0, empty = 0;
    for (long c = 0; c < h->ncells; c++)
        if (h->cells[c].child < 0) {
            leaves++;
            empty += h->cells[c].count == 0;
        }
    info->nodes = h->ncells;
    info->leaves = leaves;
    info->empty = empty;
    info->refs = h->nitems;
    info->depth = h->depth;
    const int *res = h->grids[0].f.res;
    snprintf(info->shape, sizeof info->shape, "%d x %d x %d top cells, %d sub-grids, %d levels", res[0], res[1],
             res[2], h->ngrids - 1, h->depth);
    return h;
}

/* ---------------------------------------------------------------- walking */

/* One search through the hierarchy: one mailbox serves every grid. */
typedef struct {
    const hgrid *h;
    grid_search s;
    vec3 inv_d;
    mailbox mb;
} walk;

/* Walks grid gi over [t0, t1] front to back, testing each cell's items and
 * descending into sub-grids, for either search (grid_search, grid.h); true
 * once the search is settled: a shadow ray met something, or the nearest
 * hit lies in a cell walked, so nothing later can be nearer (grid.c, 8.3).
 * A sub-grid's walk ends with its cell's stretch; then the cell's own check
 * decides for the parent. */
static bool walk_grid(walk *k, int gi, double t0, double t1)
{
    const hgrid_level *g = &k->h->grids[gi];
    const accel_hit *ah = k->s.ah;
    grid_dda w;
    if (!grid_dda_start(&w, &g->f, k->s.r, k->inv_d, t0, t1))
        return false;
    do {
        k->s.st->c[ST_TRAVERSAL_STEPS]++;
        const hgrid_cell *c = &k->h->cells[g->first_cell + w.index];
        if (grid_search_items(&k->s, &k->mb, k->h->items + c->first, c->count))
            return true;
        /* BEGIN SOLUTION 8.5: walk the cell's sub-grid over the cell's stretch of the ray */
        if (c->child >= 0 && walk_grid(k, c->child, w.t_enter, w.t_exit))
            return true;
        /* END SOLUTION */
        if (ah->h.t <= w.t_exit)
            return true;
    } while (grid_dda_next(&w));
    return false;
}

/* The search over the top grid, from t_min to where it ends (ah->h.t) */
static bool hgrid_search(const hgrid *h, grid_search s)
{
    walk k;
    k.h = h;
    k.s = s;
    k.inv_d = v3(1 / s.r.d.x, 1 / s.r.d.y, 1 / s.r.d.z); /* ±inf for a zero component: slab_clip expects it */
    mailbox_init(&k.mb);
    walk_grid(&k, 0, s.t_min, s.ah->h.t);
    return s.ah->item >= 0;
}

static bool hgrid_nearest(const void *structure, const accel_items *items, ray r, double t_min, double t_max,
                          accel_hit *ah, stats *st)
{
    (void)t_max; /* already in ah->h.t */
    return hgrid_search(structure, (grid_search){items, r, t_min, ah, false, st});
}

static bool hgrid_any(const void *structure, const accel_items *items, ray r, double t_min, double t_max, stats *st)
{
    accel_hit ah;
    accel_hit_init(&ah, t_max);
    return hgrid_search(structure, (grid_search){items, r, t_min, &ah, true, st});
}

const accel_method hgrid_method = {"hgrid", "08_grid", hgrid_build, hgrid_nearest, hgrid_any, hgrid_destroy,
                                   NULL};

void hgrid_offer(accel_offer *o)
{
    static hgrid_params p; /* one program, one set of options */
    o->noptions = hgrid_add_options(o->options, o->noptions, &p);
    accel_offer_add(o, &hgrid_method, &p);
}
