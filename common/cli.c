/* cli.c · parsing the shared command line
 *
 * One table describes each option: the common ones live here, a stage adds
 * its own.  The same table prints --help, so the help text cannot drift from
 * what the parser accepts, and it names what a value must be when one is
 * refused.  Numbers are checked whole ("12x" is refused) and against their
 * range; a usage error exits 2, as DESIGN.md's exit codes say.  An option is
 * named in a message as it is spelled on the command line (-W, --spp), and
 * a misspelt one gets the nearest names ("did you mean --spp?").
 */
#include "cli.h"

#include <ctype.h>
#include <errno.h>
#include <stdarg.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "atomic.h"
#include "image.h"
#include "scene.h"

enum { EXIT_BAD_INPUT = 1, EXIT_USAGE = 2 };

int cli_default_threads(void)
{
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n < 1 ? 1 : n > 1024 ? 1024 : (int)n;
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
    if (p->default_spp > 1)
        printf("  --spp N                  samples per pixel (default %d)\n", p->default_spp);
    else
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
    printf("\nexit status: 0 done, 1 bad input (scene or file), 2 bad usage, 130 interrupted (Ctrl-C)\n");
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

int cli_tool_usage_error(const cli_tool *t, const char *message, const char *arg)
{
    fprintf(stderr, "%s: %s%s\n%s", t->name, message, arg, t->usage);
    return 2;
}

int cli_tool_other(const cli_tool *t, const char *arg, bool missing)
{
    if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
        fputs(t->usage, stdout);
        fputs(t->help, stdout);
        return 0;
    }
    if (missing)
        return cli_tool_usage_error(t, "missing value after ", arg);
    if (arg[0] == '-' && arg[1] != '\0')
        return cli_tool_usage_error(t, "unknown option ", arg);
    return -1;
}

/* ---------------------------------------------------------------- suggestions */

/* The optimal string alignment distance (Damerau-Levenshtein without
 * editing a substring twice): insertions, deletions, substitutions and
 * swaps of neighbours each cost 1, so "--sp" is 1 from "--spp" and "bhv" 1
 * from "bvh".  Case is ignored: "-w" is a slip for "-W".  Names longer
 * than NAME_MAX_LEN count as far from everything. */
enum { NAME_MAX_LEN = 63, FAR = 1000 };
int cli_edit_distance(const char *a, const char *b)
{
    size_t na = strlen(a), nb = strlen(b);
    if (na > NAME_MAX_LEN || nb > NAME_MAX_LEN)
        return FAR;
    /* three rows of the dynamic programme: i - 2, i - 1 and i */
    int rows[3][NAME_MAX_LEN + 1];
    for (size_t j = 0; j <= nb; j++)
        rows[0][j] = (int)j;
    for (size_t i = 1; i <= na; i++) {
        int *cur = rows[i % 3], *prev = rows[(i - 1) % 3], *prev2 = rows[(i + 1) % 3];
        cur[0] = (int)i;
        for (size_t j = 1; j <= nb; j++) {
            int ca = tolower((unsigned char)a[i - 1]), cb = tolower((unsigned char)b[j - 1]);
            int d = prev[j - 1] + (ca != cb);
            if (prev[j] + 1 < d)
                d = prev[j] + 1;
            if (cur[j - 1] + 1 < d)
                d = cur[j - 1] + 1;
            if (i > 1 && j > 1 && ca == tolower((unsigned char)b[j - 2]) && tolower((unsigned char)a[i - 2]) == cb &&
                prev2[j - 2] + 1 < d)
                d = prev2[j - 2] + 1;
            cur[j] = d;
        }
    }
    return rows[na % 3][nb];
}

static bool has_prefix(const char *name, const char *prefix)
{
    for (; *prefix; name++, prefix++)
        if (tolower((unsigned char)*name) != tolower((unsigned char)*prefix))
            return false;
    return true;
}

/* The edit distance, or FAR when it is not smaller than both words: one
 * letter is 1 from every one-letter name, and "sh" 1 from "H", which is no
 * reason to suggest them. */
static int distance_within(const char *typed, const char *name)
{
    int d = cli_edit_distance(typed, name);
    return d < (int)strlen(typed) && d < (int)strlen(name) ? d : FAR;
}

/* The names close to `typed`, at most `max` of them, into picked[]: the
 * one name it begins; else those at the smallest edit distance if that is
 * at most 2 (distance_within); else the few (up to max) it begins when it
 * is at least two letters long ("sh": show, shadow-bias). */
static int nearest(const char *typed, const char *const *names, int n, int *picked, int max)
{
    int prefixed = 0;
    for (int i = 0; i < n; i++)
        prefixed += has_prefix(names[i], typed);
    int count = 0;
    if (*typed && prefixed == 1) {
        for (int i = 0; i < n; i++)
            if (has_prefix(names[i], typed))
                picked[count++] = i;
        return count;
    }
    int best = FAR;
    for (int i = 0; i < n; i++) {
        int d = distance_within(typed, names[i]);
        best = d < best ? d : best;
    }
    if (best <= 2) {
        for (int i = 0; i < n && count < max; i++)
            if (distance_within(typed, names[i]) == best)
                picked[count++] = i;
        return count;
    }
    if (strlen(typed) >= 2 && prefixed <= max)
        for (int i = 0; i < n; i++)
            if (has_prefix(names[i], typed))
                picked[count++] = i;
    return count;
}

/* "-W" for a one-letter option, "--spp" for a word. */
static const char *dashes(const char *name)
{
    return strlen(name) > 1 ? "--" : "-";
}

/* "a", "a or b", "a, b or c"; options with their dashes ("--spp or --spd"). */
static void join_names(char *buf, size_t len, const char *const *names, const int *picked, int count, bool as_options)
{
    size_t used = 0;
    buf[0] = '\0';
    for (int k = 0; k < count && used < len; k++) {
        const char *name = names[picked[k]];
        const char *sep = k == 0 ? "" : k + 1 == count ? " or " : ", ";
        int w = snprintf(buf + used, len - used, "%s%s%s", sep, as_options ? dashes(name) : "", name);
        used += w > 0 ? (size_t)w : 0;
    }
}

enum { MAX_SUGGESTIONS = 3, MAX_OPTIONS = 128 };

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

int cli_suggest(const char *typed, const cli_option *extra, int nextra, char *buf, size_t len)
{
    cli_common unused;
    cli_option common[16];
    int w, h, seed;
    int ncommon = common_options(&unused, common, &w, &h, &seed);
    const char *names[MAX_OPTIONS];
    int n = 0;
    for (int i = 0; i < ncommon; i++)
        names[n++] = common[i].name;
    names[n++] = "help";
    for (int i = 0; i < nextra && n < MAX_OPTIONS; i++)
        names[n++] = extra[i].name;
    int picked[MAX_SUGGESTIONS];
    int count = nearest(typed, names, n, picked, MAX_SUGGESTIONS);
    join_names(buf, len, names, picked, count, true);
    return count;
}

/* ---------------------------------------------------------------- values */

static int usage(char *err, size_t len, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, len, fmt, ap);
    va_end(ap);
    return CLI_USAGE;
}

/* What a value of option o must be, for the message that refuses one. */
static void expectation(const cli_option *o, char *buf, size_t len)
{
    switch (o->type) {
    case OPT_INT:
        snprintf(buf, len, "an integer from %ld to %ld", (long)o->min, (long)o->max);
        break;
    case OPT_DOUBLE:
        /* a maximum of 1e30 or more stands for "no upper limit" */
        if (o->max >= 1e30)
            snprintf(buf, len, "a number >= %g", o->min);
        else
            snprintf(buf, len, "a number from %g to %g", o->min, o->max);
        break;
    case OPT_CHOICE: {
        size_t used = (size_t)snprintf(buf, len, "one of ");
        for (int i = 0; o->choices[i] && used < len; i++) {
            int w = snprintf(buf + used, len - used, "%s%s", i ? ", " : "", o->choices[i]);
            used += w > 0 ? (size_t)w : 0;
        }
        break;
    }
    case OPT_STRING:
        snprintf(buf, len, "%s", o->arg ? o->arg : "a value");
        break;
    case OPT_FLAG:
        snprintf(buf, len, "no value");
        break;
    }
}

/* Stores `value` in o's destination; `shown` is the option as typed. */
static int set_value(const cli_option *o, const char *shown, const char *value, char *err, size_t len)
{
    char want[512];
    switch (o->type) {
    case OPT_FLAG:
        *(bool *)o->dest = true;
        return CLI_OK;
    case OPT_INT: {
        long v;
        if (cli_parse_long(value, (long)o->min, (long)o->max, &v)) {
            *(int *)o->dest = (int)v;
            return CLI_OK;
        }
        break;
    }
    case OPT_DOUBLE: {
        double v;
        if (cli_parse_double(value, o->min, o->max, &v)) {
            *(double *)o->dest = v;
            return CLI_OK;
        }
        break;
    }
    case OPT_STRING:
        *(const char **)o->dest = value;
        return CLI_OK;
    case OPT_CHOICE: {
        int n = 0;
        for (; o->choices[n]; n++)
            if (strcmp(o->choices[n], value) == 0) {
                *(int *)o->dest = n;
                return CLI_OK;
            }
        int picked[MAX_SUGGESTIONS];
        int count = nearest(value, o->choices, n, picked, MAX_SUGGESTIONS);
        if (count > 0) {
            char near[256];
            join_names(near, sizeof near, o->choices, picked, count, false);
            expectation(o, want, sizeof want);
            return usage(err, len, "%s: bad value '%s' (expected %s; did you mean %s?)", shown, value, want, near);
        }
        break;
    }
    }
    expectation(o, want, sizeof want);
    return usage(err, len, "%s: bad value '%s' (expected %s)", shown, value, want);
}

static const cli_option *find(const cli_option *t, int n, const char *name)
{
    for (int i = 0; i < n; i++)
        if (strcmp(t[i].name, name) == 0)
            return &t[i];
    return NULL;
}

/* ---------------------------------------------------------------- parsing */

int cli_try_parse(int argc, char **argv, const cli_program *p, const cli_option *extra, int nextra, cli_common *out,
                  char *err, size_t errlen)
{
    *out = (cli_common){.scene = p->default_scene, .spp = p->default_spp > 1 ? p->default_spp : 1, .threads = cli_default_threads(),
                        .max_depth = 5, .seed = 1};
    cli_option common[16];
    int width = 0, height = 0;
    int seed = 1;
    int ncommon = common_options(out, common, &width, &height, &seed);
    bool have_scene = false;

    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0)
            return CLI_HELP;
        if (a[0] != '-' || a[1] == '\0') {
            if (have_scene)
                return usage(err, errlen, "more than one scene given ('%s' and '%s')", out->scene, a);
            out->scene = a;
            have_scene = true;
            continue;
        }
        /* "-o x", "-W 64", "--spp 4" and "--spp=4"; `shown` is the option
         * as typed, without its value, for the messages. */
        bool is_long = a[1] == '-';
        const char *name = a + (is_long ? 2 : 1);
        char namebuf[NAME_MAX_LEN + 1];
        const char *value = NULL;
        const char *eq = strchr(name, '=');
        if (eq && is_long) {
            size_t len = (size_t)(eq - name) < sizeof namebuf - 1 ? (size_t)(eq - name) : sizeof namebuf - 1;
            memcpy(namebuf, name, len);
            namebuf[len] = '\0';
            name = namebuf;
            value = eq + 1;
        }
        char shown[NAME_MAX_LEN + 3];
        snprintf(shown, sizeof shown, "%s%s", is_long ? "--" : "-", name);
        const cli_option *o = find(common, ncommon, name);
        if (!o)
            o = find(extra, nextra, name);
        /* short options are single letters with one dash; long ones have two */
        if (!o || is_long != (strlen(o->name) > 1)) {
            char near[256];
            if (cli_suggest(name, extra, nextra, near, sizeof near) > 0)
                return usage(err, errlen, "unknown option %s (did you mean %s?)", shown, near);
            return usage(err, errlen, "unknown option %s", shown);
        }
        if (o->type == OPT_FLAG) {
            if (value)
                return usage(err, errlen, "%s takes no value (got '%s')", shown, value);
        } else if (!value) {
            if (i + 1 >= argc) {
                char want[512];
                expectation(o, want, sizeof want);
                return usage(err, errlen, "%s: missing value (expected %s)", shown, want);
            }
            value = argv[++i];
        }
        int status = set_value(o, shown, value, err, errlen);
        if (status != CLI_OK)
            return status;
    }
    out->width = width;
    out->height = height;
    out->seed = (uint64_t)seed;
    return CLI_OK;
}

const char *cli_output_path(const cli_program *p, const cli_common *c, char *buf, size_t len)
{
    if (c->out)
        return c->out;
    snprintf(buf, len, "%s.png", p->name);
    return buf;
}

/* A render can take minutes; an output that cannot be written is found
 * now, not when the image is done. */
int cli_check_outputs(const cli_program *p, const cli_common *c, char *err, size_t errlen)
{
    char why[768], fallback[256];
    const char *out = cli_output_path(p, c, fallback, sizeof fallback);
    if (image_check_path(out, why, sizeof why) != 0) {
        snprintf(err, errlen, "%s%s", c->out ? "-o " : "the default -o ", why);
        return -1;
    }
    if (c->stats && strcmp(c->stats, "-") != 0 && atomic_check(c->stats, why, sizeof why) != 0) {
        snprintf(err, errlen, "--stats %s", why);
        return -1;
    }
    return 0;
}

void cli_parse(int argc, char **argv, const cli_program *p, const cli_option *extra, int nextra, cli_common *out)
{
    char err[1024];
    switch (cli_try_parse(argc, argv, p, extra, nextra, out, err, sizeof err)) {
    case CLI_HELP:
        print_help(p, extra, nextra);
        exit(0);
    case CLI_USAGE:
        fprintf(stderr, "%s: %s\ntry '%s --help'\n", p->name, err, p->name);
        exit(EXIT_USAGE);
    default:
        break;
    }
    if (cli_check_outputs(p, out, err, sizeof err) != 0) {
        fprintf(stderr, "%s: %s\n", p->name, err);
        exit(EXIT_BAD_INPUT);
    }
}
