/* scene.c · the scene data model: growable arrays of what a scene file says
 *
 * Every array grows by doubling, so appending n items costs O(n) in total and
 * a reader never needs to know a count in advance (a file's counts are not to
 * be trusted).  A failed allocation leaves the scene as it was: the caller
 * reports "out of memory" and frees it.  Indices are `int`, so an array
 * stops growing before its length would overflow one.
 */
#include "scene.h"

#include <assert.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Makes room for one more element in an array of *cap elements of elem_size
 * bytes holding n; returns false (changing nothing) when memory runs out. */
static bool grow(void **items, int *cap, int n, size_t elem_size)
{
    if (n < *cap)
        return true;
    if (*cap > INT_MAX / 2)
        return false;
    int new_cap = *cap ? 2 * *cap : 16;
    if ((size_t)new_cap > SIZE_MAX / elem_size)
        return false;
    void *p = realloc(*items, (size_t)new_cap * elem_size);
    if (!p)
        return false;
    *items = p;
    *cap = new_cap;
    return true;
}

void scene_init(scene *s)
{
    memset(s, 0, sizeof *s);
    s->background = v3(0, 0, 0);
    s->ambient = 0.1;
}

void scene_free(scene *s)
{
    free(s->lights);
    free(s->materials);
    free(s->prims);
    free(s->verts);
    free(s->normals);
    /* Back to an empty scene, so a second scene_free is harmless. */
    scene_init(s);
}

int scene_add_material(scene *s, material m)
{
    if (!grow((void **)&s->materials, &s->cap_materials, s->nmaterials, sizeof m))
        return -1;
    s->materials[s->nmaterials] = m;
    return s->nmaterials++;
}

int scene_add_light(scene *s, light l)
{
    if (!grow((void **)&s->lights, &s->cap_lights, s->nlights, sizeof l))
        return -1;
    s->lights[s->nlights] = l;
    return s->nlights++;
}

int scene_add_prim(scene *s, primitive p)
{
    if (!grow((void **)&s->prims, &s->cap_prims, s->nprims, sizeof p))
        return -1;
    s->prims[s->nprims] = p;
    return s->nprims++;
}

int scene_add_vertex(scene *s, vec3 p, vec3 n)
{
    /* verts and normals share cap_verts: grow both before counting either,
     * so a failure halfway leaves them consistent (one is merely larger). */
    if (s->nverts == s->cap_verts) {
        int cap = s->cap_verts;
        if (!grow((void **)&s->verts, &cap, s->nverts, sizeof p))
            return -1;
        cap = s->cap_verts;
        if (!grow((void **)&s->normals, &cap, s->nverts, sizeof n))
            return -1;
        s->cap_verts = cap;
    }
    s->verts[s->nverts] = p;
    s->normals[s->nverts] = n;
    return s->nverts++;
}

vec3 scene_light_color(const scene *s, int i)
{
    assert(i >= 0 && i < s->nlights);
    if (s->lights[i].has_color)
        return s->lights[i].color;
    /* NFF (Haines, "SPD" README): with L lights each gets sqrt(L) / (2L), so
     * the total grows like sqrt(L) and adding lights does not wash out the
     * image. */
    double L = s->nlights;
    double k = sqrt(L) / (2.0 * L);
    return v3(k, k, k);
}

static const char *const kind_names[PRIM_KIND_COUNT] = {
    [PRIM_SPHERE] = "sphere", [PRIM_CONE] = "cone", [PRIM_POLYGON] = "polygon", [PRIM_PATCH] = "patch",
    [PRIM_QUADRIC] = "quadric", [PRIM_POLYHEDRON] = "polyhedron", [PRIM_TORUS] = "torus", [PRIM_BLOB] = "blob",
    [PRIM_BEZIER] = "bezier patch", [PRIM_CSG] = "csg", [PRIM_MESH] = "gltf mesh"};
static const char *const kind_stages[PRIM_KIND_COUNT] = {
    [PRIM_SPHERE] = "01_ray_casting", [PRIM_CONE] = "02_intersections", [PRIM_POLYGON] = "02_intersections",
    [PRIM_PATCH] = "02_intersections", [PRIM_QUADRIC] = "07_surfaces", [PRIM_POLYHEDRON] = "07_surfaces",
    [PRIM_TORUS] = "07_surfaces", [PRIM_BLOB] = "07_surfaces", [PRIM_BEZIER] = "07_surfaces",
    [PRIM_CSG] = "07_surfaces", [PRIM_MESH] = "07_surfaces"};

const char *prim_kind_name(prim_kind k)
{
    assert(k >= 0 && k < PRIM_KIND_COUNT);
    return kind_names[k];
}

const char *prim_kind_stage(prim_kind k)
{
    assert(k >= 0 && k < PRIM_KIND_COUNT);
    return kind_stages[k];
}

int scene_check_kinds(const scene *s, unsigned allowed, char *err, size_t errlen)
{
    for (int i = 0; i < s->nprims; i++) {
        const primitive *p = &s->prims[i];
        if (allowed & PRIM_BIT(p->kind))
            continue;
        if (err && errlen)
            snprintf(err, errlen, "%s:%d: %s is introduced in stage %s", s->path, p->line,
                     prim_kind_name(p->kind), prim_kind_stage(p->kind));
        return 1;
    }
    return 0;
}

/* Widens [*lo, *hi] to hold the ball of radius r around c. */
static void add_ball(vec3 *lo, vec3 *hi, vec3 c, double r)
{
    vec3 e = v3(r, r, r);
    *lo = v3_min(*lo, v3_sub(c, e));
    *hi = v3_max(*hi, v3_add(c, e));
}

void scene_bounds(const scene *s, vec3 *lo, vec3 *hi)
{
    *lo = v3(INFINITY, INFINITY, INFINITY);
    *hi = v3(-INFINITY, -INFINITY, -INFINITY);
    for (int i = 0; i < s->nprims; i++) {
        const primitive *p = &s->prims[i];
        switch (p->kind) {
        case PRIM_SPHERE:
            add_ball(lo, hi, p->u.sphere.center, p->u.sphere.radius);
            break;
        case PRIM_CONE:
            /* Each end disc lies inside the ball of its radius around its
             * centre, and the cone is the convex hull of its two discs. */
            add_ball(lo, hi, p->u.cone.base, p->u.cone.base_r);
            add_ball(lo, hi, p->u.cone.apex, p->u.cone.apex_r);
            break;
        case PRIM_POLYGON:
        case PRIM_PATCH:
            for (int k = 0; k < p->u.poly.count; k++)
                add_ball(lo, hi, s->verts[p->u.poly.first + k], 0);
            break;
        default:
            assert(!"unknown primitive kind");
        }
    }
}
