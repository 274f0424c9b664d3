/* recursive.h · Whitted's recursive ray tracer (stage 05)
 *
 * The slide's trace(p, d, step): at the nearest hit, the local colour
 * (Phong with shadow rays, stage 04) plus Ks times the colour seen along the
 * reflected ray plus T times the colour seen along the transmitted ray, each
 * found by the same function one step deeper.  Every pixel therefore stands
 * on a binary ray tree: left child the reflection, right child the
 * transmission.
 *
 * Stop rules (each one an option):
 *   - depth: a ray deeper than max_depth is not traced (the eye ray is 1);
 *   - a miss returns the background and spawns nothing;
 *   - weight: a ray whose accumulated weight (the product of the Ks and T
 *     factors on the way from the eye) is below min_weight is not traced
 *     ("keep track of the amount left"); default 1/256, a step of 8-bit colour.
 * Which rays are spawned:
 *   - a reflection ray where Ks > 0, weight Ks;
 *   - a refraction ray where T > 0, weight T, by Snell's law with the
 *     material's index of refraction, entering where the ray meets the
 *     outward normal's side and leaving otherwise (the outside is air, 1);
 *   - at total internal reflection no refraction ray: the transmitted share
 *     T goes along the reflection instead (weight Ks + T), so energy is kept.
 *   - SPD (`spd`): Haines' procedure, reflection rays from every hit with
 *     Ks > 0 or T > 0, no weight cut-off (min_weight 0).
 * Reflection and refraction use the shading normal; which side a ray is on
 * comes from the geometric normal.  New rays leave from the hit point moved
 * `shadow.bias` along the normal, to the side they go.
 *
 * Every ray, eye, shadow, reflected or transmitted, asks the scene through
 * the tracer's one tracing context `ctx` (common/query.h), and every ray is
 * told to ctx.observer when there is one: that is how stage 06 records a
 * pixel's ray tree and attenuates by distance without a line of it here.
 *
 *   trace(tr, r, depth, weight, st)
 *        the colour seen along r, a ray of the given depth (an eye ray: 1)
 *        and accumulated weight, the root of its ray tree.  Counts every
 *        ray in rays_by_depth, eye_rays and eye_hits (depth 1),
 *        reflect_rays and refract_rays (spawned), and the shadow rays.
 *   recursive_sample(ctx, px, py, r, st)   the stage's render_sample_fn
 *   recursive_add_options / recursive_apply_options
 *        --min-weight and --spd (with stage 04's shadow options), for
 *        stages 05 onwards.
 */
#ifndef RT_RECURSIVE_H
#define RT_RECURSIVE_H

#include <stdbool.h>

#include "01_ray_casting/camera.h"
#include "04_shadow_rays/shadow.h"
#include "cli.h"
#include "render.h"
#include "scene.h"

typedef struct {
    trace_ctx ctx;       /* the scene, how rays find surfaces, who watches */
    camera cam;
    shadow_opts shadow;
    int max_depth;       /* the eye ray is depth 1 */
    double min_weight;   /* rays of smaller accumulated weight are not traced */
    bool spd;            /* Haines' SPD procedure (see above) */
} tracer;

vec3 trace(const tracer *tr, ray r, int depth, double weight, stats *st);
vec3 recursive_sample(const void *ctx, double px, double py, rng *r, stats *st);

typedef struct {
    double bias, min_weight;
    int transparent_shadows;
    bool spd;
} recursive_cli;

int recursive_add_options(cli_option *table, int n, recursive_cli *c);
/* Fills tr from the options; an error (--spd with --spp) is a usage error:
 * prints it and returns 2. */
int recursive_apply_options(tracer *tr, const scene *s, const cli_common *opt, const recursive_cli *c);

#endif
