/* cone.h · ray–cone and ray–cylinder intersection, NFF's `c` (stage 02)
 *
 * The surface is the wall of a truncated cone: the base disc (centre base,
 * radius base_r) and the apex disc (centre apex, radius apex_r) lie in
 * planes perpendicular to the axis from base to apex; the ends are open (no
 * caps).  Equal radii give a cylinder, apex_r = 0 a true cone.  Radii ≥ 0,
 * not both 0, base ≠ apex.
 *
 *   cone_intersect(base, base_r, apex, apex_r, r, t_min, t_max, t)
 *        the nearest t in the open interval (t_min, t_max) where the ray
 *        meets the wall between the two discs.  On a hit writes *t (ray
 *        parameter; r.d need not be unit length) and returns true; on a miss
 *        returns false and leaves *t alone.  A ray starting inside hits the
 *        far wall; both sides of the wall are hit.
 *   cone_normal(base, base_r, apex, apex_r, p)
 *        the outward unit normal at a point p of the wall (at the tip of a
 *        true cone, where it is undefined: the unit axis pointing out of the
 *        tip).
 */
#ifndef RT_CONE_H
#define RT_CONE_H

#include <stdbool.h>

#include "vec3.h"

bool cone_intersect(vec3 base, double base_r, vec3 apex, double apex_r, ray r, double t_min, double t_max,
                    double *t);
vec3 cone_normal(vec3 base, double base_r, vec3 apex, double apex_r, vec3 p);

#endif
