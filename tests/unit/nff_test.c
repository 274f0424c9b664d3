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
              s.materials == NULL && s.nprims == 0);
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
    vec3 lo, hi;
    scene_bounds(&s, &lo, &hi);
    cr_assert(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z && v3_is_finite(lo) && v3_is_finite(hi));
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

Test(scene, bounds_cover_every_kind)
{
    scene s;
    vec3 lo, hi;
    scene_init(&s);
    scene_bounds(&s, &lo, &hi);
    cr_assert(lo.x > hi.x && lo.y > hi.y && lo.z > hi.z, "an empty scene has an empty box");
    scene_free(&s);

    accept(VIEW "s 10 0 0 1\nc 0 0 0 2 0 5 0 0.5\np 3\n-7 0 0\n0 0 -9\n0 8 0\n", &s);
    scene_bounds(&s, &lo, &hi);
    assert_vec(lo, -7, -2, -9);
    assert_vec(hi, 11, 8, 2);
    scene_free(&s);
}
