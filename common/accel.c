/* accel.c · the shared side of acceleration structures: the tie rule, boxes,
 * the linear search, building and timing, --accel, --stats figures
 *
 * Plumbing: what a structure does is in its lesson (08_grid, 09_bvh,
 * 10_kdtree); what every structure must agree on is here, so that a stage
 * can swap one for another and get the same image.
 */
#if defined(__linux__)
#define _DEFAULT_SOURCE /* madvise */
#endif
#include "accel.h"

#include <assert.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#if defined(__linux__)
#include <sys/mman.h>
#endif

/* ---------------------------------------------------------------- the tie rule */

bool accel_try(const accel_items *items, int item, ray r, double t_min, accel_hit *ah, stats *st)
{
    accel_hit c;
    if (!items->test(items->ctx, item, r, t_min, accel_t_end(ah), &c, st))
        return false;
    if (ah->item >= 0 && !(c.h.t < ah->h.t || (c.h.t == ah->h.t && item < ah->item)))
        return false;
    c.item = item;
    *ah = c;
    return true;
}

bool accel_try_any(const accel_items *items, int item, ray r, double t_min, double t_max, stats *st)
{
    accel_hit c;
    return items->test(items->ctx, item, r, t_min, t_max, &c, st);
}

/* ---------------------------------------------------------------- memory */

void *accel_alloc(size_t bytes)
{
    const size_t line = 64, huge = (size_t)2 << 20;
    if (bytes < huge)
        return aligned_alloc(line, (bytes + line - 1) / line * line);
    size_t size = (bytes + huge - 1) / huge * huge;
    void *p = aligned_alloc(huge, size);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (p)
        madvise(p, size, MADV_HUGEPAGE); /* only advice: it may be refused, and then nothing changes */
#endif
    return p;
}

/* ---------------------------------------------------------------- boxes */

aabb aabb_empty(void)
{
    return (aabb){v3(INFINITY, INFINITY, INFINITY), v3(-INFINITY, -INFINITY, -INFINITY)};
}

bool aabb_is_empty(aabb b)
{
    return !(b.lo.x <= b.hi.x && b.lo.y <= b.hi.y && b.lo.z <= b.hi.z);
}

aabb aabb_union(aabb a, aabb b)
{
    return (aabb){v3_min(a.lo, b.lo), v3_max(a.hi, b.hi)};
}

double aabb_area(aabb b)
{
    if (aabb_is_empty(b))
        return 0;
    vec3 e = v3_sub(b.hi, b.lo);
    return 2 * (e.x * e.y + e.y * e.z + e.z * e.x);
}

static double max_abs(aabb b)
{
    double m = 0;
    const double c[6] = {b.lo.x, b.lo.y, b.lo.z, b.hi.x, b.hi.y, b.hi.z};
    for (int k = 0; k < 6; k++)
        if (isfinite(c[k]) && fabs(c[k]) > m)
            m = fabs(c[k]);
    return m;
}

aabb accel_pad(aabb b, aabb scale)
{
    if (aabb_is_empty(b))
        return b;
    /* A slab test computes (lo − o)/d with a relative error of a few ulps of
     * the coordinates involved; a margin of 1e-9 of the scene's largest
     * coordinate is millions of ulps, and far below anything visible. */
    double m = ACCEL_PAD * (max_abs(scale) > max_abs(b) ? max_abs(scale) : max_abs(b));
    if (m == 0)
        m = ACCEL_PAD;
    vec3 pad = v3(m, m, m);
    return (aabb){v3_sub(b.lo, pad), v3_add(b.hi, pad)};
}

/* ---------------------------------------------------------------- none */

static void *none_build(const accel_items *items, const void *params, accel_info *info)
{
    (void)params;
    static char token; /* nothing to build, but NULL means out of memory */
    info->nodes = info->leaves = 1;
    info->refs = items->n;
    info->empty = items->n == 0;
    snprintf(info->shape, sizeof info->shape, "one list of %d items", items->n);
    return &token;
}

static bool none_nearest(const void *structure, const accel_items *items, ray r, double t_min, double t_max,
                         accel_hit *ah, stats *st)
{
    (void)structure;
    (void)t_max; /* already in ah->h.t */
    st->c[ST_TRAVERSAL_STEPS]++;
    for (int i = 0; i < items->n; i++)
        accel_try(items, i, r, t_min, ah, st);
    return ah->item >= 0;
}

static bool none_any(const void *structure, const accel_items *items, ray r, double t_min, double t_max, stats *st)
{
    (void)structure;
    st->c[ST_TRAVERSAL_STEPS]++;
    for (int i = 0; i < items->n; i++)
        if (accel_try_any(items, i, r, t_min, t_max, st))
            return true;
    return false;
}

static void none_destroy(void *structure)
{
    (void)structure;
}

const accel_method accel_none = {"none", "02_intersections", none_build, none_nearest, none_any, none_destroy,
                                 NULL};

/* ---------------------------------------------------------------- building and asking */

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int accel_build(const accel_method *m, const accel_items *items, accel *out)
{
    memset(out, 0, sizeof *out);
    out->method = *m;
    out->items = items;
    double t0 = now_s();
    out->structure = m->build(items, m->params, &out->info);
    out->info.build_s = now_s() - t0;
    if (!out->structure) {
        fprintf(stderr, "%s: out of memory building the %s structure over %d items\n", m->stage, m->name, items->n);
        return 1;
    }
    return 0;
}

void accel_free(accel *a)
{
    if (a->structure && a->method.destroy)
        a->method.destroy(a->structure);
    a->structure = NULL;
}

bool accel_nearest(const void *ctx, ray r, double t_min, double t_max, hit *h, stats *st)
{
    const accel *a = ctx;
    accel_hit ah;
    accel_hit_init(&ah, t_max);
    st->c[ST_QUERIES]++;
    if (!a->method.nearest(a->structure, a->items, r, t_min, t_max, &ah, st) || ah.item < 0)
        return false;
    if (ah.pending && a->items->describe)
        a->items->describe(a->items->ctx, r, &ah);
    *h = ah.h;
    return true;
}

bool accel_any(const void *ctx, ray r, double t_min, double t_max, stats *st)
{
    const accel *a = ctx;
    st->c[ST_QUERIES]++;
    return a->method.any(a->structure, a->items, r, t_min, t_max, st);
}

scene_query accel_query(const accel *a)
{
    return (scene_query){.nearest = accel_nearest, .any = accel_any, .ctx = a};
}

/* ---------------------------------------------------------------- --accel */

static const char *const ACCEL_NAMES[] = {"none", "grid", "hgrid", "octree", "bvh", "kdtree", "auto", NULL};
static const char *const ACCEL_STAGE[] = {"02_intersections", "08_grid", "08_grid", "10_kdtree",
                                          "09_bvh",           "10_kdtree", ""};
enum { CHOICE_AUTO = 6 };

int accel_add_options(cli_option *table, int n, accel_cli *c)
{
    c->choice = CHOICE_AUTO;
    table[n++] = (cli_option){"accel", OPT_CHOICE, &c->choice, "K",
                              "acceleration structure: none, grid, hgrid, octree, bvh, kdtree or auto (default "
                              "auto: none for tiny scenes, else the stage's own)",
                              ACCEL_NAMES, 0, 0};
    return n;
}

int accel_apply_options(const accel_cli *c, const accel_method *const *methods, int n, int item_count,
                        const char *program, const accel_method **out)
{
    if (c->choice == CHOICE_AUTO) {
        /* A structure costs a build and a traversal; below a handful of
         * items testing them all is cheaper (measured by tools/accel-crossover:
         * README, "Acceleration structures"). */
        *out = item_count < ACCEL_AUTO_MIN_ITEMS ? &accel_none : methods[n - 1];
        return 0;
    }
    const char *name = ACCEL_NAMES[c->choice];
    if (strcmp(name, "none") == 0) {
        *out = &accel_none;
        return 0;
    }
    for (int i = 0; i < n; i++)
        if (strcmp(methods[i]->name, name) == 0) {
            *out = methods[i];
            return 0;
        }
    fprintf(stderr, "%s: --accel %s: the %s is introduced in stage %s\ntry '%s --help'\n", program, name, name,
            ACCEL_STAGE[c->choice], program);
    return 2;
}

void accel_info_tree_shape(accel_info *info, int max_depth, int n_items)
{
    snprintf(info->shape, sizeof info->shape, "%ld leaves (%ld empty), depth %d of %d, %.2f refs per item",
             info->leaves, info->empty, info->depth, max_depth, n_items ? (double)info->refs / n_items : 0.0);
}

int accel_info_json(const accel *a, double trace_s, const stats *st, char *buf, size_t n)
{
    double rays = (double)st->c[ST_QUERIES];
    double per = rays > 0 ? 1 / rays : 0;
    const accel_info *f = &a->info;
    int k = snprintf(buf, n,
                     "\"accel\": {\"method\": \"%s\", \"build_s\": %.6f, \"trace_s\": %.6f, \"nodes\": %ld, "
                     "\"leaves\": %ld, \"empty_leaves\": %ld, \"refs\": %ld, \"refs_per_item\": %.4g, "
                     "\"depth\": %d, \"cost\": %.6g, \"shape\": \"%s\", \"queries\": %.0f, "
                     "\"tests_per_ray\": %.4g, \"steps_per_ray\": %.4g}",
                     a->method.name, f->build_s, trace_s, f->nodes, f->leaves, f->empty, f->refs,
                     a->items->n ? (double)f->refs / a->items->n : 0.0, f->depth, f->cost, f->shape, rays,
                     (double)st->c[ST_ISECT_TESTS] * per, (double)st->c[ST_TRAVERSAL_STEPS] * per);
    return k >= 0 && (size_t)k < n ? 0 : -1;
}

void accel_offer_add(accel_offer *o, const accel_method *m, const void *params)
{
    /* A stage offers a handful: more is a mistake in its main, not input. */
    assert(o->nmethods < ACCEL_OFFER_MAX_METHODS && o->noptions <= ACCEL_OFFER_MAX_OPTIONS);
    o->methods[o->nmethods] = *m;
    o->methods[o->nmethods++].params = params;
}
