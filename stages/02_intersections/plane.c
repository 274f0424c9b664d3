/* Stage 02 · Intersections: the plane
 *
 * Teaches:   a ray meets a plane where one linear equation in t holds
 * Slides:    "Computing Intersections", "Planes"
 * Builds on: nothing (common/vec3.h)
 * New:       plane_intersect()
 */
#include "plane.h"

bool plane_intersect(vec3 n, double c, ray r, double t_min, double t_max, double *t)
{
    /* Substitute p = o + t d into p·n + c = 0:  o·n + t (d·n) + c = 0,
     * so t = −(o·n + c) / (d·n).  When d·n = 0 the ray runs parallel to the
     * plane: it never meets it, or (o·n + c = 0 too) lies in it, and a
     * surface seen exactly edge-on covers no area, so both count as misses. */
    /* BEGIN SOLUTION 2.1: the ray parameter where o + t d lies in the plane */
    double denom = v3_dot(n, r.d);
    if (denom == 0)
        return false;
    double t_hit = -(v3_dot(n, r.o) + c) / denom;
    if (!(t_hit > t_min && t_hit < t_max))
        return false;
    *t = t_hit;
    return true;
    /* END SOLUTION, stub: return false; */
}
