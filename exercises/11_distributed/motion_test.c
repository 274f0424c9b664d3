/* Known answers for motion.c: the swept box of a moving primitive is exactly
 * the union of its two ends; a moving sphere, triangle or box is hit at time
 * t exactly where a still one placed at its position at t is hit (the same
 * t, point and normal), through the linear search over the items and
 * through every acceleration structure of stages 08–10; a moving triangle
 * leaves the structures' triangle fast path; a scene without motion is
 * answered bit for bit as stage 07's items answer it; and a ball crossing a
 * pixel covers it for the fraction of the shutter the geometry says. */
#include <criterion/criterion.h>
#include <criterion/logging.h>
#include <math.h>
#include <string.h>

#include "02_intersections/intersect.h"
#include "07_surfaces/polyhedron.h"
#include "08_grid/grid.h"
#include "08_grid/hgrid.h"
#include "09_bvh/bvh.h"
#include "10_kdtree/kdtree.h"
#include "10_kdtree/octree.h"
#include "11_distributed/arealight.h"
#include "11_distributed/motion.h"
#include "rng.h"
#include "testing.h"

#define EPS 1e-12
#define SEED 20250611u

/* The linear search over the items first: every structure must agree with it. */
static const accel_method *const METHODS[] = {&accel_none,  &grid_method,   &hgrid_method, &bvh_binary_method,
                                              &bvh_wide_method, &octree_method, &kdtree_method};
#define NMETHODS 7

/* A scene's items, moved, under one structure.  Built in place: the items
 * point at each other, so a world is never copied. */
typedef struct {
    surfaces sf;
    surfaces_items it;
    motion_items mi;
    accel a;
} world;

static void world_make(world *w, scene *s, const accel_method *m)
{
    intersect_prepare(s);
    w->sf = (surfaces){.s = s};
    cr_assert_eq(surfaces_items_make(&w->sf, &w->it), 0);
    cr_assert_eq(motion_items_make(&w->it, &w->mi), 0);
    cr_assert_eq(accel_build(m, &w->mi.items, &w->a), 0, "building %s", m->name);
}

static void world_free(world *w)
{
    accel_free(&w->a);
    motion_items_free(&w->mi);
    surfaces_items_free(&w->it);
}

static stats st;

static bool world_nearest(const world *w, ray r, hit *h) { return accel_nearest(&w->a, r, 0, INFINITY, h, &st); }

static int add_material(scene *s)
{
    material m = {.color = {1, 1, 1}, .kd = 1};
    int i = scene_add_material(s, m);
    cr_assert_geq(i, 0);
    return i;
}

static int add_sphere(scene *s, vec3 c, double r, vec3 motion)
{
    primitive p = {.kind = PRIM_SPHERE, .u.sphere = {c, r}, .motion = motion};
    int i = scene_add_prim(s, p);
    cr_assert_geq(i, 0);
    return i;
}

static int add_triangle(scene *s, vec3 a, vec3 b, vec3 c, vec3 motion)
{
    int first = s->nverts;
    cr_assert_geq(scene_add_vertex(s, a, v3(0, 0, 0)), 0);
    cr_assert_geq(scene_add_vertex(s, b, v3(0, 0, 0)), 0);
    cr_assert_geq(scene_add_vertex(s, c, v3(0, 0, 0)), 0);
    primitive p = {.kind = PRIM_POLYGON, .u.poly = {first, 3}, .motion = motion};
    int i = scene_add_prim(s, p);
    cr_assert_geq(i, 0);
    return i;
}

/* A box lo..hi as a polyhedron: a stage 07 kind, whose test fills in the
 * hit itself (no `describe` step), unlike stage 02's kinds. */
static int add_box(scene *s, vec3 lo, vec3 hi, vec3 motion)
{
    halfspace h[6];
    polyhedron_box(lo, hi, h);
    int first = s->nplanes;
    for (int k = 0; k < 6; k++)
        cr_assert_geq(scene_add_halfspace(s, h[k]), 0);
    primitive p = {.kind = PRIM_POLYHEDRON, .u.polyhedron = {first, 6}, .motion = motion};
    int i = scene_add_prim(s, p);
    cr_assert_geq(i, 0);
    return i;
}

/* Small still spheres around the scene, so that the trees have inner nodes
 * and the grids more than one cell. */
static void add_distractors(scene *s, rng *r)
{
    for (int i = 0; i < 24; i++) {
        double a = 2 * RT_PI * i / 24;
        vec3 c = v3(9 * cos(a), 9 * sin(a), 6 * rng_uniform(r) - 3);
        add_sphere(s, c, 0.2 + 0.3 * rng_uniform(r), v3(0, 0, 0));
    }
}

static vec3 random_unit(rng *r)
{
    double z = 2 * rng_uniform(r) - 1, phi = 2 * RT_PI * rng_uniform(r);
    double s = sqrt(fmax(0, 1 - z * z));
    return v3(s * cos(phi), s * sin(phi), z);
}

static void assert_same_hit(bool got_hit, const hit *got, bool want_hit, const hit *want, const char *what, int ray_no,
                            double time)
{
    cr_assert_eq(got_hit, want_hit, "%s, ray %d at time %g: hit %d, the still scene %d", what, ray_no, time, got_hit,
                 want_hit);
    if (!want_hit)
        return;
    cr_assert_eq(got->prim, want->prim, "%s, ray %d: hit primitive %d, the still scene %d", what, ray_no, got->prim,
                 want->prim);
    cr_assert(fabs(got->t - want->t) <= EPS, "%s, ray %d at time %g: t %.17g, the still scene %.17g", what, ray_no,
              time, got->t, want->t);
    assert_vec3_eq(got->p, want->p);
    assert_vec3_eq(got->n, want->n);
    assert_vec3_eq(got->ns, want->ns);
}

/* n doubles, bit for bit (−0 is not +0 here) */
static bool same_bits(const double *a, const double *b, int n) { return memcmp(a, b, sizeof *a * (size_t)n) == 0; }

/* ---------------------------------------------------------------- the swept box */

Test(motion, bounds_are_the_union_of_the_box_at_both_ends)
{
    const aabb b = {{-1, 0, 2}, {1, 3, 4}};
    const vec3 motions[] = {{2, -1, 0.5}, {-3, 0, 0}, {0, 0, 0}, {0.25, 4, -8}};
    for (int k = 0; k < 4; k++) {
        vec3 m = motions[k];
        aabb got = motion_bounds(m, b);
        /* The union of b and b + m, component by component (exact sums). */
        aabb want = {v3_min(b.lo, v3_add(b.lo, m)), v3_max(b.hi, v3_add(b.hi, m))};
        assert_box_eq(got.lo, got.hi, want.lo, want.hi);
        /* ... which holds the box at every moment between. */
        for (int i = 0; i <= 16; i++) {
            vec3 at = v3_scale(m, i / 16.0);
            vec3 lo = v3_add(b.lo, at), hi = v3_add(b.hi, at);
            cr_assert(got.lo.x <= lo.x && got.lo.y <= lo.y && got.lo.z <= lo.z && got.hi.x >= hi.x &&
                          got.hi.y >= hi.y && got.hi.z >= hi.z,
                      "motion %d: the box at time %g sticks out of the swept box", k, i / 16.0);
        }
    }
}

Test(motion, items_of_moving_primitives_have_swept_boxes_and_no_fast_path)
{
    scene s;
    scene_init(&s);
    add_material(&s);
    vec3 m = v3(3, -1, 0.5);
    int still_tri = add_triangle(&s, v3(0, 0, 0), v3(1, 0, 0), v3(0, 1, 0), v3(0, 0, 0));
    int moving_tri = add_triangle(&s, v3(0, 0, 2), v3(1, 0, 2), v3(0, 1, 2), m);
    int moving_sphere = add_sphere(&s, v3(5, 5, 5), 1, m);
    world w;
    world_make(&w, &s, &accel_none);
    cr_assert_eq(w.mi.moving, 2);
    cr_assert_eq(w.mi.items.n, 3);
    cr_assert_not_null(w.mi.items.tri.corners);
    cr_assert_not_null(w.mi.items.tri.corners[still_tri], "a still triangle keeps the fast path");
    cr_assert_null(w.mi.items.tri.corners[moving_tri], "a moving triangle must leave the fast path");
    cr_assert_null(w.mi.items.tri.corners[moving_sphere]);
    for (int i = 0; i < 3; i++) {
        aabb in = w.it.items.box[i], out = w.mi.items.box[i];
        aabb want = i == still_tri ? in : motion_bounds(m, in);
        assert_box_eq(out.lo, out.hi, want.lo, want.hi);
    }
    aabb all = aabb_union(aabb_union(w.mi.items.box[0], w.mi.items.box[1]), w.mi.items.box[2]);
    assert_box_eq(w.mi.items.bounds.lo, w.mi.items.bounds.hi, all.lo, all.hi);
    world_free(&w);
    scene_free(&s);
}

/* ---------------------------------------------------------------- moving = the ray moved back */

/* The moving scene: a sphere, a triangle and a box, each moving its own way,
 * among still spheres; `still` is the same scene with nothing moving, its
 * three primitives put where the moving ones are at `time`. */
#define NMOVING 3
static const vec3 MOTION[NMOVING] = {{2, 1, -0.5}, {-1.5, 2, 1}, {0.5, -2.5, 3}};
static const vec3 SPHERE_C = {0.5, -0.25, 1};
static const double SPHERE_R = 0.75;
static const vec3 TRI[3] = {{3, -1, 0}, {5, -0.5, 0.5}, {3.5, 1.5, -0.5}};
static const vec3 BOX_LO = {-5, -1, -1}, BOX_HI = {-3.5, 0.5, 0.25};

static void build_moving(scene *s, rng *r, bool moving)
{
    scene_init(s);
    add_material(s);
    add_sphere(s, SPHERE_C, SPHERE_R, moving ? MOTION[0] : v3(0, 0, 0));
    add_triangle(s, TRI[0], TRI[1], TRI[2], moving ? MOTION[1] : v3(0, 0, 0));
    add_box(s, BOX_LO, BOX_HI, moving ? MOTION[2] : v3(0, 0, 0));
    add_distractors(s, r);
}

static void place_still(scene *s, double time)
{
    s->prims[0].u.sphere.center = v3_add(SPHERE_C, v3_scale(MOTION[0], time));
    for (int k = 0; k < 3; k++)
        s->verts[s->prims[1].u.poly.first + k] = v3_add(TRI[k], v3_scale(MOTION[1], time));
    halfspace h[6];
    polyhedron_box(v3_add(BOX_LO, v3_scale(MOTION[2], time)), v3_add(BOX_HI, v3_scale(MOTION[2], time)), h);
    memcpy(&s->planes[s->prims[2].u.polyhedron.first], h, sizeof h);
    intersect_prepare(s);
}

/* A point of moving primitive k (or just off it) at `time`. */
static vec3 target(int k, double time, rng *r)
{
    vec3 at = v3_scale(MOTION[k], time);
    if (k == 0)
        return v3_add(v3_add(SPHERE_C, at), v3_scale(random_unit(r), 1.1 * SPHERE_R * rng_uniform(r)));
    if (k == 1) {
        /* barycentric coordinates a little beyond the triangle now and then */
        double b = 1.2 * rng_uniform(r) - 0.1, c = (1.1 - b) * rng_uniform(r) - 0.05;
        vec3 p = v3_add(v3_scale(TRI[0], 1 - b - c), v3_add(v3_scale(TRI[1], b), v3_scale(TRI[2], c)));
        return v3_add(p, at);
    }
    vec3 u = v3(rng_uniform(r), rng_uniform(r), rng_uniform(r));
    vec3 p = v3_add(BOX_LO, v3_mul(v3_sub(BOX_HI, BOX_LO), v3_add(v3_scale(u, 1.2), v3(-0.1, -0.1, -0.1))));
    return v3_add(p, at);
}

Test(motion, moving_primitives_are_hit_where_still_ones_stand_at_the_ray_time)
{
    /* Sphere (the t of stage 02's test, the point and normal from describe),
     * triangle (not on the fast path), box (a stage 07 solid whose test
     * fills in the point itself): the same hit as the still scene's, by
     * stage 07's linear search, for every structure. */
    for (int mth = 0; mth < NMETHODS; mth++) {
        rng r;
        rng_seed(&r, SEED, 1);
        scene moving, still;
        build_moving(&moving, &r, true);
        rng_seed(&r, SEED, 1);
        build_moving(&still, &r, false);
        world w;
        world_make(&w, &moving, METHODS[mth]);
        surfaces still_sf = {.s = &still};
        int hits[NMOVING] = {0};
        for (int i = 0; i < 3000; i++) {
            int k = i % NMOVING;
            double time = rng_uniform(&r);
            vec3 aim = target(k, time, &r);
            vec3 from = v3_add(aim, v3_scale(random_unit(&r), 12));
            ray ray_ = {from, v3_normalize(v3_sub(aim, from)), time};
            place_still(&still, time);
            hit got, want;
            bool got_hit = world_nearest(&w, ray_, &got);
            bool want_hit = surfaces_nearest(&still_sf, ray_, 0, INFINITY, &want, &st);
            assert_same_hit(got_hit, &got, want_hit, &want, METHODS[mth]->name, i, time);
            hits[k] += want_hit && want.prim == k;
        }
        cr_log_info("motion: %s: 1000 rays at each moving primitive: %d, %d, %d hit it", METHODS[mth]->name, hits[0],
                    hits[1], hits[2]);
        for (int k = 0; k < NMOVING; k++)
            cr_assert_gt(hits[k], 500, "%s: only %d rays hit moving primitive %d", METHODS[mth]->name, hits[k], k);
        world_free(&w);
        scene_free(&moving);
        scene_free(&still);
    }
}

Test(motion, a_scene_without_motion_is_answered_as_stage_07_answers_it)
{
    /* Bit for bit: the same items, the same tests, the fast path kept. */
    rng r;
    rng_seed(&r, SEED, 2);
    scene s;
    build_moving(&s, &r, false);
    world w;
    world_make(&w, &s, &bvh_wide_method);
    cr_assert_eq(w.mi.moving, 0);
    for (int i = 0; i < w.it.items.n; i++)
        cr_assert(w.mi.items.tri.corners[i] == w.it.items.tri.corners[i], "item %d's fast path changed", i);
    accel plain;
    cr_assert_eq(accel_build(&bvh_wide_method, &w.it.items, &plain), 0);
    for (int i = 0; i < 3000; i++) {
        vec3 aim = target(i % NMOVING, 0, &r);
        vec3 from = v3_add(aim, v3_scale(random_unit(&r), 12));
        ray ray_ = {from, v3_normalize(v3_sub(aim, from)), rng_uniform(&r)};
        hit a, b;
        bool ha = world_nearest(&w, ray_, &a), hb = accel_nearest(&plain, ray_, 0, INFINITY, &b, &st);
        cr_assert_eq(ha, hb, "ray %d", i);
        if (!ha)
            continue;
        /* field by field (a struct's padding is not part of the answer) */
        cr_assert(a.prim == b.prim && same_bits(&a.t, &b.t, 1) && same_bits(&a.p.x, &b.p.x, 3) &&
                      same_bits(&a.n.x, &b.n.x, 3) && same_bits(&a.ns.x, &b.ns.x, 3),
                  "ray %d: a different hit: prim %d/%d t %a/%a p (%a %a %a)/(%a %a %a)", i, a.prim, b.prim, a.t, b.t,
                  a.p.x, a.p.y, a.p.z, b.p.x, b.p.y, b.p.z);
    }
    accel_free(&plain);
    world_free(&w);
    scene_free(&s);
}

/* ---------------------------------------------------------------- motion blur */

Test(motion, a_ball_moving_across_a_pixel_covers_it_for_the_analytic_fraction_of_the_shutter)
{
    /* The eye ray x = 0, y = 0.6 along +z; a ball of radius 1 whose centre
     * runs along y = 0, z = 0 from x = −1.5 at time 0 by 5 over the
     * shutter.  The ray is inside its silhouette when the centre is within
     * √(1 − 0.6²) = 0.8 of x = 0: t in ((1.5 − 0.8) / 5, (1.5 + 0.8) / 5) =
     * (0.14, 0.46), 0.32 of the shutter.  Every structure must agree with
     * the linear search ray for ray: a box that ignored the motion would hide
     * the ball from the ray (at time 0 it is 1.5 off it). */
    const double lo = 0.14, hi = 0.46, want = hi - lo;
    const int n = 100000;
    rng r;
    rng_seed(&r, SEED, 3);
    scene s;
    scene_init(&s);
    add_material(&s);
    int ball = add_sphere(&s, v3(-1.5, 0, 0), 1, v3(5, 0, 0));
    add_distractors(&s, &r);
    world w[NMETHODS];
    for (int k = 0; k < NMETHODS; k++)
        world_make(&w[k], &s, METHODS[k]);
    int covered = 0;
    for (int i = 0; i < n; i++) {
        double time = rng_uniform(&r);
        ray ray_ = {{0, 0.6, -10}, {0, 0, 1}, time};
        hit h0;
        bool hit0 = world_nearest(&w[0], ray_, &h0) && h0.prim == ball;
        covered += hit0;
        /* Away from the ends of the interval (rounding), the geometry decides. */
        if (time < lo - 1e-9 || time > hi + 1e-9)
            cr_assert(!hit0, "time %.9f: the ball is off the ray, but it was hit", time);
        else if (time > lo + 1e-9 && time < hi - 1e-9)
            cr_assert(hit0, "time %.9f: the ball covers the ray, but it was missed", time);
        for (int k = 1; k < NMETHODS; k++) {
            hit h;
            bool hk = world_nearest(&w[k], ray_, &h) && h.prim == ball;
            cr_assert_eq(hk, hit0, "%s disagrees with the linear search at time %.9f", METHODS[k]->name, time);
            if (hk)
                cr_assert(h.t == h0.t, "%s: t %.17g, the linear search %.17g", METHODS[k]->name, h.t, h0.t);
        }
    }
    double fraction = (double)covered / n, se = sqrt(want * (1 - want) / n);
    cr_log_info("motion: the ball covers the pixel for %.5f ± %.2g of the shutter (expected %.2f)", fraction, se, want);
    cr_assert(se < 0.01 * want);
    cr_assert(fabs(fraction - want) < 3 * se, "covered for %.5f of the shutter, expected %.2f ± 3 × %.2g", fraction,
              want, se);
    for (int k = 0; k < NMETHODS; k++)
        world_free(&w[k]);
    scene_free(&s);
}

/* ---------------------------------------------------------------- moving lights */

/* A moving sphere light is sampled where motion_offset puts it at the
 * sample's time: at time 0.5 a light leaving (−3, 0, 4) by (6, 0, 0) draws
 * the very points, directions and densities of a still light at (0, 0, 4),
 * sample for sample; at time 0 it is elsewhere. */
Test(motion, moving_light_is_sampled_where_it_is_at_the_time)
{
    scene s;
    scene_init(&s);
    material glow = {.color = {1, 1, 1}, .emit = {1, 1, 1}, .ior = 1};
    int m = scene_add_material(&s, glow);
    cr_assert_geq(m, 0);
    int moving = add_sphere(&s, v3(-3, 0, 4), 1, v3(6, 0, 0));
    int still = add_sphere(&s, v3(0, 0, 4), 1, v3(0, 0, 0));
    s.prims[moving].material = s.prims[still].material = m;
    area_lights al;
    char err[256] = "";
    cr_assert_eq(area_lights_find(&s, &al, err, sizeof err), 0, "%s", err);
    cr_assert_eq(al.n, 2);
    rng r = rng_for_sample(SEED, 0, 0, 0);
    vec3 p = v3(0.2, -0.1, 0);
    int differ = 0;
    for (int k = 0; k < 1000; k++) {
        double u = rng_uniform(&r), v = rng_uniform(&r);
        light_sample a, b, c;
        cr_assert(area_light_sample(&s, &al.l[0], p, 0.5, u, v, &a));
        cr_assert(area_light_sample(&s, &al.l[1], p, 0.5, u, v, &b));
        cr_assert(v3_length(v3_sub(a.x, b.x)) <= EPS * 10 && fabs(a.pdf - b.pdf) <= EPS * b.pdf,
                  "sample %d at time 0.5: (%g, %g, %g), the still light's (%g, %g, %g)", k, a.x.x, a.x.y, a.x.z,
                  b.x.x, b.x.y, b.x.z);
        cr_assert(area_light_sample(&s, &al.l[0], p, 0, u, v, &c));
        differ += v3_length(v3_sub(c.x, b.x)) > 1;
    }
    cr_assert_eq(differ, 1000, "at time 0 the light should stand 3 to the left: %d of 1000 samples moved", differ);
    area_lights_free(&al);
    scene_free(&s);
}
