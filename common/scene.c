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
    free(s->planes);
    free(s->balls);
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

int scene_add_halfspace(scene *s, halfspace h)
{
    if (!grow((void **)&s->planes, &s->cap_planes, s->nplanes, sizeof h))
        return -1;
    s->planes[s->nplanes] = h;
    return s->nplanes++;
}

int scene_add_ball(scene *s, blob_ball b)
{
    if (!grow((void **)&s->balls, &s->cap_balls, s->nballs, sizeof b))
        return -1;
    s->balls[s->nballs] = b;
    return s->nballs++;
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

/* The earliest line wins, not the first primitive: a csg node comes after
 * its operands but stands before them in the file. */
int scene_check_kinds(const scene *s, unsigned allowed, char *err, size_t errlen)
{
    const primitive *first = NULL;
    for (int i = 0; i < s->nprims; i++) {
        const primitive *p = &s->prims[i];
        if (!(allowed & PRIM_BIT(p->kind)) && (!first || p->line < first->line))
            first = p;
    }
    if (!first)
        return 0;
    if (err && errlen)
        snprintf(err, errlen, "%s:%d: %s is introduced in stage %s", s->path, first->line,
                 prim_kind_name(first->kind), prim_kind_stage(first->kind));
    return first->line > 0 ? first->line : 1;
}

static const char *const feature_names[FEATURE_COUNT] = {
    [FEATURE_EMIT] = "emit",         [FEATURE_GLOSS] = "gloss", [FEATURE_TRANSLUCENCY] = "translucency",
    [FEATURE_APERTURE] = "aperture", [FEATURE_FOCUS] = "focus", [FEATURE_MOVE] = "move"};
static const char *const feature_stages[FEATURE_COUNT] = {
    [FEATURE_EMIT] = "11_distributed",     [FEATURE_GLOSS] = "11_distributed",
    [FEATURE_TRANSLUCENCY] = "11_distributed", [FEATURE_APERTURE] = "11_distributed",
    [FEATURE_FOCUS] = "11_distributed",    [FEATURE_MOVE] = "11_distributed"};

const char *scene_feature_name(scene_feature f)
{
    assert(f >= 0 && f < FEATURE_COUNT);
    return feature_names[f];
}

const char *scene_feature_stage(scene_feature f)
{
    assert(f >= 0 && f < FEATURE_COUNT);
    return feature_stages[f];
}

int scene_check_features(const scene *s, unsigned allowed, char *err, size_t errlen)
{
    int first = -1;
    for (int f = 0; f < FEATURE_COUNT; f++) {
        int line = s->feature_line[f];
        if (line && !(allowed & FEATURE_BIT(f)) && (first < 0 || line < s->feature_line[first]))
            first = f;
    }
    if (first < 0)
        return 0;
    if (err && errlen)
        snprintf(err, errlen, "%s:%d: %s is introduced in stage %s", s->path, s->feature_line[first],
                 scene_feature_name((scene_feature)first), scene_feature_stage((scene_feature)first));
    return s->feature_line[first];
}

/* ---------------------------------------------------------------- the vertices of a polyhedron */

/* Relative tolerances of the polyhedron's vertex search.  Two planes whose
 * normals have a sine below PARALLEL_SINE make no edge (they meet 1e9 sizes
 * away, if at all); a plane whose normal is within PARALLEL_COS of
 * perpendicular to an edge's line does not cut it (it would, 1e12 sizes
 * away); a point is inside a half-space when n·p <= d holds to 1e-9 of the
 * magnitudes involved (rounding leaves some 1e-16 of them). */
#define PARALLEL_SINE 1e-9
#define PARALLEL_COS 1e-12
#define INSIDE_TOL 1e-9

/* Clips the line p0 + t u (unit u) to the half-spaces h[0..n-1] other than
 * h[i] and h[j], whose planes hold it.  False when nothing is left; else the
 * interval is [*t_lo, *t_hi], an end infinite when nothing bounds it. */
static bool clip_line(const halfspace *h, int n, int i, int j, vec3 p0, vec3 u, double *t_lo, double *t_hi)
{
    double lo = -INFINITY, hi = INFINITY, p0_len = v3_length(p0);
    for (int k = 0; k < n; k++) {
        if (k == i || k == j)
            continue;
        double a = v3_dot(h[k].n, u), b = h[k].d - v3_dot(h[k].n, p0);
        double n2 = v3_length2(h[k].n);
        if (a * a <= PARALLEL_COS * PARALLEL_COS * n2) {
            /* Parallel to the line: all of it is inside, or none of it. */
            if (b < -INSIDE_TOL * (fabs(h[k].d) + sqrt(n2) * p0_len))
                return false;
            continue;
        }
        double t = b / a; /* where the line crosses the plane */
        if (a > 0)
            hi = t < hi ? t : hi;
        else
            lo = t > lo ? t : lo;
        if (lo > hi)
            return false;
    }
    *t_lo = lo;
    *t_hi = hi;
    return true;
}

/* The vertices of a convex polyhedron (scene.h): the reader needs them to
 * refuse a polyhedron that is no solid, so they are found here.
 *
 * Rather than solve every triple of planes for a point and test that against
 * every half-space (O(n⁴)), this clips the line where each pair of planes
 * meets to the other half-spaces (O(n³)): what is left is an edge of the
 * polyhedron, a vertex or nothing, and every vertex ends an edge.  When the
 * normals span R³, a non-empty polyhedron is unbounded exactly when one of
 * its edges has no end (the ray along which the simplex method finds an
 * unbounded linear programme); when they span a plane, every edge line runs
 * to infinity; when they span a line, there are no edges. */
bool scene_halfspace_box(const halfspace *h, int n, vec3 *lo, vec3 *hi)
{
    bool any_edge_line = false;
    for (int i = 0; i < n; i++)
        for (int j = i + 1; j < n; j++) {
            vec3 u = v3_cross(h[i].n, h[j].n);
            double u2 = v3_length2(u);
            if (!(u2 > PARALLEL_SINE * PARALLEL_SINE * v3_length2(h[i].n) * v3_length2(h[j].n)))
                continue;
            any_edge_line = true;
            /* The point on both planes nearest the origin:
             * (d_i (n_j × u) + d_j (u × n_i)) / |u|², u = n_i × n_j. */
            vec3 p0 = v3_add(v3_scale(v3_cross(h[j].n, u), h[i].d), v3_scale(v3_cross(u, h[i].n), h[j].d));
            p0 = v3_scale(p0, 1 / u2);
            u = v3_scale(u, 1 / sqrt(u2));
            double t_lo, t_hi;
            if (!clip_line(h, n, i, j, p0, u, &t_lo, &t_hi))
                continue;
            if (isinf(t_lo) || isinf(t_hi))
                return false;
            scene_box_add_ball(lo, hi, v3_add(p0, v3_scale(u, t_lo)), 0);
            scene_box_add_ball(lo, hi, v3_add(p0, v3_scale(u, t_hi)), 0);
        }
    return any_edge_line;
}

/* ---------------------------------------------------------------- bounds: each kind's lesson */

static scene_bounds_fn kind_bounds[PRIM_KIND_COUNT];

void scene_set_kind_bounds(prim_kind k, scene_bounds_fn fn)
{
    assert(k >= 0 && k < PRIM_KIND_COUNT);
    kind_bounds[k] = fn;
}

void scene_prim_bounds(const scene *s, int index, vec3 *lo, vec3 *hi)
{
    const primitive *p = &s->prims[index];
    assert(kind_bounds[p->kind] && "no lesson linked into this program bounds this kind");
    *lo = v3(INFINITY, INFINITY, INFINITY);
    *hi = v3(-INFINITY, -INFINITY, -INFINITY);
    kind_bounds[p->kind](s, index, lo, hi);
}

void scene_bounds(const scene *s, vec3 *lo, vec3 *hi)
{
    *lo = v3(INFINITY, INFINITY, INFINITY);
    *hi = v3(-INFINITY, -INFINITY, -INFINITY);
    for (int i = 0; i < s->nprims; i++) {
        const primitive *p = &s->prims[i];
        if (p->kind == PRIM_CSG)
            continue; /* its operands are primitives of the scene too (in_csg) */
        assert(kind_bounds[p->kind] && "no lesson linked into this program bounds this kind");
        kind_bounds[p->kind](s, i, lo, hi);
    }
}
