/* torus.h · ray–torus intersection by a quartic, solved robustly (stage 07)
 *
 * The torus is the solid swept by a disc of radius r (the tube) whose centre
 * runs round the circle of radius R about `center` in the plane normal to
 * the unit vector `axis`.  In its own frame (centre at 0, axis z) it is
 *     f(x, y, z) = (x² + y² + z² + R² − r²)² − 4R²(x² + y²) ≤ 0,
 * and a ray meets its surface where f(o + t d), a quartic in t, is 0.
 * R > r > 0 (a ring torus, with a hole).  With R ≤ r (a horn or spindle
 * torus) f also vanishes on the inner "lemon" the tube sweeps twice, which
 * these functions would report as surface and as outside the solid.
 *
 *   torus_intersect(center, axis, R, r, ray_, t_min, t_max, t)
 *        the nearest t in the open interval (t_min, t_max) where the ray
 *        meets the surface; a ray that only touches it (a tangent, a double
 *        root) counts.  ray_.d need not be unit length.  On a hit writes *t
 *        and returns true; on a miss returns false and leaves *t alone.
 *        A ray starting inside the tube hits the tube's far side.
 *   torus_normal(center, axis, R, r, p)
 *        the outward unit normal at a point p of the surface: ∇f / |∇f|.
 *   torus_spans(s, p, r, out)
 *        the spans along r's whole line (any t) where the line is inside the
 *        solid: 0, 1 or 2 of them, sorted; out->count says how many.  Each
 *        end carries the outward normal there and prim = p's index in
 *        s->prims.  A line that only touches the surface gives no span; a
 *        line touching the inner equator from inside the tube gives one span
 *        across the touch.  Returns true when there is a span.  p must be a
 *        PRIM_TORUS of s.
 *
 * Precision: the roots come out to ~1e-15 (R + r) plus the rounding of t
 * itself (|t| ε), however far the torus is from the ray's origin: the
 * quartic is solved about the point of the line nearest the centre, in
 * units of R + r, by quartic_solve (quartic.h).  A touch (the ray tangent
 * to the surface) is found exactly where the rounding allows; for rays
 * within ~1e-15 (R + r) of tangency the quartic cannot tell touching from
 * just missing or just crossing, and either answer is within that distance.
 * Substituting o + t d directly, as textbooks do, loses the torus entirely
 * 1e4 away from the ray's origin (8000 sizes; torus_test.c).
 *   torus_bounds(s, index, lo, hi)
 *        widens [*lo, *hi] to hold the torus primitive `index` of s: the
 *        centre ± (R + r), whatever the axis
 */
#ifndef RT_TORUS_H
#define RT_TORUS_H

#include <stdbool.h>

#include "scene.h"
#include "solid.h"
#include "vec3.h"

bool torus_intersect(vec3 center, vec3 axis, double R, double r, ray ray_, double t_min, double t_max, double *t);
vec3 torus_normal(vec3 center, vec3 axis, double R, double r, vec3 p);
bool torus_spans(const scene *s, const primitive *p, ray r, span_list *out);

void torus_bounds(const scene *s, int index, vec3 *lo, vec3 *hi);

#endif
