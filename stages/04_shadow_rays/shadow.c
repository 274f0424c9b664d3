/* Stage 04 · Shadow rays
 *
 * Teaches:   a point is lit only if nothing lies between it and the light
 * Slides:    "The Shadow Ray", "Shadow Rays", "Summary" (shadows of transparent objects)
 * Builds on: 03_phong (phong_facing, phong_ambient, phong_light_dir, phong_light),
 *            02_intersections (ray_nearest, ray_any),
 *            01_ray_casting (camera_eye_ray)
 * New:       shadow_origin(), shadow_transmittance(), shadow_shade(), shadow_sample()
 */
#include "shadow.h"

#include <math.h>

#include "02_intersections/intersect.h"
#include "03_phong/phong.h"

double shadow_default_bias(const scene *s)
{
    vec3 lo, hi;
    scene_bounds(s, &lo, &hi);
    double diagonal = lo.x <= hi.x ? v3_length(v3_sub(hi, lo)) : 1;
    return 1e-6 * (diagonal > 0 ? diagonal : 1);
}

vec3 shadow_origin(vec3 p, vec3 n, double bias)
{
    /* Offset so the ray does not hit the surface it leaves: the computed p
     * lies a rounding error above or below the true surface. */
    return v3_add(p, v3_scale(n, bias));
}

vec3 shadow_transmittance(const trace_ctx *c, vec3 p, vec3 n, vec3 light_pos, const shadow_opts *o, stats *st)
{
    const scene *s = c->s;
    vec3 from = shadow_origin(p, n, o->bias);
    vec3 to_light = v3_sub(light_pos, from);
    double dist = v3_length(to_light);
    ray shadow = {from, v3_scale(to_light, 1 / dist), c->time};
    st->c[ST_SHADOW_RAYS]++;

    /* BEGIN SOLUTION 4.2: the shadow ray is blocked only by a hit before the light */
    if (o->transparent == SHADOW_OPAQUE) {
        if (!ray_any(c, shadow, 0, dist, st))
            return v3(1, 1, 1);
        st->c[ST_SHADOW_HITS]++;
        return v3(0, 0, 0);
    }
    /* END SOLUTION */

    /* BEGIN SOLUTION 4.3: through transmitting occluders, keep what each surface lets through */
    /* Walk the occluders front to back; the open interval (t, dist) moves
     * past each surface found.  The ray goes straight on: no refraction. */
    vec3 passed = v3(1, 1, 1);
    double t_from = 0;
    hit h;
    bool in_the_way = false;
    while (ray_nearest(c, shadow, t_from, dist, &h, st)) {
        if (!in_the_way)
            st->c[ST_SHADOW_HITS]++;
        in_the_way = true;
        /* filter: T of every channel; color: T times the surface's colour */
        const material *m = &s->materials[s->prims[h.prim].material];
        passed = v3_mul(passed, o->transparent == SHADOW_COLOR ? v3_scale(m->color, m->t) : v3(m->t, m->t, m->t));
        if (passed.x == 0 && passed.y == 0 && passed.z == 0)
            break; /* opaque: nothing more can pass */
        t_from = h.t;
    }
    return passed;
    /* END SOLUTION, stub: return v3(0.5, 0.5, 0.5); */
}

vec3 shadow_shade(const trace_ctx *c, const hit *h, ray r, const shadow_opts *o, stats *st)
{
    const scene *s = c->s;
    const material *m = &s->materials[s->prims[h->prim].material];
    vec3 n, ns;
    phong_facing(h, r, &n, &ns);
    vec3 v = v3_neg(r.d);
    vec3 color = phong_ambient(s, m);
    for (int i = 0; i < s->nlights; i++) {
        /* A surface facing away from the light gets none of it, so it needs
         * no shadow ray either (the SPD procedure's rule, and the cheap one). */
        vec3 l;
        if (!phong_light_dir(s, i, h->p, n, &l))
            continue;
        /* BEGIN SOLUTION 4.1: light times what the shadow ray lets through */
        vec3 visible = shadow_transmittance(c, h->p, n, s->lights[i].pos, o, st);
        if (visible.x > 0 || visible.y > 0 || visible.z > 0)
            color = v3_add(color, v3_mul(phong_light(m, ns, v, l, scene_light_color(s, i)), visible));
        /* END SOLUTION, stub: vec3 visible = v3(1, 1, 1); color = v3_add(color, phong_light(m, ns, v, l, scene_light_color(s, i))); */
        if (c->observer && c->observer->shadow)
            c->observer->shadow(c->observer, i, shadow_origin(h->p, n, o->bias), visible);
    }
    return color;
}

vec3 shadow_sample(const void *ctx, double px, double py, rng *r, stats *st)
{
    (void)r;
    const shadow_scene *ss = ctx;
    ray eye = camera_eye_ray(&ss->cam, px, py, st);
    hit h;
    if (!ray_nearest(&ss->ctx, eye, ss->cam.hither, INFINITY, &h, st))
        return ss->ctx.s->background;
    st->c[ST_EYE_HITS]++;
    return shadow_shade(&ss->ctx, &h, eye, &ss->shadow, st);
}

static const char *const MODES[] = {"opaque", "filter", "color", NULL};

int shadow_add_options(cli_option *table, int n, double *bias, int *mode)
{
    table[n++] = (cli_option){"shadow-bias", OPT_DOUBLE, bias, "B",
                              "offset of secondary-ray origins along the normal (default: 1e-6 of the scene's size; "
                              "0 shows shadow acne)",
                              NULL, 0, 1e30};
    table[n++] = (cli_option){"transparent-shadows", OPT_CHOICE, mode, "MODE",
                              "what a transmitting object does to a shadow ray: opaque (blocks it, the default), "
                              "filter (passes T at each surface), color (passes T times its colour)",
                              MODES, 0, 0};
    return n;
}

void shadow_apply_options(shadow_opts *o, const scene *s, double bias, int mode)
{
    o->bias = bias >= 0 ? bias : shadow_default_bias(s);
    o->transparent = (shadow_mode)mode;
}
