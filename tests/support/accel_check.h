/* accel_check.h · test support for the acceleration lessons (08, 09, 10)
 *
 * Included only by *_test.c files, after <criterion/criterion.h>, as
 * "accel_check.h": the Makefile compiles tests with -Itests/support.  It
 * lives with the tests, not in a lesson folder, so an exercise holds only
 * what a student writes and reads; the student's tree (tools/student-release)
 * and the Gradescope zip (tools/autograder) carry tests/support/.  Every
 * structure must answer exactly as the linear search does (common/accel.h:
 * the smallest t, ties to the lowest item), so the check is strict: the same
 * item and the bit-identical t for every ray, and the same any-hit answer.
 *
 *   check_scene_random(cs, seed, nspheres, ntris, spread)
 *        a scene of random spheres and triangles: centres uniform in the
 *        cube [-spread, spread]^3, sizes from 0.01 to 0.3 (a few long thin
 *        triangles among them), items made by surfaces_items_make
 *   check_scene_add_sphere/add_triangle(cs, ...), check_scene_items(cs)
 *        build a scene by hand, then make its items
 *   check_scene_free(cs)
 *   check_against_brute(method, items, seed, nrays)
 *        builds `method` over the items and casts nrays random rays (origins
 *        inside and around the scene box, random directions with some
 *        components exactly 0, t ranges some open-ended, some short) through
 *        it and through accel_none, asserting agreement; returns the number
 *        of rays that hit, so a test can assert that it was not zero.
 *   check_toward_brute(method, items, target, seed, nrays)
 *        the same for rays aimed at a small target box (a cluster that
 *        random rays would rarely find); returns the hits
 *   check_scene_flat(cs, seed, n), check_scene_stadium(cs, seed)
 *        n triangles in the plane z = 0; a teapot in a stadium (500 tiny
 *        spheres in CHECK_TEAPOT, a corner of a 200-unit floor and walls)
 *   check_boxes_make(bs, solids, n, pad), check_box3(x0, y0, z0, x1, y1, z1)
 *        items that are solid boxes (n <= CHECK_MAX_BOXES), for scenes whose
 *        every t is known by hand; pad false gives the structure the boxes
 *        themselves instead of padded ones.  bs->log[0 .. bs->nlog-1] lists
 *        the items a structure asked about, in order; bs->hits = false makes
 *        every box a ghost that is never hit, so a ray is asked about each
 *        box on its way (the order a structure visits its leaves in)
 */
#ifndef RT_ACCEL_CHECK_H
#define RT_ACCEL_CHECK_H

#include <math.h>
#include <string.h>

#include "02_intersections/intersect.h"
#include "07_surfaces/surfaces.h"
#include "08_grid/slab.h"
#include "accel.h"
#include "rng.h"

typedef struct {
    scene s;
    surfaces sf;
    surfaces_items it;
} check_scene;

static inline void check_scene_init(check_scene *cs)
{
    memset(cs, 0, sizeof *cs);
    scene_init(&cs->s);
    material m = {.color = {1, 1, 1}, .kd = 1, .ior = 1};
    cr_assert_eq(scene_add_material(&cs->s, m), 0);
    cs->sf = (surfaces){.s = &cs->s, .implicit = implicit_default_opts()};
}

static inline void check_scene_add_sphere(check_scene *cs, vec3 c, double r)
{
    primitive p = {.kind = PRIM_SPHERE, .u.sphere = {c, r}};
    cr_assert_geq(scene_add_prim(&cs->s, p), 0);
}

static inline void check_scene_add_triangle(check_scene *cs, vec3 a, vec3 b, vec3 c)
{
    int first = cs->s.nverts;
    cr_assert_geq(scene_add_vertex(&cs->s, a, v3(0, 0, 0)), 0);
    cr_assert_geq(scene_add_vertex(&cs->s, b, v3(0, 0, 0)), 0);
    cr_assert_geq(scene_add_vertex(&cs->s, c, v3(0, 0, 0)), 0);
    primitive p = {.kind = PRIM_POLYGON, .u.poly = {first, 3}};
    cr_assert_geq(scene_add_prim(&cs->s, p), 0);
}

/* Call after the last add: prepares polygons and makes the items. */
static inline const accel_items *check_scene_items(check_scene *cs)
{
    intersect_prepare(&cs->s);
    cr_assert_eq(surfaces_items_make(&cs->sf, &cs->it), 0);
    cs->sf.s = &cs->s;
    return &cs->it.items;
}

static inline double check_uniform(rng *g, double lo, double hi)
{
    return lo + (hi - lo) * rng_uniform(g);
}

static inline vec3 check_point(rng *g, double spread)
{
    return v3(check_uniform(g, -spread, spread), check_uniform(g, -spread, spread), check_uniform(g, -spread, spread));
}

static inline const accel_items *check_scene_random(check_scene *cs, uint64_t seed, int nspheres, int ntris,
                                                    double spread)
{
    check_scene_init(cs);
    rng g;
    rng_seed(&g, seed, 54);
    for (int i = 0; i < nspheres; i++)
        check_scene_add_sphere(cs, check_point(&g, spread), check_uniform(&g, 0.01, 0.3));
    for (int i = 0; i < ntris; i++) {
        vec3 c = check_point(&g, spread);
        double size = i % 17 == 0 ? 3 * spread : check_uniform(&g, 0.01, 0.3); /* a few long slivers */
        vec3 a = v3_add(c, v3_scale(check_point(&g, 1), size));
        vec3 b = v3_add(c, v3_scale(check_point(&g, 1), size));
        vec3 d = v3_add(c, v3_scale(check_point(&g, 1), size));
        check_scene_add_triangle(cs, a, b, d);
    }
    return check_scene_items(cs);
}

static inline void check_scene_free(check_scene *cs)
{
    surfaces_items_free(&cs->it);
    scene_free(&cs->s);
}

/* A random direction, sometimes with one or two components exactly zero
 * (rays parallel to cell walls and slabs are where traversals break). */
static inline vec3 check_direction(rng *g)
{
    vec3 d = check_point(g, 1);
    switch (rng_u32(g) % 8) {
    case 0: d.x = 0; break;
    case 1: d.y = 0; d.z = 0; break;
    case 2: d = v3(0, 0, rng_u32(g) % 2 ? 1 : -1); break;
    default: break;
    }
    if (v3_length2(d) == 0)
        d = v3(1, 0, 0);
    return d;
}

static inline int check_against_brute(const accel_method *m, const accel_items *items, uint64_t seed, int nrays)
{
    accel fast, slow;
    cr_assert_eq(accel_build(m, items, &fast), 0, "%s: build failed", m->name);
    cr_assert_eq(accel_build(&accel_none, items, &slow), 0);
    rng g;
    rng_seed(&g, seed, 77);
    vec3 c = v3_scale(v3_add(items->bounds.lo, items->bounds.hi), 0.5);
    vec3 e = v3_sub(items->bounds.hi, items->bounds.lo);
    double size = e.x > e.y ? (e.x > e.z ? e.x : e.z) : (e.y > e.z ? e.y : e.z);
    int hits = 0;
    stats st;
    memset(&st, 0, sizeof st);
    for (int k = 0; k < nrays; k++) {
        /* Origins from well inside the box to a box's size outside it. */
        ray r = {v3_add(c, v3_scale(check_point(&g, 1), size * (k % 3 == 0 ? 0.4 : 1.2))), check_direction(&g), 0};
        double t_min = k % 5 == 0 ? 0.1 * size : 1e-9;
        double t_max = k % 7 == 0 ? 0.5 * size : INFINITY;
        hit hf, hs;
        memset(&hf, 0, sizeof hf);
        memset(&hs, 0, sizeof hs);
        bool f = accel_nearest(&fast, r, t_min, t_max, &hf, &st);
        bool b = accel_nearest(&slow, r, t_min, t_max, &hs, &st);
        cr_assert_eq(f, b, "%s, seed %llu, ray %d: hit %d, brute force %d", m->name, (unsigned long long)seed, k, f,
                     b);
        if (b) {
            hits++;
            cr_assert_eq(hf.prim, hs.prim, "%s, seed %llu, ray %d: primitive %d, brute force %d", m->name,
                         (unsigned long long)seed, k, hf.prim, hs.prim);
            cr_assert(hf.t == hs.t, "%s, seed %llu, ray %d: t %.17g, brute force %.17g", m->name,
                      (unsigned long long)seed, k, hf.t, hs.t);
        }
        bool fa = accel_any(&fast, r, t_min, t_max, &st);
        cr_assert_eq(fa, b, "%s, seed %llu, ray %d: any-hit %d, brute force %d", m->name, (unsigned long long)seed,
                     k, fa, b);
    }
    accel_free(&fast);
    accel_free(&slow);
    return hits;
}

/* Rays from anywhere in the scene's box (or in the target) toward the
 * target box, through `m` and through accel_none, asserting agreement as
 * check_against_brute does, whose rays rarely find a small cluster; returns
 * the number of hits. */
static inline int check_toward_brute(const accel_method *m, const accel_items *items, aabb target, uint64_t seed, int nrays)
{
    accel fast, slow;
    cr_assert_eq(accel_build(m, items, &fast), 0);
    cr_assert_eq(accel_build(&accel_none, items, &slow), 0);
    rng g;
    rng_seed(&g, seed, 5);
    stats st;
    memset(&st, 0, sizeof st);
    int hits = 0;
    for (int k = 0; k < nrays; k++) {
        aabb b = k % 2 ? items->bounds : target;
        vec3 o = v3(check_uniform(&g, b.lo.x, b.hi.x), check_uniform(&g, b.lo.y, b.hi.y),
                    check_uniform(&g, b.lo.z, b.hi.z));
        vec3 p = v3(check_uniform(&g, target.lo.x, target.hi.x), check_uniform(&g, target.lo.y, target.hi.y),
                    check_uniform(&g, target.lo.z, target.hi.z));
        ray r = {o, v3_sub(p, o), 0};
        hit hf, hs;
        bool f = accel_nearest(&fast, r, 1e-9, INFINITY, &hf, &st);
        bool s = accel_nearest(&slow, r, 1e-9, INFINITY, &hs, &st);
        cr_assert_eq(f, s, "ray %d: hit %d, brute force %d", k, f, s);
        if (s) {
            hits++;
            cr_assert(hf.prim == hs.prim && hf.t == hs.t, "ray %d: prim %d t %.17g, brute force %d %.17g", k,
                      hf.prim, hf.t, hs.prim, hs.t);
        }
        cr_assert_eq(accel_any(&fast, r, 1e-9, INFINITY, &st), s, "ray %d: any-hit", k);
    }
    accel_free(&fast);
    accel_free(&slow);
    return hits;
}

/* ---------------------------------------------------------------- scenes shared by the tests */

/* n random triangles in the plane z = 0 (boxes as thin as the padding). */
static inline const accel_items *check_scene_flat(check_scene *cs, uint64_t seed, int n)
{
    check_scene_init(cs);
    rng g;
    rng_seed(&g, seed, 1);
    for (int i = 0; i < n; i++) {
        vec3 c = v3(check_uniform(&g, -3, 3), check_uniform(&g, -3, 3), 0);
        vec3 a = v3_add(c, v3(check_uniform(&g, -.3, .3), check_uniform(&g, -.3, .3), 0));
        vec3 b = v3_add(c, v3(check_uniform(&g, -.3, .3), check_uniform(&g, -.3, .3), 0));
        check_scene_add_triangle(cs, c, a, b);
    }
    return check_scene_items(cs);
}

/* Haines' "teapot in a stadium": a floor and two walls 200 units across,
 * and 500 tiny spheres packed into CHECK_TEAPOT, a unit cube in a corner. */
#define CHECK_TEAPOT ((aabb){{98, 98, 0}, {99, 99, 1}})
static inline const accel_items *check_scene_stadium(check_scene *cs, uint64_t seed)
{
    check_scene_init(cs);
    check_scene_add_triangle(cs, v3(-100, -100, 0), v3(100, -100, 0), v3(100, 100, 0));
    check_scene_add_triangle(cs, v3(-100, -100, 0), v3(100, 100, 0), v3(-100, 100, 0));
    check_scene_add_triangle(cs, v3(-100, 100, 0), v3(100, 100, 0), v3(100, 100, 50));
    check_scene_add_triangle(cs, v3(100, -100, 0), v3(100, 100, 0), v3(100, 100, 50));
    rng g;
    rng_seed(&g, seed, 1);
    for (int i = 0; i < 500; i++)
        check_scene_add_sphere(cs, v3(check_uniform(&g, 98, 99), check_uniform(&g, 98, 99), check_uniform(&g, 0, 1)),
                               check_uniform(&g, 0.01, 0.05));
    return check_scene_items(cs);
}

/* ---------------------------------------------------------------- box items */

/* Items that are boxes, hit where the ray enters them, or leaves them when
 * it starts inside (a hollow box).  Their accel box is the box widened by
 * accel_pad as the contract asks, or (pad false) the box itself, for the
 * tests that need a ray lying exactly in a face of a node.  The test logs
 * every item it is asked about. */
#define CHECK_MAX_BOXES 128
#define CHECK_MAX_LOG 64
typedef struct {
    aabb solid[CHECK_MAX_BOXES]; /* the geometry */
    aabb box[CHECK_MAX_BOXES];   /* what the structure sees */
    bool hits;                   /* false: ghosts, asked about but never hit */
    int log[CHECK_MAX_LOG];      /* the items asked about, in order (the first CHECK_MAX_LOG) */
    int nlog;
    accel_items items;
} check_boxes;

static inline bool check_box_test(const void *ctx, int item, ray r, double t_min, double t_max, accel_hit *ah, stats *st)
{
    check_boxes *bs = (check_boxes *)ctx; /* the test's own, writable object: the log */
    st->c[ST_ISECT_TESTS]++;
    if (bs->nlog < CHECK_MAX_LOG)
        bs->log[bs->nlog++] = item;
    if (!bs->hits)
        return false;
    double t0 = -INFINITY, t1 = INFINITY;
    if (!slab_clip(bs->solid[item], r.o, v3(1 / r.d.x, 1 / r.d.y, 1 / r.d.z), &t0, &t1))
        return false;
    double t = t0 > t_min ? t0 : t1;
    if (!(t > t_min && t < t_max))
        return false;
    ah->h.t = t;
    ah->h.prim = item;
    ah->pending = false;
    return true;
}

static inline const accel_items *check_boxes_make(check_boxes *bs, const aabb *solids, int n, bool pad)
{
    cr_assert_leq(n, CHECK_MAX_BOXES);
    aabb all = aabb_empty();
    for (int i = 0; i < n; i++)
        all = aabb_union(all, solids[i]);
    aabb bounds = aabb_empty();
    for (int i = 0; i < n; i++) {
        bs->solid[i] = solids[i];
        bs->box[i] = pad ? accel_pad(solids[i], all) : solids[i];
        bounds = aabb_union(bounds, bs->box[i]);
    }
    bs->hits = true;
    bs->nlog = 0;
    bs->items = (accel_items){.n = n, .box = bs->box, .test = check_box_test, .ctx = bs, .bounds = bounds};
    return &bs->items;
}

static inline aabb check_box3(double x0, double y0, double z0, double x1, double y1, double z1)
{
    return (aabb){v3(x0, y0, z0), v3(x1, y1, z1)};
}

#endif
