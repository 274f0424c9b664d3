/* optics.h · the directions of reflected and refracted rays (stage 05)
 *
 *   optics_reflect(d, n)
 *        d mirrored about the unit normal n: r = d − 2 (d·n) n.  Works for n
 *        on either side of the surface; |r| = |d|.
 *   optics_refract(d, n, eta, t)
 *        Snell's law for the unit incident direction d and the unit normal n
 *        on the side d comes from (d·n < 0), with eta = n1 / n2 the ratio of
 *        the indices of refraction (from the side d comes from, to the other):
 *        t = eta d + (eta cos θi − cos θt) n,  cos θt = √(1 − eta² (1 − cos² θi)).
 *        Writes the unit direction *t and returns true; returns false and
 *        writes nothing at total internal reflection (sin θt would exceed 1).
 */
#ifndef RT_OPTICS_H
#define RT_OPTICS_H

#include <stdbool.h>

#include "vec3.h"

vec3 optics_reflect(vec3 d, vec3 n);
bool optics_refract(vec3 d, vec3 n, double eta, vec3 *t);

#endif
