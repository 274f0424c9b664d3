/* shadow.h · shadow rays (stage 04)
 *
 * A point is lit by a light only if nothing lies between it and the light:
 * one shadow ray per light, from the point toward the light, blocked only by
 * a hit closer than the light itself.  The ray leaves from the point moved
 * `bias` along the normal (toward the light's side), so that it does not
 * hit the very surface it leaves by rounding ("shadow acne").
 *
 *   shadow_default_bias(s)
 *        1e-6 of the scene's bounding-box diagonal: far above the rounding
 *        error of a hit point, far below any feature of the scene.
 *   shadow_origin(p, n, bias)        p + bias n
 *   shadow_transmittance(c, p, n, light_pos, o, st)
 *        the light that reaches p from light_pos, per channel, whose unit
 *        geometric normal n faces the light: (1, 1, 1) unblocked, 0 blocked.
 *        The slide "Summary" offers three answers for a transmitting
 *        occluder (T > 0), all of which let the shadow ray go straight
 *        through (no refraction): SHADOW_OPAQUE blocks it like any other;
 *        SHADOW_FILTER passes T at every surface crossed (a glass sphere:
 *        T²); SHADOW_COLOR passes T times the material's colour there (a red
 *        glass casts a red shadow).  Counts one shadow ray, and a shadow hit
 *        when anything was in the way.
 *   shadow_shade(c, h, r, o, st)
 *        Phong (stage 03) with a shadow ray per light; no shadow ray toward a
 *        light the surface faces away from (it gets no light anyway).  Tells
 *        c->observer of each shadow ray.
 *   shadow_sample(ctx, px, py, r, st)   the stage's render_sample_fn
 *   shadow_add_options(table, n, o, mode)
 *        appends the stage's options (--shadow-bias, --transparent-shadows)
 *        to a cli table for stages 04 onwards; returns the new count.
 *   shadow_apply_options(o, s, bias, mode)
 *        turns the parsed values into `o` (a negative bias: the default).
 */
#ifndef RT_SHADOW_H
#define RT_SHADOW_H

#include "01_ray_casting/camera.h"
#include "cli.h"
#include "hit.h"
#include "query.h"
#include "render.h"
#include "scene.h"

typedef enum { SHADOW_OPAQUE, SHADOW_FILTER, SHADOW_COLOR } shadow_mode;

typedef struct {
    double bias;          /* origin offset along the normal, scene units */
    shadow_mode transparent;
} shadow_opts;

typedef struct {
    trace_ctx ctx;        /* the scene, and how its rays find surfaces */
    camera cam;
    shadow_opts shadow;
} shadow_scene;

double shadow_default_bias(const scene *s);
vec3 shadow_origin(vec3 p, vec3 n, double bias);
vec3 shadow_transmittance(const trace_ctx *c, vec3 p, vec3 n, vec3 light_pos, const shadow_opts *o, stats *st);
vec3 shadow_shade(const trace_ctx *c, const hit *h, ray r, const shadow_opts *o, stats *st);
vec3 shadow_sample(const void *ctx, double px, double py, rng *r, stats *st);

int shadow_add_options(cli_option *table, int n, double *bias, int *mode);
void shadow_apply_options(shadow_opts *o, const scene *s, double bias, int mode);

#endif
