/* cast.h · ray casting: the colour of the nearest sphere (stage 01)
 *
 *   cast_nearest_sphere(s, r, t_min, t_max, t, prim, st)
 *        tests the ray against every sphere of the scene; on a hit writes
 *        the nearest t in (t_min, t_max) and that sphere's index in
 *        s->prims, returns true; on a miss returns false and writes nothing.
 *   cast_sample(ctx, px, py, r, st)
 *        the stage's render_sample_fn: the eye ray through (px, py) shows the
 *        nearest sphere's material colour, or the background.  ctx is a
 *        `const cast_scene *`.
 */
#ifndef RT_CAST_H
#define RT_CAST_H

#include <stdbool.h>

#include "01_ray_casting/camera.h"
#include "render.h"
#include "scene.h"

typedef struct {
    const scene *s;
    camera cam;
} cast_scene;

bool cast_nearest_sphere(const scene *s, ray r, double t_min, double t_max, double *t, int *prim, stats *st);
vec3 cast_sample(const void *ctx, double px, double py, rng *r, stats *st);

#endif
