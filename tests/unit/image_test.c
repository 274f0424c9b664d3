/* image_test.c · image files: round trips, refusals, atomic writes, limits
 *
 * Run from the repository root; temporary files go to build/test-tmp/, one
 * name per test because Criterion runs tests in parallel processes.
 */
#include <criterion/criterion.h>
#include <criterion/redirect.h>

#include <dirent.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include "image.h"

#define TMP "build/test-tmp"

static void make_tmp(void)
{
    mkdir("build", 0777);
    mkdir(TMP, 0777);
}

/* A test image whose values are not round numbers, with an odd size so a
 * flipped or transposed row order would show. */
static image pattern(int w, int h)
{
    image img;
    cr_assert_eq(image_init(&img, w, h), 0);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            image_set(&img, x, y, v3(x / (double)w, y / (double)h, 0.123456789 * ((x * 7 + y * 3) % 11)));
    return img;
}

static void write_file(const char *path, const void *data, size_t n)
{
    FILE *f = fopen(path, "wb");
    cr_assert_not_null(f, "cannot create %s", path);
    cr_assert_eq(fwrite(data, 1, n, f), n);
    cr_assert_eq(fclose(f), 0);
}

static void write_text(const char *path, const char *text) { write_file(path, text, strlen(text)); }

/* Every entry of TMP starting with prefix and containing ".tmp.". */
static int count_temp_files(const char *prefix)
{
    DIR *d = opendir(TMP);
    cr_assert_not_null(d);
    int n = 0;
    for (struct dirent *e; (e = readdir(d));)
        if (strncmp(e->d_name, prefix, strlen(prefix)) == 0 && strstr(e->d_name, ".tmp."))
            n++;
    closedir(d);
    return n;
}

/* Reading must fail with "path: " and a message mentioning `what`. */
static void expect_refused(const char *path, const char *what)
{
    image img = {0};
    char err[256] = "";
    cr_assert_neq(image_read(path, &img, err, sizeof err), 0, "%s was accepted", path);
    cr_assert_null(img.rgb, "a refused image must not stay allocated");
    cr_assert_eq(strncmp(err, path, strlen(path)), 0, "message does not start with the path: %s", err);
    cr_assert_eq(strncmp(err + strlen(path), ": ", 2), 0, "no \"path: \" in: %s", err);
    cr_assert_not_null(strstr(err, what), "message '%s' does not mention '%s'", err, what);
}

/* ---------------------------------------------------------------- round trips */

Test(image, pfm_round_trip_is_exact, .init = make_tmp)
{
    image a = pattern(13, 7), b;
    image_set(&a, 0, 0, v3(1e-30, 12345.678, -0.5)); /* PFM keeps what PNG cannot */
    char err[256];
    cr_assert_eq(image_write(&a, TMP "/exact.pfm", err, sizeof err), 0, "%s", err);
    cr_assert_eq(image_read(TMP "/exact.pfm", &b, err, sizeof err), 0, "%s", err);
    cr_assert_eq(b.width, 13);
    cr_assert_eq(b.height, 7);
    cr_assert_eq(memcmp(a.rgb, b.rgb, sizeof(float) * 3 * 13 * 7), 0, "PFM changed a value");
    image_free(&a);
    image_free(&b);
}

Test(image, pfm_is_little_endian_bottom_row_first, .init = make_tmp)
{
    image a;
    cr_assert_eq(image_init(&a, 1, 2), 0);
    image_set(&a, 0, 1, v3(1, 2, 3)); /* the bottom row */
    char err[256];
    cr_assert_eq(image_write(&a, TMP "/layout.pfm", err, sizeof err), 0, "%s", err);
    FILE *f = fopen(TMP "/layout.pfm", "rb");
    unsigned char buf[64];
    size_t n = fread(buf, 1, sizeof buf, f);
    fclose(f);
    const char header[] = "PF\n1 2\n-1.0\n";
    cr_assert_eq(n, strlen(header) + 24);
    cr_assert_eq(memcmp(buf, header, strlen(header)), 0);
    const unsigned char one_le[4] = {0x00, 0x00, 0x80, 0x3f}; /* 1.0f */
    cr_assert_eq(memcmp(buf + strlen(header), one_le, 4), 0, "first float is not the bottom row's 1.0f");
    image_free(&a);
}

Test(image, pfm_big_endian_and_scale_are_read, .init = make_tmp)
{
    /* scale +2: big-endian, samples multiplied by 2 */
    const char header[] = "PF\n1 1\n2.0\n";
    const unsigned char data[12] = {0x3f, 0x80, 0, 0, 0x40, 0, 0, 0, 0xbf, 0x00, 0, 0}; /* 1, 2, -0.5 */
    unsigned char file[sizeof header - 1 + 12];
    memcpy(file, header, sizeof header - 1);
    memcpy(file + sizeof header - 1, data, 12);
    write_file(TMP "/big.pfm", file, sizeof file);
    image img;
    char err[256];
    cr_assert_eq(image_read(TMP "/big.pfm", &img, err, sizeof err), 0, "%s", err);
    cr_assert_float_eq(img.rgb[0], 2.0f, 0);
    cr_assert_float_eq(img.rgb[1], 4.0f, 0);
    cr_assert_float_eq(img.rgb[2], -1.0f, 0);
    image_free(&img);
}

/* 8-bit formats: what comes back is exactly the 8-bit value of what went in. */
static void round_trip_8bit(const char *path)
{
    image a = pattern(17, 9), b;
    image_set(&a, 1, 0, v3(-3, 7, NAN)); /* clamped; NaN becomes black */
    char err[256];
    cr_assert_eq(image_write(&a, path, err, sizeof err), 0, "%s", err);
    cr_assert_eq(image_read(path, &b, err, sizeof err), 0, "%s", err);
    cr_assert_eq(b.width, a.width);
    cr_assert_eq(b.height, a.height);
    for (int i = 0; i < 3 * a.width * a.height; i++)
        cr_assert_eq(image_to_srgb8(b.rgb[i]), image_to_srgb8(a.rgb[i]), "%s: sample %d: %g came back as %g",
                     path, i, a.rgb[i], b.rgb[i]);
    cr_assert_float_eq(b.rgb[3], 0.0f, 0);
    cr_assert_float_eq(b.rgb[4], 1.0f, 0);
    cr_assert_float_eq(b.rgb[5], 0.0f, 0);
    image_free(&a);
    image_free(&b);
}

Test(image, png_round_trip_within_8bit_rounding, .init = make_tmp) { round_trip_8bit(TMP "/trip.png"); }
Test(image, ppm_round_trip_within_8bit_rounding, .init = make_tmp) { round_trip_8bit(TMP "/trip.ppm"); }
Test(image, extension_is_case_insensitive, .init = make_tmp) { round_trip_8bit(TMP "/TRIP.PnG"); }

Test(image, ppm_header_comments_are_skipped, .init = make_tmp)
{
    const char text[] = "P6\n# made by hand\n2 # width\n1\n# maxval next\n255\n\xff\x00\x80\x00\xff\x00";
    write_file(TMP "/comment.ppm", text, sizeof text - 1);
    image img;
    char err[256];
    cr_assert_eq(image_read(TMP "/comment.ppm", &img, err, sizeof err), 0, "%s", err);
    cr_assert_eq(img.width, 2);
    cr_assert_eq(img.height, 1);
    cr_assert_eq(image_to_srgb8(img.rgb[0]), 0xff);
    cr_assert_eq(image_to_srgb8(img.rgb[2]), 0x80);
    cr_assert_eq(image_to_srgb8(img.rgb[4]), 0xff);
    image_free(&img);
}

Test(image, png_16bit_grey_alpha_becomes_8bit_rgb, .init = make_tmp)
{
    /* 2 x 1, 16-bit grey + alpha: grey 0x8080 opaque, then 0xffff transparent
     * (made with Python's zlib; alpha is dropped, not composited) */
    static const unsigned char png[] =
        "\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52\x00\x00\x00\x02\x00\x00\x00\x01"
        "\x10\x04\x00\x00\x00\x0e\xbb\x6b\x42\x00\x00\x00\x0f\x49\x44\x41\x54\x78\x9c\x63\x68\x68\xf8\x0f"
        "\x04\x0c\x0c\x00\x19\x77\x04\xfd\x7c\xba\x30\x17\x00\x00\x00\x00\x49\x45\x4e\x44\xae\x42\x60\x82";
    write_file(TMP "/grey16.png", png, sizeof png - 1);
    image img;
    char err[256];
    cr_assert_eq(image_read(TMP "/grey16.png", &img, err, sizeof err), 0, "%s", err);
    cr_assert_eq(img.width, 2);
    cr_assert_eq(img.height, 1);
    for (int c = 0; c < 3; c++) {
        cr_assert_eq(image_to_srgb8(img.rgb[c]), 0x80, "channel %d", c);
        cr_assert_eq(image_to_srgb8(img.rgb[3 + c]), 0xff, "channel %d", c);
    }
    image_free(&img);
}

/* ---------------------------------------------------------------- sRGB */

Test(image, srgb8_table_round_trips_all_256_values)
{
    for (int v = 0; v < 256; v++)
        cr_assert_eq(image_to_srgb8(image_from_srgb8((unsigned char)v)), v, "byte %d", v);
}

Test(image, srgb8_is_monotonic_and_anchored)
{
    cr_assert_float_eq(image_from_srgb8(0), 0.0f, 0);
    cr_assert_float_eq(image_from_srgb8(255), 1.0f, 1e-7);
    cr_assert_float_eq(image_from_srgb8(188), 0.5f, 0.003); /* the familiar "middle grey" */
    for (int v = 1; v < 256; v++)
        cr_assert_gt(image_from_srgb8((unsigned char)v), image_from_srgb8((unsigned char)(v - 1)));
}

Test(image, to_srgb8_clamps_and_maps_nan_to_black)
{
    cr_assert_eq(image_to_srgb8(-1.0f), 0);
    cr_assert_eq(image_to_srgb8(2.0f), 255);
    cr_assert_eq(image_to_srgb8(INFINITY), 255);
    cr_assert_eq(image_to_srgb8(NAN), 0);
    cr_assert_eq(image_to_srgb8(0.0031308f * 0.5f), 5); /* the linear segment: 12.92 * v * 255 = 5.16 */
    cr_assert_eq(image_to_srgb8(0.5f), 188);              /* the power segment: 187.5 rounds up */
}

/* ---------------------------------------------------------------- refusals */

Test(image, unknown_extension_is_refused_naming_the_supported_ones, .init = make_tmp)
{
    image a = pattern(2, 2);
    char err[256] = "";
    cr_assert_neq(image_write(&a, TMP "/out.jpg", err, sizeof err), 0);
    cr_assert_not_null(strstr(err, TMP "/out.jpg: "), "%s", err);
    cr_assert_not_null(strstr(err, ".png"), "%s", err);
    cr_assert_not_null(strstr(err, ".pfm"), "%s", err);
    cr_assert_not_null(strstr(err, ".ppm"), "%s", err);
    cr_assert_neq(image_write(&a, TMP "/no_extension", err, sizeof err), 0);
    cr_assert_neq(image_write(&a, TMP ".png/x", err, sizeof err), 0, "a dot in a directory is no extension");
    image_free(&a);
    expect_refused(TMP "/out.jpg", "unknown image format");
}

Test(image, missing_file_is_reported_with_the_reason)
{
    expect_refused(TMP "/does-not-exist.png", "No such file");
}

Test(image, malformed_pfm_headers_are_refused, .init = make_tmp)
{
    static const struct { const char *text, *why; } cases[] = {
        {"", "PF"},
        {"P6\n1 1\n255\n", "PF"},
        {"Pf\n1 1\n-1.0\n", "greyscale"},
        {"PF\n-3 4\n-1.0\n", "whole numbers"},
        {"PF\n3 x\n-1.0\n", "whole numbers"},
        {"PF\n0 4\n-1.0\n", "outside"},
        {"PF\n3 4\n0\n", "scale"},
        {"PF\n3 4\nnan\n", "scale"},
        {"PF\n3 4\n1e300\n", "scale"},
        {"PF\n3 4\n1e-300\n", "scale"},
        {"PF\n3 4\n-1.0x\n", "scale"},
        {"PF\n3 4\n", "scale"},
        {"PF\n3", "malformed header"},
        {"PF\n123456789012345678 1\n-1.0\n", "malformed header"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        write_text(TMP "/bad.pfm", cases[i].text);
        expect_refused(TMP "/bad.pfm", cases[i].why);
    }
}

Test(image, truncated_pfm_is_refused, .init = make_tmp)
{
    const char text[] = "PF\n2 2\n-1.0\n0123456789abcdef0123456789abcdef0123456789abcde"; /* 47 of 48 bytes */
    write_file(TMP "/short.pfm", text, sizeof text - 1);
    expect_refused(TMP "/short.pfm", "truncated");
}

Test(image, malformed_and_truncated_ppm_are_refused, .init = make_tmp)
{
    static const struct { const char *text, *why; } cases[] = {
        {"P3\n1 1\n255\n1 2 3\n", "P6"},
        {"P6\n1 1\n65535\n", "maxval 255"},
        {"P6\n1 1\n15\n", "maxval 255"},
        {"P6\n1 1\nfoo\n", "maxval"},
        {"P6\n1 1 255", "maxval"},
        {"P6\n2 2\n255\nabcdefghijk", "truncated"},
        {"P6\n20000 1\n255\n", "outside 1..16384"},
        {"P6\n1 16385\n255\n", "outside 1..16384"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        write_text(TMP "/bad.ppm", cases[i].text);
        expect_refused(TMP "/bad.ppm", cases[i].why);
    }
}

Test(image, absurd_pfm_size_is_refused_before_allocating, .init = make_tmp)
{
    write_text(TMP "/huge.pfm", "PF\n16385 16385\n-1.0\n");
    expect_refused(TMP "/huge.pfm", "outside 1..16384");
}

Test(image, corrupt_png_is_refused, .init = make_tmp)
{
    write_text(TMP "/junk.png", "this is not a PNG file at all");
    expect_refused(TMP "/junk.png", "cannot decode PNG");
}

/* ---------------------------------------------------------------- limits */

Test(image, init_refuses_sizes_outside_1_to_16384)
{
    image img;
    cr_assert_neq(image_init(&img, 0, 1), 0);
    cr_assert_null(img.rgb);
    cr_assert_neq(image_init(&img, 1, 0), 0);
    cr_assert_neq(image_init(&img, -5, 10), 0);
    cr_assert_neq(image_init(&img, 16385, 1), 0);
    cr_assert_neq(image_init(&img, 1, 16385), 0);
    cr_assert_eq(image_init(&img, 16384, 1), 0);
    cr_assert_eq(img.width, 16384);
    cr_assert_float_eq(img.rgb[3 * 16383 + 2], 0.0f, 0, "a new image is black");
    image_free(&img);
    cr_assert_null(img.rgb);
    image_free(&img); /* twice is harmless */
}

Test(image, writing_an_empty_image_is_an_error, .init = make_tmp)
{
    image empty = {0};
    char err[256] = "";
    cr_assert_neq(image_write(&empty, TMP "/empty.png", err, sizeof err), 0);
    cr_assert_not_null(strstr(err, TMP "/empty.png: "), "%s", err);
}

/* ---------------------------------------------------------------- atomic writes */

Test(image, write_into_missing_directory_fails_cleanly, .init = make_tmp)
{
    image a = pattern(4, 4);
    char err[256] = "";
    cr_assert_neq(image_write(&a, TMP "/no/such/dir/out.png", err, sizeof err), 0);
    cr_assert_not_null(strstr(err, TMP "/no/such/dir/out.png: "), "%s", err);
    image_free(&a);
}

Test(image, failed_rename_leaves_no_temp_file, .init = make_tmp)
{
    /* A directory as target: the temporary file is complete but cannot be
     * renamed over it, so the cleanup after a late failure is exercised. */
    mkdir(TMP "/isdir.ppm", 0777);
    write_text(TMP "/isdir.ppm/keep", "x");
    image a = pattern(4, 4);
    char err[256] = "";
    cr_assert_neq(image_write(&a, TMP "/isdir.ppm", err, sizeof err), 0);
    cr_assert_not_null(strstr(err, TMP "/isdir.ppm: "), "%s", err);
    cr_assert_eq(count_temp_files("isdir.ppm"), 0, "temporary file left behind");
    struct stat st;
    cr_assert_eq(stat(TMP "/isdir.ppm/keep", &st), 0, "the target was touched");
    image_free(&a);
}

Test(image, failed_write_leaves_target_untouched_and_no_temp_file, .init = make_tmp)
{
    const char old[] = "the old file";
    write_text(TMP "/full.pfm", old);
    /* Files may grow to 4 KiB only, and an oversize write fails with EFBIG
     * instead of killing us: a disk that fills up halfway through. */
    signal(SIGXFSZ, SIG_IGN);
    struct rlimit lim = {4096, 4096};
    cr_assert_eq(setrlimit(RLIMIT_FSIZE, &lim), 0);

    image a = pattern(64, 64); /* 48 KiB as PFM */
    char err[256] = "";
    cr_assert_neq(image_write(&a, TMP "/full.pfm", err, sizeof err), 0);
    cr_assert_not_null(strstr(err, TMP "/full.pfm: write failed"), "%s", err);
    cr_assert_eq(count_temp_files("full.pfm"), 0, "temporary file left behind");

    char buf[64] = "";
    FILE *f = fopen(TMP "/full.pfm", "rb");
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    cr_assert_eq(n, strlen(old));
    cr_assert_str_eq(buf, old, "the existing target was changed");
    image_free(&a);
}

Test(image, successful_write_replaces_target_with_usual_permissions, .init = make_tmp)
{
    write_text(TMP "/replace.ppm", "old");
    chmod(TMP "/replace.ppm", 0640);
    image a = pattern(3, 3);
    char err[256];
    cr_assert_eq(image_write(&a, TMP "/replace.ppm", err, sizeof err), 0, "%s", err);
    struct stat st;
    cr_assert_eq(stat(TMP "/replace.ppm", &st), 0);
    cr_assert_eq(st.st_mode & 0777, 0640, "mode of the replaced file not kept: %o", st.st_mode & 0777);
    cr_assert_gt(st.st_size, 3);
    cr_assert_eq(count_temp_files("replace.ppm"), 0);

    /* A new file gets 0666 less the umask, as fopen would give it (mkstemp alone: 0600). */
    umask(022);
    remove(TMP "/fresh.ppm");
    cr_assert_eq(image_write(&a, TMP "/fresh.ppm", err, sizeof err), 0, "%s", err);
    cr_assert_eq(stat(TMP "/fresh.ppm", &st), 0);
    cr_assert_eq(st.st_mode & 0777, 0644, "new file has mode %o", st.st_mode & 0777);
    image_free(&a);
}

Test(image, write_free_writes_or_says_why_and_frees_either_way, .init = make_tmp)
{
    image a = pattern(5, 4), b;
    char err[256];
    cr_assert_eq(image_write_free(&a, TMP "/written.pfm"), 0);
    cr_assert_null(a.rgb, "freed after writing");
    cr_assert_eq(image_read(TMP "/written.pfm", &b, err, sizeof err), 0, "%s", err);
    cr_assert_eq(b.width, 5);
    image_free(&b);
    cr_redirect_stderr();
    image c = pattern(5, 4);
    cr_assert_eq(image_write_free(&c, TMP "/no/such/folder/x.png"), 1);
    cr_assert_null(c.rgb, "freed when the write failed too");
}
