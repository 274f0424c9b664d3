/* kdtree.h · the SAH kd-tree (stage 10)
 *
 * A kd-tree cuts the scene's box by one axis-aligned plane at a time, where
 * the surface area heuristic says the cut pays most, until cutting no longer
 * pays (Wald & Havran, "On building fast kd-trees for ray tracing, and on
 * doing that in O(N log N)", 2006; Havran, "Heuristic Ray Shooting
 * Algorithms", 2000).  A ray walks it front to back and stops at the first
 * leaf in which its best hit lies.  It is an accel_method (common/accel.h):
 * the same answer as the linear search, bit for bit.
 *
 *   kdtree_method          name "kdtree", stage "10_kdtree"; its params
 *                          point at a kdtree_params (NULL: the defaults)
 *   kdtree_default_params()
 *   kdtree_add_options(table, n, p)   writes the defaults to *p and adds
 *        --kd-ct K, --kd-ci K, --kd-empty-bonus F, --kd-depth D, --kd-leaf N;
 *        returns the new n
 *   kdtree_sah_cost(node, axis, split, n_left, n_right, p)
 *        the cost of cutting box `node` at `split` on `axis` (0 x, 1 y, 2 z)
 *        with n_left items on the low side and n_right on the high side:
 *
 *            C = λ · (K_T + K_I · (SA(L)/SA(V) · n_left + SA(R)/SA(V) · n_right))
 *
 *        V the node's box, L and R its two halves, SA the surface area,
 *        K_T = p->cost_traversal, K_I = p->cost_intersect, and
 *        λ = p->empty_bonus when n_left or n_right is 0, else 1.  Not
 *        cutting (a leaf) costs K_I · n.  SA(L)/SA(V) is the probability
 *        that a ray through V also meets L (the "Surface Area Heuristic"
 *        slide).  INFINITY when V has no area.
 *
 * The tree itself is public, so that tests (and curious students) can walk
 * it: an array of 8-byte nodes in depth-first order (pbrt-v3's
 * KdAccelNode), an inner node's low ("below") child right after it, and one
 * array of item numbers, leaf after leaf.
 */
#ifndef RT_KDTREE_H
#define RT_KDTREE_H

#include <stdbool.h>
#include <stdint.h>

#include "accel.h"
#include "cli.h"

typedef struct {
    double cost_traversal; /* K_T: one traversal step, in the same unit as K_I */
    double cost_intersect; /* K_I: one ray–item test */
    double empty_bonus;    /* λ: the factor on the cost of a cut with one side empty (< 1 favours cutting off empty space) */
    int max_depth;         /* deepest leaf; -1: Havran's 8 + 1.3 log2 N */
    int min_items;         /* a node with this many items or fewer is a leaf without trying a cut */
} kdtree_params;

#define KD_MAX_DEPTH 60 /* whatever max_depth says; also bounds the traversal's stack */

kdtree_params kdtree_default_params(void);
int kdtree_add_options(cli_option *table, int n, kdtree_params *p);
/* kdtree_method and its options, for --accel (accel_offer, common/accel.h) */
void kdtree_offer(accel_offer *o);
double kdtree_sah_cost(aabb node, int axis, double split, int n_left, int n_right, const kdtree_params *p);

extern const accel_method kdtree_method;

/* One node.  Inner: u.split is the plane's coordinate on axis bits & 3, the
 * below child is the next node, the above child is node bits >> 2.  Leaf
 * (bits & 3 == 3): bits >> 2 items, at kdtree.items[u.first ...]. */
typedef struct {
    union {
        float split;
        uint32_t first;
    } u;
    uint32_t bits;
} kd_node;

typedef struct {
    kd_node *nodes;
    int nnodes;
    int *items; /* leaf lists, one after another */
    int nrefs;
    aabb box;   /* the root's region: the items' bounds */
} kdtree;

static inline bool kd_is_leaf(const kd_node *n) { return (n->bits & 3u) == 3u; }
static inline int kd_axis(const kd_node *n) { return (int)(n->bits & 3u); }
static inline int kd_above(const kd_node *n) { return (int)(n->bits >> 2); }
static inline int kd_count(const kd_node *n) { return (int)(n->bits >> 2); }

#endif
