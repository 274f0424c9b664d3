/* tree_main.h · the program of stages 06 and 07, and of 08–10 through stage 08
 *
 * Stage 06's main() is what every later stage's main() does: parse the
 * options of stages 05 and 06, load the scene, set up the recursive tracer
 * with its ray trees, render with tree_sample, write the image, --stats,
 * the --tree dumps and --tree-stats.  A later stage changes only what
 * surfaces the scene may hold and how a ray finds them, so it hands
 * tree_main a tree_stage saying that, and nothing is written twice.
 *
 *   tree_main(argc, argv, program, stage)
 *        the whole program; returns the exit status (0 done, 1 bad input,
 *        2 bad usage).  stage may be NULL (stage 06 itself).
 *
 * A tree_stage (every member may be NULL or 0):
 *   kinds                     the primitive kinds the stage knows (0: NFF's)
 *   features                  the later stages' features it knows
 *                             (scene_feature bits, FEATURES_11; 0: none)
 *   options(ctx, table, n)    appends the stage's own options; the new count
 *   apply(ctx, s, program)    checks them, after the scene is loaded: 0, or
 *                             2 after printing a usage error
 *   prepare(ctx, s, tr, opt, program)
 *        after intersect_prepare: sets tr->ctx.query (new surfaces, an
 *        acceleration structure); 0, or the exit status after printing what
 *        failed (1 bad input, 2 bad usage)
 *   figures(ctx, result, buf, n)
 *        JSON members for --stats ("\"accel\": {...}"); 0, or -1 for none
 *   cleanup(ctx)              frees what prepare made
 */
#ifndef RT_TREE_MAIN_H
#define RT_TREE_MAIN_H

#include <stddef.h>

#include "05_recursive/recursive.h"
#include "cli.h"
#include "render.h"
#include "scene.h"

#define TREE_MAIN_MAX_OPTIONS 48

typedef struct {
    unsigned kinds;
    unsigned features;
    int (*options)(void *ctx, cli_option *table, int n);
    int (*apply)(void *ctx, scene *s, const char *program);
    int (*prepare)(void *ctx, scene *s, tracer *tr, const cli_common *opt, const char *program);
    int (*figures)(void *ctx, const render_result *result, char *buf, size_t n);
    void (*cleanup)(void *ctx);
    void *ctx;
} tree_stage;

int tree_main(int argc, char **argv, const cli_program *program, const tree_stage *stage);

#endif
