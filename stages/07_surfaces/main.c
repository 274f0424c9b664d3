/* 07_surfaces · quadrics, polyhedra, CSG, tori, blobs, Bézier patches, glTF meshes
 *
 * Complexity: ★★★☆
 * Shows:      every surface intersected as it is (analytically, or
 *             numerically where it must be), rendered by stage 05's recursive
 *             tracer, with stage 06's ray trees (--tree X,Y)
 */
#include "06_ray_tree/tree_main.h"
#include "07_surfaces/surfaces.h"

typedef struct {
    implicit_cli ic;
    surfaces sf;
} surfaces_stage;

static int options(void *ctx, cli_option *table, int n)
{
    return implicit_add_options(table, n, &((surfaces_stage *)ctx)->ic);
}

static int apply(void *ctx, scene *s, const char *program)
{
    surfaces_stage *st = ctx;
    st->sf = (surfaces){.s = s};
    return implicit_apply_options(&st->sf.implicit, &st->ic, program);
}

/* every ray asks the surfaces, all of them by their own tests */
static int prepare(void *ctx, scene *s, tracer *tr, const cli_common *opt, const char *program)
{
    (void)s, (void)opt, (void)program;
    tr->ctx.query = surfaces_query(&((surfaces_stage *)ctx)->sf);
    return 0;
}

int main(int argc, char **argv)
{
    const cli_program program = {"07_surfaces", "more surfaces: quadrics, polyhedra, CSG, tori, blobs, Bezier patches",
                                 RT_SCENE_DIR "/07_surfaces.nff", 0};
    surfaces_stage st;
    const tree_stage stage = {.kinds = PRIM_ALL_KINDS, .options = options, .apply = apply, .prepare = prepare,
                              .ctx = &st};
    return tree_main(argc, argv, &program, &stage);
}
