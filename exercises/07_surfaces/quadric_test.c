/* Known answers for quadric.c: an ellipsoid, a paraboloid, hyperboloids of
 * one and two sheets, a cylinder and a double cone, each ray's roots and
 * normals worked out by hand, and the box that clips them. */
#include <criterion/criterion.h>
#include <math.h>

#include "07_surfaces/quadric.h"
#include "testing.h"

#define EPS 1e-12
#define PRIM 3 /* the primitive index the spans must carry */

/* coef = a b c d e f g h i j of a x² + b y² + c z² + d xy + e xz + f yz + g x + h y + i z + j */
static const double ellipsoid[10] = {0.25, 1, 0.0625, 0, 0, 0, 0, 0, 0, -1}; /* semi-axes 2, 1, 4 */
static const double paraboloid[10] = {1, 1, 0, 0, 0, 0, 0, 0, -1, 0};        /* z = x² + y², the bowl's inside */
static const double hyperboloid1[10] = {1, 1, -1, 0, 0, 0, 0, 0, 0, -1};     /* x² + y² − z² = 1, one sheet */
static const double hyperboloid2[10] = {1, 1, -1, 0, 0, 0, 0, 0, 0, 1};      /* z² − x² − y² = 1, two sheets */
static const double cylinder[10] = {1, 1, 0, 0, 0, 0, 0, 0, 0, -1};          /* x² + y² = 1 */
static const double cone[10] = {1, 1, -1, 0, 0, 0, 0, 0, 0, 0};              /* x² + y² = z², both nappes */

static const vec3 BIG_LO = {-5, -5, -5}, BIG_HI = {5, 5, 5}; /* a box that clips nothing of interest */

/* The clipped spans, asserting how many. */
static span_list clipped(const double coef[10], vec3 lo, vec3 hi, ray r, int expected_count)
{
    span_list l;
    bool any = quadric_spans(coef, lo, hi, r, PRIM, &l);
    cr_assert_eq(l.count, expected_count, "expected %d spans, got %d", expected_count, l.count);
    cr_assert_eq(any, expected_count > 0);
    cr_assert_not(l.overflow);
    for (int i = 0; i < l.count; i++)
        cr_assert(l.s[i].in.prim == PRIM && l.s[i].out.prim == PRIM);
    return l;
}

static void assert_span_t(span sp, double t_in, double t_out)
{
    cr_assert_float_eq(sp.in.t, t_in, EPS, "entry t = %.17g, expected %.17g", sp.in.t, t_in);
    cr_assert_float_eq(sp.out.t, t_out, EPS, "exit t = %.17g, expected %.17g", sp.out.t, t_out);
}

static bool is_minus_inf(double t) { return isinf(t) && t < 0; }
static bool is_plus_inf(double t) { return isinf(t) && t > 0; }

/* ---------------------------------------------------------------- the form */

Test(quadric, value_and_normal_of_the_matrix_form)
{
    /* The unit sphere moved to (1, 2, 3), radius 2: |p − c|² − 4 expands to
     * x² + y² + z² − 2x − 4y − 6z + 10. */
    const double sphere[10] = {1, 1, 1, 0, 0, 0, -2, -4, -6, 10};
    cr_assert_float_eq(quadric_value(sphere, v3(1, 2, 3)), -4.0, EPS);
    cr_assert_float_eq(quadric_value(sphere, v3(1, 2, 5)), 0.0, EPS);
    /* ∇f = 2 A p + b = 2 (p − c): outward at the surface. */
    assert_vec3_eq(quadric_normal(sphere, v3(2.2, 2, 4.6)), v3(0.6, 0, 0.8));
    /* The cone's apex has no gradient: no direction to report. */
    assert_vec3_eq(quadric_normal(cone, v3(0, 0, 0)), v3(0, 0, 0));
}

Test(quadric, cross_terms_are_halved_in_the_matrix)
{
    /* f = (x + y + z)² / 3 − 1 has every cross term (d = e = f = 2/3): the
     * slab between the planes x + y + z = ±√3.  Along the unit diagonal
     * from the origin, f = t² − 1: t = ±1 (with the cross terms not halved
     * in A, dᵀ A d would be 5/3 and t = ±√(3/5)). */
    const double slab[10] = {1.0 / 3, 1.0 / 3, 1.0 / 3, 2.0 / 3, 2.0 / 3, 2.0 / 3, 0, 0, 0, -1};
    double k = 1 / sqrt(3.0);
    span_list l = clipped(slab, BIG_LO, BIG_HI, make_ray(v3(0, 0, 0), v3(k, k, k)), 1);
    assert_span_t(l.s[0], -1, 1);
    assert_vec3_eq(l.s[0].in.n, v3(-k, -k, -k));
    assert_vec3_eq(l.s[0].out.n, v3(k, k, k));
}

Test(quadric, tilted_cylinders_one_cross_term_each)
{
    /* The cylinder of radius √2 about the line x = y (z = 0): (x − y)²/2 +
     * z² − 2 = x²/2 + y²/2 + z² − xy − 2.  From (2, −2, 0) along (−1, 1, 0),
     * x − y = 4 − 2t, so (4 − 2t)² = 4: t = 1 at (1, −1, 0) and t = 3 at
     * (−1, 1, 0), the normals (±1, ∓1, 0)/√2.  The same with the roles of
     * the axes exchanged tests the xz and yz terms. */
    const double xy[10] = {0.5, 0.5, 1, -1, 0, 0, 0, 0, 0, -2};
    const double xz[10] = {0.5, 1, 0.5, 0, -1, 0, 0, 0, 0, -2};
    const double yz[10] = {1, 0.5, 0.5, 0, 0, -1, 0, 0, 0, -2};
    const double *coef[3] = {xy, xz, yz};
    const vec3 o[3] = {v3(2, -2, 0), v3(2, 0, -2), v3(0, 2, -2)};
    double k = 1 / sqrt(2.0);
    for (int i = 0; i < 3; i++) {
        vec3 d = v3_scale(o[i], -0.5);
        span_list l = clipped(coef[i], BIG_LO, BIG_HI, make_ray(o[i], d), 1);
        assert_span_t(l.s[0], 1, 3);
        assert_vec3_eq(l.s[0].in.n, v3_scale(o[i], k / 2));
        assert_vec3_eq(l.s[0].out.n, v3_scale(o[i], -k / 2));
    }
}

Test(quadric, linear_terms_enter_halved)
{
    /* The sphere of centre (1, 2, 3), radius 2, written with linear terms.
     * Down the line x = 2.2, y = 2 from z = −5: the chord at distance 1.2
     * from the centre has half-length √(4 − 1.44) = 1.6, so t = 8 ∓ 1.6. */
    const double sphere[10] = {1, 1, 1, 0, 0, 0, -2, -4, -6, 10};
    span_list l = clipped(sphere, v3(-10, -10, -10), v3(10, 10, 10), make_ray(v3(2.2, 2, -5), v3(0, 0, 1)), 1);
    assert_span_t(l.s[0], 6.4, 9.6);
    assert_vec3_eq(l.s[0].in.n, v3(0.6, 0, -0.8));
    assert_vec3_eq(l.s[0].out.n, v3(0.6, 0, 0.8));
}

/* ---------------------------------------------------------------- ellipsoid */

Test(quadric, ellipsoid_along_an_axis)
{
    /* From (−5, 0, 0) along +x: (t − 5)²/4 = 1, t = 3 and 7. */
    span_list l = clipped(ellipsoid, BIG_LO, BIG_HI, make_ray(v3(-5, 0, 0), v3(1, 0, 0)), 1);
    assert_span_t(l.s[0], 3, 7);
    assert_vec3_eq(l.s[0].in.n, v3(-1, 0, 0));
    assert_vec3_eq(l.s[0].out.n, v3(1, 0, 0));
}

Test(quadric, ellipsoid_off_axis)
{
    /* From (0, 0.6, −5) along +z: 0.36 + z²/16 = 1, z = ±3.2, t = 1.8 and
     * 8.2; ∇f = (0, 2y, z/8) = (0, 1.2, ∓0.4), so n = (0, 3, ∓1)/√10. */
    span_list l = clipped(ellipsoid, BIG_LO, BIG_HI, make_ray(v3(0, 0.6, -5), v3(0, 0, 1)), 1);
    assert_span_t(l.s[0], 1.8, 8.2);
    double k = 1 / sqrt(10.0);
    assert_vec3_eq(l.s[0].in.n, v3(0, 3 * k, -k));
    assert_vec3_eq(l.s[0].out.n, v3(0, 3 * k, k));
}

Test(quadric, ellipsoid_from_inside)
{
    /* From the centre along +z: z = ±4 at t = ±4. */
    span_list l = clipped(ellipsoid, BIG_LO, BIG_HI, make_ray(v3(0, 0, 0), v3(0, 0, 1)), 1);
    assert_span_t(l.s[0], -4, 4);
    assert_vec3_eq(l.s[0].out.n, v3(0, 0, 1));
}

Test(quadric, ellipsoid_missed_or_touched_has_no_span)
{
    /* y = 1.5 passes beside it; y = 1 touches it at (0, 1, 0): there
     * qa = 1/16, qb = −5/16, qc = 25/16, and qb² − qa qc = 0 exactly. */
    clipped(ellipsoid, BIG_LO, BIG_HI, make_ray(v3(0, 1.5, -5), v3(0, 0, 1)), 0);
    clipped(ellipsoid, BIG_LO, BIG_HI, make_ray(v3(0, 1, -5), v3(0, 0, 1)), 0);
    span_list l;
    cr_assert_not(quadric_line_spans(ellipsoid, make_ray(v3(0, 1, -5), v3(0, 0, 1)), PRIM, &l));
}

Test(quadric, direction_need_not_be_unit)
{
    span_list l = clipped(ellipsoid, BIG_LO, BIG_HI, make_ray(v3(-5, 0, 0), v3(4, 0, 0)), 1);
    assert_span_t(l.s[0], 0.75, 1.75);
}

/* ---------------------------------------------------------------- paraboloid */

Test(quadric, paraboloid_along_its_axis_is_linear)
{
    /* From (0, 0, −3) up the axis: dᵀ A d = 0, and f = x² + y² − z =
     * 3 − t is negative beyond t = 3, the vertex, where ∇f = (0, 0, −1).
     * Unclipped the span runs to +∞; the box z <= 4 ends it at t = 7. */
    ray r = make_ray(v3(0, 0, -3), v3(0, 0, 1));
    span_list l;
    cr_assert(quadric_line_spans(paraboloid, r, PRIM, &l));
    cr_assert_eq(l.count, 1);
    cr_assert_float_eq(l.s[0].in.t, 3.0, EPS);
    assert_vec3_eq(l.s[0].in.n, v3(0, 0, -1));
    cr_assert(is_plus_inf(l.s[0].out.t));

    l = clipped(paraboloid, v3(-2, -2, -1), v3(2, 2, 4), r, 1);
    assert_span_t(l.s[0], 3, 7);
    assert_vec3_eq(l.s[0].in.n, v3(0, 0, -1));
    assert_vec3_eq(l.s[0].out.n, v3(0, 0, 1)); /* the box's top face */
}

Test(quadric, paraboloid_down_its_axis_from_inside)
{
    /* From (0, 0, 3) down the axis: f = t − 3, inside until the vertex at
     * t = 3, where it leaves along ∇f = (0, 0, −1), the way it travels.
     * The box's top z = 4 lies behind, at t = −1. */
    ray r = make_ray(v3(0, 0, 3), v3(0, 0, -1));
    span_list l;
    cr_assert(quadric_line_spans(paraboloid, r, PRIM, &l));
    cr_assert_eq(l.count, 1);
    cr_assert(is_minus_inf(l.s[0].in.t));
    cr_assert_float_eq(l.s[0].out.t, 3.0, EPS);

    l = clipped(paraboloid, v3(-2, -2, -1), v3(2, 2, 4), r, 1);
    assert_span_t(l.s[0], -1, 3);
    assert_vec3_eq(l.s[0].in.n, v3(0, 0, 1));
    assert_vec3_eq(l.s[0].out.n, v3(0, 0, -1));
}

Test(quadric, paraboloid_across)
{
    /* Along +x at height z = 1 from (−3, 0, 1): (t − 3)² = 1, t = 2, 4;
     * ∇f = (2x, 2y, −1) = (∓2, 0, −1) there. */
    span_list l = clipped(paraboloid, v3(-2, -2, -1), v3(2, 2, 4), make_ray(v3(-3, 0, 1), v3(1, 0, 0)), 1);
    assert_span_t(l.s[0], 2, 4);
    double k = 1 / sqrt(5.0);
    assert_vec3_eq(l.s[0].in.n, v3(-2 * k, 0, -k));
    assert_vec3_eq(l.s[0].out.n, v3(2 * k, 0, -k));
}

Test(quadric, nearly_axial_ray_keeps_the_near_root_exact)
{
    /* From (0, 0, −1) along (ε, 0, 1), ε = 1e-6: f = ε² t² − t + 1, roots
     * 2 / (1 ± √(1 − 4ε²)), i.e. 1 + ε² + 2ε⁴ + … and about 1/ε².  The
     * textbook (−b − √disc)/a would subtract two numbers near 0.5 and lose
     * about 4 of the 16 digits of the near root; the stable form keeps it. */
    double eps = 1e-6;
    span_list l;
    cr_assert(quadric_line_spans(paraboloid, make_ray(v3(0, 0, -1), v3(eps, 0, 1)), PRIM, &l));
    cr_assert_eq(l.count, 1);
    cr_assert_float_eq(l.s[0].in.t, 1 + eps * eps, 1e-15);
    cr_assert_float_eq(l.s[0].out.t, 1 / (eps * eps) - 1, 1e-3);
}

/* ---------------------------------------------------------------- hyperboloids */

Test(quadric, hyperboloid_of_one_sheet_across_its_waist)
{
    /* Along +x at z = 0: x² = 1, t = 4 and 6. */
    span_list l = clipped(hyperboloid1, v3(-3, -3, -3), v3(3, 3, 3), make_ray(v3(-5, 0, 0), v3(1, 0, 0)), 1);
    assert_span_t(l.s[0], 4, 6);
    assert_vec3_eq(l.s[0].in.n, v3(-1, 0, 0));
    assert_vec3_eq(l.s[0].out.n, v3(1, 0, 0));
}

Test(quadric, hyperboloid_of_one_sheet_along_its_axis_is_inside_all_along)
{
    /* Up the axis f = −z² − 1 < 0 everywhere (qa < 0 and no real root):
     * the whole line, which the box [−3, 3]³ cuts to t = 2 .. 8, with the
     * box's faces as the ends. */
    ray r = make_ray(v3(0, 0, -5), v3(0, 0, 1));
    span_list l;
    cr_assert(quadric_line_spans(hyperboloid1, r, PRIM, &l));
    cr_assert_eq(l.count, 1);
    cr_assert(is_minus_inf(l.s[0].in.t) && is_plus_inf(l.s[0].out.t));

    l = clipped(hyperboloid1, v3(-3, -3, -3), v3(3, 3, 3), r, 1);
    assert_span_t(l.s[0], 2, 8);
    assert_vec3_eq(l.s[0].in.n, v3(0, 0, -1));
    assert_vec3_eq(l.s[0].out.n, v3(0, 0, 1));
}

Test(quadric, hyperboloid_of_one_sheet_crossed_twice_along_z)
{
    /* Up the line x = 1.25: f = 1.5625 − (t − 5)² − 1, negative for
     * |t − 5| > 0.75: two half-infinite spans, (−∞, 4.25] and [5.75, +∞).
     * At (1.25, 0, ∓0.75) ∇f = (2.5, 0, ±1.5): n = (5, 0, ±3)/√34.  The box
     * [−3, 3]³ (t = 2 .. 8) cuts them to [2, 4.25] and [5.75, 8]. */
    ray r = make_ray(v3(1.25, 0, -5), v3(0, 0, 1));
    double k = 1 / sqrt(34.0);
    span_list l;
    cr_assert(quadric_line_spans(hyperboloid1, r, PRIM, &l));
    cr_assert_eq(l.count, 2);
    cr_assert(is_minus_inf(l.s[0].in.t));
    cr_assert_float_eq(l.s[0].out.t, 4.25, EPS);
    cr_assert_float_eq(l.s[1].in.t, 5.75, EPS);
    cr_assert(is_plus_inf(l.s[1].out.t));

    l = clipped(hyperboloid1, v3(-3, -3, -3), v3(3, 3, 3), r, 2);
    assert_span_t(l.s[0], 2, 4.25);
    assert_span_t(l.s[1], 5.75, 8);
    assert_vec3_eq(l.s[0].in.n, v3(0, 0, -1));
    assert_vec3_eq(l.s[0].out.n, v3(5 * k, 0, 3 * k));
    assert_vec3_eq(l.s[1].in.n, v3(5 * k, 0, -3 * k));
    assert_vec3_eq(l.s[1].out.n, v3(0, 0, 1));
}

Test(quadric, hyperboloid_of_two_sheets_along_its_axis)
{
    /* Up the axis f = 1 − (t − 5)²: inside the lower sheet until z = −1
     * (t = 4), inside the upper one from z = 1 (t = 6).  The solid lies
     * beyond each sheet, so the normal at z = −1 points up, at z = 1 down. */
    ray r = make_ray(v3(0, 0, -5), v3(0, 0, 1));
    span_list l = clipped(hyperboloid2, v3(-3, -3, -3), v3(3, 3, 3), r, 2);
    assert_span_t(l.s[0], 2, 4);
    assert_span_t(l.s[1], 6, 8);
    assert_vec3_eq(l.s[0].out.n, v3(0, 0, 1));
    assert_vec3_eq(l.s[1].in.n, v3(0, 0, -1));
}

Test(quadric, hyperboloid_of_two_sheets_across)
{
    /* Between the sheets (z = 0) the line is outside: x² + 1 > 0.  At
     * z = 1.25: x² = 0.5625, t = 5 ∓ 0.75, ∇f = (∓1.5, 0, −2.5). */
    clipped(hyperboloid2, v3(-3, -3, -3), v3(3, 3, 3), make_ray(v3(-5, 0, 0), v3(1, 0, 0)), 0);
    span_list l = clipped(hyperboloid2, v3(-3, -3, -3), v3(3, 3, 3), make_ray(v3(-5, 0, 1.25), v3(1, 0, 0)), 1);
    assert_span_t(l.s[0], 4.25, 5.75);
    double k = 1 / sqrt(34.0);
    assert_vec3_eq(l.s[0].in.n, v3(-3 * k, 0, -5 * k));
    assert_vec3_eq(l.s[0].out.n, v3(3 * k, 0, -5 * k));
}

/* ---------------------------------------------------------------- cylinder, cone */

Test(quadric, cylinder_across)
{
    span_list l = clipped(cylinder, v3(-2, -2, -2), v3(2, 2, 2), make_ray(v3(-5, 0, 0), v3(1, 0, 0)), 1);
    assert_span_t(l.s[0], 4, 6);
    assert_vec3_eq(l.s[0].in.n, v3(-1, 0, 0));
    assert_vec3_eq(l.s[0].out.n, v3(1, 0, 0));
}

Test(quadric, cylinder_along_its_axis)
{
    /* qa = qb = 0: f = x² + y² − 1 is constant along the line, −0.75 inside
     * at x = 0.5 (the box caps it: t = 3 .. 7 through its faces z = ∓2),
     * 1.25 outside at x = 1.5 (no span at all). */
    span_list l = clipped(cylinder, v3(-2, -2, -2), v3(2, 2, 2), make_ray(v3(0.5, 0, -5), v3(0, 0, 1)), 1);
    assert_span_t(l.s[0], 3, 7);
    assert_vec3_eq(l.s[0].in.n, v3(0, 0, -1));
    assert_vec3_eq(l.s[0].out.n, v3(0, 0, 1));
    clipped(cylinder, v3(-2, -2, -2), v3(2, 2, 2), make_ray(v3(1.5, 0, -5), v3(0, 0, 1)), 0);
    cr_assert_not(quadric_line_spans(cylinder, make_ray(v3(1.5, 0, -5), v3(0, 0, 1)), PRIM, &l));
}

Test(quadric, cone_across_one_nappe)
{
    /* At height z = 1 the cone's radius is 1: t = 4, 6 from (−5, 0, 1);
     * ∇f = (2x, 2y, −2z) = (∓2, 0, −2), n = (∓1, 0, −1)/√2. */
    span_list l = clipped(cone, v3(-2, -2, -2), v3(2, 2, 2), make_ray(v3(-5, 0, 1), v3(1, 0, 0)), 1);
    assert_span_t(l.s[0], 4, 6);
    double k = 1 / sqrt(2.0);
    assert_vec3_eq(l.s[0].in.n, v3(-k, 0, -k));
    assert_vec3_eq(l.s[0].out.n, v3(k, 0, -k));
}

Test(quadric, cone_through_both_nappes)
{
    /* Up the line x = 1: f = 1 − z², inside the lower nappe until z = −1
     * (t = 4), inside the upper one from z = 1 (t = 6); the box [−2, 2]³
     * closes both (t = 3, 7).  Leaving the lower nappe upward the normal
     * leans up, entering the upper one it leans down. */
    span_list l = clipped(cone, v3(-2, -2, -2), v3(2, 2, 2), make_ray(v3(1, 0, -5), v3(0, 0, 1)), 2);
    assert_span_t(l.s[0], 3, 4);
    assert_span_t(l.s[1], 6, 7);
    double k = 1 / sqrt(2.0);
    assert_vec3_eq(l.s[0].in.n, v3(0, 0, -1));
    assert_vec3_eq(l.s[0].out.n, v3(k, 0, k));
    assert_vec3_eq(l.s[1].in.n, v3(k, 0, -k));
    assert_vec3_eq(l.s[1].out.n, v3(0, 0, 1));
}

Test(quadric, cone_through_its_apex)
{
    /* Up the axis f = −z² <= 0, zero only at the apex (a double root, qa < 0):
     * one span through both nappes, only the box ends it.  Across at z = 0
     * f = x² >= 0 touches the apex (a double root, qa > 0): no span. */
    span_list l = clipped(cone, v3(-2, -2, -2), v3(2, 2, 2), make_ray(v3(0, 0, -5), v3(0, 0, 1)), 1);
    assert_span_t(l.s[0], 3, 7);
    clipped(cone, v3(-2, -2, -2), v3(2, 2, 2), make_ray(v3(-5, 0, 0), v3(1, 0, 0)), 0);
}

/* ---------------------------------------------------------------- the clip box */

Test(quadric, box_face_cuts_the_solid)
{
    /* The ball of radius 2 (t = 3 .. 7 up the z axis from −5) below the
     * plane z = 1 of its box (t = 6): it leaves through the flat cut. */
    const double ball[10] = {1, 1, 1, 0, 0, 0, 0, 0, 0, -4};
    span_list l = clipped(ball, v3(-3, -3, -3), v3(3, 3, 1), make_ray(v3(0, 0, -5), v3(0, 0, 1)), 1);
    assert_span_t(l.s[0], 3, 6);
    assert_vec3_eq(l.s[0].in.n, v3(0, 0, -1));
    assert_vec3_eq(l.s[0].out.n, v3(0, 0, 1));
    /* Seen from above it enters through the cut and leaves through the sphere. */
    l = clipped(ball, v3(-3, -3, -3), v3(3, 3, 1), make_ray(v3(0, 0, 5), v3(0, 0, -1)), 1);
    assert_span_t(l.s[0], 4, 7);
    assert_vec3_eq(l.s[0].in.n, v3(0, 0, 1));
    assert_vec3_eq(l.s[0].out.n, v3(0, 0, -1));
}

Test(quadric, box_inside_the_solid_is_all_box)
{
    const double ball[10] = {1, 1, 1, 0, 0, 0, 0, 0, 0, -100};
    span_list l = clipped(ball, v3(-1, -1, -1), v3(1, 1, 1), make_ray(v3(-5, 0.5, 0), v3(1, 0, 0)), 1);
    assert_span_t(l.s[0], 4, 6);
    assert_vec3_eq(l.s[0].in.n, v3(-1, 0, 0));
    assert_vec3_eq(l.s[0].out.n, v3(1, 0, 0));
}

Test(quadric, line_outside_the_box_misses)
{
    /* The hyperboloid's axis is inside it all along, but the line x = 4
     * passes outside the box [−3, 3]³; and the ellipsoid's box holds a line
     * that passes beside the ellipsoid. */
    clipped(hyperboloid1, v3(-3, -3, -3), v3(3, 3, 3), make_ray(v3(4, 0, -5), v3(0, 0, 1)), 0);
    clipped(ellipsoid, BIG_LO, BIG_HI, make_ray(v3(3, 0, -5), v3(0, 0, 1)), 0);
}

/* ---------------------------------------------------------------- every end */

Test(quadric, every_end_lies_on_the_surface_and_faces_out)
{
    /* A fan of rays through each solid: every end that is the quadric's own
     * (not a box face) has f = 0 there, an entry's normal faces against
     * the ray and an exit's along it.  A sign error in any normal fails. */
    const double *solids[6] = {ellipsoid, paraboloid, hyperboloid1, hyperboloid2, cylinder, cone};
    vec3 lo = v3(-3, -3, -3), hi = v3(3, 3, 3);
    int ends = 0;
    for (int q = 0; q < 6; q++) {
        for (int i = 0; i < 9; i++) {
            for (int j = 0; j < 9; j++) {
                vec3 o = v3(-6, 0.7 * (i - 4), 0.6 * (j - 4) + 0.05);
                vec3 d = v3(1, 0.13 * (j - 4), -0.17 * (i - 4));
                span_list l;
                quadric_spans(solids[q], lo, hi, make_ray(o, d), PRIM, &l);
                for (int s = 0; s < l.count; s++) {
                    span_end e[2] = {l.s[s].in, l.s[s].out};
                    for (int k = 0; k < 2; k++) {
                        vec3 p = ray_at(make_ray(o, d), e[k].t);
                        bool on_box = fabs(fabs(p.x) - 3) < 1e-9 || fabs(fabs(p.y) - 3) < 1e-9 ||
                                      fabs(fabs(p.z) - 3) < 1e-9;
                        double facing = v3_dot(e[k].n, d);
                        cr_assert(k == 0 ? facing < 0 : facing > 0, "solid %d ray (%d, %d) end %d: n·d = %g", q, i,
                                  j, k, facing);
                        cr_assert_float_eq(v3_length(e[k].n), 1.0, 1e-12);
                        if (!on_box) {
                            cr_assert_float_eq(quadric_value(solids[q], p), 0.0, 1e-9,
                                               "solid %d ray (%d, %d): f = %g", q, i, j,
                                               quadric_value(solids[q], p));
                            ends++;
                        }
                    }
                }
            }
        }
    }
    cr_assert_gt(ends, 120, "the fan should meet the surfaces often (%d ends)", ends);
}

/* ---------------------------------------------------------------- bounds */

Test(quadric, bounds_are_the_box_that_clips_it)
{
    /* the ellipsoid clipped to (-1 -2 -3) .. (4 5 6): the box, though the
     * surface fills less of it */
    scene s;
    scene_init(&s);
    primitive p = {.kind = PRIM_QUADRIC, .u.quadric = {.lo = {-1, -2, -3}, .hi = {4, 5, 6}}};
    for (int k = 0; k < 10; k++)
        p.u.quadric.coef[k] = ellipsoid[k];
    cr_assert_geq(scene_add_prim(&s, p), 0);
    vec3 lo, hi;
    scene_prim_bounds(&s, 0, &lo, &hi);
    assert_box_eq(lo, hi, v3(-1, -2, -3), v3(4, 5, 6));
    scene_free(&s);
}
