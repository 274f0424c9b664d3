/* 06_ray_tree · every ray behind one pixel, and how ray trees grow with depth
 *
 * Complexity: ★★★☆
 * Shows:      the binary ray tree of a pixel (--tree X,Y: text, DOT, JSON,
 *             SVG), rays per depth and tree sizes over the image
 *             (--tree-stats), distance attenuation (--distance-attenuation)
 */
#include "06_ray_tree/tree_main.h"

int main(int argc, char **argv)
{
    const cli_program program = {"06_ray_tree", "the ray tree: every ray behind one pixel, and how trees grow",
                                 RT_SCENE_DIR "/06_ray_tree.nff", 0};
    return tree_main(argc, argv, &program, NULL);
}
