/* Stage 07 · Surfaces: constructive solid geometry
 *
 * Teaches:   along a ray a solid is a list of spans, and CSG is set algebra
 *            on those lists: walk both lists' boundaries in order of t,
 *            keep track of being inside A and inside B, and a boundary of
 *            the result is wherever "inside A op B" changes
 * Slides:    "Ray Casting Quadrics" (constructive solid geometry: union,
 *            intersection, set difference)
 * Sources:   not in the lecture: span lists, Roth, Ray Casting for Modeling
 *            Solids, 1982
 * Builds on: solid.h (span lists)
 * New:       csg_is_inside(), csg_combine(), csg_bounds()
 */
#include "csg.h"

#include <assert.h>
#include <math.h>

/* The scene model bounds this kind by this lesson (scene.h). */
SCENE_KIND_BOUNDS(PRIM_CSG, csg_bounds)

bool csg_is_inside(csg_op op, bool in_a, bool in_b)
{
    /* BEGIN SOLUTION 7.6: inside A ∪ B, A ∩ B, A − B */
    switch (op) {
    case CSG_UNION:
        return in_a || in_b;
    case CSG_INTERSECTION:
        return in_a && in_b;
    case CSG_DIFFERENCE:
        return in_a && !in_b;
    }
    assert(!"unknown CSG operation");
    return false;
    /* END SOLUTION, stub: return in_a || in_b; */
}

/* Boundary i of a span list, i = 0 .. 2 count − 1, in order of t: the entry
 * of span i/2 for even i, its exit for odd i. */
static span_end boundary(const span_list *l, int i)
{
    return i % 2 == 0 ? l->s[i / 2].in : l->s[i / 2].out;
}

/* Appends the span [in, out]; false (and the overflow flag) when the list is
 * full: the walk goes in order of t, so what is dropped is the farthest. */
static bool push(span_list *l, span_end in, span_end out)
{
    if (l->count == SOLID_MAX_SPANS) {
        l->overflow = true;
        return false;
    }
    l->s[l->count].in = in;
    l->s[l->count].out = out;
    l->count++;
    return true;
}

bool csg_combine(csg_op op, const span_list *a, const span_list *b, span_list *out)
{
    assert(out != a && out != b);
    out->count = 0;
    out->overflow = a->overflow || b->overflow;

    /* The merge walk.  At t = −∞ the line is outside both solids (a span
     * from −∞ begins with a boundary there); each boundary of A toggles
     * in_a, each of B in_b, in order of t.  All boundaries at one t are
     * taken together, so that surfaces touching there do not leave a span
     * of zero length.  Where csg_is_inside changes, the result has a
     * boundary: the surface of a solid the line crossed there, B's normal
     * negated for a difference. */
    int ia = 0, na = 2 * a->count, ib = 0, nb = 2 * b->count;
    bool in_a = false, in_b = false;
    span_end start = {0, {0, 0, 0}, -1}; /* the entry of the span being built */
    /* BEGIN SOLUTION 7.5: the merge walk over both lists' boundaries */
    while (ia < na || ib < nb) {
        double t_a = ia < na ? boundary(a, ia).t : INFINITY;
        double t_b = ib < nb ? boundary(b, ib).t : INFINITY;
        double t = t_a < t_b ? t_a : t_b;

        /* Cross every boundary at this t, remembering the last of each list. */
        bool was_a = in_a, was_inside = csg_is_inside(op, in_a, in_b);
        span_end end_a = start, end_b = start;
        for (; ia < na && boundary(a, ia).t == t; ia++) {
            end_a = boundary(a, ia);
            in_a = ia % 2 == 0;
        }
        for (; ib < nb && boundary(b, ib).t == t; ib++) {
            end_b = boundary(b, ib);
            in_b = ib % 2 == 0;
        }
        bool is_inside = csg_is_inside(op, in_a, in_b);
        if (is_inside == was_inside)
            continue; /* a boundary inside the other solid, or outside the result */

        /* Whose surface bounds the result here: A's if the line crossed
         * it, else B's (crossing both at once, on coincident surfaces,
         * either would do; A's is taken).  Each operation grows with A, so
         * A's crossing goes the result's way and its normal is right as it
         * is; a difference shrinks as B grows, so there B's crossing goes
         * the opposite way and its normal is turned round. */
        bool from_a = in_a != was_a;
        span_end end = from_a ? end_a : end_b;
        if (!from_a && op == CSG_DIFFERENCE)
            end.n = v3_neg(end.n); /* B's inside is the result's outside */
        if (is_inside)
            start = end;
        else if (!push(out, start, end))
            break;
    }
    return out->count > 0;
    /* END SOLUTION, stub: *out = *a; return out->count > 0; */
}

/* ---------------------------------------------------------------- bounds */

void csg_bounds(const scene *s, int index, vec3 *lo, vec3 *hi)
{
    const primitive *p = &s->prims[index];
    vec3 llo, lhi, rlo, rhi, a, z;
    scene_prim_bounds(s, p->u.csg.left, &llo, &lhi);
    scene_prim_bounds(s, p->u.csg.right, &rlo, &rhi);
    switch (p->u.csg.op) {
    case CSG_UNION:
        a = v3_min(llo, rlo);
        z = v3_max(lhi, rhi);
        break;
    case CSG_INTERSECTION:
        a = v3_max(llo, rlo);
        z = v3_min(lhi, rhi);
        break;
    default: /* CSG_DIFFERENCE: what is taken away adds nothing */
        a = llo;
        z = lhi;
        break;
    }
    *lo = v3_min(*lo, a);
    *hi = v3_max(*hi, z);
}
