/* quadric.h · a ray through a general quadric solid clipped to a box (stage 07)
 *
 * The surface is f(p) = 0 with the ten coefficients of scene.h,
 *     f(x, y, z) = a x² + b y² + c z² + d xy + e xz + f yz + g x + h y + i z + j
 * (coef[0 .. 9] = a .. j), and the solid is where f < 0: the inside of an
 * ellipsoid x²/rx² + y²/ry² + z²/rz² − 1, of a cylinder x² + y² − r², of
 * the double cone x² + y² − z², of the paraboloid x² + y² − z, of the
 * hyperboloids x² + y² − z² ∓ 1.  Most quadrics are unbounded; the solid
 * is clipped to the axis-aligned box lo..hi, so its spans are finite.
 *
 *   quadric_line_spans(coef, r, prim, out)
 *        the spans of the whole line o + t d (t of any sign; r.d need not
 *        be unit length) where f < 0, unclipped: none, one or two, possibly
 *        from −∞ or to +∞ (a hyperboloid of one sheet seen across its axis,
 *        or along it).  Ends at finite t carry the outward unit normal ∇f/|∇f|
 *        (it points toward f > 0); ends at ±∞ a zero normal.  A line that
 *        only touches the surface (a double root) adds no boundary there.
 *        Returns true when *out has a span; every end has `prim`.
 *   quadric_spans(coef, lo, hi, r, prim, out)
 *        the same spans intersected with the box lo..hi (csg.c's
 *        intersection of the unbounded quadric with the box polyhedron), so
 *        all ends are finite; where the box cuts the solid the end's normal
 *        is the box face's.  Returns true when *out has a span.
 *   quadric_value(coef, p)     f(p)
 *   quadric_normal(coef, p)    ∇f(p) / |∇f(p)|, the outward unit normal at
 *                              a point p of the surface (the zero vector
 *                              where ∇f = 0: a cone's apex)
 *   quadric_bounds(s, index, lo, hi)
 *        widens [*lo, *hi] to hold the quadric primitive `index` of s: the
 *        box that clips it (the surface may fill less of it)
 */
#ifndef RT_QUADRIC_H
#define RT_QUADRIC_H

#include <stdbool.h>

#include "07_surfaces/solid.h"
#include "scene.h"
#include "vec3.h"

bool quadric_line_spans(const double coef[10], ray r, int prim, span_list *out);
bool quadric_spans(const double coef[10], vec3 lo, vec3 hi, ray r, int prim, span_list *out);
double quadric_value(const double coef[10], vec3 p);
vec3 quadric_normal(const double coef[10], vec3 p);

void quadric_bounds(const scene *s, int index, vec3 *lo, vec3 *hi);

#endif
