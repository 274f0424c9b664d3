/* Known answers for hgrid.c: the hierarchy a hand-built scene gets, what
 * it saves on a teapot in a stadium, and the brute-force comparison
 * (accel_check.h) on random, flat and lopsided scenes. */
#include <criterion/criterion.h>
#include <math.h>
#include <string.h>

#include "accel_check.h"
#include "08_grid/grid.h"
#include "08_grid/hgrid.h"
#include "testing.h"

/* ---------------------------------------------------------------- box items */

/* Items that are boxes: check_boxes_make (accel_check.h), hit where the ray
 * enters them, or leaves them when it starts inside; the accel box is padded. */

/* ---------------------------------------------------------------- a hand-built hierarchy */

/* Item 0 is the room [0,2] x [0,1] x [0,1]; items 1 .. 16 are cubes of side
 * 0.04 at x, y = 0.05 + 0.06 a (a = 0 .. 3), z = 0.1: cube 1 + a + 4 b
 * spans [0.05 + 0.06 a, 0.09 + 0.06 a] in x, the same in y with b, and
 * [0.1, 0.14] in z.  Together they occupy [0.05, 0.27]^2 x [0.1, 0.14].
 *
 * Top grid (hetero, D = 2): 34 cells for 17 items over V = 2, side
 * (2/34)^(1/3) = 0.389: 2/0.389 = 5.14 -> 5, 1/0.389 = 2.57 -> 3, a
 * 5 x 3 x 3 grid of 45 cells (0.4 x 0.333 x 0.333).  The room is in all
 * 45; the 16 cubes are all in cell (0,0,0), which so holds 17 > 8 items.
 * The room covers that cell: it stays in the cell.  The cubes' corner is
 * the sub-grid's box; for 16 items it asks 32 cells: side (0.22^2 0.04 /
 * 32)^(1/3) = 0.0393, 0.22/0.0393 = 5.60 -> 6, 0.04/0.0393 = 1.02 -> 1:
 * 6 x 6 x 1 cells of 0.22/6 = 0.0367.  Cube a spans (0.06 a .. 0.06 a +
 * 0.04) / 0.0367 = 1.64 a .. 1.64 a + 1.09 in cells: a = 0 -> {0, 1},
 * 1 -> {1, 2}, 2 -> {3, 4}, 3 -> {4, 5}: two a side, 4 cells a cube,
 * 64 references, and no sub-cell empty.
 *
 * Nodes 45 + 36 = 81; leaves 81 − 1 = 80; empty leaves 0 (every top cell
 * holds the room); refs 45 + 64 = 109; depth 2. */
static const accel_items *room_with_cubes(check_boxes *bs)
{
    aabb solids[17];
    solids[0] = check_box3(0, 0, 0, 2, 1, 1);
    for (int i = 0; i < 16; i++) {
        double x = 0.05 + 0.06 * (i % 4), y = 0.05 + 0.06 * (i / 4);
        solids[1 + i] = check_box3(x, y, 0.1, x + 0.04, y + 0.04, 0.14);
    }
    return check_boxes_make(bs, solids, 17, true);
}

Test(hgrid, dense_cell_gets_a_sub_grid_and_covering_items_stay_in_the_cell)
{
    check_boxes bs;
    const accel_items *items = room_with_cubes(&bs);
    hgrid_params p = hgrid_default_params();
    p.top = (grid_params){GRID_RES_HETERO, 2, 512};
    p.max_items_leaf = 8;
    accel_info info;
    memset(&info, 0, sizeof info);
    void *h = hgrid_method.build(items, &p, &info);
    cr_assert_not_null(h);
    cr_assert_str_eq(info.shape, "5 x 3 x 3 top cells, 1 sub-grids, 2 levels");
    cr_assert_eq(info.nodes, 81);
    cr_assert_eq(info.leaves, 80);
    cr_assert_eq(info.empty, 0);
    cr_assert_eq(info.refs, 109);
    cr_assert_eq(info.depth, 2);
    hgrid_method.destroy(h);
}

Test(hgrid, leaf_threshold_and_depth_zero_give_the_uniform_grid)
{
    /* 17 items in cell (0,0,0) is not more than 17: no sub-grid; depth 0
     * the same.  The figures are then those of grid.c's grid. */
    check_boxes bs;
    const accel_items *items = room_with_cubes(&bs);
    hgrid_params p = hgrid_default_params();
    p.top = (grid_params){GRID_RES_HETERO, 2, 512};
    accel_info ginfo, hinfo;
    memset(&ginfo, 0, sizeof ginfo);
    void *g = grid_method.build(items, &p.top, &ginfo);
    grid_method.destroy(g);
    for (int k = 0; k < 2; k++) {
        p.max_items_leaf = k == 0 ? 17 : 8;
        p.max_depth = k == 0 ? 3 : 0;
        memset(&hinfo, 0, sizeof hinfo);
        void *h = hgrid_method.build(items, &p, &hinfo);
        cr_assert_not_null(h);
        cr_assert_eq(hinfo.depth, 1);
        cr_assert_eq(hinfo.nodes, ginfo.nodes);
        cr_assert_eq(hinfo.refs, ginfo.refs);
        cr_assert_eq(hinfo.empty, ginfo.empty);
        hgrid_method.destroy(h);
    }
}

Test(hgrid, ray_through_the_sub_grid_finds_the_cube)
{
    /* Down −z from (0.13, 0.19, 0.9), inside the room, onto the cube
     * a = 1, b = 2 (item 1 + a + 4 b = 10: x 0.11 .. 0.15, y 0.17 ..
     * 0.21, z 0.1 .. 0.14), whose top is at t = 0.76.  Top cells (0,0,2),
     * (0,0,1), (0,0,0): the room is tested in the first (leaving it
     * through the floor at t = 0.9, beyond the cell's exit at t = 0.233)
     * and skipped by the mailbox after.  In (0,0,0) the sub-grid is
     * entered at z = 0.14, in sub-cell ((0.13 − 0.05)/0.0367, (0.19 −
     * 0.05)/0.0367) = (2, 3), which lists only that cube: hit at 0.76,
     * before the sub-cell's exit at z = 0.1 (t = 0.8).  4 cells, 2 tests. */
    check_boxes bs;
    const accel_items *items = room_with_cubes(&bs);
    hgrid_params p = hgrid_default_params();
    p.top = (grid_params){GRID_RES_HETERO, 2, 512};
    accel_method m = hgrid_method;
    m.params = &p;
    accel a;
    cr_assert_eq(accel_build(&m, items, &a), 0);
    accel_hit ah;
    accel_hit_init(&ah, INFINITY);
    stats st;
    memset(&st, 0, sizeof st);
    cr_assert(a.method.nearest(a.structure, a.items, make_ray(v3(0.13, 0.19, 0.9), v3(0, 0, -1)), 1e-9, INFINITY,
                               &ah, &st));
    cr_assert_eq(ah.item, 1 + 1 + 4 * 2);
    cr_assert_float_eq(ah.h.t, 0.76, 1e-12);
    cr_assert_eq(st.c[ST_TRAVERSAL_STEPS], 4);
    cr_assert_eq(st.c[ST_ISECT_TESTS], 2);
    accel_free(&a);
    cr_assert_gt(check_against_brute(&m, items, 11, 3000), 0);
}

/* ---------------------------------------------------------------- the teapot in a stadium */

/* A few huge triangles (the stadium: floor and two walls, 100 units) and
 * 500 tiny spheres (the teapot) in [10, 11] x [0, 1] x [10, 11]. */
static const accel_items *stadium(check_scene *cs, uint64_t seed)
{
    check_scene_init(cs);
    check_scene_add_triangle(cs, v3(-50, 0, -50), v3(50, 0, -50), v3(50, 0, 50));
    check_scene_add_triangle(cs, v3(-50, 0, -50), v3(50, 0, 50), v3(-50, 0, 50));
    check_scene_add_triangle(cs, v3(-50, 0, -50), v3(50, 0, -50), v3(0, 40, -50));
    check_scene_add_triangle(cs, v3(-50, 0, -50), v3(-50, 0, 50), v3(-50, 40, 0));
    rng g;
    rng_seed(&g, seed, 2);
    for (int i = 0; i < 500; i++)
        check_scene_add_sphere(cs, v3(check_uniform(&g, 10, 11), check_uniform(&g, 0, 1), check_uniform(&g, 10, 11)),
                               check_uniform(&g, 0.005, 0.05));
    return check_scene_items(cs);
}

/* Tests and cells per ray for rays from above aimed into the teapot. */
static void teapot_rays(const accel_method *m, const accel_items *items, double *tests, double *steps)
{
    accel a;
    cr_assert_eq(accel_build(m, items, &a), 0);
    rng g;
    rng_seed(&g, 7, 7);
    stats st;
    memset(&st, 0, sizeof st);
    int hits = 0, n = 2000;
    for (int k = 0; k < n; k++) {
        vec3 target = v3(check_uniform(&g, 10, 11), check_uniform(&g, 0, 1), check_uniform(&g, 10, 11));
        vec3 from = v3(check_uniform(&g, -40, 40), 30, check_uniform(&g, -40, 40));
        hit h;
        hits += accel_nearest(&a, make_ray(from, v3_normalize(v3_sub(target, from))), 1e-9, INFINITY, &h, &st);
    }
    cr_assert_gt(hits, n / 2);
    *tests = (double)st.c[ST_ISECT_TESTS] / n;
    *steps = (double)st.c[ST_TRAVERSAL_STEPS] / n;
    accel_free(&a);
}

Test(hgrid, teapot_in_a_stadium_gets_sub_grids_and_fewer_tests)
{
    check_scene cs;
    const accel_items *items = stadium(&cs, 5);
    accel_info info;
    memset(&info, 0, sizeof info);
    void *h = hgrid_method.build(items, NULL, &info);
    cr_assert_not_null(h);
    cr_assert_gt(info.depth, 1, "no sub-grid: %s", info.shape);
    hgrid_method.destroy(h);
    /* The uniform grid puts the teapot into a few cells of ~100 spheres;
     * the hierarchy cuts those up.  Counts, not time: deterministic. */
    double grid_tests, grid_steps, hgrid_tests, hgrid_steps;
    teapot_rays(&grid_method, items, &grid_tests, &grid_steps);
    teapot_rays(&hgrid_method, items, &hgrid_tests, &hgrid_steps);
    cr_assert_lt(hgrid_tests, grid_tests / 4, "tests per ray: hgrid %g, grid %g", hgrid_tests, grid_tests);
    check_scene_free(&cs);
}

/* ---------------------------------------------------------------- against brute force */

static void check_params(const accel_items *items, uint64_t seed, int nrays)
{
    const hgrid_params params[] = {
        {{GRID_RES_HETERO, 2, 512}, 8, 3}, /* the defaults, spelt out */
        {{GRID_RES_HETERO, 0.5, 512}, 1, 4}, /* a coarse top, subdivide almost everything */
        {{GRID_RES_WOO, 1, 512}, 4, 2},
        {{GRID_RES_REGULAR, 1, 8}, 2, 3},
        {{GRID_RES_HETERO, 2, 512}, 8, 0}, /* a plain grid */
    };
    for (size_t i = 0; i < sizeof params / sizeof params[0]; i++) {
        accel_method m = hgrid_method;
        m.params = &params[i];
        cr_assert_gt(check_against_brute(&m, items, seed + i, nrays), 0, "params %zu: no ray hit anything", i);
    }
    cr_assert_gt(check_against_brute(&hgrid_method, items, seed, nrays), 0); /* params NULL */
}

Test(hgrid, random_scenes_match_brute_force)
{
    for (uint64_t seed = 1; seed <= 3; seed++) {
        check_scene cs;
        const accel_items *items = check_scene_random(&cs, seed, 200, 200, 2);
        check_params(items, seed * 100, 3000);
        check_scene_free(&cs);
    }
}

Test(hgrid, clustered_scene_matches_brute_force)
{
    /* Dense clumps in a wide scene: most of the box empty, a few cells
     * crowded. */
    check_scene cs;
    check_scene_init(&cs);
    rng g;
    rng_seed(&g, 3, 3);
    for (int clump = 0; clump < 5; clump++) {
        vec3 c = check_point(&g, 10);
        for (int i = 0; i < 150; i++)
            check_scene_add_sphere(&cs, v3_add(c, check_point(&g, 0.5)), check_uniform(&g, 0.01, 0.1));
        for (int i = 0; i < 50; i++) {
            vec3 a = v3_add(c, check_point(&g, 0.5));
            check_scene_add_triangle(&cs, a, v3_add(a, check_point(&g, 0.1)), v3_add(a, check_point(&g, 0.1)));
        }
    }
    check_params(check_scene_items(&cs), 700, 3000);
    check_scene_free(&cs);
}

Test(hgrid, teapot_in_a_stadium_matches_brute_force)
{
    check_scene cs;
    check_params(stadium(&cs, 6), 600, 3000);
    check_scene_free(&cs);
}

Test(hgrid, flat_scene_matches_brute_force)
{
    check_scene cs;
    check_scene_init(&cs);
    rng g;
    rng_seed(&g, 4, 1);
    for (int i = 0; i < 300; i++) {
        vec3 c = v3(check_uniform(&g, -3, 3), i < 150 ? check_uniform(&g, -3, 3) : check_uniform(&g, 0, 0.3), 0);
        double s = check_uniform(&g, 0.05, 0.4);
        check_scene_add_triangle(&cs, v3(c.x - s, c.y, 0), v3(c.x + s, c.y - s, 0), v3(c.x, c.y + s, 0));
    }
    check_params(check_scene_items(&cs), 400, 3000);
    check_scene_free(&cs);
}

Test(hgrid, same_spot_items_stay_in_one_cell)
{
    /* 40 spheres with the same centre and radius: none covers the others
     * less than they cover it, so there is nothing to split; no sub-grid
     * however low the threshold, and still the lowest item wins the tie. */
    check_scene cs;
    check_scene_init(&cs);
    for (int i = 0; i < 40; i++)
        check_scene_add_sphere(&cs, v3(0, 0, 0), 1);
    check_scene_add_sphere(&cs, v3(5, 0, 0), 1);
    const accel_items *items = check_scene_items(&cs);
    hgrid_params p = {{GRID_RES_HETERO, 2, 512}, 1, 3};
    accel_method m = hgrid_method;
    m.params = &p;
    accel a;
    cr_assert_eq(accel_build(&m, items, &a), 0);
    cr_assert_eq(a.info.depth, 1, "%s", a.info.shape);
    accel_free(&a);
    cr_assert_gt(check_against_brute(&m, items, 800, 3000), 0);
    check_scene_free(&cs);
}

Test(hgrid, one_item_and_no_items)
{
    check_scene cs;
    check_scene_init(&cs);
    check_scene_add_sphere(&cs, v3(1, 2, 3), 0.5);
    check_params(check_scene_items(&cs), 500, 2000);
    check_scene_free(&cs);

    check_scene_init(&cs);
    const accel_items *none = check_scene_items(&cs);
    accel_info info;
    memset(&info, 0, sizeof info);
    void *h = hgrid_method.build(none, NULL, &info);
    cr_assert_not_null(h);
    cr_assert_eq(info.refs, 0);
    stats st;
    memset(&st, 0, sizeof st);
    accel_hit ah;
    accel_hit_init(&ah, INFINITY);
    cr_assert_not(hgrid_method.nearest(h, none, make_ray(v3(0, 0, 0), v3(1, 0, 0)), 0, INFINITY, &ah, &st));
    cr_assert_not(hgrid_method.any(h, none, make_ray(v3(0, 0, 0), v3(1, 0, 0)), 0, INFINITY, &st));
    hgrid_method.destroy(h);
    check_scene_free(&cs);
}

/* ---------------------------------------------------------------- options */

Test(hgrid, options_set_defaults_and_parse)
{
    cli_option table[8];
    hgrid_params p;
    memset(&p, 0x55, sizeof p);
    int n = hgrid_add_options(table, 0, &p);
    cr_assert_eq(n, 3);
    hgrid_params d = hgrid_default_params();
    cr_assert(p.max_items_leaf == d.max_items_leaf && p.max_depth == d.max_depth && p.top.rule == d.top.rule &&
              p.top.density == d.top.density);
    char *argv[] = {"08_grid", "--hgrid-leaf", "20", "--hgrid-depth", "1", "--hgrid-density", "1.5", NULL};
    cli_program prog = {"08_grid", "test", "scene.nff", 0};
    cli_common common;
    cli_parse(7, argv, &prog, table, n, &common);
    cr_assert_eq(p.max_items_leaf, 20);
    cr_assert_eq(p.max_depth, 1);
    cr_assert_eq(p.top.density, 1.5);
}
