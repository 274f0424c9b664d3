/* accel.h · the one interface every acceleration structure shares
 *
 * Plumbing, not a lesson: the structures themselves (uniform and
 * hierarchical grids in 08_grid, the BVH in 09_bvh, kd-tree and octree in
 * 10_kdtree) are lessons that fill in an accel_method.  Stages, tests and
 * rtbench swap them through this interface: build, closest hit, any hit,
 * statistics.
 *
 * Items.  A structure indexes `items`: n boxes and a test.  It never looks
 * at what an item is; stage 07's surfaces_items() makes the items of a scene
 * (every primitive that is not a CSG operand, in the order of the file).
 *
 *   accel_items.box[i]   a box that contains every point where item i can be
 *                        hit, already widened a little (accel_pad) so that
 *                        slab tests rounded either way never cut off a hit
 *   accel_items.test     item i's nearest hit in (t_min, t_max), into *ah
 *
 * The answer every structure must give.  accel_try() keeps the one hit the
 * linear search over all items keeps: the smallest t, and among hits at
 * exactly the same t the lowest item number.  A structure that visits each
 * item whose box the ray meets before best.t, and calls accel_try for it,
 * therefore returns exactly what brute force returns, bit for bit, so
 * images and counters do not depend on the structure.  Boxes are culled
 * only when they begin strictly beyond best->h.t (t_enter > best->h.t), so
 * ties are still seen.
 *
 *   accel_hit_init(ah, t_max)         no hit yet; the search's far end t_max
 *   accel_try(items, i, r, t_min, ah, st)
 *        tests item i; true when it became the best hit (ah->h.t shrinks)
 *   accel_try_any(items, i, r, t_min, t_max, st)
 *        true when item i is hit anywhere in (t_min, t_max)
 *
 * Triangles, optional (accel_items.tri; all zero: none).  Most items of a
 * big scene are triangles, and a structure may test those itself instead of
 * going through `test` and the dispatch on the primitive's kind behind it.
 * It runs the very same function on the very same corners, so the hit is
 * the same, bit for bit:
 *   tri.corners[i]   item i's three corners when item i is such a triangle,
 *                    else NULL (tri.corners itself NULL: no item is)
 *   tri.prim[i]      what item i's test writes to ah->h.prim
 *   tri.intersect    the test those items' `test` runs (stage 02's
 *                    triangle_intersect), with the contract that `test` for
 *                    item i is exactly: one ST_ISECT_TESTS, intersect on
 *                    corners[i], and on a hit h.t = t, h.prim = prim[i],
 *                    beta, gamma and pending set (describe does the rest)
 *   accel_try_triangle(items, i, corners, r, t_min, t_end, ah, st)
 *   accel_try_any_triangle(items, corners, r, t_min, t_max, st)
 *        accel_try and accel_try_any for such an item, corners = tri.corners[i]
 *        (or a copy of them); t_end = accel_t_end(ah), which the caller may
 *        keep until ah changes
 *   accel_t_end(ah)  where an item's test must stop looking: ah->h.t, or
 *                    just above it once there is a hit (the tie rule above)
 *
 * A method (accel_method) is what a lesson exports:
 *   build(items, params, info)   the structure, or NULL when out of memory;
 *                                fills the figures of *info it knows (nodes,
 *                                leaves, empty leaves, references, depth);
 *                                build_s is filled by accel_build
 *   nearest(structure, items, r, t_min, t_max, ah, st)
 *        after accel_hit_init(ah, t_max) by the caller: calls accel_try for
 *        the items the ray may hit; true when ah holds a hit
 *   any(structure, items, r, t_min, t_max, st)   for shadow rays: true at
 *        the first item hit in (t_min, t_max)
 *   destroy(structure)
 * Both searches add one to st->c[ST_TRAVERSAL_STEPS] for every node or cell
 * they visit (or the same sum once at the end); accel_try counts the tests
 * (through the item's own test), accel_try_triangle the same way.
 *
 * The stage side:
 *   accel_build(method, items, out)      builds, times it; 0, or 1 after a message
 *   accel_query(a)                       the built structure as a scene_query
 *   accel_free(a)
 *   accel_add_options(table, n, c), accel_apply_options(c, methods, n, prim_count, program, &m)
 *        --accel none|grid|hgrid|octree|bvh|kdtree|auto: picks one of the
 *        stage's methods; a structure taught in a later stage is refused by
 *        name and stage (exit 2); auto picks none below ACCEL_AUTO_MIN_ITEMS
 *        items and the stage's last method otherwise.
 *   accel_info_json(a, render_s, st, buf, n)
 *        the structure's figures as JSON members for --stats (Havran's
 *        comparison: tests and steps per ray, nodes, empty leaves, references,
 *        build and trace time)
 *
 * For the structures themselves:
 *   accel_alloc(bytes)   memory for big arrays (free() releases it): cache
 *                        line aligned, and in huge pages where the system
 *                        offers them (see below)
 *   accel_info_add_leaf(info, n, depth)   a tree's builder counts a leaf of
 *                        n items at `depth` into the figures (leaves, empty
 *                        leaves, references, deepest level)
 *   accel_info_tree_shape(info, max_depth, n_items)   info->shape of such a
 *                        tree: "L leaves (E empty), depth D of MAX, R refs per item"
 */
#ifndef RT_ACCEL_H
#define RT_ACCEL_H

#include <math.h>
#include <stdbool.h>
#include <stddef.h>

#include "cli.h"
#include "hit.h"
#include "query.h"
#include "stats.h"
#include "vec3.h"

typedef struct { vec3 lo, hi; } aabb;

/* The best hit so far.  h.t is always meaningful (the far end of the
 * search); h.prim and the rest are written by the item's test. */
typedef struct {
    hit h;
    int item;           /* -1: none yet */
    double beta, gamma; /* a triangle's barycentric coordinates, for `describe` */
    bool pending;       /* the item's test left the surface details to `describe` */
} accel_hit;

typedef bool (*accel_test_fn)(const void *ctx, int item, ray r, double t_min, double t_max, accel_hit *ah,
                              stats *st);
typedef void (*accel_describe_fn)(const void *ctx, ray r, accel_hit *ah);

typedef bool (*accel_triangle_fn)(vec3 a, vec3 b, vec3 c, ray r, double t_min, double t_max, double *t,
                                  double *beta, double *gamma);

typedef struct {
    const vec3 *const *corners; /* corners[i]: item i's 3 corners, or NULL; NULL: no triangles */
    const int *prim;            /* prim[i]: the h.prim of item i's hits */
    accel_triangle_fn intersect;
} accel_triangles;

typedef struct {
    int n;
    const aabb *box;         /* box[0 .. n-1] */
    accel_test_fn test;      /* writes ah->h (at least t and prim) and the fields above; counts its test */
    accel_describe_fn describe; /* fills the rest of ah->h when ah->pending (may be NULL) */
    const void *ctx;
    aabb bounds;             /* the union of every box */
    accel_triangles tri;     /* optional: the items that are plain triangles */
} accel_items;

/* Figures of one built structure (Havran, "Heuristic Ray Shooting
 * Algorithms", 2000, ch. 5: the numbers to compare structures by). */
typedef struct {
    double build_s;  /* wall-clock build time */
    long nodes;      /* cells of a grid (all levels), nodes of a tree (inner and leaves) */
    long leaves;     /* cells, or leaves */
    long empty;      /* cells or leaves with no item */
    long refs;       /* item references summed over cells or leaves */
    int depth;       /* deepest level (grid: levels of grids; tree: root = 0) */
    double cost;     /* the structure's own cost estimate (SAH), 0 when none */
    char shape[96];  /* e.g. "40 x 30 x 20 cells"; may be empty */
} accel_info;

static inline void accel_info_add_leaf(accel_info *info, long n, int depth)
{
    info->leaves++;
    info->empty += n == 0;
    info->refs += n;
    if (depth > info->depth)
        info->depth = depth;
}
void accel_info_tree_shape(accel_info *info, int max_depth, int n_items);

typedef struct accel_method {
    const char *name;  /* as --accel spells it */
    const char *stage; /* the stage that teaches it, e.g. "09_bvh" */
    void *(*build)(const accel_items *items, const void *params, accel_info *info);
    bool (*nearest)(const void *structure, const accel_items *items, ray r, double t_min, double t_max,
                    accel_hit *ah, stats *st);
    bool (*any)(const void *structure, const accel_items *items, ray r, double t_min, double t_max, stats *st);
    void (*destroy)(void *structure);
    const void *params; /* the lesson's own options, set by the stage */
} accel_method;

/* The linear search over every item: --accel none, and the reference every
 * structure is tested against. */
extern const accel_method accel_none;

typedef struct {
    accel_method method;
    const accel_items *items;
    void *structure;
    accel_info info;
} accel;

static inline void accel_hit_init(accel_hit *ah, double t_max)
{
    ah->h.t = t_max;
    ah->item = -1;
    ah->pending = false;
}

bool accel_try(const accel_items *items, int item, ray r, double t_min, accel_hit *ah, stats *st);
bool accel_try_any(const accel_items *items, int item, ray r, double t_min, double t_max, stats *st);
static inline double accel_t_end(const accel_hit *ah)
{
    /* Brute force keeps the first of equal hits, that is the lowest item.
     * With a hit in hand an equal t must still be seen (a lower item at the
     * same t wins), so the test's open interval ends just above ah->h.t. */
    return ah->item < 0 ? ah->h.t : nextafter(ah->h.t, INFINITY);
}

/* Inline: they run once per triangle a ray is tested against. */
static inline bool accel_try_triangle(const accel_items *items, int item, const vec3 *corners, ray r, double t_min,
                                      double t_end, accel_hit *ah, stats *st)
{
    double t, beta, gamma;
    st->c[ST_ISECT_TESTS]++;
    if (!items->tri.intersect(corners[0], corners[1], corners[2], r, t_min, t_end, &t, &beta, &gamma))
        return false;
    if (ah->item >= 0 && !(t < ah->h.t || (t == ah->h.t && item < ah->item)))
        return false;
    ah->h.t = t;
    ah->h.prim = items->tri.prim[item];
    ah->item = item;
    ah->beta = beta;
    ah->gamma = gamma;
    ah->pending = true;
    return true;
}

static inline bool accel_try_any_triangle(const accel_items *items, const vec3 *corners, ray r, double t_min,
                                          double t_max, stats *st)
{
    double t, beta, gamma;
    st->c[ST_ISECT_TESTS]++;
    return items->tri.intersect(corners[0], corners[1], corners[2], r, t_min, t_max, &t, &beta, &gamma);
}

/* Memory for a structure's big arrays, released by free(): aligned to a
 * cache line (64 bytes); a block of 2 MB or more is aligned to 2 MB and, on
 * Linux, advised to use transparent huge pages (madvise), as Embree does:
 * the kernel then maps it 2 MB at a time, so building touches far fewer
 * pages (a page fault costs microseconds) and tracing misses the TLB less. */
void *accel_alloc(size_t bytes);

/* Widens a box by a margin larger than any rounding of a slab test on it:
 * ACCEL_PAD times the largest coordinate magnitude of `scale` (pass the
 * scene's bounds). */
#define ACCEL_PAD 1e-9
aabb accel_pad(aabb b, aabb scale);
aabb aabb_union(aabb a, aabb b);
aabb aabb_empty(void);
bool aabb_is_empty(aabb b);
double aabb_area(aabb b); /* surface area; 0 for an empty box */
/* Where a ray meets a box (the slab test) is a lesson: 08_grid/slab.h. */

int accel_build(const accel_method *m, const accel_items *items, accel *out);
scene_query accel_query(const accel *a);
void accel_free(accel *a);
/* The query's two functions, for callers that hold an accel directly. */
bool accel_nearest(const void *a, ray r, double t_min, double t_max, hit *h, stats *st);
bool accel_any(const void *a, ray r, double t_min, double t_max, stats *st);

/* The --accel option. */
#define ACCEL_AUTO_MIN_ITEMS 4 /* measured: tools/accel-crossover, README */
typedef struct { int choice; } accel_cli;
int accel_add_options(cli_option *table, int n, accel_cli *c);
/* methods[0 .. n-1]: what the stage teaches (accel_none is always there).
 * Writes the chosen one to *out; returns 0, or 2 after a usage message. */
int accel_apply_options(const accel_cli *c, const accel_method *const *methods, int n, int item_count,
                        const char *program, const accel_method **out);
int accel_info_json(const accel *a, double trace_s, const stats *st, char *buf, size_t n);

/* What a stage offers --accel: its structures, in order (the last is what
 * auto picks), and their lessons' options.  Each structure's lesson has an
 * X_offer(o) that appends both (its parameters live in the lesson: one
 * program, one set of options); accel_offer_add is their common half. */
#define ACCEL_OFFER_MAX_METHODS 8
#define ACCEL_OFFER_MAX_OPTIONS 32
typedef struct {
    cli_option options[ACCEL_OFFER_MAX_OPTIONS];
    int noptions;
    accel_method methods[ACCEL_OFFER_MAX_METHODS];
    int nmethods;
} accel_offer;
/* Appends method m with its parameters. */
void accel_offer_add(accel_offer *o, const accel_method *m, const void *params);

#endif
