/* gltf.h · glTF 2.0 scenes as plain arrays of world-space triangles
 *
 * A thin C interface over tinygltf (common/gltf.cc, the project's only C++
 * file; link with -ltinygltf -lstdc++, which the Makefile adds).  It reads a
 * `.gltf` (JSON, buffers inline as data: URIs or in files beside it) or a
 * `.glb` (binary; told apart by its first four bytes, not by the name) and
 * flattens the scene into triangles, one camera and point lights, so a
 * lesson never meets a node, an accessor or a C++ type.
 *
 * What is read
 *   - The scene: the file's default `scene`, else scenes[0]; a file without
 *     scenes uses every node that is no node's child, in index order.  The
 *     node tree is walked depth first, parents before children, children in
 *     file order; a node's transform is its `matrix` or T·R·S (translation,
 *     unit quaternion rotation, scale), composed parent × child.
 *   - Every mesh primitive of mode TRIANGLES (4, or no mode), indexed
 *     (unsigned byte, short or int indices) or not.  POSITION (float VEC3) is
 *     required, NORMAL (float VEC3) optional.  Other modes (points, lines,
 *     strips, fans) are skipped and counted.  Textures, skins, morph targets
 *     and animations are ignored: a skinned mesh is drawn in its bind pose
 *     under its node's transform.
 *   - Colour: the material's pbrMetallicRoughness.baseColorFactor (rgb,
 *     linear, alpha dropped) as the diffuse colour; 1,1,1 without a material.
 *   - Camera: the first node in walk order that holds a perspective camera.
 *     glTF cameras look down their local -Z with +Y up; orthographic ones are
 *     skipped.
 *   - Lights: KHR_lights_punctual point lights at their nodes' origins; spot
 *     and directional lights are skipped and counted.
 *
 * Triangles and normals
 *   Positions are transformed by the node's world matrix M, vertex normals by
 *   the inverse transpose of its upper 3×3 and renormalised.  When det M < 0
 *   (a mirroring transform) glTF reverses the winding, so the second and
 *   third vertices are swapped: every triangle comes out counter-clockwise
 *   seen from its front.  A triangle without vertex normals gets its face
 *   normal at all three corners, as does a corner whose normal transforms to
 *   zero length.  Triangles of zero area in world space cannot be hit and
 *   are dropped (counted in `ndegenerate`).
 *
 * What is refused (gltf_load returns non-zero, err holds "path: message",
 * nothing is printed, nothing stays allocated)
 *   missing, unreadable or over-1-GiB files; malformed JSON or GLB; JSON
 *   nested deeper than 128 levels (tinygltf would recurse until the stack
 *   overflows); missing, short or undecodable buffers; any index (node,
 *   mesh, accessor, buffer view, buffer, material, camera, light) out of
 *   range; accessors or buffer views running past what holds them; sparse
 *   accessors or accessors without a buffer view; positions or normals that
 *   are not float VEC3; indices that are not unsigned byte/short/int
 *   scalars, or not below the vertex count; vertex or index counts that are
 *   not a multiple of 3; NORMAL and POSITION of different counts; NaN or Inf
 *   in positions, normals, transforms, colours, cameras or lights (or
 *   positions that overflow after transforming); more than
 *   GLTF_MAX_TRIANGLES triangles in the flattened scene; node cycles, nodes
 *   with two parents or reached twice, trees deeper than GLTF_MAX_DEPTH;
 *   extensionsRequired other than KHR_lights_punctual and
 *   KHR_texture_transform; and external URIs (of buffers or images) that
 *   leave the scene's folder (absolute paths, `..`, any scheme such as
 *   `file:`, control characters): those are refused before anything is read
 *   from them.  Only data: URIs and relative paths below the scene file's
 *   folder are read.
 *
 *   int gltf_load(path, out, err, errlen)
 *        Reads the file at `path` into *out.  Returns 0 on success; on
 *        failure non-zero, with *out zeroed and "path: message" in err
 *        (err may be NULL; errlen is its size in bytes, the message is
 *        truncated to fit).  Never throws and never aborts on bad input:
 *        every C++ exception, std::bad_alloc included, becomes a message.
 *   int gltf_parse(data, len, name, base_dir, out, err, errlen)
 *        The same for a file already in memory (`len` bytes at `data`, JSON
 *        or GLB; not kept after the call).  `name` is used in messages and
 *        warnings; external URIs are resolved inside the folder `base_dir`,
 *        and when base_dir is NULL only data: URIs (and a GLB's own binary
 *        chunk) are allowed.
 *   void gltf_free(s)
 *        Frees the arrays of a scene gltf_load or gltf_parse filled and zeroes
 *        it.  Safe on a zeroed scene and on NULL; gltf_load never needs it
 *        after a failure.
 *
 * Ownership: the arrays of a gltf_scene are malloc'ed by the reader and
 * belong to the caller, who releases them with gltf_free (or free() each).
 * Units are the file's (glTF says metres); angles are degrees.
 */
#ifndef RT_GLTF_H
#define RT_GLTF_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define GLTF_MAX_TRIANGLES 50000000 /* more is refused: 21 doubles (168 bytes) each */
#define GLTF_MAX_DEPTH 1000         /* node tree depth; deeper is refused */

typedef struct {
    /* Triangle i has corners positions[9i .. 9i+8] (x0 y0 z0 x1 y1 z1 x2 y2
     * z2), world space, counter-clockwise from the front.  The three arrays
     * are NULL when ntriangles is 0. */
    int ntriangles;
    double *positions;  /* 9 per triangle */
    double *normals;    /* 9 per triangle: unit vertex normals, world space */
    double *base_color; /* 3 per triangle: baseColorFactor rgb (linear), 1,1,1 without a material */

    /* The first perspective camera, world space: eye, a point one unit along
     * the view direction, the unit up vector (the node's +Y, not forced
     * perpendicular to the view).  All zero when has_camera is 0. */
    int has_camera;
    double cam_from[3], cam_at[3], cam_up[3];
    double cam_yfov_deg; /* vertical field of view, degrees, in (0, 180) */
    double cam_aspect;   /* width / height as the file gives it; 0 when it gives none */
    double cam_znear;    /* near plane distance (the file's znear, before any scale) */

    /* Point lights: light i at light_pos[3i .. 3i+2], world space, with
     * light_color[3i .. 3i+2] = color × intensity (KHR_lights_punctual:
     * linear rgb × candela).  Both NULL when nlights is 0. */
    int nlights;
    double *light_pos;
    double *light_color;

    /* The box around every triangle corner; all zero without triangles. */
    double bounds_lo[3], bounds_hi[3];

    /* What was read but not used: */
    int nskipped_primitives; /* primitive instances whose mode is not TRIANGLES */
    int nskipped_lights;     /* spot, directional or unknown lights placed in the scene */
    int nskipped_cameras;    /* orthographic cameras placed in the scene */
    int ndegenerate;         /* zero-area triangles dropped */
    char warning[256];       /* "path: ..." naming what was skipped; "" when nothing was */
} gltf_scene;

int gltf_load(const char *path, gltf_scene *out, char *err, size_t errlen);
int gltf_parse(const void *data, size_t len, const char *name, const char *base_dir, gltf_scene *out, char *err,
               size_t errlen);
void gltf_free(gltf_scene *s);

#ifdef __cplusplus
}
#endif

#endif
