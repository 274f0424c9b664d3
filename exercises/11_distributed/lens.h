/* lens.h · the thin lens: depth of field (stage 11)
 *
 * Stage 01's pinhole sends every eye ray through one point, so everything is
 * in focus.  A real lens has an area: rays through one point of the film
 * leave from anywhere on the lens and meet again at one point of the plane
 * of focus (the slide "Depth of Field"; Cook, Porter & Carpenter,
 * "Distributed Ray Tracing", 1984; Potmesil & Chakravarty 1981).  A point on
 * that plane is sharp; a point off it is spread over a disc whose radius
 * grows with its distance from the plane: the circle of confusion.
 *
 * The lens is a disc of radius `aperture` centred on the pinhole o, in the
 * plane of the camera's x and y axes; the plane of focus stands `focus` in
 * front of it, perpendicular to the view direction f.
 *
 *   lens_from_view(v, xres, yres, aperture, focus, out)
 *        stage 01's camera (camera_from_view) and the lens; aperture >= 0 in
 *        scene units (0: the pinhole), focus > 0 the distance along f (0:
 *        |at - from|).  False when the view is degenerate.
 *   lens_disc(u, v, &dx, &dy)
 *        a point of the unit disc for (u, v) in [0, 1)², uniform over its
 *        area: Shirley & Chiu's concentric map ("A Low Distortion Map
 *        Between Disk and Square", 1997), which keeps strata of the square
 *        compact on the disc, so stratified lens samples stay stratified.
 *   lens_ray(l, px, py, u, v)
 *        the eye ray for film position (px, py) (stage 01's camera_ray)
 *        through the lens point of (u, v): it leaves from o + aperture (dx
 *        x^ + dy y^) toward the point where the pinhole ray meets the plane
 *        of focus.  Unit direction, time 0 (the caller sets the sample's).
 *        aperture 0: exactly camera_ray.
 */
#ifndef RT_LENS_H
#define RT_LENS_H

#include <stdbool.h>

#include "01_ray_casting/camera.h"
#include "scene.h"
#include "vec3.h"

typedef struct {
    camera cam;
    double aperture; /* lens radius, scene units */
    double focus;    /* distance of the plane of focus along the view direction */
    vec3 ux, uy;     /* unit vectors along the camera's x and y */
} lens;

bool lens_from_view(const view *v, int xres, int yres, double aperture, double focus, lens *out);
void lens_disc(double u, double v, double *dx, double *dy);
ray lens_ray(const lens *l, double px, double py, double u, double v);

#endif
