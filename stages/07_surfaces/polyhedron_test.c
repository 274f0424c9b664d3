/* Known answers for polyhedron.c: boxes and an octahedron, each entry and
 * exit worked out by hand. */
#include <criterion/criterion.h>
#include <math.h>

#include "07_surfaces/polyhedron.h"
#include "testing.h"

#define EPS 1e-12
#define PRIM 7 /* the primitive index the spans must carry */

/* The span of the line through the box lo..hi, asserting that it exists. */
static span box_span(vec3 lo, vec3 hi, ray r)
{
    halfspace box[6];
    polyhedron_box(lo, hi, box);
    span_list l;
    cr_assert(polyhedron_spans(box, 6, r, PRIM, &l), "the line should pass through the box");
    cr_assert_eq(l.count, 1);
    cr_assert_not(l.overflow);
    cr_assert_eq(l.s[0].in.prim, PRIM);
    cr_assert_eq(l.s[0].out.prim, PRIM);
    return l.s[0];
}

static bool box_misses(vec3 lo, vec3 hi, ray r)
{
    halfspace box[6];
    polyhedron_box(lo, hi, box);
    span_list l;
    l.count = 99;
    bool hit = polyhedron_spans(box, 6, r, PRIM, &l);
    cr_assert_eq(l.count, hit ? 1 : 0);
    return !hit;
}

Test(polyhedron, box_has_six_outward_faces)
{
    halfspace b[6];
    polyhedron_box(v3(-1, -2, -3), v3(4, 5, 6), b);
    /* −x <= 1, x <= 4, −y <= 2, y <= 5, −z <= 3, z <= 6 */
    assert_vec3_eq(b[0].n, v3(-1, 0, 0));
    cr_assert_float_eq(b[0].d, 1.0, EPS);
    assert_vec3_eq(b[1].n, v3(1, 0, 0));
    cr_assert_float_eq(b[1].d, 4.0, EPS);
    assert_vec3_eq(b[2].n, v3(0, -1, 0));
    cr_assert_float_eq(b[2].d, 2.0, EPS);
    assert_vec3_eq(b[3].n, v3(0, 1, 0));
    cr_assert_float_eq(b[3].d, 5.0, EPS);
    assert_vec3_eq(b[4].n, v3(0, 0, -1));
    cr_assert_float_eq(b[4].d, 3.0, EPS);
    assert_vec3_eq(b[5].n, v3(0, 0, 1));
    cr_assert_float_eq(b[5].d, 6.0, EPS);
}

Test(polyhedron, ray_enters_and_leaves_through_each_face)
{
    /* The cube [−1, 1]³ seen from 5 units away along each axis, both ways:
     * it enters the face nearest the origin at t = 4 and leaves the
     * opposite one at t = 6; the normals are the faces' own. */
    for (int axis = 0; axis < 3; axis++) {
        for (int sign = -1; sign <= 1; sign += 2) {
            vec3 e = v3(axis == 0, axis == 1, axis == 2);
            vec3 d = v3_scale(e, sign);
            span sp = box_span(v3(-1, -1, -1), v3(1, 1, 1), make_ray(v3_scale(d, -5), d));
            cr_assert_float_eq(sp.in.t, 4.0, EPS, "axis %d sign %d", axis, sign);
            cr_assert_float_eq(sp.out.t, 6.0, EPS, "axis %d sign %d", axis, sign);
            assert_vec3_eq(sp.in.n, v3_neg(d));
            assert_vec3_eq(sp.out.n, d);
        }
    }
}

Test(polyhedron, oblique_ray_leaves_through_a_side_face)
{
    /* From (−3, −0.5, 0) along (1, 0.5, 0): x = −1 at t = 2 (y = 0.5, on the
     * −x face); y = 1 at t = 3 comes before x = 1 at t = 4, so it leaves
     * through the +y face. */
    span sp = box_span(v3(-1, -1, -1), v3(1, 1, 1), make_ray(v3(-3, -0.5, 0), v3(1, 0.5, 0)));
    cr_assert_float_eq(sp.in.t, 2.0, EPS);
    cr_assert_float_eq(sp.out.t, 3.0, EPS);
    assert_vec3_eq(sp.in.n, v3(-1, 0, 0));
    assert_vec3_eq(sp.out.n, v3(0, 1, 0));
}

Test(polyhedron, ray_through_an_edge)
{
    /* From (−3, −3, 0) along (1, 1, 0): the planes x = −1 and y = −1 are
     * both crossed at t = 2, on the edge between them, and x = 1, y = 1 at
     * t = 4.  At a tie the first plane found keeps its place (the −x face,
     * then the +x face). */
    span sp = box_span(v3(-1, -1, -1), v3(1, 1, 1), make_ray(v3(-3, -3, 0), v3(1, 1, 0)));
    cr_assert_float_eq(sp.in.t, 2.0, EPS);
    cr_assert_float_eq(sp.out.t, 4.0, EPS);
    assert_vec3_eq(sp.in.n, v3(-1, 0, 0));
    assert_vec3_eq(sp.out.n, v3(1, 0, 0));
}

Test(polyhedron, ray_through_opposite_corners)
{
    /* The main diagonal: corner (−1, −1, −1) at t = 2, (1, 1, 1) at t = 4. */
    span sp = box_span(v3(-1, -1, -1), v3(1, 1, 1), make_ray(v3(-3, -3, -3), v3(1, 1, 1)));
    cr_assert_float_eq(sp.in.t, 2.0, EPS);
    cr_assert_float_eq(sp.out.t, 4.0, EPS);
}

Test(polyhedron, grazing_an_edge_or_a_corner_misses)
{
    /* From (−2, 0, 0) along (1, 1, 0): it reaches x = −1 at t = 1, just as
     * it leaves y <= 1: entry = exit, the ray touches the edge (−1, 1, z). */
    cr_assert(box_misses(v3(-1, -1, -1), v3(1, 1, 1), make_ray(v3(-2, 0, 0), v3(1, 1, 0))));
    /* Through the corner (1, 1, 1) only: from (3, 3, −1) along (−1, −1, 1),
     * x <= 1 and y <= 1 from t = 2, z <= 1 until t = 2. */
    cr_assert(box_misses(v3(-1, -1, -1), v3(1, 1, 1), make_ray(v3(3, 3, -1), v3(-1, -1, 1))));
    /* Passing beside the edge by a little: entry 1.5 > exit 1. */
    cr_assert(box_misses(v3(-1, -1, -1), v3(1, 1, 1), make_ray(v3(-2.5, 0, 0), v3(1, 1, 0))));
}

Test(polyhedron, ray_from_inside_has_its_entry_behind)
{
    /* From the centre along +z: the line is inside from t = −1 to t = 1. */
    span sp = box_span(v3(-1, -1, -1), v3(1, 1, 1), make_ray(v3(0, 0, 0), v3(0, 0, 1)));
    cr_assert_float_eq(sp.in.t, -1.0, EPS);
    cr_assert_float_eq(sp.out.t, 1.0, EPS);
    assert_vec3_eq(sp.in.n, v3(0, 0, -1));
    assert_vec3_eq(sp.out.n, v3(0, 0, 1));
}

Test(polyhedron, box_behind_the_ray_gives_negative_span)
{
    /* The spans describe the whole line: a box behind the origin lies at
     * negative t (solid_nearest then reports no hit). */
    span sp = box_span(v3(-1, -1, -1), v3(1, 1, 1), make_ray(v3(0, 0, 5), v3(0, 0, 1)));
    cr_assert_float_eq(sp.in.t, -6.0, EPS);
    cr_assert_float_eq(sp.out.t, -4.0, EPS);
}

Test(polyhedron, parallel_to_a_face_outside_misses)
{
    /* Along z at y = 2: parallel to the planes y = ±1 and outside y <= 1. */
    cr_assert(box_misses(v3(-1, -1, -1), v3(1, 1, 1), make_ray(v3(0, 2, -5), v3(0, 0, 1))));
    cr_assert(box_misses(v3(-1, -1, -1), v3(1, 1, 1), make_ray(v3(0, -2, -5), v3(0, 0, 1))));
}

Test(polyhedron, parallel_to_a_face_inside_hits)
{
    /* Along z at y = 0.5, x = −0.9: parallel to four faces, inside them all. */
    span sp = box_span(v3(-1, -1, -1), v3(1, 1, 1), make_ray(v3(-0.9, 0.5, -5), v3(0, 0, 1)));
    cr_assert_float_eq(sp.in.t, 4.0, EPS);
    cr_assert_float_eq(sp.out.t, 6.0, EPS);
}

Test(polyhedron, ray_in_a_face_plane_is_not_outside)
{
    /* Along z in the plane y = 1 of the +y face: n·o = d, not outside (the
     * slide's rule), so the line runs along the face from z = −1 to 1. */
    span sp = box_span(v3(-1, -1, -1), v3(1, 1, 1), make_ray(v3(0, 1, -5), v3(0, 0, 1)));
    cr_assert_float_eq(sp.in.t, 4.0, EPS);
    cr_assert_float_eq(sp.out.t, 6.0, EPS);
}

Test(polyhedron, direction_need_not_be_unit)
{
    /* d = (0, 0, 2): the faces at distance 4 and 6 are reached at t = 2, 3. */
    span sp = box_span(v3(-1, -1, -1), v3(1, 1, 1), make_ray(v3(0, 0, -5), v3(0, 0, 2)));
    cr_assert_float_eq(sp.in.t, 2.0, EPS);
    cr_assert_float_eq(sp.out.t, 3.0, EPS);
}

Test(polyhedron, box_not_at_the_origin)
{
    /* The box [2, 3] × [−1, 4] × [10, 12] along −z from (2.5, 0, 20): z = 12
     * at t = 8, z = 10 at t = 10. */
    span sp = box_span(v3(2, -1, 10), v3(3, 4, 12), make_ray(v3(2.5, 0, 20), v3(0, 0, -1)));
    cr_assert_float_eq(sp.in.t, 8.0, EPS);
    cr_assert_float_eq(sp.out.t, 10.0, EPS);
    assert_vec3_eq(sp.in.n, v3(0, 0, 1));
    assert_vec3_eq(sp.out.n, v3(0, 0, -1));
}

/* The octahedron |x| + |y| + |z| <= 1: eight planes (±1, ±1, ±1)·p <= 1,
 * normalised to n = (±1, ±1, ±1)/√3, d = 1/√3. */
static void octahedron(halfspace planes[8])
{
    double k = 1 / sqrt(3.0);
    for (int i = 0; i < 8; i++)
        planes[i] = (halfspace){v3((i & 1 ? -k : k), (i & 2 ? -k : k), (i & 4 ? -k : k)), k};
}

Test(polyhedron, octahedron_enters_at_the_farthest_front_plane)
{
    /* From (−5, 0.2, 0.1) along +x.  The four front-facing planes (n.x < 0)
     * −x ± y ± z = 1 are met at x = −0.7, −0.9, −1.1, −1.3 (t = 4.3, 4.1,
     * 3.9, 3.7): it enters at the farthest, t = 4.3, through −x + y + z = 1.
     * The back-facing ones x ± y ± z = 1 at x = 0.7, 0.9, 1.1, 1.3: it
     * leaves at the nearest, t = 5.7, through x + y + z = 1. */
    halfspace oct[8];
    octahedron(oct);
    span_list l;
    cr_assert(polyhedron_spans(oct, 8, make_ray(v3(-5, 0.2, 0.1), v3(1, 0, 0)), PRIM, &l));
    cr_assert_eq(l.count, 1);
    double k = 1 / sqrt(3.0);
    cr_assert_float_eq(l.s[0].in.t, 4.3, EPS);
    cr_assert_float_eq(l.s[0].out.t, 5.7, EPS);
    assert_vec3_eq(l.s[0].in.n, v3(-k, k, k));
    assert_vec3_eq(l.s[0].out.n, v3(k, k, k));
}

Test(polyhedron, octahedron_missed_when_entry_is_after_exit)
{
    /* From (−5, 0.8, 0.8) along +x: the last entry, −x + y + z = 1 at
     * x = 0.6 (t = 5.6), comes after the first exit, x + y + z = 1 at
     * x = −0.6 (t = 4.4): the line passes beside the solid. */
    halfspace oct[8];
    octahedron(oct);
    span_list l;
    cr_assert_not(polyhedron_spans(oct, 8, make_ray(v3(-5, 0.8, 0.8), v3(1, 0, 0)), PRIM, &l));
    cr_assert_eq(l.count, 0);
}

Test(polyhedron, no_planes_is_all_of_space)
{
    span_list l;
    cr_assert(polyhedron_spans(NULL, 0, make_ray(v3(0, 0, 0), v3(0, 0, 1)), PRIM, &l));
    cr_assert_eq(l.count, 1);
    cr_assert(isinf(l.s[0].in.t) && l.s[0].in.t < 0);
    cr_assert(isinf(l.s[0].out.t) && l.s[0].out.t > 0);
}

Test(polyhedron, one_half_space_is_a_half_line)
{
    /* z <= 2 along +z from the origin: inside for t <= 2; against it (−z)
     * inside for t >= −2. */
    halfspace h = {v3(0, 0, 1), 2};
    span_list l;
    cr_assert(polyhedron_spans(&h, 1, make_ray(v3(0, 0, 0), v3(0, 0, 1)), PRIM, &l));
    cr_assert(isinf(l.s[0].in.t) && l.s[0].in.t < 0);
    cr_assert_float_eq(l.s[0].out.t, 2.0, EPS);
    assert_vec3_eq(l.s[0].out.n, v3(0, 0, 1));
    cr_assert(polyhedron_spans(&h, 1, make_ray(v3(0, 0, 0), v3(0, 0, -1)), PRIM, &l));
    cr_assert_float_eq(l.s[0].in.t, -2.0, EPS);
    assert_vec3_eq(l.s[0].in.n, v3(0, 0, 1));
    cr_assert(isinf(l.s[0].out.t) && l.s[0].out.t > 0);
}

/* ---------------------------------------------------------------- bounds */

Test(polyhedron, bounds_are_the_box_of_its_vertices)
{
    /* the unit cube, normals of any length; then with x <= -1 as well
     * (empty: no box), then without its top (unbounded: every point) */
    static const halfspace cube[7] = {{{-2, 0, 0}, 0}, {{2, 0, 0}, 2}, {{0, -3, 0}, 0}, {{0, 3, 0}, 3},
                                      {{0, 0, 4}, 4},  {{0, 0, -4}, 0}, {{1, 0, 0}, -1}};
    scene s;
    scene_init(&s);
    for (int k = 0; k < 7; k++)
        cr_assert_geq(scene_add_halfspace(&s, cube[k]), 0);
    cr_assert_geq(scene_add_prim(&s, (primitive){.kind = PRIM_POLYHEDRON, .u.polyhedron = {0, 6}}), 0);
    vec3 lo, hi;
    scene_prim_bounds(&s, 0, &lo, &hi);
    cr_assert(fabs(lo.x) + fabs(lo.y) + fabs(lo.z) <= 1e-15 && fabs(hi.x - 1) + fabs(hi.y - 1) + fabs(hi.z - 1) <= 1e-15,
              "(%g %g %g) .. (%g %g %g)", lo.x, lo.y, lo.z, hi.x, hi.y, hi.z);
    s.prims[0].u.polyhedron.count = 7;
    scene_prim_bounds(&s, 0, &lo, &hi);
    cr_assert(lo.x > hi.x && lo.y > hi.y && lo.z > hi.z);
    s.prims[0].u.polyhedron.count = 5;
    scene_prim_bounds(&s, 0, &lo, &hi);
    assert_box_eq(lo, hi, v3(-INFINITY, -INFINITY, -INFINITY), v3(INFINITY, INFINITY, INFINITY));
    scene_free(&s);
}
