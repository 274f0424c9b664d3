/* Known answers for implicit.c: a single ball (whose surface is a sphere of
 * known radius), two balls blending into a thin neck, the neck a coarse
 * march walks over, and random rays checked against a fine march. */
#include <criterion/criterion.h>
#include <math.h>

#include "07_surfaces/implicit.h"
#include "rng.h"
#include "testing.h"

#define EPS 1e-12
#define T_EPS 1e-9     /* the roots are bisected to the last bit; 1e-9 leaves room */
#define SENTINEL 42.0  /* what *t holds before a call that must not write it */
#define PI 3.14159265358979323846

/* A blob primitive over balls b[0 .. n-1], appended to s's balls. */
static primitive make_blob(scene *s, const blob_ball *b, int n, double threshold)
{
    int first = s->nballs;
    for (int k = 0; k < n; k++)
        cr_assert(scene_add_ball(s, b[k]) >= 0);
    primitive p = {.kind = PRIM_BLOB, .u.blob = {first, n, threshold}};
    return p;
}

static implicit_opts march(double step)
{
    implicit_opts o = implicit_default_opts();
    o.method = IMPLICIT_MARCH;
    o.step = step;
    o.max_steps = 10000000;
    return o;
}

/* One ball of strength s and radius R at threshold T: the surface is the
 * sphere where s (1 − ρ²/R²)² = T, ρ = R √(1 − √(T/s)). */
static double surface_radius(double R, double s, double T)
{
    return R * sqrt(1 - sqrt(T / s));
}

/* The ball of radius 2, strength 1 at the origin, threshold 1/4: ρ = √2. */
static const blob_ball UNIT_BALL = {{0, 0, 0}, 2, 1};
#define UNIT_T 0.25

/* Four balls of different sizes and strengths, overlapping. */
static const blob_ball CLUSTER[4] = {
    {{0, 0, 0}, 1.0, 1.0},
    {{1.1, 0.2, 0}, 0.8, 1.0},
    {{-0.5, 0.9, 0.3}, 0.7, 1.5},
    {{0.3, -0.4, 0.9}, 0.6, 1.0},
};
#define CLUSTER_T 0.4

/* A random unit vector (uniform on the sphere). */
static vec3 random_direction(rng *g)
{
    double z = 2 * rng_uniform(g) - 1, phi = 2 * PI * rng_uniform(g), s = sqrt(1 - z * z);
    return v3(s * cos(phi), s * sin(phi), z);
}

Test(implicit, surface_radius_of_one_ball)
{
    cr_assert_float_eq(surface_radius(2, 1, UNIT_T), sqrt(2.0), EPS);
}

Test(implicit, lipschitz_bound_of_one_ball_is_tight)
{
    /* The steepest slope of strength (1 − r²/R²)² along a radius, sampled
     * every 1e-5 R, reaches the bound 8 strength / (3√3 R) (at r = R/√3)
     * and never exceeds it; a pair of points anywhere obeys it too. */
    blob_ball b = {{0.5, -1, 2}, 1.5, 3};
    scene s;
    scene_init(&s);
    primitive p = make_blob(&s, &b, 1, 1);
    double L = blob_lipschitz(&s, &p), h = 1.5e-5, steepest = 0;
    cr_assert_float_eq(L, 8 * 3 / (3 * sqrt(3.0) * 1.5), EPS);
    for (double r = 0; r < 1.6; r += h) {
        double f0 = blob_field(&s, &p, v3(0.5 + r, -1, 2)), f1 = blob_field(&s, &p, v3(0.5 + r + h, -1, 2));
        double slope = fabs(f1 - f0) / h;
        steepest = slope > steepest ? slope : steepest;
    }
    cr_assert_leq(steepest, L * (1 + 1e-12));
    cr_assert_geq(steepest, L * (1 - 1e-8), "steepest %.17g, bound %.17g: the bound is not tight", steepest, L);
    scene_free(&s);
}

Test(implicit, lipschitz_bound_of_a_blob_holds_everywhere)
{
    const uint64_t seed = 3;
    rng g;
    rng_seed(&g, seed, 1);
    scene s;
    scene_init(&s);
    primitive p = make_blob(&s, CLUSTER, 4, CLUSTER_T);
    double L = blob_lipschitz(&s, &p);
    for (int k = 0; k < 100000; k++) {
        vec3 a = v3(4 * rng_uniform(&g) - 2, 4 * rng_uniform(&g) - 2, 4 * rng_uniform(&g) - 2);
        vec3 b = v3_add(a, v3_scale(random_direction(&g), 0.3 * rng_uniform(&g)));
        double df = fabs(blob_field(&s, &p, a) - blob_field(&s, &p, b));
        cr_assert_leq(df, L * v3_length(v3_sub(a, b)) * (1 + 1e-12) + 1e-15, "seed %llu pair %d",
                      (unsigned long long)seed, k);
    }
    scene_free(&s);
}

Test(implicit, single_ball_hit_through_centre_both_methods)
{
    scene s;
    scene_init(&s);
    primitive p = make_blob(&s, &UNIT_BALL, 1, UNIT_T);
    implicit_opts fine = march(0.01);
    ray r = make_ray(v3(0, 0, -5), v3(0, 0, 1));
    double t = SENTINEL;
    cr_assert(blob_intersect(&s, &p, r, 0, INFINITY, NULL, &t), "sphere tracing");
    cr_assert_float_eq(t, 5 - sqrt(2.0), T_EPS);
    t = SENTINEL;
    cr_assert(blob_intersect(&s, &p, r, 0, INFINITY, &fine, &t), "march");
    cr_assert_float_eq(t, 5 - sqrt(2.0), T_EPS);
    assert_vec3_eq(blob_normal(&s, &p, ray_at(r, 5 - sqrt(2.0))), v3(0, 0, -1));
    scene_free(&s);
}

Test(implicit, single_ball_hit_off_centre_with_radial_normal)
{
    /* Strength 2, radius 1.5, threshold 1/2: ρ = 1.5 √(1/2).  Down the
     * line x = 0.3, y = 0.5: the sphere at z = −√(ρ² − 0.34). */
    blob_ball b = {{0, 0, 0}, 1.5, 2};
    scene s;
    scene_init(&s);
    primitive p = make_blob(&s, &b, 1, 0.5);
    double rho = surface_radius(1.5, 2, 0.5), z = sqrt(rho * rho - 0.34);
    ray r = make_ray(v3(0.3, 0.5, -5), v3(0, 0, 1));
    implicit_opts fine = march(0.01);
    double t = SENTINEL;
    cr_assert(blob_intersect(&s, &p, r, 0, INFINITY, NULL, &t));
    cr_assert_float_eq(t, 5 - z, T_EPS);
    cr_assert(blob_intersect(&s, &p, r, 0, INFINITY, &fine, &t));
    cr_assert_float_eq(t, 5 - z, T_EPS);
    assert_vec3_eq(blob_normal(&s, &p, v3(0.3, 0.5, -z)), v3_scale(v3(0.3, 0.5, -z), 1 / rho));
    scene_free(&s);
}

Test(implicit, misses)
{
    scene s;
    scene_init(&s);
    primitive p = make_blob(&s, &UNIT_BALL, 1, UNIT_T);
    implicit_opts fine = march(0.01);
    double t = SENTINEL;
    for (int m = 0; m < 2; m++) {
        const implicit_opts *o = m == 0 ? NULL : &fine;
        cr_assert_not(blob_intersect(&s, &p, make_ray(v3(1.6, 0, -5), v3(0, 0, 1)), 0, INFINITY, o, &t),
                      "through the ball's sphere (radius 2) but beside the surface (radius √2)");
        cr_assert_not(blob_intersect(&s, &p, make_ray(v3(3, 0, -5), v3(0, 0, 1)), 0, INFINITY, o, &t),
                      "beside the ball");
        cr_assert_not(blob_intersect(&s, &p, make_ray(v3(0, 0, -5), v3(0, 0, -1)), 0, INFINITY, o, &t),
                      "pointing away");
        cr_assert_not(blob_intersect(&s, &p, make_ray(v3(0, 0, -5), v3(0, 0, 1)), 0, 5 - sqrt(2.0) - 1e-6, o, &t),
                      "t_max before the surface");
    }
    cr_assert_eq(t, SENTINEL);
    scene_free(&s);
}

Test(implicit, interval_selects_the_root)
{
    scene s;
    scene_init(&s);
    primitive p = make_blob(&s, &UNIT_BALL, 1, UNIT_T);
    ray r = make_ray(v3(0, 0, -5), v3(0, 0, 1));
    double t = SENTINEL;
    cr_assert(blob_intersect(&s, &p, r, 0, 5 - sqrt(2.0) + 1e-6, NULL, &t), "t_max just beyond the surface");
    cr_assert_float_eq(t, 5 - sqrt(2.0), T_EPS);
    cr_assert(blob_intersect(&s, &p, r, 4, INFINITY, NULL, &t), "t_min past the entry leaves the exit");
    cr_assert_float_eq(t, 5 + sqrt(2.0), T_EPS);
    scene_free(&s);
}

Test(implicit, ray_from_inside_hits_the_surface_from_inside)
{
    scene s;
    scene_init(&s);
    primitive p = make_blob(&s, &UNIT_BALL, 1, UNIT_T);
    implicit_opts fine = march(0.01);
    ray r = make_ray(v3(0, 0, 0), v3(1, 0, 0));
    double t = SENTINEL;
    cr_assert(blob_intersect(&s, &p, r, 0, INFINITY, NULL, &t));
    cr_assert_float_eq(t, sqrt(2.0), T_EPS);
    cr_assert(blob_intersect(&s, &p, r, 0, INFINITY, &fine, &t));
    cr_assert_float_eq(t, sqrt(2.0), T_EPS);
    assert_vec3_eq(blob_normal(&s, &p, v3(sqrt(2.0), 0, 0)), v3(1, 0, 0));
    scene_free(&s);
}

Test(implicit, direction_need_not_be_unit)
{
    /* Steps and eps are in scene units: |d| = 2 halves every t. */
    scene s;
    scene_init(&s);
    primitive p = make_blob(&s, &UNIT_BALL, 1, UNIT_T);
    implicit_opts fine = march(0.01);
    ray r = make_ray(v3(0, 0, -5), v3(0, 0, 2));
    double t = SENTINEL;
    cr_assert(blob_intersect(&s, &p, r, 0, INFINITY, NULL, &t));
    cr_assert_float_eq(t, (5 - sqrt(2.0)) / 2, T_EPS);
    cr_assert(blob_intersect(&s, &p, r, 0, INFINITY, &fine, &t));
    cr_assert_float_eq(t, (5 - sqrt(2.0)) / 2, T_EPS);
    scene_free(&s);
}

/* Two balls of radius 1, strength 1 at (±0.7, 0, 0), threshold 1/2.  On the
 * plane x = 0 each is at distance² 0.49 + y² + z², so along the y axis
 *   f = 2 (1 − 0.49 − y²)² = 2 (0.51 − y²)²,
 * which exceeds 1/2 where 0.51 − y² > 1/2: |y| < 0.1.  The neck is 0.2
 * thick there, while either ball alone has surface radius
 * √(1 − √(1/2)) ≈ 0.541 < 0.7 and does not reach x = 0. */
static const blob_ball NECK[2] = {{{-0.7, 0, 0}, 1, 1}, {{0.7, 0, 0}, 1, 1}};
#define NECK_T 0.5

Test(implicit, two_balls_blend_into_a_neck)
{
    scene s;
    scene_init(&s);
    primitive one = make_blob(&s, &NECK[1], 1, NECK_T);
    primitive two = make_blob(&s, NECK, 2, NECK_T);
    ray r = make_ray(v3(0, -5, 0), v3(0, 1, 0));
    double t = SENTINEL;
    cr_assert_not(blob_intersect(&s, &one, r, 0, INFINITY, NULL, &t), "one ball alone is not there");
    cr_assert_eq(t, SENTINEL);
    cr_assert(blob_intersect(&s, &two, r, 0, INFINITY, NULL, &t), "the two together are");
    cr_assert_float_eq(t, 4.9, T_EPS);
    assert_vec3_eq(blob_normal(&s, &two, v3(0, -0.1, 0)), v3(0, -1, 0));
    scene_free(&s);
}

/* THE figure of this lesson.  Along the y axis the neck is the stretch
 * |y| < 0.1; the ray enters the two balls' spheres at y = −√0.51 ≈ −0.714,
 * and a march of step 0.5 samples y = −0.714, −0.214, 0.286 and the exit
 * 0.714: all outside, no sign change, a miss.  Sphere tracing cannot step
 * over it.  The same for a small ball (radius 0.1: the surface sphere has
 * radius 0.1 √(1 − √(1/2)) ≈ 0.054, a chord of 0.108 through the centre). */
Test(implicit, thin_feature_march_misses_sphere_tracing_hits)
{
    scene s;
    scene_init(&s);
    primitive neck = make_blob(&s, NECK, 2, NECK_T);
    blob_ball small = {{0, 0, 0}, 0.1, 1};
    primitive dot = make_blob(&s, &small, 1, 0.5);
    implicit_opts coarse = march(0.5), fine = march(0.01);
    double t = SENTINEL;

    ray r = make_ray(v3(0, -5, 0), v3(0, 1, 0));
    cr_assert_not(blob_intersect(&s, &neck, r, 0, INFINITY, &coarse, &t), "march 0.5 walks over the neck");
    cr_assert_eq(t, SENTINEL);
    cr_assert(blob_intersect(&s, &neck, r, 0, INFINITY, NULL, &t), "sphere tracing finds it");
    cr_assert_float_eq(t, 4.9, T_EPS);
    t = SENTINEL;
    cr_assert(blob_intersect(&s, &neck, r, 0, INFINITY, &fine, &t), "so does a march of step 0.01");
    cr_assert_float_eq(t, 4.9, T_EPS);

    double rho = surface_radius(0.1, 1, 0.5);
    ray q = make_ray(v3(0, 0, -5), v3(0, 0, 1));
    t = SENTINEL;
    cr_assert_not(blob_intersect(&s, &dot, q, 0, INFINITY, &coarse, &t), "march 0.5 walks over the small ball");
    cr_assert_eq(t, SENTINEL);
    cr_assert(blob_intersect(&s, &dot, q, 0, INFINITY, NULL, &t), "sphere tracing finds it");
    cr_assert_float_eq(t, 5 - rho, T_EPS);
    scene_free(&s);
}

Test(implicit, many_balls_on_one_ray)
{
    /* 100 balls (more than are walked as separate stretches) of radius 0.8
     * a unit apart on the x axis, threshold 1/4: each alone has surface
     * radius 0.8 √(1/2), and the front of the first (at x = −0.8 √(1/2))
     * is beyond its neighbour's sphere (1 + 0.8 √(1/2) > 0.8), so the hit
     * from (−5, 0, 0) is t = 5 − 0.8 √(1/2) whatever lies behind it. */
    blob_ball row[100];
    for (int k = 0; k < 100; k++)
        row[k] = (blob_ball){{k, 0, 0}, 0.8, 1};
    scene s;
    scene_init(&s);
    primitive many = make_blob(&s, row, 100, 0.25);
    primitive few = make_blob(&s, row, 10, 0.25);
    ray r = make_ray(v3(-5, 0, 0), v3(1, 0, 0));
    double t = SENTINEL, expected = 5 - 0.8 * sqrt(0.5);
    cr_assert(blob_intersect(&s, &many, r, 0, INFINITY, NULL, &t));
    cr_assert_float_eq(t, expected, T_EPS);
    cr_assert(blob_intersect(&s, &few, r, 0, INFINITY, NULL, &t));
    cr_assert_float_eq(t, expected, T_EPS);
    scene_free(&s);
}

Test(implicit, sphere_tracing_finds_the_first_root)
{
    /* A march of step 1e-4 sees every feature thicker than that: where it
     * hits, sphere tracing must find the same (first) root, never a later
     * one.  Rays from a sphere of radius 5 toward points near the balls. */
    const uint64_t seed = 7;
    rng g;
    rng_seed(&g, seed, 1);
    scene s;
    scene_init(&s);
    primitive p = make_blob(&s, CLUSTER, 4, CLUSTER_T);
    implicit_opts fine = march(1e-4);
    int hits = 0;
    for (int k = 0; k < 300; k++) {
        vec3 o = v3_scale(random_direction(&g), 5);
        vec3 aim = v3_add(CLUSTER[k % 4].center, v3_scale(random_direction(&g), 0.8 * rng_uniform(&g)));
        ray r = make_ray(o, v3_normalize(v3_sub(aim, o)));
        double t_ref = SENTINEL, t = SENTINEL;
        bool hit_ref = blob_intersect(&s, &p, r, 0, INFINITY, &fine, &t_ref);
        bool hit = blob_intersect(&s, &p, r, 0, INFINITY, NULL, &t);
        cr_assert_eq(hit, hit_ref, "seed %llu ray %d: sphere tracing %s, march %s (t %.17g / %.17g)",
                     (unsigned long long)seed, k, hit ? "hits" : "misses", hit_ref ? "hits" : "misses", t, t_ref);
        if (hit) {
            cr_assert_float_eq(t, t_ref, T_EPS, "seed %llu ray %d: t %.17g, first root %.17g",
                               (unsigned long long)seed, k, t, t_ref);
            hits++;
        }
    }
    cr_assert_geq(hits, 150, "only %d of 300 rays hit: the test checks too little", hits);
    scene_free(&s);
}

Test(implicit, normal_is_minus_the_gradient)
{
    /* Against central differences of f (step 1e-6: error ~1e-10) at points
     * of the cluster's surface found by rays toward its centre. */
    const uint64_t seed = 11;
    rng g;
    rng_seed(&g, seed, 1);
    scene s;
    scene_init(&s);
    primitive p = make_blob(&s, CLUSTER, 4, CLUSTER_T);
    const double h = 1e-6;
    for (int k = 0; k < 50; k++) {
        vec3 o = v3_scale(random_direction(&g), 5);
        ray r = make_ray(o, v3_normalize(v3_sub(CLUSTER[k % 4].center, o)));
        double t;
        cr_assert(blob_intersect(&s, &p, r, 0, INFINITY, NULL, &t), "seed %llu ray %d", (unsigned long long)seed, k);
        vec3 q = ray_at(r, t);
        cr_assert_float_eq(blob_field(&s, &p, q), CLUSTER_T, 1e-9);
        vec3 grad = v3(0, 0, 0);
        for (int axis = 0; axis < 3; axis++) {
            vec3 e = v3(axis == 0 ? h : 0, axis == 1 ? h : 0, axis == 2 ? h : 0);
            double slope = (blob_field(&s, &p, v3_add(q, e)) - blob_field(&s, &p, v3_sub(q, e))) / (2 * h);
            grad = v3_add(grad, v3_scale(e, slope / h));
        }
        vec3 n = blob_normal(&s, &p, q), expected = v3_normalize(v3_neg(grad));
        cr_assert(v3_length(v3_sub(n, expected)) < 1e-6, "seed %llu ray %d: n (%g, %g, %g), −∇f/|∇f| (%g, %g, %g)",
                  (unsigned long long)seed, k, n.x, n.y, n.z, expected.x, expected.y, expected.z);
        cr_assert_lt(v3_dot(n, r.d), 0, "the ray enters against the outward normal");
    }
    scene_free(&s);
}

Test(implicit, normal_where_the_gradient_vanishes)
{
    /* At the neck's centre both balls' gradients cancel: no NaN, a unit
     * vector (the direction from the first of the equally strong balls). */
    scene s;
    scene_init(&s);
    primitive p = make_blob(&s, NECK, 2, NECK_T);
    vec3 n = blob_normal(&s, &p, v3(0, 0, 0));
    cr_assert(v3_is_finite(n));
    cr_assert_float_eq(v3_length(n), 1.0, EPS);
    assert_vec3_eq(n, v3(1, 0, 0));
    scene_free(&s);
}

/* ---------------------------------------------------------------- bounds */

Test(implicit, bounds_are_the_balls_of_the_blob)
{
    /* balls (0 0 0) radius 1 and (3 0 0) radius 0.5, the second of
     * negative strength: every ball counts */
    scene s;
    scene_init(&s);
    cr_assert_geq(scene_add_ball(&s, (blob_ball){{0, 0, 0}, 1, 1}), 0);
    cr_assert_geq(scene_add_ball(&s, (blob_ball){{3, 0, 0}, 0.5, -1}), 0);
    cr_assert_geq(scene_add_prim(&s, (primitive){.kind = PRIM_BLOB, .u.blob = {0, 2, 0.5}}), 0);
    vec3 lo, hi;
    scene_prim_bounds(&s, 0, &lo, &hi);
    assert_box_eq(lo, hi, v3(-1, -1, -1), v3(3.5, 1, 1));
    scene_free(&s);
}
