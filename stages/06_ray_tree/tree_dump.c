/* Stage 06 · The ray tree: writing it down
 *
 * Teaches:   what one node of a ray tree knows, and how a binary tree is
 *            drawn so that left (reflection) and right (transmission) stay
 *            apart
 * Slides:    "Ray-Tracing Tree", "Ray-Tracing Tree Example"
 * Builds on: 06_ray_tree/tree.c (trace_node, tree_record)
 * New:       tree_write_text(), tree_write_dot(), tree_write_json(),
 *            tree_dump(), tree_dump_pixel()
 */
#include "tree_dump.h"

#include <errno.h>
#include <math.h>
#include <spawn.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "atomic.h"
#include "image.h"

extern char **environ; /* POSIX: the environment dot inherits (declared by no header here) */

/* ---------------------------------------------------------------- what a node is */

static const char *kind_name(ray_kind k)
{
    return k == RAY_EYE ? "eye" : k == RAY_REFLECT ? "reflect" : "transmit";
}

/* The material term the node's value is scaled by on the way up: at total
 * internal reflection the parent sent its transmitted share T along the
 * reflection too. */
static const char *factor_name(const trace_node *n, const trace_node *parent)
{
    if (!parent)
        return "eye";
    if (n->kind == RAY_TRANSMIT)
        return "T";
    return parent->tir ? "Ks+T" : "Ks";
}

static const char *prim_name(const scene *s, const trace_node *n)
{
    return prim_kind_name(s->prims[n->prim].kind);
}

/* Entering and leaving only mean something where light goes through. */
static bool transmits(const scene *s, const trace_node *n)
{
    return n->hit && s->materials[s->prims[n->prim].material].t > 0;
}

static double toward_parent(const trace_node *n)
{
    return n->factor * n->distance_attenuation;
}

/* How many rays of the tree are at each depth (count[d], d = 1 .. max):
 * a full binary tree has 2^(d-1), the stop rules keep it below. */
static void count_by_depth(const trace_node *n, int *count, int max)
{
    if (!n)
        return;
    if (n->depth >= 1 && n->depth <= max)
        count[n->depth]++;
    count_by_depth(n->child[0], count, max);
    count_by_depth(n->child[1], count, max);
}

/* ---------------------------------------------------------------- text */

/* Box drawing in ASCII: "+- " before a child with a sibling after it,
 * "`- " before the last one, "|  " down the side of an unfinished list. */
enum { UNIT = 3, MAX_PREFIX = UNIT * (STATS_MAX_DEPTH + 1) + 1 };

static void text_node(FILE *fp, const tree_view *v, const trace_node *n, const trace_node *parent, char *prefix,
                      int plen, bool last, int *next)
{
    const scene *s = v->tr->ctx.s;
    const char *branch = !parent ? "" : last ? "`- " : "+- ";
    const char *side = !parent ? "" : last ? "   " : "|  ";
    const char *down = n->child[0] || n->child[1] ? "|  " : "   ";

    /* The first line: which ray, and what it met. */
    fprintf(fp, "%s%s#%d %s, depth %d: ", prefix, branch, (*next)++, kind_name(n->kind), n->depth);
    if (n->hit) {
        fprintf(fp, "hit %d %s (line %d) at t %.6g", n->prim, prim_name(s, n), s->prims[n->prim].line, n->t);
        if (transmits(s, n))
            fprintf(fp, ", %s", n->entering ? "entering" : "leaving");
        if (n->tir)
            fprintf(fp, ", total internal reflection");
    } else {
        fprintf(fp, "miss (background)");
    }
    fputc('\n', fp);

    /* The other lines: the ray, and the numbers of the accumulation. */
    if (parent)
        fprintf(fp, "%s%s%sto parent: %s %.6g x distance attenuation %.6g = %.6g\n", prefix, side, down,
                factor_name(n, parent), n->factor, n->distance_attenuation, toward_parent(n));
    fprintf(fp, "%s%s%so (%.6g, %.6g, %.6g)  d (%.6g, %.6g, %.6g)\n", prefix, side, down, n->r.o.x, n->r.o.y,
            n->r.o.z, n->r.d.x, n->r.d.y, n->r.d.z);
    fprintf(fp, "%s%s%slocal (%.6g, %.6g, %.6g)  weight %.6g  value (%.6g, %.6g, %.6g)", prefix, side, down,
            n->local.x, n->local.y, n->local.z, n->weight, n->value.x, n->value.y, n->value.z);
    /* The accumulation rule, checked where a reader looks: trace() and
     * tree_node_sum() must agree (to rounding). */
    vec3 sum = tree_node_sum(n), diff = v3_sub(sum, n->value);
    double scale = 1 + fabs(n->value.x) + fabs(n->value.y) + fabs(n->value.z);
    if (!(fabs(diff.x) + fabs(diff.y) + fabs(diff.z) <= 1e-12 * scale))
        fprintf(fp, "  but local + children = (%.6g, %.6g, %.6g)!", sum.x, sum.y, sum.z);
    fputc('\n', fp);
    /* The shadow rays behind the local colour, one a light that faces the point. */
    for (int i = 0; i < n->nshadow; i++) {
        const trace_shadow *sh = &n->shadow[i];
        fprintf(fp, "%s%s%sshadow ray to light %d from (%.6g, %.6g, %.6g): ", prefix, side, down, sh->light,
                sh->from.x, sh->from.y, sh->from.z);
        vec3 p = sh->passed;
        if (p.x == 1 && p.y == 1 && p.z == 1)
            fprintf(fp, "lit\n");
        else if (p.x == 0 && p.y == 0 && p.z == 0)
            fprintf(fp, "blocked\n");
        else if (p.x == p.y && p.y == p.z)
            fprintf(fp, "passes %.6g of the light\n", p.x);
        else
            fprintf(fp, "passes (%.6g, %.6g, %.6g) of the light\n", p.x, p.y, p.z);
    }

    /* The children, reflection first, one level further in. */
    int child_len = plen;
    if (parent && plen + UNIT < MAX_PREFIX) { /* always: --max-depth ≤ 64 */
        memcpy(prefix + plen, side, UNIT);
        child_len += UNIT;
        prefix[child_len] = '\0';
    }
    for (int k = 0; k < 2; k++)
        if (n->child[k])
            text_node(fp, v, n->child[k], n, prefix, child_len, k == 1 || !n->child[1], next);
    prefix[plen] = '\0';
}

void tree_write_text(FILE *fp, const tree_view *v)
{
    const trace_node *root = v->root;
    fprintf(fp, "ray tree of pixel (%d, %d), eye ray through film (%.6g, %.6g) of %s\n", v->x, v->y, v->px, v->py,
            v->tr->ctx.s->path);
    fprintf(fp, "%d rays, deepest %d (max depth %d, min weight %.6g", tree_count(root), tree_depth(root),
            v->tr->max_depth, v->tr->min_weight);
    const tree_attenuation *at = tree_attenuation_of(v->tr);
    if (at)
        fprintf(fp, ", distance attenuation 1/(%g + %g d + %g d^2)", at->a, at->b, at->c);
    int count[STATS_MAX_DEPTH + 1] = {0};
    count_by_depth(root, count, STATS_MAX_DEPTH);
    fprintf(fp, ")\nrays at depth 1, 2, ...:");
    for (int d = 1; d <= tree_depth(root) && d <= STATS_MAX_DEPTH; d++)
        fprintf(fp, " %d", count[d]);
    fprintf(fp, "\nvalue = local + sum of children's factor x distance attenuation x value\n\n");
    char prefix[MAX_PREFIX] = "";
    int next = 0;
    text_node(fp, v, root, NULL, prefix, 0, true, &next);
}

/* ---------------------------------------------------------------- DOT */

static void dot_swatch(FILE *fp, vec3 c)
{
    fprintf(fp, "<TD BGCOLOR=\"#%02x%02x%02x\" WIDTH=\"14\" BORDER=\"1\"> </TD>", image_to_srgb8((float)c.x),
            image_to_srgb8((float)c.y), image_to_srgb8((float)c.z));
}

/* One node as an HTML-like label: the facts in rows, the local colour and
 * the value with a swatch of their (tone-mapped) colour. */
static void dot_node_label(FILE *fp, const tree_view *v, const trace_node *n, int id)
{
    const scene *s = v->tr->ctx.s;
    static const char *const fill[] = {[RAY_EYE] = "#ffffff", [RAY_REFLECT] = "#dde8ff",
                                       [RAY_TRANSMIT] = "#ddf5e0"};
    fprintf(fp, "  n%d [fillcolor=\"%s\"%s, label=<<TABLE BORDER=\"0\" CELLSPACING=\"1\" CELLPADDING=\"1\">\n",
            id, n->hit ? fill[n->kind] : "#eeeeee", n->hit ? "" : ", style=\"rounded,filled,dashed\"");
    fprintf(fp, "    <TR><TD COLSPAN=\"2\"><B>#%d %s</B>, depth %d</TD></TR>\n", id, kind_name(n->kind), n->depth);
    if (n->hit) {
        fprintf(fp, "    <TR><TD COLSPAN=\"2\">hit %d %s (line %d), t %.4g</TD></TR>\n", n->prim, prim_name(s, n),
                s->prims[n->prim].line, n->t);
        if (transmits(s, n) || n->tir)
            fprintf(fp, "    <TR><TD COLSPAN=\"2\">%s%s</TD></TR>\n",
                    transmits(s, n) ? (n->entering ? "entering" : "leaving") : "",
                    n->tir ? " <B>TIR</B>" : "");
    } else {
        fprintf(fp, "    <TR><TD COLSPAN=\"2\">miss</TD></TR>\n");
    }
    fprintf(fp, "    <TR><TD COLSPAN=\"2\">o (%.3g, %.3g, %.3g)</TD></TR>\n", n->r.o.x, n->r.o.y, n->r.o.z);
    fprintf(fp, "    <TR><TD COLSPAN=\"2\">d (%.3g, %.3g, %.3g)</TD></TR>\n", n->r.d.x, n->r.d.y, n->r.d.z);
    fprintf(fp, "    <TR><TD ALIGN=\"LEFT\">local (%.3g, %.3g, %.3g)</TD>", n->local.x, n->local.y, n->local.z);
    dot_swatch(fp, n->local);
    fprintf(fp, "</TR>\n    <TR><TD ALIGN=\"LEFT\">value (%.3g, %.3g, %.3g)</TD>", n->value.x, n->value.y,
            n->value.z);
    dot_swatch(fp, n->value);
    fprintf(fp, "</TR>\n    <TR><TD COLSPAN=\"2\">weight %.4g</TD></TR>\n  </TABLE>>];\n", n->weight);
}

/* The edge from a parent to its child, labelled with what scales the
 * child's value on the way up. */
static void dot_edge(FILE *fp, int from, int to, const trace_node *child, const trace_node *parent)
{
    fprintf(fp, "  n%d -> n%d [color=\"%s\", label=\"%s %.3g", from, to,
            child->kind == RAY_TRANSMIT ? "#2a8a3a" : "#2a4fb0", factor_name(child, parent), child->factor);
    if (child->distance_attenuation != 1)
        fprintf(fp, " x %.3g", child->distance_attenuation);
    fprintf(fp, "\"];\n");
}

/* Writes the node and its subtree; returns the node's number. */
static int dot_subtree(FILE *fp, const tree_view *v, const trace_node *n, int *next)
{
    int id = (*next)++;
    dot_node_label(fp, v, n, id);
    /* With ordering=out, dot puts a node's out-edges left to right in the
     * order they are written: the reflection's first.  A lone child would
     * sit right under its parent, so the missing one is drawn invisible, and
     * an invisible middle node held straight below (a heavy edge) pushes the
     * two sides apart. */
    /* BEGIN SOLUTION 6.3: reflection left, transmission right: a missing child leaves an invisible placeholder */
    if (n->child[0] || n->child[1])
        for (int k = 0; k < 2; k++) {
            if (n->child[k]) {
                int child = dot_subtree(fp, v, n->child[k], next);
                dot_edge(fp, id, child, n->child[k], n);
            } else {
                fprintf(fp, "  n%d_%d [style=invis, label=\"\", width=0.8];\n", id, k);
                fprintf(fp, "  n%d -> n%d_%d [style=invis];\n", id, id, k);
            }
            if (k == 0)
                fprintf(fp, "  n%d_mid [style=invis, label=\"\", width=0.1];\n  n%d -> n%d_mid [style=invis, weight=100];\n",
                        id, id, id);
        }
    /* END SOLUTION, stub: for (int k = 0; k < 2; k++) if (n->child[k]) dot_edge(fp, id, dot_subtree(fp, v, n->child[k], next), n->child[k], n); */
    return id;
}

/* The scene's file name inside a DOT string. */
static void dot_name(FILE *fp, const char *path)
{
    const char *name = strrchr(path, '/');
    for (const char *c = name ? name + 1 : path; *c; c++)
        if (*c == '"' || *c == '\\')
            fprintf(fp, "\\%c", *c);
        else if ((unsigned char)*c >= 0x20)
            fputc(*c, fp);
}

void tree_write_dot(FILE *fp, const tree_view *v)
{
    fprintf(fp, "// The ray tree of pixel (%d, %d): left child reflection, right child transmission.\n", v->x, v->y);
    fprintf(fp, "digraph ray_tree {\n");
    fprintf(fp, "  graph [ordering=out, nodesep=0.15, ranksep=0.35, fontname=\"Helvetica\", fontsize=12, labelloc=t,\n");
    fprintf(fp, "         label=\"ray tree of pixel (%d, %d) of ", v->x, v->y);
    dot_name(fp, v->tr->ctx.s->path);
    fprintf(fp, ": %d rays, value (%.3g, %.3g, %.3g)\\nleft: reflection (Ks), right: transmission (T)\"];\n",
            tree_count(v->root), v->root->value.x, v->root->value.y, v->root->value.z);
    fprintf(fp, "  node [shape=box, style=\"rounded,filled\", fontname=\"Helvetica\", fontsize=9, margin=\"0.04,0.02\"];\n");
    fprintf(fp, "  edge [fontname=\"Helvetica\", fontsize=9, arrowsize=0.6];\n");
    int next = 0;
    dot_subtree(fp, v, v->root, &next);
    fprintf(fp, "}\n");
}

/* ---------------------------------------------------------------- JSON */

/* 17 significant digits read back to the same double; JSON has no Inf or NaN. */
static void json_number(FILE *fp, double x)
{
    if (isfinite(x))
        fprintf(fp, "%.17g", x);
    else
        fputs("null", fp);
}

static void json_vec(FILE *fp, vec3 a)
{
    fputc('[', fp);
    json_number(fp, a.x);
    fputs(", ", fp);
    json_number(fp, a.y);
    fputs(", ", fp);
    json_number(fp, a.z);
    fputc(']', fp);
}

/* One key per line, so that a line-oriented tool (grep) can read it too. */
static void json_key(FILE *fp, int indent, const char *key)
{
    fprintf(fp, ",\n%*s\"%s\": ", indent, "", key);
}

static void json_node(FILE *fp, const tree_view *v, const trace_node *n, const trace_node *parent, int indent,
                      int *next)
{
    const scene *s = v->tr->ctx.s;
    fprintf(fp, "{\n%*s\"id\": %d", indent + 2, "", (*next)++);
    int in = indent + 2;
    json_key(fp, in, "kind");
    fprintf(fp, "\"%s\"", kind_name(n->kind));
    json_key(fp, in, "depth");
    fprintf(fp, "%d", n->depth);
    json_key(fp, in, "origin");
    json_vec(fp, n->r.o);
    json_key(fp, in, "direction");
    json_vec(fp, n->r.d);
    json_key(fp, in, "hit");
    fputs(n->hit ? "true" : "false", fp);
    if (n->hit) {
        json_key(fp, in, "prim");
        fprintf(fp, "%d", n->prim);
        json_key(fp, in, "prim_kind");
        fprintf(fp, "\"%s\"", prim_name(s, n));
        json_key(fp, in, "line");
        fprintf(fp, "%d", s->prims[n->prim].line);
        json_key(fp, in, "t");
        json_number(fp, n->t);
        json_key(fp, in, "point");
        json_vec(fp, n->p);
        json_key(fp, in, "normal");
        json_vec(fp, n->n);
    } else {
        static const char *const absent[] = {"prim", "prim_kind", "line", "t", "point", "normal"};
        for (size_t i = 0; i < sizeof absent / sizeof *absent; i++) {
            json_key(fp, in, absent[i]);
            fputs("null", fp);
        }
    }
    json_key(fp, in, "entering");
    fputs(n->hit && n->entering ? "true" : "false", fp);
    json_key(fp, in, "tir");
    fputs(n->tir ? "true" : "false", fp);
    json_key(fp, in, "local");
    json_vec(fp, n->local);
    json_key(fp, in, "factor_name");
    fprintf(fp, "\"%s\"", factor_name(n, parent));
    json_key(fp, in, "factor");
    json_number(fp, n->factor);
    json_key(fp, in, "distance_attenuation");
    json_number(fp, n->distance_attenuation);
    json_key(fp, in, "attenuation");
    json_number(fp, toward_parent(n));
    json_key(fp, in, "weight");
    json_number(fp, n->weight);
    json_key(fp, in, "value");
    json_vec(fp, n->value);
    json_key(fp, in, "shadow_rays");
    fputc('[', fp);
    for (int i = 0; i < n->nshadow; i++) {
        fprintf(fp, "%s{\"light\": %d, \"origin\": ", i ? ", " : "", n->shadow[i].light);
        json_vec(fp, n->shadow[i].from);
        fputs(", \"passed\": ", fp);
        vec3 p = n->shadow[i].passed; /* grey: one number, a colour: three */
        if (p.x == p.y && p.y == p.z)
            json_number(fp, p.x);
        else
            json_vec(fp, p);
        fputc('}', fp);
    }
    fputc(']', fp);
    static const char *const sides[2] = {"reflect", "transmit"};
    for (int k = 0; k < 2; k++) {
        json_key(fp, in, sides[k]);
        if (n->child[k])
            json_node(fp, v, n->child[k], n, in, next);
        else
            fputs("null", fp);
    }
    fprintf(fp, "\n%*s}", indent, "");
}

void tree_write_json(FILE *fp, const tree_view *v)
{
    const tracer *tr = v->tr;
    fprintf(fp, "{\n  \"scene\": \"");
    for (const char *c = tr->ctx.s->path; *c; c++) /* a path may hold quotes or backslashes */
        if (*c == '"' || *c == '\\')
            fprintf(fp, "\\%c", *c);
        else if ((unsigned char)*c < 0x20)
            fprintf(fp, "\\u%04x", (unsigned char)*c);
        else
            fputc(*c, fp);
    fprintf(fp, "\",\n  \"pixel\": [%d, %d],\n  \"film\": [", v->x, v->y);
    json_number(fp, v->px);
    fputs(", ", fp);
    json_number(fp, v->py);
    fprintf(fp, "],\n  \"max_depth\": %d,\n  \"min_weight\": ", tr->max_depth);
    json_number(fp, tr->min_weight);
    fputs(",\n  \"distance_attenuation\": ", fp);
    const tree_attenuation *at = tree_attenuation_of(tr);
    if (at)
        json_vec(fp, v3(at->a, at->b, at->c));
    else
        fputs("null", fp);
    fprintf(fp, ",\n  \"rays\": %d,\n  \"deepest\": %d,\n  \"rays_by_depth\": [", tree_count(v->root),
            tree_depth(v->root));
    int count[STATS_MAX_DEPTH + 1] = {0};
    count_by_depth(v->root, count, STATS_MAX_DEPTH);
    for (int d = 1; d <= tree_depth(v->root) && d <= STATS_MAX_DEPTH; d++)
        fprintf(fp, "%s%d", d > 1 ? ", " : "", count[d]);
    fputs("],\n  \"value\": ", fp);
    json_vec(fp, v->root->value);
    fputs(",\n  \"root\": ", fp);
    int next = 0;
    json_node(fp, v, v->root, NULL, 2, &next);
    fputs("\n}\n", fp);
}

/* ---------------------------------------------------------------- files */

typedef void (*tree_writer)(FILE *fp, const tree_view *v);

static int write_file(const char *path, tree_writer write, const tree_view *v)
{
    char err[1024];
    atomic_file af;
    if (atomic_open(&af, path, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        return 1;
    }
    write(af.fp, v);
    if (atomic_commit(&af, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        return 1;
    }
    return 0;
}

/* Runs `dot -Tsvg DOT` with its output going into the temporary file of
 * an atomic write of SVG: a failed dot leaves no half-written SVG.
 * 0 done, 1 failed (printed), -1 no dot installed (printed). */
static int run_dot(const char *dot_path, const char *svg_path, const char *program)
{
    char err[1024];
    atomic_file af;
    if (atomic_open(&af, svg_path, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        return 1;
    }
    /* dot would take a file named "-x" for an option */
    char input[4096 + 2];
    snprintf(input, sizeof input, "%s%s", dot_path[0] == '-' ? "./" : "", dot_path);
    char arg0[] = "dot", arg1[] = "-Tsvg";
    char *argv[] = {arg0, arg1, input, NULL};

    posix_spawn_file_actions_t actions;
    pid_t pid;
    int rc = posix_spawn_file_actions_init(&actions);
    if (rc == 0) {
        rc = posix_spawn_file_actions_adddup2(&actions, fileno(af.fp), STDOUT_FILENO);
        if (rc == 0)
            rc = posix_spawnp(&pid, "dot", &actions, NULL, argv, environ);
        posix_spawn_file_actions_destroy(&actions);
    }
    if (rc == ENOENT) {
        atomic_abort(&af);
        fprintf(stderr, "%s: Graphviz's dot is not installed: no %s (apt-get install graphviz)\n", program,
                svg_path);
        return -1;
    }
    if (rc != 0) {
        atomic_abort(&af);
        fprintf(stderr, "%s: cannot run dot: %s\n", program, strerror(rc));
        return 1;
    }
    int status;
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) {
            status = -1;
            break;
        }
    if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        atomic_abort(&af);
        fprintf(stderr, "%s: dot failed on %s: no %s\n", program, dot_path, svg_path);
        return 1;
    }
    if (atomic_commit(&af, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        return 1;
    }
    return 0;
}

int tree_dump(const tree_view *v, const char *prefix, bool quiet, const char *program)
{
    static const char *const ext[] = {".txt", ".dot", ".json", ".svg"};
    static const tree_writer writers[] = {tree_write_text, tree_write_dot, tree_write_json};
    char path[4][4096];
    for (int i = 0; i < 4; i++)
        if (snprintf(path[i], sizeof path[i], "%s%s", prefix, ext[i]) >= (int)sizeof path[i]) {
            fprintf(stderr, "%s: --tree-out: the name is too long\n", program);
            return 1;
        }
    for (int i = 0; i < 3; i++)
        if (write_file(path[i], writers[i], v) != 0)
            return 1;
    tree_write_text(stdout, v);
    fflush(stdout);
    int svg = run_dot(path[1], path[3], program);
    if (svg > 0)
        return 1;
    if (!quiet)
        fprintf(stderr, "%s: wrote the ray tree of pixel (%d, %d), %d rays, to %s, %s, %s%s%s\n", program, v->x, v->y,
                tree_count(v->root), path[0], path[1], path[2], svg == 0 ? ", " : "", svg == 0 ? path[3] : "");
    return 0;
}

int tree_dump_pixel(const tracer *tr, const tree_cli *c, bool quiet, const char *program)
{
    double px = c->x + 0.5, py = c->y + 0.5; /* the pixel centre, as render() samples with --spp 1 */
    if (tr->spd) {
        px = c->x;
        py = c->y;
        fprintf(stderr, "%s: --spd: the tree is the one of the ray through pixel (%d, %d)'s top-left corner; "
                        "the pixel is the mean of its four corners\n",
                program, c->x, c->y);
    }
    stats st = {0}; /* its own counters: the image's statistics stay the image's */
    trace_node *root = tree_record(tr, px, py, &st);
    if (!root) {
        fprintf(stderr, "%s: out of memory for the ray tree\n", program);
        return 1;
    }
    tree_view v = {.root = root, .tr = tr, .x = c->x, .y = c->y, .px = px, .py = py};
    int status = tree_dump(&v, c->out, quiet, program);
    trace_node_free(root);
    return status;
}
