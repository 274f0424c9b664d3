/* imgztest · the statistical test of a noisy render against its reference
 *
 * What it does: reads a test render's mean (and optionally its per-pixel
 *               sample variance) and a reference mean and variance, tests
 *               every channel through imgcmp_ztest (Welch's t, Sidak-corrected,
 *               passing when 99.75 % of the channels pass), prints one line,
 *               and can write a map of how significant each pixel's
 *               difference is.
 * Run:          build/bin/imgztest out.pfm ref.pfm ref_var.pfm --n 64 --ref-n 4096 \
 *                   --test-var out_var.pfm --zmap z.png
 *               With --of-mean the variance files hold the variance of each
 *               pixel's mean, as a stage's --variance writes them (sample
 *               variance / n): they are multiplied by --n and --ref-n.
 * Exit:         0 pass, 1 fail or an unreadable image, 2 bad usage.
 */
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "image.h"
#include "imgcmp.h"

static const char USAGE[] =
    "usage: imgztest TEST REF REFVAR --n N --ref-n N [--test-var TESTVAR] [--of-mean] [--alpha A]\n"
    "                [--min-pass F] [--zmap OUT.png] [--quiet]\n";
static const char HELP[] =
    "Test whether render TEST (the mean of N samples per pixel) and reference REF\n"
    "(the mean of --ref-n samples, REFVAR the per-pixel variance of those samples)\n"
    "converge to the same image.  Each channel of each pixel gets a two-sample t-test\n"
    "at the Sidak-corrected level 1 - (1 - A)^(1/channels); the render passes when\n"
    "at least the fraction F of the channels pass, and none is NaN or infinite.\n"
    "Use .pfm files: 8-bit images round the mean far beyond its noise.\n"
    "\n"
    "  --n N              samples per pixel of TEST (>= 1; >= 2 with --test-var)\n"
    "  --ref-n N          samples per pixel of REF (>= 2)\n"
    "  --test-var FILE    the per-pixel sample variance of TEST's samples; without it\n"
    "                     TEST is taken to have REF's variance (the same estimator)\n"
    "  --of-mean          REFVAR and TESTVAR hold the variance of each pixel's mean\n"
    "                     (a stage's --variance file: sample variance / n); they are\n"
    "                     multiplied by --ref-n and --n\n"
    "  --alpha A          chance that a correct render has any channel fail, 0 < A < 1\n"
    "                     (default 0.01)\n"
    "  --min-pass F       fraction of channels that must pass, 0..1 (default 0.9975)\n"
    "  --zmap OUT.png     write per pixel the most significant channel: black p = 1,\n"
    "                     blue .. yellow nearing the level, red failing\n"
    "  --quiet            print nothing; the exit status tells\n"
    "  --help             this text\n"
    "\n"
    "Exit status: 0 pass, 1 fail or unreadable image, 2 usage error.\n";

typedef struct {
    const char *test, *ref, *ref_var, *test_var, *zmap;
    int n, ref_n;
    imgcmp_ztest_params params;
    bool quiet, of_mean;
} options;

static const cli_tool TOOL = {"imgztest", USAGE, HELP};

/* A whole number from lo to a billion. */
static bool parse_int(const char *s, int lo, int *out)
{
    long v;
    if (!cli_parse_long(s, lo, 1000000000L, &v))
        return false;
    *out = (int)v;
    return true;
}

/* A number in [lo, hi], or in (lo, hi) when open. */
static bool parse_number(const char *s, double lo, double hi, bool open, double *out)
{
    double v;
    if (!cli_parse_double(s, lo, hi, &v) || (open && (v == lo || v == hi)))
        return false;
    *out = v;
    return true;
}


/* Options may come before, between or after the three images.  Returns -1
 * to go on, otherwise the exit status (0 after --help, 2 on a mistake). */
static int parse_options(int argc, char **argv, options *opt)
{
    const char **positional[] = {&opt->test, &opt->ref, &opt->ref_var};
    int count = 0;
    for (int i = 1; i < argc; i++) {
        const char *arg = argv[i], *value;
        bool missing = false;
        int done;
        if (strcmp(arg, "--quiet") == 0) {
            opt->quiet = true;
        } else if (strcmp(arg, "--of-mean") == 0) {
            opt->of_mean = true;
        } else if ((value = cli_option_value(argc, argv, &i, "--n", &missing))) {
            if (!parse_int(value, 1, &opt->n))
                return cli_tool_usage_error(&TOOL, "--n wants a whole number >= 1, not ", value);
        } else if ((value = cli_option_value(argc, argv, &i, "--ref-n", &missing))) {
            if (!parse_int(value, 2, &opt->ref_n))
                return cli_tool_usage_error(&TOOL, "--ref-n wants a whole number >= 2, not ", value);
        } else if ((value = cli_option_value(argc, argv, &i, "--test-var", &missing))) {
            opt->test_var = value;
        } else if ((value = cli_option_value(argc, argv, &i, "--alpha", &missing))) {
            if (!parse_number(value, 0, 1, true, &opt->params.alpha))
                return cli_tool_usage_error(&TOOL, "--alpha wants a number between 0 and 1, not ", value);
        } else if ((value = cli_option_value(argc, argv, &i, "--min-pass", &missing))) {
            if (!parse_number(value, 0, 1, false, &opt->params.min_pass_fraction))
                return cli_tool_usage_error(&TOOL, "--min-pass wants a number 0..1, not ", value);
        } else if ((value = cli_option_value(argc, argv, &i, "--zmap", &missing))) {
            opt->zmap = value;
        } else if ((done = cli_tool_other(&TOOL, arg, missing)) >= 0) {
            return done;
        } else if (count < 3) {
            *positional[count++] = arg;
        } else {
            return cli_tool_usage_error(&TOOL, "too many images: ", arg);
        }
    }
    if (count != 3)
        return cli_tool_usage_error(&TOOL, "three images are needed: TEST REF REFVAR", "");
    if (opt->n == 0 || opt->ref_n == 0)
        return cli_tool_usage_error(&TOOL, "--n and --ref-n are needed", "");
    if (opt->test_var && opt->n < 2)
        return cli_tool_usage_error(&TOOL, "--test-var needs --n 2 or more: one sample has no variance", "");
    return -1;
}

static const char CHANNEL[] = "RGB";

static void report(const options *opt, const imgcmp_ztest_result *r, image *const images[4], bool pass)
{
    if (opt->quiet)
        return;
    const char *variant = r->with_test_var ? "with test variance" : "test variance from the reference";
    if (r->size_mismatch) {
        const char *paths[] = {opt->test, opt->ref, opt->ref_var, opt->test_var};
        printf("size mismatch:");
        for (int i = 0; i < 4 && paths[i]; i++)
            printf("%s %s is %d x %d", i ? "," : "", paths[i], images[i]->width, images[i]->height);
        printf(": FAIL\n");
        return;
    }
    printf("ztest (%s, n %d vs N %d): %ld/%ld channels fail (%.3f%%, %.3f%% allowed) at alpha_sidak %.3g",
           variant, opt->n, opt->ref_n, r->failed, r->channels, 100 * (1 - r->pass_fraction),
           100 * (1 - opt->params.min_pass_fraction), r->alpha_sidak);
    if (r->invalid)
        printf(", %ld not finite or negative variance", r->invalid);
    printf(", worst p %.3g (t %.3g, dof %.1f) at (%d, %d) %c: %s\n", r->worst_p, r->worst_t, r->worst_dof,
           r->worst_x, r->worst_y, CHANNEL[r->worst_c], pass ? "PASS" : "FAIL");
}

/* A variance of the mean (s^2 / n) back to the sample variance s^2. */
static void scale_image(image *img, double factor)
{
    for (size_t i = 0; i < (size_t)img->width * img->height * 3; i++)
        img->rgb[i] = (float)(img->rgb[i] * factor);
}

static int write_zmap(const options *opt, const imgcmp_estimate *test, const imgcmp_estimate *ref)
{
    image map = {0};
    if (imgcmp_zmap(test, ref, &opt->params, &map) != 0) {
        fprintf(stderr, "%s: cannot make a z map (out of memory)\n", opt->zmap);
        return 1;
    }
    return image_write_free(&map, opt->zmap);
}

int main(int argc, char **argv)
{
    /* ---------------------------------------------------------------- Setup */
    options opt = {.params = imgcmp_ztest_defaults()};
    int status = parse_options(argc, argv, &opt);
    if (status >= 0)
        return status;

    char err[512];
    image mean = {0}, var = {0}, ref_mean = {0}, ref_var = {0};
    const char *paths[] = {opt.test, opt.ref, opt.ref_var, opt.test_var};
    image *images[] = {&mean, &ref_mean, &ref_var, &var};
    for (int i = 0; i < 4 && paths[i]; i++)
        if (image_read(paths[i], images[i], err, sizeof err) != 0) {
            fprintf(stderr, "%s\n", err);
            for (int j = 0; j < i; j++)
                image_free(images[j]);
            return 1;
        }

    if (opt.of_mean) {
        scale_image(&ref_var, opt.ref_n);
        if (opt.test_var)
            scale_image(&var, opt.n);
    }

    /* ---------------------------------------------------------------- Test */
    imgcmp_estimate test = {&mean, opt.test_var ? &var : NULL, opt.n};
    imgcmp_estimate ref = {&ref_mean, &ref_var, opt.ref_n};
    imgcmp_ztest_result r;
    int verdict = imgcmp_ztest(&test, &ref, &opt.params, &r);
    bool pass = verdict == 1;
    report(&opt, &r, images, pass);
    if (opt.zmap && !r.size_mismatch && write_zmap(&opt, &test, &ref) != 0)
        pass = false;

    /* ---------------------------------------------------------------- Cleanup */
    for (int i = 0; i < 4; i++)
        image_free(images[i]);
    return pass ? 0 : 1;
}
