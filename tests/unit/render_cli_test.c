/* render_cli_test.c · --variance, --adaptive, --min-spp, --spp-map: parsing, checks, the files written
 *
 * Through cli_try_parse with render_add_options' table, render_apply_options,
 * and stage_render_with / stage_save_with on a synthetic sample function
 * (no scene file: a zeroed scene with a resolution).  Run from the
 * repository root; files go to build/test-tmp/, one name per test because
 * Criterion runs tests in parallel processes.
 */
#include <criterion/criterion.h>
#include <criterion/redirect.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "render.h"
#include "stage.h"

#define TMP "build/test-tmp"

static void make_tmp(void)
{
    mkdir("build", 0777);
    mkdir(TMP, 0777);
}

static const cli_program prog = {"11_test", "a test", "default.nff", 0};

/* Parses argv (NULL-terminated, the program name first) with the four
 * options: the parser's status. */
static int parse(char **argv, cli_common *opt, render_cli *rc)
{
    int argc = 0;
    while (argv[argc])
        argc++;
    cli_option table[8];
    int n = render_add_options(table, 0, rc);
    cr_assert_eq(n, 4);
    char err[512];
    return cli_try_parse(argc, argv, &prog, table, n, opt, err, sizeof err);
}

/* Parses argv and applies the options: render_apply_options' status. */
static int apply(char **argv, render_cli *rc, cli_common *opt)
{
    cr_assert_eq(parse(argv, opt, rc), CLI_OK);
    return render_apply_options(rc, opt, &prog);
}

/* ---------------------------------------------------------------- parsing and checks */

Test(render_cli, defaults_are_off)
{
    char *argv[] = {"11_test", NULL};
    render_cli rc;
    cli_common opt;
    cr_assert_eq(apply(argv, &rc, &opt), 0);
    cr_assert_null(rc.variance);
    cr_assert_null(rc.spp_map);
    cr_assert_eq(rc.adaptive_tol, 0);
    cr_assert_eq(rc.min_spp, 0);
}

Test(render_cli, min_spp_defaults_to_16_or_spp)
{
    char *argv[] = {"11_test", "--spp", "256", "--adaptive", "0.05", NULL};
    render_cli rc;
    cli_common opt;
    cr_assert_eq(apply(argv, &rc, &opt), 0);
    cr_assert_eq(rc.adaptive_tol, 0.05);
    cr_assert_eq(rc.min_spp, 16);
    char *few[] = {"11_test", "--spp", "8", "--adaptive", "0.05", NULL};
    cr_assert_eq(apply(few, &rc, &opt), 0);
    cr_assert_eq(rc.min_spp, 8);
    char *given[] = {"11_test", "--spp", "64", "--adaptive=0.1", "--min-spp", "4", NULL};
    cr_assert_eq(apply(given, &rc, &opt), 0);
    cr_assert_eq(rc.min_spp, 4);
}

Test(render_cli, tol_and_min_spp_out_of_range_are_parse_errors)
{
    render_cli rc;
    cli_common opt;
    char *zero[] = {"11_test", "--adaptive", "0", NULL};
    cr_assert_eq(parse(zero, &opt, &rc), CLI_USAGE);
    char *negative[] = {"11_test", "--adaptive", "-0.1", NULL};
    cr_assert_eq(parse(negative, &opt, &rc), CLI_USAGE);
    char *one_sample[] = {"11_test", "--adaptive", "0.1", "--min-spp", "1", NULL};
    cr_assert_eq(parse(one_sample, &opt, &rc), CLI_USAGE);
}

/* Each case: the arguments, the status, the message (after "11_test: "). */
typedef struct {
    const char *args[10];
    int status;
    const char *message;
} refusal;

static const refusal refusals[] = {
    {{"--spp", "16", "--adaptive", "0.1", "--min-spp", "32"}, 2, "--min-spp 32: more than --spp 16"},
    {{"--spp", "16", "--min-spp", "8"}, 2, "--min-spp: only with --adaptive (without it every pixel takes --spp samples)"},
    {{"--spp-map", TMP "/m.png"}, 2, "--spp-map: only with --adaptive (without it every pixel takes --spp samples)"},
    {{"--adaptive", "0.1"}, 2, "--adaptive: needs --spp 2 or more (the most samples a pixel takes), not 1"},
    {{"--variance", TMP "/v.png"}, 2,
     "--variance " TMP "/v.png: the variance is written as .pfm only (8 bits would round it away)"},
    {{"--spp", "4", "--adaptive", "0.1", "--spp-map", TMP "/m.ppm"}, 2,
     "--spp-map " TMP "/m.ppm: expected .png (a picture) or .pfm (the counts)"},
    {{"-o", TMP "/x.pfm", "--variance", TMP "/x.pfm"}, 2, "--variance " TMP "/x.pfm: the same file as -o"},
    {{"--spp", "4", "--adaptive", "0.1", "--spp-map", "11_test.png"}, 2,
     "--spp-map 11_test.png: the same file as -o"},
    {{"--spp", "4", "--adaptive", "0.1", "--spp-map", TMP "/y.pfm", "--variance", TMP "/y.pfm"}, 2,
     "--spp-map " TMP "/y.pfm: the same file as --variance"},
    {{"--variance", TMP "/none/v.pfm"}, 1, "--variance " TMP "/none/v.pfm: no such folder '" TMP "/none'"},
    {{"--spp", "4", "--adaptive", "0.1", "--spp-map", TMP "/none/m.png"}, 1,
     "--spp-map " TMP "/none/m.png: no such folder '" TMP "/none'"},
};

/* One test, for stderr is redirected once: every message in turn. */
Test(render_cli, mistakes_are_refused_before_the_render, .init = make_tmp)
{
    static char all[8192];
    size_t used = 0;
    cr_redirect_stderr();
    for (size_t k = 0; k < sizeof refusals / sizeof *refusals; k++) {
        const refusal *r = &refusals[k];
        char *argv[12] = {"11_test"};
        for (int i = 0; i < 10 && r->args[i]; i++)
            argv[i + 1] = (char *)r->args[i];
        render_cli rc;
        cli_common opt;
        cr_assert_eq(parse(argv, &opt, &rc), CLI_OK, "%s", r->message);
        cr_assert_eq(render_apply_options(&rc, &opt, &prog), r->status, "%s", r->message);
        used += (size_t)snprintf(all + used, sizeof all - used, r->status == 2 ? "11_test: %s\ntry '11_test --help'\n"
                                                                                 : "11_test: %s\n", r->message);
    }
    fflush(stderr);
    cr_assert_stderr_eq_str(all);
}

/* ---------------------------------------------------------------- rendering and saving */

/* Pixel (x, y): sample i is x + y / 8 + d / 8, d = (3 i + x + y) % 5 - 2,
 * except in the columns x < 2, which are constant. */
static double value_at(int x, int y, int i)
{
    return x + y / 8.0 + (x < 2 ? 0 : ((3 * i + x + y) % 5 - 2) / 8.0);
}

static vec3 ramp(const void *ctx, int x, int y, int index, rng *r, stats *st)
{
    (void)ctx, (void)r;
    st->c[ST_EYE_RAYS]++;
    double v = value_at(x, y, index);
    return v3(v, v / 2, 0.25);
}

static scene test_scene(int w, int h)
{
    scene s;
    memset(&s, 0, sizeof s);
    snprintf(s.path, sizeof s.path, "synthetic.nff");
    s.view.xres = w;
    s.view.yres = h;
    return s;
}

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    cr_assert_not_null(f, "%s", path);
    static char buf[1 << 16];
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    buf[n] = '\0';
    fclose(f);
    return buf;
}

Test(render_cli, variance_file_holds_the_variance_of_the_mean, .init = make_tmp)
{
    char *argv[] = {"11_test", "-o", TMP "/rc_var.pfm", "--spp", "12", "--threads", "3", "--quiet", "--variance",
                    TMP "/rc_var_v.pfm", NULL};
    render_cli rc;
    cli_common opt;
    cr_assert_eq(apply(argv, &rc, &opt), 0);
    scene s = test_scene(7, 5);
    render_result res;
    const render_job how = {.pixel_sample = ramp};
    cr_assert_eq(stage_render_with(&prog, &opt, &rc, &how, &s, &res), 0);
    cr_assert_eq(stage_save_with(&prog, &opt, &rc, &s, &res, NULL), 0);

    char err[512];
    image v;
    cr_assert_eq(image_read(TMP "/rc_var_v.pfm", &v, err, sizeof err), 0, "%s", err);
    cr_assert_eq(v.width, 7);
    cr_assert_eq(v.height, 5);
    cr_assert(memcmp(v.rgb, res.variance_of_mean.rgb, sizeof(float) * 3 * 7 * 5) == 0, "the file is the image");
    for (int y = 0; y < 5; y++)
        for (int x = 0; x < 7; x++) {
            /* exactly: s^2 / n from the whole-number sums of d, in eighths */
            long s1 = 0, s2 = 0;
            for (int i = 0; i < 12; i++) {
                long d = lround((value_at(x, y, i) - x - y / 8.0) * 8);
                s1 += d;
                s2 += d * d;
            }
            long double want = (long double)(12 * s2 - s1 * s1) / (64.0L * 12 * 11 * 12);
            float got = v.rgb[3 * (y * 7 + x)];
            /* the float nearest it (half a float step; 1e-12 for the double arithmetic) */
            long double tol = want == 0 ? 0 : ldexpl(1, ilogbl(want) - 24) + 1e-12L * want;
            cr_assert(fabsl(got - want) <= tol, "(%d, %d): %.9g, expected %.12Lg", x, y, got, want);
            if (want > 0)
                cr_assert(fabsl(got - want * 11 / 12) > tol, "a variance divided by n would pass at (%d, %d)", x, y);
            cr_assert_eq(v.rgb[3 * (y * 7 + x) + 1], got / 4, "green is half the value: a quarter the variance");
            cr_assert_eq(v.rgb[3 * (y * 7 + x) + 2], 0.0f, "blue is constant");
            if (x < 2)
                cr_assert_eq(got, 0.0f);
        }
    image_free(&v);
    render_result_free(&res);
}

Test(render_cli, adaptive_writes_the_counts_and_the_stats, .init = make_tmp)
{
    char *argv[] = {"11_test", "-o", TMP "/rc_ad.png", "--spp", "64", "--quiet", "--adaptive", "0.001", "--min-spp",
                    "8", "--spp-map", TMP "/rc_ad_n.pfm", "--stats", TMP "/rc_ad.json", NULL};
    render_cli rc;
    cli_common opt;
    cr_assert_eq(apply(argv, &rc, &opt), 0);
    scene s = test_scene(6, 3);
    render_result res;
    const render_job how = {.pixel_sample = ramp};
    cr_assert_eq(stage_render_with(&prog, &opt, &rc, &how, &s, &res), 0);
    cr_assert_eq(stage_save_with(&prog, &opt, &rc, &s, &res, "\"accel\": {\"method\": \"none\"}"), 0);

    char err[512];
    image n;
    cr_assert_eq(image_read(TMP "/rc_ad_n.pfm", &n, err, sizeof err), 0, "%s", err);
    long total = 0;
    for (int y = 0; y < 3; y++)
        for (int x = 0; x < 6; x++) {
            /* constant pixels stop at once; the others' interval stays far above 0.1 % */
            float want = x < 2 ? 8 : 64;
            cr_assert_eq(image_get(&n, x, y).x, want, "(%d, %d)", x, y);
            total += (long)want;
        }
    cr_assert_eq((long)res.samples, total);
    image_free(&n);

    const char *json = slurp(TMP "/rc_ad.json");
    char want[256];
    snprintf(want, sizeof want,
             "\"adaptive\": {\"tol\": 0.001, \"min_spp\": 8, \"max_spp\": 64, \"samples\": %ld, "
             "\"samples_per_pixel\": %.6g},\n  \"accel\": {\"method\": \"none\"}",
             total, total / 18.0);
    cr_assert_not_null(strstr(json, want), "%s\nlacks\n%s", json, want);
    cr_assert_not_null(strstr(json, "\"eye_rays\": "), "the counters are still there");
    render_result_free(&res);
}

Test(render_cli, the_png_map_and_the_lines_written, .init = make_tmp)
{
    char *argv[] = {"11_test", "-o", TMP "/rc_png.pfm", "--spp", "32", "--adaptive", "0.001", "--min-spp", "8",
                    "--spp-map", TMP "/rc_png_map.png", "--variance", TMP "/rc_png_v.pfm", NULL};
    render_cli rc;
    cli_common opt;
    cr_assert_eq(apply(argv, &rc, &opt), 0);
    opt.quiet = true; /* no progress bar while rendering; the lines below are asked for */
    scene s = test_scene(4, 1);
    render_result res;
    const render_job how = {.pixel_sample = ramp};
    cr_assert_eq(stage_render_with(&prog, &opt, &rc, &how, &s, &res), 0);
    res.time_s = 0.25; /* a message that does not depend on the clock */
    opt.quiet = false;
    cr_redirect_stderr();
    cr_assert_eq(stage_save_with(&prog, &opt, &rc, &s, &res, NULL), 0);
    fflush(stderr);
    cr_assert_stderr_eq_str("11_test: wrote " TMP "/rc_png.pfm (4 x 1, 20.0 spp on average, 8 to 32) in 0.25 s\n"
                            "11_test: wrote " TMP "/rc_png_v.pfm (the variance of each pixel's mean)\n"
                            "11_test: wrote " TMP "/rc_png_map.png (samples per pixel)\n");
    char err[512];
    image map;
    cr_assert_eq(image_read(TMP "/rc_png_map.png", &map, err, sizeof err), 0, "%s", err);
    cr_assert_eq(image_to_srgb8(map.rgb[0]), 0, "blue: stopped at --min-spp");
    cr_assert_eq(image_to_srgb8(map.rgb[2]), 255);
    cr_assert_eq(image_to_srgb8(map.rgb[3 * 3]), 255, "red: the cap");
    cr_assert_eq(image_to_srgb8(map.rgb[3 * 3 + 2]), 0);
    image_free(&map);
    render_result_free(&res);
}

static vec3 flat(const void *ctx, double px, double py, rng *r, stats *st)
{
    (void)ctx, (void)px, (void)py, (void)r, (void)st;
    return v3(1, 1, 1);
}

Test(render_cli, corner_rays_refuse_variance_and_adaptive)
{
    char *argv[] = {"11_test", "--spp", "4", "--adaptive", "0.1", NULL};
    render_cli rc;
    cli_common opt;
    cr_assert_eq(apply(argv, &rc, &opt), 0);
    scene s = test_scene(4, 4);
    render_result res;
    const render_job how = {.sample = flat, .corners = true};
    cr_redirect_stderr();
    cr_assert_eq(stage_render_with(&prog, &opt, &rc, &how, &s, &res), 2);
    fflush(stderr);
    cr_assert_stderr_eq_str("11_test: --adaptive: not with eye rays at pixel corners (SPD): each is traced once\n"
                            "try '11_test --help'\n");
}

Test(render_cli, without_the_options_it_is_stage_render, .init = make_tmp)
{
    char *argv[] = {"11_test", "-o", TMP "/rc_plain.pfm", "--spp", "5", "--quiet", NULL};
    render_cli rc;
    cli_common opt;
    cr_assert_eq(apply(argv, &rc, &opt), 0);
    scene s = test_scene(9, 4);
    render_result a, b;
    const render_job how = {.sample = flat};
    cr_assert_eq(stage_render_with(&prog, &opt, &rc, &how, &s, &a), 0);
    cr_assert_eq(stage_render(&opt, flat, NULL, &s, false, &b), 0);
    cr_assert(memcmp(a.mean.rgb, b.mean.rgb, sizeof(float) * 3 * 9 * 4) == 0);
    cr_assert_null(a.variance.rgb, "no --variance, no variance");
    cr_assert_null(a.count.rgb);
    cr_assert_eq(stage_save_with(&prog, &opt, &rc, &s, &a, NULL), 0);
    render_result_free(&a);
    render_result_free(&b);
}
