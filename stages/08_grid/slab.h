/* slab.h · the slab test: where a ray is inside an axis-aligned box (stage 08)
 *
 * The lecture's "Bounding Volumes": compute a ray's intersection with what a
 * box holds only if the ray hits the box.  An axis-aligned box is the
 * intersection of three slabs, each the space between two parallel planes
 * x = lo.x and x = hi.x (and the same for y and z).  Along the ray
 * o + t d the slab of axis k is entered and left at
 *        t = (lo_k − o_k) / d_k  and  t = (hi_k − o_k) / d_k
 * (which is which depends on the sign of d_k); the ray is inside the box
 * from the latest entry to the earliest exit, and misses it when that
 * interval is empty (Kay & Kajiya, "Ray tracing complex scenes", SIGGRAPH
 * '86).  Every acceleration structure of stages 08 to 10 asks this: the
 * grid for where the ray enters and leaves it, the BVH for which child
 * boxes to open, the kd-tree and the octree for their root.
 *
 *   slab_clip(b, o, inv_d, t0, t1)
 *        the stretch of the ray o + t d inside the box b (closed: its faces
 *        belong to it), clipped to [*t0, *t1].  inv_d is the inverse
 *        direction (1 / d.x, 1 / d.y, 1 / d.z), computed once per ray; a
 *        component of d that is 0 (or −0) gives ±inf there: the ray runs
 *        parallel to that slab, and is inside it everywhere (o between
 *        its planes, on them included) or nowhere.  Returns true and writes
 *        the stretch to *t0, *t1 when it is not empty; returns false and
 *        leaves both alone when the ray misses the box in [*t0, *t1].
 *        b must not be empty (lo <= hi on every axis).
 */
#ifndef RT_SLAB_H
#define RT_SLAB_H

#include <stdbool.h>

#include "accel.h"
#include "vec3.h"

bool slab_clip(aabb b, vec3 o, vec3 inv_d, double *t0, double *t1);

#endif
