/* accel_test.c · what every acceleration structure relies on (common/accel.h):
 * boxes, the padding, the tie rule of accel_try, the linear search, and the
 * --accel option's choice.  The slab test is a lesson: 08_grid/slab_test.c. */
#include <criterion/criterion.h>
#include <criterion/redirect.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "accel.h"

/* ---------------------------------------------------------------- boxes */

static aabb box(double x0, double y0, double z0, double x1, double y1, double z1)
{
    return (aabb){v3(x0, y0, z0), v3(x1, y1, z1)};
}

Test(accel, union_area_and_the_empty_box)
{
    aabb e = aabb_empty();
    cr_assert(aabb_is_empty(e));
    cr_assert_eq(aabb_area(e), 0);
    aabb a = box(0, 0, 0, 1, 2, 3), b = box(-1, 1, 1, 0.5, 4, 2);
    cr_assert_eq(aabb_area(a), 2 * (1 * 2 + 2 * 3 + 3 * 1)); /* 22 */
    aabb u = aabb_union(a, b);
    cr_assert(u.lo.x == -1 && u.lo.y == 0 && u.lo.z == 0 && u.hi.x == 1 && u.hi.y == 4 && u.hi.z == 3);
    aabb same = aabb_union(e, a);
    cr_assert(memcmp(&same, &a, sizeof a) == 0, "the empty box is the union's identity");
}

Test(accel, padding_is_relative_to_the_largest_coordinate)
{
    aabb scene = box(-1000, 0, 0, 10, 1, 1);
    aabb b = box(0, 0, 0, 1, 1, 1);
    aabb p = accel_pad(b, scene);
    double m = ACCEL_PAD * 1000;
    cr_assert(p.lo.x == -m && p.hi.x == 1 + m && p.lo.y == -m && p.hi.z == 1 + m, "pad %g", p.hi.x - 1);
    /* a box larger than the scale pads by its own magnitude */
    aabb big = box(0, 0, 0, 1e6, 1, 1), q = accel_pad(big, b);
    cr_assert(q.hi.x == 1e6 + ACCEL_PAD * 1e6);
    cr_assert(aabb_is_empty(accel_pad(aabb_empty(), scene)), "an empty box stays empty");
}

/* ---------------------------------------------------------------- items: spheres on the x axis */

typedef struct {
    vec3 c[8];
    double r[8];
    aabb box[8];
    int n;
} balls;

/* A unit-direction sphere test (t of the near root, else the far one). */
static bool ball_test(const void *ctx, int item, ray r, double t_min, double t_max, accel_hit *ah, stats *st)
{
    const balls *b = ctx;
    st->c[ST_ISECT_TESTS]++;
    vec3 oc = v3_sub(r.o, b->c[item]);
    double bq = v3_dot(oc, r.d), cq = v3_dot(oc, oc) - b->r[item] * b->r[item], disc = bq * bq - cq;
    if (disc < 0)
        return false;
    double s = sqrt(disc), t = -bq - s;
    if (!(t > t_min && t < t_max))
        t = -bq + s;
    if (!(t > t_min && t < t_max))
        return false;
    ah->h.t = t;
    ah->h.prim = 100 + item;
    ah->pending = false;
    return true;
}

static accel_items balls_items(balls *b)
{
    accel_items it = {.n = b->n, .box = b->box, .test = ball_test, .ctx = b, .bounds = aabb_empty()};
    for (int i = 0; i < b->n; i++) {
        vec3 rr = v3(b->r[i], b->r[i], b->r[i]);
        b->box[i] = (aabb){v3_sub(b->c[i], rr), v3_add(b->c[i], rr)};
        it.bounds = aabb_union(it.bounds, b->box[i]);
    }
    return it;
}

Test(accel, try_keeps_the_nearest_and_at_equal_t_the_lowest_item)
{
    /* items 0 and 2 are the same sphere (equal t), item 1 is farther */
    balls b = {.c = {v3(5, 0, 0), v3(9, 0, 0), v3(5, 0, 0)}, .r = {1, 1, 1}, .n = 3};
    accel_items it = balls_items(&b);
    ray r = {v3(0, 0, 0), v3(1, 0, 0), 0};
    stats st;
    memset(&st, 0, sizeof st);
    accel_hit ah;
    accel_hit_init(&ah, INFINITY);
    /* tried in the order a structure might: 2, then 1, then 0 */
    cr_assert(accel_try(&it, 2, r, 0, &ah, &st));
    cr_assert(ah.item == 2 && ah.h.t == 4);
    cr_assert_not(accel_try(&it, 1, r, 0, &ah, &st), "a farther hit does not replace a nearer one");
    cr_assert(accel_try(&it, 0, r, 0, &ah, &st), "an equal t with a lower item does");
    cr_assert(ah.item == 0 && ah.h.t == 4 && ah.h.prim == 100);
    cr_assert_not(accel_try(&it, 2, r, 0, &ah, &st), "and the higher item cannot take it back");
    cr_assert_eq(ah.item, 0);
    cr_assert_eq(st.c[ST_ISECT_TESTS], 4, "every try is one test");
    /* accel_t_end: the interval ends just above the best t once there is one */
    cr_assert_eq(accel_t_end(&ah), nextafter(4.0, INFINITY));
    accel_hit none;
    accel_hit_init(&none, 7);
    cr_assert_eq(accel_t_end(&none), 7);
}

Test(accel, the_linear_search_through_the_interface)
{
    balls b = {.c = {v3(9, 0, 0), v3(5, 0, 0), v3(5, 3, 0), v3(-5, 0, 0)}, .r = {1, 1, 1, 1}, .n = 4};
    accel_items it = balls_items(&b);
    accel a;
    cr_assert_eq(accel_build(&accel_none, &it, &a), 0);
    stats st;
    memset(&st, 0, sizeof st);
    hit h;
    ray r = {v3(0, 0, 0), v3(1, 0, 0), 0};
    cr_assert(accel_nearest(&a, r, 0, INFINITY, &h, &st));
    cr_assert(h.t == 4 && h.prim == 101, "t %g prim %d", h.t, h.prim);
    cr_assert_not(accel_nearest(&a, r, 0, 3.5, &h, &st), "nothing before t = 3.5");
    cr_assert(accel_any(&a, r, 0, INFINITY, &st));
    cr_assert_not(accel_any(&a, r, 0, 3.9, &st), "the shadow ray ends before the first ball");
    cr_assert(accel_any(&a, (ray){v3(0, 0, 0), v3(-1, 0, 0), 0}, 0, INFINITY, &st), "the ball behind");
    cr_assert_eq(st.c[ST_QUERIES], 5, "every query counted");
    accel_free(&a);
}

/* ---------------------------------------------------------------- --accel */

static const accel_method fake_grid = {"grid", "08_grid", NULL, NULL, NULL, NULL, NULL};
static const accel_method fake_bvh = {"bvh", "09_bvh", NULL, NULL, NULL, NULL, NULL};

static int choose(const char *value, int items, const accel_method **out)
{
    cli_option table[4];
    accel_cli c;
    int n = accel_add_options(table, 0, &c);
    cr_assert_eq(n, 1);
    cr_assert_str_eq(table[0].name, "accel");
    if (value) {
        /* what the command-line parser does for a choice option */
        int k = -1;
        for (int i = 0; table[0].choices[i]; i++)
            if (strcmp(table[0].choices[i], value) == 0)
                k = i;
        cr_assert_geq(k, 0, "%s is a choice", value);
        c.choice = k;
    }
    const accel_method *const methods[] = {&accel_none, &fake_grid, &fake_bvh};
    return accel_apply_options(&c, methods, 3, items, "09_bvh", out);
}

Test(accel, auto_is_none_below_the_threshold_and_the_stage_s_own_from_it)
{
    const accel_method *m = NULL;
    cr_assert_eq(choose(NULL, ACCEL_AUTO_MIN_ITEMS - 1, &m), 0);
    cr_assert_eq(m, &accel_none);
    cr_assert_eq(choose(NULL, ACCEL_AUTO_MIN_ITEMS, &m), 0);
    cr_assert_eq(m, &fake_bvh, "the stage's last method");
    cr_assert_eq(choose("grid", 1, &m), 0);
    cr_assert_eq(m, &fake_grid, "an explicit choice is kept, however small the scene");
}

Test(accel, a_later_stage_s_structure_is_refused_by_name, .init = cr_redirect_stderr)
{
    const accel_method *m = NULL;
    cr_assert_eq(choose("kdtree", 100, &m), 2);
    fflush(stderr);
    cr_assert_stderr_eq_str("09_bvh: --accel kdtree: the kdtree is introduced in stage 10_kdtree\n"
                            "try '09_bvh --help'\n");
}
