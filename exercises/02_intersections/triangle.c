/* Stage 02 · Intersections: the triangle
 *
 * Teaches:   hit the triangle's plane, then ask whether the point is inside
 *            by its barycentric coordinates, solved in 2D
 * Slides:    "Computing Intersections", "Intersection Ray - Triangle",
 *            "Barycentric coordinates"
 * Builds on: plane.c (the ray–plane equation, written out here)
 * New:       triangle_intersect(), triangle_barycentric()
 */
#include "triangle.h"

/* The two coordinates of v that remain when axis drop_axis is dropped, in
 * cyclic order (x → y, z; y → z, x; z → x, y).  Indexing an array keeps the
 * choice free of branches, which matters once per triangle of a mesh. */
static inline void project(vec3 v, int drop_axis, double *u, double *w)
{
    const double c[3] = {v.x, v.y, v.z};
    *u = c[drop_axis == 2 ? 0 : drop_axis + 1];
    *w = c[drop_axis == 0 ? 2 : drop_axis - 1];
}

/* triangle_barycentric's work, inlined into triangle_intersect. */
static inline bool barycentric_2d(vec3 a, vec3 b, vec3 c, vec3 p, int drop_axis, double *beta, double *gamma)
{
    /* Projecting onto a coordinate plane keeps barycentric coordinates (the
     * projection is affine) and leaves 2 equations for 2 unknowns:
     *   p − a = β (b − a) + γ (c − a).
     * With the axes in cyclic order the 2D determinant is the dropped
     * component of the normal (b − a) × (c − a): dropping its largest
     * component keeps the projected triangle as large as possible. */
    double au, av, bu, bv, cu, cv, pu, pv;
    project(a, drop_axis, &au, &av);
    project(b, drop_axis, &bu, &bv);
    project(c, drop_axis, &cu, &cv);
    project(p, drop_axis, &pu, &pv);
    /* TODO 2.3: solve p − a = β (b − a) + γ (c − a) in the (u, v) plane by Cramer's rule */
    *beta = *gamma = 0; return true;
}

bool triangle_barycentric(vec3 a, vec3 b, vec3 c, vec3 p, int drop_axis, double *beta, double *gamma)
{
    return barycentric_2d(a, b, c, p, drop_axis, beta, gamma);
}

bool triangle_intersect(vec3 a, vec3 b, vec3 c, ray r, double t_min, double t_max, double *t, double *beta,
                        double *gamma)
{
    /* Step 1: the ray meets the triangle's plane, normal n = (b − a) × (c − a)
     * through a: plane_intersect's t = −(n·o + c)/(n·d) with c = −n·a, that
     * is t = n·(a − o) / (n·d).  It is written out rather than called
     * because it runs for every triangle of a mesh, and the call (with its
     * vectors copied) cost a third of the time.  A zero-area triangle has
     * n = 0, so n·d = 0: a miss, like a parallel ray. */
    vec3 n;
    double t_plane;
    /* TODO 2.2: the hit with the triangle's plane */
    return false;

    /* Step 2: the hit point's barycentric coordinates, in the coordinate
     * plane most aligned with the triangle. */
    double b_hit, g_hit;
    if (!barycentric_2d(a, b, c, ray_at(r, t_plane), v3_max_axis(n), &b_hit, &g_hit))
        return false;

    /* Step 3: inside when all three weights 1 − β − γ, β, γ are ≥ 0; ≥ rather
     * than > so a point on an edge belongs to the triangle. */
    /* TODO 2.4: inside when β ≥ 0, γ ≥ 0 and β + γ ≤ 1 */
    if (!(b_hit >= 0 && g_hit >= 0)) return false;
    *t = t_plane;
    *beta = b_hit;
    *gamma = g_hit;
    return true;
}
