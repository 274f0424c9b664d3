/* bvh.h · bounding volume hierarchies: the surface area heuristic, the
 * nearer child first, and the same tree made fast (stage 09)
 *
 * A BVH sorts the items (common/accel.h) into a tree of boxes: every node's
 * box holds the boxes of everything below it, so a ray that misses a node
 * skips all of it (the slides "Bounding Volumes" and "Bounding Volume
 * Hierarchies").  The stage has two lessons, read in this order:
 *
 *   the lecture's BVH, written to be read (the exercise is here)
 *     sah.c    the build: a binary tree whose splits are chosen by the
 *              surface area heuristic, binned as in Wald, "On fast
 *              construction of SAH-based bounding volume hierarchies", 2007
 *     bvh.c    the walk: a ray opens a node only if it meets its box (stage
 *              08's slab_clip) before the nearest hit so far, the nearer of
 *              two children first; a shadow ray stops at its first hit
 *   the same tree made fast, the same answers bit for bit
 *     wide.c   the binary tree collapsed to four children per node (Wald,
 *              Benthin, Boulos, "Getting rid of packets", 2008; Dammertz,
 *              Hanika, Keller, "Shallow bounding volume hierarchies for
 *              fast SIMD ray tracing of incoherent rays", 2008), its boxes
 *              in float rounded outward, four slab tests at once in SSE,
 *              prefetching and no branch it can avoid
 *
 * The methods.
 *   bvh_method             name "bvh", stage "09_bvh": what --accel bvh
 *                          builds, the tree --bvh picks (params: a
 *                          bvh_params; NULL: bvh_default_params(), wide)
 *   bvh_binary_method      the binary tree of bvh.c (name "bvh-binary")
 *   bvh_wide_method        the 4-wide tree of wide.c (name "bvh-wide")
 *   bvh_default_params()   leaves of at most 4 items, 16 bins, C_t = 1,
 *                          C_i = 2, the wide tree
 *   bvh_params_or_default(params)   *params, or the defaults for NULL, with
 *                          max_leaf and bins clamped to their ranges
 *   bvh_add_options(table, n, p)
 *        writes the defaults into *p and adds --bvh binary|wide, --bvh-leaf
 *        N (1 .. 15), --bvh-bins B (2 .. 64) and --bvh-ci C (the cost of an
 *        item test in units of a node visit) to the table; returns the new n
 *
 * The surface area heuristic (MacDonald & Booth, "Heuristics for ray
 * tracing using space subdivision", 1990).  A ray that meets a box of area
 * A meets a box of area A_L inside it with probability A_L / A (for rays
 * uniformly distributed in direction and position), so the expected cost
 * of splitting a node of area A into children (A_L, N_L items) and
 * (A_R, N_R items) is
 *        C_t + (A_L / A) N_L C_i + (A_R / A) N_R C_i
 * against N C_i for a leaf of its N items.
 *   bvh_sah_cost(p, area, area_left, n_left, area_right, n_right)
 *        exactly that formula with C_t = p->cost_traversal and
 *        C_i = p->cost_intersect; area > 0 (the areas are surface areas,
 *        aabb_area)
 *
 * The binary tree (sah.c), which bvh.c walks and wide.c collapses.
 *   bvh_binary_build(items, p, out)   0, or -1 when out of memory
 *   bvh_binary_free(t)
 *
 * For the tests.
 *   bvh_wide_check(structure, items)
 *        walks a tree that bvh_wide_method.build made and counts what is
 *        wrong: an item box not inside its leaf's box, a child node's box not
 *        inside its parent's, an item referenced other than exactly once, a
 *        leaf whose first items are not exactly its triangles (items->tri)
 *        or whose copy of a triangle's corners differs; 0 when it is sound
 *
 * Four floats at once: f4 (below) is the SSE2 register sah.c and wide.c
 * use, or where there is no SSE2 a struct of four floats with the same
 * operations.
 */
#ifndef RT_BVH_H
#define RT_BVH_H

#include <stdint.h>
#include <string.h>

#include "accel.h"
#include "cli.h"

#define BVH_MAX_LEAF 15 /* the most items a leaf may hold */
#define BVH_MAX_BINS 64
/* Below this depth splits follow the SAH; deeper (a pathological scene of
 * nested items) they halve the items, so no tree is deeper than
 * BVH_SAH_DEPTH + 32 and the traversal's stack has a fixed size. */
#define BVH_SAH_DEPTH 64
#define BVH_MAX_DEPTH (BVH_SAH_DEPTH + 32)

/* --bvh: which tree --accel bvh walks (the order of the option's names) */
typedef enum { BVH_BINARY, BVH_WIDE } bvh_layout;

typedef struct {
    int layout;            /* a bvh_layout: the binary tree (bvh.c) or the 4-wide one (wide.c) */
    int max_leaf;          /* most items in a leaf, 1 .. BVH_MAX_LEAF */
    int bins;              /* bins per axis of the binned SAH, 2 .. BVH_MAX_BINS */
    double cost_traversal; /* C_t: visiting a node */
    double cost_intersect; /* C_i: testing one item, in the same units */
} bvh_params;

bvh_params bvh_default_params(void);
bvh_params bvh_params_or_default(const void *params);
int bvh_add_options(cli_option *table, int n, bvh_params *p);
/* bvh_method and its options, for --accel (accel_offer, common/accel.h) */
void bvh_offer(accel_offer *o);
double bvh_sah_cost(const bvh_params *p, double area, double area_left, int n_left, double area_right, int n_right);

extern const accel_method bvh_method, bvh_binary_method, bvh_wide_method;

int bvh_wide_check(const void *structure, const accel_items *items);

/* ---------------------------------------------------------------- the binary tree */

/* A node of the binary tree.  Boxes are float copies of the items' boxes
 * rounded outward (DESIGN.md, "Numbers"), so they still contain every point
 * where an item below can be hit. */
typedef struct {
    float lo[3], hi[3];
    int32_t first; /* leaf: its first item in order[]; inner: the left child (the right one is first + 1) */
    int32_t count; /* leaf: how many items; -1: an inner node */
} bvh_binary_node;

typedef struct {
    bvh_binary_node *nodes; /* nodes[0] is the root */
    int nnodes;
    int32_t *order; /* order[0 .. n-1]: item numbers, each leaf's items one run */
    int n;
    int depth; /* of the deepest leaf, the root being 0 */
} bvh_binary;

int bvh_binary_build(const accel_items *items, const bvh_params *p, bvh_binary *out);
void bvh_binary_free(bvh_binary *t);

/* ---------------------------------------------------------------- four floats at once */

/* sah.c bins four floats at a time and wide.c tests four boxes at a time.
 * SSE2 is part of every x86-64; elsewhere the same operations one lane at
 * a time.  min and max are written as a < b ? a : b, which is exactly what
 * the SSE instructions compute: when either is NaN the answer is b (the
 * slab test relies on that, see wide.c).  f4_load wants 16-byte alignment. */
#if defined(__SSE2__)
#include <emmintrin.h>
typedef __m128 f4;
static inline f4 f4_set1(float x) { return _mm_set1_ps(x); }
static inline f4 f4_load(const float *p) { return _mm_load_ps(p); }
static inline void f4_store(float *p, f4 a) { _mm_storeu_ps(p, a); }
static inline f4 f4_add(f4 a, f4 b) { return _mm_add_ps(a, b); }
static inline f4 f4_sub(f4 a, f4 b) { return _mm_sub_ps(a, b); }
static inline f4 f4_mul(f4 a, f4 b) { return _mm_mul_ps(a, b); }
static inline f4 f4_min(f4 a, f4 b) { return _mm_min_ps(a, b); }
static inline f4 f4_max(f4 a, f4 b) { return _mm_max_ps(a, b); }
/* bit k set when a[k] <= b[k] */
static inline int f4_le(f4 a, f4 b) { return _mm_movemask_ps(_mm_cmple_ps(a, b)); }
/* each lane truncated toward zero, as (int32_t) does; lanes within int32's range */
static inline void f4_to_int(f4 a, int32_t *out) { _mm_storeu_si128((__m128i *)(void *)out, _mm_cvttps_epi32(a)); }
/* a hint: the cache line at p will be read soon */
static inline void bvh_prefetch(const void *p) { _mm_prefetch((const char *)p, _MM_HINT_T0); }
#else
typedef struct { float v[4]; } f4;
static inline f4 f4_set1(float x) { return (f4){{x, x, x, x}}; }
static inline f4 f4_load(const float *p) { return (f4){{p[0], p[1], p[2], p[3]}}; }
static inline void f4_store(float *p, f4 a) { memcpy(p, a.v, sizeof a.v); }
#define F4_LANES(expr) f4 r; for (int k = 0; k < 4; k++) r.v[k] = (expr); return r
static inline f4 f4_add(f4 a, f4 b) { F4_LANES(a.v[k] + b.v[k]); }
static inline f4 f4_sub(f4 a, f4 b) { F4_LANES(a.v[k] - b.v[k]); }
static inline f4 f4_mul(f4 a, f4 b) { F4_LANES(a.v[k] * b.v[k]); }
static inline f4 f4_min(f4 a, f4 b) { F4_LANES(a.v[k] < b.v[k] ? a.v[k] : b.v[k]); }
static inline f4 f4_max(f4 a, f4 b) { F4_LANES(a.v[k] > b.v[k] ? a.v[k] : b.v[k]); }
#undef F4_LANES
static inline int f4_le(f4 a, f4 b)
{
    int m = 0;
    for (int k = 0; k < 4; k++)
        m |= (a.v[k] <= b.v[k]) << k;
    return m;
}
static inline void f4_to_int(f4 a, int32_t *out)
{
    for (int k = 0; k < 4; k++)
        out[k] = (int32_t)a.v[k];
}
static inline void bvh_prefetch(const void *p) { (void)p; }
#endif

/* ---------------------------------------------------------------- float copies, rounded outward */

/* The float next above f (f < +inf, not NaN). */
static inline float bvh_float_step_up(float f)
{
    if (f == 0)
        return 0x1p-149f; /* the smallest subnormal */
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    u = f > 0 ? u + 1 : u - 1; /* away from zero above 0, toward it below */
    memcpy(&f, &u, sizeof f);
    return f;
}

/* The largest float <= x, and the smallest float >= x (x not NaN): the
 * conversion rounds to nearest, one step fixes the wrong side. */
static inline float bvh_float_down(double x)
{
    float f = (float)x;
    return (double)f > x ? -bvh_float_step_up(-f) : f;
}

static inline float bvh_float_up(double x)
{
    float f = (float)x;
    return (double)f < x ? bvh_float_step_up(f) : f;
}

#endif
