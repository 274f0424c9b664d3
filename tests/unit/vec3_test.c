/* vec3_test.c · vector maths with known answers */
#include <criterion/criterion.h>

#include "vec3.h"

static void assert_vec(vec3 a, double x, double y, double z, double eps)
{
    cr_assert_float_eq(a.x, x, eps, "x: %.17g vs %.17g", a.x, x);
    cr_assert_float_eq(a.y, y, eps, "y: %.17g vs %.17g", a.y, y);
    cr_assert_float_eq(a.z, z, eps, "z: %.17g vs %.17g", a.z, z);
}

Test(vec3, arithmetic)
{
    vec3 a = v3(1, 2, 3), b = v3(-4, 5, 0.5);
    assert_vec(v3_add(a, b), -3, 7, 3.5, 0);
    assert_vec(v3_sub(a, b), 5, -3, 2.5, 0);
    assert_vec(v3_mul(a, b), -4, 10, 1.5, 0);
    assert_vec(v3_scale(a, -2), -2, -4, -6, 0);
    assert_vec(v3_neg(b), 4, -5, -0.5, 0);
}

Test(vec3, dot_and_cross)
{
    vec3 a = v3(1, 2, 3), b = v3(-4, 5, 0.5);
    cr_assert_float_eq(v3_dot(a, b), -4 + 10 + 1.5, 0);
    /* (2*0.5 - 3*5, 3*(-4) - 1*0.5, 1*5 - 2*(-4)) */
    assert_vec(v3_cross(a, b), -14, -12.5, 13, 0);
    /* the cross product is perpendicular to both and right-handed */
    cr_assert_float_eq(v3_dot(v3_cross(a, b), a), 0, 1e-12);
    cr_assert_float_eq(v3_dot(v3_cross(a, b), b), 0, 1e-12);
    assert_vec(v3_cross(v3(1, 0, 0), v3(0, 1, 0)), 0, 0, 1, 0);
}

Test(vec3, length_and_normalize)
{
    cr_assert_float_eq(v3_length(v3(3, 4, 12)), 13, 0);
    cr_assert_float_eq(v3_length2(v3(3, 4, 12)), 169, 0);
    assert_vec(v3_normalize(v3(3, 4, 12)), 3.0 / 13, 4.0 / 13, 12.0 / 13, 1e-15);
}

Test(vec3, min_max_axis)
{
    vec3 a = v3(1, -7, 3), b = v3(0, 2, 3);
    assert_vec(v3_min(a, b), 0, -7, 3, 0);
    assert_vec(v3_max(a, b), 1, 2, 3, 0);
    cr_assert_eq(v3_axis(a, 0), 1);
    cr_assert_eq(v3_axis(a, 1), -7);
    cr_assert_eq(v3_axis(a, 2), 3);
    cr_assert_eq(v3_max_axis(a), 1, "largest |component| is -7");
    cr_assert_eq(v3_max_axis(v3(0.1, 0.2, -0.3)), 2);
    cr_assert_eq(v3_max_axis(v3(-5, 0.2, 0.3)), 0);
}

Test(vec3, finite_and_ray_at)
{
    cr_assert(v3_is_finite(v3(1, 2, 3)));
    cr_assert(!v3_is_finite(v3(1, NAN, 3)));
    cr_assert(!v3_is_finite(v3(INFINITY, 2, 3)));
    ray r = {v3(1, 1, 1), v3(0, 0, -1), 0};
    assert_vec(ray_at(r, 2.5), 1, 1, -1.5, 0);
}
