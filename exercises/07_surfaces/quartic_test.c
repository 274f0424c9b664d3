/* Known answers for quartic.c: quartics built from their roots, so the
 * answer is the roots we multiplied out (coefficients worked out by hand in
 * the comments), and the cases where Ferrari's closed form goes wrong. */
#include <criterion/criterion.h>
#include <math.h>

#include "07_surfaces/quartic.h"

#define EPS 1e-12

/* The roots of a x⁴ + … + e by the robust solver equal want[0 .. n−1]. */
static void assert_roots(double a, double b, double c, double d, double e, int n, const double *want, double eps)
{
    double x[4] = {NAN, NAN, NAN, NAN};
    int got = quartic_solve(a, b, c, d, e, x);
    cr_assert_eq(got, n, "%d roots, expected %d (first %.17g)", got, n, x[0]);
    for (int i = 0; i < n; i++)
        cr_assert(fabs(x[i] - want[i]) <= eps, "root %d: got %.17g, expected %.17g", i, x[i], want[i]);
}

Test(quartic, four_simple_roots)
{
    /* (x−1)(x−2)(x−3)(x−4) = x⁴ − 10x³ + 35x² − 50x + 24. */
    assert_roots(1, -10, 35, -50, 24, 4, (double[]){1, 2, 3, 4}, EPS);
    /* The same scaled by −2: the leading coefficient does not matter. */
    assert_roots(-2, 20, -70, 100, -48, 4, (double[]){1, 2, 3, 4}, EPS);
}

Test(quartic, roots_of_both_signs_and_zero)
{
    /* (x+3.5)(x+0.25)(x−0.5)(x−2): (x² + 3.75x + 0.875)(x² − 2.5x + 1)
     * = x⁴ + 1.25x³ − 7.5x² + 1.5625x + 0.875. */
    assert_roots(1, 1.25, -7.5, 1.5625, 0.875, 4, (double[]){-3.5, -0.25, 0.5, 2}, EPS);
    /* x⁴ − x² = x²(x−1)(x+1): a double root at 0. */
    assert_roots(1, 0, -1, 0, 0, 4, (double[]){-1, 0, 0, 1}, EPS);
}

Test(quartic, double_root_is_written_twice)
{
    /* (x−1)²(x−2)(x−3) = (x² − 2x + 1)(x² − 5x + 6) = x⁴ − 7x³ + 17x² − 17x + 6. */
    assert_roots(1, -7, 17, -17, 6, 4, (double[]){1, 1, 2, 3}, EPS);
    /* (x−1)²(x² + 1) = x⁴ − 2x³ + 2x² − 2x + 1: the double root and a complex pair. */
    assert_roots(1, -2, 2, -2, 1, 2, (double[]){1, 1}, EPS);
    /* (x−1)⁴ = x⁴ − 4x³ + 6x² − 4x + 1: four times. */
    assert_roots(1, -4, 6, -4, 1, 4, (double[]){1, 1, 1, 1}, EPS);
}

Test(quartic, double_root_off_the_binary_grid_keeps_full_precision)
{
    /* (x − 0.1)²(x − 2)(x + 3) = (x² − 0.2x + 0.01)(x² + x − 6)
     * = x⁴ + 0.8x³ − 6.19x² + 1.21x − 0.06.  The coefficients are rounded,
     * so the double root either splits by ~√ε ≈ 1e-8 or vanishes; the
     * solver takes it at the derivative's root, where p is rounding noise,
     * to ~1e-16 (a closed form cannot do better than ~1e-8 here). */
    assert_roots(1, 0.8, -6.19, 1.21, -0.06, 4, (double[]){-3, 0.1, 0.1, 2}, EPS);
}

Test(quartic, complex_pairs_have_no_real_roots)
{
    double x[4];
    /* (x² + 1)(x² + 4) = x⁴ + 5x² + 4. */
    cr_assert_eq(quartic_solve(1, 0, 5, 0, 4, x), 0);
    /* (x² + 2x + 5)(x² − 2x + 2) = x⁴ + 0x³ + 3x² − 6x + 10 (roots −1 ± 2i, 1 ± i). */
    cr_assert_eq(quartic_solve(1, 0, 3, -6, 10, x), 0);
    /* (x² + 1)(x − 1)(x − 2) = (x² + 1)(x² − 3x + 2) = x⁴ − 3x³ + 3x² − 3x + 2. */
    assert_roots(1, -3, 3, -3, 2, 2, (double[]){1, 2}, EPS);
}

Test(quartic, close_roots_are_told_apart)
{
    /* (x−1)(x−1−δ)(x+1)(x+2), δ = 1e-6, a near-tangent ray: with
     * q = x² − (2+δ)x + (1+δ) and x² + 3x + 2 the product is
     * x⁴ + (1−δ)x³ + (−3 − 2δ)x² + (−1 + δ)x + (2 + 2δ).  The two roots near
     * 1 differ by 1e-6; p' there is only ~6e-6, so the rounding of p (~1e-15)
     * moves them by up to ~2e-10 (measured: 2.0e-10, 2.2e-10). */
    double dl = 1e-6;
    assert_roots(1, 1 - dl, -3 - 2 * dl, -1 + dl, 2 + 2 * dl, 4, (double[]){-2, -1, 1, 1 + dl}, 1e-9);
}

Test(quartic, wide_dynamic_range)
{
    /* Roots 2⁻¹⁰, 1, 2¹⁰, 2²⁰ (a spread of 2³⁰): the coefficients
     *   b = −(2⁻¹⁰ + 1 + 2¹⁰ + 2²⁰),
     *   c = 2⁻¹⁰ + 1 + 2¹⁰ + 2¹⁰ + 2²⁰ + 2³⁰ (the pairwise products),
     *   d = −(1 + 2¹⁰ + 2²⁰ + 2³⁰), e = 2²⁰
     * are exact in double, so every root must come out to ~1e-16 relative. */
    double r[4] = {ldexp(1, -10), 1, ldexp(1, 10), ldexp(1, 20)};
    double b = -(r[0] + r[1] + r[2] + r[3]);
    double c = r[0] * r[1] + r[0] * r[2] + r[0] * r[3] + r[1] * r[2] + r[1] * r[3] + r[2] * r[3];
    double d = -(r[0] * r[1] * r[2] + r[0] * r[1] * r[3] + r[0] * r[2] * r[3] + r[1] * r[2] * r[3]);
    double e = r[0] * r[1] * r[2] * r[3];
    double x[4];
    cr_assert_eq(quartic_solve(1, b, c, d, e, x), 4);
    for (int i = 0; i < 4; i++)
        cr_assert(fabs(x[i] - r[i]) <= 1e-14 * r[i], "root %d: got %.17g, expected %.17g", i, x[i], r[i]);
}

Test(quartic, ferrari_is_fine_on_a_well_conditioned_quartic)
{
    /* The textbook formula is not wrong, only fragile: on
     * (x−1)(x−2)(x−3)(x−4) it agrees to ~1e-15. */
    double x[4];
    cr_assert_eq(quartic_solve_ferrari(1, -10, 35, -50, 24, x), 4);
    for (int i = 0; i < 4; i++)
        cr_assert_float_eq(x[i], i + 1.0, 1e-12);
}

Test(quartic, ferrari_loses_the_small_root_of_a_wide_range)
{
    /* The quartic of wide_dynamic_range: depressing it (x = y − b/4) and
     * the resolvent subtract terms of order 2⁸⁰ to get the small root's
     * 2⁻¹⁰, so Ferrari returns 0.00364 for 0.000977 (measured, glibc) and
     * 0.9973 for 1; the robust solver has them to 1e-16 (above). */
    double r[4] = {ldexp(1, -10), 1, ldexp(1, 10), ldexp(1, 20)};
    double b = -(r[0] + r[1] + r[2] + r[3]);
    double c = r[0] * r[1] + r[0] * r[2] + r[0] * r[3] + r[1] * r[2] + r[1] * r[3] + r[2] * r[3];
    double d = -(r[0] * r[1] * r[2] + r[0] * r[1] * r[3] + r[0] * r[2] * r[3] + r[1] * r[2] * r[3]);
    double e = r[0] * r[1] * r[2] * r[3];
    double x[4];
    int n = quartic_solve_ferrari(1, b, c, d, e, x);
    cr_assert(n < 4 || fabs(x[0] - r[0]) > 0.5 * r[0], "Ferrari found the smallest root: %.17g", x[0]);
}

Test(quartic, ferrari_merges_close_roots)
{
    /* close_roots_are_told_apart's quartic: Ferrari's zero tolerance turns
     * the two roots 1 and 1 + 1e-6 into one double root at ~1 + 5e-7 (a
     * near-tangent ray loses its short span); the robust solver keeps them
     * apart to 2e-10. */
    double dl = 1e-6, x[4];
    int n = quartic_solve_ferrari(1, 1 - dl, -3 - 2 * dl, -1 + dl, 2 + 2 * dl, x);
    cr_assert(n < 4 || fabs(x[2] - 1) > 1e-7 || fabs(x[3] - (1 + dl)) > 1e-7, "Ferrari resolved them: %.17g %.17g",
              x[2], x[3]);
}

Test(quartic, lower_degrees)
{
    /* a = 0: (x−1)(x−2)(x−3) = x³ − 6x² + 11x − 6. */
    assert_roots(0, 1, -6, 11, -6, 3, (double[]){1, 2, 3}, EPS);
    /* a = b = 0: 2x² − 2 = 0; a = b = c = 0: 4x + 2 = 0. */
    assert_roots(0, 0, 2, 0, -2, 2, (double[]){-1, 1}, EPS);
    assert_roots(0, 0, 0, 4, 2, 1, (double[]){-0.5}, EPS);
    /* Constants, zero or not, have no roots. */
    double x[4];
    cr_assert_eq(quartic_solve(0, 0, 0, 0, 3, x), 0);
    cr_assert_eq(quartic_solve(0, 0, 0, 0, 0, x), 0);
}
