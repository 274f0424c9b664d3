/* 11_distributed · distributed ray tracing: soft shadows, gloss, translucency,
 * depth of field, motion blur
 *
 * Complexity: ★★★★
 * Shows:      Cook's distributed ray tracing over stages 05–10: area lights,
 *             glossy and translucent surfaces, a thin lens, moving
 *             primitives, and three samplers (random, stratified, Sobol')
 *             whose noise falls at different rates; the first noisy stage
 */
#include <assert.h>
#include <stdio.h>

#include "02_intersections/intersect.h"
#include "07_surfaces/surfaces.h"
#include "08_grid/accelerated.h"
#include "08_grid/grid.h"
#include "08_grid/hgrid.h"
#include "09_bvh/bvh.h"
#include "10_kdtree/kdtree.h"
#include "10_kdtree/octree.h"
#include "11_distributed/distributed.h"
#include "11_distributed/motion.h"
#include "stage.h"

enum { MAX_OPTIONS = 64 };

int main(int argc, char **argv)
{
    /* -------------------------------------------------------------- Setup */
    const cli_program program = {"11_distributed",
                                 "distributed ray tracing: soft shadows, gloss, depth of field, motion blur",
                                 RT_SCENE_DIR "/11_distributed.nff", 64};
    accel_offer offer = {0};
    grid_offer(&offer);
    hgrid_offer(&offer);
    bvh_offer(&offer);
    octree_offer(&offer);
    kdtree_offer(&offer);
    cli_option table[MAX_OPTIONS];
    recursive_cli rc;
    implicit_cli ic;
    accel_cli ac;
    distributed_cli dc;
    render_cli rdc;
    int n = recursive_add_options(table, 0, &rc);
    n = implicit_add_options(table, n, &ic);
    n = accel_add_options(table, n, &ac);
    for (int i = 0; i < offer.noptions; i++)
        table[n++] = offer.options[i];
    n = distributed_add_options(table, n, &dc);
    n = render_add_options(table, n, &rdc);
    assert(n <= MAX_OPTIONS);
    cli_common opt;
    cli_parse(argc, argv, &program, table, n, &opt);
    scene s;
    if (stage_load_with(&opt, PRIM_ALL_KINDS, FEATURES_11, &s) != 0)
        return 1;
    distributed d = {.spp = opt.spp, .seed = opt.seed};
    double aperture, focus;
    surfaces sf = {.s = &s};
    if (rc.spd) {
        fprintf(stderr, "%s: --spd is Haines' procedure of stages 05-10 (one ray per pixel corner), not a sampler\n"
                        "try '%s --help'\n", program.name, program.name);
        scene_free(&s);
        return 2;
    }
    if (render_apply_options(&rdc, &opt, &program) != 0 || recursive_apply_options(&d.tr, &s, &opt, &rc) != 0 ||
        distributed_apply_options(&d, &s, &dc, program.name, &aperture, &focus) != 0 ||
        implicit_apply_options(&sf.implicit, &ic, program.name) != 0) {
        scene_free(&s);
        return 2;
    }
    if (!lens_from_view(&s.view, s.view.xres, s.view.yres, aperture, focus, &d.lens))
        return stage_fail(&s, "the view is degenerate");
    d.tr.cam = d.lens.cam;
    intersect_prepare(&s);
    char err[1024];
    if (area_lights_find(&s, &d.lights, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        scene_free(&s);
        return 1;
    }

    /* Stage 07's items, the moving ones moved, under the chosen structure. */
    surfaces_items it;
    motion_items mi;
    accel a;
    const accel_method *methods[ACCEL_OFFER_MAX_METHODS];
    for (int i = 0; i < offer.nmethods; i++)
        methods[i] = &offer.methods[i];
    if (surfaces_items_make(&sf, &it) != 0 || motion_items_make(&it, &mi) != 0) {
        fprintf(stderr, "%s: out of memory (or a primitive without finite bounds) making the items\n", s.path);
        return 1;
    }
    int status = accelerated_build(&ac, methods, offer.nmethods, &mi.items, program.name, opt.quiet, &a);
    if (status == 0) {
        d.tr.ctx.query = accel_query(&a);

        /* ----------------------------------------------------------- Loop */
        render_result result;
        const render_job how = {.pixel_sample = distributed_sample, .ctx = &d};
        status = stage_render_with(&program, &opt, &rdc, &how, &s, &result);

        /* -------------------------------------------------------- Cleanup */
        if (status == 0) {
            char figures[1024];
            if (accel_info_json(&a, result.time_s, &result.st, figures, sizeof figures) != 0)
                figures[0] = '\0';
            status = stage_save_with(&program, &opt, &rdc, &s, &result, figures[0] ? figures : NULL);
            render_result_free(&result);
        }
        accel_free(&a);
    }
    motion_items_free(&mi);
    surfaces_items_free(&it);
    area_lights_free(&d.lights);
    scene_free(&s);
    return status;
}
