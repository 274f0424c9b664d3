/* imgcmp_test.c · the comparison the grader and imgdiff rely on */
#include <criterion/criterion.h>

#include "imgcmp.h"

/* A grey image; every channel the 8-bit sRGB value `byte`. */
static image grey(int w, int h, unsigned char byte)
{
    image img;
    cr_assert_eq(image_init(&img, w, h), 0);
    float v = image_from_srgb8(byte);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            image_set(&img, x, y, v3(v, v, v));
    return img;
}

/* Moves one channel of pixel (x, y) to the 8-bit value `byte`. */
static void set_channel(image *img, int x, int y, int c, unsigned char byte)
{
    img->rgb[3 * (y * img->width + x) + c] = image_from_srgb8(byte);
}

Test(imgcmp, identical_images_pass)
{
    image a = grey(8, 6, 100), b = grey(8, 6, 100);
    imgcmp_result r;
    cr_assert(imgcmp_compare(&a, &b, 0, 0, &r));
    cr_assert_not(r.size_mismatch);
    cr_assert_eq(r.differing, 0);
    cr_assert_eq(r.total, 48);
    cr_assert_eq(r.max_diff, 0);
    cr_assert_float_eq(r.rmse, 0, 0);
    image_free(&a);
    image_free(&b);
}

Test(imgcmp, one_pixel_over_tol_is_found_where_it_is)
{
    image a = grey(8, 6, 100), ref = grey(8, 6, 100);
    set_channel(&a, 5, 3, 2, 137); /* blue channel 37 steps up */
    imgcmp_result r;
    cr_assert_not(imgcmp_compare(&a, &ref, 2, 0, &r));
    cr_assert_eq(r.differing, 1);
    cr_assert_eq(r.max_diff, 37);
    cr_assert_eq(r.worst_x, 5);
    cr_assert_eq(r.worst_y, 3);
    cr_assert_float_eq(r.frac_differing, 1.0 / 48, 1e-15);
    cr_assert_float_eq(r.rmse, sqrt(37.0 * 37 / (3 * 48)), 1e-12);
    image_free(&a);
    image_free(&ref);
}

Test(imgcmp, worst_is_the_first_in_scan_order_and_either_direction_counts)
{
    image a = grey(4, 4, 100), ref = grey(4, 4, 100);
    set_channel(&a, 3, 1, 0, 80); /* 20 down, found first */
    set_channel(&a, 0, 2, 1, 120); /* 20 up, later */
    imgcmp_result r;
    cr_assert_not(imgcmp_compare(&a, &ref, 2, 0, &r));
    cr_assert_eq(r.differing, 2);
    cr_assert_eq(r.max_diff, 20);
    cr_assert_eq(r.worst_x, 3);
    cr_assert_eq(r.worst_y, 1);
    image_free(&a);
    image_free(&ref);
}

Test(imgcmp, changes_within_tol_pass)
{
    image a = grey(8, 6, 100), ref = grey(8, 6, 100);
    set_channel(&a, 0, 0, 0, 102);
    set_channel(&a, 7, 5, 1, 98);
    imgcmp_result r;
    cr_assert(imgcmp_compare(&a, &ref, 2, 0, &r));
    cr_assert_eq(r.differing, 0);
    cr_assert_eq(r.max_diff, 2, "the metrics still see the change");
    cr_assert_not(imgcmp_compare(&a, &ref, 1, 0, &r), "one step less tolerance fails");
    cr_assert_eq(r.differing, 2);
    image_free(&a);
    image_free(&ref);
}

Test(imgcmp, size_mismatch_fails)
{
    image a = grey(8, 6, 100), ref = grey(6, 8, 100);
    imgcmp_result r;
    cr_assert_not(imgcmp_compare(&a, &ref, 255, 1.0, &r));
    cr_assert(r.size_mismatch);
    image heat = {0};
    cr_assert_neq(imgcmp_heatmap(&a, &ref, &heat), 0);
    cr_assert_null(heat.rgb);
    image_free(&a);
    image_free(&ref);
}

Test(imgcmp, max_frac_boundary_passes_and_just_below_fails)
{
    image a = grey(10, 10, 50), ref = grey(10, 10, 50);
    set_channel(&a, 4, 4, 0, 200); /* 1 of 100 pixels */
    imgcmp_result r;
    cr_assert(imgcmp_compare(&a, &ref, 2, 0.01, &r), "exactly max_frac passes");
    cr_assert_not(imgcmp_compare(&a, &ref, 2, 0.0099, &r));
    cr_assert_not(imgcmp_compare(&a, &ref, 2, 0, &r));
    set_channel(&a, 5, 5, 0, 200);
    set_channel(&a, 6, 6, 0, 200); /* 3 of 100: 0.03 is not exact in binary either */
    cr_assert(imgcmp_compare(&a, &ref, 2, 0.03, &r));
    cr_assert_not(imgcmp_compare(&a, &ref, 2, 0.0299999, &r));
    image_free(&a);
    image_free(&ref);
}

Test(imgcmp, nan_counts_as_black_not_as_a_crash)
{
    image a = grey(2, 2, 0), ref = grey(2, 2, 0);
    a.rgb[0] = NAN;
    imgcmp_result r;
    cr_assert(imgcmp_compare(&a, &ref, 0, 0, &r));
    image_free(&a);
    image_free(&ref);
}

/* The heat map's 8-bit colour at (x, y). */
static void heat_at(const image *heat, int x, int y, int rgb[3])
{
    vec3 c = image_get(heat, x, y);
    rgb[0] = image_to_srgb8((float)c.x);
    rgb[1] = image_to_srgb8((float)c.y);
    rgb[2] = image_to_srgb8((float)c.z);
}

Test(imgcmp, heatmap_is_black_blue_then_red)
{
    image a = grey(4, 1, 100), ref = grey(4, 1, 100), heat;
    set_channel(&a, 1, 0, 0, 101); /* one step: blue */
    set_channel(&a, 2, 0, 1, 164); /* 64 steps: red */
    set_channel(&a, 3, 0, 2, 0);   /* 100 steps: still red */
    cr_assert_eq(imgcmp_heatmap(&a, &ref, &heat), 0);
    cr_assert_eq(heat.width, 4);
    int c[3];
    heat_at(&heat, 0, 0, c);
    cr_assert(c[0] == 0 && c[1] == 0 && c[2] == 0, "equal is black, got %d %d %d", c[0], c[1], c[2]);
    heat_at(&heat, 1, 0, c);
    cr_assert(c[0] == 0 && c[1] == 0 && c[2] == 255, "1 step is blue, got %d %d %d", c[0], c[1], c[2]);
    heat_at(&heat, 2, 0, c);
    cr_assert(c[0] == 255 && c[1] == 0 && c[2] == 0, "64 steps is red, got %d %d %d", c[0], c[1], c[2]);
    heat_at(&heat, 3, 0, c);
    cr_assert(c[0] == 255 && c[1] == 0 && c[2] == 0, "100 steps is red, got %d %d %d", c[0], c[1], c[2]);
    image_free(&a);
    image_free(&ref);
    image_free(&heat);
}

Test(imgcmp, heatmap_ramp_passes_cyan_green_yellow_in_order)
{
    /* Stops at 1 + 63 k / 4 steps: ~16.75 cyan, 32.5 green, ~48.25 yellow. */
    image a = grey(3, 1, 0), ref = grey(3, 1, 0), heat;
    set_channel(&a, 0, 0, 0, 17);
    set_channel(&a, 1, 0, 0, 33);
    set_channel(&a, 2, 0, 0, 48);
    cr_assert_eq(imgcmp_heatmap(&a, &ref, &heat), 0);
    int c[3];
    heat_at(&heat, 0, 0, c);
    cr_assert(c[0] < 10 && c[1] > 240 && c[2] > 240, "cyan, got %d %d %d", c[0], c[1], c[2]);
    heat_at(&heat, 1, 0, c);
    cr_assert(c[0] < 10 && c[1] > 240 && c[2] < 10, "green, got %d %d %d", c[0], c[1], c[2]);
    heat_at(&heat, 2, 0, c);
    cr_assert(c[0] > 240 && c[1] > 240 && c[2] < 10, "yellow, got %d %d %d", c[0], c[1], c[2]);
    image_free(&a);
    image_free(&ref);
    image_free(&heat);
}
