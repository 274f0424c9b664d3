/* show.h · what stage 02 shows at a hit: the normal or the material colour
 *
 *   show_sample(ctx, px, py, r, st)
 *        the stage's render_sample_fn (ctx: const show_scene *): the eye ray's
 *        nearest hit over every primitive kind, shown as its shading normal
 *        turned toward the viewer and mapped from [−1, 1] to [0, 1]
 *        (SHOW_NORMAL), or as its material colour (SHOW_COLOR); the
 *        background where nothing is hit.
 */
#ifndef RT_SHOW_H
#define RT_SHOW_H

#include "01_ray_casting/camera.h"
#include "render.h"
#include "scene.h"

typedef enum { SHOW_NORMAL, SHOW_COLOR } show_mode;

typedef struct {
    const scene *s;
    camera cam;
    show_mode mode;
} show_scene;

vec3 show_sample(const void *ctx, double px, double py, rng *r, stats *st);

#endif
