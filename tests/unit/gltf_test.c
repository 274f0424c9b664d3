/* gltf_test.c · tests for the glTF reader (common/gltf.cc through gltf.h)
 *
 * The models in tests/gltf/ are written by tests/gltf/make-models with numbers
 * chosen so that results can be checked exactly: rotations whose matrices hold
 * only 0 and ±1, integer scales.  Accepted files are checked value by value;
 * refused ones for their exact message (it is what a student sees) and for
 * leaving nothing allocated.  tinygltf's own test files are read from
 * $GLTF_PEER_DIR (default ../shared/gltf-peer) and skipped when absent.
 * Run from the repository root (paths such as tests/gltf/ are relative to it).
 */
#include <criterion/criterion.h>

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include "gltf.h"

#define DIR "tests/gltf/"

/* Loads a file that must be accepted; the caller frees s. */
static void accept(const char *path, gltf_scene *s)
{
    char err[512];
    int rc = gltf_load(path, s, err, sizeof err);
    cr_assert_eq(rc, 0, "refused: %s", err);
    cr_assert_str_eq(err, "");
}

static bool is_zeroed(const gltf_scene *s)
{
    gltf_scene zero;
    memset(&zero, 0, sizeof zero);
    return memcmp(s, &zero, sizeof zero) == 0;
}

/* Loads a file that must be refused with exactly "path: message". */
static void refuse(const char *path, const char *message)
{
    gltf_scene s;
    char err[512], expected[512];
    int rc = gltf_load(path, &s, err, sizeof err);
    cr_assert_neq(rc, 0, "%s accepted", path);
    snprintf(expected, sizeof expected, "%s: %s", path, message);
    cr_assert_str_eq(err, expected);
    cr_assert(is_zeroed(&s), "a refused scene keeps something");
}

/* The same for glTF JSON held in memory, named "t.gltf", no external files. */
static int parse(const char *json, gltf_scene *s, char *err, size_t errlen)
{
    return gltf_parse(json, strlen(json), "t.gltf", NULL, s, err, errlen);
}

static void refuse_json(const char *json, const char *message)
{
    gltf_scene s;
    char err[512], expected[512];
    int rc = parse(json, &s, err, sizeof err);
    cr_assert_neq(rc, 0, "accepted:\n%s", json);
    snprintf(expected, sizeof expected, "t.gltf: %s", message);
    cr_assert_str_eq(err, expected, "--- input:\n%s", json);
    cr_assert(is_zeroed(&s));
}

static void assert3(const double *v, double x, double y, double z)
{
    cr_assert(v[0] == x && v[1] == y && v[2] == z, "(%.17g %.17g %.17g) != (%.17g %.17g %.17g)", v[0], v[1], v[2],
              x, y, z);
}

/* The unit normal of triangle i from its corners' winding. */
static void face_normal(const gltf_scene *s, int i, double n[3])
{
    const double *p = s->positions + 9 * i;
    double a[3] = {p[3] - p[0], p[4] - p[1], p[5] - p[2]}, b[3] = {p[6] - p[0], p[7] - p[1], p[8] - p[2]};
    n[0] = a[1] * b[2] - a[2] * b[1];
    n[1] = a[2] * b[0] - a[0] * b[2];
    n[2] = a[0] * b[1] - a[1] * b[0];
    double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int k = 0; k < 3; k++)
        n[k] /= len;
}

/* A minimal valid document around `rest` (which starts with a comma). */
#define DOC(rest) "{\"asset\": {\"version\": \"2.0\"}" rest "}"

/* ------------------------------------------------------------ accepted: our models */

/* The cube's node: T = (10, 20, 30), R = 120° about (1,1,1) taking (x, y, z)
 * to (z, x, y), S = (2, 3, 4); so a corner p goes to (4 pz, 2 px, 3 py) + T
 * and a face normal along +x (scaled by 1/S, then rotated) to +y. */
static void cube_point(double x, double y, double z, double out[3])
{
    out[0] = 4 * z + 10;
    out[1] = 2 * x + 20;
    out[2] = 3 * y + 30;
}

Test(gltf, indexed_cube_with_trs_node_is_transformed_exactly)
{
    gltf_scene s;
    accept(DIR "ok_cube.gltf", &s);
    cr_assert_eq(s.ntriangles, 12);
    assert3(s.bounds_lo, 6, 18, 27);
    assert3(s.bounds_hi, 14, 22, 33);

    /* Triangle 0 is the +x face's first: corners (1,-1,-1), (1,1,-1), (1,1,1). */
    double e[3];
    cube_point(1, -1, -1, e);
    assert3(s.positions + 0, e[0], e[1], e[2]);
    cube_point(1, 1, -1, e);
    assert3(s.positions + 3, e[0], e[1], e[2]);
    cube_point(1, 1, 1, e);
    assert3(s.positions + 6, e[0], e[1], e[2]);
    for (int c = 0; c < 3; c++)
        assert3(s.normals + 3 * c, 0, 1, 0);

    /* Faces in the file's order +x, -x, +y, -y, +z, -z map to +y, -y, +z, -z, +x, -x;
     * every vertex normal is unit, exact, and agrees with the winding. */
    const double world[6][3] = {{0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-1, 0, 0}};
    for (int i = 0; i < 12; i++) {
        const double *w = world[i / 2];
        double f[3];
        face_normal(&s, i, f);
        for (int c = 0; c < 3; c++)
            assert3(s.normals + 9 * i + 3 * c, w[0], w[1], w[2]);
        assert3(f, w[0], w[1], w[2]);
        assert3(s.base_color + 3 * i, 0.8, 0.4, 0.2);
    }
    cr_assert_eq(s.has_camera, 0);
    cr_assert_eq(s.nlights, 0);
    cr_assert(s.light_pos == NULL && s.light_color == NULL);
    cr_assert_eq(s.ndegenerate, 0);
    cr_assert_str_eq(s.warning, "");
    gltf_free(&s);
    cr_assert(is_zeroed(&s));
}

Test(gltf, non_indexed_triangle_gets_its_face_normal_and_white)
{
    gltf_scene s;
    accept(DIR "ok_triangle.gltf", &s);
    cr_assert_eq(s.ntriangles, 1);
    assert3(s.positions + 0, 0, 0, 0);
    assert3(s.positions + 3, 1, 0, 0);
    assert3(s.positions + 6, 0, 1, 0);
    for (int c = 0; c < 3; c++)
        assert3(s.normals + 3 * c, 0, 0, 1);
    assert3(s.base_color, 1, 1, 1);
    assert3(s.bounds_lo, 0, 0, 0);
    assert3(s.bounds_hi, 1, 1, 0);
    /* its second primitive is drawn as LINES */
    cr_assert_eq(s.nskipped_primitives, 1);
    cr_assert_str_eq(s.warning, DIR "ok_triangle.gltf: 1 primitive(s) not made of TRIANGLES skipped");
    gltf_free(&s);
}

Test(gltf, first_perspective_camera_in_world_space)
{
    gltf_scene s;
    accept(DIR "ok_camera.gltf", &s);
    cr_assert_eq(s.has_camera, 1);
    /* parent at z = -5, camera 1 up and turned 180° about +y: it looks down +z */
    assert3(s.cam_from, 0, 1, -5);
    assert3(s.cam_at, 0, 1, -4);
    assert3(s.cam_up, 0, 1, 0);
    cr_assert_float_eq(s.cam_yfov_deg, 0.5 * 180 / 3.14159265358979323846, 1e-12);
    cr_assert_eq(s.cam_aspect, 1.5);
    cr_assert_eq(s.cam_znear, 0.25);
    /* the orthographic camera before it is skipped, the perspective one after it ignored */
    cr_assert_eq(s.nskipped_cameras, 1);
    /* the parent's mesh is there too */
    cr_assert_eq(s.ntriangles, 1);
    assert3(s.positions + 3, 1, 0, -5);
    gltf_free(&s);
}

Test(gltf, point_lights_colour_times_intensity_others_skipped)
{
    gltf_scene s;
    accept(DIR "ok_lights.gltf", &s);
    cr_assert_eq(s.ntriangles, 0);
    cr_assert(s.positions == NULL && s.normals == NULL && s.base_color == NULL);
    assert3(s.bounds_lo, 0, 0, 0);
    assert3(s.bounds_hi, 0, 0, 0);
    cr_assert_eq(s.nlights, 2);
    assert3(s.light_pos, 1, 2, 3);
    assert3(s.light_color, 4, 2, 1);
    /* the second point light has no colour (white) and sits under the first's node */
    assert3(s.light_pos + 3, 1, 2, 4);
    assert3(s.light_color + 3, 2, 2, 2);
    cr_assert_eq(s.nskipped_lights, 2);
    cr_assert_str_eq(s.warning, DIR "ok_lights.gltf: 2 spot or directional light(s) skipped");
    gltf_free(&s);
}

Test(gltf, two_level_hierarchy_composes_parent_times_child)
{
    gltf_scene s;
    accept(DIR "ok_hierarchy.gltf", &s);
    cr_assert_eq(s.ntriangles, 2);
    /* the parent (scale 2, then x + 1) first: its own instance of the mesh */
    assert3(s.positions + 0, 1, 0, 0);
    assert3(s.positions + 3, 3, 0, 0);
    assert3(s.positions + 6, 1, 2, 0);
    /* the child: 90° about +z and up by 1 (a matrix), then the parent's transform */
    assert3(s.positions + 9, 1, 2, 0);
    assert3(s.positions + 12, 1, 4, 0);
    assert3(s.positions + 15, -1, 2, 0);
    for (int c = 0; c < 6; c++)
        assert3(s.normals + 3 * c, 0, 0, 1);
    assert3(s.bounds_lo, -1, 0, 0);
    assert3(s.bounds_hi, 3, 4, 0);
    gltf_free(&s);
}

Test(gltf, normals_use_the_inverse_transpose)
{
    gltf_scene s;
    accept(DIR "ok_slanted.gltf", &s);
    cr_assert_eq(s.ntriangles, 1);
    assert3(s.positions + 3, 0, 2, 0);
    assert3(s.positions + 6, 0, 0, 4);
    /* x + y + z = 1 scaled by (1, 2, 4) is x + y/2 + z/4 = 1: normal (4, 2, 1) / sqrt(21) */
    double f[3], r = sqrt(21);
    face_normal(&s, 0, f);
    for (int c = 0; c < 3; c++) {
        const double *n = s.normals + 3 * c;
        cr_assert(fabs(n[0] - 4 / r) < 1e-15 && fabs(n[1] - 2 / r) < 1e-15 && fabs(n[2] - 1 / r) < 1e-15,
                  "normal (%.17g %.17g %.17g)", n[0], n[1], n[2]);
        cr_assert(fabs(n[0] - f[0]) < 1e-15 && fabs(n[1] - f[1]) < 1e-15 && fabs(n[2] - f[2]) < 1e-15);
    }
    gltf_free(&s);
}

Test(gltf, mirroring_node_keeps_triangles_counter_clockwise)
{
    gltf_scene s;
    accept(DIR "ok_mirrored.gltf", &s);
    cr_assert_eq(s.ntriangles, 1);
    /* x -> -x flips the winding; the reader swaps the last two corners back */
    assert3(s.positions + 0, 0, 0, 0);
    assert3(s.positions + 3, 0, 1, 0);
    assert3(s.positions + 6, -1, 0, 0);
    double f[3];
    face_normal(&s, 0, f);
    assert3(f, 0, 0, 1);
    for (int c = 0; c < 3; c++)
        assert3(s.normals + 3 * c, 0, 0, 1);
    gltf_free(&s);
}

Test(gltf, external_bin_beside_the_file_is_read)
{
    gltf_scene s;
    accept(DIR "ok_external.gltf", &s);
    cr_assert_eq(s.ntriangles, 1);
    assert3(s.positions + 3, 1, 0, 0);
    gltf_free(&s);
}

Test(gltf, glb_with_interleaved_vertices_and_byte_indices)
{
    gltf_scene s;
    accept(DIR "ok_quad.glb", &s);
    cr_assert_eq(s.ntriangles, 2);
    assert3(s.positions + 0, 0, 0, -1);
    assert3(s.positions + 3, 2, 0, -1);
    assert3(s.positions + 6, 2, 2, -1);
    assert3(s.positions + 15, 0, 2, -1);
    for (int c = 0; c < 6; c++)
        assert3(s.normals + 3 * c, 0, 0, 1);
    assert3(s.base_color, 0.25, 0.5, 1);
    assert3(s.base_color + 3, 0.25, 0.5, 1);
    assert3(s.bounds_lo, 0, 0, -1);
    assert3(s.bounds_hi, 2, 2, -1);
    cr_assert_eq(s.nskipped_primitives, 1); /* the POINTS primitive */
    gltf_free(&s);
}

/* ------------------------------------------------------------ accepted: in memory */

Test(gltf, without_scenes_every_root_node_is_drawn)
{
    /* two roots with a camera each: the first in index order wins */
    gltf_scene s;
    char err[512];
    int rc = parse(DOC(", \"nodes\": [{\"children\": [1]}, {\"camera\": 0, \"translation\": [0, 0, 9]},"
                       "  {\"camera\": 0}],"
                       "\"cameras\": [{\"type\": \"perspective\", \"perspective\": {\"yfov\": 1, \"znear\": 1}}]"),
                   &s, err, sizeof err);
    cr_assert_eq(rc, 0, "%s", err);
    cr_assert_eq(s.has_camera, 1);
    assert3(s.cam_from, 0, 0, 9);
    assert3(s.cam_at, 0, 0, 8);
    cr_assert_eq(s.cam_aspect, 0); /* not given */
    gltf_free(&s);
}

Test(gltf, free_is_safe_on_zeroed_and_null)
{
    gltf_scene s;
    memset(&s, 0, sizeof s);
    gltf_free(&s);
    gltf_free(NULL);
    cr_assert(is_zeroed(&s));
}

Test(gltf, err_may_be_null)
{
    gltf_scene s;
    cr_assert_neq(gltf_load(DIR "no-such.gltf", &s, NULL, 0), 0);
    cr_assert(is_zeroed(&s));
}

/* ------------------------------------------------------------ refused: our models */

Test(gltf, missing_file)
{
    refuse(DIR "no-such.gltf", "cannot open: No such file or directory");
}

Test(gltf, malformed_json)
{
    refuse(DIR "bad_malformed.gltf", "[json.exception.parse_error.101] parse error at line 2, column 1: syntax error "
                                     "while parsing array - unexpected end of input; expected ']'");
}

Test(gltf, buffer_shorter_than_its_byte_length)
{
    refuse(DIR "bad_short_buffer.gltf", "Failed to decode 'uri' : data:application/octet-stream;base64,"
                                        "AAAAAAAAAAAAAAAA... in Buffer (not base64, or not byteLength bytes long)");
    refuse(DIR "bad_short_bin.gltf", "File size mismatch : " DIR "ok_external.bin, requestedBytes 76, but got 72");
}

Test(gltf, index_past_the_vertex_count)
{
    refuse(DIR "bad_index_out_of_range.gltf",
           "meshes[0].primitives[0].indices: index 1 is 3, past the last of 3 vertices");
}

Test(gltf, accessor_past_its_buffer_view)
{
    refuse(DIR "bad_accessor_past_view.gltf",
           "meshes[0].primitives[0].attributes.POSITION: accessor 0 (4 elements of 12 bytes, stride 12, from byte 0) "
           "runs past the end of bufferViews[0] (36 bytes)");
}

Test(gltf, float_indices_and_integer_positions)
{
    refuse(DIR "bad_float_indices.gltf", "meshes[0].primitives[0].indices: accessor 2 is float SCALAR; it must be "
                                         "unsigned byte, short or int SCALAR");
    refuse(DIR "bad_short_positions.gltf", "meshes[0].primitives[0].attributes.POSITION: accessor 0 is unsigned "
                                           "short VEC3; it must be float VEC3");
}

Test(gltf, nan_position)
{
    refuse(DIR "bad_nan_position.gltf", "meshes[0].primitives[0].attributes.POSITION: vertex 0 is NaN or Inf");
}

Test(gltf, node_cycle_two_parents_and_absurd_depth)
{
    refuse(DIR "bad_node_cycle.gltf", "the nodes form a cycle through nodes[0]");
    refuse(DIR "bad_two_parents.gltf", "nodes[2] has two parents, nodes[0] and nodes[1]");
    refuse(DIR "bad_too_deep.gltf", "the node tree is deeper than 1000 levels (at nodes[1000])");
}

Test(gltf, absurd_triangle_count)
{
    refuse(DIR "bad_too_many_triangles.gltf", "the scene flattens to more than 50000000 triangles");
}

/* Each of these names a file that exists (tests/nff/ok_minimal.nff,
 * /etc/passwd); the message proves the URI was refused, not missed. */
Test(gltf, uri_outside_the_folder)
{
    refuse(DIR "bad_uri_outside.gltf",
           "URI '../nff/ok_minimal.nff' leaves the scene's folder: only files inside it are read");
    refuse(DIR "bad_uri_encoded_dots.gltf",
           "URI '../nff/ok_minimal.nff' leaves the scene's folder: only files inside it are read");
    refuse(DIR "bad_uri_absolute.gltf", "URI '/etc/passwd' is an absolute path: only files inside the scene's "
                                        "folder are read");
    refuse(DIR "bad_uri_file_scheme.gltf", "URI 'file:///etc/passwd' has a scheme: only data: URIs and files inside "
                                           "the scene's folder are read");
}

/* ------------------------------------------------------------ refused: in memory */

Test(gltf, external_file_without_a_folder)
{
    refuse_json(DOC(", \"buffers\": [{\"uri\": \"x.bin\", \"byteLength\": 4}]"),
                "external file 'x.bin' requested, but only data: URIs are read here");
}

Test(gltf, image_uri_outside_the_folder_is_refused_although_textures_are_ignored)
{
    gltf_scene s;
    char err[512];
    const char *json = DOC(", \"images\": [{\"uri\": \"../../etc/passwd\"}]");
    cr_assert_neq(gltf_parse(json, strlen(json), "t.gltf", "tests/gltf", &s, err, sizeof err), 0);
    cr_assert_str_eq(err, "t.gltf: URI '../../etc/passwd' leaves the scene's folder: only files inside it are read");
}

Test(gltf, empty_and_truncated_input)
{
    refuse_json("", "JSON string too short.");
    gltf_scene s;
    char err[512];
    unsigned char glb[24];
    FILE *f = fopen(DIR "ok_quad.glb", "rb");
    cr_assert(f && fread(glb, 1, sizeof glb, f) == sizeof glb);
    fclose(f);
    cr_assert_neq(gltf_parse(glb, sizeof glb, "t.glb", NULL, &s, err, sizeof err), 0);
    cr_assert(strncmp(err, "t.glb: ", 7) == 0 && strlen(err) > 7, "%s", err);
    cr_assert(is_zeroed(&s));
}

Test(gltf, deeply_nested_json_is_refused_before_tinygltf_recurses)
{
    enum { DEPTH = 100000 };
    size_t n = 64 + 2 * DEPTH;
    char *json = malloc(n);
    cr_assert(json);
    int k = sprintf(json, "{\"asset\": {\"version\": \"2.0\"}, \"extras\": ");
    memset(json + k, '[', DEPTH);
    memset(json + k + DEPTH, ']', DEPTH);
    strcpy(json + k + 2 * DEPTH, "}");
    refuse_json(json, "JSON nested deeper than 128 levels");
    free(json);
}

Test(gltf, indices_out_of_range_in_the_document)
{
    refuse_json(DOC(", \"scene\": 1, \"scenes\": [{\"nodes\": []}]"), "scene 1 does not exist (the file has 1)");
    refuse_json(DOC(", \"scenes\": [{\"nodes\": [3]}], \"nodes\": [{}]"),
                "scenes[0].nodes: node 3 does not exist (the file has 1)");
    refuse_json(DOC(", \"nodes\": [{\"children\": [5]}]"), "nodes[0].children: node 5 does not exist (the file has 1)");
    refuse_json(DOC(", \"nodes\": [{\"children\": [0]}]"), "nodes[0] is its own child (a node cycle)");
    refuse_json(DOC(", \"scenes\": [{\"nodes\": [1]}], \"nodes\": [{\"children\": [1]}, {}]"),
                "scenes[0].nodes lists nodes[1], which is a child of nodes[0]");
    refuse_json(DOC(", \"scenes\": [{\"nodes\": [0, 0]}], \"nodes\": [{}]"), "the scene reaches nodes[0] twice");
    refuse_json(DOC(", \"nodes\": [{\"mesh\": 2}]"), "nodes[0]: mesh 2 does not exist (the file has 0)");
    refuse_json(DOC(", \"nodes\": [{\"camera\": 0}]"), "nodes[0]: camera 0 does not exist (the file has 0)");
    refuse_json(DOC(", \"nodes\": [{\"extensions\": {\"KHR_lights_punctual\": {\"light\": 0}}}]"),
                "nodes[0]: light 0 does not exist (the file has 0)");
    refuse_json(DOC(", \"nodes\": [{\"mesh\": 0}],"
                    "\"meshes\": [{\"primitives\": [{\"attributes\": {\"POSITION\": 0}}]}]"),
                "meshes[0].primitives[0].attributes.POSITION: accessor 0 does not exist (the file has 0)");
    refuse_json(DOC(", \"nodes\": [{\"mesh\": 0}], \"meshes\": [{\"primitives\": [{\"attributes\": {}}]}]"),
                "meshes[0].primitives[0] has no POSITION attribute");
}

/* 48 zero bytes: four vertices at the origin, or 48 byte indices 0 */
#define ZEROS48                                                                                                    \
    "\"buffers\": [{\"byteLength\": 48, \"uri\": \"data:application/octet-stream;base64,"                           \
    "AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA\"}]"
/* one node drawing primitive `prim` over the buffer above with `views` and `accessors` */
#define MESH(views, accessors, prim)                                                                               \
    DOC(", " ZEROS48 ", \"bufferViews\": [" views "], \"accessors\": [" accessors "], \"nodes\": [{\"mesh\": 0}],"   \
        "\"meshes\": [{\"primitives\": [" prim "]}]")
#define VIEW48 "{\"buffer\": 0, \"byteLength\": 48}"
#define VEC3S(n) "{\"bufferView\": 0, \"componentType\": 5126, \"count\": " #n ", \"type\": \"VEC3\"}"

Test(gltf, bad_buffer_views_and_accessors)
{
    refuse_json(MESH("{\"buffer\": 0, \"byteOffset\": 40, \"byteLength\": 12}", VEC3S(1),
                     "{\"attributes\": {\"POSITION\": 0}}"),
                "bufferViews[0] (bytes 40 + 12) runs past the end of buffer 0 (48 bytes)");
    refuse_json(MESH("{\"buffer\": 0, \"byteLength\": 48, \"byteStride\": 4}", VEC3S(3),
                     "{\"attributes\": {\"POSITION\": 0}}"),
                "bufferViews[0]: byteStride 4 is less than the 12 bytes of accessor 0's elements");
    refuse_json(MESH(VIEW48, "{\"bufferView\": 0, \"byteOffset\": 40, \"componentType\": 5126, \"count\": 1, "
                             "\"type\": \"VEC3\"}",
                     "{\"attributes\": {\"POSITION\": 0}}"),
                "meshes[0].primitives[0].attributes.POSITION: accessor 0 (1 elements of 12 bytes, stride 12, from "
                "byte 40) runs past the end of bufferViews[0] (48 bytes)");
    refuse_json(MESH(VIEW48, "{\"bufferView\": 0, \"componentType\": 5126, \"count\": 4, \"type\": \"VEC3\", "
                             "\"sparse\": {\"count\": 1, \"indices\": {\"bufferView\": 0, \"componentType\": 5125}, "
                             "\"values\": {\"bufferView\": 0}}}",
                     "{\"attributes\": {\"POSITION\": 0}}"),
                "meshes[0].primitives[0].attributes.POSITION: accessor 0 is sparse, which this reader does not "
                "support");
}

Test(gltf, bad_primitives)
{
    refuse_json(MESH(VIEW48, VEC3S(4), "{\"attributes\": {\"POSITION\": 0}}"),
                "meshes[0].primitives[0]: 4 vertices do not make whole triangles (not a multiple of 3)");
    refuse_json(MESH(VIEW48, VEC3S(3) ", " VEC3S(2), "{\"attributes\": {\"POSITION\": 0, \"NORMAL\": 1}}"),
                "meshes[0].primitives[0]: 2 normals for 3 positions");
    refuse_json(MESH(VIEW48, VEC3S(3), "{\"attributes\": {\"POSITION\": 0}, \"mode\": 9}"),
                "meshes[0].primitives[0]: mode 9 is not a glTF primitive mode (0 to 6)");
    refuse_json(MESH(VIEW48, VEC3S(3), "{\"attributes\": {\"POSITION\": 0}, \"material\": 0}"),
                "meshes[0].primitives[0]: material 0 does not exist (the file has 0)");
    const char *json = MESH(VIEW48, VEC3S(3), "{\"attributes\": {\"POSITION\": 0}, \"material\": 0}");
    char *with_material = malloc(strlen(json) + 128);
    cr_assert(with_material);
    strcpy(with_material, json);
    strcpy(with_material + strlen(json) - 1,
           ", \"materials\": [{\"pbrMetallicRoughness\": {\"baseColorFactor\": [1.5, 0, 0, 1]}}]}");
    refuse_json(with_material, "materials[0].pbrMetallicRoughness.baseColorFactor 1.5 is outside [0, 1]");
    free(with_material);
}

Test(gltf, zero_area_triangles_are_dropped_and_counted)
{
    gltf_scene s;
    char err[512];
    int rc = parse(MESH(VIEW48, VEC3S(3), "{\"attributes\": {\"POSITION\": 0}}"), &s, err, sizeof err);
    cr_assert_eq(rc, 0, "%s", err);
    cr_assert_eq(s.ntriangles, 0);
    cr_assert_eq(s.ndegenerate, 1);
    cr_assert_str_eq(s.warning, "t.gltf: 1 zero-area triangle(s) dropped");
    gltf_free(&s);
}

Test(gltf, missing_external_buffer)
{
    gltf_scene s;
    char err[512];
    const char *json = DOC(", \"buffers\": [{\"uri\": \"no-such.bin\", \"byteLength\": 4}]");
    cr_assert_neq(gltf_parse(json, strlen(json), "t.gltf", "tests/gltf", &s, err, sizeof err), 0);
    cr_assert_str_eq(err, "t.gltf: File not found : no-such.bin");
}

/* The flattened scene's arrays are allocated before they are filled: with
 * too little memory the load fails with a message (the allocation's
 * std::bad_alloc is caught).  Criterion runs each test in its own process,
 * so the address-space limit ends with it; not under ASan, whose shadow
 * memory needs the address space. */
#if defined(__SANITIZE_ADDRESS__)
#define UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define UNDER_ASAN 1
#endif
#endif
Test(gltf, out_of_memory_is_a_message)
{
#ifdef UNDER_ASAN
    cr_skip_test("address-space limits do not mix with ASan");
#endif
    /* 300 primitives of 1000 triangles on 40 nodes: 12 million triangles, 2 GB */
    char *json = malloc(64 * 1024);
    cr_assert(json);
    int k = sprintf(json, "{\"asset\": {\"version\": \"2.0\"}, \"buffers\": [{\"byteLength\": 3000, \"uri\": "
                          "\"data:application/octet-stream;base64,");
    memset(json + k, 'A', 4000);
    k += 4000;
    k += sprintf(json + k, "\"}], \"bufferViews\": [{\"buffer\": 0, \"byteLength\": 3000}], \"accessors\": ["
                           "{\"bufferView\": 0, \"componentType\": 5126, \"count\": 3, \"type\": \"VEC3\"},"
                           "{\"bufferView\": 0, \"componentType\": 5121, \"count\": 3000, \"type\": \"SCALAR\"}],"
                           "\"meshes\": [{\"primitives\": [");
    for (int p = 0; p < 300; p++)
        k += sprintf(json + k, "%s{\"attributes\": {\"POSITION\": 0}, \"indices\": 1}", p ? ", " : "");
    k += sprintf(json + k, "]}], \"nodes\": [");
    for (int n = 0; n < 40; n++)
        k += sprintf(json + k, "%s{\"mesh\": 0}", n ? ", " : "");
    sprintf(json + k, "]}");

    struct rlimit limit = {512L << 20, 512L << 20};
    cr_assert_eq(setrlimit(RLIMIT_AS, &limit), 0);
    refuse_json(json, "out of memory");
    free(json);
}

Test(gltf, bad_transforms)
{
    refuse_json(DOC(", \"nodes\": [{\"translation\": [1, 2]}]"), "nodes[0].translation has 2 numbers, not 3");
    refuse_json(DOC(", \"nodes\": [{\"rotation\": [0, 0, 0, 0]}]"),
                "nodes[0].rotation is not a rotation (a zero or huge quaternion)");
    /* JSON cannot write an Inf; the parser refuses one that overflows */
    refuse_json(DOC(", \"nodes\": [{\"scale\": [1, 1e309, 1]}]"),
                "[json.exception.out_of_range.406] number overflow parsing '1e309'");
    refuse_json(DOC(", \"nodes\": [{\"matrix\": [1,0,0,1, 0,1,0,0, 0,0,1,0, 0,0,0,1]}]"),
                "nodes[0].matrix is not affine (its last row is not 0 0 0 1)");
    refuse_json(DOC(", \"nodes\": [{\"scale\": [1e200, 1, 1], \"children\": [1]}, {\"scale\": [1e200, 1, 1]}]"),
                "nodes[1]: the composed transform overflows");
}

Test(gltf, bad_cameras_and_lights)
{
    refuse_json(DOC(", \"nodes\": [{\"camera\": 0}],"
                    "\"cameras\": [{\"type\": \"perspective\", \"perspective\": {\"yfov\": 4, \"znear\": 1}}]"),
                "cameras[0]: yfov 4 is not in (0, pi) radians");
    refuse_json(DOC(", \"nodes\": [{\"camera\": 0, \"scale\": [0, 0, 0]}],"
                    "\"cameras\": [{\"type\": \"perspective\", \"perspective\": {\"yfov\": 1, \"znear\": 1}}]"),
                "nodes[0]: the camera's transform is degenerate (no view direction or up)");
    refuse_json(DOC(", \"nodes\": [{\"extensions\": {\"KHR_lights_punctual\": {\"light\": 0}}}],"
                    "\"extensions\": {\"KHR_lights_punctual\": {\"lights\": ["
                    "  {\"type\": \"point\", \"intensity\": -1}]}}"),
                "lights[0].intensity -1 is not a number >= 0");
    refuse_json(DOC(", \"nodes\": [{\"extensions\": {\"KHR_lights_punctual\": {\"light\": 0}}}],"
                    "\"extensions\": {\"KHR_lights_punctual\": {\"lights\": ["
                    "  {\"type\": \"point\", \"color\": [1, 1]}]}}"),
                "lights[0].color has 2 numbers, not 3");
    refuse_json(DOC(", \"nodes\": [{\"extensions\": {\"KHR_lights_punctual\": {}}}]"),
                "nodes[0].extensions.KHR_lights_punctual has no light index");
}

Test(gltf, unsupported_required_extension)
{
    refuse_json(DOC(", \"extensionsRequired\": [\"KHR_draco_mesh_compression\"]"),
                "requires the extension KHR_draco_mesh_compression, which this reader does not support");
}

/* ------------------------------------------------------------ tinygltf's own test files */

static const char *peer_dir(void)
{
    const char *dir = getenv("GLTF_PEER_DIR");
    dir = dir && *dir ? dir : "../shared/gltf-peer";
    struct stat st;
    if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode))
        return NULL;
    return dir;
}

static void peer_path(char *out, size_t n, const char *file)
{
    const char *dir = peer_dir();
    if (!dir)
        cr_skip_test("GLTF_PEER_DIR %s not found: tinygltf's test files skipped",
                     getenv("GLTF_PEER_DIR") ? getenv("GLTF_PEER_DIR") : "../shared/gltf-peer");
    snprintf(out, n, "%s/%s", dir, file);
}

Test(gltf_peer, valid_models_load)
{
    char path[1024];
    gltf_scene s;

    peer_path(path, sizeof path, "Cube/Cube.gltf"); /* its texture images are absent: ignored */
    accept(path, &s);
    cr_assert_eq(s.ntriangles, 12);
    assert3(s.bounds_lo, -1, -1, -1);
    cr_assert(s.bounds_hi[0] == 1 && s.bounds_hi[1] == 1 && fabs(s.bounds_hi[2] - 1) < 1e-5);
    gltf_free(&s);

    peer_path(path, sizeof path, "box01.glb");
    accept(path, &s);
    cr_assert_eq(s.ntriangles, 12);
    assert3(s.bounds_lo, -0.5, -0.5, -0.5);
    assert3(s.bounds_hi, 0.5, 0.5, 0.5);
    gltf_free(&s);

    peer_path(path, sizeof path, "issue-492.glb"); /* a skin without inverse bind matrices, no mesh */
    accept(path, &s);
    cr_assert_eq(s.ntriangles, 0);
    gltf_free(&s);

    peer_path(path, sizeof path, "regression/zero-sized-bin-chunk-issue-440.glb");
    accept(path, &s);
    cr_assert_eq(s.ntriangles, 1);
    assert3(s.positions + 3, 1, 0, 0);
    assert3(s.base_color, 1, (float)0.9, (float)0.9);
    gltf_free(&s);
}

Test(gltf_peer, malformed_models_are_refused)
{
    static const char *const cases[][2] = {
        {"BoundsChecking/integer-out-of-bounds.gltf", "'byteLength' property is not a positive integer."},
        {"BoundsChecking/invalid-buffer-index.gltf", "image[0] buffer \"1\" not found in the scene."},
        {"BoundsChecking/invalid-buffer-view-index.gltf", "accessor[0] invalid bufferView"},
        {"BoundsChecking/invalid-primitive-indices.gltf", "primitive indices accessor out of bounds"},
        /* tinygltf's own file callbacks throw std::bad_alloc here: its image
         * URI decodes to a NUL, so it reads the folder as a file */
        {"issue-416.gltf", "URI '?AAAQAAA5' contains a control character"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char path[1024];
        peer_path(path, sizeof path, cases[i][0]);
        refuse(path, cases[i][1]);
    }
}
