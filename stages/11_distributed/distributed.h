/* distributed.h · distributed ray tracing (stage 11)
 *
 * Whitted's recursive tracer (stage 05) with every sharp choice replaced by
 * an average over a distribution (Cook, Porter & Carpenter, "Distributed
 * Ray Tracing", 1984; the lecture's "Other Visual Effects"): each of a
 * pixel's samples picks its own point of the pixel (antialiasing), of the
 * lens (depth of field, lens.h), moment of the shutter (motion blur,
 * motion.h), points on the area lights (soft shadows, arealight.h) and
 * perturbations of its reflected and transmitted rays (gloss and
 * translucency, gloss.h), all from one sampler (sampler.h), so that the
 * pixel's mean converges to the integral over all of them together.
 *
 * What one sample computes, trace() at a ray of depth k:
 *   - a miss: the background;
 *   - a hit on an emitting surface: its radiance, and nothing more (the
 *     stop rule of the slide "Terminating Ray-Tracing": the ray
 *     intersects a light source);
 *   - otherwise stage 04's Phong with shadow rays for the point lights (and
 *     the ambient term), plus the area lights' direct light with
 *     `light_samples` samples per light at the eye ray's hit and one at
 *     deeper hits (Cook's rule: what a deep ray adds is small, so it needs
 *     few samples);
 *   - and, above max_depth and min_weight, Ks × one reflected ray and
 *     T × one transmitted ray, as in stage 05 (total internal reflection
 *     sends T along the reflection), each perturbed by its material's gloss
 *     or translucency lobe (gloss_perturb) and weighted by lobe / pdf; a ray
 *     perturbed to the wrong side of the surface is not traced and carries
 *     nothing.
 * Every ray of the sample, shadow rays included, carries the sample's time.
 * Rays are counted as stage 05 counts them (eye rays, depths, reflection,
 * refraction, shadow rays).
 *
 *   distributed_sample(ctx, x, y, index, r, st)
 *        render_job.pixel_sample for sample `index` of pixel (x, y): the
 *        film point is the pixel's centre with --spp 1 (as in stages
 *        01–10), else drawn in the pixel by the sampler; the sampler's
 *        slots: 0 film, 1 lens, 2 time, then per hit the light samples and
 *        the perturbations
 *   distributed_add_options(table, n, c), distributed_apply_options(d, s, c, program)
 *        --sampler, --light-samples, --aperture, --focus, --shutter; apply
 *        fills the fields of d below tracer and lens (whose own set-up is
 *        the caller's) and returns 2 after a usage error
 */
#ifndef RT_DISTRIBUTED_H
#define RT_DISTRIBUTED_H

#include <stdint.h>

#include "05_recursive/recursive.h"
#include "11_distributed/arealight.h"
#include "11_distributed/lens.h"
#include "11_distributed/sampler.h"
#include "cli.h"

typedef struct {
    tracer tr;              /* stage 05's: scene and query, shadows, depth, weight */
    lens lens;              /* the camera, with its aperture and focus */
    area_lights lights;
    sampler_kind sampler;
    int spp;                /* the size of a pixel's sample set (the cap) */
    uint64_t seed;
    int light_samples;      /* per area light at the eye ray's hit */
    double shutter_open, shutter_close; /* times sampled: [open, close) within [0, 1] */
} distributed;

vec3 distributed_trace(const distributed *d, const tracer *tr, ray r, int depth, double weight, sampler *sm,
                       stats *st);
vec3 distributed_sample(const void *ctx, int x, int y, int index, rng *r, stats *st);

typedef struct {
    int sampler;
    int light_samples;
    double aperture, focus;  /* < 0: the scene's */
    const char *shutter;     /* "OPEN,CLOSE" or NULL */
} distributed_cli;

int distributed_add_options(cli_option *table, int n, distributed_cli *c);
int distributed_apply_options(distributed *d, const scene *s, const distributed_cli *c, const char *program,
                              double *aperture, double *focus);

#endif
