/* rtbench · how fast each acceleration structure finds the nearest hit
 *
 * What it does: loads a scene (NFF, .nff.xz, glTF), builds one structure
 *               over its items (common/accel.h) and casts a set of rays
 *               through it, closest hit only, no shading; prints one JSON
 *               object: build time, million rays a second, hits and a
 *               checksum of the hit distances that every structure of the
 *               course must reproduce bit for bit.
 * Run:          build/bin/rtbench scenes/02_intersections.nff --accel bvh
 *               build/bin/rtbench mesh.glb --rays diffuse --save-rays mesh.rays
 *               build/bin/rtbench mesh.glb --rays mesh.rays --accel kdtree --check
 * Exit:         0 done, 1 bad input (scene, ray file) or --check found a
 *               difference, 2 bad usage (or --accel embree in a build
 *               without Embree).
 *
 * The rays.  Every ray is cast on the open interval (0, inf): a primary ray
 * from the eye (the scene's hither distance is not used), a secondary ray
 * from its origin, which is offset from the surface it leaves.  Ray
 * components are rounded to float32 when the rays are made, because that is
 * what a ray file holds: a set saved with --save-rays and read back is the
 * same bits, and Embree (float32) casts the very rays we cast.
 *
 * Ray file: little-endian float32 records `ox oy oz dx dy dz`, 24 bytes a
 * ray, nothing else; the direction need not be unit length.
 *
 * Timing: clock_gettime(CLOCK_MONOTONIC) around the build alone and around
 * the casting alone (threads started and joined inside it); with --repeat R
 * the rays are cast R times and mrays_s is the best, mrays_s_median the
 * median.  The hits are kept per ray and summed in ray order afterwards, so
 * the checksum does not depend on --threads.
 */
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "01_ray_casting/camera.h"
#include "02_intersections/intersect.h"
#include "04_shadow_rays/shadow.h"
#include "07_surfaces/surfaces.h"
#include "08_grid/grid.h"
#include "08_grid/hgrid.h"
#include "09_bvh/bvh.h"
#include "10_kdtree/kdtree.h"
#include "10_kdtree/octree.h"
#include "accel.h"
#include "atomic.h"
#include "cli.h"
#include "rng.h"
#include "rtbench.h"
#include "stage.h"

static const char USAGE[] =
    "usage: rtbench SCENE [--accel K] [--rays primary|diffuse|random|FILE] [-W N -H N] [--threads N]\n"
    "               [--repeat R] [--seed N] [--max-rays N] [--save-rays FILE] [--check [--check-with K]]\n"
    "       rtbench --list\n";
static const char HELP[] =
    "Build one acceleration structure over SCENE's primitives and cast rays through it (nearest hit\n"
    "only, no shading); print the figures as one JSON object on stdout.\n"
    "\n"
    "  --accel K          none, grid, hgrid, octree, bvh-binary, bvh, kdtree or embree (default bvh;\n"
    "                     bvh is stage 09's 4-wide tree, bvh-binary the binary one it is made from)\n"
    "  --rays R           primary: one ray through each pixel centre of the scene's camera\n"
    "                     diffuse: from each primary hit, offset off the surface, one cosine-\n"
    "                              distributed direction about the normal (incoherent rays)\n"
    "                     random:  W x H rays, origins uniform in the scene's box, directions uniform\n"
    "                     FILE:    a ray file, float32 little-endian ox oy oz dx dy dz per ray\n"
    "                     (default primary)\n"
    "  -W N, -H N         resolution of primary rays (default: the scene's; one alone keeps its aspect)\n"
    "  --threads N        casting threads, 1..1024 (default 1; Embree always uses one)\n"
    "  --repeat R         cast R times; mrays_s is the best, mrays_s_median the median (default 1)\n"
    "  --seed N           seed of diffuse and random rays (default 1)\n"
    "  --max-rays N       cast only N of the rays, evenly spaced through the set\n"
    "  --save-rays FILE   write the rays (after --max-rays) as a ray file, then cast as usual\n"
    "  --check            also cast through --check-with and count the rays whose answers differ\n"
    "                     (ours: any bit of t, or the item; embree: hit against miss, or t off by\n"
    "                     more than 1e-4 relative); exit 1 on any (embree: on more than 0.1%)\n"
    "  --check-with K     the reference (default none up to 20000 items, else bvh, or kdtree when\n"
    "                     checking bvh)\n"
    "  --list             print the structures this build can run, one a line\n"
    "  --help             this text\n"
    "\n"
    "Rays are cast on (0, inf).  JSON members: scene, accel, items, shape, rays_kind, rays, threads,\n"
    "repeat, build_s, trace_s, mrays_s, mrays_s_median, hits, checksum (the sum of t over hits,\n"
    "%.17g), tests_per_ray, steps_per_ray, nodes, leaves, refs, depth, and with --check check_with\n"
    "and mismatches.\n"
    "\n"
    "Exit status: 0 done, 1 bad input or a --check difference, 2 usage error.\n";

/* ---------------------------------------------------------------- the structures */

typedef struct {
    const char *name;
    const accel_method *method; /* NULL: Embree */
} structure;

static const structure STRUCTURES[] = {
    {"none", &accel_none},     {"grid", &grid_method},
    {"hgrid", &hgrid_method},  {"octree", &octree_method},
    {"bvh-binary", &bvh_binary_method}, /* stage 09's lesson, the binary tree (bvh.c) */
    {"bvh", &bvh_wide_method},          /* the same made fast (wide.c), what --accel bvh walks */
    {"kdtree", &kdtree_method}, {"embree", NULL},
};
enum { NSTRUCTURES = sizeof STRUCTURES / sizeof STRUCTURES[0] };

#ifdef RT_HAVE_EMBREE
static const bool HAVE_EMBREE = true;
#else
static const bool HAVE_EMBREE = false;
/* Never called: main() refuses --accel embree first. */
int embree_bench(const surfaces_items *it, const bench_rays *rays, int repeat, double *build_s, double *trace_s,
                 bench_hits *out, char *shape, size_t shape_len)
{
    (void)it, (void)rays, (void)repeat, (void)build_s, (void)trace_s, (void)out, (void)shape, (void)shape_len;
    return 1;
}
#endif

static const structure *structure_named(const char *name)
{
    for (int i = 0; i < NSTRUCTURES; i++)
        if (strcmp(STRUCTURES[i].name, name) == 0)
            return &STRUCTURES[i];
    return NULL;
}

/* The reference for --check: brute force while it is affordable. */
#define CHECK_BRUTE_MAX_ITEMS 20000
static const structure *default_reference(const structure *tested, int items)
{
    if (items <= CHECK_BRUTE_MAX_ITEMS && tested->method != &accel_none)
        return structure_named("none");
    return structure_named(tested->method == &bvh_wide_method ? "kdtree" : "bvh");
}

/* ---------------------------------------------------------------- options */

typedef enum { RAYS_PRIMARY, RAYS_DIFFUSE, RAYS_RANDOM, RAYS_FILE } rays_kind;
static const char *const RAYS_KIND_NAMES[] = {"primary", "diffuse", "random", "file"};

typedef struct {
    const char *scene, *ray_file, *save_rays;
    const structure *accel, *check_with;
    rays_kind kind;
    int width, height, threads, repeat;
    long max_rays; /* 0: all */
    uint64_t seed;
    bool check;
} options;

static int usage_error(const char *message, const char *arg)
{
    fprintf(stderr, "rtbench: %s%s\n%s", message, arg, USAGE);
    return 2;
}

static int parse_structure(const char *value, const char *option, const structure **out)
{
    *out = structure_named(value);
    if (*out)
        return -1;
    fprintf(stderr, "rtbench: %s wants none, grid, hgrid, octree, bvh-binary, bvh, kdtree or embree, not %s\n%s",
            option, value, USAGE);
    return 2;
}

static int parse_int(const char *value, const char *option, long lo, long hi, long *out)
{
    if (cli_parse_long(value, lo, hi, out))
        return -1;
    fprintf(stderr, "rtbench: %s wants a whole number %ld..%ld, not %s\n%s", option, lo, hi, value, USAGE);
    return 2;
}

static void list_structures(void)
{
    for (int i = 0; i < NSTRUCTURES; i++)
        if (STRUCTURES[i].method || HAVE_EMBREE)
            printf("%s\n", STRUCTURES[i].name);
}

/* Returns -1 to go on, otherwise the exit status (0 after --help or --list). */
static int parse_options(int argc, char **argv, options *opt)
{
    for (int i = 1; i < argc; i++) {
        const char *arg = argv[i], *value;
        bool missing = false;
        long v;
        int status = -1;
        if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
            fputs(USAGE, stdout);
            fputs(HELP, stdout);
            return 0;
        } else if (strcmp(arg, "--list") == 0) {
            list_structures();
            return 0;
        } else if (strcmp(arg, "--check") == 0) {
            opt->check = true;
        } else if ((value = cli_option_value(argc, argv, &i, "--accel", &missing))) {
            status = parse_structure(value, "--accel", &opt->accel);
        } else if ((value = cli_option_value(argc, argv, &i, "--check-with", &missing))) {
            status = parse_structure(value, "--check-with", &opt->check_with);
        } else if ((value = cli_option_value(argc, argv, &i, "--rays", &missing))) {
            opt->kind = RAYS_FILE;
            opt->ray_file = value;
            for (int k = 0; k < RAYS_FILE; k++)
                if (strcmp(value, RAYS_KIND_NAMES[k]) == 0)
                    opt->kind = (rays_kind)k;
        } else if ((value = cli_option_value(argc, argv, &i, "--save-rays", &missing))) {
            opt->save_rays = value;
        } else if ((value = cli_option_value(argc, argv, &i, "-W", &missing))) {
            if ((status = parse_int(value, "-W", 1, SCENE_MAX_RES, &v)) < 0)
                opt->width = (int)v;
        } else if ((value = cli_option_value(argc, argv, &i, "-H", &missing))) {
            if ((status = parse_int(value, "-H", 1, SCENE_MAX_RES, &v)) < 0)
                opt->height = (int)v;
        } else if ((value = cli_option_value(argc, argv, &i, "--threads", &missing))) {
            if ((status = parse_int(value, "--threads", 1, 1024, &v)) < 0)
                opt->threads = (int)v;
        } else if ((value = cli_option_value(argc, argv, &i, "--repeat", &missing))) {
            if ((status = parse_int(value, "--repeat", 1, 1000, &v)) < 0)
                opt->repeat = (int)v;
        } else if ((value = cli_option_value(argc, argv, &i, "--max-rays", &missing))) {
            status = parse_int(value, "--max-rays", 1, INT32_MAX, &opt->max_rays);
        } else if ((value = cli_option_value(argc, argv, &i, "--seed", &missing))) {
            if ((status = parse_int(value, "--seed", 0, INT64_MAX, &v)) < 0)
                opt->seed = (uint64_t)v;
        } else if (missing) {
            return usage_error("missing value after ", arg);
        } else if (arg[0] == '-' && arg[1] != '\0') {
            return usage_error("unknown option ", arg);
        } else if (!opt->scene) {
            opt->scene = arg;
        } else {
            return usage_error("one scene only; also got ", arg);
        }
        if (status >= 0)
            return status;
    }
    if (!opt->scene)
        return usage_error("a scene is needed", "");
    if (!opt->accel->method && !HAVE_EMBREE) {
        fprintf(stderr, "rtbench: embree: not built (install libembree-dev)\n");
        return 2;
    }
    if (opt->check_with && !opt->check_with->method && !HAVE_EMBREE) {
        fprintf(stderr, "rtbench: embree: not built (install libembree-dev)\n");
        return 2;
    }
    return -1;
}

/* ---------------------------------------------------------------- ray files: 24 bytes a ray */

#define RAY_BYTES 24
static const char *const COMPONENT[6] = {"ox", "oy", "oz", "dx", "dy", "dz"};

static float get_f32le(const unsigned char *b)
{
    uint32_t u = (uint32_t)b[0] | (uint32_t)b[1] << 8 | (uint32_t)b[2] << 16 | (uint32_t)b[3] << 24;
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

static void put_f32le(unsigned char *b, double x)
{
    float f = (float)x;
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    for (int k = 0; k < 4; k++)
        b[k] = (unsigned char)(u >> (8 * k));
}

static void encode_ray(ray r, unsigned char rec[RAY_BYTES])
{
    const double c[6] = {r.o.x, r.o.y, r.o.z, r.d.x, r.d.y, r.d.z};
    for (int k = 0; k < 6; k++)
        put_f32le(rec + 4 * k, c[k]);
}

/* What a ray file would hold: every component rounded to float32.  (Through
 * the file's own encoding: gcc 12.2 at -O2 vectorises the plain
 * `(double)(float)x` of a whole ray wrongly and leaves two components
 * unrounded.) */
static ray to_float32(ray r)
{
    unsigned char rec[RAY_BYTES];
    encode_ray(r, rec);
    double c[6];
    for (int k = 0; k < 6; k++)
        c[k] = get_f32le(rec + 4 * k);
    return (ray){v3(c[0], c[1], c[2]), v3(c[3], c[4], c[5]), 0};
}

/* Checks one record; on a fault writes the message and returns false. */
static bool decode_ray(const unsigned char *rec, ray *r, char *why, size_t n)
{
    double c[6];
    for (int k = 0; k < 6; k++) {
        c[k] = get_f32le(rec + 4 * k);
        if (!isfinite(c[k])) {
            snprintf(why, n, "%s is not finite", COMPONENT[k]);
            return false;
        }
    }
    if (c[3] == 0 && c[4] == 0 && c[5] == 0) {
        snprintf(why, n, "the direction is zero");
        return false;
    }
    *r = (ray){v3(c[0], c[1], c[2]), v3(c[3], c[4], c[5]), 0};
    return true;
}

/* ---------------------------------------------------------------- making rays */

static const double PI = 3.14159265358979323846;

static int rays_alloc(bench_rays *rays, long n)
{
    rays->n = 0;
    rays->r = malloc(sizeof *rays->r * (size_t)(n > 0 ? n : 1));
    if (!rays->r) {
        fprintf(stderr, "rtbench: out of memory for %ld rays\n", n);
        return 1;
    }
    return 0;
}

static int scene_camera(const scene *s, camera *cam)
{
    if (!s->has_view) {
        fprintf(stderr, "%s: the scene has no view (v): primary and diffuse rays need a camera\n", s->path);
        return 1;
    }
    if (!camera_from_view(&s->view, s->view.xres, s->view.yres, cam)) {
        fprintf(stderr, "%s: the view is degenerate\n", s->path);
        return 1;
    }
    return 0;
}

/* One ray through the centre of every pixel, rows from the top, as the
 * stages compute it (camera_ray, in double), then rounded to float32. */
static int make_primary(const scene *s, bench_rays *rays)
{
    camera cam;
    if (scene_camera(s, &cam) != 0 || rays_alloc(rays, (long)s->view.xres * s->view.yres) != 0)
        return 1;
    for (int j = 0; j < s->view.yres; j++)
        for (int i = 0; i < s->view.xres; i++)
            rays->r[rays->n++] = to_float32(camera_ray(&cam, i + 0.5, j + 0.5));
    return 0;
}

/* A direction about the unit normal n with density cos θ / π (Malley's
 * method: a uniform point of the unit disc lifted to the hemisphere), in the
 * orthonormal basis of Duff et al., "Building an Orthonormal Basis,
 * Revisited" (JCGT 2017). */
static vec3 cosine_direction(vec3 n, double u1, double u2)
{
    double r = sqrt(u1), phi = 2 * PI * u2;
    double x = r * cos(phi), y = r * sin(phi), z = sqrt(1 - u1);
    double sign = copysign(1.0, n.z);
    double a = -1.0 / (sign + n.z), b = n.x * n.y * a;
    vec3 tangent = v3(1 + sign * n.x * n.x * a, sign * b, -sign * n.x);
    vec3 bitangent = v3(b, sign + n.y * n.y * a, -n.y);
    return v3_add(v3_add(v3_scale(tangent, x), v3_scale(bitangent, y)), v3_scale(n, z));
}

/* The classic incoherent workload: from every primary hit one diffuse
 * bounce.  The hits are found through `a` (any of our structures: they
 * agree bit for bit, so the rays do not depend on which). */
static int make_diffuse(const scene *s, const accel *a, uint64_t seed, bench_rays *rays)
{
    camera cam;
    if (scene_camera(s, &cam) != 0 || rays_alloc(rays, (long)s->view.xres * s->view.yres) != 0)
        return 1;
    /* Offset so the ray does not hit the surface it leaves (stage 04's
     * bias), plus what rounding the origin to float32 may take back. */
    vec3 lo, hi;
    scene_bounds(s, &lo, &hi);
    double far = fmax(fmax(fabs(lo.x), fabs(hi.x)), fmax(fmax(fabs(lo.y), fabs(hi.y)), fmax(fabs(lo.z), fabs(hi.z))));
    double bias = shadow_default_bias(s) + 1e-6 * (isfinite(far) ? far : 0);
    stats st;
    memset(&st, 0, sizeof st);
    for (int j = 0; j < s->view.yres; j++)
        for (int i = 0; i < s->view.xres; i++) {
            ray eye = to_float32(camera_ray(&cam, i + 0.5, j + 0.5));
            hit h;
            if (!accel_nearest(a, eye, BENCH_T_MIN, INFINITY, &h, &st))
                continue;
            vec3 n = v3_dot(h.n, eye.d) > 0 ? v3_neg(h.n) : h.n; /* the side the eye ray came from */
            rng g = rng_for_sample(seed, i, j, 0);
            double u1 = rng_uniform(&g), u2 = rng_uniform(&g);
            rays->r[rays->n++] = to_float32((ray){shadow_origin(h.p, n, bias), cosine_direction(n, u1, u2), 0});
        }
    return 0;
}

/* W x H rays through the scene's box: uniform origins inside it, uniform
 * directions on the sphere (z uniform in [-1, 1], Archimedes). */
static int make_random(const scene *s, aabb box, uint64_t seed, bench_rays *rays)
{
    int w = s->view.xres, h = s->view.yres;
    if (rays_alloc(rays, (long)w * h) != 0)
        return 1;
    if (aabb_is_empty(box))
        box = (aabb){v3(-1, -1, -1), v3(1, 1, 1)};
    vec3 e = v3_sub(box.hi, box.lo);
    for (long k = 0; k < (long)w * h; k++) {
        rng g = rng_for_sample(seed, (int)(k % w), (int)(k / w), 1);
        vec3 o = v3_add(box.lo, v3_mul(e, v3(rng_uniform(&g), rng_uniform(&g), rng_uniform(&g))));
        double z = 1 - 2 * rng_uniform(&g), phi = 2 * PI * rng_uniform(&g), r = sqrt(1 - z * z);
        rays->r[rays->n++] = to_float32((ray){o, v3(r * cos(phi), r * sin(phi), z), 0});
    }
    return 0;
}

/* Keeps n rays evenly spaced through the set (ray ⌊k · total / n⌋). */
static void keep_rays(bench_rays *rays, long n)
{
    if (n <= 0 || n >= rays->n)
        return;
    for (long k = 0; k < n; k++)
        rays->r[k] = rays->r[(long)((double)k * rays->n / n)];
    rays->n = (int)n;
}

static int rays_read(const char *path, bench_rays *rays)
{
    FILE *fp = fopen(path, "rb");
    if (!fp) {
        fprintf(stderr, "%s: cannot open the ray file\n", path);
        return 1;
    }
    long size = fseek(fp, 0, SEEK_END) == 0 ? ftell(fp) : -1;
    int status = 1;
    if (size < 0 || fseek(fp, 0, SEEK_SET) != 0)
        fprintf(stderr, "%s: cannot read the ray file\n", path);
    else if (size == 0)
        fprintf(stderr, "%s: no rays (the file is empty)\n", path);
    else if (size % RAY_BYTES != 0)
        fprintf(stderr, "%s: %ld bytes is not a whole number of rays (24 bytes a ray: ox oy oz dx dy dz, float32)\n",
                path, size);
    else if (size / RAY_BYTES > INT32_MAX)
        fprintf(stderr, "%s: too many rays (%ld)\n", path, size / RAY_BYTES);
    else if (rays_alloc(rays, size / RAY_BYTES) == 0) {
        unsigned char rec[RAY_BYTES];
        char why[64];
        status = 0;
        for (long k = 0; k < size / RAY_BYTES && status == 0; k++) {
            if (fread(rec, RAY_BYTES, 1, fp) != 1) {
                fprintf(stderr, "%s: read error at ray %ld\n", path, k);
                status = 1;
            } else if (!decode_ray(rec, &rays->r[rays->n++], why, sizeof why)) {
                fprintf(stderr, "%s: ray %ld (byte %ld): %s\n", path, k, k * RAY_BYTES, why);
                status = 1;
            }
        }
    }
    fclose(fp);
    return status;
}

static int rays_write(const char *path, const bench_rays *rays)
{
    char err[1024];
    atomic_file af;
    if (atomic_open(&af, path, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        return 1;
    }
    for (int k = 0; k < rays->n; k++) {
        unsigned char rec[RAY_BYTES];
        encode_ray(rays->r[k], rec);
        fwrite(rec, RAY_BYTES, 1, af.fp);
    }
    if (atomic_commit(&af, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        return 1;
    }
    return 0;
}

/* ---------------------------------------------------------------- casting */

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int hits_alloc(bench_hits *h, int n)
{
    h->t = malloc(sizeof *h->t * (size_t)(n > 0 ? n : 1));
    h->item = malloc(sizeof *h->item * (size_t)(n > 0 ? n : 1));
    if (h->t && h->item)
        return 0;
    fprintf(stderr, "rtbench: out of memory for %d hits\n", n);
    return 1;
}

static void hits_free(bench_hits *h)
{
    free(h->t);
    free(h->item);
    h->t = NULL;
    h->item = NULL;
}

/* Threads take chunks of rays from a shared counter until none are left. */
#define CHUNK 1024
typedef struct {
    const accel *a;
    const bench_rays *rays;
    bench_hits *out;
    atomic_int *next_chunk;
    stats st;
    pthread_t tid;
    bool started;
} worker;

static void *cast_chunks(void *arg)
{
    worker *w = arg;
    const accel *a = w->a;
    for (;;) {
        long lo = (long)atomic_fetch_add(w->next_chunk, 1) * CHUNK;
        if (lo >= w->rays->n)
            return NULL;
        long hi = lo + CHUNK < w->rays->n ? lo + CHUNK : w->rays->n;
        for (long k = lo; k < hi; k++) {
            /* The nearest hit without its surface details: no shading here. */
            accel_hit ah;
            accel_hit_init(&ah, INFINITY);
            w->st.c[ST_QUERIES]++;
            ray r = w->rays->r[k];
            bool found = a->method.nearest(a->structure, a->items, r, BENCH_T_MIN, INFINITY, &ah, &w->st) &&
                         ah.item >= 0;
            w->out->t[k] = found ? ah.h.t : INFINITY;
            w->out->item[k] = found ? ah.item : -1;
        }
    }
}

/* Casts every ray through a into out with `threads` threads, this one
 * among them; returns the seconds it took, and the merged counters in *st. */
static double cast_all(const accel *a, const bench_rays *rays, int threads, bench_hits *out, stats *st)
{
    atomic_int next_chunk;
    atomic_init(&next_chunk, 0);
    worker one, *w = threads > 1 ? calloc((size_t)threads, sizeof *w) : &one;
    if (!w) {
        w = &one; /* out of memory: this thread alone */
        threads = 1;
    }
    double t0 = now_s();
    for (int k = 0; k < threads; k++) {
        w[k] = (worker){.a = a, .rays = rays, .out = out, .next_chunk = &next_chunk};
        if (k > 0) /* a thread that cannot start only slows the others down */
            w[k].started = pthread_create(&w[k].tid, NULL, cast_chunks, &w[k]) == 0;
    }
    cast_chunks(&w[0]);
    for (int k = 1; k < threads; k++)
        if (w[k].started)
            pthread_join(w[k].tid, NULL);
    double seconds = now_s() - t0;
    memset(st, 0, sizeof *st);
    for (int k = 0; k < threads; k++)
        stats_merge(st, &w[k].st);
    if (w != &one)
        free(w);
    return seconds;
}

/* ---------------------------------------------------------------- one run */

typedef struct {
    const structure *which;
    int threads;
    double build_s;
    double *trace_s; /* repeat entries */
    stats st;
    accel_info info;
    char shape[128];
    bool has_counters;
} run_result;

/* Builds the structure, casts `repeat` times; the answers of the last cast
 * are in *out.  Returns 0, or 1 after a message. */
static int run(const structure *which, const surfaces_items *it, const bench_rays *rays, int threads, int repeat,
               bench_hits *out, run_result *res)
{
    memset(res, 0, sizeof *res);
    res->which = which;
    res->trace_s = calloc((size_t)repeat, sizeof *res->trace_s);
    if (!res->trace_s || hits_alloc(out, rays->n) != 0) {
        fprintf(stderr, "rtbench: out of memory\n");
        return 1;
    }
    if (!which->method) {
        res->threads = 1;
        return embree_bench(it, rays, repeat, &res->build_s, res->trace_s, out, res->shape, sizeof res->shape);
    }
    accel a;
    if (accel_build(which->method, &it->items, &a) != 0)
        return 1;
    res->threads = threads;
    res->build_s = a.info.build_s;
    res->info = a.info;
    snprintf(res->shape, sizeof res->shape, "%s", a.info.shape);
    for (int k = 0; k < repeat; k++)
        res->trace_s[k] = cast_all(&a, rays, threads, out, &res->st);
    res->has_counters = true;
    accel_free(&a);
    return 0;
}

static int compare_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* ---------------------------------------------------------------- --check */

#define EMBREE_T_TOLERANCE 1e-4 /* relative: float32 against double */
#define EMBREE_MAX_FRACTION 1e-3

static bool same_answer(const bench_hits *a, const bench_hits *b, int k, bool exact)
{
    if (exact)
        return a->item[k] == b->item[k] && (a->t[k] == b->t[k] || (isinf(a->t[k]) && isinf(b->t[k])));
    if (isinf(a->t[k]) || isinf(b->t[k]))
        return isinf(a->t[k]) && isinf(b->t[k]);
    return fabs(a->t[k] - b->t[k]) <= EMBREE_T_TOLERANCE * fabs(b->t[k]);
}

/* Counts the rays where `got` and `want` differ, printing the first few. */
static long count_mismatches(const bench_hits *got, const char *got_name, const bench_hits *want,
                             const char *want_name, int n, bool exact)
{
    long bad = 0;
    for (int k = 0; k < n; k++) {
        if (same_answer(got, want, k, exact))
            continue;
        if (bad++ < 5)
            fprintf(stderr, "rtbench: ray %d: %s t %.17g item %d, %s t %.17g item %d\n", k, got_name, got->t[k],
                    got->item[k], want_name, want->t[k], want->item[k]);
    }
    return bad;
}

/* ---------------------------------------------------------------- JSON */

typedef struct { int members; } json;

static void member(json *j, const char *name, const char *fmt, ...)
{
    printf("%s  \"%s\": ", j->members++ ? ",\n" : "{\n", name);
    va_list ap;
    va_start(ap, fmt);
    vprintf(fmt, ap);
    va_end(ap);
}

static void member_string(json *j, const char *name, const char *s)
{
    printf("%s  \"%s\": \"", j->members++ ? ",\n" : "{\n", name);
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\')
            printf("\\%c", c);
        else if (c < 0x20)
            printf("\\u%04x", c);
        else
            putchar(c);
    }
    putchar('"');
}

static void print_json(const options *opt, const surfaces_items *it, const bench_rays *rays, const bench_hits *hits,
                       const run_result *res, const char *check_name, long mismatches)
{
    /* The checksum: t summed over hits in ray order, whatever the threads. */
    long nhits = 0;
    double checksum = 0;
    for (int k = 0; k < rays->n; k++)
        if (hits->item[k] >= 0) {
            nhits++;
            checksum += hits->t[k];
        }
    double *sorted = res->trace_s; /* sorted in place: the order is not reported */
    qsort(sorted, (size_t)opt->repeat, sizeof *sorted, compare_double);
    double best = sorted[0], median = sorted[opt->repeat / 2];
    json j = {0};
    member_string(&j, "scene", opt->scene);
    member_string(&j, "accel", res->which->name);
    member(&j, "items", "%d", it->items.n);
    member_string(&j, "shape", res->shape);
    member_string(&j, "rays_kind", RAYS_KIND_NAMES[opt->kind]);
    member(&j, "rays", "%d", rays->n);
    member(&j, "threads", "%d", res->threads);
    member(&j, "repeat", "%d", opt->repeat);
    member(&j, "build_s", "%.6g", res->build_s);
    member(&j, "trace_s", "%.6g", best);
    member(&j, "mrays_s", "%.6g", best > 0 ? rays->n / best * 1e-6 : 0.0);
    member(&j, "mrays_s_median", "%.6g", median > 0 ? rays->n / median * 1e-6 : 0.0);
    member(&j, "hits", "%ld", nhits);
    member(&j, "checksum", "%.17g", checksum);
    double queries = (double)res->st.c[ST_QUERIES];
    if (res->has_counters && queries > 0) {
        member(&j, "tests_per_ray", "%.6g", (double)res->st.c[ST_ISECT_TESTS] / queries);
        member(&j, "steps_per_ray", "%.6g", (double)res->st.c[ST_TRAVERSAL_STEPS] / queries);
    } else {
        member(&j, "tests_per_ray", "null");
        member(&j, "steps_per_ray", "null");
    }
    if (res->has_counters) {
        member(&j, "nodes", "%ld", res->info.nodes);
        member(&j, "leaves", "%ld", res->info.leaves);
        member(&j, "refs", "%ld", res->info.refs);
        member(&j, "depth", "%d", res->info.depth);
    }
    if (check_name) {
        member_string(&j, "check_with", check_name);
        member(&j, "mismatches", "%ld", mismatches);
    }
    printf("\n}\n");
}

/* ---------------------------------------------------------------- main */

/* The rays the options ask for; diffuse rays need the primary hits, found
 * with our BVH (every structure of ours gives the same). */
static int make_rays(const options *opt, const scene *s, const surfaces_items *it, bench_rays *rays)
{
    switch (opt->kind) {
    case RAYS_PRIMARY:
        return make_primary(s, rays);
    case RAYS_RANDOM:
        return make_random(s, it->items.bounds, opt->seed, rays);
    case RAYS_FILE:
        return rays_read(opt->ray_file, rays);
    case RAYS_DIFFUSE:
        break;
    }
    accel a;
    if (accel_build(&bvh_wide_method, &it->items, &a) != 0)
        return 1;
    int status = make_diffuse(s, &a, opt->seed, rays);
    accel_free(&a);
    return status;
}

int main(int argc, char **argv)
{
    /* ---------------------------------------------------------------- Setup */
    options opt = {.accel = structure_named("bvh"), .threads = 1, .repeat = 1, .seed = 1};
    int status = parse_options(argc, argv, &opt);
    if (status >= 0)
        return status;
    if (!opt.accel->method && opt.threads > 1)
        fprintf(stderr, "rtbench: embree casts in one thread (--threads %d not used)\n", opt.threads);

    cli_common load = {.scene = opt.scene, .width = opt.width, .height = opt.height};
    scene s;
    if (stage_load(&load, PRIM_ALL_KINDS, &s) != 0)
        return 1;
    intersect_prepare(&s);
    surfaces sf = {.s = &s, .implicit = implicit_default_opts()};
    surfaces_items it;
    if (surfaces_items_make(&sf, &it) != 0) {
        fprintf(stderr, "%s: out of memory, or a primitive whose box is not finite\n", s.path);
        scene_free(&s);
        return 1;
    }
    bench_rays rays = {0};
    status = make_rays(&opt, &s, &it, &rays);
    if (status == 0) {
        keep_rays(&rays, opt.max_rays);
        if (opt.save_rays)
            status = rays_write(opt.save_rays, &rays);
    }

    /* ---------------------------------------------------------------- Cast */
    bench_hits hits = {0}, ref_hits = {0};
    run_result res = {0}, ref = {0};
    const char *check_name = NULL;
    long mismatches = 0;
    if (status == 0)
        status = run(opt.accel, &it, &rays, opt.threads, opt.repeat, &hits, &res);
    if (status == 0 && opt.check) {
        const structure *with = opt.check_with ? opt.check_with : default_reference(opt.accel, it.items.n);
        check_name = with->name;
        status = run(with, &it, &rays, opt.threads, 1, &ref_hits, &ref);
        if (status == 0) {
            bool exact = opt.accel->method && with->method;
            mismatches = count_mismatches(&hits, opt.accel->name, &ref_hits, with->name, rays.n, exact);
            if (mismatches > (exact ? 0 : (long)(EMBREE_MAX_FRACTION * rays.n))) {
                fprintf(stderr, "rtbench: %s and %s differ on %ld of %d rays\n", opt.accel->name, with->name,
                        mismatches, rays.n);
                status = 1;
            }
        }
    }
    if (status == 0 || (opt.check && check_name && mismatches > 0))
        print_json(&opt, &it, &rays, &hits, &res, check_name, mismatches);

    /* ---------------------------------------------------------------- Cleanup */
    free(res.trace_s);
    free(ref.trace_s);
    hits_free(&hits);
    hits_free(&ref_hits);
    free(rays.r);
    surfaces_items_free(&it);
    scene_free(&s);
    return status;
}
