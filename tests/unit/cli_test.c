/* cli_test.c · the shared command line: values, ranges, messages, suggestions, exit codes
 *
 * Run from the repository root; files go to build/test-tmp/, one name per
 * test because Criterion runs tests in parallel processes.
 */
#include <criterion/criterion.h>
#include <criterion/redirect.h>

#include <dirent.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"

#define TMP "build/test-tmp"

static void make_tmp(void)
{
    mkdir("build", 0777);
    mkdir(TMP, 0777);
}

static const cli_program prog = {"00_test", "a test", "default.nff", 0};

static void parse(int argc, char **argv, cli_common *c, const cli_option *extra, int nextra)
{
    cli_parse(argc, argv, &prog, extra, nextra, c);
}

/* cli_try_parse: parsing only, no output check and no exit. */
static int try_parse(int argc, char **argv, cli_common *c, const cli_option *extra, int nextra, char *err,
                     size_t errlen)
{
    return cli_try_parse(argc, argv, &prog, extra, nextra, c, err, errlen);
}

Test(cli, defaults)
{
    char *argv[] = {"00_test", NULL};
    cli_common c;
    char err[256];
    cr_assert_eq(try_parse(1, argv, &c, NULL, 0, err, sizeof err), CLI_OK);
    cr_assert_str_eq(c.scene, "default.nff");
    cr_assert_null(c.out);
    cr_assert_eq(c.width, 0);
    cr_assert_eq(c.spp, 1);
    cr_assert_eq(c.max_depth, 5);
    cr_assert_eq(c.seed, 1u);
    cr_assert(c.threads >= 1);
    cr_assert(!c.quiet);
}

Test(cli, a_noisy_stage_has_its_own_default_spp)
{
    static const cli_program noisy = {"11_test", "a noisy stage", "default.nff", 64};
    char *argv[] = {"11_test", NULL}, *given[] = {"11_test", "--spp", "4", NULL};
    cli_common c;
    char err[256];
    cr_assert_eq(cli_try_parse(1, argv, &noisy, NULL, 0, &c, err, sizeof err), CLI_OK);
    cr_assert_eq(c.spp, 64);
    cr_assert_eq(cli_try_parse(3, given, &noisy, NULL, 0, &c, err, sizeof err), CLI_OK);
    cr_assert_eq(c.spp, 4, "--spp given wins");
}

Test(cli, every_common_option)
{
    char *argv[] = {"00_test", "s.nff", "-o", "x.pfm", "-W", "64", "-H", "32", "--spp", "4", "--threads=3",
                    "--seed", "99", "--max-depth", "7", "--stats", "-", "--quiet", NULL};
    cli_common c;
    char err[256];
    cr_assert_eq(try_parse(18, argv, &c, NULL, 0, err, sizeof err), CLI_OK, "%s", err);
    cr_assert_str_eq(c.scene, "s.nff");
    cr_assert_str_eq(c.out, "x.pfm");
    cr_assert_eq(c.width, 64);
    cr_assert_eq(c.height, 32);
    cr_assert_eq(c.spp, 4);
    cr_assert_eq(c.threads, 3);
    cr_assert_eq(c.seed, 99u);
    cr_assert_eq(c.max_depth, 7);
    cr_assert_str_eq(c.stats, "-");
    cr_assert(c.quiet);
}

Test(cli, stage_options)
{
    static const char *const modes[] = {"normal", "color", NULL};
    int mode = 0;
    double bias = 0;
    bool flag = false;
    const cli_option extra[] = {
        {"show", OPT_CHOICE, &mode, "M", "", modes, 0, 0},
        {"bias", OPT_DOUBLE, &bias, "B", "", NULL, 0, 1},
        {"flag", OPT_FLAG, &flag, NULL, "", NULL, 0, 0},
    };
    char *argv[] = {"00_test", "--show", "color", "--bias", "0.25", "--flag", NULL};
    cli_common c;
    parse(6, argv, &c, extra, 3);
    cr_assert_eq(mode, 1);
    cr_assert_float_eq(bias, 0.25, 0);
    cr_assert(flag);
}

Test(cli, help_exits_0, .exit_code = 0)
{
    char *argv[] = {"00_test", "--help", NULL};
    cli_common c;
    cr_redirect_stdout();
    parse(2, argv, &c, NULL, 0);
    cr_assert_fail("--help returned");
}

#define USAGE_ERROR_TEST(name, ...)                                                                \
    Test(cli, name, .exit_code = 2)                                                                \
    {                                                                                              \
        char *argv[] = {"00_test", __VA_ARGS__, NULL};                                             \
        cli_common c;                                                                              \
        cr_redirect_stderr();                                                                      \
        parse((int)(sizeof argv / sizeof *argv) - 1, argv, &c, NULL, 0);                           \
        cr_assert_fail("usage error accepted");                                                    \
    }

USAGE_ERROR_TEST(unknown_option_exits_2, "--frobnicate")
USAGE_ERROR_TEST(trailing_garbage_in_number_exits_2, "--spp", "4x")
USAGE_ERROR_TEST(zero_width_exits_2, "-W", "0")
USAGE_ERROR_TEST(width_above_limit_exits_2, "-W", "16385")
USAGE_ERROR_TEST(missing_value_exits_2, "--spp")
USAGE_ERROR_TEST(two_scenes_exit_2, "a.nff", "b.nff")
USAGE_ERROR_TEST(long_name_with_one_dash_exits_2, "-spp", "4")
USAGE_ERROR_TEST(negative_seed_exits_2, "--seed", "-1")
USAGE_ERROR_TEST(flag_with_value_exits_2, "--quiet=1")

/* ---------------------------------------------------------------- messages */

static const char *const shows[] = {"normal", "color", NULL};
static int show_mode;
static double bias_value;
static const char *tree_value;
static const cli_option stage_extra[] = {
    {"show", OPT_CHOICE, &show_mode, "WHAT", "", shows, 0, 0},
    {"bias", OPT_DOUBLE, &bias_value, "B", "", NULL, 0, 1},
    {"shadow-bias", OPT_DOUBLE, &bias_value, "B", "", NULL, 0, 1e30},
    {"spd", OPT_FLAG, NULL, NULL, "", NULL, 0, 0},
    {"tree", OPT_STRING, &tree_value, "X,Y", "", NULL, 0, 0},
    {"tree-out", OPT_STRING, &tree_value, "PREFIX", "", NULL, 0, 0},
};
enum { NSTAGE_EXTRA = sizeof stage_extra / sizeof *stage_extra };

/* The usage message for argv (after the program name), exactly. */
#define EXPECT_MESSAGE(want, ...)                                                                  \
    do {                                                                                           \
        char *argv[] = {"00_test", __VA_ARGS__, NULL};                                             \
        cli_common c;                                                                              \
        char err[512] = "";                                                                        \
        int st = try_parse((int)(sizeof argv / sizeof *argv) - 1, argv, &c, stage_extra, NSTAGE_EXTRA, err, \
                           sizeof err);                                                            \
        cr_assert_eq(st, CLI_USAGE, "accepted: %s", #__VA_ARGS__);                                 \
        cr_assert_str_eq(err, want);                                                               \
    } while (0)

Test(cli, short_options_are_named_with_one_dash)
{
    EXPECT_MESSAGE("-W: bad value 'abc' (expected an integer from 1 to 16384)", "-W", "abc");
    EXPECT_MESSAGE("-H: bad value '0' (expected an integer from 1 to 16384)", "-H", "0");
    EXPECT_MESSAGE("-W: missing value (expected an integer from 1 to 16384)", "-W");
    EXPECT_MESSAGE("-o: missing value (expected FILE)", "-o");
}

Test(cli, long_options_give_the_value_and_what_was_expected)
{
    EXPECT_MESSAGE("--spp: bad value '4x' (expected an integer from 1 to 1048576)", "--spp", "4x");
    EXPECT_MESSAGE("--spp: bad value '' (expected an integer from 1 to 1048576)", "--spp=");
    EXPECT_MESSAGE("--seed: bad value '-1' (expected an integer from 0 to 2147483647)", "--seed", "-1");
    EXPECT_MESSAGE("--bias: bad value '2' (expected a number from 0 to 1)", "--bias=2");
    EXPECT_MESSAGE("--bias: bad value 'nan' (expected a number from 0 to 1)", "--bias", "nan");
    EXPECT_MESSAGE("--shadow-bias: bad value '-1' (expected a number >= 0)", "--shadow-bias", "-1");
    EXPECT_MESSAGE("--quiet takes no value (got '1')", "--quiet=1");
    EXPECT_MESSAGE("--tree: missing value (expected X,Y)", "--tree");
}

Test(cli, a_bad_choice_lists_the_choices_and_the_nearest)
{
    EXPECT_MESSAGE("--show: bad value 'colr' (expected one of normal, color; did you mean color?)", "--show", "colr");
    EXPECT_MESSAGE("--show: bad value 'depth' (expected one of normal, color)", "--show", "depth");
}

Test(cli, an_unknown_option_suggests_the_nearest)
{
    EXPECT_MESSAGE("unknown option --sp (did you mean --spp or --spd?)", "--sp", "4");
    EXPECT_MESSAGE("unknown option --sp (did you mean --spp or --spd?)", "--sp=4");
    EXPECT_MESSAGE("unknown option --W (did you mean -W?)", "--W", "64");
    EXPECT_MESSAGE("unknown option -spp (did you mean --spp?)", "-spp", "4");
    EXPECT_MESSAGE("unknown option --tree-o (did you mean --tree-out?)", "--tree-o", "t");
    EXPECT_MESSAGE("unknown option --frobnicate", "--frobnicate");
    EXPECT_MESSAGE("unknown option -x", "-x");
}

Test(cli, help_is_reported_not_printed)
{
    char *argv[] = {"00_test", "-W", "8", "-h", NULL};
    cli_common c;
    char err[64];
    cr_assert_eq(try_parse(4, argv, &c, NULL, 0, err, sizeof err), CLI_HELP);
}

/* ---------------------------------------------------------------- suggestions */

Test(cli, edit_distance_counts_swaps_as_one_and_ignores_case)
{
    cr_assert_eq(cli_edit_distance("sp", "spp"), 1);
    cr_assert_eq(cli_edit_distance("bhv", "bvh"), 1);
    cr_assert_eq(cli_edit_distance("tread", "threads"), 2);
    cr_assert_eq(cli_edit_distance("kitten", "sitting"), 3);
    cr_assert_eq(cli_edit_distance("w", "W"), 0);
    cr_assert_eq(cli_edit_distance("", "seed"), 4);
    cr_assert_eq(cli_edit_distance("seed", ""), 4);
}

#define EXPECT_SUGGESTION(typed, extra, nextra, want)                                              \
    do {                                                                                           \
        char buf[128] = "x";                                                                       \
        int n = cli_suggest(typed, extra, nextra, buf, sizeof buf);                                \
        cr_assert_str_eq(buf, want, "for '%s'", typed);                                            \
        cr_assert_eq(n > 0, *(want) != '\0', "for '%s'", typed);                                   \
    } while (0)

Test(cli, suggest_covers_common_and_stage_options)
{
    EXPECT_SUGGESTION("sp", NULL, 0, "--spp");
    EXPECT_SUGGESTION("sp", stage_extra, NSTAGE_EXTRA, "--spp or --spd");
    EXPECT_SUGGESTION("w", NULL, 0, "-W");
    EXPECT_SUGGESTION("qu", NULL, 0, "--quiet");
    EXPECT_SUGGESTION("tread", NULL, 0, "--threads");
    EXPECT_SUGGESTION("max-dpeth", NULL, 0, "--max-depth");
    EXPECT_SUGGESTION("hepl", NULL, 0, "--help");
    EXPECT_SUGGESTION("shadowbias", stage_extra, NSTAGE_EXTRA, "--shadow-bias");
    EXPECT_SUGGESTION("sh", stage_extra, NSTAGE_EXTRA, "--show or --shadow-bias");
    EXPECT_SUGGESTION("tree", stage_extra, NSTAGE_EXTRA, "--tree"); /* as typed with one dash */
}

Test(cli, suggest_nothing_when_nothing_is_close)
{
    EXPECT_SUGGESTION("frobnicate", NULL, 0, "");
    EXPECT_SUGGESTION("x", NULL, 0, "");          /* 1 from -o, -W, -H: as far as it is long */
    EXPECT_SUGGESTION("s", NULL, 0, "");          /* begins spp, seed and stats alike */
    EXPECT_SUGGESTION("", NULL, 0, "");
    EXPECT_SUGGESTION("zq", stage_extra, NSTAGE_EXTRA, "");
    EXPECT_SUGGESTION("Wx", NULL, 0, "");         /* 1 from -W, but that is all of -W */
    EXPECT_SUGGESTION("accel", stage_extra, NSTAGE_EXTRA, "");
}

/* ---------------------------------------------------------------- outputs */

static int check_outputs(const char *out, const char *stats, char *err, size_t errlen)
{
    cli_common c = {.out = out, .stats = stats};
    return cli_check_outputs(&prog, &c, err, errlen);
}

/* How many entries of TMP begin with prefix (the check leaves none). */
static int count_entries(const char *prefix)
{
    DIR *d = opendir(TMP);
    cr_assert_not_null(d);
    int n = 0;
    for (struct dirent *e; (e = readdir(d));)
        n += strncmp(e->d_name, prefix, strlen(prefix)) == 0;
    closedir(d);
    return n;
}

Test(cli, outputs_in_a_missing_folder_are_refused_naming_it, .init = make_tmp)
{
    char err[512];
    cr_assert_neq(check_outputs(TMP "/no/such/x.png", NULL, err, sizeof err), 0);
    cr_assert_str_eq(err, "-o " TMP "/no/such/x.png: no such folder '" TMP "/no/such'");
    cr_assert_neq(check_outputs(TMP "/cli-ok.png", TMP "/no/s.json", err, sizeof err), 0);
    cr_assert_str_eq(err, "--stats " TMP "/no/s.json: no such folder '" TMP "/no'");
    cr_assert_eq(count_entries("cli-ok.png"), 0, "the check left a file behind");
}

Test(cli, outputs_of_unknown_format_or_that_are_folders_are_refused, .init = make_tmp)
{
    char err[512];
    cr_assert_neq(check_outputs(TMP "/cli-x.bmp", NULL, err, sizeof err), 0);
    cr_assert_str_eq(err, "-o " TMP "/cli-x.bmp: unknown image format (expected .png, .pfm or .ppm)");
    mkdir(TMP "/cli-dir.png", 0777);
    cr_assert_neq(check_outputs(TMP "/cli-dir.png", NULL, err, sizeof err), 0);
    cr_assert_str_eq(err, "-o " TMP "/cli-dir.png: is a folder");
    FILE *f = fopen(TMP "/cli-file", "w");
    cr_assert_not_null(f);
    fclose(f);
    cr_assert_neq(check_outputs(TMP "/cli-file/x.pfm", NULL, err, sizeof err), 0);
    cr_assert_str_eq(err, "-o " TMP "/cli-file/x.pfm: '" TMP "/cli-file' is not a folder");
    cr_assert_neq(check_outputs(TMP "/cli-ok2.ppm", "", err, sizeof err), 0);
    cr_assert_str_eq(err, "--stats '': not a file name");
}

Test(cli, writable_outputs_pass_and_leave_nothing, .init = make_tmp)
{
    char err[512] = "";
    cr_assert_eq(check_outputs(TMP "/cli-good.pfm", TMP "/cli-good.json", err, sizeof err), 0, "%s", err);
    cr_assert_eq(check_outputs(TMP "/cli-good.PNG", "-", err, sizeof err), 0, "%s", err);
    cr_assert_eq(count_entries("cli-good"), 0, "the check left a file behind");
}

Test(cli, the_default_output_is_checked_too)
{
    char buf[64], err[512];
    cli_common c = {0};
    cr_assert_str_eq(cli_output_path(&prog, &c, buf, sizeof buf), "00_test.png");
    const cli_program nowhere = {"no/such/folder/00_test", "a test", "default.nff", 0};
    cr_assert_neq(cli_check_outputs(&nowhere, &c, err, sizeof err), 0);
    cr_assert_str_eq(err, "the default -o no/such/folder/00_test.png: no such folder 'no/such/folder'");
}

Test(cli, parse_exits_1_on_an_unwritable_output, .exit_code = 1, .init = make_tmp)
{
    char *argv[] = {"00_test", "-o", TMP "/no/such/x.png", NULL};
    cli_common c;
    cr_redirect_stderr();
    parse(3, argv, &c, NULL, 0);
    cr_assert_fail("an output in a missing folder was accepted");
}

static const cli_tool TOOL = {"tool", "usage: tool A\n", "  --help  this text\n"};

Test(cli, a_tools_leftover_argument_is_help_a_mistake_or_positional)
{
    cr_redirect_stdout();
    cr_redirect_stderr();
    cr_assert_eq(cli_tool_other(&TOOL, "--help", false), 0);
    cr_assert_eq(cli_tool_other(&TOOL, "-h", false), 0);
    cr_assert_eq(cli_tool_other(&TOOL, "--tol", true), 2, "a missing value");
    cr_assert_eq(cli_tool_other(&TOOL, "--nope", false), 2, "an unknown option");
    cr_assert_eq(cli_tool_other(&TOOL, "a.png", false), -1);
    cr_assert_eq(cli_tool_other(&TOOL, "-", false), -1, "'-' is a file name (stdin), not an option");
    fflush(stdout);
    fflush(stderr);
    cr_assert_stdout_eq_str("usage: tool A\n  --help  this text\nusage: tool A\n  --help  this text\n");
    cr_assert_stderr_eq_str("tool: missing value after --tol\nusage: tool A\ntool: unknown option --nope\nusage: tool A\n");
}
