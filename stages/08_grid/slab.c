/* Stage 08 · Bounding volumes: the slab test
 *
 * Teaches:   look inside a box only if the ray meets it; a box is three
 *            slabs, and the ray is inside the box from the latest of its
 *            three entries to the earliest of its three exits
 * Slides:    "Bounding Volumes" (axis-aligned boxes, slabs)
 * Builds on: common/accel.h (the aabb type)
 * New:       slab_clip()
 *
 * Kay & Kajiya, "Ray tracing complex scenes", SIGGRAPH '86, 269-278: the
 * slabs; Williams, Barrus, Morley, Shirley, "An efficient and robust
 * ray-box intersection algorithm", JGT 10(1), 2005: the inverse direction
 * computed once per ray, and its infinities for rays parallel to a slab.
 */
#include "slab.h"

#include <math.h>

bool slab_clip(aabb b, vec3 o, vec3 inv_d, double *t0, double *t1)
{
    const double lo[3] = {b.lo.x, b.lo.y, b.lo.z}, hi[3] = {b.hi.x, b.hi.y, b.hi.z};
    const double oc[3] = {o.x, o.y, o.z}, inv[3] = {inv_d.x, inv_d.y, inv_d.z};
    /* BEGIN SOLUTION 8.6: enter each slab at its nearer plane; keep the latest entry and the earliest exit */
    double t_enter = *t0, t_exit = *t1;
    for (int k = 0; k < 3; k++) {
        if (isinf(inv[k])) {
            /* Parallel to this slab: inside it everywhere or nowhere.  The
             * formula below would give (lo − o) · inf = NaN for an origin
             * on a plane, which the box's closed faces count as inside. */
            if (oc[k] < lo[k] || oc[k] > hi[k])
                return false;
            continue;
        }
        /* Where the ray crosses the slab's two planes; for d_k < 0 the
         * plane hi is crossed first. */
        double t_near = (lo[k] - oc[k]) * inv[k], t_far = (hi[k] - oc[k]) * inv[k];
        if (t_near > t_far) {
            double swap = t_near;
            t_near = t_far;
            t_far = swap;
        }
        t_enter = t_near > t_enter ? t_near : t_enter;
        t_exit = t_far < t_exit ? t_far : t_exit;
        if (t_enter > t_exit)
            return false; /* left one slab before entering another */
    }
    *t0 = t_enter;
    *t1 = t_exit;
    return true;
    /* END SOLUTION, stub: return !(*t0 > *t1); */
}
