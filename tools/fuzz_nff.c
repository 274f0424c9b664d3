/* fuzz_nff.c · libFuzzer target for the NFF reader
 *
 * Run it with `make fuzz FUZZ_SECONDS=N` (clang, AddressSanitizer and
 * UndefinedBehaviorSanitizer); the seeds are the .nff files in scenes/ and
 * tests/nff/.
 * Besides crashes, leaks and undefined behaviour, it checks what the reader
 * promises (nff.h): a refusal leaves one "name:line: ..." message and an
 * empty scene; an accepted scene is one a lesson can use without meeting a
 * NaN, an out-of-range index or a degenerate view.
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "nff.h"

/* abort() rather than assert(): the check must hold in any build. */
#define CHECK(cond) ((cond) ? (void)0 : abort())

static void check_refused(const scene *s, const char *err)
{
    CHECK(strncmp(err, "fuzz.nff:", 9) == 0 && strlen(err) > 11);
    CHECK(s->nprims == 0 && s->prims == NULL && s->verts == NULL && s->lights == NULL);
}

static void check_view(const view *v)
{
    CHECK(v3_is_finite(v->from) && v3_is_finite(v->at) && v3_is_finite(v->up));
    CHECK(v3_length(v3_sub(v->at, v->from)) > 0 && v3_length(v->up) > 0);
    CHECK(v->angle_deg > 0 && v->angle_deg < 180 && v->hither >= 0);
    CHECK(v->xres >= 1 && v->xres <= SCENE_MAX_RES && v->yres >= 1 && v->yres <= SCENE_MAX_RES);
}

static void check_prim(const scene *s, const primitive *p)
{
    CHECK(p->material >= 0 && p->material < s->nmaterials && p->line >= 1);
    switch (p->kind) {
    case PRIM_SPHERE:
        CHECK(v3_is_finite(p->u.sphere.center) && p->u.sphere.radius > 0);
        break;
    case PRIM_CONE:
        CHECK(p->u.cone.base_r >= 0 && p->u.cone.apex_r >= 0);
        CHECK(p->u.cone.base_r + p->u.cone.apex_r > 0);
        CHECK(v3_length(v3_sub(p->u.cone.apex, p->u.cone.base)) > 0);
        break;
    case PRIM_POLYGON:
    case PRIM_PATCH:
        CHECK(p->u.poly.count >= 3 && p->u.poly.first >= 0);
        CHECK(p->u.poly.first + p->u.poly.count <= s->nverts);
        for (int k = p->u.poly.first; k < p->u.poly.first + p->u.poly.count; k++) {
            CHECK(v3_is_finite(s->verts[k]));
            if (p->kind == PRIM_PATCH)
                CHECK(fabs(v3_length(s->normals[k]) - 1) < 1e-9);
        }
        break;
    case PRIM_QUADRIC: {
        bool surface = false;
        for (int k = 0; k < 10; k++) {
            CHECK(isfinite(p->u.quadric.coef[k]));
            surface = surface || (k < 9 && p->u.quadric.coef[k] != 0);
        }
        CHECK(surface);
        CHECK(p->u.quadric.lo.x < p->u.quadric.hi.x && p->u.quadric.lo.y < p->u.quadric.hi.y &&
              p->u.quadric.lo.z < p->u.quadric.hi.z);
        break;
    }
    case PRIM_POLYHEDRON:
        CHECK(p->u.polyhedron.count >= 4 && p->u.polyhedron.first >= 0);
        CHECK(p->u.polyhedron.first + p->u.polyhedron.count <= s->nplanes);
        for (int k = p->u.polyhedron.first; k < p->u.polyhedron.first + p->u.polyhedron.count; k++)
            CHECK(fabs(v3_length(s->planes[k].n) - 1) < 1e-9 && fabs(s->planes[k].d) <= 1e30);
        {
            /* a solid: some vertex, none at infinity */
            vec3 lo = v3(INFINITY, INFINITY, INFINITY), hi = v3(-INFINITY, -INFINITY, -INFINITY);
            CHECK(scene_halfspace_box(s->planes + p->u.polyhedron.first, p->u.polyhedron.count, &lo, &hi));
            CHECK(lo.x <= hi.x && v3_is_finite(lo) && v3_is_finite(hi));
        }
        break;
    case PRIM_TORUS:
        CHECK(v3_is_finite(p->u.torus.center) && fabs(v3_length(p->u.torus.axis) - 1) < 1e-9);
        CHECK(p->u.torus.R > 0 && p->u.torus.r > 0 && isfinite(p->u.torus.R) && isfinite(p->u.torus.r));
        break;
    case PRIM_BLOB:
        CHECK(p->u.blob.count >= 1 && p->u.blob.first >= 0 && p->u.blob.first + p->u.blob.count <= s->nballs);
        CHECK(p->u.blob.threshold > 0 && isfinite(p->u.blob.threshold));
        for (int k = p->u.blob.first; k < p->u.blob.first + p->u.blob.count; k++)
            CHECK(v3_is_finite(s->balls[k].center) && s->balls[k].radius > 0 && s->balls[k].strength != 0 &&
                  isfinite(s->balls[k].strength));
        break;
    case PRIM_BEZIER:
        CHECK(p->u.bezier.first >= 0 && p->u.bezier.first + 16 <= s->nverts);
        for (int k = p->u.bezier.first; k < p->u.bezier.first + 16; k++)
            CHECK(v3_is_finite(s->verts[k]));
        break;
    case PRIM_CSG: {
        int self = (int)(p - s->prims);
        CHECK(p->u.csg.op == CSG_UNION || p->u.csg.op == CSG_INTERSECTION || p->u.csg.op == CSG_DIFFERENCE);
        CHECK(p->u.csg.left >= 0 && p->u.csg.left < p->u.csg.right && p->u.csg.right < self);
        CHECK(s->prims[p->u.csg.left].in_csg && s->prims[p->u.csg.right].in_csg);
        CHECK(PRIM_SOLID_KINDS & PRIM_BIT(s->prims[p->u.csg.left].kind));
        CHECK(PRIM_SOLID_KINDS & PRIM_BIT(s->prims[p->u.csg.right].kind));
        break;
    }
    case PRIM_MESH:
        CHECK(p->u.poly.count == 3 && p->u.poly.first >= 0 && p->u.poly.first + 3 <= s->nverts);
        for (int k = p->u.poly.first; k < p->u.poly.first + 3; k++)
            CHECK(v3_is_finite(s->verts[k]));
        break;
    default:
        CHECK(!"unknown kind");
    }
}

/* Every in_csg primitive is the operand of exactly one csg node. */
static void check_csg_operands(const scene *s)
{
    int *uses = calloc((size_t)s->nprims + 1, sizeof *uses);
    CHECK(uses != NULL);
    for (int i = 0; i < s->nprims; i++)
        if (s->prims[i].kind == PRIM_CSG) {
            uses[s->prims[i].u.csg.left]++;
            uses[s->prims[i].u.csg.right]++;
        }
    for (int i = 0; i < s->nprims; i++)
        CHECK(uses[i] == (s->prims[i].in_csg ? 1 : 0));
    free(uses);
}

static void check_stage11(const scene *s)
{
    CHECK(s->view.aperture >= 0 && isfinite(s->view.aperture));
    CHECK(s->view.focus >= 0 && isfinite(s->view.focus));
    for (int i = 0; i < s->nmaterials; i++) {
        const material *m = &s->materials[i];
        CHECK(v3_is_finite(m->emit) && m->emit.x >= 0 && m->emit.y >= 0 && m->emit.z >= 0);
        CHECK(m->gloss >= 0 && isfinite(m->gloss) && m->translucency >= 0 && isfinite(m->translucency));
    }
    unsigned emitters = PRIM_BIT(PRIM_SPHERE) | PRIM_BIT(PRIM_POLYGON) | PRIM_BIT(PRIM_PATCH) | PRIM_BIT(PRIM_MESH);
    for (int i = 0; i < s->nprims; i++) {
        const primitive *p = &s->prims[i];
        const material *m = &s->materials[p->material];
        bool emits = material_emits(m);
        CHECK(!emits || ((emitters & PRIM_BIT(p->kind)) && !p->in_csg));
        CHECK(v3_is_finite(p->motion));
        CHECK(!p->in_csg || (p->motion.x == 0 && p->motion.y == 0 && p->motion.z == 0));
        bool moves = p->motion.x != 0 || p->motion.y != 0 || p->motion.z != 0;
        CHECK(!moves || (s->feature_line[FEATURE_MOVE] > 0 && s->feature_line[FEATURE_MOVE] <= p->line));
        CHECK(!emits || (s->feature_line[FEATURE_EMIT] > 0 && s->feature_line[FEATURE_EMIT] <= p->line));
    }
    for (int f = 0; f < FEATURE_COUNT; f++)
        CHECK(s->feature_line[f] >= 0);
    CHECK((s->view.aperture == 0 || s->feature_line[FEATURE_APERTURE] > 0));
    CHECK((s->view.focus == 0 || s->feature_line[FEATURE_FOCUS] > 0));
    char err[256];
    int line = scene_check_features(s, 0, err, sizeof err);
    int any = 0;
    for (int f = 0; f < FEATURE_COUNT; f++)
        any |= s->feature_line[f] != 0;
    CHECK((line != 0) == (any != 0));
    CHECK(scene_check_features(s, FEATURES_11, err, sizeof err) == 0);
}

static void check_accepted(const scene *s)
{
    CHECK(s->has_view);
    check_view(&s->view);
    check_stage11(s);
    for (int i = 0; i < s->nmaterials; i++)
        CHECK(s->materials[i].ior > 0 && s->materials[i].kd >= 0 && s->materials[i].t >= 0);
    for (int i = 0; i < s->nlights; i++)
        CHECK(v3_is_finite(scene_light_color(s, i)));
    for (int i = 0; i < s->nprims; i++)
        check_prim(s, &s->prims[i]);
    check_csg_operands(s);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    scene s;
    char err[256];
    if (nff_parse((const char *)data, size, "fuzz.nff", &s, err, sizeof err) == 0)
        check_accepted(&s);
    else
        check_refused(&s, err);
    scene_free(&s);
    return 0;
}
