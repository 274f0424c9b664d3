/* Known answers for polygon.c: planes by Newell's method and the crossings
 * test on convex, concave and self-intersecting outlines, worked out by hand. */
#include <criterion/criterion.h>
#include <math.h>

#include "02_intersections/polygon.h"
#include "testing.h"

#define EPS 1e-12
#define SENTINEL 42.0 /* what *t holds before a call that must not write it */
#define PI 3.14159265358979323846

/* Shoots from (x, y, 1) down −z onto a polygon in z = 0 (n = (0,0,1),
 * c = 0, drop z): the hit, if any, is at t = 1 and the point (x, y, 0). */
static bool shoot_down(const vec3 *verts, int count, double x, double y)
{
    double t = SENTINEL;
    bool hit = polygon_intersect(verts, count, v3(0, 0, 1), 0, 2, make_ray(v3(x, y, 1), v3(0, 0, -1)), 0, INFINITY,
                                 &t);
    cr_assert(hit ? t == 1.0 : t == SENTINEL, "t = %.17g", t);
    return hit;
}

/* Prepares the polygon made of the given vertices in a scratch scene. */
static primitive prepare(const vec3 *verts, int count)
{
    scene s;
    scene_init(&s);
    for (int i = 0; i < count; i++)
        cr_assert_geq(scene_add_vertex(&s, verts[i], v3(0, 0, 0)), 0);
    primitive p = {.kind = PRIM_POLYGON, .u.poly = {.first = 0, .count = count}};
    polygon_prepare(&s, &p);
    scene_free(&s);
    return p;
}

/* An L: the square [0,2]² without its notch [1,2] × [1,2], counter-clockwise. */
static const vec3 L_SHAPE[] = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};

Test(polygon, prepare_square_plane)
{
    /* Counter-clockwise seen from +z, in z = −3: n = (0,0,1), c = −n·p = 3. */
    vec3 sq[] = {{-1, -1, -3}, {1, -1, -3}, {1, 1, -3}, {-1, 1, -3}};
    primitive p = prepare(sq, 4);
    cr_assert(p.plane.ready);
    cr_assert_float_eq(p.plane.n.x, 0.0, EPS);
    cr_assert_float_eq(p.plane.n.y, 0.0, EPS);
    cr_assert_float_eq(p.plane.n.z, 1.0, EPS);
    cr_assert_float_eq(p.plane.c, 3.0, EPS);
    cr_assert_eq(p.plane.drop_axis, 2);
}

Test(polygon, prepare_clockwise_flips_normal)
{
    vec3 sq[] = {{-1, 1, -3}, {1, 1, -3}, {1, -1, -3}, {-1, -1, -3}};
    primitive p = prepare(sq, 4);
    cr_assert(p.plane.ready);
    cr_assert_float_eq(p.plane.n.z, -1.0, EPS);
    cr_assert_float_eq(p.plane.c, -3.0, EPS);
}

Test(polygon, prepare_tilted_triangle)
{
    /* The plane x + y + z = 1: Newell gives (1,1,1) (twice the area √3/2 is
     * √3), so n = (1,1,1)/√3 and c = −1/√3. */
    vec3 tri[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    primitive p = prepare(tri, 3);
    double k = 1 / sqrt(3.0);
    cr_assert(p.plane.ready);
    cr_assert_float_eq(p.plane.n.x, k, EPS);
    cr_assert_float_eq(p.plane.n.y, k, EPS);
    cr_assert_float_eq(p.plane.n.z, k, EPS);
    cr_assert_float_eq(p.plane.c, -k, EPS);
}

Test(polygon, prepare_concave_in_x_plane)
{
    /* The L turned into the plane x = 4 (y → z, x → y), counter-clockwise
     * seen from +x: n = (1,0,0), c = −4, drop x. */
    vec3 l[6];
    for (int i = 0; i < 6; i++)
        l[i] = v3(4, L_SHAPE[i].x, L_SHAPE[i].y);
    primitive p = prepare(l, 6);
    cr_assert(p.plane.ready);
    cr_assert_float_eq(p.plane.n.x, 1.0, EPS);
    cr_assert_float_eq(p.plane.c, -4.0, EPS);
    cr_assert_eq(p.plane.drop_axis, 0);
}

Test(polygon, prepare_degenerate_is_not_ready)
{
    vec3 line[] = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}};
    cr_assert_not(prepare(line, 4).plane.ready, "collinear vertices");
    vec3 point[] = {{1, 2, 3}, {1, 2, 3}, {1, 2, 3}};
    cr_assert_not(prepare(point, 3).plane.ready, "one point three times");
    /* Out and back along one segment: its two halves' areas cancel. */
    vec3 there_and_back[] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 0, 0}};
    cr_assert_not(prepare(there_and_back, 4).plane.ready, "zero area, four vertices");
    /* Collinear in exact arithmetic, o, o + d/3, o + 3.7 d, but not in
     * doubles: rounding leaves a Newell vector of about 2e-16, which must
     * count as zero area too rather than give a random normal. */
    vec3 o = v3(0.1, 0.7, 1.3), d = v3(0.3, 0.11, 0.7);
    vec3 rounded[] = {o, v3_add(o, v3_scale(d, 1.0 / 3)), v3_add(o, v3_scale(d, 3.7))};
    cr_assert_not(prepare(rounded, 3).plane.ready, "collinear up to rounding");
}

Test(polygon, convex_hit_and_miss)
{
    vec3 sq[] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    cr_assert(shoot_down(sq, 4, 0.5, 0.5));
    cr_assert(shoot_down(sq, 4, 0.01, 0.99));
    cr_assert_not(shoot_down(sq, 4, 1.5, 0.5));
    cr_assert_not(shoot_down(sq, 4, 0.5, -0.01));
    cr_assert_not(shoot_down(sq, 4, -3, 0.5), "left of the square, on the line through an edge pair");
}

Test(polygon, clockwise_order_changes_nothing)
{
    vec3 sq[] = {{0, 1, 0}, {1, 1, 0}, {1, 0, 0}, {0, 0, 0}};
    cr_assert(shoot_down(sq, 4, 0.5, 0.5));
    cr_assert_not(shoot_down(sq, 4, 1.5, 0.5));
}

Test(polygon, concave_L_notch_misses_arms_hit)
{
    cr_assert_not(shoot_down(L_SHAPE, 6, 1.5, 1.5), "the notch");
    cr_assert(shoot_down(L_SHAPE, 6, 1.5, 0.5), "the right arm");
    cr_assert(shoot_down(L_SHAPE, 6, 0.5, 1.5), "the upper arm");
    cr_assert(shoot_down(L_SHAPE, 6, 0.5, 0.5), "the corner");
    cr_assert_not(shoot_down(L_SHAPE, 6, 2.5, 0.5), "beside the right arm");
    cr_assert_not(shoot_down(L_SHAPE, 6, 1.5, 1.0 + 1e-9), "just inside the notch");
}

/* A five-pointed star outline of 10 vertices: tips at radius 1 at angles
 * 90° + 72° k, inner corners at radius 0.4 between them. */
static void star(vec3 out[10])
{
    for (int i = 0; i < 10; i++) {
        double a = (90 + 36 * i) * PI / 180, r = i % 2 ? 0.4 : 1.0;
        out[i] = v3(r * cos(a), r * sin(a), 0);
    }
}

Test(polygon, concave_star)
{
    vec3 s[10];
    star(s);
    cr_assert(shoot_down(s, 10, 0, 0), "the centre");
    cr_assert(shoot_down(s, 10, 0, 0.9), "the top tip");
    cr_assert(shoot_down(s, 10, 0.9 * cos(162 * PI / 180), 0.9 * sin(162 * PI / 180)), "the upper left tip");
    /* Radius 0.6 along an inner corner's direction is the gap between two
     * tips: the arms' edges leave the corner at 0.4 outward. */
    cr_assert_not(shoot_down(s, 10, 0.6 * cos(126 * PI / 180), 0.6 * sin(126 * PI / 180)), "a notch");
    cr_assert_not(shoot_down(s, 10, 0.6 * cos(270 * PI / 180), 0.6 * sin(270 * PI / 180)), "the bottom notch");
    cr_assert_not(shoot_down(s, 10, 0, 1.01), "above the top tip");
}

Test(polygon, self_intersecting_pentagram_follows_even_odd)
{
    /* The five tips joined in star order (every second one): a ray from the
     * centre crosses two edges, so by the even–odd rule the inner pentagon
     * is outside, while the points of the star are inside. */
    vec3 p[5];
    for (int i = 0; i < 5; i++) {
        double a = (90 + 144 * i) * PI / 180;
        p[i] = v3(cos(a), sin(a), 0);
    }
    cr_assert_not(shoot_down(p, 5, 0, 0), "the centre");
    cr_assert(shoot_down(p, 5, 0, 0.8), "the top point");
    cr_assert_not(shoot_down(p, 5, 0, 1.01), "above the top point");
}

Test(polygon, shared_edge_counts_once)
{
    /* Two unit squares side by side share the edge x = 1, two stacked ones
     * the edge y = 1: a point on it is in exactly one of each pair. */
    vec3 left[] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    vec3 right[] = {{1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}};
    vec3 top[] = {{0, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
    cr_assert_eq(shoot_down(left, 4, 1, 0.5) + shoot_down(right, 4, 1, 0.5), 1);
    cr_assert_eq(shoot_down(left, 4, 0.5, 1) + shoot_down(top, 4, 0.5, 1), 1);

    /* Four squares around the corner (1, 1): it belongs to exactly one. */
    vec3 diag[] = {{1, 1, 0}, {2, 1, 0}, {2, 2, 0}, {1, 2, 0}};
    int n = shoot_down(left, 4, 1, 1) + shoot_down(right, 4, 1, 1) + shoot_down(top, 4, 1, 1) +
            shoot_down(diag, 4, 1, 1);
    cr_assert_eq(n, 1, "the shared corner is in %d squares", n);
}

Test(polygon, shared_slanted_edge_counts_once)
{
    /* Two quads sharing the slanted edge from (1,0) to (0.7,1), traversed in
     * opposite directions; points along it (not exactly representable) land
     * in exactly one, and a point just to either side in its own quad. */
    vec3 a[] = {{0, 0, 0}, {1, 0, 0}, {0.7, 1, 0}, {0, 1, 0}};
    vec3 b[] = {{1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0.7, 1, 0}};
    for (int i = 1; i < 1000; i++) {
        double s = i / 1000.0, x = 1 - 0.3 * s;
        int n = shoot_down(a, 4, x, s) + shoot_down(b, 4, x, s);
        cr_assert_eq(n, 1, "the point (%.17g, %.17g) is in %d quads", x, s, n);
    }
    cr_assert(shoot_down(a, 4, 0.85 - 1e-6, 0.5));
    cr_assert(shoot_down(b, 4, 0.85 + 1e-6, 0.5));
}

Test(polygon, plane_and_projection_from_other_axes)
{
    /* The L in the plane x = 4 (drop x), seen along −x from (10, u, v): t = 6. */
    vec3 l[6];
    for (int i = 0; i < 6; i++)
        l[i] = v3(4, L_SHAPE[i].x, L_SHAPE[i].y);
    double t = SENTINEL;
    cr_assert(polygon_intersect(l, 6, v3(1, 0, 0), -4, 0, make_ray(v3(10, 1.5, 0.5), v3(-1, 0, 0)), 0, INFINITY,
                                &t));
    cr_assert_float_eq(t, 6.0, EPS);
    cr_assert_not(polygon_intersect(l, 6, v3(1, 0, 0), -4, 0, make_ray(v3(10, 1.5, 1.5), v3(-1, 0, 0)), 0,
                                    INFINITY, &t),
                  "the notch");
    /* The L in the plane y = −1 (drop y), vertices (x, −1, z) with z = L's y. */
    for (int i = 0; i < 6; i++)
        l[i] = v3(L_SHAPE[i].x, -1, L_SHAPE[i].y);
    t = SENTINEL;
    cr_assert(polygon_intersect(l, 6, v3(0, -1, 0), -1, 1, make_ray(v3(0.5, 1, 1.5), v3(0, -1, 0)), 0, INFINITY,
                                &t));
    cr_assert_float_eq(t, 2.0, EPS);
    cr_assert_not(polygon_intersect(l, 6, v3(0, -1, 0), -1, 1, make_ray(v3(1.5, 1, 1.5), v3(0, -1, 0)), 0,
                                    INFINITY, &t),
                  "the notch");
}

Test(polygon, oblique_ray_onto_prepared_plane)
{
    /* The square [−1,1]² in z = −3 as prepared, from the origin along
     * (0.6, 0, −0.8): z = −3 at t = 3.75, the point (2.25, 0, −3), outside;
     * along (0.2, 0.2, −1) (not unit): t = 3, the point (0.6, 0.6, −3), inside. */
    vec3 sq[] = {{-1, -1, -3}, {1, -1, -3}, {1, 1, -3}, {-1, 1, -3}};
    primitive p = prepare(sq, 4);
    double t = SENTINEL;
    cr_assert_not(polygon_intersect(sq, 4, p.plane.n, p.plane.c, p.plane.drop_axis,
                                    make_ray(v3(0, 0, 0), v3(0.6, 0, -0.8)), 0, INFINITY, &t));
    cr_assert_eq(t, SENTINEL);
    cr_assert(polygon_intersect(sq, 4, p.plane.n, p.plane.c, p.plane.drop_axis,
                                make_ray(v3(0, 0, 0), v3(0.2, 0.2, -1)), 0, INFINITY, &t));
    cr_assert_float_eq(t, 3.0, EPS);
}

Test(polygon, parallel_in_plane_and_behind_miss)
{
    vec3 sq[] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    double t = SENTINEL;
    vec3 n = v3(0, 0, 1);
    cr_assert_not(polygon_intersect(sq, 4, n, 0, 2, make_ray(v3(0.5, 0.5, 1), v3(1, 0, 0)), 0, INFINITY, &t),
                  "parallel");
    cr_assert_not(polygon_intersect(sq, 4, n, 0, 2, make_ray(v3(-1, 0.5, 0), v3(1, 0, 0)), 0, INFINITY, &t),
                  "in the plane, across the square");
    cr_assert_not(polygon_intersect(sq, 4, n, 0, 2, make_ray(v3(0.5, 0.5, 1), v3(0, 0, 1)), 0, INFINITY, &t),
                  "behind");
    cr_assert_eq(t, SENTINEL);
}

Test(polygon, interval_is_open)
{
    vec3 sq[] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    ray r = make_ray(v3(0.5, 0.5, 1), v3(0, 0, -1)); /* t = 1 */
    double t = SENTINEL;
    cr_assert_not(polygon_intersect(sq, 4, v3(0, 0, 1), 0, 2, r, 0, 1.0, &t));
    cr_assert_not(polygon_intersect(sq, 4, v3(0, 0, 1), 0, 2, r, 1.0, INFINITY, &t));
    cr_assert_eq(t, SENTINEL);
    cr_assert(polygon_intersect(sq, 4, v3(0, 0, 1), 0, 2, r, 0.5, 1.0 + 1e-9, &t));
    cr_assert_float_eq(t, 1.0, EPS);
}
