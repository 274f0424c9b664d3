/* scene_gltf.h · glTF files as scenes (stage 07 onwards)
 *
 *   scene_add_gltf(s, path, material, line, err, errlen)
 *        reads the glTF file at `path` (gltf.h) and appends its triangles to
 *        s as PRIM_MESH primitives (vertex normals kept, world space) with
 *        material `material`, or with a material per base colour when
 *        material < 0; each primitive remembers `line`.  The file's camera
 *        and lights are not used.  Returns 0, or non-zero with "message" in err.
 *   scene_load_gltf(path, out, err, errlen)
 *        a whole scene from a glTF file: its triangles with their base
 *        colours (Kd 0.8, Ks 0.2, Shine 32), its first perspective camera
 *        (else one looking at the model's box from above and in front), its
 *        point lights (colours scaled so the brightest light's intensity is
 *        1: NFF lights do not fall off with distance), else a light at the
 *        eye; 256 pixels wide at the camera's aspect ratio.  Returns 0, or
 *        non-zero with "path: message" in err and nothing left in out.
 */
#ifndef RT_SCENE_GLTF_H
#define RT_SCENE_GLTF_H

#include <stddef.h>

#include "scene.h"

int scene_add_gltf(scene *s, const char *path, int material, int line, char *err, size_t errlen);
int scene_load_gltf(const char *path, scene *out, char *err, size_t errlen);

#endif
