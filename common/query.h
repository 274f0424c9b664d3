/* query.h · the tracing context: what every ray asks the scene, and who watches
 *
 * Every ray a lesson casts (eye, shadow, reflected, transmitted) asks its
 * question through one trace_ctx, so that a later stage changes the answer
 * in one place while the lessons that ask stay as they are:
 *   - new surfaces (07_surfaces) or an acceleration structure (08 onwards)
 *     answer "what does this ray hit?" through `query`;
 *   - the ray tree of stage 06 watches every ray through `observer`.
 * Rays that carry more than an origin and a direction (a shutter time for
 * motion blur in 11_distributed, the medium a ray travels in for fog in
 * 13_fog) get it from here too: the context is the one thing every ray of a
 * sample shares.
 *
 * scene_query: how rays find surfaces.  A zero scene_query means stage 02's
 * linear search over every primitive (ray_nearest/ray_any in
 * 02_intersections/intersect.h resolve that).
 *   nearest(ctx, r, t_min, t_max, h, st)  the nearest hit in (t_min, t_max), as intersect_nearest
 *   any(ctx, r, t_min, t_max, st)         any hit in (t_min, t_max), as intersect_any
 *
 * ray_observer: told of every ray a trace casts, in the order it casts them
 * (depth first: a ray, its shadow rays, then its children).  NULL members
 * are not called.  Stage 05's trace() calls
 *   ray(o, kind, r, depth, factor, weight)
 *        a new ray: its kind, depth (the eye ray is 1), the material factor
 *        it is weighted by toward its parent (1, Ks, Ks + T at total
 *        internal reflection, T) and its accumulated weight from the eye;
 *   miss(o, background)            the ray left the scene;
 *   hit(o, r, h, local)            it hit h; local is the local colour (Phong
 *                                  with shadow rays), after the shadow events;
 *   shadow(o, light, from, passed) a shadow ray toward light number `light`
 *                                  left `from`; passed is the light that got
 *                                  through per channel (0 blocked, 1 lit);
 *   child(o, value, t)             the ray ends: value is what it saw, t the
 *                                  distance of its hit (INFINITY on a miss).
 *                                  Called for every ray but the eye ray, and
 *                                  returns the extra factor by which its parent
 *                                  scales what it brought back (1: none; stage
 *                                  06's distance attenuation 1/(a + b t + c t²)).
 */
#ifndef RT_QUERY_H
#define RT_QUERY_H

#include <stdbool.h>

#include "hit.h"
#include "scene.h"
#include "stats.h"
#include "vec3.h"

typedef bool (*query_nearest_fn)(const void *ctx, ray r, double t_min, double t_max, hit *h, stats *st);
typedef bool (*query_any_fn)(const void *ctx, ray r, double t_min, double t_max, stats *st);

typedef struct {
    query_nearest_fn nearest;
    query_any_fn any;
    const void *ctx;
} scene_query;

typedef enum { RAY_EYE, RAY_REFLECT, RAY_TRANSMIT } ray_kind;

typedef struct ray_observer ray_observer;
struct ray_observer {
    void (*ray)(ray_observer *o, ray_kind kind, ray r, int depth, double factor, double weight);
    void (*miss)(ray_observer *o, vec3 background);
    void (*hit)(ray_observer *o, ray r, const hit *h, vec3 local);
    void (*shadow)(ray_observer *o, int light, vec3 from, vec3 passed);
    double (*child)(ray_observer *o, vec3 value, double t);
};

typedef struct {
    const scene *s;
    scene_query query;      /* zero: stage 02's linear search */
    ray_observer *observer; /* NULL: nobody watches */
    double time;            /* the shutter time of the sample being traced: every
                             * ray a lesson makes for it carries it (0 before
                             * stage 11_distributed) */
} trace_ctx;

#endif
