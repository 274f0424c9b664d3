/* render_test.c · the pixel loop: coverage, determinism, mean and variance
 *
 * The moments are tested exactly: sample functions return known values, and
 * every pixel's mean, sample variance (n - 1) and variance of the mean must
 * be the float nearest the exact value (expect_float), which a variance
 * divided by n instead of n - 1 misses by far (each test checks that too).
 */
#include <criterion/criterion.h>
#include <math.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdint.h>
#include <string.h>

#include "render.h"

/* A sample function whose value encodes where it was asked for, plus noise
 * from the sample's own generator. */
static vec3 where(const void *ctx, double px, double py, rng *r, stats *st)
{
    (void)ctx;
    st->c[ST_EYE_RAYS]++;
    return v3(px, py, rng_uniform(r));
}

static render_job job_for(int w, int h, int spp, int threads)
{
    return (render_job){.width = w, .height = h, .spp = spp, .threads = threads, .seed = 7, .quiet = true,
                        .want_variance = true, .sample = where};
}

/* Whether the float `got` is the float nearest `want`: within half a float
 * step of it, plus `slack` for the double arithmetic before the rounding,
 * which may put a value lying that close to a midpoint on either side (and
 * leaves a mean of 0 at a rounding error of the samples' size). */
static bool is_float_of(float got, long double want, double slack)
{
    long double half_step = want == 0 ? 0 : ldexpl(1, ilogbl(want) - 24);
    return fabsl(got - want) <= half_step + slack;
}

static void expect_float(float got, long double want, double slack, const char *what, int x, int y, int c)
{
    cr_assert(is_float_of(got, want, slack), "%s at (%d, %d) channel %d: %.9g, expected %.12Lg", what, x, y, c,
              got, want);
}

static float channel(const image *img, int x, int y, int c) { return img->rgb[3 * (y * img->width + x) + c]; }

/* ---------------------------------------------------------------- known values */

/* Sample `index` of pixel (x, y), channel c: offset + d / 4, d a whole
 * number from -8 to 8 that depends on all four, so that each pixel and
 * channel has sums of its own. */
typedef struct {
    double offset;
} known_ctx;

static int known_d(int x, int y, int index, int c)
{
    return (index * index * 7 + index * (x + 3) + y * 5 + c * 11 + x * y) % 17 - 8;
}

static vec3 known(const void *ctx, int x, int y, int index, rng *r, stats *st)
{
    (void)r, (void)st;
    double offset = ((const known_ctx *)ctx)->offset;
    return v3(offset + known_d(x, y, index, 0) / 4.0, offset + known_d(x, y, index, 1) / 4.0,
              offset + known_d(x, y, index, 2) / 4.0);
}

/* The exact moments of the first n known samples, from whole-number sums:
 * mean = offset + S1 / 4n, s^2 = (n S2 - S1^2) / (16 n (n - 1)). */
typedef struct {
    long double mean, var, var_of_mean;
} exact;

static exact known_exact(double offset, int x, int y, int n, int c)
{
    int64_t s1 = 0, s2 = 0;
    for (int i = 0; i < n; i++) {
        int64_t d = known_d(x, y, i, c);
        s1 += d;
        s2 += d * d;
    }
    exact e = {.mean = offset + (long double)s1 / (4.0L * n)};
    if (n > 1) {
        e.var = (long double)(n * s2 - s1 * s1) / (16.0L * n * (n - 1));
        e.var_of_mean = e.var / n;
    }
    return e;
}

/* Renders the known samples at n a pixel and checks every pixel's three
 * moments and count, and that a variance divided by n would not pass.
 * `slack` is relative: to the samples' size for the mean, to the variance
 * for the variances. */
static void check_known(double offset, int n, int threads, double slack)
{
    double size = fabs(offset) + 2;
    known_ctx k = {offset};
    render_job job = {.width = 19, .height = 7, .spp = n, .threads = threads, .seed = 1, .quiet = true,
                      .want_variance = true, .pixel_sample = known, .ctx = &k};
    render_result res;
    cr_assert_eq(render(&job, &res), RENDER_OK);
    cr_assert_eq(res.samples, 19u * 7u * (uint64_t)n);
    for (int y = 0; y < 7; y++)
        for (int x = 0; x < 19; x++)
            for (int c = 0; c < 3; c++) {
                exact e = known_exact(offset, x, y, n, c);
                expect_float(channel(&res.mean, x, y, c), e.mean, slack * size, "mean", x, y, c);
                expect_float(channel(&res.variance, x, y, c), e.var, slack * e.var, "variance", x, y, c);
                expect_float(channel(&res.variance_of_mean, x, y, c), e.var_of_mean, slack * e.var_of_mean,
                             "variance of the mean", x, y, c);
                cr_assert_eq(channel(&res.count, x, y, c), (float)n);
                if (n > 1 && e.var > 0)
                    cr_assert(!is_float_of(channel(&res.variance, x, y, c), e.var * (n - 1) / n, slack * e.var),
                              "the check cannot tell n - 1 from n at (%d, %d)", x, y);
            }
    render_result_free(&res);
}

Test(render, moments_are_exact)
{
    for (int n = 2; n <= 9; n++)
        check_known(0, n, 2, 1e-12);
    check_known(0, 64, 3, 1e-12);
    check_known(0, 1000, 2, 1e-12);
}

Test(render, one_sample_has_no_variance)
{
    check_known(0, 1, 2, 1e-12);
    check_known(1e6, 1, 2, 1e-12);
}

/* A mean of 1e6 with a spread of 2: the naive sum of squares loses some 4
 * of its digits (checked below); Welford's update keeps all but a few units
 * in 1e10 (the inputs' own rounding at 1e6 is 1e-10 of the spread). */
Test(render, large_offsets_stay_accurate)
{
    const double offset = 1e6;
    check_known(offset, 64, 2, 1e-9);
    check_known(offset, 1000, 2, 1e-9);

    /* The same samples summed naively are far off, so the test above is one. */
    double worst = 0;
    for (int x = 0; x < 19; x++) {
        double sum = 0, sum2 = 0;
        for (int i = 0; i < 64; i++) {
            double v = offset + known_d(x, 3, i, 0) / 4.0;
            sum += v;
            sum2 += v * v;
        }
        double naive = (sum2 - sum * sum / 64) / 63;
        long double want = known_exact(offset, x, 3, 64, 0).var;
        double rel = (double)(fabsl(naive - want) / want);
        worst = rel > worst ? rel : worst;
    }
    cr_assert(worst > 1e-6, "the naive sum of squares is off by %g only: raise the offset", worst);
}

static vec3 constant(const void *ctx, int x, int y, int index, rng *r, stats *st)
{
    (void)ctx, (void)x, (void)y, (void)index, (void)r, (void)st;
    return v3(1e6 + 0.1, 0.3, 0);
}

Test(render, a_constant_pixel_has_variance_exactly_zero)
{
    render_job job = {.width = 5, .height = 3, .spp = 37, .threads = 2, .seed = 3, .quiet = true,
                      .want_variance = true, .pixel_sample = constant};
    render_result res;
    cr_assert_eq(render(&job, &res), RENDER_OK);
    for (int y = 0; y < 3; y++)
        for (int x = 0; x < 5; x++) {
            cr_assert_eq(channel(&res.mean, x, y, 0), (float)(1e6 + 0.1));
            cr_assert_eq(channel(&res.mean, x, y, 1), 0.3f);
            for (int c = 0; c < 3; c++) {
                cr_assert_eq(channel(&res.variance, x, y, c), 0.0f);
                cr_assert_eq(channel(&res.variance_of_mean, x, y, c), 0.0f);
            }
        }
    render_result_free(&res);
}

/* ---------------------------------------------------------------- film samples */

Test(render, one_sample_is_the_pixel_centre)
{
    render_job job = job_for(37, 21, 1, 2); /* sizes that are not multiples of the tile */
    render_result res;
    cr_assert_eq(render(&job, &res), RENDER_OK);
    for (int y = 0; y < 21; y++)
        for (int x = 0; x < 37; x++) {
            vec3 c = image_get(&res.mean, x, y);
            cr_assert_float_eq(c.x, x + 0.5, 1e-6, "pixel (%d, %d)", x, y);
            cr_assert_float_eq(c.y, y + 0.5, 1e-6, "pixel (%d, %d)", x, y);
        }
    cr_assert_eq(res.st.c[ST_EYE_RAYS], 37u * 21u);
    render_result_free(&res);
}

/* What render() has always computed for `sample`: jitter from the sample's
 * generator, then Welford's update in this order.  Stages 01-10 depend on
 * it bit for bit (their reference images). */
static void reference_pixel(const render_job *job, int x, int y, vec3 *mean_out, vec3 *var_out)
{
    vec3 mean = v3(0, 0, 0), m2 = v3(0, 0, 0);
    stats st = {0};
    for (int s = 0; s < job->spp; s++) {
        rng r = rng_for_sample(job->seed, x, y, s);
        double px = x + 0.5, py = y + 0.5;
        if (job->spp > 1) {
            px = x + rng_uniform(&r);
            py = y + rng_uniform(&r);
        }
        vec3 L = job->sample(job->ctx, px, py, &r, &st);
        vec3 delta = v3_sub(L, mean);
        mean = v3_add(mean, v3_scale(delta, 1.0 / (s + 1)));
        m2 = v3_add(m2, v3_mul(delta, v3_sub(L, mean)));
    }
    *mean_out = mean;
    *var_out = job->spp > 1 ? v3_scale(m2, 1.0 / (job->spp - 1)) : v3(0, 0, 0);
}

Test(render, jittered_samples_are_what_they_always_were)
{
    for (int spp = 1; spp <= 64; spp *= 4) {
        render_job job = job_for(20, 18, spp, 3);
        render_result res;
        cr_assert_eq(render(&job, &res), RENDER_OK);
        for (int y = 0; y < 18; y++)
            for (int x = 0; x < 20; x++) {
                vec3 mean, var;
                reference_pixel(&job, x, y, &mean, &var);
                float want[3];
                image one = {1, 1, want};
                image_set(&one, 0, 0, mean);
                cr_assert(memcmp(want, res.mean.rgb + 3 * (y * 20 + x), sizeof want) == 0,
                          "mean of (%d, %d) at %d spp", x, y, spp);
                image_set(&one, 0, 0, var);
                cr_assert(memcmp(want, res.variance.rgb + 3 * (y * 20 + x), sizeof want) == 0,
                          "variance of (%d, %d) at %d spp", x, y, spp);
                /* and the jitter stays inside the pixel */
                vec3 c = image_get(&res.mean, x, y);
                cr_assert(c.x > x && c.x < x + 1 && c.y > y && c.y < y + 1);
            }
        render_result_free(&res);
    }
}

/* pixel_sample: every index of every pixel once, each with its own
 * untouched generator, and no jitter (the function gets the pixel). */
enum { PS_W = 21, PS_H = 18, PS_SPP = 6 };
static atomic_int visits[PS_H][PS_W][PS_SPP];

static vec3 placed(const void *ctx, int x, int y, int index, rng *r, stats *st)
{
    (void)ctx, (void)st;
    atomic_fetch_add(&visits[y][x][index], 1);
    rng fresh = rng_for_sample(7, x, y, index);
    bool untouched = rng_u32(r) == rng_u32(&fresh);
    return v3(x, y, untouched);
}

Test(render, pixel_sample_is_asked_for_every_index_with_its_own_generator)
{
    render_job job = job_for(PS_W, PS_H, PS_SPP, 3);
    job.sample = NULL;
    job.pixel_sample = placed;
    render_result res;
    cr_assert_eq(render(&job, &res), RENDER_OK);
    for (int y = 0; y < PS_H; y++)
        for (int x = 0; x < PS_W; x++) {
            for (int i = 0; i < PS_SPP; i++)
                cr_assert_eq(atomic_load(&visits[y][x][i]), 1, "(%d, %d) sample %d", x, y, i);
            vec3 c = image_get(&res.mean, x, y);
            cr_assert(c.x == x && c.y == y, "pixel (%d, %d) got (%g, %g)", x, y, c.x, c.y);
            cr_assert_eq(c.z, 1.0, "pixel (%d, %d): a generator was not rng_for_sample's", x, y);
        }
    cr_assert_eq(res.samples, (uint64_t)PS_W * PS_H * PS_SPP);
    render_result_free(&res);
}

/* ---------------------------------------------------------------- determinism, counters */

Test(render, image_is_bit_identical_for_any_thread_count)
{
    render_result a, b;
    render_job j1 = job_for(53, 40, 3, 1), j5 = job_for(53, 40, 3, 5);
    cr_assert_eq(render(&j1, &a), RENDER_OK);
    cr_assert_eq(render(&j5, &b), RENDER_OK);
    size_t bytes = sizeof(float) * 3 * 53 * 40;
    cr_assert(memcmp(a.mean.rgb, b.mean.rgb, bytes) == 0);
    cr_assert(memcmp(a.variance.rgb, b.variance.rgb, bytes) == 0);
    cr_assert(memcmp(a.variance_of_mean.rgb, b.variance_of_mean.rgb, bytes) == 0);
    cr_assert(memcmp(a.count.rgb, b.count.rgb, bytes) == 0);
    cr_assert(memcmp(&a.st, &b.st, sizeof a.st) == 0);
    render_result_free(&a);
    render_result_free(&b);
}

Test(render, seed_changes_the_noise)
{
    render_result a, b;
    render_job j = job_for(16, 16, 2, 2);
    cr_assert_eq(render(&j, &a), RENDER_OK);
    j.seed = 8;
    cr_assert_eq(render(&j, &b), RENDER_OK);
    cr_assert(memcmp(a.mean.rgb, b.mean.rgb, sizeof(float) * 3 * 16 * 16) != 0);
    render_result_free(&a);
    render_result_free(&b);
}

Test(render, without_want_variance_only_the_mean_is_kept)
{
    render_job job = job_for(4, 4, 3, 2);
    job.want_variance = false;
    render_result res;
    cr_assert_eq(render(&job, &res), RENDER_OK);
    cr_assert_not_null(res.mean.rgb);
    cr_assert_null(res.variance.rgb);
    cr_assert_null(res.variance_of_mean.rgb);
    cr_assert_null(res.count.rgb);
    cr_assert_eq(res.samples, 48u);
    render_result_free(&res);
}

static vec3 nan_at_the_origin(const void *ctx, double px, double py, rng *r, stats *st)
{
    (void)ctx, (void)r, (void)st;
    return px < 1 && py < 1 ? v3(0, NAN, 0) : v3(1, 1, 1);
}

Test(render, nonfinite_samples_are_counted)
{
    render_job job = job_for(4, 4, 3, 2);
    job.sample = nan_at_the_origin;
    render_result res;
    cr_assert_eq(render(&job, &res), RENDER_OK);
    cr_assert_eq(res.st.c[ST_NONFINITE], 3u, "pixel (0, 0): three samples");
    render_result_free(&res);
}

Test(render, corners_trace_each_corner_once_and_average_four)
{
    render_job job = job_for(5, 3, 9, 2); /* spp is ignored with corners */
    job.corners = true;
    render_result res;
    cr_assert_eq(render(&job, &res), RENDER_OK);
    cr_assert_eq(res.st.c[ST_EYE_RAYS], 6u * 4u, "(W+1) x (H+1) eye rays");
    cr_assert_eq(res.samples, 6u * 4u);
    cr_assert_eq(res.mean.width, 5);
    cr_assert_eq(res.mean.height, 3);
    for (int y = 0; y < 3; y++)
        for (int x = 0; x < 5; x++) {
            /* corners x, x+1 average to the centre x + 0.5 */
            vec3 c = image_get(&res.mean, x, y);
            cr_assert_float_eq(c.x, x + 0.5, 1e-6);
            cr_assert_float_eq(c.y, y + 0.5, 1e-6);
        }
    render_result_free(&res);
}

/* Ctrl-C in the middle of the first tile, once: render's handler catches
 * it (a second one would end the process, SA_RESETHAND). */
static atomic_int sigint_sent;
static vec3 interrupt_once(const void *ctx, double px, double py, rng *r, stats *st)
{
    if (atomic_exchange(&sigint_sent, 1) == 0)
        raise(SIGINT);
    return where(ctx, px, py, r, st);
}

Test(render, sigint_stops_the_render_and_names_the_signal)
{
    for (int corners = 0; corners <= 1; corners++) {
        atomic_store(&sigint_sent, 0);
        render_job job = job_for(256, 256, 1, 1); /* 256 tiles: the flag is seen long before the end */
        job.sample = interrupt_once;
        job.corners = corners;
        render_result res;
        cr_assert_eq(render(&job, &res), RENDER_INTERRUPTED, "corners %d", corners);
        cr_assert_eq(res.signal, SIGINT, "corners %d", corners);
        cr_assert_null(res.mean.rgb, "an interrupted render keeps no image");
        cr_assert_null(res.variance.rgb);
        cr_assert_null(res.count.rgb);
        cr_assert(res.st.c[ST_EYE_RAYS] < 256u * 256u, "the render stopped early");
    }
}
