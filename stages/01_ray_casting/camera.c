/* Stage 01 · Ray casting: the camera
 *
 * Teaches:   one ray from the eye through each pixel of a window in front of it
 * Slides:    "Ray Casting: Basic Principles", "Math for Ray Casting", "Ray Generation",
 *            "Algorithm" (see the README for where the code departs from it)
 * Builds on: nothing (common/vec3.h, common/scene.h)
 * New:       camera_from_view(), camera_ray(), camera_eye_ray()
 */
#include "camera.h"

#include <math.h>

/* PI is not in C11's <math.h>. */
static const double PI = 3.14159265358979323846;

bool camera_from_view(const view *v, int xres, int yres, camera *out)
{
    vec3 forward = v3_sub(v->at, v->from);
    double dist = v3_length(forward);
    if (!(dist > 0) || xres <= 0 || yres <= 0 || !(v->angle_deg > 0 && v->angle_deg < 180))
        return false;

    /* f: unit vector from the eye to the centre of the window (the window
     * sits at distance 1, so |x| alone sets the field of view). */
    vec3 f = v3_scale(forward, 1.0 / dist);
    /* x: to the right, perpendicular to f and up. */
    vec3 right = v3_cross(f, v->up);
    double right_len = v3_length(right);
    if (!(right_len > 1e-12 * v3_length(v->up)))
        return false; /* up is parallel to the view direction */
    double half_width, half_height;
    /* BEGIN SOLUTION 1.3: the viewing window's half-width and half-height */
    half_width = tan(v->angle_deg * PI / 360.0);
    half_height = half_width * (double)yres / (double)xres;
    /* END SOLUTION, stub: half_width = half_height = 1; */
    vec3 x = v3_scale(right, half_width / right_len);
    /* y: down the window, so that image rows count from the top. */
    vec3 y = v3_scale(v3_normalize(v3_cross(f, x)), half_height);

    out->o = v->from;
    out->f = f;
    out->x = x;
    out->y = y;
    out->xres = xres;
    out->yres = yres;
    out->hither = v->hither;
    return true;
}

ray camera_ray(const camera *c, double px, double py)
{
    /* The slide's formula: d = f + 2(px/xres − ½) x + 2(py/yres − ½) y,
     * with px = i + ½ at the centre of pixel column i. */
    /* BEGIN SOLUTION 1.2: the ray through a point of the pixel plane */
    double sx = 2.0 * (px / c->xres - 0.5);
    double sy = 2.0 * (py / c->yres - 0.5);
    vec3 d = v3_add(c->f, v3_add(v3_scale(c->x, sx), v3_scale(c->y, sy)));
    ray r = {c->o, v3_normalize(d), 0};
    return r;
    /* END SOLUTION, stub: return (ray){c->o, c->f, 0}; */
}

ray camera_eye_ray(const camera *c, double px, double py, stats *st)
{
    st->c[ST_EYE_RAYS]++;
    st->rays_by_depth[1]++;
    return camera_ray(c, px, py);
}
