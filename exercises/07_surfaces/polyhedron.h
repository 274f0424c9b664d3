/* polyhedron.h · a ray through a convex polyhedron, the intersection of half-spaces (stage 07)
 *
 * The solid is every point p with n·p <= d for all of its half-spaces
 * (scene.h's `halfspace`; n unit length, so that it can serve as the
 * surface normal).  Along a line a convex solid is one interval, so its span
 * list has at most one span.
 *
 *   polyhedron_spans(planes, count, r, prim, out)
 *        the span of the whole line o + t d (t of any sign; r.d need not be
 *        unit length) inside the polyhedron planes[0 .. count−1]: it enters
 *        at the farthest front-facing plane and leaves at the nearest
 *        back-facing one, each end carrying that plane's n as its outward
 *        normal and `prim` as its primitive.  Returns true and writes one
 *        span to *out; on a miss (also a line that only touches an edge or a
 *        corner, or runs parallel to a face outside it) returns false with
 *        out->count = 0.  A line in a face's own plane is not outside it (the
 *        slide's rule: outside means n·o > d).  With count = 0 (no plane:
 *        all of space) the span is (−∞, +∞) and both ends have a zero normal.
 *   polyhedron_box(lo, hi, planes)
 *        writes the six half-spaces of the axis-aligned box lo..hi to
 *        planes[0 .. 5] (−x, +x, −y, +y, −z, +z), the polyhedron that the
 *        slab method of bounding boxes intersects.
 *   polyhedron_bounds(s, index, lo, hi)
 *        widens [*lo, *hi] to hold the polyhedron primitive `index` of s:
 *        the box of its vertices; nothing when it is empty, everything when
 *        it is unbounded (the reader refuses both; a scene built by hand
 *        may hold them)
 */
#ifndef RT_POLYHEDRON_H
#define RT_POLYHEDRON_H

#include <stdbool.h>

#include "07_surfaces/solid.h"
#include "scene.h"
#include "vec3.h"

bool polyhedron_spans(const halfspace *planes, int count, ray r, int prim, span_list *out);
void polyhedron_box(vec3 lo, vec3 hi, halfspace planes[6]);

void polyhedron_bounds(const scene *s, int index, vec3 *lo, vec3 *hi);

#endif
