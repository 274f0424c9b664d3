/* Stage 10 · The octree: eight equal cubes, walked in the order the ray crosses them
 *
 * Teaches:   spatial subdivision without a cost model: a cube is cut at its
 *            centre into eight, and an item goes into every child its box
 *            touches; a ray crosses at most four of the eight children, in
 *            the order of the t's where it meets the three mid-planes
 * Slides:    "Octree", "Kd-Tree Traversal" (front to back, as the kd-tree)
 * Builds on: common/accel.h (items, the tie rule), 08_grid/slab.h (slab_clip), 08_grid (grid_search, mailboxes)
 * New:       octree_method
 *
 * Build: Glassner 1984 (a node is cut when it holds more than max_items,
 * down to max_depth), with the guard of octree.h that a cut must pay.
 * Traversal: Revelles, Ureña & Lastra 2000 in its simplest form: the first
 * child is the one holding the ray where it enters the node; each mid-plane
 * crossed inside the node, in the order of their t's, flips one bit of the
 * child's number.
 */
#include "octree.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "08_grid/grid.h" /* grid_search: mailboxes, one walk for both searches */
#include "08_grid/slab.h"

octree_params octree_default_params(void)
{
    return (octree_params){.max_items = 4, .max_depth = 10};
}

int octree_add_options(cli_option *table, int n, octree_params *p)
{
    *p = octree_default_params();
    table[n++] = (cli_option){"octree-leaf", OPT_INT, &p->max_items, "N",
                              "octree: cut nodes holding more than N items (default 4)", NULL, 0, 1 << 20};
    table[n++] = (cli_option){"octree-depth", OPT_INT, &p->max_depth, "D",
                              "octree: deepest level, the root being 0 (default 10)", NULL, 0, OCTREE_MAX_DEPTH};
    return n;
}

/* ---------------------------------------------------------------- building */

typedef struct {
    const accel_items *items;
    const octree_params *p;
    oct_node *nodes;
    int nnodes, cap_nodes;
    int *refs;
    int nrefs, cap_refs;
    accel_info *info;
    bool failed;
} builder;

/* Which halves of a node an item's box touches on each axis: bit 0 of
 * side[a] for the low half [lo, mid], bit 1 for the high half [mid, hi]. */
static int child_mask(aabb item, aabb node)
{
    const double lo[3] = {item.lo.x, item.lo.y, item.lo.z}, hi[3] = {item.hi.x, item.hi.y, item.hi.z};
    const double nlo[3] = {node.lo.x, node.lo.y, node.lo.z}, nhi[3] = {node.hi.x, node.hi.y, node.hi.z};
    int side[3];
    for (int a = 0; a < 3; a++) {
        double mid = oct_mid(nlo[a], nhi[a]);
        side[a] = (lo[a] <= mid ? 1 : 0) | (hi[a] >= mid ? 2 : 0);
    }
    int mask = 0; /* bit k: child k */
    for (int k = 0; k < 8; k++)
        if (side[0] >> (k & 1) & side[1] >> (k >> 1 & 1) & side[2] >> (k >> 2 & 1) & 1)
            mask |= 1 << k;
    return mask;
}

/* Whether a node of n items at `depth` is cut, given how many items each of
 * its eight children would get. */
static bool cut_pays(int n, const int child_n[8], int depth, const octree_params *p)
{
    /* TODO 10.3: Glassner's rule, and the cut must pay (octree.h) */
    (void)n; (void)child_n; (void)depth; (void)p; return false;
}

static bool grow(builder *b, int nodes, int refs)
{
    if (b->nnodes + nodes > b->cap_nodes) {
        long cap = 2 * (long)b->cap_nodes + nodes + 64;
        oct_node *m = cap < (1 << 30) ? realloc(b->nodes, sizeof *m * (size_t)cap) : NULL;
        if (!m)
            return false;
        b->nodes = m;
        b->cap_nodes = (int)cap;
    }
    if (b->nrefs + refs > b->cap_refs) {
        long cap = 2 * (long)b->cap_refs + refs + 64;
        int *m = cap < (1 << 30) ? realloc(b->refs, sizeof *m * (size_t)cap) : NULL;
        if (!m)
            return false;
        b->refs = m;
        b->cap_refs = (int)cap;
    }
    return true;
}

static void make_leaf(builder *b, int node, const int *idx, int n, int depth)
{
    if (!grow(b, 0, n)) {
        b->failed = true;
        return;
    }
    if (n > 0) /* an empty leaf before any reference: no array yet, and memcpy wants one even for 0 bytes */
        memcpy(b->refs + b->nrefs, idx, sizeof *idx * (size_t)n);
    b->nodes[node] = (oct_node){(uint32_t)b->nrefs, (uint32_t)n};
    b->nrefs += n;
    accel_info_add_leaf(b->info, n, depth);
}

/* Node `node` (already allocated) over `box` with items idx[0 .. n-1]. */
static void build_node(builder *b, int node, aabb box, const int *idx, int n, int depth)
{
    int child_n[8] = {0};
    int *mask = NULL;
    if (n > b->p->max_items && depth < b->p->max_depth) {
        mask = malloc(sizeof *mask * (size_t)n);
        if (!mask) {
            b->failed = true;
            return;
        }
        for (int i = 0; i < n; i++) {
            mask[i] = child_mask(b->items->box[idx[i]], box);
            for (int k = 0; k < 8; k++)
                child_n[k] += mask[i] >> k & 1;
        }
    }
    if (!cut_pays(n, child_n, depth, b->p)) {
        free(mask);
        make_leaf(b, node, idx, n, depth);
        return;
    }

    /* The children's lists, one after another in one array */
    int total = 0, start[8];
    for (int k = 0; k < 8; k++) {
        start[k] = total;
        total += child_n[k];
    }
    int *lists = malloc(sizeof *lists * (size_t)(total ? total : 1)), fill[8];
    if (!lists || !grow(b, 8, 0)) {
        free(mask);
        free(lists);
        b->failed = true;
        return;
    }
    memcpy(fill, start, sizeof fill);
    for (int i = 0; i < n; i++)
        for (int k = 0; k < 8; k++)
            if (mask[i] >> k & 1)
                lists[fill[k]++] = idx[i];
    free(mask);

    int first = b->nnodes;
    b->nnodes += 8;
    b->nodes[node] = (oct_node){(uint32_t)first, OCT_INNER};
    for (int k = 0; k < 8 && !b->failed; k++)
        build_node(b, first + k, oct_child_box(box, k), lists + start[k], child_n[k], depth + 1);
    free(lists);
}

/* The cube around the scene's box (never smaller than it, whatever the
 * rounding of its centre). */
static aabb root_cube(aabb b)
{
    vec3 e = v3_sub(b.hi, b.lo);
    double half = 0.5 * (e.x > e.y ? (e.x > e.z ? e.x : e.z) : (e.y > e.z ? e.y : e.z));
    vec3 c = v3_scale(v3_add(b.lo, b.hi), 0.5), h = v3(half, half, half);
    return (aabb){v3_min(v3_sub(c, h), b.lo), v3_max(v3_add(c, h), b.hi)};
}

static void oct_destroy(void *structure)
{
    octree *o = structure;
    if (!o)
        return;
    free(o->nodes);
    free(o->items);
    free(o);
}

static void *oct_build(const accel_items *items, const void *params, accel_info *info)
{
    octree_params defaults = octree_default_params();
    const octree_params *p = params ? params : &defaults;
    octree_params clamped = *p;
    if (clamped.max_depth > OCTREE_MAX_DEPTH)
        clamped.max_depth = OCTREE_MAX_DEPTH;
    int n = items->n;
    octree *o = calloc(1, sizeof *o);
    int *all = malloc(sizeof *all * (size_t)(n ? n : 1));
    builder b = {.items = items, .p = &clamped, .info = info};
    if (!o || !all || !grow(&b, 1, 0)) {
        free(all);
        oct_destroy(o);
        free(b.nodes);
        return NULL;
    }
    for (int i = 0; i < n; i++)
        all[i] = i;
    o->box = n ? root_cube(items->bounds) : items->bounds;
    info->leaves = info->empty = info->refs = 0;
    info->depth = 0;
    b.nnodes = 1;
    build_node(&b, 0, o->box, all, n, 0);
    free(all);
    if (b.failed) {
        free(b.nodes);
        free(b.refs);
        free(o);
        return NULL;
    }
    o->nodes = b.nodes;
    o->nnodes = b.nnodes;
    o->items = b.refs;
    o->nrefs = b.nrefs;
    info->nodes = b.nnodes;
    accel_info_tree_shape(info, clamped.max_depth, n);
    return o;
}

/* ---------------------------------------------------------------- traversal */

/* A node still to visit, its box, and the stretch [t0, t1] of the ray in it. */
typedef struct {
    int node;
    double t0, t1;
    aabb box;
} oct_todo;

/* At most 7 pushes a level (the exercise's stub pushes all eight children;
 * the solution at most three). */
#define OCT_STACK (7 * OCTREE_MAX_DEPTH + 8)

/* The children of inner node nd (box `box`) that the ray's stretch [t0, t1]
 * crosses, in the order it crosses them; returns how many (1 to 4).  A
 * mid-plane met exactly at t0 or t1 still counts as crossed, so a child the
 * ray only touches is visited (ties, common/accel.h). */
static int oct_children(const oct_node *nd, aabb box, const double o[3], const double inv[3], double t0, double t1,
                        oct_todo out[8])
{
    /* TODO 10.4: the children the ray crosses, in the order it crosses them */
    for (int c = 0; c < 8; c++) out[c] = (oct_todo){(int)nd->first + c, t0, t1, oct_child_box(box, c)}; (void)o; (void)inv; return 8;
}

static bool oct_start(const octree *oc, ray r, double o[3], double inv[3], double *t0, double *t1)
{
    o[0] = r.o.x, o[1] = r.o.y, o[2] = r.o.z;
    inv[0] = 1 / r.d.x, inv[1] = 1 / r.d.y, inv[2] = 1 / r.d.z;
    return oc->nrefs > 0 && slab_clip(oc->box, r.o, v3(inv[0], inv[1], inv[2]), t0, t1);
}

/* The walk of both searches (grid_search, 08_grid/grid.h): the leaves the
 * ray meets, front to back, each item tested once; true when it found a hit. */
static bool walk(const octree *oc, grid_search s)
{
    const accel_hit *ah = s.ah;
    double o[3], inv[3], t0 = s.t_min, t1 = ah->h.t;
    if (!oct_start(oc, s.r, o, inv, &t0, &t1))
        return false;
    mailbox mb;
    mailbox_init(&mb);
    oct_todo stack[OCT_STACK], cur = {0, t0, t1, oc->box};
    int sp = 0;
    for (;;) {
        s.st->c[ST_TRAVERSAL_STEPS]++;
        const oct_node *nd = &oc->nodes[cur.node];
        if (nd->count == OCT_INNER) {
            oct_todo next[8];
            int m = oct_children(nd, cur.box, o, inv, cur.t0, cur.t1, next);
            for (int i = m - 1; i >= 1; i--) /* the nearest on top */
                stack[sp++] = next[i];
            cur = next[0];
            continue;
        }
        if (grid_search_items(&s, &mb, oc->items + nd->first, (int)nd->count))
            break; /* a shadow ray met something */
        /* As in the kd-tree: stop once the next node begins strictly beyond
         * the best hit (at a tie it may hold a lower item at the same t) */
        if (sp == 0 || stack[sp - 1].t0 > ah->h.t)
            break;
        cur = stack[--sp];
    }
    return ah->item >= 0;
}

static bool oct_nearest(const void *structure, const accel_items *items, ray r, double t_min, double t_max,
                        accel_hit *ah, stats *st)
{
    (void)t_max; /* already in ah->h.t */
    return walk(structure, (grid_search){items, r, t_min, ah, false, st});
}

static bool oct_any(const void *structure, const accel_items *items, ray r, double t_min, double t_max, stats *st)
{
    accel_hit ah;
    accel_hit_init(&ah, t_max);
    return walk(structure, (grid_search){items, r, t_min, &ah, true, st});
}

const accel_method octree_method = {"octree", "10_kdtree", oct_build, oct_nearest, oct_any, oct_destroy, NULL};

void octree_offer(accel_offer *o)
{
    static octree_params p; /* one program, one set of options */
    o->noptions = octree_add_options(o->options, o->noptions, &p);
    accel_offer_add(o, &octree_method, &p);
}
