/* Stage 09 · Bounding volume hierarchies: the binary tree and its walk
 *
 * Teaches:   apply bounding volumes recursively: a ray opens a node only if
 *            it meets the node's box before the nearest hit found so far;
 *            of two children it opens the nearer one first, so that the hit
 *            found there prunes the other; a shadow ray stops at its first
 *            hit, whichever it is
 * Slides:    "Bounding Volume Hierarchies" (apply recursively), "Bounding
 *            Volumes" (only compute the intersection if the ray hits the
 *            box); nearer child first is not in the lecture
 * Builds on: sah.c (the tree), 08_grid/slab.c (slab_clip),
 *            common/accel.h (accel_try, accel_try_any)
 * New:       bvh_binary_method, bvh_default_params(), bvh_params_or_default(),
 *            bvh_add_options(), bvh_method
 *
 * The tree is sah.c's: nodes[0] is the root, an inner node's children are
 * nodes[first] and nodes[first + 1], a leaf's items are order[first ..
 * first + count − 1].  Its boxes are floats rounded outward from the items'
 * padded boxes (accel_pad), so the slab test in double, with all its
 * rounding, never cuts off a hit: every item whose box the ray meets
 * before the best hit is tested, and the answer is the linear search's,
 * bit for bit (accel.h).  wide.c walks the same tree, made fast.
 */
#include "bvh.h"

#include <stdio.h>
#include <stdlib.h>

#include "08_grid/slab.h"

/* ---------------------------------------------------------------- the walk */

/* The box of node nd in double (its float corners are exact doubles). */
static aabb node_box(const bvh_binary_node *nd)
{
    return (aabb){v3(nd->lo[0], nd->lo[1], nd->lo[2]), v3(nd->hi[0], nd->hi[1], nd->hi[2])};
}

/* Whether the ray meets node nd's box between t_min and t_far; if so,
 * where it enters it (t_min when it starts inside). */
static bool enters(const bvh_binary_node *nd, ray r, vec3 inv_d, double t_min, double t_far, double *t_enter)
{
    /* TODO 9.3: the node's box met in [t_min, t_far] (stage 08's slab test), entered at t0 */
    (void)nd, (void)r, (void)inv_d, (void)t_far; *t_enter = t_min; return true;
}

/* A node waiting to be opened, and where the ray enters its box. */
typedef struct {
    int node;
    double t_enter;
} todo;

/* Each node pushes at most its two children and pops itself, so the stack
 * never holds more than one waiting sibling per level, plus the root. */
#define STACK_SIZE (BVH_MAX_DEPTH + 2)

static bool binary_nearest(const void *structure, const accel_items *items, ray r, double t_min, double t_max,
                           accel_hit *ah, stats *st)
{
    (void)t_max; /* already in ah->h.t */
    const bvh_binary *t = structure;
    vec3 inv_d = v3(1 / r.d.x, 1 / r.d.y, 1 / r.d.z); /* ±inf for a zero component: slab_clip expects it */
    todo stack[STACK_SIZE];
    int sp = 0;
    double t_root;
    if (t->n > 0 && enters(&t->nodes[0], r, inv_d, t_min, ah->h.t, &t_root))
        stack[sp++] = (todo){0, t_root};
    while (sp > 0) {
        todo e = stack[--sp];
        /* A node entered beyond the nearest hit so far can hold no nearer
         * one: the hit found since it was pushed prunes it.  Entered exactly
         * there it may hold a tie, which the lower item wins (accel.h), so
         * only "strictly beyond" prunes. */
        if (e.t_enter > ah->h.t)
            continue;
        st->c[ST_TRAVERSAL_STEPS]++;
        const bvh_binary_node *nd = &t->nodes[e.node];

        /* A leaf: every item, each through the tie rule. */
        if (nd->count >= 0) {
            for (int i = nd->first; i < nd->first + nd->count; i++)
                accel_try(items, t->order[i], r, t_min, ah, st);
            continue;
        }

        /* An inner node: the children whose boxes the ray meets before the
         * best hit.  The nearer is opened next (pushed last), the farther
         * waits, and is likely pruned by what the nearer one holds. */
        todo left = {nd->first, 0}, right = {nd->first + 1, 0};
        bool in_left = enters(&t->nodes[left.node], r, inv_d, t_min, ah->h.t, &left.t_enter);
        bool in_right = enters(&t->nodes[right.node], r, inv_d, t_min, ah->h.t, &right.t_enter);
        if (in_left && in_right) {
            /* TODO 9.4: the nearer child on top of the stack; at equal entries the left one */
            bool right_first = false;
            stack[sp++] = right_first ? left : right;
            stack[sp++] = right_first ? right : left;
        } else if (in_left || in_right) {
            stack[sp++] = in_left ? left : right;
        }
    }
    return ah->item >= 0;
}

static bool binary_any(const void *structure, const accel_items *items, ray r, double t_min, double t_max,
                       stats *st)
{
    const bvh_binary *t = structure;
    vec3 inv_d = v3(1 / r.d.x, 1 / r.d.y, 1 / r.d.z);
    int stack[STACK_SIZE], sp = 0;
    double t_enter;
    bool found = false;
    if (t->n > 0 && enters(&t->nodes[0], r, inv_d, t_min, t_max, &t_enter))
        stack[sp++] = 0;
    while (sp > 0 && !found) {
        const bvh_binary_node *nd = &t->nodes[stack[--sp]];
        st->c[ST_TRAVERSAL_STEPS]++;
        if (nd->count >= 0) {
            for (int i = nd->first; i < nd->first + nd->count; i++) {
                bool hit = accel_try_any(items, t->order[i], r, t_min, t_max, st);
                /* TODO 9.5: a shadow ray needs one hit, any one: the first ends the search */
                (void)hit;
            }
            continue;
        }
        /* Order does not matter to a shadow ray: the children as they come. */
        for (int k = 1; k >= 0; k--)
            if (enters(&t->nodes[nd->first + k], r, inv_d, t_min, t_max, &t_enter))
                stack[sp++] = nd->first + k;
    }
    return found;
}

/* ---------------------------------------------------------------- the method */

bvh_params bvh_default_params(void)
{
    return (bvh_params){.layout = BVH_WIDE, .max_leaf = 4, .bins = 16, .cost_traversal = 1, .cost_intersect = 2};
}

bvh_params bvh_params_or_default(const void *params)
{
    bvh_params p = params ? *(const bvh_params *)params : bvh_default_params();
    p.max_leaf = p.max_leaf < 1 ? 1 : p.max_leaf > BVH_MAX_LEAF ? BVH_MAX_LEAF : p.max_leaf;
    p.bins = p.bins < 2 ? 2 : p.bins > BVH_MAX_BINS ? BVH_MAX_BINS : p.bins;
    return p;
}

static void binary_destroy(void *structure)
{
    bvh_binary *t = structure;
    if (t)
        bvh_binary_free(t);
    free(t);
}

static void *binary_build(const accel_items *items, const void *params, accel_info *info)
{
    bvh_params p = bvh_params_or_default(params);
    bvh_binary *t = malloc(sizeof *t);
    if (!t || bvh_binary_build(items, &p, t) != 0) {
        free(t);
        return NULL;
    }
    /* Havran's figures, and the tree's SAH: C_t for every inner node and
     * C_i for every item of a leaf, each weighted by its area relative to
     * the root's (the chance that a ray through the root meets it). */
    double cost = 0;
    long leaves = 0;
    for (int i = 0; i < t->nnodes; i++) {
        const bvh_binary_node *nd = &t->nodes[i];
        double area = aabb_area(node_box(nd));
        cost += nd->count < 0 ? area * p.cost_traversal : area * nd->count * p.cost_intersect;
        leaves += nd->count >= 0;
    }
    double root_area = aabb_area(node_box(&t->nodes[0]));
    info->nodes = t->nnodes;
    info->leaves = leaves;
    info->empty = items->n == 0;
    info->refs = items->n;
    info->depth = t->depth;
    info->cost = root_area > 0 ? cost / root_area : 0;
    snprintf(info->shape, sizeof info->shape, "%d nodes of 2 children, max leaf %d", t->nnodes, p.max_leaf);
    return t;
}

const accel_method bvh_binary_method = {"bvh-binary", "09_bvh", binary_build, binary_nearest, binary_any,
                                        binary_destroy, NULL};

/* ---------------------------------------------------------------- --accel bvh: which tree */

/* The tree --bvh picks, and its method, so that a stage's one "bvh" can be
 * either: the same answers, bit for bit, the work and the time differ. */
typedef struct {
    const accel_method *method;
    void *tree;
} picked;

static void *pick_build(const accel_items *items, const void *params, accel_info *info)
{
    bvh_params p = bvh_params_or_default(params);
    picked *k = malloc(sizeof *k);
    if (!k)
        return NULL;
    k->method = p.layout == BVH_BINARY ? &bvh_binary_method : &bvh_wide_method;
    k->tree = k->method->build(items, &p, info);
    if (!k->tree) {
        free(k);
        return NULL;
    }
    return k;
}

static bool pick_nearest(const void *structure, const accel_items *items, ray r, double t_min, double t_max,
                         accel_hit *ah, stats *st)
{
    const picked *k = structure;
    return k->method->nearest(k->tree, items, r, t_min, t_max, ah, st);
}

static bool pick_any(const void *structure, const accel_items *items, ray r, double t_min, double t_max, stats *st)
{
    const picked *k = structure;
    return k->method->any(k->tree, items, r, t_min, t_max, st);
}

static void pick_destroy(void *structure)
{
    picked *k = structure;
    if (k)
        k->method->destroy(k->tree);
    free(k);
}

const accel_method bvh_method = {"bvh", "09_bvh", pick_build, pick_nearest, pick_any, pick_destroy, NULL};

/* ---------------------------------------------------------------- options */

/* OPT_CHOICE writes an int, in the order of LAYOUTS. */
static const char *const LAYOUTS[] = {"binary", "wide", NULL};
_Static_assert(BVH_BINARY == 0 && BVH_WIDE == 1, "bvh_layout must follow LAYOUTS");

int bvh_add_options(cli_option *table, int n, bvh_params *p)
{
    *p = bvh_default_params();
    table[n++] = (cli_option){"bvh", OPT_CHOICE, &p->layout, "T",
                              "the BVH --accel bvh walks: binary (the lesson, bvh.c) or wide (four children a "
                              "node in SSE, wide.c; default wide)",
                              LAYOUTS, 0, 0};
    table[n++] = (cli_option){"bvh-leaf", OPT_INT, &p->max_leaf, "N", "most items in a BVH leaf (default 4)", NULL,
                              1, BVH_MAX_LEAF};
    table[n++] = (cli_option){"bvh-bins", OPT_INT, &p->bins, "B", "bins per axis of the binned SAH (default 16)",
                              NULL, 2, BVH_MAX_BINS};
    table[n++] = (cli_option){"bvh-ci", OPT_DOUBLE, &p->cost_intersect, "C",
                              "SAH cost of an item test, a node visit costing 1 (default 2)", NULL, 0.01, 1000};
    return n;
}

void bvh_offer(accel_offer *o)
{
    static bvh_params p; /* one program, one set of options */
    o->noptions = bvh_add_options(o->options, o->noptions, &p);
    accel_offer_add(o, &bvh_method, &p);
}
