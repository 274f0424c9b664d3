/* Stage 07 · Surfaces: the general quadric
 *
 * Teaches:   every quadric is pᵀ A p + bᵀ p + c = 0; along a ray that is one
 *            quadratic in t, solved without cancellation; the solid f < 0
 *            lies between its roots, outside them, or on one side of a
 *            single root, and a box clips it to finite spans
 * Slides:    "Quadrics", "Ray Casting Quadrics" (the quadric in matrix form)
 * Builds on: 01_ray_casting (the sphere's quadratic, here for any quadric),
 *            polyhedron.c (the box), csg.c (clipping is an intersection)
 * New:       quadric_line_spans(), quadric_spans(), quadric_value(),
 *            quadric_normal(), quadric_bounds()
 */
#include "quadric.h"

#include <math.h>

#include "07_surfaces/csg.h"
#include "07_surfaces/polyhedron.h"

/* The scene model bounds this kind by this lesson (scene.h). */
SCENE_KIND_BOUNDS(PRIM_QUADRIC, quadric_bounds)

/* The slide's matrix form f(p) = pᵀ A p + bᵀ p + c of the ten coefficients.
 * A is symmetric, so a cross term is split evenly between its two entries:
 * d xy = (d/2) xy + (d/2) yx, hence A_xy = A_yx = d/2. */
typedef struct {
    vec3 row[3]; /* A */
    vec3 b;
    double c;
} matrix_form;

static matrix_form form_of(const double k[10])
{
    matrix_form q;
    q.row[0] = v3(k[0], k[3] / 2, k[4] / 2);
    q.row[1] = v3(k[3] / 2, k[1], k[5] / 2);
    q.row[2] = v3(k[4] / 2, k[5] / 2, k[2]);
    q.b = v3(k[6], k[7], k[8]);
    q.c = k[9];
    return q;
}

/* A v */
static vec3 apply(const matrix_form *q, vec3 v)
{
    return v3(v3_dot(q->row[0], v), v3_dot(q->row[1], v), v3_dot(q->row[2], v));
}

double quadric_value(const double coef[10], vec3 p)
{
    matrix_form q = form_of(coef);
    return v3_dot(p, apply(&q, p)) + v3_dot(q.b, p) + q.c;
}

vec3 quadric_normal(const double coef[10], vec3 p)
{
    /* ∇(pᵀ A p + bᵀ p + c) = 2 A p + b (A symmetric); it points the way f
     * grows, out of the solid f < 0. */
    matrix_form q = form_of(coef);
    vec3 grad = v3_add(v3_scale(apply(&q, p), 2), q.b);
    double len2 = v3_length2(grad);
    return len2 > 0 ? v3_scale(grad, 1 / sqrt(len2)) : v3(0, 0, 0);
}

/* f along the ray, f(o + t d) = qa t² + 2 qb t + qc (qb is half the linear
 * coefficient, as in stage 01's sphere). */
typedef struct { double qa, qb, qc; } quadratic;

static quadratic ray_quadratic(const double coef[10], ray r)
{
    /* Substitute p = o + t d into pᵀ A p + bᵀ p + c and collect powers of t
     * (A symmetric, so dᵀ A o = oᵀ A d):
     *   (dᵀ A d) t² + (2 dᵀ A o + bᵀ d) t + (oᵀ A o + bᵀ o + c),
     * the linear coefficient being 2 dᵀ (A o + b/2): b enters halved. */
    matrix_form q = form_of(coef);
    /* TODO 7.8: the quadric's coefficients along the ray */
    return (quadratic){-1, 0, 0};
}

/* Appends the span [t_in, t_out] where f < 0, with the outward normal at
 * each finite end; nothing when it has no length.  A quadric gives at most
 * two spans, so the list cannot overflow. */
static void add_span(const double coef[10], ray r, int prim, double t_in, double t_out, span_list *out)
{
    if (!(t_in < t_out))
        return;
    span *sp = &out->s[out->count++];
    sp->in = (span_end){t_in, isfinite(t_in) ? quadric_normal(coef, ray_at(r, t_in)) : v3(0, 0, 0), prim};
    sp->out = (span_end){t_out, isfinite(t_out) ? quadric_normal(coef, ray_at(r, t_out)) : v3(0, 0, 0), prim};
}

bool quadric_line_spans(const double coef[10], ray r, int prim, span_list *out)
{
    out->count = 0;
    out->overflow = false;
    quadratic f = ray_quadratic(coef, r);

    /* Where f(t) = qa t² + 2 qb t + qc < 0.
     * qa = 0 (a paraboloid along its axis, a cylinder along its own): f is
     * linear, negative on one side of its root −qc / (2 qb), or constant.
     * qa ≠ 0, disc = qb² − qa qc <= 0: f never changes sign and has the sign
     * of qa (a double root only touches the surface).
     * qa ≠ 0, disc > 0: two roots, by the stable form
     *   h = −(qb + sign(qb) √disc),  t = h / qa  and  t = qc / h
     * (with the full linear coefficient B = 2 qb this is q = −½ (B +
     * sign(B) √(B² − 4 qa qc)): adding numbers of one sign never cancels,
     * unlike −qb ± √disc when qb² ≫ qa qc).  f < 0 between the roots for
     * qa > 0, outside them for qa < 0. */
    /* TODO 7.7: the spans where f < 0, from the roots of the quadratic */
    return false;
}

bool quadric_spans(const double coef[10], vec3 lo, vec3 hi, ray r, int prim, span_list *out)
{
    out->count = 0;
    out->overflow = false;

    /* The box first: a line that misses it misses the clipped solid, and
     * then needs no quadratic. */
    halfspace box[6];
    polyhedron_box(lo, hi, box);
    span_list in_box, in_quadric;
    if (!polyhedron_spans(box, 6, r, prim, &in_box))
        return false;

    /* The clipped solid is the CSG intersection of the quadric with the box:
     * the quadric's spans cut to the box's one, and where the box's face
     * bounds the result, its normal is the face's. */
    if (!quadric_line_spans(coef, r, prim, &in_quadric))
        return false;
    return csg_combine(CSG_INTERSECTION, &in_quadric, &in_box, out);
}

/* ---------------------------------------------------------------- bounds */

/* The box that clips the surface holds it (the surface may fill less of it). */
void quadric_bounds(const scene *s, int index, vec3 *lo, vec3 *hi)
{
    const primitive *p = &s->prims[index];
    *lo = v3_min(*lo, p->u.quadric.lo);
    *hi = v3_max(*hi, p->u.quadric.hi);
}
