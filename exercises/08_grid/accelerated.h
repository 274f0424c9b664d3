/* accelerated.h · stage 07's renderer with an acceleration structure (08–10)
 *
 * Stages 08, 09 and 10 differ only in which structures they teach; what a
 * pixel computes is stage 05's recursive trace with stage 06's ray trees
 * over stage 07's surfaces, and every ray's question goes through the
 * structure picked by --accel (common/accel.h).  Each stage's main.c lists
 * the structures it offers (grid_offer, bvh_offer, ...: each adds its
 * method and its lesson's options) and calls accelerated_main.
 *
 *   accelerated_main(argc, argv, program, offer)
 *        stage 06's program (tree_main) with stage 07's options and the
 *        offer's: loads the scene, builds the chosen structure over its
 *        items, renders, writes the image and --stats (with the
 *        structure's figures under "accel"); returns the exit status.  The
 *        offer's last structure is what --accel auto picks for scenes that
 *        are not tiny.
 *   accelerated_build(c, methods, n, items, program, quiet, out)
 *        what accelerated_main does with the items: picks the structure
 *        --accel names among methods[0 .. n-1] (accel_apply_options),
 *        builds it over `items` and, unless quiet, says so on stderr in one
 *        line; 0, or the exit status after printing what failed.  For a
 *        stage that makes its own items (stage 11 moves some of them).
 */
#ifndef RT_ACCELERATED_H
#define RT_ACCELERATED_H

#include <stdbool.h>

#include "accel.h"
#include "cli.h"

int accelerated_main(int argc, char **argv, const cli_program *program, const accel_offer *offer);
int accelerated_build(const accel_cli *c, const accel_method *const *methods, int nmethods,
                      const accel_items *items, const char *program, bool quiet, accel *out);

#endif
