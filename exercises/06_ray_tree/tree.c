/* Stage 06 · The ray tree
 *
 * Teaches:   every pixel is the root of a binary tree of rays; its value is
 *            local + Σ factor × attenuation × child, and trees grow
 *            exponentially with depth until the weight cut-off prunes them
 * Slides:    "Ray-Tracing Tree", "Ray Tree", "Ray Trees", "Ray-Tracing Tree Example"
 * Builds on: 05_recursive (trace's ray_observer events, recursive_sample, optics_refract),
 *            03_phong (phong_facing)
 * New:       trace_node, tree_record(), tree_attenuation, tree_node_sum(), tree_count(),
 *            tree_sample(), tree_print_stats(), tree_dump.c
 */
#include "tree.h"

#include <errno.h>
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "03_phong/phong.h"
#include "05_recursive/optics.h"
#include "atomic.h"

/* ---------------------------------------------------------------- recording */

/* 1/(a + b d + c d²) for what a ray brings back from a hit d away. */
static double attenuation_child(ray_observer *o, vec3 value, double t)
{
    (void)value;
    const tree_attenuation *at = (const tree_attenuation *)o;
    if (!isfinite(t))
        return 1; /* a miss comes from no distance */
    return 1 / (at->a + at->b * t + at->c * t * t);
}

void tree_attenuate(tracer *tr, tree_attenuation *at, double a, double b, double c)
{
    *at = (tree_attenuation){.base = {.child = attenuation_child}, .a = a, .b = b, .c = c};
    tr->ctx.observer = &at->base;
}

const tree_attenuation *tree_attenuation_of(const tracer *tr)
{
    const ray_observer *o = tr->ctx.observer;
    return o && o->child == attenuation_child ? (const tree_attenuation *)o : NULL;
}

/* The recorder: a cursor at the ray being traced.  trace() tells it of
 * every ray depth first, so a new ray is a child of the cursor's, and a
 * ray's end moves the cursor back up to its parent. */
typedef struct {
    ray_observer base;
    ray_observer *next;  /* the observer the tracer had (attenuation), or NULL */
    const scene *s;
    trace_node *root, *at;
    bool out_of_memory;
} recorder;

static void on_ray(ray_observer *o, ray_kind kind, ray r, int depth, double factor, double weight)
{
    recorder *rec = (recorder *)o;
    trace_node *n = rec->out_of_memory ? NULL : calloc(1, sizeof *n);
    if (!n) {
        rec->out_of_memory = true; /* the tree is dropped; the image is unchanged */
        return;
    }
    *n = (trace_node){.kind = kind, .depth = depth, .r = r, .factor = factor, .weight = weight,
                      .distance_attenuation = 1, .parent = rec->at};
    if (rec->at)
        rec->at->child[kind == RAY_TRANSMIT ? 1 : 0] = n;
    else
        rec->root = n;
    rec->at = n;
}

static void on_miss(ray_observer *o, vec3 background)
{
    recorder *rec = (recorder *)o;
    if (rec->out_of_memory)
        return;
    rec->at->hit = false;
    rec->at->local = rec->at->value = background;
}

static void on_hit(ray_observer *o, ray r, const hit *h, vec3 local)
{
    recorder *rec = (recorder *)o;
    if (rec->out_of_memory)
        return;
    trace_node *n = rec->at;
    vec3 facing, ns;
    phong_facing(h, r, &facing, &ns);
    const material *m = &rec->s->materials[rec->s->prims[h->prim].material];
    n->hit = true;
    n->prim = h->prim;
    n->t = h->t;
    n->p = h->p;
    n->n = ns;
    n->entering = v3_dot(h->n, r.d) < 0;
    n->local = n->value = local;
    /* total internal reflection: Snell's law finds no way out (optics.c) */
    vec3 unused;
    n->tir = m->t > 0 && !optics_refract(r.d, ns, n->entering ? 1 / m->ior : m->ior, &unused);
}

static void on_shadow(ray_observer *o, int light, vec3 from, vec3 passed)
{
    recorder *rec = (recorder *)o;
    if (rec->out_of_memory)
        return;
    trace_node *n = rec->at;
    trace_shadow *grown = realloc(n->shadow, (size_t)(n->nshadow + 1) * sizeof *grown);
    if (!grown) {
        rec->out_of_memory = true;
        return;
    }
    n->shadow = grown;
    n->shadow[n->nshadow++] = (trace_shadow){light, from, passed};
}

static double on_child(ray_observer *o, vec3 value, double t)
{
    recorder *rec = (recorder *)o;
    double extra = rec->next && rec->next->child ? rec->next->child(rec->next, value, t) : 1;
    if (!rec->out_of_memory) {
        rec->at->value = value;
        rec->at->distance_attenuation = extra;
        rec->at = rec->at->parent;
    }
    return extra;
}

trace_node *tree_record(const tracer *tr, double px, double py, stats *st)
{
    recorder rec = {.base = {on_ray, on_miss, on_hit, on_shadow, on_child}, .next = tr->ctx.observer,
                    .s = tr->ctx.s};
    tracer watched = *tr;
    watched.ctx.observer = &rec.base;
    /* the very function that renders the pixel */
    vec3 value = recursive_sample(&watched, px, py, NULL, st);
    if (rec.out_of_memory) {
        trace_node_free(rec.root);
        return NULL;
    }
    rec.root->value = value;
    return rec.root;
}

void trace_node_free(trace_node *node)
{
    if (!node)
        return;
    trace_node_free(node->child[0]);
    trace_node_free(node->child[1]);
    free(node->shadow);
    free(node);
}

vec3 tree_node_sum(const trace_node *node)
{
    vec3 sum = node->local;
    /* TODO 6.1: add what each child brings back, scaled on the way up */
    return sum;
}

int tree_count(const trace_node *node)
{
    if (!node)
        return 0;
    return 1 + tree_count(node->child[0]) + tree_count(node->child[1]);
}

int tree_depth(const trace_node *node)
{
    if (!node)
        return 0;
    int l = tree_depth(node->child[0]), r = tree_depth(node->child[1]);
    int below = l > r ? l : r;
    return below > node->depth ? below : node->depth;
}

/* Every ray of a tree is counted once in rays_by_depth (shadow rays are
 * not), so the growth of the sum during one sample is the size of its tree. */
static uint64_t rays_so_far(const stats *st)
{
    uint64_t n = 0;
    for (int d = 0; d <= STATS_MAX_DEPTH; d++)
        n += st->rays_by_depth[d];
    return n;
}

vec3 tree_sample(const void *ctx, double px, double py, rng *r, stats *st)
{
    uint64_t before = rays_so_far(st);
    vec3 L = recursive_sample(ctx, px, py, r, st);
    uint64_t n = rays_so_far(st) - before;
    /* TODO 6.2: one count in the bin of this tree's size; the last bin takes the big ones */
    (void)n;
    return L;
}

/* ---------------------------------------------------------------- statistics */

static void print_bar(FILE *fp, uint64_t count, uint64_t max)
{
    enum { BAR = 40 };
    int len = max ? (int)((double)count / max * BAR + 0.5) : 0;
    if (count && !len)
        len = 1; /* a non-empty bin never looks empty */
    for (int i = 0; i < len; i++)
        fputc('#', fp);
}

void tree_print_stats(FILE *fp, const stats *st)
{
    /* Rays by depth: a full binary tree doubles at every level (2^(d-1) rays
     * per eye ray at depth d); how far below that the counts stay shows
     * what misses, opaque surfaces and the weight cut-off save. */
    uint64_t eye = st->rays_by_depth[1];
    int deepest = 0;
    for (int d = 1; d <= STATS_MAX_DEPTH; d++)
        if (st->rays_by_depth[d])
            deepest = d;
    fprintf(fp, "rays by depth (the eye ray is depth 1)\n");
    fprintf(fp, "%5s %12s %12s %9s %18s\n", "depth", "rays", "per eye ray", "growth", "full tree 2^(d-1)");
    for (int d = 1; d <= deepest; d++) {
        uint64_t n = st->rays_by_depth[d];
        fprintf(fp, "%5d %12" PRIu64 " %12.4f", d, n, eye ? (double)n / eye : 0.0);
        if (d > 1 && st->rays_by_depth[d - 1])
            fprintf(fp, " %8.3fx", (double)n / st->rays_by_depth[d - 1]);
        else
            fprintf(fp, " %9s", "");
        fprintf(fp, " %18.0f\n", ldexp(1, d - 1));
    }

    /* Tree sizes: how many samples needed how many rays. */
    uint64_t samples = 0, max = 0;
    for (int n = 1; n <= STATS_TREE_BINS; n++) {
        samples += st->tree_sizes[n];
        max = st->tree_sizes[n] > max ? st->tree_sizes[n] : max;
    }
    fprintf(fp, "\ntree sizes (rays in one sample's tree, %" PRIu64 " samples)\n", samples);
    fprintf(fp, "%5s %12s %8s\n", "rays", "samples", "share");
    for (int n = 1; n <= STATS_TREE_BINS; n++) {
        uint64_t k = st->tree_sizes[n];
        if (!k)
            continue;
        char label[16];
        snprintf(label, sizeof label, n < STATS_TREE_BINS ? "%d" : "%d+", n);
        fprintf(fp, "%5s %12" PRIu64 " %7.2f%% ", label, k, 100.0 * k / samples);
        print_bar(fp, k, max);
        fputc('\n', fp);
    }
}

/* ---------------------------------------------------------------- options */

int tree_add_options(cli_option *table, int n, tree_cli *c)
{
    *c = (tree_cli){.out = "tree"};
    table[n++] = (cli_option){"tree", OPT_STRING, &c->tree, "X,Y",
                              "record the ray tree of pixel (X, Y) and write it as PREFIX.txt (also to stdout), "
                              ".dot, .json and .svg (with Graphviz)",
                              NULL, 0, 0};
    table[n++] = (cli_option){"tree-out", OPT_STRING, &c->out, "PREFIX",
                              "file name prefix of the tree dumps (default tree)", NULL, 0, 0};
    table[n++] = (cli_option){"tree-stats", OPT_FLAG, &c->stats, NULL,
                              "print rays by depth and the distribution of tree sizes (stdout)", NULL, 0, 0};
    table[n++] = (cli_option){"distance-attenuation", OPT_STRING, &c->attenuate, "A,B,C",
                              "scale what a secondary ray brings back from distance d by 1/(A + B d + C d^2); "
                              "A > 0, B, C >= 0",
                              NULL, 0, 0};
    return n;
}

/* Exactly n comma-separated finite numbers, nothing else. */
static bool parse_numbers(const char *s, double *out, int n)
{
    for (int i = 0; i < n; i++) {
        char *end;
        errno = 0;
        out[i] = strtod(s, &end);
        if (errno || end == s || !isfinite(out[i]) || *end != (i + 1 < n ? ',' : '\0'))
            return false;
        s = end + 1;
    }
    return true;
}

/* "X,Y": two decimal integers, nothing else ("3.5,2" names no pixel). */
static bool parse_pixel(const char *s, long xy[2])
{
    for (int i = 0; i < 2; i++) {
        char *end;
        errno = 0;
        xy[i] = strtol(s, &end, 10);
        if (errno || end == s || *end != (i == 0 ? ',' : '\0'))
            return false;
        s = end + 1;
    }
    return true;
}

static int usage(const char *program, const char *option, const char *value, const char *why)
{
    fprintf(stderr, "%s: --%s: bad value '%s' (%s)\ntry '%s --help'\n", program, option, value, why, program);
    return 2;
}

int tree_apply_options(tree_cli *c, tracer *tr, int width, int height, const char *program)
{
    if (c->tree) {
        long xy[2];
        if (!parse_pixel(c->tree, xy))
            return usage(program, "tree", c->tree, "expected a pixel X,Y, e.g. 128,128");
        if (xy[0] < 0 || xy[0] >= width || xy[1] < 0 || xy[1] >= height) {
            char why[96];
            snprintf(why, sizeof why, "the image has x 0..%d and y 0..%d", width - 1, height - 1);
            return usage(program, "tree", c->tree, why);
        }
        c->x = (int)xy[0];
        c->y = (int)xy[1];
        if (!c->out || !*c->out)
            return usage(program, "tree-out", c->out ? c->out : "", "expected a file name prefix");
        /* The dumps are written after the render: a folder that is not
         * there is found now, before the render's minutes. */
        char path[4096], err[512];
        snprintf(path, sizeof path, "%s.txt", c->out);
        if (atomic_check(path, err, sizeof err) != 0) {
            fprintf(stderr, "%s: --tree-out %s: %s\n", program, c->out, err);
            return 1;
        }
    }
    if (c->attenuate) {
        /* a > 0 keeps 1/(a + b d + c d²) finite at every d ≥ 0, and b, c ≥ 0
         * keep it from growing with distance. */
        double abc[3];
        if (!parse_numbers(c->attenuate, abc, 3))
            return usage(program, "distance-attenuation", c->attenuate, "expected three numbers A,B,C");
        if (abc[1] < 0 || abc[2] < 0 || abc[0] < 0)
            return usage(program, "distance-attenuation", c->attenuate, "A, B and C must not be negative");
        if (!(abc[0] > 0))
            return usage(program, "distance-attenuation", c->attenuate,
                         "A must be above 0, or a hit at distance 0 would divide by zero");
        tree_attenuate(tr, &c->attenuation, abc[0], abc[1], abc[2]);
    }
    return 0;
}
