/* Stage 07 · Surfaces: the nearest of every kind
 *
 * Teaches:   each surface is intersected as it is (analytically, or
 *            numerically where it must be), never tessellated; the nearest
 *            hit rule of stage 01 holds across all of them
 * Slides:    "Computing Intersections"
 * Builds on: 02_intersections (intersect_one, intersect_describe),
 *            solid.c, implicit.c, bezier.c
 * New:       surfaces_nearest(), surfaces_any(), surfaces_query()
 */
#include "surfaces.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "02_intersections/bounds.h"
#include "02_intersections/intersect.h"
#include "02_intersections/triangle.h"
#include "07_surfaces/bezier.h"
#include "07_surfaces/solid.h"

/* A glTF triangle is bounded as a polygon (its three vertices, u.poly). */
SCENE_KIND_BOUNDS(PRIM_MESH, bounds_polygon)

/* One primitive's hit in (t_min, t_max).  Stage 02's kinds only report t
 * and a triangle's β, γ (*pending set): their surface details are worked out
 * once, for the nearest hit, as stage 02 does; the other kinds fill the hit
 * record, their details being a by-product of the test. */
static bool hit_one(const surfaces *sf, int i, ray r, double t_min, double t_max, hit *h, double bg[2],
                    bool *pending, stats *st)
{
    const scene *s = sf->s;
    const primitive *p = &s->prims[i];
    double t, a = 0, b = 0;
    *pending = false;
    switch (p->kind) {
    case PRIM_QUADRIC:
    case PRIM_POLYHEDRON:
    case PRIM_TORUS:
    case PRIM_CSG:
        return solid_nearest(s, i, r, t_min, t_max, h, st);
    case PRIM_BLOB:
        st->c[ST_ISECT_TESTS]++;
        if (!blob_intersect(s, p, r, t_min, t_max, &sf->implicit, &t))
            return false;
        h->t = t;
        h->p = ray_at(r, t);
        h->n = h->ns = blob_normal(s, p, h->p);
        h->prim = i;
        return true;
    case PRIM_BEZIER:
        st->c[ST_ISECT_TESTS]++;
        if (!bezier_intersect(s->verts + p->u.bezier.first, r, t_min, t_max, &t, &a, &b))
            return false;
        h->t = t;
        h->p = ray_at(r, t);
        h->n = h->ns = bezier_normal(s->verts + p->u.bezier.first, a, b);
        h->prim = i;
        return true;
    default: /* the kinds of stage 02: spheres, cones, polygons, patches, mesh triangles */
        st->c[ST_ISECT_TESTS]++;
        if (!intersect_one(s, p, r, t_min, t_max, &t, &a, &b))
            return false;
        h->t = t;
        h->prim = i;
        bg[0] = a;
        bg[1] = b;
        *pending = true;
        return true;
    }
}

bool surfaces_nearest(const void *ctx, ray r, double t_min, double t_max, hit *h, stats *st)
{
    const surfaces *sf = ctx;
    bool found = false, pending = false;
    double bg[2] = {0, 0};
    /* Every hit narrows the interval, as in stage 01. */
    for (int i = 0; i < sf->s->nprims; i++) {
        if (sf->s->prims[i].in_csg)
            continue; /* seen through its CSG node */
        hit candidate;
        double cbg[2];
        bool cpending;
        if (hit_one(sf, i, r, t_min, t_max, &candidate, cbg, &cpending, st)) {
            *h = candidate;
            t_max = candidate.t;
            pending = cpending;
            bg[0] = cbg[0];
            bg[1] = cbg[1];
            found = true;
        }
    }
    if (found && pending)
        intersect_describe(sf->s, h->prim, r, h->t, bg[0], bg[1], h);
    return found;
}

bool surfaces_any(const void *ctx, ray r, double t_min, double t_max, stats *st)
{
    const surfaces *sf = ctx;
    hit h;
    double bg[2];
    bool pending;
    for (int i = 0; i < sf->s->nprims; i++)
        if (!sf->s->prims[i].in_csg && hit_one(sf, i, r, t_min, t_max, &h, bg, &pending, st))
            return true;
    return false;
}

scene_query surfaces_query(const surfaces *sf)
{
    return (scene_query){.nearest = surfaces_nearest, .any = surfaces_any, .ctx = sf};
}

/* ---------------------------------------------------------------- as accel items */

static bool item_test(const void *ctx, int item, ray r, double t_min, double t_max, accel_hit *ah, stats *st)
{
    const surfaces_items *it = ctx;
    double bg[2];
    if (!hit_one(it->sf, it->prim[item], r, t_min, t_max, &ah->h, bg, &ah->pending, st))
        return false;
    ah->beta = bg[0];
    ah->gamma = bg[1];
    return true;
}

static void item_describe(const void *ctx, ray r, accel_hit *ah)
{
    const surfaces_items *it = ctx;
    intersect_describe(it->sf->s, ah->h.prim, r, ah->h.t, ah->beta, ah->gamma, &ah->h);
    ah->pending = false;
}

static bool finite_box(aabb b)
{
    return isfinite(b.lo.x) && isfinite(b.lo.y) && isfinite(b.lo.z) && isfinite(b.hi.x) && isfinite(b.hi.y) &&
           isfinite(b.hi.z);
}

int surfaces_items_make(const surfaces *sf, surfaces_items *out)
{
    const scene *s = sf->s;
    *out = (surfaces_items){.sf = sf};
    out->prim = malloc(sizeof *out->prim * (size_t)(s->nprims ? s->nprims : 1));
    out->box = malloc(sizeof *out->box * (size_t)(s->nprims ? s->nprims : 1));
    out->corners = malloc(sizeof *out->corners * (size_t)(s->nprims ? s->nprims : 1));
    if (!out->prim || !out->box || !out->corners) {
        surfaces_items_free(out);
        return -1;
    }
    aabb scale;
    scene_bounds(s, &scale.lo, &scale.hi);
    int n = 0;
    aabb all = aabb_empty();
    for (int i = 0; i < s->nprims; i++) {
        if (s->prims[i].in_csg)
            continue;
        aabb b;
        scene_prim_bounds(s, i, &b.lo, &b.hi);
        if (aabb_is_empty(b))
            continue; /* nothing there to hit */
        if (!finite_box(b)) {
            surfaces_items_free(out);
            return -1;
        }
        out->prim[n] = i;
        out->box[n] = accel_pad(b, scale);
        /* What hit_one does for a triangle of 3 vertices (stage 02's
         * intersect_one): triangle_intersect on its corners; a triangle of
         * no area is never hit and keeps the general test. */
        const primitive *p = &s->prims[i];
        bool triangle = (p->kind == PRIM_POLYGON || p->kind == PRIM_PATCH || p->kind == PRIM_MESH) &&
                        p->u.poly.count == 3 && p->plane.ready;
        out->corners[n] = triangle ? s->verts + p->u.poly.first : NULL;
        all = aabb_union(all, out->box[n]);
        n++;
    }
    out->items = (accel_items){.n = n, .box = out->box, .test = item_test, .describe = item_describe,
                               .ctx = out, .bounds = all,
                               .tri = {.corners = out->corners, .prim = out->prim, .intersect = triangle_intersect}};
    return 0;
}

void surfaces_items_free(surfaces_items *it)
{
    free(it->prim);
    free(it->box);
    free(it->corners);
    it->prim = NULL;
    it->box = NULL;
    it->corners = NULL;
}

static const char *const METHODS[] = {"sphere", "march", NULL};

int implicit_add_options(cli_option *table, int n, implicit_cli *c)
{
    *c = (implicit_cli){.method = IMPLICIT_SPHERE_TRACE, .step = -1};
    table[n++] = (cli_option){"implicit-method", OPT_CHOICE, &c->method, "M",
                              "root finding for blobs: sphere tracing with a Lipschitz bound, or fixed steps "
                              "(default sphere)",
                              METHODS, 0, 0};
    table[n++] = (cli_option){"implicit-step", OPT_DOUBLE, &c->step, "S",
                              "march: the step in scene units (default 0.1); sphere: the safety factor in (0, 1] "
                              "(default 1)",
                              NULL, 0, 1e30};
    return n;
}

int implicit_apply_options(implicit_opts *o, const implicit_cli *c, const char *program)
{
    *o = implicit_default_opts();
    o->method = (implicit_method)c->method;
    if (c->step >= 0) {
        if (c->step == 0 || (o->method == IMPLICIT_SPHERE_TRACE && c->step > 1)) {
            fprintf(stderr, "%s: --implicit-step %g: %s\ntry '%s --help'\n", program, c->step,
                    o->method == IMPLICIT_SPHERE_TRACE ? "the safety factor must lie in (0, 1]"
                                                       : "the step must be positive",
                    program);
            return 2;
        }
        o->step = c->step;
    } else if (o->method == IMPLICIT_MARCH) {
        o->step = 0.1; /* scene units: the default's `step` is sphere tracing's safety factor */
    }
    return 0;
}
