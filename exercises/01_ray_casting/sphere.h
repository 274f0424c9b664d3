/* sphere.h · ray–sphere intersection by the quadratic (stage 01)
 *
 *   sphere_intersect(center, radius, r, t_min, t_max, t)
 *        solves |o + t d − center|² = radius² for the nearest root t in the
 *        open interval (t_min, t_max); d need not be unit length.  On a hit
 *        writes *t and returns true; on a miss returns false and leaves *t.
 *        A ray starting inside the sphere hits its far side.
 *   sphere_normal(center, radius, p)   the outward unit normal at p
 */
#ifndef RT_SPHERE_H
#define RT_SPHERE_H

#include <stdbool.h>

#include "vec3.h"

bool sphere_intersect(vec3 center, double radius, ray r, double t_min, double t_max, double *t);
vec3 sphere_normal(vec3 center, double radius, vec3 p);

#endif
