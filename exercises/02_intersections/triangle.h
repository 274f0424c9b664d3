/* triangle.h · ray–triangle intersection: plane, then barycentric test (stage 02)
 *
 *   triangle_intersect(a, b, c, r, t_min, t_max, t, beta, gamma)
 *        intersects the ray with the plane of triangle abc, then tests
 *        whether the hit point p = (1 − β − γ) a + β b + γ c lies inside
 *        (β ≥ 0, γ ≥ 0, β + γ ≤ 1: points exactly on an edge or a vertex are
 *        inside).  On a hit with t in the open interval (t_min, t_max)
 *        writes *t (ray parameter) and the barycentric coordinates *beta,
 *        *gamma, and returns true.  On a miss returns false and writes
 *        nothing.  Both sides are hit; a ray parallel to the plane misses, a
 *        zero-area triangle never hits.  r.d need not be unit length.
 *   triangle_barycentric(a, b, c, p, drop_axis, beta, gamma)
 *        the barycentric coordinates (β, γ) of a point p of the triangle's
 *        plane, solved in 2D after dropping coordinate drop_axis (0, 1, 2 for
 *        x, y, z; best the axis of the normal's largest component).  Writes
 *        *beta, *gamma (either may be outside [0, 1]: p is then outside) and
 *        returns true; returns false and writes nothing when the projected
 *        triangle has zero area.
 */
#ifndef RT_TRIANGLE_H
#define RT_TRIANGLE_H

#include <stdbool.h>

#include "vec3.h"

bool triangle_intersect(vec3 a, vec3 b, vec3 c, ray r, double t_min, double t_max, double *t, double *beta,
                        double *gamma);
bool triangle_barycentric(vec3 a, vec3 b, vec3 c, vec3 p, int drop_axis, double *beta, double *gamma);

#endif
