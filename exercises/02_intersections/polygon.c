/* Stage 02 · Intersections: the polygon
 *
 * Teaches:   a point of the polygon's plane is inside when a ray from it
 *            crosses the outline an odd number of times, counted in 2D
 * Slides:    "Computing Intersections", "Ray Tracing a Polygon"
 * Sources:   not in the lecture: the crossings test of E. Haines, Point in
 *            Polygon Strategies, Graphics Gems IV (1994)
 * Builds on: plane.c (plane_intersect)
 * New:       polygon_prepare(), polygon_intersect()
 */
#include "polygon.h"

#include <assert.h>

#include "02_intersections/plane.h"

/* A polygon is degenerate when twice its area is at most this fraction of
 * its size squared (a sliver 10^12 times longer than wide). */
static const double DEGENERATE_AREA = 1e-12;

/* Newell's method: the vector whose components are twice the areas of the
 * polygon's projections onto the yz, zx and xy planes.  It is normal to the
 * polygon, points to the side from which the vertices run counter-clockwise,
 * and its length is twice the area; for a non-planar polygon it is the
 * normal of the best-fitting plane.  Vertices are taken relative to the first
 * one, which changes nothing in exact arithmetic and keeps the sums small. */
static vec3 newell_normal(const vec3 *verts, int count)
{
    /* TODO 2.5: Newell's normal, one term per edge (i, i+1) */
    return v3(0, 0, 1);
}

void polygon_prepare(const scene *s, primitive *p)
{
    assert(p->kind == PRIM_POLYGON || p->kind == PRIM_PATCH || p->kind == PRIM_MESH);
    const vec3 *verts = s->verts + p->u.poly.first;
    int count = p->u.poly.count;
    assert(count >= 3);

    /* The size of the polygon (its largest distance from vertex 0) and its
     * centroid, through which the plane passes. */
    double size2 = 0;
    vec3 centroid = {0, 0, 0};
    for (int i = 0; i < count; i++) {
        double d2 = v3_length2(v3_sub(verts[i], verts[0]));
        size2 = d2 > size2 ? d2 : size2;
        centroid = v3_add(centroid, verts[i]);
    }
    centroid = v3_scale(centroid, 1.0 / count);

    vec3 area2 = newell_normal(verts, count);
    double len = v3_length(area2);
    if (!(len > DEGENERATE_AREA * size2)) {
        p->plane.ready = false;
        return;
    }
    p->plane.n = v3_scale(area2, 1.0 / len);
    p->plane.c = -v3_dot(p->plane.n, centroid);
    p->plane.drop_axis = v3_max_axis(p->plane.n);
    p->plane.ready = true;
}

/* Haines' crossings test: shoot a ray from (tu, tv) along +u and count the
 * edges it crosses; an odd count means inside.  Half-open rules keep every
 * crossing counted once: a vertex with v ≥ tv is "above" the test ray, so an
 * edge counts only when its ends are on different sides, and a crossing
 * exactly at tu counts as being to the right. */
static bool crossings_inside(const vec3 *verts, int count, int u, int v, double tu, double tv)
{
    /* TODO 2.6: the crossings (even–odd) test */
    return true;
}

bool polygon_intersect(const vec3 *verts, int count, vec3 n, double c, int drop_axis, ray r, double t_min,
                       double t_max, double *t)
{
    /* Step 1: the hit with the polygon's plane. */
    double t_plane;
    if (!plane_intersect(n, c, r, t_min, t_max, &t_plane))
        return false;

    /* Step 2: drop the coordinate in which the normal is largest (the
     * polygon's shadow on the other two is then largest) and count crossings
     * in that 2D plane. */
    vec3 p = ray_at(r, t_plane);
    int u = (drop_axis + 1) % 3, v = (drop_axis + 2) % 3;
    if (!crossings_inside(verts, count, u, v, v3_axis(p, u), v3_axis(p, v)))
        return false;
    *t = t_plane;
    return true;
}
