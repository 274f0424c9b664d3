/* query.h · "what does this ray hit?" as an interface that stages can swap
 *
 * Shading and tracing lessons (stages 04 onwards) ask every ray's question
 * through a scene_query, so that a later stage can answer it with new
 * surfaces (07_surfaces) or an acceleration structure (08 onwards) while the
 * lessons that ask stay as they are.  A zero scene_query means stage 02's
 * linear search over every primitive (intersect_query_nearest/any in
 * 02_intersections/intersect.h resolve that).
 *
 *   nearest(ctx, r, t_min, t_max, h, st)  the nearest hit in (t_min, t_max), as intersect_nearest
 *   any(ctx, r, t_min, t_max, st)         any hit in (t_min, t_max), as intersect_any
 */
#ifndef RT_QUERY_H
#define RT_QUERY_H

#include <stdbool.h>

#include "hit.h"
#include "stats.h"
#include "vec3.h"

typedef bool (*query_nearest_fn)(const void *ctx, ray r, double t_min, double t_max, hit *h, stats *st);
typedef bool (*query_any_fn)(const void *ctx, ray r, double t_min, double t_max, stats *st);

typedef struct {
    query_nearest_fn nearest;
    query_any_fn any;
    const void *ctx;
} scene_query;

#endif
