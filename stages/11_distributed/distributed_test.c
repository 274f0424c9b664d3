/* Known answers for distributed.c, scenes built in code and traced as the
 * stage traces them (stage 07's items, moved by motion.c, under a BVH):
 *   - white furnaces: a glossy mirror or a translucent window of ior 1 under
 *     a white background (no lights, no ambient) neither makes nor loses
 *     light at normal incidence (every sample exactly 1), and at a grazing
 *     view loses just the share of the lobe that falls below the surface,
 *     which a quadrature of the lobe gives;
 *   - an emitting surface seen by an eye ray is its radiance, exactly;
 *   - a sample's time reaches its shadow rays: a blocker that moves into
 *     the light's way late in the shutter darkens the point only then. */
#include <criterion/criterion.h>
#include <criterion/logging.h>
#include <math.h>
#include <string.h>

#include "02_intersections/intersect.h"
#include "07_surfaces/surfaces.h"
#include "09_bvh/bvh.h"
#include "11_distributed/distributed.h"
#include "11_distributed/gloss.h"
#include "11_distributed/motion.h"
#include "testing.h"

#define EPS 1e-12
#define SEED 20250611u
#define BIAS 1e-9

static scene s;
static stats st;
static distributed d;
/* the stage's query: stage 07's items, the moving ones moved, in a BVH */
static surfaces sf;
static surfaces_items it;
static motion_items mi;
static accel a;
static bool built;

static void setup(void)
{
    scene_init(&s);
    s.ambient = 0;
    s.background = v3(1, 1, 1);
    memset(&st, 0, sizeof st);
    d = (distributed){0};
    built = false;
}

static void teardown(void)
{
    if (built) {
        accel_free(&a);
        motion_items_free(&mi);
        surfaces_items_free(&it);
        area_lights_free(&d.lights);
    }
    scene_free(&s);
}

TestSuite(distributed, .init = setup, .fini = teardown);

static int add_material(material m)
{
    int i = scene_add_material(&s, m);
    cr_assert_geq(i, 0);
    return i;
}

static int add_sphere(vec3 c, double r, int material)
{
    primitive p = {.kind = PRIM_SPHERE, .material = material, .u.sphere = {c, r}};
    int i = scene_add_prim(&s, p);
    cr_assert_geq(i, 0);
    return i;
}

/* The square [−h,h]² in the plane z = z0, normal +z. */
static int add_square(double z0, double h, int material)
{
    int first = s.nverts;
    vec3 v[] = {{-h, -h, z0}, {h, -h, z0}, {h, h, z0}, {-h, h, z0}};
    for (int i = 0; i < 4; i++)
        cr_assert_geq(scene_add_vertex(&s, v[i], v3(0, 0, 0)), 0);
    primitive p = {.kind = PRIM_POLYGON, .material = material, .u.poly = {first, 4}};
    int i = scene_add_prim(&s, p);
    cr_assert_geq(i, 0);
    return i;
}

/* The view, then what main.c builds from the scene: the lens, the tracer
 * (max depth 2), the area lights, the query; random samples, n a pixel. */
static void prepare(vec3 from, vec3 at, vec3 up, double angle_deg, int res, double aperture, int n)
{
    s.view = (view){.from = from, .at = at, .up = up, .angle_deg = angle_deg, .xres = res, .yres = res};
    s.has_view = true;
    intersect_prepare(&s);
    cr_assert(lens_from_view(&s.view, res, res, aperture, 0, &d.lens));
    d.tr = (tracer){.ctx = {.s = &s}, .cam = d.lens.cam, .shadow = {.bias = BIAS, .transparent = SHADOW_OPAQUE},
                    .max_depth = 2, .min_weight = 1.0 / 256};
    char err[256] = "";
    cr_assert_eq(area_lights_find(&s, &d.lights, err, sizeof err), 0, "%s", err);
    sf = (surfaces){.s = &s};
    cr_assert_eq(surfaces_items_make(&sf, &it), 0);
    cr_assert_eq(motion_items_make(&it, &mi), 0);
    cr_assert_eq(accel_build(&bvh_wide_method, &mi.items, &a), 0);
    built = true;
    d.tr.ctx.query = accel_query(&a);
    d.sampler = SAMPLER_RANDOM;
    d.spp = n;
    d.seed = SEED;
    d.light_samples = 1;
    d.shutter_open = 0;
    d.shutter_close = 1;
}

/* Sample `index` of the ray r, traced as an eye ray with its own sampler. */
static vec3 trace_sample(ray r, int index)
{
    rng g = rng_for_sample(SEED, 0, 0, index);
    sampler sm;
    sampler_start(&sm, d.sampler, d.spp, d.seed, 0, 0, index, &g);
    return distributed_trace(&d, &d.tr, r, 1, 1.0, &sm, &st);
}

/* Sample `index` of pixel (x, y), as render() asks for it. */
static vec3 pixel_sample(int x, int y, int index)
{
    rng g = rng_for_sample(SEED, x, y, index);
    return distributed_sample(&d, x, y, index, &g, &st);
}

/* ---------------------------------------------------------------- white furnaces */

/* The share of the lobe cos^g about an axis at angle θ from the normal that
 * lies above the surface: ∫ (g + 1) c^g frac(c) dc over c = cos α in
 * [0, 1], frac(c) the share of the turn φ about the axis with
 * c cos θ + sin α sin θ cos φ > 0 (all of it when cot α cot θ >= 1). */
/* (The midpoint rule is within 1e-7 for g = 100.) */
static double lobe_above(double g, double theta)
{
    const int steps = 200000;
    double sum = 0;
    for (int i = 0; i < steps; i++) {
        double c = (i + 0.5) / steps, sn = sqrt(1 - c * c);
        double frac = 1;
        if (sn * sin(theta) > c * cos(theta))
            frac = acos(-c * cos(theta) / (sn * sin(theta))) / RT_PI;
        sum += (g + 1) * pow(c, g) * frac;
    }
    return sum / steps;
}

/* n samples of the ray that meets the origin at angle θ from the normal +z,
 * from above: every sample at most 1; at normal incidence every sample is
 * exactly 1; at a slant the mean is the lobe's share above the surface
 * (rays perturbed below it are not traced and carry nothing). */
static void assert_furnace(double g, const char *what)
{
    /* Depth 3, one more than the eye ray and its perturbed child need: a
     * child perturbed below the surface, were it traced, would cross the
     * surface from behind at depth 2 and bring back the background at
     * depth 3, and the grazing views would lose nothing. */
    d.tr.max_depth = 3;
    const int n = 40000;
    const double deg[] = {0, 60, 87};
    for (int k = 0; k < 3; k++) {
        double theta = deg[k] * RT_PI / 180;
        vec3 from = v3(-5 * sin(theta), 0, 5 * cos(theta));
        ray r = {from, v3_normalize(v3_neg(from)), 0};
        double sum = 0, sum2 = 0;
        for (int i = 0; i < n; i++) {
            vec3 v = trace_sample(r, i);
            cr_assert(v.x == v.y && v.y == v.z, "%s: a grey furnace gave colour (%g, %g, %g)", what, v.x, v.y, v.z);
            cr_assert(v.x <= 1 + EPS && v.x >= 0, "%s, g = %g at %g°: sample %d is %.17g: light was made", what, g,
                      deg[k], i, v.x);
            if (k == 0)
                cr_assert(fabs(v.x - 1) <= EPS, "%s, g = %g at normal incidence: sample %d is %.17g, not 1", what, g,
                          i, v.x);
            sum += v.x;
            sum2 += v.x * v.x;
        }
        double mean = sum / n, se = sqrt(fmax(0, sum2 / n - mean * mean) / (n - 1));
        double want = k == 0 ? 1 : lobe_above(g, theta);
        cr_log_info("distributed: %s, g = %g at %g°: mean %.6f ± %.2g (expected %.6f)", what, g, deg[k], mean, se,
                    want);
        cr_assert(fabs(mean - want) < 3 * se + 1e-6, "%s, g = %g at %g°: mean %.9f, expected %.9f ± 3 × %.2g", what,
                  g, deg[k], mean, want, se);
        if (k < 2)
            continue;
        /* Grazing: a good share of the lobe is below the surface, and is lost. */
        cr_assert(want < 0.99, "the grazing view loses too little to be seen (%g)", want);
        cr_assert(se < 0.01 * want, "%s: the standard error %.2g is too large", what, se);
        cr_assert(mean + 3 * se < 1, "%s, g = %g at %g°: nothing lost below the surface (%.6f)", what, g, deg[k], mean);
    }
}

Test(distributed, glossy_mirror_in_a_white_furnace_neither_makes_nor_loses_light)
{
    const double gloss[] = {1, 10, 100};
    for (int k = 0; k < 3; k++) {
        if (k > 0) {
            teardown();
            setup();
        }
        int mirror = add_material((material){.color = {1, 1, 1}, .ks = 1, .gloss = gloss[k]});
        add_square(0, 100, mirror);
        prepare(v3(0, 0, 5), v3(0, 0, 0), v3(0, 1, 0), 40, 8, 0, 40000);
        assert_furnace(gloss[k], "glossy mirror");
    }
}

Test(distributed, translucent_window_in_a_white_furnace_neither_makes_nor_loses_light)
{
    /* T = 1, ior 1: the transmitted ray goes straight on, then is spread by
     * the translucency lobe; rays spread back above the pane carry nothing. */
    const double translucency[] = {1, 10, 100};
    for (int k = 0; k < 3; k++) {
        if (k > 0) {
            teardown();
            setup();
        }
        int pane = add_material((material){.color = {1, 1, 1}, .t = 1, .ior = 1, .translucency = translucency[k]});
        add_square(0, 100, pane);
        prepare(v3(0, 0, 5), v3(0, 0, 0), v3(0, 1, 0), 40, 8, 0, 40000);
        assert_furnace(translucency[k], "translucent window");
    }
}

/* ---------------------------------------------------------------- light sources */

Test(distributed, emitting_sphere_seen_by_an_eye_ray_is_its_radiance_exactly)
{
    /* A light source stops the ray (the slide's rule): no Phong, no area
     * light, no reflection or refraction added, whatever else its material
     * has; through a lens of some aperture, at any time. */
    int glow = add_material((material){.color = {1, 1, 1}, .kd = 1, .ks = 0.5, .shine = 10, .t = 0.3, .ior = 1.5,
                                       .emit = {3, 2, 1}, .gloss = 10});
    add_sphere(v3(0, 0, 0), 1, glow);
    add_square(-2, 10, add_material((material){.color = {1, 1, 1}, .kd = 1}));
    scene_add_light(&s, (light){.pos = {0, 3, 3}, .color = {1, 1, 1}, .has_color = true});
    s.ambient = 0.3;
    prepare(v3(0, 0, 5), v3(0, 0, 0), v3(0, 1, 0), 10, 3, 0.05, 64);
    for (int i = 0; i < 64; i++) {
        vec3 v = pixel_sample(1, 1, i);
        cr_assert(v.x == 3 && v.y == 2 && v.z == 1, "sample %d: (%.17g, %.17g, %.17g), not the emitted (3, 2, 1)", i,
                  v.x, v.y, v.z);
    }
}

/* ---------------------------------------------------------------- time */

/* A white floor lit by a point light straight above the origin; a ball of
 * radius 2 at height 5 moves from x = −6 to x = 0 over the shutter, into
 * the shadow ray's way when its centre is within 2 of x = 0: for t > 2/3.
 * The camera looks at the origin from the side, never through the ball. */
static void moving_blocker_scene(double open, double close, int n)
{
    add_square(0, 20, add_material((material){.color = {1, 1, 1}, .kd = 1}));
    int ball = add_sphere(v3(-6, 0, 5), 2, add_material((material){.color = {1, 1, 1}, .kd = 1}));
    s.prims[ball].motion = v3(6, 0, 0);
    scene_add_light(&s, (light){.pos = {0, 0, 10}, .color = {1, 1, 1}, .has_color = true});
    prepare(v3(6, 0, 3), v3(0, 0, 0), v3(0, 0, 1), 0.01, 1, 0, n);
    d.shutter_open = open;
    d.shutter_close = close;
}

/* The share of n samples of the pixel that are lit (value near 1; the rest
 * exactly 0). */
static double lit_share(int n)
{
    int lit = 0;
    for (int i = 0; i < n; i++) {
        vec3 v = pixel_sample(0, 0, i);
        cr_assert(v.x == 0 || fabs(v.x - 1) < 1e-6, "sample %d: %.17g, neither lit nor dark", i, v.x);
        lit += v.x > 0;
    }
    return (double)lit / n;
}

Test(distributed, sample_time_reaches_the_shadow_rays)
{
    const int n = 2000;
    moving_blocker_scene(0.8, 1, n);
    double late = lit_share(n);
    d.shutter_open = 0;
    d.shutter_close = 0.2;
    double early = lit_share(n);
    cr_log_info("distributed: moving blocker: lit %.3f of the samples in [0.8, 1], %.3f in [0, 0.2]", late, early);
    cr_assert(late == 0, "the blocker is in the way late in the shutter, yet %.3f of the samples are lit", late);
    cr_assert(early == 1, "the blocker is far away early in the shutter, yet %.3f of the samples are dark",
              1 - early);
}

Test(distributed, moving_blocker_shadows_the_point_for_its_share_of_the_shutter)
{
    const int n = 40000;
    moving_blocker_scene(0, 1, n);
    double lit = lit_share(n), want = 2.0 / 3, se = sqrt(want * (1 - want) / n);
    cr_log_info("distributed: moving blocker: lit %.5f ± %.2g of the shutter (expected %.5f)", lit, se, want);
    cr_assert(fabs(lit - want) < 3 * se, "lit %.5f of the shutter, expected %.5f ± 3 × %.2g", lit, want, se);
}

/* ---------------------------------------------------------------- glossy highlights of area lights */

/* A glossy mirror (Ks 1, Kd 0, gloss g) seen straight down, under a sphere
 * light of radiance L straight above: its reflection of the light is
 * L ∫ lobe over the light's cone, and the lobe (g + 1)/(2π) cos^g α over a
 * cap of half-angle θ integrates to 1 − cos^(g+1) θ.  The light samples and
 * the reflected ray share it by multiple importance sampling
 * (arealight.h): their weights must add up to 1 in every direction, or the
 * estimate is off (a weight dropped from either side loses up to the whole
 * highlight, a weight of 1 on both counts it twice). */
static void glossy_highlight(double g, double radius, int light_samples)
{
    s.background = v3(0, 0, 0);
    int mirror = add_material((material){.color = {1, 1, 1}, .ks = 1, .shine = 10, .gloss = g, .ior = 1});
    int light = add_material((material){.color = {1, 1, 1}, .emit = {4, 4, 4}, .ior = 1});
    add_square(0, 50, mirror);
    double height = 5;
    add_sphere(v3(0, 0, height), radius, light);
    prepare(v3(0, -1, 2), v3(0, 0, 0), v3(0, 0, 1), 40, 8, 0, 1 << 14);
    d.light_samples = light_samples;
    ray down = {v3(0.3, 0.2, 1), v3(0, 0, -1), 0};
    /* from the hit point (0.3, 0.2, 0) the light's centre is nearly straight up */
    vec3 p = v3(0.3, 0.2, 0), c = v3(0, 0, height);
    double dist = v3_length(v3_sub(c, p));
    /* Exact: ∫ over the cone toward the sphere of the lobe about +z,
     * by quadrature over the cone (in its own frame). */
    double cos_max = sqrt(1 - radius * radius / (dist * dist));
    vec3 axis = v3_scale(v3_sub(c, p), 1 / dist), b1, b2;
    gloss_frame(axis, &b1, &b2);
    double exact = 0;
    int nt = 2000, np = 256;
    for (int i = 0; i < nt; i++) {
        double ct = 1 - (1 - cos_max) * (i + 0.5) / nt, stt = sqrt(1 - ct * ct);
        for (int j = 0; j < np; j++) {
            double phi = 2 * RT_PI * (j + 0.5) / np;
            vec3 w = v3_add(v3_scale(axis, ct), v3_add(v3_scale(b1, stt * cos(phi)), v3_scale(b2, stt * sin(phi))));
            exact += gloss_lobe(v3(0, 0, 1), g, w);
        }
    }
    exact *= 4 * (2 * RT_PI * (1 - cos_max)) / (nt * np); /* L = 4 */
    int n = 1 << 14;
    double sum = 0, sum2 = 0;
    for (int k = 0; k < n; k++) {
        double v = trace_sample(down, k).y;
        sum += v;
        sum2 += v * v;
    }
    double mean = sum / n, se = sqrt((sum2 / n - mean * mean) / (n - 1));
    cr_log_info("gloss %g, light radius %g, %d light samples: %.5f +- %.5f, exact %.5f", g, radius, light_samples,
                mean, se, exact);
    cr_assert(se < 0.01 * exact, "too noisy to tell: se %g of %g", se, exact);
    cr_assert(fabs(mean - exact) < 3 * se + 1e-9, "gloss %g, radius %g: %g, exact %g (se %g)", g, radius, mean,
              exact, se);
}

Test(distributed, a_glossy_mirror_reflects_a_small_light_by_its_lobe) { glossy_highlight(50, 0.3, 1); }
Test(distributed, a_rough_mirror_reflects_a_large_light_by_its_lobe) { glossy_highlight(2, 2, 1); }
Test(distributed, a_sharp_mirror_reflects_a_large_light_by_its_lobe) { glossy_highlight(2000, 2, 4); }
