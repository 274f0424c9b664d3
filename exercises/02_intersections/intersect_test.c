/* Known answers for intersect.c: scenes built in code, rays whose nearest
 * hit, normals and test counts are worked out by hand. */
#include <criterion/criterion.h>
#include <math.h>
#include <string.h>

#include "02_intersections/intersect.h"
#include "testing.h"

#define EPS 1e-12

static scene s;
static stats st;

static void setup(void)
{
    scene_init(&s);
    memset(&st, 0, sizeof st);
    material m = {.color = {1, 1, 1}, .kd = 1};
    cr_assert_eq(scene_add_material(&s, m), 0);
}

static void teardown(void)
{
    scene_free(&s);
}

static int add_sphere(vec3 c, double r)
{
    primitive p = {.kind = PRIM_SPHERE, .u.sphere = {c, r}};
    return scene_add_prim(&s, p);
}

static int add_cone(vec3 base, double base_r, vec3 apex, double apex_r, bool inside_out)
{
    primitive p = {.kind = PRIM_CONE, .u.cone = {base, apex, base_r, apex_r, inside_out}};
    return scene_add_prim(&s, p);
}

/* A polygon (normals == NULL) or patch of count vertices. */
static int add_poly(const vec3 *verts, const vec3 *normals, int count)
{
    int first = s.nverts;
    for (int i = 0; i < count; i++)
        cr_assert_geq(scene_add_vertex(&s, verts[i], normals ? normals[i] : v3(0, 0, 0)), 0);
    primitive p = {.kind = normals ? PRIM_PATCH : PRIM_POLYGON, .u.poly = {first, count}};
    return scene_add_prim(&s, p);
}

/* The square [−1,1]² in the plane z = z0, counter-clockwise from +z. */
static int add_square(double z0)
{
    vec3 v[] = {{-1, -1, z0}, {1, -1, z0}, {1, 1, z0}, {-1, 1, z0}};
    return add_poly(v, NULL, 4);
}

static int add_triangle(double z0)
{
    vec3 v[] = {{-1, -1, z0}, {1, -1, z0}, {0, 1, z0}};
    return add_poly(v, NULL, 3);
}

TestSuite(intersect, .init = setup, .fini = teardown);

Test(intersect, prepare_fills_planes)
{
    int sq = add_square(-3), tri = add_triangle(-4);
    intersect_prepare(&s);
    cr_assert(s.prims[sq].plane.ready);
    assert_vec3_eq(s.prims[sq].plane.n, v3(0, 0, 1));
    cr_assert_float_eq(s.prims[sq].plane.c, 3.0, EPS);
    cr_assert(s.prims[tri].plane.ready);
    cr_assert_float_eq(s.prims[tri].plane.c, 4.0, EPS);
}

Test(intersect, nearest_of_overlapping_primitives_wins)
{
    /* Down −z from the origin: sphere front at t = 4, triangle at 3.5,
     * square at 3, then a cylinder (axis along x, radius 1 around
     * (·,0,−2)) whose wall is at t = 1.
     * Listed farthest first, so the search must not stop at a first hit. */
    add_sphere(v3(0, 0, -5), 1);
    add_triangle(-3.5);
    int sq = add_square(-3);
    intersect_prepare(&s);
    hit h;
    ray r = make_ray(v3(0, 0, 0), v3(0, 0, -1));
    cr_assert(intersect_nearest(&s, r, 0, INFINITY, &h, &st));
    cr_assert_eq(h.prim, sq);
    cr_assert_float_eq(h.t, 3.0, EPS);
    assert_vec3_eq(h.p, v3(0, 0, -3));
    assert_vec3_eq(h.n, v3(0, 0, 1));
    assert_vec3_eq(h.ns, h.n);
    cr_assert_eq(st.c[ST_ISECT_TESTS], 3, "one test per primitive");

    int cyl = add_cone(v3(-3, 0, -2), 1, v3(3, 0, -2), 1, false);
    cr_assert(intersect_nearest(&s, r, 0, INFINITY, &h, &st));
    cr_assert_eq(h.prim, cyl);
    cr_assert_float_eq(h.t, 1.0, EPS);
    assert_vec3_eq(h.n, v3(0, 0, 1));
    cr_assert_eq(st.c[ST_ISECT_TESTS], 3 + 4);
}

Test(intersect, interval_limits_choose_the_next_surface)
{
    int sph = add_sphere(v3(0, 0, -5), 1);
    int tri = add_triangle(-3.5);
    int sq = add_square(-3);
    intersect_prepare(&s);
    ray r = make_ray(v3(0, 0, 0), v3(0, 0, -1));
    hit h;
    cr_assert(intersect_nearest(&s, r, 3.0, INFINITY, &h, &st), "t_min = 3 skips the square");
    cr_assert_eq(h.prim, tri);
    cr_assert_float_eq(h.t, 3.5, EPS);
    cr_assert(intersect_nearest(&s, r, 3.5, INFINITY, &h, &st));
    cr_assert_eq(h.prim, sph);
    cr_assert_float_eq(h.t, 4.0, EPS);
    assert_vec3_eq(h.n, v3(0, 0, 1));
    cr_assert(intersect_nearest(&s, r, 4.0, INFINITY, &h, &st), "the sphere's back");
    cr_assert_eq(h.prim, sph);
    cr_assert_float_eq(h.t, 6.0, EPS);
    assert_vec3_eq(h.n, v3(0, 0, -1));
    cr_assert_not(intersect_nearest(&s, r, 0, 3.0, &h, &st), "t_max = 3 excludes everything");
    (void)sq;
}

Test(intersect, miss_leaves_hit_alone)
{
    add_sphere(v3(0, 0, -5), 1);
    add_square(-3);
    add_cone(v3(-3, 0, -2), 1, v3(3, 0, -2), 1, false);
    intersect_prepare(&s);
    hit h, before;
    memset(&h, 0x5a, sizeof h);
    before = h;
    cr_assert_not(intersect_nearest(&s, make_ray(v3(0, 0, 0), v3(0, 0, 1)), 0, INFINITY, &h, &st));
    cr_assert(memcmp(&h, &before, sizeof h) == 0);
    cr_assert_eq(st.c[ST_ISECT_TESTS], 3);
}

Test(intersect, direction_need_not_be_unit)
{
    int sq = add_square(-3);
    intersect_prepare(&s);
    hit h;
    cr_assert(intersect_nearest(&s, make_ray(v3(0, 0, 0), v3(0, 0, -2)), 0, INFINITY, &h, &st));
    cr_assert_eq(h.prim, sq);
    cr_assert_float_eq(h.t, 1.5, EPS);
    assert_vec3_eq(h.p, v3(0, 0, -3));
}

Test(intersect, normals_per_kind_are_geometric_and_unit)
{
    /* Sphere centre (3,0,−5) R 1 from (3.6,0,0) down −z: chord half-length
     * 0.8, t = 4.2, n = (0.6, 0, 0.8).  Clockwise square at z = −3 seen from
     * x = −3: n = (0,0,−1) although the ray comes from +z (not flipped). */
    int sph = add_sphere(v3(3, 0, -5), 1);
    vec3 cw[] = {{-4, 1, -3}, {-2, 1, -3}, {-2, -1, -3}, {-4, -1, -3}};
    int sq = add_poly(cw, NULL, 4);
    /* Cone along y from (6,0,0) r 1 to (6,1,0) r 0; from (6,0.5,−5) along
     * +z: z = −0.5 at t = 4.5, n = (0,1,−1)/√2. */
    int cn = add_cone(v3(6, 0, 0), 1, v3(6, 1, 0), 0, false);
    intersect_prepare(&s);
    hit h;
    cr_assert(intersect_nearest(&s, make_ray(v3(3.6, 0, 0), v3(0, 0, -1)), 0, INFINITY, &h, &st));
    cr_assert_eq(h.prim, sph);
    cr_assert_float_eq(h.t, 4.2, EPS);
    assert_vec3_eq(h.n, v3(0.6, 0, 0.8));
    assert_vec3_eq(h.ns, h.n);
    cr_assert(intersect_nearest(&s, make_ray(v3(-3, 0, 0), v3(0, 0, -1)), 0, INFINITY, &h, &st));
    cr_assert_eq(h.prim, sq);
    assert_vec3_eq(h.n, v3(0, 0, -1));
    cr_assert(intersect_nearest(&s, make_ray(v3(6, 0.5, -5), v3(0, 0, 1)), 0, INFINITY, &h, &st));
    cr_assert_eq(h.prim, cn);
    cr_assert_float_eq(h.t, 4.5, EPS);
    double k = 1 / sqrt(2.0);
    assert_vec3_eq(h.n, v3(0, k, -k));
    cr_assert_float_eq(v3_length(h.n), 1.0, EPS);
}

Test(intersect, inside_out_cone_normal_points_in)
{
    int cyl = add_cone(v3(0, 0, -2), 1, v3(0, 0, 2), 1, true);
    hit h;
    /* From the axis along +x: the wall at (1,0,0), whose visible (inner)
     * side faces the axis. */
    cr_assert(intersect_nearest(&s, make_ray(v3(0, 0, 0), v3(1, 0, 0)), 0, INFINITY, &h, &st));
    cr_assert_eq(h.prim, cyl);
    cr_assert_float_eq(h.t, 1.0, EPS);
    assert_vec3_eq(h.n, v3(-1, 0, 0));
}

Test(intersect, concave_polygon_notch_shows_what_is_behind)
{
    /* The L [0,2]² minus [1,2]² in z = −2, a sphere behind it at z = −10. */
    vec3 l[] = {{0, 0, -2}, {2, 0, -2}, {2, 1, -2}, {1, 1, -2}, {1, 2, -2}, {0, 2, -2}};
    int poly = add_poly(l, NULL, 6);
    int sph = add_sphere(v3(1.5, 1.5, -10), 1);
    intersect_prepare(&s);
    hit h;
    cr_assert(intersect_nearest(&s, make_ray(v3(1.5, 1.5, 0), v3(0, 0, -1)), 0, INFINITY, &h, &st));
    cr_assert_eq(h.prim, sph, "through the notch");
    cr_assert_float_eq(h.t, 9.0, EPS);
    cr_assert(intersect_nearest(&s, make_ray(v3(1.5, 0.5, 0), v3(0, 0, -1)), 0, INFINITY, &h, &st));
    cr_assert_eq(h.prim, poly, "the arm");
    cr_assert_float_eq(h.t, 2.0, EPS);
}

Test(intersect, degenerate_polygons_never_hit)
{
    vec3 line[] = {{-1, 0, -2}, {0, 0, -2}, {1, 0, -2}};
    vec3 line4[] = {{-1, 0, -3}, {0, 0, -3}, {1, 0, -3}, {2, 0, -3}};
    int a = add_poly(line, NULL, 3), b = add_poly(line4, NULL, 4);
    intersect_prepare(&s);
    cr_assert_not(s.prims[a].plane.ready);
    cr_assert_not(s.prims[b].plane.ready);
    hit h;
    cr_assert_not(intersect_nearest(&s, make_ray(v3(0, 0, 0), v3(0, 0, -1)), 0, INFINITY, &h, &st));
    cr_assert_not(intersect_any(&s, make_ray(v3(0, 0, 0), v3(0, 0, -1)), 0, INFINITY, &st));
}

/* A patch triangle in z = −2: a = (0,0), b = (1,0), c = (0,1) with normals
 * (0,0,1), (1,0,0), (0,1,0). */
static int add_patch_triangle(void)
{
    vec3 v[] = {{0, 0, -2}, {1, 0, -2}, {0, 1, -2}};
    vec3 n[] = {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}};
    return add_poly(v, n, 3);
}

Test(intersect, patch_triangle_normal_at_vertices)
{
    int pp = add_patch_triangle();
    intersect_prepare(&s);
    hit h;
    cr_assert(intersect_nearest(&s, make_ray(v3(0, 0, 0), v3(0, 0, -1)), 0, INFINITY, &h, &st));
    cr_assert_eq(h.prim, pp);
    assert_vec3_eq(h.n, v3(0, 0, 1));
    assert_vec3_eq(h.ns, v3(0, 0, 1));
    cr_assert(intersect_nearest(&s, make_ray(v3(1, 0, 0), v3(0, 0, -1)), 0, INFINITY, &h, &st));
    assert_vec3_eq(h.ns, v3(1, 0, 0));
    assert_vec3_eq(h.n, v3(0, 0, 1));
    cr_assert(intersect_nearest(&s, make_ray(v3(0, 1, 0), v3(0, 0, -1)), 0, INFINITY, &h, &st));
    assert_vec3_eq(h.ns, v3(0, 1, 0));
}

Test(intersect, patch_triangle_normal_interpolated)
{
    add_patch_triangle();
    intersect_prepare(&s);
    hit h;
    /* At the centroid: the average (1,1,1)/3, normalised (1,1,1)/√3. */
    cr_assert(intersect_nearest(&s, make_ray(v3(1.0 / 3, 1.0 / 3, 0), v3(0, 0, -1)), 0, INFINITY, &h, &st));
    double k = 1 / sqrt(3.0);
    assert_vec3_eq(h.ns, v3(k, k, k));
    /* At (0.5, 0.25): weights a 0.25, b 0.5, c 0.25: (0.5, 0.25, 0.25)/√0.375. */
    cr_assert(intersect_nearest(&s, make_ray(v3(0.5, 0.25, 0), v3(0, 0, -1)), 0, INFINITY, &h, &st));
    double n = sqrt(0.375);
    assert_vec3_eq(h.ns, v3(0.5 / n, 0.25 / n, 0.25 / n));
}

Test(intersect, patch_quad_uses_its_fan_triangles)
{
    /* The unit square in z = −2, vertices v0..v3 = (0,0), (1,0), (1,1),
     * (0,1), normals (0,0,1), (1,0,0), (0,1,0), (−1,0,0).  Fan triangles
     * (v0,v1,v2) and (v0,v2,v3). */
    vec3 v[] = {{0, 0, -2}, {1, 0, -2}, {1, 1, -2}, {0, 1, -2}};
    vec3 nv[] = {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}};
    int pp = add_poly(v, nv, 4);
    intersect_prepare(&s);
    hit h;
    double n = sqrt(0.375);
    /* (0.75, 0.25) in (v0,v1,v2): p = β (1,0) + γ (1,1), γ = 0.25,
     * β = 0.5; weights 0.25, 0.5, 0.25: (0.5, 0.25, 0.25)/√0.375. */
    cr_assert(intersect_nearest(&s, make_ray(v3(0.75, 0.25, 0), v3(0, 0, -1)), 0, INFINITY, &h, &st));
    cr_assert_eq(h.prim, pp);
    assert_vec3_eq(h.n, v3(0, 0, 1));
    assert_vec3_eq(h.ns, v3(0.5 / n, 0.25 / n, 0.25 / n));
    /* (0.25, 0.75) in (v0,v2,v3): p = β (1,1) + γ (0,1), β = 0.25,
     * γ = 0.5; weights 0.25, 0.25, 0.5: (−0.5, 0.25, 0.25)/√0.375. */
    cr_assert(intersect_nearest(&s, make_ray(v3(0.25, 0.75, 0), v3(0, 0, -1)), 0, INFINITY, &h, &st));
    assert_vec3_eq(h.ns, v3(-0.5 / n, 0.25 / n, 0.25 / n));
    /* At the vertex v2 its own normal (v2: the half-open crossings rule
     * gives a square its top and right edges, not the bottom and left). */
    cr_assert(intersect_nearest(&s, make_ray(v3(1, 1, 0), v3(0, 0, -1)), 0, INFINITY, &h, &st));
    assert_vec3_eq(h.ns, v3(0, 1, 0));
    /* The centre lies on the diagonal v0 v2: (n0 + n2)/√2 from either side. */
    cr_assert(intersect_nearest(&s, make_ray(v3(0.5, 0.5, 0), v3(0, 0, -1)), 0, INFINITY, &h, &st));
    double k = 1 / sqrt(2.0);
    assert_vec3_eq(h.ns, v3(0, k, k));
}

Test(intersect, polygon_shading_normal_is_geometric)
{
    int tri = add_triangle(-3);
    intersect_prepare(&s);
    hit h;
    cr_assert(intersect_nearest(&s, make_ray(v3(0, 0, 0), v3(0, 0, -1)), 0, INFINITY, &h, &st));
    cr_assert_eq(h.prim, tri);
    assert_vec3_eq(h.n, v3(0, 0, 1));
    assert_vec3_eq(h.ns, v3(0, 0, 1));
}

Test(intersect, any_stops_at_the_first_hit)
{
    /* Three blockers along −z; the first listed is hit, so one test. */
    add_sphere(v3(0, 0, -5), 1);
    add_square(-3);
    add_triangle(-4);
    intersect_prepare(&s);
    cr_assert(intersect_any(&s, make_ray(v3(0, 0, 0), v3(0, 0, -1)), 0, INFINITY, &st));
    cr_assert_eq(st.c[ST_ISECT_TESTS], 1);
}

Test(intersect, any_respects_the_interval)
{
    add_sphere(v3(0, 0, -5), 1); /* t = 4 and 6 */
    add_square(-3);              /* t = 3 */
    intersect_prepare(&s);
    ray r = make_ray(v3(0, 0, 0), v3(0, 0, -1));
    cr_assert_not(intersect_any(&s, r, 0, 3.0, &st), "a light at distance 3: nothing in between");
    cr_assert_eq(st.c[ST_ISECT_TESTS], 2, "a miss tests every primitive");
    cr_assert(intersect_any(&s, r, 0, 3.0 + 1e-9, &st));
    cr_assert(intersect_any(&s, r, 3.0, 4.0 + 1e-9, &st), "only the sphere's front");
    cr_assert_not(intersect_any(&s, r, 6.0, INFINITY, &st), "everything is behind");
    cr_assert_not(intersect_any(&s, make_ray(v3(0, 0, 0), v3(0, 1, 0)), 0, INFINITY, &st));
}
