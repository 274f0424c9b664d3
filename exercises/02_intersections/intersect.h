/* intersect.h · the nearest hit among all primitives of a scene (stage 02)
 *
 * Every kind of primitive (spheres, cones and cylinders, polygons, patches)
 * is tested by its own lesson; this module loops over all of them (no
 * acceleration structure yet: that comes in 08_grid and later) and reports
 * the surface at the nearest hit.  Used by stage 02 and every stage after it.
 *
 *   intersect_prepare(s)
 *        computes the plane of every polygon and patch (polygon_prepare);
 *        call once after loading and before any intersect_* call.
 *        Polygons found degenerate (zero area) are never hit.
 *   intersect_nearest(s, r, t_min, t_max, h, st)
 *        tests the ray against every primitive and keeps the nearest hit with
 *        t in the open interval (t_min, t_max).  On a hit fills *h and
 *        returns true: t, the point p = o + t d, the geometric unit normal n
 *        (outward for spheres and cones, inward for an inside-out NFF cone
 *        whose inside is the visible side; the plane normal for polygons and
 *        patches; never flipped toward the ray), the unit shading normal ns
 *        (for a patch the vertex normals interpolated at the hit, by the
 *        triangle's barycentric coordinates, or for 4 or more vertices by
 *        those of the fan triangle (v0, vi, vi+1) that contains the hit;
 *        otherwise ns = n) and prim, the index in s->prims.  On a miss
 *        returns false and leaves *h alone.  3-vertex polygons and patches
 *        are tested by triangle_intersect, larger ones by polygon_intersect.
 *   intersect_any(s, r, t_min, t_max, st)
 *        true as soon as any primitive is hit with t in (t_min, t_max): for
 *        shadow rays, where which occluder it is does not matter.
 *
 *   ray_nearest(c, r, ...), ray_any(c, r, ...)
 *        the same questions asked through a tracing context (common/query.h):
 *        its scene_query when it has one, else the two above on c->s.  Every
 *        ray of stages 04 onwards asks this way, so later stages can swap
 *        the answer.
 *
 * st must not be NULL: both searches add the number of ray–primitive tests
 * they made to st->c[ST_ISECT_TESTS].  r.d need not be unit length.
 */
#ifndef RT_INTERSECT_H
#define RT_INTERSECT_H

#include <stdbool.h>

#include "hit.h"
#include "query.h"
#include "scene.h"
#include "stats.h"
#include "vec3.h"

void intersect_prepare(scene *s);
bool intersect_nearest(const scene *s, ray r, double t_min, double t_max, hit *h, stats *st);
/* The two halves of intersect_nearest, for stages that add primitive kinds
 * (07): one primitive's test (t, and a triangle's β, γ), and the hit record
 * of an accepted hit on primitive `index` at t. */
bool intersect_one(const scene *s, const primitive *prim, ray r, double t_min, double t_max, double *t,
                   double *beta, double *gamma);
void intersect_describe(const scene *s, int index, ray r, double t, double beta, double gamma, hit *h);
bool intersect_any(const scene *s, ray r, double t_min, double t_max, stats *st);
bool ray_nearest(const trace_ctx *c, ray r, double t_min, double t_max, hit *h, stats *st);
bool ray_any(const trace_ctx *c, ray r, double t_min, double t_max, stats *st);

#endif
