/* Known answers for lens.c: a lens of no aperture is stage 01's pinhole,
 * bit for bit; the rays of one film position leave from all over the lens
 * disc and meet again on the plane of focus; a point off that plane is
 * spread over the circle of confusion, radius aperture · |z − focus| /
 * focus; and the concentric map behind the lens points is uniform over the
 * unit disc, maps concentric squares to concentric circles and keeps
 * neighbouring strata neighbours. */
#include <criterion/criterion.h>
#include <criterion/logging.h>
#include <math.h>
#include <stdbool.h>
#include <string.h>

#include "11_distributed/lens.h"
#include "rng.h"

#define EPS 1e-12
#define SEED 20250611u

#define XRES 64
#define YRES 48
#define APERTURE 0.3
#define FOCUS 7.0 /* |at − from| is sqrt(74) ≈ 8.6: a focus of its own */

/* A view looking down −z, tilted, so no axis of the camera is a world axis. */
static view test_view(void)
{
    view v = {.from = {1, 2, 3}, .at = {0, -1, -5}, .up = {0.2, 1, 0}, .angle_deg = 40, .xres = XRES, .yres = YRES};
    return v;
}

static lens make_lens(double aperture, double focus)
{
    view v = test_view();
    lens l;
    cr_assert(lens_from_view(&v, XRES, YRES, aperture, focus, &l), "a sound view was refused");
    return l;
}

/* The unit view direction, from the view itself. */
static vec3 forward(void)
{
    view v = test_view();
    return v3_normalize(v3_sub(v.at, v.from));
}

/* Where ray r meets the plane at distance z along the unit view direction f
 * from the pinhole o. */
static vec3 at_depth(ray r, vec3 o, vec3 f, double z)
{
    double t = (z - v3_dot(v3_sub(r.o, o), f)) / v3_dot(r.d, f);
    return ray_at(r, t);
}

static const double FILM[][2] = {{32, 24}, {0.5, 0.5}, {63.5, 47.5}, {10.25, 40.75}, {50, 3}};
#define NFILM 5

/* ---------------------------------------------------------------- the pinhole */

Test(lens, no_aperture_is_the_pinhole_bit_for_bit)
{
    lens l = make_lens(0, 0);
    for (int i = 0; i < NFILM; i++)
        for (double u = 0; u < 1; u += 0.125)
            for (double v = 0; v < 1; v += 0.2) {
                ray a = lens_ray(&l, FILM[i][0], FILM[i][1], u, v), b = camera_ray(&l.cam, FILM[i][0], FILM[i][1]);
                cr_assert(memcmp(&a.o, &b.o, sizeof a.o) == 0 && memcmp(&a.d, &b.d, sizeof a.d) == 0 &&
                              a.time == b.time,
                          "film (%g, %g), lens (%g, %g): not camera_ray's ray", FILM[i][0], FILM[i][1], u, v);
            }
}

Test(lens, focus_zero_means_the_distance_to_at)
{
    view v = test_view();
    lens l = make_lens(APERTURE, 0);
    cr_assert_float_eq(l.focus, v3_length(v3_sub(v.at, v.from)), EPS);
    cr_assert_float_eq(make_lens(APERTURE, FOCUS).focus, FOCUS, 0);
}

/* ---------------------------------------------------------------- the plane of focus */

Test(lens, rays_of_one_film_position_meet_on_the_plane_of_focus)
{
    lens l = make_lens(APERTURE, FOCUS);
    vec3 f = forward(), o = test_view().from;
    for (int i = 0; i < NFILM; i++) {
        ray pinhole = camera_ray(&l.cam, FILM[i][0], FILM[i][1]);
        vec3 want = at_depth(pinhole, o, f, FOCUS);
        double spread = 0; /* how far apart they leave */
        for (int a = 0; a < 16; a++)
            for (int b = 0; b < 16; b++) {
                ray r = lens_ray(&l, FILM[i][0], FILM[i][1], (a + 0.5) / 16, (b + 0.5) / 16);
                cr_assert(fabs(v3_length(r.d) - 1) < EPS, "not a unit direction");
                vec3 got = at_depth(r, o, f, FOCUS);
                cr_assert(v3_length(v3_sub(got, want)) <= 1e-9 * v3_length(v3_sub(want, o)),
                          "film (%g, %g), lens cell (%d, %d): meets the plane of focus %.3g away from the "
                          "pinhole ray",
                          FILM[i][0], FILM[i][1], a, b, v3_length(v3_sub(got, want)));
                spread = fmax(spread, v3_length(v3_sub(r.o, o)));
            }
        cr_assert(spread > 0.9 * APERTURE, "the rays all leave near the pinhole (%g)", spread);
    }
}

/* ---------------------------------------------------------------- the lens disc */

/* The lens points of a 64 × 64 grid of (u, v): the cells' corners i / 64
 * (u = 0 is on the rim of the disc), or their centres (i + ½) / 64 (whose
 * outermost ring is at 63/64 of the rim, and whose mean r² is within 0.05 %
 * of the disc's). */
#define GRID 64
static double grid_at(int i, bool centres) { return (i + (centres ? 0.5 : 0)) / GRID; }

Test(lens, origins_fill_the_lens_disc_uniformly)
{
    /* The origins lie in the camera's x–y plane through o, within the
     * aperture, reach its rim, and have the mean squared radius of a uniform
     * disc, aperture² / 2 (a square lens would reach √2 aperture and have
     * 2/3 aperture²). */
    lens l = make_lens(APERTURE, FOCUS);
    vec3 f = forward(), o = test_view().from;
    double max_r = 0, sum_r2 = 0;
    for (int pass = 0; pass < 2; pass++)
        for (int a = 0; a < GRID; a++)
            for (int b = 0; b < GRID; b++) {
                ray r = lens_ray(&l, 20.5, 30.5, grid_at(a, pass), grid_at(b, pass));
                vec3 offset = v3_sub(r.o, o);
                cr_assert(fabs(v3_dot(offset, f)) < EPS, "an origin off the lens plane by %g", v3_dot(offset, f));
                max_r = fmax(max_r, v3_length(offset));
                if (pass == 1)
                    sum_r2 += v3_length2(offset);
            }
    double mean_r2 = sum_r2 / (GRID * GRID), want = APERTURE * APERTURE / 2;
    cr_log_info("lens: origins: max radius %.6f (aperture %g), mean r² %.6f (expected %.6f)", max_r, APERTURE,
                mean_r2, want);
    cr_assert(max_r <= APERTURE * (1 + 1e-12), "an origin %.17g from o, outside the aperture", max_r);
    cr_assert(max_r >= 0.99 * APERTURE, "the origins reach only %g of the aperture", max_r / APERTURE);
    cr_assert(fabs(mean_r2 - want) < 0.01 * want, "mean squared radius %.6g, expected %.6g", mean_r2, want);
}

Test(lens, a_point_off_the_focal_plane_spreads_over_the_circle_of_confusion)
{
    /* A lens ray from o + ρ (on the disc) to the point F where the pinhole
     * ray meets the plane of focus is, at depth z, (1 − z / focus) ρ away from
     * the pinhole ray's point: the circle of confusion has the radius
     * aperture · |z − focus| / focus, before the plane and beyond it.  For the
     * centre of the film, and one off it. */
    lens l = make_lens(APERTURE, FOCUS);
    vec3 f = forward(), o = test_view().from;
    const double depths[] = {1, 3, 10, 30};
    const double film[2][2] = {{XRES / 2.0, YRES / 2.0}, {5.5, 40.5}};
    for (int i = 0; i < 2; i++) {
        ray pinhole = camera_ray(&l.cam, film[i][0], film[i][1]);
        for (int k = 0; k < 4; k++) {
            double z = depths[k], want = APERTURE * fabs(z - FOCUS) / FOCUS, max_r = 0;
            vec3 centre = at_depth(pinhole, o, f, z);
            for (int a = 0; a < GRID; a++)
                for (int b = 0; b < GRID; b++) {
                    ray r = lens_ray(&l, film[i][0], film[i][1], grid_at(a, false), grid_at(b, false));
                    max_r = fmax(max_r, v3_length(v3_sub(at_depth(r, o, f, z), centre)));
                }
            cr_log_info("lens: film (%g, %g), depth %g: circle of confusion %.6f, expected %.6f", film[i][0],
                        film[i][1], z, max_r, want);
            cr_assert(max_r <= want * (1 + 1e-9), "depth %g: spread to %.9g, beyond the circle of radius %.9g", z,
                      max_r, want);
            cr_assert(max_r >= 0.99 * want, "depth %g: spread only to %.9g of the circle of radius %.9g", z,
                      max_r / want, want);
        }
    }
}

/* ---------------------------------------------------------------- lens_disc */

Test(lens, disc_centre_of_the_square_is_the_centre)
{
    double dx = 1, dy = 1;
    lens_disc(0.5, 0.5, &dx, &dy);
    cr_assert(dx == 0 && dy == 0, "(0.5, 0.5) ↦ (%g, %g)", dx, dy);
}

Test(lens, disc_maps_concentric_squares_to_concentric_circles)
{
    /* Shirley & Chiu's map: the square of half-side s about (0.5, 0.5), in
     * [−1, 1]² coordinates, goes to the circle of radius s, and its sides'
     * midpoints to the points of the axes. */
    for (double s = 0.125; s < 1; s += 0.125) {
        for (int k = 0; k < 64; k++) {
            double t = -1 + 2 * (k + 0.5) / 64; /* along a side */
            double side[4][2] = {{s, s * t}, {-s, s * t}, {s * t, s}, {s * t, -s}};
            for (int e = 0; e < 4; e++) {
                double dx, dy;
                lens_disc((side[e][0] + 1) / 2, (side[e][1] + 1) / 2, &dx, &dy);
                cr_assert(fabs(hypot(dx, dy) - s) < EPS, "square of half-side %g: a point at radius %.17g", s,
                          hypot(dx, dy));
            }
        }
        double dx, dy;
        lens_disc(0.5 + s / 2, 0.5, &dx, &dy);
        cr_assert(fabs(dx - s) < EPS && fabs(dy) < EPS, "(%g, 0) ↦ (%g, %g)", s, dx, dy);
        lens_disc(0.5, 0.5 + s / 2, &dx, &dy);
        cr_assert(fabs(dx) < EPS && fabs(dy - s) < EPS, "(0, %g) ↦ (%g, %g)", s, dx, dy);
        lens_disc(0.5 - s / 2, 0.5, &dx, &dy);
        cr_assert(fabs(dx + s) < EPS && fabs(dy) < EPS, "(−%g, 0) ↦ (%g, %g)", s, dx, dy);
        lens_disc(0.5, 0.5 - s / 2, &dx, &dy);
        cr_assert(fabs(dx) < EPS && fabs(dy + s) < EPS, "(0, −%g) ↦ (%g, %g)", s, dx, dy);
    }
}

Test(lens, disc_is_uniform_over_the_unit_disc)
{
    /* Random (u, v): every point inside the unit disc; the four quadrants
     * and 4 rings × 8 sectors of equal area get equal shares (a χ² test,
     * 31 degrees of freedom, 61.1 its 0.1 % point), and r² averages 1/2
     * (its variance is 1/12), each within three standard errors. */
    const int n = 400000, rings = 4, sectors = 8;
    int quadrant[4] = {0}, cell[4][8] = {{0}};
    double sum_r2 = 0;
    rng r;
    rng_seed(&r, SEED, 5);
    for (int i = 0; i < n; i++) {
        double dx, dy;
        lens_disc(rng_uniform(&r), rng_uniform(&r), &dx, &dy);
        double r2 = dx * dx + dy * dy;
        cr_assert(r2 <= 1 + 1e-15, "(%g, %g) outside the unit disc", dx, dy);
        sum_r2 += r2;
        quadrant[(dx < 0) + 2 * (dy < 0)]++;
        double phi = atan2(dy, dx) + RT_PI;
        int ring = (int)(r2 * rings), sector = (int)(phi / (2 * RT_PI) * sectors);
        cell[ring < rings ? ring : rings - 1][sector < sectors ? sector : sectors - 1]++;
    }
    double se_q = sqrt(0.25 * 0.75 / n);
    for (int q = 0; q < 4; q++)
        cr_assert(fabs((double)quadrant[q] / n - 0.25) < 3 * se_q, "quadrant %d holds %.5f of the points", q,
                  (double)quadrant[q] / n);
    double chi2 = 0, expect = (double)n / (rings * sectors);
    for (int a = 0; a < rings; a++)
        for (int b = 0; b < sectors; b++)
            chi2 += (cell[a][b] - expect) * (cell[a][b] - expect) / expect;
    double mean_r2 = sum_r2 / n, se = sqrt(1.0 / 12 / n);
    cr_log_info("lens: disc: chi² %.1f over 32 equal-area cells, mean r² %.5f ± %.2g", chi2, mean_r2, se);
    cr_assert(chi2 < 61.1, "equal areas get unequal shares: chi² = %.1f", chi2);
    cr_assert(fabs(mean_r2 - 0.5) < 3 * se, "mean r² %.6f, expected 0.5 ± 3 × %.2g", mean_r2, se);
}

Test(lens, disc_keeps_neighbouring_strata_neighbours)
{
    /* The map is continuous, its stretch at most about 2.5 (2 along r, π/2
     * along the arc, per unit of u or v): the centres of neighbouring cells
     * of a 64 × 64 grid land at most 4/64 apart, across the diagonals too. */
    const int n = 64;
    double worst = 0;
    for (int a = 0; a < n; a++)
        for (int b = 0; b < n; b++) {
            double x0, y0, x1, y1, x2, y2;
            lens_disc((a + 0.5) / n, (b + 0.5) / n, &x0, &y0);
            if (a + 1 < n) {
                lens_disc((a + 1.5) / n, (b + 0.5) / n, &x1, &y1);
                worst = fmax(worst, hypot(x1 - x0, y1 - y0));
            }
            if (b + 1 < n) {
                lens_disc((a + 0.5) / n, (b + 1.5) / n, &x2, &y2);
                worst = fmax(worst, hypot(x2 - x0, y2 - y0));
            }
        }
    cr_log_info("lens: disc: neighbouring cells at most %.4f apart", worst);
    cr_assert(worst <= 4.0 / n, "neighbouring cells land %.4f apart", worst);
}
