/* Known answers for shadow.c: scenes built in code, a point, its normal and
 * a light; what the shadow ray lets through, what it counts, and where the
 * bias puts its origin. */
#include <criterion/criterion.h>
#include <math.h>
#include <string.h>

#include "02_intersections/intersect.h"
#include "04_shadow_rays/shadow.h"
#include "testing.h"

#define EPS 1e-12

/* Like cr_assert_float_eq to EPS, but evaluates `actual` once (Criterion's
 * macro evaluates it twice, which would count every shadow ray twice). */
#define assert_near(actual, expected)                                                                      \
    do {                                                                                                   \
        double a_ = (actual), e_ = (expected);                                                             \
        cr_assert(fabs(a_ - e_) <= EPS, "%s: got %.17g, expected %.17g", #actual, a_, e_);                 \
    } while (0)

static scene s;
static stats st;
static int opaque, glass, matte;
static const shadow_opts OPAQUE = {.bias = 1e-6, .transparent = SHADOW_OPAQUE};
static const shadow_opts FILTER = {.bias = 1e-6, .transparent = SHADOW_FILTER};
static const shadow_opts COLOR = {.bias = 1e-6, .transparent = SHADOW_COLOR};
static trace_ctx ctx; /* the scene s, searched by stage 02's linear search */

static int add_material(double kd, double t)
{
    material m = {.color = {0.8, 0.6, 0.4}, .kd = kd, .t = t, .ior = 1.5};
    return scene_add_material(&s, m);
}

static void setup(void)
{
    scene_init(&s);
    ctx = (trace_ctx){.s = &s};
    memset(&st, 0, sizeof st);
    opaque = add_material(1, 0);
    glass = add_material(0, 0.5);
    matte = add_material(0.5, 0);
}

/* What reaches p from light_pos, as one number: opaque and filter shadows
 * treat every channel alike (colour mode has tests of its own). */
static double passes(vec3 p, vec3 n, vec3 light_pos, const shadow_opts *o)
{
    vec3 t = shadow_transmittance(&ctx, p, n, light_pos, o, &st);
    cr_assert(t.x == t.y && t.y == t.z, "a grey shadow passed (%g, %g, %g)", t.x, t.y, t.z);
    return t.x;
}

static void teardown(void)
{
    scene_free(&s);
}

static int add_sphere(vec3 c, double r, int material)
{
    primitive p = {.kind = PRIM_SPHERE, .material = material, .u.sphere = {c, r}};
    return scene_add_prim(&s, p);
}

/* The square [−h,h]² in the plane z = z0, normal +z. */
static int add_square(double z0, double h, int material)
{
    int first = s.nverts;
    vec3 v[] = {{-h, -h, z0}, {h, -h, z0}, {h, h, z0}, {-h, h, z0}};
    for (int i = 0; i < 4; i++)
        cr_assert_geq(scene_add_vertex(&s, v[i], v3(0, 0, 0)), 0);
    primitive p = {.kind = PRIM_POLYGON, .material = material, .u.poly = {first, 4}};
    return scene_add_prim(&s, p);
}

/* The point every test lights: the origin, normal +z, a light 10 above. */
#define P v3(0, 0, 0)
#define N v3(0, 0, 1)
#define LIGHT v3(0, 0, 10)

TestSuite(shadow, .init = setup, .fini = teardown);

/* ---------------------------------------------------------- blocked or not */

Test(shadow, unblocked_light_passes_everything)
{
    add_sphere(v3(3, 0, 5), 1, opaque); /* beside the ray, 3 from its line */
    intersect_prepare(&s);
    assert_near(passes(P, N, LIGHT, &OPAQUE), 1.0);
    cr_assert_eq(st.c[ST_SHADOW_RAYS], 1);
    cr_assert_eq(st.c[ST_SHADOW_HITS], 0);
}

Test(shadow, light_behind_occluder_is_blocked)
{
    add_sphere(v3(0, 0, 5), 1, opaque);
    intersect_prepare(&s);
    assert_near(passes(P, N, LIGHT, &OPAQUE), 0.0);
    cr_assert_eq(st.c[ST_SHADOW_RAYS], 1);
    cr_assert_eq(st.c[ST_SHADOW_HITS], 1);
}

Test(shadow, occluder_beyond_the_light_does_not_block)
{
    /* The sphere's near side is at z = 10.01, just past the light at 10: the
     * ray's interval ends at the light, so the hit at t ≈ 10.01 is outside. */
    add_sphere(v3(0, 0, 11.01), 1, opaque);
    intersect_prepare(&s);
    assert_near(passes(P, N, LIGHT, &OPAQUE), 1.0);
    assert_near(passes(P, N, LIGHT, &FILTER), 1.0);
    cr_assert_eq(st.c[ST_SHADOW_HITS], 0);
    /* Moved 0.02 toward the point, its near side (9.99) is before the light. */
    s.prims[0].u.sphere.center.z = 10.99;
    assert_near(passes(P, N, LIGHT, &OPAQUE), 0.0);
    cr_assert_eq(st.c[ST_SHADOW_HITS], 1);
}

Test(shadow, occluder_behind_the_point_does_not_block)
{
    /* On the ray's line, but at t in (−6, −4): a shadow ray only looks ahead. */
    add_sphere(v3(0, 0, -5), 1, opaque);
    add_square(-2, 5, opaque);
    intersect_prepare(&s);
    assert_near(passes(P, N, LIGHT, &OPAQUE), 1.0);
    assert_near(passes(P, N, LIGHT, &FILTER), 1.0);
    cr_assert_eq(st.c[ST_SHADOW_HITS], 0);
}

/* ------------------------------------------------------------- shading */

/* The hit at the origin on a matte square in z = 0 seen from (0,0,5). */
static hit origin_hit(int prim)
{
    hit h = {.t = 5, .p = P, .n = N, .ns = N, .prim = prim};
    return h;
}

static int add_light(vec3 pos, vec3 color)
{
    light l = {.pos = pos, .color = color, .has_color = true};
    return scene_add_light(&s, l);
}

Test(shadow, shade_is_ambient_plus_the_lights_that_get_through)
{
    /* Colour (0.8,0.6,0.4), Kd 0.5, Ks 0, ambient 0.1, a white light straight
     * above: ambient 0.1 · 0.5 · colour = (0.04, 0.03, 0.02), diffuse
     * 0.5 · colour · N·L (= 1) = (0.4, 0.3, 0.2); together (0.44, 0.33, 0.22). */
    int sq = add_square(0, 5, matte);
    add_light(LIGHT, v3(1, 1, 1));
    intersect_prepare(&s);
    hit h = origin_hit(sq);
    ray eye = make_ray(v3(0, 0, 5), v3(0, 0, -1));
    assert_vec3_eq(shadow_shade(&ctx, &h, eye, &OPAQUE, &st), v3(0.44, 0.33, 0.22));
    cr_assert_eq(st.c[ST_SHADOW_RAYS], 1);
    cr_assert_eq(st.c[ST_SHADOW_HITS], 0);

    /* An occluder between them (not between the eye and the point: the
     * eye's ray is given, not traced): ambient alone. */
    add_sphere(v3(0, 0, 7), 1, opaque);
    assert_vec3_eq(shadow_shade(&ctx, &h, eye, &OPAQUE, &st), v3(0.04, 0.03, 0.02));
    cr_assert_eq(st.c[ST_SHADOW_RAYS], 2);
    cr_assert_eq(st.c[ST_SHADOW_HITS], 1);
}

Test(shadow, surface_facing_away_from_the_light_casts_no_shadow_ray)
{
    /* The light below the square, the eye above: the lit side is not the
     * seen side, so there is no light to look for: ambient only, no ray. */
    int sq = add_square(0, 5, matte);
    add_light(v3(0, 0, -10), v3(1, 1, 1));
    add_light(v3(20, 0, 0), v3(1, 1, 1)); /* in the square's plane: N·L = 0 */
    intersect_prepare(&s);
    hit h = origin_hit(sq);
    ray eye = make_ray(v3(0, 0, 5), v3(0, 0, -1));
    assert_vec3_eq(shadow_shade(&ctx, &h, eye, &OPAQUE, &st), v3(0.04, 0.03, 0.02));
    cr_assert_eq(st.c[ST_SHADOW_RAYS], 0);

    /* Seen from below, the same light is in front: one ray, and it is lit. */
    ray from_below = make_ray(v3(0, 0, -5), v3(0, 0, 1));
    assert_vec3_eq(shadow_shade(&ctx, &h, from_below, &OPAQUE, &st), v3(0.44, 0.33, 0.22));
    cr_assert_eq(st.c[ST_SHADOW_RAYS], 1);
}

Test(shadow, counters_count_rays_and_blocked_rays_exactly)
{
    /* Four lights above the square: two blocked (one by each sphere), one
     * free, one below (no ray).  Three points shaded: 9 rays, 6 blocked. */
    int sq = add_square(0, 5, matte);
    add_sphere(v3(0, 0, 5), 1, opaque);
    add_sphere(v3(0, 5, 5), 1, opaque);
    add_light(LIGHT, v3(1, 0, 0));
    add_light(v3(0, 10, 10), v3(0, 1, 0));
    add_light(v3(0, -10, 10), v3(0, 0, 1));
    add_light(v3(0, 0, -10), v3(1, 1, 1));
    intersect_prepare(&s);
    hit h = origin_hit(sq);
    ray eye = make_ray(v3(0, 0, 5), v3(0, 0, -1));
    for (int i = 0; i < 3; i++)
        shadow_shade(&ctx, &h, eye, &OPAQUE, &st);
    cr_assert_eq(st.c[ST_SHADOW_RAYS], 9);
    cr_assert_eq(st.c[ST_SHADOW_HITS], 6);
}

/* ------------------------------------------------------------------ bias */

Test(shadow, origin_moves_along_the_normal_by_exactly_the_bias)
{
    vec3 p = v3(1, 2, 3), n = v3(0, 0.6, 0.8);
    assert_vec3_eq(shadow_origin(p, n, 0.5), v3(1, 2.3, 3.4));
    cr_assert_float_eq(v3_length(v3_sub(shadow_origin(p, n, 0.5), p)), 0.5, EPS);
    assert_vec3_eq(shadow_origin(p, n, 0), p);
}

Test(shadow, the_ray_leaves_from_the_biased_origin)
{
    /* A thin opaque film 1e-3 above the point: a bias of 1e-4 starts the ray
     * below it (blocked), a bias of 1e-2 above it (not blocked). */
    add_square(1e-3, 5, opaque);
    intersect_prepare(&s);
    shadow_opts small = {.bias = 1e-4}, large = {.bias = 1e-2};
    assert_near(passes(P, N, LIGHT, &small), 0.0);
    assert_near(passes(P, N, LIGHT, &large), 1.0);
}

/* Shadow rays from points on a sphere that intersection found (so rounded),
 * toward a light outside: how many find the sphere itself in the way.  The
 * sphere sits off the origin so that its points carry rounding error. */
static int self_hits(bool biased)
{
    vec3 c = v3(0.3, -0.7, -20);
    add_sphere(c, 2, opaque);
    intersect_prepare(&s);
    shadow_opts o = {.bias = biased ? shadow_default_bias(&s) : 0};
    vec3 eye = v3(0, 0, 0), light_pos = v3(0, 0, 5);
    int blocked = 0;
    for (int j = 0; j < 40; j++)
        for (int i = 0; i < 40; i++) {
            /* aim at the disc the sphere covers, inside 0.9 of its radius
             * (so N·L > 0 everywhere: the light is near the eye) */
            vec3 aim = v3_add(c, v3(1.8 * (i / 19.5 - 1) * 0.7, 1.8 * (j / 19.5 - 1) * 0.7, 0));
            ray r = make_ray(eye, v3_normalize(v3_sub(aim, eye)));
            hit h;
            cr_assert(intersect_nearest(&s, r, 0, INFINITY, &h, &st));
            cr_assert_gt(v3_dot(h.n, v3_sub(light_pos, h.p)), 0);
            if (passes(h.p, h.n, light_pos, &o) < 1)
                blocked++;
        }
    return blocked;
}

Test(shadow, acne_without_bias)
{
    /* Nothing but the sphere: every shadow hit is the surface finding
     * itself.  With bias 0 roughly the points rounded to just inside the
     * sphere do (a ray from inside leaves through the surface at t ≈ 1e-15):
     * a large share of 1600, never none. */
    int n = self_hits(false);
    cr_assert_gt(n, 100, "only %d of 1600 points shadowed themselves", n);
    cr_assert_eq(st.c[ST_SHADOW_HITS], (uint64_t)n);
}

Test(shadow, no_acne_with_the_default_bias)
{
    /* The same 1600 points with the default bias: none. */
    int n = self_hits(true);
    cr_assert_eq(n, 0, "%d of 1600 points shadowed themselves", n);
}

Test(shadow, default_bias_scales_with_the_scene)
{
    /* A sphere of radius 1 at the origin: box [−1,1]³, diagonal 2√3, so
     * 2√3 · 1e-6.  The same scene 1000 times larger: 1000 times the bias. */
    add_sphere(v3(0, 0, 0), 1, opaque);
    double small = shadow_default_bias(&s);
    cr_assert_float_eq(small, 2 * sqrt(3.0) * 1e-6, 1e-18);
    s.prims[0].u.sphere.radius = 1000;
    cr_assert_float_eq(shadow_default_bias(&s) / small, 1000.0, 1e-9);
    shadow_opts o;
    shadow_apply_options(&o, &s, -1, SHADOW_OPAQUE);
    cr_assert_float_eq(o.bias, shadow_default_bias(&s), 1e-18, "a negative --shadow-bias means the default");
    shadow_apply_options(&o, &s, 0, SHADOW_FILTER);
    cr_assert_eq(o.bias, 0, "--shadow-bias 0 is kept (to show acne)");
    cr_assert_eq(o.transparent, SHADOW_FILTER);
}

Test(shadow, default_bias_of_an_empty_scene_is_finite)
{
    double b = shadow_default_bias(&s);
    cr_assert(isfinite(b) && b > 0, "bias %g", b);
}

/* ------------------------------------------------- transparent shadows */

Test(shadow, filter_glass_sphere_passes_t_squared)
{
    /* T = 0.5, two surfaces on the way: 0.5 · 0.5 = 0.25.  One shadow ray,
     * counted as one blocked (something was in the way). */
    add_sphere(v3(0, 0, 5), 1, glass);
    intersect_prepare(&s);
    assert_near(passes(P, N, LIGHT, &FILTER), 0.25);
    cr_assert_eq(st.c[ST_SHADOW_RAYS], 1);
    cr_assert_eq(st.c[ST_SHADOW_HITS], 1);
    /* The same sphere in opaque mode blocks everything. */
    assert_near(passes(P, N, LIGHT, &OPAQUE), 0.0);
}

Test(shadow, filter_opaque_sphere_passes_nothing)
{
    add_sphere(v3(0, 0, 5), 1, opaque);
    intersect_prepare(&s);
    assert_near(passes(P, N, LIGHT, &FILTER), 0.0);
}

Test(shadow, filter_panes_multiply)
{
    /* Two panes (one surface each), T = 0.5 and T = 0.4: 0.5 · 0.4 = 0.2;
     * a glass sphere after them (0.25): 0.05; an opaque one: 0. */
    int pane = add_material(0, 0.4);
    add_square(2, 5, glass);
    add_square(3, 5, pane);
    intersect_prepare(&s);
    assert_near(passes(P, N, LIGHT, &FILTER), 0.2);
    add_sphere(v3(0, 0, 6), 1, glass);
    assert_near(passes(P, N, LIGHT, &FILTER), 0.05);
    add_sphere(v3(0, 0, 8.5), 1, opaque);
    assert_near(passes(P, N, LIGHT, &FILTER), 0.0);
    cr_assert_eq(st.c[ST_SHADOW_RAYS], 3);
    cr_assert_eq(st.c[ST_SHADOW_HITS], 3);
}

Test(shadow, filter_shade_scales_the_light)
{
    /* The lit square of the shading test under a T = 0.5 sphere: ambient +
     * 0.25 of the diffuse term: (0.04, 0.03, 0.02) + 0.25 (0.4, 0.3, 0.2). */
    int sq = add_square(0, 5, matte);
    add_sphere(v3(0, 0, 5), 1, glass);
    add_light(LIGHT, v3(1, 1, 1));
    intersect_prepare(&s);
    hit h = origin_hit(sq);
    ray eye = make_ray(v3(0, 0, 5), v3(0, 0, -1));
    assert_vec3_eq(shadow_shade(&ctx, &h, eye, &FILTER, &st), v3(0.14, 0.105, 0.07));
}

Test(shadow, color_glass_passes_t_times_its_colour_at_each_surface)
{
    /* The glass (colour (0.8, 0.6, 0.4), T = 0.5) passes (0.4, 0.3, 0.2) at
     * each of its two surfaces: (0.16, 0.09, 0.04).  One shadow ray, one hit. */
    add_sphere(v3(0, 0, 5), 1, glass);
    intersect_prepare(&s);
    assert_vec3_eq(shadow_transmittance(&ctx, P, N, LIGHT, &COLOR, &st), v3(0.16, 0.09, 0.04));
    cr_assert_eq(st.c[ST_SHADOW_RAYS], 1);
    cr_assert_eq(st.c[ST_SHADOW_HITS], 1);
}

Test(shadow, color_white_glass_is_filter_and_opaque_stops_everything)
{
    int white = scene_add_material(&s, (material){.color = {1, 1, 1}, .t = 0.5, .ior = 1.5});
    add_square(2, 5, white);
    intersect_prepare(&s);
    assert_vec3_eq(shadow_transmittance(&ctx, P, N, LIGHT, &COLOR, &st), v3(0.5, 0.5, 0.5));
    add_sphere(v3(0, 0, 6), 1, opaque);
    assert_vec3_eq(shadow_transmittance(&ctx, P, N, LIGHT, &COLOR, &st), v3(0, 0, 0));
}

Test(shadow, color_red_glass_casts_a_red_shadow)
{
    /* The lit square under a red glass sphere (colour (1, 0, 0), T = 0.5):
     * red gets 0.25 of its diffuse term, green and blue only the ambient:
     * (0.04 + 0.25 × 0.4, 0.03, 0.02).  In filter mode all three get 0.25. */
    int red = scene_add_material(&s, (material){.color = {1, 0, 0}, .t = 0.5, .ior = 1.5});
    int sq = add_square(0, 5, matte);
    add_sphere(v3(0, 0, 5), 1, red);
    add_light(LIGHT, v3(1, 1, 1));
    intersect_prepare(&s);
    hit h = origin_hit(sq);
    ray eye = make_ray(v3(0, 0, 5), v3(0, 0, -1));
    assert_vec3_eq(shadow_shade(&ctx, &h, eye, &COLOR, &st), v3(0.14, 0.03, 0.02));
    assert_vec3_eq(shadow_shade(&ctx, &h, eye, &FILTER, &st), v3(0.14, 0.105, 0.07));
}

/* ------------------------------------------------------------ observers */

typedef struct {
    ray_observer base;
    int n, light[4];
    vec3 from[4], passed[4];
} shadow_log;

static void log_shadow(ray_observer *o, int light, vec3 from, vec3 passed)
{
    shadow_log *log = (shadow_log *)o;
    cr_assert_lt(log->n, 4);
    log->light[log->n] = light;
    log->from[log->n] = from;
    log->passed[log->n++] = passed;
}

Test(shadow, the_observer_hears_every_shadow_ray_with_its_light)
{
    /* Three lights: 0 above behind a glass sphere, 1 below the surface (no
     * shadow ray), 2 above and free.  The observer hears lights 0 and 2,
     * from the biased origin, with what got through. */
    int sq = add_square(0, 5, matte);
    add_sphere(v3(0, 0, 5), 1, glass);
    add_light(LIGHT, v3(1, 1, 1));
    add_light(v3(0, 0, -10), v3(1, 1, 1));
    add_light(v3(20, 0, 10), v3(1, 1, 1));
    intersect_prepare(&s);
    shadow_log log = {.base = {.shadow = log_shadow}};
    ctx.observer = &log.base;
    hit h = origin_hit(sq);
    shadow_shade(&ctx, &h, make_ray(v3(0, 0, 5), v3(0, 0, -1)), &FILTER, &st);
    cr_assert_eq(log.n, 2);
    cr_assert_eq(st.c[ST_SHADOW_RAYS], 2);
    cr_assert_eq(log.light[0], 0);
    cr_assert_eq(log.light[1], 2);
    assert_vec3_eq(log.from[0], v3(0, 0, 1e-6));
    assert_vec3_eq(log.passed[0], v3(0.25, 0.25, 0.25));
    assert_vec3_eq(log.passed[1], v3(1, 1, 1));
}
