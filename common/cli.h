/* cli.h · the command line every stage shares
 *
 * Every stage accepts the common options below; a stage adds its own as a
 * table of cli_option.  `--help` prints the stage's title, usage, the common
 * and the stage's options, and exits 0.  A usage error prints
 * "<program>: <message>" and "try '<program> --help'" and exits 2.
 *
 *   SCENE            scene file (default: the stage's own scene)
 *   -o FILE          output image, .png .pfm or .ppm (default: <program>.png)
 *   -W N, -H N       override the scene's resolution (1 .. 16384)
 *   --spp N          samples per pixel (default 1)
 *   --threads N      worker threads (default: all cores)
 *   --seed N         random seed (default 1)
 *   --max-depth N    deepest ray in a ray tree, the eye ray being 1
 *   --stats FILE     JSON counters ("-" for stdout)
 *   --quiet          no progress bar
 *   --help
 *
 *   cli_parse(argc, argv, program, extra, nextra, out)
 *        parses into `out` (common options) and each extra option's `dest`,
 *        then checks that the outputs (-o, or its default, and --stats) can
 *        be written, so that a bad path is found before the render, not
 *        after it.  Returns normally only on success; exits 0 after --help,
 *        2 on a usage error and 1 on an output that cannot be written.
 *
 * Messages name an option as it is typed (-W, --spp), give the value and
 * what was expected, and suggest the nearest names for an unknown option:
 *   03_phong: -W: bad value 'abc' (expected an integer from 1 to 16384)
 *   03_phong: unknown option --sp (did you mean --spp?)
 *   08_grid: --accel: bad value 'bhv' (expected one of none, ..., auto; did you mean bvh?)
 *   03_phong: -o out/x.png: no such folder 'out'
 * The pieces of cli_parse, for tests and for callers that report otherwise:
 *   cli_try_parse(argc, argv, program, extra, nextra, out, err, errlen)
 *        parses without printing or exiting: CLI_OK, CLI_HELP (--help or -h
 *        seen), or CLI_USAGE with the message, without the program name,
 *        in err.
 *   cli_check_outputs(program, out, err, errlen)
 *        0 when -o (or its default) and --stats can be written now; else -1
 *        and err says which and why ("-o x.bmp: unknown image format ...").
 *   cli_output_path(program, out, buf, len)
 *        the image to write: -o, or "<program>.png" (in buf).
 *   cli_suggest(typed, extra, nextra, buf, len)
 *        the options nearest to `typed` (a name without dashes) among the
 *        common ones, --help and `extra`: the one name it begins; else those
 *        at the smallest edit distance, if at most 2 and less than the
 *        length of both words; else the two or three it begins.  Written
 *        with their dashes ("--spp", "--spp or --spd") into buf; returns
 *        how many (0: nothing close, buf empty).  Choice values (--accel
 *        bhv) are matched the same way.
 *   cli_edit_distance(a, b)
 *        the optimal string alignment distance (insert, delete, substitute,
 *        swap neighbours), ignoring case.
 */
#ifndef RT_CLI_H
#define RT_CLI_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

typedef enum {
    OPT_FLAG,   /* bool *dest set to true */
    OPT_INT,    /* int *dest, within [min, max] */
    OPT_DOUBLE, /* double *dest, finite, within [min, max] */
    OPT_STRING, /* const char **dest */
    OPT_CHOICE  /* int *dest = index of the word in choices (NULL-terminated) */
} cli_type;

typedef struct {
    const char *name;     /* long name without dashes, e.g. "show" */
    cli_type type;
    void *dest;
    const char *arg;      /* placeholder in --help, e.g. "MODE" */
    const char *help;     /* one line */
    const char *const *choices;
    double min, max;      /* for OPT_INT and OPT_DOUBLE */
} cli_option;

typedef struct {
    const char *name;          /* "01_ray_casting" */
    const char *title;         /* one line for --help */
    const char *default_scene; /* path used when no SCENE is given */
    int default_spp;           /* --spp when not given (0: 1, the pixel centre); a noisy stage's own */
} cli_program;

typedef struct {
    const char *scene;
    const char *out;
    int width, height;         /* 0: the scene's resolution */
    int spp, threads, max_depth;
    uint64_t seed;
    const char *stats;         /* NULL: no statistics file */
    bool quiet;
} cli_common;

void cli_parse(int argc, char **argv, const cli_program *program, const cli_option *extra, int nextra,
               cli_common *out);

enum { CLI_OK = 0, CLI_HELP = 1, CLI_USAGE = 2 };
int cli_try_parse(int argc, char **argv, const cli_program *program, const cli_option *extra, int nextra,
                  cli_common *out, char *err, size_t errlen);
int cli_check_outputs(const cli_program *program, const cli_common *out, char *err, size_t errlen);
const char *cli_output_path(const cli_program *program, const cli_common *out, char *buf, size_t len);
int cli_suggest(const char *typed, const cli_option *extra, int nextra, char *buf, size_t len);
int cli_edit_distance(const char *a, const char *b);

/* The number of online cores (at least 1). */
int cli_default_threads(void);

/* Helpers for the tools' own command lines (imgdiff, imgztest, mkmesh):
 *   cli_tool: the tool's name, its usage line and its help text.
 *   cli_tool_usage_error(t, message, arg): prints "name: message arg" and
 *        the usage line on stderr; returns 2 (bad usage).
 *   cli_tool_other(t, arg, missing): for an argument that none of the
 *        tool's options took: --help (or -h) prints the usage and the help
 *        on stdout and returns 0; a missing value (missing, from
 *        cli_option_value) or an unknown option is a usage error (2);
 *        anything else returns -1: a positional argument, the caller's.
 *   cli_parse_long / cli_parse_double: the whole string is a number within
 *        [lo, hi] (doubles also finite); writes *out and returns true.
 *   cli_option_value(argc, argv, &i, "--name", &missing): the value of
 *        option --name at argv[i], written "--name V" (i then moves past V)
 *        or "--name=V"; NULL when argv[i] is another argument, or when the
 *        value is missing (then *missing is set). */
bool cli_parse_long(const char *s, long lo, long hi, long *out);
bool cli_parse_double(const char *s, double lo, double hi, double *out);
const char *cli_option_value(int argc, char **argv, int *i, const char *name, bool *missing);
typedef struct {
    const char *name, *usage, *help;
} cli_tool;
int cli_tool_usage_error(const cli_tool *t, const char *message, const char *arg);
int cli_tool_other(const cli_tool *t, const char *arg, bool missing);

#endif
