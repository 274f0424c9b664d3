/* 10_kdtree · kd-trees and octrees
 *
 * Complexity: ★★★★
 * Shows:      spatial subdivision: a kd-tree built by the surface area
 *             heuristic and an octree, both walked front to back, beside
 *             stage 08's grids and stage 09's BVH; every one gives the same
 *             image
 */
#include "08_grid/accelerated.h"
#include "08_grid/grid.h"
#include "08_grid/hgrid.h"
#include "09_bvh/bvh.h"
#include "10_kdtree/kdtree.h"
#include "10_kdtree/octree.h"

int main(int argc, char **argv)
{
    const cli_program program = {"10_kdtree", "kd-trees and octrees: spatial subdivision walked front to back",
                                 RT_SCENE_DIR "/10_kdtree.nff", 0};
    accel_offer offer = {0};
    grid_offer(&offer);
    hgrid_offer(&offer);
    bvh_offer(&offer);
    octree_offer(&offer);
    kdtree_offer(&offer);
    return accelerated_main(argc, argv, &program, &offer); /* auto: the kd-tree */
}
