/* Known answers for bounds.c: the box of a sphere, a cone (its two end
 * discs in their balls), a polygon, a patch and a glTF triangle (their
 * vertices), and the scene model's box of a scene of all of them, which
 * stage 04's shadow bias is sized by. */
#include <criterion/criterion.h>
#include <math.h>
#include <string.h>

#include "02_intersections/bounds.h"
#include "testing.h"

/* A polygon of the vertices v[0 .. n-1]. */
static int add_polygon(scene *s, prim_kind kind, const vec3 *v, int n)
{
    int first = s->nverts;
    for (int k = 0; k < n; k++)
        cr_assert_geq(scene_add_vertex(s, v[k], v3(0, 0, 1)), 0);
    return scene_add_prim(s, (primitive){.kind = kind, .u.poly = {first, n}});
}

Test(bounds, a_sphere_is_its_centre_plus_or_minus_its_radius)
{
    scene s;
    scene_init(&s);
    scene_add_prim(&s, (primitive){.kind = PRIM_SPHERE, .u.sphere = {{10, -1, 0.5}, 2}});
    vec3 lo, hi;
    scene_prim_bounds(&s, 0, &lo, &hi);
    assert_box_eq(lo, hi, v3(8, -3, -1.5), v3(12, 1, 2.5));
    scene_free(&s);
}

Test(bounds, a_cone_lies_in_the_balls_of_its_end_discs)
{
    /* base (0 0 0) radius 2, apex (0 5 0) radius 0.5: the discs' balls */
    scene s;
    scene_init(&s);
    scene_add_prim(&s, (primitive){.kind = PRIM_CONE, .u.cone = {{0, 0, 0}, {0, 5, 0}, 2, 0.5, false}});
    vec3 lo, hi;
    scene_prim_bounds(&s, 0, &lo, &hi);
    assert_box_eq(lo, hi, v3(-2, -2, -2), v3(2, 5.5, 2));
    /* a cylinder along x: radius 1 at both ends */
    scene_add_prim(&s, (primitive){.kind = PRIM_CONE, .u.cone = {{-3, 0, 0}, {4, 0, 0}, 1, 1, false}});
    scene_prim_bounds(&s, 1, &lo, &hi);
    assert_box_eq(lo, hi, v3(-4, -1, -1), v3(5, 1, 1));
    scene_free(&s);
}

Test(bounds, polygons_patches_and_gltf_triangles_are_their_vertices)
{
    scene s;
    scene_init(&s);
    cr_assert_geq(scene_add_vertex(&s, v3(9, 9, 9), v3(0, 0, 1)), 0); /* no primitive's */
    const vec3 quad[4] = {{-7, 0, 0}, {0, 0, -9}, {0, 8, 0}, {1, 1, 1}}, tri[3] = {{1, 2, 3}, {-1, 5, 0}, {0, 0, 7}};
    add_polygon(&s, PRIM_POLYGON, quad, 4);
    add_polygon(&s, PRIM_PATCH, tri, 3);
    vec3 lo, hi;
    scene_prim_bounds(&s, 0, &lo, &hi);
    assert_box_eq(lo, hi, v3(-7, 0, -9), v3(1, 8, 1));
    scene_prim_bounds(&s, 1, &lo, &hi);
    assert_box_eq(lo, hi, v3(-1, 0, 0), v3(1, 5, 7));
    /* a glTF triangle is stored as a patch of three (u.poly); stage 07
     * bounds it by bounds_polygon */
    vec3 mlo = v3(INFINITY, INFINITY, INFINITY), mhi = v3(-INFINITY, -INFINITY, -INFINITY);
    s.prims[1].kind = PRIM_MESH;
    bounds_polygon(&s, 1, &mlo, &mhi);
    assert_box_eq(mlo, mhi, v3(-1, 0, 0), v3(1, 5, 7));
    scene_free(&s);
}

Test(bounds, the_scene_s_box_holds_every_primitive)
{
    scene s;
    scene_init(&s);
    vec3 lo, hi;
    scene_bounds(&s, &lo, &hi);
    cr_assert(lo.x > hi.x && lo.y > hi.y && lo.z > hi.z, "an empty scene has an empty box");
    /* s 10 0 0 1; c 0 0 0 2 0 5 0 0.5; p 3 (-7 0 0) (0 0 -9) (0 8 0) */
    scene_add_prim(&s, (primitive){.kind = PRIM_SPHERE, .u.sphere = {{10, 0, 0}, 1}});
    scene_add_prim(&s, (primitive){.kind = PRIM_CONE, .u.cone = {{0, 0, 0}, {0, 5, 0}, 2, 0.5, false}});
    const vec3 tri[3] = {{-7, 0, 0}, {0, 0, -9}, {0, 8, 0}};
    add_polygon(&s, PRIM_POLYGON, tri, 3);
    scene_bounds(&s, &lo, &hi);
    assert_box_eq(lo, hi, v3(-7, -2, -9), v3(11, 8, 2));
    /* each primitive's box lies inside it */
    for (int i = 0; i < s.nprims; i++) {
        vec3 a, z;
        scene_prim_bounds(&s, i, &a, &z);
        cr_assert(a.x >= lo.x && a.y >= lo.y && a.z >= lo.z && z.x <= hi.x && z.y <= hi.y && z.z <= hi.z, "%d", i);
    }
    scene_free(&s);
}
