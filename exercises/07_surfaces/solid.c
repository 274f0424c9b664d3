/* Stage 07 · Surfaces: solids as spans along a ray
 *
 * Teaches:   a solid seen along a ray is the list of intervals of t where
 *            the ray is inside it; its nearest hit is the first end of a
 *            span beyond t_min, entering or leaving; a sphere's span lies
 *            between the two roots of stage 01's quadratic
 * Slides:    "Ray Casting Quadrics" (primitives are solids)
 * Sources:   not in the lecture: Roth, Ray Casting for Modeling Solids, 1982
 * Builds on: 01_ray_casting (sphere.c: the quadratic, sphere_normal),
 *            quadric.c, polyhedron.c, torus.c, csg.c
 * New:       solid_spans(), solid_nearest()
 */
#include "solid.h"

#include <assert.h>
#include <math.h>

#include "01_ray_casting/sphere.h"
#include "07_surfaces/csg.h"
#include "07_surfaces/polyhedron.h"
#include "07_surfaces/quadric.h"
#include "07_surfaces/torus.h"

/* The sphere's span: the line is inside between the two roots of
 * |o + t d − center|² = radius², stage 01's quadratic (sphere.c), of which
 * the nearest-hit test needs one root and a span both.  A tangent line (a
 * double root) only touches the sphere: no span. */
static bool sphere_spans(vec3 center, double radius, ray r, int prim, span_list *out)
{
    out->count = 0;
    out->overflow = false;
    /* TODO 7.3: both roots of stage 01's sphere quadratic bound the span */
    return false;
}

/* solid_spans at a given depth of the CSG tree: a tree over the scene's
 * primitives is never deeper than their number, so a deeper call means a
 * node that contains itself (nff.c adds a node after its operands, so no
 * file makes one). */
static bool spans_at(const scene *s, int prim, ray r, span_list *out, stats *st, int depth)
{
    assert(prim >= 0 && prim < s->nprims);
    assert(depth <= s->nprims);
    const primitive *p = &s->prims[prim];
    out->count = 0;
    out->overflow = false;
    switch (p->kind) {
    case PRIM_SPHERE:
        st->c[ST_ISECT_TESTS]++;
        return sphere_spans(p->u.sphere.center, p->u.sphere.radius, r, prim, out);
    case PRIM_QUADRIC:
        st->c[ST_ISECT_TESTS]++;
        return quadric_spans(p->u.quadric.coef, p->u.quadric.lo, p->u.quadric.hi, r, prim, out);
    case PRIM_POLYHEDRON:
        assert(p->u.polyhedron.first >= 0 && p->u.polyhedron.first + p->u.polyhedron.count <= s->nplanes);
        st->c[ST_ISECT_TESTS]++;
        return polyhedron_spans(s->planes + p->u.polyhedron.first, p->u.polyhedron.count, r, prim, out);
    case PRIM_TORUS:
        st->c[ST_ISECT_TESTS]++;
        return torus_spans(s, p, r, out);
    case PRIM_CSG: {
        /* A node's spans combine its operands' (csg.c), which may be nodes
         * themselves.  An intersection or a difference is empty where its
         * left operand is: then the right one need not be intersected. */
        span_list left, right;
        csg_op op = p->u.csg.op;
        if (!spans_at(s, p->u.csg.left, r, &left, st, depth + 1) && op != CSG_UNION)
            return false;
        spans_at(s, p->u.csg.right, r, &right, st, depth + 1);
        return csg_combine(op, &left, &right, out);
    }
    default:
        assert(!"not a solid: PRIM_SOLID_KINDS lists the kinds with spans");
        return false;
    }
}

bool solid_spans(const scene *s, int prim, ray r, span_list *out, stats *st)
{
    assert(st != NULL);
    return spans_at(s, prim, r, out, st, 0);
}

bool solid_nearest(const scene *s, int prim, ray r, double t_min, double t_max, hit *h, stats *st)
{
    span_list spans;
    if (!solid_spans(s, prim, r, &spans, st))
        return false;

    /* The spans are sorted, so the first end in the interval is the nearest
     * hit: an entry seen from outside, or, for a ray that starts inside (or
     * whose t_min lies inside), the exit.  Dropped spans (overflow) are the
     * farthest, so they never hide a nearer hit. */
    /* TODO 7.4: the first span end in (t_min, t_max) */
    const span_end *e = &spans.s[0].in; if (!(e->t > t_min && e->t < t_max)) return false; *h = (hit){e->t, ray_at(r, e->t), e->n, e->n, e->prim}; return true;
}
