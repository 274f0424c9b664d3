/* 07_surfaces · quadrics, polyhedra, CSG, tori, blobs, Bézier patches, glTF meshes
 *
 * Complexity: ★★★☆
 * Shows:      every surface intersected as it is (analytically, or
 *             numerically where it must be), rendered by stage 05's recursive
 *             tracer, with stage 06's ray trees (--tree X,Y)
 */
#include "02_intersections/intersect.h"
#include "06_ray_tree/tree.h"
#include "06_ray_tree/tree_dump.h"
#include "07_surfaces/surfaces.h"
#include "stage.h"

int main(int argc, char **argv)
{
    /* -------------------------------------------------------------- Setup */
    const cli_program program = {"07_surfaces", "more surfaces: quadrics, polyhedra, CSG, tori, blobs, Bezier patches",
                                 RT_SCENE_DIR "/07_surfaces.nff"};
    cli_option extra[16];
    recursive_cli rc;
    tree_cli tc;
    implicit_cli ic;
    int nextra = recursive_add_options(extra, 0, &rc);
    nextra = tree_add_options(extra, nextra, &tc);
    nextra = implicit_add_options(extra, nextra, &ic);
    cli_common opt;
    cli_parse(argc, argv, &program, extra, nextra, &opt);
    scene s;
    if (stage_load(&opt, PRIM_ALL_KINDS, &s) != 0)
        return 1;
    tracer tr;
    surfaces sf = {.s = &s};
    int bad = 0;
    if (recursive_apply_options(&tr, &s, &opt, &rc) != 0 ||
        (bad = tree_apply_options(&tc, &tr, s.view.xres, s.view.yres, program.name)) != 0 ||
        implicit_apply_options(&sf.implicit, &ic, program.name) != 0) {
        scene_free(&s);
        return bad == 1 ? 1 : 2; /* 1: --tree-out cannot be written */
    }
    if (!camera_from_view(&s.view, s.view.xres, s.view.yres, &tr.cam))
        return stage_fail(&s, "the view is degenerate");
    intersect_prepare(&s);
    tr.ctx.query = surfaces_query(&sf);

    /* --------------------------------------------------------------- Loop */
    render_result result;
    int status = stage_render(&opt, tree_sample, &tr, &s, tr.spd, &result);

    /* ------------------------------------------------------------ Cleanup */
    if (status == 0) {
        status = stage_save(&program, &opt, &s, &result);
        if (status == 0 && tc.tree)
            status = tree_dump_pixel(&tr, &tc, opt.quiet, program.name);
        if (status == 0 && tc.stats)
            tree_print_stats(stdout, &result.st);
        render_result_free(&result);
    }
    scene_free(&s);
    return status;
}
