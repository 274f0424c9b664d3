/* Known answers for csg.c: union, intersection and difference of span lists
 * made by hand.  A's spans carry primitive 1, B's primitive 2, and every
 * solid's outward normal is −x at an entry and +x at an exit (the ray runs
 * along +x), so a result's end says whose surface it is and which way it
 * faces. */
#include <criterion/criterion.h>
#include <math.h>

#include "07_surfaces/csg.h"
#include "testing.h"

#define EPS 1e-12
#define A 1
#define B 2

/* A span list of n spans [t[0], t[1]], [t[2], t[3]], ... of primitive prim. */
static span_list spans(int prim, int n, const double *t)
{
    span_list l = {.count = n, .overflow = false};
    for (int i = 0; i < n; i++) {
        l.s[i].in = (span_end){t[2 * i], v3(-1, 0, 0), prim};
        l.s[i].out = (span_end){t[2 * i + 1], v3(1, 0, 0), prim};
    }
    return l;
}

/* SPANS(prim, t_in, t_out, t_in, t_out, ...) */
#define SPANS(prim, ...) \
    spans(prim, (int)(sizeof((double[]){__VA_ARGS__}) / sizeof(double) / 2), (double[]){__VA_ARGS__})

/* Asserts span i of l: its ends' t, and which operand's surface each is. */
static void assert_span(const span_list *l, int i, double t_in, int prim_in, double t_out, int prim_out)
{
    cr_assert_lt(i, l->count, "span %d of %d", i, l->count);
    cr_assert_float_eq(l->s[i].in.t, t_in, EPS, "span %d entry", i);
    cr_assert_float_eq(l->s[i].out.t, t_out, EPS, "span %d exit", i);
    cr_assert_eq(l->s[i].in.prim, prim_in, "span %d entry's primitive", i);
    cr_assert_eq(l->s[i].out.prim, prim_out, "span %d exit's primitive", i);
}

/* An end facing back along the ray (an entry's outward normal, −x). */
#define FACES_BACK(e) assert_vec3_eq((e).n, v3(-1, 0, 0))
#define FACES_ON(e) assert_vec3_eq((e).n, v3(1, 0, 0))

Test(csg, inside_rules)
{
    /* The truth tables of A ∪ B, A ∩ B, A − B over (in A, in B). */
    const bool table[3][4] = {
        {false, true, true, true},   /* union:        (F,F) (F,T) (T,F) (T,T) */
        {false, false, false, true}, /* intersection */
        {false, false, true, false}, /* difference   */
    };
    const csg_op ops[3] = {CSG_UNION, CSG_INTERSECTION, CSG_DIFFERENCE};
    for (int o = 0; o < 3; o++)
        for (int k = 0; k < 4; k++)
            cr_assert_eq(csg_is_inside(ops[o], k & 2, k & 1), table[o][k], "op %d, in_a %d, in_b %d", o, k >> 1,
                         k & 1);
}

Test(csg, union_of_overlapping_spans_is_one)
{
    span_list a = SPANS(A, 1, 3), b = SPANS(B, 2, 4), out;
    cr_assert(csg_combine(CSG_UNION, &a, &b, &out));
    cr_assert_eq(out.count, 1);
    assert_span(&out, 0, 1, A, 4, B);
    FACES_BACK(out.s[0].in);
    FACES_ON(out.s[0].out);
    cr_assert_not(out.overflow);
}

Test(csg, union_of_a_span_inside_another_is_the_outer)
{
    span_list a = SPANS(A, 2, 3), b = SPANS(B, 1, 4), out;
    cr_assert(csg_combine(CSG_UNION, &a, &b, &out));
    cr_assert_eq(out.count, 1);
    assert_span(&out, 0, 1, B, 4, B);
}

Test(csg, union_of_disjoint_spans_keeps_both_in_order)
{
    /* B's span comes first along the ray although it is the second operand. */
    span_list a = SPANS(A, 3, 4), b = SPANS(B, 1, 2), out;
    cr_assert(csg_combine(CSG_UNION, &a, &b, &out));
    cr_assert_eq(out.count, 2);
    assert_span(&out, 0, 1, B, 2, B);
    assert_span(&out, 1, 3, A, 4, A);
}

Test(csg, union_of_touching_spans_merges_them)
{
    /* [1, 2] ∪ [2, 3]: no boundary at 2, where the solids touch. */
    span_list a = SPANS(A, 1, 2), b = SPANS(B, 2, 3), out;
    cr_assert(csg_combine(CSG_UNION, &a, &b, &out));
    cr_assert_eq(out.count, 1);
    assert_span(&out, 0, 1, A, 3, B);
}

Test(csg, touching_spans_of_one_operand_merge)
{
    /* A's own list touches itself at t = 2 (two solids of a union below,
     * or a root found twice): the result has no boundary there. */
    span_list a = SPANS(A, 1, 2, 2, 3), none = {0}, out;
    cr_assert(csg_combine(CSG_UNION, &a, &none, &out));
    cr_assert_eq(out.count, 1);
    assert_span(&out, 0, 1, A, 3, A);
}

Test(csg, union_with_nothing_is_the_other)
{
    span_list a = SPANS(A, 1, 2, 5, 6), none = {0}, out;
    cr_assert(csg_combine(CSG_UNION, &none, &a, &out));
    cr_assert_eq(out.count, 2);
    assert_span(&out, 0, 1, A, 2, A);
    assert_span(&out, 1, 5, A, 6, A);
    cr_assert_not(csg_combine(CSG_UNION, &none, &none, &out));
    cr_assert_eq(out.count, 0);
}

Test(csg, intersection_of_disjoint_spans_is_empty)
{
    span_list a = SPANS(A, 1, 2), b = SPANS(B, 3, 4), out;
    cr_assert_not(csg_combine(CSG_INTERSECTION, &a, &b, &out));
    cr_assert_eq(out.count, 0);
}

Test(csg, intersection_of_touching_spans_is_empty)
{
    /* They share the point t = 2 only: no span of zero length. */
    span_list a = SPANS(A, 1, 2), b = SPANS(B, 2, 3), out;
    cr_assert_not(csg_combine(CSG_INTERSECTION, &a, &b, &out));
    cr_assert_eq(out.count, 0);
}

Test(csg, intersection_of_overlapping_spans_is_the_overlap)
{
    /* [1, 3] ∩ [2, 4] = [2, 3]: it enters B's surface, leaves A's. */
    span_list a = SPANS(A, 1, 3), b = SPANS(B, 2, 4), out;
    cr_assert(csg_combine(CSG_INTERSECTION, &a, &b, &out));
    cr_assert_eq(out.count, 1);
    assert_span(&out, 0, 2, B, 3, A);
    FACES_BACK(out.s[0].in);
    FACES_ON(out.s[0].out);
}

Test(csg, intersection_cuts_two_spans_out_of_one)
{
    /* [0, 10] ∩ ([1, 2] ∪ [4, 6] ∪ [9, 12]) = [1, 2], [4, 6], [9, 10]. */
    span_list a = SPANS(A, 0, 10), b = SPANS(B, 1, 2, 4, 6, 9, 12), out;
    cr_assert(csg_combine(CSG_INTERSECTION, &a, &b, &out));
    cr_assert_eq(out.count, 3);
    assert_span(&out, 0, 1, B, 2, B);
    assert_span(&out, 1, 4, B, 6, B);
    assert_span(&out, 2, 9, B, 10, A);
}

Test(csg, intersection_with_half_infinite_spans)
{
    /* A hyperboloid-like (−∞, 2] ∪ [5, +∞) cut by the box [0, 10]. */
    span_list a = SPANS(A, -INFINITY, 2, 5, INFINITY), b = SPANS(B, 0, 10), out;
    cr_assert(csg_combine(CSG_INTERSECTION, &a, &b, &out));
    cr_assert_eq(out.count, 2);
    assert_span(&out, 0, 0, B, 2, A);
    assert_span(&out, 1, 5, A, 10, B);
}

Test(csg, difference_splits_a_span_in_two)
{
    /* [1, 5] − [2, 3] = [1, 2] ∪ [3, 5].  At 2 the result ends where B
     * begins: B's entry normal (−x) flipped to +x, pointing out of the
     * result into B's hollow; at 3 it begins again where B ends, B's exit
     * normal (+x) flipped to −x. */
    span_list a = SPANS(A, 1, 5), b = SPANS(B, 2, 3), out;
    cr_assert(csg_combine(CSG_DIFFERENCE, &a, &b, &out));
    cr_assert_eq(out.count, 2);
    assert_span(&out, 0, 1, A, 2, B);
    assert_span(&out, 1, 3, B, 5, A);
    FACES_BACK(out.s[0].in);
    FACES_ON(out.s[0].out);
    FACES_BACK(out.s[1].in);
    FACES_ON(out.s[1].out);
}

Test(csg, difference_bites_off_the_front)
{
    /* [1, 5] − [0, 2] = [2, 5]: the visible front is B's exit, flipped. */
    span_list a = SPANS(A, 1, 5), b = SPANS(B, 0, 2), out;
    cr_assert(csg_combine(CSG_DIFFERENCE, &a, &b, &out));
    cr_assert_eq(out.count, 1);
    assert_span(&out, 0, 2, B, 5, A);
    FACES_BACK(out.s[0].in);
}

Test(csg, difference_by_a_covering_solid_is_empty)
{
    span_list a = SPANS(A, 1, 5), b = SPANS(B, 0, 6), out;
    cr_assert_not(csg_combine(CSG_DIFFERENCE, &a, &b, &out));
    cr_assert_eq(out.count, 0);
}

Test(csg, difference_by_something_elsewhere_changes_nothing)
{
    span_list a = SPANS(A, 1, 5), b = SPANS(B, 6, 7), out;
    cr_assert(csg_combine(CSG_DIFFERENCE, &a, &b, &out));
    cr_assert_eq(out.count, 1);
    assert_span(&out, 0, 1, A, 5, A);
    /* B − A is B itself, now with B's own (unflipped) normals. */
    cr_assert(csg_combine(CSG_DIFFERENCE, &b, &a, &out));
    cr_assert_eq(out.count, 1);
    assert_span(&out, 0, 6, B, 7, B);
    FACES_BACK(out.s[0].in);
    FACES_ON(out.s[0].out);
}

Test(csg, difference_sharing_an_end)
{
    /* [1, 5] − [3, 5] = [1, 3]; [1, 5] − [1, 3] = [3, 5]. */
    span_list a = SPANS(A, 1, 5), b = SPANS(B, 3, 5), c = SPANS(B, 1, 3), out;
    cr_assert(csg_combine(CSG_DIFFERENCE, &a, &b, &out));
    cr_assert_eq(out.count, 1);
    assert_span(&out, 0, 1, A, 3, B);
    FACES_ON(out.s[0].out);
    cr_assert(csg_combine(CSG_DIFFERENCE, &a, &c, &out));
    cr_assert_eq(out.count, 1);
    assert_span(&out, 0, 3, B, 5, A);
    FACES_BACK(out.s[0].in);
}

Test(csg, identical_spans)
{
    /* A ∪ A = A ∩ A = A (the first operand's surfaces), A − A = nothing. */
    span_list a = SPANS(A, 1, 2), b = SPANS(B, 1, 2), out;
    cr_assert(csg_combine(CSG_UNION, &a, &b, &out));
    cr_assert_eq(out.count, 1);
    assert_span(&out, 0, 1, A, 2, A);
    cr_assert(csg_combine(CSG_INTERSECTION, &a, &b, &out));
    cr_assert_eq(out.count, 1);
    assert_span(&out, 0, 1, A, 2, A);
    cr_assert_not(csg_combine(CSG_DIFFERENCE, &a, &b, &out));
    cr_assert_eq(out.count, 0);
}

Test(csg, interleaved_lists)
{
    /* A = [0, 2] ∪ [4, 6] ∪ [8, 10], B = [1, 5] ∪ [7, 9]. */
    span_list a = SPANS(A, 0, 2, 4, 6, 8, 10), b = SPANS(B, 1, 5, 7, 9), out;
    cr_assert(csg_combine(CSG_UNION, &a, &b, &out));
    cr_assert_eq(out.count, 2);
    assert_span(&out, 0, 0, A, 6, A);
    assert_span(&out, 1, 7, B, 10, A);

    cr_assert(csg_combine(CSG_INTERSECTION, &a, &b, &out));
    cr_assert_eq(out.count, 3);
    assert_span(&out, 0, 1, B, 2, A);
    assert_span(&out, 1, 4, A, 5, B);
    assert_span(&out, 2, 8, A, 9, B);

    cr_assert(csg_combine(CSG_DIFFERENCE, &a, &b, &out));
    cr_assert_eq(out.count, 3);
    assert_span(&out, 0, 0, A, 1, B);
    assert_span(&out, 1, 5, B, 6, A);
    assert_span(&out, 2, 9, B, 10, A);
    for (int i = 0; i < out.count; i++) {
        FACES_BACK(out.s[i].in);
        FACES_ON(out.s[i].out);
    }
}

Test(csg, result_keeps_the_nearest_spans_and_flags_overflow)
{
    /* A's 16 spans [4k, 4k + 1] and B's 16 spans [4k + 2, 4k + 3] are 32
     * disjoint spans in their union: the 16 nearest are kept. */
    span_list a = {.count = SOLID_MAX_SPANS}, b = {.count = SOLID_MAX_SPANS}, out;
    for (int k = 0; k < SOLID_MAX_SPANS; k++) {
        a.s[k].in = (span_end){4.0 * k, v3(-1, 0, 0), A};
        a.s[k].out = (span_end){4.0 * k + 1, v3(1, 0, 0), A};
        b.s[k].in = (span_end){4.0 * k + 2, v3(-1, 0, 0), B};
        b.s[k].out = (span_end){4.0 * k + 3, v3(1, 0, 0), B};
    }
    cr_assert(csg_combine(CSG_UNION, &a, &b, &out));
    cr_assert_eq(out.count, SOLID_MAX_SPANS);
    cr_assert(out.overflow);
    for (int i = 0; i < SOLID_MAX_SPANS; i++)
        assert_span(&out, i, 2.0 * i, i % 2 ? B : A, 2.0 * i + 1, i % 2 ? B : A);

    /* Exactly full is no overflow: A ∪ A has A's 16 spans. */
    cr_assert(csg_combine(CSG_UNION, &a, &a, &out));
    cr_assert_eq(out.count, SOLID_MAX_SPANS);
    cr_assert_not(out.overflow);
}

Test(csg, overflow_of_an_operand_passes_on)
{
    span_list a = SPANS(A, 1, 2), b = SPANS(B, 3, 4), out;
    b.overflow = true;
    cr_assert(csg_combine(CSG_INTERSECTION, &b, &a, &out) == false);
    cr_assert(out.overflow);
    cr_assert(csg_combine(CSG_UNION, &a, &b, &out));
    cr_assert(out.overflow);
}

Test(csg, combine_leaves_its_operands_alone)
{
    /* The operands' normals stay unflipped: only the result's are. */
    span_list a = SPANS(A, 1, 5), b = SPANS(B, 2, 3), out;
    csg_combine(CSG_DIFFERENCE, &a, &b, &out);
    cr_assert_eq(a.count, 1);
    cr_assert_eq(b.count, 1);
    assert_span(&a, 0, 1, A, 5, A);
    assert_span(&b, 0, 2, B, 3, B);
    FACES_BACK(b.s[0].in);
    FACES_ON(b.s[0].out);
    /* The same inputs give the same result again. */
    span_list again;
    csg_combine(CSG_DIFFERENCE, &a, &b, &again);
    cr_assert_eq(again.count, out.count);
    for (int i = 0; i < out.count; i++)
        assert_span(&again, i, out.s[i].in.t, out.s[i].in.prim, out.s[i].out.t, out.s[i].out.prim);
}

/* ---------------------------------------------------------------- bounds */

/* Spheres A = (0 0 0) radius 1 and B = (bx 0 0) radius 2, prims 0 and 1,
 * and the node `op` over them, prim 2. */
static void csg_scene(scene *s, csg_op op, double bx)
{
    scene_init(s);
    cr_assert_geq(scene_add_prim(s, (primitive){.kind = PRIM_SPHERE, .u.sphere = {{0, 0, 0}, 1}, .in_csg = true}), 0);
    cr_assert_geq(scene_add_prim(s, (primitive){.kind = PRIM_SPHERE, .u.sphere = {{bx, 0, 0}, 2}, .in_csg = true}), 0);
    cr_assert_geq(scene_add_prim(s, (primitive){.kind = PRIM_CSG, .u.csg = {op, 0, 1}}), 0);
}

Test(csg, bounds_follow_the_operation)
{
    scene s;
    vec3 lo, hi;
    /* A ∪ B: both boxes together */
    csg_scene(&s, CSG_UNION, 1);
    scene_prim_bounds(&s, 2, &lo, &hi);
    assert_box_eq(lo, hi, v3(-1, -2, -2), v3(3, 2, 2));
    scene_free(&s);
    /* A ∩ B: their overlap */
    csg_scene(&s, CSG_INTERSECTION, 1);
    scene_prim_bounds(&s, 2, &lo, &hi);
    assert_box_eq(lo, hi, v3(-1, -1, -1), v3(1, 1, 1));
    scene_free(&s);
    /* A − B: A's box, whatever is taken away */
    csg_scene(&s, CSG_DIFFERENCE, 1);
    scene_prim_bounds(&s, 2, &lo, &hi);
    assert_box_eq(lo, hi, v3(-1, -1, -1), v3(1, 1, 1));
    scene_free(&s);
}

Test(csg, an_intersection_of_solids_apart_is_empty_and_the_node_adds_nothing_to_the_scene)
{
    scene s;
    vec3 lo, hi;
    csg_scene(&s, CSG_INTERSECTION, 10);
    scene_prim_bounds(&s, 2, &lo, &hi);
    cr_assert(lo.x > hi.x, "the overlap of x 8 .. 1 is empty: %g .. %g", lo.x, hi.x);
    /* the scene's box: its operands' (primitives of the scene too) */
    scene_bounds(&s, &lo, &hi);
    assert_box_eq(lo, hi, v3(-1, -2, -2), v3(12, 2, 2));
    scene_free(&s);
}
