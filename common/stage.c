/* stage.c · loading, rendering and saving as every stage does it
 *
 * Errors are reported here, once, where they happen; main() only turns the
 * status into the exit code (1: bad input).
 */
#include "stage.h"

#include <signal.h>
#include <stdio.h>
#include <string.h>

#include "nff.h"
#include "scene_gltf.h"

/* A glTF file (.gltf or .glb) is a whole scene too, from stage 07 on. */
static bool is_gltf(const char *path)
{
    size_t n = strlen(path);
    return (n >= 5 && strcmp(path + n - 5, ".gltf") == 0) || (n >= 4 && strcmp(path + n - 4, ".glb") == 0);
}

int stage_load(const cli_common *opt, unsigned allowed_kinds, scene *s)
{
    return stage_load_with(opt, allowed_kinds, 0, s);
}

int stage_load_with(const cli_common *opt, unsigned allowed_kinds, unsigned allowed_features, scene *s)
{
    char err[1024], feature_err[1024];
    if (is_gltf(opt->scene) && !(allowed_kinds & PRIM_BIT(PRIM_MESH))) {
        fprintf(stderr, "%s: glTF scenes are introduced in stage %s\n", opt->scene, prim_kind_stage(PRIM_MESH));
        return 1;
    }
    if (is_gltf(opt->scene) ? scene_load_gltf(opt->scene, s, err, sizeof err) != 0
                            : nff_load(opt->scene, s, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        return 1;
    }
    /* Of a refused kind and a refused feature, the earlier line is told. */
    int kind_line = scene_check_kinds(s, allowed_kinds, err, sizeof err);
    int feature_line = scene_check_features(s, allowed_features, feature_err, sizeof feature_err);
    if (kind_line || feature_line) {
        fprintf(stderr, "%s\n", feature_line && (!kind_line || feature_line <= kind_line) ? feature_err : err);
        scene_free(s);
        return 1;
    }
    /* -W or -H alone keeps the scene's aspect ratio. */
    view *v = &s->view;
    if (opt->width && opt->height) {
        v->xres = opt->width;
        v->yres = opt->height;
    } else if (opt->width) {
        double h = (double)opt->width * v->yres / v->xres;
        v->yres = h < 1 ? 1 : h > SCENE_MAX_RES ? SCENE_MAX_RES : (int)(h + 0.5);
        v->xres = opt->width;
    } else if (opt->height) {
        double w = (double)opt->height * v->xres / v->yres;
        v->xres = w < 1 ? 1 : w > SCENE_MAX_RES ? SCENE_MAX_RES : (int)(w + 0.5);
        v->yres = opt->height;
    }
    return 0;
}

/* The render has stopped and nothing is written: now end as the signal
 * would have, so that a calling shell sees status 128 + signal and a
 * script's loop stops too (a shell that gets the same Ctrl-C keeps going
 * when its child merely exits 130: it takes that as handled).  Should the
 * signal be blocked, the same status is returned for main to exit with. */
static int die_of(int sig)
{
    fflush(NULL);
    signal(sig, SIG_DFL);
    raise(sig);
    return 128 + sig;
}

int stage_render(const cli_common *opt, render_sample_fn sample, const void *ctx, const scene *s, bool corners,
                 render_result *out)
{
    const render_job how = {.sample = sample, .ctx = ctx, .corners = corners};
    return stage_render_with(NULL, opt, NULL, &how, s, out);
}

int stage_render_with(const cli_program *program, const cli_common *opt, const render_cli *rc, const render_job *how,
                      const scene *s, render_result *out)
{
    render_job job = *how;
    job.width = s->view.xres;
    job.height = s->view.yres;
    job.spp = opt->spp;
    job.threads = opt->threads;
    job.seed = opt->seed;
    job.quiet = opt->quiet;
    if (rc) {
        if (how->corners && (rc->variance || rc->adaptive_tol > 0)) {
            fprintf(stderr, "%s: --%s: not with eye rays at pixel corners (SPD): each is traced once\ntry '%s --help'\n",
                    program->name, rc->variance ? "variance" : "adaptive", program->name);
            return 2;
        }
        job.want_variance = how->want_variance || rc->variance;
        job.adaptive_tol = rc->adaptive_tol;
        job.min_spp = rc->min_spp;
    }
    switch (render(&job, out)) {
    case RENDER_OK:
        return 0;
    case RENDER_INTERRUPTED:
        fprintf(stderr, "interrupted: no image written\n");
        return die_of(out->signal);
    default:
        fprintf(stderr, "out of memory for a %d x %d image\n", job.width, job.height);
        return 1;
    }
}

int stage_save(const cli_program *program, const cli_common *opt, const scene *s, const render_result *r)
{
    return stage_save_extra(program, opt, s, r, NULL);
}

int stage_save_extra(const cli_program *program, const cli_common *opt, const scene *s, const render_result *r,
                     const char *extra_json)
{
    return stage_save_with(program, opt, NULL, s, r, extra_json);
}

/* --spp-map: the picture, or the counts themselves as .pfm. */
static int write_spp_map(const render_cli *rc, int cap, const render_result *r, char *err, size_t errlen)
{
    if (image_has_extension(rc->spp_map, ".pfm"))
        return image_write(&r->count, rc->spp_map, err, errlen);
    image map;
    if (render_spp_map(&r->count, rc->min_spp, cap, &map) != 0) {
        snprintf(err, errlen, "%s: out of memory", rc->spp_map);
        return -1;
    }
    int status = image_write(&map, rc->spp_map, err, errlen);
    image_free(&map);
    return status;
}

/* With --adaptive, --stats tells where the samples went: "adaptive": {...},
 * before the stage's own members. */
static const char *adaptive_json(const render_cli *rc, const cli_common *opt, const render_result *r,
                                 const char *extra_json, char *buf, size_t n)
{
    if (!rc || !(rc->adaptive_tol > 0))
        return extra_json;
    long pixels = (long)r->mean.width * r->mean.height;
    int k = snprintf(buf, n,
                     "\"adaptive\": {\"tol\": %.6g, \"min_spp\": %d, \"max_spp\": %d, \"samples\": %llu, "
                     "\"samples_per_pixel\": %.6g}%s%s",
                     rc->adaptive_tol, rc->min_spp, opt->spp, (unsigned long long)r->samples,
                     pixels ? (double)r->samples / pixels : 0.0, extra_json ? ",\n  " : "",
                     extra_json ? extra_json : "");
    return k >= 0 && (size_t)k < n ? buf : extra_json;
}

int stage_save_with(const cli_program *program, const cli_common *opt, const render_cli *rc, const scene *s,
                    const render_result *r, const char *extra_json)
{
    char err[1024], fallback[256];
    const char *out = cli_output_path(program, opt, fallback, sizeof fallback);
    if (image_write(&r->mean, out, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        return 1;
    }
    if (rc && rc->variance && image_write(&r->variance_of_mean, rc->variance, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        return 1;
    }
    if (rc && rc->spp_map && write_spp_map(rc, opt->spp, r, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        return 1;
    }
    char json[4096];
    extra_json = adaptive_json(rc, opt, r, extra_json, json, sizeof json);
    if (opt->stats) {
        stats_info info = {.program = program->name, .scene = s->path, .width = r->mean.width,
                           .height = r->mean.height, .spp = opt->spp, .threads = opt->threads,
                           .seed = opt->seed, .time_s = r->time_s, .extra_json = extra_json};
        if (stats_write_json(&r->st, opt->stats, &info, err, sizeof err) != 0) {
            fprintf(stderr, "%s\n", err);
            return 1;
        }
    }
    if (r->st.c[ST_NONFINITE])
        fprintf(stderr, "%s: warning: %llu samples were NaN or Inf (a bug: please report the scene)\n",
                program->name, (unsigned long long)r->st.c[ST_NONFINITE]);
    if (opt->quiet)
        return 0;
    if (rc && rc->adaptive_tol > 0)
        fprintf(stderr, "%s: wrote %s (%d x %d, %.1f spp on average, %d to %d) in %.2f s\n", program->name, out,
                r->mean.width, r->mean.height, (double)r->samples / ((double)r->mean.width * r->mean.height),
                rc->min_spp, opt->spp, r->time_s);
    else
        fprintf(stderr, "%s: wrote %s (%d x %d, %d spp) in %.2f s\n", program->name, out, r->mean.width,
                r->mean.height, opt->spp, r->time_s);
    if (rc && rc->variance)
        fprintf(stderr, "%s: wrote %s (the variance of each pixel's mean)\n", program->name, rc->variance);
    if (rc && rc->spp_map)
        fprintf(stderr, "%s: wrote %s (samples per pixel)\n", program->name, rc->spp_map);
    return 0;
}

int stage_fail(scene *s, const char *message)
{
    fprintf(stderr, "%s: %s\n", s->path, message);
    scene_free(s);
    return 1;
}

int stage_run(const cli_program *program, const cli_common *opt, render_sample_fn sample, const void *ctx, scene *s,
              bool corners)
{
    render_result result;
    int status = stage_render(opt, sample, ctx, s, corners, &result);
    if (status == 0) {
        status = stage_save(program, opt, s, &result);
        render_result_free(&result);
    }
    scene_free(s);
    return status;
}
