/* Known answers for camera.c: o, f, x, y and eye rays for two views worked
 * out by hand. */
#include <criterion/criterion.h>
#include <math.h>
#include <string.h>

#include "01_ray_casting/camera.h"
#include "testing.h"

#define EPS 1e-12

static view make_view(vec3 from, vec3 at, vec3 up, double angle_deg, int xres, int yres)
{
    view v = {.from = from, .at = at, .up = up, .angle_deg = angle_deg, .hither = 0.5, .xres = xres, .yres = yres};
    return v;
}

/* View A: from (0,0,0) at (0,0,−1), up (0,1,0), 90°, 4 × 2 pixels.
 *   f = (0,0,−1); f × up = (1,0,0); |x| = tan 45° = 1, so x = (1,0,0);
 *   |y| = 1 · 2/4 = 0.5 and f × x = (0,−1,0), so y = (0,−0.5,0). */
Test(camera, axis_aligned_view_vectors)
{
    view v = make_view(v3(0, 0, 0), v3(0, 0, -1), v3(0, 1, 0), 90, 4, 2);
    camera c;
    cr_assert(camera_from_view(&v, 4, 2, &c));
    assert_vec3_eq(c.o, v3(0, 0, 0));
    assert_vec3_eq(c.f, v3(0, 0, -1));
    assert_vec3_eq(c.x, v3(1, 0, 0));
    assert_vec3_eq(c.y, v3(0, -0.5, 0));
    cr_assert_eq(c.xres, 4);
    cr_assert_eq(c.yres, 2);
    cr_assert_float_eq(c.hither, 0.5, EPS);
}

Test(camera, axis_aligned_view_rays)
{
    view v = make_view(v3(0, 0, 0), v3(0, 0, -1), v3(0, 1, 0), 90, 4, 2);
    camera c;
    cr_assert(camera_from_view(&v, 4, 2, &c));

    /* Centre of the image (px, py) = (2, 1): s = (0, 0), d = f. */
    ray r = camera_ray(&c, 2, 1);
    assert_vec3_eq(r.o, v3(0, 0, 0));
    assert_vec3_eq(r.d, v3(0, 0, -1));

    /* Centre of the top-left pixel, (0.5, 0.5): sx = 2(0.5/4 − ½) = −0.75,
     * sy = 2(0.5/2 − ½) = −0.5, d = f − 0.75 x − 0.5 y = (−0.75, 0.25, −1),
     * |d| = √1.625. */
    double n = sqrt(1.625);
    assert_vec3_eq(camera_ray(&c, 0.5, 0.5).d, v3(-0.75 / n, 0.25 / n, -1 / n));
    /* Bottom-right pixel, (3.5, 1.5): the mirror image (0.75, −0.25, −1). */
    assert_vec3_eq(camera_ray(&c, 3.5, 1.5).d, v3(0.75 / n, -0.25 / n, -1 / n));
    /* The film's top-left corner (0, 0): d = f − x − y = (−1, 0.5, −1), |d| = 1.5. */
    assert_vec3_eq(camera_ray(&c, 0, 0).d, v3(-1 / 1.5, 0.5 / 1.5, -1 / 1.5));
}

/* View B: from (1,1,1) at (2,1,0), up (0,2,1) (neither unit nor
 * perpendicular to the view), 60°, 4 × 2 pixels.
 *   f = (1,0,−1)/√2.
 *   f × up = (1/√2)(0·1 − (−1)·2, (−1)·0 − 1·1, 1·2 − 0·0) = (2,−1,2)/√2,
 *   unit (2,−1,2)/3; |x| = tan 30° = 1/√3, so x = (2,−1,2)/(3√3).
 *   f × x ∝ (1,0,−1) × (2,−1,2) = (−1,−4,−1), unit (−1,−4,−1)/(3√2);
 *   |y| = (1/√3)(2/4) = 1/(2√3), so y = (−1,−4,−1)/(6√6). */
Test(camera, oblique_view_vectors_and_rays)
{
    view v = make_view(v3(1, 1, 1), v3(2, 1, 0), v3(0, 2, 1), 60, 4, 2);
    camera c;
    cr_assert(camera_from_view(&v, 4, 2, &c));
    double s2 = sqrt(2.0), s3 = sqrt(3.0), s6 = sqrt(6.0);
    vec3 f = v3(1 / s2, 0, -1 / s2);
    vec3 x = v3(2 / (3 * s3), -1 / (3 * s3), 2 / (3 * s3));
    vec3 y = v3(-1 / (6 * s6), -4 / (6 * s6), -1 / (6 * s6));
    assert_vec3_eq(c.o, v3(1, 1, 1));
    assert_vec3_eq(c.f, f);
    assert_vec3_eq(c.x, x);
    assert_vec3_eq(c.y, y);

    /* The image centre looks at `at`. */
    assert_vec3_eq(camera_ray(&c, 2, 1).d, f);

    /* Top-left pixel centre: d = f − 0.75 x − 0.5 y
     *   = (1/√2 − 1/(2√3) + 1/(12√6),  1/(4√3) + 1/(3√6),  −1/√2 − 1/(2√3) + 1/(12√6)). */
    vec3 d = v3(1 / s2 - 1 / (2 * s3) + 1 / (12 * s6), 1 / (4 * s3) + 1 / (3 * s6),
                -1 / s2 - 1 / (2 * s3) + 1 / (12 * s6));
    assert_vec3_eq(camera_ray(&c, 0.5, 0.5).d, v3_scale(d, 1 / v3_length(d)));
    /* Bottom-right pixel centre: d = f + 0.75 x + 0.5 y. */
    d = v3(1 / s2 + 1 / (2 * s3) - 1 / (12 * s6), -1 / (4 * s3) - 1 / (3 * s6),
           -1 / s2 + 1 / (2 * s3) - 1 / (12 * s6));
    assert_vec3_eq(camera_ray(&c, 3.5, 1.5).d, v3_scale(d, 1 / v3_length(d)));
}

Test(camera, rows_count_down_columns_right)
{
    /* In view B the up vector has a positive y: the top row's rays point
     * higher than the bottom row's, the left column's further left. */
    view v = make_view(v3(1, 1, 1), v3(2, 1, 0), v3(0, 2, 1), 60, 4, 2);
    camera c;
    cr_assert(camera_from_view(&v, 4, 2, &c));
    cr_assert_gt(v3_dot(camera_ray(&c, 2, 0.5).d, v.up), v3_dot(camera_ray(&c, 2, 1.5).d, v.up));
    cr_assert_gt(v3_dot(camera_ray(&c, 3.5, 1).d, c.x), v3_dot(camera_ray(&c, 0.5, 1).d, c.x));
}

Test(camera, degenerate_views_are_refused)
{
    camera c, untouched;
    memset(&c, 0x5a, sizeof c);
    untouched = c;
    view v = make_view(v3(1, 1, 1), v3(1, 1, 1), v3(0, 1, 0), 60, 4, 2);
    cr_assert_not(camera_from_view(&v, 4, 2, &c), "from == at");
    v = make_view(v3(0, 0, 0), v3(0, 3, 0), v3(0, 2, 0), 60, 4, 2);
    cr_assert_not(camera_from_view(&v, 4, 2, &c), "up parallel to the view direction");
    v = make_view(v3(0, 0, 0), v3(0, 0, -1), v3(0, 1, 0), 0, 4, 2);
    cr_assert_not(camera_from_view(&v, 4, 2, &c), "angle 0");
    v = make_view(v3(0, 0, 0), v3(0, 0, -1), v3(0, 1, 0), 180, 4, 2);
    cr_assert_not(camera_from_view(&v, 4, 2, &c), "angle 180");
    v = make_view(v3(0, 0, 0), v3(0, 0, -1), v3(0, 1, 0), 90, 4, 2);
    cr_assert_not(camera_from_view(&v, 0, 2, &c), "no columns");
    cr_assert_not(camera_from_view(&v, 4, -1, &c), "negative rows");
    cr_assert(memcmp(&c, &untouched, sizeof c) == 0, "a refused view writes nothing");
}
