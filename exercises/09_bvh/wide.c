/* Stage 09 · Bounding volume hierarchies made fast: the 4-wide tree
 *
 * Teaches:   the BVH of bvh.c, the same ideas (a ray opens only the boxes
 *            it meets before its nearest hit, the nearer first; a shadow ray
 *            stops at its first hit), laid out and walked the way a CPU
 *            likes: the same answers, bit for bit, about twice as fast
 * Slides:    "Bounding Volume Hierarchies"; how it is made fast is not in
 *            the lecture
 * Builds on: sah.c (the binary tree), bvh.c (bvh_params_or_default),
 *            08_grid/slab.c (slab_clip, for rays beyond float),
 *            common/accel.h (accel_try, accel_try_triangle)
 * New:       bvh_wide_method, bvh_wide_check()
 *
 * Read bvh.c first: this file does what it does.  Three tricks make it
 * fast; each is a paragraph below.
 *   - Four children a node (Wald, Benthin, Boulos, "Getting rid of packets",
 *     2008; Dammertz, Hanika, Keller, "Shallow bounding volume hierarchies",
 *     2008): the binary SAH tree is collapsed so that one node holds four
 *     boxes, tested at once by one SSE instruction per step.  Half the
 *     levels, a quarter of the stack traffic.
 *   - The boxes in float, 128 bytes a node (two cache lines), rounded
 *     outward so that they still contain what they held in double.
 *   - A slab test whose rounding can only widen the box (Ize, "Robust BVH
 *     ray traversal", 2013): a hit is never lost, so the answer is the
 *     linear search's, bit for bit (accel.h).
 * And the walk does as little as it can between two slab tests (the
 * searches, below): the children hit come from the hit mask by bit tricks,
 * not a loop over the lanes; one or two of them (nearly every node) are
 * ordered without a branch, which the incoherent rays of a path tracer
 * would mispredict half the time; the nearest is visited next without
 * going through the stack; counters are added up once per ray; the ray's
 * setup has no branch on its signs either; and a leaf's triangles are
 * tested right there, on a copy of their corners kept in leaf order
 * (accel.h's accel_try_triangle), instead of through the item's `test`.
 */
#include "bvh.h"

#include <stdio.h>
#include <stdlib.h>

#include "08_grid/slab.h"

/* ---------------------------------------------------------------- the tree */

/* One node: four children's boxes, lane k being child k, laid out so that
 * one load gives the same plane of all four (structure of arrays). */
typedef struct {
    float b[6][4];        /* b[2 axis][k], b[2 axis + 1][k]: child k's low and high plane along axis */
    int32_t child[4];     /* >= 0: an inner node; < 0: a leaf of items order[~child ..] */
    int16_t count[4];     /* a leaf's item count; an unused slot is a leaf of 0 items with an empty box */
    int16_t triangles[4]; /* how many of a leaf's items, its first ones, are triangles (accel_items.tri) */
} node4;

typedef struct {
    node4 *nodes; /* nodes[0] is the root; a node's inner children are adjacent */
    int nnodes;
    int32_t *order; /* the items in leaf order */
    /* corners[i]: a copy of the corners of item order[i] when it is a
     * triangle (accel_items.tri; each leaf holds its triangles first), in
     * leaf order, so that a leaf's triangles are one run of memory.  NULL:
     * the items have no triangles. */
    vec3 (*corners)[3];
    int n;
    bool exact; /* coordinates too large for the float test: every ray takes the double one */
} bvh;

/* Coordinates, and direction components other than 0, within 2^-60 ..
 * 2^60 in magnitude: the float slab test can neither overflow (2^61 · 2^60
 * < FLT_MAX) nor lose a hit to underflow (slab_hits). */
#define FLOAT_LIMIT 0x1p60

/* The float slab test's rounding is at most 4 relative errors of 2^-24 in
 * a near distance and 5 in a far one (Ize's gamma(n) ~ n 2^-24, see
 * slab_hits); far distances are stretched by a factor comfortably above
 * (1 + gamma(4)) / (1 − gamma(5)) ~ 1 + 9 · 2^-24. */
static const float T_MARGIN = 1.0f + 0x1p-20f;

/* ---------------------------------------------------------------- collapsing the binary tree */

typedef struct {
    long leaves;
    int depth;
    double cost; /* the SAH sum, not yet divided by the root's area */
    const bvh_params *p;
    const accel_items *items;
} tally;

/* A leaf's items reordered so that its triangles come first (the order
 * within a leaf does not matter: the tie rule goes by item number);
 * returns how many there are. */
static int triangles_first(int32_t *run, int count, const accel_items *items)
{
    if (!items->tri.corners || count > BVH_MAX_LEAF) /* a leaf never holds more */
        return 0;
    int32_t rest[BVH_MAX_LEAF];
    int t = 0, o = 0;
    for (int i = 0; i < count; i++)
        if (items->tri.corners[run[i]])
            run[t++] = run[i];
        else
            rest[o++] = run[i];
    memcpy(run + t, rest, sizeof *rest * (size_t)o);
    return t;
}

static double node_area(const bvh_binary_node *nd)
{
    aabb b = {v3(nd->lo[0], nd->lo[1], nd->lo[2]), v3(nd->hi[0], nd->hi[1], nd->hi[2])};
    return aabb_area(b);
}

/* Node `me` of the 4-wide tree from binary node `from`: its two children,
 * then repeatedly the inner one of largest area opened into its two, until
 * there are four (the children most often hit are the ones split further). */
static void collapse(bvh *b, const bvh_binary *t, int from, int me, int depth, tally *y)
{
    int slot[4], n = 0;
    if (t->nodes[from].count >= 0) {
        slot[n++] = from; /* the whole tree is one leaf */
    } else {
        slot[n++] = t->nodes[from].first;
        slot[n++] = t->nodes[from].first + 1;
    }
    while (n < 4) {
        int widest = -1;
        double widest_area = -1;
        for (int k = 0; k < n; k++)
            if (t->nodes[slot[k]].count < 0 && node_area(&t->nodes[slot[k]]) > widest_area) {
                widest = k;
                widest_area = node_area(&t->nodes[slot[k]]);
            }
        if (widest < 0)
            break;
        int c = t->nodes[slot[widest]].first;
        slot[widest] = c;
        slot[n++] = c + 1;
    }

    y->cost += node_area(&t->nodes[from]) * y->p->cost_traversal;
    node4 *nd = &b->nodes[me];
    int first_child = b->nnodes;
    for (int k = 0; k < 4; k++) {
        if (k >= n) { /* unused: a leaf of no items that no ray enters */
            for (int a = 0; a < 3; a++) {
                nd->b[2 * a][k] = INFINITY;
                nd->b[2 * a + 1][k] = -INFINITY;
            }
            nd->child[k] = ~0;
            nd->count[k] = nd->triangles[k] = 0;
            continue;
        }
        const bvh_binary_node *c = &t->nodes[slot[k]];
        for (int a = 0; a < 3; a++) {
            nd->b[2 * a][k] = c->lo[a];
            nd->b[2 * a + 1][k] = c->hi[a];
        }
        if (c->count >= 0) {
            nd->child[k] = ~c->first;
            nd->count[k] = (int16_t)c->count;
            nd->triangles[k] = (int16_t)triangles_first(b->order + c->first, c->count, y->items);
            y->leaves += c->count > 0;
            y->depth = depth + 1 > y->depth ? depth + 1 : y->depth;
            y->cost += node_area(c) * c->count * y->p->cost_intersect;
        } else {
            nd->child[k] = b->nnodes++;
            nd->count[k] = nd->triangles[k] = 0;
        }
    }
    /* The inner children were numbered together, so they lie side by side. */
    for (int k = 0, next = first_child; k < n; k++)
        if (t->nodes[slot[k]].count < 0)
            collapse(b, t, slot[k], next++, depth + 1, y);
}

/* Whether the float test can take a scene of this box: its coordinates
 * within FLOAT_LIMIT, and its largest at least FLOAT_TINY, so that an
 * item's padding (1e-9 of that, accel_pad) divided by the largest |d|
 * (FLOAT_LIMIT) is still 2^-120, far above float's underflow (slab_hits). */
#define FLOAT_TINY 0x1p-30
static bool within_limit(aabb b)
{
    const double c[6] = {b.lo.x, b.lo.y, b.lo.z, b.hi.x, b.hi.y, b.hi.z};
    double m = 0;
    for (int k = 0; k < 6; k++) {
        if (!(fabs(c[k]) <= FLOAT_LIMIT))
            return false;
        m = fabs(c[k]) > m ? fabs(c[k]) : m;
    }
    return m >= FLOAT_TINY;
}

static void bvh_destroy(void *structure)
{
    bvh *b = structure;
    if (!b)
        return;
    free(b->nodes);
    free(b->order);
    free(b->corners);
    free(b);
}

static void *bvh_build(const accel_items *items, const void *params, accel_info *info)
{
    bvh_params p = bvh_params_or_default(params);
    bvh_binary t;
    if (bvh_binary_build(items, &p, &t) != 0)
        return NULL;
    bvh *b = calloc(1, sizeof *b);
    int inner = (t.nnodes - 1) / 2; /* a binary tree of L leaves has L − 1 inner nodes */
    if (b)
        b->nodes = accel_alloc(sizeof *b->nodes * (size_t)(inner > 0 ? inner : 1));
    if (!b || !b->nodes) {
        bvh_binary_free(&t);
        bvh_destroy(b);
        return NULL;
    }
    b->order = t.order;
    t.order = NULL;
    if (items->tri.corners) {
        b->corners = accel_alloc(sizeof *b->corners * (size_t)(items->n > 0 ? items->n : 1));
        if (!b->corners) {
            bvh_binary_free(&t);
            bvh_destroy(b);
            return NULL;
        }
    }
    b->n = items->n;
    b->exact = items->n > 0 && !within_limit(items->bounds);
    b->nnodes = 1;
    tally y = {.p = &p, .items = items};
    collapse(b, &t, 0, 0, 0, &y);
    /* Now that each leaf holds its triangles first, their corners in that order. */
    for (int i = 0; b->corners && i < items->n; i++) {
        const vec3 *v = items->tri.corners[b->order[i]];
        if (v)
            memcpy(b->corners[i], v, sizeof b->corners[i]);
    }

    double root_area = node_area(&t.nodes[0]);
    info->nodes = b->nnodes + y.leaves;
    info->leaves = items->n > 0 ? y.leaves : 1;
    info->empty = items->n == 0;
    info->refs = items->n;
    info->depth = y.depth;
    info->cost = root_area > 0 ? y.cost / root_area : 0;
    snprintf(info->shape, sizeof info->shape, "%d nodes of 4 children, max leaf %d", b->nnodes, p.max_leaf);
    bvh_binary_free(&t);
    return b;
}

/* ---------------------------------------------------------------- the ray, ready for four boxes */

typedef struct {
    f4 o_near[3], o_far[3]; /* the origin rounded toward the box, for near planes and far planes */
    f4 inv[3];              /* 1 / d, in float, for near planes */
    f4 inv_far[3];          /* the same stretched by T_MARGIN, for far planes (slab_hits) */
    int near[3], far[3];    /* the row of node4.b holding the near and far plane of each axis */
    f4 t_min;
    float t_min_f;          /* t_min rounded down */
    bool exact;             /* this ray takes the double slab test */
    vec3 o, inv_d;          /* for it */
    double t_min_d;
} ray4;

/* |x| as an integer: the bit patterns of doubles >= 0 are in the order of
 * their values (NaN above infinity), so a range test on |x| is an integer
 * comparison, with no branch and no floating-point flags. */
static inline uint64_t magnitude_bits(double x)
{
    uint64_t u;
    memcpy(&u, &x, sizeof u);
    return u & ~((uint64_t)1 << 63);
}

/* 1 when the float test can take one axis of a ray: |o| <= L, and d = 0
 * or 1/L <= |d| <= L (L = FLOAT_LIMIT; below 1/L, the unsigned difference
 * wraps around and is out of range as well); else 0. */
static inline int float_axis(double o, double d)
{
    const uint64_t limit = magnitude_bits(FLOAT_LIMIT), small = magnitude_bits(1 / FLOAT_LIMIT);
    uint64_t mo = magnitude_bits(o), md = magnitude_bits(d);
    return (mo <= limit) & ((md == 0) | (md - small <= limit - small));
}

/* Which plane of a slab is near depends only on the direction's sign, so
 * it is chosen once per ray (Williams, Barrus, Morley, Shirley, "An
 * efficient and robust ray-box intersection algorithm", 2005).  The sign
 * is the sign bit, so that d = −0 (inverse −inf) counts as negative, and
 * it does not wait for the division. */
static inline void ray4_axis(ray4 *q, int k, double o, double d)
{
    int negative = signbit(d) != 0;
    q->near[k] = 2 * k + negative;
    q->far[k] = 2 * k + 1 - negative;
    /* (plane − o) · inv is smallest for a near plane when o is rounded
     * up (d > 0) or down (d < 0), largest for a far plane the other way:
     * the rounded origin can only widen the box.  Chosen by index, not by
     * a branch: the signs of incoherent rays are a coin toss. */
    const float o_rounded[2] = {bvh_float_up(o), bvh_float_down(o)};
    q->o_near[k] = f4_set1(o_rounded[negative]);
    q->o_far[k] = f4_set1(o_rounded[1 - negative]);
    /* 1 / d in float, from d rounded to float: two roundings (slab_hits);
     * d = ±0 gives ±inf. */
    float inv = 1.0f / (float)d;
    q->inv[k] = f4_set1(inv);
    q->inv_far[k] = f4_set1(inv * T_MARGIN);
}

static inline void ray4_setup(ray4 *q, const ray *r, double t_min, bool scene_exact)
{
    /* & rather than &&: no branches */
    int in_range = float_axis(r->o.x, r->d.x) & float_axis(r->o.y, r->d.y) & float_axis(r->o.z, r->d.z);
    bool exact = scene_exact || !(t_min >= 0) || !in_range;
    ray4_axis(q, 0, r->o.x, r->d.x);
    ray4_axis(q, 1, r->o.y, r->d.y);
    ray4_axis(q, 2, r->o.z, r->d.z);
    q->t_min_f = exact ? -INFINITY : bvh_float_down(t_min);
    q->t_min = f4_set1(q->t_min_f);
    q->exact = exact;
    if (exact) {
        q->o = r->o;
        q->inv_d = v3(1 / r->d.x, 1 / r->d.y, 1 / r->d.z);
        q->t_min_d = t_min;
    }
}

/* ---------------------------------------------------------------- four slab tests at once */

/* Kay & Kajiya's slabs: child k is entered at the latest of its three near
 * planes (and not before t_min), left at the earliest far plane (and not
 * after t_far); it is hit when it is entered no later than it is left.
 * Returns the mask of children hit, and their entry distances.
 *
 * Why it never loses a hit, in float:
 *  - boxes are rounded outward, the origin toward each plane (ray4_setup),
 *    t_min down and t_far up: before the arithmetic the box only grew;
 *  - (plane − o) · inv then carries at most four rounding errors (d to
 *    float, 1 / d, the difference, the product), each relative, so near
 *    and far distances keep their sign and move by a factor within
 *    1 ± gamma(4); stretching the far side by T_MARGIN covers both (Ize
 *    2013, who multiplies t_far by 1 + 2 gamma(3)).  The stretch is in
 *    inv_far (one more rounding: five on the far side, and
 *    (1 + gamma(4)) / (1 − gamma(5)) is still well below T_MARGIN) and in
 *    t_far, which comes stretched (prune_bound), so that it costs no
 *    multiplication here;
 *  - a product that underflows is off by 2^-149 at most, but a hit lies at
 *    least accel_pad inside its box, so the ray is inside for a stretch of
 *    t around the hit of at least pad / |d| >= 1e-9 FLOAT_TINY /
 *    FLOAT_LIMIT, about 2^-120 (a smaller scene takes the double test:
 *    within_limit), far longer than that;
 *  - a direction component of 0 has inverse ±inf: a plane the origin is
 *    beyond gives ±inf, the right answer; one the origin lies on gives
 *    0 · inf = NaN, and max/min ignore a NaN in their first operand, so
 *    that slab is skipped: the ray lies in it (planes are closed) or
 *    grazes it; skipping only widens the box.
 * Unused slots have lo = +inf, hi = −inf: entered at +inf, left at −inf. */
static inline int slab_hits(const node4 *nd, const ray4 *q, f4 t_far, f4 *t_enter)
{
    f4 tn = f4_max(f4_mul(f4_sub(f4_load(nd->b[q->near[0]]), q->o_near[0]), q->inv[0]), q->t_min);
    f4 tf = f4_min(f4_mul(f4_sub(f4_load(nd->b[q->far[0]]), q->o_far[0]), q->inv_far[0]), t_far);
    tn = f4_max(f4_mul(f4_sub(f4_load(nd->b[q->near[1]]), q->o_near[1]), q->inv[1]), tn);
    tf = f4_min(f4_mul(f4_sub(f4_load(nd->b[q->far[1]]), q->o_far[1]), q->inv_far[1]), tf);
    tn = f4_max(f4_mul(f4_sub(f4_load(nd->b[q->near[2]]), q->o_near[2]), q->inv[2]), tn);
    tf = f4_min(f4_mul(f4_sub(f4_load(nd->b[q->far[2]]), q->o_far[2]), q->inv_far[2]), tf);
    *t_enter = tn;
    return f4_le(tn, tf);
}

/* The same in double through 08_grid's slab_clip, for rays beyond the float
 * test's range (t_min < 0, |o| or 1/|d| above FLOAT_LIMIT); rare, so plain. */
static int slab_hits_exact(const node4 *nd, const ray4 *q, double t_far, float t_enter[4])
{
    int mask = 0;
    for (int k = 0; k < 4; k++) {
        if (nd->child[k] < 0 && nd->count[k] == 0)
            continue;
        aabb box = {v3(nd->b[0][k], nd->b[2][k], nd->b[4][k]), v3(nd->b[1][k], nd->b[3][k], nd->b[5][k])};
        double t0 = q->t_min_d, t1 = t_far;
        if (slab_clip(box, q->o, q->inv_d, &t0, &t1)) {
            mask |= 1 << k;
            t_enter[k] = bvh_float_down(t0);
        }
    }
    return mask;
}

/* A node entered beyond this is entered beyond t: the float test's entry
 * distances are off by its rounding, which T_MARGIN covers (slab_hits); t_f
 * is t rounded up to float.  It is also the float test's t_far. */
static inline float prune_bound(const ray4 *q, float t_f)
{
    return q->exact ? t_f : t_f * T_MARGIN;
}

/* t_far in double, and as prune_bound gives it. */
static inline int node_hits(const node4 *nd, const ray4 *q, double t_far, float t_far_stretched, float t_enter[4])
{
    if (q->exact)
        return slab_hits_exact(nd, q, t_far, t_enter);
    f4 tn;
    int mask = slab_hits(nd, q, f4_set1(t_far_stretched), &tn);
    f4_store(t_enter, tn);
    return mask;
}

/* ---------------------------------------------------------------- the searches */

typedef struct {
    int32_t ref;             /* node4.child of the child */
    int16_t count, triangles; /* and its .count and .triangles */
    float t;                 /* where the ray enters it */
} entry;

/* A node pushes at most 3 more than it pops, and the one-or-two case below
 * may write one slot past the top: both fit. */
#define STACK_SIZE (3 * BVH_MAX_DEPTH + 4)

/* The lowest lane of a nonzero mask of children hit (bit k: child k):
 * one instruction where the compiler offers it, else a table. */
static inline int lowest_lane(int mask)
{
#if defined(__GNUC__)
    return __builtin_ctz((unsigned)mask);
#else
    static const int8_t LOWEST[16] = {0, 0, 1, 0, 2, 0, 1, 0, 3, 0, 1, 0, 2, 0, 1, 0};
    return LOWEST[mask];
#endif
}

/* The highest lane of a nonzero mask. */
static inline int highest_lane(int mask)
{
#if defined(__GNUC__)
    return 31 - __builtin_clz((unsigned)mask);
#else
    static const int8_t HIGHEST[16] = {0, 0, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 3, 3};
    return HIGHEST[mask];
#endif
}

static inline entry child_entry(const node4 *nd, int k, const float *t_enter)
{
    return (entry){nd->child[k], nd->count[k], nd->triangles[k], t_enter[k]};
}

/* A child about to be visited or pushed: its node (two cache lines), or
 * its leaf's first triangles, on their way while the walk goes on. */
static inline void prefetch_child(const bvh *b, const node4 *nd, int k)
{
    if (nd->child[k] >= 0) {
        const char *c = (const char *)&b->nodes[nd->child[k]];
        bvh_prefetch(c);
        bvh_prefetch(c + 64);
    } else if (nd->triangles[k] > 0) {
        const char *c = (const char *)b->corners[~nd->child[k]];
        bvh_prefetch(c);
        bvh_prefetch(c + 64);
    }
}

/* The children hit, nearest first: the nearest is searched first, and the
 * hit found there makes the others, popped later, likely to be pruned. */
static void sort_nearest_first(int *lane, int n, const float *t_enter)
{
    for (int i = 1; i < n; i++) {
        int l = lane[i], j = i;
        for (; j > 0 && t_enter[lane[j - 1]] > t_enter[l]; j--)
            lane[j] = lane[j - 1];
        lane[j] = l;
    }
}

static bool bvh_nearest(const void *structure, const accel_items *items, ray r, double t_min, double t_max,
                        accel_hit *ah, stats *st)
{
    (void)t_max; /* already in ah->h.t */
    const bvh *b = structure;
    ray4 q;
    ray4_setup(&q, &r, t_min, b->exact);
    entry stack[STACK_SIZE];
    int sp = 0;
    uint64_t steps = 0; /* added to st once, at the end */
    /* A node entered beyond the nearest hit so far can hold no nearer
     * one; entered exactly there it may hold a tie, which the lower item
     * wins (accel.h), so only "strictly beyond" prunes.  Both bounds
     * change only when a hit is found. */
    double t_end = accel_t_end(ah);
    float prune = prune_bound(&q, bvh_float_up(ah->h.t));
    entry e = {0, 0, 0, q.t_min_f}; /* the node being visited */
    for (;;) {
        steps++;
        if (e.ref < 0) {
            /* A leaf: its triangles tested right here (accel.h), then the
             * other items through their own test.  A hit only shrinks the
             * interval, so t_end may wait until the leaf is done (a test up
             * to an older, larger t_end finds the same best hit). */
            int i = ~e.ref, triangles_end = i + e.triangles, end = i + e.count;
            bool better = false;
            for (; i < triangles_end; i++)
                better |= accel_try_triangle(items, b->order[i], b->corners[i], r, t_min, t_end, ah, st);
            for (; i < end; i++)
                better |= accel_try(items, b->order[i], r, t_min, ah, st);
            if (better) {
                t_end = accel_t_end(ah);
                prune = prune_bound(&q, bvh_float_up(ah->h.t));
            }
        } else {
            const node4 *nd = &b->nodes[e.ref];
            float t_enter[4];
            int mask = node_hits(nd, &q, ah->h.t, prune, t_enter);
            /* The nearest child hit is visited next; the others wait on
             * the stack, the farthest deepest, their memory already on its
             * way.  A child just hit is never beyond `prune` (it was tested
             * against it), so only what comes off the stack is checked.
             * mask & (mask − 1) is the mask without its lowest lane. */
            if (mask != 0) {
                int rest = mask & (mask - 1);
                if ((rest & (rest - 1)) == 0) {
                    /* One or two children, nearly every node, and without
                     * a branch on which: the lowest and the highest lane
                     * hit (one lane, when only one is), the nearer visited
                     * next (equal distances keep the lower lane first, as
                     * the sort does), the other pushed, and the push kept
                     * only when there were two. */
                    int low = lowest_lane(mask), high = highest_lane(mask);
                    bool swap = t_enter[high] < t_enter[low];
                    int near = swap ? high : low, far = swap ? low : high;
                    prefetch_child(b, nd, far);
                    stack[sp] = child_entry(nd, far, t_enter);
                    sp += rest != 0;
                    e = child_entry(nd, near, t_enter);
                } else {
                    int sorted[4], n = 0;
                    for (int m = mask; m != 0; m &= m - 1)
                        sorted[n++] = lowest_lane(m);
                    sort_nearest_first(sorted, n, t_enter);
                    for (int i = n - 1; i > 0; i--) {
                        prefetch_child(b, nd, sorted[i]);
                        stack[sp++] = child_entry(nd, sorted[i], t_enter);
                    }
                    e = child_entry(nd, sorted[0], t_enter);
                }
                continue;
            }
        }
        /* Nothing to visit here: the next waiting node not pruned since. */
        do {
            if (sp == 0) {
                st->c[ST_TRAVERSAL_STEPS] += steps;
                return ah->item >= 0;
            }
            e = stack[--sp];
        } while (e.t > prune);
    }
}

static bool bvh_any(const void *structure, const accel_items *items, ray r, double t_min, double t_max, stats *st)
{
    const bvh *b = structure;
    ray4 q;
    ray4_setup(&q, &r, t_min, b->exact);
    float t_far = prune_bound(&q, bvh_float_up(t_max));
    entry stack[STACK_SIZE];
    int sp = 0;
    uint64_t steps = 0;
    bool found = false;
    stack[sp++] = (entry){0, 0, 0, q.t_min_f};
    while (sp > 0 && !found) {
        entry e = stack[--sp];
        steps++;
        if (e.ref < 0) {
            for (int i = ~e.ref, triangles_end = i + e.triangles, end = i + e.count; i < end; i++) {
                bool hit = i < triangles_end ? accel_try_any_triangle(items, b->corners[i], r, t_min, t_max, st)
                                             : accel_try_any(items, b->order[i], r, t_min, t_max, st);
                if (hit) {
                    found = true; /* a shadow ray needs one hit, any one */
                    break;
                }
            }
            continue;
        }
        /* Order does not matter to a shadow ray: the children as they come. */
        const node4 *nd = &b->nodes[e.ref];
        float t_enter[4];
        int mask = node_hits(nd, &q, t_max, t_far, t_enter);
        for (int m = mask; m != 0; m &= m - 1)
            stack[sp++] = child_entry(nd, lowest_lane(m), t_enter);
    }
    st->c[ST_TRAVERSAL_STEPS] += steps;
    return found;
}

const accel_method bvh_wide_method = {"bvh-wide", "09_bvh", bvh_build, bvh_nearest, bvh_any, bvh_destroy, NULL};

/* ---------------------------------------------------------------- checking a tree */

static bool box_inside(aabb in, const node4 *nd, int k)
{
    return nd->b[0][k] <= in.lo.x && nd->b[2][k] <= in.lo.y && nd->b[4][k] <= in.lo.z && in.hi.x <= nd->b[1][k] &&
           in.hi.y <= nd->b[3][k] && in.hi.z <= nd->b[5][k];
}

static int check_node(const bvh *b, const accel_items *items, int index, int depth, int *seen)
{
    if (index < 0 || index >= b->nnodes || depth > BVH_MAX_DEPTH)
        return 1;
    const node4 *nd = &b->nodes[index];
    int bad = 0;
    for (int k = 0; k < 4; k++) {
        if (nd->child[k] < 0) {
            int first = ~nd->child[k];
            if (nd->count[k] < 0 || first + nd->count[k] > b->n) {
                bad++;
                continue;
            }
            bad += nd->triangles[k] < 0 || nd->triangles[k] > nd->count[k];
            for (int i = first; i < first + nd->count[k]; i++) {
                int id = b->order[i];
                if (id < 0 || id >= items->n) {
                    bad++;
                    continue;
                }
                seen[id]++;
                bad += !box_inside(items->box[id], nd, k);
                /* The leaf's triangles first, each with its own corners. */
                const vec3 *v = items->tri.corners ? items->tri.corners[id] : NULL;
                bool as_triangle = i < first + nd->triangles[k];
                bad += (v != NULL) != as_triangle ||
                       (as_triangle && (!b->corners || memcmp(b->corners[i], v, sizeof b->corners[i]) != 0));
            }
            continue;
        }
        if (nd->child[k] >= b->nnodes) {
            bad++;
            continue;
        }
        const node4 *c = &b->nodes[nd->child[k]];
        for (int j = 0; j < 4; j++) {
            if (c->child[j] < 0 && c->count[j] == 0)
                continue; /* unused */
            aabb cb = {v3(c->b[0][j], c->b[2][j], c->b[4][j]), v3(c->b[1][j], c->b[3][j], c->b[5][j])};
            bad += !box_inside(cb, nd, k);
        }
        bad += check_node(b, items, nd->child[k], depth + 1, seen);
    }
    return bad;
}

int bvh_wide_check(const void *structure, const accel_items *items)
{
    const bvh *b = structure;
    int *seen = calloc((size_t)(items->n > 0 ? items->n : 1), sizeof *seen);
    if (!seen || b->n != items->n) {
        free(seen);
        return 1;
    }
    int bad = check_node(b, items, 0, 0, seen);
    for (int i = 0; i < items->n; i++)
        bad += seen[i] != 1;
    free(seen);
    return bad;
}
