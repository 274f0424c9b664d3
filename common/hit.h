/* hit.h · what an intersection reports about the surface it found
 *
 * Shared by every lesson that intersects: a nearest-hit search fills one of
 * these for the accepted hit only (the tests themselves return just t).
 */
#ifndef RT_HIT_H
#define RT_HIT_H

#include "vec3.h"

typedef struct {
    double t;   /* ray parameter of the hit: p = o + t d */
    vec3 p;     /* the point */
    vec3 n;     /* unit geometric normal as the surface defines it (outward for
                 * spheres and cones, the polygon's plane normal), NOT flipped
                 * toward the ray: shading decides which side it sees */
    vec3 ns;    /* unit shading normal: interpolated for patches, else n */
    int prim;   /* index into scene.prims */
} hit;

#endif
