/* Stage 11 · Distributed ray tracing
 *
 * Teaches:   one sample = one path of choices (pixel point, lens point,
 *            time, light points, perturbed reflections), the pixel = their
 *            average; stage 05's tree with every sharp ray made fuzzy
 * Slides:    "Other Visual Effects", "Gloss/Translucency", "Depth of Field",
 *            "Shadow Examples", "Motion Blurring"
 * Sources:   Cook, Porter & Carpenter, Distributed Ray Tracing, 1984
 * Builds on: 05_recursive (tracer, optics_reflect, optics_refract, the stop
 *            rules), 04_shadow_rays (shadow_shade), 03_phong (phong_facing),
 *            02_intersections (ray_nearest), 11_distributed (lens, sampler,
 *            area lights, gloss)
 * New:       distributed_trace(), distributed_sample()
 */
#include "distributed.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "02_intersections/intersect.h"
#include "03_phong/phong.h"
#include "05_recursive/optics.h"
#include "11_distributed/gloss.h"

/* The glossy bounce a ray leaves from: where, the density its direction
 * was drawn with, and how many light samples lit that point (arealight.h:
 * if the ray meets an area light, it gets the balance heuristic's share). */
typedef struct {
    vec3 p;
    double pdf;
    int light_samples;
} bounce;

static vec3 trace_ray(const distributed *d, const tracer *tr, ray r, int depth, double weight, sampler *sm,
                      const bounce *from, stats *st);

/* The perfect direction `axis` perturbed by a lobe of exponent g (0: not at
 * all); the weight lobe / pdf, 0 when the ray would leave on the wrong side
 * (the sign of `side` · dir must be positive); *pdf the density it was drawn
 * with (0 for a perfect direction). */
static double perturb(vec3 axis, double g, vec3 side, sampler *sm, vec3 *dir, double *pdf)
{
    *dir = axis;
    *pdf = 0;
    if (g <= 0)
        return 1;
    double u, v;
    sampler_2d(sm, &u, &v);
    *pdf = gloss_perturb(axis, g, u, v, dir);
    if (!(*pdf > 0) || v3_dot(*dir, side) <= 0)
        return 0;
    return gloss_lobe(axis, g, *dir) / *pdf;
}

/* A reflected or transmitted ray from h, as stage 05's spawn: it leaves
 * from the hit moved off the surface to the side it goes, weight × factor. */
static vec3 spawn(const distributed *d, const tracer *tr, bool reflect, const hit *h, vec3 side, vec3 dir,
                  int depth, double weight, double factor, sampler *sm, const bounce *from, stats *st)
{
    ray r = {shadow_origin(h->p, side, tr->shadow.bias), dir, tr->ctx.time};
    st->c[reflect ? ST_REFLECT_RAYS : ST_REFRACT_RAYS]++;
    return v3_scale(trace_ray(d, tr, r, depth, weight * factor, sm, from, st), factor);
}

static vec3 shade(const distributed *d, const tracer *tr, ray r, const hit *h, int depth, double weight,
                  sampler *sm, const bounce *from, stats *st)
{
    const scene *s = tr->ctx.s;
    const material *m = &s->materials[s->prims[h->prim].material];
    if (material_emits(m)) {
        /* The ray has hit a light source.  After a glossy bounce, the
         * light samples there found this light too: its share. */
        if (!from)
            return m->emit;
        double p_light = area_light_pdf(s, &d->lights, h->prim, from->p, tr->ctx.time, h->p);
        return v3_scale(m->emit, from->pdf / (from->pdf + from->light_samples * p_light));
    }

    /* Stage 05's recursion decides first whether a reflected ray goes: if
     * it does, it carries the area lights' highlight (arealight.h). */
    vec3 n, ns;
    phong_facing(h, r, &n, &ns);
    bool entering = v3_dot(h->n, r.d) < 0;
    vec3 t_dir = {0, 0, 0};
    bool deeper = depth < tr->max_depth;
    bool refracts = deeper && m->t > 0 && optics_refract(r.d, ns, entering ? 1 / m->ior : m->ior, &t_dir);
    bool tir = m->t > 0 && !refracts;
    double reflect_factor = m->ks + (tir ? m->t : 0);
    bool reflects = deeper && reflect_factor > 0 && weight * reflect_factor >= tr->min_weight;
    vec3 mirror = optics_reflect(r.d, ns);
    bool glossy = reflects && m->gloss > 0;
    area_gloss gloss = {.axis = mirror, .g = m->gloss, .factor = reflect_factor};
    int light_samples = depth == 1 ? d->light_samples : 1;

    /* Point lights as in stage 04, area lights by their samples. */
    vec3 color = shadow_shade(&tr->ctx, h, r, &tr->shadow, st);
    if (d->lights.n > 0)
        color = v3_add(color, area_light_direct(&tr->ctx, &d->lights, h, r, &tr->shadow, sm, light_samples,
                                                !reflects, glossy ? &gloss : NULL, st));

    /* Each ray perturbed by its lobe. */
    if (reflects) {
        vec3 dir;
        double pdf, w = perturb(mirror, m->gloss, n, sm, &dir, &pdf);
        bounce here = {.p = h->p, .pdf = pdf, .light_samples = light_samples};
        if (w > 0)
            color = v3_add(color, spawn(d, tr, true, h, n, dir, depth + 1, weight, reflect_factor * w, sm,
                                        glossy && d->lights.n > 0 ? &here : NULL, st));
    }
    if (refracts && weight * m->t >= tr->min_weight) {
        vec3 dir;
        double pdf, w = perturb(t_dir, m->translucency, v3_neg(n), sm, &dir, &pdf);
        if (w > 0)
            color = v3_add(color, spawn(d, tr, false, h, v3_neg(n), dir, depth + 1, weight, m->t * w, sm, NULL, st));
    }
    return color;
}

static vec3 trace_ray(const distributed *d, const tracer *tr, ray r, int depth, double weight, sampler *sm,
                      const bounce *from, stats *st)
{
    stats_count_ray(st, depth);
    if (depth == 1)
        st->c[ST_EYE_RAYS]++;
    hit h;
    if (!ray_nearest(&tr->ctx, r, depth == 1 ? tr->cam.hither : 0, INFINITY, &h, st))
        return tr->ctx.s->background;
    if (depth == 1)
        st->c[ST_EYE_HITS]++;
    return shade(d, tr, r, &h, depth, weight, sm, from, st);
}

vec3 distributed_trace(const distributed *d, const tracer *tr, ray r, int depth, double weight, sampler *sm,
                       stats *st)
{
    return trace_ray(d, tr, r, depth, weight, sm, NULL, st);
}

vec3 distributed_sample(const void *ctx, int x, int y, int index, rng *r, stats *st)
{
    const distributed *d = ctx;
    sampler sm;
    sampler_start(&sm, d->sampler, d->spp, d->seed, x, y, index, r);
    /* Every slot is drawn whether used or not, so that one effect switched
     * on or off leaves the others' samples where they were. */
    double fu, fv, lu, lv;
    sampler_2d(&sm, &fu, &fv);
    sampler_2d(&sm, &lu, &lv);
    double tu = sampler_1d(&sm);
    if (d->spp == 1)
        fu = fv = 0.5;
    ray eye = lens_ray(&d->lens, x + fu, y + fv, lu, lv);
    tracer tr = d->tr;
    tr.ctx.time = d->shutter_open + (d->shutter_close - d->shutter_open) * tu;
    eye.time = tr.ctx.time;
    return distributed_trace(d, &tr, eye, 1, 1.0, &sm, st);
}

int distributed_add_options(cli_option *table, int n, distributed_cli *c)
{
    *c = (distributed_cli){.sampler = SAMPLER_SOBOL, .light_samples = 1, .aperture = -1, .focus = -1};
    table[n++] = (cli_option){"sampler", OPT_CHOICE, &c->sampler, "KIND",
                              "how samples are spread: random, stratified or sobol (default: sobol, "
                              "Owen-scrambled)", sampler_names, 0, 0};
    table[n++] = (cli_option){"light-samples", OPT_INT, &c->light_samples, "N",
                              "shadow rays per area light at the eye ray's hit (default 1)", NULL, 1, 4096};
    table[n++] = (cli_option){"aperture", OPT_DOUBLE, &c->aperture, "A",
                              "lens radius in scene units, 0 a pinhole (default: the scene's)", NULL, 0, 1e30};
    table[n++] = (cli_option){"focus", OPT_DOUBLE, &c->focus, "D",
                              "distance of the plane of focus along the view (default: the scene's, else "
                              "|at - from|)", NULL, 1e-300, 1e30};
    table[n++] = (cli_option){"shutter", OPT_STRING, &c->shutter, "OPEN,CLOSE",
                              "the part of the shutter [0, 1] sampled (default 0,1; 0.5,0.5 freezes time)",
                              NULL, 0, 0};
    return n;
}

/* "OPEN,CLOSE" with 0 <= OPEN <= CLOSE <= 1. */
static bool parse_shutter(const char *text, double *open, double *close)
{
    const char *comma = strchr(text, ',');
    if (!comma || comma == text)
        return false;
    char first[64];
    size_t len = (size_t)(comma - text);
    if (len >= sizeof first)
        return false;
    memcpy(first, text, len);
    first[len] = '\0';
    return cli_parse_double(first, 0, 1, open) && cli_parse_double(comma + 1, 0, 1, close) && *open <= *close;
}

int distributed_apply_options(distributed *d, const scene *s, const distributed_cli *c, const char *program,
                              double *aperture, double *focus)
{
    d->sampler = (sampler_kind)c->sampler;
    d->light_samples = c->light_samples;
    d->shutter_open = 0;
    d->shutter_close = 1;
    if (c->shutter && !parse_shutter(c->shutter, &d->shutter_open, &d->shutter_close)) {
        fprintf(stderr, "%s: --shutter: bad value '%s' (expected OPEN,CLOSE with 0 <= OPEN <= CLOSE <= 1)\n"
                        "try '%s --help'\n", program, c->shutter, program);
        return 2;
    }
    *aperture = c->aperture >= 0 ? c->aperture : s->view.aperture;
    *focus = c->focus > 0 ? c->focus : s->view.focus;
    return 0;
}
