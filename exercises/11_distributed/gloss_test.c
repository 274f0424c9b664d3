/* Known answers for gloss.c: the lobe is a probability density (it
 * integrates to 1 over the sphere, exactly in φ and by quadrature in the
 * angle α from the axis), gloss_perturb draws from exactly that density (its
 * pdf is the lobe, so every ray weighs lobe / pdf = 1, and the mean cosine
 * of the drawn directions is the lobe's (g + 1) / (g + 2)), and the frame
 * around the axis is a right-handed orthonormal basis, near the poles too. */
#include <criterion/criterion.h>
#include <criterion/logging.h>
#include <math.h>

#include "11_distributed/gloss.h"
#include "rng.h"

#define EPS 1e-12
#define SEED 20250611u

static const double EXPONENTS[] = {0, 1, 10, 100, 1000};
#define NEXPONENTS 5

/* A unit vector drawn uniformly over the sphere. */
static vec3 random_unit(rng *r)
{
    double z = 2 * rng_uniform(r) - 1, phi = 2 * RT_PI * rng_uniform(r);
    double s = sqrt(fmax(0, 1 - z * z));
    return v3(s * cos(phi), s * sin(phi), z);
}

/* A unit vector perpendicular to unit a, made without gloss_frame. */
static vec3 perpendicular(vec3 a)
{
    vec3 other = fabs(a.x) < 0.5 ? v3(1, 0, 0) : v3(0, 1, 0);
    return v3_normalize(v3_cross(a, other));
}

/* ---------------------------------------------------------------- the lobe */

Test(gloss, lobe_integrates_to_one_over_the_sphere)
{
    /* The lobe depends only on α, the angle from the axis, so over the
     * sphere ∫ lobe dω = 2π ∫ lobe(cos α) d(cos α), cos α from −1 to 1: the
     * midpoint rule in cos α (fine enough for cos^1000: its error is about
     * (g h)² / 24 of the integral), with the lobe evaluated along a tilted
     * axis in a direction at angle α from it.  The back half contributes
     * nothing at all. */
    vec3 a = v3_normalize(v3(1, -2, 3)), b = perpendicular(a);
    const int steps = 1000000;
    for (int k = 0; k < NEXPONENTS; k++) {
        double g = EXPONENTS[k], front = 0, back = 0;
        for (int i = 0; i < steps; i++) {
            double c = (i + 0.5) / steps, s = sqrt(1 - c * c);
            front += gloss_lobe(a, g, v3_add(v3_scale(a, c), v3_scale(b, s)));
            if (i % 100 == 0)
                back += gloss_lobe(a, g, v3_add(v3_scale(a, -c), v3_scale(b, s)));
        }
        double integral = 2 * RT_PI * front / steps;
        cr_log_info("gloss: g = %g: integral of the lobe %.9f", g, integral);
        cr_assert(fabs(integral - 1) < 1e-6, "g = %g: the lobe integrates to %.12f, not 1", g, integral);
        cr_assert(back == 0, "g = %g: the lobe is not zero behind the axis", g);
    }
}

Test(gloss, lobe_is_its_formula_and_zero_behind_the_axis)
{
    /* (g + 1) / (2π) cos^g α in front, nothing behind the plane
     * perpendicular to the axis. */
    static const double cosines[] = {-1, -0.5, -0.1, 0.1, 0.3, 0.5, 0.9, 1};
    vec3 a = v3_normalize(v3(0.3, 0.4, -0.5)), b = perpendicular(a);
    for (int k = 0; k < NEXPONENTS; k++)
        for (int i = 0; i < 8; i++) {
            double g = EXPONENTS[k], c = cosines[i];
            double got = gloss_lobe(a, g, v3_add(v3_scale(a, c), v3_scale(b, sqrt(1 - c * c))));
            double want = c > 0 ? (g + 1) / (2 * RT_PI) * pow(c, g) : 0;
            cr_assert(fabs(got - want) <= 1e-9 * want, "g = %g, cos α = %g: lobe %.17g, expected %.17g", g, c, got,
                      want);
        }
}

/* ---------------------------------------------------------------- drawing from it */

Test(gloss, perturbed_directions_are_unit_and_on_the_axis_side)
{
    rng r;
    rng_seed(&r, SEED, 1);
    for (int k = 0; k < NEXPONENTS; k++)
        for (int i = 0; i < 20000; i++) {
            vec3 a = random_unit(&r), w;
            double pdf = gloss_perturb(a, EXPONENTS[k], rng_uniform(&r), rng_uniform(&r), &w);
            cr_assert(fabs(v3_length(w) - 1) < EPS, "g = %g: |w| = %.17g", EXPONENTS[k], v3_length(w));
            cr_assert(v3_dot(w, a) > 0, "g = %g: w · a = %g, behind the axis", EXPONENTS[k], v3_dot(w, a));
            cr_assert(pdf > 0 && isfinite(pdf), "g = %g: pdf %g", EXPONENTS[k], pdf);
        }
}

Test(gloss, pdf_of_a_perturbed_direction_is_the_lobe_there)
{
    /* So lobe / pdf = 1: a glossy reflection neither makes nor loses light. */
    rng r;
    rng_seed(&r, SEED, 2);
    for (int k = 0; k < NEXPONENTS; k++)
        for (int i = 0; i < 20000; i++) {
            double g = EXPONENTS[k];
            vec3 a = random_unit(&r), w;
            double pdf = gloss_perturb(a, g, rng_uniform(&r), rng_uniform(&r), &w);
            double lobe = gloss_lobe(a, g, w);
            cr_assert(fabs(lobe / pdf - 1) < 1e-9, "g = %g: lobe %.17g but pdf %.17g (ratio %.17g)", g, lobe, pdf,
                      lobe / pdf);
        }
}

Test(gloss, perturbed_directions_follow_the_lobe)
{
    /* Under the lobe cos α has the density (g + 1) c^g on [0, 1]: its mean is
     * (g + 1) / (g + 2), its mean square (g + 1) / (g + 3), and half the
     * directions have cos α below 2^(−1/(g+1)) (the CDF is c^(g+1)).  The
     * turn about the axis is even: the components along the frame average
     * 0.  Each within three standard errors. */
    const int n = 200000;
    rng r;
    rng_seed(&r, SEED, 3);
    for (int k = 0; k < NEXPONENTS; k++) {
        double g = EXPONENTS[k];
        vec3 a = random_unit(&r), b1 = perpendicular(a), b2 = v3_cross(a, b1);
        double median = pow(0.5, 1 / (g + 1));
        double sum = 0, sum2 = 0, along1 = 0, along2 = 0;
        int below = 0;
        for (int i = 0; i < n; i++) {
            vec3 w;
            gloss_perturb(a, g, rng_uniform(&r), rng_uniform(&r), &w);
            double c = v3_dot(w, a);
            sum += c;
            sum2 += c * c;
            below += c < median;
            along1 += v3_dot(w, b1);
            along2 += v3_dot(w, b2);
        }
        double mean = sum / n, want = (g + 1) / (g + 2);
        double var = (g + 1) / (g + 3) - want * want; /* of cos α under the lobe */
        double se = sqrt(var / n);
        cr_log_info("gloss: g = %g: mean cos %.6f ± %.2g (expected %.6f)", g, mean, se, want);
        cr_assert(fabs(mean - want) < 3 * se, "g = %g: mean cos α %.8f, expected %.8f ± 3 × %.3g", g, mean, want,
                  se);
        cr_assert(fabs(sum2 / n - (g + 1) / (g + 3)) < 0.01 * (g + 1) / (g + 3), "g = %g: mean cos² %.6f", g,
                  sum2 / n);
        double half_se = sqrt(0.25 / n);
        cr_assert(fabs((double)below / n - 0.5) < 3 * half_se, "g = %g: %.5f of the directions below the median",
                  g, (double)below / n);
        /* sin α cos φ has variance E[sin² α] / 2 <= 1/2 */
        double turn_se = sqrt((1 - sum2 / n) / 2 / n) + 1e-300;
        cr_assert(fabs(along1 / n) < 3 * turn_se && fabs(along2 / n) < 3 * turn_se,
                  "g = %g: the turn about the axis is lopsided: mean (%.3g, %.3g) ± %.2g", g, along1 / n,
                  along2 / n, turn_se);
    }
}

Test(gloss, g_zero_spreads_directions_evenly_over_the_hemisphere)
{
    /* g = 0: uniform over the hemisphere, pdf 1/(2π), mean cos α 1/2. */
    vec3 a = v3(0, 0, 1), w;
    double pdf = gloss_perturb(a, 0, 0.3, 0.7, &w);
    cr_assert(fabs(pdf - 1 / (2 * RT_PI)) < EPS, "pdf %.17g", pdf);
    cr_assert(fabs(w.z - 0.7) < EPS, "cos α = 1 − u = 0.7 for u = 0.3: %.17g", w.z);
}

/* ---------------------------------------------------------------- the frame */

static void assert_frame(vec3 a)
{
    vec3 b1, b2;
    gloss_frame(a, &b1, &b2);
    double d[] = {v3_dot(a, b1), v3_dot(a, b2), v3_dot(b1, b2), v3_length(b1) - 1, v3_length(b2) - 1};
    for (int k = 0; k < 5; k++)
        cr_assert(fabs(d[k]) < EPS, "axis (%.17g, %.17g, %.17g): not orthonormal (check %d: %g)", a.x, a.y, a.z, k,
                  d[k]);
    vec3 c = v3_cross(b1, b2);
    cr_assert(v3_length(v3_sub(c, a)) < EPS, "axis (%.17g, %.17g, %.17g): b1 × b2 = (%g, %g, %g), not the axis",
              a.x, a.y, a.z, c.x, c.y, c.z);
}

Test(gloss, frame_is_orthonormal_and_right_handed_near_the_poles)
{
    const double tiny[] = {0, 1e-300, 1e-12, 1e-8, 1e-4};
    for (int k = 0; k < 5; k++)
        for (int sz = -1; sz <= 1; sz += 2) {
            double t = tiny[k];
            assert_frame(v3_normalize(v3(t, 0, sz)));
            assert_frame(v3_normalize(v3(0, -t, sz)));
            assert_frame(v3_normalize(v3(t, t, sz)));
        }
    assert_frame(v3(0, 0, -0.0 - 1));
    assert_frame(v3(1, 0, -0.0));
    assert_frame(v3(0, -1, 0.0));
}

Test(gloss, frame_is_orthonormal_and_right_handed_for_random_axes)
{
    rng r;
    rng_seed(&r, SEED, 4);
    for (int i = 0; i < 100000; i++)
        assert_frame(random_unit(&r));
}
