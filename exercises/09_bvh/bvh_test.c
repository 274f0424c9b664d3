/* Known answers for sah.c, bvh.c and wide.c: the SAH of a split worked out
 * by hand, the float rounding that keeps every box outward, binary trees
 * whose every node is checked against its items, hand-made scenes whose
 * splits are derived below, the order and the counters of a traversal, the
 * shadow ray's early exit, and the exact agreement with the linear search
 * on random, degenerate, huge and tiny scenes.  Every test of a walk runs
 * on both trees: the lesson's binary one (bvh.c) and the 4-wide one made
 * fast (wide.c) must give the linear search's answers, bit for bit. */
#include <criterion/criterion.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "accel_check.h"
#include "09_bvh/bvh.h"
#include "testing.h"

#define EPS 1e-12

/* The two trees --bvh picks from, walked by every test below. */
static const accel_method *const TREES[] = {&bvh_binary_method, &bvh_wide_method};
#define NTREES 2

static bvh_params params(int max_leaf, int bins, double cost_traversal, double cost_intersect)
{
    return (bvh_params){.max_leaf = max_leaf, .bins = bins, .cost_traversal = cost_traversal,
                        .cost_intersect = cost_intersect};
}

/* ---------------------------------------------------------------- box items */

/* Items that are boxes: check_boxes_make (tests/support/accel_check.h). */

/* ---------------------------------------------------------------- the SAH */

Test(bvh, sah_cost_of_hand_made_splits)
{
    /* C_t 1, C_i 2, A 10: (A_L 4, 3 items) and (A_R 6, 1 item):
     *   1 + (4·3 + 6·1) / 10 · 2 = 1 + 1.8 · 2 = 4.6 */
    bvh_params p = params(4, 16, 1, 2);
    cr_assert_float_eq(bvh_sah_cost(&p, 10, 4, 3, 6, 1), 4.6, EPS);
    /* C_t 0.5, C_i 3, A 8: (2, 5) and (8, 2): 0.5 + (10 + 16) / 8 · 3 = 0.5 + 9.75 = 10.25 */
    p = params(4, 16, 0.5, 3);
    cr_assert_float_eq(bvh_sah_cost(&p, 8, 2, 5, 8, 2), 10.25, EPS);
    /* The areas are relative: A 1, A_L 0.25, A_R 0.5 with 4 and 2 items,
     * C_t 0.1, C_i 1: 0.1 + 1 + 1 = 2.1 */
    p = params(4, 16, 0.1, 1);
    cr_assert_float_eq(bvh_sah_cost(&p, 1, 0.25, 4, 0.5, 2), 2.1, EPS);
}

Test(bvh, sah_cost_of_a_side_without_items)
{
    /* An empty side costs nothing but the traversal: C_t 1, C_i 2, A 6,
     * all 4 items left in the whole area: 1 + 6·4/6 · 2 = 9, more than the
     * leaf's 4 · 2 = 8, so a split that separates nothing never pays. */
    bvh_params p = bvh_default_params();
    cr_assert_float_eq(bvh_sah_cost(&p, 6, 6, 4, 0, 0), 9, EPS);
    cr_assert_float_eq(bvh_sah_cost(&p, 6, 0, 0, 6, 4), 9, EPS);
    /* A side of no items but some area: A 10, (5, 0) and (5, 7): 1 + 35/10 · 2 = 8 */
    cr_assert_float_eq(bvh_sah_cost(&p, 10, 5, 0, 5, 7), 8, EPS);
    /* Nothing on either side: only C_t. */
    cr_assert_float_eq(bvh_sah_cost(&p, 10, 0, 0, 0, 0), 1, EPS);
}

Test(bvh, default_params_are_the_documented_ones)
{
    bvh_params d = bvh_default_params();
    cr_assert_eq(d.max_leaf, 4);
    cr_assert_eq(d.bins, 16);
    cr_assert_eq(d.cost_traversal, 1);
    cr_assert_eq(d.cost_intersect, 2);
    cr_assert_eq(d.layout, BVH_WIDE);
    cr_assert_str_eq(bvh_method.name, "bvh");
    cr_assert_str_eq(bvh_method.stage, "09_bvh");
    cr_assert_null(bvh_method.params);
    for (int k = 0; k < NTREES; k++) {
        cr_assert_str_eq(TREES[k]->stage, "09_bvh");
        cr_assert_null(TREES[k]->params);
    }
    cr_assert_str_eq(bvh_binary_method.name, "bvh-binary");
    cr_assert_str_eq(bvh_wide_method.name, "bvh-wide");
}

/* ---------------------------------------------------------------- float copies, rounded outward */

static void assert_bracket(double x, float down, float up)
{
    float d = bvh_float_down(x), u = bvh_float_up(x);
    cr_assert(d == down && signbit(d) == signbit(down), "down(%a) = %a, expected %a", x, (double)d, (double)down);
    cr_assert(u == up && signbit(u) == signbit(up), "up(%a) = %a, expected %a", x, (double)u, (double)up);
    cr_assert((double)d < x && x < (double)u, "%a not strictly inside [%a, %a]", x, (double)d, (double)u);
    cr_assert(nextafterf(d, INFINITY) == u, "down(%a) and up(%a) are not adjacent floats", x, x);
}

Test(bvh, float_down_and_up_bracket_doubles_that_are_not_floats)
{
    /* (float)0.1 = 0x1.99999ap-4 lies above 0.1, so down is the float before it. */
    assert_bracket(0.1, 0x1.999998p-4f, 0x1.99999ap-4f);
    /* (float)(1/3) = 0x1.555556p-2, above 1/3 */
    assert_bracket(1.0 / 3, 0x1.555554p-2f, 0x1.555556p-2f);
    /* Negative: the same magnitudes, mirrored. */
    assert_bracket(-0.1, -0x1.99999ap-4f, -0x1.999998p-4f);
    assert_bracket(-1.0 / 3, -0x1.555556p-2f, -0x1.555554p-2f);
    /* (float)1e30 = 0x1.93e594p+99, above 1e30 */
    assert_bracket(1e30, 0x1.93e592p+99f, 0x1.93e594p+99f);
    /* 2^24 + 1 and 1 + 2^-30 round down to 2^24 and 1 (a float has 24 bits). */
    assert_bracket(16777217.0, 0x1p24f, 0x1.000002p24f);
    assert_bracket(1 + 0x1p-30, 1.0f, 0x1.000002p0f);
    /* Subnormal floats: 1e-40 = 0x116c2.xx · 2^-149 rounds down to 0x116c2 · 2^-149. */
    assert_bracket(1e-40, 0x1.16c2p-133f, 0x1.16c3p-133f);
    /* 1.5 · 2^-149 rounds (to even) up to 2^-148: down steps back to 2^-149. */
    assert_bracket(0x1.8p-149, 0x1p-149f, 0x1p-148f);
    /* Below the smallest subnormal: 0 and 2^-149; negative: -2^-149 and -0. */
    assert_bracket(1e-50, 0.0f, 0x1p-149f);
    assert_bracket(-1e-50, -0x1p-149f, -0.0f);
    /* Beyond FLT_MAX: the conversion gives inf, down steps back to FLT_MAX. */
    assert_bracket(3.5e38, FLT_MAX, INFINITY);
    assert_bracket(-3.5e38, -INFINITY, -FLT_MAX);
}

Test(bvh, float_down_and_up_keep_exact_floats)
{
    const float exact[] = {1.0f, 0.5f, -2.0f, 0.0f, -0.0f, 0x1p-149f, -0x1p-149f, 0x1p-126f, FLT_MAX, -FLT_MAX,
                           16777216.0f, 0x1.99999ap-4f, INFINITY, -INFINITY};
    for (size_t i = 0; i < sizeof exact / sizeof exact[0]; i++) {
        float f = exact[i], d = bvh_float_down(f), u = bvh_float_up(f);
        cr_assert(d == f && u == f, "%a: down %a, up %a", (double)f, (double)d, (double)u);
        cr_assert(signbit(d) == signbit(f) && signbit(u) == signbit(f), "%a: sign lost", (double)f);
    }
}

Test(bvh, float_step_up_is_the_next_float)
{
    cr_assert_eq(bvh_float_step_up(1.0f), 1.0f + 0x1p-23f);
    cr_assert_eq(bvh_float_step_up(-1.0f), -0x1.fffffep-1f); /* toward zero: 1 - 2^-24 */
    cr_assert_eq(bvh_float_step_up(0.0f), 0x1p-149f);
    cr_assert_eq(bvh_float_step_up(-0.0f), 0x1p-149f);
    cr_assert_eq(bvh_float_step_up(-0x1p-149f), 0.0f);
    cr_assert_eq(bvh_float_step_up(0x1p-149f), 0x1p-148f);
    cr_assert_eq(bvh_float_step_up(0x1.fffffcp-127f), 0x1p-126f); /* the largest subnormal to the smallest normal */
    cr_assert_eq(bvh_float_step_up(FLT_MAX), INFINITY);
    cr_assert_eq(bvh_float_step_up(-INFINITY), -FLT_MAX);
    cr_assert_eq(bvh_float_step_up(-0x1p-126f), -0x1.fffffcp-127f);
}

Test(bvh, float_rounding_brackets_random_doubles_of_every_magnitude)
{
    /* x of every binary exponent from -160 to 130, both signs; the bracket is
     * the floats on either side (or x itself when x is a float). */
    rng g;
    rng_seed(&g, 9, 1);
    for (int k = 0; k < 200000; k++) {
        double x = ldexp(1 + rng_uniform(&g), (int)(rng_u32(&g) % 291) - 160);
        if (k % 2)
            x = -x;
        if (k % 7 == 0)
            x = (double)(float)x; /* an exact float now and then */
        float d = bvh_float_down(x), u = bvh_float_up(x);
        cr_assert((double)d <= x && x <= (double)u, "%a: [%a, %a]", x, (double)d, (double)u);
        if ((double)d == x || (double)u == x)
            cr_assert(d == u, "%a is a float, but down %a and up %a differ", x, (double)d, (double)u);
        else
            cr_assert(nextafterf(d, INFINITY) == u, "%a: %a and %a are not adjacent", x, (double)d, (double)u);
    }
}

/* ---------------------------------------------------------------- the binary tree, checked whole */

typedef struct { float lo[3], hi[3]; } fbox3;

static fbox3 fbox3_of_item(aabb b)
{
    return (fbox3){{bvh_float_down(b.lo.x), bvh_float_down(b.lo.y), bvh_float_down(b.lo.z)},
                   {bvh_float_up(b.hi.x), bvh_float_up(b.hi.y), bvh_float_up(b.hi.z)}};
}

static fbox3 fbox3_union(fbox3 a, fbox3 b)
{
    for (int k = 0; k < 3; k++) {
        a.lo[k] = b.lo[k] < a.lo[k] ? b.lo[k] : a.lo[k];
        a.hi[k] = b.hi[k] > a.hi[k] ? b.hi[k] : a.hi[k];
    }
    return a;
}

static bool node_holds(const bvh_binary_node *nd, aabb b)
{
    return nd->lo[0] <= b.lo.x && nd->lo[1] <= b.lo.y && nd->lo[2] <= b.lo.z && b.hi.x <= nd->hi[0] &&
           b.hi.y <= nd->hi[1] && b.hi.z <= nd->hi[2];
}

static aabb node_box(const bvh_binary_node *nd)
{
    return check_box3(nd->lo[0], nd->lo[1], nd->lo[2], nd->hi[0], nd->hi[1], nd->hi[2]);
}

typedef struct {
    const bvh_binary *t;
    const accel_items *items;
    int max_leaf;
    int *visits;  /* per node */
    int *covered; /* per slot of order[] */
    int leaves, depth;
} binary_walk;

/* Walks the subtree at `node`: every node reached once, every leaf's run of
 * order[] within bounds and at most max_leaf long, every item's box inside
 * its leaf's, every child's box inside its parent's, and every box exactly
 * the float box around its items (rounded outward, no wider).  Returns the
 * box it computed. */
static fbox3 walk_binary(binary_walk *w, int node, int depth)
{
    const bvh_binary *t = w->t;
    cr_assert(node >= 0 && node < t->nnodes, "node %d of %d", node, t->nnodes);
    cr_assert_eq(w->visits[node]++, 0, "node %d reached twice", node);
    const bvh_binary_node *nd = &t->nodes[node];
    fbox3 got = {{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}};
    if (nd->count >= 0) {
        w->leaves++;
        w->depth = depth > w->depth ? depth : w->depth;
        cr_assert(nd->first >= 0 && nd->first + nd->count <= t->n, "leaf %d: order[%d .. +%d] of %d", node, nd->first,
                  nd->count, t->n);
        if (t->n > 0)
            cr_assert(nd->count >= 1 && nd->count <= w->max_leaf, "leaf %d holds %d items (max %d)", node, nd->count,
                      w->max_leaf);
        for (int i = nd->first; i < nd->first + nd->count; i++) {
            w->covered[i]++;
            int id = t->order[i];
            cr_assert(id >= 0 && id < w->items->n, "order[%d] = %d", i, id);
            cr_assert(node_holds(nd, w->items->box[id]), "item %d is not inside leaf %d", id, node);
            got = fbox3_union(got, fbox3_of_item(w->items->box[id]));
        }
    } else {
        cr_assert_eq(nd->count, -1, "node %d: count %d", node, nd->count);
        int c = nd->first;
        cr_assert(c > node && c + 1 < t->nnodes, "node %d: children %d, %d of %d", node, c, c + 1, t->nnodes);
        fbox3 l = walk_binary(w, c, depth + 1), r = walk_binary(w, c + 1, depth + 1);
        cr_assert(node_holds(nd, node_box(&t->nodes[c])) && node_holds(nd, node_box(&t->nodes[c + 1])),
                  "a child of node %d sticks out of it", node);
        got = fbox3_union(l, r);
    }
    for (int k = 0; k < 3; k++)
        cr_assert(nd->lo[k] == got.lo[k] && nd->hi[k] == got.hi[k],
                  "node %d, axis %d: box [%a, %a], its items' [%a, %a]", node, k, (double)nd->lo[k],
                  (double)nd->hi[k], (double)got.lo[k], (double)got.hi[k]);
    return got;
}

/* Builds the binary tree and checks all of it; returns it for more checks. */
static bvh_binary check_binary(const accel_items *items, const bvh_params *p)
{
    bvh_binary t;
    cr_assert_eq(bvh_binary_build(items, p, &t), 0);
    cr_assert_eq(t.n, items->n);
    int n = items->n;
    binary_walk w = {&t, items, p->max_leaf, calloc((size_t)t.nnodes, sizeof(int)),
                     calloc((size_t)(n > 0 ? n : 1), sizeof(int)), 0, 0};
    int *seen = calloc((size_t)(n > 0 ? n : 1), sizeof(int));
    cr_assert(w.visits && w.covered && seen);
    walk_binary(&w, 0, 0);
    for (int i = 0; i < t.nnodes; i++)
        cr_assert_eq(w.visits[i], 1, "node %d is not in the tree", i);
    for (int i = 0; i < n; i++) {
        cr_assert_eq(w.covered[i], 1, "order[%d] is in %d leaves", i, w.covered[i]);
        seen[t.order[i]]++;
    }
    for (int i = 0; i < n; i++)
        cr_assert_eq(seen[i], 1, "item %d is referenced %d times", i, seen[i]);
    cr_assert_eq(t.nnodes, 2 * w.leaves - 1, "%d nodes for %d leaves", t.nnodes, w.leaves);
    cr_assert_eq(t.depth, w.depth, "depth %d, deepest leaf %d", t.depth, w.depth);
    cr_assert_leq(t.depth, BVH_MAX_DEPTH);
    free(w.visits);
    free(w.covered);
    free(seen);
    return t;
}

/* The 4-wide tree of wide.c, for bvh_wide_check. */
static void *build(const accel_items *items, const bvh_params *p, accel_info *info)
{
    memset(info, 0, sizeof *info);
    void *b = bvh_wide_method.build(items, p, info);
    cr_assert_not_null(b);
    return b;
}

static const int SIZES[] = {1, 2, 5, 100, 2000};
static const int LEAVES[] = {1, 4, 15};
static const int BINS[] = {2, 16, 64};

Test(bvh, binary_tree_is_sound_on_random_scenes)
{
    for (size_t s = 0; s < sizeof SIZES / sizeof SIZES[0]; s++) {
        check_scene cs;
        int n = SIZES[s];
        const accel_items *items = check_scene_random(&cs, 100 + s, n / 2, n - n / 2, 2);
        cr_assert_eq(items->n, n);
        for (size_t l = 0; l < sizeof LEAVES / sizeof LEAVES[0]; l++)
            for (size_t b = 0; b < sizeof BINS / sizeof BINS[0]; b++) {
                bvh_params p = params(LEAVES[l], BINS[b], 1, 2);
                bvh_binary t = check_binary(items, &p);
                /* The 4-wide tree: its leaves are the binary tree's, one of its
                 * levels spans one to three binary levels. */
                accel_info info;
                void *bv = build(items, &p, &info);
                long leaves = (t.nnodes + 1) / 2;
                cr_assert_eq(info.leaves, leaves, "n %d: %ld leaves, binary %ld", n, info.leaves, leaves);
                cr_assert_eq(info.refs, n);
                cr_assert_eq(info.empty, 0);
                int binary_depth = t.depth > 0 ? t.depth : 1; /* a lone leaf still sits under a node */
                cr_assert(info.depth <= binary_depth && 3 * info.depth >= t.depth, "n %d: depth %d, binary %d", n,
                          info.depth, t.depth);
                cr_assert_gt(info.nodes, info.leaves);
                cr_assert_gt(info.cost, 0);
                bvh_wide_method.destroy(bv);
                /* The binary tree as bvh.c walks it: sah.c's, figures and all. */
                memset(&info, 0, sizeof info);
                bv = bvh_binary_method.build(items, &p, &info);
                cr_assert_not_null(bv);
                cr_assert(info.nodes == t.nnodes && info.leaves == leaves && info.depth == t.depth &&
                              info.refs == n && info.empty == 0,
                          "n %d: %ld nodes, %ld leaves, depth %d", n, info.nodes, info.leaves, info.depth);
                cr_assert_gt(info.cost, 0);
                bvh_binary_method.destroy(bv);
                bvh_binary_free(&t);
                cr_assert_null(t.nodes);
            }
        check_scene_free(&cs);
    }
}

Test(bvh, check_finds_nothing_wrong_in_built_trees)
{
    for (size_t s = 0; s < sizeof SIZES / sizeof SIZES[0]; s++) {
        check_scene cs;
        const accel_items *items = check_scene_random(&cs, 200 + s, SIZES[s] / 2, SIZES[s] - SIZES[s] / 2, 2);
        for (size_t l = 0; l < sizeof LEAVES / sizeof LEAVES[0]; l++)
            for (size_t b = 0; b < sizeof BINS / sizeof BINS[0]; b++) {
                bvh_params p = params(LEAVES[l], BINS[b], 1, 2);
                accel_info info;
                void *bv = build(items, &p, &info);
                cr_assert_eq(bvh_wide_check(bv, items), 0, "n %d, leaf %d, bins %d", SIZES[s], LEAVES[l], BINS[b]);
                bvh_wide_method.destroy(bv);
            }
        check_scene_free(&cs);
    }
}

Test(bvh, check_counts_what_is_wrong)
{
    /* A sound tree checked against items it was not built for. */
    check_scene cs;
    const accel_items *items = check_scene_random(&cs, 7, 50, 50, 2);
    accel_info info;
    void *bv = build(items, NULL, &info);
    cr_assert_eq(bvh_wide_check(bv, items), 0);
    /* Every box moved 100 to the right: none is inside its leaf any more. */
    cr_assert_eq(items->n, 100);
    aabb moved[100];
    for (int i = 0; i < 100; i++)
        moved[i] = (aabb){v3_add(items->box[i].lo, v3(100, 0, 0)), v3_add(items->box[i].hi, v3(100, 0, 0))};
    accel_items shifted = *items;
    shifted.box = moved;
    cr_assert_geq(bvh_wide_check(bv, &shifted), 100);
    /* One item fewer than the tree holds. */
    accel_items fewer = *items;
    fewer.n = 99;
    cr_assert_gt(bvh_wide_check(bv, &fewer), 0);
    bvh_wide_method.destroy(bv);
    check_scene_free(&cs);
}

/* ---------------------------------------------------------------- splits the SAH must choose */

/* Cluster A: four unit boxes shifted 0.05 apart along x, [0, 1.15] in all;
 * cluster B: two at x = 50 and 50.05.  Interleaved, A = {0, 2, 3, 5} and
 * B = {1, 4}, so halving the items as they lie would mix them.
 *   A's box [0,1.15]×[0,1]²: SA 2 (1.15 + 1 + 1.15) = 6.6; its best split,
 *   {0,1} | {2,3}, two boxes of 1.05 × 1 × 1 (SA 6.2 each):
 *     1 + 2 (6.2·2 + 6.2·2) / 6.6 = 8.515 > 8 = 4 · 2, the leaf: A is a leaf.
 *   B's box SA 6.2; {1} | {4}: 1 + 2 (6 + 6) / 6.2 = 4.87 > 4: a leaf.
 *   The root (6 items > max leaf 4 must split), [0,51.05]×[0,1]², SA 206.2:
 *     A | B: 1 + 2 (6.6·4 + 6.2·2) / 206.2 = 1 + 77.6 / 206.2 = 1.3763,
 *   every other split leaves a side across the gap (SA ≈ 206) with ≥ 2 items. */
static const accel_items *two_clusters(check_boxes *bs)
{
    const aabb solids[] = {check_box3(0, 0, 0, 1, 1, 1),       check_box3(50, 0, 0, 51, 1, 1),       check_box3(0.05, 0, 0, 1.05, 1, 1),
                           check_box3(0.1, 0, 0, 1.1, 1, 1),    check_box3(50.05, 0, 0, 51.05, 1, 1), check_box3(0.15, 0, 0, 1.15, 1, 1)};
    return check_boxes_make(bs, solids, 6, true);
}

static void assert_leaf_items(const bvh_binary *t, int node, const int *expect, int n)
{
    const bvh_binary_node *nd = &t->nodes[node];
    cr_assert_eq(nd->count, n, "node %d holds %d items, expected %d", node, nd->count, n);
    for (int k = 0; k < n; k++) {
        bool found = false;
        for (int i = nd->first; i < nd->first + nd->count; i++)
            found = found || t->order[i] == expect[k];
        cr_assert(found, "item %d is not in node %d", expect[k], node);
    }
}

Test(bvh, sah_separates_two_clusters_and_keeps_each_a_leaf)
{
    check_boxes bs;
    const accel_items *items = two_clusters(&bs);
    bvh_params p = bvh_default_params();
    bvh_binary t = check_binary(items, &p);
    cr_assert_eq(t.nnodes, 3);
    cr_assert_eq(t.depth, 1);
    cr_assert_eq(t.nodes[0].count, -1);
    cr_assert_eq(t.nodes[0].first, 1);
    assert_leaf_items(&t, 1, (int[]){0, 2, 3, 5}, 4); /* the lower side first */
    assert_leaf_items(&t, 2, (int[]){1, 4}, 2);
    /* The boxes: the padded ones rounded outward, within a float ulp of 50. */
    cr_assert_float_eq(t.nodes[1].hi[0], 1.15, 1e-5);
    cr_assert_float_eq(t.nodes[2].lo[0], 50, 1e-5);
    bvh_binary_free(&t);

    /* The 4-wide tree: one node of two leaves; its SAH is the root's split
     * cost, (206.2 · 1 + 6.6 · 4 · 2 + 6.2 · 2 · 2) / 206.2 = 1.37633. */
    accel_info info;
    void *bv = build(items, &p, &info);
    cr_assert_eq(info.nodes, 3);
    cr_assert_eq(info.leaves, 2);
    cr_assert_eq(info.empty, 0);
    cr_assert_eq(info.refs, 6);
    cr_assert_eq(info.depth, 1);
    cr_assert_float_eq(info.cost, 1 + 77.6 / 206.2, 1e-6);
    cr_assert_eq(bvh_wide_check(bv, items), 0);
    bvh_wide_method.destroy(bv);
    /* The binary tree: the same node and leaves, the same SAH. */
    memset(&info, 0, sizeof info);
    bv = bvh_binary_method.build(items, &p, &info);
    cr_assert(info.nodes == 3 && info.leaves == 2 && info.refs == 6 && info.depth == 1);
    cr_assert_float_eq(info.cost, 1 + 77.6 / 206.2, 1e-6);
    bvh_binary_method.destroy(bv);
}

Test(bvh, cheaper_traversal_splits_the_clusters_down_to_single_items)
{
    /* C_t 0.1: A's split costs 0.1 + 7.515 = 7.615 < 8, then each pair
     * 0.1 + 2 (6 + 6) / 6.2 = 3.97 < 4; B's pair the same.  The root still
     * splits A | B (0.1 + 0.376).  Six leaves of one item, 11 nodes; A is
     * cut {0,1} | {2,3} (7.615, against 0.1 + 2 (6 + 6.4·3) / 6.6 = 7.74 for
     * {0} | {1,2,3}), so the deepest leaves are at depth 3. */
    check_boxes bs;
    const accel_items *items = two_clusters(&bs);
    bvh_params p = params(4, 16, 0.1, 2);
    bvh_binary t = check_binary(items, &p);
    cr_assert_eq(t.nnodes, 11);
    cr_assert_eq(t.depth, 3);
    const bvh_binary_node *a = &t.nodes[t.nodes[0].first], *b = &t.nodes[t.nodes[0].first + 1];
    cr_assert(a->count == -1 && b->count == -1);
    cr_assert_float_eq(a->hi[0], 1.15, 1e-5);
    cr_assert_float_eq(b->lo[0], 50, 1e-5);
    /* A's children hold two items each. */
    cr_assert_eq(t.nodes[a->first].count, -1);
    cr_assert_eq(t.nodes[a->first + 1].count, -1);
    assert_leaf_items(&t, t.nodes[a->first].first, (int[]){0}, 1);
    assert_leaf_items(&t, t.nodes[a->first].first + 1, (int[]){2}, 1);
    bvh_binary_free(&t);

    /* The same with max leaf 1 and the default costs: every item its own leaf. */
    p = params(1, 16, 1, 2);
    t = check_binary(items, &p);
    cr_assert_eq(t.nnodes, 11);
    bvh_binary_free(&t);
}

Test(bvh, a_split_is_chosen_by_area_not_by_count)
{
    /* A row of 7 unit cubes [i, i+1], i = 0 .. 6, and one more at x = 100;
     * max leaf 4.  Root [0,101]×[0,1]², SA 406.
     *   7 | 1:  1 + 2 (30·7 + 6·1) / 406 = 2.06   (row SA 2 (7 + 1 + 7) = 30)
     *   4 | 4:  1 + 2 (18·4 + 390·4) / 406 = 9.04 (the median: [4,101] SA 390)
     * so the lone cube is cut off, whatever its item number. */
    aabb solids[8];
    solids[0] = check_box3(100, 0, 0, 101, 1, 1);
    for (int i = 0; i < 7; i++)
        solids[i + 1] = check_box3(i, 0, 0, i + 1, 1, 1);
    check_boxes bs;
    const accel_items *items = check_boxes_make(&bs, solids, 8, true);
    bvh_params p = bvh_default_params();
    bvh_binary t = check_binary(items, &p);
    const bvh_binary_node *right = &t.nodes[t.nodes[0].first + 1];
    assert_leaf_items(&t, t.nodes[0].first + 1, (int[]){0}, 1);
    cr_assert_eq(right->count, 1);
    bvh_binary_free(&t);
}

/* ---------------------------------------------------------------- agreement with brute force */

static const bvh_params *variants(int k)
{
    static bvh_params v[6];
    v[0] = bvh_default_params();
    v[1] = params(1, 2, 1, 2);      /* one item a leaf, the coarsest binning */
    v[2] = params(15, 64, 1, 2);    /* the largest leaves, the finest binning */
    v[3] = params(4, 16, 1, 0.01);  /* items nearly free: leaves as large as allowed */
    v[4] = params(4, 16, 1, 1000);  /* nodes nearly free: split down to single items */
    v[5] = params(7, 5, 0.3, 1.5);
    return &v[k];
}
#define NVARIANTS 6

static void agree(const accel_items *items, uint64_t seed, int nrays, bool expect_hits)
{
    for (int tree = 0; tree < NTREES; tree++) {
        for (int k = 0; k < NVARIANTS; k++) {
            accel_method m = *TREES[tree];
            m.params = variants(k);
            int hits = check_against_brute(&m, items, seed + (uint64_t)k, nrays);
            if (expect_hits)
                cr_assert_gt(hits, 0, "%s, variant %d: no ray hit", m.name, k);
        }
        /* params NULL: the defaults */
        int hits = check_against_brute(TREES[tree], items, seed, nrays);
        if (expect_hits)
            cr_assert_gt(hits, 0);
    }
    /* and the one --accel bvh builds, picking by --bvh */
    for (int layout = BVH_BINARY; layout <= BVH_WIDE; layout++) {
        bvh_params p = bvh_default_params();
        p.layout = layout;
        accel_method m = bvh_method;
        m.params = &p;
        check_against_brute(&m, items, seed, nrays / 4);
    }
}

Test(bvh, agrees_with_brute_force_on_random_scenes)
{
    const int sizes[] = {1, 10, 500};
    for (uint64_t seed = 1; seed <= 3; seed++)
        for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; s++) {
            check_scene cs;
            const accel_items *items = check_scene_random(&cs, seed * 10 + s, sizes[s] / 2, sizes[s] - sizes[s] / 2, 2);
            agree(items, seed * 100 + s * 10, 1500, true);
            check_scene_free(&cs);
        }
}

Test(bvh, agrees_with_brute_force_on_a_large_dense_scene)
{
    check_scene cs;
    const accel_items *items = check_scene_random(&cs, 4, 1500, 1500, 1);
    for (int tree = 0; tree < NTREES; tree++)
        for (int k = 0; k < 3; k++) {
            accel_method m = *TREES[tree];
            m.params = variants(k);
            cr_assert_gt(check_against_brute(&m, items, 40 + (uint64_t)k, 600), 100);
        }
    check_scene_free(&cs);
}

Test(bvh, no_items_build_and_never_hit)
{
    check_scene cs;
    check_scene_init(&cs);
    const accel_items *items = check_scene_items(&cs);
    cr_assert_eq(items->n, 0);
    bvh_params p = bvh_default_params();
    bvh_binary t = check_binary(items, &p);
    cr_assert_eq(t.nnodes, 1);
    cr_assert_eq(t.nodes[0].count, 0);
    cr_assert_eq(t.depth, 0);
    bvh_binary_free(&t);

    for (int k = 0; k < NTREES; k++) {
        const accel_method *m = TREES[k];
        accel_info info;
        memset(&info, 0, sizeof info);
        void *bv = m->build(items, NULL, &info);
        cr_assert_not_null(bv);
        cr_assert_eq(info.refs, 0);
        cr_assert_eq(info.leaves, 1);
        cr_assert_eq(info.empty, 1);
        if (m == &bvh_wide_method)
            cr_assert_eq(bvh_wide_check(bv, items), 0);
        stats st;
        memset(&st, 0, sizeof st);
        accel_hit ah;
        accel_hit_init(&ah, INFINITY);
        cr_assert_not(m->nearest(bv, items, make_ray(v3(0, 0, 0), v3(1, 0, 0)), 0, INFINITY, &ah, &st));
        cr_assert_eq(ah.item, -1);
        cr_assert_not(m->any(bv, items, make_ray(v3(0, 0, 0), v3(1, 0, 0)), 0, INFINITY, &st));
        cr_assert_not(m->any(bv, items, make_ray(v3(0, 0, 0), v3(0, -0.0, 1)), -1, INFINITY, &st));
        cr_assert_eq(st.c[ST_ISECT_TESTS], 0);
        m->destroy(bv);
    }
    agree(items, 51, 100, false);
    check_scene_free(&cs);
}

/* One ray through both structures: the same answer, bit for bit. */
static bool agree_ray(const accel *fast, const accel *slow, ray r, double t_min, double t_max, const char *what, int k)
{
    stats st;
    memset(&st, 0, sizeof st);
    hit hf, hs;
    memset(&hf, 0, sizeof hf);
    memset(&hs, 0, sizeof hs);
    bool f = accel_nearest(fast, r, t_min, t_max, &hf, &st);
    bool s = accel_nearest(slow, r, t_min, t_max, &hs, &st);
    const char *tree = fast->method.name;
    cr_assert_eq(f, s, "%s, %s, ray %d (o %a %a %a, d %a %a %a, t %a .. %a): hit %d, brute force %d", tree, what, k,
                 r.o.x, r.o.y, r.o.z, r.d.x, r.d.y, r.d.z, t_min, t_max, f, s);
    if (s)
        cr_assert(hf.prim == hs.prim && hf.t == hs.t, "%s, %s, ray %d: prim %d t %.17g, brute force %d %.17g", tree,
                  what, k, hf.prim, hf.t, hs.prim, hs.t);
    cr_assert_eq(accel_any(fast, r, t_min, t_max, &st), s, "%s, %s, ray %d (o %a %a %a, d %a %a %a): any-hit", tree,
                 what, k, r.o.x, r.o.y, r.o.z, r.d.x, r.d.y, r.d.z);
    return s;
}

/* ---------------------------------------------------------------- degenerate scenes */

Test(bvh, coincident_items_are_halved_and_every_tie_is_seen)
{
    /* 2000 copies of one sphere: no plane separates their centroids, so
     * every node is halved as it lies until it fits a leaf.  A node at depth
     * d holds floor or ceil of 2000 / 2^d items.  Max leaf 4: at d = 8 they
     * hold 7 or 8, at d = 9 3 or 4: all 512 leaves at depth 9, 1023 nodes.
     * Max leaf 15: at d = 7 the 128 nodes hold 15 (48 of them, leaves) or
     * 16 (80, halved once more): 48 + 160 leaves, 415 nodes, depth 8.
     * Max leaf 1: at d = 10, 48 of 1024 hold 1 and 976 hold 2: 2000 leaves,
     * 3999 nodes, depth 11. */
    check_scene cs;
    check_scene_init(&cs);
    for (int i = 0; i < 2000; i++)
        check_scene_add_sphere(&cs, v3(0.5, -0.25, 1), 0.75);
    const accel_items *items = check_scene_items(&cs);
    const struct { int max_leaf, depth, nnodes; } expect[] = {{4, 9, 1023}, {15, 8, 415}, {1, 11, 3999}};
    for (size_t i = 0; i < 3; i++) {
        bvh_params p = params(expect[i].max_leaf, 16, 1, 2);
        bvh_binary t = check_binary(items, &p);
        cr_assert_eq(t.depth, expect[i].depth, "max leaf %d: depth %d", expect[i].max_leaf, t.depth);
        cr_assert_eq(t.nnodes, expect[i].nnodes, "max leaf %d: %d nodes", expect[i].max_leaf, t.nnodes);
        bvh_binary_free(&t);
    }

    /* Every copy is hit at the same t: none can be pruned (only a box
     * entered strictly beyond the best hit is), and the lowest item wins. */
    for (int k = 0; k < NTREES; k++) {
        accel a;
        cr_assert_eq(accel_build(TREES[k], items, &a), 0);
        if (TREES[k] == &bvh_wide_method)
            cr_assert_eq(bvh_wide_check(a.structure, items), 0);
        stats st;
        memset(&st, 0, sizeof st);
        hit h;
        cr_assert(accel_nearest(&a, make_ray(v3(0.5, -0.25, -5), v3(0, 0, 1)), 1e-9, INFINITY, &h, &st));
        cr_assert_eq(h.prim, 0);
        cr_assert_float_eq(h.t, 5.25, EPS);
        cr_assert_eq(st.c[ST_ISECT_TESTS], 2000, "%s", TREES[k]->name);
        /* The shadow ray stops at the first. */
        memset(&st, 0, sizeof st);
        cr_assert(accel_any(&a, make_ray(v3(0.5, -0.25, -5), v3(0, 0, 1)), 1e-9, INFINITY, &st));
        cr_assert_eq(st.c[ST_ISECT_TESTS], 1, "%s", TREES[k]->name);
        accel_free(&a);
        accel_method m = *TREES[k];
        m.params = variants(1);
        cr_assert_gt(check_against_brute(&m, items, 61, 150), 0);
    }
    check_scene_free(&cs);
}

Test(bvh, nested_spheres_with_one_centre_agree_with_brute_force)
{
    /* 200 spheres about one centre, radii 0.01 .. 2: the boxes nest. */
    check_scene cs;
    check_scene_init(&cs);
    for (int i = 0; i < 200; i++)
        check_scene_add_sphere(&cs, v3(1, 2, 3), 0.01 * (i + 1));
    const accel_items *items = check_scene_items(&cs);
    bvh_params p = bvh_default_params();
    bvh_binary t = check_binary(items, &p);
    bvh_binary_free(&t);
    agree(items, 71, 800, true);
    check_scene_free(&cs);
}

Test(bvh, items_along_one_axis_agree_with_brute_force)
{
    /* Spheres centred on the x axis: only x separates centroids.  Then
     * triangles in the plane z = 0: boxes as thin as the padding. */
    check_scene cs;
    check_scene_init(&cs);
    rng g;
    rng_seed(&g, 81, 1);
    for (int i = 0; i < 400; i++)
        check_scene_add_sphere(&cs, v3(check_uniform(&g, -5, 5), 0, 0), check_uniform(&g, 0.01, 0.2));
    const accel_items *items = check_scene_items(&cs);
    bvh_params p = bvh_default_params();
    bvh_binary t = check_binary(items, &p);
    bvh_binary_free(&t);
    agree(items, 81, 1000, true);
    check_scene_free(&cs);

    check_scene_init(&cs);
    for (int i = 0; i < 400; i++) {
        vec3 c = v3(check_uniform(&g, -3, 3), check_uniform(&g, -3, 3), 0);
        vec3 a = v3_add(c, v3(check_uniform(&g, -.3, .3), check_uniform(&g, -.3, .3), 0));
        vec3 b = v3_add(c, v3(check_uniform(&g, -.3, .3), check_uniform(&g, -.3, .3), 0));
        check_scene_add_triangle(&cs, c, a, b);
    }
    items = check_scene_items(&cs);
    t = check_binary(items, &p);
    bvh_binary_free(&t);
    agree(items, 82, 1000, true);
    check_scene_free(&cs);
}

/* Unpadded boxes at x = 4^-i (zero width in x, [0,1] in y and z), i = 0 ..
 * 74.  With two bins only x separates centroids and its one plane cuts off
 * the item of largest x, so the SAH peels one item a level; at depth
 * BVH_SAH_DEPTH = 64 the 11 left (64 .. 74) are halved: 11, 6, 3, 2, 1,
 * the deepest leaf at 64 + 4 = 68. */
static const accel_items *peeling(check_boxes *bs)
{
    aabb solids[75];
    for (int i = 0; i < 75; i++) {
        double x = ldexp(1, -2 * i);
        solids[i] = check_box3(x, 0, 0, x, 1, 1);
    }
    return check_boxes_make(bs, solids, 75, false);
}

Test(bvh, deep_pathological_tree_falls_back_to_halving)
{
    check_boxes bs;
    const accel_items *items = peeling(&bs);
    bvh_params p = params(1, 2, 1, 2);
    bvh_binary t = check_binary(items, &p);
    cr_assert_eq(t.nnodes, 149);
    cr_assert_eq(t.depth, BVH_SAH_DEPTH + 4);
    /* Above depth 64 every right child is the leaf of item d. */
    int node = 0;
    for (int d = 0; d < BVH_SAH_DEPTH; d++) {
        cr_assert_eq(t.nodes[node].count, -1, "depth %d", d);
        const bvh_binary_node *right = &t.nodes[t.nodes[node].first + 1];
        cr_assert(right->count == 1 && t.order[right->first] == d, "depth %d: the right child is not item %d", d, d);
        node = t.nodes[node].first;
    }
    cr_assert_eq(t.nodes[node].count, -1);
    bvh_binary_free(&t);

    for (int tree = 0; tree < NTREES; tree++) {
        accel_method m = *TREES[tree];
        m.params = &p;
        accel a;
        cr_assert_eq(accel_build(&m, items, &a), 0);
        if (TREES[tree] == &bvh_wide_method)
            cr_assert_eq(bvh_wide_check(a.structure, items), 0);
        stats st;
        memset(&st, 0, sizeof st);
        hit h;
        /* From x = 2 along -x: item 0 (x = 1) at t = 1. */
        cr_assert(accel_nearest(&a, make_ray(v3(2, 0.5, 0.5), v3(-1, 0, 0)), 0, INFINITY, &h, &st));
        cr_assert(h.prim == 0 && h.t == 1, "prim %d at %a", h.prim, h.t);
        /* From x = -1 along +x: t = 1 + 4^-i rounds to exactly 1 for i >= 27
         * (4^-27 = 2^-54 is below half an ulp of 1, 2^-53; 4^-26 = 2^-52 is one
         * ulp), so items 27 .. 74 tie at t = 1,
         * the deepest leaves among them: the lowest, 27, wins. */
        cr_assert(accel_nearest(&a, make_ray(v3(-1, 0.5, 0.5), v3(1, 0, 0)), 0, INFINITY, &h, &st));
        cr_assert(h.prim == 27 && h.t == 1, "prim %d at %a", h.prim, h.t);
        accel_free(&a);
        cr_assert_gt(check_against_brute(&m, items, 91, 2000), 100);
    }
}

Test(bvh, rays_in_the_faces_of_boxes_hit_them)
{
    /* Unpadded boxes A = [0,1]³ (item 0) and B = [2,3]×[0,1]² (item 1): their
     * planes are the nodes' planes.  A ray lying in a face (its direction
     * component 0 or -0) gives (plane - o) · inf = 0 · inf = NaN in the slab
     * test, which must count as inside: the box is closed. */
    const aabb solids[] = {check_box3(0, 0, 0, 1, 1, 1), check_box3(2, 0, 0, 3, 1, 1)};
    check_boxes bs;
    const accel_items *items = check_boxes_make(&bs, solids, 2, false);
    for (int tree = 0; tree < NTREES; tree++) {
        accel fast, slow;
        cr_assert_eq(accel_build(TREES[tree], items, &fast), 0);
        cr_assert_eq(accel_build(&accel_none, items, &slow), 0);
        const struct { vec3 o, d; int prim; double t; } rays[] = {
            {{-1, 0, 0.5}, {1, 0, 0}, 0, 1},         /* in the face y = 0 */
            {{-1, 0, 0.5}, {1, -0.0, 0}, 0, 1},      /* the same with d.y = -0 */
            {{-1, 1, 0.5}, {1, -0.0, 0}, 0, 1},      /* in the face y = 1 */
            {{5, 1, 1}, {-1, -0.0, -0.0}, 1, 2},     /* along the edge y = z = 1, from the right */
            {{5, 0, 0}, {-1, 0, 0}, 1, 2},           /* along the edge y = z = 0 */
            {{0.5, 0.5, -3}, {-0.0, -0.0, 1}, 0, 3}, /* along z */
            {{1, 0.5, -3}, {0, -0.0, 2}, 0, 1.5},    /* in A's face x = 1 */
            {{2, 0.5, 5}, {-0.0, 0, -1}, 1, 4},      /* in B's face x = 2 */
            {{3, 1, 5}, {-0.0, -0.0, -0.5}, 1, 8},   /* along B's edge x = 3, y = 1 */
        };
        for (int k = 0; k < (int)(sizeof rays / sizeof rays[0]); k++) {
            ray r = {rays[k].o, rays[k].d, 0};
            cr_assert(agree_ray(&fast, &slow, r, 1e-9, INFINITY, "face", k), "ray %d misses", k);
            hit h;
            stats st;
            memset(&st, 0, sizeof st);
            cr_assert(accel_nearest(&fast, r, 1e-9, INFINITY, &h, &st));
            cr_assert(h.prim == rays[k].prim && h.t == rays[k].t, "ray %d: prim %d at %.17g", k, h.prim, h.t);
        }
        /* Just outside a face, parallel to it: no hit. */
        ray above = make_ray(v3(-1, 1 + 0x1p-52, 0.5), v3(1, 0, 0));
        ray below = make_ray(v3(-1, -0x1p-60, 0.5), v3(1, -0.0, 0));
        cr_assert_not(agree_ray(&fast, &slow, above, 1e-9, INFINITY, "out", 0));
        cr_assert_not(agree_ray(&fast, &slow, below, 1e-9, INFINITY, "out", 1));
        accel_free(&fast);
        accel_free(&slow);
    }
}

/* The sign of zero and exactly-zero components, on a random scene: each
 * random ray is also cast with every component in turn set to +0 and -0. */
Test(bvh, zero_and_negative_zero_directions_agree_with_brute_force)
{
    check_scene cs;
    const accel_items *items = check_scene_random(&cs, 13, 300, 300, 2);
    for (int tree = 0; tree < NTREES; tree++) {
        accel fast, slow;
        cr_assert_eq(accel_build(TREES[tree], items, &fast), 0);
        cr_assert_eq(accel_build(&accel_none, items, &slow), 0);
        rng g;
        rng_seed(&g, 13, 2);
        int hits = 0;
        for (int k = 0; k < 400; k++) {
            vec3 o = check_point(&g, 2.5), d = check_point(&g, 1);
            for (int z = 0; z < 7; z++) {
                vec3 e = d;
                double zero = z % 2 ? -0.0 : 0.0;
                switch (z / 2) {
                case 0: e.x = zero; break;
                case 1: e.y = zero; break;
                case 2: e.x = zero; e.y = zero; break;
                default: break; /* z = 6: the ray as drawn */
                }
                hits += agree_ray(&fast, &slow, (ray){o, e, 0}, 1e-9, INFINITY, "zero", k * 7 + z);
            }
            /* Along the axes, both signs of zero in the other components. */
            vec3 axis[] = {{d.x, -0.0, 0.0}, {-0.0, d.y, -0.0}, {0.0, -0.0, d.z}};
            for (int a = 0; a < 3; a++)
                hits += agree_ray(&fast, &slow, (ray){o, axis[a], 0}, 1e-9, INFINITY, "axis", k * 3 + a);
        }
        cr_assert_gt(hits, 100);
        accel_free(&fast);
        accel_free(&slow);
    }
    check_scene_free(&cs);
}

/* ---------------------------------------------------------------- scenes and rays beyond the float test */

/* check_scene_random's scene (spheres and triangles in [-2,2]³), every
 * coordinate and radius multiplied by `scale`. */
static const accel_items *scaled_scene(check_scene *cs, uint64_t seed, int nspheres, int ntris, double scale)
{
    check_scene_init(cs);
    rng g;
    rng_seed(&g, seed, 54);
    for (int i = 0; i < nspheres; i++) {
        vec3 c = check_point(&g, 2);
        check_scene_add_sphere(cs, v3_scale(c, scale), check_uniform(&g, 0.01, 0.3) * scale);
    }
    for (int i = 0; i < ntris; i++) {
        vec3 c = check_point(&g, 2);
        double size = check_uniform(&g, 0.01, 0.3);
        vec3 a = v3_add(c, v3_scale(check_point(&g, 1), size));
        vec3 b = v3_add(c, v3_scale(check_point(&g, 1), size));
        vec3 d = v3_add(c, v3_scale(check_point(&g, 1), size));
        check_scene_add_triangle(cs, v3_scale(a, scale), v3_scale(b, scale), v3_scale(d, scale));
    }
    return check_scene_items(cs);
}

Test(bvh, huge_scenes_take_the_double_test_and_agree_with_brute_force)
{
    /* 2^62 is beyond FLOAT_LIMIT (2^60): every ray takes the exact test;
     * 1e100 is beyond float altogether (boxes round to ±FLT_MAX and ±inf,
     * centroids to inf: the build halves, the answers stay right). */
    const double scales[] = {0x1p62, 1e30, 1e100};
    for (int s = 0; s < 3; s++) {
        check_scene cs;
        const accel_items *items = scaled_scene(&cs, 17 + (uint64_t)s, 150, 150, scales[s]);
        bvh_params p = bvh_default_params();
        bvh_binary t = check_binary(items, &p);
        bvh_binary_free(&t);
        accel_info info;
        void *bv = build(items, NULL, &info);
        cr_assert_eq(bvh_wide_check(bv, items), 0);
        bvh_wide_method.destroy(bv);
        for (int k = 0; k < 3 * NTREES; k++) {
            accel_method m = *TREES[k / 3];
            m.params = variants(k % 3);
            cr_assert_gt(check_against_brute(&m, items, 170 + 10 * (uint64_t)s + (uint64_t)(k % 3), 1000), 0,
                         "%s, scale %g", m.name, scales[s]);
        }
        check_scene_free(&cs);
    }
}

Test(bvh, rays_beyond_the_float_test_agree_with_brute_force)
{
    /* An ordinary scene; rays that ray4_setup sends to the double test:
     * direction components below 2^-60 or above 2^60, and t_min < 0.  Each
     * is aimed at a point of the scene. */
    check_scene cs;
    const accel_items *items = check_scene_random(&cs, 19, 300, 300, 2);
    for (int tree = 0; tree < NTREES; tree++) {
        accel fast, slow;
        cr_assert_eq(accel_build(TREES[tree], items, &fast), 0);
        cr_assert_eq(accel_build(&accel_none, items, &slow), 0);
        rng g;
        rng_seed(&g, 19, 3);
        int hits[4] = {0};
        for (int k = 0; k < 600; k++) {
            vec3 p = check_point(&g, 2), d = check_point(&g, 1);
            /* Directions scaled below 2^-60 and above 2^60 (t scales inversely). */
            hits[0] += agree_ray(&fast, &slow, (ray){v3_sub(p, d), v3_scale(d, 0x1p-70), 0}, 0, INFINITY, "tiny d", k);
            hits[1] += agree_ray(&fast, &slow, (ray){v3_sub(p, d), v3_scale(d, 0x1p70), 0}, 0, INFINITY, "huge d", k);
            /* Scaled beyond float altogether: 1/d overflows float (2^140), or is
             * below its normal numbers (2^-140). */
            hits[0] += agree_ray(&fast, &slow, (ray){v3_sub(p, d), v3_scale(d, 0x1p-140), 0}, 0, INFINITY, "d 2^-140", k);
            hits[1] += agree_ray(&fast, &slow, (ray){v3_sub(p, d), v3_scale(d, 0x1p140), 0}, 0, INFINITY, "d 2^140", k);
            /* One component tiny, the others ordinary. */
            vec3 e = d;
            e.y = 1e-30 * (k % 2 ? 1 : -1);
            hits[2] += agree_ray(&fast, &slow, (ray){v3_sub(p, e), e, 0}, 1e-9, INFINITY, "tiny d.y", k);
            /* t_min < 0: hits behind the origin count too. */
            hits[3] += agree_ray(&fast, &slow, (ray){p, d, 0}, -3, 0.5, "t_min < 0", k);
        }
        for (int i = 0; i < 4; i++)
            cr_assert_gt(hits[i], 10, "kind %d: %d hits", i, hits[i]);
        accel_free(&fast);
        accel_free(&slow);
    }
    check_scene_free(&cs);
}

Test(bvh, origins_beyond_the_float_test_agree_with_brute_force)
{
    /* A scene 2^58 across (within FLOAT_LIMIT = 2^60: the float test for
     * rays from inside it), seen from 2^62 away (the double test).  The
     * scene is that large so that the sphere's quadratic still hits where
     * its box says from so far: from a unit scene 2^62 away, b² - ac is
     * all rounding, and its "hits" lie outside the items' own boxes. */
    check_scene cs;
    const accel_items *items = scaled_scene(&cs, 29, 300, 300, 0x1p58);
    for (int tree = 0; tree < NTREES; tree++) {
        accel fast, slow;
        cr_assert_eq(accel_build(TREES[tree], items, &fast), 0);
        cr_assert_eq(accel_build(&accel_none, items, &slow), 0);
        rng g;
        rng_seed(&g, 29, 3);
        int hits = 0;
        for (int k = 0; k < 1000; k++) {
            vec3 p = v3_scale(check_point(&g, 2), 0x1p58), d = check_point(&g, 1);
            vec3 far = v3_sub(p, v3_scale(d, 0x1p62 / sqrt(v3_length2(d))));
            hits += agree_ray(&fast, &slow, (ray){far, d, 0}, 1e-9, INFINITY, "far origin", k);
        }
        cr_assert_gt(hits, 100);
        cr_assert_gt(check_against_brute(TREES[tree], items, 29, 1000), 100);
        accel_free(&fast);
        accel_free(&slow);
    }
    check_scene_free(&cs);
}

Test(bvh, tiny_scenes_agree_with_brute_force)
{
    /* The float test on a scene 2^-100 across (float boxes still normal
     * numbers, distances near the bottom of float's range when the
     * direction is long); t_min 0, as check_against_brute's 1e-9 would be
     * beyond every hit. */
    const double scales[] = {0x1p-100, 0x1p-120};
    const double lengths[] = {1, 0x1p20, 0x1p50};
    for (int s = 0; s < 2; s++) {
        check_scene cs;
        const accel_items *items = scaled_scene(&cs, 23 + (uint64_t)s, 200, 200, scales[s]);
        for (int tree = 0; tree < NTREES; tree++) {
            accel fast, slow;
            cr_assert_eq(accel_build(TREES[tree], items, &fast), 0);
            cr_assert_eq(accel_build(&accel_none, items, &slow), 0);
            rng g;
            rng_seed(&g, 23, 4);
            int hits = 0;
            for (int k = 0; k < 1500; k++) {
                vec3 o = v3_scale(check_point(&g, 3), scales[s]), p = v3_scale(check_point(&g, 2), scales[s]);
                vec3 d = v3_sub(p, o);
                double len = lengths[k % 3] / sqrt(v3_length2(d));
                hits += agree_ray(&fast, &slow, (ray){o, v3_scale(d, len), 0}, 0, INFINITY, "tiny", k);
            }
            cr_assert_gt(hits, 100, "scale %a: %d hits", scales[s], hits);
            accel_free(&fast);
            accel_free(&slow);
        }
        check_scene_free(&cs);
    }
}

/* ---------------------------------------------------------------- rays that graze, rays that tie */

static void set_comp(vec3 *v, int axis, double x)
{
    if (axis == 0) v->x = x;
    else if (axis == 1) v->y = x;
    else v->z = x;
}

/* A ray that enters box b through its face (a1, side s1) within eps of the
 * edge that face shares with face (a2, side s2), and leaves through the
 * latter: it is inside b for a stretch of about eps / |d_a2| in t, the
 * kind of hit only the padding and the float test's margin keep. */
static ray grazing_ray(rng *g, aabb b, double t0)
{
    int a1 = (int)(rng_u32(g) % 3), a2 = (a1 + 1 + (int)(rng_u32(g) % 2)) % 3, a3 = 3 - a1 - a2;
    bool s1 = rng_u32(g) % 2, s2 = rng_u32(g) % 2;
    double size = v3_axis(b.hi, a2) - v3_axis(b.lo, a2);
    double eps = size * ldexp(1, -10 - (int)(rng_u32(g) % 30));
    vec3 p = v3(0, 0, 0), d = v3(0, 0, 0);
    set_comp(&p, a1, v3_axis(s1 ? b.hi : b.lo, a1));
    set_comp(&p, a2, s2 ? v3_axis(b.hi, a2) - eps : v3_axis(b.lo, a2) + eps);
    set_comp(&p, a3, check_uniform(g, v3_axis(b.lo, a3), v3_axis(b.hi, a3)));
    double th = check_uniform(g, 0.05, 1.5), len = ldexp(1, (int)(rng_u32(g) % 21) - 10);
    set_comp(&d, a1, (s1 ? -1 : 1) * cos(th) * len);
    set_comp(&d, a2, (s2 ? 1 : -1) * sin(th) * len);
    return (ray){v3_sub(p, v3_scale(d, t0)), d, 0};
}

Test(bvh, grazing_rays_keep_their_hits)
{
    /* Eight random boxes, padded (accel_pad) and rounded outward to float:
     * the rays below pass within 2^-10 .. 2^-40 of a box's size from an
     * edge, so their stretch inside the float box is often less than the
     * slab test's rounding, which T_MARGIN must cover.  In front of the
     * origin (the float test), and behind it with t_min < 0 (the double
     * test). */
    rng g;
    rng_seed(&g, 33, 1);
    int hits = 0;
    for (int scene = 0; scene < 50; scene++) {
        aabb solids[8];
        for (int i = 0; i < 8; i++) {
            vec3 lo = check_point(&g, 4);
            solids[i] = (aabb){lo, v3_add(lo, v3(check_uniform(&g, 0.1, 2), check_uniform(&g, 0.1, 2),
                                                 check_uniform(&g, 0.1, 2)))};
        }
        check_boxes bs;
        const accel_items *items = check_boxes_make(&bs, solids, 8, true);
        bvh_params p = params(1, 16, 1, 2);
        for (int tree = 0; tree < NTREES; tree++) {
            accel_method m = *TREES[tree];
            m.params = &p;
            accel fast, slow;
            cr_assert_eq(accel_build(&m, items, &fast), 0);
            cr_assert_eq(accel_build(&accel_none, items, &slow), 0);
            for (int k = 0; k < 200; k++) {
                double t0 = check_uniform(&g, 0.1, 10);
                ray r = grazing_ray(&g, solids[rng_u32(&g) % 8], t0 / sqrt(1 + k % 5));
                hits += agree_ray(&fast, &slow, r, 1e-9, INFINITY, "grazing", scene * 1000 + k);
                /* The same line, the box now behind the origin. */
                ray back = {v3_add(r.o, v3_scale(r.d, 3 * t0)), r.d, 0};
                hits += agree_ray(&fast, &slow, back, -4 * t0, INFINITY, "grazing behind", scene * 1000 + k);
            }
            accel_free(&fast);
            accel_free(&slow);
        }
    }
    cr_assert_gt(hits, 10000);
}

Test(bvh, ties_on_shared_faces_go_to_the_lower_item)
{
    /* A 4 x 4 x 4 block of unit cubes sharing faces, numbered in a shuffled
     * order, one a leaf.  A ray from inside a cube leaves it (the hollow
     * box's exit) exactly where it enters the next (that box's entry): the
     * same plane, the same arithmetic, the same t.  The lower number wins,
     * so a neighbour's leaf entered at that t must not be pruned, though
     * the float test may compute its entry a little beyond the hit. */
    aabb solids[64];
    int perm[64];
    for (int i = 0; i < 64; i++)
        perm[i] = i;
    rng g;
    rng_seed(&g, 37, 1);
    for (int i = 63; i > 0; i--) {
        int j = (int)(rng_u32(&g) % (uint32_t)(i + 1)), x = perm[i];
        perm[i] = perm[j];
        perm[j] = x;
    }
    /* The side 1.1 is no float, so rounding the padded planes outward
     * leaves them little slack beyond the padding. */
    const double side = 1.1;
    for (int i = 0; i < 64; i++) {
        int c = perm[i];
        vec3 lo = v3(c % 4 * side, c / 4 % 4 * side, c / 16 * side);
        solids[i] = (aabb){lo, v3_add(lo, v3(side, side, side))};
    }
    check_boxes bs;
    const accel_items *items = check_boxes_make(&bs, solids, 64, true);
    accel fast, slow;
    for (int run = 0; run < 2 * NTREES; run++) {
        int leaf = run % 2 ? 4 : 1;
        bvh_params p = params(leaf, 16, 1, 2);
        accel_method m = *TREES[run / 2];
        m.params = &p;
        cr_assert_eq(accel_build(&m, items, &fast), 0);
        cr_assert_eq(accel_build(&accel_none, items, &slow), 0);
        int ties = 0;
        for (int k = 0; k < 3000; k++) {
            vec3 o = v3(check_uniform(&g, 0, 4.4), check_uniform(&g, 0, 4.4), check_uniform(&g, 0, 4.4));
            ray r = {o, check_direction(&g), 0};
            cr_assert(agree_ray(&fast, &slow, r, 1e-9, INFINITY, "tie", k));
            /* Count the ties the answer was decided by. */
            hit h;
            stats st;
            memset(&st, 0, sizeof st);
            accel_nearest(&slow, r, 1e-9, INFINITY, &h, &st);
            int inside = -1;
            for (int i = 0; i < 64 && inside < 0; i++)
                if (o.x > solids[i].lo.x && o.x < solids[i].hi.x && o.y > solids[i].lo.y && o.y < solids[i].hi.y &&
                    o.z > solids[i].lo.z && o.z < solids[i].hi.z)
                    inside = i;
            ties += inside >= 0 && h.prim != inside;
        }
        cr_assert_gt(ties, 500, "%s: only %d rays decided by a tie", m.name, ties);
        accel_free(&fast);
        accel_free(&slow);
    }
}

/* A scene 2^-107 across seen along a direction 2^41 long: every distance t
 * lies below float's smallest normal number (2^-126), where a product is
 * rounded to a multiple of 2^-149, an absolute error that T_MARGIN's
 * relative stretch does not cover.  The ray enters the box through its
 * x = lo face just below the edge it shares with y = hi and leaves through
 * y = hi: a chord of ~0.7 · 2^-149 in t.  The float test computes entry
 * 0x1.b9b5cp-131 and exit 0x1.b9b58p-131 (one step of 2^-149 less; times
 * T_MARGIN rounds back to the same), so the box is skipped while the linear
 * search hits at 0x1.b9b59fbp-131.  bvh.c's argument ("a hit lies at least
 * accel_pad inside its box, so the ray is inside for a stretch of t ...
 * far longer than 2^-149") assumes pad / |d| >> 2^-149, but accel_pad is
 * relative to the scene's size, which nothing bounds from below.  So a
 * scene whose largest coordinate is below FLOAT_TINY (2^-30) takes the
 * double test (bvh.c, within_limit).  This ray failed in the first
 * version of the float test; see the next test for the current one. */
Test(bvh, distances_below_float_normal_range_keep_their_hits)
{
    const aabb solids[] = {check_box3(0x1.48989aecp-108, 0x1.1953c655p-108, 0x1.879de84cp-108, 0x1.2f982a858p-107,
                                0x1.2a4e31748p-107, 0x1.41a6d8d3p-107)};
    check_boxes bs;
    const accel_items *items = check_boxes_make(&bs, solids, 1, true);
    for (int tree = 0; tree < NTREES; tree++) {
        accel fast, slow;
        cr_assert_eq(accel_build(TREES[tree], items, &fast), 0);
        cr_assert_eq(accel_build(&accel_none, items, &slow), 0);
        ray r = {v3(-0x1.ae6bb10ab3c66p-89, -0x1.8ce0e72d0c807p-91, 0x1.02bae67c8p-107),
                 v3(0x1.f2ea5ecd78bd9p+41, 0x1.cc0a4e333461ap+39, 0), 0};
        cr_assert(agree_ray(&fast, &slow, r, 0, INFINITY, "subnormal t", 0));
        accel_free(&fast);
        accel_free(&slow);
    }
}

/* The same hazard searched for as it was first found: boxes 2^-107
 * across, rays 2^41 long aimed through them from 2^-90 away (every t near
 * 2^-131, below float's normal range), against the linear search.  The
 * traversal's arithmetic has changed since the case above was found, and
 * with FLOAT_TINY switched off neither it nor this search loses a hit any
 * more (a loss needs entry and exit on different axes within one 2^-149
 * step of each other); both stay, so that a float test which does lose
 * such hits is caught. */
Test(bvh, tiny_scenes_seen_by_long_rays_keep_their_hits)
{
    rng g;
    rng_seed(&g, 131, 7);
    aabb solids[16];
    for (int i = 0; i < 16; i++) {
        double x = ldexp(1 + rng_uniform(&g), -108), y = ldexp(1 + rng_uniform(&g), -108),
               z = ldexp(1 + rng_uniform(&g), -108), e = ldexp(0.2 + rng_uniform(&g), -109);
        solids[i] = check_box3(x, y, z, x + e, y + e, z + e);
    }
    check_boxes bs;
    const accel_items *items = check_boxes_make(&bs, solids, 16, true);
    for (int tree = 0; tree < NTREES; tree++) {
        accel fast, slow;
        cr_assert_eq(accel_build(TREES[tree], items, &fast), 0);
        cr_assert_eq(accel_build(&accel_none, items, &slow), 0);
        int hits = 0;
        for (int k = 0; k < 100000; k++) {
            aabb b = solids[rng_u32(&g) % 16];
            /* a point of (or just beside) the box, and an origin 2^-90 before it */
            vec3 p = v3(b.lo.x + (b.hi.x - b.lo.x) * (1.2 * rng_uniform(&g) - 0.1),
                        b.lo.y + (b.hi.y - b.lo.y) * (1.2 * rng_uniform(&g) - 0.1),
                        b.lo.z + (b.hi.z - b.lo.z) * (1.2 * rng_uniform(&g) - 0.1));
            vec3 dir = v3_normalize(v3(rng_uniform(&g) - 0.5, rng_uniform(&g) - 0.5, rng_uniform(&g) - 0.5));
            if (k % 3 == 0)
                dir.z = 0; /* a zero component, as in the case above */
            ray r = {v3_sub(p, v3_scale(dir, 0x1p-90)), v3_scale(dir, 0x1p41), 0};
            hits += agree_ray(&fast, &slow, r, 0, INFINITY, "tiny scene", k);
        }
        cr_assert_gt(hits, 10000, "the rays were aimed at the boxes: %d hits", hits);
        accel_free(&fast);
        accel_free(&slow);
    }
}

/* ---------------------------------------------------------------- traversal order and counters */

/* 1000 spheres of radius 0.4 at x = 0 .. 999 on the x axis. */
static const accel_items *row(check_scene *cs)
{
    check_scene_init(cs);
    for (int i = 0; i < 1000; i++)
        check_scene_add_sphere(cs, v3(i, 0, 0), 0.4);
    return check_scene_items(cs);
}

Test(bvh, nearer_child_first_finds_the_hit_in_the_first_leaf)
{
    /* Along +x from x = -10: sphere 0 at t = 10 - 0.4 = 9.6.  The nearest
     * leaf is searched first (its items are spheres 0 .. k-1, k <= 4); every
     * other box begins at x >= 0.6, beyond the hit, and is pruned without a
     * visit: tests <= max leaf, steps = the nodes on the way down + the leaf.
     * Every node on the way has all its children on the ray: the binary
     * tree orders two at each, the wide one (mostly) sorts four. */
    check_scene cs;
    const accel_items *items = row(&cs);
    for (int tree = 0; tree < NTREES; tree++) {
        const char *name = TREES[tree]->name;
        accel a;
        cr_assert_eq(accel_build(TREES[tree], items, &a), 0);
        int depth = a.info.depth;
        cr_assert_geq(depth, 3, "1000 items in leaves of 4 make a deeper tree");
        stats st;
        memset(&st, 0, sizeof st);
        hit h;
        cr_assert(accel_nearest(&a, make_ray(v3(-10, 0, 0), v3(1, 0, 0)), 1e-9, INFINITY, &h, &st));
        cr_assert_eq(h.prim, 0);
        cr_assert_float_eq(h.t, 9.6, EPS);
        cr_assert_eq(st.c[ST_QUERIES], 1);
        cr_assert(st.c[ST_ISECT_TESTS] >= 1 && st.c[ST_ISECT_TESTS] <= 4, "%s: %llu tests", name,
                  (unsigned long long)st.c[ST_ISECT_TESTS]);
        cr_assert(st.c[ST_TRAVERSAL_STEPS] >= 2 && st.c[ST_TRAVERSAL_STEPS] <= (uint64_t)depth + 1,
                  "%s: %llu steps, depth %d", name, (unsigned long long)st.c[ST_TRAVERSAL_STEPS], depth);

        /* The other way, from x = 1010 with d.y = -0: sphere 999 at t = 10.6.
         * Searching children in their stored order would test all 1000. */
        memset(&st, 0, sizeof st);
        cr_assert(accel_nearest(&a, make_ray(v3(1010, 0, 0), v3(-1, -0.0, 0)), 1e-9, INFINITY, &h, &st));
        cr_assert_eq(h.prim, 999);
        cr_assert_float_eq(h.t, 10.6, EPS);
        cr_assert(st.c[ST_ISECT_TESTS] >= 1 && st.c[ST_ISECT_TESTS] <= 4, "%s: %llu tests", name,
                  (unsigned long long)st.c[ST_ISECT_TESTS]);
        cr_assert_leq(st.c[ST_TRAVERSAL_STEPS], (uint64_t)depth + 1, "%s", name);

        /* Starting inside sphere 500, along +x: out through its far side at
         * t = 0.4; sphere 501 begins at t = 0.6.  Only the leaf holding 500
         * is tested. */
        memset(&st, 0, sizeof st);
        cr_assert(accel_nearest(&a, make_ray(v3(500, 0, 0), v3(1, 0, 0)), 1e-9, INFINITY, &h, &st));
        cr_assert_eq(h.prim, 500);
        cr_assert_float_eq(h.t, 0.4, EPS);
        cr_assert_leq(st.c[ST_ISECT_TESTS], 4, "%s", name);

        /* Along +x, t_max 5: every box begins beyond it; at most the root
         * is opened (the binary walk tests its box first, the wide one
         * opens it to test its children's), and nothing tested.  Beside the
         * row: the same. */
        memset(&st, 0, sizeof st);
        cr_assert_not(accel_nearest(&a, make_ray(v3(-10, 0, 0), v3(1, 0, 0)), 1e-9, 5, &h, &st));
        cr_assert_not(accel_nearest(&a, make_ray(v3(-10, 3, 0), v3(1, 0, 0)), 1e-9, INFINITY, &h, &st));
        cr_assert_eq(st.c[ST_QUERIES], 2);
        cr_assert_leq(st.c[ST_TRAVERSAL_STEPS], 2, "%s", name);
        cr_assert_eq(st.c[ST_ISECT_TESTS], 0);
        accel_free(&a);
    }
    check_scene_free(&cs);
}

/* A square of 32 x 32 spheres of radius 0.4 at (i, j, 0), i, j = 0 .. 31:
 * the SAH cuts it alternately across x and across y, so a node's two
 * children (and the 4-wide node's four, two by two) lie side by side, and
 * a ray along a row or a column meets two of them at nearly every node. */
static const accel_items *square(check_scene *cs)
{
    check_scene_init(cs);
    for (int j = 0; j < 32; j++)
        for (int i = 0; i < 32; i++)
            check_scene_add_sphere(cs, v3(i, j, 0), 0.4);
    return check_scene_items(cs);
}

Test(bvh, nearer_child_first_prunes_the_farther_child_at_every_level)
{
    /* Along each row and each column, both ways, from 10 outside the
     * square: the first sphere is met at t = 9.6, and every box that holds
     * no sphere of the first column (row) the ray meets begins at t >= 10.6.
     * Opening the nearer child first at every node, the walk goes straight
     * down to the leaf of that sphere (at most 4 tests) and prunes all the
     * rest; opening the farther one first at any node searches the far
     * half first, finds a hit there and only then the near one: more leaves,
     * more tests, for nearly every ray. */
    check_scene cs;
    const accel_items *items = square(&cs);
    for (int tree = 0; tree < NTREES; tree++) {
        const char *name = TREES[tree]->name;
        accel a;
        cr_assert_eq(accel_build(TREES[tree], items, &a), 0);
        int depth = a.info.depth;
        stats total;
        memset(&total, 0, sizeof total);
        for (int k = 0; k < 4 * 32; k++) {
            int line = k % 32, way = k / 32; /* +x, -x, +y, -y */
            double from = way % 2 ? 41 : -10, dir = way % 2 ? -1 : 1;
            ray r = way < 2 ? make_ray(v3(from, line, 0), v3(dir, 0, 0)) : make_ray(v3(line, from, 0), v3(0, dir, 0));
            int first = way % 2 ? 31 : 0; /* the first sphere met: its column (row) */
            int expect = way < 2 ? line * 32 + first : first * 32 + line;
            stats st;
            memset(&st, 0, sizeof st);
            hit h;
            cr_assert(accel_nearest(&a, r, 1e-9, INFINITY, &h, &st), "%s, ray %d misses", name, k);
            cr_assert(h.prim == expect && fabs(h.t - 9.6) < EPS, "%s, ray %d: sphere %d at %g, expected %d at 9.6",
                      name, k, h.prim, h.t, expect);
            cr_assert_leq(st.c[ST_ISECT_TESTS], 4, "%s, ray %d (%s from %g): %llu tests, the first leaf holds the hit",
                          name, k, way < 2 ? "along x" : "along y", from, (unsigned long long)st.c[ST_ISECT_TESTS]);
            cr_assert_leq(st.c[ST_TRAVERSAL_STEPS], (uint64_t)depth + 1, "%s, ray %d: %llu steps, depth %d", name, k,
                          (unsigned long long)st.c[ST_TRAVERSAL_STEPS], depth);
            for (int c = 0; c < ST_COUNT; c++)
                total.c[c] += st.c[c];
        }
        /* About one leaf a ray, one node a level. */
        cr_assert_leq(total.c[ST_ISECT_TESTS], 4 * 128, "%s", name);
        accel_free(&a);
    }
    check_scene_free(&cs);
}

Test(bvh, diagonal_rays_along_the_row_test_few_items)
{
    /* Slightly tilted rays along the row, both ways, from a little outside:
     * the first sphere they meet is near the start, so few leaves are
     * searched before every remaining box begins beyond the hit. */
    check_scene cs;
    const accel_items *items = row(&cs);
    for (int tree = 0; tree < NTREES; tree++) {
        accel fast, slow;
        cr_assert_eq(accel_build(TREES[tree], items, &fast), 0);
        cr_assert_eq(accel_build(&accel_none, items, &slow), 0);
        stats st;
        memset(&st, 0, sizeof st);
        int n = 0;
        for (int k = 0; k < 50; k++) {
            double y = 0.3 * (k % 5) / 5, z = 0.3 * (k % 7) / 7;
            ray r = k % 2 ? make_ray(v3(-3, y, z), v3(1, 1e-4 * k, -1e-4 * k))
                          : make_ray(v3(1003, y, z), v3(-1, 0, 1e-4));
            cr_assert(agree_ray(&fast, &slow, r, 1e-9, INFINITY, "row", k));
            hit h;
            cr_assert(accel_nearest(&fast, r, 1e-9, INFINITY, &h, &st));
            n++;
        }
        cr_assert_eq(st.c[ST_QUERIES], (uint64_t)n);
        cr_assert_leq(st.c[ST_ISECT_TESTS], 10 * (uint64_t)n, "%llu tests for %d rays",
                      (unsigned long long)st.c[ST_ISECT_TESTS], n);
        accel_free(&fast);
        accel_free(&slow);
    }
}

Test(bvh, shadow_ray_stops_at_its_first_hit)
{
    /* 200 spheres of radius 10 centred at (0.01 i, 0, 0): the origin lies in
     * every one and every box.  Along +y each is left at y = sqrt(100 -
     * (0.01 i)^2), nearest for i = 199: t = sqrt(100 - 1.99^2).  No box can
     * be pruned (each is entered at t_min), so the nearest hit tests all 200;
     * the shadow ray's first test already hits. */
    check_scene cs;
    check_scene_init(&cs);
    for (int i = 0; i < 200; i++)
        check_scene_add_sphere(&cs, v3(0.01 * i, 0, 0), 10);
    const accel_items *items = check_scene_items(&cs);
    for (int tree = 0; tree < NTREES; tree++) {
        accel a;
        cr_assert_eq(accel_build(TREES[tree], items, &a), 0);
        ray r = make_ray(v3(0, 0, 0), v3(0, 1, 0));
        stats st;
        memset(&st, 0, sizeof st);
        hit h;
        cr_assert(accel_nearest(&a, r, 1e-9, INFINITY, &h, &st));
        cr_assert_eq(h.prim, 199);
        cr_assert_float_eq(h.t, sqrt(100 - 1.99 * 1.99), 1e-9);
        cr_assert_eq(st.c[ST_ISECT_TESTS], 200);

        memset(&st, 0, sizeof st);
        cr_assert(accel_any(&a, r, 1e-9, INFINITY, &st));
        cr_assert_eq(st.c[ST_ISECT_TESTS], 1, "%s", TREES[tree]->name);
        cr_assert_eq(st.c[ST_QUERIES], 1);
        cr_assert_geq(st.c[ST_TRAVERSAL_STEPS], 2); /* the root and a leaf at least */

        /* Ending at t = 5, before every exit (> 9.8): nothing is hit, and every
         * item had to be asked. */
        memset(&st, 0, sizeof st);
        cr_assert_not(accel_any(&a, r, 1e-9, 5, &st));
        cr_assert_eq(st.c[ST_ISECT_TESTS], 200);
        /* From far beside them: no box is met, nothing is tested. */
        memset(&st, 0, sizeof st);
        cr_assert_not(accel_any(&a, make_ray(v3(0, 50, 0), v3(1, 0, 0)), 1e-9, INFINITY, &st));
        cr_assert_eq(st.c[ST_ISECT_TESTS], 0);
        cr_assert_leq(st.c[ST_TRAVERSAL_STEPS], 1); /* the root opened (wide) or not even that (binary) */
        accel_free(&a);
    }
    check_scene_free(&cs);
}

Test(bvh, shadow_ray_ends_at_t_max)
{
    /* The row: along +x from x = -10 sphere 0 is met at t = 9.6. */
    check_scene cs;
    const accel_items *items = row(&cs);
    for (int tree = 0; tree < NTREES; tree++) {
        accel a;
        cr_assert_eq(accel_build(TREES[tree], items, &a), 0);
        stats st;
        memset(&st, 0, sizeof st);
        ray r = make_ray(v3(-10, 0, 0), v3(1, 0, 0));
        cr_assert_not(accel_any(&a, r, 1e-9, 9.5, &st));
        cr_assert(accel_any(&a, r, 1e-9, 9.7, &st));
        /* From the centre of sphere 3 along -x: out of it at x = 2.6 (t = 0.4),
         * into sphere 2 at x = 2.4 (t = 0.6); (0.45, 0.55) lies in the gap. */
        ray back = make_ray(v3(3, 0, 0), v3(-1, 0, 0));
        cr_assert(accel_any(&a, back, 1e-9, 0.5, &st));
        cr_assert_not(accel_any(&a, back, 0.45, 0.55, &st));
        cr_assert(accel_any(&a, back, 0.45, 0.65, &st));
        cr_assert_eq(st.c[ST_QUERIES], 5);
        accel_free(&a);
    }
    check_scene_free(&cs);
}

/* ---------------------------------------------------------------- options */

Test(bvh, options_write_the_defaults_and_their_ranges)
{
    cli_option table[8];
    bvh_params p;
    memset(&p, 0x55, sizeof p);
    int n = bvh_add_options(table, 1, &p);
    cr_assert_eq(n, 5);
    bvh_params d = bvh_default_params();
    cr_assert(p.layout == d.layout && p.max_leaf == d.max_leaf && p.bins == d.bins &&
              p.cost_traversal == d.cost_traversal && p.cost_intersect == d.cost_intersect);
    cr_assert_str_eq(table[1].name, "bvh");
    cr_assert_eq(table[1].type, OPT_CHOICE);
    cr_assert_eq(table[1].dest, &p.layout);
    cr_assert_str_eq(table[1].choices[BVH_BINARY], "binary");
    cr_assert_str_eq(table[1].choices[BVH_WIDE], "wide");
    cr_assert_null(table[1].choices[2]);
    cr_assert_str_eq(table[2].name, "bvh-leaf");
    cr_assert_eq(table[2].type, OPT_INT);
    cr_assert_eq(table[2].dest, &p.max_leaf);
    cr_assert(table[2].min == 1 && table[2].max == BVH_MAX_LEAF && BVH_MAX_LEAF == 15);
    cr_assert_str_eq(table[3].name, "bvh-bins");
    cr_assert_eq(table[3].type, OPT_INT);
    cr_assert_eq(table[3].dest, &p.bins);
    cr_assert(table[3].min == 2 && table[3].max == BVH_MAX_BINS && BVH_MAX_BINS == 64);
    cr_assert_str_eq(table[4].name, "bvh-ci");
    cr_assert_eq(table[4].type, OPT_DOUBLE);
    cr_assert_eq(table[4].dest, &p.cost_intersect);
    cr_assert(table[4].min > 0 && table[4].max >= 100);
}

Test(bvh, options_parse)
{
    cli_option table[5];
    bvh_params p;
    int n = bvh_add_options(table, 0, &p);
    char *argv[] = {"09_bvh", "--bvh-leaf", "15", "--bvh-bins=2", "--bvh-ci", "0.5", "--bvh", "binary", NULL};
    cli_program prog = {"09_bvh", "test", "scene.nff", 0};
    cli_common common;
    cli_parse(8, argv, &prog, table, n, &common);
    cr_assert_eq(p.max_leaf, 15);
    cr_assert_eq(p.bins, 2);
    cr_assert_eq(p.cost_intersect, 0.5);
    cr_assert_eq(p.cost_traversal, 1);
    cr_assert_eq(p.layout, BVH_BINARY);
}

Test(bvh, the_tree_bvh_picks_is_the_one_built)
{
    /* --bvh binary and wide build bvh.c's and wide.c's tree (their shapes
     * say which); params NULL, the default, is the wide one. */
    check_scene cs;
    const accel_items *items = check_scene_random(&cs, 5, 100, 100, 2);
    const char *shapes[] = {"of 2 children", "of 4 children"};
    for (int layout = BVH_BINARY; layout <= BVH_WIDE + 1; layout++) {
        bvh_params p = bvh_default_params();
        p.layout = layout > BVH_WIDE ? BVH_WIDE : layout;
        accel_method m = bvh_method;
        m.params = layout > BVH_WIDE ? NULL : &p;
        accel a;
        cr_assert_eq(accel_build(&m, items, &a), 0);
        cr_assert_not_null(strstr(a.info.shape, shapes[p.layout]), "--bvh %d: %s", layout, a.info.shape);
        accel solo;
        cr_assert_eq(accel_build(TREES[p.layout], items, &solo), 0);
        cr_assert(a.info.nodes == solo.info.nodes && a.info.leaves == solo.info.leaves &&
                  a.info.cost == solo.info.cost);
        accel_free(&solo);
        accel_free(&a);
    }
    check_scene_free(&cs);
}

Test(bvh, option_out_of_range_is_a_usage_error, .exit_code = 2)
{
    cli_option table[5];
    bvh_params p;
    int n = bvh_add_options(table, 0, &p);
    char *argv[] = {"09_bvh", "--bvh-leaf", "16", NULL};
    cli_program prog = {"09_bvh", "test", "scene.nff", 0};
    cli_common common;
    cli_parse(3, argv, &prog, table, n, &common);
}

Test(bvh, too_many_bins_is_a_usage_error, .exit_code = 2)
{
    cli_option table[5];
    bvh_params p;
    int n = bvh_add_options(table, 0, &p);
    char *argv[] = {"09_bvh", "--bvh-bins=65", NULL};
    cli_program prog = {"09_bvh", "test", "scene.nff", 0};
    cli_common common;
    cli_parse(2, argv, &prog, table, n, &common);
}
