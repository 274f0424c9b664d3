/* csg.h · constructive solid geometry as set operations on span lists (stage 07)
 *
 * Along one ray line a solid is a sorted list of disjoint spans (solid.h);
 * union, intersection and difference of two solids are then the union,
 * intersection and difference of their span lists, computed by one merge
 * walk over both.  A CSG tree of any depth is intersected by recursion: a
 * node's operands give their lists (solid_spans), the node combines them.
 *
 *   csg_is_inside(op, in_a, in_b)
 *        whether a point inside (in_a) or outside A and inside or outside B
 *        is inside A op B: A ∪ B, A ∩ B, or A − B.
 *   csg_combine(op, a, b, out)
 *        the span list of A op B from those of A (*a) and B (*b), both
 *        sorted and disjoint.  Every end of *out is an end of *a or *b, with
 *        its t, normal and primitive; for a difference the ends that come
 *        from B have their normals negated (B's inside is the result's
 *        outside, so B's outward normal points into the result).  Where both
 *        lists have a boundary at the same t (touching or coincident
 *        surfaces) they are taken together: touching spans of a union merge
 *        into one, and a result of zero length is no span.  out must be
 *        neither a nor b.  Keeps the SOLID_MAX_SPANS nearest spans and sets
 *        out->overflow when it drops farther ones, or when a or b had
 *        overflowed (the result beyond their last span is then unknown).
 *        Returns true when *out has a span.  A pure function of its inputs.
 *   csg_bounds(s, index, lo, hi)
 *        widens [*lo, *hi] to hold the CSG node `index` of s, from its
 *        operands' boxes (scene_prim_bounds): a union lies in both
 *        together, an intersection in their overlap (empty when they are
 *        apart), a difference in its left operand's box
 */
#ifndef RT_CSG_H
#define RT_CSG_H

#include <stdbool.h>

#include "07_surfaces/solid.h"
#include "scene.h"

bool csg_is_inside(csg_op op, bool in_a, bool in_b);
bool csg_combine(csg_op op, const span_list *a, const span_list *b, span_list *out);

void csg_bounds(const scene *s, int index, vec3 *lo, vec3 *hi);

#endif
