/* Known answers for grid.c: resolutions and 3D-DDA cell sequences worked
 * out by hand, the figures and counters of a hand-built scene of boxes,
 * and the brute-force comparison (accel_check.h) on random scenes. */
#include <criterion/criterion.h>
#include <math.h>
#include <string.h>

#include "accel_check.h"
#include "08_grid/grid.h"
#include "testing.h"

/* ---------------------------------------------------------------- box items */

/* Items that are boxes: check_boxes_make (accel_check.h). */

/* ---------------------------------------------------------------- resolution */

static void assert_res(const int res[3], int x, int y, int z)
{
    cr_assert(res[0] == x && res[1] == y && res[2] == z, "got %d x %d x %d, expected %d x %d x %d", res[0], res[1],
              res[2], x, y, z);
}

Test(grid, regular_rule_is_density_times_cube_root_on_every_axis)
{
    /* D N^(1/3) = 2 · 1000^(1/3) = 20 a side, whatever the box's shape. */
    int res[3];
    grid_resolution(GRID_RES_REGULAR, 2, 1000, check_box3(0, 0, 0, 1, 2, 3), res);
    assert_res(res, 20, 20, 20);
    /* A flat box: the axis of extent 0 gets one cell. */
    grid_resolution(GRID_RES_REGULAR, 2, 1000, check_box3(0, 0, 5, 1, 2, 5), res);
    assert_res(res, 20, 20, 1);
}

Test(grid, woo_rule_makes_cube_cells_d_cubed_n_in_all)
{
    /* V = 4 · 2 · 1 = 8, D^3 N = 8000 cells: side (8 / 8000)^(1/3) = 0.1,
     * so 4 / 0.1 = 40, 2 / 0.1 = 20, 1 / 0.1 = 10 (8000 cells). */
    int res[3];
    grid_resolution(GRID_RES_WOO, 2, 1000, check_box3(0, 0, 0, 4, 2, 1), res);
    assert_res(res, 40, 20, 10);
}

Test(grid, hetero_rule_makes_cube_cells_d_n_in_all)
{
    /* D N = 1000 cells: side (8 / 1000)^(1/3) = 0.2: 20 x 10 x 5. */
    int res[3];
    grid_resolution(GRID_RES_HETERO, 1, 1000, check_box3(0, 0, 0, 4, 2, 1), res);
    assert_res(res, 20, 10, 5);
    /* 7 items in a unit cube: side (1/7)^(1/3) = 0.523, 1 / 0.523 = 1.91,
     * rounded to 2 a side (8 cells for 7 asked). */
    grid_resolution(GRID_RES_HETERO, 1, 7, check_box3(0, 0, 0, 1, 1, 1), res);
    assert_res(res, 2, 2, 2);
}

Test(grid, flat_box_gets_a_two_dimensional_grid)
{
    /* z has extent 0: the 400 cells go to the 4 x 1 rectangle, side
     * sqrt(4 / 400) = 0.1: 40 x 10 x 1. */
    int res[3];
    grid_resolution(GRID_RES_HETERO, 1, 400, check_box3(0, 0, 0, 4, 1, 0), res);
    assert_res(res, 40, 10, 1);
    /* Woo's rule the same way: D^3 N = 8 · 50 = 400 cells. */
    grid_resolution(GRID_RES_WOO, 2, 50, check_box3(0, 0, 0, 4, 1, 0), res);
    assert_res(res, 40, 10, 1);
}

Test(grid, axis_thinner_than_a_cell_gets_one_cell_and_the_rest_share_the_budget)
{
    /* 10 x 10 x 0.001, 100 cells: first side (0.1 / 100)^(1/3) = 0.1 >
     * 0.001, so z gets one cell and x, y share the 100: side
     * sqrt(100 / 100) = 1, 10 x 10 x 1 (not 100 x 100 x 1). */
    int res[3];
    grid_resolution(GRID_RES_HETERO, 1, 100, check_box3(0, 0, 0, 10, 10, 0.001), res);
    assert_res(res, 10, 10, 1);
    /* A needle along y: 1000 cells, all on y. */
    grid_resolution(GRID_RES_HETERO, 1, 1000, check_box3(0, 0, 0, 0.001, 10, 0.001), res);
    assert_res(res, 1, 1000, 1);
}

Test(grid, no_items_or_empty_box_is_one_cell)
{
    int res[3];
    grid_resolution(GRID_RES_HETERO, 2, 0, check_box3(0, 0, 0, 1, 1, 1), res);
    assert_res(res, 1, 1, 1);
    grid_resolution(GRID_RES_WOO, 2, 10, aabb_empty(), res);
    assert_res(res, 1, 1, 1);
    grid_resolution(GRID_RES_REGULAR, 2, 10, check_box3(1, 1, 1, 1, 1, 1), res); /* a point */
    assert_res(res, 1, 1, 1);
}

Test(grid, build_clamps_every_axis_to_max_cells_axis)
{
    /* The needle above asks 1000 cells on y; the clamp allows 64. */
    aabb solids[1000];
    for (int i = 0; i < 1000; i++)
        solids[i] = check_box3(0, i * 0.01, 0, 0.001, i * 0.01 + 0.005, 0.001);
    /* More than a check_boxes holds: the items by hand (built, never hit). */
    aabb box[1000];
    aabb all = aabb_empty(), bounds = aabb_empty();
    for (int i = 0; i < 1000; i++)
        all = aabb_union(all, solids[i]);
    for (int i = 0; i < 1000; i++) {
        box[i] = accel_pad(solids[i], all);
        bounds = aabb_union(bounds, box[i]);
    }
    accel_items items = {.n = 1000, .box = box, .test = check_box_test, .ctx = NULL, .bounds = bounds};
    grid_params p = {GRID_RES_HETERO, 1, 64};
    accel_info info;
    memset(&info, 0, sizeof info);
    void *g = grid_method.build(&items, &p, &info);
    cr_assert_not_null(g);
    cr_assert_str_eq(info.shape, "1 x 64 x 1 cells");
    grid_method.destroy(g);
}

/* ---------------------------------------------------------------- 3D-DDA */

/* A 4 x 4 x 1 grid of unit cells over [0,4] x [0,4] x [0,1]. */
static const int RES441[3] = {4, 4, 1};
#define BOX441 check_box3(0, 0, 0, 4, 4, 1)

static void assert_walk(ray r, double t_min, double t_max, const int (*expect)[3], int n)
{
    int cells[32][3];
    int got = grid_walk(BOX441, RES441, r, t_min, t_max, cells, 32);
    cr_assert_eq(got, n, "walked %d cells, expected %d", got, n);
    for (int i = 0; i < n; i++)
        cr_assert(cells[i][0] == expect[i][0] && cells[i][1] == expect[i][1] && cells[i][2] == expect[i][2],
                  "cell %d: (%d, %d, %d), expected (%d, %d, %d)", i, cells[i][0], cells[i][1], cells[i][2],
                  expect[i][0], expect[i][1], expect[i][2]);
}

Test(grid, dda_diagonal_ray_crosses_walls_in_t_order)
{
    /* From (0.5, 0.5, 0.5) along (1, 0.5, 0): x = 0.5 + t meets the walls
     * x = 1, 2, 3, 4 at t = 0.5, 1.5, 2.5, 3.5 (tMax_x = 0.5, tDelta_x =
     * 1); y = 0.5 + t/2 meets y = 1, 2 at t = 1, 3 (tMax_y = 1, tDelta_y =
     * 2).  In t order: x (0.5) -> (1,0); y (1) -> (1,1); x (1.5) -> (2,1);
     * x (2.5) -> (3,1); y (3) -> (3,2); x (3.5) leaves the grid. */
    const int expect[][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {2, 1, 0}, {3, 1, 0}, {3, 2, 0}};
    assert_walk(make_ray(v3(0.5, 0.5, 0.5), v3(1, 0.5, 0)), 0, INFINITY, expect, 6);
}

Test(grid, dda_ray_through_corners_crosses_x_before_y)
{
    /* Along (1, 1, 0) from (0.5, 0.5): both walls at t = 0.5, 1.5, 2.5;
     * on a tie x goes first, so the walk also visits the cell it only
     * touches at a corner: (0,0) (1,0) (1,1) (2,1) (2,2) (3,2) (3,3). */
    const int expect[][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {2, 1, 0}, {2, 2, 0}, {3, 2, 0}, {3, 3, 0}};
    assert_walk(make_ray(v3(0.5, 0.5, 0.5), v3(1, 1, 0)), 0, INFINITY, expect, 7);
}

Test(grid, dda_rays_along_an_axis)
{
    /* +x at y = 2.5: row 2, every cell; d.y = d.z = 0 (tMax = inf). */
    const int row[][3] = {{0, 2, 0}, {1, 2, 0}, {2, 2, 0}, {3, 2, 0}};
    assert_walk(make_ray(v3(0.5, 2.5, 0.5), v3(1, 0, 0)), 0, INFINITY, row, 4);
    /* −y from (1.5, 3.5): column 1, top to bottom. */
    const int column[][3] = {{1, 3, 0}, {1, 2, 0}, {1, 1, 0}, {1, 0, 0}};
    assert_walk(make_ray(v3(1.5, 3.5, 0.5), v3(0, -1, 0)), 0, INFINITY, column, 4);
    /* +z from below: through the single layer, one cell. */
    const int one[][3] = {{2, 1, 0}};
    assert_walk(make_ray(v3(2.5, 1.5, -3), v3(0, 0, 1)), 0, INFINITY, one, 1);
}

Test(grid, dda_rays_starting_outside)
{
    /* −x from x = 10 at twice unit speed: enters at x = 4 (t = 3), in the
     * cell below that wall, (3, 2), then down the row. */
    const int expect[][3] = {{3, 2, 0}, {2, 2, 0}, {1, 2, 0}, {0, 2, 0}};
    assert_walk(make_ray(v3(10, 2.5, 0.5), v3(-2, 0, 0)), 0, INFINITY, expect, 4);
    /* From (−1, −1) along (1, 1): enters at the corner (0, 0) at t = 1. */
    const int corner[][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {2, 1, 0}, {2, 2, 0}, {3, 2, 0}, {3, 3, 0}};
    assert_walk(make_ray(v3(-1, -1, 0.5), v3(1, 1, 0)), 0, INFINITY, corner, 7);
    /* Passing beside the grid: no cell. */
    cr_assert_eq(grid_walk(BOX441, RES441, make_ray(v3(-1, 5, 0.5), v3(1, 0, 0)), 0, INFINITY, NULL, 0), 0);
    /* Pointing away from it. */
    cr_assert_eq(grid_walk(BOX441, RES441, make_ray(v3(-1, 2, 0.5), v3(-1, 0, 0)), 0, INFINITY, NULL, 0), 0);
}

Test(grid, dda_ray_starting_on_a_wall_starts_in_the_cell_it_goes_into)
{
    /* On the wall x = 1: going +x it starts in (1, 0), going −x in (0, 0). */
    const int up[][3] = {{1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
    assert_walk(make_ray(v3(1, 0.5, 0.5), v3(1, 0, 0)), 0, INFINITY, up, 3);
    const int down[][3] = {{0, 0, 0}};
    assert_walk(make_ray(v3(1, 0.5, 0.5), v3(-1, 0, 0)), 0, INFINITY, down, 1);
    /* Running inside the wall y = 2 (d.y = 0): the cells above it. */
    const int along[][3] = {{0, 2, 0}, {1, 2, 0}, {2, 2, 0}, {3, 2, 0}};
    assert_walk(make_ray(v3(0.5, 2, 0.5), v3(1, 0, 0)), 0, INFINITY, along, 4);
}

Test(grid, dda_stops_at_the_cell_holding_t_max_and_starts_at_t_min)
{
    /* +x from x = 0.5: cell 2 is entered at t = 1.5 and left at 2.5. */
    ray r = make_ray(v3(0.5, 0.5, 0.5), v3(1, 0, 0));
    const int three[][3] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    assert_walk(r, 0, 1.7, three, 3);
    /* t_max = 1.5 is on the wall: the cell below it is the last (a hit at
     * t = 1.5 is listed there too, its box being padded). */
    assert_walk(r, 0, 1.5, three, 2);
    /* t_min = 1.7: the walk starts in cell 2. */
    const int late[][3] = {{2, 0, 0}, {3, 0, 0}};
    assert_walk(r, 1.7, INFINITY, late, 2);
}

/* ---------------------------------------------------------------- mailbox */

Test(grid, mailbox_remembers_and_may_forget_but_never_invents)
{
    mailbox m;
    mailbox_init(&m);
    cr_assert_not(mailbox_seen(&m, 5));
    cr_assert(mailbox_seen(&m, 5));
    cr_assert_not(mailbox_seen(&m, 0)); /* no slot starts out holding item 0 */
    cr_assert_not(mailbox_seen(&m, 5 + MAILBOX_SIZE)); /* same slot: evicts 5 */
    cr_assert_not(mailbox_seen(&m, 5));                /* forgotten: tested again */
    cr_assert(mailbox_seen(&m, 0));
}

/* ---------------------------------------------------------------- figures and counters */

/* Two boxes along x: A = [0, 0.5] (item 0) and B = [2.5, 4] (item 1), both
 * [0,1] in y and z.  Hetero, D = 2: 4 cells asked, V = 4, side 1: a
 * 4 x 1 x 1 grid of unit cells (the padding is 1e-9 of the scene).  A lies
 * in cell 0, B in cells 2 and 3: 3 references, cell 1 empty. */
static const accel_items *two_boxes(check_boxes *bs)
{
    const aabb solids[] = {check_box3(0, 0, 0, 0.5, 1, 1), check_box3(2.5, 0, 0, 4, 1, 1)};
    return check_boxes_make(bs, solids, 2, true);
}

Test(grid, figures_of_two_boxes)
{
    check_boxes bs;
    const accel_items *items = two_boxes(&bs);
    grid_params p = {GRID_RES_HETERO, 2, 512};
    accel_info info;
    memset(&info, 0, sizeof info);
    void *g = grid_method.build(items, &p, &info);
    cr_assert_not_null(g);
    cr_assert_str_eq(info.shape, "4 x 1 x 1 cells");
    cr_assert_eq(info.nodes, 4);
    cr_assert_eq(info.leaves, 4);
    cr_assert_eq(info.empty, 1);
    cr_assert_eq(info.refs, 3);
    cr_assert_eq(info.depth, 1);
    grid_method.destroy(g);
}

/* Runs one nearest query; returns the item (−1: none) and its t. */
static int nearest(const accel *a, ray r, double *t, stats *st)
{
    accel_hit ah;
    accel_hit_init(&ah, INFINITY);
    if (!a->method.nearest(a->structure, a->items, r, 1e-12, INFINITY, &ah, st))
        return -1;
    *t = ah.h.t;
    return ah.item;
}

Test(grid, walk_stops_in_the_cell_of_the_hit)
{
    check_boxes bs;
    accel a;
    grid_params p = {GRID_RES_HETERO, 2, 512};
    accel_method m = grid_method;
    m.params = &p;
    cr_assert_eq(accel_build(&m, two_boxes(&bs), &a), 0);
    stats st;
    double t;

    /* From x = 1.2 along +x: cell 1 (empty), cell 2 where B is entered at
     * x = 2.5 (t = 1.3) before the cell's exit (x = 3): 2 cells, 1 test. */
    memset(&st, 0, sizeof st);
    cr_assert_eq(nearest(&a, make_ray(v3(1.2, 0.5, 0.5), v3(1, 0, 0)), &t, &st), 1);
    cr_assert_float_eq(t, 1.3, 1e-12);
    cr_assert_eq(st.c[ST_TRAVERSAL_STEPS], 2);
    cr_assert_eq(st.c[ST_ISECT_TESTS], 1);

    /* From x = −1 along +x: A at t = 1, in cell 0: B is never tested. */
    memset(&st, 0, sizeof st);
    cr_assert_eq(nearest(&a, make_ray(v3(-1, 0.5, 0.5), v3(1, 0, 0)), &t, &st), 0);
    cr_assert_float_eq(t, 1, 1e-12);
    cr_assert_eq(st.c[ST_TRAVERSAL_STEPS], 1);
    cr_assert_eq(st.c[ST_ISECT_TESTS], 1);

    /* Missing the grid: no cell, no test. */
    memset(&st, 0, sizeof st);
    cr_assert_eq(nearest(&a, make_ray(v3(-1, 3, 0.5), v3(1, 0, 0)), &t, &st), -1);
    cr_assert_eq(st.c[ST_TRAVERSAL_STEPS], 0);
    cr_assert_eq(st.c[ST_ISECT_TESTS], 0);
    accel_free(&a);
}

Test(grid, mailbox_tests_an_item_once_per_ray)
{
    check_boxes bs;
    accel a;
    grid_params p = {GRID_RES_HETERO, 2, 512};
    accel_method m = grid_method;
    m.params = &p;
    cr_assert_eq(accel_build(&m, two_boxes(&bs), &a), 0);
    stats st;
    memset(&st, 0, sizeof st);
    double t;
    /* From x = 3.2 along −x, inside B: cell 3 tests B and finds its far
     * wall x = 2.5 at t = 0.7, beyond cell 3's exit (x = 3, t = 0.2), so
     * the walk goes on into cell 2, which lists B again: the mailbox skips
     * it, and the hit (t = 0.7 before cell 2's exit at t = 1.2) ends the
     * walk.  2 cells, 1 test. */
    cr_assert_eq(nearest(&a, make_ray(v3(3.2, 0.5, 0.5), v3(-1, 0, 0)), &t, &st), 1);
    cr_assert_float_eq(t, 0.7, 1e-12);
    cr_assert_eq(st.c[ST_TRAVERSAL_STEPS], 2);
    cr_assert_eq(st.c[ST_ISECT_TESTS], 1);
    /* The shadow ray the same way. */
    memset(&st, 0, sizeof st);
    cr_assert(a.method.any(a.structure, a.items, make_ray(v3(3.2, 0.5, 0.5), v3(-1, 0, 0)), 1e-12, INFINITY, &st));
    cr_assert_eq(st.c[ST_ISECT_TESTS], 1);
    /* A shadow ray that ends before B: t_max = 0.1 stops it in cell 3. */
    memset(&st, 0, sizeof st);
    cr_assert_not(a.method.any(a.structure, a.items, make_ray(v3(3.2, 0.5, 0.5), v3(-1, 0, 0)), 1e-12, 0.1, &st));
    cr_assert_eq(st.c[ST_TRAVERSAL_STEPS], 1);
    accel_free(&a);
}

Test(grid, tie_on_a_cell_wall_goes_to_the_lower_item)
{
    /* Item 1 = [0.25, 1] (the ray starts inside it and leaves at x = 1)
     * and item 0 = [1, 2] (entered at x = 1): both hit at t = 0.5, on the
     * wall between cells 0 and 1.  The walk finds item 1 in cell 0 with
     * t = the cell's exit and stops there; item 0 must have been tested in
     * cell 0 already (its padded box reaches into it), and wins the tie as
     * it does in the linear search. */
    check_boxes bs;
    const aabb solids[] = {check_box3(1, 0, 0, 2, 1, 1), check_box3(0.25, 0, 0, 1, 1, 1), check_box3(0, 0, 0, 4, 0.1, 0.1)};
    const accel_items *items = check_boxes_make(&bs, solids, 3, true);
    grid_params p = {GRID_RES_REGULAR, 4 / cbrt(3), 512}; /* 4 x 4 x 4 unit cells in x */
    accel_method m = grid_method;
    m.params = &p;
    accel a;
    cr_assert_eq(accel_build(&m, items, &a), 0);
    cr_assert_str_eq(a.info.shape, "4 x 4 x 4 cells");
    stats st;
    memset(&st, 0, sizeof st);
    double t;
    cr_assert_eq(nearest(&a, make_ray(v3(0.5, 0.5, 0.5), v3(1, 0, 0)), &t, &st), 0);
    cr_assert_eq(t, 0.5);
    accel_free(&a);
    cr_assert_gt(check_against_brute(&m, items, 3, 2000), 0);
}

/* ---------------------------------------------------------------- against brute force */

static void check_rules(const accel_items *items, uint64_t seed, int nrays, bool expect_hits)
{
    const grid_params params[] = {
        {GRID_RES_HETERO, 2, 512}, {GRID_RES_WOO, 1, 512},  {GRID_RES_REGULAR, 2, 512},
        {GRID_RES_HETERO, 8, 16},  {GRID_RES_HETERO, 0.1, 512},
    };
    for (size_t i = 0; i < sizeof params / sizeof params[0]; i++) {
        accel_method m = grid_method;
        m.params = &params[i];
        int hits = check_against_brute(&m, items, seed + i, nrays);
        if (expect_hits)
            cr_assert_gt(hits, 0, "params %zu: no ray hit anything", i);
    }
    int hits = check_against_brute(&grid_method, items, seed, nrays); /* params NULL: the defaults */
    if (expect_hits)
        cr_assert_gt(hits, 0);
}

Test(grid, random_scenes_match_brute_force)
{
    for (uint64_t seed = 1; seed <= 3; seed++) {
        check_scene cs;
        const accel_items *items = check_scene_random(&cs, seed, 200, 200, 2);
        check_rules(items, seed * 100, 3000, true);
        check_scene_free(&cs);
    }
}

Test(grid, dense_scene_matches_brute_force)
{
    check_scene cs;
    const accel_items *items = check_scene_random(&cs, 9, 1000, 1000, 1);
    check_rules(items, 900, 2000, true);
    check_scene_free(&cs);
}

Test(grid, flat_scene_matches_brute_force)
{
    /* Triangles in the plane z = 0 and spheres centred on it: the grid is
     * one cell thick. */
    check_scene cs;
    check_scene_init(&cs);
    rng g;
    rng_seed(&g, 4, 1);
    for (int i = 0; i < 300; i++) {
        vec3 c = v3(check_uniform(&g, -3, 3), check_uniform(&g, -3, 3), 0);
        double s = check_uniform(&g, 0.05, 0.4);
        check_scene_add_triangle(&cs, v3(c.x - s, c.y, 0), v3(c.x + s, c.y - s, 0), v3(c.x, c.y + s, 0));
    }
    const accel_items *items = check_scene_items(&cs);
    accel_info info;
    memset(&info, 0, sizeof info);
    void *s = grid_method.build(items, NULL, &info);
    cr_assert_not_null(s);
    cr_assert(strstr(info.shape, "x 1 cells") != NULL, "a flat scene got %s", info.shape);
    grid_method.destroy(s);
    check_rules(items, 400, 3000, true);
    check_scene_free(&cs);
}

Test(grid, one_item_and_no_items)
{
    check_scene cs;
    check_scene_init(&cs);
    check_scene_add_sphere(&cs, v3(1, 2, 3), 0.5);
    check_rules(check_scene_items(&cs), 500, 2000, true);
    check_scene_free(&cs);

    check_scene_init(&cs);
    const accel_items *none = check_scene_items(&cs);
    cr_assert_eq(none->n, 0);
    accel_info info;
    memset(&info, 0, sizeof info);
    void *g = grid_method.build(none, NULL, &info);
    cr_assert_not_null(g);
    cr_assert_eq(info.refs, 0);
    stats st;
    memset(&st, 0, sizeof st);
    accel_hit ah;
    accel_hit_init(&ah, INFINITY);
    cr_assert_not(grid_method.nearest(g, none, make_ray(v3(0, 0, 0), v3(1, 0, 0)), 0, INFINITY, &ah, &st));
    cr_assert_not(grid_method.any(g, none, make_ray(v3(0, 0, 0), v3(1, 0, 0)), 0, INFINITY, &st));
    grid_method.destroy(g);
    check_scene_free(&cs);
}

/* A few huge triangles (the stadium) and 500 tiny spheres (the teapot) in
 * a small corner. */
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

Test(grid, teapot_in_a_stadium_matches_brute_force)
{
    check_scene cs;
    const accel_items *items = stadium(&cs, 6);
    check_rules(items, 600, 3000, true);
    check_scene_free(&cs);
}

/* ---------------------------------------------------------------- options */

Test(grid, options_set_defaults_and_parse)
{
    cli_option table[4];
    grid_params p;
    memset(&p, 0x55, sizeof p);
    int n = grid_add_options(table, 0, &p);
    cr_assert_eq(n, 2);
    grid_params d = grid_default_params();
    cr_assert(p.rule == d.rule && p.density == d.density && p.max_cells_axis == d.max_cells_axis);
    char *argv[] = {"08_grid", "--grid-res", "woo", "--grid-density=3.5", NULL};
    cli_program prog = {"08_grid", "test", "scene.nff", 0};
    cli_common common;
    cli_parse(4, argv, &prog, table, n, &common);
    cr_assert_eq(p.rule, GRID_RES_WOO);
    cr_assert_eq(p.density, 3.5);
}
