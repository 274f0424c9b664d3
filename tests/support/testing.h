/* testing.h · small helpers shared by the Criterion tests beside the lessons
 *
 * Included only by *_test.c files (after <criterion/criterion.h>); the
 * exercise generator copies the tests, and with them this header's use.
 *
 *   assert_vec3_eq(actual, expected)   every component within EPS, which the
 *                                      test file defines (e.g. 1e-12)
 *   make_ray(o, d)                     a ray from o along d (d as given)
 *   assert_box_eq(lo, hi, want_lo, want_hi)
 *                                      the box lo .. hi is exactly the one
 *                                      expected (a bounds function's
 *                                      corners are sums, exact here)
 */
#ifndef RT_TESTING_H
#define RT_TESTING_H

#include <math.h>

#include "vec3.h"

#define assert_vec3_eq(actual, expected)                                                                   \
    do {                                                                                                   \
        vec3 a_ = (actual), e_ = (expected);                                                               \
        cr_assert(fabs(a_.x - e_.x) <= EPS && fabs(a_.y - e_.y) <= EPS && fabs(a_.z - e_.z) <= EPS,        \
                  "%s: got (%.17g, %.17g, %.17g), expected (%.17g, %.17g, %.17g)", #actual, a_.x, a_.y,   \
                  a_.z, e_.x, e_.y, e_.z);                                                                 \
    } while (0)

static inline ray make_ray(vec3 o, vec3 d)
{
    ray r = {o, d, 0};
    return r;
}

static inline void assert_box_eq(vec3 lo, vec3 hi, vec3 want_lo, vec3 want_hi)
{
    cr_assert(lo.x == want_lo.x && lo.y == want_lo.y && lo.z == want_lo.z && hi.x == want_hi.x &&
                  hi.y == want_hi.y && hi.z == want_hi.z,
              "box (%g %g %g) .. (%g %g %g), expected (%g %g %g) .. (%g %g %g)", lo.x, lo.y, lo.z, hi.x, hi.y,
              hi.z, want_lo.x, want_lo.y, want_lo.z, want_hi.x, want_hi.y, want_hi.z);
}

#endif
