/* implicit.h · blobs (metaballs): an implicit surface found by numerical root finding (stage 07)
 *
 * A blob (scene.h, PRIM_BLOB) is the set where the summed soft-object field
 *     f(p) = Σ strength · (1 − (|p − c| / radius)²)²     (0 beyond radius)
 * of its balls equals `threshold`; the solid is where f > threshold.  There
 * is no closed form for the roots of f along a ray (it is a polynomial of
 * degree 4 only piecewise, with a new piece wherever the ray enters or
 * leaves a ball), so the roots are found numerically, in two steps:
 *   1. bracket: walk along the ray until f − threshold changes sign;
 *   2. refine: bisect the bracket down to the last bit of t.
 * Only the stretches of the ray inside some ball's sphere can hold a root
 * (outside every sphere f = 0 < threshold), so the walk covers just the
 * union of those stretches.  Two walks:
 *   IMPLICIT_SPHERE_TRACE  (Hart, "Sphere Tracing", The Visual Computer 12,
 *        1996) steps by a distance the surface is guaranteed not to be
 *        nearer than, from a Lipschitz bound on f, and so never steps past
 *        it (the default);
 *   IMPLICIT_MARCH  steps by a fixed `step`: simple, but a feature thinner
 *        than the step along the ray (a small ball, a thin neck between two
 *        balls) can fall between two samples and is missed.
 *
 *   implicit_default_opts()
 *        sphere tracing, safety factor 1, eps 1e-6, at most 10000 steps.
 *   blob_field(s, p, q)
 *        f(q) of blob primitive p (its balls in s->balls).
 *   blob_lipschitz(s, p)
 *        a Lipschitz constant L of f: |f(a) − f(b)| ≤ L |a − b| for all a,
 *        b (per unit of distance; the sum of each ball's 8 |strength| /
 *        (3√3 radius), derived in implicit.c).  Along a ray the walk uses
 *        the sum over only the balls the ray meets.
 *   blob_intersect(s, p, r, t_min, t_max, o, t)
 *        the first t in the open interval (t_min, t_max) where the ray
 *        crosses the surface of blob p, from outside (entering the solid) or
 *        from inside (a ray starting in the solid leaves it).  On a hit
 *        writes *t (ray parameter; r.d need not be unit length) and returns
 *        true; on a miss returns false and leaves *t alone.  A ray that only
 *        touches the surface, or crosses it twice within eps, may miss; a
 *        walk that runs out of max_steps misses.  o == NULL means the
 *        defaults.
 *   blob_normal(s, p, q)
 *        the outward unit normal −∇f / |∇f| at a point q of the surface
 *        (analytic gradient).  Where ∇f vanishes (the saddle of a neck that
 *        just touches the threshold) the direction from the strongest ball's
 *        centre; at a ball's centre (never on the surface) +z.
 *   blob_bounds(s, index, lo, hi)
 *        widens [*lo, *hi] to hold the blob primitive `index` of s: every
 *        ball's centre ± its radius, whatever its strength
 */
#ifndef RT_IMPLICIT_H
#define RT_IMPLICIT_H

#include <stdbool.h>

#include "scene.h"

typedef enum { IMPLICIT_SPHERE_TRACE, IMPLICIT_MARCH } implicit_method;

typedef struct {
    implicit_method method;
    double step;   /* march: the step in scene units (> 0); sphere tracing: the
                    * safety factor in (0, 1] the guaranteed step is scaled by */
    double eps;    /* scene units: sphere tracing's smallest step (closer than
                    * this to the surface it steps by eps and looks for the sign
                    * change), so features thinner than eps may be missed */
    int max_steps; /* per ray, over all of its stretches; then a miss */
} implicit_opts;

implicit_opts implicit_default_opts(void);
double blob_field(const scene *s, const primitive *p, vec3 q);
double blob_lipschitz(const scene *s, const primitive *p);
bool blob_intersect(const scene *s, const primitive *p, ray r, double t_min, double t_max, const implicit_opts *o,
                    double *t);
vec3 blob_normal(const scene *s, const primitive *p, vec3 q);

void blob_bounds(const scene *s, int index, vec3 *lo, vec3 *hi);

#endif
