/* 01_ray_casting · one ray per pixel, the colour of the nearest sphere
 *
 * Complexity: ★☆☆☆
 * Shows:      the lecture's camera (o, f, x, y) and the nearest-hit rule
 */
#include "01_ray_casting/cast.h"
#include "stage.h"

int main(int argc, char **argv)
{
    /* -------------------------------------------------------------- Setup */
    const cli_program program = {"01_ray_casting", "ray casting: a camera, a pixel plane and the nearest sphere",
                                 RT_SCENE_DIR "/01_ray_casting.nff", 0};
    cli_common opt;
    cli_parse(argc, argv, &program, NULL, 0, &opt);
    scene s;
    if (stage_load(&opt, PRIM_BIT(PRIM_SPHERE), &s) != 0)
        return 1;
    cast_scene cs = {.s = &s};
    if (!camera_from_view(&s.view, s.view.xres, s.view.yres, &cs.cam))
        return stage_fail(&s, "the view is degenerate");

    /* ------------------------------------------------- Loop and cleanup */
    return stage_run(&program, &opt, cast_sample, &cs, &s, false);
}
