/* Stage 07 · Surfaces: the torus
 *
 * Teaches:   in its own frame the torus is the quartic
 *            (x² + y² + z² + R² − r²)² = 4R²(x² + y²); a ray gives a quartic
 *            in t, whose roots pair up into the spans inside the solid.  A
 *            quartic is ill-conditioned unless it is set up well: solve it
 *            about the point of the ray nearest the torus, in units of its
 *            size, and with a solver that isolates roots (quartic.c)
 * Slides:    "History of Intersection Algorithms" (tori; the quartic is not in
 *            the lecture)
 * Builds on: nothing (common/vec3.h, common/scene.h); quartic.c, solid.h
 * New:       torus_intersect(), torus_normal(), torus_spans(), torus_bounds()
 */
#include "torus.h"

#include <assert.h>
#include <math.h>

#include "quartic.h"

/* The scene model bounds this kind by this lesson (scene.h). */
SCENE_KIND_BOUNDS(PRIM_TORUS, torus_bounds)

/* An orthonormal frame (u, v, w) with w the unit axis: Duff et al., "Building
 * an Orthonormal Basis, Revisited" (JCGT 2017): orthonormal to rounding for
 * every unit w, with no special case but the sign of w.z. */
static void frame(vec3 w, vec3 *u, vec3 *v)
{
    double sign = copysign(1.0, w.z);
    double a = -1 / (sign + w.z), b = w.x * w.y * a;
    *u = v3(1 + sign * w.x * w.x * a, sign * b, -sign * w.x);
    *v = v3(b, sign + w.y * w.y * a, -w.y);
}

/* The t where the line o + t d meets the surface, ascending, a double root
 * (a touch) written twice; returns how many (0 to 4). */
static int torus_roots(vec3 center, vec3 axis, double R, double r, ray ray_, double t[4])
{
    /* Conditioning, the step that makes the quartic solvable: measure the
     * ray from m, the point of its line nearest the centre (distance t0
     * along the unit direction d from o), in units of the torus' size
     * R + r.  Substituting o + t d directly gives coefficients of the order
     * of |o − center|⁴ whose differences (the roots' spacing) are lost to
     * rounding once the torus is a few hundred sizes away (torus_test.c). */
    double len = v3_length(ray_.d), size = R + r;
    if (!(len > 0))
        return 0; /* no direction, no line */
    vec3 d = v3_scale(ray_.d, 1 / len);
    vec3 q = v3_sub(ray_.o, center);
    double t0 = -v3_dot(q, d);
    vec3 m = v3_scale(v3_add(q, v3_scale(d, t0)), 1 / size);
    if (v3_dot(m, m) > 1)
        return 0; /* the line misses the bounding sphere of radius R + r */
    vec3 w = v3_normalize(axis), u, v;
    frame(w, &u, &v);
    double coef[5]; /* the quartic in s, the distance from m in units of R + r: Σ coef[i] sⁱ */

    /* In the torus' frame, with P = m and D = d in (u, v, w) coordinates and
     * R, r in units of R + r: |P + s D|² + R² − r² = dd s² + 2 pd s + k with
     * dd = D·D (1), pd = P·D (0 at m, kept for any start point),
     * k = P·P + R² − r²; square it and subtract 4R²((Px + s Dx)² + (Py + s Dy)²). */
    /* BEGIN SOLUTION 7.9: the torus quartic along the conditioned ray, in the torus' frame */
    vec3 P = v3(v3_dot(m, u), v3_dot(m, v), v3_dot(m, w));
    vec3 D = v3(v3_dot(d, u), v3_dot(d, v), v3_dot(d, w));
    double Rs = R / size, rs = r / size, R4 = 4 * Rs * Rs;
    double dd = v3_dot(D, D), pd = v3_dot(P, D), k = v3_dot(P, P) + Rs * Rs - rs * rs;
    coef[4] = dd * dd;
    coef[3] = 4 * dd * pd;
    coef[2] = 4 * pd * pd + 2 * dd * k - R4 * (D.x * D.x + D.y * D.y);
    coef[1] = 4 * pd * k - 2 * R4 * (P.x * D.x + P.y * D.y);
    coef[0] = k * k - R4 * (P.x * P.x + P.y * P.y);
    /* END SOLUTION, stub: return 0; */

    /* Solve, and map s back to the ray's parameter: t = (t0 + s (R + r)) / |d|. */
    double s[4];
    int n = quartic_solve(coef[4], coef[3], coef[2], coef[1], coef[0], s);
    for (int i = 0; i < n; i++)
        t[i] = (t0 + s[i] * size) / len;
    return n;
}

bool torus_intersect(vec3 center, vec3 axis, double R, double r, ray ray_, double t_min, double t_max, double *t)
{
    double roots[4];
    int n = torus_roots(center, axis, R, r, ray_, roots);
    for (int i = 0; i < n; i++)
        if (roots[i] > t_min && roots[i] < t_max) {
            *t = roots[i];
            return true;
        }
    return false;
}

vec3 torus_normal(vec3 center, vec3 axis, double R, double r, vec3 p)
{
    /* ∇f with q = p − center, h = q·w (the height along the axis) and
     * q − h w the part in the torus' plane:
     *   f = (q·q + R² − r²)² − 4R² |q − h w|²,
     *   ∇f = 4 (q·q + R² − r²) q − 8R² (q − h w).
     * f < 0 inside the tube, so ∇f points out.  On the surface it is
     * 8Rρ (q − R ρ̂): from the tube's core circle to p, as for a sphere. */
    vec3 w = v3_normalize(axis), q = v3_sub(p, center);
    /* BEGIN SOLUTION 7.10: the gradient of the torus' implicit function */
    double h = v3_dot(q, w), G = v3_dot(q, q) + R * R - r * r;
    vec3 grad = v3_sub(v3_scale(q, 4 * G), v3_scale(v3_sub(q, v3_scale(w, h)), 8 * R * R));
    return v3_normalize(grad);
    /* END SOLUTION, stub: return w; */
}

bool torus_spans(const scene *s, const primitive *p, ray r, span_list *out)
{
    assert(p->kind == PRIM_TORUS && p >= s->prims && p < s->prims + s->nprims);
    vec3 center = p->u.torus.center, axis = p->u.torus.axis;
    double R = p->u.torus.R, rr = p->u.torus.r;
    int prim = (int)(p - s->prims);
    double t[4];
    int n = torus_roots(center, axis, R, rr, r, t);
    out->count = 0;
    out->overflow = false;

    /* The line enters the solid at a sign change of f from + to − and
     * leaves at the next one: with the roots ascending (a touch written
     * twice) the spans are [t0, t1] and [t2, t3].  A touch pairs with itself
     * into an empty span, dropped; a touch of the inner equator from inside
     * the tube (t0 < t1 = t2 < t3) leaves the line inside: the two spans
     * join into one. */
    /* BEGIN SOLUTION 7.11: pair the sorted roots into entry/exit spans */
    for (int i = 0; i + 1 < n; i += 2) {
        if (t[i] == t[i + 1])
            continue; /* a touch from outside */
        if (out->count > 0 && out->s[out->count - 1].out.t == t[i]) {
            out->s[out->count - 1].out.t = t[i + 1]; /* a touch from inside */
            continue;
        }
        out->s[out->count].in.t = t[i];
        out->s[out->count].out.t = t[i + 1];
        out->count++;
    }
    /* END SOLUTION, stub: if (n >= 2) out->s[out->count++] = (span){.in.t = t[0], .out.t = t[n - 1]}; */

    /* The outward normals of the span ends, not flipped toward the ray: at
     * an entry n·d ≤ 0, at an exit n·d ≥ 0. */
    for (int i = 0; i < out->count; i++) {
        span_end *ends[2] = {&out->s[i].in, &out->s[i].out};
        for (int k = 0; k < 2; k++) {
            ends[k]->n = torus_normal(center, axis, R, rr, ray_at(r, ends[k]->t));
            ends[k]->prim = prim;
        }
    }
    return out->count > 0;
}

/* ---------------------------------------------------------------- bounds */

/* Every point is within R + r of the centre (a box tight along the axis
 * would be smaller; this one needs no case for it). */
void torus_bounds(const scene *s, int index, vec3 *lo, vec3 *hi)
{
    const primitive *p = &s->prims[index];
    scene_box_add_ball(lo, hi, p->u.torus.center, p->u.torus.R + p->u.torus.r);
}
