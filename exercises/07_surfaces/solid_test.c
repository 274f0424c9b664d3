/* Known answers for solid.c: spans of every kind of solid through the
 * dispatch, the nearest span end, and CSG trees built in a scene. */
#include <criterion/criterion.h>
#include <math.h>

#include "07_surfaces/polyhedron.h"
#include "07_surfaces/solid.h"
#include "testing.h"

#define EPS 1e-12
#define SENTINEL 42.0 /* what h.t holds before a call that must not write it */

/* ---------------------------------------------------------------- building scenes */

static scene sc;
static stats st;

static void setup(void)
{
    scene_init(&sc);
    st = (stats){0};
}

static void teardown(void) { scene_free(&sc); }

TestSuite(solid, .init = setup, .fini = teardown);

static int add(primitive p)
{
    p.line = sc.nprims + 1;
    int i = scene_add_prim(&sc, p);
    cr_assert_geq(i, 0, "out of memory");
    return i;
}

static int sphere(vec3 center, double radius)
{
    primitive p = {.kind = PRIM_SPHERE};
    p.u.sphere.center = center;
    p.u.sphere.radius = radius;
    return add(p);
}

static int box(vec3 lo, vec3 hi)
{
    halfspace h[6];
    polyhedron_box(lo, hi, h);
    primitive p = {.kind = PRIM_POLYHEDRON};
    p.u.polyhedron.first = sc.nplanes;
    p.u.polyhedron.count = 6;
    for (int k = 0; k < 6; k++)
        cr_assert_geq(scene_add_halfspace(&sc, h[k]), 0, "out of memory");
    return add(p);
}

static int quadric(const double coef[10], vec3 lo, vec3 hi)
{
    primitive p = {.kind = PRIM_QUADRIC};
    for (int k = 0; k < 10; k++)
        p.u.quadric.coef[k] = coef[k];
    p.u.quadric.lo = lo;
    p.u.quadric.hi = hi;
    return add(p);
}

static int torus(vec3 center, vec3 axis, double R, double r)
{
    primitive p = {.kind = PRIM_TORUS};
    p.u.torus.center = center;
    p.u.torus.axis = axis;
    p.u.torus.R = R;
    p.u.torus.r = r;
    return add(p);
}

/* A CSG node over two primitives added before it, which become operands. */
static int csg(csg_op op, int left, int right)
{
    sc.prims[left].in_csg = true;
    sc.prims[right].in_csg = true;
    primitive p = {.kind = PRIM_CSG};
    p.u.csg.op = op;
    p.u.csg.left = left;
    p.u.csg.right = right;
    return add(p);
}

static void assert_end(span_end e, double t, vec3 n, int prim)
{
    cr_assert_float_eq(e.t, t, EPS, "t = %.17g, expected %.17g", e.t, t);
    assert_vec3_eq(e.n, n);
    cr_assert_eq(e.prim, prim, "the surface of primitive %d, expected %d", e.prim, prim);
}

/* The nearest hit, asserting there is one. */
static hit nearest(int prim, ray r, double t_min, double t_max)
{
    hit h = {.t = SENTINEL};
    cr_assert(solid_nearest(&sc, prim, r, t_min, t_max, &h, &st), "expected a hit");
    assert_vec3_eq(h.p, ray_at(r, h.t));
    assert_vec3_eq(h.ns, h.n);
    return h;
}

static void assert_no_hit(int prim, ray r, double t_min, double t_max)
{
    hit h = {.t = SENTINEL};
    cr_assert_not(solid_nearest(&sc, prim, r, t_min, t_max, &h, &st));
    cr_assert_eq(h.t, SENTINEL, "a miss leaves the hit record alone");
}

/* ---------------------------------------------------------------- spheres */

Test(solid, sphere_span_runs_between_both_roots)
{
    /* Centre (0, 0, −5), R = 1, down −z from the origin: t = 4 (front,
     * normal +z toward the viewer) and t = 6 (back, normal −z). */
    int s0 = sphere(v3(0, 0, -5), 1);
    span_list l;
    cr_assert(solid_spans(&sc, s0, make_ray(v3(0, 0, 0), v3(0, 0, -1)), &l, &st));
    cr_assert_eq(l.count, 1);
    assert_end(l.s[0].in, 4, v3(0, 0, 1), s0);
    assert_end(l.s[0].out, 6, v3(0, 0, -1), s0);
    cr_assert_eq(st.c[ST_ISECT_TESTS], 1);
}

Test(solid, sphere_off_centre_and_unnormalised)
{
    /* From (0.6, 0, 0) along (0, 0, −2): the chord at x = 0.6 has
     * half-length 0.8, so z = −4.2 and −5.8, at t = 2.1 and 2.9. */
    int s0 = sphere(v3(0, 0, -5), 1);
    span_list l;
    cr_assert(solid_spans(&sc, s0, make_ray(v3(0.6, 0, 0), v3(0, 0, -2)), &l, &st));
    assert_end(l.s[0].in, 2.1, v3(0.6, 0, 0.8), s0);
    assert_end(l.s[0].out, 2.9, v3(0.6, 0, -0.8), s0);
}

Test(solid, tangent_or_missing_line_has_no_span)
{
    /* Centre (0, 1, −5), R = 1, touched at (0, 0, −5) by the z axis
     * (discriminant exactly 0); the y = 1.5 line passes beside it. */
    int s0 = sphere(v3(0, 1, -5), 1);
    span_list l;
    l.count = 99;
    cr_assert_not(solid_spans(&sc, s0, make_ray(v3(0, 0, 0), v3(0, 0, -1)), &l, &st));
    cr_assert_eq(l.count, 0);
    cr_assert_not(solid_spans(&sc, s0, make_ray(v3(0, -0.5, 0), v3(0, 0, -1)), &l, &st));
    assert_no_hit(s0, make_ray(v3(0, 0, 0), v3(0, 0, -1)), 0, INFINITY);
}

/* ---------------------------------------------------------------- the nearest end */

Test(solid, nearest_from_outside_is_the_entry)
{
    int s0 = sphere(v3(0, 0, -5), 1);
    hit h = nearest(s0, make_ray(v3(0, 0, 0), v3(0, 0, -1)), 0, INFINITY);
    cr_assert_float_eq(h.t, 4.0, EPS);
    assert_vec3_eq(h.n, v3(0, 0, 1));
    cr_assert_eq(h.prim, s0);
}

Test(solid, ray_starting_inside_hits_the_exit)
{
    /* From the centre of the sphere of radius 2: the exit at t = 2, its
     * outward normal pointing the way the ray goes. */
    int s0 = sphere(v3(0, 0, 0), 2);
    hit h = nearest(s0, make_ray(v3(0, 0, 0), v3(1, 0, 0)), 0, INFINITY);
    cr_assert_float_eq(h.t, 2.0, EPS);
    assert_vec3_eq(h.n, v3(1, 0, 0));

    /* The same inside a box. */
    int b = box(v3(-1, -1, -1), v3(1, 1, 1));
    h = nearest(b, make_ray(v3(0, 0.5, 0), v3(0, -1, 0)), 0, INFINITY);
    cr_assert_float_eq(h.t, 1.5, EPS);
    assert_vec3_eq(h.n, v3(0, -1, 0));
    cr_assert_eq(h.prim, b);
}

Test(solid, interval_is_open_and_bounds_the_hit)
{
    /* Ends at t = 4 and 6. */
    int s0 = sphere(v3(0, 0, -5), 1);
    ray r = make_ray(v3(0, 0, 0), v3(0, 0, -1));
    assert_no_hit(s0, r, 0, 4.0);                  /* t_max = 4 excludes the entry */
    cr_assert_float_eq(nearest(s0, r, 0, 4.0 + 1e-9).t, 4.0, EPS);
    cr_assert_float_eq(nearest(s0, r, 4.0, INFINITY).t, 6.0, EPS); /* t_min = 4 leaves the exit */
    assert_no_hit(s0, r, 6.0, INFINITY);
    assert_no_hit(s0, r, 4.5, 5.5);                /* inside, but no boundary in the interval */
}

Test(solid, solid_behind_the_ray_is_missed)
{
    /* The spans lie at negative t: the line meets the sphere, the ray not. */
    int s0 = sphere(v3(0, 0, 5), 1);
    ray r = make_ray(v3(0, 0, 0), v3(0, 0, -1));
    span_list l;
    cr_assert(solid_spans(&sc, s0, r, &l, &st));
    cr_assert_float_eq(l.s[0].in.t, -6.0, EPS);
    assert_no_hit(s0, r, 0, INFINITY);
}

/* ---------------------------------------------------------------- the other kinds */

Test(solid, box_through_the_dispatch)
{
    int b = box(v3(-1, -1, -1), v3(1, 1, 1));
    hit h = nearest(b, make_ray(v3(0, 0, 5), v3(0, 0, -1)), 0, INFINITY);
    cr_assert_float_eq(h.t, 4.0, EPS);
    assert_vec3_eq(h.n, v3(0, 0, 1));
    cr_assert_eq(h.prim, b);
}

Test(solid, quadric_through_the_dispatch)
{
    /* The cylinder x² + y² < 1 in the box [−2, 2]³, seen along its axis at
     * x = 0.5: the box's cap z = −2 at t = 3. */
    const double cyl[10] = {1, 1, 0, 0, 0, 0, 0, 0, 0, -1};
    int q = quadric(cyl, v3(-2, -2, -2), v3(2, 2, 2));
    hit h = nearest(q, make_ray(v3(0.5, 0, -5), v3(0, 0, 1)), 0, INFINITY);
    cr_assert_float_eq(h.t, 3.0, EPS);
    assert_vec3_eq(h.n, v3(0, 0, -1));
    cr_assert_eq(h.prim, q);
    /* Across: the wall at x = −1. */
    h = nearest(q, make_ray(v3(-5, 0, 0), v3(1, 0, 0)), 0, INFINITY);
    cr_assert_float_eq(h.t, 4.0, EPS);
    assert_vec3_eq(h.n, v3(-1, 0, 0));
}

Test(solid, torus_through_the_dispatch)
{
    /* R = 2, r = 0.5 about the z axis, along +x from (−5, 0, 0): the tube
     * is crossed at |x| = 2.5 .. 1.5 on either side, t = 2.5 .. 3.5 and
     * 6.5 .. 7.5; each end's outward normal is ±x. */
    int tr = torus(v3(0, 0, 0), v3(0, 0, 1), 2, 0.5);
    span_list l;
    cr_assert(solid_spans(&sc, tr, make_ray(v3(-5, 0, 0), v3(1, 0, 0)), &l, &st));
    cr_assert_eq(l.count, 2);
    assert_end(l.s[0].in, 2.5, v3(-1, 0, 0), tr);
    assert_end(l.s[0].out, 3.5, v3(1, 0, 0), tr);
    assert_end(l.s[1].in, 6.5, v3(-1, 0, 0), tr);
    assert_end(l.s[1].out, 7.5, v3(1, 0, 0), tr);
    /* From the hole's centre the first end ahead is the tube's inner wall. */
    hit h = nearest(tr, make_ray(v3(0, 0, 0), v3(1, 0, 0)), 0, INFINITY);
    cr_assert_float_eq(h.t, 1.5, EPS);
    assert_vec3_eq(h.n, v3(-1, 0, 0));
}

/* ---------------------------------------------------------------- CSG */

Test(solid, hollow_sphere_shows_the_inner_surface_facing_the_centre)
{
    /* Radius 2 minus radius 1, both about (0, 0, −10), down −z from the
     * origin: solid over [8, 9] and [11, 12].  Inside the shell the inner
     * sphere's surface is seen from the solid's side: its normal is the
     * inner sphere's outward one negated, pointing toward the centre. */
    vec3 c = v3(0, 0, -10);
    int outer = sphere(c, 2), inner = sphere(c, 1);
    int shell = csg(CSG_DIFFERENCE, outer, inner);
    ray r = make_ray(v3(0, 0, 0), v3(0, 0, -1));
    span_list l;
    cr_assert(solid_spans(&sc, shell, r, &l, &st));
    cr_assert_eq(l.count, 2);
    assert_end(l.s[0].in, 8, v3(0, 0, 1), outer);
    assert_end(l.s[0].out, 9, v3(0, 0, -1), inner);
    assert_end(l.s[1].in, 11, v3(0, 0, 1), inner);
    assert_end(l.s[1].out, 12, v3(0, 0, -1), outer);

    /* Stepping through with t_min, as a recursive tracer does. */
    hit h = nearest(shell, r, 0, INFINITY);
    cr_assert_float_eq(h.t, 8.0, EPS);
    cr_assert_eq(h.prim, outer);
    h = nearest(shell, r, 8.5, INFINITY);
    cr_assert_float_eq(h.t, 9.0, EPS);
    cr_assert_eq(h.prim, inner);
    cr_assert_gt(v3_dot(h.n, v3_sub(c, h.p)), 0, "the exposed inside faces the centre");
    h = nearest(shell, r, 9.5, INFINITY); /* from inside the hollow */
    cr_assert_float_eq(h.t, 11.0, EPS);
    cr_assert_gt(v3_dot(h.n, v3_sub(c, h.p)), 0, "the far side of the hollow faces the centre too");
}

Test(solid, nested_csg_box_minus_sphere_within_a_sphere)
{
    /* ([−1, 1]³ − ball of radius 0.5) ∩ ball of radius 1.2, all about the
     * origin.  Along the diagonal from −5 d (d unit): the box's corners at
     * t = 5 ∓ √3, the small ball at 5 ∓ 0.5, the large at 5 ∓ 1.2, so the
     * solid is [3.8, 4.5] ∪ [5.5, 6.2]: the large ball cuts the corners off,
     * the small one hollows the middle (its normals turned toward the
     * centre).  Along the x axis the box's faces (t = 4, 6) lie inside the
     * large ball: [4, 4.5] ∪ [5.5, 6]. */
    int cube = box(v3(-1, -1, -1), v3(1, 1, 1));
    int small = sphere(v3(0, 0, 0), 0.5);
    int hollow = csg(CSG_DIFFERENCE, cube, small);
    int large = sphere(v3(0, 0, 0), 1.2);
    int node = csg(CSG_INTERSECTION, hollow, large);

    double k = 1 / sqrt(3.0);
    vec3 d = v3(k, k, k);
    span_list l;
    cr_assert(solid_spans(&sc, node, make_ray(v3_scale(d, -5), d), &l, &st));
    cr_assert_eq(l.count, 2);
    assert_end(l.s[0].in, 3.8, v3_neg(d), large);
    assert_end(l.s[0].out, 4.5, d, small);
    assert_end(l.s[1].in, 5.5, v3_neg(d), small);
    assert_end(l.s[1].out, 6.2, d, large);
    cr_assert_eq(st.c[ST_ISECT_TESTS], 3, "three leaves tested");

    cr_assert(solid_spans(&sc, node, make_ray(v3(-5, 0, 0), v3(1, 0, 0)), &l, &st));
    cr_assert_eq(l.count, 2);
    assert_end(l.s[0].in, 4, v3(-1, 0, 0), cube);
    assert_end(l.s[0].out, 4.5, v3(1, 0, 0), small);
    assert_end(l.s[1].in, 5.5, v3(-1, 0, 0), small);
    assert_end(l.s[1].out, 6, v3(1, 0, 0), cube);

    hit h = nearest(node, make_ray(v3(-5, 0, 0), v3(1, 0, 0)), 4.2, INFINITY);
    cr_assert_float_eq(h.t, 4.5, EPS);
    assert_vec3_eq(h.n, v3(1, 0, 0));
}

Test(solid, union_of_overlapping_spheres_is_one_span)
{
    /* Radius 1 about x = 0 and x = 1: along x from −5, [4, 5] ∪ [5, 7]
     * overlap in [5, 6]: one span [4, 7]. */
    int a = sphere(v3(0, 0, 0), 1), b = sphere(v3(1, 0, 0), 1);
    int u = csg(CSG_UNION, a, b);
    span_list l;
    cr_assert(solid_spans(&sc, u, make_ray(v3(-5, 0, 0), v3(1, 0, 0)), &l, &st));
    cr_assert_eq(l.count, 1);
    assert_end(l.s[0].in, 4, v3(-1, 0, 0), a);
    assert_end(l.s[0].out, 7, v3(1, 0, 0), b);
}

Test(solid, union_with_a_missed_left_operand_is_the_right)
{
    int far = sphere(v3(0, 50, 0), 1), b = sphere(v3(0, 0, 0), 1);
    int u = csg(CSG_UNION, far, b);
    hit h = nearest(u, make_ray(v3(-5, 0, 0), v3(1, 0, 0)), 0, INFINITY);
    cr_assert_float_eq(h.t, 4.0, EPS);
    cr_assert_eq(h.prim, b);
}

Test(solid, empty_left_operand_skips_the_right)
{
    /* An intersection or difference is empty where its left operand is, so
     * the right one is not tested: one intersection test, not two. */
    int far = sphere(v3(0, 50, 0), 1), b = sphere(v3(0, 0, 0), 1);
    int n = csg(CSG_INTERSECTION, far, b);
    span_list l;
    cr_assert_not(solid_spans(&sc, n, make_ray(v3(-5, 0, 0), v3(1, 0, 0)), &l, &st));
    cr_assert_eq(l.count, 0);
    cr_assert_eq(st.c[ST_ISECT_TESTS], 1);
    int d = csg(CSG_DIFFERENCE, far, b);
    cr_assert_not(solid_spans(&sc, d, make_ray(v3(-5, 0, 0), v3(1, 0, 0)), &l, &st));
    cr_assert_eq(st.c[ST_ISECT_TESTS], 2);
}

Test(solid, long_union_keeps_the_nearest_spans)
{
    /* 17 unit spheres at x = 0, 3, 6, ..., 48, joined by a chain of unions:
     * along x from −5 there are 17 disjoint spans, one more than a list
     * holds; the farthest is dropped and the overflow flag set, and the
     * nearest hit is unaffected. */
    int node = sphere(v3(0, 0, 0), 1);
    for (int k = 1; k <= SOLID_MAX_SPANS; k++)
        node = csg(CSG_UNION, node, sphere(v3(3.0 * k, 0, 0), 1));
    ray r = make_ray(v3(-5, 0, 0), v3(1, 0, 0));
    span_list l;
    cr_assert(solid_spans(&sc, node, r, &l, &st));
    cr_assert_eq(l.count, SOLID_MAX_SPANS);
    cr_assert(l.overflow);
    for (int i = 0; i < l.count; i++) {
        cr_assert_float_eq(l.s[i].in.t, 3.0 * i + 4, EPS);
        cr_assert_float_eq(l.s[i].out.t, 3.0 * i + 6, EPS);
    }
    cr_assert_float_eq(nearest(node, r, 0, INFINITY).t, 4.0, EPS);
}
