/* polygon.h · ray–polygon intersection: plane, then the crossings test (stage 02)
 *
 *   polygon_prepare(s, p)
 *        once per polygon or patch p of scene s, before rendering: fills
 *        p->plane with the plane n·x + c = 0 of its vertices
 *        s->verts[first .. first+count−1]: n the unit normal by Newell's
 *        method (counter-clockwise vertices, seen from the side n points
 *        to), the plane through the vertices' centroid, drop_axis the axis
 *        of n's largest |component|, ready = true.  A polygon whose area is
 *        zero (to within 1e-12 of its size squared: repeated or collinear
 *        vertices) gets ready = false and must never be tested.
 *   polygon_intersect(verts, count, n, c, drop_axis, r, t_min, t_max, t)
 *        intersects the ray with the plane n·x + c = 0 (as prepared), projects
 *        the hit point and the count vertices (count ≥ 3, convex or not,
 *        even self-intersecting) by dropping coordinate drop_axis, and applies
 *        the crossing-number (even–odd) test.  Points on a shared edge belong
 *        to exactly one of two adjacent coplanar polygons (half-open rule).
 *        On a hit with t in the open interval (t_min, t_max) writes *t and
 *        returns true; on a miss returns false and writes nothing.  A ray
 *        parallel to the plane misses.
 */
#ifndef RT_POLYGON_H
#define RT_POLYGON_H

#include <stdbool.h>

#include "scene.h"
#include "vec3.h"

void polygon_prepare(const scene *s, primitive *p);
bool polygon_intersect(const vec3 *verts, int count, vec3 n, double c, int drop_axis, ray r, double t_min,
                       double t_max, double *t);

#endif
