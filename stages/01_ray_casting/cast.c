/* Stage 01 · Ray casting: the nearest object
 *
 * Teaches:   for each pixel, the nearest of all intersections decides what is seen
 * Slides:    "Ray Tracing Algorithm: First Step", "Basic Ray-Tracing" (the nearest surface is the visible one)
 * Builds on: camera.c, sphere.c
 * New:       cast_nearest_sphere(), cast_sample()
 */
#include "cast.h"

#include "01_ray_casting/sphere.h"

#include <math.h>

bool cast_nearest_sphere(const scene *s, ray r, double t_min, double t_max, double *t, int *prim, stats *st)
{
    /* Every candidate narrows the interval: a later sphere counts only if it
     * is nearer than the nearest found so far. */
    int best = -1;
    double t_best = t_max;
    for (int i = 0; i < s->nprims; i++) {
        const primitive *p = &s->prims[i];
        if (p->kind != PRIM_SPHERE)
            continue;
        st->c[ST_ISECT_TESTS]++;
        double t_hit;
        /* BEGIN SOLUTION 1.4: keep the nearest hit: search only below the best t so far */
        if (sphere_intersect(p->u.sphere.center, p->u.sphere.radius, r, t_min, t_best, &t_hit)) {
            t_best = t_hit;
            best = i;
        }
        /* END SOLUTION, stub: if (best < 0 && sphere_intersect(p->u.sphere.center, p->u.sphere.radius, r, t_min, t_max, &t_hit)) { t_best = t_hit; best = i; } */
    }
    if (best < 0)
        return false;
    *t = t_best;
    *prim = best;
    return true;
}

vec3 cast_sample(const void *ctx, double px, double py, rng *r, stats *st)
{
    (void)r; /* one ray per pixel: nothing random */
    const cast_scene *cs = ctx;
    ray eye = camera_eye_ray(&cs->cam, px, py, st);
    double t;
    int prim;
    if (!cast_nearest_sphere(cs->s, eye, cs->cam.hither, INFINITY, &t, &prim, st))
        return cs->s->background;
    st->c[ST_EYE_HITS]++;
    return cs->s->materials[cs->s->prims[prim].material].color;
}
