/* Stage 05 · Recursive ray tracing: reflection and refraction directions
 *
 * Teaches:   the mirror direction, and Snell's law n1 sin θi = n2 sin θt
 * Slides:    "Reflection and Transmission", "Ray-Tracing & Transparent Surfaces"
 *            (Snell's law in vector form and total internal reflection are
 *            not in the lecture)
 * Builds on: nothing (common/vec3.h)
 * New:       optics_reflect(), optics_refract()
 */
#include "optics.h"

#include <math.h>

vec3 optics_reflect(vec3 d, vec3 n)
{
    /* TODO 5.2: the reflected direction */
    return v3_neg(d);
}

bool optics_refract(vec3 d, vec3 n, double eta, vec3 *t)
{
    /* TODO 5.3: Snell's law, and total internal reflection when sin θt > 1 */
    *t = d; return true;
}
