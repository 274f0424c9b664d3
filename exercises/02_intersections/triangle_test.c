/* Known answers for triangle.c: each triangle, ray, t and (β, γ) worked out
 * by hand.  p = (1 − β − γ) a + β b + γ c. */
#include <criterion/criterion.h>
#include <math.h>

#include "02_intersections/triangle.h"
#include "testing.h"

#define EPS 1e-12
#define SENTINEL 42.0 /* what outputs hold before a call that must not write them */

/* The unit right triangle in z = 0: a = 0, b = (1,0,0), c = (0,1,0), so a
 * point (x, y, 0) has β = x, γ = y. */
static const vec3 A = {0, 0, 0}, B = {1, 0, 0}, C = {0, 1, 0};

/* Shoots from (x, y, 1) down −z onto the unit triangle: t = 1 when it hits. */
static bool shoot_down(double x, double y, double *t, double *beta, double *gamma)
{
    return triangle_intersect(A, B, C, make_ray(v3(x, y, 1), v3(0, 0, -1)), 0, INFINITY, t, beta, gamma);
}

Test(triangle, hit_gives_t_and_barycentrics)
{
    double t = SENTINEL, beta = SENTINEL, gamma = SENTINEL;
    cr_assert(shoot_down(0.25, 0.5, &t, &beta, &gamma));
    cr_assert_float_eq(t, 1.0, EPS);
    cr_assert_float_eq(beta, 0.25, EPS);
    cr_assert_float_eq(gamma, 0.5, EPS);
}

Test(triangle, back_side_is_hit_too)
{
    double t = SENTINEL, beta = SENTINEL, gamma = SENTINEL;
    cr_assert(triangle_intersect(A, B, C, make_ray(v3(0.125, 0.25, -3), v3(0, 0, 1)), 0, INFINITY, &t, &beta,
                                 &gamma));
    cr_assert_float_eq(t, 3.0, EPS);
    cr_assert_float_eq(beta, 0.125, EPS);
    cr_assert_float_eq(gamma, 0.25, EPS);
}

Test(triangle, slanted_triangle_hit_at_centroid)
{
    /* a, b, c on the three axes: the plane x + y + z = 1; the ray from the
     * origin along (1,1,1)/√3 meets it at the centroid (⅓,⅓,⅓), t = 1/√3,
     * β = γ = ⅓.  Every |normal| component ties: x is dropped. */
    double t = SENTINEL, beta = SENTINEL, gamma = SENTINEL, k = 1 / sqrt(3.0);
    cr_assert(triangle_intersect(v3(1, 0, 0), v3(0, 1, 0), v3(0, 0, 1), make_ray(v3(0, 0, 0), v3(k, k, k)), 0,
                                 INFINITY, &t, &beta, &gamma));
    cr_assert_float_eq(t, k, EPS);
    cr_assert_float_eq(beta, 1.0 / 3, EPS);
    cr_assert_float_eq(gamma, 1.0 / 3, EPS);
}

Test(triangle, projection_drops_x_and_y)
{
    double t = SENTINEL, beta = SENTINEL, gamma = SENTINEL;
    /* In the plane x = 2: a = (2,0,0), b = (2,1,0), c = (2,0,1); from
     * (0, 0.2, 0.3) along +x: t = 2, β = 0.2, γ = 0.3 (normal along x). */
    cr_assert(triangle_intersect(v3(2, 0, 0), v3(2, 1, 0), v3(2, 0, 1), make_ray(v3(0, 0.2, 0.3), v3(1, 0, 0)), 0,
                                 INFINITY, &t, &beta, &gamma));
    cr_assert_float_eq(t, 2.0, EPS);
    cr_assert_float_eq(beta, 0.2, EPS);
    cr_assert_float_eq(gamma, 0.3, EPS);
    /* In the plane y = −3: a = (0,−3,0), b = (0,−3,2), c = (2,−3,0); from
     * (0.5, 0, 0.5) along −y: t = 3, p − a = (0.5, 0, 0.5) = β (0,0,2) + γ (2,0,0),
     * β = γ = 0.25 (normal along y). */
    cr_assert(triangle_intersect(v3(0, -3, 0), v3(0, -3, 2), v3(2, -3, 0), make_ray(v3(0.5, 0, 0.5), v3(0, -1, 0)),
                                 0, INFINITY, &t, &beta, &gamma));
    cr_assert_float_eq(t, 3.0, EPS);
    cr_assert_float_eq(beta, 0.25, EPS);
    cr_assert_float_eq(gamma, 0.25, EPS);
}

Test(triangle, outside_misses_and_writes_nothing)
{
    double t = SENTINEL, beta = SENTINEL, gamma = SENTINEL;
    cr_assert_not(shoot_down(0.6, 0.6, &t, &beta, &gamma), "β + γ = 1.2 > 1");
    cr_assert_not(shoot_down(-0.1, 0.5, &t, &beta, &gamma), "β = −0.1 < 0");
    cr_assert_not(shoot_down(0.5, -0.1, &t, &beta, &gamma), "γ = −0.1 < 0");
    cr_assert_not(shoot_down(0.5, -1e-9, &t, &beta, &gamma), "just below the edge γ = 0");
    cr_assert_eq(t, SENTINEL);
    cr_assert_eq(beta, SENTINEL);
    cr_assert_eq(gamma, SENTINEL);
}

Test(triangle, points_on_edges_are_inside)
{
    double t = SENTINEL, beta = SENTINEL, gamma = SENTINEL;
    cr_assert(shoot_down(0.5, 0, &t, &beta, &gamma), "edge ab, γ = 0");
    cr_assert_float_eq(gamma, 0.0, EPS);
    cr_assert(shoot_down(0, 0.5, &t, &beta, &gamma), "edge ac, β = 0");
    cr_assert_float_eq(beta, 0.0, EPS);
    cr_assert(shoot_down(0.5, 0.5, &t, &beta, &gamma), "edge bc, β + γ = 1");
    cr_assert_float_eq(beta, 0.5, EPS);
    cr_assert_float_eq(gamma, 0.5, EPS);
}

Test(triangle, points_on_vertices_are_inside)
{
    double t = SENTINEL, beta = SENTINEL, gamma = SENTINEL;
    cr_assert(shoot_down(0, 0, &t, &beta, &gamma));
    cr_assert(beta == 0 && gamma == 0, "at a: β = γ = 0, got %g %g", beta, gamma);
    cr_assert(shoot_down(1, 0, &t, &beta, &gamma));
    cr_assert(beta == 1 && gamma == 0, "at b: β = 1, γ = 0, got %g %g", beta, gamma);
    cr_assert(shoot_down(0, 1, &t, &beta, &gamma));
    cr_assert(beta == 0 && gamma == 1, "at c: β = 0, γ = 1, got %g %g", beta, gamma);
}

Test(triangle, parallel_ray_and_ray_in_plane_miss)
{
    double t = SENTINEL, beta = SENTINEL, gamma = SENTINEL;
    cr_assert_not(triangle_intersect(A, B, C, make_ray(v3(0.2, 0.2, 1), v3(1, 0, 0)), 0, INFINITY, &t, &beta,
                                     &gamma));
    /* Runs through the triangle's interior, inside its plane. */
    cr_assert_not(triangle_intersect(A, B, C, make_ray(v3(-1, 0.25, 0), v3(1, 0, 0)), 0, INFINITY, &t, &beta,
                                     &gamma));
    cr_assert_eq(t, SENTINEL);
}

Test(triangle, triangle_behind_origin_misses)
{
    double t = SENTINEL, beta = SENTINEL, gamma = SENTINEL;
    cr_assert_not(triangle_intersect(A, B, C, make_ray(v3(0.25, 0.25, 1), v3(0, 0, 1)), 0, INFINITY, &t, &beta,
                                     &gamma));
    cr_assert_eq(t, SENTINEL);
}

Test(triangle, zero_area_triangles_never_hit)
{
    double t = SENTINEL, beta = SENTINEL, gamma = SENTINEL;
    ray r = make_ray(v3(1, 1, 1), v3(0, 0, -1));
    cr_assert_not(triangle_intersect(v3(0, 0, 0), v3(1, 1, 0), v3(2, 2, 0), r, 0, INFINITY, &t, &beta, &gamma),
                  "collinear vertices, the ray through the middle one");
    cr_assert_not(triangle_intersect(v3(1, 1, 0), v3(1, 1, 0), v3(2, 0, 0), r, 0, INFINITY, &t, &beta, &gamma),
                  "a repeated vertex, the ray through it");
    cr_assert_not(triangle_intersect(v3(1, 1, 0), v3(1, 1, 0), v3(1, 1, 0), r, 0, INFINITY, &t, &beta, &gamma),
                  "a point");
    cr_assert_eq(t, SENTINEL);
}

Test(triangle, interval_is_open)
{
    ray r = make_ray(v3(0.25, 0.25, 1), v3(0, 0, -1)); /* hits at t = 1 */
    double t = SENTINEL, beta = SENTINEL, gamma = SENTINEL;
    cr_assert_not(triangle_intersect(A, B, C, r, 0, 1.0, &t, &beta, &gamma));
    cr_assert_not(triangle_intersect(A, B, C, r, 1.0, INFINITY, &t, &beta, &gamma));
    cr_assert_eq(t, SENTINEL);
    cr_assert(triangle_intersect(A, B, C, r, 0, 1.0 + 1e-9, &t, &beta, &gamma));
    cr_assert_float_eq(t, 1.0, EPS);
}

Test(triangle, barycentric_of_a_point)
{
    /* a = (1,1,5), b = (3,1,5), c = (1,5,5) in z = 5: p = (2, 2, 5) has
     * p − a = (1,1) = β (2,0) + γ (0,4): β = 0.5, γ = 0.25. */
    double beta = SENTINEL, gamma = SENTINEL;
    cr_assert(triangle_barycentric(v3(1, 1, 5), v3(3, 1, 5), v3(1, 5, 5), v3(2, 2, 5), 2, &beta, &gamma));
    cr_assert_float_eq(beta, 0.5, EPS);
    cr_assert_float_eq(gamma, 0.25, EPS);
    /* Outside: p = (0, 0, 5) has β = −0.5, γ = −0.25. */
    cr_assert(triangle_barycentric(v3(1, 1, 5), v3(3, 1, 5), v3(1, 5, 5), v3(0, 0, 5), 2, &beta, &gamma));
    cr_assert_float_eq(beta, -0.5, EPS);
    cr_assert_float_eq(gamma, -0.25, EPS);
}

Test(triangle, barycentric_of_edge_on_projection_fails)
{
    /* A triangle in z = 5 seen along x (dropping x) is a line segment. */
    double beta = SENTINEL, gamma = SENTINEL;
    cr_assert_not(triangle_barycentric(v3(1, 1, 5), v3(3, 1, 5), v3(1, 5, 5), v3(2, 2, 5), 0, &beta, &gamma));
    cr_assert_eq(beta, SENTINEL);
    cr_assert_eq(gamma, SENTINEL);
}
