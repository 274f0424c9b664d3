/* Stage 10 · The kd-tree: cut where the surface area heuristic says, walk front to back
 *
 * Teaches:   a cut is worth its traversal step only when it lowers the
 *            expected number of tests (the SAH), and cutting off empty
 *            space earns a bonus; the candidate cuts are the faces of the
 *            items' boxes, found by one sorted sweep per axis; a ray visits
 *            the child on its own side of the plane first and the other one
 *            only from t_split on, and stops at the first leaf whose stretch
 *            of the ray holds its best hit
 * Slides:    "BSP- and Kd-Trees", "Kd-Tree Traversal" (the surface area heuristic is not in the lecture)
 * Builds on: common/accel.h (items, the tie rule), 08_grid/slab.h (slab_clip), 08_grid (grid_search, mailboxes),
 *            09_bvh (bvh_float_down, bvh_float_up)
 * New:       kdtree_method, kdtree_sah_cost()
 *
 * Build: Wald & Havran 2006, section 4's O(N log² N) algorithm: at every
 * node, for each axis, the items' boxes clipped to the node give "start",
 * "end" and "planar" events; sorted, one sweep counts the items left and
 * right of every candidate plane and evaluates the SAH there.  Items
 * straddling the plane go to both sides.  A node becomes a leaf when no cut
 * is cheaper than testing its items (K_I · n), at Havran's depth limit
 * 8 + 1.3 log2 N, or at min_items.  The boxes are rounded outward to float,
 * the type of a node's split, so that the sweep's counts are exactly what
 * the partition does.
 *
 * Traversal: the "near and far child" walk with a stack of pbrt-v3's
 * KdTreeAccel (Pharr & Humphreys, 3rd ed., 4.4.4), equivalent to Havran's
 * TA_rec_B for finding the nearest hit.
 */
#include "kdtree.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "08_grid/grid.h" /* grid_search: mailboxes, one walk for both searches */
#include "08_grid/slab.h"
#include "09_bvh/bvh.h" /* bvh_float_down, bvh_float_up */

kdtree_params kdtree_default_params(void)
{
    /* Costs measured on this code (README, "Try"): a test through the item
     * callback costs about four traversal steps. */
    return (kdtree_params){.cost_traversal = 1,
                           .cost_intersect = 4,
                           .empty_bonus = 0.8, /* Wald & Havran's λ */
                           .max_depth = -1,
                           .min_items = 1};
}

int kdtree_add_options(cli_option *table, int n, kdtree_params *p)
{
    *p = kdtree_default_params();
    table[n++] = (cli_option){"kd-ct", OPT_DOUBLE, &p->cost_traversal, "K",
                              "kd-tree: cost K_T of a traversal step (default 1)", NULL, 0, 1e9};
    table[n++] = (cli_option){"kd-ci", OPT_DOUBLE, &p->cost_intersect, "K",
                              "kd-tree: cost K_I of a ray-item test (default 4)", NULL, 1e-9, 1e9};
    table[n++] = (cli_option){"kd-empty-bonus", OPT_DOUBLE, &p->empty_bonus, "F",
                              "kd-tree: cost factor of a cut with one empty side (default 0.8)", NULL, 0, 1};
    table[n++] = (cli_option){"kd-depth", OPT_INT, &p->max_depth, "D",
                              "kd-tree: deepest leaf, -1 for 8 + 1.3 log2 N (default -1)", NULL, -1, KD_MAX_DEPTH};
    table[n++] = (cli_option){"kd-leaf", OPT_INT, &p->min_items, "N",
                              "kd-tree: nodes of N items or fewer are leaves (default 1)", NULL, 0, 1 << 20};
    return n;
}

/* ---------------------------------------------------------------- the cost of a cut */

static aabb with_lo(aabb b, int axis, double x)
{
    if (axis == 0) b.lo.x = x;
    else if (axis == 1) b.lo.y = x;
    else b.lo.z = x;
    return b;
}

static aabb with_hi(aabb b, int axis, double x)
{
    if (axis == 0) b.hi.x = x;
    else if (axis == 1) b.hi.y = x;
    else b.hi.z = x;
    return b;
}

double kdtree_sah_cost(aabb node, int axis, double split, int n_left, int n_right, const kdtree_params *p)
{
    /* TODO 10.1: the SAH of a cut, with the empty-space bonus */
    (void)node; (void)axis; (void)split; (void)n_left; (void)n_right; (void)p; return INFINITY;
}

/* ---------------------------------------------------------------- building */

/* An item's box rounded outward to float, the type of a split (stage 09's
 * bvh_float_down and bvh_float_up). */
typedef struct { float lo[3], hi[3]; } fbox;

/* A sweep event.  At one position the ends come first, then the planar
 * boxes, then the starts (Wald & Havran, section 4.2). */
enum { EV_END, EV_PLANAR, EV_START };
typedef struct {
    double pos;
    int type;
} event;

static int event_cmp(const void *pa, const void *pb)
{
    const event *a = pa, *b = pb;
    if (a->pos != b->pos)
        return a->pos < b->pos ? -1 : 1;
    return a->type - b->type;
}

/* The cheapest cut of a node: axis -1 when none lies inside it. */
typedef struct {
    int axis;
    double pos;
    bool planar_left; /* boxes flat in the plane itself go left (else right) */
    double cost;
} cut;

typedef struct {
    const kdtree_params *p;
    const fbox *fb;  /* fb[item] */
    event *ev;       /* scratch: two events an item */
    kd_node *nodes;
    int nnodes, cap_nodes;
    int *refs;
    int nrefs, cap_refs;
    int max_depth;
    double root_area;
    double cost;     /* the tree's SAH, summed as nodes are made */
    accel_info *info;
    bool failed;
} builder;

static double box_axis_lo(aabb b, int a) { return v3_axis(b.lo, a); }
static double box_axis_hi(aabb b, int a) { return v3_axis(b.hi, a); }

/* One sorted sweep per axis over the events of the node's items: at each
 * candidate position, n_left counts the boxes that begin before it,
 * n_right those that end after it (Wald & Havran, Algorithm 2). */
static cut find_cut(builder *b, aabb box, const int *idx, int n)
{
    cut best = {-1, 0, true, INFINITY};
    for (int a = 0; a < 3; a++) {
        double lo = box_axis_lo(box, a), hi = box_axis_hi(box, a);
        if (!(lo < hi))
            continue;

        /* The events of the boxes clipped to the node */
        int ne = 0;
        for (int k = 0; k < n; k++) {
            const fbox *f = &b->fb[idx[k]];
            double l = f->lo[a] > lo ? f->lo[a] : lo, h = f->hi[a] < hi ? f->hi[a] : hi;
            if (l == h)
                b->ev[ne++] = (event){l, EV_PLANAR};
            else {
                b->ev[ne++] = (event){l, EV_START};
                b->ev[ne++] = (event){h, EV_END};
            }
        }
        qsort(b->ev, (size_t)ne, sizeof *b->ev, event_cmp);

        /* The sweep: planar boxes at a candidate try both sides */
        int n_left = 0, n_right = n;
        for (int i = 0; i < ne;) {
            double pos = b->ev[i].pos;
            int ends = 0, planars = 0, starts = 0;
            for (; i < ne && b->ev[i].pos == pos && b->ev[i].type == EV_END; i++)
                ends++;
            for (; i < ne && b->ev[i].pos == pos && b->ev[i].type == EV_PLANAR; i++)
                planars++;
            for (; i < ne && b->ev[i].pos == pos && b->ev[i].type == EV_START; i++)
                starts++;
            n_right -= planars + ends;
            if (pos > lo && pos < hi) { /* a cut at a face of the node cuts nothing off */
                double c_left = kdtree_sah_cost(box, a, pos, n_left + planars, n_right, b->p);
                double c_right = kdtree_sah_cost(box, a, pos, n_left, n_right + planars, b->p);
                if (c_left < best.cost)
                    best = (cut){a, pos, true, c_left};
                if (c_right < best.cost)
                    best = (cut){a, pos, false, c_right};
            }
            n_left += starts + planars;
        }
    }
    return best;
}

static int new_node(builder *b)
{
    if (b->nnodes == b->cap_nodes) {
        int cap = b->cap_nodes ? 2 * b->cap_nodes : 64;
        kd_node *nodes = cap < (1 << 30) ? realloc(b->nodes, sizeof *nodes * (size_t)cap) : NULL;
        if (!nodes) {
            b->failed = true;
            return -1;
        }
        b->nodes = nodes;
        b->cap_nodes = cap;
    }
    return b->nnodes++;
}

static void make_leaf(builder *b, int node, const int *idx, int n, aabb box, int depth)
{
    if (b->nrefs + n > b->cap_refs) {
        long cap = 2 * (long)b->cap_refs + n + 64;
        int *refs = cap < (1 << 30) ? realloc(b->refs, sizeof *refs * (size_t)cap) : NULL;
        if (!refs) {
            b->failed = true;
            return;
        }
        b->refs = refs;
        b->cap_refs = (int)cap;
    }
    if (n > 0) /* an empty leaf may have no list at all: memcpy wants a pointer even for 0 bytes */
        memcpy(b->refs + b->nrefs, idx, sizeof *idx * (size_t)n);
    b->nodes[node] = (kd_node){.u.first = (uint32_t)b->nrefs, .bits = 3u | (uint32_t)n << 2};
    b->nrefs += n;
    accel_info_add_leaf(b->info, n, depth);
    b->cost += b->p->cost_intersect * n * aabb_area(box) / b->root_area;
}

/* The node of items idx[0 .. n-1] over `box`, and below it its subtree. */
static void build_node(builder *b, aabb box, const int *idx, int n, int depth)
{
    int node = new_node(b);
    if (node < 0)
        return;
    cut c = {-1, 0, true, INFINITY};
    if (n > b->p->min_items && depth < b->max_depth)
        c = find_cut(b, box, idx, n);
    if (c.axis < 0 || !(c.cost < b->p->cost_intersect * n)) {
        make_leaf(b, node, idx, n, box, depth);
        return;
    }

    /* Each item to the side(s) its box reaches into; those lying in the
     * plane to the side the sweep chose */
    int *left = malloc(sizeof *left * (size_t)n), *right = malloc(sizeof *right * (size_t)n);
    if (!left || !right) {
        free(left);
        free(right);
        b->failed = true;
        return;
    }
    int nl = 0, nr = 0, a = c.axis;
    for (int k = 0; k < n; k++) {
        const fbox *f = &b->fb[idx[k]];
        bool planar = f->lo[a] == c.pos && f->hi[a] == c.pos;
        if (f->lo[a] < c.pos || (planar && c.planar_left))
            left[nl++] = idx[k];
        if (f->hi[a] > c.pos || (planar && !c.planar_left))
            right[nr++] = idx[k];
    }

    /* The below child is the next node; the above child's index is known
     * once the below subtree is complete */
    b->cost += b->p->cost_traversal * aabb_area(box) / b->root_area;
    build_node(b, with_hi(box, a, c.pos), left, nl, depth + 1);
    int above = b->nnodes;
    build_node(b, with_lo(box, a, c.pos), right, nr, depth + 1);
    if (!b->failed)
        b->nodes[node] = (kd_node){.u.split = (float)c.pos, .bits = (uint32_t)a | (uint32_t)above << 2};
    free(left);
    free(right);
}

static void kd_destroy(void *structure)
{
    kdtree *kd = structure;
    if (!kd)
        return;
    free(kd->nodes);
    free(kd->items);
    free(kd);
}

static void *kd_build(const accel_items *items, const void *params, accel_info *info)
{
    kdtree_params defaults = kdtree_default_params();
    const kdtree_params *p = params ? params : &defaults;
    int n = items->n;
    kdtree *kd = calloc(1, sizeof *kd);
    fbox *fb = malloc(sizeof *fb * (size_t)(n ? n : 1));
    int *all = malloc(sizeof *all * (size_t)(n ? n : 1));
    builder b = {.p = p, .fb = fb, .ev = malloc(sizeof *b.ev * 2 * (size_t)(n ? n : 1)), .info = info};
    if (!kd || !fb || !all || !b.ev) {
        b.failed = true;
        goto done;
    }
    for (int i = 0; i < n; i++) {
        const aabb *bx = &items->box[i];
        fb[i] = (fbox){{bvh_float_down(bx->lo.x), bvh_float_down(bx->lo.y), bvh_float_down(bx->lo.z)},
                       {bvh_float_up(bx->hi.x), bvh_float_up(bx->hi.y), bvh_float_up(bx->hi.z)}};
        all[i] = i;
    }
    kd->box = items->bounds;
    b.root_area = aabb_area(kd->box) > 0 ? aabb_area(kd->box) : 1;
    b.max_depth = p->max_depth >= 0 ? p->max_depth : (int)lround(8 + 1.3 * log2(n > 1 ? n : 1));
    if (b.max_depth > KD_MAX_DEPTH)
        b.max_depth = KD_MAX_DEPTH;
    info->leaves = info->empty = info->refs = 0;
    info->depth = 0;
    build_node(&b, kd->box, all, n, 0);

done:
    free(fb);
    free(all);
    free(b.ev);
    if (b.failed || !kd) {
        free(b.nodes);
        free(b.refs);
        free(kd);
        return NULL;
    }
    kd->nodes = b.nodes;
    kd->nnodes = b.nnodes;
    kd->items = b.refs;
    kd->nrefs = b.nrefs;
    info->nodes = b.nnodes;
    info->cost = b.cost;
    accel_info_tree_shape(info, b.max_depth, n);
    return kd;
}

/* ---------------------------------------------------------------- traversal */

/* A node still to visit and the stretch [t0, t1] of the ray inside it. */
typedef struct {
    int node;
    double t0, t1;
} kd_todo;

/* The children of inner node `node` that the ray's stretch [t0, t1] meets,
 * the one it meets first first; returns how many (1 or 2).  Only a plane
 * beginning strictly outside [t0, t1] rules a child out, so a ray that
 * just touches a child at a tie still visits it. */
static int kd_children(const kd_node *nd, int node, const double o[3], const double inv[3], double t0, double t1,
                       kd_todo out[2])
{
    int below = node + 1, above = kd_above(nd);
    /* TODO 10.2: the near child, then the far child from t_split on */
    (void)o; (void)inv; out[0] = (kd_todo){below, t0, t1}; out[1] = (kd_todo){above, t0, t1}; return 2;
}

/* The ray clipped to the root, or false when it misses the tree. */
static bool kd_start(const kdtree *kd, ray r, double o[3], double inv[3], double *t0, double *t1)
{
    o[0] = r.o.x, o[1] = r.o.y, o[2] = r.o.z;
    inv[0] = 1 / r.d.x, inv[1] = 1 / r.d.y, inv[2] = 1 / r.d.z;
    return kd->nrefs > 0 && slab_clip(kd->box, r.o, v3(inv[0], inv[1], inv[2]), t0, t1);
}

/* The walk of both searches (grid_search, 08_grid/grid.h): the leaves the
 * ray meets, front to back, each item tested once; true when it found a hit. */
static bool walk(const kdtree *kd, grid_search s)
{
    const accel_hit *ah = s.ah;
    double o[3], inv[3], t0 = s.t_min, t1 = ah->h.t;
    if (!kd_start(kd, s.r, o, inv, &t0, &t1))
        return false;
    mailbox mb;
    mailbox_init(&mb);
    kd_todo stack[KD_MAX_DEPTH + 1], cur = {0, t0, t1};
    int sp = 0;
    for (;;) {
        s.st->c[ST_TRAVERSAL_STEPS]++;
        const kd_node *nd = &kd->nodes[cur.node];
        if (!kd_is_leaf(nd)) {
            kd_todo next[2];
            if (kd_children(nd, cur.node, o, inv, cur.t0, cur.t1, next) == 2)
                stack[sp++] = next[1]; /* at most one a level: the stack never outgrows the depth */
            cur = next[0];
            continue;
        }
        if (grid_search_items(&s, &mb, kd->items + nd->u.first, kd_count(nd)))
            break; /* a shadow ray met something */
        /* The stack holds the rest of the ray, nearest on top: once the top
         * begins strictly beyond the best hit, nothing below can beat it
         * (a node beginning exactly at it may hold a lower item at the same t;
         * a shadow ray's ah->h.t stays t_max, so it walks on) */
        if (sp == 0 || stack[sp - 1].t0 > ah->h.t)
            break;
        cur = stack[--sp];
    }
    return ah->item >= 0;
}

static bool kd_nearest(const void *structure, const accel_items *items, ray r, double t_min, double t_max,
                       accel_hit *ah, stats *st)
{
    (void)t_max; /* already in ah->h.t */
    return walk(structure, (grid_search){items, r, t_min, ah, false, st});
}

static bool kd_any(const void *structure, const accel_items *items, ray r, double t_min, double t_max, stats *st)
{
    accel_hit ah;
    accel_hit_init(&ah, t_max);
    return walk(structure, (grid_search){items, r, t_min, &ah, true, st});
}

const accel_method kdtree_method = {"kdtree", "10_kdtree", kd_build, kd_nearest, kd_any, kd_destroy, NULL};

void kdtree_offer(accel_offer *o)
{
    static kdtree_params p; /* one program, one set of options */
    o->noptions = kdtree_add_options(o->options, o->noptions, &p);
    accel_offer_add(o, &kdtree_method, &p);
}
