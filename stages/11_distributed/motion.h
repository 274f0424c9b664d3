/* motion.h · moving primitives: motion blur (stage 11)
 *
 * The slide "Motion Blurring": a camera's shutter stays open for a while, and
 * what moves meanwhile is smeared along its path.  Distributed ray tracing
 * gives every sample of a pixel its own moment in the shutter (Cook, Porter
 * & Carpenter 1984), and every ray of that sample (eye, shadow, reflected,
 * transmitted) carries it (ray.time); a moving primitive is tested where it
 * is at that moment.
 *
 * A primitive given `move dx dy dz` in the scene (primitive.motion) stands
 * at its file position + time × motion at time `time` in [0, 1).  Moving it
 * by an offset is the same as leaving it where the file put it and moving
 * the ray the other way: every kind of surface moves without a line of its
 * own intersection code changing.
 *
 *   motion_offset(p, time)      time × p->motion: where p is, relative to
 *                               its file position, at `time` (every moving
 *                               thing asks it: the items below, stage 11's
 *                               moving lights)
 *   motion_is_moving(p)         p->motion is not zero
 *   motion_bounds(motion, b)    widens the box b of a primitive at time 0 to
 *                               the box it sweeps over the shutter [0, 1]:
 *                               b and b + motion (a box moving in a straight
 *                               line stays inside the box of its two ends)
 *   motion_items_make(inner, out), motion_items_free(m)
 *        the acceleration items of stage 07 (surfaces_items_make) with the
 *        moving primitives moved: their boxes swept (motion_bounds), their
 *        test and description made at the ray's time, and their triangles
 *        taken off the structures' triangle fast path (accel.h), whose
 *        corners are the file's.  Still primitives keep everything, so a
 *        scene without `move` renders bit for bit as stage 10 renders it.
 *        out->items.ctx points at *out: do not move it.  0, or -1 when out
 *        of memory.
 */
#ifndef RT_MOTION_H
#define RT_MOTION_H

#include <stdbool.h>

#include "07_surfaces/surfaces.h"
#include "accel.h"
#include "scene.h"

vec3 motion_offset(const primitive *p, double time);
static inline bool motion_is_moving(const primitive *p)
{
    return p->motion.x != 0 || p->motion.y != 0 || p->motion.z != 0;
}

aabb motion_bounds(vec3 motion, aabb b);

typedef struct {
    accel_items items;
    const surfaces_items *inner;
    aabb *box;
    const vec3 **corners;
    int moving; /* how many items move */
} motion_items;

int motion_items_make(const surfaces_items *inner, motion_items *out);
void motion_items_free(motion_items *m);

#endif
