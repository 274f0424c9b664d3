/* phong.h · Phong illumination (stage 03)
 *
 * The slide's local model at a surface point: an ambient term, and for each
 * light a diffuse term Kd · colour · (N·L) and a specular term
 * Ks · (R·V)^Shine, both times the light's colour.  NFF materials give the
 * coefficients (scene.h); lights without a colour have NFF's intensity
 * sqrt(L) / (2L) (scene_light_color).
 *
 *   phong_facing(h, r, n, ns)
 *        the geometric and shading normals turned toward the viewer (every
 *        surface is two-sided: the side the ray comes from is the one seen).
 *   phong_ambient(s, m)            ambient · Kd · colour
 *   phong_light(m, ns, v, l, light_color)
 *        one light's diffuse + specular at a point with unit shading normal
 *        ns, unit direction v toward the viewer, unit direction l toward the
 *        light; zero when the light is behind the surface.
 *   phong_light_dir(s, i, p, n, l)
 *        the unit direction l from p to light i; false (l unset) when no
 *        light can arrive: the light is at p, or below the geometric
 *        surface (n · l ≤ 0, n from phong_facing), where an interpolated
 *        normal might still lean toward it
 *   phong_shade(s, h, r)           ambient + every light, no shadows
 *   phong_sample(ctx, px, py, r, st)
 *        the stage's render_sample_fn (ctx: const phong_scene *)
 */
#ifndef RT_PHONG_H
#define RT_PHONG_H

#include "01_ray_casting/camera.h"
#include "hit.h"
#include "render.h"
#include "scene.h"

typedef struct {
    const scene *s;
    camera cam;
} phong_scene;

void phong_facing(const hit *h, ray r, vec3 *n, vec3 *ns);
vec3 phong_ambient(const scene *s, const material *m);
vec3 phong_light(const material *m, vec3 ns, vec3 v, vec3 l, vec3 light_color);
bool phong_light_dir(const scene *s, int i, vec3 p, vec3 n, vec3 *l);
vec3 phong_shade(const scene *s, const hit *h, ray r);
vec3 phong_sample(const void *ctx, double px, double py, rng *r, stats *st);

#endif
