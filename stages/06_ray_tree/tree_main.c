/* Stage 06 · The program every later stage runs
 *
 * Teaches:   nothing new: the set-up of stage 06's main(), written once so
 *            that stages 07-10 change only what they teach (tree_main.h)
 * Builds on: 05_recursive (recursive_add_options, recursive_apply_options),
 *            06_ray_tree (tree_sample, tree options, tree_dump_pixel)
 * New:       tree_main()
 */
#include "tree_main.h"

#include <stdio.h>

#include "01_ray_casting/camera.h"
#include "02_intersections/intersect.h"
#include "06_ray_tree/tree.h"
#include "06_ray_tree/tree_dump.h"
#include "stage.h"

int tree_main(int argc, char **argv, const cli_program *program, const tree_stage *stage)
{
    static const tree_stage none = {0};
    const tree_stage *st = stage ? stage : &none;

    /* -------------------------------------------------------------- Setup */
    cli_option table[TREE_MAIN_MAX_OPTIONS];
    recursive_cli rc;
    tree_cli tc;
    int n = recursive_add_options(table, 0, &rc);
    n = tree_add_options(table, n, &tc);
    if (st->options)
        n = st->options(st->ctx, table, n);
    cli_common opt;
    cli_parse(argc, argv, program, table, n, &opt);
    scene s;
    if (stage_load_with(&opt, st->kinds ? st->kinds : PRIM_NFF_KINDS, st->features, &s) != 0)
        return 1;
    tracer tr;
    int bad = 0;
    if (recursive_apply_options(&tr, &s, &opt, &rc) != 0 ||
        (bad = tree_apply_options(&tc, &tr, s.view.xres, s.view.yres, program->name)) != 0 ||
        (st->apply && st->apply(st->ctx, &s, program->name) != 0)) {
        scene_free(&s);
        return bad == 1 ? 1 : 2; /* 1: --tree-out cannot be written */
    }
    if (!camera_from_view(&s.view, s.view.xres, s.view.yres, &tr.cam))
        return stage_fail(&s, "the view is degenerate");
    intersect_prepare(&s);
    int failed = st->prepare ? st->prepare(st->ctx, &s, &tr, &opt, program->name) : 0;
    if (failed) {
        scene_free(&s);
        return failed;
    }

    /* --------------------------------------------------------------- Loop */
    render_result result;
    int status = stage_render(&opt, tree_sample, &tr, &s, tr.spd, &result);

    /* ------------------------------------------------------------ Cleanup */
    if (status == 0) {
        char figures[1024];
        if (!st->figures || st->figures(st->ctx, &result, figures, sizeof figures) != 0)
            figures[0] = '\0';
        status = stage_save_extra(program, &opt, &s, &result, figures[0] ? figures : NULL);
        if (status == 0 && tc.tree)
            status = tree_dump_pixel(&tr, &tc, opt.quiet, program->name);
        if (status == 0 && tc.stats)
            tree_print_stats(stdout, &result.st);
        render_result_free(&result);
    }
    if (st->cleanup)
        st->cleanup(st->ctx);
    scene_free(&s);
    return status;
}
