/* Stage 11 · The thin lens
 *
 * Teaches:   depth of field: eye rays leave from the whole lens and meet on
 *            the plane of focus, so only that plane is sharp
 * Slides:    "Depth of Field", "Other Visual Effects"
 * Sources:   Cook, Porter & Carpenter, Distributed Ray Tracing, 1984;
 *            Shirley & Chiu, A Low Distortion Map Between Disk and Square, 1997
 * Builds on: 01_ray_casting (camera_from_view, camera_ray)
 * New:       lens_from_view(), lens_disc(), lens_ray()
 */
#include "lens.h"

#include <math.h>

bool lens_from_view(const view *v, int xres, int yres, double aperture, double focus, lens *out)
{
    camera cam;
    if (!camera_from_view(v, xres, yres, &cam))
        return false;
    *out = (lens){.cam = cam, .aperture = aperture, .focus = focus > 0 ? focus : v3_length(v3_sub(v->at, v->from))};
    out->ux = v3_normalize(cam.x);
    out->uy = v3_normalize(cam.y);
    return true;
}

void lens_disc(double u, double v, double *dx, double *dy)
{
    /* Map the square to [-1, 1]², then each of its four triangles between
     * the diagonals to a quarter of the disc: concentric squares become
     * concentric circles (radius r), and a square's side an arc. */
    double a = 2 * u - 1, b = 2 * v - 1;
    if (a == 0 && b == 0) {
        *dx = *dy = 0;
        return;
    }
    double r, phi;
    if (fabs(a) > fabs(b)) {
        r = a;
        phi = (RT_PI / 4) * (b / a);
    } else {
        r = b;
        phi = RT_PI / 2 - (RT_PI / 4) * (a / b);
    }
    *dx = r * cos(phi);
    *dy = r * sin(phi);
}

ray lens_ray(const lens *l, double px, double py, double u, double v)
{
    ray pinhole = camera_ray(&l->cam, px, py);
    if (l->aperture == 0)
        return pinhole;
    ray r = pinhole;
    /* TODO 11.1: the thin lens: from a point of the lens to where the pinhole ray meets the plane of focus */
    (void)u; (void)v;
    return r;
}
