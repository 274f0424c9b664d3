/* imgcmp.h · comparing images: the metrics shared by tests, tools and the grader
 *
 * Deterministic stages: imgcmp_compare, imgcmp_heatmap.  Noisy stages:
 * imgcmp_ztest, imgcmp_zmap (below).
 *
 * Deterministic comparison works on what a viewer sees: both images are tone
 * mapped to 8-bit sRGB (image_to_srgb8) and compared channel by channel.  A
 * pixel "differs" when any of its channels differs by more than `tol`
 * (in 8-bit steps), and is "far off" when one differs by more than
 * `far_tol`.  A comparison passes when both rules hold:
 *   (1) at most `max_frac` of the pixels differ: forgives the last-bit
 *       rounding of another compiler or an equivalent formula, which moves
 *       many pixels by a step or two;
 *   (2) at most max(far_min, max_far_frac x pixels) pixels are far off: an
 *       error confined to a small area (acne inside a tube, a wrong term
 *       along a shading boundary: a few dozen pixels off by a hundred steps)
 *       stays under rule (1) by design, and fails here.  A correct render
 *       built another way has no far-off pixel in any grading scene
 *       (measured: gcc -O2 against clang -O0); far_min forgives a pixel or
 *       two whose eye ray grazes a silhouette so closely that rounding
 *       decides hit or miss.
 *
 *   imgcmp_rules_default(tol, max_frac)
 *        rule (1) as given, rule (2) with far_tol 32, max_far_frac 0.0005,
 *        far_min 2 (8 pixels of a 128 x 128 image).
 *   imgcmp_compare(a, ref, rules, out)
 *        fills `out`; returns 1 when the images pass, 0 when they do not
 *        (sizes differing count as failing, with out->size_mismatch set).
 *   imgcmp_heatmap(a, ref, out)
 *        allocates `out` (same size) showing per-pixel error: black where
 *        equal, through blue, green, yellow to red at 64 or more 8-bit steps
 *        (the largest channel difference).  Returns 0 on success.
 *
 * Statistical comparison (noisy, Monte Carlo stages) asks of every channel
 * of every pixel whether the test render and the reference could converge
 * to the same value, given how noisy each is: the render tests of Mitsuba 3
 * (src/render/tests/test_renders.py), with the test's own variance handled
 * by Welch's t-test as in Jung, Hanika, Dachsbacher, "Detecting Bias in
 * Monte Carlo Renderers using Welch's t-test", JCGT 9(2), 2020.
 *
 * An estimate is a mean image, the per-pixel sample variance of the samples
 * that made it (unbiased, divided by n - 1: render() writes it when
 * render_job.want_variance is set), and n, the samples per pixel.  Both
 * variance images hold the variance of one sample, not of the mean.  Read
 * and write them as .pfm: 8-bit files round the mean far beyond its noise.
 * For one channel, with d = mean_test - mean_ref:
 *
 *   (a) test variance given:  t = d / sqrt(var_test / n + var_ref / N),
 *       Welch-Satterthwaite degrees of freedom
 *       nu = (var_test/n + var_ref/N)^2 / ((var_test/n)^2/(n-1) + (var_ref/N)^2/(N-1))
 *   (b) test variance absent: the student runs the reference's estimator
 *       at another count, so var_test ~ var_ref:
 *       t = d / sqrt(var_ref * (1/n + 1/N)),  nu = N - 1
 *
 * and the two-sided p-value of Student's t with nu degrees of freedom,
 * computed in the tail directly (never as 1 - cdf).  For large nu this is
 * erfc(|t| / sqrt 2), Mitsuba's normal z-test; Student's t matters for (a)
 * at small n, where the test variance comes from a handful of samples: at
 * 4 spp the normal p-value rejects 3-6 % of the channels of a correct
 * render, Student's t 0.02-0.12 %.
 *   Means that agree within eps * (1 + |mean_ref|) pass outright (float
 * rounding is not evidence); otherwise a channel whose variances are both 0
 * (a black background) fails.  A value that is not finite, or a negative
 * variance, is no noise but a defect: its channel fails, and so does the
 * whole comparison, however few such channels there are.
 *   With m channels tested (width x height x 3), each is tested at the
 * Sidak-corrected level alpha_sidak = 1 - (1 - alpha)^(1/m), so that were
 * the noise Gaussian a correct render would have any channel fail with a
 * chance of alpha; a channel fails when p < alpha_sidak.  The comparison
 * passes when the fraction of channels that pass is at least
 * min_pass_fraction, which forgives the channels where the noise is further
 * from Gaussian than the test assumes (skewed noise, fireflies).
 *   Unlike Mitsuba's test_renders.py, the reference's own noise counts (the
 * 1/N term), a zero variance is decided by the means instead of being
 * clamped to 1e-4, alpha is shared among channels rather than pixels, and
 * the p-value keeps its digits below 1e-7.
 *
 * Which variant.  (a) where a render's own variance is a fair estimate of
 * it: 64 spp or more of noise without rare events.  A real renderer's
 * pixels often are not like that: measured on stage 11's grading scenes
 * at 64 spp, (a) failed a correct render of four of the six at every one
 * of 50 seeds, because a pixel whose 64 samples all miss a rare
 * contribution (the faint tail of a blur, a small light seen in a lobe)
 * shows a variance near 0, and its honest small difference then counts as
 * many standard errors; (b) passed all 300.  So the grader of a noisy stage
 * uses (b) (tools/grade: a submission runs the reference's estimator), and
 * (a) is for comparing two estimators whose variances differ.
 *   (a) passes a correct estimator whose variance differs from the
 * reference's (another unbiased sampling strategy), where (b) fails one
 * whose variance is some 3 x the reference's (at a variance ratio r its z
 * spreads by sqrt r: r = 2 fails 0.05 % of the channels, r = 3 0.44 %).
 * At low spp the far tail of (a) is heavier than Student's, because an
 * extreme mean of a few samples comes with a small spread; simulated false
 * failures per channel at the 64 x 64 level (4e6 channels each), 0.25 %
 * allowed: exponential noise 0.12 % at 4 spp,
 * 0.06 % at 16, 0.014 % at 64; uniform 0.017 %, 0.001 %, 0.0002 %.  (b)
 * stays near or below its nominal level at every n (exponential: 0.05 % at
 * 4 spp, 0.007 % at 16): use it below 16 spp and for a render without its
 * variance; n = 1 is allowed.
 *   What a test can detect: a channel's bias b shows once it exceeds about
 * (z_sidak - 2.8) sqrt(var_test/n + var_ref/N), some 2 standard errors of
 * the difference (z_sidak ~ 4.9 for 64 x 64 x 3 channels; 2.8 is where
 * 0.25 % of the channels fail), and fails most channels from about 5.  The
 * reference's noise sets a floor: with N = 4096 and a noise as large as
 * the mean, no n detects a 2 % bias.  A glow where the reference is exactly
 * black is t ~ sqrt(n) mean / sd in (a), so it needs enough samples too;
 * (b) fails it at any n.

 *   imgcmp_ztest_defaults()   alpha 0.01, min_pass_fraction 0.9975, eps 1e-5
 *   imgcmp_ztest(test, ref, params, out)
 *        test->var NULL selects (b).  params NULL means the defaults.  Fills
 *        `out`; returns 1 when the render passes, 0 when it does not (sizes
 *        differing count as failing, with out->size_mismatch set; so does a
 *        variance image of another size, or an empty one from a render
 *        without want_variance), -1 on bad arguments (ref->var NULL,
 *        ref->n < 2, test->n < 1, or < 2 with a variance; params out of range).
 *   imgcmp_zmap(test, ref, params, out)
 *        allocates `out` (same size) showing per pixel the most significant
 *        channel, s = log10(p) / log10(alpha_sidak): black at p = 1 (s = 0),
 *        through blue, cyan, green, yellow as s nears 1, red where a channel
 *        fails (s >= 1).  A correct render is dark blue with cyan specks;
 *        a bias lights up its region in green, yellow and red.  0 on success, -1 on what makes
 *        imgcmp_ztest fail without testing (sizes, arguments) or no memory.
 *   imgcmp_student_t_p(t, dof)
 *        two-sided p-value P(|T| >= |t|) of Student's t with dof > 0
 *        degrees of freedom (not necessarily whole); relative error about
 *        1e-11 or less, in the far tail too, so it resolves the p-values
 *        near alpha_sidak.  NaN for a NaN t or dof <= 0.
 */
#ifndef RT_IMGCMP_H
#define RT_IMGCMP_H

#include <stdbool.h>

#include "image.h"

typedef struct {
    int tol;               /* rule (1): a pixel differs above tol steps ... */
    double max_frac;       /* ... and at most this fraction may */
    int far_tol;           /* rule (2): a pixel is far off above far_tol steps ... */
    double max_far_frac;   /* ... and at most max(far_min, max_far_frac x pixels) may be */
    long far_min;
} imgcmp_rules;

typedef struct {
    bool size_mismatch;
    int max_diff;          /* largest channel difference, 8-bit steps */
    int worst_x, worst_y;  /* where it is (first such pixel in scan order) */
    unsigned char worst_a[3], worst_ref[3]; /* both pixels there, 8-bit sRGB */
    long differing;        /* pixels with a channel difference > tol */
    long total;            /* width × height */
    double frac_differing; /* differing / total */
    long far;              /* pixels with a channel difference > far_tol */
    long far_allowed;      /* max(far_min, floor(max_far_frac x total)) */
    double rmse;           /* root mean square channel difference, 8-bit steps */
} imgcmp_result;

imgcmp_rules imgcmp_rules_default(int tol, double max_frac);
int imgcmp_compare(const image *a, const image *ref, const imgcmp_rules *rules, imgcmp_result *out);
int imgcmp_heatmap(const image *a, const image *ref, image *out);

/* A Monte Carlo estimate: the mean of n samples per pixel and the per-pixel
 * sample variance of those samples (NULL for a test render without one). */
typedef struct {
    const image *mean;
    const image *var;
    int n;                    /* samples per pixel */
} imgcmp_estimate;

typedef struct {
    double alpha;             /* chance that a correct render has any channel fail, 0 < alpha < 1 */
    double min_pass_fraction; /* passing channels needed, 0..1 */
    double eps;               /* means within eps * (1 + |ref|) are equal, >= 0 */
} imgcmp_ztest_params;

typedef struct {
    bool size_mismatch;
    bool with_test_var;       /* variant (a) */
    long channels;            /* m = width x height x 3 */
    long failed;              /* channels with p < alpha_sidak, the invalid ones included */
    long invalid;             /* channels with an Inf or NaN or a negative variance: any fails the comparison */
    double pass_fraction;     /* (channels - failed) / channels; 1 without channels */
    double alpha_sidak;       /* the per-channel level */
    double worst_p;           /* the smallest p-value (1 without channels) */
    double worst_t;           /* its statistic: +-inf where both variances are 0, NaN where not finite */
    double worst_dof;         /* its degrees of freedom (0 where not a t-test) */
    int worst_x, worst_y, worst_c; /* where it is: the first in scan order, channel 0 R, 1 G, 2 B */
} imgcmp_ztest_result;

imgcmp_ztest_params imgcmp_ztest_defaults(void);
int imgcmp_ztest(const imgcmp_estimate *test, const imgcmp_estimate *ref, const imgcmp_ztest_params *params,
                 imgcmp_ztest_result *out);
int imgcmp_zmap(const imgcmp_estimate *test, const imgcmp_estimate *ref, const imgcmp_ztest_params *params,
                image *out);
double imgcmp_student_t_p(double t, double dof);

#endif
