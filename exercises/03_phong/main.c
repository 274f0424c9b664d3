/* 03_phong · Phong illumination with coloured point lights, no shadows yet
 *
 * Complexity: ★★☆☆
 * Shows:      ambient + diffuse + specular at every visible point
 */
#include "02_intersections/intersect.h"
#include "03_phong/phong.h"
#include "stage.h"

int main(int argc, char **argv)
{
    /* -------------------------------------------------------------- Setup */
    const cli_program program = {"03_phong", "Phong illumination with coloured point lights (no shadows)",
                                 RT_SCENE_DIR "/03_phong.nff", 0};
    double ambient = -1;
    const cli_option extra[] = {
        {"ambient", OPT_DOUBLE, &ambient, "A", "ambient light intensity (default: the scene's, 0.1)", NULL, 0, 1},
    };
    cli_common opt;
    cli_parse(argc, argv, &program, extra, 1, &opt);
    scene s;
    if (stage_load(&opt, PRIM_NFF_KINDS, &s) != 0)
        return 1;
    if (ambient >= 0)
        s.ambient = ambient;
    phong_scene ps = {.s = &s};
    if (!camera_from_view(&s.view, s.view.xres, s.view.yres, &ps.cam))
        return stage_fail(&s, "the view is degenerate");
    intersect_prepare(&s);

    /* ------------------------------------------------- Loop and cleanup */
    return stage_run(&program, &opt, phong_sample, &ps, &s, false);
}
