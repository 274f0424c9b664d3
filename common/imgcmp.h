/* imgcmp.h · comparing images: the metrics shared by tests, tools and the grader
 *
 * Deterministic comparison works on what a viewer sees: both images are tone
 * mapped to 8-bit sRGB (image_to_srgb8) and compared channel by channel.  A
 * pixel "differs" when any of its channels differs by more than `tol`
 * (in 8-bit steps).  A comparison passes when the fraction of differing
 * pixels is at most `max_frac`.
 *
 *   imgcmp_compare(a, ref, tol, max_frac, out)
 *        fills `out`; returns 1 when the images pass, 0 when they do not
 *        (sizes differing count as failing, with out->size_mismatch set).
 *   imgcmp_heatmap(a, ref, out)
 *        allocates `out` (same size) showing per-pixel error: black where
 *        equal, through blue, green, yellow to red at 64 or more 8-bit steps
 *        (the largest channel difference).  Returns 0 on success.
 */
#ifndef RT_IMGCMP_H
#define RT_IMGCMP_H

#include <stdbool.h>

#include "image.h"

typedef struct {
    bool size_mismatch;
    int max_diff;          /* largest channel difference, 8-bit steps */
    int worst_x, worst_y;  /* where it is (first such pixel in scan order) */
    long differing;        /* pixels with a channel difference > tol */
    long total;            /* width × height */
    double frac_differing; /* differing / total */
    double rmse;           /* root mean square channel difference, 8-bit steps */
} imgcmp_result;

int imgcmp_compare(const image *a, const image *ref, int tol, double max_frac, imgcmp_result *out);
int imgcmp_heatmap(const image *a, const image *ref, image *out);

#endif
