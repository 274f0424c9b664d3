/* scene_gltf.c · turning gltf.h's flat arrays into the scene model
 *
 * Plumbing: the shim (gltf.cc) has already refused everything unsafe; this
 * only copies triangles, picks a view and lights, and keeps the scene model
 * the one thing the lessons see.
 */
#include "scene_gltf.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "gltf.h"

static const double PI = 3.14159265358979323846;

static vec3 at3(const double *a, int i) { return v3(a[3 * i], a[3 * i + 1], a[3 * i + 2]); }

/* The material of triangle i: `material`, or one per base colour (the
 * previous triangle's when the colour repeats, as it does along a mesh). */
static int material_for(scene *s, const gltf_scene *g, int i, int fixed, int *last, vec3 *last_color)
{
    if (fixed >= 0)
        return fixed;
    vec3 c = at3(g->base_color, i);
    if (*last >= 0 && c.x == last_color->x && c.y == last_color->y && c.z == last_color->z)
        return *last;
    *last = scene_add_material(s, (material){.color = c, .kd = 0.8, .ks = 0.2, .shine = 32, .t = 0, .ior = 1});
    *last_color = c;
    return *last;
}

static int add_triangles(scene *s, const gltf_scene *g, int material, int line, char *err, size_t errlen,
                         const char *path)
{
    int last = -1;
    vec3 last_color = v3(0, 0, 0);
    for (int i = 0; i < g->ntriangles; i++) {
        int m = material_for(s, g, i, material, &last, &last_color);
        primitive p = {.kind = PRIM_MESH, .material = m, .line = line};
        p.u.poly.first = s->nverts;
        p.u.poly.count = 3;
        int ok = m >= 0;
        for (int k = 0; k < 3 && ok; k++)
            ok = scene_add_vertex(s, at3(g->positions, 3 * i + k), at3(g->normals, 3 * i + k)) >= 0;
        if (!ok || scene_add_prim(s, p) < 0) {
            snprintf(err, errlen, "%s: out of memory for %d triangles", path, g->ntriangles);
            return 1;
        }
    }
    return 0;
}

int scene_add_gltf(scene *s, const char *path, int material, int line, char *err, size_t errlen)
{
    gltf_scene g;
    if (gltf_load(path, &g, err, errlen) != 0)
        return 1;
    int status = add_triangles(s, &g, material, line, err, errlen, path);
    gltf_free(&g);
    return status;
}

/* The file's camera, or one looking at the model's box. */
static void choose_view(scene *s, const gltf_scene *g)
{
    view *v = &s->view;
    double aspect = g->has_camera && g->cam_aspect > 0 ? g->cam_aspect : 1;
    v->xres = 256;
    v->yres = (int)(256 / aspect + 0.5) < 1 ? 1 : (int)(256 / aspect + 0.5);
    v->hither = 0;
    if (g->has_camera) {
        v->from = v3(g->cam_from[0], g->cam_from[1], g->cam_from[2]);
        v->at = v3(g->cam_at[0], g->cam_at[1], g->cam_at[2]);
        v->up = v3(g->cam_up[0], g->cam_up[1], g->cam_up[2]);
        /* glTF gives the vertical field of view; NFF's angle is horizontal. */
        double half = atan(tan(g->cam_yfov_deg * PI / 360) * aspect);
        v->angle_deg = 2 * half * 180 / PI;
    } else {
        vec3 lo = at3(g->bounds_lo, 0), hi = at3(g->bounds_hi, 0);
        vec3 centre = v3_scale(v3_add(lo, hi), 0.5);
        double size = v3_length(v3_sub(hi, lo));
        if (!(size > 0))
            size = 1;
        /* glTF is +Y up: look from above, in front and to the right. */
        v->at = centre;
        v->from = v3_add(centre, v3_scale(v3_normalize(v3(0.6, 0.5, 1)), 1.6 * size));
        v->up = v3(0, 1, 0);
        v->angle_deg = 40;
    }
    s->has_view = true;
}

static int choose_lights(scene *s, const gltf_scene *g)
{
    if (g->nlights == 0)
        return scene_add_light(s, (light){s->view.from, v3(1, 1, 1), true}) < 0;
    double brightest = 0;
    for (int i = 0; i < g->nlights; i++) {
        vec3 c = at3(g->light_color, i);
        double m = c.x > c.y ? (c.x > c.z ? c.x : c.z) : (c.y > c.z ? c.y : c.z);
        brightest = m > brightest ? m : brightest;
    }
    for (int i = 0; i < g->nlights; i++) {
        vec3 c = brightest > 0 ? v3_scale(at3(g->light_color, i), 1 / brightest) : v3(0, 0, 0);
        if (scene_add_light(s, (light){at3(g->light_pos, i), c, true}) < 0)
            return 1;
    }
    return 0;
}

int scene_load_gltf(const char *path, scene *out, char *err, size_t errlen)
{
    gltf_scene g;
    scene_init(out);
    snprintf(out->path, sizeof out->path, "%s", path);
    if (gltf_load(path, &g, err, errlen) != 0)
        return 1;
    int status = 0;
    if (g.ntriangles == 0) {
        snprintf(err, errlen, "%s: no triangles to render", path);
        status = 1;
    } else {
        out->background = v3(0.05, 0.05, 0.08);
        choose_view(out, &g);
        status = add_triangles(out, &g, -1, 1, err, errlen, path);
        if (status == 0 && choose_lights(out, &g) != 0) {
            snprintf(err, errlen, "%s: out of memory", path);
            status = 1;
        }
    }
    gltf_free(&g);
    if (status != 0)
        scene_free(out);
    return status;
}
