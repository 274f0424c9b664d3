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
    default:
        CHECK(!"unknown kind");
    }
}

static void check_accepted(const scene *s)
{
    CHECK(s->has_view);
    check_view(&s->view);
    for (int i = 0; i < s->nmaterials; i++)
        CHECK(s->materials[i].ior > 0 && s->materials[i].kd >= 0 && s->materials[i].t >= 0);
    for (int i = 0; i < s->nlights; i++)
        CHECK(v3_is_finite(scene_light_color(s, i)));
    for (int i = 0; i < s->nprims; i++)
        check_prim(s, &s->prims[i]);
    vec3 lo, hi;
    scene_bounds(s, &lo, &hi);
    CHECK(s->nprims == 0 || (v3_is_finite(lo) && v3_is_finite(hi)));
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
