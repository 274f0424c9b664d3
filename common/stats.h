/* stats.h · ray counters, one set per thread, merged, written as JSON
 *
 * Counters are plain integers so that their sums do not depend on how the
 * work was split among threads.  A lesson increments them through the
 * `stats *` it is handed (never a global), e.g. `st->c[ST_EYE_RAYS]++`.
 *
 *   stats_count_ray(st, depth)    one ray of a ray tree, at its depth
 *   stats_merge(into, from)       adds every counter
 *   stats_write_json(st, path, info, err, errlen)
 *        writes the counters and the run's facts (`info`) as one JSON object
 *        to path ("-" for stdout), atomically like images; 0 on success.
 */
#ifndef RT_STATS_H
#define RT_STATS_H

#include <stddef.h>
#include <stdint.h>

enum {
    ST_EYE_RAYS,      /* rays from the camera */
    ST_EYE_HITS,      /* eye rays that hit an object */
    ST_REFLECT_RAYS,  /* reflection rays spawned (total internal reflection too) */
    ST_REFRACT_RAYS,  /* refraction rays spawned */
    ST_SHADOW_RAYS,   /* rays cast toward lights */
    ST_SHADOW_HITS,   /* shadow rays blocked */
    ST_ISECT_TESTS,   /* ray-primitive intersection tests */
    ST_NONFINITE,     /* samples whose value was NaN or Inf: always a bug to find, never to clamp */
    ST_QUERIES,       /* questions put to an acceleration structure (nearest or any hit), stages 08 on */
    ST_TRAVERSAL_STEPS, /* cells or nodes an acceleration structure visited */
    ST_COUNT
};
#define STATS_MAX_DEPTH 64
#define STATS_TREE_BINS 64 /* tree sizes 1 .. 63 rays, and one bin for 64 or more */

typedef struct {
    uint64_t c[ST_COUNT];
    uint64_t rays_by_depth[STATS_MAX_DEPTH + 1]; /* index = depth; the eye ray is depth 1 */
    /* ray trees by size: tree_sizes[n] pixels (samples) whose tree had n
     * rays, n = 1 .. STATS_TREE_BINS - 1, the last bin holding the larger
     * ones; filled by the stages that keep it (06_ray_tree) */
    uint64_t tree_sizes[STATS_TREE_BINS + 1];
} stats;

/* One ray of a ray tree, counted at its depth (the eye ray is 1; deeper
 * than STATS_MAX_DEPTH counts in the last bin). */
static inline void stats_count_ray(stats *st, int depth)
{
    st->rays_by_depth[depth < STATS_MAX_DEPTH ? depth : STATS_MAX_DEPTH]++;
}

typedef struct {
    const char *program, *scene;
    int width, height, spp, threads;
    uint64_t seed;
    double time_s;
    const char *extra_json; /* NULL, or more members ("\"accel\": {...}") for the object */
} stats_info;

void stats_merge(stats *into, const stats *from);
const char *stats_name(int counter); /* "eye_rays", ... */
int stats_write_json(const stats *st, const char *path, const stats_info *info, char *err, size_t errlen);

#endif
