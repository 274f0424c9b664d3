/* Known answers for slab.c: rays through, beside and inside the box
 * [1, 3] x [-1, 1] x [-1, 1], going up and down the axes, parallel to a
 * slab inside it, outside it and exactly on one of its planes (where the
 * formula would give 0 · inf = NaN).  Every t below is exact in binary, so
 * the comparisons are exact too. */
#include <criterion/criterion.h>
#include <math.h>

#include "08_grid/slab.h"

static const aabb BOX = {{1, -1, -1}, {3, 1, 1}};

static vec3 inverse(vec3 d)
{
    return v3(1 / d.x, 1 / d.y, 1 / d.z); /* ±inf for a zero component, as slab.h asks */
}

/* The stretch of o + t d inside BOX within [t0, t1], or false. */
static bool clip(vec3 o, vec3 d, double *t0, double *t1)
{
    return slab_clip(BOX, o, inverse(d), t0, t1);
}

#define ASSERT_STRETCH(o, d, from, to, enter, leave)                                                              \
    do {                                                                                                           \
        double t0_ = (from), t1_ = (to);                                                                           \
        cr_assert(clip(o, d, &t0_, &t1_), "the ray misses the box");                                              \
        cr_assert(t0_ == (enter) && t1_ == (leave), "[%.17g, %.17g], expected [%.17g, %.17g]", t0_, t1_,          \
                  (double)(enter), (double)(leave));                                                               \
    } while (0)

#define ASSERT_MISS(o, d, from, to)                                                                               \
    do {                                                                                                           \
        double t0_ = (from), t1_ = (to);                                                                           \
        cr_assert_not(clip(o, d, &t0_, &t1_), "the ray meets the box in [%.17g, %.17g]", t0_, t1_);               \
        cr_assert(t0_ == (from) && t1_ == (to), "a miss changed the interval to [%g, %g]", t0_, t1_);             \
    } while (0)

Test(slab, ray_through_the_box_enters_and_leaves_at_its_planes)
{
    /* along +x from the origin: in at x = 1, out at x = 3 */
    ASSERT_STRETCH(v3(0, 0, 0), v3(1, 0, 0), 0, INFINITY, 1, 3);
    /* a direction twice as long: every t halves */
    ASSERT_STRETCH(v3(0, 0, 0), v3(2, 0, 0), 0, INFINITY, 0.5, 1.5);
    /* tilted: in through x = 1 (t = 1), out through y = 1 (t = 2) before x = 3 */
    ASSERT_STRETCH(v3(0, 0, 0), v3(1, 0.5, 0.25), 0, INFINITY, 1, 2);
    /* in through z = -1 (t = 2), x having been entered at t = 1 */
    ASSERT_STRETCH(v3(0, 0, -3), v3(1, 0, 1), 0, INFINITY, 2, 3);
}

Test(slab, the_stretch_is_clipped_to_the_interval_given)
{
    ASSERT_STRETCH(v3(0, 0, 0), v3(1, 0, 0), 2, 2.5, 2, 2.5);
    ASSERT_STRETCH(v3(0, 0, 0), v3(1, 0, 0), 1.5, INFINITY, 1.5, 3);
    ASSERT_STRETCH(v3(0, 0, 0), v3(1, 0, 0), 0, 2, 1, 2);
    /* ending exactly where the box begins: the face is part of the box */
    ASSERT_STRETCH(v3(0, 0, 0), v3(1, 0, 0), 0, 1, 1, 1);
}

Test(slab, rays_that_miss_leave_the_interval_alone)
{
    /* the box lies wholly beyond t1, or wholly before t0 */
    ASSERT_MISS(v3(0, 0, 0), v3(1, 0, 0), 0, 0.5);
    ASSERT_MISS(v3(0, 0, 0), v3(1, 0, 0), 3.5, INFINITY);
    /* pointing away from it */
    ASSERT_MISS(v3(0, 0, 0), v3(-1, 0, 0), 0, INFINITY);
    /* passing beside a corner: inside the x slab for t in [1, 3], the y slab
     * for t in [7.5, 17.5] */
    ASSERT_MISS(v3(0, 2.5, 0), v3(1, -0.2, 0), 0, INFINITY);
    /* above the box, tilted down through the x slab before reaching y = 1 */
    ASSERT_MISS(v3(0, 3, 0), v3(1, -0.5, 0), 0, INFINITY);
}

Test(slab, negative_directions_enter_at_the_high_plane)
{
    /* from x = 5 along -x: in at x = 3 (t = 2), out at x = 1 (t = 4) */
    ASSERT_STRETCH(v3(5, 0, 0), v3(-1, 0, 0), 0, INFINITY, 2, 4);
    /* down x and y together: in at (3, 1) at t = 2, out at (1, -1) at t = 4 */
    ASSERT_STRETCH(v3(5, 3, 0), v3(-1, -1, 0), 0, INFINITY, 2, 4);
    /* every sign at once: x in [1, 2], y in [-1, 3], z in [-4, 4] */
    ASSERT_STRETCH(v3(5, 0.5, 0), v3(-2, -0.5, 0.25), 0, INFINITY, 1, 2);
    /* and missing it going down: the box lies behind */
    ASSERT_MISS(v3(0, 0, 0), v3(-1, -1, 0), 0, INFINITY);
}

Test(slab, an_origin_inside_the_box_keeps_the_start_of_the_interval)
{
    ASSERT_STRETCH(v3(2, 0, 0), v3(1, 0, 0), 0, INFINITY, 0, 1);
    ASSERT_STRETCH(v3(2, 0, 0), v3(-1, 0, 0), 0, INFINITY, 0, 1);
    /* with an open start the entry behind the origin is reported */
    ASSERT_STRETCH(v3(2, 0, 0), v3(1, 0, 0), -INFINITY, INFINITY, -1, 1);
    ASSERT_STRETCH(v3(2, 0.5, 0), v3(-1, 0.25, 0), -INFINITY, INFINITY, -1, 1);
}

Test(slab, rays_parallel_to_a_slab_are_inside_it_everywhere_or_nowhere)
{
    /* d.y = d.z = 0: inverse (1, inf, inf), inside the y and z slabs */
    ASSERT_STRETCH(v3(0, 0.5, -0.5), v3(1, 0, 0), 0, INFINITY, 1, 3);
    /* d.y = -0: inverse -inf, the same answer */
    ASSERT_STRETCH(v3(0, 0.5, -0.5), v3(1, -0.0, 0), 0, INFINITY, 1, 3);
    /* outside the y slab, above and below, and parallel to it: never inside */
    ASSERT_MISS(v3(0, 1.5, 0), v3(1, 0, 0), 0, INFINITY);
    ASSERT_MISS(v3(0, -1.5, 0), v3(1, -0.0, 0), 0, INFINITY);
    /* along z only, from below: x and y are both parallel slabs */
    ASSERT_STRETCH(v3(2, 0, -5), v3(0, 0, 1), 0, INFINITY, 4, 6);
    ASSERT_MISS(v3(0.5, 0, -5), v3(-0.0, 0, 1), 0, INFINITY);
}

Test(slab, an_origin_on_a_slab_plane_lies_in_the_closed_box)
{
    /* In the face y = 1, parallel to it: (1 - 1) · inf would be 0 · inf =
     * NaN; the faces belong to the box, so the ray is inside the y slab. */
    ASSERT_STRETCH(v3(0, 1, 0), v3(1, 0, 0), 0, INFINITY, 1, 3);
    ASSERT_STRETCH(v3(0, 1, 0), v3(1, -0.0, 0), 0, INFINITY, 1, 3);
    ASSERT_STRETCH(v3(0, -1, 0.5), v3(1, -0.0, 0), 0, INFINITY, 1, 3);
    /* along an edge: on two planes at once */
    ASSERT_STRETCH(v3(5, 1, -1), v3(-1, 0, -0.0), 0, INFINITY, 2, 4);
    /* a hair outside the face: no longer inside */
    ASSERT_MISS(v3(0, 1 + 0x1p-52, 0), v3(1, 0, 0), 0, INFINITY);
    ASSERT_MISS(v3(0, -1 - 0x1p-52, 0), v3(1, -0.0, 0), 0, INFINITY);
    /* on the plane x = 1 but crossing it: entered right there, at t = 0 */
    ASSERT_STRETCH(v3(1, 0, 0), v3(1, 0, 0), -INFINITY, INFINITY, 0, 2);
    ASSERT_STRETCH(v3(1, 0, 0), v3(-1, 0, 0), -INFINITY, INFINITY, -2, 0);
}

Test(slab, the_entry_never_follows_the_exit)
{
    /* touching the edge x = 1, y = 1 from below left: one point, t = 1 */
    ASSERT_STRETCH(v3(0, 0, 0), v3(1, 1, 0), 0, INFINITY, 1, 1);
    /* random rays through the box's centre: always entered before left,
     * inside it halfway between */
    for (int k = 0; k < 1000; k++) {
        double a = 0.001 * k, b = 0.0037 * k;
        vec3 d = v3(cos(a) * cos(b), sin(a) * cos(b), sin(b));
        vec3 o = v3_sub(v3(2, 0, 0), v3_scale(d, 10));
        double t0 = 0, t1 = INFINITY;
        cr_assert(clip(o, d, &t0, &t1), "ray %d misses", k);
        cr_assert(t0 <= 10 && 10 <= t1 && t0 < t1, "ray %d: [%.17g, %.17g]", k, t0, t1);
        vec3 mid = v3_add(o, v3_scale(d, 0.5 * (t0 + t1)));
        cr_assert(mid.x >= 1 && mid.x <= 3 && fabs(mid.y) <= 1 && fabs(mid.z) <= 1, "ray %d", k);
    }
}
