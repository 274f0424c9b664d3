/* Known answers for optics.c: mirror and Snell directions worked out by
 * hand, total internal reflection on both sides of the critical angle, and
 * Snell's law itself checked over a sweep of angles. */
#include <criterion/criterion.h>
#include <math.h>

#include "05_recursive/optics.h"
#include "testing.h"

#define EPS 1e-12
#define SENTINEL v3(42, 42, 42) /* what *t holds before a call that must not write it */
#define GLASS 1.5

static const double PI = 3.14159265358979323846;

/* The unit direction arriving at angle theta from the normal (0,0,1), in
 * the x–z plane, travelling down (−z). */
static vec3 incident(double theta)
{
    return v3(sin(theta), 0, -cos(theta));
}

/* sin of the angle between unit u and the unit normal n: |u × n|. */
static double sin_to(vec3 u, vec3 n)
{
    return v3_length(v3_cross(u, n));
}

/* ------------------------------------------------------------ reflection */

Test(optics, reflect_at_45_degrees)
{
    /* d = (1,−1,0)/√2 on the floor n = (0,1,0): d·n = −1/√2,
     * r = d − 2(d·n) n = (1/√2, −1/√2 + 2/√2, 0) = (1,1,0)/√2. */
    double k = 1 / sqrt(2.0);
    assert_vec3_eq(optics_reflect(v3(k, -k, 0), v3(0, 1, 0)), v3(k, k, 0));
}

Test(optics, reflect_at_normal_incidence_goes_back)
{
    assert_vec3_eq(optics_reflect(v3(0, 0, -1), v3(0, 0, 1)), v3(0, 0, 1));
}

Test(optics, reflect_at_grazing_incidence)
{
    /* Along the surface (d·n = 0) the ray goes on unchanged; 1e-3 rad below
     * it the z component flips sign and nothing else changes. */
    assert_vec3_eq(optics_reflect(v3(1, 0, 0), v3(0, 0, 1)), v3(1, 0, 0));
    double e = 1e-3;
    assert_vec3_eq(optics_reflect(v3(cos(e), 0, -sin(e)), v3(0, 0, 1)), v3(cos(e), 0, sin(e)));
}

Test(optics, reflect_does_not_care_which_side_the_normal_is)
{
    double k = 1 / sqrt(2.0);
    assert_vec3_eq(optics_reflect(v3(k, -k, 0), v3(0, -1, 0)), v3(k, k, 0));
}

Test(optics, reflect_keeps_length)
{
    /* |d| = 13, n = (0, 0.6, 0.8): d·n = −2.4 + 9.6 = 7.2,
     * r = d − 14.4 n = (3, −12.64, 0.48), |r|² = 9 + 159.7696 + 0.2304 = 169. */
    vec3 d = v3(3, -4, 12);
    vec3 r = optics_reflect(d, v3(0, 0.6, 0.8));
    assert_vec3_eq(r, v3(3, -12.64, 0.48));
    cr_assert_float_eq(v3_length(r), 13.0, EPS);
}

/* ------------------------------------------------------------ refraction */

Test(optics, refract_at_normal_incidence_keeps_direction)
{
    /* cos θi = 1, sin θt = 0: t = η d + (η − 1) n = (0,0,−η) + (0,0,η − 1). */
    vec3 t = SENTINEL;
    cr_assert(optics_refract(v3(0, 0, -1), v3(0, 0, 1), 1 / GLASS, &t));
    assert_vec3_eq(t, v3(0, 0, -1));
    cr_assert(optics_refract(v3(0, 0, -1), v3(0, 0, 1), GLASS, &t), "leaving glass, too");
    assert_vec3_eq(t, v3(0, 0, -1));
}

Test(optics, refract_into_glass_at_30_degrees)
{
    /* sin θt = sin 30° / 1.5 = 1/3, cos θt = √(1 − 1/9) = 2√2/3:
     * t = (1/3, 0, −2√2/3), bent toward the normal. */
    vec3 t = SENTINEL;
    cr_assert(optics_refract(incident(PI / 6), v3(0, 0, 1), 1 / GLASS, &t));
    assert_vec3_eq(t, v3(1.0 / 3, 0, -2 * sqrt(2.0) / 3));
}

Test(optics, refract_out_of_glass_undoes_the_entry)
{
    /* Inside, at sin θi = 1/3 (the ray of the test above reaching a parallel
     * face): sin θt = 1.5 · 1/3 = 1/2, out at 30° again, (1/2, 0, −√3/2). */
    vec3 t = SENTINEL;
    cr_assert(optics_refract(v3(1.0 / 3, 0, -2 * sqrt(2.0) / 3), v3(0, 0, 1), GLASS, &t));
    assert_vec3_eq(t, incident(PI / 6));
}

Test(optics, refract_just_below_the_critical_angle)
{
    /* θc = asin(1/1.5) = 41.81°.  1e-9 rad below it sin²θt = 1 − 2.2e-9,
     * far from rounding: the ray leaves almost along the surface. */
    double theta_c = asin(1 / GLASS);
    vec3 t = SENTINEL;
    cr_assert(optics_refract(incident(theta_c - 1e-9), v3(0, 0, 1), GLASS, &t));
    cr_assert_float_eq(v3_length(t), 1.0, EPS);
    cr_assert(t.z < 0 && t.z > -1e-4, "grazing: t.z = %.17g", t.z);
    cr_assert_float_eq(t.x, 1.0, 1e-8);
}

Test(optics, total_internal_reflection_just_above_the_critical_angle)
{
    double theta_c = asin(1 / GLASS);
    vec3 t = SENTINEL;
    cr_assert_not(optics_refract(incident(theta_c + 1e-9), v3(0, 0, 1), GLASS, &t));
    assert_vec3_eq(t, SENTINEL);
    cr_assert_not(optics_refract(incident(PI / 3), v3(0, 0, 1), GLASS, &t), "60°: sin θt = 1.3");
    cr_assert_not(optics_refract(v3(1, 0, 0), v3(0, 0, 1), GLASS, &t), "grazing inside glass");
    assert_vec3_eq(t, SENTINEL);
}

Test(optics, exactly_at_the_critical_angle_the_ray_grazes)
{
    /* At θc itself sin θt = 1: the refracted ray runs along the surface.
     * For glass, sin² θt computed in doubles lands a few ulps either side of
     * 1, so either answer is right, but a refracted ray must graze (its
     * cos θt is at most √(1e-15) ≈ 3e-8). */
    vec3 t = SENTINEL;
    if (optics_refract(incident(asin(1 / GLASS)), v3(0, 0, 1), GLASS, &t)) {
        cr_assert_float_eq(v3_length(t), 1.0, EPS);
        cr_assert(fabs(t.z) < 1e-7, "grazing: t.z = %.17g", t.z);
    } else {
        assert_vec3_eq(t, SENTINEL);
    }
    /* Exactly 1 in any order of evaluation: η = 1 at grazing incidence,
     * cos θi = 0, sin² θt = 1 · (1 − 0) = 1.  The rule is "TIR when sin θt
     * exceeds 1", so this refracts, cos θt = 0, t = η d + (0 − 0) n = d. */
    cr_assert(optics_refract(v3(0.6, 0.8, 0), v3(0, 0, 1), 1, &t));
    assert_vec3_eq(t, v3(0.6, 0.8, 0));
}

Test(optics, refract_is_unit_and_obeys_snell_everywhere)
{
    /* A tilted frame so no component is trivially zero: the normal and a
     * tangent t1 ⟂ n, the incident ray in their plane at angle θ. */
    vec3 n = v3_normalize(v3(1, 2, 3));
    vec3 t1 = v3_normalize(v3_cross(n, v3(0, 0, 1)));
    const double etas[] = {1 / GLASS, 1 / 1.33, GLASS, 1.33, 1};
    for (int e = 0; e < 5; e++) {
        double eta = etas[e];
        for (int deg = 0; deg < 90; deg++) {
            double th = deg * PI / 180;
            vec3 d = v3_add(v3_scale(t1, sin(th)), v3_scale(n, -cos(th)));
            vec3 t = SENTINEL;
            bool ok = optics_refract(d, n, eta, &t);
            /* TIR exactly where η sin θi > 1 (never within rounding here:
             * the closest case, η = 1.5 at 42°, is 0.0036 above 1). */
            cr_assert_eq(ok, eta * sin(th) <= 1, "eta %g at %d°", eta, deg);
            if (!ok) {
                assert_vec3_eq(t, SENTINEL);
                continue;
            }
            cr_assert_float_eq(v3_length(t), 1.0, EPS, "eta %g at %d°", eta, deg);
            /* n1 sin θi = n2 sin θt, i.e. η sin θi = sin θt */
            cr_assert_float_eq(eta * sin_to(d, n), sin_to(t, n), EPS, "eta %g at %d°", eta, deg);
            cr_assert(v3_dot(t, n) < 0, "t goes through the surface");
            /* t lies in the plane of d and n, on the same side of n as d */
            cr_assert_float_eq(v3_dot(t, v3_cross(n, t1)), 0.0, EPS);
            cr_assert(deg == 0 || v3_dot(t, t1) > 0);
        }
    }
}
