/* vec3.h · inline vector maths in double precision, and the ray type
 *
 * Plumbing, not a lesson: every stage includes it.  All functions are
 * `static inline` and take and return vectors by value; a vec3 is three
 * doubles, small enough that the compiler keeps it in registers.
 *
 *   vec3 v3(x, y, z)                 construct
 *   v3_add, v3_sub, v3_mul (per component), v3_scale(v, s), v3_neg
 *   v3_dot, v3_cross, v3_length, v3_length2, v3_normalize (v / |v|)
 *   v3_min, v3_max (per component), v3_axis(v, i) (x, y, z for i = 0, 1, 2)
 *   v3_max_axis(v)                   index of the largest |component|
 *   v3_is_finite(v)                  false when any component is NaN or Inf
 *
 * A ray is o + t d at a shutter time; lessons keep d normalised unless they
 * say otherwise.
 */
#ifndef RT_VEC3_H
#define RT_VEC3_H

#include <math.h>
#include <stdbool.h>

/* π (strict C11 has no M_PI). */
#define RT_PI 3.14159265358979323846

typedef struct { double x, y, z; } vec3;
/* A ray o + t d.  `time` is the moment in the shutter [0, 1) the ray belongs
 * to: 0 until stage 11_distributed, whose moving primitives are where they
 * are at that time (every ray of one sample, shadow rays too, shares it). */
typedef struct { vec3 o, d; double time; } ray;

static inline vec3 v3(double x, double y, double z) { vec3 v = {x, y, z}; return v; }
static inline vec3 v3_add(vec3 a, vec3 b) { return v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline vec3 v3_sub(vec3 a, vec3 b) { return v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline vec3 v3_mul(vec3 a, vec3 b) { return v3(a.x * b.x, a.y * b.y, a.z * b.z); }
static inline vec3 v3_scale(vec3 a, double s) { return v3(a.x * s, a.y * s, a.z * s); }
static inline vec3 v3_neg(vec3 a) { return v3(-a.x, -a.y, -a.z); }
static inline double v3_dot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline vec3 v3_cross(vec3 a, vec3 b)
{
    return v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static inline double v3_length2(vec3 a) { return v3_dot(a, a); }
static inline double v3_length(vec3 a) { return sqrt(v3_dot(a, a)); }
/* The zero vector has no direction: callers check lengths first (an assert
 * would be too strict for data read from files, which the loaders vet). */
static inline vec3 v3_normalize(vec3 a) { return v3_scale(a, 1.0 / v3_length(a)); }
static inline vec3 v3_min(vec3 a, vec3 b)
{
    return v3(a.x < b.x ? a.x : b.x, a.y < b.y ? a.y : b.y, a.z < b.z ? a.z : b.z);
}
static inline vec3 v3_max(vec3 a, vec3 b)
{
    return v3(a.x > b.x ? a.x : b.x, a.y > b.y ? a.y : b.y, a.z > b.z ? a.z : b.z);
}
static inline double v3_axis(vec3 a, int i) { return i == 0 ? a.x : i == 1 ? a.y : a.z; }
static inline int v3_max_axis(vec3 a)
{
    double ax = fabs(a.x), ay = fabs(a.y), az = fabs(a.z);
    return ax >= ay && ax >= az ? 0 : ay >= az ? 1 : 2;
}
static inline bool v3_is_finite(vec3 a) { return isfinite(a.x) && isfinite(a.y) && isfinite(a.z); }
static inline vec3 ray_at(ray r, double t) { return v3_add(r.o, v3_scale(r.d, t)); }

#endif
