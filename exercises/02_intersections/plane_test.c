/* Known answers for plane.c: each plane, ray and t worked out by hand. */
#include <criterion/criterion.h>
#include <math.h>

#include "02_intersections/plane.h"
#include "testing.h"

#define EPS 1e-12
#define SENTINEL 42.0 /* what *t holds before a call that must not write it */

Test(plane, hit_in_front)
{
    /* z = −2 is p·(0,0,1) + 2 = 0; from the origin down −z:
     * t = −(0 + 2)/(−1) = 2. */
    double t = SENTINEL;
    cr_assert(plane_intersect(v3(0, 0, 1), 2, make_ray(v3(0, 0, 0), v3(0, 0, -1)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 2.0, EPS);
}

Test(plane, back_side_is_hit_too)
{
    /* From (0,0,−5) up +z to z = −2: t = −(−5 + 2)/1 = 3. */
    double t = SENTINEL;
    cr_assert(plane_intersect(v3(0, 0, 1), 2, make_ray(v3(0, 0, -5), v3(0, 0, 1)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 3.0, EPS);
}

Test(plane, oblique_ray)
{
    /* y = 1 is p·(0,1,0) − 1 = 0; d = (0.6, 0.8, 0): t = 1/0.8 = 1.25, at
     * the point (0.75, 1, 0). */
    double t = SENTINEL;
    ray r = make_ray(v3(0, 0, 0), v3(0.6, 0.8, 0));
    cr_assert(plane_intersect(v3(0, 1, 0), -1, r, 0, INFINITY, &t));
    cr_assert_float_eq(t, 1.25, EPS);
    cr_assert_float_eq(ray_at(r, t).x, 0.75, EPS);
}

Test(plane, normal_and_direction_need_not_be_unit)
{
    /* z = −2 written as p·(0,0,2) + 4 = 0, d = (0,0,−4): t = −4/(−8) = 0.5. */
    double t = SENTINEL;
    cr_assert(plane_intersect(v3(0, 0, 2), 4, make_ray(v3(0, 0, 0), v3(0, 0, -4)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 0.5, EPS);
}

Test(plane, tilted_plane)
{
    /* x + y + z = 3 through (1,1,1), n = (1,1,1)/√3, c = −3/√3; along
     * d = (1,0,0) from (0,1,1): x = 1 at t = 1. */
    double t = SENTINEL, k = 1 / sqrt(3.0);
    cr_assert(plane_intersect(v3(k, k, k), -3 * k, make_ray(v3(0, 1, 1), v3(1, 0, 0)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 1.0, EPS);
}

Test(plane, parallel_ray_misses)
{
    double t = SENTINEL;
    cr_assert_not(plane_intersect(v3(0, 0, 1), 2, make_ray(v3(0, 0, 0), v3(1, 0, 0)), 0, INFINITY, &t));
    cr_assert_not(plane_intersect(v3(0, 0, 1), 2, make_ray(v3(0, 0, 0), v3(0.6, -0.8, 0)), 0, INFINITY, &t));
    cr_assert_eq(t, SENTINEL);
}

Test(plane, ray_in_the_plane_misses)
{
    /* The ray runs inside z = −2: every t solves the equation, none counts. */
    double t = SENTINEL;
    cr_assert_not(plane_intersect(v3(0, 0, 1), 2, make_ray(v3(0, 0, -2), v3(1, 0, 0)), 0, INFINITY, &t));
    cr_assert_eq(t, SENTINEL);
}

Test(plane, plane_behind_origin_misses)
{
    /* z = −2 seen looking up +z from the origin: t = −2. */
    double t = SENTINEL;
    cr_assert_not(plane_intersect(v3(0, 0, 1), 2, make_ray(v3(0, 0, 0), v3(0, 0, 1)), 0, INFINITY, &t));
    cr_assert_eq(t, SENTINEL);
}

Test(plane, interval_is_open)
{
    /* The hit at t = 2 (z = −2 from the origin down −z). */
    ray r = make_ray(v3(0, 0, 0), v3(0, 0, -1));
    double t = SENTINEL;
    cr_assert_not(plane_intersect(v3(0, 0, 1), 2, r, 0, 2.0, &t), "t_max = t excludes it");
    cr_assert_not(plane_intersect(v3(0, 0, 1), 2, r, 2.0, INFINITY, &t), "t_min = t excludes it");
    cr_assert_eq(t, SENTINEL);
    cr_assert(plane_intersect(v3(0, 0, 1), 2, r, 2.0 - 1e-9, 2.0 + 1e-9, &t));
    cr_assert_float_eq(t, 2.0, EPS);
}
