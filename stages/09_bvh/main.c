/* 09_bvh · bounding volume hierarchies
 *
 * Complexity: ★★★☆
 * Shows:      stage 08's renderer with a binned-SAH bounding volume
 *             hierarchy (nearer child first, any-hit early exit for shadow
 *             rays) beside stage 08's grids; the same image, far fewer tests;
 *             --bvh binary walks the lesson's binary tree, --bvh wide (the
 *             default) the same tree made fast
 */
#include "08_grid/accelerated.h"
#include "08_grid/grid.h"
#include "08_grid/hgrid.h"
#include "09_bvh/bvh.h"

int main(int argc, char **argv)
{
    const cli_program program = {"09_bvh", "bounding volume hierarchies with the surface area heuristic",
                                 RT_SCENE_DIR "/09_bvh.nff.xz", 0};
    accel_offer offer = {0};
    grid_offer(&offer);
    hgrid_offer(&offer);
    bvh_offer(&offer);
    return accelerated_main(argc, argv, &program, &offer); /* auto: the BVH */
}
