/* nff.h · reader for Eric Haines' Neutral File Format (NFF)
 *
 * Reads the whole format: `v` (from, at, up, angle, hither, resolution lines),
 * `b`, `l` (with optional colour), `f`, `c`, `s`, `p`, `pp` and `#` comments,
 * into a `scene` (scene.h).  Tokens are separated by any white space, so a
 * cone written on one line (as the SPD generators do) or on three (as the
 * format's description does) reads the same.  Files whose name ends in `.xz`
 * are decompressed on the fly (liblzma), so the SPD files load as they are.
 *
 * Extension keywords of stage 07_surfaces (scenes/README.md gives the
 * syntax): `quadric`, `box` and `polyhedron` (both PRIM_POLYHEDRON, with
 * unit normals in scene.planes), `torus` (unit axis), `blob` (balls in
 * scene.balls), `bezier` (16 control points in scene.verts) and `csg OP A B`
 * in prefix notation: the operands are added first, marked in_csg, then the
 * node that refers to them by index.  Every primitive takes the current `f`.
 *
 * Extension keywords of stage 11_distributed: `emit r g b`, `gloss g` and
 * `translucency g` change the current material (material.emit, .gloss,
 * .translucency; a copy of it once a primitive has it, NFF's default white
 * before any `f`); `aperture a` and `focus d` are items of the `v` block
 * (view.aperture, view.focus); `move dx dy dz` gives the primitive right
 * after it a motion (primitive.motion: every triangle of a `gltf` line, the
 * node of a `csg`).  The first line that uses each is in scene.feature_line,
 * so that earlier stages can refuse them (scene_check_features).
 *
 * Every malformed input is refused with one message "path:line: what is
 * wrong" written into `err`; nothing is printed, nothing is left allocated
 * in `out` (it is freed), and the function returns non-zero.  Checked:
 * unknown keywords, too few or too many numbers, tokens that are not
 * numbers, NaN or Inf, radii <= 0 (cones: both radii negative mean
 * inside-out, mixed signs and two zero radii are refused), polygons of fewer
 * than 3 vertices, zero-length patch normals, degenerate views (from == at,
 * up parallel to the view direction, angle outside (0, 180)), resolution
 * <= 0 or above SCENE_MAX_RES, empty or truncated files, missing files, a
 * file without a `v` block.  For stage 07's keywords: a quadric with a .. i
 * all zero, a box or quadric box with min >= max, a polyhedron of fewer than
 * 4 or more than 1000 half-spaces, with a zero normal, or that is empty,
 * unbounded or reaches beyond 1e30 (decided from its vertices, scene.c); a
 * zero torus axis, R or r <= 0; a blob threshold <= 0, 0 or more than 10000
 * balls, a radius <= 0 or a strength of 0; a Bézier patch whose 16 points
 * are one; a csg whose operation is not union, intersection or difference,
 * whose operands are not two solids (s, quadric, box, polyhedron, torus,
 * csg), that holds an `f`, or that nests deeper than 64.  For stage 11's:
 * a negative emitted radiance, gloss, translucency or aperture, a focus <= 0,
 * an emitting material on a kind other than a sphere, polygon, patch or glTF
 * triangle (named with the line of its `emit`), `emit`, `gloss`,
 * `translucency` or `move` inside a csg, `aperture` or `focus` twice, a
 * `move` before nothing (the end of the file, or a keyword that is not a
 * primitive), two `move`s before one primitive.
 *
 *   nff_parse(text, len, name, out, err, errlen)
 *        parse NFF held in memory; `name` is used in messages (and stored in
 *        out->path).  Returns 0 on success.
 *   nff_load(path, out, err, errlen)
 *        read the file (or `.xz` file) at path and parse it.  Returns 0 on
 *        success.
 */
#ifndef RT_NFF_H
#define RT_NFF_H

#include <stddef.h>

#include "scene.h"

int nff_parse(const char *text, size_t len, const char *name, scene *out, char *err, size_t errlen);
int nff_load(const char *path, scene *out, char *err, size_t errlen);

#endif
