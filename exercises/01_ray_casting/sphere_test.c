/* Known answers for sphere.c: each ray, sphere and t worked out by hand. */
#include <criterion/criterion.h>
#include <math.h>

#include "01_ray_casting/sphere.h"
#include "testing.h"

#define EPS 1e-12
#define SENTINEL 42.0 /* what *t holds before a call that must not write it */

Test(sphere, hit_in_front_gives_nearer_root)
{
    /* Centre (0,0,−5), R = 1, ray down −z from the origin: |−t + 5| = 1,
     * t = 4 (front) and 6 (back). */
    double t = SENTINEL;
    cr_assert(sphere_intersect(v3(0, 0, -5), 1, make_ray(v3(0, 0, 0), v3(0, 0, -1)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 4.0, EPS);
}

Test(sphere, off_centre_hit)
{
    /* Centre (0,0,−5), R = 1, ray from (0.6,0,0) down −z: the chord at
     * x = 0.6 has half-length √(1 − 0.36) = 0.8, so t = 5 − 0.8 = 4.2. */
    double t = SENTINEL;
    cr_assert(sphere_intersect(v3(0, 0, -5), 1, make_ray(v3(0.6, 0, 0), v3(0, 0, -1)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 4.2, EPS);
}

Test(sphere, miss_leaves_t_alone)
{
    double t = SENTINEL;
    cr_assert_not(sphere_intersect(v3(0, 0, -5), 1, make_ray(v3(0, 0, 0), v3(0, 1, 0)), 0, INFINITY, &t));
    /* A line passing at distance 1.5 from the centre. */
    cr_assert_not(sphere_intersect(v3(0, 0, -5), 1, make_ray(v3(1.5, 0, 0), v3(0, 0, -1)), 0, INFINITY, &t));
    cr_assert_eq(t, SENTINEL);
}

Test(sphere, tangent_ray_has_one_root)
{
    /* Centre (0,1,−5), R = 1, ray down −z from the origin: o − c = (0,−1,5),
     * a = 1, b = d·(o − c) = −5, c' = 1 + 25 − 1 = 25, b² − a c' = 0 exactly:
     * one root t = 5, touching at (0,0,−5). */
    double t = SENTINEL;
    cr_assert(sphere_intersect(v3(0, 1, -5), 1, make_ray(v3(0, 0, 0), v3(0, 0, -1)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 5.0, EPS);
}

Test(sphere, ray_from_inside_hits_far_side)
{
    /* Centre 0, R = 2, ray from the centre along +x: roots −2 and 2. */
    double t = SENTINEL;
    cr_assert(sphere_intersect(v3(0, 0, 0), 2, make_ray(v3(0, 0, 0), v3(1, 0, 0)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 2.0, EPS);
}

Test(sphere, sphere_behind_origin_misses)
{
    /* Centre (0,0,5): roots t = −4 and −6, both behind. */
    double t = SENTINEL;
    cr_assert_not(sphere_intersect(v3(0, 0, 5), 1, make_ray(v3(0, 0, 0), v3(0, 0, -1)), 0, INFINITY, &t));
    cr_assert_eq(t, SENTINEL);
}

Test(sphere, interval_is_open)
{
    /* Roots 4 and 6 (centre (0,0,−5), R = 1). */
    ray r = make_ray(v3(0, 0, 0), v3(0, 0, -1));
    double t = SENTINEL;
    cr_assert_not(sphere_intersect(v3(0, 0, -5), 1, r, 0, 4.0, &t), "t_max = 4 excludes the root 4");
    cr_assert_eq(t, SENTINEL);
    cr_assert(sphere_intersect(v3(0, 0, -5), 1, r, 0, 4.0 + 1e-9, &t));
    cr_assert_float_eq(t, 4.0, EPS);
    cr_assert(sphere_intersect(v3(0, 0, -5), 1, r, 4.0, INFINITY, &t), "t_min = 4 leaves the far root");
    cr_assert_float_eq(t, 6.0, EPS);
    t = SENTINEL;
    cr_assert_not(sphere_intersect(v3(0, 0, -5), 1, r, 6.0, INFINITY, &t));
    cr_assert_eq(t, SENTINEL);
}

Test(sphere, direction_need_not_be_unit)
{
    /* d = (0,0,−2): the front at distance 4 is reached at t = 2. */
    double t = SENTINEL;
    cr_assert(sphere_intersect(v3(0, 0, -5), 1, make_ray(v3(0, 0, 0), v3(0, 0, -2)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 2.0, EPS);
}

Test(sphere, normal_is_outward_and_unit)
{
    /* Centre (1,2,3), R = 2, the point c + 2 (0.6, 0, 0.8). */
    vec3 n = sphere_normal(v3(1, 2, 3), 2, v3(2.2, 2, 4.6));
    cr_assert_float_eq(n.x, 0.6, EPS);
    cr_assert_float_eq(n.y, 0.0, EPS);
    cr_assert_float_eq(n.z, 0.8, EPS);
    n = sphere_normal(v3(0, 0, -5), 1, v3(0, 0, -4));
    cr_assert_float_eq(n.z, 1.0, EPS, "the front of a sphere faces the viewer at the origin");
}
