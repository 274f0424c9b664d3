/* grid.h · the uniform grid: cells, 3D-DDA and mailboxes (stage 08)
 *
 * The scene's box is cut into res[0] x res[1] x res[2] equal cells; every
 * cell lists the items whose (padded) box overlaps it.  A ray walks the
 * cells it pierces in the order it pierces them (Amanatides & Woo's 3D-DDA)
 * and tests only their items, so it stops in the first cell that holds its
 * nearest hit instead of testing every item.  It implements the
 * accel_method of common/accel.h and answers exactly as the linear search.
 *
 * The resolution (how many cells a side), for N items and density D:
 *   GRID_RES_REGULAR  round(D N^(1/3)) cells on every axis, whatever the
 *                     box's shape (the "n^(1/3) rule")
 *   GRID_RES_WOO      cube cells, D^3 N of them in all: side
 *                     s = (V / (D^3 N))^(1/3), res = round(extent / s)
 *   GRID_RES_HETERO   cube cells, D N of them in all (Klimaszewski):
 *                     s = (V / (D N))^(1/3), res = round(extent / s)
 *   An axis of extent 0, or thinner than one cell, gets one cell, and the
 *   cell budget goes to the others (a flat scene gets a 2-D grid); every
 *   axis gets at least one cell.  grid_resolution() leaves the upper clamp
 *   (max_cells_axis) to the build.
 *
 *   grid_default_params()
 *        the hetero rule, density 2, at most 512 cells an axis (measured:
 *        see grid.c).
 *   grid_add_options(table, n, p)
 *        sets *p to the defaults and appends --grid-res regular|woo|hetero
 *        and --grid-density D writing into *p; returns the new count.
 *   grid_resolution(rule, density, n_items, box, res)
 *        the rule's cells per axis into res[0..2], each >= 1 (1 x 1 x 1 for
 *        no items or an empty box).
 *   grid_method
 *        name "grid", stage "08_grid"; params: const grid_params * (NULL:
 *        the defaults).  Figures: nodes = leaves = cells, empty = cells
 *        with no item, refs = item references over all cells, depth 1.
 *
 * The pieces, for hgrid.c and the later stages:
 *   grid_frame_make(f, box, res)     a grid's geometry: box, res, cell sizes
 *   grid_cell_range(f, b, lo, hi)    the cells box b overlaps, clamped into
 *                                    the grid (inclusive index ranges)
 *   grid_cell_box(f, cell)           the box of cell (x, y, z)
 *   grid_bin(f, box, ids, n, out)    lists items in cells (compact row
 *                                    layout: out->start[ncells + 1],
 *                                    out->item[refs]); ids NULL: 0 .. n-1;
 *                                    0, or -1 when out of memory
 *   grid_cells_free(c)
 *   grid_dda_start(w, f, r, inv_d, t_min, t_max)
 *        clips the ray to the grid and puts the walk in the first cell
 *        (w->cell, w->index, its stretch [w->t_enter, w->t_exit]); false
 *        when the ray misses the grid within [t_min, t_max].  inv_d is 1/d
 *        per component (±inf where d is 0).
 *   grid_dda_next(w)
 *        steps into the next cell along the ray; false when it leaves.
 *        Walls crossed at the same t are crossed one at a time, x before y
 *        before z (the walk then visits a cell it only touches).
 *   grid_walk(box, res, r, t_min, t_max, cells, max)
 *        the cells a ray visits, in order, until it leaves the grid or
 *        enters a cell beyond t_max (a cell whose exit is at or beyond
 *        t_max is the last); writes up to max of them as (x, y, z) and
 *        returns how many it visited.  For hand-checked tests.
 *   mailbox_init(m), mailbox_seen(m, item)
 *        a per-ray memory of recently tested items: seen() is true when the
 *        item was already tested by this ray (and false, remembering it,
 *        otherwise).  It may forget (then an item is tested twice, which
 *        costs time but never changes the answer), but never claims an item
 *        it was not given.
 *   grid_search, grid_search_items(s, mb, item, n)
 *        one search along a ray, for the nearest hit or for any hit: tests
 *        the items of a cell or leaf that a walk visits, each once (see
 *        "one walk, two questions" below).
 */
#ifndef RT_GRID_H
#define RT_GRID_H

#include <stdbool.h>
#include <string.h>

#include "accel.h"
#include "cli.h"

typedef enum { GRID_RES_REGULAR, GRID_RES_WOO, GRID_RES_HETERO } grid_res_rule;

typedef struct {
    grid_res_rule rule;
    double density;     /* D of the rule: cells a side per item^(1/3) (regular, Woo), cells per item (hetero) */
    int max_cells_axis; /* upper clamp on every axis */
} grid_params;

grid_params grid_default_params(void);
int grid_add_options(cli_option *table, int n, grid_params *p);
/* grid_method and its options, for --accel (accel_offer, common/accel.h) */
void grid_offer(accel_offer *o);
void grid_resolution(grid_res_rule rule, double density, long n_items, aabb box, int res[3]);

extern const accel_method grid_method;

/* ---------------------------------------------------------------- the pieces */

typedef struct {
    aabb box;
    int res[3];
    double size[3];     /* a cell's extent along each axis */
    double inv_size[3]; /* 1 / size (0 along an axis of no extent) */
} grid_frame;

typedef struct {
    int *start; /* start[c] .. start[c+1]-1: cell c's entries in item[] */
    int *item;  /* item numbers, ascending within a cell */
    long refs;  /* start[ncells] */
} grid_cells;

void grid_frame_make(grid_frame *f, aabb box, const int res[3]);
void grid_cell_range(const grid_frame *f, aabb b, int lo[3], int hi[3]);
aabb grid_cell_box(const grid_frame *f, const int cell[3]);
int grid_bin(const grid_frame *f, const aabb *box, const int *ids, int n, grid_cells *out);
void grid_cells_free(grid_cells *c);

typedef struct {
    int cell[3];        /* the current cell */
    int index;          /* its number: x + res[0] (y + res[1] z) */
    int step[3];        /* +1 or -1: the way the ray goes along each axis */
    int index_step[3];  /* what one step along each axis adds to index */
    int out[3];         /* the cell index past the last on each axis: res or -1 */
    double t_next[3];   /* Amanatides & Woo's tMax: t at the next wall on each axis */
    double t_delta[3];  /* tDelta: t it takes to cross one cell along each axis */
    double t_enter, t_exit; /* the current cell's stretch of the ray */
} grid_dda;

bool grid_dda_start(grid_dda *w, const grid_frame *f, ray r, vec3 inv_d, double t_min, double t_max);
bool grid_dda_next(grid_dda *w);
int grid_walk(aabb box, const int res[3], ray r, double t_min, double t_max, int (*cells)[3], int max);

/* ---------------------------------------------------------------- mailboxes */

/* An item whose box spans several cells is listed in each of them; the
 * mailbox (Amanatides & Woo 1987, sec. 4; Arnaldi, Priol & Bouatouch 1987)
 * makes the ray test it once.  The classic mailbox is a "last ray" number
 * stored with each item, but our structures are shared read-only by every
 * thread, so the memory is the ray's own, on its stack: a small
 * direct-mapped table, slot item & (MAILBOX_SIZE - 1).  Two items that share
 * a slot evict each other, and the evicted one is tested again if a later
 * cell lists it; the answer cannot change, because a test repeated with the
 * same t_min and a bound that has only shrunk since (accel_try's bound is
 * the best hit so far) finds nothing it did not find the first time.
 * 128 slots: a ray rarely meets more distinct items than that before its
 * hit, and clearing them (512 bytes) costs less than one sphere test. */
#define MAILBOX_SIZE 128

typedef struct {
    int id[MAILBOX_SIZE];
} mailbox;

static inline void mailbox_init(mailbox *m)
{
    memset(m->id, 0xff, sizeof m->id); /* every slot -1: no item */
}

static inline bool mailbox_seen(mailbox *m, int item)
{
    int *slot = &m->id[item & (MAILBOX_SIZE - 1)];
    if (*slot == item)
        return true;
    *slot = item;
    return false;
}

/* ---------------------------------------------------------------- one walk, two questions */

/* A structure answers two questions with one walk: the nearest hit (an eye
 * or a reflected ray) and whether anything is hit at all (a shadow ray).
 * The walk is the same; what differs is what a hit does.  The nearest-hit
 * search keeps the best hit so far in *ah and goes on while a later cell
 * or leaf could still hold a nearer one; the any-hit search ends at its
 * first hit.  Either way ah->h.t is where the search ends (t_max until a
 * nearest hit shrinks it), so a walk's stop rule is the same for both.
 * The grids of stage 08 and the trees of stage 10 walk with it. */
typedef struct {
    const accel_items *items;
    ray r;
    double t_min;
    accel_hit *ah; /* the best hit so far, after accel_hit_init(ah, t_max) */
    bool any_hit;  /* a shadow ray: the first hit ends the search (its item in ah->item) */
    stats *st;
} grid_search;

/* Tests the items item[0 .. n-1] of one cell or leaf, each only if the ray
 * has not tested it before (mb: the walk's mailbox); true when the search
 * is over: an any-hit search met an item. */
static inline bool grid_search_items(const grid_search *s, mailbox *mb, const int *item, int n)
{
    for (int j = 0; j < n; j++) {
        if (mailbox_seen(mb, item[j]))
            continue;
        if (!s->any_hit) {
            accel_try(s->items, item[j], s->r, s->t_min, s->ah, s->st);
        } else if (accel_try_any(s->items, item[j], s->r, s->t_min, s->ah->h.t, s->st)) {
            s->ah->item = item[j];
            return true;
        }
    }
    return false;
}

#endif
