/* Known answers for torus.c.  Unless a test says otherwise the torus is
 * centred at 0 with axis z, R = 1, r = 0.25: in the plane z = 0 its tube
 * covers 0.75 ≤ ρ ≤ 1.25, so a ray along a line through the centre meets it
 * at distances 1.25, 0.75, 0.75, 1.25 either side of the centre. */
#include <criterion/criterion.h>
#include <math.h>

#include "07_surfaces/quartic.h"
#include "07_surfaces/torus.h"
#include "testing.h"

#define EPS 1e-12
#define SENTINEL 42.0 /* what *t holds before a call that must not write it */
#define R_MAJOR 1.0
#define R_MINOR 0.25

static bool torus(ray r, double t_min, double t_max, double *t)
{
    return torus_intersect(v3(0, 0, 0), v3(0, 0, 1), R_MAJOR, R_MINOR, r, t_min, t_max, t);
}

static vec3 normal(vec3 p) { return torus_normal(v3(0, 0, 0), v3(0, 0, 1), R_MAJOR, R_MINOR, p); }

/* A scene of two primitives, a sphere and then the torus (index 1), for the
 * span tests: only s->prims is read, to name the primitive. */
typedef struct {
    primitive prims[2];
    scene s;
} two_prims;

static void two_prims_init(two_prims *tp, vec3 center, vec3 axis, double R, double r)
{
    *tp = (two_prims){0};
    tp->prims[0].kind = PRIM_SPHERE;
    tp->prims[1].kind = PRIM_TORUS;
    tp->prims[1].u.torus.center = center;
    tp->prims[1].u.torus.axis = axis;
    tp->prims[1].u.torus.R = R;
    tp->prims[1].u.torus.r = r;
    tp->s.prims = tp->prims;
    tp->s.nprims = 2;
}

static span_list spans_of(ray r)
{
    two_prims tp;
    two_prims_init(&tp, v3(0, 0, 0), v3(0, 0, 1), R_MAJOR, R_MINOR);
    span_list out;
    out.count = -1;
    bool any = torus_spans(&tp.s, &tp.prims[1], r, &out);
    cr_assert_eq(any, out.count > 0);
    cr_assert_not(out.overflow);
    for (int i = 0; i < out.count; i++) {
        cr_assert_eq(out.s[i].in.prim, 1);
        cr_assert_eq(out.s[i].out.prim, 1);
    }
    return out;
}

/* The distance of p from the surface of a torus with axis z: the distance
 * from the tube's core circle minus r (0 on the surface). */
static double surface_distance(vec3 center, double R, double r, vec3 p)
{
    vec3 q = v3_sub(p, center);
    return hypot(hypot(q.x, q.y) - R, q.z) - r;
}

Test(torus, ray_through_the_hole_along_the_axis_misses)
{
    /* Down the axis: |P + sD|² + R² − r² = s² + 0.6 (units of R + r = 1.25:
     * R = 0.8, r = 0.2), x² + y² = 0, so the quartic is (s² + 0.6)² > 0. */
    double t = SENTINEL;
    cr_assert_not(torus(make_ray(v3(0, 0, 5), v3(0, 0, -1)), 0, INFINITY, &t));
    /* Parallel to the axis inside the hole, at ρ = 0.5 < R − r. */
    cr_assert_not(torus(make_ray(v3(0.5, 0, 5), v3(0, 0, -1)), 0, INFINITY, &t));
    cr_assert_eq(t, SENTINEL);
    cr_assert_eq(spans_of(make_ray(v3(0, 0, 5), v3(0, 0, -1))).count, 0);
}

Test(torus, ray_through_the_centre_in_the_plane)
{
    /* From (−5,0,0) along +x, dist = 5: the outer wall at t = 5 − R − r =
     * 3.75, then the inner wall at 5 − (R − r) = 4.25, across the hole to
     * 5.75 and out at 6.25. */
    ray r = make_ray(v3(-5, 0, 0), v3(1, 0, 0));
    double t = SENTINEL;
    cr_assert(torus(r, 0, INFINITY, &t));
    cr_assert_float_eq(t, 3.75, EPS);
    /* The interval is open: each t_min gives the next root. */
    cr_assert(torus(r, 3.75, INFINITY, &t));
    cr_assert_float_eq(t, 4.25, EPS);
    cr_assert(torus(r, 4.25, INFINITY, &t));
    cr_assert_float_eq(t, 5.75, EPS);
    cr_assert(torus(r, 5.75, INFINITY, &t));
    cr_assert_float_eq(t, 6.25, EPS);
    t = SENTINEL;
    cr_assert_not(torus(r, 6.25, INFINITY, &t));
    cr_assert_not(torus(r, 0, 3.75, &t));
    cr_assert_eq(t, SENTINEL);
    /* Along a diagonal of the plane, from (−3,−4,0) along (0.6,0.8,0):
     * also 5 from the centre. */
    cr_assert(torus(make_ray(v3(-3, -4, 0), v3(0.6, 0.8, 0)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 3.75, EPS);
}

Test(torus, direction_need_not_be_unit)
{
    /* d = (2,0,0): the outer wall 3.75 away is at t = 1.875. */
    double t = SENTINEL;
    cr_assert(torus(make_ray(v3(-5, 0, 0), v3(2, 0, 0)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 1.875, EPS);
}

Test(torus, through_the_tube_from_above)
{
    /* Down x = 1 (over the core circle) from z = 5: the top of the tube at
     * z = r, t = 4.75, and out of its bottom at t = 5.25.  Down x = 1.2
     * (0.2 from the core): z = ±√(r² − 0.2²) = ±0.15, t = 4.85. */
    double t = SENTINEL;
    cr_assert(torus(make_ray(v3(1, 0, 5), v3(0, 0, -1)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 4.75, EPS);
    cr_assert(torus(make_ray(v3(1.2, 0, 5), v3(0, 0, -1)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 4.85, EPS);
}

Test(torus, ray_starting_inside_the_tube_hits_the_far_wall)
{
    /* From the core circle point (1,0,0): the tube wall is r = 0.25 away in
     * every direction across it (+z, +x, −x). */
    double t = SENTINEL;
    cr_assert(torus(make_ray(v3(1, 0, 0), v3(0, 0, 1)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 0.25, EPS);
    cr_assert(torus(make_ray(v3(1, 0, 0), v3(1, 0, 0)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 0.25, EPS);
    cr_assert(torus(make_ray(v3(1, 0, 0), v3(-1, 0, 0)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 0.25, EPS);
    /* From (1.1,0,0) along +y: the outer equator ρ = 1.25 at
     * t = √(1.25² − 1.1²) = √0.3525. */
    cr_assert(torus(make_ray(v3(1.1, 0, 0), v3(0, 1, 0)), 0, INFINITY, &t));
    cr_assert_float_eq(t, sqrt(0.3525), EPS);
}

Test(torus, hits_behind_the_origin_are_ignored)
{
    double t = SENTINEL;
    /* From (5,0,0) along +x: every root (−6.25 … −3.75) is behind. */
    cr_assert_not(torus(make_ray(v3(5, 0, 0), v3(1, 0, 0)), 0, INFINITY, &t));
    cr_assert_eq(t, SENTINEL);
    /* From the centre along +x: roots −1.25, −0.75, 0.75, 1.25; the first
     * ahead is the inner wall. */
    cr_assert(torus(make_ray(v3(0, 0, 0), v3(1, 0, 0)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 0.75, EPS);
}

Test(torus, tangent_to_the_top_of_the_tube)
{
    /* Along z = r from (−5,0,0.25): with z² = r², |q|² + R² − r² = x² + 1
     * and the quartic is (x² + 1)² − 4x² = (x² − 1)²: double roots at x = ±1,
     * the tops of the tube, t = 4 and 6.  A touch is a hit (the nearest,
     * t = 4) but encloses nothing: no span. */
    ray r = make_ray(v3(-5, 0, R_MINOR), v3(1, 0, 0));
    double t = SENTINEL;
    cr_assert(torus(r, 0, INFINITY, &t));
    cr_assert_float_eq(t, 4.0, EPS);
    cr_assert(torus(r, 4.0, INFINITY, &t));
    cr_assert_float_eq(t, 6.0, EPS);
    cr_assert_eq(spans_of(r).count, 0);
    /* 1e-6 higher: a miss. */
    t = SENTINEL;
    cr_assert_not(torus(make_ray(v3(-5, 0, R_MINOR + 1e-6), v3(1, 0, 0)), 0, INFINITY, &t));
    cr_assert_eq(t, SENTINEL);
    /* 1e-6 lower: a short chord of the tube, ρ = R ± w with
     * w = √(r² − z²) ≈ 7.07e-4: in at t = 5 − R − w. */
    double z = R_MINOR - 1e-6, w = sqrt(R_MINOR * R_MINOR - z * z);
    ray low = make_ray(v3(-5, 0, z), v3(1, 0, 0));
    cr_assert(torus(low, 0, INFINITY, &t));
    cr_assert_float_eq(t, 5 - R_MAJOR - w, 1e-11);
    span_list sp = spans_of(low);
    cr_assert_eq(sp.count, 2);
    cr_assert_float_eq(sp.s[0].out.t, 5 - R_MAJOR + w, 1e-11);
    cr_assert_float_eq(sp.s[1].in.t, 5 + R_MAJOR - w, 1e-11);
}

Test(torus, tangent_to_the_equators)
{
    /* Along y = R + r = 1.25 in the plane: the outer equator touched at
     * x = 0 (ρ² = x² + 1.5625 ≥ 1.5625), t = 5; no span. */
    double t = SENTINEL;
    ray outer = make_ray(v3(-5, 1.25, 0), v3(1, 0, 0));
    cr_assert(torus(outer, 0, INFINITY, &t));
    cr_assert_float_eq(t, 5.0, EPS);
    cr_assert_eq(spans_of(outer).count, 0);
    /* Along y = R − r = 0.75: ρ² = x² + 0.5625 lies in [0.75², 1.25²] for
     * |x| ≤ 1, so the line is inside the tube from t = 4 to 6 and touches
     * the inner equator from inside at x = 0 (t = 5, a double root).  One
     * span, across the touch. */
    ray inner = make_ray(v3(-5, 0.75, 0), v3(1, 0, 0));
    cr_assert(torus(inner, 0, INFINITY, &t));
    cr_assert_float_eq(t, 4.0, EPS);
    cr_assert(torus(inner, 4.0, INFINITY, &t));
    cr_assert_float_eq(t, 5.0, EPS);
    span_list sp = spans_of(inner);
    cr_assert_eq(sp.count, 1);
    cr_assert_float_eq(sp.s[0].in.t, 4.0, EPS);
    cr_assert_float_eq(sp.s[0].out.t, 6.0, EPS);
}

Test(torus, normals_are_outward_and_unit)
{
    /* The four in-plane points on the x axis and two on y: the outer
     * equator faces away from the axis, the inner one toward it. */
    assert_vec3_eq(normal(v3(1.25, 0, 0)), v3(1, 0, 0));
    assert_vec3_eq(normal(v3(0.75, 0, 0)), v3(-1, 0, 0));
    assert_vec3_eq(normal(v3(-0.75, 0, 0)), v3(1, 0, 0));
    assert_vec3_eq(normal(v3(-1.25, 0, 0)), v3(-1, 0, 0));
    assert_vec3_eq(normal(v3(0, 1.25, 0)), v3(0, 1, 0));
    assert_vec3_eq(normal(v3(0, -0.75, 0)), v3(0, 1, 0));
    /* The top and bottom of the tube. */
    assert_vec3_eq(normal(v3(1, 0, 0.25)), v3(0, 0, 1));
    assert_vec3_eq(normal(v3(0, -1, -0.25)), v3(0, 0, -1));
    /* 45° round the tube at (1 + r/√2, 0, r/√2): (1/√2, 0, 1/√2), from the
     * core circle to the point. */
    double k = 1 / sqrt(2.0);
    assert_vec3_eq(normal(v3(1 + R_MINOR * k, 0, R_MINOR * k)), v3(k, 0, k));
    /* 30° round the core circle, on the outer equator: (cos 30°, sin 30°, 0). */
    double c = sqrt(3.0) / 2;
    assert_vec3_eq(normal(v3(1.25 * c, 1.25 * 0.5, 0)), v3(c, 0.5, 0));
    /* Unit length at a point nothing special about. */
    vec3 p = v3(cos(1.0) * (1 + 0.25 * cos(2.0)), sin(1.0) * (1 + 0.25 * cos(2.0)), 0.25 * sin(2.0));
    cr_assert_float_eq(v3_length(normal(p)), 1.0, EPS);
}

Test(torus, tilted_and_moved)
{
    /* Centre (1,2,3), axis (0,1,0): the plane of the core circle is y = 2.
     * From (1,2,−2) along +z through the centre: 3.75 (and the spans of the
     * in-plane case); down the axis from (1,7,3): through the hole. */
    vec3 c = v3(1, 2, 3), a = v3(0, 1, 0);
    double t = SENTINEL;
    cr_assert(torus_intersect(c, a, 1, 0.25, make_ray(v3(1, 2, -2), v3(0, 0, 1)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 3.75, EPS);
    cr_assert_not(torus_intersect(c, a, 1, 0.25, make_ray(v3(1, 7, 3), v3(0, -1, 0)), 0, INFINITY, &t));
    assert_vec3_eq(torus_normal(c, a, 1, 0.25, v3(2.25, 2, 3)), v3(1, 0, 0));
    assert_vec3_eq(torus_normal(c, a, 1, 0.25, v3(2, 2.25, 3)), v3(0, 1, 0));
    /* Axis (1,1,1)/√3 at 0, R = 2, r = 0.5: in the plane, along
     * e = (1,−1,0)/√2 from −5e, at 5 − 2.5 = 2.5. */
    double s3 = 1 / sqrt(3.0), k = 1 / sqrt(2.0);
    vec3 e = v3(k, -k, 0);
    cr_assert(torus_intersect(v3(0, 0, 0), v3(s3, s3, s3), 2, 0.5, make_ray(v3_scale(e, -5), e), 0, INFINITY, &t));
    cr_assert_float_eq(t, 2.5, EPS);
    assert_vec3_eq(torus_normal(v3(0, 0, 0), v3(s3, s3, s3), 2, 0.5, v3_scale(e, -2.5)), v3_neg(e));
}

Test(torus, spans_pair_the_roots)
{
    /* Through the centre along +x from (−5,0,0): [3.75, 4.25] and
     * [5.75, 6.25]; entering the outer wall the outward normal is −x, leaving
     * through the inner wall (which faces the hole) +x, and the mirror image
     * on the far side. */
    span_list sp = spans_of(make_ray(v3(-5, 0, 0), v3(1, 0, 0)));
    cr_assert_eq(sp.count, 2);
    cr_assert_float_eq(sp.s[0].in.t, 3.75, EPS);
    cr_assert_float_eq(sp.s[0].out.t, 4.25, EPS);
    cr_assert_float_eq(sp.s[1].in.t, 5.75, EPS);
    cr_assert_float_eq(sp.s[1].out.t, 6.25, EPS);
    assert_vec3_eq(sp.s[0].in.n, v3(-1, 0, 0));
    assert_vec3_eq(sp.s[0].out.n, v3(1, 0, 0));
    assert_vec3_eq(sp.s[1].in.n, v3(-1, 0, 0));
    assert_vec3_eq(sp.s[1].out.n, v3(1, 0, 0));
    /* Down x = 1: one span [4.75, 5.25], normals +z (top) and −z. */
    sp = spans_of(make_ray(v3(1, 0, 5), v3(0, 0, -1)));
    cr_assert_eq(sp.count, 1);
    cr_assert_float_eq(sp.s[0].in.t, 4.75, EPS);
    cr_assert_float_eq(sp.s[0].out.t, 5.25, EPS);
    assert_vec3_eq(sp.s[0].in.n, v3(0, 0, 1));
    assert_vec3_eq(sp.s[0].out.n, v3(0, 0, -1));
    /* The whole line counts, behind the origin too: from inside the tube at
     * (1,0,0) along +x, [−2.25, −1.75] and [−0.25, 0.25]. */
    sp = spans_of(make_ray(v3(1, 0, 0), v3(1, 0, 0)));
    cr_assert_eq(sp.count, 2);
    cr_assert_float_eq(sp.s[0].in.t, -2.25, EPS);
    cr_assert_float_eq(sp.s[0].out.t, -1.75, EPS);
    cr_assert_float_eq(sp.s[1].in.t, -0.25, EPS);
    cr_assert_float_eq(sp.s[1].out.t, 0.25, EPS);
    /* A line that misses: none. */
    cr_assert_eq(spans_of(make_ray(v3(-5, 0, 1), v3(1, 0, 0))).count, 0);
}

/* ------------------------------------------------------------ far from the origin */

/* The quartic as textbook ray tracers set it up: o + t d substituted as it
 * stands (no translation to the nearest point, no scaling), the torus' axis
 * z, d unit: with q = o − center, k = q·q + R² − r²,
 *   t⁴ + 4(q·d) t³ + (4(q·d)² + 2k − 4R²(dx² + dy²)) t²
 *      + (4(q·d) k − 8R²(qx dx + qy dy)) t + k² − 4R²(qx² + qy²). */
static void unconditioned_quartic(vec3 center, double R, double r, ray ray_, double coef[5])
{
    vec3 q = v3_sub(ray_.o, center), d = ray_.d;
    double qd = v3_dot(q, d), k = v3_dot(q, q) + R * R - r * r, R4 = 4 * R * R;
    coef[4] = 1;
    coef[3] = 4 * qd;
    coef[2] = 4 * qd * qd + 2 * k - R4 * (d.x * d.x + d.y * d.y);
    coef[1] = 4 * qd * k - 2 * R4 * (q.x * d.x + q.y * d.y);
    coef[0] = k * k - R4 * (q.x * q.x + q.y * q.y);
}

/* The nearest root ahead (t > 0) of Σ coef[i] tⁱ by `solve`, or NAN. */
static double first_root_ahead(int (*solve)(double, double, double, double, double, double *), const double coef[5])
{
    double x[4];
    int n = solve(coef[4], coef[3], coef[2], coef[1], coef[0], x);
    for (int i = 0; i < n; i++)
        if (x[i] > 0)
            return x[i];
    return NAN;
}

Test(torus, far_away_the_textbook_quartic_fails_and_the_conditioned_one_does_not)
{
    /* THE failure case.  The torus (R = 1, r = 0.25, axis z) at
     * (dist, 0, 0), the ray from 0 along +x: the exact first hit is
     * t = dist − R − r, exactly representable.
     *
     * Unconditioned, k ≈ dist² and the constant coefficient k² − 4R²dist²
     * ≈ dist⁴ = 1e16 (dist = 1e4), whose ulp is 2, while the roots' spacing
     * 0.5 needs the value of the quartic near dist to be resolved to
     * ~(0.5)⁴ = 0.06: the rounding of the coefficients alone hides the
     * roots.  Measured (glibc, x86-64):
     *   dist = 1e4: Ferrari finds no real root at all (the torus vanishes);
     *   dist = 1e5: Ferrari's first root is 99998.3477 for 99998.75, a
     *               point 0.40 off the surface (1.6 tube radii);
     *   the robust solver on the same coefficients: 9998.969 (0.22 off the
     *               surface) and 100000.60 (0.16 off): the conditioning,
     *               not only the solver, is what the torus needs.
     * Conditioned (torus_intersect): both exactly dist − 1.25; the hit point
     * lies on the surface to < 1e-9 (measured: 0). */
    const double dists[2] = {1e4, 1e5};
    for (int i = 0; i < 2; i++) {
        vec3 c = v3(dists[i], 0, 0);
        ray r = make_ray(v3(0, 0, 0), v3(1, 0, 0));
        double exact = dists[i] - R_MAJOR - R_MINOR, coef[5];
        unconditioned_quartic(c, R_MAJOR, R_MINOR, r, coef);

        /* The naive path: Ferrari on the unconditioned quartic misses or is
         * far off the surface. */
        double t_naive = first_root_ahead(quartic_solve_ferrari, coef);
        cr_assert(isnan(t_naive) || fabs(surface_distance(c, R_MAJOR, R_MINOR, ray_at(r, t_naive))) > 1e-2,
                  "dist %g: Ferrari's hit %.17g is on the surface", dists[i], t_naive);
        /* So is the robust solver on those coefficients. */
        double t_unconditioned = first_root_ahead(quartic_solve, coef);
        cr_assert(isnan(t_unconditioned) || fabs(t_unconditioned - exact) > 1e-2,
                  "dist %g: the unconditioned quartic gave %.17g", dists[i], t_unconditioned);

        /* The robust path: exact. */
        double t = SENTINEL;
        cr_assert(torus_intersect(c, v3(0, 0, 1), R_MAJOR, R_MINOR, r, 0, INFINITY, &t));
        cr_assert(fabs(t - exact) <= 1e-9, "dist %g: got %.17g, expected %.17g", dists[i], t, exact);
        cr_assert(fabs(surface_distance(c, R_MAJOR, R_MINOR, ray_at(r, t))) <= 1e-9);
    }
}

Test(torus, far_away_spans_and_oblique_rays_stay_on_the_surface)
{
    /* The torus at (1e5, 0, 0): all four roots dist ∓ 1.25, dist ∓ 0.75. */
    two_prims tp;
    two_prims_init(&tp, v3(1e5, 0, 0), v3(0, 0, 1), R_MAJOR, R_MINOR);
    span_list sp;
    cr_assert(torus_spans(&tp.s, &tp.prims[1], make_ray(v3(0, 0, 0), v3(1, 0, 0)), &sp));
    cr_assert_eq(sp.count, 2);
    cr_assert_float_eq(sp.s[0].in.t, 1e5 - 1.25, 1e-9);
    cr_assert_float_eq(sp.s[0].out.t, 1e5 - 0.75, 1e-9);
    cr_assert_float_eq(sp.s[1].in.t, 1e5 + 0.75, 1e-9);
    cr_assert_float_eq(sp.s[1].out.t, 1e5 + 1.25, 1e-9);
    /* Oblique rays from the origin toward points of the tube's upper half,
     * (1e5 + cos θ, sin θ, 0.1): every hit on the surface to the rounding
     * of the coordinates (~1e5 · 2⁻⁵² ≈ 2e-11), far below 1e-9. */
    for (int i = 0; i < 16; i++) {
        double theta = i * (2 * 3.14159265358979323846 / 16);
        vec3 aim = v3(1e5 + cos(theta), sin(theta), 0.1);
        ray r = make_ray(v3(0, 0, 0), v3_normalize(aim));
        double t = SENTINEL;
        cr_assert(torus_intersect(v3(1e5, 0, 0), v3(0, 0, 1), R_MAJOR, R_MINOR, r, 0, INFINITY, &t), "θ step %d", i);
        double err = surface_distance(v3(1e5, 0, 0), R_MAJOR, R_MINOR, ray_at(r, t));
        cr_assert(fabs(err) <= 1e-9, "θ step %d: %.3g off the surface", i, err);
    }
}

/* ---------------------------------------------------------------- bounds */

Test(torus, bounds_are_the_centre_plus_or_minus_both_radii)
{
    /* centre (1 2 3), R 2, r 0.5: conservatively ± 2.5 on every axis,
     * whatever the axis' direction */
    scene s;
    scene_init(&s);
    cr_assert_geq(scene_add_prim(&s, (primitive){.kind = PRIM_TORUS, .u.torus = {{1, 2, 3}, {0, 0, 1}, 2, 0.5}}), 0);
    cr_assert_geq(scene_add_prim(&s, (primitive){.kind = PRIM_TORUS, .u.torus = {{1, 2, 3}, {0.6, 0.8, 0}, 2, 0.5}}), 0);
    vec3 lo, hi;
    for (int i = 0; i < 2; i++) {
        scene_prim_bounds(&s, i, &lo, &hi);
        assert_box_eq(lo, hi, v3(-1.5, -0.5, 0.5), v3(3.5, 4.5, 5.5));
    }
    scene_free(&s);
}
