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
    /* BEGIN SOLUTION 1.1: the sphere quadratic */
    vec3 oc = v3_sub(r.o, center);
    double a = v3_dot(r.d, r.d);
    double b = v3_dot(r.d, oc);
    double c = v3_dot(oc, oc) - radius * radius;
    double disc = b * b - a * c;
    if (disc < 0)
        return false; /* the line misses the sphere */
    double root = sqrt(disc);

    /* Take the nearer root if it lies in (t_min, t_max), else the farther
     * one: a ray that starts inside the sphere leaves through its far side. */
    double t_near = (-b - root) / a;
    double t_far = (-b + root) / a;
    if (t_near > t_min && t_near < t_max) {
        *t = t_near;
        return true;
    }
    if (t_far > t_min && t_far < t_max) {
        *t = t_far;
        return true;
    }
    return false;
    /* END SOLUTION, stub: return false; */
}

vec3 sphere_normal(vec3 center, double radius, vec3 p)
{
    /* Dividing by the radius instead of normalising keeps the normal exact
     * for points on the surface and costs no square root. */
    return v3_scale(v3_sub(p, center), 1.0 / radius);
}
