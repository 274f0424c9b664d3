/* bezier.h · bicubic Bézier patches, intersected directly (stage 07)
 *
 * A patch is 16 control points P[0 .. 15], row by row:
 *     P(u, v) = Σ_i Σ_j B_i(u) B_j(v) P[4 i + j],   (u, v) in [0, 1]²,
 * with the Bernstein cubics B_0 = (1−u)³, B_1 = 3u(1−u)², B_2 = 3u²(1−u),
 * B_3 = u³.  It is intersected as the polynomial surface it is, never cut
 * into triangles (the course's rule: model no more than a scene needs).
 *
 * The method, and why:
 *   1. The ray as two planes (Kajiya, "Ray tracing parametric patches",
 *      SIGGRAPH 1982): in an orthonormal frame whose z axis is the ray, the
 *      ray is the line x = y = 0, so a hit is a root (u, v) of the two
 *      equations x(u, v) = 0, y(u, v) = 0, and t follows from z(u, v).  Two
 *      unknowns instead of three (u, v, t), and the patch is moved into the
 *      frame once per ray (a Bézier patch maps to a Bézier patch under an
 *      affine map: just transform the control points).
 *   2. Subdivision to isolate the roots: split the patch in halves
 *      alternately in u and v (de Casteljau at ½); a sub-patch lies inside
 *      the convex hull of its control points, so one whose box (in the ray
 *      frame: a box aligned with the ray) does not contain a piece of the
 *      ray between t_min and the nearest hit so far cannot be hit, and is
 *      dropped.  This never loses a hit, which Newton alone (it needs a seed
 *      near each root; a ray can meet a patch up to 18 times) cannot promise.
 *   3. Newton on the two equations (as in Martin, Cohen, Fish and
 *      Shirley, "Practical ray tracing of trimmed NURBS surfaces", JGT 5(1),
 *      2000, whose seeds also come from flattened sub-patches), seeded at
 *      the centre of each sub-patch the ray crosses at most once: one that
 *      is nearly a planar quadrilateral (within 1% of its size of the
 *      bilinear patch of its corners, the corners within 1% of a plane)
 *      and that the ray crosses steeply (at more than 14° to that plane;
 *      a shallower ray could cross the slightly bent sheet twice, and
 *      Newton would find only one of the two).  There the root is simple
 *      and near the seed, and Newton converges to full precision in a few
 *      steps.  When it fails, or lands outside the sub-patch, the search
 *      goes on subdividing, down to 1/1024 of the patch on a side (where a
 *      grazing ray ends up).  A root counts if Newton converged, (u, v)
 *      lies in [0, 1]² and t in (t_min, t_max); the nearest is kept.
 *   Everything is computed per call; nothing is cached.  A ray that only
 *   grazes the patch (tangent to it, where the equations have a double root)
 *   may miss, and one that lies in a flat patch's plane does.
 *
 *   bezier_intersect(P, r, t_min, t_max, t, u, v)
 *        the nearest hit in the open interval (t_min, t_max).  On a hit
 *        writes *t (ray parameter; r.d need not be unit length) and the
 *        patch parameters *u, *v in [0, 1] of the hit point, and returns
 *        true; on a miss returns false and writes nothing.  Both sides are
 *        hit.
 *   bezier_point(P, u, v)      P(u, v)
 *   bezier_normal(P, u, v)
 *        the unit normal ∂P/∂u × ∂P/∂v / |…| (not flipped toward any
 *        viewer).  Where it is undefined (a corner or an edge collapsed to a
 *        point, a parametrisation that folds) it is taken at a nearby point
 *        moved toward the centre of the parameter square (by 1e-6 first,
 *        then farther); for a patch with no normal anywhere (all control
 *        points on a line) +z.
 *   bezier_bounds(s, index, lo, hi)
 *        widens [*lo, *hi] to hold the Bézier primitive `index` of s: its
 *        16 control points
 */
#ifndef RT_BEZIER_H
#define RT_BEZIER_H

#include <stdbool.h>

#include "scene.h"
#include "vec3.h"

bool bezier_intersect(const vec3 P[16], ray r, double t_min, double t_max, double *t, double *u, double *v);
vec3 bezier_point(const vec3 P[16], double u, double v);
vec3 bezier_normal(const vec3 P[16], double u, double v);

void bezier_bounds(const scene *s, int index, vec3 *lo, vec3 *hi);

#endif
