/* Stage 02 · Intersections: the box around each primitive
 *
 * Teaches:   a box that holds a primitive costs a few comparisons, and a
 *            ray that misses it needs no intersection test: a sphere lies
 *            within its radius of its centre, a cone in the hull of its two
 *            end discs, a polygon among its vertices
 * Slides:    "Bounding Volumes" (axis-aligned boxes)
 * Builds on: nothing (common/scene.h)
 * New:       bounds_sphere(), bounds_cone(), bounds_polygon()
 */
#include "bounds.h"

SCENE_KIND_BOUNDS(PRIM_SPHERE, bounds_sphere)
SCENE_KIND_BOUNDS(PRIM_CONE, bounds_cone)
SCENE_KIND_BOUNDS(PRIM_POLYGON, bounds_polygon)
SCENE_KIND_BOUNDS(PRIM_PATCH, bounds_polygon)

void bounds_sphere(const scene *s, int index, vec3 *lo, vec3 *hi)
{
    const primitive *p = &s->prims[index];
    scene_box_add_ball(lo, hi, p->u.sphere.center, p->u.sphere.radius);
}

void bounds_cone(const scene *s, int index, vec3 *lo, vec3 *hi)
{
    /* Each end disc lies inside the ball of its radius around its centre,
     * and the cone is the convex hull of its two discs. */
    const primitive *p = &s->prims[index];
    scene_box_add_ball(lo, hi, p->u.cone.base, p->u.cone.base_r);
    scene_box_add_ball(lo, hi, p->u.cone.apex, p->u.cone.apex_r);
}

void bounds_polygon(const scene *s, int index, vec3 *lo, vec3 *hi)
{
    const primitive *p = &s->prims[index];
    for (int k = 0; k < p->u.poly.count; k++)
        scene_box_add_ball(lo, hi, s->verts[p->u.poly.first + k], 0);
}
