/* Known answers for bezier.c: patches whose surfaces have closed forms (a
 * flat grid, a bump z = 9u(1−u)v(1−v), the saddle z = xy, a wave), rays
 * worked out by hand, and a dense tessellation as a reference for random
 * rays. */
#include <criterion/criterion.h>
#include <math.h>

#include "02_intersections/triangle.h"
#include "07_surfaces/bezier.h"
#include "rng.h"
#include "testing.h"

#define EPS 1e-12
#define SENTINEL 42.0 /* what the outputs hold before a call that must not write them */

/* Evenly spaced control points have linear precision: the grid
 * (2i/3, j, 0) is the plane z = 0 with P(u, v) = (2u, 3v, 0). */
static void flat_patch(vec3 P[16])
{
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            P[4 * i + j] = v3(2 * i / 3.0, j, 0);
}

/* The grid (i − 1.5, j − 1.5) with the four inner points raised to 1:
 * x = 3u − 1.5, y = 3v − 1.5 and z = (B_1 + B_2)(u) (B_1 + B_2)(v) =
 * 9u(1−u)v(1−v), at most 9/16 at the centre. */
static void bump_patch(vec3 P[16])
{
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            P[4 * i + j] = v3(i - 1.5, j - 1.5, (i == 1 || i == 2) && (j == 1 || j == 2) ? 1 : 0);
}

static double bump_z(double u, double v) { return 9 * u * (1 - u) * v * (1 - v); }

/* The saddle z = xy over [−1, 1]²: x = 2u − 1, y = 2v − 1, and z is a
 * product of linear functions of u and of v, whose cubic control points are
 * the products of theirs. */
static void saddle_patch(vec3 P[16])
{
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            double x = 2 * i / 3.0 - 1, y = 2 * j / 3.0 - 1;
            P[4 * i + j] = v3(x, y, x * y);
        }
}

/* A wave z = A(u) + B(v) (control heights a_i + b_j) over the grid of the
 * bump: A(u) = 3.6 u(1−u)(1−2u) rises to 0.3464 at u = 0.211, falls below
 * 0 past u = ½; B(½) = 0. */
static const double WAVE_A[4] = {0, 1.2, -1.2, 0}, WAVE_B[4] = {0.3, -0.6, 0.6, -0.3};

static void wave_patch(vec3 P[16])
{
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            P[4 * i + j] = v3(i - 1.5, j - 1.5, WAVE_A[i] + WAVE_B[j]);
}

static double wave_A(double u) { return 3.6 * u * (1 - u) * (1 - 2 * u); }

/* The roots of A(u) = z on [lo, hi] where A − z changes sign, by bisection. */
static double wave_root(double z, double lo, double hi)
{
    bool rising = wave_A(lo) < z;
    for (int k = 0; k < 200; k++) {
        double mid = 0.5 * (lo + hi);
        if ((wave_A(mid) < z) == rising)
            lo = mid;
        else
            hi = mid;
    }
    return 0.5 * (lo + hi);
}

/* A random unit vector (uniform on the sphere). */
#define PI 3.14159265358979323846
static vec3 random_direction(rng *g)
{
    double z = 2 * rng_uniform(g) - 1, phi = 2 * PI * rng_uniform(g), s = sqrt(1 - z * z);
    return v3(s * cos(phi), s * sin(phi), z);
}

/* Asserts a hit at exactly (t, u, v). */
#define assert_hit(P, r, t_min, t_max, t_exp, u_exp, v_exp, tol)                                                   \
    do {                                                                                                          \
        double t_ = SENTINEL, u_ = SENTINEL, v_ = SENTINEL;                                                       \
        cr_assert(bezier_intersect(P, r, t_min, t_max, &t_, &u_, &v_), "expected a hit at t = %.17g", (t_exp));  \
        cr_assert(fabs(t_ - (t_exp)) <= (tol) && fabs(u_ - (u_exp)) <= (tol) && fabs(v_ - (v_exp)) <= (tol),     \
                  "got (t, u, v) = (%.17g, %.17g, %.17g), expected (%.17g, %.17g, %.17g)", t_, u_, v_, (t_exp),   \
                  (u_exp), (v_exp));                                                                              \
    } while (0)

/* Asserts a miss that writes nothing. */
#define assert_miss(P, r, t_min, t_max, why)                                                                      \
    do {                                                                                                          \
        double t_ = SENTINEL, u_ = SENTINEL, v_ = SENTINEL;                                                       \
        cr_assert_not(bezier_intersect(P, r, t_min, t_max, &t_, &u_, &v_), "%s: hit at t = %.17g", why, t_);     \
        cr_assert(t_ == SENTINEL && u_ == SENTINEL && v_ == SENTINEL, "%s: a miss wrote its outputs", why);       \
    } while (0)

Test(bezier, point_has_linear_precision_and_interpolates_corners)
{
    vec3 P[16];
    flat_patch(P);
    assert_vec3_eq(bezier_point(P, 0.25, 0.4), v3(0.5, 1.2, 0));
    bump_patch(P);
    assert_vec3_eq(bezier_point(P, 0, 0), P[0]);
    assert_vec3_eq(bezier_point(P, 0, 1), P[3]);
    assert_vec3_eq(bezier_point(P, 1, 0), P[12]);
    assert_vec3_eq(bezier_point(P, 1, 1), P[15]);
    assert_vec3_eq(bezier_point(P, 0.5, 0.5), v3(0, 0, 9.0 / 16));
}

Test(bezier, flat_patch_exact_hits)
{
    vec3 P[16];
    flat_patch(P);
    /* Straight down onto (0.5, 1.2): t = 4, (u, v) = (0.25, 0.4). */
    assert_hit(P, make_ray(v3(0.5, 1.2, 4), v3(0, 0, -1)), 0, INFINITY, 4.0, 0.25, 0.4, 1e-10);
    /* From below: both sides are hit. */
    assert_hit(P, make_ray(v3(0.5, 1.2, -4), v3(0, 0, 1)), 0, INFINITY, 4.0, 0.25, 0.4, 1e-10);
    /* Obliquely along the unit (1, 2, −2)/3 onto (1.5, 0.6): o = hit − 3 d. */
    vec3 d = v3(1 / 3.0, 2 / 3.0, -2 / 3.0);
    assert_hit(P, make_ray(v3_sub(v3(1.5, 0.6, 0), v3_scale(d, 3)), d), 0, INFINITY, 3.0, 0.75, 0.2, 1e-10);
    /* The same with d twice as long: t halves. */
    assert_hit(P, make_ray(v3_sub(v3(1.5, 0.6, 0), v3_scale(d, 3)), v3_scale(d, 2)), 0, INFINITY, 1.5, 0.75, 0.2,
               1e-10);
    /* The corners and an edge of the parameter square. */
    assert_hit(P, make_ray(v3(2, 3, 1), v3(0, 0, -1)), 0, INFINITY, 1.0, 1.0, 1.0, 1e-10);
    assert_hit(P, make_ray(v3(0, 0, 1), v3(0, 0, -1)), 0, INFINITY, 1.0, 0.0, 0.0, 1e-10);
    assert_hit(P, make_ray(v3(1, 0, 1), v3(0, 0, -1)), 0, INFINITY, 1.0, 0.5, 0.0, 1e-10);
    assert_vec3_eq(bezier_normal(P, 0.3, 0.8), v3(0, 0, 1));
}

Test(bezier, misses)
{
    vec3 P[16];
    flat_patch(P);
    vec3 down = v3(0, 0, -1);
    assert_miss(P, make_ray(v3(2.1, 1, 4), down), 0, INFINITY, "beyond u = 1");
    assert_miss(P, make_ray(v3(-0.1, 1, 4), down), 0, INFINITY, "before u = 0");
    assert_miss(P, make_ray(v3(1, 3.05, 4), down), 0, INFINITY, "beyond v = 1");
    assert_miss(P, make_ray(v3(-1, -1, 4), down), 0, INFINITY, "beside a corner");
    assert_miss(P, make_ray(v3(1, 1, 4), v3(0, 0, 1)), 0, INFINITY, "pointing away");
    assert_miss(P, make_ray(v3(1, 1, 4), down), 0, 4 - 1e-9, "t_max before the plane");
    assert_miss(P, make_ray(v3(1, 1, 4), down), 4 + 1e-9, INFINITY, "t_min past the plane");
    assert_miss(P, make_ray(v3(-1, 1, 1), v3(1, 0, 0)), 0, INFINITY, "parallel, above");
    assert_miss(P, make_ray(v3(-1, 1, 0), v3(1, 0, 0)), 0, INFINITY, "in the patch's plane");
    double t, u, v;
    cr_assert_not(bezier_intersect(P, make_ray(v3(1, 1, 4), v3(0, 0, 0)), 0, INFINITY, &t, &u, &v), "no direction");
}

Test(bezier, grazing_rays)
{
    vec3 P[16];
    flat_patch(P);
    /* At 1e-3, 1e-5 and 1e-7 rad to the flat patch onto its centre
     * (1, 1.5).  The projected patch is squashed by the sine of the angle,
     * and so the hit is only as well defined as the ray: the rounding of
     * o = hit − 10 d (~1e-15) moves it along the plane by 1e-15 / sin a. */
    for (double a = 1e-3; a > 1e-8; a *= 1e-2) {
        vec3 d = v3(cos(a), 0, -sin(a));
        assert_hit(P, make_ray(v3_sub(v3(1, 1.5, 0), v3_scale(d, 10)), d), 0, INFINITY, 10.0, 0.5, 0.5,
                   1e-12 / a);
    }
    /* Skimming the bump along x at v = ½, where z = (9/4) u(1−u): at the
     * height 9/16 − δ it enters at u = ½ − √(4δ/9), x = −3√(4δ/9) = −2√δ,
     * and leaves as near on the other side; the nearer of the two. */
    bump_patch(P);
    for (double delta = 1e-4; delta > 1e-11; delta *= 1e-2) {
        double x = -2 * sqrt(delta);
        assert_hit(P, make_ray(v3(-3, 0, 9.0 / 16 - delta), v3(1, 0, 0)), 0, INFINITY, 3 + x, (x + 1.5) / 3, 0.5,
                   1e-9);
    }
    assert_miss(P, make_ray(v3(-3, 0, 9.0 / 16 + 1e-6), v3(1, 0, 0)), 0, INFINITY, "just above the top");
    /* The same over the wave's crest, whose top u = (3 − √3)/6 is not where
     * the subdivision cuts: the two roots lie in one sub-patch. */
    wave_patch(P);
    double top = (3 - sqrt(3.0)) / 6, height = wave_A(top);
    for (double delta = 1e-4; delta > 1e-11; delta *= 1e-2) {
        double u = wave_root(height - delta, 0, top), x = 3 * u - 1.5;
        assert_hit(P, make_ray(v3(-3, 0, height - delta), v3(1, 0, 0)), 0, INFINITY, 3 + x, u, 0.5, 1e-9);
        u = wave_root(height - delta, top, 0.5), x = 3 * u - 1.5;
        assert_hit(P, make_ray(v3(3, 0, height - delta), v3(-1, 0, 0)), 0, INFINITY, 3 - x, u, 0.5, 1e-9);
    }
    assert_miss(P, make_ray(v3(-3, 0, height + 1e-6), v3(1, 0, 0)), 0, INFINITY, "just above the crest");
}

Test(bezier, bump_vertical_rays_exact)
{
    vec3 P[16];
    bump_patch(P);
    for (int a = 0; a <= 10; a++)
        for (int b = 0; b <= 10; b++) {
            double u = a / 10.0, v = b / 10.0;
            assert_hit(P, make_ray(v3(3 * u - 1.5, 3 * v - 1.5, 5), v3(0, 0, -1)), 0, INFINITY, 5 - bump_z(u, v), u,
                       v, 1e-10);
        }
    /* The normal from the tangents (3, 0, z_u) and (0, 3, z_v):
     * (−3 z_u, −3 z_v, 9) / |…|. */
    double u = 0.3, v = 0.8, zu = 9 * (1 - 2 * u) * v * (1 - v), zv = 9 * u * (1 - u) * (1 - 2 * v);
    assert_vec3_eq(bezier_normal(P, u, v), v3_normalize(v3(-3 * zu, -3 * zv, 9)));
}

Test(bezier, saddle_crossed_twice_nearer_hit)
{
    /* Over the diagonal x = y = s the saddle is z = s²: the horizontal ray
     * at height ¼ along the diagonal meets it at s = −½ and s = ½,
     * distances 1.5√2 and 2.5√2 from (−2, −2). */
    vec3 P[16];
    saddle_patch(P);
    double k = 1 / sqrt(2.0), r2 = sqrt(2.0);
    ray fwd = make_ray(v3(-2, -2, 0.25), v3(k, k, 0)), back = make_ray(v3(2, 2, 0.25), v3(-k, -k, 0));
    assert_hit(P, fwd, 0, INFINITY, 1.5 * r2, 0.25, 0.25, 1e-10);
    assert_hit(P, back, 0, INFINITY, 1.5 * r2, 0.75, 0.75, 1e-10);
    assert_hit(P, fwd, 1.5 * r2 + 1e-6, INFINITY, 2.5 * r2, 0.75, 0.75, 1e-10);
    assert_miss(P, fwd, 0, 1.5 * r2 - 1e-6, "t_max before the first crossing");
}

Test(bezier, wave_crossed_twice_nearer_hit)
{
    /* Along x at y = 0 (v = ½) and height 0.2 the ray crosses the crest
     * A(u) = 0.2 twice, on either side of its top at u = (3 − √3)/6; from
     * −x the nearer root is on the rising side, from +x on the falling one. */
    vec3 P[16];
    wave_patch(P);
    double top = (3 - sqrt(3.0)) / 6, u1 = wave_root(0.2, 0, top), u2 = wave_root(0.2, top, 0.5);
    double x1 = 3 * u1 - 1.5, x2 = 3 * u2 - 1.5;
    cr_assert_lt(u1, u2 - 0.1);
    assert_hit(P, make_ray(v3(-3, 0, 0.2), v3(1, 0, 0)), 0, INFINITY, x1 + 3, u1, 0.5, 1e-9);
    assert_hit(P, make_ray(v3(3, 0, 0.2), v3(-1, 0, 0)), 0, INFINITY, 3 - x2, u2, 0.5, 1e-9);
}

Test(bezier, curved_hits_lie_on_the_surface_with_perpendicular_normals)
{
    const uint64_t seed = 5;
    rng g;
    rng_seed(&g, seed, 1);
    void (*make[3])(vec3 *) = {bump_patch, saddle_patch, wave_patch};
    int hits = 0;
    for (int m = 0; m < 3; m++) {
        vec3 P[16];
        make[m](P);
        for (int k = 0; k < 200; k++) {
            /* From a sphere of radius 6 toward a random point of the patch. */
            vec3 o = v3_scale(random_direction(&g), 6);
            vec3 aim = bezier_point(P, rng_uniform(&g), rng_uniform(&g));
            ray r = make_ray(o, v3_sub(aim, o));
            double t, u, v;
            cr_assert(bezier_intersect(P, r, 0, INFINITY, &t, &u, &v), "seed %llu patch %d ray %d: a ray aimed at "
                      "a point of the patch hits it", (unsigned long long)seed, m, k);
            hits++;
            cr_assert(u >= 0 && u <= 1 && v >= 0 && v <= 1);
            double gap = v3_length(v3_sub(bezier_point(P, u, v), ray_at(r, t)));
            cr_assert_lt(gap, 1e-9, "seed %llu patch %d ray %d: |P(u, v) − (o + t d)| = %g",
                         (unsigned long long)seed, m, k, gap);
            /* Tangents by central differences (error ~1e-10 at h = 1e-6). */
            const double h = 1e-6;
            double ua = u > h ? u - h : u, ub = u < 1 - h ? u + h : u, va = v > h ? v - h : v,
                   vb = v < 1 - h ? v + h : v;
            vec3 tu = v3_normalize(v3_sub(bezier_point(P, ub, v), bezier_point(P, ua, v)));
            vec3 tv = v3_normalize(v3_sub(bezier_point(P, u, vb), bezier_point(P, u, va)));
            vec3 n = bezier_normal(P, u, v);
            cr_assert_float_eq(v3_length(n), 1.0, EPS);
            cr_assert(fabs(v3_dot(n, tu)) < 1e-8 && fabs(v3_dot(n, tv)) < 1e-8,
                      "seed %llu patch %d ray %d: n·tu = %g, n·tv = %g", (unsigned long long)seed, m, k,
                      v3_dot(n, tu), v3_dot(n, tv));
        }
    }
    cr_assert_eq(hits, 600);
}

Test(bezier, normal_at_a_collapsed_edge)
{
    /* The flat grid with its row u = 0 collapsed to the point (0, 1.5, 0):
     * a triangle-like patch.  There ∂P/∂v = 0 and the cross product
     * vanishes; the normal is taken just inside, still +z. */
    vec3 P[16];
    flat_patch(P);
    for (int j = 0; j < 4; j++)
        P[j] = v3(0, 1.5, 0);
    assert_vec3_eq(bezier_normal(P, 0, 0.5), v3(0, 0, 1));
    assert_vec3_eq(bezier_normal(P, 0, 0), v3(0, 0, 1));
    /* Curved: the normal at the apex is the limit of the normals next to it. */
    bump_patch(P);
    for (int j = 0; j < 4; j++)
        P[j] = v3(-1.5, 0, 0);
    vec3 n = bezier_normal(P, 0, 0.3), near = bezier_normal(P, 1e-4, 0.3);
    cr_assert(v3_is_finite(n));
    cr_assert_float_eq(v3_length(n), 1.0, EPS);
    cr_assert_lt(v3_length(v3_sub(n, near)), 1e-3);
    /* All control points on one line: no normal anywhere, still a unit vector. */
    for (int k = 0; k < 16; k++)
        P[k] = v3(k, 0, 0);
    assert_vec3_eq(bezier_normal(P, 0.5, 0.5), v3(0, 0, 1));
}

/* A reference for the nearest root that shares nothing with bezier.c's
 * method: Newton on the three equations P(u, v) − (o + t d) = 0 in (u, v, t)
 * from every seed of a 31 × 31 grid, keeping the nearest converged root in
 * [0, 1]² (it may miss a root no seed reaches, never invent one). */
static bool multistart_nearest(const vec3 P[16], ray r, double *t_out)
{
    const int N = 30;
    const double h = 1e-7; /* tangents by central differences of bezier_point */
    bool found = false;
    for (int a = 0; a <= N; a++)
        for (int b = 0; b <= N; b++) {
            double u = (double)a / N, v = (double)b / N;
            double t = v3_dot(v3_sub(bezier_point(P, u, v), r.o), r.d) / v3_dot(r.d, r.d);
            for (int k = 0; k < 50 && u > -0.5 && u < 1.5 && v > -0.5 && v < 1.5; k++) {
                vec3 F = v3_sub(bezier_point(P, u, v), ray_at(r, t));
                if (v3_length(F) < 1e-12) {
                    if (u >= 0 && u <= 1 && v >= 0 && v <= 1 && t > 0 && (!found || t < *t_out)) {
                        *t_out = t;
                        found = true;
                    }
                    break;
                }
                vec3 pu = v3_scale(v3_sub(bezier_point(P, u + h, v), bezier_point(P, u - h, v)), 0.5 / h);
                vec3 pv = v3_scale(v3_sub(bezier_point(P, u, v + h), bezier_point(P, u, v - h)), 0.5 / h);
                /* [pu pv −d] (Δu, Δv, Δt) = −F by Cramer's rule */
                vec3 md = v3_neg(r.d), mF = v3_neg(F);
                double det = v3_dot(pu, v3_cross(pv, md));
                if (det == 0)
                    break;
                u += v3_dot(mF, v3_cross(pv, md)) / det;
                v += v3_dot(pu, v3_cross(mF, md)) / det;
                t += v3_dot(pu, v3_cross(pv, mF)) / det;
            }
        }
    return found;
}

Test(bezier, nearly_tangent_rays_find_the_nearest_root)
{
    /* Rays along a random tangent of a random point of the bump or the
     * wave, lifted off the surface by 1e-6 to 1e-2 either way: where they
     * cross, they cross twice close together (or more, on the wave), the
     * case where one Newton seed per flat-looking sub-patch can find the
     * farther root or none.  The hit must be a root at least as near as the
     * multistart reference's: the two roots of a lift of 1e-6 are ~1e-3
     * apart, far more than the 1e-7 the comparison allows for the
     * reference's own precision at such shallow crossings (|F| < 1e-12 at
     * an angle of 1e-3 leaves t uncertain by 1e-9 and more). */
    const uint64_t seed = 13;
    rng g;
    rng_seed(&g, seed, 1);
    void (*make[2])(vec3 *) = {bump_patch, wave_patch};
    int crossings = 0;
    for (int m = 0; m < 2; m++) {
        vec3 P[16];
        make[m](P);
        for (int k = 0; k < 150; k++) {
            double u0 = 0.05 + 0.9 * rng_uniform(&g), v0 = 0.05 + 0.9 * rng_uniform(&g), h = 1e-7;
            vec3 p = bezier_point(P, u0, v0), n = bezier_normal(P, u0, v0);
            vec3 tu = v3_normalize(v3_sub(bezier_point(P, u0 + h, v0), bezier_point(P, u0 - h, v0)));
            vec3 tv = v3_cross(n, tu), phi = v3(0, 0, 2 * PI * rng_uniform(&g));
            vec3 d = v3_add(v3_scale(tu, cos(phi.z)), v3_scale(tv, sin(phi.z)));
            double lift = (rng_uniform(&g) < 0.5 ? -1 : 1) * pow(10, -6 + 4 * rng_uniform(&g));
            ray r = make_ray(v3_sub(v3_add(p, v3_scale(n, lift)), v3_scale(d, 4)), d);
            double t = SENTINEL, u, v, t_ref = SENTINEL;
            bool hit = bezier_intersect(P, r, 0, INFINITY, &t, &u, &v);
            bool hit_ref = multistart_nearest(P, r, &t_ref);
            cr_assert(hit || !hit_ref, "seed %llu patch %d ray %d: missed the root at t = %.17g",
                      (unsigned long long)seed, m, k, t_ref);
            if (!hit)
                continue;
            crossings++;
            cr_assert_lt(v3_length(v3_sub(bezier_point(P, u, v), ray_at(r, t))), 1e-9);
            cr_assert(!hit_ref || t <= t_ref + 1e-7, "seed %llu patch %d ray %d: t = %.17g, a nearer root at %.17g",
                      (unsigned long long)seed, m, k, t, t_ref);
        }
    }
    cr_assert_geq(crossings, 100, "only %d of 300 rays cross: the test checks too little", crossings);
}

/* The reference: the patch cut into N × N cells of two triangles each. */
#define TESS_N 400

typedef struct {
    vec3 p[(TESS_N + 1) * (TESS_N + 1)];
} tessellation;

static void tessellate(const vec3 P[16], tessellation *m)
{
    for (int i = 0; i <= TESS_N; i++)
        for (int j = 0; j <= TESS_N; j++)
            m->p[i * (TESS_N + 1) + j] = bezier_point(P, (double)i / TESS_N, (double)j / TESS_N);
}

static bool tessellation_hit(const tessellation *m, ray r, double *t_out)
{
    double t_max = INFINITY, t, b, c;
    bool found = false;
    for (int i = 0; i < TESS_N; i++)
        for (int j = 0; j < TESS_N; j++) {
            const vec3 *q = &m->p[i * (TESS_N + 1) + j];
            vec3 p00 = q[0], p01 = q[1], p10 = q[TESS_N + 1], p11 = q[TESS_N + 2];
            if (triangle_intersect(p00, p10, p11, r, 0, t_max, &t, &b, &c) ||
                triangle_intersect(p00, p11, p01, r, 0, t_max, &t, &b, &c)) {
                t_max = t;
                found = true;
            }
        }
    if (found)
        *t_out = t_max;
    return found;
}

Test(bezier, agrees_with_a_dense_tessellation)
{
    /* The triangles lie within (h²/8) max |second derivative| ≈ 3e-5 of the
     * wave (h = 1/400, |P_uu| ≲ 22), so along a ray at angle θ to the
     * normal the nearest hits differ by at most about 3e-5 / cos θ.  Rays
     * come from random directions toward random points of the patch, many
     * crossing the wave more than once.  A ray may hit one and miss the
     * other only within that distance of the patch's border or a grazing
     * contact; those are not compared. */
    const uint64_t seed = 9;
    rng g;
    rng_seed(&g, seed, 1);
    vec3 P[16];
    wave_patch(P);
    static tessellation m;
    tessellate(P, &m);
    int compared = 0;
    for (int k = 0; k < 60; k++) {
        vec3 o = v3_scale(random_direction(&g), 5);
        vec3 aim = bezier_point(P, rng_uniform(&g), rng_uniform(&g));
        ray r = make_ray(o, v3_normalize(v3_sub(aim, o)));
        double t = SENTINEL, u, v, t_ref = SENTINEL;
        bool hit = bezier_intersect(P, r, 0, INFINITY, &t, &u, &v);
        bool hit_ref = tessellation_hit(&m, r, &t_ref);
        if (hit && hit_ref) {
            double cos_theta = fabs(v3_dot(bezier_normal(P, u, v), r.d));
            if (cos_theta < 0.05)
                continue; /* grazing */
            cr_assert_lt(fabs(t - t_ref), 1e-4 / cos_theta, "seed %llu ray %d: t %.17g, tessellation %.17g",
                         (unsigned long long)seed, k, t, t_ref);
            compared++;
        } else if (hit != hit_ref) {
            /* Only at the border: the exact hit's (u, v) near an edge, or
             * the tessellation's hit, then the patch's, near its edge. */
            bool near_edge = hit && (u < 1e-3 || u > 1 - 1e-3 || v < 1e-3 || v > 1 - 1e-3);
            cr_assert(near_edge || hit_ref, "seed %llu ray %d: the patch is hit at t = %.17g, the tessellation not",
                      (unsigned long long)seed, k, t);
            if (hit_ref) {
                vec3 q = ray_at(r, t_ref);
                cr_assert(fabs(fabs(q.x) - 1.5) < 1e-3 || fabs(fabs(q.y) - 1.5) < 1e-3,
                          "seed %llu ray %d: the tessellation is hit at t = %.17g, the patch not",
                          (unsigned long long)seed, k, t_ref);
            }
        }
    }
    cr_assert_geq(compared, 50, "only %d of 60 rays compared", compared);
}

/* ---------------------------------------------------------------- bounds */

Test(bezier, bounds_are_the_box_of_the_control_points)
{
    /* control point k = (k % 4, k / 4, k), after one vertex of another
     * primitive: the patch lies in their hull */
    scene s;
    scene_init(&s);
    cr_assert_geq(scene_add_vertex(&s, v3(-9, -9, -9), v3(0, 0, 0)), 0);
    for (int k = 0; k < 16; k++)
        cr_assert_geq(scene_add_vertex(&s, v3(k % 4, k / 4, k), v3(0, 0, 0)), 0);
    cr_assert_geq(scene_add_prim(&s, (primitive){.kind = PRIM_BEZIER, .u.bezier = {1}}), 0);
    vec3 lo, hi;
    scene_prim_bounds(&s, 0, &lo, &hi);
    assert_box_eq(lo, hi, v3(0, 0, 0), v3(3, 3, 15));
    scene_free(&s);
}
