/* scene.h · the scene data model shared by every stage
 *
 * Plumbing, not a lesson: it holds what a scene file says and nothing a
 * lesson computes, except the per-primitive `plane` slot that polygon
 * lessons fill in once before rendering (see polygon_prepare in stage 02).
 *
 * Primitives refer to a material by index; polygons and patches refer to a
 * run of vertices (and, for patches, vertex normals) in the scene's shared
 * arrays.  Every primitive remembers the line of the file it came from, so a
 * stage can say `scene.nff:12: cone is introduced in stage 02_intersections`.
 *
 *   scene_init(s)                  an empty scene: no view, black background
 *   scene_free(s)                  releases everything scene_* allocated
 *   scene_add_material/light/...   append; return the new index, or -1 when
 *                                  out of memory
 *   scene_light_color(s, i)        the light's colour; for a light without a
 *                                  colour NFF's rule: sqrt(L) / (2L) for L lights
 *   scene_check_kinds(s, allowed, err, n)
 *                                  0 when every primitive's kind is in the
 *                                  bit mask `allowed`; otherwise writes
 *                                  "path:line: <kind> is introduced in stage NN_topic"
 *                                  for the refused primitive of the earliest
 *                                  line and returns that line (>= 1)
 *   scene_check_features(s, allowed, err, n)
 *                                  the same for the features the scene uses
 *                                  (feature_line) and the bit mask `allowed`
 *                                  of FEATURE_BIT()s: "path:line: gloss is
 *                                  introduced in stage 11_distributed"; of
 *                                  two on one line, the first in scene_feature
 *   prim_kind_name(k), prim_kind_stage(k)   "cone", "02_intersections"
 *   scene_feature_name(f), scene_feature_stage(f)   "gloss", "11_distributed"
 *
 * A stage that refuses both kinds and features reports whichever of the two
 * lines is earlier (stage_load_with); on one line, the feature, which in a
 * file stands before the primitive it applies to.
 */
#ifndef RT_SCENE_H
#define RT_SCENE_H

#include <stdbool.h>
#include <stddef.h>

#include "vec3.h"

typedef enum {
    PRIM_SPHERE,  /* NFF `s` */
    PRIM_CONE,    /* NFF `c`: cone or cylinder between two capped-off discs (caps are open) */
    PRIM_POLYGON, /* NFF `p`: planar polygon, 3 or more vertices, convex or not */
    PRIM_PATCH,   /* NFF `pp`: polygon with a normal at each vertex (smooth shaded) */
    /* Extension keywords of stage 07_surfaces (scenes/README.md): */
    PRIM_QUADRIC,    /* `quadric`: a general quadric surface clipped to a box */
    PRIM_POLYHEDRON, /* `box`, `polyhedron`: a convex solid, the intersection of half-spaces */
    PRIM_TORUS,      /* `torus` */
    PRIM_BLOB,       /* `blob`: metaballs, an implicit surface f(p) = threshold */
    PRIM_BEZIER,     /* `bezier`: a bicubic Bézier patch of 16 control points */
    PRIM_CSG,        /* `csg`: union, intersection or difference of two solids */
    PRIM_MESH,       /* `gltf`: a triangle of a glTF mesh, with vertex normals */
    PRIM_KIND_COUNT
} prim_kind;

#define PRIM_BIT(k) (1u << (k))
/* Every kind plain NFF has (stages 02 onwards accept all of them). */
#define PRIM_NFF_KINDS \
    (PRIM_BIT(PRIM_SPHERE) | PRIM_BIT(PRIM_CONE) | PRIM_BIT(PRIM_POLYGON) | PRIM_BIT(PRIM_PATCH))

/* The solids CSG can combine (they have an inside). */
#define PRIM_SOLID_KINDS \
    (PRIM_BIT(PRIM_SPHERE) | PRIM_BIT(PRIM_QUADRIC) | PRIM_BIT(PRIM_POLYHEDRON) | PRIM_BIT(PRIM_TORUS) | \
     PRIM_BIT(PRIM_CSG))
/* Every kind (stage 07 onwards). */
#define PRIM_ALL_KINDS ((1u << PRIM_KIND_COUNT) - 1)

typedef enum { CSG_UNION, CSG_INTERSECTION, CSG_DIFFERENCE } csg_op;

/* A half-space n·p <= d of a polyhedron (n need not be unit length: the
 * reader normalises it). */
typedef struct { vec3 n; double d; } halfspace;

/* One metaball: field strength · (1 − (r/radius)²)² inside radius, 0 outside
 * (the "soft object" field of Wyvill et al.). */
typedef struct { vec3 center; double radius, strength; } blob_ball;

/* NFF `f`: colour r g b, diffuse Kd, specular Ks, Phong exponent Shine,
 * transmittance T, index of refraction ior.  Stage 11_distributed's
 * extension keywords change the current material (an `f` line starts a new
 * one with all three zero; before any `f`, NFF's default white): `emit r g
 * b`, the radiance its surfaces emit, in the units of a light's colour
 * (each such surface is an area light; only spheres, polygons, patches and
 * glTF triangles may emit); `gloss g` and `translucency g`, the exponent of
 * the Phong lobe cos^g its reflected and transmitted rays are spread over
 * (0: a perfect mirror, a perfect refraction).  A material never changes
 * once a primitive has it: the reader changes a copy. */
typedef struct {
    vec3 color;
    double kd, ks, shine, t, ior;
    vec3 emit;                  /* >= 0; zero: emits nothing */
    double gloss, translucency; /* >= 0; 0: perfect */
} material;

/* Whether a material's surfaces are area lights (stage 11). */
static inline bool material_emits(const material *m) { return m->emit.x > 0 || m->emit.y > 0 || m->emit.z > 0; }

/* NFF `l`: a positional light, optionally coloured. */
typedef struct {
    vec3 pos;
    vec3 color;     /* meaningful only when has_color */
    bool has_color;
} light;

/* NFF `v`: the viewpoint.  angle_deg is the horizontal field of view, edge
 * to edge of the image; the vertical one follows from yres / xres (stage 01's
 * camera.c derives the lecture's o, f, x, y from this). */
typedef struct {
    vec3 from, at, up;
    double angle_deg; /* in (0, 180) */
    double hither;    /* near distance along a unit eye ray; >= 0 */
    int xres, yres;   /* 1 .. SCENE_MAX_RES */
    /* Stage 11's thin lens (`aperture a`, `focus d` in the v block):
     * aperture is the lens radius in scene units (>= 0; 0, or absent: a
     * pinhole), focus the distance along the view direction that is in
     * focus (> 0 when given; 0 when absent, meaning |at - from|). */
    double aperture, focus;
} view;

#define SCENE_MAX_RES 16384

typedef struct {
    prim_kind kind;
    int material; /* index into scene.materials */
    int line;     /* line of the file where the primitive's keyword stands */
    union {
        struct { vec3 center; double radius; } sphere;
        /* base and apex centres with their radii (one may be 0: a cone);
         * inside_out when the file gave both radii negative (NFF: only the
         * inside is visible); radii are stored positive. */
        struct { vec3 base, apex; double base_r, apex_r; bool inside_out; } cone;
        /* vertices scene.verts[first .. first+count-1]; for a patch (and a
         * glTF mesh triangle, count 3) also scene.normals[first ..
         * first+count-1] (unit length). */
        struct { int first, count; } poly;
        /* a x² + b y² + c z² + d xy + e xz + f yz + g x + h y + i z + j = 0
         * (coef[0..9] = a..j); the solid is where the left side is < 0,
         * clipped to the box lo..hi */
        struct { double coef[10]; vec3 lo, hi; } quadric;
        /* scene.planes[first .. first+count-1]; the solid is where every
         * n·p <= d holds */
        struct { int first, count; } polyhedron;
        /* the circle of radius R around `center` in the plane normal to the
         * unit `axis`, swept by a disc of radius r (R > 0, r > 0) */
        struct { vec3 center, axis; double R, r; } torus;
        /* scene.balls[first .. first+count-1]; the surface is where the
         * summed field equals threshold (> 0); the solid where it exceeds it */
        struct { int first, count; double threshold; } blob;
        /* control points scene.verts[first .. first+15], row by row:
         * P(u, v) = Σ B_i(u) B_j(v) verts[first + 4 i + j] */
        struct { int first; } bezier;
        /* two operand primitives (solids, marked in_csg) */
        struct { csg_op op; int left, right; } csg;
    } u;
    /* An operand of a CSG node: it is intersected only through its node. */
    bool in_csg;
    /* Stage 11's `move dx dy dz` right before the primitive: it moves by
     * `motion` over the shutter, being at its file position + time x motion
     * at time time in [0, 1).  Zero: it stands still.  Every triangle of a
     * `gltf` line gets the line's motion; a csg node gets it, its operands
     * none (a ray meets them only through the node, in the node's frame). */
    vec3 motion;
    /* Filled by a lesson's prepare step (not by the reader): the plane
     * n.p + c = 0 through a polygon, with unit n, and the axis dropped for
     * the 2D inside test (the largest component of n). */
    struct { vec3 n; double c; int drop_axis; bool ready; } plane;
} primitive;

/* The extension keywords that are not primitives, by the stage that
 * introduces them: a scene records the first line that uses each, so that
 * an earlier stage can refuse it by name ("scene.nff:3: gloss is introduced
 * in stage 11_distributed"), as it refuses a primitive kind.  Any line with
 * the keyword counts, whatever its numbers (`emit 0 0 0`, `aperture 0`): a
 * stage refuses the keywords it does not know, as it refuses `torus`. */
typedef enum {
    FEATURE_EMIT,         /* `emit` */
    FEATURE_GLOSS,        /* `gloss` */
    FEATURE_TRANSLUCENCY, /* `translucency` */
    FEATURE_APERTURE,     /* `aperture` in the v block */
    FEATURE_FOCUS,        /* `focus` in the v block */
    FEATURE_MOVE,         /* `move` */
    FEATURE_COUNT
} scene_feature;

#define FEATURE_BIT(f) (1u << (f))
/* Everything stage 11_distributed introduces. */
#define FEATURES_11                                                                                       \
    (FEATURE_BIT(FEATURE_EMIT) | FEATURE_BIT(FEATURE_GLOSS) | FEATURE_BIT(FEATURE_TRANSLUCENCY) |         \
     FEATURE_BIT(FEATURE_APERTURE) | FEATURE_BIT(FEATURE_FOCUS) | FEATURE_BIT(FEATURE_MOVE))

typedef struct {
    char path[512];        /* the file the scene came from, for messages */
    int feature_line[FEATURE_COUNT]; /* first line using each feature (scene_feature); 0: unused */
    view view;
    bool has_view;
    vec3 background;       /* NFF `b` */
    double ambient;        /* ambient light intensity (white); not in NFF, default 0.1 */

    light *lights;         int nlights, cap_lights;
    material *materials;   int nmaterials, cap_materials;
    primitive *prims;      int nprims, cap_prims;
    halfspace *planes;     int nplanes, cap_planes;   /* polyhedra */
    blob_ball *balls;      int nballs, cap_balls;     /* blobs */
    vec3 *verts;           /* polygon vertices */
    vec3 *normals;         /* vertex normals, parallel to verts (zero for `p` vertices) */
    int nverts, cap_verts;
} scene;

void scene_init(scene *s);
void scene_free(scene *s);
int scene_add_material(scene *s, material m);
int scene_add_light(scene *s, light l);
int scene_add_prim(scene *s, primitive p);
/* Appends one vertex with its normal (pass a zero normal for `p`). */
int scene_add_vertex(scene *s, vec3 p, vec3 n);
int scene_add_halfspace(scene *s, halfspace h);
int scene_add_ball(scene *s, blob_ball b);

vec3 scene_light_color(const scene *s, int i);
int scene_check_kinds(const scene *s, unsigned allowed, char *err, size_t errlen);
int scene_check_features(const scene *s, unsigned allowed, char *err, size_t errlen);
const char *prim_kind_name(prim_kind k);
const char *prim_kind_stage(prim_kind k);
const char *scene_feature_name(scene_feature f);
const char *scene_feature_stage(scene_feature f);

/* ---------------------------------------------------------------- bounds
 *
 * What box holds a primitive is taught by the lesson of its kind (the slide
 * "Bounding Volumes"): stage 02's bounds.c for the kinds of plain NFF, stage
 * 07's surface lessons for the rest (quadric_bounds, torus_bounds, ...).
 * Each such lesson tells the scene model how to bound its kinds when a
 * program links it (SCENE_KIND_BOUNDS), so the box of a whole scene can be
 * asked here, by stage 04's shadow bias as by stage 07's acceleration
 * items, for whatever kinds the stage at hand teaches; a kind without
 * bounds is a program error (stage_load refuses kinds a stage does not
 * teach).
 *
 *   scene_bounds_fn        widens [*lo, *hi] to hold primitive `index` of s:
 *                          an infinite box when it is unbounded, nothing
 *                          when it can never be hit
 *   scene_set_kind_bounds(k, fn)   the bounds of kind k are fn's
 *   SCENE_KIND_BOUNDS(k, fn)       in a lesson file: calls
 *                          scene_set_kind_bounds(k, fn) when the program
 *                          starts, before main (a constructor)
 *   scene_bounds(s, lo, hi)        the box of everything in the scene (empty
 *                          scene: lo > hi); a CSG node adds nothing of its
 *                          own, its operands being primitives too
 *   scene_prim_bounds(s, i, lo, hi)   the box of primitive i alone (empty:
 *                          lo > hi)
 *   scene_box_add_ball(lo, hi, c, r)  widens [*lo, *hi] to hold the ball of
 *                          radius r around c (r = 0: the point c)
 *   scene_halfspace_box(h, n, lo, hi)
 *        widens [*lo, *hi] to hold the vertices of the intersection of the
 *        half-spaces h[0 .. n-1] (n·p <= d, normals of any length): nothing
 *        when it is empty; false when it is unbounded (or may be: the
 *        normals do not span R³), the box then holding what it found.  The
 *        reader refuses a polyhedron that is empty or unbounded (it must be a
 *        solid, whatever stage reads the file) by this, and stage 07's
 *        polyhedron_bounds is its box.
 */
typedef void (*scene_bounds_fn)(const scene *s, int index, vec3 *lo, vec3 *hi);
void scene_set_kind_bounds(prim_kind k, scene_bounds_fn fn);
#define SCENE_KIND_BOUNDS(k, fn)                                                                          \
    __attribute__((constructor)) static void scene_kind_bounds_##fn##_##k(void)                           \
    {                                                                                                      \
        scene_set_kind_bounds(k, fn);                                                                      \
    }
void scene_bounds(const scene *s, vec3 *lo, vec3 *hi);
void scene_prim_bounds(const scene *s, int index, vec3 *lo, vec3 *hi);
bool scene_halfspace_box(const halfspace *h, int n, vec3 *lo, vec3 *hi);

static inline void scene_box_add_ball(vec3 *lo, vec3 *hi, vec3 c, double r)
{
    vec3 e = v3(r, r, r);
    *lo = v3_min(*lo, v3_sub(c, e));
    *hi = v3_max(*hi, v3_add(c, e));
}

#endif
