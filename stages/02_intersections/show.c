/* Stage 02 · Intersections: seeing what was hit
 *
 * Teaches:   a normal map is the quickest check that every intersection is right
 * Slides:    "Computing Intersections"
 * Builds on: 01_ray_casting (camera_ray), intersect.c
 * New:       show_sample()
 */
#include "show.h"

#include <math.h>

#include "02_intersections/intersect.h"

vec3 show_sample(const void *ctx, double px, double py, rng *r, stats *st)
{
    (void)r;
    const show_scene *ss = ctx;
    ray eye = camera_eye_ray(&ss->cam, px, py, st);
    hit h;
    if (!intersect_nearest(ss->s, eye, ss->cam.hither, INFINITY, &h, st))
        return ss->s->background;
    st->c[ST_EYE_HITS]++;
    if (ss->mode == SHOW_COLOR)
        return ss->s->materials[ss->s->prims[h.prim].material].color;
    /* Turn the normal toward the eye so that both sides of a polygon look
     * alike; the colour then tells the direction the surface faces. */
    vec3 n = v3_dot(h.n, eye.d) > 0 ? v3_neg(h.ns) : h.ns;
    return v3_scale(v3_add(n, v3(1, 1, 1)), 0.5);
}
