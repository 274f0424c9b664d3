/* Stage 01 · Ray casting: the sphere
 *
 * Teaches:   a ray meets a sphere where a quadratic in t has a root
 * Slides:    "Ray Casting a Sphere", "Sphere" (the quadratic as printed there is wrong: see the README)
 * Builds on: nothing (common/vec3.h)
 * New:       sphere_intersect(), sphere_normal()
 */
#include "sphere.h"

bool sphere_intersect(vec3 center, double radius, ray r, double t_min, double t_max, double *t)
{
    /* Substitute p = o + t d into |p − c|² = R²:
     * (d·d) t² + 2 d·(o − c) t + |o − c|² − R² = 0.
     * With b = d·(o − c) (half the linear coefficient) the roots are
     * t = (−b ± √(b² − a c')) / a. */
    /* TODO 1.1: the sphere quadratic */
    return false;
}

vec3 sphere_normal(vec3 center, double radius, vec3 p)
{
    /* Dividing by the radius instead of normalising keeps the normal exact
     * for points on the surface and costs no square root. */
    return v3_scale(v3_sub(p, center), 1.0 / radius);
}
