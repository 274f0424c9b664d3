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
    /* TODO 8.6: enter each slab at its nearer plane; keep the latest entry and the earliest exit */
    return !(*t0 > *t1);
}
