/* Known answers for cone.c: cylinders, cones and a frustum, each ray, t and
 * normal worked out by hand. */
#include <criterion/criterion.h>
#include <math.h>

#include "02_intersections/cone.h"
#include "testing.h"

#define EPS 1e-12
#define SENTINEL 42.0 /* what *t holds before a call that must not write it */

/* The cylinder of radius 1 around the y axis from y = 0 to y = 2. */
static bool cylinder(ray r, double t_min, double t_max, double *t)
{
    return cone_intersect(v3(0, 0, 0), 1, v3(0, 2, 0), 1, r, t_min, t_max, t);
}

/* The cone with its base (radius 1) at y = 0 and its tip at (0,1,0):
 * radius 1 − y. */
static bool cone(ray r, double t_min, double t_max, double *t)
{
    return cone_intersect(v3(0, 0, 0), 1, v3(0, 1, 0), 0, r, t_min, t_max, t);
}

Test(cone, cylinder_hit_from_outside)
{
    /* From (−5,1,0) along +x: the wall at x = −1, t = 4. */
    double t = SENTINEL;
    cr_assert(cylinder(make_ray(v3(-5, 1, 0), v3(1, 0, 0)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 4.0, EPS);
}

Test(cone, cylinder_tangent_ray)
{
    /* From (−5,1,1) along +x: q⊥ = (−5,0,1), d⊥ = (1,0,0), R = 1:
     * a = 1, b = −5, c = 25 + 1 − 1 = 25, b² − ac = 0: one root t = 5,
     * touching at (0,1,1). */
    double t = SENTINEL;
    cr_assert(cylinder(make_ray(v3(-5, 1, 1), v3(1, 0, 0)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 5.0, EPS);
}

Test(cone, cylinder_ray_from_inside_hits_far_wall)
{
    double t = SENTINEL;
    cr_assert(cylinder(make_ray(v3(0, 1, 0), v3(1, 0, 0)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 1.0, EPS);
    /* Off-centre from (0.6, 1, 0) along +z: the wall at z = 0.8. */
    cr_assert(cylinder(make_ray(v3(0.6, 1, 0), v3(0, 0, 1)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 0.8, EPS);
}

Test(cone, cylinder_misses)
{
    double t = SENTINEL;
    cr_assert_not(cylinder(make_ray(v3(-5, 1, 2), v3(1, 0, 0)), 0, INFINITY, &t), "passes beside it");
    cr_assert_not(cylinder(make_ray(v3(-5, 3, 0), v3(1, 0, 0)), 0, INFINITY, &t),
                  "meets the infinite cylinder above the apex disc");
    cr_assert_not(cylinder(make_ray(v3(-5, -0.001, 0), v3(1, 0, 0)), 0, INFINITY, &t), "just below the base");
    cr_assert_not(cylinder(make_ray(v3(5, 1, 0), v3(1, 0, 0)), 0, INFINITY, &t), "behind the origin");
    cr_assert_not(cylinder(make_ray(v3(0.5, 5, 0), v3(0, -1, 0)), 0, INFINITY, &t),
                  "along the axis, through both open ends");
    cr_assert_eq(t, SENTINEL);
}

Test(cone, cylinder_seen_through_open_end)
{
    /* From (0, 2.5, 0) along (1,−1,0)/√2: in through the open top at
     * (0.5, 2), onto the inside of the wall at (1, 1.5, 0): t = √2. */
    double t = SENTINEL, k = 1 / sqrt(2.0);
    cr_assert(cylinder(make_ray(v3(0, 2.5, 0), v3(k, -k, 0)), 0, INFINITY, &t));
    cr_assert_float_eq(t, sqrt(2.0), EPS);
}

Test(cone, interval_is_open)
{
    /* From (−5,1,0) along +x: the near wall at t = 4, the far wall at 6. */
    ray r = make_ray(v3(-5, 1, 0), v3(1, 0, 0));
    double t = SENTINEL;
    cr_assert_not(cylinder(r, 0, 4.0, &t));
    cr_assert_eq(t, SENTINEL);
    cr_assert(cylinder(r, 4.0, INFINITY, &t), "t_min = 4 leaves the far wall");
    cr_assert_float_eq(t, 6.0, EPS);
    cr_assert(cylinder(r, 0, 4.0 + 1e-9, &t));
    cr_assert_float_eq(t, 4.0, EPS);
    t = SENTINEL;
    cr_assert_not(cylinder(r, 6.0, INFINITY, &t));
    cr_assert_eq(t, SENTINEL);
}

Test(cone, direction_need_not_be_unit)
{
    double t = SENTINEL;
    cr_assert(cylinder(make_ray(v3(-5, 1, 0), v3(2, 0, 0)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 2.0, EPS);
}

Test(cone, cylinder_on_a_slanted_axis)
{
    /* Axis from 0 to (2,2,0), radius 1.  From (1,1,5) down −z: the top of
     * the wall above the axis' midpoint, t = 4.  From (4,−2,0) along
     * (−1,1,0)/√2 toward the midpoint (distance 3√2): t = 3√2 − 1. */
    double t = SENTINEL, k = 1 / sqrt(2.0);
    cr_assert(cone_intersect(v3(0, 0, 0), 1, v3(2, 2, 0), 1, make_ray(v3(1, 1, 5), v3(0, 0, -1)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 4.0, EPS);
    cr_assert(
        cone_intersect(v3(0, 0, 0), 1, v3(2, 2, 0), 1, make_ray(v3(4, -2, 0), v3(-k, k, 0)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 3 * sqrt(2.0) - 1, EPS);
    assert_vec3_eq(cone_normal(v3(0, 0, 0), 1, v3(2, 2, 0), 1, v3(1 + k, 1 - k, 0)), v3(k, -k, 0));
}

Test(cone, cone_hit_from_outside_and_inside)
{
    /* Radius 1 − y: at y = 0.5 the wall is at |x| = 0.5. */
    double t = SENTINEL;
    cr_assert(cone(make_ray(v3(-5, 0.5, 0), v3(1, 0, 0)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 4.5, EPS);
    cr_assert(cone(make_ray(v3(0, 0.5, 0), v3(1, 0, 0)), 0, INFINITY, &t), "from inside");
    cr_assert_float_eq(t, 0.5, EPS);
}

Test(cone, other_nappe_is_not_hit)
{
    /* At y = 1.5 the double cone x² + z² = (1 − y)² has radius 0.5, but that
     * is beyond the tip (h = 1.5 > 1). */
    double t = SENTINEL;
    cr_assert_not(cone(make_ray(v3(-5, 1.5, 0), v3(1, 0, 0)), 0, INFINITY, &t));
    cr_assert_eq(t, SENTINEL);
}

Test(cone, steep_ray_meets_both_nappes_keeps_the_real_one)
{
    /* Straight down x = 0.25 from y = 3: q⊥ = (0.25,0,0), d⊥ = 0, R0 = −2,
     * Rd = 1, so a = −1 (steeper than the wall), b = 2, c = −3.9375,
     * b² − ac = 0.0625: t = 1.75 (y = 1.25, the other nappe) and t = 2.25
     * (y = 0.75, the wall). */
    double t = SENTINEL;
    cr_assert(cone(make_ray(v3(0.25, 3, 0), v3(0, -1, 0)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 2.25, EPS);
    /* The same line upward from below the base: first the wall at y = 0.75. */
    cr_assert(cone(make_ray(v3(0.25, -1, 0), v3(0, 1, 0)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 1.75, EPS);
}

Test(cone, ray_parallel_to_the_wall_has_one_root)
{
    /* The wall line from (−1,0,0) to the tip has direction (1,1,0).  The
     * parallel ray from (−1.5,−1,0) along (1,1,0) enters through the open
     * base and leaves through the far wall: q⊥ = (−1.5,0,0), d⊥ = (1,0,0),
     * R0 = 2, Rd = −1, so a = 1 − 1 = 0, b = −1.5 + 2 = 0.5, c = 2.25 − 4:
     * the one root t = −c/(2b) = 1.75, at (0.25, 0.75, 0). */
    double t = SENTINEL;
    cr_assert(cone(make_ray(v3(-1.5, -1, 0), v3(1, 1, 0)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 1.75, EPS);
    /* The wall line itself (a = b = c = 0): lying in the surface, a miss. */
    t = SENTINEL;
    cr_assert_not(cone(make_ray(v3(-2, -1, 0), v3(1, 1, 0)), 0, INFINITY, &t));
    cr_assert_eq(t, SENTINEL);
}

Test(cone, ray_through_the_tip)
{
    /* Down the axis from (0,3,0): a = −1, b = 2, c = −4, b² − ac = 0, one
     * root t = 2 at the tip (h = 1). */
    double t = SENTINEL;
    cr_assert(cone(make_ray(v3(0, 3, 0), v3(0, -1, 0)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 2.0, EPS);
    assert_vec3_eq(cone_normal(v3(0, 0, 0), 1, v3(0, 1, 0), 0, v3(0, 1, 0)), v3(0, 1, 0));
}

Test(cone, frustum_and_funnel)
{
    /* Frustum along z: radius 2 at z = 0, 1 at z = 2, so 1.5 at z = 1;
     * from (5,0,1) along −x: t = 3.5. */
    double t = SENTINEL;
    cr_assert(cone_intersect(v3(0, 0, 0), 2, v3(0, 0, 2), 1, make_ray(v3(5, 0, 1), v3(-1, 0, 0)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 3.5, EPS);
    /* Funnel: radius 0 at the base z = 0, 1 at z = 1; 0.5 at z = 0.5. */
    cr_assert(
        cone_intersect(v3(0, 0, 0), 0, v3(0, 0, 1), 1, make_ray(v3(5, 0, 0.5), v3(-1, 0, 0)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 4.5, EPS);
}

Test(cone, normals_are_outward_and_unit)
{
    double k = 1 / sqrt(2.0);
    /* Cylinder: purely radial. */
    assert_vec3_eq(cone_normal(v3(0, 0, 0), 1, v3(0, 2, 0), 1, v3(-1, 1, 0)), v3(-1, 0, 0));
    assert_vec3_eq(cone_normal(v3(0, 0, 0), 1, v3(0, 2, 0), 1, v3(0.6, 0.5, 0.8)), v3(0.6, 0, 0.8));
    /* Cone radius 1 − y, slope 45°: radial (−1,0,0) tilted up toward the tip. */
    assert_vec3_eq(cone_normal(v3(0, 0, 0), 1, v3(0, 1, 0), 0, v3(-0.5, 0.5, 0)), v3(-k, k, 0));
    /* Frustum along z (radius 2 → 1 over length 2): (1,0,0) + (1/2)(0,0,1),
     * unit (2,0,1)/√5. */
    double s5 = sqrt(5.0);
    assert_vec3_eq(cone_normal(v3(0, 0, 0), 2, v3(0, 0, 2), 1, v3(1.5, 0, 1)), v3(2 / s5, 0, 1 / s5));
    /* Funnel opening toward the apex: leans back toward the base. */
    assert_vec3_eq(cone_normal(v3(0, 0, 0), 0, v3(0, 0, 1), 1, v3(0.5, 0, 0.5)), v3(k, 0, -k));
    assert_vec3_eq(cone_normal(v3(0, 0, 0), 0, v3(0, 0, 1), 1, v3(0, 0, 0)), v3(0, 0, -1));
}

Test(cone, degenerate_axis_never_hits)
{
    double t = SENTINEL;
    cr_assert_not(cone_intersect(v3(1, 1, 1), 1, v3(1, 1, 1), 1, make_ray(v3(-5, 1, 1), v3(1, 0, 0)), 0, INFINITY,
                                 &t));
    cr_assert_eq(t, SENTINEL);
}
