/* Stage 07 · Surfaces: the bicubic Bézier patch, intersected directly
 *
 * Teaches:   a parametric surface is hit where P(u, v) lies on the ray: two
 *            equations once the ray is written as two planes; subdivision
 *            (the convex hull property) isolates the roots, Newton's method
 *            polishes each to full precision; no triangles anywhere
 * Slides:    "Computing Intersections" (parametric surfaces), "History of
 *            Intersection Algorithms" (bicubic patches)
 * Sources:   not in the lecture: Kajiya, Ray tracing parametric patches,
 *            SIGGRAPH 1982; Martin et al., Practical ray tracing of trimmed
 *            NURBS surfaces, JGT 2000
 * Builds on: nothing (common/vec3.h)
 * New:       bezier_point(), bezier_normal(), bezier_intersect(),
 *            bezier_bounds()
 */
#include "bezier.h"

#include <math.h>

/* The scene model bounds this kind by this lesson (scene.h). */
SCENE_KIND_BOUNDS(PRIM_BEZIER, bezier_bounds)

/* Subdivision stops at sub-patches 2^-10 of the patch on a side (20 halvings,
 * alternately in u and v).  Only a ray that grazes the patch (or passes
 * within rounding of its border) gets there: elsewhere the sub-patches
 * become flat and steep to the ray (crossed_once) a few levels down. */
#define BEZIER_MAX_DEPTH 20
/* A sub-patch is flat enough for Newton when its control points lie within
 * this fraction of its size of the bilinear patch of its corners, and the
 * corners within it of a plane ... */
#define BEZIER_FLATNESS 0.01
/* ... and the ray crosses that plane at an angle whose sine is at least
 * this (14°): then it crosses the sub-patch at most once (crossed_once). */
#define BEZIER_STEEPNESS 0.25
/* Newton converges quadratically from a good seed: a handful of steps, and
 * one or two more to polish.  Near a grazing contact (a double root) it
 * converges only linearly, halving the error per step: from a leaf's centre
 * (1e-3 of the patch away) to the root's conditioning (1e-8) takes ~20. */
#define NEWTON_MAX 40
/* How far outside [0, 1] a converged (u, v) may lie and still count (then
 * clamped): the rounding of a hit on the edge shared with a neighbour, which
 * would otherwise leave a crack between the two. */
#define DOMAIN_SLACK 1e-12

/* The cubic Bernstein basis at u and its derivative:
 *   B_0 = (1−u)³, B_1 = 3u(1−u)², B_2 = 3u²(1−u), B_3 = u³;
 *   B_0' = −3(1−u)², B_1' = 3(1−u)(1−3u), B_2' = 3u(2−3u), B_3' = 3u². */
static void bernstein3(double u, double b[4], double db[4])
{
    /* TODO 7.16: the cubic Bernstein polynomials and their derivatives */
    b[0] = 1 - u, b[1] = b[2] = 0, b[3] = u, db[0] = -1, db[1] = db[2] = 0, db[3] = 1;
}

/* P(u, v) and its partial derivatives ∂P/∂u, ∂P/∂v. */
static void eval(const vec3 P[16], double u, double v, vec3 *p, vec3 *pu, vec3 *pv)
{
    double bu[4], dbu[4], bv[4], dbv[4];
    bernstein3(u, bu, dbu);
    bernstein3(v, bv, dbv);
    *p = *pu = *pv = v3(0, 0, 0);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            vec3 c = P[4 * i + j];
            *p = v3_add(*p, v3_scale(c, bu[i] * bv[j]));
            *pu = v3_add(*pu, v3_scale(c, dbu[i] * bv[j]));
            *pv = v3_add(*pv, v3_scale(c, bu[i] * dbv[j]));
        }
}

vec3 bezier_point(const vec3 P[16], double u, double v)
{
    vec3 p, pu, pv;
    eval(P, u, v, &p, &pu, &pv);
    return p;
}

/* The diagonal of the control points' bounding box. */
static double patch_size(const vec3 P[16])
{
    vec3 lo = P[0], hi = P[0];
    for (int k = 1; k < 16; k++) {
        lo = v3_min(lo, P[k]);
        hi = v3_max(hi, P[k]);
    }
    return v3_length(v3_sub(hi, lo));
}

vec3 bezier_normal(const vec3 P[16], double u, double v)
{
    /* |∂P/∂u × ∂P/∂v| is an area per unit of u·v; below 1e-12 of the patch's
     * size² it is rounding (a collapsed edge gives exactly 0, or noise). */
    double size = patch_size(P), tiny = 1e-12 * size * size;
    /* Where it is undefined, step toward the centre (0.5, 0.5): a fraction
     * 1e-6 of the way, then 1e-4, 1e-2 and all of it. */
    static const double toward_centre[] = {0, 1e-6, 1e-4, 1e-2, 1};
    for (int attempt = 0; attempt < 5; attempt++) {
        double k = toward_centre[attempt];
        vec3 p, pu, pv;
        eval(P, u + k * (0.5 - u), v + k * (0.5 - v), &p, &pu, &pv);
        vec3 n = v3_cross(pu, pv);
        if (v3_length(n) > tiny)
            return v3_normalize(n);
    }
    return v3(0, 0, 1);
}

/* The ray's frame: ex, ey, ez orthonormal with ez = d / |d| (Duff et al.,
 * "Building an orthonormal basis, revisited", JCGT 2017, as in torus.c).  A
 * point p becomes (ex·(p − o), ey·(p − o), ez·(p − o)): the ray is the z
 * axis, the intersection of the planes x = 0 and y = 0, and z is the
 * distance along it. */
typedef struct {
    vec3 o, ex, ey, ez;
} ray_frame;

static ray_frame frame_of(ray r, double len)
{
    ray_frame f = {r.o, v3(0, 0, 0), v3(0, 0, 0), v3_scale(r.d, 1 / len)};
    vec3 w = f.ez;
    double sign = copysign(1.0, w.z);
    double a = -1 / (sign + w.z), b = w.x * w.y * a;
    f.ex = v3(1 + sign * w.x * w.x * a, sign * b, -sign * w.x);
    f.ey = v3(b, sign + w.y * w.y * a, -w.y);
    return f;
}

static vec3 to_frame(const ray_frame *f, vec3 p)
{
    vec3 q = v3_sub(p, f->o);
    return v3(v3_dot(f->ex, q), v3_dot(f->ey, q), v3_dot(f->ez, q));
}

/* de Casteljau at ½: the cubic a, b, c, d (every `stride`-th point from c0)
 * becomes its halves lo (u in [0, ½]) and hi ([½, 1]), written with the same
 * stride.  Exact up to rounding: the halves are the same curve. */
static void split_curve(const vec3 *c0, int stride, vec3 *lo, vec3 *hi)
{
    vec3 a = c0[0], b = c0[stride], c = c0[2 * stride], d = c0[3 * stride];
    vec3 ab = v3_scale(v3_add(a, b), 0.5), bc = v3_scale(v3_add(b, c), 0.5), cd = v3_scale(v3_add(c, d), 0.5);
    vec3 abc = v3_scale(v3_add(ab, bc), 0.5), bcd = v3_scale(v3_add(bc, cd), 0.5);
    vec3 mid = v3_scale(v3_add(abc, bcd), 0.5);
    lo[0] = a, lo[stride] = ab, lo[2 * stride] = abc, lo[3 * stride] = mid;
    hi[0] = mid, hi[stride] = bcd, hi[2 * stride] = cd, hi[3 * stride] = d;
}

/* Splits the patch Q in u (in_u) or in v into the halves lo and hi. */
static void split_patch(const vec3 Q[16], bool in_u, vec3 lo[16], vec3 hi[16])
{
    for (int k = 0; k < 4; k++) {
        if (in_u) /* column k: Q[k], Q[4 + k], Q[8 + k], Q[12 + k] */
            split_curve(Q + k, 4, lo + k, hi + k);
        else /* row k: Q[4k .. 4k + 3] */
            split_curve(Q + 4 * k, 1, lo + 4 * k, hi + 4 * k);
    }
}

/* Whether the ray crosses the sub-patch Q (in the ray frame) at most once,
 * so that Newton from its centre finds that crossing: Q is nearly a planar
 * quadrilateral (its control points within BEZIER_FLATNESS of its size of
 * the bilinear patch of its corners, whose bicubic control points are the
 * bilinear interpolant at (i/3, j/3), and the corners as close to a plane),
 * and the ray is steep to that plane.  Why steep: a sheet within ε s of a
 * plane over a length s still tilts against it, by up to 2n²ε for a
 * polynomial of degree n (Markov's inequality; 18ε = 0.18 for a cubic at
 * ε = 1%), and a ray shallower than the tilt can cross the sheet twice.
 * The bound is a guide (along a diagonal the degree is 6), and
 * BEZIER_STEEPNESS sits above it; bezier_test.c's nearly tangent rays are
 * the check. */
static bool crossed_once(const vec3 Q[16])
{
    vec3 c00 = Q[0], c01 = Q[3], c10 = Q[12], c11 = Q[15];
    double size = patch_size(Q), tol = BEZIER_FLATNESS * size;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            double s = i / 3.0, t = j / 3.0;
            vec3 b = v3_add(v3_add(v3_scale(c00, (1 - s) * (1 - t)), v3_scale(c01, (1 - s) * t)),
                            v3_add(v3_scale(c10, s * (1 - t)), v3_scale(c11, s * t)));
            if (v3_length(v3_sub(Q[4 * i + j], b)) > tol)
                return false;
        }
    /* The plane through the corners' centroid parallel to both diagonals:
     * each diagonal's ends are at one height above it, the two diagonals'
     * heights opposite, so every corner is half their difference away. */
    vec3 n = v3_cross(v3_sub(c11, c00), v3_sub(c10, c01));
    double nn = v3_length(n);
    if (!(nn > 0))
        return false; /* collapsed: leave it to the depth limit */
    if (fabs(v3_dot(n, v3_sub(c00, c01))) / (2 * nn) > tol)
        return false;
    /* The ray is the frame's z axis: |n̂·z| is the sine of its angle to the plane. */
    return fabs(n.z) / nn >= BEZIER_STEEPNESS;
}

/* The search over the sub-patches of one patch, in the ray frame. */
typedef struct {
    vec3 Q[16];           /* the whole patch in the ray frame */
    double z_lo, z_hi;    /* the ray's (t_min, t_max) as distances along it */
    double len;           /* |r.d|: t = z / len */
    double t_min, t_max;
    double tol;           /* |(x, y)| at which Newton has converged; box slack */
    bool found;
    double t, u, v;       /* the nearest hit so far */
} patch_search;

/* Whether a sub-patch can hold a hit: by the convex hull property it lies in
 * its control points' box, and in the ray frame a box aligned with the axes
 * meets the ray (the z axis) where its x and y ranges hold 0, over its z
 * range, which must overlap (z_lo, z_hi): between t_min and the nearest hit
 * so far.  slack widens the box against the rounding of the splits. */
static bool box_meets_ray(const vec3 Q[16], double z_lo, double z_hi, double slack)
{
    /* TODO 7.15: the ray-frame box of the control points against the ray */
    return false;
}

/* Newton's method on the two plane equations x(u, v) = 0, y(u, v) = 0 of
 * the patch Q in the ray frame, from the seed (*u, *v):
 *     | x_u  x_v | | Δu |     | x |
 *     | y_u  y_v | | Δv | = − | y |      (Cramer's rule for the 2×2 system).
 * Converged once |(x, y)| ≤ tol; it then goes on while |(x, y)| still
 * shrinks, because near a grazing contact (two roots close together, a
 * nearly singular Jacobian) |(x, y)| ≤ tol still leaves (u, v) far from the
 * root: the distance to the ray grows only with its square there.  On
 * convergence writes the best point to *u, *v and its distance along the
 * ray to *z, and returns true.  Stops on a singular Jacobian (the ray is
 * tangent to the patch, or lies in it), when (u, v) runs far off the patch
 * (this seed belongs to no root), or after NEWTON_MAX steps. */
static bool newton(const vec3 Q[16], double tol, double *u, double *v, double *z)
{
    double uu = *u, vv = *v, best = INFINITY; /* |(x, y)|² at the best converged point */
    bool converged = false;
    /* TODO 7.17: Newton steps on the two plane equations until (x, y) is within tol of the ray */
    { vec3 p, pu, pv; eval(Q, uu, vv, &p, &pu, &pv); *z = p.z; converged = true; } (void)tol; (void)best;
    return converged;
}

/* Accepts a converged root if it lies on the patch, in (t_min, t_max) and
 * nearer than the best so far. */
static void offer(patch_search *ps, double u, double v, double z)
{
    if (!(u >= -DOMAIN_SLACK && u <= 1 + DOMAIN_SLACK && v >= -DOMAIN_SLACK && v <= 1 + DOMAIN_SLACK))
        return;
    double t = z / ps->len;
    if (!(t > ps->t_min && t < ps->t_max) || (ps->found && !(t < ps->t)))
        return;
    ps->found = true;
    ps->t = t;
    ps->u = u < 0 ? 0 : u > 1 ? 1 : u;
    ps->v = v < 0 ? 0 : v > 1 ? 1 : v;
}

/* The smallest z (distance along the ray) of a sub-patch's control points. */
static double min_z(const vec3 Q[16])
{
    double z = Q[0].z;
    for (int k = 1; k < 16; k++)
        z = Q[k].z < z ? Q[k].z : z;
    return z;
}

/* Searches the sub-patch Q of parameters [u0, u0 + du] × [v0, v0 + dv]. */
static void search(patch_search *ps, const vec3 Q[16], double u0, double du, double v0, double dv, int depth)
{
    double z_hi = ps->found ? ps->t * ps->len : ps->z_hi;
    if (!box_meets_ray(Q, ps->z_lo, z_hi, ps->tol))
        return;

    /* A leaf crossed at most once: Newton from its centre.  If that fails, or
     * converges to a root outside this leaf, the leaf may still hold one:
     * look closer, down to the depth limit. */
    bool at_limit = depth == BEZIER_MAX_DEPTH;
    if (at_limit || crossed_once(Q)) {
        double u = u0 + du / 2, v = v0 + dv / 2, z;
        bool converged = newton(ps->Q, ps->tol, &u, &v, &z);
        if (converged)
            offer(ps, u, v, z);
        bool in_leaf = fabs(u - (u0 + du / 2)) <= 0.51 * du && fabs(v - (v0 + dv / 2)) <= 0.51 * dv;
        if (at_limit || (converged && in_leaf))
            return;
    }

    /* Split alternately in u and v; the half nearer along the ray first, so
     * that its hit prunes the other. */
    bool in_u = depth % 2 == 0;
    vec3 lo[16], hi[16];
    split_patch(Q, in_u, lo, hi);
    double ulo = u0, vlo = v0, uhi = in_u ? u0 + du / 2 : u0, vhi = in_u ? v0 : v0 + dv / 2;
    double du2 = in_u ? du / 2 : du, dv2 = in_u ? dv : dv / 2;
    if (min_z(hi) < min_z(lo)) {
        search(ps, hi, uhi, du2, vhi, dv2, depth + 1);
        search(ps, lo, ulo, du2, vlo, dv2, depth + 1);
    } else {
        search(ps, lo, ulo, du2, vlo, dv2, depth + 1);
        search(ps, hi, uhi, du2, vhi, dv2, depth + 1);
    }
}

bool bezier_intersect(const vec3 P[16], ray r, double t_min, double t_max, double *t, double *u, double *v)
{
    double len = v3_length(r.d);
    if (!(len > 0))
        return false;
    ray_frame f = frame_of(r, len);
    patch_search ps = {.len = len, .t_min = t_min, .t_max = t_max, .z_lo = t_min * len, .z_hi = t_max * len};

    /* The patch in the ray frame: an affine map moves the control points
     * and the surface alike. */
    double scale = 0;
    for (int k = 0; k < 16; k++) {
        ps.Q[k] = to_frame(&f, P[k]);
        double d = v3_length(ps.Q[k]);
        scale = d > scale ? d : scale;
    }
    /* Newton's tolerance: far below the patch's size, but above the rounding
     * of coordinates as large as the patch's distance from the ray's origin. */
    ps.tol = 1e-12 * (patch_size(ps.Q) + scale);

    search(&ps, ps.Q, 0, 1, 0, 1, 0);
    if (!ps.found)
        return false;
    *t = ps.t;
    *u = ps.u;
    *v = ps.v;
    return true;
}

/* ---------------------------------------------------------------- bounds */

/* The patch lies in the convex hull of its control points. */
void bezier_bounds(const scene *s, int index, vec3 *lo, vec3 *hi)
{
    const primitive *p = &s->prims[index];
    for (int k = 0; k < 16; k++)
        scene_box_add_ball(lo, hi, s->verts[p->u.bezier.first + k], 0);
}
