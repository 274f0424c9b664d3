/* Known answers for sampler.c: the structure each sampler promises (pbrt's
 * elementary-interval test for Sobol', one point per stratum for the
 * stratified sampler), jitter that is uniform inside a stratum, the range,
 * determinism and independence of slots, and the rate at which each one's
 * error falls on an integrand with edges: N^-1/2 for random samples, about
 * N^-3/4 for stratified and Sobol' points (Mitchell 1996). */
#include <criterion/criterion.h>
#include <criterion/logging.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "11_distributed/sampler.h"

#define MAX_N 1024

typedef struct {
    double u, v;
} point;

static const sampler_kind all_kinds[] = {SAMPLER_RANDOM, SAMPLER_STRATIFIED, SAMPLER_SOBOL};

/* Sample `index` of pixel (x, y) started as the stage starts it: its own
 * generator from rng_for_sample, kept in *r. */
static sampler start(sampler_kind kind, int n, uint64_t seed, int x, int y, int index, rng *r)
{
    *r = rng_for_sample(seed, x, y, index);
    sampler sm;
    sampler_start(&sm, kind, n, seed, x, y, index, r);
    return sm;
}

/* The 2D points of one slot of a pixel's n samples; the slots before it are
 * taken as 2D pairs. */
static void pixel_2d(sampler_kind kind, int n, uint64_t seed, int x, int y, int slot, point *out)
{
    for (int i = 0; i < n; i++) {
        rng r;
        sampler sm = start(kind, n, seed, x, y, i, &r);
        double u, v;
        for (int s = 0; s < slot; s++)
            sampler_2d(&sm, &u, &v);
        sampler_2d(&sm, &out[i].u, &out[i].v);
    }
}

/* The numbers of one 1D slot of a pixel's n samples. */
static void pixel_1d(sampler_kind kind, int n, uint64_t seed, int x, int y, int slot, double *out)
{
    for (int i = 0; i < n; i++) {
        rng r;
        sampler sm = start(kind, n, seed, x, y, i, &r);
        for (int s = 0; s < slot; s++)
            sampler_1d(&sm);
        out[i] = sampler_1d(&sm);
    }
}

/* Every cell of an nx × ny grid over [0,1)^2 holds exactly one of the n points. */
static void assert_one_per_cell(const point *p, int n, int nx, int ny, const char *what)
{
    static int count[MAX_N];
    cr_assert(nx * ny == n && n <= MAX_N);
    memset(count, 0, sizeof count);
    for (int i = 0; i < n; i++) {
        int cx = (int)(p[i].u * nx), cy = (int)(p[i].v * ny);
        cr_assert(cx >= 0 && cx < nx && cy >= 0 && cy < ny, "%s: point %d (%.17g, %.17g) outside", what, i,
                  p[i].u, p[i].v);
        count[cx + nx * cy]++;
    }
    for (int c = 0; c < n; c++)
        cr_assert_eq(count[c], 1, "%s: cell (%d, %d) of %d × %d holds %d points", what, c % nx, c / nx, nx, ny,
                     count[c]);
}

/* pbrt's elementary-interval test: n = 2^m points are a (0,m,2)-net when
 * every box 2^-a × 2^-b with a + b = m holds exactly one of them. */
static void assert_net(const point *p, int n, const char *what)
{
    int m = 0;
    while ((1 << m) < n)
        m++;
    cr_assert_eq(1 << m, n);
    for (int a = 0; a <= m; a++) {
        char shape[160];
        snprintf(shape, sizeof shape, "%s, boxes 2^-%d × 2^-%d", what, a, m - a);
        assert_one_per_cell(p, n, 1 << a, 1 << (m - a), shape);
    }
}

/* Where a number lies inside its stratum of width 1/n, as a fraction. */
static double offset_in_stratum(double u, int n)
{
    return u * n - floor(u * n);
}

/* Pearson's correlation of n pairs. */
static double correlation(const double *a, const double *b, int n)
{
    double ma = 0, mb = 0, sab = 0, saa = 0, sbb = 0;
    for (int i = 0; i < n; i++)
        ma += a[i] / n, mb += b[i] / n;
    for (int i = 0; i < n; i++) {
        sab += (a[i] - ma) * (b[i] - mb);
        saa += (a[i] - ma) * (a[i] - ma);
        sbb += (b[i] - mb) * (b[i] - mb);
    }
    return sab / sqrt(saa * sbb);
}

/* ---------------------------------------------------------------- the names */

Test(sampler, names_follow_the_kinds_and_end_in_null)
{
    cr_assert_str_eq(sampler_names[SAMPLER_RANDOM], "random");
    cr_assert_str_eq(sampler_names[SAMPLER_STRATIFIED], "stratified");
    cr_assert_str_eq(sampler_names[SAMPLER_SOBOL], "sobol");
    cr_assert_null(sampler_names[3]);
}

/* ---------------------------------------------------------------- structure */

Test(sampler, sobol_pixel_sets_of_2_to_the_m_are_0m2_nets_in_every_slot)
{
    static point p[256];
    for (int n = 1; n <= 256; n *= 2)
        for (int pixel = 0; pixel < 6; pixel++)
            for (uint64_t seed = 0; seed < 3; seed++)
                for (int slot = 0; slot < 5; slot++) {
                    int x = pixel * 37, y = pixel * 11 + 3;
                    pixel_2d(SAMPLER_SOBOL, n, seed, x, y, slot, p);
                    char what[80];
                    snprintf(what, sizeof what, "N %d, pixel (%d, %d), seed %d, slot %d", n, x, y, (int)seed, slot);
                    assert_net(p, n, what);
                }
}

Test(sampler, sobol_aligned_prefixes_of_256_samples_are_nets)
{
    /* Adaptive sampling may stop a pixel after any 2^k of its N samples. */
    static point p[256];
    for (int pixel = 0; pixel < 8; pixel++)
        for (int slot = 0; slot < 4; slot++) {
            pixel_2d(SAMPLER_SOBOL, 256, 7 + (uint64_t)pixel, pixel, 2 * pixel, slot, p);
            for (int k = 1; k <= 128; k *= 2) {
                char what[80];
                snprintf(what, sizeof what, "first %d of 256, pixel %d, slot %d", k, pixel, slot);
                assert_net(p, k, what);
            }
        }
}

Test(sampler, sobol_1d_slots_put_one_of_2_to_the_m_in_each_stratum)
{
    static double u[256];
    static point p[256];
    for (int n = 1; n <= 256; n *= 2)
        for (int pixel = 0; pixel < 6; pixel++)
            for (int slot = 0; slot < 4; slot++) {
                pixel_1d(SAMPLER_SOBOL, n, 42, pixel, pixel + 1, slot, u);
                for (int i = 0; i < n; i++)
                    p[i] = (point){u[i], 0};
                char what[80];
                snprintf(what, sizeof what, "1D, N %d, pixel %d, slot %d", n, pixel, slot);
                assert_one_per_cell(p, n, n, 1, what);
            }
}

#define PAIR_PIXELS 20000

Test(sampler, sobol_points_are_owen_scrambled_not_just_shifted)
{
    /* The two samples of a pixel with N = 2 are Sobol' points 2c and 2c + 1,
     * which differ in their first binary digit only: half apart.  An Owen
     * scramble flips every later digit of each by a coin of its own (the coin
     * depends on the digits above, which differ), so the two land at
     * independent places in their halves.  Unscrambled, or shifted by one
     * xor for the whole set (a digital shift), they stay exactly half apart. */
    static double off_a[PAIR_PIXELS], off_b[PAIR_PIXELS];
    for (int axis = 0; axis < 2; axis++) {
        int half_apart = 0;
        for (int t = 0; t < PAIR_PIXELS; t++) {
            point p[2];
            pixel_2d(SAMPLER_SOBOL, 2, 8, t % 100, t / 100, t % 4, p);
            double a = axis ? p[0].v : p[0].u, b = axis ? p[1].v : p[1].u;
            half_apart += fabs(a - b) == 0.5;
            off_a[t] = offset_in_stratum(a, 2);
            off_b[t] = offset_in_stratum(b, 2);
        }
        double r = correlation(off_a, off_b, PAIR_PIXELS);
        cr_log_info("Sobol', N 2, %c: %d of %d pairs half apart, r(offsets in their halves) %+.4f", "uv"[axis],
                    half_apart, PAIR_PIXELS, r);
        cr_assert(half_apart < 3, "%c: %d of %d pairs of points exactly half apart", "uv"[axis], half_apart,
                  PAIR_PIXELS);
        cr_assert(fabs(r) < 5 / sqrt(PAIR_PIXELS), "%c: the pair's offsets in their halves correlate, r %.4f",
                  "uv"[axis], r);
    }
}

/* N, and the nx × ny grid it is cut into: the largest divisor of N not
 * above √N columns. */
static const struct {
    int n, nx, ny;
} grids[] = {{16, 4, 4}, {12, 3, 4}, {7, 1, 7}, {64, 8, 8}};

Test(sampler, stratified_2d_slots_put_one_point_in_each_of_nx_by_ny_strata)
{
    static point p[64];
    for (size_t g = 0; g < sizeof grids / sizeof grids[0]; g++)
        for (int pixel = 0; pixel < 8; pixel++)
            for (uint64_t seed = 0; seed < 3; seed++)
                for (int slot = 0; slot < 5; slot++) {
                    pixel_2d(SAMPLER_STRATIFIED, grids[g].n, seed, pixel, 3 * pixel, slot, p);
                    char what[80];
                    snprintf(what, sizeof what, "N %d, pixel %d, seed %d, slot %d", grids[g].n, pixel, (int)seed,
                             slot);
                    assert_one_per_cell(p, grids[g].n, grids[g].nx, grids[g].ny, what);
                }
}

Test(sampler, stratified_1d_slots_put_one_number_in_each_of_n_strata)
{
    static double u[64];
    static point p[64];
    for (size_t g = 0; g < sizeof grids / sizeof grids[0]; g++)
        for (int pixel = 0; pixel < 8; pixel++)
            for (int slot = 0; slot < 5; slot++) {
                int n = grids[g].n;
                pixel_1d(SAMPLER_STRATIFIED, n, 5, pixel, 0, slot, u);
                for (int i = 0; i < n; i++)
                    p[i] = (point){u[i], 0};
                char what[80];
                snprintf(what, sizeof what, "1D, N %d, pixel %d, slot %d", n, pixel, slot);
                assert_one_per_cell(p, n, n, 1, what);
            }
}

/* ---------------------------------------------------------------- jitter */

/* Jittered offsets are uniform on [0, 1): mean 1/2, variance 1/12, flat
 * histogram, none at the centre, and they differ between the samples of one
 * pixel.  `within` is the mean over pixels of the variance of the offsets
 * inside one pixel. */
static void assert_uniform_offsets(const double *off, int count, double within, const char *what)
{
    double mean = 0, var = 0;
    int bins[10] = {0}, centred = 0;
    for (int i = 0; i < count; i++) {
        mean += off[i];
        bins[(int)(off[i] * 10)]++;
        centred += fabs(off[i] - 0.5) < 1e-9;
    }
    mean /= count;
    for (int i = 0; i < count; i++)
        var += (off[i] - mean) * (off[i] - mean);
    var /= count - 1;
    double chi2 = 0, expect = count / 10.0;
    for (int b = 0; b < 10; b++)
        chi2 += (bins[b] - expect) * (bins[b] - expect) / expect;
    /* standard errors of a uniform's mean and variance: √(1/12 / n) and
     * √((1/80 - 1/144) / n) */
    double se_mean = sqrt(1.0 / 12 / count), se_var = sqrt((1.0 / 80 - 1.0 / 144) / count);
    cr_log_info("%s: mean %.4f, variance %.5f, within a pixel %.5f, chi^2 %.1f", what, mean, var, within, chi2);
    cr_assert_eq(centred, 0, "%s: %d offsets at the centre of their stratum", what, centred);
    cr_assert(fabs(mean - 0.5) < 5 * se_mean, "%s: mean offset %.5f, expected 0.5 ± %.5f", what, mean, 5 * se_mean);
    cr_assert(fabs(var - 1.0 / 12) < 5 * se_var, "%s: variance %.5f, expected 1/12 ± %.5f", what, var, 5 * se_var);
    cr_assert(chi2 < 40, "%s: chi^2 of 10 bins %.1f (9 degrees of freedom, 40 is p < 1e-5)", what, chi2);
    cr_assert(fabs(within - 1.0 / 12) < 0.1 / 12, "%s: variance inside one pixel %.5f, expected 1/12", what, within);
}

#define JITTER_PIXELS 1000

Test(sampler, stratified_points_are_jittered_uniformly_inside_their_strata)
{
    static double off_u[JITTER_PIXELS * 16], off_v[JITTER_PIXELS * 16], off_1d[JITTER_PIXELS * 16];
    point p[16];
    double u[16];
    for (size_t g = 0; g < 2; g++) { /* 16 = 4 × 4 and 12 = 3 × 4 */
        int n = grids[g].n, nx = grids[g].nx, ny = grids[g].ny, count = 0;
        double within_u = 0, within_v = 0, within_1d = 0;
        for (int t = 0; t < JITTER_PIXELS; t++) {
            pixel_2d(SAMPLER_STRATIFIED, n, (uint64_t)t, t % 40, t / 40, t % 3, p);
            pixel_1d(SAMPLER_STRATIFIED, n, (uint64_t)t, t % 40, t / 40, 2, u);
            double su = 0, sv = 0, s1 = 0, qu = 0, qv = 0, q1 = 0;
            for (int i = 0; i < n; i++, count++) {
                off_u[count] = offset_in_stratum(p[i].u, nx);
                off_v[count] = offset_in_stratum(p[i].v, ny);
                off_1d[count] = offset_in_stratum(u[i], n);
                su += off_u[count], qu += off_u[count] * off_u[count];
                sv += off_v[count], qv += off_v[count] * off_v[count];
                s1 += off_1d[count], q1 += off_1d[count] * off_1d[count];
            }
            within_u += (qu - su * su / n) / (n - 1) / JITTER_PIXELS;
            within_v += (qv - sv * sv / n) / (n - 1) / JITTER_PIXELS;
            within_1d += (q1 - s1 * s1 / n) / (n - 1) / JITTER_PIXELS;
        }
        /* each axis has jitter bits of its own */
        double r_uv = correlation(off_u, off_v, count);
        cr_log_info("N %d: r(u offset, v offset) %+.4f", n, r_uv);
        cr_assert(fabs(r_uv) < 5 / sqrt(count), "N %d: the offsets in u and v are correlated, r %.4f", n, r_uv);
        char what[64];
        snprintf(what, sizeof what, "N %d, u in columns of %d", n, nx);
        assert_uniform_offsets(off_u, count, within_u, what);
        snprintf(what, sizeof what, "N %d, v in rows of %d", n, ny);
        assert_uniform_offsets(off_v, count, within_v, what);
        snprintf(what, sizeof what, "N %d, 1D", n);
        assert_uniform_offsets(off_1d, count, within_1d, what);
    }
}

/* ---------------------------------------------------------------- range, determinism, independence */

Test(sampler, every_number_lies_in_0_1_and_sobols_are_multiples_of_2_to_the_minus_32)
{
    static const int sizes[] = {1, 2, 3, 7, 12, 16, 100, 256};
    for (size_t k = 0; k < 3; k++)
        for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; s++)
            for (int pixel = 0; pixel < 20; pixel++)
                for (int i = 0; i < sizes[s]; i++) {
                    rng r;
                    sampler sm = start(all_kinds[k], sizes[s], (uint64_t)pixel * 977, pixel, 7, i, &r);
                    for (int slot = 0; slot < 8; slot++) {
                        double u, v = 0.5;
                        if (slot % 3 == 2)
                            u = sampler_1d(&sm);
                        else
                            sampler_2d(&sm, &u, &v);
                        cr_assert(u >= 0 && u < 1 && v >= 0 && v < 1, "%s, N %d, sample %d, slot %d: (%.17g, %.17g)",
                                  sampler_names[all_kinds[k]], sizes[s], i, slot, u, v);
                        /* Sobol' and random numbers are 32-bit fractions k 2^-32, so
                         * the largest is 1 - 2^-32 */
                        if (all_kinds[k] != SAMPLER_STRATIFIED)
                            cr_assert(ldexp(u, 32) == floor(ldexp(u, 32)) && ldexp(v, 32) == floor(ldexp(v, 32)),
                                      "%s: (%.17g, %.17g) are not multiples of 2^-32", sampler_names[all_kinds[k]], u,
                                      v);
                    }
                }
}

/* The first eight slots of a sample, 2D, 2D, 1D, 2D, ...: 13 numbers. */
static void first_slots(sampler *sm, double out[13])
{
    int k = 0;
    for (int slot = 0; slot < 8; slot++)
        if (slot == 2 || slot == 5)
            out[k++] = sampler_1d(sm);
        else
            sampler_2d(sm, &out[k], &out[k + 1]), k += 2;
}

Test(sampler, the_same_arguments_give_the_same_numbers)
{
    /* Other samples drawn in between, as another thread or pixel would, must
     * not change them: no state outside the sampler and its generator. */
    for (size_t k = 0; k < 3; k++)
        for (int i = 0; i < 16; i++) {
            double a[13], b[13];
            rng ra, rb, rc;
            sampler sa = start(all_kinds[k], 16, 99, 12, 34, i, &ra);
            first_slots(&sa, a);
            for (size_t other = 0; other < 3; other++) {
                sampler sc = start(all_kinds[other], 7, 1, 0, 0, i % 7, &rc);
                for (int s = 0; s <= i; s++)
                    sampler_1d(&sc);
            }
            sampler sb = start(all_kinds[k], 16, 99, 12, 34, i, &rb);
            first_slots(&sb, b);
            cr_assert(memcmp(a, b, sizeof a) == 0, "%s, sample %d: two runs differ", sampler_names[all_kinds[k]], i);
        }
}

Test(sampler, a_slot_does_not_depend_on_what_the_slots_before_it_were)
{
    /* Stratified and Sobol' numbers are a function of the slot's number, so
     * a light that asks for more or fewer slots does not move the others. */
    for (int k = 1; k < 3; k++)
        for (int i = 0; i < 16; i++) {
            rng ra, rb;
            sampler sa = start(all_kinds[k], 16, 3, 5, 6, i, &ra);
            sampler sb = start(all_kinds[k], 16, 3, 5, 6, i, &rb);
            double u, v, ua, va, ub, vb;
            sampler_2d(&sa, &u, &v), sampler_1d(&sa), sampler_2d(&sa, &u, &v);
            sampler_1d(&sb), sampler_1d(&sb), sampler_1d(&sb);
            sampler_2d(&sa, &ua, &va);
            sampler_2d(&sb, &ub, &vb);
            cr_assert(ua == ub && va == vb, "%s, sample %d: slot 3 is (%.17g, %.17g) after 2D, 1D, 2D but (%.17g, %.17g) after 1D, 1D, 1D",
                      sampler_names[all_kinds[k]], i, ua, va, ub, vb);
        }
}

Test(sampler, random_numbers_come_from_the_samples_generator)
{
    rng r;
    sampler sm = start(SAMPLER_RANDOM, 4, 17, 1, 2, 3, &r);
    rng copy = rng_for_sample(17, 1, 2, 3);
    double u, v;
    sampler_2d(&sm, &u, &v);
    cr_assert(u == rng_uniform(&copy) && v == rng_uniform(&copy));
    cr_assert(sampler_1d(&sm) == rng_uniform(&copy));
}

Test(sampler, different_pixels_and_seeds_get_different_points)
{
    for (size_t k = 0; k < 3; k++) {
        point p[4][16];
        pixel_2d(all_kinds[k], 16, 1, 3, 5, 0, p[0]);
        pixel_2d(all_kinds[k], 16, 1, 5, 3, 0, p[1]);
        pixel_2d(all_kinds[k], 16, 1, 3, 6, 0, p[2]);
        pixel_2d(all_kinds[k], 16, 2, 3, 5, 0, p[3]);
        for (int a = 0; a < 4; a++)
            for (int b = a + 1; b < 4; b++)
                for (int i = 0; i < 16; i++)
                    cr_assert(p[a][i].u != p[b][i].u || p[a][i].v != p[b][i].v,
                              "%s: sample %d is (%.17g, %.17g) in sets %d and %d", sampler_names[all_kinds[k]], i,
                              p[a][i].u, p[a][i].v, a, b);
    }
}

#define SLOT_PIXELS 4000

Test(sampler, slots_are_independent_of_each_other)
{
    /* Over many pixels, the numbers of slot 0 are uncorrelated with those of
     * slots 1 and 2: |r| below 5/√count, 5 standard errors for independent
     * samples, 4 for Sobol's pairing below.  Inside one pixel the slots must
     * also be paired at random.  A uniformly random pairing makes r² average
     * 1/(N - 1) = 0.067 over pixels; Sobol's shuffle, an Owen scramble of the
     * index bits, draws from the nested permutations only, which gives 0.099
     * even with ideal coin flips (it is what keeps every prefix of 2^k samples
     * a net).  Slots that keep the pixel's order (no shuffle per slot) line
     * up: 0.59 for Sobol', near 1 for strata. */
    enum { N = 16, COUNT = SLOT_PIXELS * N };
    static double u0[COUNT], v0[COUNT], u1[COUNT], v1[COUNT], t2[COUNT];
    for (size_t k = 0; k < 3; k++) {
        double r2[4] = {0};
        for (int t = 0; t < SLOT_PIXELS; t++) {
            int at = t * N;
            for (int i = 0; i < N; i++) {
                rng r;
                sampler sm = start(all_kinds[k], N, 11, t % 50, t / 50, i, &r);
                sampler_2d(&sm, &u0[at + i], &v0[at + i]);
                sampler_2d(&sm, &u1[at + i], &v1[at + i]);
                t2[at + i] = sampler_1d(&sm);
                cr_assert(u0[at + i] != u1[at + i] || v0[at + i] != v1[at + i]);
            }
            r2[0] += pow(correlation(u0 + at, u1 + at, N), 2) / SLOT_PIXELS;
            r2[1] += pow(correlation(v0 + at, v1 + at, N), 2) / SLOT_PIXELS;
            r2[2] += pow(correlation(u0 + at, v1 + at, N), 2) / SLOT_PIXELS;
            r2[3] += pow(correlation(u0 + at, t2 + at, N), 2) / SLOT_PIXELS;
        }
        const char *name = sampler_names[all_kinds[k]];
        double pooled[4] = {correlation(u0, u1, COUNT), correlation(v0, v1, COUNT), correlation(u0, v1, COUNT),
                            correlation(u0, t2, COUNT)};
        static const char *pair[4] = {"u0, u1", "v0, v1", "u0, v1", "u0, t2"};
        for (int q = 0; q < 4; q++) {
            cr_log_info("%s: r(%s) pooled %+.4f, mean r² in a pixel %.4f (random pairing: %.4f)", name, pair[q],
                        pooled[q], r2[q], 1.0 / (N - 1));
            cr_assert(fabs(pooled[q]) < 5 / sqrt(COUNT), "%s: r(%s) = %.4f over %d samples", name, pair[q],
                      pooled[q], COUNT);
            cr_assert(r2[q] < 2.0 / (N - 1), "%s: r(%s)² averages %.4f in a pixel, random pairing gives %.4f", name,
                      pair[q], r2[q], 1.0 / (N - 1));
        }
    }
}

/* ---------------------------------------------------------------- convergence */

/* The indicator of a disc of radius 0.4 centred in the unit square: its
 * edge is what stratification is good at (Mitchell 1996). */
static double in_disc(double u, double v)
{
    return (u - 0.5) * (u - 0.5) + (v - 0.5) * (v - 0.5) < 0.16 ? 1 : 0;
}

#define TRIALS 1000

/* The slope of log RMSE against log N, fitted by least squares, over N = 4,
 * 16, 64, 256, 1024, each RMSE over TRIALS independent pixels. */
static double error_slope(sampler_kind kind, uint64_t base_seed, double rmse[5])
{
    const double exact = 0.16 * 3.14159265358979323846; /* 0.4² π */
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int e = 0; e < 5; e++) {
        int n = 4 << (2 * e);
        double sq = 0;
        for (int t = 0; t < TRIALS; t++) {
            double sum = 0;
            for (int i = 0; i < n; i++) {
                rng r;
                sampler sm = start(kind, n, base_seed + (uint64_t)t, t % 64, t / 64, i, &r);
                double u, v;
                sampler_2d(&sm, &u, &v);
                sum += in_disc(u, v);
            }
            sq += (sum / n - exact) * (sum / n - exact);
        }
        rmse[e] = sqrt(sq / TRIALS);
        double x = log(n), y = log(rmse[e]);
        sx += x, sy += y, sxx += x * x, sxy += x * y;
    }
    return (5 * sxy - sx * sy) / (5 * sxx - sx * sx);
}

Test(sampler, error_falls_as_n_to_the_minus_half_for_random_and_faster_for_strata_and_sobol)
{
    static const double lo[3] = {-0.6, -INFINITY, -INFINITY}, hi[3] = {-0.4, -0.65, -0.65};
    for (size_t k = 0; k < 3; k++) {
        double rmse[5];
        double slope = error_slope(all_kinds[k], 2024, rmse);
        cr_log_info("%s: RMSE %.2e %.2e %.2e %.2e %.2e at N = 4 .. 1024, slope %.3f", sampler_names[all_kinds[k]],
                    rmse[0], rmse[1], rmse[2], rmse[3], rmse[4], slope);
        cr_assert(slope >= lo[k] && slope <= hi[k], "%s: error slope %.3f, expected in [%g, %g]",
                  sampler_names[all_kinds[k]], slope, lo[k], hi[k]);
    }
}
