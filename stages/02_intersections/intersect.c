/* Stage 02 · Intersections: the nearest of all surfaces
 *
 * Teaches:   one test per kind of surface, the nearest hit wins, and the
 *            surface's details are computed only for that one; a shadow ray
 *            may stop at the first hit; patches interpolate their vertex
 *            normals with the hit's barycentric coordinates
 * Slides:    "Computing Intersections", "Basic Ray-Tracing" (the nearest hit),
 *            "Barycentric coordinates" (normal interpolation)
 * Builds on: 01_ray_casting (sphere.c), plane.c, triangle.c, polygon.c, cone.c
 * New:       intersect_prepare(), intersect_nearest(), intersect_any()
 */
#include "intersect.h"

#include <assert.h>
#include <math.h>

#include "01_ray_casting/sphere.h"
#include "02_intersections/cone.h"
#include "02_intersections/polygon.h"
#include "02_intersections/triangle.h"

void intersect_prepare(scene *s)
{
    for (int i = 0; i < s->nprims; i++) {
        primitive *prim = &s->prims[i];
        if (prim->kind == PRIM_POLYGON || prim->kind == PRIM_PATCH || prim->kind == PRIM_MESH)
            polygon_prepare(s, prim);
    }
}

/* One ray–primitive test: whether it hits in (t_min, t_max), and where.
 * Triangles also report their barycentric coordinates, which a patch needs
 * for its shading normal; other kinds leave *beta, *gamma alone. */
bool intersect_one(const scene *s, const primitive *prim, ray r, double t_min, double t_max, double *t,
                   double *beta, double *gamma)
{
    switch (prim->kind) {
    case PRIM_SPHERE:
        return sphere_intersect(prim->u.sphere.center, prim->u.sphere.radius, r, t_min, t_max, t);
    case PRIM_CONE:
        return cone_intersect(prim->u.cone.base, prim->u.cone.base_r, prim->u.cone.apex, prim->u.cone.apex_r, r,
                              t_min, t_max, t);
    case PRIM_POLYGON:
    case PRIM_PATCH:
    case PRIM_MESH: /* a glTF triangle (stage 07) is a patch of three vertices */ {
        if (!prim->plane.ready)
            return false; /* zero area (or intersect_prepare was not called) */
        const vec3 *v = s->verts + prim->u.poly.first;
        if (prim->u.poly.count == 3)
            return triangle_intersect(v[0], v[1], v[2], r, t_min, t_max, t, beta, gamma);
        return polygon_intersect(v, prim->u.poly.count, prim->plane.n, prim->plane.c, prim->plane.drop_axis, r,
                                 t_min, t_max, t);
    }
    default:
        assert(!"unknown primitive kind");
        return false;
    }
}

/* Phong's normal interpolation: the vertex normals weighted like the
 * vertices themselves, p = (1 − β − γ) a + β b + γ c. */
static vec3 interpolate_normal(vec3 n0, vec3 n1, vec3 n2, double beta, double gamma)
{
    /* BEGIN SOLUTION 2.10: the vertex normals weighted by the barycentric coordinates */
    return v3_add(v3_scale(n0, 1 - beta - gamma), v3_add(v3_scale(n1, beta), v3_scale(n2, gamma)));
    /* END SOLUTION, stub: return n0; */
}

/* The shading normal of a patch at its point p.  A triangle brings its
 * barycentric coordinates from the test; a larger patch is split into the
 * fan of triangles (v0, vi, vi+1) and the one containing p is used (for a
 * point just outside all of them, by rounding or in a concave patch, the
 * nearest). */
static vec3 patch_normal(const scene *s, const primitive *prim, vec3 p, double beta, double gamma, vec3 n_geom)
{
    const vec3 *v = s->verts + prim->u.poly.first;
    const vec3 *vn = s->normals + prim->u.poly.first;
    int k = 1; /* the fan triangle (v0, vk, vk+1) */
    if (prim->u.poly.count > 3) {
        double best = -INFINITY; /* the smallest of the three weights: ≥ 0 inside */
        for (int i = 1; i + 1 < prim->u.poly.count && best < 0; i++) {
            double b, g;
            if (!triangle_barycentric(v[0], v[i], v[i + 1], p, prim->plane.drop_axis, &b, &g))
                continue; /* collinear vertices: a sliver of no area */
            double a = 1 - b - g;
            double worst = a < b ? (a < g ? a : g) : (b < g ? b : g);
            if (worst > best) {
                best = worst;
                k = i;
                beta = b;
                gamma = g;
            }
        }
        if (best == -INFINITY)
            return n_geom;
    }
    vec3 ns = interpolate_normal(vn[0], vn[k], vn[k + 1], beta, gamma);
    double len2 = v3_length2(ns);
    if (!(len2 > 0))
        return n_geom; /* opposite vertex normals cancel: no direction to interpolate */
    return v3_scale(ns, 1.0 / sqrt(len2));
}

bool intersect_nearest(const scene *s, ray r, double t_min, double t_max, hit *h, stats *st)
{
    assert(st != NULL);
    /* Every hit narrows the interval, so a later primitive counts only if it
     * is nearer than the nearest so far; nothing but t is computed yet. */
    int best = -1;
    double t_best = t_max, beta_best = 0, gamma_best = 0;
    double t, beta = 0, gamma = 0;
    for (int i = 0; i < s->nprims; i++) {
        if (intersect_one(s, &s->prims[i], r, t_min, t_best, &t, &beta, &gamma)) {
            best = i;
            t_best = t;
            beta_best = beta;
            gamma_best = gamma;
        }
    }
    st->c[ST_ISECT_TESTS] += (uint64_t)s->nprims;
    if (best < 0)
        return false;

    /* The surface details, for the accepted hit only. */
    intersect_describe(s, best, r, t_best, beta_best, gamma_best, h);
    return true;
}

void intersect_describe(const scene *s, int index, ray r, double t, double beta, double gamma, hit *h)
{
    const primitive *prim = &s->prims[index];
    vec3 p = ray_at(r, t);
    vec3 n;
    switch (prim->kind) {
    case PRIM_SPHERE:
        n = sphere_normal(prim->u.sphere.center, prim->u.sphere.radius, p);
        break;
    case PRIM_CONE:
        n = cone_normal(prim->u.cone.base, prim->u.cone.base_r, prim->u.cone.apex, prim->u.cone.apex_r, p);
        if (prim->u.cone.inside_out)
            n = v3_neg(n);
        break;
    default: /* polygons, patches and mesh triangles */
        n = prim->plane.n;
        break;
    }
    h->t = t;
    h->p = p;
    h->n = n;
    h->ns = prim->kind == PRIM_PATCH || prim->kind == PRIM_MESH ? patch_normal(s, prim, p, beta, gamma, n) : n;
    h->prim = index;
}

bool intersect_any(const scene *s, ray r, double t_min, double t_max, stats *st)
{
    assert(st != NULL);
    /* Any hit in the interval blocks the light, so the first one found ends
     * the search: no need to know which is nearest. */
    /* BEGIN SOLUTION 2.11: stop at the first hit */
    double t, beta, gamma;
    for (int i = 0; i < s->nprims; i++) {
        if (intersect_one(s, &s->prims[i], r, t_min, t_max, &t, &beta, &gamma)) {
            st->c[ST_ISECT_TESTS] += (uint64_t)i + 1;
            return true;
        }
    }
    st->c[ST_ISECT_TESTS] += (uint64_t)s->nprims;
    return false;
    /* END SOLUTION, stub: return false; */
}

bool ray_nearest(const trace_ctx *c, ray r, double t_min, double t_max, hit *h, stats *st)
{
    const scene_query *q = &c->query;
    return q->nearest ? q->nearest(q->ctx, r, t_min, t_max, h, st) : intersect_nearest(c->s, r, t_min, t_max, h, st);
}

bool ray_any(const trace_ctx *c, ray r, double t_min, double t_max, stats *st)
{
    const scene_query *q = &c->query;
    return q->any ? q->any(q->ctx, r, t_min, t_max, st) : intersect_any(c->s, r, t_min, t_max, st);
}
