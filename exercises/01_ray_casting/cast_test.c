/* Known answers for cast.c: which sphere a ray sees, worked out by hand. */
#include <criterion/criterion.h>
#include <math.h>

#include "01_ray_casting/cast.h"
#include "testing.h"

#define EPS 1e-12

static scene s;

static void setup(void)
{
    scene_init(&s);
    scene_add_material(&s, (material){.color = {1, 0, 0}});
}

static void teardown(void) { scene_free(&s); }

/* A sphere of radius r centred on the -z axis at depth z. */
static int add_sphere_at(double z, double r)
{
    primitive p = {.kind = PRIM_SPHERE, .material = 0, .u.sphere = {v3(0, 0, -z), r}};
    return scene_add_prim(&s, p);
}

static const ray DOWN = {{0, 0, 0}, {0, 0, -1}, 0};

/* What the ray from the origin down -z sees in (0, t_max): the sphere's
 * index, or -1 for a miss (then *t is left as it was). */
static int seen(double t_max, double *t, stats *st)
{
    int prim = -1;
    return cast_nearest_sphere(&s, DOWN, 0, t_max, t, &prim, st) ? prim : -1;
}

TestSuite(cast, .init = setup, .fini = teardown);

Test(cast, the_nearest_sphere_wins_whatever_the_order)
{
    /* Spheres at depth 10 (t = 9), 4 (t = 3) and 7 (t = 6), radius 1, in
     * that order: the second one is seen, at t = 3. */
    add_sphere_at(10, 1);
    add_sphere_at(4, 1);
    add_sphere_at(7, 1);
    double t = -1;
    stats st = {0};
    cr_assert_eq(seen(INFINITY, &t, &st), 1);
    cr_assert_float_eq(t, 3, EPS);
    cr_assert_eq(st.c[ST_ISECT_TESTS], 3, "every sphere is tested once");
}

Test(cast, the_first_sphere_in_the_file_is_not_always_the_nearest)
{
    /* The nearer sphere last: depth 8 (t = 7) first, depth 3 (t = 2.5, radius 0.5) last. */
    add_sphere_at(8, 1);
    add_sphere_at(3, 0.5);
    double t = -1;
    stats st = {0};
    cr_assert_eq(seen(INFINITY, &t, &st), 1);
    cr_assert_float_eq(t, 2.5, EPS);
}

Test(cast, a_sphere_beyond_t_max_is_not_seen)
{
    /* Depth 5 (t = 4) only: with t_max = 4 the open interval (0, 4) misses it. */
    add_sphere_at(5, 1);
    double t = 42;
    int prim = 42;
    stats st = {0};
    cr_assert_not(cast_nearest_sphere(&s, DOWN, 0, 4, &t, &prim, &st));
    cr_assert_float_eq(t, 42, 0, "a miss writes nothing");
    cr_assert_eq(prim, 42);
    cr_assert_eq(seen(4.5, &t, &st), 0);
    cr_assert_float_eq(t, 4, EPS);
}

Test(cast, the_eye_inside_a_sphere_sees_what_is_nearer_first)
{
    /* The eye inside a big sphere (centre depth 0, radius 20: far wall at
     * t = 20) with a small one at depth 6 (t = 5) in front: the small one. */
    add_sphere_at(0, 20);
    add_sphere_at(6, 1);
    double t = -1;
    stats st = {0};
    cr_assert_eq(seen(INFINITY, &t, &st), 1);
    cr_assert_float_eq(t, 5, EPS);
}

Test(cast, no_sphere_no_hit)
{
    double t = 42;
    int prim = 42;
    stats st = {0};
    cr_assert_not(cast_nearest_sphere(&s, DOWN, 0, INFINITY, &t, &prim, &st));
    cr_assert_eq(prim, 42);
    add_sphere_at(-5, 1); /* behind the eye */
    cr_assert_eq(seen(INFINITY, &t, &st), -1);
}
