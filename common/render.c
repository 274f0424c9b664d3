/* render.c · tiles, threads, progress and interruption
 *
 * Determinism comes from two rules: every sample's random numbers depend only
 * on (seed, pixel, sample), and every pixel is written by exactly one thread
 * with the same arithmetic in the same order.  Which thread takes which tile
 * therefore changes nothing in the image; counters are integer sums, so they
 * do not depend on the split either.  Adaptive sampling keeps both rules:
 * whether a pixel takes another batch depends on its own samples only.
 */
#include "render.h"

#include <assert.h>
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

enum { TILE = 16 };

/* The signal that asked the render to stop (0: none), set by the SIGINT
 * handler; sig_atomic_t is what a handler may write. */
static volatile sig_atomic_t interrupted;
static void on_sigint(int sig) { interrupted = sig; }

typedef struct {
    const render_job *job;
    render_result *out;
    int tiles_x, ntiles;
    atomic_int next_tile, tiles_done;
} shared;

typedef struct {
    shared *sh;
    stats st;
    uint64_t samples;
    pthread_t thread;
} worker;

/* Welford's running mean and sum of squared deviations (m2) of the samples'
 * colour and, for the stopping rule, of their luminance Y.  The colour's
 * update is the one render() has always used, so images do not change. */
typedef struct {
    vec3 mean, m2;
    double mean_y, m2_y;
    int n;
} moments;

static void moments_add(moments *m, vec3 L)
{
    m->n++;
    vec3 delta = v3_sub(L, m->mean);
    m->mean = v3_add(m->mean, v3_scale(delta, 1.0 / m->n));
    m->m2 = v3_add(m->m2, v3_mul(delta, v3_sub(L, m->mean)));
}

/* Rec. 709 luminance of linear RGB. */
static double luminance(vec3 c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; }

/* The same update for the luminance of the sample moments_add just took.
 * Only adaptive pixels keep it: with the stopping rule it costs 21
 * instructions a sample (callgrind), about 1 % of a stage-03 sample. */
static void moments_add_y(moments *m, double y)
{
    double delta = y - m->mean_y;
    m->mean_y += delta / m->n;
    m->m2_y += delta * (y - m->mean_y);
}

/* The adaptive stopping rule (render.h): the 95 % confidence half-width of
 * the mean luminance below tol of the mean.  1.96 is the two-sided 95 %
 * quantile of the normal distribution; the 1e-3 floor lets black stop. */
static bool has_converged(const moments *m, double tol)
{
    if (m->n < 2)
        return false;
    double var_y = m->m2_y / (m->n - 1);
    return 1.96 * sqrt(var_y / m->n) < tol * (fabs(m->mean_y) + 1e-3);
}

/* Sample s of pixel (x, y), from its own generator.  `inline`: called from
 * two loops, it is still inlined into both (20 instructions a sample less). */
static inline vec3 take_sample(const render_job *job, int x, int y, int s, stats *st)
{
    rng r = rng_for_sample(job->seed, x, y, s);
    vec3 L;
    if (job->pixel_sample) {
        L = job->pixel_sample(job->ctx, x, y, s, &r, st);
    } else {
        double px = x + 0.5, py = y + 0.5;
        if (job->corners) {
            px = x; /* the grid is one larger than the image: (x, y) is a corner */
            py = y;
        } else if (job->spp > 1) {
            px = x + rng_uniform(&r);
            py = y + rng_uniform(&r);
        }
        L = job->sample(job->ctx, px, py, &r, st);
    }
    /* Counted, not hidden: a NaN means a lesson divided by zero somewhere. */
    if (!v3_is_finite(L))
        st->c[ST_NONFINITE]++;
    return L;
}

/* One pixel's samples, in batches of min_spp when adaptive; returns how
 * many it took. */
static int render_pixel(const render_job *job, render_result *out, int x, int y, stats *st)
{
    moments m = {0};
    if (!(job->adaptive_tol > 0)) {
        while (m.n < job->spp)
            moments_add(&m, take_sample(job, x, y, m.n, st));
    } else {
        while (m.n < job->spp) {
            int end = job->spp - m.n > job->min_spp ? m.n + job->min_spp : job->spp;
            while (m.n < end) {
                vec3 L = take_sample(job, x, y, m.n, st);
                moments_add(&m, L);
                moments_add_y(&m, luminance(L));
            }
            if (has_converged(&m, job->adaptive_tol))
                break;
        }
    }
    image_set(&out->mean, x, y, m.mean);
    if (job->want_variance) {
        vec3 var = m.n > 1 ? v3_scale(m.m2, 1.0 / (m.n - 1)) : v3(0, 0, 0);
        image_set(&out->variance, x, y, var);
        image_set(&out->variance_of_mean, x, y, m.n > 1 ? v3_scale(var, 1.0 / m.n) : var);
    }
    if (out->count.rgb)
        image_set(&out->count, x, y, v3(m.n, m.n, m.n));
    return m.n;
}

static void *work(void *arg)
{
    worker *w = arg;
    shared *sh = w->sh;
    const render_job *job = sh->job;
    for (;;) {
        int t = atomic_fetch_add(&sh->next_tile, 1);
        if (t >= sh->ntiles || interrupted)
            break;
        int x0 = (t % sh->tiles_x) * TILE, y0 = (t / sh->tiles_x) * TILE;
        int x1 = x0 + TILE < job->width ? x0 + TILE : job->width;
        int y1 = y0 + TILE < job->height ? y0 + TILE : job->height;
        for (int y = y0; y < y1; y++)
            for (int x = x0; x < x1; x++)
                w->samples += (uint64_t)render_pixel(job, sh->out, x, y, &w->st);
        atomic_fetch_add(&sh->tiles_done, 1);
    }
    return NULL;
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static void show_progress(int done, int total, double elapsed)
{
    enum { WIDTH = 40 };
    int filled = (int)((long)WIDTH * done / total);
    char bar[WIDTH + 1];
    memset(bar, '#', filled);
    memset(bar + filled, '.', WIDTH - filled);
    bar[WIDTH] = '\0';
    fprintf(stderr, "\r[%s] %3d%% %6.1fs", bar, 100 * done / total, elapsed);
    fflush(stderr);
}

/* With a progress bar the calling thread watches; otherwise it just waits. */
static void wait_for(shared *sh, bool progress, double t0)
{
    if (!progress)
        return;
    struct timespec tick = {0, 100 * 1000 * 1000};
    int done;
    while ((done = atomic_load(&sh->tiles_done)) < sh->ntiles && !interrupted) {
        show_progress(done, sh->ntiles, now_s() - t0);
        nanosleep(&tick, NULL);
    }
    show_progress(atomic_load(&sh->tiles_done), sh->ntiles, now_s() - t0);
    fputc('\n', stderr);
}

static int render_grid(const render_job *job, render_result *out);

/* SPD corners: render the (W+1) × (H+1) grid of corners as an image of its
 * own, each corner once, then box-filter it down. */
static int render_corners(const render_job *job, render_result *out)
{
    render_job grid_job = *job;
    grid_job.width = job->width + 1;
    grid_job.height = job->height + 1;
    grid_job.spp = 1;
    grid_job.want_variance = false;
    grid_job.adaptive_tol = 0;
    render_result grid;
    int status = render_grid(&grid_job, &grid);
    memset(out, 0, sizeof *out);
    if (status != RENDER_OK) {
        out->signal = grid.signal;
        return status;
    }
    if (image_init(&out->mean, job->width, job->height) != 0) {
        render_result_free(&grid);
        return RENDER_NO_MEMORY;
    }
    for (int y = 0; y < job->height; y++)
        for (int x = 0; x < job->width; x++) {
            vec3 sum = v3_add(v3_add(image_get(&grid.mean, x, y), image_get(&grid.mean, x + 1, y)),
                              v3_add(image_get(&grid.mean, x, y + 1), image_get(&grid.mean, x + 1, y + 1)));
            image_set(&out->mean, x, y, v3_scale(sum, 0.25));
        }
    out->st = grid.st;
    out->samples = grid.samples;
    out->time_s = grid.time_s;
    render_result_free(&grid);
    return RENDER_OK;
}

int render(const render_job *job, render_result *out)
{
    /* One sample function; the stage's own film samples know no corners;
     * batches of at least one sample. */
    assert((job->sample != NULL) != (job->pixel_sample != NULL));
    assert(!(job->corners && job->pixel_sample));
    assert(job->adaptive_tol >= 0 && (job->adaptive_tol == 0 || job->min_spp >= 1));
    return job->corners ? render_corners(job, out) : render_grid(job, out);
}

static int render_grid(const render_job *job, render_result *out)
{
    memset(out, 0, sizeof *out);
    bool want_count = job->want_variance || job->adaptive_tol > 0;
    if (image_init(&out->mean, job->width, job->height) != 0 ||
        (job->want_variance && (image_init(&out->variance, job->width, job->height) != 0 ||
                                image_init(&out->variance_of_mean, job->width, job->height) != 0)) ||
        (want_count && image_init(&out->count, job->width, job->height) != 0)) {
        render_result_free(out);
        return RENDER_NO_MEMORY;
    }
    int nthreads = job->threads < 1 ? 1 : job->threads;
    worker *workers = calloc(nthreads, sizeof *workers);
    if (!workers) {
        render_result_free(out);
        return RENDER_NO_MEMORY;
    }
    shared sh = {.job = job, .out = out};
    sh.tiles_x = (job->width + TILE - 1) / TILE;
    sh.ntiles = sh.tiles_x * ((job->height + TILE - 1) / TILE);
    atomic_init(&sh.next_tile, 0);
    atomic_init(&sh.tiles_done, 0);

    /* The first Ctrl-C stops the render after the tiles in flight; the
     * handler is then reset (SA_RESETHAND), so that a second one ends the
     * process at once when a tile never finishes (a lesson in an endless
     * loop).  SIGTERM keeps its default action for the same reason: the
     * grader's `timeout` sends it once, to a lesson that may never return;
     * dying at once leaves nothing either, since no file is open yet. */
    interrupted = 0;
    struct sigaction sa = {0}, old;
    sa.sa_handler = on_sigint;
    sa.sa_flags = SA_RESETHAND;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old);

    double t0 = now_s();
    /* The calling thread draws the progress bar when there is one and works
     * as thread 0 otherwise; if threads cannot be made, it does all tiles. */
    bool progress = !job->quiet && isatty(STDERR_FILENO);
    int first = progress ? 0 : 1, started = first;
    for (int i = first; i < nthreads; i++) {
        workers[i].sh = &sh;
        if (pthread_create(&workers[i].thread, NULL, work, &workers[i]) != 0)
            break; /* fewer threads: the others take more tiles */
        started = i + 1;
    }
    if (started == 0)
        progress = false;
    if (!progress) {
        workers[0].sh = &sh;
        work(&workers[0]);
    }
    wait_for(&sh, progress, t0);
    for (int i = first; i < started; i++)
        pthread_join(workers[i].thread, NULL);
    out->time_s = now_s() - t0;
    sigaction(SIGINT, &old, NULL);

    for (int i = 0; i < nthreads; i++) {
        stats_merge(&out->st, &workers[i].st);
        out->samples += workers[i].samples;
    }
    free(workers);
    if (interrupted) {
        render_result_free(out);
        out->signal = interrupted;
        return RENDER_INTERRUPTED;
    }
    return RENDER_OK;
}

void render_result_free(render_result *out)
{
    image_free(&out->mean);
    image_free(&out->variance);
    image_free(&out->variance_of_mean);
    image_free(&out->count);
}

/* ---------------------------------------------------------------- the samples' map */

int render_spp_map(const image *count, int min_spp, int cap, image *out)
{
    if (image_init(out, count->width, count->height) != 0)
        return -1;
    /* Grey is set as the linear value whose sRGB byte is the level, so that
     * the PNG holds 255 · count / cap exactly. */
    for (int y = 0; y < count->height; y++)
        for (int x = 0; x < count->width; x++) {
            double n = image_get(count, x, y).x;
            vec3 c;
            if (n >= cap) {
                c = v3(1, 0, 0);
            } else if (n <= min_spp) {
                c = v3(0, 0, 1);
            } else {
                double grey = image_from_srgb8((unsigned char)(255 * n / cap + 0.5));
                c = v3(grey, grey, grey);
            }
            image_set(out, x, y, c);
        }
    return 0;
}

/* ---------------------------------------------------------------- options */

int render_add_options(cli_option *table, int n, render_cli *rc)
{
    *rc = (render_cli){0};
    table[n++] = (cli_option){"variance", OPT_STRING, &rc->variance, "FILE.pfm",
                              "write the variance of each pixel's mean (32-bit float PFM)", NULL, 0, 0};
    table[n++] = (cli_option){"adaptive", OPT_DOUBLE, &rc->adaptive_tol, "TOL",
                              "adaptive sampling: a pixel stops once its mean luminance is known to "
                              "+-TOL relative (95 %); --spp is the cap", NULL, 1e-6, 1};
    table[n++] = (cli_option){"min-spp", OPT_INT, &rc->min_spp, "N",
                              "with --adaptive: samples a batch, the fewest a pixel takes (default 16)", NULL, 2,
                              1 << 20};
    table[n++] = (cli_option){"spp-map", OPT_STRING, &rc->spp_map, "FILE",
                              "with --adaptive: samples per pixel (.png: red the cap, blue --min-spp; "
                              ".pfm: the counts)", NULL, 0, 0};
    return n;
}

/* Prints "<program>: <message>" and the hint, as cli_parse does; 2. */
static int usage_error(const cli_program *program, const char *message)
{
    fprintf(stderr, "%s: %s\ntry '%s --help'\n", program->name, message, program->name);
    return 2;
}

int render_apply_options(render_cli *rc, const cli_common *opt, const cli_program *program)
{
    char msg[1024], why[768], fallback[256];
    bool adaptive = rc->adaptive_tol > 0;
    /* Usage first: what the options mean together. */
    if (rc->variance && !image_has_extension(rc->variance, ".pfm")) {
        snprintf(msg, sizeof msg, "--variance %s: the variance is written as .pfm only (8 bits would round it away)",
                 rc->variance);
        return usage_error(program, msg);
    }
    if (rc->spp_map && !image_has_extension(rc->spp_map, ".png") && !image_has_extension(rc->spp_map, ".pfm")) {
        snprintf(msg, sizeof msg, "--spp-map %s: expected .png (a picture) or .pfm (the counts)", rc->spp_map);
        return usage_error(program, msg);
    }
    if (!adaptive && (rc->min_spp || rc->spp_map)) {
        snprintf(msg, sizeof msg, "%s: only with --adaptive (without it every pixel takes --spp samples)",
                 rc->min_spp ? "--min-spp" : "--spp-map");
        return usage_error(program, msg);
    }
    if (adaptive && opt->spp < 2) {
        snprintf(msg, sizeof msg, "--adaptive: needs --spp 2 or more (the most samples a pixel takes), not %d",
                 opt->spp);
        return usage_error(program, msg);
    }
    if (rc->min_spp > opt->spp) {
        snprintf(msg, sizeof msg, "--min-spp %d: more than --spp %d", rc->min_spp, opt->spp);
        return usage_error(program, msg);
    }
    const char *image = cli_output_path(program, opt, fallback, sizeof fallback);
    const char *files[][2] = {{"-o", image}, {"--variance", rc->variance}, {"--spp-map", rc->spp_map}};
    for (int i = 1; i < 3; i++)
        for (int j = 0; j < i; j++)
            if (files[i][1] && files[j][1] && strcmp(files[i][1], files[j][1]) == 0) {
                snprintf(msg, sizeof msg, "%s %s: the same file as %s", files[i][0], files[i][1], files[j][0]);
                return usage_error(program, msg);
            }
    /* Then the file system, as cli_parse checks -o: a render can take minutes. */
    for (int i = 1; i < 3; i++)
        if (files[i][1] && image_check_path(files[i][1], why, sizeof why) != 0) {
            fprintf(stderr, "%s: %s %s\n", program->name, files[i][0], why);
            return 1;
        }
    if (adaptive && rc->min_spp == 0)
        rc->min_spp = opt->spp < RENDER_MIN_SPP_DEFAULT ? opt->spp : RENDER_MIN_SPP_DEFAULT;
    return 0;
}
