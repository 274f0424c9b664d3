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
                                 RT_SCENE_DIR "/09_bvh.nff.xz"};
    cli_option extra[ACCELERATED_MAX_OPTIONS];
    grid_params gp;
    hgrid_params hp;
    bvh_params bp;
    int n = grid_add_options(extra, 0, &gp);
    n = hgrid_add_options(extra, n, &hp);
    n = bvh_add_options(extra, n, &bp);
    accel_method grid = grid_method, hgrid = hgrid_method, bvh = bvh_method;
    grid.params = &gp;
    hgrid.params = &hp;
    bvh.params = &bp;
    const accel_method *methods[] = {&grid, &hgrid, &bvh}; /* auto: the BVH */
    return accelerated_main(argc, argv, &program, extra, n, methods, 3);
}
