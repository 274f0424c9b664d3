/* nff_test.c · tests for the NFF reader (common/nff.c) and the scene model
 *
 * Accepted inputs are checked value by value; every refused input is checked
 * for its exit status AND its exact message, line number included, because
 * the message is what a student sees.  The SPD test loads Haines' databases
 * from $SPD_DIR (default ../shared/spd) and is skipped when they are absent.
 * Run from the repository root (paths such as tests/nff/ are relative to it).
 */
#include <criterion/criterion.h>

#include <dirent.h>
#include <lzma.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "nff.h"
#include "scene.h"

/* A complete view on lines 1-7; what a test appends starts on line 8. */
#define VIEW "v\nfrom 0 0 -5\nat 0 0 0\nup 0 1 0\nangle 40\nhither 1\nresolution 64 48\n"

static int parse(const char *text, scene *s, char *err, size_t errlen)
{
    return nff_parse(text, strlen(text), "t.nff", s, err, errlen);
}

/* Parses text that must be accepted; the caller frees s. */
static void accept(const char *text, scene *s)
{
    char err[512];
    int rc = parse(text, s, err, sizeof err);
    cr_assert_eq(rc, 0, "refused: %s\n--- input:\n%s", err, text);
}

/* Parses text that must be refused with exactly `message`. */
static void refuse(const char *text, const char *message)
{
    scene s;
    char err[512];
    int rc = parse(text, &s, err, sizeof err);
    cr_assert_neq(rc, 0, "accepted:\n%s", text);
    cr_assert_str_eq(err, message, "--- input:\n%s", text);
    /* Nothing is left allocated in a refused scene. */
    cr_assert(s.prims == NULL && s.verts == NULL && s.normals == NULL && s.lights == NULL &&
              s.materials == NULL && s.planes == NULL && s.balls == NULL && s.nprims == 0);
}

static void assert_vec(vec3 v, double x, double y, double z)
{
    cr_assert(v.x == x && v.y == y && v.z == z, "(%g %g %g) != (%g %g %g)", v.x, v.y, v.z, x, y, z);
}

/* ------------------------------------------------------------ accepted */

Test(nff, full_view_is_read)
{
    scene s;
    accept(VIEW, &s);
    cr_assert(s.has_view);
    assert_vec(s.view.from, 0, 0, -5);
    assert_vec(s.view.at, 0, 0, 0);
    assert_vec(s.view.up, 0, 1, 0);
    cr_assert_eq(s.view.angle_deg, 40);
    cr_assert_eq(s.view.hither, 1);
    cr_assert_eq(s.view.xres, 64);
    cr_assert_eq(s.view.yres, 48);
    cr_assert_eq(s.nprims, 0);
    cr_assert_str_eq(s.path, "t.nff");
    assert_vec(s.background, 0, 0, 0);
    cr_assert_eq(s.ambient, 0.1);
    scene_free(&s);
}

Test(nff, view_items_in_any_order_and_hither_defaults_to_zero)
{
    scene s;
    accept("v resolution 10 20 angle 30 up 0 0 1 at 1 0 0 from 0 0 0\ns 1 0 0 0.5\n", &s);
    assert_vec(s.view.from, 0, 0, 0);
    assert_vec(s.view.at, 1, 0, 0);
    assert_vec(s.view.up, 0, 0, 1);
    cr_assert_eq(s.view.angle_deg, 30);
    cr_assert_eq(s.view.hither, 0);
    cr_assert_eq(s.view.xres, 10);
    cr_assert_eq(s.view.yres, 20);
    cr_assert_eq(s.nprims, 1);
    scene_free(&s);
}

Test(nff, tiny_up_perpendicular_to_the_view_is_accepted)
{
    /* The parallel test is relative: a short up is fine if it is not along
     * the view direction. */
    scene s;
    accept("v from 0 0 0 at 0 0 1e6 up 1e-8 0 0 angle 40 resolution 8 8\n", &s);
    scene_free(&s);
}

Test(nff, every_keyword)
{
    scene s;
    accept("b 0.1 0.2 0.3\n" VIEW
           "l 1 2 3\n"
           "f 0.5 0.6 0.7 0.8 0.2 30 0.1 1.3\n"
           "c 0 0 0 1 0 2 0 0.5\n"
           "s 1 2 3 4\n"
           "p 3\n0 0 0\n1 0 0\n0 1 0\n"
           "pp 3\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n",
           &s);
    assert_vec(s.background, 0.1, 0.2, 0.3);
    cr_assert_eq(s.nlights, 1);
    assert_vec(s.lights[0].pos, 1, 2, 3);
    cr_assert_eq(s.nmaterials, 1);
    material m = s.materials[0];
    assert_vec(m.color, 0.5, 0.6, 0.7);
    cr_assert(m.kd == 0.8 && m.ks == 0.2 && m.shine == 30 && m.t == 0.1 && m.ior == 1.3);
    cr_assert_eq(s.nprims, 4);
    const primitive *p = s.prims;
    cr_assert_eq(p[0].kind, PRIM_CONE);
    assert_vec(p[0].u.cone.base, 0, 0, 0);
    assert_vec(p[0].u.cone.apex, 0, 2, 0);
    cr_assert(p[0].u.cone.base_r == 1 && p[0].u.cone.apex_r == 0.5 && !p[0].u.cone.inside_out);
    cr_assert_eq(p[1].kind, PRIM_SPHERE);
    assert_vec(p[1].u.sphere.center, 1, 2, 3);
    cr_assert_eq(p[1].u.sphere.radius, 4);
    cr_assert_eq(p[2].kind, PRIM_POLYGON);
    cr_assert(p[2].u.poly.first == 0 && p[2].u.poly.count == 3);
    assert_vec(s.verts[1], 1, 0, 0);
    assert_vec(s.normals[1], 0, 0, 0);
    cr_assert_eq(p[3].kind, PRIM_PATCH);
    cr_assert(p[3].u.poly.first == 3 && p[3].u.poly.count == 3);
    assert_vec(s.normals[4], 0, 0, 1);
    cr_assert_eq(s.nverts, 6);
    /* Each primitive remembers the line of its keyword. */
    cr_assert(p[0].line == 11 && p[1].line == 12 && p[2].line == 13 && p[3].line == 17);
    for (int i = 0; i < 4; i++) {
        cr_assert_eq(p[i].material, 0);
        cr_assert(!p[i].plane.ready);
    }
    scene_free(&s);
}

Test(nff, light_with_and_without_colour)
{
    scene s;
    accept(VIEW "l 1 2 3 0.5 0.25 1\nl 4 5 6\nl 7 8 9 # a comment is no colour\n", &s);
    cr_assert_eq(s.nlights, 3);
    cr_assert(s.lights[0].has_color && !s.lights[1].has_color && !s.lights[2].has_color);
    assert_vec(s.lights[0].color, 0.5, 0.25, 1);
    assert_vec(s.lights[2].pos, 7, 8, 9);
    scene_free(&s);
}

Test(nff, light_colour_rule_is_sqrt_l_over_2l)
{
    scene s;
    accept(VIEW "l 0 0 0\n", &s);
    assert_vec(scene_light_color(&s, 0), 0.5, 0.5, 0.5); /* sqrt(1) / 2 */
    scene_free(&s);

    accept(VIEW "l 0 0 0\nl 1 0 0\nl 2 0 0\nl 3 0 0 0.1 0.2 0.3\n", &s);
    for (int i = 0; i < 3; i++)
        assert_vec(scene_light_color(&s, i), 0.25, 0.25, 0.25); /* sqrt(4) / 8 */
    assert_vec(scene_light_color(&s, 3), 0.1, 0.2, 0.3);
    scene_free(&s);
}

Test(nff, cone_on_one_line_and_on_three_read_the_same)
{
    scene a, b;
    accept(VIEW "c 1 2 3 0.5 4 5 6 0.25\n", &a);
    accept(VIEW "c\n1 2 3 0.5\n4 5 6 0.25\n", &b);
    cr_assert_eq(a.nprims, 1);
    cr_assert_eq(b.nprims, 1);
    cr_assert(memcmp(&a.prims[0].u.cone, &b.prims[0].u.cone, sizeof a.prims[0].u.cone) == 0);
    cr_assert_eq(b.prims[0].line, 8);
    scene_free(&a);
    scene_free(&b);
}

Test(nff, cone_with_negative_radii_is_inside_out)
{
    scene s;
    accept(VIEW "c 0 0 0 -1 0 1 0 -0.5\nc 0 0 0 -1 0 1 0 0\n", &s);
    cr_assert(s.prims[0].u.cone.inside_out && s.prims[1].u.cone.inside_out);
    cr_assert(s.prims[0].u.cone.base_r == 1 && s.prims[0].u.cone.apex_r == 0.5);
    cr_assert(s.prims[1].u.cone.apex_r == 0);
    scene_free(&s);
}

Test(nff, comments_anywhere)
{
    scene s;
    accept("# a scene\n" VIEW "  # indented\ns 0 0 0 1 # after data\ns 0 0 0#glued\n2\n# no newline", &s);
    cr_assert_eq(s.nprims, 2);
    cr_assert_eq(s.prims[1].u.sphere.radius, 2);
    cr_assert_eq(s.prims[1].line, 11);
    scene_free(&s);
}

Test(nff, tabs_and_crlf_are_white_space)
{
    scene s;
    accept("v\r\nfrom\t0 0 -5\r\nat 0 0 0\r\nup 0 1 0\r\nangle 40\r\nresolution 4 4\r\ns 0\t0 0 1\r\n", &s);
    cr_assert_eq(s.nprims, 1);
    cr_assert_eq(s.prims[0].line, 7);
    scene_free(&s);
}

Test(nff, material_applies_to_following_primitives)
{
    scene s;
    accept(VIEW "s 0 0 0 1\n"
                "f 1 0 0 1 0 0 0 1\ns 1 0 0 1\ns 2 0 0 1\n"
                "f 0 1 0 0.5 0.5 10 0 1\np 3\n0 0 0\n1 0 0\n0 1 0\n",
           &s);
    cr_assert_eq(s.nmaterials, 3);
    /* Before any `f`: white, Kd 1, nothing else. */
    material d = s.materials[s.prims[0].material];
    assert_vec(d.color, 1, 1, 1);
    cr_assert(d.kd == 1 && d.ks == 0 && d.shine == 0 && d.t == 0 && d.ior == 1);
    cr_assert_eq(s.prims[1].material, s.prims[2].material);
    assert_vec(s.materials[s.prims[1].material].color, 1, 0, 0);
    assert_vec(s.materials[s.prims[3].material].color, 0, 1, 0);
    cr_assert_neq(s.prims[0].material, s.prims[1].material);
    scene_free(&s);
}

Test(nff, opaque_material_with_ior_zero_gets_ior_one)
{
    /* The SPD generators write "0 0" for T and ior of opaque surfaces. */
    scene s;
    accept(VIEW "f 1 1 1 0.5 0.5 4.8 0 0\ns 0 0 0 1\n", &s);
    cr_assert_eq(s.materials[0].ior, 1);
    scene_free(&s);
}

Test(nff, patch_normals_are_normalised)
{
    scene s;
    accept(VIEW "pp 3\n0 0 0 0 0 2\n1 0 0 3 4 0\n0 1 0 -1e-3 0 0\n", &s);
    assert_vec(s.normals[0], 0, 0, 1);
    cr_assert(fabs(s.normals[1].x - 0.6) < 1e-15 && fabs(s.normals[1].y - 0.8) < 1e-15);
    assert_vec(s.normals[2], -1, 0, 0);
    scene_free(&s);
}

Test(nff, degenerate_polygons_are_accepted)
{
    /* Collinear or repeated vertices: the intersection code never hits them. */
    scene s;
    accept(VIEW "p 3\n0 0 0\n1 1 1\n2 2 2\np 3\n1 1 1\n1 1 1\n1 1 1\n", &s);
    cr_assert_eq(s.nprims, 2);
    scene_free(&s);
}

Test(nff, numbers_read_exactly_as_strtod_reads_them)
{
    static const char *const numbers[] = {
        "0.1", "-0.0310089", "+2", ".5", "5.", "1e-1", "1E+2", "-0", "00012.50", "123456789012345",
        "1234567890123456789", "9007199254740993", "0.30000000000000004", "1e22", "1e23", "4.35e-21",
        "2.55836e-17", "0x1p3", "1e-320", "0.000000000000000000000000001", "8.9e29",
        /* where a fast path goes wrong: 10^23 is not a double; 17 digits
         * do not fit one exactly */
        "1e-23", "483822778.01338157", "0e5000", "1e-5000",
    };
    for (size_t i = 0; i < sizeof numbers / sizeof numbers[0]; i++) {
        char text[256];
        snprintf(text, sizeof text, VIEW "s 0 0 %s 1\n", numbers[i]);
        scene s;
        accept(text, &s);
        double want = strtod(numbers[i], NULL), got = s.prims[0].u.sphere.center.z;
        cr_assert(memcmp(&got, &want, sizeof got) == 0, "%s read as %.17g, strtod says %.17g",
                  numbers[i], got, want);
        scene_free(&s);
    }
}

Test(nff, big_polygon_grows_as_it_reads)
{
    /* 100 000 vertices, so the arrays grow many times. */
    enum { N = 100000 };
    size_t cap = strlen(VIEW) + 16 + (size_t)N * 32;
    char *text = malloc(cap);
    cr_assert_not_null(text);
    size_t n = (size_t)snprintf(text, cap, VIEW "p %d\n", N);
    for (int i = 0; i < N; i++)
        n += (size_t)snprintf(text + n, cap - n, "%d %d 0\n", i % 317, i / 317);
    scene s;
    accept(text, &s);
    cr_assert_eq(s.nverts, N);
    assert_vec(s.verts[N - 1], (N - 1) % 317, (N - 1) / 317, 0);
    scene_free(&s);
    free(text);
}

/* ------------------------------------------------------------ refused: tokens */

Test(nff, unknown_keyword)
{
    refuse(VIEW "sphere 0 0 0 1\n", "t.nff:8: unknown keyword 'sphere'");
}

Test(nff, keywords_are_lower_case)
{
    refuse(VIEW "S 0 0 0 1\n", "t.nff:8: unknown keyword 'S'");
}

Test(nff, too_many_numbers)
{
    refuse(VIEW "s 0 0 0 1 2\n", "t.nff:8: too many numbers for 's' (expects 4)");
}

Test(nff, too_many_numbers_for_a_light_colour_on_the_next_line)
{
    refuse(VIEW "l 1 2 3\n1 1 1\n", "t.nff:9: too many numbers for 'l' (expects 3, or 6 with a colour)");
}

Test(nff, too_many_numbers_for_a_polygon)
{
    refuse(VIEW "p 3\n0 0 0\n1 0 0\n0 1 0 7\n",
           "t.nff:11: too many numbers for 'p' (expects 10: a count, then 3 vertices of 3 numbers)");
}

Test(nff, too_many_numbers_for_a_view_item)
{
    refuse("v\nfrom 0 0 -5 1\nat 0 0 0\n", "t.nff:2: too many numbers for 'from' (expects 3)");
    refuse("v 1\n", "t.nff:1: too many numbers for 'v' (expects 0)");
}

Test(nff, number_before_any_keyword)
{
    refuse("1 2 3\n", "t.nff:1: number '1' where a keyword is expected");
}

Test(nff, too_few_numbers)
{
    refuse(VIEW "s 0 0 0\ns 1 1 1 1\n", "t.nff:9: too few numbers for 's' (expects 4)");
    refuse(VIEW "f 1 1 1 1 0 0 0\ns 0 0 0 1\n", "t.nff:9: too few numbers for 'f' (expects 8)");
    refuse("v\nfrom 0 0 0\nangle\nat 1 1 1\n", "t.nff:4: too few numbers for 'angle' (expects 1)");
}

Test(nff, too_few_numbers_for_a_polygon)
{
    refuse(VIEW "pp 3\n0 0 0 0 0 1\n1 0 0 0 0 1\ns 0 0 0 1\n",
           "t.nff:11: too few numbers for 'pp' (expects 19: a count, then 3 vertices of 6 numbers)");
    refuse(VIEW "p\ns 0 0 0 1\n",
           "t.nff:9: too few numbers for 'p' (expects a vertex count, then 3 numbers a vertex)");
}

Test(nff, truncated_file)
{
    refuse(VIEW "s 0 0\n", "t.nff:8: truncated file: too few numbers for 's' (expects 4)");
    /* The line is the file's last, comments included. */
    refuse(VIEW "s 0 0\n# the end\n\n", "t.nff:10: truncated file: too few numbers for 's' (expects 4)");
    refuse(VIEW "p 4\n0 0 0\n1 0 0", "t.nff:10: truncated file: too few numbers for 'p' "
                                     "(expects 13: a count, then 4 vertices of 3 numbers)");
}

Test(nff, not_a_number)
{
    refuse(VIEW "s 0 0 zero 1\n", "t.nff:8: 'zero' is not a number");
    refuse(VIEW "s 0 0 1.5x 1\n", "t.nff:8: '1.5x' is not a number");
    refuse(VIEW "s 0 0 1,5 1\n", "t.nff:8: '1,5' is not a number");
    refuse(VIEW "s 0 0 1e 1\n", "t.nff:8: '1e' is not a number");
    refuse(VIEW "s 0 0 1e+ 1\n", "t.nff:8: '1e+' is not a number");
    refuse(VIEW "s 0 0 - 1\n", "t.nff:8: '-' is not a number");
}

Test(nff, unprintable_bytes_are_not_echoed)
{
    static const char text[] = VIEW "s 0 0 \001\377 1\n";
    scene s;
    char err[512];
    cr_assert_neq(nff_parse(text, sizeof text - 1, "t.nff", &s, err, sizeof err), 0);
    cr_assert_str_eq(err, "t.nff:8: '?\?' is not a number");
}

Test(nff, nul_byte_is_not_white_space)
{
    static const char text[] = VIEW "s 0 0 0 1\0 2\n";
    scene s;
    char err[512];
    cr_assert_neq(nff_parse(text, sizeof text - 1, "t.nff", &s, err, sizeof err), 0);
    cr_assert_str_eq(err, "t.nff:8: '1?' is not a number");
}

Test(nff, nan_and_inf_are_refused)
{
    refuse(VIEW "s 0 nan 0 1\n", "t.nff:8: 'nan' is not a finite number");
    refuse(VIEW "s 0 0 0 inf\n", "t.nff:8: 'inf' is not a finite number");
    refuse(VIEW "s 0 0 -infinity 1\n", "t.nff:8: '-infinity' is not a finite number");
    refuse(VIEW "s 0 0 1e999 1\n", "t.nff:8: '1e999' is not a finite number");
}

Test(nff, huge_numbers_are_refused)
{
    refuse(VIEW "s 1e31 0 0 1\n", "t.nff:8: '1e31' is out of range (at most 1e30 in magnitude)");
}

Test(nff, long_token_is_cut_in_the_message)
{
    char text[1024];
    snprintf(text, sizeof text, VIEW "s 0 0 0 1.%0300d\n", 0);
    refuse(text, "t.nff:8: '1.00000000000000000000000000000000000000...' is too long for a number "
                 "(302 characters)");
    refuse(VIEW "s 0 0 0 123456789012345678901234567890123456789012345678901234567890x\n",
           "t.nff:8: '1234567890123456789012345678901234567890...' is not a number");
}

/* ------------------------------------------------------------ refused: entities */

Test(nff, sphere_radius_not_positive)
{
    refuse(VIEW "s 0 0 0 0\n", "t.nff:8: sphere radius must be > 0 (got 0)");
    refuse(VIEW "s 0 0 0 -1\n", "t.nff:8: sphere radius must be > 0 (got -1)");
}

Test(nff, polygon_with_fewer_than_three_vertices)
{
    refuse(VIEW "p 2\n0 0 0\n1 0 0\n", "t.nff:8: a polygon needs at least 3 vertices (got 2)");
    refuse(VIEW "pp 0\n", "t.nff:8: a polygon needs at least 3 vertices (got 0)");
    refuse(VIEW "p -4\n", "t.nff:8: a polygon needs at least 3 vertices (got -4)");
}

Test(nff, vertex_count_not_whole)
{
    refuse(VIEW "p 3.5\n0 0 0\n1 0 0\n0 1 0\n", "t.nff:8: vertex count 3.5 is not a whole number");
}

Test(nff, absurd_vertex_count)
{
    refuse(VIEW "p 10000001\n0 0 0\n", "t.nff:8: vertex count 10000001 is absurd (at most 10000000)");
}

Test(nff, lying_vertex_count_is_truncated_not_allocated)
{
    /* The largest count allowed, three vertices given: the reader must not
     * have allocated 10 million vertices up front to find that out. */
    refuse(VIEW "p 10000000\n0 0 0\n1 0 0\n0 1 0\n",
           "t.nff:11: truncated file: too few numbers for 'p' "
           "(expects 30000001: a count, then 10000000 vertices of 3 numbers)");
}

Test(nff, patch_zero_normal)
{
    refuse(VIEW "pp 3\n0 0 0 0 0 1\n1 0 0 0 0 0\n0 1 0 0 0 1\n", "t.nff:10: 'pp' vertex 2 has a zero normal");
}

Test(nff, cone_radii_both_zero)
{
    refuse(VIEW "c\n0 0 0 0\n0 1 0 0\n", "t.nff:10: cone radii are both zero");
}

Test(nff, cone_radii_mixed_signs)
{
    refuse(VIEW "c 0 0 0 1 0 1 0 -1\n",
           "t.nff:8: cone radii 1 and -1 have mixed signs (both negative: inside-out)");
    refuse(VIEW "c 0 0 0 -2 0 1 0 3\n",
           "t.nff:8: cone radii -2 and 3 have mixed signs (both negative: inside-out)");
}

Test(nff, cone_base_equals_apex)
{
    refuse(VIEW "c\n1 2 3 1\n1 2 3 0.5\n", "t.nff:10: cone base and apex are the same point");
}

Test(nff, material_negative_kd)
{
    refuse(VIEW "f 1 1 1 -0.5 0 0 0 1\n", "t.nff:8: 'f': Kd is negative (-0.5)");
}

Test(nff, material_negative_ks)
{
    refuse(VIEW "f 1 1 1 0.5 -1 0 0 1\n", "t.nff:8: 'f': Ks is negative (-1)");
}

Test(nff, material_negative_shine)
{
    refuse(VIEW "f 1 1 1 0.5 0.5 -3 0 1\n", "t.nff:8: 'f': Shine is negative (-3)");
}

Test(nff, material_negative_transmittance)
{
    refuse(VIEW "f 1 1 1 0.5 0.5 3 -0.1 1\n", "t.nff:8: 'f': T is negative (-0.1)");
}

Test(nff, material_ior_not_positive)
{
    refuse(VIEW "f 1 1 1 0.5 0 0 0.5 0\n", "t.nff:8: 'f': index of refraction must be > 0 (got 0)");
    refuse(VIEW "f 1 1 1 0.5 0 0 0 -1.5\n", "t.nff:8: 'f': index of refraction must be > 0 (got -1.5)");
}

Test(nff, negative_colours)
{
    refuse(VIEW "f 1 -1 1 0.5 0 0 0 1\n", "t.nff:8: 'f': g is negative (-1)");
    refuse("b 0 0 -0.5\n", "t.nff:1: background colour 0 0 -0.5 has a negative component");
    refuse(VIEW "l 0 0 0 1 -1 1\n", "t.nff:8: light colour 1 -1 1 has a negative component");
}

Test(nff, light_colour_must_be_numbers)
{
    refuse(VIEW "l 0 0 0 red\n", "t.nff:8: 'red' is not a number");
    refuse(VIEW "l 0 0 0 1 1\n",
           "t.nff:8: truncated file: too few numbers for 'l' (expects 3, or 6 with a colour)");
}

/* ------------------------------------------------------------ refused: the view */

Test(nff, view_from_equals_at)
{
    refuse("v\nfrom 1 2 3\nat 1 2 3\nup 0 1 0\nangle 40\nresolution 4 4\n",
           "t.nff:3: 'from' and 'at' are the same point");
}

Test(nff, view_up_parallel)
{
    refuse("v\nfrom 0 0 0\nat 0 0 1\nup 0 0 -2\nangle 40\nresolution 4 4\n",
           "t.nff:4: 'up' is parallel to the view direction (at - from)");
    /* Relative tolerance: a sine of 1e-12 is parallel at any scale. */
    refuse("v\nfrom 0 0 0\nat 0 0 1e-6\nup 1e-3 0 1e9\nangle 40\nresolution 4 4\n",
           "t.nff:4: 'up' is parallel to the view direction (at - from)");
}

Test(nff, view_up_zero)
{
    refuse("v\nfrom 0 0 0\nat 0 0 1\nup 0 0 0\nangle 40\nresolution 4 4\n",
           "t.nff:4: 'up' is the zero vector");
}

Test(nff, view_angle_outside_0_180)
{
    refuse("v from 0 0 0 at 0 0 1 up 0 1 0 angle 0 resolution 4 4\n",
           "t.nff:1: angle 0 is outside (0, 180) degrees");
    refuse("v from 0 0 0 at 0 0 1 up 0 1 0\nangle 180\n", "t.nff:2: angle 180 is outside (0, 180) degrees");
    refuse("v from 0 0 0 at 0 0 1 up 0 1 0\nangle -30\n", "t.nff:2: angle -30 is outside (0, 180) degrees");
}

Test(nff, view_resolution_out_of_range)
{
    refuse("v\nresolution 0 4\n", "t.nff:2: resolution 0 is outside 1 .. 16384");
    refuse("v\nresolution 4 -4\n", "t.nff:2: resolution -4 is outside 1 .. 16384");
    refuse("v\nresolution 16385 4\n", "t.nff:2: resolution 16385 is outside 1 .. 16384");
}

Test(nff, view_resolution_not_whole)
{
    refuse("v\nresolution 64 47.5\n", "t.nff:2: resolution 47.5 is not a whole number");
}

Test(nff, view_hither_negative)
{
    refuse("v\nhither -0.5\n", "t.nff:2: hither -0.5 is negative");
}

Test(nff, view_item_missing)
{
    refuse("v\nfrom 0 0 -5\nat 0 0 0\nup 0 1 0\nresolution 4 4\ns 0 0 0 1\n",
           "t.nff:1: the 'v' block has no 'angle'");
    refuse("s 0 0 0 1\nv\nfrom 0 0 -5\nat 0 0 0\nup 0 1 0\nangle 30\n",
           "t.nff:2: the 'v' block has no 'resolution'");
}

Test(nff, view_item_twice)
{
    refuse("v\nfrom 0 0 -5\nat 0 0 0\nfrom 1 1 1\n",
           "t.nff:4: 'from' given twice in the 'v' block (first on line 2)");
}

Test(nff, view_item_outside_the_view)
{
    refuse(VIEW "s 0 0 0 1\nangle 30\n", "t.nff:9: 'angle' outside a 'v' block");
    refuse("from 0 0 0\n", "t.nff:1: 'from' outside a 'v' block");
}

Test(nff, second_view)
{
    refuse(VIEW "s 0 0 0 1\n" VIEW, "t.nff:9: a second 'v' block (the first is on line 1)");
}

/* ------------------------------------------------------------ refused: the file */

Test(nff, empty_scene)
{
    refuse("", "t.nff:1: empty scene (nothing but white space and comments)");
    refuse("  \n\n", "t.nff:2: empty scene (nothing but white space and comments)");
    refuse("# just\n# comments\n", "t.nff:2: empty scene (nothing but white space and comments)");
}

Test(nff, no_view)
{
    refuse("l 1 1 1\ns 0 0 0 1\n", "t.nff:2: no 'v' block: the scene has no view");
}

Test(nff, error_buffer_too_small_is_truncated_safely)
{
    scene s;
    char err[8];
    cr_assert_neq(parse("s 0 0 0 -1\n", &s, err, sizeof err), 0);
    cr_assert_str_eq(err, "t.nff:1");
    cr_assert_neq(parse("s 0 0 0 -1\n", &s, NULL, 0), 0);
}

/* ------------------------------------------------------------ files */

/* A fresh directory for a test's files; the caller removes it. */
static void make_temp_dir(char dir[64])
{
    strcpy(dir, "/tmp/nff_test.XXXXXX");
    cr_assert_not_null(mkdtemp(dir));
}

static void write_file(const char *path, const void *data, size_t n)
{
    FILE *f = fopen(path, "wb");
    cr_assert_not_null(f, "cannot write %s", path);
    cr_assert_eq(fwrite(data, 1, n, f), n);
    fclose(f);
}

/* Compresses text with liblzma; returns the length written to out. */
static size_t xz_compress(const char *text, uint8_t *out, size_t cap)
{
    size_t n = 0;
    lzma_ret r = lzma_easy_buffer_encode(6, LZMA_CHECK_CRC64, NULL, (const uint8_t *)text, strlen(text),
                                         out, &n, cap);
    cr_assert_eq(r, LZMA_OK);
    return n;
}

Test(nff, load_plain_file)
{
    scene s;
    char err[512];
    cr_assert_eq(nff_load("tests/nff/ok_every_keyword.nff", &s, err, sizeof err), 0, "%s", err);
    cr_assert_str_eq(s.path, "tests/nff/ok_every_keyword.nff");
    cr_assert_eq(s.nprims, 5);
    cr_assert_eq(s.nlights, 2);
    scene_free(&s);
}

Test(nff, load_missing_file)
{
    scene s;
    char err[512];
    cr_assert_neq(nff_load("tests/nff/no_such_file.nff", &s, err, sizeof err), 0);
    cr_assert_str_eq(err, "tests/nff/no_such_file.nff: cannot open: No such file or directory");
    cr_assert_null(s.prims);
}

Test(nff, load_directory)
{
    scene s;
    char err[512];
    cr_assert_neq(nff_load("tests/nff", &s, err, sizeof err), 0);
    cr_assert_str_eq(err, "tests/nff: cannot read: Is a directory");
}

Test(nff, load_xz_file_and_message_uses_its_name)
{
    char dir[64], path[128], err[512];
    uint8_t xz[4096];
    make_temp_dir(dir);
    snprintf(path, sizeof path, "%s/scene.nff.xz", dir);
    write_file(path, xz, xz_compress(VIEW "s 0 0 0 1\ns 0 0 0 -1\n", xz, sizeof xz));
    scene s;
    int rc = nff_load(path, &s, err, sizeof err);
    char want[256];
    snprintf(want, sizeof want, "%s:9: sphere radius must be > 0 (got -1)", path);
    cr_assert_neq(rc, 0);
    cr_assert_str_eq(err, want);

    write_file(path, xz, xz_compress(VIEW "s 0 0 0 1\n", xz, sizeof xz));
    cr_assert_eq(nff_load(path, &s, err, sizeof err), 0, "%s", err);
    cr_assert_eq(s.nprims, 1);
    scene_free(&s);
    remove(path);
    rmdir(dir);
}

/* Loads xz bytes from a temporary .xz file, expecting `message` after the path. */
static void refuse_xz(const uint8_t *data, size_t n, const char *message)
{
    char dir[64], path[128], err[512], want[256];
    make_temp_dir(dir);
    snprintf(path, sizeof path, "%s/bad.nff.xz", dir);
    write_file(path, data, n);
    scene s;
    int rc = nff_load(path, &s, err, sizeof err);
    remove(path);
    rmdir(dir);
    snprintf(want, sizeof want, "%s: %s", path, message);
    cr_assert_neq(rc, 0);
    cr_assert_str_eq(err, want);
    cr_assert_null(s.prims);
}

Test(nff, xz_not_in_xz_format)
{
    refuse_xz((const uint8_t *)VIEW, strlen(VIEW), "cannot decompress: not in xz format");
}

Test(nff, xz_corrupt)
{
    uint8_t xz[4096];
    size_t n = xz_compress(VIEW "s 0 0 0 1\n", xz, sizeof xz);
    xz[n / 2] ^= 0x55; /* a byte in the compressed block: the check fails */
    refuse_xz(xz, n, "cannot decompress: corrupt xz data");
}

Test(nff, xz_truncated)
{
    uint8_t xz[4096];
    size_t n = xz_compress(VIEW "s 0 0 0 1\n", xz, sizeof xz);
    refuse_xz(xz, n - 20, "cannot decompress: truncated xz data");
    refuse_xz(xz, 0, "cannot decompress: truncated xz data");
}

/* ------------------------------------------------------------ seed scenes */

/* Every tests/nff/bad_*.nff is refused with the message its first line
 * promises ("# expect: ..."), every ok_*.nff is accepted. */
Test(nff, seed_scenes_behave_as_their_names_say)
{
    DIR *d = opendir("tests/nff");
    cr_assert_not_null(d, "tests/nff not found: run the tests from the repository root");
    int bad = 0, ok = 0;
    for (struct dirent *e; (e = readdir(d));) {
        size_t n = strlen(e->d_name);
        if (n < 4 || strcmp(e->d_name + n - 4, ".nff") != 0)
            continue;
        char path[512], err[512], first[512] = "";
        snprintf(path, sizeof path, "tests/nff/%s", e->d_name);
        scene s;
        int rc = nff_load(path, &s, err, sizeof err);
        if (strncmp(e->d_name, "ok_", 3) == 0) {
            cr_assert_eq(rc, 0, "%s", err);
            scene_free(&s);
            ok++;
        } else if (strncmp(e->d_name, "bad_", 4) == 0) {
            FILE *f = fopen(path, "r");
            cr_assert_not_null(f);
            cr_assert_not_null(fgets(first, sizeof first, f));
            fclose(f);
            first[strcspn(first, "\n")] = '\0';
            cr_assert(strncmp(first, "# expect: ", 10) == 0, "%s lacks '# expect: '", path);
            cr_assert_neq(rc, 0, "%s was accepted", path);
            cr_assert(strstr(err, first + 10), "%s: message '%s' lacks '%s'", path, err, first + 10);
            cr_assert(strncmp(err, path, strlen(path)) == 0 && err[strlen(path)] == ':');
            bad++;
        }
    }
    closedir(d);
    cr_assert_geq(ok, 3);
    cr_assert_geq(bad, 15);
}

/* ------------------------------------------------------------ SPD */

/* Primitive counts of Haines' databases as generated here, by kind, counted
 * with grep in the decompressed files (teapot: 144 p + 9120 pp = 9264). */
static const struct {
    const char *file;
    int spheres, cones, polygons, patches;
} spd_counts[] = {
    {"balls.nff.xz", 7381, 0, 1, 0},      {"balls_s1.nff.xz", 10, 0, 1, 0},
    {"balls_s2.nff.xz", 91, 0, 1, 0},     {"balls_s3.nff.xz", 820, 0, 1, 0},
    {"balls_s5.nff.xz", 66430, 0, 1, 0},  {"gears.nff.xz", 0, 0, 9345, 0},
    {"lattice.nff.xz", 2197, 6084, 0, 0}, {"mount.nff.xz", 4, 0, 8192, 0},
    {"mount_s8.nff.xz", 4, 0, 131072, 0}, {"rings.nff.xz", 4200, 4200, 1, 0},
    {"teapot.nff.xz", 0, 0, 144, 9120},   {"tetra.nff.xz", 0, 0, 4096, 0},
    {"tetra_s8.nff.xz", 0, 0, 65536, 0},  {"tree.nff.xz", 4095, 4095, 1, 0},
};

static void check_spd(const char *dir, const char *file)
{
    char path[1024], err[1024];
    snprintf(path, sizeof path, "%s/%s", dir, file);
    scene s;
    cr_assert_eq(nff_load(path, &s, err, sizeof err), 0, "%s", err);
    cr_assert(s.has_view && s.nlights > 0 && s.nprims > 0, "%s", path);
    int kinds[PRIM_KIND_COUNT] = {0};
    for (int i = 0; i < s.nprims; i++)
        kinds[s.prims[i].kind]++;
    for (size_t i = 0; i < sizeof spd_counts / sizeof spd_counts[0]; i++) {
        if (strcmp(spd_counts[i].file, file) != 0)
            continue;
        cr_assert(kinds[PRIM_SPHERE] == spd_counts[i].spheres && kinds[PRIM_CONE] == spd_counts[i].cones &&
                      kinds[PRIM_POLYGON] == spd_counts[i].polygons &&
                      kinds[PRIM_PATCH] == spd_counts[i].patches,
                  "%s: %d spheres, %d cones, %d polygons, %d patches", path, kinds[0], kinds[1], kinds[2],
                  kinds[3]);
    }
    for (int i = 0; i < s.nverts; i++)
        cr_assert(v3_is_finite(s.verts[i]), "%s: vertex %d", path, i);
    scene_free(&s);
}

Test(nff, spd_databases_load_with_their_primitive_counts, .timeout = 120)
{
    const char *dir = getenv("SPD_DIR");
    if (!dir || !*dir)
        dir = "../shared/spd";
    DIR *d = opendir(dir);
    if (!d)
        cr_skip_test("SPD_DIR %s not found: SPD test skipped", dir);
    int files = 0;
    for (struct dirent *e; (e = readdir(d));) {
        size_t n = strlen(e->d_name);
        if (n < 7 || strcmp(e->d_name + n - 7, ".nff.xz") != 0)
            continue;
        check_spd(dir, e->d_name);
        files++;
    }
    closedir(d);
    cr_assert_gt(files, 0, "no *.nff.xz in %s", dir);
}

/* ------------------------------------------------------------ scene model */

Test(scene, init_is_empty_with_defaults)
{
    scene s;
    scene_init(&s);
    cr_assert(!s.has_view && s.nprims == 0 && s.nlights == 0 && s.prims == NULL);
    cr_assert_eq(s.ambient, 0.1);
    assert_vec(s.background, 0, 0, 0);
    scene_free(&s);
    scene_free(&s); /* harmless twice */
}

Test(scene, add_returns_consecutive_indices)
{
    scene s;
    scene_init(&s);
    for (int i = 0; i < 1000; i++) {
        cr_assert_eq(scene_add_vertex(&s, v3(i, 0, 0), v3(0, 0, 1)), i);
        cr_assert_eq(scene_add_prim(&s, (primitive){.kind = PRIM_SPHERE, .u.sphere.radius = 1}), i);
    }
    cr_assert_eq(scene_add_material(&s, (material){.kd = 1}), 0);
    cr_assert_eq(scene_add_light(&s, (light){.pos = v3(1, 2, 3)}), 0);
    cr_assert_eq(s.verts[999].x, 999);
    cr_assert_eq(s.normals[999].z, 1);
    scene_free(&s);
}

Test(scene, check_kinds_names_the_stage_and_line)
{
    scene s;
    accept(VIEW "s 0 0 0 1\n\nc 0 0 0 1 0 1 0 1\n", &s);
    char err[256];
    cr_assert_eq(scene_check_kinds(&s, PRIM_BIT(PRIM_SPHERE) | PRIM_BIT(PRIM_CONE), err, sizeof err), 0);
    cr_assert_neq(scene_check_kinds(&s, PRIM_BIT(PRIM_SPHERE), err, sizeof err), 0);
    cr_assert_str_eq(err, "t.nff:10: cone is introduced in stage 02_intersections");
    scene_free(&s);
}

Test(scene, kind_names_and_stages)
{
    cr_assert_str_eq(prim_kind_name(PRIM_SPHERE), "sphere");
    cr_assert_str_eq(prim_kind_name(PRIM_CONE), "cone");
    cr_assert_str_eq(prim_kind_name(PRIM_POLYGON), "polygon");
    cr_assert_str_eq(prim_kind_name(PRIM_PATCH), "patch");
    cr_assert_str_eq(prim_kind_stage(PRIM_SPHERE), "01_ray_casting");
    cr_assert_str_eq(prim_kind_stage(PRIM_CONE), "02_intersections");
    cr_assert_str_eq(prim_kind_stage(PRIM_POLYGON), "02_intersections");
    cr_assert_str_eq(prim_kind_stage(PRIM_PATCH), "02_intersections");
}

/* ------------------------------------------------------------ stage 07's surfaces: accepted */

static void assert_near(vec3 v, double x, double y, double z, double tol)
{
    cr_assert(fabs(v.x - x) <= tol && fabs(v.y - y) <= tol && fabs(v.z - z) <= tol,
              "(%.17g %.17g %.17g) != (%g %g %g) within %g", v.x, v.y, v.z, x, y, z, tol);
}

Test(nff, quadric_is_read_with_its_box)
{
    scene s;
    accept(VIEW "quadric 1 2 3 4 5 6 7 8 9 -10\n-1 -2 -3  1 2 3\n", &s);
    cr_assert_eq(s.nprims, 1);
    const primitive *p = &s.prims[0];
    cr_assert_eq(p->kind, PRIM_QUADRIC);
    for (int k = 0; k < 9; k++)
        cr_assert_eq(p->u.quadric.coef[k], k + 1);
    cr_assert_eq(p->u.quadric.coef[9], -10);
    assert_vec(p->u.quadric.lo, -1, -2, -3);
    assert_vec(p->u.quadric.hi, 1, 2, 3);
    cr_assert(p->line == 8 && p->material == 0 && !p->in_csg);
    scene_free(&s);
}

Test(nff, quadric_with_only_linear_terms_is_a_plane_and_accepted)
{
    scene s;
    accept(VIEW "quadric 0 0 0 0 0 0 0 0 1 0 -1 -1 -1 1 1 1\n", &s);
    cr_assert_eq(s.prims[0].u.quadric.coef[8], 1);
    scene_free(&s);
}

Test(nff, box_is_a_polyhedron_of_six_unit_half_spaces)
{
    scene s;
    accept(VIEW "box -1 -2 -3 4 5 6\n", &s);
    cr_assert_eq(s.nprims, 1);
    const primitive *p = &s.prims[0];
    cr_assert_eq(p->kind, PRIM_POLYHEDRON);
    cr_assert(p->u.polyhedron.first == 0 && p->u.polyhedron.count == 6 && s.nplanes == 6);
    /* -x, +x, -y, +y, -z, +z; n·p <= d */
    static const double want[6][4] = {{-1, 0, 0, 1}, {1, 0, 0, 4},  {0, -1, 0, 2},
                                      {0, 1, 0, 5},  {0, 0, -1, 3}, {0, 0, 1, 6}};
    for (int k = 0; k < 6; k++) {
        assert_vec(s.planes[k].n, want[k][0], want[k][1], want[k][2]);
        cr_assert_eq(s.planes[k].d, want[k][3], "plane %d", k);
    }
    cr_assert(p->line == 8 && !p->in_csg);
    scene_free(&s);
}

Test(nff, polyhedron_normals_and_distances_are_normalised_together)
{
    scene s;
    accept(VIEW "s 0 0 0 1\nbox 0 0 0 1 1 1\n"
                "polyhedron 4\n0 0 -2 0\n0 -3 0 0\n-0.5 0 0 0\n1 1 1 3\n",
           &s);
    cr_assert_eq(s.nprims, 3);
    const primitive *p = &s.prims[2];
    cr_assert_eq(p->kind, PRIM_POLYHEDRON);
    cr_assert(p->u.polyhedron.first == 6 && p->u.polyhedron.count == 4 && s.nplanes == 10);
    cr_assert_eq(p->line, 10);
    const halfspace *h = s.planes + 6;
    assert_vec(h[0].n, 0, 0, -1);
    assert_vec(h[1].n, 0, -1, 0);
    assert_vec(h[2].n, -1, 0, 0);
    cr_assert(h[0].d == 0 && h[1].d == 0 && h[2].d == 0);
    double k = 1 / sqrt(3);
    assert_near(h[3].n, k, k, k, 1e-15);
    cr_assert(fabs(h[3].d - 3 * k) < 1e-15);
    scene_free(&s);
}

Test(nff, tiny_and_huge_normals_are_normalised_without_underflow)
{
    /* |n|² of (1e-200, ...) underflows to 0 and of (1e30, ...) squares
     * to 1e60: neither may break the unit normal. */
    scene s;
    accept(VIEW "polyhedron 4\n-1e-200 0 0 0\n0 -1e30 0 0\n0 0 -3e-310 0\n1e-200 1e-200 1e-200 1e-200\n"
                "torus 0 0 0 0 4e-320 0 1 0.5\n",
           &s);
    assert_vec(s.planes[0].n, -1, 0, 0);
    assert_vec(s.planes[1].n, 0, -1, 0);
    assert_vec(s.planes[2].n, 0, 0, -1);
    double k = 1 / sqrt(3);
    assert_near(s.planes[3].n, k, k, k, 1e-15);
    cr_assert(fabs(s.planes[3].d - k) < 1e-15);
    assert_vec(s.prims[1].u.torus.axis, 0, 1, 0);
    scene_free(&s);
}

Test(nff, torus_axis_is_normalised)
{
    scene s;
    accept(VIEW "torus 1 2 3  3 0 4  2 0.5\ntorus\n0 0 0\n0 0 -7\n2 1\n", &s);
    cr_assert_eq(s.nprims, 2);
    const primitive *p = &s.prims[0];
    cr_assert_eq(p->kind, PRIM_TORUS);
    assert_vec(p->u.torus.center, 1, 2, 3);
    assert_near(p->u.torus.axis, 0.6, 0, 0.8, 2e-16);
    cr_assert(p->u.torus.R == 2 && p->u.torus.r == 0.5 && p->line == 8);
    assert_vec(s.prims[1].u.torus.axis, 0, 0, -1);
    cr_assert(s.prims[1].u.torus.R == 2 && s.prims[1].u.torus.r == 1 && s.prims[1].line == 9);
    scene_free(&s);
}

Test(nff, blob_balls_are_read_and_negative_strength_subtracts)
{
    scene s;
    accept(VIEW "blob 0.5 1\n0 0 0 1 1\nblob 0.25 3\n1 2 3 0.5 2\n4 5 6 1.5 -1\n7 8 9 2 0.125\n", &s);
    cr_assert_eq(s.nprims, 2);
    cr_assert_eq(s.nballs, 4);
    const primitive *p = &s.prims[1];
    cr_assert_eq(p->kind, PRIM_BLOB);
    cr_assert(p->u.blob.first == 1 && p->u.blob.count == 3 && p->u.blob.threshold == 0.25);
    cr_assert_eq(p->line, 10);
    assert_vec(s.balls[1].center, 1, 2, 3);
    cr_assert(s.balls[1].radius == 0.5 && s.balls[1].strength == 2);
    assert_vec(s.balls[2].center, 4, 5, 6);
    cr_assert(s.balls[2].radius == 1.5 && s.balls[2].strength == -1);
    cr_assert(s.balls[3].radius == 2 && s.balls[3].strength == 0.125);
    cr_assert(s.prims[0].u.blob.first == 0 && s.prims[0].u.blob.count == 1);
    scene_free(&s);
}

/* The 16 control points of a test patch, point k = (k % 4, k / 4, k). */
static void bezier_text(char *buf, size_t cap, const char *before)
{
    size_t n = (size_t)snprintf(buf, cap, VIEW "%sbezier\n", before);
    for (int k = 0; k < 16; k++)
        n += (size_t)snprintf(buf + n, cap - n, "%d %d %d%s", k % 4, k / 4, k, k % 4 == 3 ? "\n" : "  ");
}

Test(nff, bezier_control_points_are_vertices_row_by_row)
{
    char text[1024];
    bezier_text(text, sizeof text, "p 3\n0 0 0\n1 0 0\n0 1 0\n");
    scene s;
    accept(text, &s);
    cr_assert_eq(s.nprims, 2);
    const primitive *p = &s.prims[1];
    cr_assert_eq(p->kind, PRIM_BEZIER);
    cr_assert_eq(p->u.bezier.first, 3);
    cr_assert_eq(s.nverts, 3 + 16);
    cr_assert_eq(p->line, 12);
    for (int k = 0; k < 16; k++) {
        assert_vec(s.verts[3 + k], k % 4, k / 4, k);
        assert_vec(s.normals[3 + k], 0, 0, 0);
    }
    scene_free(&s);
}

Test(nff, csg_operands_come_first_then_the_node)
{
    scene s;
    accept(VIEW "s 9 9 9 1\ncsg difference\n  s 0 0 0 1\n  box -1 -1 -1 0 0 0\ns 5 5 5 1\n", &s);
    cr_assert_eq(s.nprims, 5);
    const primitive *p = s.prims;
    cr_assert(p[0].kind == PRIM_SPHERE && !p[0].in_csg);
    cr_assert(p[1].kind == PRIM_SPHERE && p[1].in_csg && p[1].line == 10);
    cr_assert(p[2].kind == PRIM_POLYHEDRON && p[2].in_csg && p[2].line == 11);
    cr_assert_eq(p[3].kind, PRIM_CSG);
    cr_assert(p[3].u.csg.op == CSG_DIFFERENCE && p[3].u.csg.left == 1 && p[3].u.csg.right == 2);
    cr_assert(!p[3].in_csg && p[3].line == 9);
    cr_assert(p[4].kind == PRIM_SPHERE && !p[4].in_csg && p[4].line == 12);
    scene_free(&s);
}

Test(nff, csg_nests_in_prefix_notation)
{
    /* (sphere ∩ torus) ∪ (quadric − polyhedron), on one line */
    scene s;
    accept(VIEW "csg union csg intersection s 0 0 0 1 torus 0 0 0 0 1 0 1 0.25 "
                "csg difference quadric 1 1 1 0 0 0 0 0 0 -1 -2 -2 -2 2 2 2 "
                "polyhedron 4 -1 0 0 0 0 -1 0 0 0 0 -1 0 1 1 1 1\n",
           &s);
    cr_assert_eq(s.nprims, 7);
    const primitive *p = s.prims;
    static const prim_kind kinds[7] = {PRIM_SPHERE, PRIM_TORUS, PRIM_CSG, PRIM_QUADRIC, PRIM_POLYHEDRON,
                                       PRIM_CSG, PRIM_CSG};
    for (int i = 0; i < 7; i++) {
        cr_assert_eq(p[i].kind, kinds[i], "prim %d", i);
        cr_assert_eq(p[i].in_csg, i != 6, "prim %d", i);
        cr_assert_eq(p[i].line, 8);
    }
    cr_assert(p[2].u.csg.op == CSG_INTERSECTION && p[2].u.csg.left == 0 && p[2].u.csg.right == 1);
    cr_assert(p[5].u.csg.op == CSG_DIFFERENCE && p[5].u.csg.left == 3 && p[5].u.csg.right == 4);
    cr_assert(p[6].u.csg.op == CSG_UNION && p[6].u.csg.left == 2 && p[6].u.csg.right == 5);
    scene_free(&s);
}

Test(nff, csg_nests_64_deep)
{
    /* csg union csg union ... s s ... s: 64 nodes, 65 spheres */
    char text[4096];
    size_t n = (size_t)snprintf(text, sizeof text, VIEW);
    for (int i = 0; i < 64; i++)
        n += (size_t)snprintf(text + n, sizeof text - n, "csg union\n");
    for (int i = 0; i < 65; i++)
        n += (size_t)snprintf(text + n, sizeof text - n, "s %d 0 0 1\n", i);
    scene s;
    accept(text, &s);
    cr_assert_eq(s.nprims, 129);
    const primitive *root = &s.prims[128];
    cr_assert(root->kind == PRIM_CSG && !root->in_csg && root->line == 8);
    /* The innermost node combines the first two spheres. */
    cr_assert(s.prims[2].kind == PRIM_CSG && s.prims[2].u.csg.left == 0 && s.prims[2].u.csg.right == 1);
    cr_assert_eq(s.prims[2].line, 71);
    scene_free(&s);
}

Test(nff, new_primitives_take_the_current_material)
{
    char text[2048];
    bezier_text(text, sizeof text,
                "quadric 1 1 1 0 0 0 0 0 0 -1 -1 -1 -1 1 1 1\n"
                "f 1 0 0 1 0 0 0 1\n"
                "box 0 0 0 1 1 1\npolyhedron 4 -1 0 0 0 0 -1 0 0 0 0 -1 0 1 1 1 1\ntorus 0 0 0 0 1 0 1 0.5\n"
                "blob 1 1 0 0 0 1 2\ncsg union s 0 0 0 1 s 1 0 0 1\n"
                "f 0 1 0 1 0 0 0 1\n");
    scene s;
    accept(text, &s);
    /* quadric; box, polyhedron, torus, blob, s, s, csg; bezier */
    cr_assert_eq(s.nprims, 9);
    cr_assert_eq(s.nmaterials, 3);
    cr_assert_eq(s.prims[0].material, 0); /* before any `f`: the default white */
    for (int i = 1; i < 8; i++)
        cr_assert_eq(s.prims[i].material, 1, "prim %d (%s)", i, prim_kind_name(s.prims[i].kind));
    cr_assert_eq(s.prims[7].kind, PRIM_CSG);
    cr_assert_eq(s.prims[8].kind, PRIM_BEZIER);
    cr_assert_eq(s.prims[8].material, 2);
    scene_free(&s);
}

/* ------------------------------------------------------------ stage 07's surfaces: refused */

Test(nff, quadric_without_surface)
{
    refuse(VIEW "quadric 0 0 0 0 0 0 0 0 0 -1  -1 -1 -1 1 1 1\n",
           "t.nff:8: quadric has no surface: a .. i are all zero");
}

Test(nff, quadric_box_empty)
{
    refuse(VIEW "quadric 1 1 1 0 0 0 0 0 0 -1\n-1 -1 -1\n1 -1 1\n",
           "t.nff:10: quadric clip box is empty: y from -1 to -1 (the min must be below the max)");
    refuse(VIEW "quadric 1 1 1 0 0 0 0 0 0 -1  -1 -1 2  1 1 1\n",
           "t.nff:8: quadric clip box is empty: z from 2 to 1 (the min must be below the max)");
}

Test(nff, quadric_too_few_numbers)
{
    refuse(VIEW "quadric 1 1 1 0 0 0 0 0 0 -1  -1 -1 -1 1 1\ns 0 0 0 1\n",
           "t.nff:9: too few numbers for 'quadric' (expects 16: a .. j, then xmin ymin zmin xmax ymax zmax)");
}

Test(nff, box_empty)
{
    refuse(VIEW "box 0 0 0 1 1 1\nbox 1 0 0\n0 1 1\n",
           "t.nff:10: box is empty: x from 1 to 0 (the min must be below the max)");
    refuse(VIEW "box 0 0 0 1 0 1\n", "t.nff:8: box is empty: y from 0 to 0 (the min must be below the max)");
}

Test(nff, box_nan)
{
    refuse(VIEW "box 0 0 0 1 nan 1\n", "t.nff:8: 'nan' is not a finite number");
}

Test(nff, polyhedron_count)
{
    refuse(VIEW "polyhedron 3\n1 0 0 1\n0 1 0 1\n0 0 1 1\n",
           "t.nff:8: a polyhedron needs at least 4 half-spaces (got 3)");
    refuse(VIEW "polyhedron 1001\n", "t.nff:8: half-space count 1001 is too large (at most 1000)");
    refuse(VIEW "polyhedron 4.5\n", "t.nff:8: half-space count 4.5 is not a whole number");
    refuse(VIEW "polyhedron\ns 0 0 0 1\n",
           "t.nff:9: too few numbers for 'polyhedron' (expects a half-space count, then 4 numbers a half-space)");
    refuse(VIEW "polyhedron 4\n1 0 0 1\n0 1 0 1\n",
           "t.nff:10: truncated file: too few numbers for 'polyhedron' "
           "(expects 17: a count, then 4 half-spaces of 4 numbers)");
}

Test(nff, polyhedron_zero_normal)
{
    refuse(VIEW "polyhedron 4\n-1 0 0 0\n0 -1 0 0\n0 0 0\n1\n1 1 1 1\n",
           "t.nff:11: polyhedron half-space 3 has a zero normal");
}

Test(nff, polyhedron_plane_too_far)
{
    refuse(VIEW "polyhedron 4\n-1 0 0 0\n0 -1 0 0\n0 0 -1 0\n1e-10 1e-10 1e-10 1e25\n",
           "t.nff:12: polyhedron half-space 4 lies beyond 1e30 of the origin (d / |n| = 5.7735e+34)");
    /* d / |n| overflows to Inf */
    refuse(VIEW "polyhedron 4\n-1 0 0 0\n0 -1 0 0\n0 0 -1 0\n1e-300 1e-300 1e-300 1e30\n",
           "t.nff:12: polyhedron half-space 4 lies beyond 1e30 of the origin (d / |n| = inf)");
}

Test(nff, polyhedron_empty)
{
    refuse(VIEW "polyhedron 6\n1 0 0 0\n-1 0 0 -1\n0 1 0 1\n0 -1 0 1\n0 0 1 1\n0 0 -1 1\n",
           "t.nff:8: polyhedron is empty: no point lies in all of its 6 half-spaces");
    /* a tetrahedron x, y, z >= 0, x + y + z <= -1 */
    refuse(VIEW "polyhedron 4 -1 0 0 0 0 -1 0 0 0 0 -1 0 1 1 1 -1\n",
           "t.nff:8: polyhedron is empty: no point lies in all of its 4 half-spaces");
}

Test(nff, polyhedron_unbounded)
{
    static const char *const msg = "t.nff:8: polyhedron is unbounded: its half-spaces do not enclose a finite solid";
    /* a box without its top */
    refuse(VIEW "polyhedron 5\n1 0 0 1\n-1 0 0 1\n0 1 0 1\n0 -1 0 1\n0 0 -1 1\n", msg);
    /* a prism along (1, 1, 1): every axis direction ±x, ±y, ±z meets some
     * normal with n·u > 0, yet (1, 1, 1) meets none */
    refuse(VIEW "polyhedron 4\n1 -1 0 1\n0 1 -1 1\n-1 0 1 1\n1 1 -2 5\n", msg);
    /* normals along one line: a slab */
    refuse(VIEW "polyhedron 4\n1 0 0 1\n-1 0 0 1\n2 0 0 3\n-1 0 0 5\n", msg);
    /* a cone: the corner x, y, z <= 0 with a plane through its apex */
    refuse(VIEW "polyhedron 4\n1 0 0 0\n0 1 0 0\n0 0 1 0\n1 1 1 0\n", msg);
}

Test(nff, polyhedron_beyond_1e30)
{
    /* Every plane within 1e30 of the origin, the vertex (1e31, 0, 0) not. */
    refuse(VIEW "polyhedron 4\n-1 0 0 0\n0 -1 0 0\n0 0 -1 0\n0.1 1 1 1e30\n",
           "t.nff:8: polyhedron reaches beyond 1e30 of the origin");
}

Test(nff, torus_refusals)
{
    refuse(VIEW "torus 0 0 0\n0 0 0\n1 0.5\n", "t.nff:9: torus axis is the zero vector");
    refuse(VIEW "torus 0 0 0 0 1 0\n0\n0.5\n", "t.nff:9: torus radius R (centre to tube) must be > 0 (got 0)");
    refuse(VIEW "torus 0 0 0 0 1 0 -2 0.5\n", "t.nff:8: torus radius R (centre to tube) must be > 0 (got -2)");
    refuse(VIEW "torus 0 0 0 0 1 0 1\n0\n", "t.nff:9: torus tube radius r must be > 0 (got 0)");
    refuse(VIEW "torus 0 0 0 0 1 0 1 -0.5\n", "t.nff:8: torus tube radius r must be > 0 (got -0.5)");
    /* the torus lesson's quartic also vanishes on a spindle torus' inner
     * "lemon", so horn (r = R) and spindle (r > R) tori are refused */
    refuse(VIEW "torus 0 0 0 0 1 0 1 1\n",
           "t.nff:8: torus tube radius r (1) must be below R (1): a horn or spindle torus intersects itself");
    refuse(VIEW "torus 0 0 0 0 1 0 1 2\n",
           "t.nff:8: torus tube radius r (2) must be below R (1): a horn or spindle torus intersects itself");
    refuse(VIEW "torus 0 0 0 0 1 0 1\n", "t.nff:8: truncated file: too few numbers for 'torus' (expects 8: centre, axis, R, r)");
}

Test(nff, blob_refusals)
{
    refuse(VIEW "blob 0 1\n0 0 0 1 1\n", "t.nff:8: blob threshold must be > 0 (got 0)");
    refuse(VIEW "blob -1 1\n0 0 0 1 1\n", "t.nff:8: blob threshold must be > 0 (got -1)");
    refuse(VIEW "blob 0.5 0\n", "t.nff:8: a blob needs at least 1 ball (got 0)");
    refuse(VIEW "blob 0.5 10001\n", "t.nff:8: ball count 10001 is too large (at most 10000)");
    refuse(VIEW "blob 0.5 1.5\n", "t.nff:8: ball count 1.5 is not a whole number");
    refuse(VIEW "blob 0.5 2\n0 0 0 1 1\n0 0 0 0 1\n", "t.nff:10: blob ball 2: radius must be > 0 (got 0)");
    refuse(VIEW "blob 0.5 2\n0 0 0 1 1\n0 0 0 1 0\n",
           "t.nff:10: blob ball 2: strength must not be 0 (a negative one subtracts)");
    refuse(VIEW "blob 0.5 1\n0 0 0 1 inf\n", "t.nff:9: 'inf' is not a finite number");
    refuse(VIEW "blob 0.5\ns 0 0 0 1\n",
           "t.nff:9: too few numbers for 'blob' (expects a threshold and a ball count, then 5 numbers a ball)");
    refuse(VIEW "blob 0.5 2\n0 0 0 1 1\n",
           "t.nff:9: truncated file: too few numbers for 'blob' (expects 12: a threshold, a count, then 2 balls of 5 "
           "numbers)");
}

Test(nff, bezier_refusals)
{
    char text[1024];
    size_t n = (size_t)snprintf(text, sizeof text, VIEW "bezier\n");
    for (int k = 0; k < 16; k++)
        n += (size_t)snprintf(text + n, sizeof text - n, "1 2 3\n");
    refuse(text, "t.nff:8: bezier patch has all 16 control points at one place (no surface)");
    n = (size_t)snprintf(text, sizeof text, VIEW "bezier\n");
    for (int k = 0; k < 15; k++)
        n += (size_t)snprintf(text + n, sizeof text - n, "%d 0 0\n", k);
    refuse(text, "t.nff:23: truncated file: too few numbers for 'bezier' (expects 48: 16 control points of 3 numbers)");
    snprintf(text + n, sizeof text - n, "s 0 0 0 1\n");
    refuse(text, "t.nff:24: too few numbers for 'bezier' (expects 48: 16 control points of 3 numbers)");
}

Test(nff, csg_needs_an_operation)
{
    refuse(VIEW "csg xor s 0 0 0 1 s 1 0 0 1\n", "t.nff:8: csg needs union, intersection or difference, not 'xor'");
    refuse(VIEW "csg s 0 0 0 1 s 1 0 0 1\n", "t.nff:8: csg needs union, intersection or difference, not 's'");
    refuse(VIEW "csg\n", "t.nff:8: truncated file: 'csg' needs union, intersection or difference");
}

Test(nff, csg_operands_must_be_solids)
{
    refuse(VIEW "csg union s 0 0 0 1\np 3 0 0 0 1 0 0 0 1 0\n",
           "t.nff:9: csg needs two solids (s, quadric, box, polyhedron, torus, csg), not 'p'");
    refuse(VIEW "csg union\npp 3\n", "t.nff:9: csg needs two solids (s, quadric, box, polyhedron, torus, csg), not 'pp'");
    refuse(VIEW "csg union c 0 0 0 1 0 1 0 1 s 0 0 0 1\n",
           "t.nff:8: csg needs two solids (s, quadric, box, polyhedron, torus, csg), not 'c'");
    refuse(VIEW "csg intersection s 0 0 0 1 blob 1 1 0 0 0 1 2\n",
           "t.nff:8: csg needs two solids (s, quadric, box, polyhedron, torus, csg), not 'blob'");
    refuse(VIEW "csg intersection bezier\n",
           "t.nff:8: csg needs two solids (s, quadric, box, polyhedron, torus, csg), not 'bezier'");
    refuse(VIEW "csg union s 0 0 0 1 l 0 0 0\n",
           "t.nff:8: csg needs two solids (s, quadric, box, polyhedron, torus, csg), not 'l'");
    refuse(VIEW "csg union s 0 0 0 1 v\n",
           "t.nff:8: csg needs two solids (s, quadric, box, polyhedron, torus, csg), not 'v'");
    refuse(VIEW "csg union 1 s 0 0 0 1\n",
           "t.nff:8: csg needs two solids (s, quadric, box, polyhedron, torus, csg), not '1'");
    refuse(VIEW "csg union sphere 0 0 0 1\n",
           "t.nff:8: csg needs two solids (s, quadric, box, polyhedron, torus, csg), not 'sphere'");
}

Test(nff, csg_operand_with_a_number_too_many)
{
    refuse(VIEW "csg union s 0 0 0 1 2 s 0 0 0 1\n", "t.nff:8: too many numbers for 's' (expects 4)");
    refuse(VIEW "csg union s 0 0 0 1 s 0 0 0 1\n3\n", "t.nff:9: too many numbers for 's' (expects 4)");
}

Test(nff, csg_refuses_a_material_inside)
{
    refuse(VIEW "csg union s 0 0 0 1\nf 1 0 0 1 0 0 0 1\ns 1 0 0 1\n",
           "t.nff:9: 'f' inside a csg: its solids take the material current at 'csg' (give 'f' before it)");
}

Test(nff, csg_truncated)
{
    refuse(VIEW "csg union\ns 0 0 0 1\n",
           "t.nff:9: truncated file: the csg on line 8 needs two solids (s, quadric, box, polyhedron, torus, csg)");
    refuse(VIEW "csg union\ncsg difference s 0 0 0 1 s 1 0 0 1\n# end\n",
           "t.nff:10: truncated file: the csg on line 8 needs two solids (s, quadric, box, polyhedron, torus, csg)");
    refuse(VIEW "csg union s 0 0 0 1 s 0 0\n", "t.nff:8: truncated file: too few numbers for 's' (expects 4)");
}

Test(nff, csg_operand_checked_like_any_primitive)
{
    refuse(VIEW "csg union s 0 0 0 1 torus 0 0 0 0 0 0 1 0.5\n", "t.nff:8: torus axis is the zero vector");
    refuse(VIEW "csg union s 0 0 0 -1 s 0 0 0 1\n", "t.nff:8: sphere radius must be > 0 (got -1)");
}

Test(nff, csg_nested_too_deep)
{
    char text[4096];
    size_t n = (size_t)snprintf(text, sizeof text, VIEW);
    for (int i = 0; i < 65; i++)
        n += (size_t)snprintf(text + n, sizeof text - n, "csg union\n");
    refuse(text, "t.nff:72: csg nested more than 64 deep");
}

/* ------------------------------------------------------------ stage 07's surfaces: the scene model */

Test(scene, new_kind_names_and_stages)
{
    static const struct { prim_kind k; const char *name; } kinds[] = {
        {PRIM_QUADRIC, "quadric"}, {PRIM_POLYHEDRON, "polyhedron"}, {PRIM_TORUS, "torus"},
        {PRIM_BLOB, "blob"},       {PRIM_BEZIER, "bezier patch"},   {PRIM_CSG, "csg"},
        {PRIM_MESH, "gltf mesh"},
    };
    for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++) {
        cr_assert_str_eq(prim_kind_name(kinds[i].k), kinds[i].name);
        cr_assert_str_eq(prim_kind_stage(kinds[i].k), "07_surfaces");
    }
}

Test(scene, check_kinds_refuses_stage_07_kinds_before_07)
{
    scene s;
    char err[256];
    accept(VIEW "s 0 0 0 1\n\ntorus 0 0 0 0 1 0 1 0.5\n", &s);
    cr_assert_neq(scene_check_kinds(&s, PRIM_NFF_KINDS, err, sizeof err), 0);
    cr_assert_str_eq(err, "t.nff:10: torus is introduced in stage 07_surfaces");
    cr_assert_eq(scene_check_kinds(&s, PRIM_ALL_KINDS, err, sizeof err), 0);
    scene_free(&s);

    /* A csg of spheres: the spheres would pass, the node does not. */
    accept(VIEW "s 0 0 0 1\ncsg union\ns 0 0 0 1\ns 1 0 0 1\n", &s);
    cr_assert_neq(scene_check_kinds(&s, PRIM_NFF_KINDS, err, sizeof err), 0);
    cr_assert_str_eq(err, "t.nff:9: csg is introduced in stage 07_surfaces");
    scene_free(&s);

    accept(VIEW "box 0 0 0 1 1 1\n", &s);
    cr_assert_neq(scene_check_kinds(&s, PRIM_NFF_KINDS, err, sizeof err), 0);
    cr_assert_str_eq(err, "t.nff:8: polyhedron is introduced in stage 07_surfaces");
    scene_free(&s);
}

Test(scene, add_halfspace_and_ball_grow_with_consecutive_indices)
{
    scene s;
    scene_init(&s);
    for (int i = 0; i < 1000; i++) {
        cr_assert_eq(scene_add_halfspace(&s, (halfspace){v3(1, 0, 0), i}), i);
        cr_assert_eq(scene_add_ball(&s, (blob_ball){v3(i, 0, 0), 1, 2}), i);
    }
    cr_assert(s.nplanes == 1000 && s.nballs == 1000 && s.cap_planes >= 1000 && s.cap_balls >= 1000);
    cr_assert(s.planes[999].d == 999 && s.balls[999].center.x == 999 && s.balls[999].strength == 2);
    scene_free(&s);
    cr_assert(s.planes == NULL && s.balls == NULL && s.nplanes == 0 && s.nballs == 0);
}

/* The box of the vertices of the polyhedron `text` (VIEW prepended), as
 * the reader finds them to check that it is a solid.  The bounds of every
 * kind are the lessons': stages/02_intersections/bounds_test.c and stage
 * 07's tests. */
static void vertex_box_of(const char *text, vec3 *lo, vec3 *hi)
{
    char buf[2048];
    snprintf(buf, sizeof buf, VIEW "%s", text);
    scene s;
    accept(buf, &s);
    cr_assert_eq(s.nprims, 1);
    cr_assert_eq(s.prims[0].kind, PRIM_POLYHEDRON);
    *lo = v3(INFINITY, INFINITY, INFINITY);
    *hi = v3(-INFINITY, -INFINITY, -INFINITY);
    cr_assert(scene_halfspace_box(s.planes + s.prims[0].u.polyhedron.first, s.prims[0].u.polyhedron.count, lo, hi));
    scene_free(&s);
}

Test(scene, a_polyhedron_s_vertex_box)
{
    vec3 lo, hi;
    vertex_box_of("box -1 -2 -3 4 5 6\n", &lo, &hi);
    assert_vec(lo, -1, -2, -3);
    assert_vec(hi, 4, 5, 6);
    /* the corner tetrahedron (0 0 0) (2 0 0) (0 2 0) (0 0 2) */
    vertex_box_of("polyhedron 4 -1 0 0 0 0 -1 0 0 0 0 -1 0 1 1 1 2\n", &lo, &hi);
    assert_near(lo, 0, 0, 0, 1e-15);
    assert_near(hi, 2, 2, 2, 1e-15);
    /* the octahedron |x| + |y| + |z| <= 1, four planes at each vertex */
    vertex_box_of("polyhedron 8\n 1 1 1 1\n 1 1 -1 1\n 1 -1 1 1\n 1 -1 -1 1\n"
                  "-1 1 1 1\n-1 1 -1 1\n-1 -1 1 1\n-1 -1 -1 1\n",
                  &lo, &hi);
    assert_near(lo, -1, -1, -1, 1e-15);
    assert_near(hi, 1, 1, 1, 1e-15);
    /* a unit cube with every plane given twice and a redundant cut that
     * only touches a corner (x + y + z <= 3) */
    vertex_box_of("polyhedron 13\n1 0 0 1\n-1 0 0 0\n0 1 0 1\n0 -1 0 0\n0 0 1 1\n0 0 -1 0\n"
                  "2 0 0 2\n-2 0 0 0\n0 2 0 2\n0 -2 0 0\n0 0 2 2\n0 0 -2 0\n1 1 1 3\n",
                  &lo, &hi);
    assert_near(lo, 0, 0, 0, 1e-15);
    assert_near(hi, 1, 1, 1, 1e-15);
    /* a cube cut by x + y + z <= 0.5: a corner tetrahedron again */
    vertex_box_of("polyhedron 7 1 0 0 1 -1 0 0 0 0 1 0 1 0 -1 0 0 0 0 1 1 0 0 -1 0 1 1 1 0.5\n", &lo, &hi);
    assert_near(lo, 0, 0, 0, 1e-15);
    assert_near(hi, 0.5, 0.5, 0.5, 1e-15);
}

Test(scene, a_vertex_box_of_half_spaces_given_by_hand)
{
    /* scene.h lets normals be of any length; an empty polyhedron has no
     * vertex, an unbounded one is said to be so. */
    static const halfspace cube[7] = {{{-2, 0, 0}, 0}, {{2, 0, 0}, 2}, {{0, -3, 0}, 0}, {{0, 3, 0}, 3},
                                      {{0, 0, -4}, 0}, {{0, 0, 4}, 4},  {{1, 0, 0}, -1}};
    vec3 lo = v3(INFINITY, INFINITY, INFINITY), hi = v3(-INFINITY, -INFINITY, -INFINITY);
    cr_assert(scene_halfspace_box(cube, 6, &lo, &hi));
    assert_near(lo, 0, 0, 0, 1e-15);
    assert_near(hi, 1, 1, 1, 1e-15);
    /* the same cube with x <= -1 as well: empty, the box untouched */
    lo = v3(INFINITY, INFINITY, INFINITY), hi = v3(-INFINITY, -INFINITY, -INFINITY);
    cr_assert(scene_halfspace_box(cube, 7, &lo, &hi));
    cr_assert(lo.x > hi.x && lo.y > hi.y && lo.z > hi.z);
    /* the cube without its top: unbounded */
    cr_assert_not(scene_halfspace_box(cube, 5, &lo, &hi));
    /* two planes only (normals spanning a plane): unbounded too */
    cr_assert_not(scene_halfspace_box(cube, 2, &lo, &hi));
}

/* `gltf FILE` includes a glTF file's triangles with the current material;
 * FILE is read relative to the scene's folder and may not leave it. */
Test(nff, gltf_includes_triangles_with_the_current_material)
{
    scene s;
    char err[512];
    cr_assert_eq(nff_load("tests/gltf/include.nff", &s, err, sizeof err), 0, "%s", err);
    int meshes = 0;
    for (int i = 0; i < s.nprims; i++)
        if (s.prims[i].kind == PRIM_MESH) {
            meshes++;
            cr_assert_eq(s.prims[i].u.poly.count, 3);
            cr_assert_eq(s.prims[i].line, 13);
            cr_assert_float_eq(s.materials[s.prims[i].material].color.x, 0.9, 1e-12);
        }
    cr_assert_eq(meshes, 12, "the cube's 12 triangles");
    cr_assert_eq(s.prims[s.nprims - 1].kind, PRIM_SPHERE);
    scene_free(&s);
}

Test(nff, gltf_outside_the_folder_is_refused)
{
    refuse(VIEW "gltf ../model.gltf\n", "t.nff:8: gltf file '../model.gltf' lies outside the scene's folder");
    refuse(VIEW "gltf /etc/model.gltf\n", "t.nff:8: gltf file '/etc/model.gltf' lies outside the scene's folder");
    refuse(VIEW "gltf a/../../b.gltf\n", "t.nff:8: gltf file 'a/../../b.gltf' lies outside the scene's folder");
    refuse(VIEW "gltf\n", "t.nff:8: truncated file: 'gltf' needs a file name");
}

Test(nff, gltf_errors_carry_the_line)
{
    scene s;
    char err[512];
    const char *text = "v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 40\nresolution 8 8\ngltf no_such.gltf\n";
    cr_assert_neq(nff_parse(text, strlen(text), "tests/gltf/x.nff", &s, err, sizeof err), 0);
    cr_assert(strstr(err, "tests/gltf/x.nff:7: tests/gltf/no_such.gltf: cannot open") == err, "%s", err);
}

/* ------------------------------------------------------------ stage 11's keywords: accepted */

static void assert_material(material m, vec3 emit, double gloss, double translucency)
{
    assert_vec(m.emit, emit.x, emit.y, emit.z);
    cr_assert(m.gloss == gloss && m.translucency == translucency, "gloss %g translucency %g, expected %g %g",
              m.gloss, m.translucency, gloss, translucency);
}

/* tests/nff/ok_distributed.nff, value by value (its comments say why). */
Test(nff, distributed_keywords_read_back)
{
    scene s;
    char err[512];
    cr_assert_eq(nff_load("tests/nff/ok_distributed.nff", &s, err, sizeof err), 0, "%s", err);
    cr_assert(s.view.aperture == 0.2 && s.view.focus == 8.25);
    cr_assert_eq(s.view.hither, 0.1);

    /* The default white made glossy; the `f` of line 15 with emit (changed
     * in place: no primitive had it yet); its copy without emit; the glass
     * of line 26 with both lobes (in place again) and its copy with gloss 10. */
    cr_assert_eq(s.nmaterials, 5);
    material *m = s.materials;
    assert_vec(m[0].color, 1, 1, 1);
    assert_material(m[0], v3(0, 0, 0), 50, 0);
    assert_vec(m[1].color, 0.8, 0.8, 0.8);
    cr_assert(m[1].kd == 0.5 && m[1].ks == 0.5 && m[1].shine == 30);
    assert_material(m[1], v3(4, 4, 3), 0, 0);
    cr_assert(m[2].kd == 0.5 && m[2].ks == 0.5 && m[2].shine == 30);
    assert_material(m[2], v3(0, 0, 0), 0, 0);
    cr_assert(m[3].t == 0.8 && m[3].ior == 1.5);
    assert_material(m[3], v3(0, 0, 0), 400, 200);
    cr_assert(m[4].t == 0.8 && m[4].ior == 1.5 && m[4].shine == 100);
    assert_vec(m[4].color, 0.9, 0.9, 1);
    assert_material(m[4], v3(0, 0, 0), 10, 200);

    static const struct { prim_kind kind; int line, material; vec3 motion; bool in_csg; } want[] = {
        {PRIM_SPHERE, 14, 0, {0, 0, 0}, false},  {PRIM_POLYGON, 17, 1, {0, 0, 0}, false},
        {PRIM_SPHERE, 23, 1, {0, 0.5, 0}, false}, {PRIM_CONE, 25, 2, {0, 0, 0}, false},
        {PRIM_SPHERE, 31, 3, {0, 0, 0}, true},   {PRIM_SPHERE, 32, 3, {0, 0, 0}, true},
        {PRIM_CSG, 30, 3, {-1, 0, 0}, false},    {PRIM_SPHERE, 33, 3, {0, 0, 0}, false},
        {PRIM_SPHERE, 35, 4, {0, 0, 0}, false},
    };
    cr_assert_eq(s.nprims, 9);
    for (int i = 0; i < 9; i++) {
        const primitive *p = &s.prims[i];
        cr_assert(p->kind == want[i].kind && p->line == want[i].line && p->material == want[i].material &&
                      p->in_csg == want[i].in_csg,
                  "primitive %d: kind %d line %d material %d", i, p->kind, p->line, p->material);
        assert_vec(p->motion, want[i].motion.x, want[i].motion.y, want[i].motion.z);
    }

    static const int lines[FEATURE_COUNT] = {
        [FEATURE_EMIT] = 16, [FEATURE_GLOSS] = 13, [FEATURE_TRANSLUCENCY] = 27,
        [FEATURE_APERTURE] = 10, [FEATURE_FOCUS] = 11, [FEATURE_MOVE] = 22};
    for (int f = 0; f < FEATURE_COUNT; f++)
        cr_assert_eq(s.feature_line[f], lines[f], "feature %s", scene_feature_name((scene_feature)f));
    scene_free(&s);
}

Test(nff, without_stage_11_s_keywords_nothing_is_used)
{
    scene s;
    accept(VIEW "f 1 0 0 1 0 0 0 1\ns 0 0 0 1\n", &s);
    cr_assert(s.view.aperture == 0 && s.view.focus == 0);
    assert_material(s.materials[0], v3(0, 0, 0), 0, 0);
    assert_vec(s.prims[0].motion, 0, 0, 0);
    for (int f = 0; f < FEATURE_COUNT; f++)
        cr_assert_eq(s.feature_line[f], 0);
    scene_free(&s);
}

Test(nff, lens_items_in_any_order_within_the_view)
{
    scene s;
    accept("v focus 3 resolution 8 8 aperture 0 angle 30 up 0 1 0 at 0 0 0 from 0 0 -5\ns 0 0 0 1\n", &s);
    cr_assert(s.view.aperture == 0 && s.view.focus == 3 && s.view.xres == 8);
    /* aperture 0 is a pinhole, but the keyword is used all the same */
    cr_assert(s.feature_line[FEATURE_APERTURE] == 1 && s.feature_line[FEATURE_FOCUS] == 1);
    scene_free(&s);
}

Test(nff, a_material_is_copied_only_once_a_primitive_has_it)
{
    scene s;
    /* f, then its changes: one material, changed in place */
    accept(VIEW "f 1 0 0 1 0 0 0 1\ngloss 5\ntranslucency 3\nemit 1 2 3\ns 0 0 0 1\ns 1 0 0 1\n", &s);
    cr_assert_eq(s.nmaterials, 1);
    assert_material(s.materials[0], v3(1, 2, 3), 5, 3);
    cr_assert(s.prims[0].material == 0 && s.prims[1].material == 0);
    scene_free(&s);

    /* a change after a primitive: a copy, the primitive keeps the old one */
    accept(VIEW "f 1 0 0 1 0 0 0 1\ns 0 0 0 1\ngloss 5\ns 1 0 0 1\ngloss 7\ntranslucency 2\ns 2 0 0 1\n", &s);
    cr_assert_eq(s.nmaterials, 3);
    assert_material(s.materials[s.prims[0].material], v3(0, 0, 0), 0, 0);
    assert_material(s.materials[s.prims[1].material], v3(0, 0, 0), 5, 0);
    assert_material(s.materials[s.prims[2].material], v3(0, 0, 0), 7, 2);
    for (int i = 0; i < 3; i++)
        assert_vec(s.materials[i].color, 1, 0, 0);
    scene_free(&s);

    /* before any `f`: NFF's default white, as a primitive there takes */
    accept(VIEW "gloss 9\nemit 1 1 1\ns 0 0 0 1\nf 0 1 0 1 0 0 0 1\ns 1 0 0 1\n", &s);
    cr_assert_eq(s.nmaterials, 2);
    material d = s.materials[s.prims[0].material];
    assert_vec(d.color, 1, 1, 1);
    cr_assert(d.kd == 1 && d.ior == 1);
    assert_material(d, v3(1, 1, 1), 9, 0);
    /* an `f` starts over: nothing emitted, perfect lobes */
    assert_material(s.materials[s.prims[1].material], v3(0, 0, 0), 0, 0);
    scene_free(&s);
}

Test(nff, emission_ends_at_f_or_emit_zero)
{
    scene s;
    accept(VIEW "emit 2 2 2\ns 0 0 0 1\nf 1 1 1 1 0 0 0 1\nc 0 0 0 1 0 1 0 0\n"
                "emit 3 3 3\np 3 0 0 0 1 0 0 0 1 0\nemit 0 0 0\ntorus 0 0 0 0 1 0 1 0.5\n",
           &s);
    cr_assert_eq(s.nprims, 4);
    assert_vec(s.materials[s.prims[0].material].emit, 2, 2, 2);
    assert_vec(s.materials[s.prims[1].material].emit, 0, 0, 0);
    assert_vec(s.materials[s.prims[2].material].emit, 3, 3, 3);
    assert_vec(s.materials[s.prims[3].material].emit, 0, 0, 0);
    cr_assert_neq(s.prims[2].material, s.prims[3].material);
    /* the first `emit` line counts, whatever it emits */
    cr_assert_eq(s.feature_line[FEATURE_EMIT], 8);
    scene_free(&s);

    accept(VIEW "emit 0 0 0\nc 0 0 0 1 0 1 0 0\n", &s);
    cr_assert_eq(s.feature_line[FEATURE_EMIT], 8);
    scene_free(&s);
}

Test(nff, spheres_polygons_patches_and_gltf_triangles_may_emit)
{
    scene s;
    accept(VIEW "emit 1 1 1\ns 0 0 0 1\np 3 0 0 0 1 0 0 0 1 0\npp 3 0 0 0 0 0 1 1 0 0 0 0 1 0 1 0 0 0 1\n", &s);
    cr_assert_eq(s.nprims, 3);
    for (int i = 0; i < 3; i++)
        assert_vec(s.materials[s.prims[i].material].emit, 1, 1, 1);
    scene_free(&s);

    char err[512];
    const char *text = "v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 40\nresolution 8 8\n"
                       "emit 5 5 5\nmove 1 2 3\ngltf ok_cube.gltf\ns 0 0 0 1\n";
    cr_assert_eq(nff_parse(text, strlen(text), "tests/gltf/m.nff", &s, err, sizeof err), 0, "%s", err);
    cr_assert_eq(s.nprims, 13);
    for (int i = 0; i < 12; i++) {
        cr_assert_eq(s.prims[i].kind, PRIM_MESH);
        assert_vec(s.materials[s.prims[i].material].emit, 5, 5, 5);
        assert_vec(s.prims[i].motion, 1, 2, 3); /* every triangle of the line moves */
    }
    assert_vec(s.prims[12].motion, 0, 0, 0);
    cr_assert_eq(s.feature_line[FEATURE_MOVE], 8);
    scene_free(&s);
}

Test(nff, move_applies_to_the_next_primitive_only)
{
    scene s;
    accept(VIEW "move 1 2 3\ns 0 0 0 1\ns 1 0 0 1\nmove\n0 0 -1\n# a comment between\np 3 0 0 0 1 0 0 0 1 0\n"
                "move 0 1 0 c 0 0 0 1 0 1 0 0\n",
           &s);
    cr_assert_eq(s.nprims, 4);
    assert_vec(s.prims[0].motion, 1, 2, 3);
    assert_vec(s.prims[1].motion, 0, 0, 0);
    assert_vec(s.prims[2].motion, 0, 0, -1);
    assert_vec(s.prims[3].motion, 0, 1, 0);
    cr_assert_eq(s.feature_line[FEATURE_MOVE], 8);
    scene_free(&s);

    /* a csg moves as a whole: its node, not its operands, nested ones included */
    accept(VIEW "move 4 0 0\ncsg union\n csg intersection\n  s 0 0 0 1\n  s 1 0 0 1\n box 0 0 0 1 1 1\n", &s);
    cr_assert_eq(s.nprims, 5);
    for (int i = 0; i < 4; i++)
        assert_vec(s.prims[i].motion, 0, 0, 0);
    cr_assert_eq(s.prims[4].kind, PRIM_CSG);
    assert_vec(s.prims[4].motion, 4, 0, 0);
    scene_free(&s);
}

Test(nff, the_longest_keyword_is_read)
{
    scene s;
    accept(VIEW "translucency 1\ns 0 0 0 1\n", &s);
    cr_assert_eq(s.materials[0].translucency, 1);
    scene_free(&s);
    refuse(VIEW "translucencyx 1\n", "t.nff:8: unknown keyword 'translucencyx'");
    refuse(VIEW "Gloss 1\n", "t.nff:8: unknown keyword 'Gloss'");
}

/* ------------------------------------------------------------ stage 11's keywords: refused */

Test(nff, lens_refusals)
{
    refuse(VIEW "aperture -0.5\n", "t.nff:8: aperture -0.5 is negative (the lens radius; 0: a pinhole)");
    refuse(VIEW "focus 0\n", "t.nff:8: focus distance must be > 0 (got 0)");
    refuse(VIEW "focus -0\n", "t.nff:8: focus distance must be > 0 (got -0)");
    refuse(VIEW "focus -2\n", "t.nff:8: focus distance must be > 0 (got -2)");
    refuse(VIEW "aperture nan\n", "t.nff:8: 'nan' is not a finite number");
    refuse(VIEW "focus inf\n", "t.nff:8: 'inf' is not a finite number");
    refuse(VIEW "focus 1e999\n", "t.nff:8: '1e999' is not a finite number");
    refuse(VIEW "aperture\ns 0 0 0 1\n", "t.nff:9: too few numbers for 'aperture' (expects 1)");
    refuse(VIEW "focus 1 2\n", "t.nff:8: too many numbers for 'focus' (expects 1)");
    refuse(VIEW "aperture\n", "t.nff:8: truncated file: too few numbers for 'aperture' (expects 1)");
    refuse(VIEW "aperture 1\nfocus 2\naperture 1\n",
           "t.nff:10: 'aperture' given twice in the 'v' block (first on line 8)");
    refuse(VIEW "s 0 0 0 1\nfocus 2\n", "t.nff:9: 'focus' outside a 'v' block");
    refuse("aperture 1\n" VIEW, "t.nff:1: 'aperture' outside a 'v' block");
}

Test(nff, material_keyword_refusals)
{
    refuse(VIEW "gloss -1\n", "t.nff:8: gloss exponent -1 is negative (0: perfect, larger: sharper)");
    refuse(VIEW "translucency -3\n", "t.nff:8: translucency exponent -3 is negative (0: perfect, larger: sharper)");
    refuse(VIEW "gloss nan\n", "t.nff:8: 'nan' is not a finite number");
    refuse(VIEW "translucency -inf\n", "t.nff:8: '-inf' is not a finite number");
    refuse(VIEW "gloss 1 2\n", "t.nff:8: too many numbers for 'gloss' (expects 1)");
    refuse(VIEW "translucency\ns 0 0 0 1\n", "t.nff:9: too few numbers for 'translucency' (expects 1)");
    refuse(VIEW "emit 1 -1 0\n", "t.nff:8: emitted radiance 1 -1 0 has a negative component");
    refuse(VIEW "emit 1 1 nan\n", "t.nff:8: 'nan' is not a finite number");
    refuse(VIEW "emit 1 inf 1\n", "t.nff:8: 'inf' is not a finite number");
    refuse(VIEW "emit 1 1\ns 0 0 0 1\n", "t.nff:9: too few numbers for 'emit' (expects 3)");
    refuse(VIEW "emit 1 1 1 1\n", "t.nff:8: too many numbers for 'emit' (expects 3)");
    refuse(VIEW "emit 1 1\n", "t.nff:8: truncated file: too few numbers for 'emit' (expects 3)");
}

/* Emitting surfaces are the kinds a light sample can pick a point on. */
Test(nff, emit_on_a_kind_that_cannot_emit)
{
    static const struct { const char *prim, *kind; } kinds[] = {
        {"c 0 0 0 1 0 1 0 0", "cone"},
        {"quadric 1 1 1 0 0 0 0 0 0 -1 -2 -2 -2 2 2 2", "quadric"},
        {"box 0 0 0 1 1 1", "polyhedron"},
        {"polyhedron 4 -1 0 0 0 0 -1 0 0 0 0 -1 0 1 1 1 2", "polyhedron"},
        {"torus 0 0 0 0 1 0 1 0.5", "torus"},
        {"blob 0.5 1 0 0 0 1 1", "blob"},
        {"bezier 0 0 0 1 0 0 2 0 0 3 0 0 0 1 0 1 1 0 2 1 0 3 1 0 0 2 0 1 2 0 2 2 0 3 2 0 0 3 0 1 3 0 2 3 0 3 3 0",
         "bezier patch"},
        {"csg union s 0 0 0 1 s 1 0 0 1", "csg"},
    };
    for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++) {
        char text[1024], message[512];
        snprintf(text, sizeof text, VIEW "emit 1 1 1\ns 0 0 0 1\n%s\n", kinds[i].prim);
        snprintf(message, sizeof message,
                 "t.nff:10: a %s cannot emit light, but the 'emit' on line 8 applies to it (area lights are "
                 "spheres, polygons, patches and glTF triangles; 'emit 0 0 0' ends it)",
                 kinds[i].kind);
        refuse(text, message);
    }
    /* the `emit` that is in force is named, not the first one */
    refuse(VIEW "emit 1 1 1\nemit 0 0 0\nemit 0 2 0\nc 0 0 0 1 0 1 0 0\n",
           "t.nff:11: a cone cannot emit light, but the 'emit' on line 10 applies to it (area lights are spheres, "
           "polygons, patches and glTF triangles; 'emit 0 0 0' ends it)");
}

Test(nff, move_refusals)
{
    refuse(VIEW "s 0 0 0 1\nmove 1 0 0\n",
           "t.nff:9: 'move' before nothing: the file ends without a primitive after it");
    refuse(VIEW "move 1 0 0\n# only a comment\n",
           "t.nff:8: 'move' before nothing: the file ends without a primitive after it");
    static const char *const others[] = {"f 1 1 1 1 0 0 0 1", "l 0 0 0", "b 0 0 0", "emit 1 1 1", "gloss 1",
                                         "translucency 1", "v", "aperture 1"};
    for (size_t i = 0; i < sizeof others / sizeof others[0]; i++) {
        char text[512], message[512], kw[16];
        sscanf(others[i], "%15s", kw);
        snprintf(text, sizeof text, VIEW "move 1 0 0\n%s\ns 0 0 0 1\n", others[i]);
        snprintf(message, sizeof message,
                 "t.nff:8: 'move' before nothing: '%s' on line 9 is not a primitive (a 'move' stands right before "
                 "the primitive it moves)",
                 kw);
        refuse(text, message);
    }
    refuse(VIEW "move 1 0 0\nmove 0 1 0\ns 0 0 0 1\n",
           "t.nff:9: a second 'move' before one primitive (the first is on line 8)");
    refuse(VIEW "move 1 nan 0\n", "t.nff:8: 'nan' is not a finite number");
    refuse(VIEW "move 1 0 1e31\n", "t.nff:8: '1e31' is out of range (at most 1e30 in magnitude)");
    refuse(VIEW "move 1 0\ns 0 0 0 1\n", "t.nff:9: too few numbers for 'move' (expects 3)");
    refuse(VIEW "move 1 0 0 0\ns 0 0 0 1\n", "t.nff:8: too many numbers for 'move' (expects 3)");
    refuse(VIEW "move\n", "t.nff:8: truncated file: too few numbers for 'move' (expects 3)");
}

Test(nff, stage_11_keywords_inside_a_csg)
{
    refuse(VIEW "csg union\ns 0 0 0 1\nmove 1 0 0\ns 1 0 0 1\n",
           "t.nff:10: 'move' inside a csg: a csg moves as a whole (give 'move' before 'csg')");
    refuse(VIEW "csg union\nmove 1 0 0\ns 0 0 0 1\ns 1 0 0 1\n",
           "t.nff:9: 'move' inside a csg: a csg moves as a whole (give 'move' before 'csg')");
    refuse(VIEW "csg union\ns 0 0 0 1\ngloss 4\ns 1 0 0 1\n",
           "t.nff:10: 'gloss' inside a csg: its solids take the material current at 'csg' (give 'gloss' before it)");
    refuse(VIEW "csg union\ns 0 0 0 1\ntranslucency 4\ns 1 0 0 1\n",
           "t.nff:10: 'translucency' inside a csg: its solids take the material current at 'csg' (give "
           "'translucency' before it)");
    refuse(VIEW "csg union\ns 0 0 0 1\nemit 1 1 1\ns 1 0 0 1\n",
           "t.nff:10: 'emit' inside a csg: a csg cannot emit light");
}

/* ------------------------------------------------------------ stage 11's keywords: the scene model */

Test(scene, feature_names_and_stages)
{
    static const char *const names[FEATURE_COUNT] = {
        [FEATURE_EMIT] = "emit",         [FEATURE_GLOSS] = "gloss", [FEATURE_TRANSLUCENCY] = "translucency",
        [FEATURE_APERTURE] = "aperture", [FEATURE_FOCUS] = "focus", [FEATURE_MOVE] = "move"};
    for (int f = 0; f < FEATURE_COUNT; f++) {
        cr_assert_str_eq(scene_feature_name((scene_feature)f), names[f]);
        cr_assert_str_eq(scene_feature_stage((scene_feature)f), "11_distributed");
        cr_assert(FEATURES_11 & FEATURE_BIT(f));
    }
}

Test(scene, check_features_names_the_earliest_refused_line)
{
    scene s;
    char err[256] = "";
    accept(VIEW "s 0 0 0 1\n", &s);
    cr_assert_eq(scene_check_features(&s, 0, err, sizeof err), 0);
    scene_free(&s);

    /* gloss 9, move 10, emit 12, translucency 13, in the file's order */
    accept(VIEW "f 1 1 1 1 0 0 0 1\ngloss 4\nmove 1 0 0\ns 0 0 0 1\nemit 1 1 1\ntranslucency 2\ns 0 0 0 1\n", &s);
    cr_assert_eq(scene_check_features(&s, FEATURES_11, err, sizeof err), 0);
    cr_assert_eq(scene_check_features(&s, 0, err, sizeof err), 9);
    cr_assert_str_eq(err, "t.nff:9: gloss is introduced in stage 11_distributed");
    cr_assert_eq(scene_check_features(&s, FEATURE_BIT(FEATURE_GLOSS), err, sizeof err), 10);
    cr_assert_str_eq(err, "t.nff:10: move is introduced in stage 11_distributed");
    cr_assert_eq(scene_check_features(&s, FEATURE_BIT(FEATURE_GLOSS) | FEATURE_BIT(FEATURE_MOVE), err, sizeof err),
                 12);
    cr_assert_str_eq(err, "t.nff:12: emit is introduced in stage 11_distributed");
    cr_assert_eq(scene_check_features(&s, FEATURES_11 & ~FEATURE_BIT(FEATURE_TRANSLUCENCY), err, sizeof err), 13);
    cr_assert_str_eq(err, "t.nff:13: translucency is introduced in stage 11_distributed");
    /* a null buffer is allowed: the line alone */
    cr_assert_eq(scene_check_features(&s, 0, NULL, 0), 9);
    scene_free(&s);
}

Test(scene, check_kinds_names_the_earliest_refused_line)
{
    /* A csg node follows its operands in scene.prims but stands before them
     * in the file: the node's line is the one told. */
    scene s;
    char err[256];
    accept(VIEW "csg union\ntorus 0 0 0 0 1 0 1 0.5\ntorus 1 0 0 0 1 0 1 0.5\n", &s);
    cr_assert_eq(scene_check_kinds(&s, PRIM_NFF_KINDS, err, sizeof err), 8);
    cr_assert_str_eq(err, "t.nff:8: csg is introduced in stage 07_surfaces");
    cr_assert_eq(scene_check_kinds(&s, PRIM_NFF_KINDS | PRIM_BIT(PRIM_CSG), err, sizeof err), 9);
    cr_assert_str_eq(err, "t.nff:9: torus is introduced in stage 07_surfaces");
    cr_assert_eq(scene_check_kinds(&s, PRIM_ALL_KINDS, err, sizeof err), 0);
    scene_free(&s);
}
