/* Stage 07 · Surfaces: the convex polyhedron
 *
 * Teaches:   a convex solid is the intersection of half-spaces; a ray enters
 *            it at the farthest plane it crosses inward and leaves it at the
 *            nearest plane it crosses outward, and misses when it would
 *            leave before it enters
 * Slides:    "Ray Tracing Polyhedra", "Polyhedra"
 * Sources:   Haines, Fast Ray–Convex Polyhedron Intersection, Graphics Gems
 *            II, 1991 (the slide's method, written out)
 * Builds on: nothing (common/vec3.h); where a ray meets one plane as in
 *            02_intersections' plane.c
 * New:       polyhedron_spans(), polyhedron_box(), polyhedron_bounds()
 */
#include "polyhedron.h"

#include <math.h>

/* The scene model bounds this kind by this lesson (scene.h). */
SCENE_KIND_BOUNDS(PRIM_POLYHEDRON, polyhedron_bounds)

bool polyhedron_spans(const halfspace *planes, int count, ray r, int prim, span_list *out)
{
    out->count = 0;
    out->overflow = false;

    /* Inside a half-space n·p <= d the line is a half-line: it meets the
     * plane at t = (d − n·o) / (n·d) (stage 02's plane test), and n·d says
     * which side of that t is inside.  A front-facing plane (n·d < 0: the
     * ray runs against the outward normal) is crossed inward, so it can only
     * delay the entry; a back-facing one (n·d > 0) can only hasten the exit.
     * A plane the ray runs parallel to (n·d = 0) does not cut the line: it
     * is inside for all t, or (origin outside, n·o > d) for none. */
    double t_enter = -INFINITY, t_exit = INFINITY;
    vec3 n_enter = v3(0, 0, 0), n_exit = v3(0, 0, 0);
    /* BEGIN SOLUTION 7.1: front-facing planes raise the entry, back-facing ones lower the exit */
    for (int i = 0; i < count; i++) {
        vec3 n = planes[i].n;
        double n_dot_d = v3_dot(n, r.d);
        double dist = planes[i].d - v3_dot(n, r.o); /* >= 0 when o is inside this half-space */
        if (n_dot_d == 0) {
            if (dist < 0)
                return false; /* parallel to the plane, on its outer side */
            continue;
        }
        double t = dist / n_dot_d;
        if (n_dot_d < 0 && t > t_enter) {
            t_enter = t;
            n_enter = n;
        } else if (n_dot_d > 0 && t < t_exit) {
            t_exit = t;
            n_exit = n;
        }
    }
    /* END SOLUTION */

    /* The line is inside every half-space between the last entry and the
     * first exit.  When these meet in one point the ray grazes an edge or a
     * corner: it touches the solid without entering, which is no span. */
    /* BEGIN SOLUTION 7.2: a miss when the entry is not before the exit, else one span */
    if (!(t_enter < t_exit))
        return false;
    out->s[0].in = (span_end){t_enter, n_enter, prim};
    out->s[0].out = (span_end){t_exit, n_exit, prim};
    out->count = 1;
    return true;
    /* END SOLUTION, stub: out->s[0] = (span){{t_enter, n_enter, prim}, {t_exit, n_exit, prim}}; out->count = 1; return true; */
}

void polyhedron_box(vec3 lo, vec3 hi, halfspace planes[6])
{
    /* lo.x <= x is −x <= −lo.x: the outward normal of the low face points
     * down the axis. */
    for (int axis = 0; axis < 3; axis++) {
        vec3 n = v3(axis == 0, axis == 1, axis == 2);
        planes[2 * axis] = (halfspace){v3_neg(n), -v3_axis(lo, axis)};
        planes[2 * axis + 1] = (halfspace){n, v3_axis(hi, axis)};
    }
}

/* ---------------------------------------------------------------- bounds */

/* A convex polyhedron is the hull of its vertices, which the reader has
 * already found once to check that it is a solid (scene_halfspace_box). */
void polyhedron_bounds(const scene *s, int index, vec3 *lo, vec3 *hi)
{
    const primitive *p = &s->prims[index];
    if (!scene_halfspace_box(s->planes + p->u.polyhedron.first, p->u.polyhedron.count, lo, hi)) {
        *lo = v3(-INFINITY, -INFINITY, -INFINITY);
        *hi = v3(INFINITY, INFINITY, INFINITY);
    }
}
