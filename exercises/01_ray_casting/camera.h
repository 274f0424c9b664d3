/* camera.h · the lecture's pinhole camera (stage 01)
 *
 * The camera is the slide's four vectors: origin o, f from o to the centre
 * of the viewing window, and x, y from that centre to the window's right and
 * bottom edges (so rows count down from the top of the image).
 *
 *   camera_from_view(v, xres, yres, out)
 *        derives o, f, x, y from the NFF view (from, at, up, angle) for an
 *        image of xres × yres pixels: f = unit(at − from), x ⟂ f and up with
 *        |x| = tan(angle / 2), y ⟂ f and x with |y| = |x| · yres / xres.
 *        Returns false (writing nothing) when the view is degenerate.
 *   camera_ray(c, px, py)
 *        the ray through film position (px, py), px in [0, xres), py in
 *        [0, yres): d = f + 2(px/xres − ½) x + 2(py/yres − ½) y, normalised.
 *        The centre of pixel (i, j) is (i + ½, j + ½).
 *   camera_eye_ray(c, px, py, st)
 *        camera_ray, counted: one eye ray, and one ray of depth 1 (the eye
 *        ray is the root of a pixel's ray tree).  Every stage's pixel starts
 *        here.
 */
#ifndef RT_CAMERA_H
#define RT_CAMERA_H

#include <stdbool.h>

#include "scene.h"
#include "stats.h"
#include "vec3.h"

typedef struct {
    vec3 o, f, x, y;
    int xres, yres;
    double hither; /* eye rays ignore hits nearer than this */
} camera;

bool camera_from_view(const view *v, int xres, int yres, camera *out);
ray camera_ray(const camera *c, double px, double py);
ray camera_eye_ray(const camera *c, double px, double py, stats *st);

#endif
