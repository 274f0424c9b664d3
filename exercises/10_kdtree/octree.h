/* octree.h · the octree (stage 10)
 *
 * Glassner's space subdivision ("Space subdivision for fast ray tracing",
 * 1984): the cube around the scene, cut into eight equal cubes wherever
 * more than a few items remain, each item in every cube its box touches.  A
 * ray visits the children it crosses in the order it crosses them (Revelles,
 * Ureña & Lastra, "An efficient parametric algorithm for octree traversal",
 * 2000, in the form "sort the three mid-plane t's") and stops at the first
 * leaf whose stretch of the ray holds its best hit.  It is an accel_method
 * (common/accel.h): the same answer as the linear search, bit for bit.
 *
 *   octree_method          name "octree", stage "10_kdtree"; its params
 *                          point at an octree_params (NULL: the defaults)
 *   octree_default_params()
 *   octree_add_options(table, n, p)   writes the defaults to *p and adds
 *        --octree-leaf N and --octree-depth D; returns the new n
 *
 * A node is cut when it holds more than max_items items, lies above
 * max_depth, and the cut pays: its eight children hold fewer than 4 n
 * references between them.  (A ray crossing a cube meets each of its eight
 * children with probability 1/4, their share of its surface area, so the
 * children cost Σ n_child / 4 tests against the parent's n.  Without this
 * guard, boxes that cover the whole cube, long slivers for instance, are
 * copied into all eight children at every level, 8^depth times.)
 *
 * The tree is public for tests: nodes in an array, the eight children of a
 * node consecutive, child k covering the half of its parent that is high
 * on x when bit 0 of k is set, high on y for bit 1, high on z for bit 2.
 */
#ifndef RT_OCTREE_H
#define RT_OCTREE_H

#include <stdint.h>

#include "accel.h"
#include "cli.h"

typedef struct {
    int max_items; /* a node with more items than this is cut (if the cut pays) */
    int max_depth; /* ... unless it lies this deep (the root is depth 0) */
} octree_params;

#define OCTREE_MAX_DEPTH 20 /* whatever max_depth says */

octree_params octree_default_params(void);
int octree_add_options(cli_option *table, int n, octree_params *p);
/* octree_method and its options, for --accel (accel_offer, common/accel.h) */
void octree_offer(accel_offer *o);

extern const accel_method octree_method;

/* One node: a leaf holds `count` items at octree.items[first ...]; an inner
 * node (count == OCT_INNER) has its children at nodes[first .. first + 7]. */
#define OCT_INNER UINT32_MAX
typedef struct {
    uint32_t first, count;
} oct_node;

typedef struct {
    oct_node *nodes;
    int nnodes;
    int *items;
    int nrefs;
    aabb box; /* the root cube */
} octree;

/* The midpoint on one axis of a node's box, as both build and traversal
 * compute it, so that they agree on the child boxes to the last bit. */
static inline double oct_mid(double lo, double hi) { return 0.5 * (lo + hi); }

/* The box of child k of a node with box b. */
static inline aabb oct_child_box(aabb b, int k)
{
    vec3 m = v3(oct_mid(b.lo.x, b.hi.x), oct_mid(b.lo.y, b.hi.y), oct_mid(b.lo.z, b.hi.z));
    aabb c = b;
    if (k & 1) c.lo.x = m.x; else c.hi.x = m.x;
    if (k & 2) c.lo.y = m.y; else c.hi.y = m.y;
    if (k & 4) c.lo.z = m.z; else c.hi.z = m.z;
    return c;
}

#endif
