/* bounds.h · the boxes of plain NFF's primitives: spheres, cones, polygons (stage 02)
 *
 * A box that holds every point where a primitive can be hit: a ray that
 * misses the box misses the primitive (the slide "Bounding Volumes"; the
 * slab test itself is stage 08's slab.c).  Stage 04 sizes its shadow bias
 * by the scene's box, stages 08 to 10 put each item into their structures
 * by its box.  Each function widens [*lo, *hi] to hold primitive `index`
 * of s, of the kind it names; the scene model calls them for those kinds
 * (common/scene.h, scene_bounds: this file registers them).
 *
 *   bounds_sphere(s, index, lo, hi)    the centre ± the radius
 *   bounds_cone(s, index, lo, hi)      the two end discs, each in the ball
 *                                      of its radius (the cone is their
 *                                      convex hull)
 *   bounds_polygon(s, index, lo, hi)   the vertices (a polygon, a patch, and
 *                                      stage 07's glTF triangles: u.poly)
 */
#ifndef RT_BOUNDS_H
#define RT_BOUNDS_H

#include "scene.h"

void bounds_sphere(const scene *s, int index, vec3 *lo, vec3 *hi);
void bounds_cone(const scene *s, int index, vec3 *lo, vec3 *hi);
void bounds_polygon(const scene *s, int index, vec3 *lo, vec3 *hi);

#endif
