/* 08_grid · acceleration by uniform and hierarchical grids
 *
 * Complexity: ★★★☆
 * Shows:      stage 07's renderer with every ray's question answered by a
 *             uniform grid (3D-DDA, mailboxes) or a hierarchy of grids; the
 *             image and the ray counts are those of the linear search
 */
#include "08_grid/accelerated.h"
#include "08_grid/grid.h"
#include "08_grid/hgrid.h"

int main(int argc, char **argv)
{
    const cli_program program = {"08_grid", "acceleration by uniform and hierarchical grids",
                                 RT_SCENE_DIR "/08_grid.nff", 0};
    accel_offer offer = {0};
    hgrid_offer(&offer);
    grid_offer(&offer);
    return accelerated_main(argc, argv, &program, &offer); /* auto: the uniform grid */
}
