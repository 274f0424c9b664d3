/* Tests for the ray tree: the root is the pixel, every node obeys the
 * accumulation rule, children sit on their side, the stop rules hold, the
 * dumps list every node, distance attenuation follows its formula, and the
 * tree-size histogram counts every sample once.
 *
 * The deep trees come from the stage's figure scene (glass between two
 * mirrors); the small known-answer scenes are written in NFF right here. */
#include <criterion/criterion.h>
#include <criterion/redirect.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "02_intersections/intersect.h"
#include "06_ray_tree/tree.h"
#include "06_ray_tree/tree_dump.h"
#include "nff.h"
#include "testing.h"

#define EPS 1e-12
#define MIRRORS RT_SCENE_DIR "/06_ray_tree.nff"

/* ---------------------------------------------------------------- set-up */

/* The tracer exactly as the stage's main() makes it, for a scene already
 * loaded into s: the recursive options' defaults, then our stop rules. */
static void make_tracer(scene *s, tracer *tr, int max_depth, double min_weight)
{
    cli_option table[8];
    recursive_cli rc;
    recursive_add_options(table, 0, &rc);
    rc.min_weight = min_weight;
    cli_common opt = {.spp = 1, .threads = 1, .max_depth = max_depth};
    cr_assert_eq(recursive_apply_options(tr, s, &opt, &rc), 0);
    cr_assert(camera_from_view(&s->view, s->view.xres, s->view.yres, &tr->cam));
    intersect_prepare(s);
}

static void load_mirrors(scene *s, tracer *tr, int max_depth, double min_weight)
{
    char err[1024];
    cr_assert_eq(nff_load(MIRRORS, s, err, sizeof err), 0, "%s", err);
    make_tracer(s, tr, max_depth, min_weight);
}

static void parse_scene(const char *text, scene *s, tracer *tr, int max_depth, double min_weight)
{
    char err[1024];
    cr_assert_eq(nff_parse(text, strlen(text), "test.nff", s, err, sizeof err), 0, "%s", err);
    make_tracer(s, tr, max_depth, min_weight);
}

static render_result render_tree(const tracer *tr, int spp, int threads)
{
    render_job job = {.width = tr->cam.xres, .height = tr->cam.yres, .spp = spp, .threads = threads, .seed = 7,
                      .quiet = true, .sample = tree_sample, .ctx = tr};
    render_result res;
    cr_assert_eq(render(&job, &res), RENDER_OK);
    return res;
}

static trace_node *record(const tracer *tr, double px, double py)
{
    stats st = {0};
    trace_node *root = tree_record(tr, px, py, &st);
    cr_assert_not_null(root);
    return root;
}

/* A glass sphere (Kd 0, Ks 0.3, T 0.6, ior 1.5) in front of a red wall,
 * seen straight on from z = 10: through the film centre (16, 16) the eye ray
 * runs down −z through the sphere's centre, so its reflection goes back up
 * +z and misses (the background is blue) while its transmission goes on. */
static const char GLASS_BEFORE_WALL[] =
    "v\nfrom 0 0 10\nat 0 0 0\nup 0 1 0\nangle 30\nhither 0.001\nresolution 32 32\n"
    "b 0 0 1\nl 3 3 10\n"
    "f 1 1 1 0 0.3 10 0.6 1.5\ns 0 0 0 1\n"
    "f 1 0 0 1 0 0 0 1\np 4\n-10 -10 -5\n10 -10 -5\n10 10 -5\n-10 10 -5\n";

/* ---------------------------------------------------------------- the rule */

Test(tree, node_sum_known_answer)
{
    /* local (0.1, 0.2, 0.3); the reflection brings (1, 1, 1) at Ks 0.5 and
     * attenuation 0.5 (+0.25 each), the transmission (2, 0, 0) at T 0.25 and
     * attenuation 1 (+0.5 red): (0.85, 0.45, 0.55). */
    trace_node left = {.kind = RAY_REFLECT, .value = v3(1, 1, 1), .factor = 0.5, .distance_attenuation = 0.5};
    trace_node right = {.kind = RAY_TRANSMIT, .value = v3(2, 0, 0), .factor = 0.25, .distance_attenuation = 1};
    trace_node node = {.local = v3(0.1, 0.2, 0.3), .child = {&left, &right}};
    assert_vec3_eq(tree_node_sum(&node), v3(0.85, 0.45, 0.55));
    node.child[0] = NULL;
    assert_vec3_eq(tree_node_sum(&node), v3(0.6, 0.2, 0.3));
    node.child[1] = NULL;
    assert_vec3_eq(tree_node_sum(&node), v3(0.1, 0.2, 0.3));
}

/* value = local + Σ factor × distance attenuation × child value, written
 * out here rather than through tree_node_sum, so that trace() is checked
 * against the rule itself.  Returns the number of nodes checked. */
static int check_sum_rule(const trace_node *n)
{
    vec3 sum = n->local;
    int count = 1;
    for (int k = 0; k < 2; k++) {
        const trace_node *c = n->child[k];
        if (!c)
            continue;
        sum = v3_add(sum, v3_scale(c->value, c->factor * c->distance_attenuation));
        count += check_sum_rule(c);
    }
    assert_vec3_eq(n->value, sum);
    assert_vec3_eq(tree_node_sum(n), n->value);
    return count;
}

Test(tree, every_node_is_local_plus_its_children)
{
    scene s;
    tracer tr;
    load_mirrors(&s, &tr, 8, 1.0 / 256);
    for (int attenuate = 0; attenuate < 2; attenuate++) {
        tree_attenuation at;
        if (attenuate)
            tree_attenuate(&tr, &at, 1, 0.05, 0.01);
        else
            tr.ctx.observer = NULL;
        int nodes = 0;
        for (int y = 8; y < 256; y += 30)
            for (int x = 8; x < 256; x += 30) {
                trace_node *root = record(&tr, x + 0.5, y + 0.5);
                nodes += check_sum_rule(root);
                trace_node_free(root);
            }
        cr_assert_gt(nodes, 200, "only %d nodes: the scene no longer makes deep trees", nodes);
    }
    scene_free(&s);
}

/* ---------------------------------------------------------------- the root is the pixel */

Test(tree, root_value_is_the_rendered_pixel)
{
    scene s;
    tracer tr;
    load_mirrors(&s, &tr, 5, 1.0 / 256);
    for (int attenuate = 0; attenuate < 2; attenuate++) {
        tree_attenuation at;
        if (attenuate)
            tree_attenuate(&tr, &at, 0.5, 0.1, 0.02);
        else
            tr.ctx.observer = NULL;
        render_result res = render_tree(&tr, 1, 2);

        /* The README's pixel: its tree must be deep for the figure to mean anything. */
        trace_node *root = record(&tr, 128.5, 128.5);
        cr_assert_geq(tree_count(root), 15, "pixel (128, 128) has only %d rays", tree_count(root));
        cr_assert_eq(tree_depth(root), 5);
        trace_node_free(root);

        for (int y = 3; y < 256; y += 41)
            for (int x = 5; x < 256; x += 37) {
                root = record(&tr, x + 0.5, y + 0.5);
                stats st = {0};
                rng r = rng_for_sample(7, x, y, 0);
                vec3 sample = recursive_sample(&tr, x + 0.5, y + 0.5, &r, &st);
                assert_vec3_eq(root->value, sample);
                /* The image holds floats: the same double rounded once. */
                vec3 pixel = image_get(&res.mean, x, y);
                cr_assert(pixel.x == (float)root->value.x && pixel.y == (float)root->value.y &&
                              pixel.z == (float)root->value.z,
                          "pixel (%d, %d): image (%.9g, %.9g, %.9g), tree (%.9g, %.9g, %.9g)", x, y, pixel.x,
                          pixel.y, pixel.z, root->value.x, root->value.y, root->value.z);
                trace_node_free(root);
            }
        render_result_free(&res);
    }
    scene_free(&s);
}

/* ---------------------------------------------------------------- the sides */

Test(tree, left_is_reflection_right_is_transmission)
{
    scene s;
    tracer tr;
    parse_scene(GLASS_BEFORE_WALL, &s, &tr, 5, 1.0 / 256);
    tree_attenuation at; /* a miss comes from no distance: never attenuated */
    tree_attenuate(&tr, &at, 2, 1, 1);
    trace_node *root = record(&tr, 16, 16);
    cr_assert(root->hit && root->prim == 0 && root->entering);
    cr_assert_float_eq(root->t, 9, 1e-9);

    const trace_node *left = root->child[0], *right = root->child[1];
    cr_assert_not_null(left);
    cr_assert_not_null(right);
    cr_assert_eq(left->kind, RAY_REFLECT);
    cr_assert_float_eq(left->factor, 0.3, EPS);
    cr_assert_gt(left->r.d.z, 0.999, "the reflection goes back toward the eye");
    cr_assert_not(left->hit);
    assert_vec3_eq(left->value, v3(0, 0, 1));
    cr_assert_eq(left->distance_attenuation, 1);

    cr_assert_eq(right->kind, RAY_TRANSMIT);
    cr_assert_float_eq(right->factor, 0.6, EPS);
    cr_assert_lt(right->r.d.z, -0.999, "the transmission goes on through the sphere");
    cr_assert(right->hit && right->prim == 0 && !right->entering);
    cr_assert_float_eq(right->t, 2, 1e-3); /* less the shadow bias */
    /* ... and out of it to the red wall */
    cr_assert_not_null(right->child[1]);
    cr_assert(right->child[1]->hit && right->child[1]->prim == 1);
    cr_assert_gt(right->child[1]->local.x, 0);
    cr_assert_eq(right->child[1]->local.z, 0);
    trace_node_free(root);
    scene_free(&s);
}

Test(tree, total_internal_reflection_sends_t_along_the_reflection)
{
    /* The eye inside the glass sphere at (0.9, 0, 0) looking down −z meets
     * the surface where the normal is (0.9, 0, −0.436): the angle of
     * incidence is 64°, past the critical 41.8° of ior 1.5. */
    static const char tir[] = "v\nfrom 0.9 0 0\nat 0.9 0 -1\nup 0 1 0\nangle 30\nhither 0.001\n"
                              "resolution 32 32\nb 0 0 0\nf 1 1 1 0 0.3 10 0.6 1.5\ns 0 0 0 1\n";
    scene s;
    tracer tr;
    parse_scene(tir, &s, &tr, 5, 1.0 / 256);
    trace_node *root = record(&tr, 16, 16);
    cr_assert(root->hit && !root->entering && root->tir);
    cr_assert_null(root->child[1], "no transmission at total internal reflection");
    cr_assert_not_null(root->child[0]);
    cr_assert_float_eq(root->child[0]->factor, 0.9, EPS, "Ks + T");
    trace_node_free(root);
    scene_free(&s);
}

/* ---------------------------------------------------------------- the stop rules */

typedef struct {
    int max_depth;
    double min_weight;
    int cut_by_weight, cut_by_depth;
} stop_check;

/* Checks one node against its parent and the children it should have. */
static void check_stops(const scene *s, const trace_node *n, stop_check *sc)
{
    cr_assert_leq(n->depth, sc->max_depth);
    if (n->depth > 1)
        cr_assert_geq(n->weight, sc->min_weight);
    for (int k = 0; k < 2; k++) {
        const trace_node *c = n->child[k];
        if (!c)
            continue;
        cr_assert_eq(c->kind, k == 0 ? RAY_REFLECT : RAY_TRANSMIT);
        cr_assert_eq(c->depth, n->depth + 1);
        cr_assert_float_eq(c->weight, n->weight * c->factor, 1e-15);
        check_stops(s, c, sc);
    }
    if (!n->hit)
        return;
    /* The children it must have: a side is traced when its factor is
     * positive, the ray is not yet at max depth and the weight stays at or
     * above the cut-off. */
    const material *m = &s->materials[s->prims[n->prim].material];
    double factor[2] = {m->ks + (n->tir ? m->t : 0), n->tir ? 0 : m->t};
    for (int k = 0; k < 2; k++) {
        if (!(factor[k] > 0))
            continue;
        if (n->depth >= sc->max_depth) {
            sc->cut_by_depth++;
            cr_assert_null(n->child[k]);
        } else if (n->weight * factor[k] < sc->min_weight) {
            sc->cut_by_weight++;
            cr_assert_null(n->child[k]);
        } else {
            cr_assert_not_null(n->child[k], "depth %d, side %d, weight %g", n->depth, k, n->weight);
        }
    }
}

Test(tree, respects_max_depth_and_min_weight)
{
    const struct { int depth; double weight; } cases[] = {{5, 0.01}, {3, 0.1}, {8, 1.0 / 256}, {4, 0.3}};
    for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
        scene s;
        tracer tr;
        load_mirrors(&s, &tr, cases[i].depth, cases[i].weight);
        stop_check sc = {.max_depth = cases[i].depth, .min_weight = cases[i].weight};
        for (int y = 8; y < 256; y += 20)
            for (int x = 8; x < 256; x += 20) {
                trace_node *root = record(&tr, x + 0.5, y + 0.5);
                check_stops(&s, root, &sc);
                trace_node_free(root);
            }
        cr_assert_gt(sc.cut_by_depth, 0, "case %zu: no tree reached max depth %d", i, cases[i].depth);
        cr_assert_gt(sc.cut_by_weight, 0, "case %zu: no ray was cut by weight %g", i, cases[i].weight);
        scene_free(&s);
    }
}

/* ---------------------------------------------------------------- distance attenuation */

Test(tree, distance_attenuation_follows_the_formula)
{
    /* The eye at the origin looks at a mirror (Kd 0, Ks 0.5) at z = −5; the
     * reflection comes back past the eye to a matte wall at z = +5, 10 away. */
    static const char mirror[] = "v\nfrom 0 0 0\nat 0 0 -1\nup 0 1 0\nangle 30\nhither 0.001\n"
                                 "resolution 32 32\nb 0 0 0\nl 0 3 0\n"
                                 "f 1 1 1 0 0.5 10 0 1\np 4\n-9 -9 -5\n9 -9 -5\n9 9 -5\n-9 9 -5\n"
                                 "f 0.2 0.9 0.4 1 0 0 0 1\np 4\n-9 -9 5\n-9 9 5\n9 9 5\n9 -9 5\n";
    const double a = 1, b = 0.1, c = 0.01;
    scene s;
    tracer tr;
    parse_scene(mirror, &s, &tr, 5, 1.0 / 256);
    trace_node *off = record(&tr, 16, 16);
    tree_attenuation at;
    tree_attenuate(&tr, &at, a, b, c);
    trace_node *on = record(&tr, 16, 16);

    cr_assert_eq(tree_count(on), 2);
    const trace_node *wall = on->child[0];
    cr_assert(wall && wall->hit && wall->prim == 1);
    cr_assert_float_eq(wall->t, 10, 1e-3); /* less the shadow bias */
    double att = 1 / (a + b * wall->t + c * wall->t * wall->t); /* about 1/3 */
    cr_assert_float_eq(wall->distance_attenuation, att, 1e-15);
    cr_assert_eq(on->distance_attenuation, 1, "the eye ray is not attenuated");
    /* What each surface sends is the same; only the wall's share shrinks. */
    assert_vec3_eq(on->local, off->local);
    assert_vec3_eq(wall->local, off->child[0]->local);
    assert_vec3_eq(on->value, v3_add(on->local, v3_scale(wall->value, 0.5 * att)));
    assert_vec3_eq(v3_sub(on->value, on->local), v3_scale(v3_sub(off->value, off->local), att));
    cr_assert_gt(wall->value.y, 0.01, "the wall must be lit for the test to mean something");
    trace_node_free(off);
    trace_node_free(on);
    scene_free(&s);
}

/* ---------------------------------------------------------------- the dumps */

static char *capture(void (*write)(FILE *, const tree_view *), const tree_view *v)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);
    cr_assert_not_null(fp);
    write(fp, v);
    cr_assert_eq(fclose(fp), 0);
    return buf;
}

static int count_lines_with(const char *text, const char *what)
{
    int n = 0;
    for (const char *line = text; line && *line;) {
        const char *end = strchr(line, '\n');
        size_t len = end ? (size_t)(end - line) : strlen(line);
        const char *hit = strstr(line, what);
        if (hit && hit < line + len)
            n++;
        line = end ? end + 1 : NULL;
    }
    return n;
}

static int count_hits(const trace_node *n)
{
    return n ? n->hit + count_hits(n->child[0]) + count_hits(n->child[1]) : 0;
}

/* The preorder number of the first node with a transmission but no
 * reflection, or -1. */
static int lone_transmission(const trace_node *n, int *next)
{
    int id = (*next)++;
    if (n->child[1] && !n->child[0])
        return id;
    for (int k = 0; k < 2; k++)
        if (n->child[k]) {
            int found = lone_transmission(n->child[k], next);
            if (found >= 0)
                return found;
        }
    return -1;
}

Test(tree, dumps_list_every_node)
{
    scene s;
    tracer tr;
    load_mirrors(&s, &tr, 6, 1.0 / 256);
    trace_node *root = record(&tr, 128.5, 128.5);
    int n = tree_count(root);
    tree_view v = {.root = root, .tr = &tr, .x = 128, .y = 128, .px = 128.5, .py = 128.5};

    /* JSON: one "kind" a node, every field, and the root's value read back exactly. */
    char *json = capture(tree_write_json, &v);
    cr_assert_eq(count_lines_with(json, "\"kind\": "), n);
    const char *fields[] = {"\"depth\": ", "\"origin\": [", "\"direction\": [", "\"hit\": ", "\"prim\": ",
                            "\"prim_kind\": ", "\"t\": ", "\"local\": [", "\"factor\": ",
                            "\"distance_attenuation\": ", "\"attenuation\": ", "\"weight\": ", "\"value\": [",
                            "\"tir\": ", "\"entering\": ", "\"reflect\": ", "\"transmit\": "};
    for (size_t i = 0; i < sizeof fields / sizeof *fields; i++)
        cr_assert_geq(count_lines_with(json, fields[i]), n, "%s", fields[i]);
    int hits = count_hits(root);
    cr_assert_eq(count_lines_with(json, "\"hit\": true"), hits);
    cr_assert_eq(count_lines_with(json, "\"prim\": null"), n - hits);
    const char *value = strstr(json, "\"value\": [");
    double rgb[3];
    cr_assert_eq(sscanf(value, "\"value\": [%lf, %lf, %lf]", &rgb[0], &rgb[1], &rgb[2]), 3);
    cr_assert(rgb[0] == root->value.x && rgb[1] == root->value.y && rgb[2] == root->value.z);
    cr_assert_not_null(strstr(json, "\"pixel\": [128, 128]"));

    /* DOT: one labelled node a ray, n − 1 visible edges, the left/right rule. */
    char *dot = capture(tree_write_dot, &v);
    cr_assert_not_null(strstr(dot, "ordering=out"));
    cr_assert_eq(count_lines_with(dot, " [fillcolor="), n);
    /* visible edges carry a label: `n0 -> n1 [color="#...", label="Ks 0.2"]` */
    cr_assert_eq(count_lines_with(dot, "\", label=\""), n - 1);
    int next = 0, lone = lone_transmission(root, &next);
    cr_assert_geq(lone, 0, "the tree should have a node whose reflection was cut");
    char placeholder[64], edge_prefix[64];
    snprintf(placeholder, sizeof placeholder, "n%d -> n%d_0 [style=invis]", lone, lone);
    snprintf(edge_prefix, sizeof edge_prefix, "n%d -> n%d [", lone, lone + 1);
    const char *p = strstr(dot, placeholder), *e = strstr(dot, edge_prefix);
    cr_assert(p && e && p < e, "node %d: the invisible left placeholder must come before the transmission", lone);

    /* Text: one header line a ray, one "to parent" line a child. */
    char *text = capture(tree_write_text, &v);
    cr_assert_eq(count_lines_with(text, ", depth "), n);
    cr_assert_eq(count_lines_with(text, "to parent: "), n - 1);
    cr_assert_eq(count_lines_with(text, "local ("), n);
    cr_assert_eq(count_lines_with(text, " reflect, ") + count_lines_with(text, " transmit, "), n - 1);
    cr_assert_null(strstr(text, "but local + children"), "a correct tree breaks no rule");
    /* A node whose value breaks the rule is pointed out. */
    root->value.x += 0.5;
    char *broken = capture(tree_write_text, &v);
    cr_assert_eq(count_lines_with(broken, "but local + children = ("), 1);
    free(broken);

    free(json);
    free(dot);
    free(text);
    trace_node_free(root);
    scene_free(&s);
}

static bool exists(const char *dir, const char *name)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    return access(path, F_OK) == 0;
}

/* The dumps print the tree on stdout and failures on stderr: keep the log tidy. */
static void quiet(void)
{
    cr_redirect_stdout();
    cr_redirect_stderr();
}

Test(tree, dump_writes_the_files_and_nothing_else, .init = quiet)
{
    scene s;
    tracer tr;
    load_mirrors(&s, &tr, 5, 1.0 / 256);
    tree_cli c = {.out = NULL, .x = 128, .y = 128};
    char dir[] = "/tmp/tree_test.XXXXXX", prefix[256];
    cr_assert_not_null(mkdtemp(dir));
    snprintf(prefix, sizeof prefix, "%s/t", dir);
    c.out = prefix;
    cr_assert_eq(tree_dump_pixel(&tr, &c, true, "tree_test"), 0);
    cr_assert(exists(dir, "t.txt") && exists(dir, "t.dot") && exists(dir, "t.json"));
    /* The SVG only where Graphviz is installed; never a temporary file. */
    int files = 0, svg = exists(dir, "t.svg");
    char cmd[600];
    snprintf(cmd, sizeof cmd, "ls -A '%s' | wc -l", dir);
    FILE *ls = popen(cmd, "r");
    cr_assert(ls && fscanf(ls, "%d", &files) == 1);
    pclose(ls);
    cr_assert_eq(files, 3 + svg, "temporary files left in %s", dir);

    /* An unwritable prefix fails without leaving anything. */
    snprintf(prefix, sizeof prefix, "%s/no/such/dir/t", dir);
    cr_assert_eq(tree_dump_pixel(&tr, &c, true, "tree_test"), 1);
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    cr_assert_eq(system(cmd), 0);
    scene_free(&s);
}

/* ---------------------------------------------------------------- tree sizes */

static void check_histogram(const render_result *res, uint64_t samples)
{
    uint64_t sum = 0, rays_small = 0, rays = 0;
    for (int n = 1; n <= STATS_TREE_BINS; n++) {
        sum += res->st.tree_sizes[n];
        if (n < STATS_TREE_BINS)
            rays_small += (uint64_t)n * res->st.tree_sizes[n];
    }
    for (int d = 0; d <= STATS_MAX_DEPTH; d++)
        rays += res->st.rays_by_depth[d];
    cr_assert_eq(res->st.tree_sizes[0], 0, "every tree has its eye ray");
    cr_assert_eq(sum, samples);
    cr_assert_eq(res->st.c[ST_EYE_RAYS], samples);
    if (res->st.tree_sizes[STATS_TREE_BINS] == 0)
        cr_assert_eq(rays_small, rays, "sizes × counts must add up to every ray");
    else
        cr_assert_lt(rays_small + (uint64_t)STATS_TREE_BINS * res->st.tree_sizes[STATS_TREE_BINS], rays + 1);
}

Test(tree, tree_sizes_count_every_sample_once_for_any_threads)
{
    scene s;
    tracer tr;
    load_mirrors(&s, &tr, 5, 1.0 / 256);
    cr_assert(camera_from_view(&s.view, 64, 64, &tr.cam));
    render_result one = render_tree(&tr, 2, 1), three = render_tree(&tr, 2, 3);
    check_histogram(&one, 64 * 64 * 2);
    cr_assert_eq(memcmp(one.st.tree_sizes, three.st.tree_sizes, sizeof one.st.tree_sizes), 0);
    cr_assert_gt(one.st.tree_sizes[1], 0);
    cr_assert_gt(one.st.tree_sizes[9], 0, "some trees of the glass sphere should be bushy");
    render_result_free(&one);
    render_result_free(&three);

    /* Without the weight cut-off some trees outgrow the last bin. */
    tr.max_depth = 12;
    tr.min_weight = 0;
    render_result big = render_tree(&tr, 1, 2);
    check_histogram(&big, 64 * 64);
    cr_assert_gt(big.st.tree_sizes[STATS_TREE_BINS], 0);
    render_result_free(&big);
    scene_free(&s);
}

Test(tree, stats_table_shows_depths_and_sizes)
{
    stats st = {0};
    st.rays_by_depth[1] = 100, st.rays_by_depth[2] = 150, st.rays_by_depth[3] = 300;
    st.tree_sizes[1] = 60, st.tree_sizes[5] = 35, st.tree_sizes[STATS_TREE_BINS] = 5;
    char *buf = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);
    cr_assert_not_null(fp);
    tree_print_stats(fp, &st);
    fclose(fp);
    cr_assert_not_null(strstr(buf, "    3          300       3.0000    2.000x"), "%s", buf);
    cr_assert_not_null(strstr(buf, "100 samples"), "%s", buf);
    cr_assert_not_null(strstr(buf, "    5           35   35.00%"), "%s", buf);
    cr_assert_not_null(strstr(buf, "  64+            5    5.00%"), "%s", buf);
    cr_assert_null(strstr(buf, "\n    2            0"), "empty bins are left out");
    free(buf);
}

/* ---------------------------------------------------------------- options */

static int apply(const char *tree, const char *attenuation, tracer *tr, tree_cli *c)
{
    cli_option table[4];
    tree_add_options(table, 0, c);
    c->tree = tree;
    c->attenuate = attenuation;
    *tr = (tracer){0};
    return tree_apply_options(c, tr, 256, 200, "tree_test");
}

Test(tree, options_take_a_pixel_and_three_coefficients, .init = cr_redirect_stderr)
{
    tracer tr;
    tree_cli c;
    cr_assert_eq(apply("128,100", NULL, &tr, &c), 0);
    cr_assert(c.x == 128 && c.y == 100 && !tree_attenuation_of(&tr));
    cr_assert_eq(apply("0,0", NULL, &tr, &c), 0);
    cr_assert_eq(apply("255,199", NULL, &tr, &c), 0);
    const char *bad_pixels[] = {"256,0", "0,200", "-1,3", "3", "3,", ",3", "3,4,5", "3.5,2", "a,b", "3;4", ""};
    for (size_t i = 0; i < sizeof bad_pixels / sizeof *bad_pixels; i++)
        cr_assert_eq(apply(bad_pixels[i], NULL, &tr, &c), 2, "--tree '%s'", bad_pixels[i]);

    cr_assert_eq(apply(NULL, "1,0.5,0.25", &tr, &c), 0);
    const tree_attenuation *at = tree_attenuation_of(&tr);
    cr_assert(at && at->a == 1 && at->b == 0.5 && at->c == 0.25);
    cr_assert_eq(apply(NULL, "0.001,0,0", &tr, &c), 0);
    const char *bad_abc[] = {"0,1,0", "-1,0,0", "1,-0.1,0", "1,0,-2", "1,2", "1,2,3,4", "nan,0,0", "inf,0,0",
                             "1,,2", "x"};
    for (size_t i = 0; i < sizeof bad_abc / sizeof *bad_abc; i++) {
        cr_assert_eq(apply(NULL, bad_abc[i], &tr, &c), 2, "--distance-attenuation '%s'", bad_abc[i]);
        cr_assert_null(tree_attenuation_of(&tr));
    }
}
