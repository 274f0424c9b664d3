/* 02_intersections · every NFF surface, shown by its normals or its colour
 *
 * Complexity: ★★☆☆
 * Shows:      planes, spheres, triangles, polygons (convex or not), cones and
 *             cylinders, smooth patches; the nearest hit over all of them
 */
#include "02_intersections/intersect.h"
#include "02_intersections/show.h"
#include "stage.h"

int main(int argc, char **argv)
{
    /* -------------------------------------------------------------- Setup */
    const cli_program program = {"02_intersections", "ray-surface intersections: every NFF primitive",
                                 RT_SCENE_DIR "/02_intersections.nff", 0};
    static const char *const shows[] = {"normal", "color", NULL};
    int show = SHOW_NORMAL;
    const cli_option extra[] = {
        {"show", OPT_CHOICE, &show, "WHAT", "what a hit shows (default normal)", shows, 0, 0},
    };
    cli_common opt;
    cli_parse(argc, argv, &program, extra, 1, &opt);
    scene s;
    if (stage_load(&opt, PRIM_NFF_KINDS, &s) != 0)
        return 1;
    show_scene ss = {.s = &s, .mode = (show_mode)show};
    if (!camera_from_view(&s.view, s.view.xres, s.view.yres, &ss.cam))
        return stage_fail(&s, "the view is degenerate");
    intersect_prepare(&s);

    /* ------------------------------------------------- Loop and cleanup */
    return stage_run(&program, &opt, show_sample, &ss, &s, false);
}
