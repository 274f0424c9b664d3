/* Stage 11 · Area lights
 *
 * Teaches:   soft shadows: the light a point gets from an area light is an
 *            integral over the light, estimated by shadow rays toward points
 *            drawn on it, each weighted by reflectance × radiance × cos θ over
 *            the density it was drawn with
 * Slides:    "Shadow Examples", "The Shadow Ray", "Other Visual Effects"
 * Sources:   Cook, Porter & Carpenter, Distributed Ray Tracing, 1984;
 *            Shirley, Wang & Zimmerman, Monte Carlo Techniques for Direct
 *            Lighting Calculations, 1996; pbrt-v4 (sphere sampling)
 * Builds on: 04_shadow_rays (shadow_transmittance, shadow_origin),
 *            03_phong (phong_facing), 11_distributed (sampler, motion_offset)
 * New:       area_lights_find(), area_light_sample(), area_brdf(), area_light_direct()
 */
#include "arealight.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "03_phong/phong.h"
#include "11_distributed/gloss.h"
#include "11_distributed/motion.h"

static bool emits(const scene *s, const primitive *p) { return material_emits(&s->materials[p->material]); }

static vec3 vertex(const scene *s, const primitive *p, int k) { return s->verts[p->u.poly.first + k]; }

/* Twice the area of the fan triangle (v0, v_k, v_k+1), as a vector along
 * its normal. */
static vec3 fan_cross(const scene *s, const primitive *p, int k)
{
    vec3 a = vertex(s, p, 0);
    return v3_cross(v3_sub(vertex(s, p, k), a), v3_sub(vertex(s, p, k + 1), a));
}

int area_lights_find(const scene *s, area_lights *out, char *err, size_t errlen)
{
    *out = (area_lights){0};
    int n = 0;
    for (int i = 0; i < s->nprims; i++)
        n += emits(s, &s->prims[i]);
    if (n == 0)
        return 0;
    out->l = malloc(sizeof *out->l * (size_t)n);
    out->of_prim = malloc(sizeof *out->of_prim * (size_t)s->nprims);
    if (!out->l || !out->of_prim) {
        area_lights_free(out);
        snprintf(err, errlen, "%s: out of memory", s->path);
        return -1;
    }
    for (int i = 0; i < s->nprims; i++) {
        const primitive *p = &s->prims[i];
        out->of_prim[i] = -1;
        if (!emits(s, p))
            continue;
        area_light l = {.prim = i};
        if (p->kind != PRIM_SPHERE) {
            /* A fan covers a convex polygon exactly once, and any polygon
             * whose every point its first vertex sees (star-shaped about
             * it): then every triangle turns the same way as the first
             * that has an area. */
            vec3 normal = v3(0, 0, 0);
            for (int k = 1; k + 1 < p->u.poly.count; k++) {
                vec3 c = fan_cross(s, p, k);
                if (v3_length2(normal) == 0)
                    normal = c;
                if (v3_dot(c, normal) < 0) {
                    snprintf(err, errlen,
                             "%s:%d: an emitting polygon must be convex, or at least seen whole from its first "
                             "vertex (it is sampled as a fan of triangles from there): this one folds over",
                             s->path, p->line);
                    area_lights_free(out);
                    return -1;
                }
                l.area += 0.5 * v3_length(c);
            }
            if (!(l.area > 0)) {
                snprintf(err, errlen, "%s:%d: an emitting polygon has no area", s->path, p->line);
                area_lights_free(out);
                return -1;
            }
            l.n = v3_normalize(normal);
        }
        out->of_prim[i] = out->n;
        out->l[out->n++] = l;
    }
    return 0;
}

void area_lights_free(area_lights *al)
{
    free(al->l);
    free(al->of_prim);
    *al = (area_lights){0};
}

/* The density per steradian, seen from a point `dist` away, of a point
 * drawn uniformly over a polygon light of area `area`, where the direction
 * back to the point makes cos_l with the light's normal; 0 when the point
 * lies in the light's plane (it sees only its edge). */
static double polygon_pdf(double area, double dist, double cos_l)
{
    double pdf = 0;
    /* TODO 11.2: the density of this direction per steradian, from the density 1/A per unit area */
    pdf = 1 / area; (void)dist; (void)cos_l;
    return pdf;
}

/* The density of the directions inside the cone toward a sphere, given
 * 1 − cos θmax (one_minus). */
static double cone_pdf(double one_minus) { return 1 / (2 * RT_PI * one_minus); }

/* 1 − cos θmax of the cone from p toward a sphere, written without the
 * cancellation of 1 − sqrt(1 − s²) for a small, far light: s² / (1 + cos
 * θmax); 0 when p is inside it. */
static double cone_one_minus(vec3 center, double radius, vec3 p)
{
    double d2 = v3_length2(v3_sub(center, p)), r2 = radius * radius;
    if (!(d2 > r2))
        return 0;
    double sin2_max = r2 / d2;
    return sin2_max / (1 + sqrt(1 - sin2_max));
}

/* Directions inside the cone toward a sphere seen from p, uniformly: the
 * cone's solid angle is 2π (1 − cos θmax), so that is the density's
 * inverse. */
static bool sample_sphere(vec3 center, double radius, vec3 p, double u, double v, light_sample *ls)
{
    vec3 to_c = v3_sub(center, p);
    double d2 = v3_length2(to_c), r2 = radius * radius;
    double one_minus = cone_one_minus(center, radius, p);
    if (!(one_minus > 0))
        return false; /* inside the light: it would need another method */
    double d = sqrt(d2);
    double one_minus_cos = u * one_minus;
    double cos_t = 1 - one_minus_cos;
    double sin_t = sqrt(fmax(0, one_minus_cos * (2 - one_minus_cos)));
    double phi = 2 * RT_PI * v;
    vec3 axis = v3_scale(to_c, 1 / d), b1, b2;
    gloss_frame(axis, &b1, &b2);
    vec3 wi = v3_add(v3_scale(axis, cos_t), v3_add(v3_scale(b1, sin_t * cos(phi)), v3_scale(b2, sin_t * sin(phi))));
    /* Where that direction meets the sphere first (it always does, up to
     * rounding at the cone's rim). */
    double along = v3_dot(wi, to_c);
    double t = along - sqrt(fmax(0, r2 - (d2 - along * along)));
    ls->wi = wi;
    ls->dist = t;
    ls->x = v3_add(p, v3_scale(wi, t));
    ls->n = v3_scale(v3_sub(ls->x, center), 1 / radius);
    ls->pdf = cone_pdf(one_minus);
    return t > 0;
}

/* A point uniform over the polygon's area: pick a fan triangle by its share
 * of the area with u (then stretch what is left of u back to [0, 1)), and a
 * point uniform in it. */
static bool sample_polygon(const scene *s, const area_light *l, vec3 offset, vec3 p, double u, double v,
                           light_sample *ls)
{
    const primitive *prim = &s->prims[l->prim];
    int last = prim->u.poly.count - 2, k = 1;
    double target = u * l->area, before = 0;
    for (; k < last; k++) {
        double a = 0.5 * v3_length(fan_cross(s, prim, k));
        if (target < before + a)
            break;
        before += a;
    }
    vec3 c = fan_cross(s, prim, k);
    double a_k = 0.5 * v3_length(c);
    double u2 = a_k > 0 ? fmin((target - before) / a_k, 1) : 0;
    vec3 a = v3_add(vertex(s, prim, 0), offset), b = v3_add(vertex(s, prim, k), offset),
         e = v3_add(vertex(s, prim, k + 1), offset);
    double su = sqrt(u2), b0 = 1 - su, b1 = v * su;
    vec3 x = v3_add(v3_scale(a, b0), v3_add(v3_scale(b, b1), v3_scale(e, 1 - b0 - b1)));
    vec3 n = v3_normalize(c);
    vec3 to_x = v3_sub(x, p);
    double dist = v3_length(to_x);
    if (!(dist > 0))
        return false;
    ls->x = x;
    ls->wi = v3_scale(to_x, 1 / dist);
    ls->dist = dist;
    ls->n = v3_dot(n, ls->wi) > 0 ? v3_neg(n) : n;
    ls->pdf = polygon_pdf(l->area, dist, fabs(v3_dot(n, ls->wi)));
    return ls->pdf > 0 && isfinite(ls->pdf);
}

bool area_light_sample(const scene *s, const area_light *l, vec3 p, double time, double u, double v,
                       light_sample *ls)
{
    const primitive *prim = &s->prims[l->prim];
    vec3 offset = motion_offset(prim, time);
    if (prim->kind == PRIM_SPHERE)
        return sample_sphere(v3_add(prim->u.sphere.center, offset), prim->u.sphere.radius, p, u, v, ls);
    return sample_polygon(s, l, offset, p, u, v, ls);
}

double area_light_pdf(const scene *s, const area_lights *al, int prim, vec3 p, double time, vec3 x)
{
    if (prim < 0 || prim >= s->nprims || !al->of_prim || al->of_prim[prim] < 0)
        return 0;
    const area_light *l = &al->l[al->of_prim[prim]];
    const primitive *pr = &s->prims[prim];
    if (pr->kind == PRIM_SPHERE) {
        double one_minus = cone_one_minus(v3_add(pr->u.sphere.center, motion_offset(pr, time)), pr->u.sphere.radius, p);
        return one_minus > 0 ? cone_pdf(one_minus) : 0;
    }
    vec3 to_x = v3_sub(x, p);
    double dist = v3_length(to_x);
    if (!(dist > 0))
        return 0;
    return polygon_pdf(l->area, dist, fabs(v3_dot(l->n, to_x)) / dist);
}

vec3 area_brdf(const material *m, vec3 n, vec3 wo, vec3 wi, bool specular)
{
    vec3 diffuse = v3_scale(m->color, m->kd / RT_PI);
    if (!specular)
        return diffuse;
    vec3 r = v3_sub(v3_scale(n, 2 * v3_dot(n, wi)), wi);
    double r_dot_v = v3_dot(r, wo);
    /* Phong's lobe made to conserve energy: (Shine + 2) / 2π. */
    double lobe = m->ks > 0 && r_dot_v > 0 ? m->ks * (m->shine + 2) / (2 * RT_PI) * pow(r_dot_v, m->shine) : 0;
    return v3_add(diffuse, v3(lobe, lobe, lobe));
}

vec3 area_light_direct(const trace_ctx *c, const area_lights *al, const hit *h, ray r, const shadow_opts *o,
                       sampler *sm, int n, bool specular, const area_gloss *gloss, stats *st)
{
    const scene *s = c->s;
    const material *m = &s->materials[s->prims[h->prim].material];
    vec3 ng, ns;
    phong_facing(h, r, &ng, &ns);
    vec3 wo = v3_neg(r.d);
    vec3 total = v3(0, 0, 0);
    for (int i = 0; i < al->n; i++) {
        vec3 Le = s->materials[s->prims[al->l[i].prim].material].emit;
        vec3 sum = v3(0, 0, 0);
        for (int k = 0; k < n; k++) {
            double u, v;
            sampler_2d(sm, &u, &v); /* drawn even when unused: the slots stay aligned */
            light_sample ls;
            if (!area_light_sample(s, &al->l[i], h->p, c->time, u, v, &ls))
                continue;
            double cos_s = v3_dot(ns, ls.wi);
            if (v3_dot(ng, ls.wi) <= 0 || (cos_s <= 0 && !gloss))
                continue; /* the light is behind the surface */
            /* The shadow ray ends just short of the light's surface, on
             * p's side of it, so that the light does not shadow itself. */
            vec3 end = shadow_origin(ls.x, ls.n, o->bias);
            vec3 visible = shadow_transmittance(c, h->p, ng, end, o, st);
            if (visible.x == 0 && visible.y == 0 && visible.z == 0)
                continue;
            if (cos_s > 0) {
                /* TODO 11.3: one sample's share: reflectance × radiance × cos θ over the density */
                sum = v3_add(sum, v3_mul(m->color, visible));
            }
            if (gloss) {
                /* The glossy reflection's share of this light, found by the
                 * light's sample: the reflected ray's weight lobe / pdf
                 * times the lobe's density is the lobe, and the balance
                 * heuristic gives this strategy n p_l / (n p_l + p_lobe). */
                double lobe = gloss_lobe(gloss->axis, gloss->g, ls.wi);
                double weight = n * ls.pdf / (n * ls.pdf + lobe);
                sum = v3_add(sum, v3_scale(v3_mul(Le, visible), gloss->factor * lobe / ls.pdf * weight));
            }
        }
        total = v3_add(total, v3_scale(sum, 1.0 / n));
    }
    return total;
}
