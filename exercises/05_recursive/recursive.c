/* Stage 05 · Recursive ray tracing
 *
 * Teaches:   trace(p, d, step): local + Ks × reflected + T × transmitted, and when to stop
 * Slides:    "Recursive Ray Tracer", "When Do We Stop?", "Terminating Ray-Tracing"
 * Builds on: 04_shadow_rays (shadow_shade, shadow_origin), 03_phong (phong_facing),
 *            02_intersections (ray_nearest), 01_ray_casting (camera_ray)
 * New:       trace(), recursive_sample(), optics.c
 */
#include "recursive.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "02_intersections/intersect.h"
#include "03_phong/phong.h"
#include "05_recursive/optics.h"

/* The nearest hit along r, told to the observer when it is a miss; eye rays
 * start at the hither distance, secondary rays at their (already offset)
 * origin.  On a miss h->t is INFINITY. */
static bool nearest_hit(const tracer *tr, ray r, int depth, hit *h, stats *st)
{
    ray_observer *o = tr->ctx.observer;
    if (!ray_nearest(&tr->ctx, r, depth == 1 ? tr->cam.hither : 0, INFINITY, h, st)) {
        h->t = INFINITY;
        if (o && o->miss)
            o->miss(o, tr->ctx.s->background);
        return false;
    }
    if (depth == 1)
        st->c[ST_EYE_HITS]++;
    return true;
}

/* The local colour at h: Phong with a shadow ray per light (stage 04). */
static vec3 local_color(const tracer *tr, ray r, const hit *h, stats *st)
{
    vec3 local = shadow_shade(&tr->ctx, h, r, &tr->shadow, st);
    ray_observer *o = tr->ctx.observer;
    if (o && o->hit)
        o->hit(o, r, h, local);
    return local;
}

static vec3 trace_ray(const tracer *tr, ray r, int depth, double weight, hit *h, stats *st);

/* A reflected or transmitted ray of the given depth from the hit h: it
 * leaves from h's point moved off the surface along `side` (the normal on
 * the side it goes to), is traced with weight × factor, and what it sees
 * comes back scaled by factor. */
static vec3 spawn(const tracer *tr, ray_kind kind, const hit *h, vec3 side, vec3 dir, int depth, double weight,
                  double factor, stats *st)
{
    ray r = {shadow_origin(h->p, side, tr->shadow.bias), dir, tr->ctx.time};
    st->c[kind == RAY_REFLECT ? ST_REFLECT_RAYS : ST_REFRACT_RAYS]++;
    stats_count_ray(st, depth);
    ray_observer *o = tr->ctx.observer;
    if (o && o->ray)
        o->ray(o, kind, r, depth, factor, weight * factor);
    hit far;
    vec3 seen = trace_ray(tr, r, depth, weight * factor, &far, st);
    /* an observer may scale it on the way back (stage 06: by distance) */
    double extra = o && o->child ? o->child(o, seen, far.t) : 1;
    return v3_scale(seen, factor * extra);
}

/* The slide's trace(p, d, step): the colour seen along r, a ray of the given
 * depth and accumulated weight; *h is what it hit. */
static vec3 trace_ray(const tracer *tr, ray r, int depth, double weight, hit *h, stats *st)
{
    if (!nearest_hit(tr, r, depth, h, st))
        return tr->ctx.s->background;
    vec3 color = local_color(tr, r, h, st);

    /* TODO 5.1: the recursion: spawn the reflected and transmitted rays */
    return color;
}

vec3 trace(const tracer *tr, ray r, int depth, double weight, stats *st)
{
    stats_count_ray(st, depth);
    if (depth == 1)
        st->c[ST_EYE_RAYS]++;
    ray_observer *o = tr->ctx.observer;
    if (o && o->ray)
        o->ray(o, RAY_EYE, r, depth, 1, weight);
    hit h;
    return trace_ray(tr, r, depth, weight, &h, st);
}

vec3 recursive_sample(const void *ctx, double px, double py, rng *r, stats *st)
{
    (void)r;
    const tracer *tr = ctx;
    return trace(tr, camera_ray(&tr->cam, px, py), 1, 1.0, st);
}

int recursive_add_options(cli_option *table, int n, recursive_cli *c)
{
    *c = (recursive_cli){.bias = -1, .min_weight = 1.0 / 256, .transparent_shadows = SHADOW_OPAQUE};
    n = shadow_add_options(table, n, &c->bias, &c->transparent_shadows);
    table[n++] = (cli_option){"min-weight", OPT_DOUBLE, &c->min_weight, "W",
                              "do not trace rays whose accumulated weight is below W (default 1/256)", NULL, 0, 1};
    table[n++] = (cli_option){"spd", OPT_FLAG, &c->spd, NULL,
                              "Haines' SPD procedure: eye rays at pixel corners, depth 5, no weight cut-off, "
                              "opaque shadows",
                              NULL, 0, 0};
    return n;
}

int recursive_apply_options(tracer *tr, const scene *s, const cli_common *opt, const recursive_cli *c)
{
    *tr = (tracer){.ctx = {.s = s}};
    shadow_apply_options(&tr->shadow, s, c->bias, c->transparent_shadows);
    tr->max_depth = opt->max_depth;
    tr->min_weight = c->min_weight;
    tr->spd = c->spd;
    if (c->spd) {
        if (opt->spp != 1) {
            fprintf(stderr, "--spd shoots its own eye rays (one per pixel corner): drop --spp\n");
            return 2;
        }
        tr->max_depth = 5;
        tr->min_weight = 0;
        tr->shadow.transparent = SHADOW_OPAQUE;
    }
    return 0;
}
