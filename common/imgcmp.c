/* imgcmp.c · comparing a render with its reference, and picturing the difference
 *
 * Both images are compared as a viewer sees them, in 8-bit sRGB steps, so a
 * tolerance of 2 means "two steps of the PNG", whatever the linear values.
 * The heat map shows the largest channel difference per pixel on a ramp that
 * starts at blue for one step (clearly not black) and saturates at red.
 */
#include "imgcmp.h"

#include <math.h>

static bool same_size(const image *a, const image *b)
{
    return a->width == b->width && a->height == b->height;
}

/* The largest channel difference of pixel i, in 8-bit steps; adds the
 * squared channel differences to *sum2. */
static int pixel_diff(const image *a, const image *ref, size_t i, double *sum2)
{
    int worst = 0;
    for (int c = 0; c < 3; c++) {
        int d = image_to_srgb8(a->rgb[3 * i + c]) - image_to_srgb8(ref->rgb[3 * i + c]);
        if (d < 0)
            d = -d;
        *sum2 += (double)d * d;
        if (d > worst)
            worst = d;
    }
    return worst;
}

int imgcmp_compare(const image *a, const image *ref, int tol, double max_frac, imgcmp_result *out)
{
    *out = (imgcmp_result){0};
    if (!same_size(a, ref)) {
        out->size_mismatch = true;
        return 0;
    }
    double sum2 = 0;
    for (int y = 0; y < a->height; y++)
        for (int x = 0; x < a->width; x++) {
            int d = pixel_diff(a, ref, (size_t)y * a->width + x, &sum2);
            /* Strictly greater keeps the first worst pixel in scan order. */
            if (d > out->max_diff) {
                out->max_diff = d;
                out->worst_x = x;
                out->worst_y = y;
            }
            if (d > tol)
                out->differing++;
        }
    out->total = (long)a->width * a->height;
    out->frac_differing = out->total ? (double)out->differing / out->total : 0;
    out->rmse = out->total ? sqrt(sum2 / (3.0 * out->total)) : 0;
    /* A division is correctly rounded, so 1/100 equals the literal 0.01: the
     * boundary case (exactly max_frac) passes as documented. */
    return out->frac_differing <= max_frac;
}

/* ---------------------------------------------------------------- heat map */

/* Colour stops in sRGB bytes, interpolated in sRGB so equal steps of error
 * look like roughly equal steps of colour. */
static const unsigned char RAMP[][3] = {
    {0, 0, 255},   /* blue: one step */
    {0, 255, 255}, /* cyan */
    {0, 255, 0},   /* green */
    {255, 255, 0}, /* yellow */
    {255, 0, 0},   /* red: HEAT_RED_STEPS and beyond */
};
#define RAMP_STOPS (int)(sizeof RAMP / sizeof RAMP[0])
#define HEAT_RED_STEPS 64

/* The linear colour for a difference of d 8-bit steps. */
static vec3 heat_colour(int d)
{
    if (d <= 0)
        return v3(0, 0, 0);
    if (d > HEAT_RED_STEPS)
        d = HEAT_RED_STEPS;
    /* d = 1 sits on the first stop, d = HEAT_RED_STEPS on the last. */
    double t = (double)(d - 1) / (HEAT_RED_STEPS - 1) * (RAMP_STOPS - 1);
    int k = (int)t;
    if (k >= RAMP_STOPS - 1)
        k = RAMP_STOPS - 2;
    double f = t - k;
    float rgb[3];
    for (int c = 0; c < 3; c++) {
        double s = RAMP[k][c] + f * (RAMP[k + 1][c] - RAMP[k][c]);
        rgb[c] = image_from_srgb8((unsigned char)(s + 0.5));
    }
    return v3(rgb[0], rgb[1], rgb[2]);
}

int imgcmp_heatmap(const image *a, const image *ref, image *out)
{
    if (!same_size(a, ref) || image_init(out, a->width, a->height) != 0)
        return -1;
    double unused = 0;
    for (int y = 0; y < a->height; y++)
        for (int x = 0; x < a->width; x++)
            image_set(out, x, y, heat_colour(pixel_diff(a, ref, (size_t)y * a->width + x, &unused)));
    return 0;
}
