/* 05_recursive · Whitted's recursive ray tracer: reflection and refraction
 *
 * Complexity: ★★★☆
 * Shows:      mirrors, glass, total internal reflection, the stop rules;
 *             --spd renders by Haines' SPD procedure and --stats counts its rays
 */
#include "02_intersections/intersect.h"
#include "05_recursive/recursive.h"
#include "stage.h"

int main(int argc, char **argv)
{
    /* -------------------------------------------------------------- Setup */
    const cli_program program = {"05_recursive", "recursive ray tracing: local + Ks x reflected + T x transmitted",
                                 RT_SCENE_DIR "/05_recursive.nff", 0};
    cli_option extra[8];
    recursive_cli rc;
    int nextra = recursive_add_options(extra, 0, &rc);
    cli_common opt;
    cli_parse(argc, argv, &program, extra, nextra, &opt);
    scene s;
    if (stage_load(&opt, PRIM_NFF_KINDS, &s) != 0)
        return 1;
    tracer tr;
    if (recursive_apply_options(&tr, &s, &opt, &rc) != 0) {
        scene_free(&s);
        return 2;
    }
    if (!camera_from_view(&s.view, s.view.xres, s.view.yres, &tr.cam))
        return stage_fail(&s, "the view is degenerate");
    intersect_prepare(&s);

    /* ------------------------------------------------- Loop and cleanup */
    return stage_run(&program, &opt, recursive_sample, &tr, &s, tr.spd);
}
