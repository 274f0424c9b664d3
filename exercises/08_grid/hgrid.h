/* hgrid.h · the hierarchical grid: uniform grids inside dense cells (stage 08)
 *
 * A uniform grid sizes its cells for the scene's average density, so a
 * scene whose items crowd into a small part of its box (the "teapot in a
 * stadium": a large room of a few big polygons with a detailed object in
 * one corner) puts the whole detailed object into one or two cells, and a
 * ray through them tests all its items.  The hierarchical grid gives each
 * cell that still holds more than max_items_leaf items its own uniform grid
 * over the part of the cell its items occupy, and so on down to max_depth
 * levels of sub-grids (Jevans & Wyvill, "Adaptive voxel subdivision for ray
 * tracing", Graphics Interface '89).  Items whose box covers the whole of
 * that part would fall into every sub-cell; they stay in the cell itself.
 * A ray walks the top grid by 3D-DDA (grid.h) and, in a cell with a
 * sub-grid, walks the sub-grid over the cell's stretch of the ray; one
 * mailbox serves the whole walk.  It answers exactly as the linear search.
 *
 *   hgrid_default_params()
 *        every level by grid_default_params()'s rule and density; a
 *        sub-grid for a cell of more than 8 items, at most 3 levels of
 *        sub-grids (measured: see hgrid.c).
 *   hgrid_add_options(table, n, p)
 *        sets *p to the defaults and appends --hgrid-density D,
 *        --hgrid-leaf N and --hgrid-depth N writing into *p; returns the
 *        new count.
 *   hgrid_method
 *        name "hgrid", stage "08_grid"; params: const hgrid_params * (NULL:
 *        the defaults).  Figures: nodes = cells of every grid, leaves =
 *        cells without a sub-grid, empty = leaves with no item, refs = item
 *        references held by all cells, depth = levels of grids (1: the top
 *        grid alone).
 */
#ifndef RT_HGRID_H
#define RT_HGRID_H

#include "08_grid/grid.h"
#include "accel.h"
#include "cli.h"

typedef struct {
    grid_params top;    /* rule, density and clamp of the top grid and of every sub-grid */
    int max_items_leaf; /* a cell with more items than this (not counting those that cover it) is subdivided */
    int max_depth;      /* levels of sub-grids below the top grid (0: a uniform grid) */
} hgrid_params;

hgrid_params hgrid_default_params(void);
int hgrid_add_options(cli_option *table, int n, hgrid_params *p);
/* hgrid_method and its options, for --accel (accel_offer, common/accel.h) */
void hgrid_offer(accel_offer *o);

extern const accel_method hgrid_method;

#endif
