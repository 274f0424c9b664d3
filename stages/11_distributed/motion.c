/* Stage 11 · Moving primitives
 *
 * Teaches:   motion blur: a primitive moving by an offset is hit where a
 *            still one is hit by the ray moved back by that offset; each
 *            sample's time picks the offset
 * Slides:    "Motion Blurring", "Other Visual Effects"
 * Sources:   Cook, Porter & Carpenter, Distributed Ray Tracing, 1984
 * Builds on: 07_surfaces (surfaces_items_make: the items of every kind),
 *            common/accel.h (items, boxes, the triangle fast path)
 * New:       motion_bounds(), motion_items_make()
 */
#include "motion.h"

#include <stdlib.h>

vec3 motion_offset(const primitive *p, double time)
{
    vec3 offset = v3(0, 0, 0);
    /* BEGIN SOLUTION 11.6: where the primitive is at `time`, relative to where the file put it */
    /* It moves in a straight line at constant speed: by all of `motion`
     * over the shutter [0, 1), so by time × motion at `time`. */
    offset = v3_scale(p->motion, time);
    /* END SOLUTION, stub: (void)p; (void)time; */
    return offset;
}

aabb motion_bounds(vec3 motion, aabb b)
{
    /* A box translated along a straight line is, at every moment, inside
     * the box holding both of its ends. */
    aabb end = {v3_add(b.lo, motion), v3_add(b.hi, motion)};
    return aabb_union(b, end);
}

static const primitive *prim_of(const motion_items *m, int item)
{
    return &m->inner->sf->s->prims[m->inner->prim[item]];
}

static bool moving_test(const void *ctx, int item, ray r, double t_min, double t_max, accel_hit *ah, stats *st)
{
    const motion_items *m = ctx;
    const accel_items *in = &m->inner->items;
    const primitive *p = prim_of(m, item);
    if (!motion_is_moving(p))
        return in->test(in->ctx, item, r, t_min, t_max, ah, st);
    /* Moving the ray by -offset keeps its direction and its t's, so the hit
     * found is at the same t; only the point moves back by +offset.  A hit
     * whose details wait for `describe` is moved there. */
    vec3 offset = motion_offset(p, r.time);
    ray still = r;
    still.o = v3_sub(r.o, offset);
    if (!in->test(in->ctx, item, still, t_min, t_max, ah, st))
        return false;
    if (!ah->pending)
        ah->h.p = v3_add(ah->h.p, offset);
    return true;
}

static void moving_describe(const void *ctx, ray r, accel_hit *ah)
{
    const motion_items *m = ctx;
    const accel_items *in = &m->inner->items;
    const primitive *p = prim_of(m, ah->item);
    if (!motion_is_moving(p)) {
        in->describe(in->ctx, r, ah); /* as stage 07 describes it, bit for bit */
        return;
    }
    vec3 offset = motion_offset(p, r.time);
    ray still = r;
    still.o = v3_sub(r.o, offset);
    in->describe(in->ctx, still, ah);
    ah->h.p = v3_add(ah->h.p, offset);
}

int motion_items_make(const surfaces_items *inner, motion_items *out)
{
    const accel_items *in = &inner->items;
    *out = (motion_items){.inner = inner};
    size_t n = (size_t)(in->n ? in->n : 1);
    out->box = malloc(sizeof *out->box * n);
    out->corners = malloc(sizeof *out->corners * n);
    if (!out->box || !out->corners) {
        motion_items_free(out);
        return -1;
    }
    aabb all = aabb_empty();
    for (int i = 0; i < in->n; i++) {
        const primitive *p = prim_of(out, i);
        bool moving = motion_is_moving(p);
        out->box[i] = moving ? motion_bounds(p->motion, in->box[i]) : in->box[i];
        out->corners[i] = moving || !in->tri.corners ? NULL : in->tri.corners[i];
        out->moving += moving;
        all = aabb_union(all, out->box[i]);
    }
    out->items = *in;
    out->items.box = out->box;
    out->items.bounds = all;
    out->items.ctx = out;
    out->items.test = moving_test;
    out->items.describe = in->describe ? moving_describe : NULL;
    out->items.tri.corners = in->tri.corners ? out->corners : NULL;
    return 0;
}

void motion_items_free(motion_items *m)
{
    free(m->box);
    free(m->corners);
    m->box = NULL;
    m->corners = NULL;
}
