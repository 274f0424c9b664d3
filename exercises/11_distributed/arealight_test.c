/* Known answers for arealight.c: the light a white Lambertian floor point
 * reflects from area lights whose irradiance is known in closed form,
 * estimated by Monte Carlo and held within three standard errors (each
 * below 1 % of the answer, so a wrong factor cannot hide in the noise):
 *   - a sphere of radius r seen at distance d, its centre at angle φ from
 *     the normal, wholly above the horizon: E = π L sin²θ cos φ with
 *     sin θ = r / d, so the floor reflects Kd L sin²θ cos φ;
 *   - a polygon: Lambert's formula, E = (L / 2) |Σ γ_i n · unit(v_i × v_i+1)|;
 *   - a sky-filling emitter: the floor reflects exactly L;
 *   - a ball between the point and a sphere light hides the cone of
 *     directions within β of the axis: E = π L (sin²θ − sin²β).
 * And: the Phong lobe of area_brdf reflects exactly what it receives at
 * normal incidence, whatever its exponent, and never more; which polygons
 * area_lights_find refuses; a moving light is sampled where it is. */
#include <criterion/criterion.h>
#include <criterion/logging.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "02_intersections/intersect.h"
#include "11_distributed/arealight.h"
#include "testing.h"

#define EPS 1e-12
#define SEED 20250611u
#define BIAS 1e-6

static scene s;
static stats st;
static trace_ctx ctx; /* linear search */
static area_lights al;
static int floor_prim;
static const shadow_opts OPAQUE = {.bias = BIAS, .transparent = SHADOW_OPAQUE};

/* The point every test lights: the origin of a white floor in z = 0, seen
 * from straight above. */
#define P v3(0, 0, 0)
#define N v3(0, 0, 1)

static int add_material(material m)
{
    int i = scene_add_material(&s, m);
    cr_assert_geq(i, 0);
    return i;
}

static int add_emitter(vec3 radiance)
{
    material m = {.emit = radiance};
    return add_material(m);
}

static int add_sphere(vec3 c, double r, int material)
{
    primitive p = {.kind = PRIM_SPHERE, .material = material, .u.sphere = {c, r}, .line = s.nprims + 1};
    int i = scene_add_prim(&s, p);
    cr_assert_geq(i, 0);
    return i;
}

static int add_polygon(const vec3 *v, int n, int material)
{
    int first = s.nverts;
    for (int k = 0; k < n; k++)
        cr_assert_geq(scene_add_vertex(&s, v[k], v3(0, 0, 0)), 0);
    primitive p = {.kind = PRIM_POLYGON, .material = material, .u.poly = {first, n}, .line = s.nprims + 1};
    int i = scene_add_prim(&s, p);
    cr_assert_geq(i, 0);
    return i;
}

static void setup(void)
{
    scene_init(&s);
    snprintf(s.path, sizeof s.path, "lights.nff");
    s.ambient = 0;
    memset(&st, 0, sizeof st);
    ctx = (trace_ctx){.s = &s};
    al = (area_lights){0};
    material white = {.color = {1, 1, 1}, .kd = 1};
    const vec3 square[] = {{-50, -50, 0}, {50, -50, 0}, {50, 50, 0}, {-50, 50, 0}};
    floor_prim = add_polygon(square, 4, add_material(white));
}

static void teardown(void)
{
    area_lights_free(&al);
    scene_free(&s);
}

TestSuite(arealight, .init = setup, .fini = teardown);

static void find_lights(void)
{
    intersect_prepare(&s);
    char err[256] = "";
    cr_assert_eq(area_lights_find(&s, &al, err, sizeof err), 0, "%s", err);
}

/* ---------------------------------------------------------------- estimates */

typedef struct {
    double mean, se; /* of the first channel */
    vec3 sum;
    int n;
} estimate;

/* The direct light at the floor point P seen from above: n independent
 * samples, each from its own generator (rng_for_sample) and a random
 * sampler, one light sample each. */
static estimate direct_light(int n, double time)
{
    hit h = {.t = 5, .p = P, .n = N, .ns = N, .prim = floor_prim};
    ray r = {v3(0, 0, 5), v3(0, 0, -1), time};
    trace_ctx c = ctx;
    c.time = time;
    double sum = 0, sum2 = 0;
    estimate e = {.n = n};
    for (int i = 0; i < n; i++) {
        rng g = rng_for_sample(SEED, 0, 0, i);
        sampler sm;
        sampler_start(&sm, SAMPLER_RANDOM, n, SEED, 0, 0, i, &g);
        vec3 v = area_light_direct(&c, &al, &h, r, &OPAQUE, &sm, 1, true, NULL, &st);
        cr_assert(isfinite(v.x) && isfinite(v.y) && isfinite(v.z) && v.x >= 0, "sample %d: (%g, %g, %g)", i, v.x,
                  v.y, v.z);
        e.sum = v3_add(e.sum, v);
        sum += v.x;
        sum2 += v.x * v.x;
    }
    e.mean = sum / n;
    e.se = sqrt(fmax(0, sum2 / n - e.mean * e.mean) / (n - 1));
    return e;
}

/* Within three standard errors of the answer, with the standard error
 * itself below 1 % of it (else the test could not tell a wrong factor). */
static void assert_estimate(estimate e, double want, const char *what)
{
    cr_log_info("arealight: %s: %.6f ± %.2g (expected %.6f)", what, e.mean, e.se, want);
    cr_assert(e.se < 0.01 * want, "%s: standard error %.3g is too large for %g", what, e.se, want);
    cr_assert(fabs(e.mean - want) < 3 * e.se, "%s: estimated %.6f, expected %.6f ± 3 × %.2g (off by %.1f SE)", what,
              e.mean, want, e.se, (e.mean - want) / e.se);
}

/* ---------------------------------------------------------------- a sphere light */

Test(arealight, sphere_light_reflects_kd_l_sin2_theta_cos_phi)
{
    /* r = 1, d = 4: sin θ = 1/4, θ ≈ 14.5°; at φ = 60° its rim is at 74.5°,
     * above the horizon.  A coloured radiance: the channels are exact
     * multiples of each other (powers of two). */
    const double d = 4, radius = 1, deg[] = {0, 30, 60};
    const vec3 L = {2, 1, 0.5};
    int light = add_sphere(v3(0, 0, d), radius, add_emitter(L));
    find_lights();
    for (int k = 0; k < 3; k++) {
        double phi = deg[k] * RT_PI / 180;
        s.prims[light].u.sphere.center = v3(d * sin(phi), 0, d * cos(phi));
        estimate e = direct_light(40000, 0);
        char what[64];
        snprintf(what, sizeof what, "sphere light at %g°", deg[k]);
        assert_estimate(e, L.x * (radius * radius) / (d * d) * cos(phi), what);
        cr_assert(fabs(e.sum.y - e.sum.x / 2) <= EPS * e.sum.x && fabs(e.sum.z - e.sum.x / 4) <= EPS * e.sum.x,
                  "the channels are not in the ratio of the radiance");
    }
}

Test(arealight, sphere_samples_lie_on_the_near_side_of_the_light)
{
    /* Every direction inside the cone of half-angle θmax about the centre,
     * landing on the sphere, its normal turned toward p, pdf 1 / (2π (1 −
     * cos θmax)). */
    vec3 c = v3(1, -2, 3);
    double radius = 0.5, d = v3_length(c), cos_max = sqrt(1 - radius * radius / (d * d));
    add_sphere(c, radius, add_emitter(v3(1, 1, 1)));
    find_lights();
    for (int i = 0; i < 64; i++)
        for (int j = 0; j < 16; j++) {
            light_sample ls;
            cr_assert(area_light_sample(&s, &al.l[0], P, 0, (i + 0.5) / 64, (j + 0.5) / 16, &ls));
            cr_assert(fabs(v3_length(ls.wi) - 1) < EPS);
            cr_assert(v3_dot(ls.wi, c) / d >= cos_max - EPS, "a direction outside the cone");
            cr_assert(fabs(v3_length(v3_sub(ls.x, c)) - radius) < 1e-9, "a point off the sphere");
            cr_assert(fabs(ls.dist - v3_length(ls.x)) < 1e-9);
            cr_assert(v3_dot(ls.n, ls.wi) <= 1e-9, "the light's normal faces away from p");
            cr_assert(fabs(ls.pdf * 2 * RT_PI * (1 - cos_max) - 1) < 1e-9, "pdf %g", ls.pdf);
        }
}

Test(arealight, white_surface_under_a_sky_filling_emitter_reflects_exactly_its_radiance)
{
    /* A ball of radius 100 whose lowest point is 0.001 above p fills all but
     * 2·10⁻⁵ of p's sky: sin²θ = (100 / 100.001)².  Kd = 1: what comes in
     * goes out, L (the slide's energy argument). */
    const double L = 1.5, R = 100, gap = 0.001;
    add_sphere(v3(0, 0, R + gap), R, add_emitter(v3(L, L, L)));
    find_lights();
    estimate e = direct_light(1000000, 0);
    double sin2 = (R / (R + gap)) * (R / (R + gap));
    assert_estimate(e, L * sin2, "sky-filling sphere");
    cr_assert(fabs(e.mean - L) < 0.002 * L, "reflected %.6f, not the emitted %.6f", e.mean, L);
}

/* ---------------------------------------------------------------- polygon lights */

/* Lambert's formula for the irradiance at p (normal n) from a polygon of
 * uniform radiance L: E = (L/2) |Σ_i γ_i n · unit(v_i × v_i+1)|, v_i the
 * vertices relative to p, γ_i the angle between v_i and v_i+1; reflected by
 * white Kd = 1, E / π. */
static double lambert_reflected(const vec3 *v, int count, vec3 p, vec3 n, double L)
{
    double sum = 0;
    for (int i = 0; i < count; i++) {
        vec3 a = v3_normalize(v3_sub(v[i], p)), b = v3_normalize(v3_sub(v[(i + 1) % count], p));
        double gamma = acos(fmax(-1, fmin(1, v3_dot(a, b))));
        sum += gamma * v3_dot(n, v3_normalize(v3_cross(a, b)));
    }
    return L / 2 * fabs(sum) / RT_PI;
}

Test(arealight, tilted_square_light_reflects_lamberts_irradiance)
{
    /* A unit-half-side square centred at (1, 0.5, 3), tilted 30° about y. */
    const double L = 3, a = 1, tilt = 30 * RT_PI / 180;
    vec3 c = v3(1, 0.5, 3), e1 = v3(cos(tilt), 0, sin(tilt)), e2 = v3(0, 1, 0);
    vec3 v[4] = {v3_add(c, v3_add(v3_scale(e1, -a), v3_scale(e2, -a))),
                 v3_add(c, v3_add(v3_scale(e1, a), v3_scale(e2, -a))),
                 v3_add(c, v3_add(v3_scale(e1, a), v3_scale(e2, a))),
                 v3_add(c, v3_add(v3_scale(e1, -a), v3_scale(e2, a)))};
    add_polygon(v, 4, add_emitter(v3(L, L, L)));
    find_lights();
    cr_assert_float_eq(al.l[0].area, 4 * a * a, 1e-12);
    assert_estimate(direct_light(40000, 0), lambert_reflected(v, 4, P, N, L), "tilted square light");
}

Test(arealight, tilted_triangle_light_reflects_lamberts_irradiance)
{
    const double L = 2;
    vec3 v[3] = {{-1, -1, 2}, {1.5, -0.5, 2.5}, {0, 1.5, 4}};
    add_polygon(v, 3, add_emitter(v3(L, L, L)));
    find_lights();
    assert_estimate(direct_light(40000, 0), lambert_reflected(v, 3, P, N, L), "tilted triangle light");
}

Test(arealight, polygon_light_is_two_sided_and_either_winding_is_the_same)
{
    /* The same triangle wound the other way emits the same. */
    const double L = 2;
    vec3 v[3] = {{0, 1.5, 4}, {1.5, -0.5, 2.5}, {-1, -1, 2}};
    add_polygon(v, 3, add_emitter(v3(L, L, L)));
    find_lights();
    assert_estimate(direct_light(40000, 0), lambert_reflected(v, 3, P, N, L), "triangle light wound clockwise");
}

/* ---------------------------------------------------------------- the reflectance */

/* ∫ f(wi, wo) cos θi dωi over the hemisphere of unit normal z: the midpoint
 * rule in cos θi (fine enough for Shine 100) and in φ. */
static vec3 albedo(const material *m, vec3 wo)
{
    const int nc = 20000, nphi = 48;
    vec3 sum = v3(0, 0, 0);
    for (int i = 0; i < nc; i++) {
        double c = (i + 0.5) / nc, sn = sqrt(1 - c * c);
        for (int j = 0; j < nphi; j++) {
            double phi = 2 * RT_PI * (j + 0.5) / nphi;
            vec3 wi = v3(sn * cos(phi), sn * sin(phi), c);
            sum = v3_add(sum, v3_scale(area_brdf(m, N, wo, wi, true), c));
        }
    }
    return v3_scale(sum, 2 * RT_PI / ((double)nc * nphi));
}

Test(arealight, phong_lobe_reflects_everything_at_normal_incidence)
{
    /* Ks (Shine + 2) / (2π) cos^Shine: ∫ (n + 2) c^(n+1) dc = 1 at wo = n. */
    const double shines[] = {0, 1, 10, 100};
    for (int k = 0; k < 4; k++) {
        material m = {.color = {0.3, 0.6, 0.9}, .kd = 0, .ks = 1, .shine = shines[k]};
        vec3 a = albedo(&m, N);
        cr_log_info("arealight: Phong lobe, Shine %g: albedo at normal incidence %.6f", shines[k], a.x);
        cr_assert(fabs(a.x - 1) < 1e-3 && a.x == a.y && a.y == a.z, "Shine %g: albedo (%.6f, %.6f, %.6f), not 1",
                  shines[k], a.x, a.y, a.z);
    }
}

Test(arealight, phong_lobe_never_reflects_more_than_it_receives)
{
    const double shines[] = {0, 1, 10, 100}, view_deg[] = {30, 60, 85};
    for (int k = 0; k < 4; k++)
        for (int j = 0; j < 3; j++) {
            double t = view_deg[j] * RT_PI / 180;
            material m = {.color = {1, 1, 1}, .ks = 1, .shine = shines[k]};
            vec3 a = albedo(&m, v3(sin(t), 0, cos(t)));
            cr_log_info("arealight: Phong lobe, Shine %g, view at %g°: albedo %.6f", shines[k], view_deg[j], a.x);
            cr_assert(a.x <= 1 + 1e-3, "Shine %g, view at %g°: albedo %.6f > 1", shines[k], view_deg[j], a.x);
        }
}

Test(arealight, diffuse_part_reflects_kd_times_the_colour)
{
    material m = {.color = {1, 0.5, 0.25}, .kd = 0.7};
    vec3 a = albedo(&m, v3(0.6, 0, 0.8));
    cr_assert(fabs(a.x - 0.7) < 1e-6 && fabs(a.y - 0.35) < 1e-6 && fabs(a.z - 0.175) < 1e-6,
              "albedo (%.9f, %.9f, %.9f), expected Kd × colour (0.7, 0.35, 0.175)", a.x, a.y, a.z);
}

/* ---------------------------------------------------------------- finding lights */

Test(arealight, find_lists_exactly_the_emitting_primitives)
{
    int dull = add_material((material){.color = {1, 1, 1}, .kd = 1}), glow = add_emitter(v3(0, 0.1, 0));
    const vec3 tri[] = {{0, 0, 1}, {2, 0, 1}, {0, 3, 1}};
    const vec3 quad[] = {{0, 0, 2}, {2, 0, 2}, {2, 1, 2}, {0, 1, 2}};
    add_sphere(v3(5, 5, 5), 1, dull);
    int a = add_sphere(v3(-5, 5, 5), 1, glow);
    int b = add_polygon(tri, 3, glow);
    add_polygon(quad, 4, dull);
    int c = add_polygon(quad, 4, glow);
    find_lights();
    cr_assert_eq(al.n, 3);
    cr_assert(al.l[0].prim == a && al.l[1].prim == b && al.l[2].prim == c, "lights %d %d %d", al.l[0].prim,
              al.l[1].prim, al.l[2].prim);
    cr_assert_eq(al.l[0].area, 0);
    cr_assert_float_eq(al.l[1].area, 3, EPS);
    cr_assert_float_eq(al.l[2].area, 2, EPS);
}

Test(arealight, find_without_emitters_finds_nothing)
{
    find_lights();
    cr_assert_eq(al.n, 0);
}

static void assert_refused(const char *why)
{
    intersect_prepare(&s);
    char err[256] = "";
    cr_assert_eq(area_lights_find(&s, &al, err, sizeof err), -1, "accepted a polygon light that %s", why);
    char want[64];
    snprintf(want, sizeof want, "lights.nff:%d: ", s.prims[s.nprims - 1].line);
    cr_assert(strncmp(err, want, strlen(want)) == 0, "the message '%s' does not start with '%s'", err, want);
    cr_log_info("arealight: refused: %s", err);
}

Test(arealight, find_refuses_a_polygon_light_its_fan_would_fold)
{
    /* A dart, fanned from a neighbour of its reflex vertex (1, 0): the fan's
     * second triangle turns the other way. */
    const vec3 dart[] = {{2, 1, 1}, {1, 0, 1}, {2, -1, 1}, {0, 0, 1}};
    add_polygon(dart, 4, add_emitter(v3(1, 1, 1)));
    assert_refused("is not convex");
}

Test(arealight, find_refuses_a_polygon_light_without_area)
{
    const vec3 line[] = {{0, 0, 1}, {1, 1, 1}, {3, 3, 1}};
    add_polygon(line, 3, add_emitter(v3(1, 1, 1)));
    assert_refused("has no area");
}

/* ---------------------------------------------------------------- soft shadows */

Test(arealight, ball_between_point_and_light_casts_the_penumbra_the_cone_says)
{
    /* Light: radius 1 at height 4, sin θ = 1/4.  Blocker: radius 0.25 at
     * height 2, sin β = 1/8: it hides every direction within β of the axis
     * and no other, so E = π L (sin²θ − sin²β) and the floor reflects
     * L (1/16 − 1/64) = 3L/64: less than unshadowed, more than nothing. */
    const double L = 2;
    add_sphere(v3(0, 0, 4), 1, add_emitter(v3(L, L, L)));
    int blocker = add_sphere(v3(0, 0, 2), 0.25, add_material((material){.color = {1, 1, 1}, .kd = 1}));
    find_lights();
    estimate e = direct_light(40000, 0);
    assert_estimate(e, L * (1.0 / 16 - 1.0 / 64), "penumbra of a ball under a sphere light");
    cr_assert(e.mean > 0 && e.mean < L / 16);
    /* A ball subtending more than the light (sin β = 0.3): the umbra. */
    s.prims[blocker].u.sphere.radius = 0.6;
    e = direct_light(10000, 0);
    cr_log_info("arealight: umbra: %g", e.mean);
    cr_assert(e.sum.x == 0 && e.sum.y == 0 && e.sum.z == 0, "light got through a full shadow: %g", e.mean);
}
