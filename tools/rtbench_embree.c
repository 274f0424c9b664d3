/* rtbench_embree.c · the same rays through Intel Embree 3, for comparison
 *
 * Compiled only when the Makefile finds Embree 3 (libembree-dev); see
 * rtbench.h for the contract.  The scene is what our structures index:
 *
 *   triangles (3-vertex polygons, patches, glTF triangles) and convex
 *   polygons (as fans from their first vertex) go into one
 *   RTC_GEOMETRY_TYPE_TRIANGLE geometry, in float32;
 *   spheres into one RTC_GEOMETRY_TYPE_SPHERE_POINT geometry;
 *   every other item (cones, non-convex polygons, stage 07's surfaces) into
 *   one RTC_GEOMETRY_TYPE_USER geometry whose intersect callback is the
 *   item's own double-precision test, so only the hierarchy is Embree's.
 *
 * Build quality HIGH for the scene and every geometry (Embree's SAH
 * builder with spatial splits), one thread ("threads=1"), rtcIntersect1 per
 * ray with tnear = BENCH_T_MIN (0) and tfar = inf.  Flush-to-zero and
 * denormals-are-zero are set while Embree runs, as its manual advises.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <embree3/rtcore.h>
#if defined(__SSE2__)
#include <pmmintrin.h>
#include <xmmintrin.h>
#endif

#include "09_bvh/bvh.h" /* bvh_float_down, bvh_float_up */
#include "rtbench.h"

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void report_error(void *user, enum RTCError code, const char *message)
{
    (void)user;
    fprintf(stderr, "embree: error %d: %s\n", (int)code, message ? message : "");
}

/* ---------------------------------------------------------------- sorting the items */

typedef struct {
    int *tri_item, ntris;       /* Embree triangle k belongs to item tri_item[k] */
    unsigned *tri_index;        /* 3 scene vertex indices a triangle */
    int *sphere_item, nspheres;
    int *user_item, nusers;
    const accel_items *items;
    const surfaces_items *src;
    stats st;                   /* the user items' tests count here (not reported) */
} embree_items;

/* A polygon Embree may cut into a fan: convex, turning one way exactly once
 * around (the sum of its turning angles is ±2π, which rules out stars). */
static bool is_convex(const scene *s, const primitive *p)
{
    if (!p->plane.ready)
        return false;
    int a0 = (p->plane.drop_axis + 1) % 3, a1 = (p->plane.drop_axis + 2) % 3, n = p->u.poly.count;
    const vec3 *v = s->verts + p->u.poly.first;
    double turned = 0;
    int sign = 0;
    for (int k = 0; k < n; k++) {
        vec3 e0 = v3_sub(v[(k + 1) % n], v[k]), e1 = v3_sub(v[(k + 2) % n], v[(k + 1) % n]);
        double x0 = v3_axis(e0, a0), y0 = v3_axis(e0, a1), x1 = v3_axis(e1, a0), y1 = v3_axis(e1, a1);
        double cross = x0 * y1 - y0 * x1, dot = x0 * x1 + y0 * y1;
        if (cross != 0) {
            int here = cross > 0 ? 1 : -1;
            if (sign && here != sign)
                return false;
            sign = here;
        }
        turned += atan2(cross, dot);
    }
    return fabs(fabs(turned) - 2 * 3.14159265358979323846) < 1e-6;
}

static int sort_items(const surfaces_items *it, embree_items *e)
{
    const scene *s = it->sf->s;
    int n = it->items.n, ntri_max = 0;
    for (int i = 0; i < n; i++) {
        const primitive *p = &s->prims[it->prim[i]];
        if (p->kind == PRIM_POLYGON || p->kind == PRIM_PATCH || p->kind == PRIM_MESH)
            ntri_max += p->u.poly.count - 2;
    }
    *e = (embree_items){.items = &it->items, .src = it};
    e->tri_item = malloc(sizeof *e->tri_item * (size_t)(ntri_max + 1));
    e->tri_index = malloc(3 * sizeof *e->tri_index * (size_t)(ntri_max + 1));
    e->sphere_item = malloc(sizeof *e->sphere_item * (size_t)(n + 1));
    e->user_item = malloc(sizeof *e->user_item * (size_t)(n + 1));
    if (!e->tri_item || !e->tri_index || !e->sphere_item || !e->user_item)
        return 1;
    for (int i = 0; i < n; i++) {
        const primitive *p = &s->prims[it->prim[i]];
        bool polygon = p->kind == PRIM_POLYGON || p->kind == PRIM_PATCH || p->kind == PRIM_MESH;
        if (p->kind == PRIM_SPHERE) {
            e->sphere_item[e->nspheres++] = i;
        } else if (polygon && (p->u.poly.count == 3 || is_convex(s, p))) {
            unsigned first = (unsigned)p->u.poly.first;
            for (int k = 1; k + 1 < p->u.poly.count; k++) {
                unsigned *t = e->tri_index + 3 * (size_t)e->ntris;
                t[0] = first;
                t[1] = first + (unsigned)k;
                t[2] = first + (unsigned)k + 1;
                e->tri_item[e->ntris++] = i;
            }
        } else {
            e->user_item[e->nusers++] = i;
        }
    }
    return 0;
}

static void free_items(embree_items *e)
{
    free(e->tri_item);
    free(e->tri_index);
    free(e->sphere_item);
    free(e->user_item);
}

/* ---------------------------------------------------------------- user items: our own tests */

static void user_bounds(const struct RTCBoundsFunctionArguments *args)
{
    const embree_items *e = args->geometryUserPtr;
    aabb b = e->items->box[e->user_item[args->primID]];
    struct RTCBounds *o = args->bounds_o;
    o->lower_x = bvh_float_down(b.lo.x); /* rounded outward: the box still holds the item */
    o->lower_y = bvh_float_down(b.lo.y);
    o->lower_z = bvh_float_down(b.lo.z);
    o->upper_x = bvh_float_up(b.hi.x);
    o->upper_y = bvh_float_up(b.hi.y);
    o->upper_z = bvh_float_up(b.hi.z);
}

/* rtcIntersect1 calls this with one ray (N = 1). */
static void user_intersect(const struct RTCIntersectFunctionNArguments *args)
{
    if (args->N != 1 || !args->valid[0])
        return;
    embree_items *e = args->geometryUserPtr;
    struct RTCRayHit *rh = (struct RTCRayHit *)args->rayhit;
    ray r = {v3(rh->ray.org_x, rh->ray.org_y, rh->ray.org_z), v3(rh->ray.dir_x, rh->ray.dir_y, rh->ray.dir_z), 0};
    accel_hit ah;
    if (!e->items->test(e->items->ctx, e->user_item[args->primID], r, rh->ray.tnear, rh->ray.tfar, &ah, &e->st))
        return;
    rh->ray.tfar = (float)ah.h.t;
    rh->hit.geomID = args->geomID;
    rh->hit.primID = args->primID;
    rh->hit.instID[0] = args->context->instID[0];
    rh->hit.u = rh->hit.v = 0;
    rh->hit.Ng_x = rh->hit.Ng_y = rh->hit.Ng_z = 0;
}

static void user_occluded(const struct RTCOccludedFunctionNArguments *args)
{
    if (args->N != 1 || !args->valid[0])
        return;
    embree_items *e = args->geometryUserPtr;
    struct RTCRay *rr = (struct RTCRay *)args->ray;
    ray r = {v3(rr->org_x, rr->org_y, rr->org_z), v3(rr->dir_x, rr->dir_y, rr->dir_z), 0};
    accel_hit ah;
    if (e->items->test(e->items->ctx, e->user_item[args->primID], r, rr->tnear, rr->tfar, &ah, &e->st))
        rr->tfar = -INFINITY;
}

/* ---------------------------------------------------------------- the scene */

/* Builds geometry g at high quality, hands it to the scene and lets go of
 * our reference; its ID in the scene. */
static unsigned attach(RTCScene rscene, RTCGeometry g)
{
    rtcSetGeometryBuildQuality(g, RTC_BUILD_QUALITY_HIGH);
    rtcCommitGeometry(g);
    unsigned id = rtcAttachGeometry(rscene, g);
    rtcReleaseGeometry(g);
    return id;
}

/* Attaches the geometries; returns their IDs in geom[0..2] (triangles,
 * spheres, user; RTC_INVALID_GEOMETRY_ID for an empty one). */
static int add_geometries(RTCDevice device, RTCScene rscene, const scene *s, embree_items *e, unsigned geom[3])
{
    geom[0] = geom[1] = geom[2] = RTC_INVALID_GEOMETRY_ID;
    if (e->ntris > 0) {
        RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
        float *v = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                           (size_t)s->nverts);
        unsigned *idx = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
                                                (size_t)e->ntris);
        if (!v || !idx)
            return 1;
        for (int k = 0; k < s->nverts; k++) {
            v[3 * k] = (float)s->verts[k].x;
            v[3 * k + 1] = (float)s->verts[k].y;
            v[3 * k + 2] = (float)s->verts[k].z;
        }
        memcpy(idx, e->tri_index, 3 * sizeof *idx * (size_t)e->ntris);
        geom[0] = attach(rscene, g);
    }
    if (e->nspheres > 0) {
        RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
        float *v = rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float),
                                           (size_t)e->nspheres);
        if (!v)
            return 1;
        for (int k = 0; k < e->nspheres; k++) {
            const primitive *p = &s->prims[e->src->prim[e->sphere_item[k]]];
            v[4 * k] = (float)p->u.sphere.center.x;
            v[4 * k + 1] = (float)p->u.sphere.center.y;
            v[4 * k + 2] = (float)p->u.sphere.center.z;
            v[4 * k + 3] = (float)p->u.sphere.radius;
        }
        geom[1] = attach(rscene, g);
    }
    if (e->nusers > 0) {
        RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
        rtcSetGeometryUserPrimitiveCount(g, (unsigned)e->nusers);
        rtcSetGeometryUserData(g, e);
        rtcSetGeometryBoundsFunction(g, user_bounds, NULL);
        rtcSetGeometryIntersectFunction(g, user_intersect);
        rtcSetGeometryOccludedFunction(g, user_occluded);
        geom[2] = attach(rscene, g);
    }
    return rtcGetDeviceError(device) != RTC_ERROR_NONE;
}

/* ---------------------------------------------------------------- casting */

static void cast(RTCScene scene, const bench_rays *rays, const embree_items *e, const unsigned geom[3],
                 bench_hits *out)
{
    struct RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (int k = 0; k < rays->n; k++) {
        const ray *r = &rays->r[k];
        struct RTCRayHit rh;
        rh.ray.org_x = (float)r->o.x;
        rh.ray.org_y = (float)r->o.y;
        rh.ray.org_z = (float)r->o.z;
        rh.ray.dir_x = (float)r->d.x;
        rh.ray.dir_y = (float)r->d.y;
        rh.ray.dir_z = (float)r->d.z;
        rh.ray.tnear = (float)BENCH_T_MIN;
        rh.ray.tfar = INFINITY;
        rh.ray.time = 0;
        rh.ray.mask = 0xffffffffu;
        rh.ray.id = 0;
        rh.ray.flags = 0;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene, &context, &rh);
        unsigned g = rh.hit.geomID, p = rh.hit.primID;
        int item = g == RTC_INVALID_GEOMETRY_ID ? -1
                   : g == geom[0]               ? e->tri_item[p]
                   : g == geom[1]               ? e->sphere_item[p]
                                                : e->user_item[p];
        out->item[k] = item;
        out->t[k] = item >= 0 ? (double)rh.ray.tfar : INFINITY;
    }
}

int embree_bench(const surfaces_items *it, const bench_rays *rays, int repeat, double *build_s, double *trace_s,
                 bench_hits *out, char *shape, size_t shape_len)
{
#if defined(__SSE2__)
    unsigned csr = _mm_getcsr();
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
#endif
    embree_items e;
    RTCDevice device = NULL;
    RTCScene scene = NULL;
    unsigned geom[3];
    int status = 1;
    if (sort_items(it, &e) != 0) {
        fprintf(stderr, "embree: out of memory for %d items\n", it->items.n);
        goto done;
    }
    snprintf(shape, shape_len, "%d triangles, %d spheres, %d user items", e.ntris, e.nspheres, e.nusers);
    device = rtcNewDevice("threads=1");
    if (!device) {
        fprintf(stderr, "embree: cannot create a device (error %d)\n", (int)rtcGetDeviceError(NULL));
        goto done;
    }
    rtcSetDeviceErrorFunction(device, report_error, NULL);
    scene = rtcNewScene(device);
    rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
    if (add_geometries(device, scene, it->sf->s, &e, geom) != 0)
        goto done;
    double t0 = now_s();
    rtcCommitScene(scene);
    *build_s = now_s() - t0;
    if (rtcGetDeviceError(device) != RTC_ERROR_NONE)
        goto done;
    for (int k = 0; k < repeat; k++) {
        t0 = now_s();
        cast(scene, rays, &e, geom, out);
        trace_s[k] = now_s() - t0;
    }
    status = 0;
done:
    if (scene)
        rtcReleaseScene(scene);
    if (device)
        rtcReleaseDevice(device);
    free_items(&e);
#if defined(__SSE2__)
    _mm_setcsr(csr);
#endif
    return status;
}
