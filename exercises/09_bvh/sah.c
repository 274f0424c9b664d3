/* Stage 09 · Bounding volume hierarchies: building by the surface area heuristic
 *
 * Teaches:   a split is worth what the SAH says it costs; binning the
 *            centroids makes finding a good one linear in the items
 * Slides:    "Bounding Volume Hierarchies" (its open problem: how to arrange
 *            the bounding volumes); the surface area heuristic that answers
 *            it is not in the lecture
 * Builds on: common/accel.h (items and their padded boxes)
 * New:       bvh_sah_cost(), bvh_binary_build()
 *
 * Wald, "On fast construction of SAH-based bounding volume hierarchies",
 * 2007: a node's items are dropped into K bins by their centroids along
 * each axis; the K − 1 planes between bins are the candidate splits, and
 * one sweep from each side gives every candidate's two boxes and counts.
 * Nothing is sorted and nothing is allocated per node: the items' boxes are
 * partitioned in place and the nodes come from one array of 2N − 1.
 *
 * Each level of the tree reads every item twice, once to bin it and once
 * to partition it, so those two loops are the build's time.  They work on
 * four floats at once (bvh.h's f4: a box corner is one SSE register), and
 * each computes on the way what the next step needs: the bins give the
 * children's boxes, the partition their centroid boxes, so no pass over
 * the items does only bookkeeping.
 */
#include "bvh.h"

#include <stdlib.h>

/* ---------------------------------------------------------------- the cost */

double bvh_sah_cost(const bvh_params *p, double area, double area_left, int n_left, double area_right, int n_right)
{
    /* A ray that meets the parent meets a child with probability
     * A_child / A: it then tests that child's items. */
    /* TODO 9.2: C_t + (A_L / A) N_L C_i + (A_R / A) N_R C_i */
    return (double)n_left * n_left + (double)n_right * n_right;
}

/* ---------------------------------------------------------------- boxes in float */

/* A box in float, rounded outward.  Each corner has a fourth lane, always
 * 0 and never read, so that one SSE load takes a whole corner.  The build
 * moves the items around as their boxes (32 bytes, so that a node's items
 * are one sequential run), their numbers alongside in bvh_binary.order. */
typedef struct {
    _Alignas(16) float lo[4];
    _Alignas(16) float hi[4];
} fbox;

static fbox fbox_empty(void)
{
    return (fbox){{INFINITY, INFINITY, INFINITY, 0}, {-INFINITY, -INFINITY, -INFINITY, 0}};
}

static inline void fbox_grow(fbox *b, const fbox *x)
{
    f4_store(b->lo, f4_min(f4_load(x->lo), f4_load(b->lo)));
    f4_store(b->hi, f4_max(f4_load(x->hi), f4_load(b->hi)));
}

static inline double fbox_area(const fbox *b)
{
    if (!(b->lo[0] <= b->hi[0] && b->lo[1] <= b->hi[1] && b->lo[2] <= b->hi[2]))
        return 0;
    double ex = (double)b->hi[0] - b->lo[0], ey = (double)b->hi[1] - b->lo[1], ez = (double)b->hi[2] - b->lo[2];
    return 2 * (ex * ey + ey * ez + ez * ex);
}

/* An item's centroid, doubled (lo + hi), in all three lanes: only the order
 * of centroids matters to the bins, and the sum is the same float wherever
 * it is taken. */
static inline f4 centroid2(const fbox *r)
{
    return f4_add(f4_load(r->lo), f4_load(r->hi));
}

/* The box around a run of items, and the box around their centroids. */
static void range_bounds(const fbox *refs, int first, int end, fbox *box, fbox *cbox)
{
    f4 lo = f4_set1(INFINITY), hi = f4_set1(-INFINITY), c_lo = lo, c_hi = hi;
    for (int i = first; i < end; i++) {
        f4 a = f4_load(refs[i].lo), z = f4_load(refs[i].hi), c = f4_add(a, z);
        lo = f4_min(a, lo);
        hi = f4_max(z, hi);
        c_lo = f4_min(c, c_lo);
        c_hi = f4_max(c, c_hi);
    }
    *box = fbox_empty();
    *cbox = fbox_empty();
    if (end > first) {
        f4_store(box->lo, lo);
        f4_store(box->hi, hi);
        f4_store(cbox->lo, c_lo);
        f4_store(cbox->hi, c_hi);
    }
}

/* ---------------------------------------------------------------- binning */

typedef struct {
    fbox box;
    int count;
} bin;

/* Where the centroids go: bin = (c − lo) · K / extent, clamped to 0 .. K − 1
 * (the last bin also takes c = hi). */
typedef struct {
    _Alignas(16) float lo[4];
    _Alignas(16) float scale[4]; /* lane 3 unused (0) */
    bool usable[3]; /* false along an axis where all centroids coincide */
    int bins;
} binning;

static binning binning_make(const fbox *cbox, int bins)
{
    binning g = {.bins = bins};
    for (int k = 0; k < 3; k++) {
        float extent = cbox->hi[k] - cbox->lo[k];
        g.lo[k] = cbox->lo[k];
        g.scale[k] = extent > 0 ? (float)bins / extent : 0;
        g.usable[k] = extent > 0 && extent < INFINITY && g.scale[k] < INFINITY;
    }
    return g;
}

/* The bins of a centroid c along all three axes at once: x = (c − lo) ·
 * scale per lane, then max(x, 0), min(·, K − 1) and truncation.  Binning
 * and partitioning both call this, so they agree on every item. */
static inline void bins_of(const binning *g, f4 c, int32_t out[4])
{
    f4 x = f4_mul(f4_sub(c, f4_load(g->lo)), f4_load(g->scale));
    f4_to_int(f4_min(f4_max(x, f4_set1(0)), f4_set1((float)(g->bins - 1))), out);
}

typedef struct {
    int axis;  /* -1: no split found */
    int bin;   /* the left side is bins 0 .. bin */
    double cost;
} split;

/* The best of the (K − 1) · 3 candidate planes by the SAH.  One pass over
 * the items fills the bins of all three axes (each item is read once); the
 * bins stay in the caller's bins[][] for split_boxes.  An axis that is not
 * usable gets its items binned all the same (somewhere in 0 .. K − 1: a
 * NaN becomes 0), which is cheaper than asking, and is then ignored.
 * Equal costs keep the first plane found (axis x first, then left to right). */
static split best_split(const fbox *refs, int first, int end, const binning *g, double area,
                        const bvh_params *p, bin bins[3][BVH_MAX_BINS])
{
    for (int axis = 0; axis < 3; axis++)
        for (int b = 0; b < g->bins; b++)
            bins[axis][b] = (bin){fbox_empty(), 0};
    for (int i = first; i < end; i++) {
        int32_t k[4];
        bins_of(g, centroid2(&refs[i]), k);
        for (int axis = 0; axis < 3; axis++) {
            bin *b = &bins[axis][k[axis]];
            fbox_grow(&b->box, &refs[i]);
            b->count++;
        }
    }

    split best = {.axis = -1, .bin = 0, .cost = INFINITY};
    for (int axis = 0; axis < 3; axis++) {
        if (!g->usable[axis])
            continue;
        /* Only the planes after a bin that holds items: the plane after an
         * empty bin splits exactly as the plane before it.  A small node
         * has few such bins, and small nodes are most of the tree. */
        bin bn[BVH_MAX_BINS];
        int number[BVH_MAX_BINS], m = 0;
        for (int b = 0; b < g->bins; b++)
            if (bins[axis][b].count > 0) {
                bn[m] = bins[axis][b];
                number[m++] = b;
            }
        /* Sweep from the right: the area and count of bins u .. m−1; then
         * from the left, pricing the plane after each bin. */
        double right_area[BVH_MAX_BINS];
        int right_count[BVH_MAX_BINS];
        fbox acc = fbox_empty();
        int count = 0;
        for (int u = m - 1; u > 0; u--) {
            fbox_grow(&acc, &bn[u].box);
            count += bn[u].count;
            right_area[u] = fbox_area(&acc);
            right_count[u] = count;
        }
        /* TODO 9.1: sweep from the left, keeping the cheapest plane (items on both sides) */
        (void)right_area, (void)number;
    }
    return best;
}

/* The two children's boxes: the unions of the boxes of their bins, which
 * are exactly the unions of their items' boxes (min and max do not round). */
static void split_boxes(const bin *bn, int bins, split s, fbox *left, fbox *right)
{
    *left = fbox_empty();
    *right = fbox_empty();
    for (int b = 0; b < bins; b++)
        fbox_grow(b <= s.bin ? left : right, &bn[b].box);
}

/* Items of bins 0 .. s.bin first, their numbers in ids[] moving along;
 * returns where the right side begins.  Each item is looked at once here,
 * so the two sides' centroid boxes are gathered on the way (the children's
 * own binnings need them). */
static int partition(fbox *refs, int32_t *ids, int first, int end, const binning *g, split s, fbox *left_c,
                     fbox *right_c)
{
    f4 l_lo = f4_set1(INFINITY), l_hi = f4_set1(-INFINITY), r_lo = l_lo, r_hi = l_hi;
    int i = first, j = end - 1;
    while (i <= j) {
        f4 c = centroid2(&refs[i]);
        int32_t k[4];
        bins_of(g, c, k);
        if (k[s.axis] <= s.bin) {
            l_lo = f4_min(c, l_lo);
            l_hi = f4_max(c, l_hi);
            i++;
        } else {
            r_lo = f4_min(c, r_lo);
            r_hi = f4_max(c, r_hi);
            fbox t = refs[i];
            refs[i] = refs[j];
            refs[j] = t;
            int32_t id = ids[i];
            ids[i] = ids[j];
            ids[j] = id;
            j--;
        }
    }
    /* Both sides hold items (best_split counted them), so both boxes are set. */
    *left_c = *right_c = fbox_empty();
    f4_store(left_c->lo, l_lo);
    f4_store(left_c->hi, l_hi);
    f4_store(right_c->lo, r_lo);
    f4_store(right_c->hi, r_hi);
    return i;
}

/* ---------------------------------------------------------------- the tree */

static void set_bounds(bvh_binary_node *nd, const fbox *b)
{
    memcpy(nd->lo, b->lo, sizeof nd->lo);
    memcpy(nd->hi, b->hi, sizeof nd->hi);
}

typedef struct {
    int node, depth;
    fbox cbox; /* the centroids' box of the node's items */
} task;

int bvh_binary_build(const accel_items *items, const bvh_params *p, bvh_binary *out)
{
    int n = items->n;
    *out = (bvh_binary){0};
    out->nodes = accel_alloc(sizeof *out->nodes * (size_t)(n > 0 ? 2 * n - 1 : 1));
    out->order = accel_alloc(sizeof *out->order * (size_t)(n > 0 ? n : 1));
    fbox *refs = accel_alloc(sizeof *refs * (size_t)(n > 0 ? n : 1));
    if (!out->nodes || !out->order || !refs) {
        free(refs);
        bvh_binary_free(out);
        return -1;
    }
    out->n = n;

    /* The items' boxes as floats, rounded outward. */
    for (int i = 0; i < n; i++) {
        aabb b = items->box[i];
        refs[i] = (fbox){{bvh_float_down(b.lo.x), bvh_float_down(b.lo.y), bvh_float_down(b.lo.z), 0},
                         {bvh_float_up(b.hi.x), bvh_float_up(b.hi.y), bvh_float_up(b.hi.z), 0}};
        out->order[i] = i;
    }

    /* Depth first with an explicit stack: one pending sibling per level. */
    task stack[BVH_MAX_DEPTH + 2];
    int sp = 0;
    fbox box, cbox;
    range_bounds(refs, 0, n, &box, &cbox);
    set_bounds(&out->nodes[0], &box);
    out->nodes[0].first = 0;
    out->nodes[0].count = n;
    out->nnodes = 1;
    stack[sp++] = (task){0, 0, cbox};
    while (sp > 0) {
        task tk = stack[--sp];
        bvh_binary_node *nd = &out->nodes[tk.node];
        int first = nd->first, count = nd->count, end = first + count;
        out->depth = tk.depth > out->depth ? tk.depth : out->depth;

        /* A leaf when the SAH finds no split cheaper than testing every
         * item, and the leaf is small enough; one item is always a leaf. */
        if (count <= 1)
            continue;
        int mid = -1;
        fbox lbox, lc, rbox, rc;
        if (tk.depth < BVH_SAH_DEPTH) {
            fbox nb = {{nd->lo[0], nd->lo[1], nd->lo[2], 0}, {nd->hi[0], nd->hi[1], nd->hi[2], 0}};
            double area = fbox_area(&nb);
            binning g = binning_make(&tk.cbox, p->bins);
            bin bins[3][BVH_MAX_BINS];
            split s = best_split(refs, first, end, &g, area > 0 ? area : 1, p, bins);
            if (count <= p->max_leaf && !(s.cost < count * p->cost_intersect))
                continue;
            if (s.axis >= 0) {
                mid = partition(refs, out->order, first, end, &g, s, &lc, &rc);
                split_boxes(bins[s.axis], g.bins, s, &lbox, &rbox);
            }
        } else if (count <= p->max_leaf) {
            continue;
        }
        /* No plane separates the centroids (they all coincide), or the
         * tree is already deep: halve the items as they lie. */
        if (mid <= first || mid >= end) {
            mid = first + count / 2;
            range_bounds(refs, first, mid, &lbox, &lc);
            range_bounds(refs, mid, end, &rbox, &rc);
        }

        int left = out->nnodes;
        out->nnodes += 2;
        out->nodes[left] = (bvh_binary_node){.first = first, .count = mid - first};
        out->nodes[left + 1] = (bvh_binary_node){.first = mid, .count = end - mid};
        set_bounds(&out->nodes[left], &lbox);
        set_bounds(&out->nodes[left + 1], &rbox);
        nd->first = left;
        nd->count = -1;
        stack[sp++] = (task){left + 1, tk.depth + 1, rc};
        stack[sp++] = (task){left, tk.depth + 1, lc};
    }
    free(refs);
    return 0;
}

void bvh_binary_free(bvh_binary *t)
{
    free(t->nodes);
    free(t->order);
    *t = (bvh_binary){0};
}
