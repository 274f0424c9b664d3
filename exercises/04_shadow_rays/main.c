/* 04_shadow_rays · Phong shading with one shadow ray per light
 *
 * Complexity: ★★☆☆
 * Shows:      shadows, shadow acne (--shadow-bias 0), shadows of glass
 */
#include "02_intersections/intersect.h"
#include "04_shadow_rays/shadow.h"
#include "stage.h"

int main(int argc, char **argv)
{
    /* -------------------------------------------------------------- Setup */
    const cli_program program = {"04_shadow_rays", "shadow rays: a point is lit only if nothing blocks the light",
                                 RT_SCENE_DIR "/04_shadow_rays.nff", 0};
    double bias = -1;
    int mode = SHADOW_OPAQUE;
    cli_option extra[2];
    int nextra = shadow_add_options(extra, 0, &bias, &mode);
    cli_common opt;
    cli_parse(argc, argv, &program, extra, nextra, &opt);
    scene s;
    if (stage_load(&opt, PRIM_NFF_KINDS, &s) != 0)
        return 1;
    shadow_scene ss = {.ctx = {.s = &s}};
    shadow_apply_options(&ss.shadow, &s, bias, mode);
    if (!camera_from_view(&s.view, s.view.xres, s.view.yres, &ss.cam))
        return stage_fail(&s, "the view is degenerate");
    intersect_prepare(&s);

    /* ------------------------------------------------- Loop and cleanup */
    return stage_run(&program, &opt, shadow_sample, &ss, &s, false);
}
