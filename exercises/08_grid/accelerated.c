/* Stage 08 · The accelerated renderer
 *
 * Teaches:   an acceleration structure changes how fast, never what: the
 *            same scene_query answered by a structure instead of the linear
 *            search gives the same image and the same ray counts
 * Slides:    "Ray Tracing Acceleration"
 * Builds on: 06_ray_tree (tree_main: stage 06's program, --tree),
 *            07_surfaces (surfaces_items_make), common/accel.h
 * New:       accelerated_main()
 */
#include "accelerated.h"

#include <assert.h>
#include <stdio.h>

#include "06_ray_tree/tree_main.h"
#include "07_surfaces/surfaces.h"

typedef struct {
    const accel_offer *offer;
    const accel_method *methods[ACCEL_OFFER_MAX_METHODS];
    implicit_cli ic;
    accel_cli ac;
    surfaces sf;
    surfaces_items it;
    bool built;
    accel a;
} accelerated;

static int options(void *ctx, cli_option *table, int n)
{
    accelerated *ac = ctx;
    n = implicit_add_options(table, n, &ac->ic);
    n = accel_add_options(table, n, &ac->ac);
    assert(n + ac->offer->noptions <= TREE_MAIN_MAX_OPTIONS);
    for (int i = 0; i < ac->offer->noptions; i++)
        table[n++] = ac->offer->options[i];
    return n;
}

static int apply(void *ctx, scene *s, const char *program)
{
    accelerated *ac = ctx;
    ac->sf = (surfaces){.s = s};
    return implicit_apply_options(&ac->sf.implicit, &ac->ic, program);
}

/* One line about the structure, for people watching the terminal. */
static void report(const char *program, const accel *a, int items)
{
    fprintf(stderr, "%s: %s over %d items%s%s, built in %.3f s\n", program, a->method.name, items,
            a->info.shape[0] ? ": " : "", a->info.shape, a->info.build_s);
}

int accelerated_build(const accel_cli *c, const accel_method *const *methods, int nmethods,
                      const accel_items *items, const char *program, bool quiet, accel *out)
{
    const accel_method *method;
    int bad = accel_apply_options(c, methods, nmethods, items->n, program, &method);
    if (bad == 0)
        bad = accel_build(method, items, out);
    if (bad == 0 && !quiet)
        report(program, out, items->n);
    return bad;
}

/* The structure over the scene's items answers every ray's question. */
static int prepare(void *ctx, scene *s, tracer *tr, const cli_common *opt, const char *program)
{
    accelerated *ac = ctx;
    if (surfaces_items_make(&ac->sf, &ac->it) != 0) {
        fprintf(stderr, "%s: out of memory (or a primitive without finite bounds) making the items\n", s->path);
        return 1;
    }
    int bad = accelerated_build(&ac->ac, ac->methods, ac->offer->nmethods, &ac->it.items, program, opt->quiet,
                                &ac->a);
    if (bad != 0) {
        surfaces_items_free(&ac->it);
        return bad;
    }
    ac->built = true;
    tr->ctx.query = accel_query(&ac->a);
    return 0;
}

static int figures(void *ctx, const render_result *result, char *buf, size_t n)
{
    accelerated *ac = ctx;
    return accel_info_json(&ac->a, result->time_s, &result->st, buf, n);
}

static void cleanup(void *ctx)
{
    accelerated *ac = ctx;
    if (ac->built) {
        accel_free(&ac->a);
        surfaces_items_free(&ac->it);
    }
}

int accelerated_main(int argc, char **argv, const cli_program *program, const accel_offer *offer)
{
    accelerated ac = {.offer = offer};
    for (int i = 0; i < offer->nmethods; i++)
        ac.methods[i] = &offer->methods[i];
    const tree_stage stage = {.kinds = PRIM_ALL_KINDS, .options = options, .apply = apply, .prepare = prepare,
                              .figures = figures, .cleanup = cleanup, .ctx = &ac};
    return tree_main(argc, argv, program, &stage);
}
