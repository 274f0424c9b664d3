/* plane.h · ray–plane intersection (stage 02)
 *
 *   plane_intersect(n, c, r, t_min, t_max, t)
 *        the plane is every point p with p·n + c = 0; n need not be unit
 *        length (c is then in the same scale), nor need r.d.  Solves
 *        (o + t d)·n + c = 0 for t.  On a hit, t in the open interval
 *        (t_min, t_max) in units of the ray parameter, writes *t and returns
 *        true.  A ray parallel to the plane (n·d == 0, also a ray lying in
 *        it) misses; on a miss returns false and leaves *t alone.  Both
 *        sides of the plane are hit.
 */
#ifndef RT_PLANE_H
#define RT_PLANE_H

#include <stdbool.h>

#include "vec3.h"

bool plane_intersect(vec3 n, double c, ray r, double t_min, double t_max, double *t);

#endif
