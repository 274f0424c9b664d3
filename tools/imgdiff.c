/* imgdiff · compare a render with its reference image
 *
 * What it does: reads two images (.png, .pfm, .ppm), compares them as 8-bit
 *               sRGB through imgcmp_compare, prints one line, and can write a
 *               heat map of the per-pixel error.
 * Run:          build/bin/imgdiff out.png tests/ref/01.png --tol 2 --heatmap diff.png
 * Exit:         0 pass, 1 fail or an unreadable image, 2 bad usage.
 */
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "image.h"
#include "cli.h"
#include "imgcmp.h"

static const char USAGE[] =
    "usage: imgdiff A B [--tol N] [--max-frac F] [--far-tol N] [--max-far-frac F] [--far-min N]\n"
    "               [--heatmap OUT.png] [--quiet]\n";
static const char HELP[] =
    "Compare image A with reference B (.png, .pfm or .ppm; sizes must match).\n"
    "Both are tone mapped to 8-bit sRGB; a pixel differs when a channel is off\n"
    "by more than the tolerance, and is far off when one is off by more than\n"
    "--far-tol.  The comparison passes when at most --max-frac of the pixels\n"
    "differ AND at most max(--far-min, --max-far-frac x pixels) are far off: the\n"
    "second rule fails an error confined to a small area, which the first lets\n"
    "through by design.\n"
    "\n"
    "  --tol N            tolerance in 8-bit steps, 0..255 (default 2)\n"
    "  --max-frac F       allowed fraction of differing pixels, 0..1 (default 0)\n"
    "  --far-tol N        far off above N steps, 0..255 (default 32; 255: rule off)\n"
    "  --max-far-frac F   allowed fraction of far-off pixels, 0..1 (default 0.0005)\n"
    "  --far-min N        far-off pixels always allowed (default 2)\n"
    "  --heatmap OUT.png  write the per-pixel error: black equal, blue 1 step .. red >= 64\n"
    "  --quiet            print nothing; the exit status tells\n"
    "  --help             this text\n"
    "\n"
    "Exit status: 0 pass, 1 fail or unreadable image, 2 usage error.\n";

typedef struct {
    const char *a, *ref, *heatmap;
    imgcmp_rules rules;
    bool quiet;
} options;

static const cli_tool TOOL = {"imgdiff", USAGE, HELP};

/* Options may come before, between or after the two images.  Returns -1 to
 * go on, otherwise the exit status (0 after --help, 2 on a mistake). */
static int parse_options(int argc, char **argv, options *opt)
{
    int positional = 0;
    for (int i = 1; i < argc; i++) {
        const char *arg = argv[i], *value;
        bool missing = false;
        int done;
        if (strcmp(arg, "--quiet") == 0) {
            opt->quiet = true;
        } else if ((value = cli_option_value(argc, argv, &i, "--tol", &missing))) {
            long tol;
            if (!cli_parse_long(value, 0, 255, &tol))
                return cli_tool_usage_error(&TOOL, "--tol wants a whole number 0..255, not ", value);
            opt->rules.tol = (int)tol;
        } else if ((value = cli_option_value(argc, argv, &i, "--max-frac", &missing))) {
            if (!cli_parse_double(value, 0, 1, &opt->rules.max_frac))
                return cli_tool_usage_error(&TOOL, "--max-frac wants a number 0..1, not ", value);
        } else if ((value = cli_option_value(argc, argv, &i, "--far-tol", &missing))) {
            long tol;
            if (!cli_parse_long(value, 0, 255, &tol))
                return cli_tool_usage_error(&TOOL, "--far-tol wants a whole number 0..255, not ", value);
            opt->rules.far_tol = (int)tol;
        } else if ((value = cli_option_value(argc, argv, &i, "--max-far-frac", &missing))) {
            if (!cli_parse_double(value, 0, 1, &opt->rules.max_far_frac))
                return cli_tool_usage_error(&TOOL, "--max-far-frac wants a number 0..1, not ", value);
        } else if ((value = cli_option_value(argc, argv, &i, "--far-min", &missing))) {
            if (!cli_parse_long(value, 0, 1L << 40, &opt->rules.far_min))
                return cli_tool_usage_error(&TOOL, "--far-min wants a whole number >= 0, not ", value);
        } else if ((value = cli_option_value(argc, argv, &i, "--heatmap", &missing))) {
            opt->heatmap = value;
        } else if ((done = cli_tool_other(&TOOL, arg, missing)) >= 0) {
            return done;
        } else if (positional == 0) {
            opt->a = arg;
            positional++;
        } else if (positional == 1) {
            opt->ref = arg;
            positional++;
        } else {
            return cli_tool_usage_error(&TOOL, "too many images: ", arg);
        }
    }
    if (positional != 2)
        return cli_tool_usage_error(&TOOL, "two images are needed", "");
    return -1;
}

static void report(const options *opt, const imgcmp_result *r, const image *a, const image *ref, bool pass)
{
    if (opt->quiet)
        return;
    if (r->size_mismatch)
        printf("size mismatch: %s is %d x %d, %s is %d x %d: FAIL\n", opt->a, a->width, a->height, opt->ref,
               ref->width, ref->height);
    else
        printf("differing %ld/%ld pixels (%.3f%%) > tol %d (allowed %.3f%%); %ld far off > %d (allowed %ld); "
               "max diff %d at (%d, %d): this (%d, %d, %d), reference (%d, %d, %d); rmse %.2f: %s\n",
               r->differing, r->total, 100 * r->frac_differing, opt->rules.tol, 100 * opt->rules.max_frac, r->far,
               opt->rules.far_tol, r->far_allowed, r->max_diff, r->worst_x, r->worst_y, r->worst_a[0], r->worst_a[1],
               r->worst_a[2], r->worst_ref[0], r->worst_ref[1], r->worst_ref[2], r->rmse, pass ? "PASS" : "FAIL");
}

static int write_heatmap(const options *opt, const image *a, const image *ref)
{
    image heat = {0};
    if (imgcmp_heatmap(a, ref, &heat) != 0) {
        fprintf(stderr, "%s: cannot make a heat map (sizes differ or out of memory)\n", opt->heatmap);
        return 1;
    }
    return image_write_free(&heat, opt->heatmap);
}

int main(int argc, char **argv)
{
    /* ---------------------------------------------------------------- Setup */
    options opt = {.rules = imgcmp_rules_default(2, 0)};
    int status = parse_options(argc, argv, &opt);
    if (status >= 0)
        return status;

    char err[512];
    image a = {0}, ref = {0};
    if (image_read(opt.a, &a, err, sizeof err) != 0 || image_read(opt.ref, &ref, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        image_free(&a);
        return 1;
    }

    /* ---------------------------------------------------------------- Compare */
    imgcmp_result r;
    bool pass = imgcmp_compare(&a, &ref, &opt.rules, &r);
    report(&opt, &r, &a, &ref, pass);
    if (opt.heatmap && !r.size_mismatch && write_heatmap(&opt, &a, &ref) != 0)
        pass = false;

    /* ---------------------------------------------------------------- Cleanup */
    image_free(&a);
    image_free(&ref);
    return pass ? 0 : 1;
}
