/* Stage 02 · Intersections: the cone and the cylinder
 *
 * Teaches:   in the cone's own frame the wall is a quadric, x² + y² = r(h)²;
 *            its quadratic gives the infinite cone, the axial coordinate
 *            trims it to the piece between base and apex
 * Slides:    "Computing Intersections", "Quadrics" (cones and cylinders are quadrics;
 *            their walls cut at base and apex are not in the lecture)
 * Builds on: nothing (common/vec3.h); the quadratic as in 01's sphere.c
 * New:       cone_intersect(), cone_normal()
 */
#include "cone.h"

#include <math.h>

bool cone_intersect(vec3 base, double base_r, vec3 apex, double apex_r, ray r, double t_min, double t_max,
                    double *t)
{
    /* The cone's frame: the axis e runs from base to apex; a point p has the
     * axial coordinate h = (p − base)·e / |e|² (0 at the base disc, 1 at the
     * apex disc) and the radial part (p − base) − h e, perpendicular to the
     * axis: its squared length is x² + y² in a frame whose z is the axis.
     * Along the ray, with q = o − base, h(t) = qh + t dh. */
    vec3 e = v3_sub(apex, base);
    double ee = v3_dot(e, e);
    if (!(ee > 0))
        return false; /* no axis, no cone */
    vec3 q = v3_sub(r.o, base);
    double qh = v3_dot(q, e) / ee, dh = v3_dot(r.d, e) / ee;
    double roots[2];

    /* The wall: |radial part|² = r(h)², the radius r(h) = base_r +
     * (apex_r − base_r) h changing linearly along the axis.  Along the ray
     * the radial part is q⊥ + t d⊥ (q⊥ = q − qh e, d⊥ = d − dh e) and the
     * radius R0 + t Rd, so the wall is where a t² + 2 b t + c = 0 with
     *   a = d⊥·d⊥ − Rd²,  b = q⊥·d⊥ − R0 Rd,  c = q⊥·q⊥ − R0².
     * For a cone a may be negative (a ray steeper than the wall crosses both
     * nappes of the double cone) or 0 (a ray parallel to the wall: one root). */
    /* BEGIN SOLUTION 2.7: the quadratic of the infinite cone in the cone's frame */
    vec3 q_perp = v3_sub(q, v3_scale(e, qh));
    vec3 d_perp = v3_sub(r.d, v3_scale(e, dh));
    double slope = apex_r - base_r;
    double R0 = base_r + slope * qh, Rd = slope * dh;
    double a = v3_dot(d_perp, d_perp) - Rd * Rd;
    double b = v3_dot(q_perp, d_perp) - R0 * Rd;
    double c = v3_dot(q_perp, q_perp) - R0 * R0;
    if (a == 0) {
        if (b == 0)
            return false; /* along the axis of a cylinder, or along the wall itself */
        roots[0] = roots[1] = -c / (2 * b);
    } else {
        double disc = b * b - a * c;
        if (disc < 0)
            return false; /* the line misses the infinite cone */
        double root = sqrt(disc);
        double t0 = (-b - root) / a, t1 = (-b + root) / a;
        roots[0] = t0 < t1 ? t0 : t1;
        roots[1] = t0 < t1 ? t1 : t0;
    }
    /* END SOLUTION, stub: return false; */

    /* The nearer root in (t_min, t_max) whose point lies between the discs;
     * a ray that starts inside, or passes the open end, hits the far wall.
     * 0 ≤ h ≤ 1 also rejects the other nappe, which lies beyond the tip. */
    /* BEGIN SOLUTION 2.8: keep roots between base and apex, nearer first */
    for (int i = 0; i < 2; i++) {
        double h = qh + roots[i] * dh;
        if (roots[i] > t_min && roots[i] < t_max && h >= 0 && h <= 1) {
            *t = roots[i];
            return true;
        }
    }
    return false;
    /* END SOLUTION, stub: if (!(roots[0] > t_min && roots[0] < t_max)) return false; *t = roots[0]; return true; */
}

vec3 cone_normal(vec3 base, double base_r, vec3 apex, double apex_r, vec3 p)
{
    /* The gradient of |radial part|² − r(h)²: the unit radial direction tilted
     * along the axis by the wall's slope, u + (base_r − apex_r)/L · e/L (a
     * cylinder's normal is purely radial; a cone narrowing toward the apex
     * leans toward it). */
    vec3 e = v3_sub(apex, base);
    double ee = v3_dot(e, e);
    vec3 bp = v3_sub(p, base);
    vec3 radial = v3_sub(bp, v3_scale(e, v3_dot(bp, e) / ee));
    double radial_len = v3_length(radial);
    if (!(radial_len > 0)) /* the tip of a true cone: the axis, pointing out of the tip */
        return v3_scale(e, (base_r > apex_r ? 1.0 : -1.0) / sqrt(ee));
    /* BEGIN SOLUTION 2.9: the outward normal of the wall */
    vec3 n = v3_add(v3_scale(radial, 1.0 / radial_len), v3_scale(e, (base_r - apex_r) / ee));
    return v3_normalize(n);
    /* END SOLUTION, stub: return v3(0, 0, 0); */
}
