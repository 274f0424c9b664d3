/* sampler.h · where a pixel's samples go: random, stratified (jittered), Sobol' (stage 11)
 *
 * Distributed ray tracing turns every blur into an integral over the pixel,
 * the lens, the light, the shutter interval and the gloss lobe, estimated
 * with N samples a pixel.  A sampler chooses the numbers those samples use.
 * How well they are spread decides the noise: N independent uniforms leave
 * clumps and gaps, and the error falls as N^-1/2; N points that cover the
 * domain evenly (one in each of N strata, or a (0,m,2)-net) make the error
 * at an edge fall as about N^-3/4 (Mitchell 1996), for the same cost.
 *
 * A sample asks for its numbers one "slot" at a time: the stage takes slot 0
 * for the position in the pixel (2D), 1 for the lens (2D), 2 for the time
 * (1D), then per bounce one slot per light sample and one for the gloss
 * direction (2D each), as many as it needs.  Every slot is a well-spread set
 * of its own, randomised apart from the others so that slots do not line up
 * (pbrt-v4's "padded" samplers).  The numbers depend only on (kind, spp,
 * seed, x, y, index, slot), and for SAMPLER_RANDOM on the generator passed
 * in, so an image does not depend on the number of threads.
 *
 *   SAMPLER_RANDOM      independent uniforms from sm->r: error ~ N^-1/2
 *   SAMPLER_STRATIFIED  jittered strata: 1D, N strata; 2D, nx × ny = N
 *                       strata, nx the largest divisor of N not above √N
 *                       (square when N is, 1 × N when N is prime); which
 *                       sample takes which stratum is shuffled per slot
 *                       (Kensler 2013), so any N works without tables;
 *                       only the whole set is stratified, so a pixel that
 *                       stops early holds some strata and misses others
 *   SAMPLER_SOBOL       Owen-scrambled Sobol' (0,2)-sequence, its index
 *                       shuffled per slot (Burley 2020): for N a power of 2
 *                       the pixel's N points are a (0,m,2)-net, and so is
 *                       every aligned prefix of 2^k of them, which is what
 *                       adaptive sampling needs when it stops a pixel early
 *
 *   sampler_names       "random", "stratified", "sobol", NULL: indexed by
 *                       sampler_kind, the choices of an OPT_CHOICE option
 *   sampler_start(sm, kind, spp, seed, x, y, index, r)
 *                       begins sample `index` (0 .. spp-1) of pixel (x, y)
 *                       of a set of `spp` samples (1 <= spp <= 2^21; the
 *                       cap when sampling is adaptive); `r` is the sample's
 *                       own generator (rng_for_sample), kept, not copied,
 *                       and used by SAMPLER_RANDOM only (NULL for the others)
 *   sampler_1d(sm)      the next slot as one number in [0, 1)
 *   sampler_2d(sm, u, v)  the next slot as a pair in [0, 1)^2
 */
#ifndef RT_SAMPLER_H
#define RT_SAMPLER_H

#include <stdint.h>

#include "rng.h"

typedef enum { SAMPLER_RANDOM, SAMPLER_STRATIFIED, SAMPLER_SOBOL } sampler_kind;

extern const char *const sampler_names[]; /* "random", "stratified", "sobol", NULL: for an OPT_CHOICE option */

typedef struct {
    sampler_kind kind;
    int spp;       /* N, the size of the pixel's sample set (the cap of samples per pixel), >= 1 */
    uint64_t seed; /* the user's --seed */
    int x, y;      /* the pixel */
    int index;     /* this sample's number in the pixel, 0 .. N-1 */
    int dim;       /* the next dimension slot to hand out (starts at 0) */
    rng *r;        /* the sample's own generator (common/rng.h rng_for_sample); the random sampler draws from it */
} sampler;

void sampler_start(sampler *sm, sampler_kind kind, int spp, uint64_t seed, int x, int y, int index, rng *r);
double sampler_1d(sampler *sm);                     /* the next slot as one number in [0, 1) */
void sampler_2d(sampler *sm, double *u, double *v); /* the next slot as a pair in [0, 1)^2 */

#endif
