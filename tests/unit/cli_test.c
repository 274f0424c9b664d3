/* cli_test.c · the shared command line: values, ranges and exit codes */
#include <criterion/criterion.h>
#include <criterion/redirect.h>

#include "cli.h"

static const cli_program prog = {"00_test", "a test", "default.nff"};

static void parse(int argc, char **argv, cli_common *c, const cli_option *extra, int nextra)
{
    cli_parse(argc, argv, &prog, extra, nextra, c);
}

Test(cli, defaults)
{
    char *argv[] = {"00_test", NULL};
    cli_common c;
    parse(1, argv, &c, NULL, 0);
    cr_assert_str_eq(c.scene, "default.nff");
    cr_assert_null(c.out);
    cr_assert_eq(c.width, 0);
    cr_assert_eq(c.spp, 1);
    cr_assert_eq(c.max_depth, 5);
    cr_assert_eq(c.seed, 1u);
    cr_assert(c.threads >= 1);
    cr_assert(!c.quiet);
}

Test(cli, every_common_option)
{
    char *argv[] = {"00_test", "s.nff", "-o", "x.pfm", "-W", "64", "-H", "32", "--spp", "4", "--threads=3",
                    "--seed", "99", "--max-depth", "7", "--stats", "-", "--quiet", NULL};
    cli_common c;
    parse(18, argv, &c, NULL, 0);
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
