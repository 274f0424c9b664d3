/* tree.h · the ray tree behind one pixel, and how trees grow (stage 06)
 *
 * Stage 05's trace() already stands every pixel on a binary ray tree: the
 * eye ray at the root, each hit spawning a reflected ray (left child) and a
 * transmitted ray (right child).  This lesson makes the tree visible: it
 * records the tree of one pixel (trace_node below) by watching trace()'s
 * rays as a ray_observer (common/query.h), so that the pixel and its tree
 * come from the one code path; it checks the rule that makes a pixel out of
 * the tree, adds the slide's distance attenuation, and counts how big the
 * trees of a whole image are.
 *
 * The accumulation rule ("The Ray Tree"): a node's value is its local colour
 * plus what each child brings back, scaled on the way up by the child's
 * factor (Ks, Ks + T at total internal reflection, or T) and its distance
 * attenuation 1 / (a + b d + c d²):
 *
 *     value = local + Σ_children factor × distance_attenuation × value(child)
 *
 * and the root's value is the pixel.
 *
 *   tree_record(tr, px, py, st)
 *        traces the eye ray through film position (px, py) (the pixel
 *        centre of (X, Y) is (X + ½, Y + ½)) and returns its whole tree, or
 *        NULL when out of memory; free it with trace_node_free.  The value
 *        at the root is what recursive_sample returns at (px, py), bit for
 *        bit: the recorder only watches.
 *   tree_node_sum(node)
 *        the accumulation rule above, computed from the node's local colour
 *        and its children's recorded values (what trace() should have stored
 *        as node->value).
 *   tree_count(node)      rays in the tree (0 for NULL)
 *   tree_depth(node)      the depth of the deepest ray (0 for NULL)
 *   tree_sample(ctx, px, py, r, st)
 *        the stage's render_sample_fn (ctx: const tracer *): recursive_sample,
 *        and one count in st->tree_sizes[n] for a tree of n rays (n of 64 or
 *        more in the last bin, STATS_TREE_BINS).  Rays are counted from
 *        st->rays_by_depth, so the histogram does not depend on --threads.
 *   tree_print_stats(fp, st)
 *        a table of the rays at each depth and of the tree sizes, from a
 *        whole render's counters.
 *
 * Distance attenuation ("Ray-Tracing Tree": each node's intensity "is
 * attenuated by the distance from the parent surface"):
 *   tree_attenuation   a ray_observer whose child event returns
 *                      1 / (a + b d + c d²) for a ray whose hit is d away
 *                      (1 for a miss: it comes from no distance).  Installed
 *                      as the tracer's observer (tree_attenuate), it
 *                      changes the image; tree_record keeps it while it
 *                      records.
 *
 * The stage's options:
 *   tree_add_options(table, n, c)     --tree, --tree-out, --tree-stats,
 *                                     --distance-attenuation; returns the new count
 *   tree_apply_options(c, tr, width, height, program)
 *        parses --tree X,Y (a pixel of the width × height image) and
 *        --distance-attenuation a,b,c (a > 0, b, c ≥ 0) into c, and makes
 *        c->attenuation tr's observer when it is given.
 *        A usage error prints "program: message" and returns 2; a --tree-out
 *        PREFIX whose files cannot be written (checked before the render)
 *        returns 1; else 0.
 */
#ifndef RT_TREE_H
#define RT_TREE_H

#include <stdbool.h>
#include <stdio.h>

#include "05_recursive/recursive.h"
#include "cli.h"
#include "render.h"

/* A shadow ray from a node's hit point: the light, where it left, and the
 * light that got through per channel (0 blocked, 1 lit, between: filtered). */
typedef struct {
    int light;
    vec3 from;
    vec3 passed;
} trace_shadow;

/* One ray of a ray tree, as trace() cast it. */
typedef struct trace_node {
    ray_kind kind;
    int depth;
    ray r;
    bool hit;            /* false: the ray left the scene */
    int prim;            /* what it hit (when hit) */
    double t;            /* distance to the hit (the ray is unit length) */
    vec3 p, n;           /* the hit point and the shading normal facing the ray */
    bool entering;       /* a transmitting hit: the ray enters the object */
    bool tir;            /* total internal reflection happened here */
    vec3 local;          /* local colour (Phong with shadows), or the background on a miss */
    double factor;       /* the material's weight toward the parent: 1 (eye), Ks (+T at TIR), T */
    double distance_attenuation; /* 1/(a + b t + c t²) toward the parent, 1 when off */
    double weight;       /* accumulated weight from the eye: product of factors */
    vec3 value;          /* local + the children's factor × attenuation × value */
    struct trace_node *child[2]; /* [0] reflection (left), [1] transmission (right) */
    struct trace_node *parent;   /* NULL at the root */
    int nshadow;         /* the shadow rays of the local colour, in light order */
    trace_shadow *shadow;
} trace_node;

typedef struct {
    ray_observer base;
    double a, b, c;
} tree_attenuation;

trace_node *tree_record(const tracer *tr, double px, double py, stats *st);
void trace_node_free(trace_node *node);
/* Makes *at (which must outlive tr's renders) tr's observer with these
 * coefficients; tree_attenuation_of(tr) finds it again (NULL: none). */
void tree_attenuate(tracer *tr, tree_attenuation *at, double a, double b, double c);
const tree_attenuation *tree_attenuation_of(const tracer *tr);
vec3 tree_node_sum(const trace_node *node);
int tree_count(const trace_node *node);
int tree_depth(const trace_node *node);
vec3 tree_sample(const void *ctx, double px, double py, rng *r, stats *st);
void tree_print_stats(FILE *fp, const stats *st);

typedef struct {
    const char *tree;        /* "X,Y" as given, NULL: no tree */
    const char *out;         /* file prefix of the dumps (default "tree") */
    const char *attenuate;   /* "a,b,c" as given, NULL: off */
    bool stats;              /* --tree-stats */
    int x, y;                /* the pixel, after tree_apply_options */
    tree_attenuation attenuation; /* tr's observer when attenuate is given */
} tree_cli;

int tree_add_options(cli_option *table, int n, tree_cli *c);
int tree_apply_options(tree_cli *c, tracer *tr, int width, int height, const char *program);

#endif
