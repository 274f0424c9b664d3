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
    /* BEGIN SOLUTION 5.2: the reflected direction */
    return v3_sub(d, v3_scale(n, 2 * v3_dot(d, n)));
    /* END SOLUTION, stub: return v3_neg(d); */
}

bool optics_refract(vec3 d, vec3 n, double eta, vec3 *t)
{
    /* BEGIN SOLUTION 5.3: Snell's law, and total internal reflection when sin θt > 1 */
    double cos_i = -v3_dot(d, n);
    double sin2_t = eta * eta * (1 - cos_i * cos_i);
    if (sin2_t > 1)
        return false; /* total internal reflection */
    double cos_t = sqrt(1 - sin2_t);
    *t = v3_add(v3_scale(d, eta), v3_scale(n, eta * cos_i - cos_t));
    return true;
    /* END SOLUTION, stub: *t = d; return true; */
}
