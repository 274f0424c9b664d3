/* stage.h · what every stage's main() does around its lesson
 *
 * Loading and saving are the same in every stage, so they live here and a
 * stage's main.c stays a page long: parse options (cli.h), stage_load,
 * set up the lesson, render() (render.h), stage_save.
 *
 *   stage_load(opt, allowed_kinds, s)
 *        loads opt->scene into s, refuses primitive kinds the stage does not
 *        know ("path:line: cone is introduced in stage 02_intersections"),
 *        applies -W/-H (one of them alone keeps the scene's aspect ratio).
 *        Prints the message and returns 1 on failure, 0 on success.
 *        It refuses every feature of a later stage (scene_feature).
 *   stage_load_with(opt, allowed_kinds, allowed_features, s)
 *        the same, also accepting the features in the bit mask
 *        allowed_features (FEATURE_BIT()s, FEATURES_11), refusing the others
 *        ("path:line: gloss is introduced in stage 11_distributed"); of a
 *        refused kind and a refused feature, the one on the earlier line is
 *        reported.
 *   stage_render(opt, sample, ctx, s, corners, out)
 *        runs render() at the scene's (overridden) resolution with the
 *        common options (corners: SPD eye rays at pixel corners); prints a
 *        message and returns 1 on failure.  Interrupted (Ctrl-C), it prints
 *        "interrupted: no image written" and ends the process by
 *        the signal, which a shell reports as 130 (128 + 2).
 *   stage_save(program, opt, s, result)
 *        writes the image (-o) and the statistics (--stats); prints one line
 *        (image written, time) unless --quiet.  Returns 0, or 1 after
 *        printing what failed.
 *   stage_run(program, opt, sample, ctx, s, corners)
 *        the rest of a simple stage's main(): stage_render, stage_save,
 *        and scene_free(s); returns the exit status.
 *   stage_render_with(program, opt, rc, how, s, out)
 *        stage_render for stages with render.h's options (11 on): `how` is
 *        the stage's part of the job (sample or pixel_sample, ctx,
 *        corners); size, spp, threads, seed and --quiet come from opt,
 *        want_variance, adaptive_tol and min_spp from rc (after
 *        render_apply_options; NULL: none).  --variance, --adaptive or
 *        --spp-map with corners (SPD) is a usage error (2): a corner ray
 *        is traced once.
 *   stage_save_with(program, opt, rc, s, result, extra_json)
 *        stage_save_extra, then --variance (result->variance_of_mean) and
 *        --spp-map (render_spp_map, or the counts as .pfm), each written
 *        atomically after the image; with --adaptive, --stats gains
 *        "adaptive": {"tol", "min_spp", "max_spp", "samples" (in all),
 *        "samples_per_pixel" (their mean)} and the line written names the
 *        mean samples per pixel.  rc NULL: stage_save_extra.
 *   stage_fail(s, message)
 *        for a scene a lesson cannot use: prints "path: message", frees s,
 *        returns 1.
 */
#ifndef RT_STAGE_H
#define RT_STAGE_H

#include "cli.h"
#include "render.h"
#include "scene.h"

int stage_load(const cli_common *opt, unsigned allowed_kinds, scene *s);
int stage_load_with(const cli_common *opt, unsigned allowed_kinds, unsigned allowed_features, scene *s);
int stage_render(const cli_common *opt, render_sample_fn sample, const void *ctx, const scene *s, bool corners,
                 render_result *out);
int stage_save(const cli_program *program, const cli_common *opt, const scene *s, const render_result *r);
/* stage_save with more members for the --stats object (extra_json: NULL or
 * "\"accel\": {...}", see accel_info_json). */
int stage_save_extra(const cli_program *program, const cli_common *opt, const scene *s, const render_result *r,
                     const char *extra_json);
int stage_render_with(const cli_program *program, const cli_common *opt, const render_cli *rc, const render_job *how,
                      const scene *s, render_result *out);
int stage_save_with(const cli_program *program, const cli_common *opt, const render_cli *rc, const scene *s,
                    const render_result *r, const char *extra_json);
int stage_run(const cli_program *program, const cli_common *opt, render_sample_fn sample, const void *ctx, scene *s,
              bool corners);
/* Prints "path: message", frees the scene and returns 1 (bad input). */
int stage_fail(scene *s, const char *message);

#endif
