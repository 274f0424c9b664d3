/* arealight.h · area lights: soft shadows (stage 11)
 *
 * A point light casts a hard shadow: a point sees it or does not.  A light
 * with an area casts a penumbra, where a point sees part of it (the slide
 * "Shadow Examples": "penumbrae"), and distributed ray tracing finds that
 * part by shooting shadow rays at points spread over the light (Cook,
 * Porter & Carpenter 1984).  Every surface whose material emits (`emit r g
 * b`, scene.h) is such a light: a sphere, a polygon or a triangle, emitting
 * radiance Le from both of its sides, evenly in every direction.
 *
 * The light reflected toward the viewer (direction wo) at a point p with
 * unit shading normal n is the integral over the directions wi toward the
 * light:
 *
 *     L(p, wo) = ∫ f(wi, wo) Le (n · wi) dω(wi)
 *
 * with the material's reflectance f: Lambert's Kd colour / π and Phong's
 * lobe made to conserve energy, Ks (Shine + 2) / (2π) (R · wo)^Shine, R
 * being wi mirrored about n (Lewis, "Making Shaders More Physically
 * Plausible", 1994).  So a white Kd = 1 surface under an emitter filling its
 * whole sky reflects exactly Le, as the slide's energy argument wants.  The
 * integral is estimated by Monte Carlo: N directions wi_k drawn with density
 * pdf(wi_k) per steradian, and
 *
 *     L ≈ 1/N Σ f(wi_k, wo) Le (n · wi_k) V(p, x_k) / pdf(wi_k)
 *
 * where V is what the shadow ray from p to the light point x_k lets through
 * (stage 04's shadow_transmittance, at the sample's time).  How wi is drawn:
 *   - a sphere of radius r whose centre is d away: uniformly inside the cone
 *     of directions it subtends, sin θmax = r / d (pbrt-v4's sphere
 *     sampling), pdf = 1 / (2π (1 − cos θmax)): every direction hits it;
 *   - a polygon (a triangle fan from its first vertex: the light must be
 *     convex, or at least seen whole from that vertex) of area A: a point x
 *     uniform over its area, pdf 1 / A per unit area, which per steradian
 *     at p is |p − x|² / (A |cos θl|), θl the angle at the light between
 *     its normal and the direction back to p.
 *
 *   area_lights_find(s, out, err, errlen)
 *        every emitting primitive of s: 0; -1 with "path:line: why" in err
 *        for a polygon light whose fan folds over (not seen whole from its
 *        first vertex) or that has no area, or when out of memory
 *   area_lights_free(al)
 *   area_light_sample(s, l, p, time, u, v, &ls)
 *        one light point x for (u, v) in [0, 1)², seen from p at `time`
 *        (a moving light is where motion_offset puts it): the unit
 *        direction wi, the distance, the light's unit normal at x turned
 *        toward p, and pdf(wi) per steradian.  False when p gets nothing
 *        from it (p inside the sphere, on the polygon's plane).
 *   area_brdf(m, n, wo, wi, specular)
 *        f(wi, wo) above, per steradian (white highlights); without
 *        `specular` its diffuse part alone
 *   area_light_pdf(s, al, prim, p, time, x)
 *        the density per steradian with which area_light_sample, from p at
 *        `time`, draws the direction toward the point x of primitive prim;
 *        0 when prim is no light (or p is inside it)
 *   area_light_direct(c, al, h, r, o, sm, n, specular, gloss, st)
 *        the estimate above at the hit h of ray r, over every light with n
 *        samples each, drawn from the sampler's next slots (one 2D slot a
 *        sample); shadow rays by stage 04 with options o.  Counts them.
 *        `specular`: with Phong's lobe (see below), else the diffuse part;
 *        `gloss` (NULL: none): the glossy reflected ray's share, below.
 *
 * Ks has two jobs in NFF (stage 05): the highlight, Phong's lobe toward a
 * light, and the mirror, the share of the reflected ray.  A point light is
 * never hit by a ray, so its highlight is the only way its reflection
 * shows.  An area light is seen by the reflected ray itself (sharp in a
 * mirror, blurred by gloss), and adding its Phong lobe as well would count
 * its reflection twice: a glossy Ks = 1 surface under a sky-filling light
 * would reflect twice what falls on it.  So the lobe is used only where no
 * reflected ray is traced (below max_depth's last level, or under
 * min_weight), and the reflected ray carries the highlight everywhere else.
 *
 * A glossy reflected ray finds a small bright light only now and then, and
 * then brings back a lot of it: a few bright pixels among dark ones
 * (fireflies), which light samples would have found every time.  Light
 * samples, in turn, are the worse strategy where the lobe is sharp and the
 * light large.  Multiple importance sampling (Veach & Guibas, "Optimally
 * Combining Sampling Techniques for Monte Carlo Rendering", 1995) uses
 * both and weights each by how likely it was to find what it found: with n
 * light samples of density p_l and one reflected ray of density p_lobe,
 * the balance heuristic gives a light sample n p_l / (n p_l + p_lobe) of
 * what it finds and the reflected ray p_lobe / (n p_l + p_lobe) (the
 * tracer's part, through area_light_pdf).  The weights add up to 1 for
 * every direction, so the sum is unbiased, and each strategy's weight is
 * small where it is the noisy one.  So with `gloss` a light sample adds,
 * besides the diffuse part, factor × lobe(wi) Le V / p_l × its weight.
 */
#ifndef RT_AREALIGHT_H
#define RT_AREALIGHT_H

#include <stdbool.h>
#include <stddef.h>

#include "04_shadow_rays/shadow.h"
#include "11_distributed/sampler.h"
#include "hit.h"
#include "query.h"
#include "scene.h"
#include "stats.h"

typedef struct {
    int prim;    /* the emitting primitive */
    double area; /* a polygon's area (a sphere: 0) */
    vec3 n;      /* a polygon's unit normal, that of its first fan triangle */
} area_light;

typedef struct {
    area_light *l;
    int n;
    int *of_prim; /* of_prim[i]: the light of primitive i, or -1 */
} area_lights;

/* A glossy reflected ray leaving the point being lit, which sees the area
 * lights too: the light samples and it share the lights' highlight (below). */
typedef struct {
    vec3 axis;     /* the mirror direction the lobe is about */
    double g;      /* the lobe's exponent, > 0 */
    double factor; /* what the reflected ray brings back is scaled by (Ks; + T at total internal reflection) */
} area_gloss;

typedef struct {
    vec3 x;      /* the point on the light */
    vec3 n;      /* the light's unit normal at x, turned toward p */
    vec3 wi;     /* unit direction from p toward x */
    double dist; /* |x − p| */
    double pdf;  /* of wi, per steradian */
} light_sample;

int area_lights_find(const scene *s, area_lights *out, char *err, size_t errlen);
void area_lights_free(area_lights *al);
bool area_light_sample(const scene *s, const area_light *l, vec3 p, double time, double u, double v,
                       light_sample *ls);
vec3 area_brdf(const material *m, vec3 n, vec3 wo, vec3 wi, bool specular);
double area_light_pdf(const scene *s, const area_lights *al, int prim, vec3 p, double time, vec3 x);
vec3 area_light_direct(const trace_ctx *c, const area_lights *al, const hit *h, ray r, const shadow_opts *o,
                       sampler *sm, int n, bool specular, const area_gloss *gloss, stats *st);

#endif
