/* render_adaptive_test.c · adaptive sampling: when a pixel stops, what it counts, the samples' map
 *
 * The stopping rule (render.h) is checked at its threshold: sample
 * sequences whose confidence interval is known in closed form, and a
 * tolerance 0.01 % above or below it, so that 2 for 1.96, n for n - 1,
 * another luminance weight or no 1e-3 floor each move the stop by a batch.
 */
#include <criterion/criterion.h>
#include <math.h>
#include <stdatomic.h>
#include <string.h>
#include <sys/stat.h>

#include "render.h"

#define TMP "build/test-tmp"

static float count_at(const render_result *res, int x, int y) { return image_get(&res->count, x, y).x; }

/* A job of pixel_sample `fn` over w x h pixels, adaptive with min and cap. */
static render_job adaptive_job(render_pixel_sample_fn fn, const void *ctx, int w, int h, int min_spp, int cap,
                               double tol)
{
    return (render_job){.width = w, .height = h, .spp = cap, .threads = 2, .seed = 11, .quiet = true,
                        .pixel_sample = fn, .ctx = ctx, .adaptive_tol = tol, .min_spp = min_spp};
}

/* ---------------------------------------------------------------- constant and noisy */

/* Left half constant (black in the top row: the 1e-3 floor lets it stop),
 * right half uniform noise. */
static vec3 half_noisy(const void *ctx, int x, int y, int index, rng *r, stats *st)
{
    (void)ctx, (void)index, (void)st;
    if (x < 8)
        return y == 0 ? v3(0, 0, 0) : v3(0.25, 0.5, 0.75);
    return v3(rng_uniform(r), rng_uniform(r), rng_uniform(r));
}

Test(render_adaptive, a_constant_pixel_stops_at_min_spp_a_noisy_one_runs_to_the_cap)
{
    render_job job = adaptive_job(half_noisy, NULL, 16, 5, 16, 256, 1e-3);
    render_result res;
    cr_assert_eq(render(&job, &res), RENDER_OK);
    cr_assert_not_null(res.count.rgb, "adaptive keeps the count without want_variance");
    cr_assert_null(res.variance.rgb);
    uint64_t total = 0;
    for (int y = 0; y < 5; y++)
        for (int x = 0; x < 16; x++) {
            /* uniform noise: the interval after 256 samples is some 3 % of the mean, far above 0.1 % */
            float want = x < 8 ? 16 : 256;
            cr_assert_eq(count_at(&res, x, y), want, "pixel (%d, %d) took %g samples", x, y, count_at(&res, x, y));
            vec3 n = image_get(&res.count, x, y);
            cr_assert(n.x == n.y && n.y == n.z, "all three channels hold the count");
            total += (uint64_t)want;
            if (x < 8)
                cr_assert_eq(image_get(&res.mean, x, y).y, y == 0 ? 0.0 : 0.5);
        }
    cr_assert_eq(res.samples, total);
    render_result_free(&res);
}

Test(render_adaptive, the_last_batch_ends_at_the_cap)
{
    render_job job = adaptive_job(half_noisy, NULL, 16, 1, 16, 40, 1e-3);
    render_result res;
    cr_assert_eq(render(&job, &res), RENDER_OK);
    cr_assert_eq(count_at(&res, 0, 0), 16);
    cr_assert_eq(count_at(&res, 12, 0), 40, "16 + 16 + 8: the cap, not 48");
    render_result_free(&res);
}

static vec3 nan_samples(const void *ctx, int x, int y, int index, rng *r, stats *st)
{
    (void)ctx, (void)x, (void)y, (void)index, (void)r, (void)st;
    return v3(NAN, 1, 1);
}

Test(render_adaptive, nan_never_converges)
{
    render_job job = adaptive_job(nan_samples, NULL, 2, 1, 8, 64, 0.5);
    render_result res;
    cr_assert_eq(render(&job, &res), RENDER_OK);
    cr_assert_eq(count_at(&res, 0, 0), 64);
    cr_assert_eq(res.st.c[ST_NONFINITE], 128u);
    render_result_free(&res);
}

/* ---------------------------------------------------------------- the threshold */

/* Channel `c` (3: all three) alternates between a and b, sample by sample;
 * the others hold 0.4. */
typedef struct {
    double a, b;
    int c;
} alternating;

static vec3 alternate(const void *ctx, int x, int y, int index, rng *r, stats *st)
{
    (void)x, (void)y, (void)r, (void)st;
    const alternating *alt = ctx;
    double v = index % 2 ? alt->b : alt->a;
    return alt->c == 3 ? v3(v, v, v) : v3(alt->c == 0 ? v : 0.4, alt->c == 1 ? v : 0.4, alt->c == 2 ? v : 0.4);
}

static const double WEIGHT[3] = {0.2126, 0.7152, 0.0722};

/* The relative half-width 1.96 sqrt(s2 / n) / (mean + 1e-3) of the
 * luminance after n (even) alternating samples, in closed form: the
 * alternating channel's mean is (a + b) / 2, its sample variance
 * n ((b - a) / 2)^2 / (n - 1). */
static double ratio_after(const alternating *alt, int n)
{
    double w = alt->c == 3 ? 1 : WEIGHT[alt->c];
    double mean = w * (alt->a + alt->b) / 2 + (alt->c == 3 ? 0 : (1 - w) * 0.4);
    double half = (alt->b - alt->a) / 2;
    double var = w * w * n * half * half / (n - 1);
    return 1.96 * sqrt(var / n) / (mean + 1e-3);
}

static int stop_at(const alternating *alt, double tol)
{
    render_job job = adaptive_job(alternate, alt, 1, 1, 16, 1024, tol);
    render_result res;
    cr_assert_eq(render(&job, &res), RENDER_OK);
    int n = (int)count_at(&res, 0, 0);
    render_result_free(&res);
    return n;
}

Test(render_adaptive, stops_after_the_first_batch_whose_interval_is_below_tol)
{
    /* A dim pixel (mean 0.05), so that the 1e-3 floor is 2 % of it. */
    const alternating grey = {0.04, 0.06, 3};
    for (int n = 32; n <= 64; n += 16) {
        double r = ratio_after(&grey, n);
        cr_assert_eq(stop_at(&grey, r * 1.0001), n, "tol just above the interval after %d samples", n);
        cr_assert_eq(stop_at(&grey, r * 0.9999), n + 16, "tol just below it");
    }
}

Test(render_adaptive, the_rule_weighs_the_channels_by_luminance)
{
    for (int c = 0; c < 3; c++) {
        const alternating one = {0.2, 0.6, c};
        double r = ratio_after(&one, 48);
        cr_assert_eq(stop_at(&one, r * 1.0001), 48, "channel %d", c);
        cr_assert_eq(stop_at(&one, r * 0.9999), 64, "channel %d", c);
    }
}

/* Red and green move against each other so that Y stays put: no
 * luminance noise, so the pixel stops at once, however noisy its colour. */
static vec3 chroma_only(const void *ctx, int x, int y, int index, rng *r, stats *st)
{
    (void)ctx, (void)x, (void)y, (void)index, (void)st;
    double u = rng_uniform(r);
    return v3(0.5 + u * 0.7152, 0.5 - u * 0.2126, 0.5);
}

Test(render_adaptive, colour_noise_of_constant_luminance_stops_at_once)
{
    render_job job = adaptive_job(chroma_only, NULL, 4, 4, 16, 1024, 1e-6);
    job.want_variance = true;
    render_result res;
    cr_assert_eq(render(&job, &res), RENDER_OK);
    cr_assert_eq(count_at(&res, 2, 2), 16);
    cr_assert(image_get(&res.variance, 2, 2).x > 1e-3, "the colour is noisy all the same");
    render_result_free(&res);
}

/* ---------------------------------------------------------------- batches, determinism */

/* Noise whose level grows with x, so that pixels stop after different
 * batches; every index asked for is recorded. */
enum { NW = 40, NH = 19, CAP = 512 };
static atomic_int asked[NH][NW][CAP];

static vec3 graded(const void *ctx, int x, int y, int index, rng *r, stats *st)
{
    (void)ctx;
    atomic_fetch_add(&asked[y][x][index], 1);
    st->c[ST_EYE_RAYS]++;
    double noise = x / (double)NW;
    return v3(0.5 + noise * (rng_uniform(r) - 0.5), 0.5, 0.5 + y * 0.01);
}

Test(render_adaptive, indices_run_from_0_in_whole_batches_and_agree_with_count)
{
    render_job job = adaptive_job(graded, NULL, NW, NH, 16, CAP, 0.01);
    job.want_variance = true;
    render_result res;
    cr_assert_eq(render(&job, &res), RENDER_OK);
    int seen[CAP + 1] = {0};
    for (int y = 0; y < NH; y++)
        for (int x = 0; x < NW; x++) {
            int n = (int)count_at(&res, x, y);
            cr_assert(n >= 16 && n <= CAP && n % 16 == 0, "pixel (%d, %d): %d samples", x, y, n);
            for (int i = 0; i < CAP; i++)
                cr_assert_eq(atomic_load(&asked[y][x][i]), i < n, "pixel (%d, %d) index %d of %d", x, y, i, n);
            seen[n] = 1;
            /* the variances are those of the samples taken */
            float var = image_get(&res.variance, x, y).x, vm = image_get(&res.variance_of_mean, x, y).x;
            cr_assert(fabsf(vm - var / n) <= 1e-6f * var, "pixel (%d, %d)", x, y);
        }
    cr_assert_eq(seen[16], 1, "the quiet pixels stop at once");
    cr_assert_eq(seen[CAP], 1, "the noisiest take the cap");
    int between = 0;
    for (int n = 32; n < CAP; n++)
        between += seen[n];
    cr_assert(between >= 3, "pixels stop after various batches (%d counts between)", between);
    cr_assert_eq(res.st.c[ST_EYE_RAYS], res.samples);
    render_result_free(&res);
}

static vec3 noisy(const void *ctx, double px, double py, rng *r, stats *st)
{
    (void)ctx;
    st->c[ST_EYE_RAYS]++;
    double u = rng_uniform(r);
    return v3(u * u * px / 30, 0.3 + 0.1 * u, py / 20);
}

Test(render_adaptive, results_are_bit_identical_for_threads_1_and_3)
{
    render_job job = {.width = 45, .height = 37, .spp = 256, .threads = 1, .seed = 5, .quiet = true,
                      .want_variance = true, .sample = noisy, .adaptive_tol = 0.02, .min_spp = 8};
    render_result a, b;
    cr_assert_eq(render(&job, &a), RENDER_OK);
    job.threads = 3;
    cr_assert_eq(render(&job, &b), RENDER_OK);
    size_t bytes = sizeof(float) * 3 * 45 * 37;
    cr_assert(memcmp(a.mean.rgb, b.mean.rgb, bytes) == 0);
    cr_assert(memcmp(a.variance.rgb, b.variance.rgb, bytes) == 0);
    cr_assert(memcmp(a.variance_of_mean.rgb, b.variance_of_mean.rgb, bytes) == 0);
    cr_assert(memcmp(a.count.rgb, b.count.rgb, bytes) == 0);
    cr_assert_eq(a.samples, b.samples);
    cr_assert(memcmp(&a.st, &b.st, sizeof a.st) == 0);
    cr_assert(a.samples > 8u * 45 * 37 && a.samples < 256u * 45 * 37, "some pixels stopped early, not all");
    render_result_free(&a);
    render_result_free(&b);
}

Test(render_adaptive, off_it_is_the_plain_render)
{
    render_job job = {.width = 20, .height = 20, .spp = 32, .threads = 2, .seed = 5, .quiet = true,
                      .sample = noisy, .min_spp = 8};
    render_result a, b;
    cr_assert_eq(render(&job, &a), RENDER_OK);
    cr_assert_null(a.count.rgb);
    job.adaptive_tol = 1e-9; /* never converges: every pixel takes all 32 */
    cr_assert_eq(render(&job, &b), RENDER_OK);
    cr_assert(memcmp(a.mean.rgb, b.mean.rgb, sizeof(float) * 3 * 20 * 20) == 0);
    cr_assert_eq(b.samples, 32u * 20 * 20);
    render_result_free(&a);
    render_result_free(&b);
}

/* ---------------------------------------------------------------- the map */

Test(render_adaptive, the_spp_map_is_blue_at_min_red_at_the_cap_grey_between)
{
    image count;
    cr_assert_eq(image_init(&count, 4, 1), 0);
    const float n[4] = {16, 64, 255, 256};
    for (int x = 0; x < 4; x++)
        image_set(&count, x, 0, v3(n[x], n[x], n[x]));
    image map;
    cr_assert_eq(render_spp_map(&count, 16, 256, &map), 0);
    mkdir("build", 0777);
    mkdir(TMP, 0777);
    char err[512];
    cr_assert_eq(image_write(&map, TMP "/render_spp_map.png", err, sizeof err), 0, "%s", err);
    image back;
    cr_assert_eq(image_read(TMP "/render_spp_map.png", &back, err, sizeof err), 0, "%s", err);
    /* the bytes in the file: 255 · count / cap, rounded */
    const unsigned char want[4][3] = {{0, 0, 255}, {64, 64, 64}, {254, 254, 254}, {255, 0, 0}};
    for (int x = 0; x < 4; x++)
        for (int c = 0; c < 3; c++)
            cr_assert_eq(image_to_srgb8(back.rgb[3 * x + c]), want[x][c], "pixel %d channel %d", x, c);
    image_free(&count);
    image_free(&map);
    image_free(&back);
}

Test(render_adaptive, every_grey_level_survives_the_png)
{
    /* render_spp_map sets grey through image_from_srgb8: every byte must
     * come back from the writer's encoding unchanged */
    for (int b = 0; b < 256; b++)
        cr_assert_eq(image_to_srgb8(image_from_srgb8((unsigned char)b)), b);
}
