/* Known answers for recursive.c: scenes built in code where the colour of a
 * ray tree can be added up by hand, and one test per stop rule.
 *
 * Most scenes have no lights and ambient 1, so a surface's local colour is
 * exactly Kd × its colour (phong_ambient), and a mirror or pane with Kd = 0
 * shows exactly Ks or T times what it sees. */
#include <criterion/criterion.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "02_intersections/intersect.h"
#include "05_recursive/recursive.h"
#include "testing.h"

#define EPS 1e-12
#define BIAS 1e-9

static scene s;
static stats st;
static tracer tr;

static void setup(void)
{
    scene_init(&s);
    s.ambient = 1;
    memset(&st, 0, sizeof st);
    tr = (tracer){.ctx = {.s = &s}, .shadow = {.bias = BIAS, .transparent = SHADOW_OPAQUE}, .max_depth = 5,
                  .min_weight = 1.0 / 256};
}

static void teardown(void)
{
    scene_free(&s);
}

static int add_material(vec3 color, double kd, double ks, double t, double ior)
{
    material m = {.color = color, .kd = kd, .ks = ks, .shine = 10, .t = t, .ior = ior};
    int i = scene_add_material(&s, m);
    cr_assert_geq(i, 0);
    return i;
}

/* The square [−h,h]² in the plane z = z0, its normal +z (up) or −z. */
static int add_square(double z0, double h, bool up, int material)
{
    int first = s.nverts;
    vec3 v[] = {{-h, -h, z0}, {h, -h, z0}, {h, h, z0}, {-h, h, z0}};
    for (int i = 0; i < 4; i++)
        cr_assert_geq(scene_add_vertex(&s, v[up ? i : 3 - i], v3(0, 0, 0)), 0);
    primitive p = {.kind = PRIM_POLYGON, .material = material, .u.poly = {first, 4}};
    return scene_add_prim(&s, p);
}

static int add_sphere(vec3 c, double r, int material)
{
    primitive p = {.kind = PRIM_SPHERE, .material = material, .u.sphere = {c, r}};
    return scene_add_prim(&s, p);
}

/* The rays of one trace as trace() tells its observer of them: a small tree
 * of what the tests look at (stage 06 records the full one). */
typedef struct node {
    ray_kind kind;
    int depth;
    ray r;
    double factor, weight, t;
    bool hit, entering;
    vec3 value;
    struct node *child[2], *parent;
} node;

typedef struct {
    ray_observer base;
    node *root, *at;
} recorder;

static void on_ray(ray_observer *o, ray_kind kind, ray r, int depth, double factor, double weight)
{
    recorder *rec = (recorder *)o;
    node *n = calloc(1, sizeof *n);
    cr_assert_not_null(n);
    *n = (node){.kind = kind, .depth = depth, .r = r, .factor = factor, .weight = weight, .parent = rec->at};
    if (rec->at) {
        cr_assert_null(rec->at->child[kind == RAY_TRANSMIT], "one ray of each kind per hit");
        rec->at->child[kind == RAY_TRANSMIT] = n;
    } else {
        rec->root = n;
    }
    rec->at = n;
}

static void on_hit(ray_observer *o, ray r, const hit *h, vec3 local)
{
    recorder *rec = (recorder *)o;
    rec->at->hit = true;
    rec->at->t = h->t;
    rec->at->entering = v3_dot(h->n, r.d) < 0;
    rec->at->value = local;
}

static double on_child(ray_observer *o, vec3 value, double t)
{
    recorder *rec = (recorder *)o;
    cr_assert(rec->at->hit ? t == rec->at->t : t == INFINITY, "the child event carries the hit's distance");
    rec->at->value = value;
    rec->at = rec->at->parent;
    return 1;
}

static void free_tree(node *n)
{
    if (!n)
        return;
    free_tree(n->child[0]);
    free_tree(n->child[1]);
    free(n);
}

/* Traces r as an eye ray and returns the tree of its rays. */
static node *trace_tree(ray r, vec3 *value)
{
    recorder rec = {.base = {.ray = on_ray, .hit = on_hit, .child = on_child}};
    tracer watched = tr;
    watched.ctx.observer = &rec.base;
    *value = trace(&watched, r, 1, 1.0, &st);
    cr_assert_not_null(rec.root);
    cr_assert_eq(rec.at, rec.root, "every ray but the eye ray ended with a child event");
    rec.root->value = *value;
    return rec.root;
}

/* How many depths saw at least one ray. */
static int depths_used(void)
{
    int n = 0;
    for (int d = 0; d <= STATS_MAX_DEPTH; d++)
        n += st.rays_by_depth[d] != 0;
    return n;
}

static uint64_t rays_total(void)
{
    uint64_t n = 0;
    for (int d = 0; d <= STATS_MAX_DEPTH; d++)
        n += st.rays_by_depth[d];
    return n;
}

static const vec3 BACKDROP = {0.2, 0.4, 0.6};
static const ray DOWN = {{0, 0, 0}, {0, 0, -1}, 0}; /* the eye ray of most tests */

TestSuite(recursive, .init = setup, .fini = teardown);

/* ------------------------------------------------------------ the weights */

Test(recursive, mirror_adds_ks_times_what_it_sees)
{
    /* The eye at the origin looks down at a mirror (z = −2, Kd 0, Ks 0.5)
     * which reflects the ray straight back to a backdrop behind the eye
     * (z = 5, Kd 1: local = ambient 1 × Kd × colour = BACKDROP).
     * Value: 0 + 0.5 × BACKDROP = (0.1, 0.2, 0.3). */
    add_square(-2, 5, true, add_material(v3(1, 1, 1), 0, 0.5, 0, 1));
    add_square(5, 5, false, add_material(BACKDROP, 1, 0, 0, 1));
    intersect_prepare(&s);
    assert_vec3_eq(trace(&tr, DOWN, 1, 1, &st), v3(0.1, 0.2, 0.3));
    cr_assert_eq(st.c[ST_REFLECT_RAYS], 1);
    cr_assert_eq(st.c[ST_REFRACT_RAYS], 0);
    cr_assert_eq(st.c[ST_EYE_HITS], 1);
    cr_assert_eq(st.rays_by_depth[1], 1);
    cr_assert_eq(st.rays_by_depth[2], 1);
    cr_assert_eq(depths_used(), 2, "the backdrop (Ks = T = 0) spawns nothing");
}

Test(recursive, mirror_value_is_phong_local_plus_ks_times_reflected)
{
    /* The same, lit by a white light at (0,0,3) on the axis.
     * Mirror (colour 1, Kd 0.5, Ks 0.5, Shine 10) at (0,0,−2), N = L = V = +z:
     *   ambient 1 × 0.5 = 0.5, diffuse 0.5 × N·L = 0.5,
     *   specular 0.5 × (R·V)^10 = 0.5 (R = 2(N·L)N − L = +z): local 1.5.
     * Backdrop (BACKDROP, Kd 1, Ks 0) at (0,0,5), facing down, light below it:
     *   ambient BACKDROP + diffuse BACKDROP × 1 = (0.4, 0.8, 1.2).
     * Value: 1.5 + 0.5 × (0.4, 0.8, 1.2) = (1.7, 1.9, 2.1).  Two shadow rays. */
    add_square(-2, 5, true, add_material(v3(1, 1, 1), 0.5, 0.5, 0, 1));
    add_square(5, 5, false, add_material(BACKDROP, 1, 0, 0, 1));
    light l = {.pos = {0, 0, 3}, .color = {1, 1, 1}, .has_color = true};
    scene_add_light(&s, l);
    intersect_prepare(&s);
    assert_vec3_eq(trace(&tr, DOWN, 1, 1, &st), v3(1.7, 1.9, 2.1));
    cr_assert_eq(st.c[ST_SHADOW_RAYS], 2);
    cr_assert_eq(st.c[ST_SHADOW_HITS], 0);
}

Test(recursive, pane_adds_t_times_what_is_behind)
{
    /* A pane (Kd 0, Ks 0, T 0.3, ior 1.5) at z = −2 before a backdrop at
     * z = −5.  Normal incidence: the ray goes on straight, 0.3 × BACKDROP. */
    add_square(-2, 5, true, add_material(v3(1, 1, 1), 0, 0, 0.3, 1.5));
    add_square(-5, 5, true, add_material(BACKDROP, 1, 0, 0, 1));
    intersect_prepare(&s);
    vec3 value;
    node *root = trace_tree(DOWN, &value);
    assert_vec3_eq(value, v3(0.06, 0.12, 0.18));
    cr_assert_eq(st.c[ST_REFLECT_RAYS], 0);
    cr_assert_eq(st.c[ST_REFRACT_RAYS], 1);
    cr_assert_null(root->child[0]);
    cr_assert_not_null(root->child[1]);
    cr_assert_eq(root->child[1]->kind, RAY_TRANSMIT);
    cr_assert_float_eq(root->child[1]->factor, 0.3, EPS);
    cr_assert_float_eq(root->child[1]->weight, 0.3, EPS);
    assert_vec3_eq(root->child[1]->r.d, v3(0, 0, -1));
    cr_assert(root->entering);
    free_tree(root);
}

/* ------------------------------------------------------------ stop rules */

/* Two mirrors facing each other at z = ±1 (Kd 0 unless given), the eye
 * between them looking slightly off the axis so the bounces walk sideways. */
static ray between_mirrors(double ks, double kd, vec3 color)
{
    int m = add_material(color, kd, ks, 0, 1);
    add_square(-1, 100, true, m);
    add_square(1, 100, false, m);
    intersect_prepare(&s);
    return make_ray(v3(0, 0, 0), v3_normalize(v3(0.01, 0.02, -1)));
}

Test(recursive, max_depth_one_spawns_nothing)
{
    /* A mirror with Kd 0.5 (local 0.5 with ambient 1): at depth 1 only the
     * local colour; one level deeper 0.5 + 0.5 × BACKDROP. */
    add_square(-2, 5, true, add_material(v3(1, 1, 1), 0.5, 0.5, 0, 1));
    add_square(5, 5, false, add_material(BACKDROP, 1, 0, 0, 1));
    intersect_prepare(&s);
    tr.max_depth = 1;
    assert_vec3_eq(trace(&tr, DOWN, 1, 1, &st), v3(0.5, 0.5, 0.5));
    cr_assert_eq(st.c[ST_REFLECT_RAYS] + st.c[ST_REFRACT_RAYS], 0);
    cr_assert_eq(depths_used(), 1);
    tr.max_depth = 2;
    assert_vec3_eq(trace(&tr, DOWN, 1, 1, &st), v3(0.6, 0.7, 0.8));
}

Test(recursive, max_depth_is_the_deepest_ray_between_facing_mirrors)
{
    /* Perfect mirrors (Ks 1): the weight never falls, only the depth stops
     * the bounces.  max_depth D gives exactly one ray at each depth 1..D. */
    ray r = between_mirrors(1, 0, v3(1, 1, 1));
    for (int depth = 1; depth <= 12; depth++) {
        memset(&st, 0, sizeof st);
        tr.max_depth = depth;
        trace(&tr, r, 1, 1, &st);
        cr_assert_eq(depths_used(), depth, "max_depth %d", depth);
        for (int d = 1; d <= depth; d++)
            cr_assert_eq(st.rays_by_depth[d], 1, "max_depth %d, depth %d", depth, d);
        cr_assert_eq(st.c[ST_REFLECT_RAYS], (uint64_t)depth - 1);
    }
}

Test(recursive, miss_returns_the_background_and_spawns_nothing)
{
    s.background = v3(0.1, 0.2, 0.3);
    add_square(-2, 5, true, add_material(v3(1, 1, 1), 0.5, 0.5, 0, 1));
    intersect_prepare(&s);
    vec3 value;
    node *root = trace_tree(make_ray(v3(0, 0, 0), v3(0, 0, 1)), &value);
    assert_vec3_eq(value, s.background);
    cr_assert_not(root->hit);
    cr_assert_null(root->child[0]);
    cr_assert_null(root->child[1]);
    cr_assert_eq(rays_total(), 1);
    cr_assert_eq(st.c[ST_EYE_HITS], 0);
    free_tree(root);

    /* The mirror's reflected ray leaves the scene: local 0.5 + 0.5 ×
     * background, and the missing ray has no children. */
    memset(&st, 0, sizeof st);
    root = trace_tree(DOWN, &value);
    assert_vec3_eq(value, v3(0.55, 0.6, 0.65));
    cr_assert_not(root->child[0]->hit);
    cr_assert_null(root->child[0]->child[0]);
    cr_assert_null(root->child[0]->child[1]);
    cr_assert_eq(depths_used(), 2);
    free_tree(root);
}

Test(recursive, min_weight_stops_a_ray_whose_weight_would_fall_below_it)
{
    /* Facing mirrors with Ks 0.5, Kd 1 (local = colour c): the ray at depth
     * k has weight 0.5^(k−1): 1, 0.5, 0.25, 0.125 …  A child is traced iff
     * weight × Ks ≥ min_weight.  With 0.2: 0.25 ≥ 0.2 but 0.125 < 0.2, so
     * depths 1..3 and c (1 + 0.5 + 0.25) = 1.75 c. */
    vec3 c = v3(0.2, 0.4, 0.8);
    ray r = between_mirrors(0.5, 1, c);
    tr.max_depth = 20;
    tr.min_weight = 0.2;
    vec3 value;
    node *root = trace_tree(r, &value);
    assert_vec3_eq(value, v3_scale(c, 1.75));
    cr_assert_eq(depths_used(), 3);
    cr_assert_eq(st.rays_by_depth[3], 1);
    cr_assert_eq(st.c[ST_REFLECT_RAYS], 2);
    cr_assert_float_eq(root->child[0]->weight, 0.5, EPS);
    cr_assert_float_eq(root->child[0]->child[0]->weight, 0.25, EPS);
    cr_assert_null(root->child[0]->child[0]->child[0]);
    free_tree(root);

    /* The rule is "≥": exactly 0.25 is still traced, one ulp more is not;
     * 0.125 lets the fourth ray through. */
    const struct { double w; int depths; double sum; } cases[] = {
        {0.25, 3, 1.75}, {0x1.0000000000001p-2, 2, 1.5}, {0.125, 4, 1.875}, {1, 1, 1}};
    for (int i = 0; i < 4; i++) {
        memset(&st, 0, sizeof st);
        tr.min_weight = cases[i].w;
        assert_vec3_eq(trace(&tr, r, 1, 1, &st), v3_scale(c, cases[i].sum));
        cr_assert_eq(depths_used(), cases[i].depths, "min_weight %.17g", cases[i].w);
    }
}

/* ---------------------------------------------- refraction and its rules */

/* A glass surface z = 0 with its normal up (Kd 0, Ks 0.2, T 0.6, ior 1.5);
 * a ray from below (inside the glass) at angle theta from the normal. */
static ray from_inside(double theta)
{
    add_square(0, 5, true, add_material(v3(1, 1, 1), 0, 0.2, 0.6, 1.5));
    intersect_prepare(&s);
    return make_ray(v3(0, 0, -1), v3(sin(theta), 0, cos(theta)));
}

Test(recursive, total_internal_reflection_reflects_ks_plus_t)
{
    /* Leaving glass at 60° (beyond asin(1/1.5) = 41.8°): sin θt = 1.3, no
     * refraction ray; the reflection carries Ks + T = 0.8 of the light.
     * Both rays would miss: 0.8 × background. */
    s.background = v3(0.1, 0.2, 0.3);
    double th = 3.14159265358979323846 / 3;
    vec3 value;
    node *root = trace_tree(from_inside(th), &value);
    assert_vec3_eq(value, v3(0.08, 0.16, 0.24));
    cr_assert_eq(st.c[ST_REFLECT_RAYS], 1);
    cr_assert_eq(st.c[ST_REFRACT_RAYS], 0);
    cr_assert_not(root->entering);
    cr_assert_null(root->child[1], "total internal reflection: no transmitted ray");
    cr_assert_eq(root->child[0]->kind, RAY_REFLECT);
    cr_assert_float_eq(root->child[0]->factor, 0.8, EPS);
    cr_assert_float_eq(root->child[0]->weight, 0.8, EPS);
    assert_vec3_eq(root->child[0]->r.d, v3(sin(th), 0, -cos(th)));
    free_tree(root);
}

Test(recursive, below_the_critical_angle_both_rays_with_their_own_weights)
{
    /* At 30°: sin θt = 1.5 × 0.5 = 0.75 refracts.  Reflection Ks 0.2,
     * transmission T 0.6; both miss: 0.2 b + 0.6 b = 0.8 b. */
    s.background = v3(0.1, 0.2, 0.3);
    double th = 3.14159265358979323846 / 6;
    vec3 value;
    node *root = trace_tree(from_inside(th), &value);
    assert_vec3_eq(value, v3(0.08, 0.16, 0.24));
    cr_assert_eq(st.c[ST_REFLECT_RAYS], 1);
    cr_assert_eq(st.c[ST_REFRACT_RAYS], 1);
    cr_assert_float_eq(root->child[0]->factor, 0.2, EPS);
    cr_assert_float_eq(root->child[1]->factor, 0.6, EPS);
    /* out of the glass: sin θt = 0.75, cos θt = √(1 − 0.5625) */
    assert_vec3_eq(root->child[1]->r.d, v3(0.75, 0, sqrt(0.4375)));
    cr_assert(root->child[1]->r.o.z > 0, "the transmitted ray leaves from the far side");
    cr_assert(root->child[0]->r.o.z < 0, "the reflected ray from the near side");
    free_tree(root);
}

Test(recursive, spd_rule_reflects_from_transmitting_surfaces)
{
    /* A pane with T 0.5 and Ks 0: the normal rule spawns only the refraction
     * ray (reflection weight 0), even with min_weight 0; Haines' SPD rule
     * spawns a reflection ray from every hit with Ks > 0 or T > 0.  Its
     * factor is 0, so the colour is the same. */
    s.background = v3(0.1, 0.2, 0.3);
    add_square(-2, 5, true, add_material(v3(1, 1, 1), 0, 0, 0.5, 1.5));
    intersect_prepare(&s);
    tr.min_weight = 0;
    vec3 normal = trace(&tr, DOWN, 1, 1, &st);
    cr_assert_eq(st.c[ST_REFLECT_RAYS], 0);
    cr_assert_eq(st.c[ST_REFRACT_RAYS], 1);
    assert_vec3_eq(normal, v3(0.05, 0.1, 0.15));

    memset(&st, 0, sizeof st);
    tr.spd = true;
    vec3 spd = trace(&tr, DOWN, 1, 1, &st);
    cr_assert_eq(st.c[ST_REFLECT_RAYS], 1);
    cr_assert_eq(st.c[ST_REFRACT_RAYS], 1);
    assert_vec3_eq(spd, normal);
}

Test(recursive, through_the_centre_of_a_glass_sphere_straight_on)
{
    /* Sphere at (0,0,−5), R 1, T 0.9, ior 1.5, Kd = Ks = 0.  The eye ray
     * down the axis meets both surfaces at normal incidence: enters, leaves,
     * never bends.  Two refractions: 0.9 × 0.9 × background. */
    s.background = v3(0.1, 0.2, 0.3);
    add_sphere(v3(0, 0, -5), 1, add_material(v3(1, 1, 1), 0, 0, 0.9, 1.5));
    intersect_prepare(&s);
    vec3 value;
    node *root = trace_tree(DOWN, &value);
    assert_vec3_eq(value, v3_scale(s.background, 0.81));
    cr_assert_eq(st.c[ST_REFRACT_RAYS], 2);
    cr_assert_eq(st.c[ST_REFLECT_RAYS], 0);
    node *in = root->child[1], *out = in ? in->child[1] : NULL;
    cr_assert(root->entering);
    cr_assert_not_null(out);
    cr_assert_not(in->entering);
    cr_assert_float_eq(in->t, 2.0, 1e-6, "from z = −4 to −6");
    /* the ray out lies on the line it came in on: x = y = 0, along −z */
    cr_assert_eq(out->r.o.x, 0);
    cr_assert_eq(out->r.o.y, 0);
    cr_assert(out->r.o.z < -6);
    assert_vec3_eq(out->r.d, v3(0, 0, -1));
    cr_assert_not(out->hit);
    cr_assert_float_eq(out->weight, 0.81, EPS);
    free_tree(root);
}

Test(recursive, a_glass_slab_shifts_the_ray_but_keeps_its_direction)
{
    /* Front face z = 0 (normal up), back face z = −1 (normal down: outward,
     * so the ray is seen leaving).  In at 30°: inside (1/3, 0, −2√2/3);
     * out again at 30°, parallel to the incoming ray. */
    int glass = add_material(v3(1, 1, 1), 0, 0, 1, 1.5);
    add_square(0, 5, true, glass);
    add_square(-1, 5, false, glass);
    intersect_prepare(&s);
    vec3 d = v3(0.5, 0, -sqrt(3.0) / 2);
    vec3 value;
    node *root = trace_tree(make_ray(v3(0, 0, 1), d), &value);
    node *in = root->child[1], *out = in ? in->child[1] : NULL;
    cr_assert_not_null(out);
    cr_assert(root->entering);
    cr_assert_not(in->entering);
    assert_vec3_eq(in->r.d, v3(1.0 / 3, 0, -2 * sqrt(2.0) / 3));
    assert_vec3_eq(out->r.d, d);
    free_tree(root);
}

/* ---------------------------------------------------- recording the tree */

/* A wall, a mirror sphere, a glass sphere and a light, for fans of rays
 * from the origin down −z. */
static void mirror_glass_and_wall(void)
{
    s.background = v3(0.3, 0.5, 0.7);
    s.ambient = 0.1;
    add_square(-8, 3, true, add_material(v3(0.8, 0.8, 0.8), 0.8, 0.2, 0, 1));
    add_sphere(v3(-1, 0, -5), 1, add_material(v3(0.9, 0.9, 0.9), 0.1, 0.8, 0, 1));
    add_sphere(v3(1.2, 0, -4), 0.8, add_material(v3(1, 1, 1), 0.05, 0.1, 0.85, 1.5));
    light l = {.pos = {3, 5, 2}, .color = {1, 1, 1}, .has_color = true};
    scene_add_light(&s, l);
    intersect_prepare(&s);
}

static int count_nodes(const node *n)
{
    if (!n)
        return 0;
    for (int i = 0; i < 2; i++)
        if (n->child[i])
            cr_assert_eq(n->child[i]->depth, n->depth + 1);
    return 1 + count_nodes(n->child[0]) + count_nodes(n->child[1]);
}

Test(recursive, an_observer_hears_every_ray_and_changes_no_counter_and_no_colour)
{
    /* A mirror sphere, a glass sphere, a wall and a light; a fan of rays
     * traced once without and once with an observer.  It hears one ray per
     * ray counted, and changes nothing. */
    mirror_glass_and_wall();
    tr.max_depth = 6;
    stats plain = {0}, recorded = {0};
    for (int j = 0; j < 16; j++)
        for (int i = 0; i < 16; i++) {
            ray r = make_ray(v3(0, 0, 0), v3_normalize(v3((i - 7.5) / 8, (j - 7.5) / 16, -1)));
            vec3 a = trace(&tr, r, 1, 1, &plain);
            memset(&st, 0, sizeof st);
            vec3 b;
            node *root = trace_tree(r, &b); /* counts into st */
            cr_assert(a.x == b.x && a.y == b.y && a.z == b.z, "ray %d,%d", i, j);
            uint64_t n = rays_total();
            cr_assert_eq((uint64_t)count_nodes(root), n);
            cr_assert_eq(n, 1 + st.c[ST_REFLECT_RAYS] + st.c[ST_REFRACT_RAYS]);
            stats_merge(&recorded, &st);
            free_tree(root);
        }
    cr_assert(memcmp(&plain, &recorded, sizeof plain) == 0);
    cr_assert_gt(plain.c[ST_REFRACT_RAYS], 0, "the fan must meet the glass");
    cr_assert_gt(plain.c[ST_REFLECT_RAYS], 0);
}

static double halve(ray_observer *o, vec3 value, double t)
{
    (void)o, (void)value;
    cr_assert_float_eq(t, 7, 1e-6, "the backdrop is 7 from the mirror");
    return 0.5;
}

Test(recursive, the_child_event_scales_what_a_ray_brings_back)
{
    /* The mirror of the first test, with an observer whose child event
     * returns 0.5 (as stage 06's distance attenuation does): 0.5 × Ks 0.5 ×
     * BACKDROP.  The eye ray is not scaled: it has no parent. */
    add_square(-2, 5, true, add_material(v3(1, 1, 1), 0, 0.5, 0, 1));
    add_square(5, 5, false, add_material(BACKDROP, 1, 0, 0, 1));
    intersect_prepare(&s);
    ray_observer scale = {.child = halve};
    tr.ctx.observer = &scale;
    assert_vec3_eq(trace(&tr, DOWN, 1, 1, &st), v3(0.05, 0.1, 0.15));
}

/* A scene_query that answers as stage 02's search does and counts the
 * questions: every ray must ask through the tracer's context. */
typedef struct {
    const scene *s;
    int nearest, any;
} counting_query;

static bool count_nearest(const void *ctx, ray r, double t_min, double t_max, hit *h, stats *st)
{
    counting_query *q = (counting_query *)ctx;
    q->nearest++;
    return intersect_nearest(q->s, r, t_min, t_max, h, st);
}

static bool count_any(const void *ctx, ray r, double t_min, double t_max, stats *st)
{
    counting_query *q = (counting_query *)ctx;
    q->any++;
    return intersect_any(q->s, r, t_min, t_max, st);
}

Test(recursive, every_ray_asks_through_the_tracing_context)
{
    /* The fan of the observer test over a mirror, a glass sphere and a
     * light: with opaque shadows every eye, reflected and transmitted ray
     * asks `nearest` once and every shadow ray asks `any` once; nothing
     * goes around the context to the linear search. */
    mirror_glass_and_wall();
    counting_query q = {.s = &s};
    tr.ctx.query = (scene_query){.nearest = count_nearest, .any = count_any, .ctx = &q};
    for (int j = 0; j < 8; j++)
        for (int i = 0; i < 8; i++)
            trace(&tr, make_ray(v3(0, 0, 0), v3_normalize(v3((i - 3.5) / 4, (j - 3.5) / 8, -1))), 1, 1, &st);
    cr_assert_eq((uint64_t)q.nearest, rays_total());
    cr_assert_eq((uint64_t)q.any, st.c[ST_SHADOW_RAYS]);
    cr_assert_gt(st.c[ST_REFRACT_RAYS], 0, "the fan must meet the glass");
    cr_assert_gt(st.c[ST_SHADOW_RAYS], 0);
}

/* ------------------------------------------------------------- options */

Test(recursive, spd_option_fixes_depth_weight_and_shadows)
{
    cli_common opt = {.spp = 1, .max_depth = 3};
    recursive_cli c = {.bias = -1, .min_weight = 0.1, .transparent_shadows = SHADOW_FILTER, .spd = true};
    add_sphere(v3(0, 0, 0), 1, add_material(v3(1, 1, 1), 1, 0, 0, 1));
    tracer t;
    cr_assert_eq(recursive_apply_options(&t, &s, &opt, &c), 0);
    cr_assert(t.spd);
    cr_assert_eq(t.max_depth, 5);
    cr_assert_eq(t.min_weight, 0);
    cr_assert_eq(t.shadow.transparent, SHADOW_OPAQUE);
    c.spd = false;
    cr_assert_eq(recursive_apply_options(&t, &s, &opt, &c), 0);
    cr_assert_eq(t.max_depth, 3);
    cr_assert_eq(t.min_weight, 0.1);
    cr_assert_eq(t.shadow.transparent, SHADOW_FILTER);
}
