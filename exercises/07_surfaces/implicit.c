/* Stage 07 · Surfaces: blobs, an implicit surface by numerical root finding
 *
 * Teaches:   a surface given only as f(p) = threshold is found by walking
 *            along the ray until f − threshold changes sign and bisecting
 *            that bracket; a fixed step can walk over a thin feature, a step
 *            from a Lipschitz bound on f (sphere tracing) cannot
 * Slides:    "Implicit Surfaces" (the general case by numerical methods)
 * Sources:   not in the lecture: Hart, Sphere Tracing: a geometric method for
 *            the antialiased ray tracing of implicit surfaces, The Visual
 *            Computer 12, 1996; the field of Wyvill, McPheeters and Wyvill,
 *            Data structure for soft objects, The Visual Computer 2, 1986
 * Builds on: 01_ray_casting (sphere_intersect: each ball's bounding sphere)
 * New:       implicit_default_opts(), blob_field(), blob_lipschitz(),
 *            blob_intersect(), blob_normal(), blob_bounds()
 */
#include "implicit.h"

#include <assert.h>
#include <math.h>

#include "01_ray_casting/sphere.h"

/* The scene model bounds this kind by this lesson (scene.h). */
SCENE_KIND_BOUNDS(PRIM_BLOB, blob_bounds)

/* Balls crossed by one ray that are walked as separate stretches; a ray
 * crossing more walks one stretch from the first entry to the last exit
 * with every ball (correct, only slower). */
#define BLOB_MAX_STRETCHES 64
/* Halvings of a bracket: from a bracket of width w to w / 2^100, far below
 * the spacing of doubles near any t the walk can reach. */
#define BISECT_MAX 100

implicit_opts implicit_default_opts(void)
{
    return (implicit_opts){.method = IMPLICIT_SPHERE_TRACE, .step = 1.0, .eps = 1e-6, .max_steps = 10000};
}

/* One ball's term of the field: strength (1 − x²)² with x = |q − c| / radius,
 * 0 for x ≥ 1.  At x = 1 the term and its slope are both 0, so the field is
 * smooth (C¹) across each ball's sphere. */
static double ball_field(const blob_ball *b, vec3 q)
{
    double x2 = v3_length2(v3_sub(q, b->center)) / (b->radius * b->radius);
    if (x2 >= 1)
        return 0;
    double w = 1 - x2;
    return b->strength * w * w;
}

double blob_field(const scene *s, const primitive *p, vec3 q)
{
    const blob_ball *balls = s->balls + p->u.blob.first;
    double f = 0;
    for (int k = 0; k < p->u.blob.count; k++)
        f += ball_field(&balls[k], q);
    return f;
}

vec3 blob_normal(const scene *s, const primitive *p, vec3 q)
{
    const blob_ball *balls = s->balls + p->u.blob.first;
    /* The gradient of one term: with w = 1 − |q − c|²/R²,
     *   ∇ strength w² = 2 strength w ∇w = −(4 strength w / R²) (q − c),
     * so each ball with positive strength pulls ∇f toward its centre, and
     * −∇f (the direction in which f falls below the threshold: out of the
     * solid) is Σ (4 strength w / R²)(q − c). */
    vec3 out = v3(0, 0, 0);
    /* TODO 7.14: the outward direction −∇f, summed over the balls */
    (void)q;
    if (v3_length2(out) > 0)
        return v3_normalize(out);

    /* ∇f = 0: no direction from the field; away from the strongest ball. */
    int strongest = -1;
    double best = 0;
    for (int k = 0; k < p->u.blob.count; k++) {
        double f = ball_field(&balls[k], q);
        if (f > best) {
            best = f;
            strongest = k;
        }
    }
    if (strongest >= 0 && v3_length2(v3_sub(q, balls[strongest].center)) > 0)
        return v3_normalize(v3_sub(q, balls[strongest].center));
    return v3(0, 0, 1);
}

/* The Lipschitz constant of one term, the premise of sphere tracing.  As a
 * point moves a distance ds, r = |q − c| changes by at most ds, so the term
 * g(r) = strength (1 − r²/R²)² changes by at most max |g'(r)| ds:
 *   g'(r) = −4 strength (r/R²)(1 − r²/R²) = −(4 strength / R) x (1 − x²),
 *           x = r/R in [0, 1] (g' = 0 beyond R);
 *   x (1 − x²) is largest where its derivative 1 − 3x² = 0, at x = 1/√3,
 *           where it is (1/√3)(2/3) = 2 / (3√3);
 *   so |g'| ≤ 8 |strength| / (3√3 R) ≈ 1.540 |strength| / R.
 * The field is a sum, so its constant is at most the sum of its terms'
 * (∇f is the sum of the terms' gradients): L = Σ 8 |strength| / (3√3 R),
 * over the balls whose spheres the stretch of the ray crosses (the others
 * are 0 all along it). */
static double ball_lipschitz(const blob_ball *b)
{
    return 8 * fabs(b->strength) / (3 * sqrt(3.0) * b->radius);
}

double blob_lipschitz(const scene *s, const primitive *p)
{
    double L = 0;
    for (int k = 0; k < p->u.blob.count; k++)
        L += ball_lipschitz(&s->balls[p->u.blob.first + k]);
    return L;
}

/* The stretch [t0, t1] of the ray's line inside one ball's sphere (its
 * support, where the term can be nonzero); a line that only touches the
 * sphere gives none. */
typedef struct {
    double t0, t1;
    int ball;
} stretch;

static bool ball_stretch(const blob_ball *b, ray r, double *t0, double *t1)
{
    if (!sphere_intersect(b->center, b->radius, r, -INFINITY, INFINITY, t0))
        return false;
    return sphere_intersect(b->center, b->radius, r, *t0, INFINITY, t1);
}

/* The balls that can be nonzero along one stretch of the ray: list[0 .. n-1]
 * (their stretches), or, when list is NULL, balls[0 .. n-1]. */
typedef struct {
    const blob_ball *balls;
    const stretch *list;
    int n;
} ball_set;

static double set_field(const ball_set *bs, vec3 q)
{
    double f = 0;
    for (int k = 0; k < bs->n; k++)
        f += ball_field(&bs->balls[bs->list ? bs->list[k].ball : k], q);
    return f;
}

/* What one walk along a ray needs. */
typedef struct {
    ray r;
    double threshold;
    double len;               /* |r.d|: steps in scene units become steps in t */
    const implicit_opts *o;
    int steps;                /* taken so far over all stretches */
} walker;

/* Refines a bracket [lo, hi] of the ray, across which the point goes from
 * inside the solid to outside or the reverse (inside_lo says which side lo
 * is on), to the last bit of t.  Returns a t on the far side of the surface
 * from lo, within the width the bracket shrank to of the root. */
static double bisect(const walker *w, const ball_set *bs, double lo, double hi, bool inside_lo)
{
    /* TODO 7.13: halve the bracket, keeping the half whose ends lie on opposite sides */
    return hi;
}

/* Walks the stretch [a, b] of the ray (the field there is that of bs, with
 * Lipschitz constant L per unit of distance) for the first sign change of
 * f − threshold; on one writes the refined root to *t and returns true. */
static bool walk(walker *w, const ball_set *bs, double a, double b, double L, double *t)
{
    const implicit_opts *o = w->o;
    double eps_t = o->eps / w->len, L_t = L * w->len; /* per unit of t */
    double ta = a, ga = set_field(bs, ray_at(w->r, ta)) - w->threshold;
    while (ta < b) {
        if (w->steps++ >= o->max_steps)
            return false;
        double dt;
        if (o->method == IMPLICIT_MARCH) {
            dt = o->step / w->len;
        } else {
            /* Sphere tracing: wherever f differs from the threshold by |g|,
             * the surface is at least |g| / L away (f cannot change faster
             * than L), so a step of |g| / L cannot cross it.  Close to the
             * surface that step shrinks toward 0: below eps, step by eps
             * and let the sign test below catch the crossing. */
            /* TODO 7.12: the sphere-tracing step, from the Lipschitz bound */
            dt = b - ta;
        }
        double tb = ta + dt < b ? ta + dt : b;
        double gb = set_field(bs, ray_at(w->r, tb)) - w->threshold;
        /* A sign change: the surface lies in [ta, tb]. */
        if ((ga > 0) != (gb > 0)) {
            *t = bisect(w, bs, ta, tb, ga > 0);
            return true;
        }
        ta = tb;
        ga = gb;
    }
    return false;
}

bool blob_intersect(const scene *s, const primitive *p, ray r, double t_min, double t_max, const implicit_opts *o,
                    double *t)
{
    implicit_opts defaults = implicit_default_opts();
    if (!o)
        o = &defaults;
    assert(o->step > 0 && o->eps > 0 && (o->method == IMPLICIT_MARCH || o->step <= 1));
    assert(p->u.blob.threshold > 0); /* the reader's rule, and why only the balls' spheres matter */
    const blob_ball *balls = s->balls + p->u.blob.first;
    int count = p->u.blob.count;
    walker w = {r, p->u.blob.threshold, v3_length(r.d), o, 0};

    /* Model no more than the ray needs: outside every ball's sphere f = 0,
     * below the (positive) threshold, so only the stretches of the ray
     * inside some sphere can hold a root.  Collect them, clipped to
     * (t_min, t_max), sorted by entry. */
    stretch list[BLOB_MAX_STRETCHES];
    int n = 0;
    bool overflow = false;
    double first_in = INFINITY, last_out = -INFINITY, L_all = 0;
    for (int k = 0; k < count; k++) {
        double t0, t1;
        if (!ball_stretch(&balls[k], r, &t0, &t1))
            continue;
        t0 = t0 > t_min ? t0 : t_min;
        t1 = t1 < t_max ? t1 : t_max;
        if (!(t0 < t1))
            continue;
        first_in = t0 < first_in ? t0 : first_in;
        last_out = t1 > last_out ? t1 : last_out;
        L_all += ball_lipschitz(&balls[k]);
        if (n == BLOB_MAX_STRETCHES) {
            overflow = true;
            continue;
        }
        int i = n++;
        for (; i > 0 && list[i - 1].t0 > t0; i--)
            list[i] = list[i - 1];
        list[i] = (stretch){t0, t1, k};
    }
    if (n == 0)
        return false;

    double root;
    if (overflow) {
        ball_set all = {balls, NULL, count};
        if (!walk(&w, &all, first_in, last_out, L_all, &root) || !(root < t_max))
            return false;
        *t = root;
        return true;
    }

    /* Walk the union of the stretches one connected piece at a time,
     * nearest first; the first root is the hit.  Each piece's field has
     * only its own balls, and so a Lipschitz constant of their own. */
    for (int i = 0; i < n;) {
        double a = list[i].t0, b = list[i].t1, L = 0;
        int j = i;
        for (; j < n && list[j].t0 <= b; j++) {
            b = list[j].t1 > b ? list[j].t1 : b;
            L += ball_lipschitz(&balls[list[j].ball]);
        }
        ball_set piece = {balls, list + i, j - i};
        if (L > 0 && walk(&w, &piece, a, b, L, &root)) {
            if (!(root < t_max))
                return false;
            *t = root;
            return true;
        }
        if (w.steps >= o->max_steps)
            return false;
        i = j;
    }
    return false;
}

/* ---------------------------------------------------------------- bounds */

/* The field is zero outside every ball and the threshold is above zero, so
 * the surface lies within the balls. */
void blob_bounds(const scene *s, int index, vec3 *lo, vec3 *hi)
{
    const primitive *p = &s->prims[index];
    for (int k = 0; k < p->u.blob.count; k++) {
        const blob_ball *b = &s->balls[p->u.blob.first + k];
        scene_box_add_ball(lo, hi, b->center, b->radius);
    }
}
