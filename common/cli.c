/* cli.c · parsing the shared command line
 *
 * One table describes each option: the common ones live here, a stage adds
 * its own.  The same table prints --help, so the help text cannot drift from
 * what the parser accepts.  Numbers are checked whole ("12x" is refused) and
 * against their range; a usage error exits 2, as DESIGN.md's exit codes say.
 */
#include "cli.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "scene.h"

enum { EXIT_USAGE = 2 };

int cli_default_threads(void)
{
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n < 1 ? 1 : n > 1024 ? 1024 : (int)n;
}

static void usage_error(const cli_program *p, const char *fmt, const char *a, const char *b)
{
    fprintf(stderr, "%s: ", p->name);
    fprintf(stderr, fmt, a, b);
    fprintf(stderr, "\ntry '%s --help'\n", p->name);
    exit(EXIT_USAGE);
}

static void print_option(const cli_option *o)
{
    char left[64];
    if (o->type == OPT_FLAG)
        snprintf(left, sizeof left, "--%s", o->name);
    else
        snprintf(left, sizeof left, "--%s %s", o->name, o->arg ? o->arg : "X");
    printf("  %-24s %s", left, o->help);
    if (o->type == OPT_CHOICE && o->choices) {
        printf(" (");
        for (int i = 0; o->choices[i]; i++)
            printf("%s%s", i ? "|" : "", o->choices[i]);
        printf(")");
    }
    printf("\n");
}

static void print_help(const cli_program *p, const cli_option *extra, int nextra)
{
    printf("%s: %s\n\n", p->name, p->title);
    printf("usage: %s [SCENE] [options]\n\n", p->name);
    printf("  SCENE                    NFF scene file, .nff or .nff.xz (default: %s)\n", p->default_scene);
    printf("  -o FILE                  output image: .png, .pfm or .ppm (default: %s.png)\n", p->name);
    printf("  -W N, -H N               override the scene's resolution (1..%d)\n", SCENE_MAX_RES);
    printf("  --spp N                  samples per pixel (default 1: the pixel centre)\n");
    printf("  --threads N              worker threads (default: all %d cores); the image is the same for any N\n",
           cli_default_threads());
    printf("  --seed N                 random seed (default 1)\n");
    printf("  --max-depth N            deepest ray of a ray tree, the eye ray being 1 (default 5)\n");
    printf("  --stats FILE             write ray counters as JSON (- for stdout)\n");
    printf("  --quiet                  no progress bar\n");
    printf("  --help                   this text\n");
    if (nextra > 0) {
        printf("\noptions of this stage:\n");
        for (int i = 0; i < nextra; i++)
            print_option(&extra[i]);
    }
    printf("\nexit status: 0 done, 1 bad input (scene or file), 2 bad usage\n");
}

/* Whole-string integer within [lo, hi]. */
bool cli_parse_long(const char *s, long lo, long hi, long *out)
{
    char *end;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (errno || end == s || *end || v < lo || v > hi)
        return false;
    *out = v;
    return true;
}

bool cli_parse_double(const char *s, double lo, double hi, double *out)
{
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    if (errno || end == s || *end || !isfinite(v) || v < lo || v > hi)
        return false;
    *out = v;
    return true;
}

const char *cli_option_value(int argc, char **argv, int *i, const char *name, bool *missing)
{
    size_t n = strlen(name);
    const char *arg = argv[*i];
    if (strncmp(arg, name, n) != 0)
        return NULL;
    if (arg[n] == '=')
        return arg + n + 1;
    if (arg[n] != '\0')
        return NULL;
    if (*i + 1 >= argc) {
        *missing = true;
        return NULL;
    }
    return argv[++*i];
}

static void range_error(const cli_program *p, const char *name, const char *value, double lo, double hi)
{
    char range[96];
    snprintf(range, sizeof range, "%s (expected a number from %g to %g)", value, lo, hi);
    usage_error(p, "--%s: bad value %s", name, range);
}

static void set_extra(const cli_program *p, const cli_option *o, const char *value)
{
    switch (o->type) {
    case OPT_FLAG:
        *(bool *)o->dest = true;
        break;
    case OPT_INT: {
        long v;
        if (!cli_parse_long(value, (long)o->min, (long)o->max, &v))
            range_error(p, o->name, value, o->min, o->max);
        *(int *)o->dest = (int)v;
        break;
    }
    case OPT_DOUBLE: {
        double v;
        if (!cli_parse_double(value, o->min, o->max, &v))
            range_error(p, o->name, value, o->min, o->max);
        *(double *)o->dest = v;
        break;
    }
    case OPT_STRING:
        *(const char **)o->dest = value;
        break;
    case OPT_CHOICE:
        for (int i = 0; o->choices[i]; i++)
            if (strcmp(o->choices[i], value) == 0) {
                *(int *)o->dest = i;
                return;
            }
        usage_error(p, "--%s: unknown choice '%s' (see --help)", o->name, value);
    }
}

/* The common options as a table, so that they parse like the extras. */
static int common_options(cli_common *c, cli_option *t, int *width, int *height, int *seed)
{
    int n = 0;
    t[n++] = (cli_option){"o", OPT_STRING, &c->out, "FILE", "", NULL, 0, 0};
    t[n++] = (cli_option){"W", OPT_INT, width, "N", "", NULL, 1, SCENE_MAX_RES};
    t[n++] = (cli_option){"H", OPT_INT, height, "N", "", NULL, 1, SCENE_MAX_RES};
    t[n++] = (cli_option){"spp", OPT_INT, &c->spp, "N", "", NULL, 1, 1 << 20};
    t[n++] = (cli_option){"threads", OPT_INT, &c->threads, "N", "", NULL, 1, 1024};
    t[n++] = (cli_option){"seed", OPT_INT, seed, "N", "", NULL, 0, INT_MAX};
    t[n++] = (cli_option){"max-depth", OPT_INT, &c->max_depth, "N", "", NULL, 1, 64};
    t[n++] = (cli_option){"stats", OPT_STRING, &c->stats, "FILE", "", NULL, 0, 0};
    t[n++] = (cli_option){"quiet", OPT_FLAG, &c->quiet, NULL, "", NULL, 0, 0};
    return n;
}

static const cli_option *find(const cli_option *t, int n, const char *name)
{
    for (int i = 0; i < n; i++)
        if (strcmp(t[i].name, name) == 0)
            return &t[i];
    return NULL;
}

void cli_parse(int argc, char **argv, const cli_program *p, const cli_option *extra, int nextra, cli_common *out)
{
    *out = (cli_common){.scene = p->default_scene, .spp = 1, .threads = cli_default_threads(),
                        .max_depth = 5, .seed = 1};
    cli_option common[16];
    int width = 0, height = 0;
    int seed = 1;
    int ncommon = common_options(out, common, &width, &height, &seed);
    bool have_scene = false;

    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            print_help(p, extra, nextra);
            exit(0);
        }
        if (a[0] != '-' || a[1] == '\0') {
            if (have_scene)
                usage_error(p, "more than one scene given ('%s' and '%s')", out->scene, a);
            out->scene = a;
            have_scene = true;
            continue;
        }
        /* "-o x", "-W 64", "--spp 4" and "--spp=4" */
        const char *name = a + (a[1] == '-' ? 2 : 1);
        char namebuf[64];
        const char *value = NULL;
        const char *eq = strchr(name, '=');
        if (eq && a[1] == '-') {
            size_t len = (size_t)(eq - name) < sizeof namebuf - 1 ? (size_t)(eq - name) : sizeof namebuf - 1;
            memcpy(namebuf, name, len);
            namebuf[len] = '\0';
            name = namebuf;
            value = eq + 1;
        }
        const cli_option *o = find(common, ncommon, name);
        if (!o)
            o = find(extra, nextra, name);
        /* short options are single letters with one dash; long ones have two */
        if (!o || (a[1] == '-') != (strlen(o->name) > 1))
            usage_error(p, "unknown option '%s'%s", a, "");
        if (o->type == OPT_FLAG) {
            if (value)
                usage_error(p, "--%s takes no value%s", o->name, "");
        } else if (!value) {
            if (i + 1 >= argc)
                usage_error(p, "%s needs a value%s", a, "");
            value = argv[++i];
        }
        set_extra(p, o, value);
    }
    out->width = width;
    out->height = height;
    out->seed = (uint64_t)seed;
}
