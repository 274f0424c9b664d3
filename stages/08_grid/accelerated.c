/* Stage 08 · The accelerated renderer
 *
 * Teaches:   an acceleration structure changes how fast, never what: the
 *            same scene_query answered by a structure instead of the linear
 *            search gives the same image and the same ray counts
 * Slides:    "Ray Tracing Acceleration"
 * Builds on: 05_recursive (tracer), 06_ray_tree (tree_sample, --tree),
 *            07_surfaces (surfaces_items_make), common/accel.h
 * New:       accelerated_main()
 */
#include "accelerated.h"

#include <stdio.h>
#include <string.h>

#include "02_intersections/intersect.h"
#include "06_ray_tree/tree.h"
#include "06_ray_tree/tree_dump.h"
#include "07_surfaces/surfaces.h"
#include "stage.h"

/* One line about the structure, for people watching the terminal. */
static void report(const char *program, const accel *a, int items)
{
    fprintf(stderr, "%s: %s over %d items%s%s, built in %.3f s\n", program, a->method.name, items,
            a->info.shape[0] ? ": " : "", a->info.shape, a->info.build_s);
}

int accelerated_main(int argc, char **argv, const cli_program *program, const cli_option *extra, int nextra,
                     const accel_method *const *methods, int nmethods)
{
    /* -------------------------------------------------------------- Setup */
    cli_option table[ACCELERATED_MAX_OPTIONS + 16];
    recursive_cli rc;
    tree_cli tc;
    implicit_cli ic;
    accel_cli ac;
    int n = recursive_add_options(table, 0, &rc);
    n = tree_add_options(table, n, &tc);
    n = implicit_add_options(table, n, &ic);
    n = accel_add_options(table, n, &ac);
    for (int i = 0; i < nextra && i < ACCELERATED_MAX_OPTIONS; i++)
        table[n++] = extra[i];
    cli_common opt;
    cli_parse(argc, argv, program, table, n, &opt);

    scene s;
    if (stage_load(&opt, PRIM_ALL_KINDS, &s) != 0)
        return 1;
    tracer tr;
    surfaces sf = {.s = &s};
    int bad = 0;
    if (recursive_apply_options(&tr, &s, &opt, &rc) != 0 ||
        (bad = tree_apply_options(&tc, &tr, s.view.xres, s.view.yres, program->name)) != 0 ||
        implicit_apply_options(&sf.implicit, &ic, program->name) != 0) {
        scene_free(&s);
        return bad == 1 ? 1 : 2; /* 1: --tree-out cannot be written */
    }
    if (!camera_from_view(&s.view, s.view.xres, s.view.yres, &tr.cam))
        return stage_fail(&s, "the view is degenerate");
    intersect_prepare(&s);

    surfaces_items it;
    if (surfaces_items_make(&sf, &it) != 0)
        return stage_fail(&s, "out of memory (or a primitive without finite bounds) making the items");
    const accel_method *method;
    if (accel_apply_options(&ac, methods, nmethods, it.items.n, program->name, &method) != 0) {
        surfaces_items_free(&it);
        scene_free(&s);
        return 2;
    }
    accel a;
    if (accel_build(method, &it.items, &a) != 0) {
        surfaces_items_free(&it);
        scene_free(&s);
        return 1;
    }
    if (!opt.quiet)
        report(program->name, &a, it.items.n);
    tr.ctx.query = accel_query(&a);

    /* --------------------------------------------------------------- Loop */
    render_result result;
    int status = stage_render(&opt, tree_sample, &tr, &s, tr.spd, &result);

    /* ------------------------------------------------------------ Cleanup */
    if (status == 0) {
        char figures[1024];
        if (accel_info_json(&a, result.time_s, &result.st, figures, sizeof figures) != 0)
            figures[0] = '\0';
        status = stage_save_extra(program, &opt, &s, &result, figures);
        if (status == 0 && tc.tree)
            status = tree_dump_pixel(&tr, &tc, opt.quiet, program->name);
        if (status == 0 && tc.stats)
            tree_print_stats(stdout, &result.st);
        render_result_free(&result);
    }
    accel_free(&a);
    surfaces_items_free(&it);
    scene_free(&s);
    return status;
}
