/* rng_test.c · PCG32 against its reference, and per-sample seeding */
#include <criterion/criterion.h>

#include <math.h>

#include "rng.h"

Test(rng, matches_pcg32_demo_reference_output)
{
    /* pcg32-demo (pcg-c-basic): pcg32_srandom_r(&rng, 42u, 54u), first six outputs */
    static const uint32_t expected[] = {0xa15c02b7, 0x7b47f409, 0xba1d3330, 0x83d2f293, 0xbfa4784b, 0xcbed606e};
    rng r;
    rng_seed(&r, 42u, 54u);
    for (int i = 0; i < 6; i++) {
        uint32_t got = rng_u32(&r);
        cr_assert_eq(got, expected[i], "output %d: 0x%08x, expected 0x%08x", i, got, expected[i]);
    }
}

Test(rng, for_sample_is_deterministic)
{
    rng a = rng_for_sample(7, 12, 34, 5), b = rng_for_sample(7, 12, 34, 5);
    for (int i = 0; i < 100; i++)
        cr_assert_eq(rng_u32(&a), rng_u32(&b));
}

/* Every neighbour in seed, x, y and sample starts somewhere else, on another stream. */
Test(rng, for_sample_differs_for_neighbours)
{
    rng base = rng_for_sample(1, 100, 200, 3);
    rng others[] = {
        rng_for_sample(2, 100, 200, 3), rng_for_sample(1, 101, 200, 3), rng_for_sample(1, 99, 200, 3),
        rng_for_sample(1, 100, 201, 3), rng_for_sample(1, 100, 199, 3), rng_for_sample(1, 100, 200, 4),
        rng_for_sample(1, 200, 100, 3), /* transposed */
    };
    for (size_t i = 0; i < sizeof others / sizeof others[0]; i++) {
        cr_assert_neq(others[i].state, base.state, "neighbour %zu has the same state", i);
        cr_assert_neq(others[i].inc, base.inc, "neighbour %zu has the same stream", i);
        rng a = base, b = others[i];
        cr_assert_neq(rng_u32(&a), rng_u32(&b), "neighbour %zu has the same first output", i);
    }
}

/* Unrelated, not just different: the first uniform of each pixel should not
 * predict the one of its right-hand neighbour (a plain seed + x would). */
Test(rng, for_sample_neighbours_are_uncorrelated)
{
    enum { N = 256 };
    static double u[N][N + 1];
    for (int y = 0; y < N; y++)
        for (int x = 0; x <= N; x++) {
            rng r = rng_for_sample(42, x, y, 0);
            u[y][x] = rng_uniform(&r);
        }
    double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    for (int y = 0; y < N; y++)
        for (int x = 0; x < N; x++) {
            double p = u[y][x], q = u[y][x + 1];
            sx += p, sy += q, sxx += p * p, syy += q * q, sxy += p * q;
        }
    double n = (double)N * N;
    double corr = (sxy - sx * sy / n) / sqrt((sxx - sx * sx / n) * (syy - sy * sy / n));
    /* 1 / sqrt(65536) = 0.004 is one standard deviation: 0.02 is five. */
    cr_assert_lt(fabs(corr), 0.02, "seed 42: correlation of horizontal neighbours %g", corr);
}

Test(rng, uniform_is_in_0_1_with_mean_half_and_flat_histogram)
{
    enum { DRAWS = 1000000, BINS = 16 };
    const uint64_t seed = 2024;
    rng r;
    rng_seed(&r, seed, 1);
    long bins[BINS] = {0};
    double sum = 0, sum2 = 0;
    for (int i = 0; i < DRAWS; i++) {
        double u = rng_uniform(&r);
        cr_assert(u >= 0 && u < 1, "seed %llu: draw %d = %.17g outside [0, 1)", (unsigned long long)seed, i, u);
        sum += u;
        sum2 += u * u;
        bins[(int)(u * BINS)]++;
    }
    double mean = sum / DRAWS, var = sum2 / DRAWS - mean * mean;
    /* The mean's standard deviation is sqrt(1/12 / 1e6) = 0.00029: 0.0015 is
     * five of them; a generator that lost its top bit would be off by 0.25. */
    cr_assert_float_eq(mean, 0.5, 0.0015, "seed %llu: mean %g", (unsigned long long)seed, mean);
    cr_assert_float_eq(var, 1.0 / 12, 0.001, "seed %llu: variance %g", (unsigned long long)seed, var);
    /* Chi-square with 15 degrees of freedom: 37.7 is the 0.1% tail. */
    double expected = (double)DRAWS / BINS, chi2 = 0;
    for (int b = 0; b < BINS; b++)
        chi2 += (bins[b] - expected) * (bins[b] - expected) / expected;
    cr_assert_lt(chi2, 37.7, "seed %llu: chi-square %g over %d bins", (unsigned long long)seed, chi2, BINS);
}

/* Exactly the 32 bits times 2^-32, so the largest value is 1 - 2^-32: an
 * all-ones output is hard to aim for, so the scaling is checked instead. */
Test(rng, uniform_is_32_bits_times_2_to_the_minus_32)
{
    rng r, copy;
    rng_seed(&r, 1, 1);
    copy = r;
    for (int i = 0; i < 1000; i++) {
        uint32_t bits = rng_u32(&copy);
        cr_assert_eq(rng_uniform(&r), bits * 0x1p-32, "draw %d", i);
    }
}
