/* Stage 03 · Phong illumination
 *
 * Teaches:   local illumination: ambient + diffuse (Lambert) + specular (Phong)
 * Slides:    "Ray-Tracing & Illumination Models", "Diffuse Surfaces" (the lecture
 *            names Phong's model; its terms are not in the lecture)
 * Builds on: 01_ray_casting (camera_ray), 02_intersections (intersect_nearest)
 * New:       phong_facing(), phong_ambient(), phong_light(), phong_shade(), phong_sample()
 */
#include "phong.h"

#include <math.h>

#include "02_intersections/intersect.h"

void phong_facing(const hit *h, ray r, vec3 *n, vec3 *ns)
{
    /* Surfaces are two-sided: if the ray arrives from behind the geometric
     * normal, the viewer sees the back, so both normals turn around. */
    bool back = v3_dot(h->n, r.d) > 0;
    *n = back ? v3_neg(h->n) : h->n;
    *ns = back ? v3_neg(h->ns) : h->ns;
}

vec3 phong_ambient(const scene *s, const material *m)
{
    /* The ambient term stands in for all the light that arrives indirectly;
     * it is the only light a point in full shadow gets. */
    return v3_scale(m->color, s->ambient * m->kd);
}

vec3 phong_light(const material *m, vec3 ns, vec3 v, vec3 l, vec3 light_color)
{
    double n_dot_l = v3_dot(ns, l);
    if (n_dot_l <= 0)
        return v3(0, 0, 0); /* the light is behind the surface */
    vec3 diffuse = v3(0, 0, 0);
    double specular = 0;

    /* BEGIN SOLUTION 3.1: Lambert's diffuse term */
    diffuse = v3_scale(m->color, m->kd * n_dot_l);
    /* END SOLUTION */

    /* BEGIN SOLUTION 3.2: Phong's specular term with the reflected light direction */
    /* R = 2 (N·L) N − L is L mirrored about the normal. */
    vec3 R = v3_sub(v3_scale(ns, 2 * n_dot_l), l);
    double r_dot_v = v3_dot(R, v);
    specular = r_dot_v > 0 ? m->ks * pow(r_dot_v, m->shine) : 0;
    /* END SOLUTION */

    /* Highlights take the light's colour, not the surface's (NFF's Ks is grey). */
    return v3_mul(light_color, v3_add(diffuse, v3(specular, specular, specular)));
}

bool phong_light_dir(const scene *s, int i, vec3 p, vec3 n, vec3 *l)
{
    /* BEGIN SOLUTION 3.3: the direction to light i, and whether its light can arrive */
    vec3 to_light = v3_sub(s->lights[i].pos, p);
    double dist = v3_length(to_light);
    if (!(dist > 0))
        return false; /* a light on the surface lights nothing in a direction */
    *l = v3_scale(to_light, 1 / dist);
    /* A light below the geometric surface cannot reach the point, even
     * where an interpolated normal leans toward it. */
    return v3_dot(n, *l) > 0;
    /* END SOLUTION, stub: (void)s, (void)i, (void)p; *l = n; return true; */
}

vec3 phong_shade(const scene *s, const hit *h, ray r)
{
    const material *m = &s->materials[s->prims[h->prim].material];
    vec3 n, ns;
    phong_facing(h, r, &n, &ns);
    vec3 v = v3_neg(r.d);
    vec3 color = phong_ambient(s, m);
    /* the sum over the lights */
    for (int i = 0; i < s->nlights; i++) {
        vec3 l;
        if (phong_light_dir(s, i, h->p, n, &l))
            color = v3_add(color, phong_light(m, ns, v, l, scene_light_color(s, i)));
    }
    return color;
}

vec3 phong_sample(const void *ctx, double px, double py, rng *r, stats *st)
{
    (void)r;
    const phong_scene *ps = ctx;
    ray eye = camera_eye_ray(&ps->cam, px, py, st);
    hit h;
    if (!intersect_nearest(ps->s, eye, ps->cam.hither, INFINITY, &h, st))
        return ps->s->background;
    st->c[ST_EYE_HITS]++;
    return phong_shade(ps->s, &h, eye);
}
