/* solid.h · solids as spans along a ray: what CSG combines (stage 07)
 *
 * A solid (a sphere, a clipped quadric, a convex polyhedron, a torus, a CSG
 * node) is described along a ray's whole line by the spans of t where the
 * line is inside it: sorted, disjoint [t_in, t_out] pairs, each end with the
 * solid's outward unit normal there and the primitive whose surface it is.
 * The nearest hit of a solid is then the first span end beyond t_min, and
 * CSG is set algebra on span lists (csg.c).  Spans may begin at −∞ or end
 * at +∞ (an unbounded half of a quadric's box is clipped, so in practice
 * they do not); a ray that only touches a solid gives no span.
 *
 *   solid_spans(s, prim, r, out, st)
 *        fills *out with the spans of primitive `prim` (any PRIM_SOLID_KINDS
 *        kind) along r; returns false when the line misses the solid (out
 *        then has count 0).  Counts intersection tests in st.
 *   solid_nearest(s, prim, r, t_min, t_max, h, st)
 *        the nearest span end in (t_min, t_max) as a hit record (h->n the
 *        outward normal of that boundary, h->prim the primitive whose
 *        surface it is); true on a hit.
 */
#ifndef RT_SOLID_H
#define RT_SOLID_H

#include <stdbool.h>

#include "hit.h"
#include "scene.h"
#include "stats.h"

#define SOLID_MAX_SPANS 16

typedef struct {
    double t;    /* ray parameter of the boundary */
    vec3 n;      /* outward unit normal of the solid there */
    int prim;    /* the primitive whose surface this is */
} span_end;

typedef struct {
    span_end in, out;
} span;

typedef struct {
    int count;
    bool overflow; /* more spans than SOLID_MAX_SPANS: the farthest were dropped */
    span s[SOLID_MAX_SPANS];
} span_list;

bool solid_spans(const scene *s, int prim, ray r, span_list *out, stats *st);
bool solid_nearest(const scene *s, int prim, ray r, double t_min, double t_max, hit *h, stats *st);

#endif
