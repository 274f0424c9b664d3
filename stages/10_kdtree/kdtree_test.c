/* Known answers for kdtree.c: the SAH of a cut worked out by hand, trees
 * over hand-made boxes whose every cut is derived below, the regions of the
 * leaves against their items' boxes, the order in which a ray meets the
 * leaves, the tie rule at a split, and the exact agreement with the linear
 * search on random, flat, clustered and tiny scenes. */
#include <criterion/criterion.h>
#include <math.h>
#include <string.h>

#include "accel_check.h"
#include "10_kdtree/kdtree.h"
#include "testing.h"

#define EPS 1e-12

/* Wald & Havran's costs (K_T 15, K_I 20, λ 0.8), so that the hand-worked
 * trees below do not move when the defaults are retuned. */
static kdtree_params wald_havran(void)
{
    return (kdtree_params){.cost_traversal = 15, .cost_intersect = 20, .empty_bonus = 0.8, .max_depth = -1,
                           .min_items = 0};
}

/* ---------------------------------------------------------------- hand-made items */

/* Items that are boxes: check_boxes_make (accel_check.h), unpadded, so that
 * the cuts below lie exactly on their faces. */

static kdtree *build(const accel_items *items, const kdtree_params *p, accel_info *info)
{
    memset(info, 0, sizeof *info);
    kdtree *kd = kdtree_method.build(items, p, info);
    cr_assert_not_null(kd);
    return kd;
}

static void assert_leaf(const kdtree *kd, int node, const int *expect, int n)
{
    const kd_node *nd = &kd->nodes[node];
    cr_assert(kd_is_leaf(nd), "node %d is not a leaf", node);
    cr_assert_eq(kd_count(nd), n, "leaf %d: %d items, expected %d", node, kd_count(nd), n);
    for (int k = 0; k < n; k++)
        cr_assert_eq(kd->items[nd->u.first + (uint32_t)k], expect[k], "leaf %d, item %d", node, k);
}

static void assert_cut(const kdtree *kd, int node, int axis, double split)
{
    const kd_node *nd = &kd->nodes[node];
    cr_assert(!kd_is_leaf(nd), "node %d is a leaf", node);
    cr_assert_eq(kd_axis(nd), axis, "node %d cuts axis %d", node, kd_axis(nd));
    cr_assert_float_eq(nd->u.split, split, EPS, "node %d cuts at %.9g", node, nd->u.split);
}

/* ---------------------------------------------------------------- the SAH */

Test(kdtree, sah_cost_of_a_hand_made_cut)
{
    /* V = [0,2]×[0,1]×[0,1]: SA(V) = 2 (2·1 + 1·1 + 1·2) = 10.  Cut x = 0.5:
     * L = 0.5×1×1, SA 2 (0.5 + 1 + 0.5) = 4; R = 1.5×1×1, SA 2 (1.5 + 1 + 1.5) = 8.
     * K_T 1, K_I 2, λ 0.8:
     *   3 left, 5 right:  1 + 2 (0.4·3 + 0.8·5) = 1 + 2·5.2 = 11.4
     *   0 left, 5 right:  0.8 (1 + 2·0.8·5) = 0.8·9 = 7.2        (left empty: the bonus)
     *   3 left, 0 right:  0.8 (1 + 2·0.4·3) = 0.8·3.4 = 2.72
     * Cut y = 0.25: L = 2×0.25×1, SA 5.5; R = 2×0.75×1, SA 8.5;
     *   2 and 2:          1 + 2 (0.55·2 + 0.85·2) = 1 + 2·2.8 = 6.6 */
    kdtree_params p = {.cost_traversal = 1, .cost_intersect = 2, .empty_bonus = 0.8, .max_depth = -1};
    aabb v = check_box3(0, 0, 0, 2, 1, 1);
    cr_assert_float_eq(kdtree_sah_cost(v, 0, 0.5, 3, 5, &p), 11.4, EPS);
    cr_assert_float_eq(kdtree_sah_cost(v, 0, 0.5, 0, 5, &p), 7.2, EPS);
    cr_assert_float_eq(kdtree_sah_cost(v, 0, 0.5, 3, 0, &p), 2.72, EPS);
    cr_assert_float_eq(kdtree_sah_cost(v, 1, 0.25, 2, 2, &p), 6.6, EPS);
}

Test(kdtree, sah_cost_without_area_is_infinite)
{
    /* A segment has no surface: no ray can be said to meet it. */
    kdtree_params p = wald_havran();
    cr_assert(isinf(kdtree_sah_cost(check_box3(0, 0, 0, 1, 0, 0), 0, 0.5, 1, 1, &p)));
}

/* ---------------------------------------------------------------- tree shapes */

Test(kdtree, two_boxes_are_cut_apart_and_the_empty_gap_cut_off)
{
    /* A = [-2.5,-1.5]×[-.5,.5]², B = [1.5,2.5]×[-.5,.5]²; V = [-2.5,2.5]×[-.5,.5]²,
     * SA(V) = 2 (5 + 1 + 5) = 22; leaf cost 2 · 20 = 40.  The only cuts inside
     * V are x = -1.5 and x = 1.5, each 1 | 1:
     *   15 + 20 (6/22 + 18/22) = 36.82 < 40: cut at x = -1.5 (the first of the tie).
     * Left [-2.5,-1.5]: A fills it, no cut inside: leaf {A}.
     * Right [-1.5,2.5] (SA 18) holds B; leaf cost 20.  Cut x = 1.5, 0 | 1:
     *   0.8 (15 + 20 · 6/18) = 17.33 < 20: cut off the empty gap.
     * Nodes (depth first): 0 cut x=-1.5, 1 {A}, 2 cut x=1.5, 3 {}, 4 {B}.
     * The tree's SAH: 15·22/22 + 15·18/22 + 20·6/22 + 20·6/22 = 15 + 510/22. */
    const aabb b[] = {check_box3(-2.5, -.5, -.5, -1.5, .5, .5), check_box3(1.5, -.5, -.5, 2.5, .5, .5)};
    check_boxes bs;
    const accel_items *items = check_boxes_make(&bs, b, 2, false);
    kdtree_params p = wald_havran();
    accel_info info;
    kdtree *kd = build(items, &p, &info);
    cr_assert_eq(kd->nnodes, 5);
    assert_cut(kd, 0, 0, -1.5);
    assert_leaf(kd, 1, (int[]){0}, 1);
    cr_assert_eq(kd_above(&kd->nodes[0]), 2);
    assert_cut(kd, 2, 0, 1.5);
    assert_leaf(kd, 3, NULL, 0);
    cr_assert_eq(kd_above(&kd->nodes[2]), 4);
    assert_leaf(kd, 4, (int[]){1}, 1);
    cr_assert_eq(info.nodes, 5);
    cr_assert_eq(info.leaves, 3);
    cr_assert_eq(info.empty, 1);
    cr_assert_eq(info.refs, 2);
    cr_assert_eq(info.depth, 2);
    cr_assert_float_eq(info.cost, 15 + 510.0 / 22, 1e-9);
    kdtree_method.destroy(kd);
}

Test(kdtree, a_box_across_the_cut_goes_to_both_sides)
{
    /* A and B as above, and a floor C = [-2.5,2.5]×[-.5,-.4]×[-.5,.5] under
     * both.  Root, leaf cost 60:
     *   x = -1.5, 2 | 2:  15 + 20 (6/22·2 + 18/22·2) = 58.64  (x = 1.5 ties)
     *   y = -0.4, 3 | 2:  15 + 20 (11.2/22·3 + 20.8/22·2) = 83.4
     * so x = -1.5, C on both sides.  Left [-2.5,-1.5] {A, C}, leaf cost 40:
     *   y = -0.4, 2 | 1:  15 + 20 (2.4/6·2 + 5.6/6) = 49.7 > 40: leaf.
     * Right [-1.5,2.5] {B, C} (SA 18), leaf cost 40:
     *   x = 1.5, 1 | 2:   15 + 20 (14/18 + 6/18·2) = 43.9 > 40
     *   y = -0.4, 2 | 1:  15 + 20 (9/18·2 + 17/18) = 53.9 > 40: leaf.
     * (-0.4 is rounded up to a float, which moves these by 1e-7.) */
    const aabb b[] = {check_box3(-2.5, -.5, -.5, -1.5, .5, .5), check_box3(1.5, -.5, -.5, 2.5, .5, .5),
                      check_box3(-2.5, -.5, -.5, 2.5, -.4, .5)};
    check_boxes bs;
    const accel_items *items = check_boxes_make(&bs, b, 3, false);
    kdtree_params p = wald_havran();
    accel_info info;
    kdtree *kd = build(items, &p, &info);
    cr_assert_eq(kd->nnodes, 3);
    assert_cut(kd, 0, 0, -1.5);
    assert_leaf(kd, 1, (int[]){0, 2}, 2);
    assert_leaf(kd, 2, (int[]){1, 2}, 2);
    cr_assert_eq(info.leaves, 2);
    cr_assert_eq(info.empty, 0);
    cr_assert_eq(info.refs, 4);
    cr_assert_eq(info.depth, 1);
    kdtree_method.destroy(kd);
}

Test(kdtree, a_flat_box_in_the_plane_goes_to_one_side)
{
    /* A and B as above, and P flat in the plane x = -1.5 (A's right face).
     * The cut x = -1.5 sees P as planar: left, 2 | 1, costs
     * 15 + 20 (6/22·2 + 18/22) = 42.27; right, 1 | 2, costs 15 + 20 (6/22 +
     * 18/22·2) = 53.18; the leaf 60.  So P joins A on the left only. */
    const aabb b[] = {check_box3(-2.5, -.5, -.5, -1.5, .5, .5), check_box3(1.5, -.5, -.5, 2.5, .5, .5),
                      check_box3(-1.5, -.2, -.2, -1.5, .2, .2)};
    check_boxes bs;
    const accel_items *items = check_boxes_make(&bs, b, 3, false);
    kdtree_params p = wald_havran();
    accel_info info;
    kdtree *kd = build(items, &p, &info);
    assert_cut(kd, 0, 0, -1.5);
    assert_leaf(kd, 1, (int[]){0, 2}, 2);
    cr_assert_eq(info.refs, 3);
    kdtree_method.destroy(kd);
}

Test(kdtree, depth_limit_and_min_items_make_leaves)
{
    const aabb b[] = {check_box3(-2.5, -.5, -.5, -1.5, .5, .5), check_box3(1.5, -.5, -.5, 2.5, .5, .5)};
    check_boxes bs;
    const accel_items *items = check_boxes_make(&bs, b, 2, false);
    kdtree_params p = wald_havran();
    accel_info info;
    p.max_depth = 1; /* the gap is no longer cut off */
    kdtree *kd = build(items, &p, &info);
    cr_assert_eq(info.nodes, 3);
    cr_assert_eq(info.depth, 1);
    kdtree_method.destroy(kd);
    p.max_depth = -1;
    p.min_items = 2; /* the root is a leaf already */
    kd = build(items, &p, &info);
    cr_assert_eq(info.nodes, 1);
    assert_leaf(kd, 0, (int[]){0, 1}, 2);
    kdtree_method.destroy(kd);
}

Test(kdtree, depth_stays_within_havrans_limit)
{
    check_scene cs;
    const accel_items *items = check_scene_random(&cs, 5, 1500, 1500, 2.0);
    accel_info info;
    kdtree *kd = build(items, NULL, &info);
    cr_assert_leq(info.depth, (int)lround(8 + 1.3 * log2(items->n)));
    cr_assert_gt(info.depth, 5, "a tree over 3000 items %d deep", info.depth);
    cr_assert_eq(info.nodes, kd->nnodes);
    cr_assert_eq(info.refs, kd->nrefs);
    kdtree_method.destroy(kd);
    check_scene_free(&cs);
}

/* ---------------------------------------------------------------- leaf regions */

typedef struct {
    const kdtree *kd;
    const accel_items *items;
    int *seen;
} walk;

static bool touches(aabb a, aabb b)
{
    return a.lo.x <= b.hi.x && a.hi.x >= b.lo.x && a.lo.y <= b.hi.y && a.hi.y >= b.lo.y && a.lo.z <= b.hi.z &&
           a.hi.z >= b.lo.z;
}

static void set_comp(vec3 *v, int axis, double x)
{
    if (axis == 0) v->x = x;
    else if (axis == 1) v->y = x;
    else v->z = x;
}

static aabb set_axis(aabb b, int axis, bool hi, double x)
{
    set_comp(hi ? &b.hi : &b.lo, axis, x);
    return b;
}

/* Every reference lies in a leaf whose region its item's box touches. */
static void walk_regions(walk *w, int node, aabb region)
{
    const kd_node *nd = &w->kd->nodes[node];
    if (kd_is_leaf(nd)) {
        for (int k = 0; k < kd_count(nd); k++) {
            int item = w->kd->items[nd->u.first + (uint32_t)k];
            cr_assert(touches(w->items->box[item], region), "item %d listed in a leaf it does not touch", item);
            w->seen[item]++;
        }
        return;
    }
    int a = kd_axis(nd);
    double s = nd->u.split;
    cr_assert(s > v3_axis(region.lo, a) && s < v3_axis(region.hi, a), "node %d cuts outside its region", node);
    walk_regions(w, node + 1, set_axis(region, a, true, s));
    walk_regions(w, kd_above(nd), set_axis(region, a, false, s));
}

/* The leaf holding point p (false when p lies on a plane: either side). */
static bool leaf_at(const kdtree *kd, vec3 p, int *leaf)
{
    int node = 0;
    while (!kd_is_leaf(&kd->nodes[node])) {
        const kd_node *nd = &kd->nodes[node];
        double x = v3_axis(p, kd_axis(nd));
        if (x == nd->u.split)
            return false;
        node = x < nd->u.split ? node + 1 : kd_above(nd);
    }
    *leaf = node;
    return true;
}

Test(kdtree, leaves_hold_every_item_whose_box_reaches_in)
{
    check_scene cs;
    const accel_items *items = check_scene_random(&cs, 11, 300, 300, 2.0);
    accel_info info;
    kdtree *kd = build(items, NULL, &info);
    int seen[600] = {0};
    walk w = {kd, items, seen};
    walk_regions(&w, 0, kd->box);
    long refs = 0;
    for (int i = 0; i < items->n; i++) {
        cr_assert_gt(seen[i], 0, "item %d is in no leaf", i);
        refs += seen[i];
    }
    cr_assert_eq(refs, info.refs);
    cr_assert_gt(info.refs, items->n, "the long slivers straddle cuts");

    /* Points inside an item's box lie in leaves that list it. */
    rng g;
    rng_seed(&g, 11, 3);
    for (int i = 0; i < items->n; i++)
        for (int k = 0; k < 20; k++) {
            aabb b = items->box[i];
            vec3 p = v3(check_uniform(&g, b.lo.x, b.hi.x), check_uniform(&g, b.lo.y, b.hi.y),
                        check_uniform(&g, b.lo.z, b.hi.z));
            int leaf;
            if (!leaf_at(kd, p, &leaf))
                continue;
            const kd_node *nd = &kd->nodes[leaf];
            bool listed = false;
            for (int j = 0; j < kd_count(nd) && !listed; j++)
                listed = kd->items[nd->u.first + (uint32_t)j] == i;
            cr_assert(listed, "a point of item %d's box lies in leaf %d, which does not list it", i, leaf);
        }
    kdtree_method.destroy(kd);
    check_scene_free(&cs);
}

/* ---------------------------------------------------------------- traversal order */

static int trace_log(check_boxes *bs, const kdtree_params *p, ray r, int *log)
{
    accel a;
    accel_method m = kdtree_method;
    m.params = p;
    cr_assert_eq(accel_build(&m, &bs->items, &a), 0);
    stats st;
    memset(&st, 0, sizeof st);
    hit h;
    bs->nlog = 0;
    accel_nearest(&a, r, 1e-9, INFINITY, &h, &st);
    memcpy(log, bs->log, sizeof bs->log);
    accel_free(&a);
    return bs->nlog;
}

Test(kdtree, ray_meets_leaves_front_to_back)
{
    /* The two-box tree: leaves {A}, {}, {B} along x.  Nothing is hit, so
     * every leaf the ray crosses is visited, in the order it crosses them. */
    const aabb b[] = {check_box3(-2.5, -.5, -.5, -1.5, .5, .5), check_box3(1.5, -.5, -.5, 2.5, .5, .5)};
    check_boxes bs;
    check_boxes_make(&bs, b, 2, false);
    bs.hits = false; /* ghosts: the ray is asked about every box on its way */
    kdtree_params p = wald_havran();
    int log[64];
    cr_assert_eq(trace_log(&bs, &p, make_ray(v3(-5, 0, 0), v3(1, 0, 0)), log), 2);
    cr_assert(log[0] == 0 && log[1] == 1, "along +x: %d then %d", log[0], log[1]);
    cr_assert_eq(trace_log(&bs, &p, make_ray(v3(5, 0.1, 0.2), v3(-1, 0, 0)), log), 2);
    cr_assert(log[0] == 1 && log[1] == 0, "along -x: %d then %d", log[0], log[1]);
    /* Starting inside B's leaf, heading away from A: A is never asked. */
    cr_assert_eq(trace_log(&bs, &p, make_ray(v3(2, 0, 0), v3(1, 0.1, 0)), log), 1);
    cr_assert_eq(log[0], 1);
}

Test(kdtree, stops_at_the_leaf_holding_the_hit)
{
    /* Solid boxes: along +x the ray hits A in the first leaf, whose stretch
     * ends at x = -1.5; B's leaf begins beyond the hit and is not visited. */
    const aabb b[] = {check_box3(-2.5, -.5, -.5, -1.5, .5, .5), check_box3(1.5, -.5, -.5, 2.5, .5, .5)};
    check_boxes bs;
    check_boxes_make(&bs, b, 2, false);
    kdtree_params p = wald_havran();
    int log[64];
    cr_assert_eq(trace_log(&bs, &p, make_ray(v3(-5, 0, 0), v3(1, 0, 0)), log), 1);
    cr_assert_eq(log[0], 0);
}

Test(kdtree, item_in_several_leaves_is_tested_once)
{
    /* The floor C lies in both leaves of the three-box tree. */
    const aabb b[] = {check_box3(-2.5, -.5, -.5, -1.5, .5, .5), check_box3(1.5, -.5, -.5, 2.5, .5, .5),
                      check_box3(-2.5, -.5, -.5, 2.5, -.4, .5)};
    check_boxes bs;
    check_boxes_make(&bs, b, 3, false);
    bs.hits = false; /* ghosts: the ray is asked about every box on its way */
    kdtree_params p = wald_havran();
    int log[64];
    int n = trace_log(&bs, &p, make_ray(v3(-5, -0.45, 0), v3(1, 0, 0)), log);
    cr_assert_eq(n, 3, "%d tests for three items", n);
    cr_assert(log[0] == 0 && log[1] == 2 && log[2] == 1);
}

/* One ray through a kd-tree over bs (Wald & Havran's costs), asked for the
 * nearest hit and for any hit: the nearest hit's item (-1: none), its t. */
static int hit_both_ways(check_boxes *bs, ray r, double *t)
{
    kdtree_params p = wald_havran();
    accel_method m = kdtree_method;
    m.params = &p;
    accel a;
    cr_assert_eq(accel_build(&m, &bs->items, &a), 0);
    stats st;
    memset(&st, 0, sizeof st);
    hit h;
    int item = accel_nearest(&a, r, 1e-9, INFINITY, &h, &st) ? h.prim : -1;
    *t = item >= 0 ? h.t : INFINITY;
    cr_assert_eq(accel_any(&a, r, 1e-9, INFINITY, &st), item >= 0, "any-hit and nearest disagree");
    accel_free(&a);
    return item;
}

Test(kdtree, a_child_the_ray_touches_only_at_an_end_of_its_stretch_is_visited)
{
    /* The two-box tree (root cut x = -1.5, A below it) and rays through A's
     * edge x = -1.5, y = 0.5, which lies on the root's plane and on the
     * root's face y = 0.5.  (Unpadded boxes: a padded A would reach across
     * the plane and be listed on both sides; the rule must not rely on it.)
     *
     * From (0.5, -1.5) along (-1, 1): the ray enters the root at t = 1
     * (y = -0.5) above the plane and leaves it at t = 2 (y = 0.5), where it
     * also meets the plane: t_split = (-1.5 - 0.5) / -1 = 2 = t1.  It hits A
     * there, at its edge, so the far child below must be visited on the
     * stretch [2, 2]: only t_split > t1 rules it out, not t_split >= t1.
     *
     * From (-2.5, 1.5) along (1, -1): the same edge, where the ray enters
     * the root (t = 1) and meets the plane (t_split = 1 = t0) before going
     * on above it: the near child below, on [1, 1], holds A. */
    const aabb b[] = {check_box3(-2.5, -.5, -.5, -1.5, .5, .5), check_box3(1.5, -.5, -.5, 2.5, .5, .5)};
    check_boxes bs;
    check_boxes_make(&bs, b, 2, false);
    double t;
    cr_assert_eq(hit_both_ways(&bs, make_ray(v3(0.5, -1.5, 0), v3(-1, 1, 0)), &t), 0, "leaving at the plane");
    cr_assert_eq(t, 2);
    cr_assert_eq(hit_both_ways(&bs, make_ray(v3(-2.5, 1.5, 0), v3(1, -1, 0)), &t), 0, "entering at the plane");
    cr_assert_eq(t, 1);
}

/* ---------------------------------------------------------------- agreement with brute force */

static const kdtree_params *variants(int k)
{
    static kdtree_params v[4];
    v[0] = kdtree_default_params();
    v[1] = wald_havran();
    v[2] = kdtree_default_params();
    v[2].max_depth = 3;
    v[3] = kdtree_default_params();
    v[3].cost_traversal = 0.01; /* cut almost anywhere: deep trees, many empty leaves */
    v[3].min_items = 0;
    return &v[k];
}

static void agree(const accel_items *items, uint64_t seed, int nrays, bool expect_hits)
{
    for (int k = 0; k < 4; k++) {
        accel_method m = kdtree_method;
        m.params = variants(k);
        int hits = check_against_brute(&m, items, seed + (uint64_t)k, nrays);
        if (expect_hits)
            cr_assert_gt(hits, 0, "variant %d: no ray hit", k);
    }
}

Test(kdtree, agrees_with_brute_force_on_random_scenes)
{
    for (uint64_t seed = 1; seed <= 3; seed++) {
        check_scene cs;
        const accel_items *items = check_scene_random(&cs, seed, 200 * (int)seed, 150 * (int)seed, 2.0);
        agree(items, seed, 3000, true);
        check_scene_free(&cs);
    }
}

Test(kdtree, agrees_with_brute_force_on_a_flat_scene)
{
    /* Every triangle in the plane z = 0: boxes as thin as the padding. */
    check_scene cs;
    agree(check_scene_flat(&cs, 21, 400), 21, 3000, true);
    check_scene_free(&cs);
}


Test(kdtree, agrees_with_brute_force_on_a_teapot_in_a_stadium)
{
    /* A floor and two walls 200 units across, and 500 tiny spheres packed
     * into a unit cube in one corner (Haines' "teapot in a stadium"). */
    check_scene cs;
    const accel_items *items = check_scene_stadium(&cs, 31);
    agree(items, 31, 2000, true);
    accel_method m = kdtree_method;
    cr_assert_gt(check_toward_brute(&m, items, CHECK_TEAPOT, 32, 3000), 1000);
    check_scene_free(&cs);
}

Test(kdtree, agrees_with_brute_force_on_one_item)
{
    check_scene cs;
    check_scene_init(&cs);
    check_scene_add_sphere(&cs, v3(0.5, -1, 2), 0.7);
    agree(check_scene_items(&cs), 41, 2000, true);
    check_scene_free(&cs);
}

Test(kdtree, no_items_no_hit)
{
    check_scene cs;
    check_scene_init(&cs);
    const accel_items *items = check_scene_items(&cs);
    agree(items, 51, 100, false);
    check_scene_free(&cs);
}

Test(kdtree, rays_lying_in_a_cutting_plane_agree_with_brute_force)
{
    /* Rays parallel to the root's plane and exactly in it touch both sides. */
    check_scene cs;
    const accel_items *items = check_scene_random(&cs, 61, 300, 300, 2.0);
    accel_info info;
    kdtree *kd = build(items, NULL, &info);
    int axis = kd_axis(&kd->nodes[0]);
    double split = kd->nodes[0].u.split;
    kdtree_method.destroy(kd);
    accel fast, slow;
    cr_assert_eq(accel_build(&kdtree_method, items, &fast), 0);
    cr_assert_eq(accel_build(&accel_none, items, &slow), 0);
    rng g;
    rng_seed(&g, 61, 2);
    stats st;
    memset(&st, 0, sizeof st);
    int hits = 0;
    for (int k = 0; k < 2000; k++) {
        vec3 o = check_point(&g, 2.5), d = check_direction(&g);
        set_comp(&o, axis, split);
        set_comp(&d, axis, 0);
        if (v3_length2(d) == 0)
            set_comp(&d, (axis + 1) % 3, 1);
        ray r = {o, d, 0};
        hit hf, hs;
        bool f = accel_nearest(&fast, r, 1e-9, INFINITY, &hf, &st);
        bool s = accel_nearest(&slow, r, 1e-9, INFINITY, &hs, &st);
        cr_assert_eq(f, s, "ray %d", k);
        if (s) {
            hits++;
            cr_assert(hf.prim == hs.prim && hf.t == hs.t, "ray %d", k);
        }
        cr_assert_eq(accel_any(&fast, r, 1e-9, INFINITY, &st), s, "ray %d: any-hit", k);
    }
    cr_assert_gt(hits, 0);
    accel_free(&fast);
    accel_free(&slow);
    check_scene_free(&cs);
}

/* ---------------------------------------------------------------- options */

Test(kdtree, options_write_the_defaults)
{
    cli_option table[8];
    kdtree_params p;
    memset(&p, 0, sizeof p);
    int n = kdtree_add_options(table, 1, &p);
    cr_assert_eq(n, 6);
    kdtree_params d = kdtree_default_params();
    cr_assert(p.cost_traversal == d.cost_traversal && p.cost_intersect == d.cost_intersect &&
              p.empty_bonus == d.empty_bonus && p.max_depth == d.max_depth && p.min_items == d.min_items);
    for (int k = 1; k < n; k++)
        cr_assert(strncmp(table[k].name, "kd-", 3) == 0, "option %s", table[k].name);
}
