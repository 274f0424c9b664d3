/* Stage 08 · Uniform grids: cells, 3D-DDA, mailboxes
 *
 * Teaches:   cut space into equal cells and list in each the items that
 *            overlap it; a ray visits only the cells it pierces, in order
 *            (3D-DDA), and may stop in the first cell that holds its
 *            nearest hit; a mailbox tests an item once per ray
 * Slides:    "Spatial Partitioning: Grid Structure" (3D-DDA), "Grid: Issues"
 * Builds on: common/accel.h (accel_try), slab.c (slab_clip), 07_surfaces
 *            (surfaces_items_make makes the items)
 * New:       grid_resolution(), grid_bin(), grid_dda_start(),
 *            grid_dda_next(), grid_walk(), grid_search_items(), grid_method
 *
 * Sources: J. Amanatides and A. Woo, "A Fast Voxel Traversal Algorithm for
 * Ray Tracing", Eurographics '87, 3-10 (the walk and the mailbox);
 * J. Cleary and G. Wyvill, "Analysis of an algorithm for fast ray tracing
 * using uniform space subdivision", The Visual Computer 4, 1988 (why the
 * number of cells should grow with the number of items); K. Klimaszewski,
 * "Faster Ray Tracing Using Adaptive Grids", M.S. thesis, Brigham Young
 * University, 1994, and Klimaszewski & Sederberg, IEEE CG&A 17(1), 1997
 * (cube cells, about D cells per item); V. Havran, "Heuristic Ray Shooting
 * Algorithms", Ph.D. thesis, Prague, 2000, ch. 5 (the figures we report).
 */
#include "grid.h"

#include <assert.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "08_grid/slab.h"

/* OPT_CHOICE writes an int: the rule is written through (int *). */
_Static_assert(sizeof(grid_res_rule) == sizeof(int), "grid_res_rule must be int-sized for --grid-res");

/* ---------------------------------------------------------------- parameters */

/* Measured on 20 000 random spheres and triangles, 200 000 random rays
 * (one thread): hetero at D = 2 (two cells per item) was the fastest of the
 * rules and densities 1 .. 4 we tried, within a few per cent of D = 3 and
 * with a third fewer cells; regular and Woo equal it only on cube-shaped
 * scenes and lose on flat or long ones. */
grid_params grid_default_params(void)
{
    return (grid_params){.rule = GRID_RES_HETERO, .density = 2, .max_cells_axis = 512};
}

static const char *const RULES[] = {"regular", "woo", "hetero", NULL};

int grid_add_options(cli_option *table, int n, grid_params *p)
{
    *p = grid_default_params();
    table[n++] = (cli_option){"grid-res", OPT_CHOICE, (int *)&p->rule, "RULE",
                              "uniform grid resolution rule: D N^(1/3) a side, cube cells D^3 N in all (Woo), or "
                              "cube cells D N in all (Klimaszewski; default hetero)",
                              RULES, 0, 0};
    table[n++] = (cli_option){"grid-density", OPT_DOUBLE, &p->density, "D",
                              "the rule's density D (default 2)", NULL, 0.01, 64};
    return n;
}

/* ---------------------------------------------------------------- resolution */

/* round(x) clamped to [1, GRID_RES_LIMIT] before it becomes an int (the
 * build clamps further, to max_cells_axis). */
#define GRID_RES_LIMIT 65536
static int cells_of(double x)
{
    if (!(x >= 1))
        return 1; /* also NaN */
    return x >= GRID_RES_LIMIT ? GRID_RES_LIMIT : (int)floor(x + 0.5);
}

/* Cube cells, `target` of them in all: the side s with
 *     (e_x / s)(e_y / s)(e_z / s) = target,   s = (V / target)^(1/3).
 * An axis thinner than s would get less than one cell: it gets one, and s
 * is solved again over the other axes, s = (product of their extents /
 * target)^(1/k) for k axes left.  That keeps about `target` cells in a flat
 * (or needle-like) box instead of piling them onto the long axes. */
static void cube_cells(const double e[3], double target, int res[3])
{
    bool flat[3];
    for (int k = 0; k < 3; k++)
        flat[k] = !(e[k] > 0);
    double s = 0;
    for (int pass = 0; pass < 3; pass++) {
        double volume = 1;
        int axes = 0;
        for (int k = 0; k < 3; k++)
            if (!flat[k]) {
                volume *= e[k];
                axes++;
            }
        if (axes == 0)
            break;
        s = pow(volume / target, 1.0 / axes);
        bool changed = false;
        for (int k = 0; k < 3; k++)
            if (!flat[k] && e[k] < s) {
                flat[k] = true;
                changed = true;
            }
        if (!changed)
            break;
    }
    for (int k = 0; k < 3; k++)
        res[k] = flat[k] || !(s > 0) ? 1 : cells_of(e[k] / s);
}

void grid_resolution(grid_res_rule rule, double density, long n_items, aabb box, int res[3])
{
    res[0] = res[1] = res[2] = 1;
    if (n_items <= 0 || !(density > 0) || aabb_is_empty(box))
        return;
    const double e[3] = {box.hi.x - box.lo.x, box.hi.y - box.lo.y, box.hi.z - box.lo.z};
    double n = (double)n_items;
    /* TODO 8.1: the cells per axis of each rule */
    return;
}

/* ---------------------------------------------------------------- cells */

void grid_frame_make(grid_frame *f, aabb box, const int res[3])
{
    f->box = box;
    const double lo[3] = {box.lo.x, box.lo.y, box.lo.z}, hi[3] = {box.hi.x, box.hi.y, box.hi.z};
    for (int k = 0; k < 3; k++) {
        assert(res[k] >= 1);
        f->res[k] = res[k];
        double e = hi[k] - lo[k];
        f->size[k] = e > 0 ? e / res[k] : 0;
        f->inv_size[k] = e > 0 ? res[k] / e : 0; /* a flat axis: every point is in cell 0 */
    }
}

/* The cell of coordinate x along axis k, clamped into the grid.  The
 * clamp comes before the conversion: a double beyond INT_MAX does not fit
 * an int.  Points on a wall belong to the cell above it. */
static int cell_at(const grid_frame *f, int k, double x)
{
    double lo = k == 0 ? f->box.lo.x : k == 1 ? f->box.lo.y : f->box.lo.z;
    double c = floor((x - lo) * f->inv_size[k]);
    if (!(c > 0))
        return 0; /* also NaN */
    return c >= f->res[k] - 1 ? f->res[k] - 1 : (int)c;
}

void grid_cell_range(const grid_frame *f, aabb b, int lo[3], int hi[3])
{
    const double blo[3] = {b.lo.x, b.lo.y, b.lo.z}, bhi[3] = {b.hi.x, b.hi.y, b.hi.z};
    for (int k = 0; k < 3; k++) {
        lo[k] = cell_at(f, k, blo[k]);
        hi[k] = cell_at(f, k, bhi[k]);
    }
}

aabb grid_cell_box(const grid_frame *f, const int cell[3])
{
    const double lo[3] = {f->box.lo.x, f->box.lo.y, f->box.lo.z}, hi[3] = {f->box.hi.x, f->box.hi.y, f->box.hi.z};
    double a[3], z[3];
    for (int k = 0; k < 3; k++) {
        a[k] = lo[k] + cell[k] * f->size[k];
        /* the last cell ends on the grid's own wall, not a rounding off it */
        z[k] = cell[k] + 1 == f->res[k] ? hi[k] : lo[k] + (cell[k] + 1) * f->size[k];
    }
    return (aabb){v3(a[0], a[1], a[2]), v3(z[0], z[1], z[2])};
}

/* Counting sort into a compact layout: count each cell's items, turn the
 * counts into ends (prefix sums), then drop every item into place walking
 * the items backwards, so each cell lists its items in ascending order
 * and start[c] ends up at the cell's first entry. */
int grid_bin(const grid_frame *f, const aabb *box, const int *ids, int n, grid_cells *out)
{
    long ncells = (long)f->res[0] * f->res[1] * f->res[2];
    long stride_y = f->res[0], stride_z = (long)f->res[0] * f->res[1];
    out->item = NULL;
    out->refs = 0;
    out->start = calloc((size_t)ncells + 1, sizeof *out->start);
    if (!out->start)
        return -1;

    /* Count */
    long refs = 0;
    for (int i = 0; i < n; i++) {
        aabb b = box[ids ? ids[i] : i];
        if (aabb_is_empty(b))
            continue;
        int lo[3], hi[3];
        grid_cell_range(f, b, lo, hi);
        for (int z = lo[2]; z <= hi[2]; z++)
            for (int y = lo[1]; y <= hi[1]; y++)
                for (int x = lo[0]; x <= hi[0]; x++)
                    out->start[x + y * stride_y + z * stride_z]++;
        refs += (long)(hi[0] - lo[0] + 1) * (hi[1] - lo[1] + 1) * (hi[2] - lo[2] + 1);
        if (refs > INT_MAX)
            break;
    }
    if (refs > INT_MAX) {
        grid_cells_free(out);
        return -1; /* more references than an int numbers: as good as out of memory */
    }

    /* Ends */
    for (long c = 1; c < ncells; c++)
        out->start[c] += out->start[c - 1];
    out->start[ncells] = (int)refs;

    /* Fill */
    out->item = malloc(sizeof *out->item * (size_t)(refs ? refs : 1));
    if (!out->item) {
        grid_cells_free(out);
        return -1;
    }
    for (int i = n - 1; i >= 0; i--) {
        int id = ids ? ids[i] : i;
        if (aabb_is_empty(box[id]))
            continue;
        int lo[3], hi[3];
        grid_cell_range(f, box[id], lo, hi);
        for (int z = lo[2]; z <= hi[2]; z++)
            for (int y = lo[1]; y <= hi[1]; y++)
                for (int x = lo[0]; x <= hi[0]; x++)
                    out->item[--out->start[x + y * stride_y + z * stride_z]] = id;
    }
    out->refs = refs;
    return 0;
}

void grid_cells_free(grid_cells *c)
{
    free(c->start);
    free(c->item);
    c->start = c->item = NULL;
    c->refs = 0;
}

/* ---------------------------------------------------------------- 3D-DDA */

bool grid_dda_start(grid_dda *w, const grid_frame *f, ray r, vec3 inv_d, double t_min, double t_max)
{
    if (aabb_is_empty(f->box))
        return false;
    double t0 = t_min, t1 = t_max;
    if (!slab_clip(f->box, r.o, inv_d, &t0, &t1))
        return false;
    const double o[3] = {r.o.x, r.o.y, r.o.z}, d[3] = {r.d.x, r.d.y, r.d.z};
    const double inv[3] = {inv_d.x, inv_d.y, inv_d.z};
    const double lo[3] = {f->box.lo.x, f->box.lo.y, f->box.lo.z};
    const int stride[3] = {1, f->res[0], f->res[0] * f->res[1]};

    /* The first cell: where the ray is at t0.  On a wall, the cell the ray
     * goes into (for a negative direction the one below the wall). */
    w->index = 0;
    for (int k = 0; k < 3; k++) {
        double x = o[k] + t0 * d[k];
        int c = cell_at(f, k, x);
        if (d[k] < 0 && c > 0 && (x - lo[k]) * f->inv_size[k] == c)
            c--;
        w->cell[k] = c;
        w->index += c * stride[k];
    }

    /* Per axis, the t of the next wall and the t one cell takes: walls sit
     * at lo + i size, so tMax = (lo + (c + 1) size − o) / d going up and
     * (lo + c size − o) / d going down.  An axis the ray runs parallel to
     * (d = 0) is never crossed: tMax = inf, and `out` is set to the current
     * cell so that the walk could never step along it anyway. */
    for (int k = 0; k < 3; k++) {
        if (d[k] > 0) {
            w->step[k] = 1;
            w->out[k] = f->res[k];
            w->t_next[k] = (lo[k] + (w->cell[k] + 1) * f->size[k] - o[k]) * inv[k];
            w->t_delta[k] = f->size[k] * inv[k];
        } else if (d[k] < 0) {
            w->step[k] = -1;
            w->out[k] = -1;
            w->t_next[k] = (lo[k] + w->cell[k] * f->size[k] - o[k]) * inv[k];
            w->t_delta[k] = -f->size[k] * inv[k];
        } else {
            w->step[k] = 0;
            w->out[k] = w->cell[k];
            w->t_next[k] = INFINITY;
            w->t_delta[k] = INFINITY;
        }
        w->index_step[k] = w->step[k] * stride[k];
    }
    w->t_enter = t0;
    w->t_exit = w->t_next[0] < w->t_next[1] ? w->t_next[0] : w->t_next[1];
    w->t_exit = w->t_next[2] < w->t_exit ? w->t_next[2] : w->t_exit;
    return true;
}

/* One step of Amanatides & Woo: cross the nearest wall. */
static inline bool dda_step(grid_dda *w)
{
    /* TODO 8.2: step across the wall with the smallest tMax, then move that tMax on by tDelta */
    return false;
}

bool grid_dda_next(grid_dda *w)
{
    return dda_step(w);
}

int grid_walk(aabb box, const int res[3], ray r, double t_min, double t_max, int (*cells)[3], int max)
{
    grid_frame f;
    grid_frame_make(&f, box, res);
    vec3 inv_d = v3(1 / r.d.x, 1 / r.d.y, 1 / r.d.z);
    grid_dda w;
    if (!grid_dda_start(&w, &f, r, inv_d, t_min, t_max))
        return 0;
    int n = 0;
    do {
        if (n < max)
            for (int k = 0; k < 3; k++)
                cells[n][k] = w.cell[k];
        n++;
    } while (w.t_exit < t_max && dda_step(&w));
    return n;
}

/* ---------------------------------------------------------------- the method */

typedef struct {
    grid_frame f;
    grid_cells cells;
} grid;

static void grid_destroy(void *structure)
{
    grid *g = structure;
    if (!g)
        return;
    grid_cells_free(&g->cells);
    free(g);
}

static void *grid_build(const accel_items *items, const void *params, accel_info *info)
{
    grid_params p = params ? *(const grid_params *)params : grid_default_params();
    grid *g = calloc(1, sizeof *g);
    if (!g)
        return NULL;
    int res[3];
    grid_resolution(p.rule, p.density, items->n, items->bounds, res);
    for (int k = 0; k < 3; k++)
        res[k] = res[k] > p.max_cells_axis ? p.max_cells_axis : res[k];
    grid_frame_make(&g->f, items->bounds, res);
    if (grid_bin(&g->f, items->box, NULL, items->n, &g->cells) != 0) {
        grid_destroy(g);
        return NULL;
    }

    /* Havran's figures */
    long ncells = (long)res[0] * res[1] * res[2], empty = 0;
    for (long c = 0; c < ncells; c++)
        empty += g->cells.start[c] == g->cells.start[c + 1];
    info->nodes = info->leaves = ncells;
    info->empty = empty;
    info->refs = g->cells.refs;
    info->depth = 1;
    snprintf(info->shape, sizeof info->shape, "%d x %d x %d cells", res[0], res[1], res[2]);
    return g;
}

static vec3 inverse(vec3 d)
{
    return v3(1 / d.x, 1 / d.y, 1 / d.z); /* ±inf for a zero component: slab_clip expects it */
}

/* The walk of both searches (grid_search, grid.h): the cells the ray
 * pierces, front to back, each item tested once; true when it found a hit. */
static bool walk(const grid *g, grid_search s)
{
    const accel_hit *ah = s.ah;
    grid_dda w;
    if (!grid_dda_start(&w, &g->f, s.r, inverse(s.r.d), s.t_min, ah->h.t))
        return false;
    mailbox mb;
    mailbox_init(&mb);
    const int *start = g->cells.start, *item = g->cells.item;
    do {
        s.st->c[ST_TRAVERSAL_STEPS]++;
        if (grid_search_items(&s, &mb, item + start[w.index], start[w.index + 1] - start[w.index]))
            break; /* a shadow ray met something */
        /* TODO 8.3: stop once the best hit lies in this cell (or t_max does) */
    } while (dda_step(&w));
    return ah->item >= 0;
}

static bool grid_nearest(const void *structure, const accel_items *items, ray r, double t_min, double t_max,
                         accel_hit *ah, stats *st)
{
    (void)t_max; /* already in ah->h.t */
    return walk(structure, (grid_search){items, r, t_min, ah, false, st});
}

/* Any hit (shadow rays): the same walk, the first hit ends it. */
static bool grid_any(const void *structure, const accel_items *items, ray r, double t_min, double t_max, stats *st)
{
    accel_hit ah;
    accel_hit_init(&ah, t_max);
    return walk(structure, (grid_search){items, r, t_min, &ah, true, st});
}

const accel_method grid_method = {"grid", "08_grid", grid_build, grid_nearest, grid_any, grid_destroy, NULL};

void grid_offer(accel_offer *o)
{
    static grid_params p; /* one program, one set of options */
    o->noptions = grid_add_options(o->options, o->noptions, &p);
    accel_offer_add(o, &grid_method, &p);
}
