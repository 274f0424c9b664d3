/* Known answers for octree.c: trees over hand-made boxes (which child holds
 * what, when a cut is not made), the regions of the leaves against their
 * items' boxes, the order in which a ray meets the children, and the exact
 * agreement with the linear search on random, flat, clustered and tiny
 * scenes. */
#include <criterion/criterion.h>
#include <math.h>
#include <string.h>

#include "accel_check.h"
#include "10_kdtree/octree.h"
#include "testing.h"

/* The box of half-size h around the centre of octant k of [-1,1]³. */
static aabb octant_box(int k, double h)
{
    vec3 c = v3(k & 1 ? 0.5 : -0.5, k & 2 ? 0.5 : -0.5, k & 4 ? 0.5 : -0.5);
    return (aabb){v3_sub(c, v3(h, h, h)), v3_add(c, v3(h, h, h))};
}

/* ---------------------------------------------------------------- hand-made items */

/* Items that are boxes: check_boxes_make (accel_check.h), unpadded, as the
 * hand-worked trees below assume. */

static octree *build(const accel_items *items, const octree_params *p, accel_info *info)
{
    memset(info, 0, sizeof *info);
    octree *o = octree_method.build(items, p, info);
    cr_assert_not_null(o);
    return o;
}

static void assert_leaf(const octree *o, int node, const int *expect, int n)
{
    const oct_node *nd = &o->nodes[node];
    cr_assert_neq(nd->count, OCT_INNER, "node %d is not a leaf", node);
    cr_assert_eq((int)nd->count, n, "leaf %d: %u items, expected %d", node, nd->count, n);
    for (int k = 0; k < n; k++)
        cr_assert_eq(o->items[nd->first + (uint32_t)k], expect[k], "leaf %d, item %d", node, k);
}

/* ---------------------------------------------------------------- tree shapes */

Test(octree, root_is_the_cube_around_the_scene)
{
    const aabb b[] = {check_box3(0, 0, 0, 4, 1, 2)};
    check_boxes bs;
    accel_info info;
    octree *o = build(check_boxes_make(&bs, b, 1, false), NULL, &info);
    /* Centre (2, 0.5, 1), side 4. */
    cr_assert(o->box.lo.x == 0 && o->box.hi.x == 4);
    cr_assert(o->box.lo.y == -1.5 && o->box.hi.y == 2.5);
    cr_assert(o->box.lo.z == -1 && o->box.hi.z == 3);
    cr_assert_eq(info.nodes, 1);
    octree_method.destroy(o);
}

Test(octree, eight_octants_go_to_eight_children)
{
    /* One box in each octant of [-0.9,0.9]³, more than max_items 1: the root
     * is cut (8 references < 4 · 8), each child holds its own box. */
    aabb b[8];
    for (int k = 0; k < 8; k++)
        b[k] = octant_box(k, 0.4);
    check_boxes bs;
    octree_params p = {.max_items = 1, .max_depth = 4};
    accel_info info;
    octree *o = build(check_boxes_make(&bs, b, 8, false), &p, &info);
    cr_assert_eq(o->nodes[0].count, OCT_INNER);
    cr_assert_eq(o->nodes[0].first, 1);
    for (int k = 0; k < 8; k++)
        assert_leaf(o, 1 + k, (int[]){k}, 1);
    cr_assert_eq(info.nodes, 9);
    cr_assert_eq(info.leaves, 8);
    cr_assert_eq(info.empty, 0);
    cr_assert_eq(info.refs, 8);
    cr_assert_eq(info.depth, 1);
    octree_method.destroy(o);
}

Test(octree, a_box_around_the_centre_goes_to_every_child)
{
    /* The eight octant boxes and a small one around the centre, which
     * touches all eight children: 16 references < 4 · 9, so the cut is made;
     * at max_depth 1 every child is a leaf {k, 8}. */
    aabb b[9];
    for (int k = 0; k < 8; k++)
        b[k] = octant_box(k, 0.4);
    b[8] = check_box3(-0.05, -0.05, -0.05, 0.05, 0.05, 0.05);
    check_boxes bs;
    octree_params p = {.max_items = 1, .max_depth = 1};
    accel_info info;
    octree *o = build(check_boxes_make(&bs, b, 9, false), &p, &info);
    for (int k = 0; k < 8; k++)
        assert_leaf(o, 1 + k, (int[]){k, 8}, 2);
    cr_assert_eq(info.refs, 16);
    octree_method.destroy(o);
}

Test(octree, empty_children_are_empty_leaves)
{
    /* Two boxes in octant 0 only: 2 references < 4 · 2, so the root is cut;
     * at max_depth 1 they share child 0, a point at (1,1,1) sits in
     * child 7, and six children stay empty. */
    const aabb b[] = {check_box3(-1, -1, -1, -0.6, -0.6, -0.6), check_box3(-0.5, -0.5, -0.5, -0.1, -0.1, -0.1), check_box3(1, 1, 1, 1, 1, 1)};
    check_boxes bs;
    octree_params p = {.max_items = 1, .max_depth = 1};
    accel_info info;
    octree *o = build(check_boxes_make(&bs, b, 3, false), &p, &info);
    assert_leaf(o, 1, (int[]){0, 1}, 2);
    assert_leaf(o, 8, (int[]){2}, 1);
    cr_assert_eq(info.nodes, 9);
    cr_assert_eq(info.leaves, 8);
    cr_assert_eq(info.empty, 6);
    cr_assert_eq(info.refs, 3);
    octree_method.destroy(o);
}

Test(octree, a_cut_that_copies_everything_is_not_made)
{
    /* Six boxes that each cover the whole cube: each child would get all six,
     * 48 references ≥ 4 · 6, so Glassner's rule alone (6 > max_items 1)
     * would cut in vain down to max_depth. */
    aabb b[6];
    for (int k = 0; k < 6; k++)
        b[k] = check_box3(-1 - 0.01 * k, -1, -1, 1, 1, 1 + 0.01 * k);
    check_boxes bs;
    octree_params p = {.max_items = 1, .max_depth = 8};
    accel_info info;
    octree *o = build(check_boxes_make(&bs, b, 6, false), &p, &info);
    cr_assert_eq(info.nodes, 1);
    assert_leaf(o, 0, (int[]){0, 1, 2, 3, 4, 5}, 6);
    octree_method.destroy(o);
}

Test(octree, depth_limit_stops_the_cuts)
{
    /* Fifteen boxes in the corner (-1,-1,-1) of the cube [-1,1]³ and a point
     * at (1,1,1): the cuts would follow the fifteen down into the corner;
     * max_depth 2 stops them at the root's child 0's children. */
    aabb b[16];
    for (int k = 0; k < 16; k++)
        b[k] = check_box3(-1 + 0.001 * k, -1, -1, -0.999 + 0.001 * k, -0.999, -0.999);
    b[15] = check_box3(1, 1, 1, 1, 1, 1);
    check_boxes bs;
    octree_params p = {.max_items = 1, .max_depth = 2};
    accel_info info;
    octree *o = build(check_boxes_make(&bs, b, 16, false), &p, &info);
    cr_assert_eq(info.depth, 2);
    cr_assert_eq(info.nodes, 1 + 8 + 8); /* the root, its children, child 0's children */
    assert_leaf(o, 8, (int[]){15}, 1);
    octree_method.destroy(o);
}

/* ---------------------------------------------------------------- leaf regions */

typedef struct {
    const octree *o;
    const accel_items *items;
    int *seen;
} walk;

static bool touches(aabb a, aabb b)
{
    return a.lo.x <= b.hi.x && a.hi.x >= b.lo.x && a.lo.y <= b.hi.y && a.hi.y >= b.lo.y && a.lo.z <= b.hi.z &&
           a.hi.z >= b.lo.z;
}

static void walk_regions(walk *w, int node, aabb region)
{
    const oct_node *nd = &w->o->nodes[node];
    if (nd->count != OCT_INNER) {
        for (uint32_t k = 0; k < nd->count; k++) {
            int item = w->o->items[nd->first + k];
            cr_assert(touches(w->items->box[item], region), "item %d listed in a leaf it does not touch", item);
            w->seen[item]++;
        }
        return;
    }
    for (int k = 0; k < 8; k++)
        walk_regions(w, (int)nd->first + k, oct_child_box(region, k));
}

/* The leaf holding point p (false when p lies on a mid-plane). */
static bool leaf_at(const octree *o, vec3 p, int *leaf)
{
    int node = 0;
    aabb b = o->box;
    while (o->nodes[node].count == OCT_INNER) {
        vec3 m = v3(oct_mid(b.lo.x, b.hi.x), oct_mid(b.lo.y, b.hi.y), oct_mid(b.lo.z, b.hi.z));
        if (p.x == m.x || p.y == m.y || p.z == m.z)
            return false;
        int k = (p.x > m.x) | (p.y > m.y) << 1 | (p.z > m.z) << 2;
        b = oct_child_box(b, k);
        node = (int)o->nodes[node].first + k;
    }
    *leaf = node;
    return true;
}

Test(octree, leaves_hold_every_item_whose_box_reaches_in)
{
    check_scene cs;
    const accel_items *items = check_scene_random(&cs, 11, 300, 300, 2.0);
    accel_info info;
    octree *o = build(items, NULL, &info);
    cr_assert_gt(info.depth, 1);
    int seen[600] = {0};
    walk w = {o, items, seen};
    walk_regions(&w, 0, o->box);
    long refs = 0;
    for (int i = 0; i < items->n; i++) {
        cr_assert_gt(seen[i], 0, "item %d is in no leaf", i);
        refs += seen[i];
    }
    cr_assert_eq(refs, info.refs);

    /* Points inside an item's box lie in leaves that list it. */
    rng g;
    rng_seed(&g, 11, 3);
    for (int i = 0; i < items->n; i++)
        for (int k = 0; k < 20; k++) {
            aabb b = items->box[i];
            vec3 p = v3(check_uniform(&g, b.lo.x, b.hi.x), check_uniform(&g, b.lo.y, b.hi.y),
                        check_uniform(&g, b.lo.z, b.hi.z));
            int leaf;
            if (!leaf_at(o, p, &leaf))
                continue;
            const oct_node *nd = &o->nodes[leaf];
            bool listed = false;
            for (uint32_t j = 0; j < nd->count && !listed; j++)
                listed = o->items[nd->first + j] == i;
            cr_assert(listed, "a point of item %d's box lies in leaf %d, which does not list it", i, leaf);
        }
    octree_method.destroy(o);
    check_scene_free(&cs);
}

/* ---------------------------------------------------------------- traversal order */

/* The items the ray is asked about, in order, over the eight octant boxes
 * (one a child, cube [-0.9,0.9]³). */
static int trace_log(check_boxes *bs, ray r, int *log)
{
    accel a;
    accel_method m = octree_method;
    static const octree_params p = {.max_items = 1, .max_depth = 1};
    m.params = &p;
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

static void octants(check_boxes *bs, bool solid)
{
    aabb b[8];
    for (int k = 0; k < 8; k++)
        b[k] = octant_box(k, 0.4);
    check_boxes_make(bs, b, 8, false);
    bs->hits = solid;
}

Test(octree, ray_along_an_axis_meets_children_in_order)
{
    check_boxes bs;
    octants(&bs, false);
    int log[64];
    cr_assert_eq(trace_log(&bs, make_ray(v3(-2, -0.5, -0.5), v3(1, 0, 0)), log), 2);
    cr_assert(log[0] == 0 && log[1] == 1, "along +x: %d then %d", log[0], log[1]);
    cr_assert_eq(trace_log(&bs, make_ray(v3(2, 0.5, 0.5), v3(-1, 0, 0)), log), 2);
    cr_assert(log[0] == 7 && log[1] == 6, "along -x: %d then %d", log[0], log[1]);
    cr_assert_eq(trace_log(&bs, make_ray(v3(0.5, -0.5, 3), v3(0, 0, -1)), log), 2);
    cr_assert(log[0] == 5 && log[1] == 1, "along -z: %d then %d", log[0], log[1]);
}

Test(octree, diagonal_ray_meets_children_in_order)
{
    /* o = (-2, -0.2, -0.7), d = (1, 0.2, 0.5): the cube [-0.9,0.9]³ is
     * entered at t = 1.1 (x = -0.9) where y = 0.02 > 0 and z = -0.15 < 0:
     * child 2 (y high).  Then z = 0 at t = 1.4: child 6; x = 0 at t = 2:
     * child 7; y's plane was crossed at t = 1, before the cube. */
    check_boxes bs;
    octants(&bs, false);
    int log[64];
    int n = trace_log(&bs, make_ray(v3(-2, -0.2, -0.7), v3(1, 0.2, 0.5)), log);
    cr_assert_eq(n, 3);
    cr_assert(log[0] == 2 && log[1] == 6 && log[2] == 7, "children %d %d %d", log[0], log[1], log[2]);
    /* Backwards along the same line: 7, 6, 2. */
    n = trace_log(&bs, make_ray(v3(1, 0.4, 0.8), v3(-1, -0.2, -0.5)), log);
    cr_assert_eq(n, 3);
    cr_assert(log[0] == 7 && log[1] == 6 && log[2] == 2, "children %d %d %d", log[0], log[1], log[2]);
}

Test(octree, stops_at_the_child_holding_the_hit)
{
    check_boxes bs;
    octants(&bs, true);
    int log[64];
    cr_assert_eq(trace_log(&bs, make_ray(v3(-2, -0.5, -0.5), v3(1, 0, 0)), log), 1);
    cr_assert_eq(log[0], 0);
}

Test(octree, item_in_several_leaves_is_tested_once)
{
    aabb b[9];
    for (int k = 0; k < 8; k++)
        b[k] = octant_box(k, 0.4);
    b[8] = check_box3(-0.9, -0.05, -0.05, 0.9, 0.05, 0.05); /* a rod along x through the centre: all eight children */
    check_boxes bs;
    check_boxes_make(&bs, b, 9, false);
    bs.hits = false; /* ghosts: the ray is asked about every box on its way */
    int log[64];
    int n = trace_log(&bs, make_ray(v3(-2, -0.5, -0.5), v3(1, 0, 0)), log);
    cr_assert_eq(n, 3, "%d tests for three items", n);
    cr_assert(log[0] == 0 && log[1] == 8 && log[2] == 1);
}

/* ---------------------------------------------------------------- agreement with brute force */

static void agree(const accel_items *items, uint64_t seed, int nrays, bool expect_hits)
{
    octree_params v[3] = {octree_default_params(), {.max_items = 1, .max_depth = 3}, {.max_items = 16, .max_depth = 8}};
    for (int k = 0; k < 3; k++) {
        accel_method m = octree_method;
        m.params = &v[k];
        int hits = check_against_brute(&m, items, seed + (uint64_t)k, nrays);
        if (expect_hits)
            cr_assert_gt(hits, 0, "variant %d: no ray hit", k);
    }
}

Test(octree, agrees_with_brute_force_on_random_scenes)
{
    for (uint64_t seed = 1; seed <= 3; seed++) {
        check_scene cs;
        const accel_items *items = check_scene_random(&cs, seed, 200 * (int)seed, 150 * (int)seed, 2.0);
        agree(items, seed, 3000, true);
        check_scene_free(&cs);
    }
}

Test(octree, agrees_with_brute_force_on_a_flat_scene)
{
    check_scene cs;
    agree(check_scene_flat(&cs, 21, 400), 21, 3000, true);
    check_scene_free(&cs);
}


Test(octree, agrees_with_brute_force_on_a_teapot_in_a_stadium)
{
    check_scene cs;
    const accel_items *items = check_scene_stadium(&cs, 31);
    agree(items, 31, 2000, true);
    accel_info info;
    octree *o = build(items, NULL, &info);
    cr_assert_geq(info.depth, 7, "the cluster is 1/200 of the stadium: %d levels", info.depth);
    octree_method.destroy(o);
    cr_assert_gt(check_toward_brute(&octree_method, items, CHECK_TEAPOT, 32, 3000), 1000);
    check_scene_free(&cs);
}

Test(octree, agrees_with_brute_force_on_one_item)
{
    check_scene cs;
    check_scene_init(&cs);
    check_scene_add_sphere(&cs, v3(0.5, -1, 2), 0.7);
    agree(check_scene_items(&cs), 41, 2000, true);
    check_scene_free(&cs);
}

Test(octree, no_items_no_hit)
{
    check_scene cs;
    check_scene_init(&cs);
    agree(check_scene_items(&cs), 51, 100, false);
    check_scene_free(&cs);
}

Test(octree, rays_lying_in_a_mid_plane_agree_with_brute_force)
{
    /* The root's mid-planes: rays parallel to one and exactly in it. */
    check_scene cs;
    const accel_items *items = check_scene_random(&cs, 61, 300, 300, 2.0);
    accel fast, slow;
    cr_assert_eq(accel_build(&octree_method, items, &fast), 0);
    cr_assert_eq(accel_build(&accel_none, items, &slow), 0);
    const octree *o = fast.structure;
    vec3 m = v3(oct_mid(o->box.lo.x, o->box.hi.x), oct_mid(o->box.lo.y, o->box.hi.y),
                oct_mid(o->box.lo.z, o->box.hi.z));
    rng g;
    rng_seed(&g, 61, 2);
    stats st;
    memset(&st, 0, sizeof st);
    int hits = 0;
    for (int k = 0; k < 3000; k++) {
        vec3 p = check_point(&g, 2.5), d = check_direction(&g);
        switch (k % 3) {
        case 0: p.x = m.x, d.x = 0; break;
        case 1: p.y = m.y, d.y = 0; break;
        default: p.z = m.z, d.z = 0; break;
        }
        if (v3_length2(d) == 0)
            d = k % 3 == 0 ? v3(0, 1, 0) : v3(1, 0, 0);
        ray r = {p, d, 0};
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

Test(octree, options_write_the_defaults)
{
    cli_option table[4];
    octree_params p = {0, 0};
    int n = octree_add_options(table, 1, &p);
    cr_assert_eq(n, 3);
    octree_params d = octree_default_params();
    cr_assert(p.max_items == d.max_items && p.max_depth == d.max_depth);
    cr_assert_str_eq(table[1].name, "octree-leaf");
    cr_assert_str_eq(table[2].name, "octree-depth");
}
