/* nff.c · reader for Eric Haines' Neutral File Format (NFF)
 *
 * One pass over the text: a lexer hands out white-space separated tokens
 * (skipping `#` comments) with the line each stands on; one function per
 * keyword reads the numbers that keyword takes and checks them.  Counts in
 * the file are never trusted to size an allocation: vertices are appended
 * as they are read, so a lying count can only make the file "truncated".
 * The format is Haines' "NFF" description from the Standard Procedural
 * Databases (1987); the SPD files in ../shared/spd are its test suite.
 *
 * The parser keeps all of its state in one `parser` value on the stack, so
 * any number of threads may read scenes at the same time.
 */
#include "nff.h"
#include "scene_gltf.h"

#include <assert.h>
#include <errno.h>
#include <lzma.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#if defined(__GNUC__)
#define NFF_PRINTF(f, a) __attribute__((format(printf, f, a)))
#else
#define NFF_PRINTF(f, a)
#endif

/* A count above this is a corrupt file, not a polygon (no SPD polygon has
 * more than a few dozen vertices). */
#define NFF_MAX_VERTS 10000000
/* Larger magnitudes are refused so that anything a lesson derives from the
 * numbers (squared distances, discriminants) stays finite: (2e30)² ≈ 4e60. */
#define NFF_MAX_ABS 1e30
/* The largest scene text we read (or decompress): 1 GiB. */
#define NFF_MAX_BYTES ((size_t)1 << 30)
/* up is refused when the sine of its angle to the view direction is below
 * this: the camera's right vector (f × up) would be mostly rounding noise. */
#define NFF_MIN_UP_SINE 1e-9
/* Limits of stage 07's lists: a polyhedron's faces (its checks cost O(n³),
 * see scene.c), a blob's balls, and how deep CSG nodes may nest (the reader
 * recurses once a level). */
#define NFF_MAX_PLANES 1000
#define NFF_MAX_BALLS 10000
#define NFF_MAX_CSG_DEPTH 64

typedef struct {
    const char *s; /* not NUL-terminated */
    size_t n;
    int line;
} token;

/* The view items are KW_FROM .. KW_FOCUS (is_view_item), the primitives
 * KW_C .. KW_GLTF (is_primitive). */
typedef enum {
    KW_NONE, KW_V, KW_FROM, KW_AT, KW_UP, KW_ANGLE, KW_HITHER, KW_RESOLUTION, KW_APERTURE, KW_FOCUS,
    KW_B, KW_L, KW_F, KW_C, KW_S, KW_P, KW_PP,
    KW_QUADRIC, KW_BOX, KW_POLYHEDRON, KW_TORUS, KW_BLOB, KW_BEZIER, KW_CSG, KW_GLTF,
    KW_EMIT, KW_GLOSS, KW_TRANSLUCENCY, KW_MOVE, KW_COUNT
} keyword;

static const char *const kw_names[KW_COUNT] = {
    "", "v", "from", "at", "up", "angle", "hither", "resolution", "aperture", "focus", "b", "l", "f", "c", "s",
    "p", "pp", "quadric", "box", "polyhedron", "torus", "blob", "bezier", "csg", "gltf",
    "emit", "gloss", "translucency", "move",
};
/* The longest keyword ("translucency"). */
#define KW_MAX_LEN 12

/* What a keyword that takes a count and a list says in "too few numbers"
 * messages, and the limits of its count. */
typedef struct {
    const char *before;      /* what precedes the items, count not read: "a vertex count" */
    const char *before_read; /* the same once the count is known: "a count" */
    int lead;                /* how many numbers that is */
    const char *item, *items; /* "vertex", "vertices" */
    const char *owner;       /* what needs them: "a polygon" */
    int min, max;
    const char *above_max;   /* what a count above max is: "absurd" */
} list_shape;

static const list_shape vertex_list = {"a vertex count", "a count", 1, "vertex", "vertices", "a polygon", 3,
                                       NFF_MAX_VERTS, "absurd"};
static const list_shape plane_list = {"a half-space count", "a count", 1, "half-space", "half-spaces",
                                      "a polyhedron", 4, NFF_MAX_PLANES, "too large"};
static const list_shape ball_list = {"a threshold and a ball count", "a threshold, a count", 2, "ball", "balls",
                                     "a blob", 1, NFF_MAX_BALLS, "too large"};

typedef struct {
    const char *text;
    size_t len, pos;
    int line;            /* line of text[pos] */
    token peeked;
    bool has_peek;
    const char *name;    /* for messages */
    scene *s;
    char *err;
    size_t errlen;
    /* The entity being read, for "too few / too many numbers" messages. */
    const char *kw;
    const char *expects; /* how many numbers it takes; NULL for a list (`p`, `blob` ...) */
    const list_shape *list; /* the list being read, when expects is NULL */
    int count, per;      /* its item count (0: not read yet), numbers an item */
    int num_line;        /* line of the last number read */
    int view_line;       /* line of the `v` keyword, 0 before it */
    int material;        /* index of the current `f`, -1 before the first */
    bool material_used;  /* a primitive has it: emit, gloss, translucency change a copy */
    int emit_line;       /* line of the `emit` that makes the current material emit; 0: it does not */
    int csg_depth;       /* how many `csg` nodes enclose what is being read */
    vec3 move;           /* the motion of a `move` waiting for its primitive ... */
    int move_line;       /* ... and the line of that `move`; 0: none waits */
} parser;

/* ------------------------------------------------------------ messages */

NFF_PRINTF(3, 4)
static bool fail(parser *P, int line, const char *fmt, ...)
{
    if (!P->err || !P->errlen)
        return false;
    int k = snprintf(P->err, P->errlen, "%s:%d: ", P->name, line);
    if (k < 0 || (size_t)k >= P->errlen)
        return false;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(P->err + k, P->errlen - (size_t)k, fmt, ap);
    va_end(ap);
    return false;
}

/* A token as it may appear in a message: at most 40 characters, anything
 * unprintable (the file may be binary) shown as '?'. */
static const char *show(token t, char buf[48])
{
    size_t n = t.n > 40 ? 40 : t.n;
    for (size_t i = 0; i < n; i++) {
        unsigned char c = (unsigned char)t.s[i];
        buf[i] = c >= 0x20 && c < 0x7f ? (char)c : '?';
    }
    strcpy(buf + n, t.n > n ? "..." : "");
    return buf;
}

/* The line to blame when the file ends too early: its last line (a final
 * newline does not start another). */
static int last_line(const parser *P)
{
    int line = P->line;
    if (P->len > 0 && P->text[P->len - 1] == '\n' && line > 1)
        line--;
    return line;
}

/* ------------------------------------------------------------ lexer */

/* C's white space: ' ' and '\t' '\n' '\v' '\f' '\r' (9 to 13). */
static bool is_space(char c)
{
    return c == ' ' || (unsigned char)(c - '\t') <= '\r' - '\t';
}

/* Scans the next token after white space and comments; false at the end. */
static bool scan(parser *P, token *t)
{
    const char *s = P->text;
    size_t n = P->len, i = P->pos;
    for (;;) {
        while (i < n && is_space(s[i]))
            P->line += s[i++] == '\n';
        if (i == n || s[i] != '#')
            break;
        const char *eol = memchr(s + i, '\n', n - i);
        i = eol ? (size_t)(eol - s) : n;
    }
    P->pos = i;
    if (i == n)
        return false;
    while (i < n && !is_space(s[i]) && s[i] != '#')
        i++;
    *t = (token){s + P->pos, i - P->pos, P->line};
    P->pos = i;
    return true;
}

static bool peek(parser *P, token *t)
{
    if (!P->has_peek)
        P->has_peek = scan(P, &P->peeked);
    *t = P->peeked;
    return P->has_peek;
}

static bool next(parser *P, token *t)
{
    bool ok = peek(P, t);
    P->has_peek = false;
    return ok;
}

static keyword keyword_of(token t)
{
    /* Every keyword starts with a lower-case letter; numbers never do
     * (except "nan" and "inf", which are no keyword either). */
    if (t.n == 0 || t.n > KW_MAX_LEN || t.s[0] < 'a' || t.s[0] > 'z')
        return KW_NONE;
    for (int k = 1; k < KW_COUNT; k++)
        if (strlen(kw_names[k]) == t.n && memcmp(kw_names[k], t.s, t.n) == 0)
            return (keyword)k;
    return KW_NONE;
}

/* Copies a token into buf as a C string for strtod; false when too long. */
static bool terminate(token t, char *buf, size_t size)
{
    if (t.n >= size)
        return false;
    memcpy(buf, t.s, t.n);
    buf[t.n] = '\0';
    return true;
}

/* True when the token starts like a number (strtod takes a prefix of it):
 * in a keyword's place such a token is one number too many. */
static bool looks_numeric(token t)
{
    char buf[64], *end;
    token head = {t.s, t.n < sizeof buf ? t.n : sizeof buf - 1, t.line};
    terminate(head, buf, sizeof buf);
    strtod(buf, &end);
    return end != buf;
}

/* ------------------------------------------------------------ numbers */

/* Names the entity being read and how many numbers it takes. */
static void begin(parser *P, const char *kw, const char *expects)
{
    P->kw = kw;
    P->expects = expects;
}

/* The same for a keyword followed by a count and that many items of `per`
 * numbers (`p`, `pp`, `polyhedron`, `blob`), whose count is known once read;
 * the message is only formatted on an error (snprintf per polygon would be
 * slow). */
static void begin_list(parser *P, const char *kw, const list_shape *list, int count, int per)
{
    P->kw = kw;
    P->expects = NULL;
    P->list = list;
    P->count = count;
    P->per = per;
}

static const char *expects(const parser *P, char buf[96])
{
    if (P->expects)
        return P->expects;
    const list_shape *l = P->list;
    if (P->count == 0)
        snprintf(buf, 96, "%s, then %d numbers a %s", l->before, P->per, l->item);
    else
        snprintf(buf, 96, "%d: %s, then %d %s of %d numbers", l->lead + P->count * P->per, l->before_read,
                 P->count, l->items, P->per);
    return buf;
}

/* The digits of "ddd.ddd" from s[*i]: the significant ones as the integer
 * *m, and in *e10 the power of ten that scales it.  False without a digit or
 * with more than 15 significant ones (m would no longer be exact). */
static bool scan_mantissa(const char *s, size_t n, size_t *i, uint64_t *m, int *e10)
{
    bool any = false, frac = false;
    int digits = 0;
    for (; *i < n; ++*i) {
        char c = s[*i];
        if (c == '.' && !frac) {
            frac = true;
            continue;
        }
        if (c < '0' || c > '9')
            break;
        any = true;
        *e10 -= frac;
        if (*m == 0 && c == '0')
            continue; /* a leading zero is not a significant digit */
        if (++digits > 15)
            return false;
        *m = 10 * *m + (uint64_t)(c - '0');
    }
    return any;
}

/* An exponent "e[+-]ddd" from s[*i], if there is one, added to *e10.
 * False when it has no digits or exceeds 1000 (then strtod decides). */
static bool scan_exponent(const char *s, size_t n, size_t *i, int *e10)
{
    if (*i == n || (s[*i] != 'e' && s[*i] != 'E'))
        return true;
    bool neg = ++*i < n && s[*i] == '-';
    *i += *i < n && (s[*i] == '-' || s[*i] == '+');
    if (*i == n || s[*i] < '0' || s[*i] > '9')
        return false;
    int e = 0;
    for (; *i < n && s[*i] >= '0' && s[*i] <= '9'; ++*i)
        if ((e = 10 * e + (s[*i] - '0')) > 1000)
            return false;
    *e10 += neg ? -e : e;
    return true;
}

/* Clinger's fast path ("How to read floating point numbers accurately",
 * 1990): a decimal of at most 15 significant digits times 10^e, |e| <= 22,
 * is an exact integer and an exact power of ten, so one correctly rounded
 * multiplication or division gives exactly what strtod would.  SPD numbers
 * ("-0.0310089") all take it; anything else (hex, "nan", 17 digits) returns
 * false and goes to strtod.  Speed matters: mount_s8 holds 1.2 M numbers. */
static bool parse_decimal_fast(const char *s, size_t n, double *out)
{
    static const double pow10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                     1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                     1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    size_t i = n > 0 && (s[0] == '-' || s[0] == '+');
    uint64_t m = 0;
    int e10 = 0;
    if (!scan_mantissa(s, n, &i, &m, &e10) || !scan_exponent(s, n, &i, &e10) || i != n)
        return false;
    double v = (double)m; /* exact: m < 10^15 < 2^53 */
    if (m != 0) {
        if (e10 < -22 || e10 > 22)
            return false;
        v = e10 < 0 ? v / pow10[-e10] : v * pow10[e10];
    }
    *out = s[0] == '-' ? -v : v;
    return true;
}

static bool to_number(parser *P, token t, double *x)
{
    char buf[256], shown[48], *end;
    double v;
    if (parse_decimal_fast(t.s, t.n, &v) && fabs(v) <= NFF_MAX_ABS) {
        *x = v;
        P->num_line = t.line;
        return true;
    }
    if (!terminate(t, buf, sizeof buf))
        return fail(P, t.line, "'%s' is too long for a number (%zu characters)", show(t, shown), t.n);
    v = strtod(buf, &end);
    if (end != buf + t.n)
        return fail(P, t.line, "'%s' is not a number", show(t, shown));
    /* strtod accepts "nan", "inf" and overflows "1e999" to Inf. */
    if (!isfinite(v))
        return fail(P, t.line, "'%s' is not a finite number", show(t, shown));
    if (fabs(v) > NFF_MAX_ABS)
        return fail(P, t.line, "'%s' is out of range (at most 1e30 in magnitude)", show(t, shown));
    *x = v;
    P->num_line = t.line;
    return true;
}

/* Reads the next token as one of the current entity's numbers. */
static bool read_num(parser *P, double *x)
{
    char buf[96];
    token t;
    if (!next(P, &t))
        return fail(P, last_line(P), "truncated file: too few numbers for '%s' (expects %s)", P->kw,
                    expects(P, buf));
    if (keyword_of(t) != KW_NONE)
        return fail(P, t.line, "too few numbers for '%s' (expects %s)", P->kw, expects(P, buf));
    return to_number(P, t, x);
}

static bool read_vec(parser *P, vec3 *v)
{
    return read_num(P, &v->x) && read_num(P, &v->y) && read_num(P, &v->z);
}

/* A colour's components must not be negative (a negative light would
 * subtract light; a negative reflectance would create it). */
static bool check_color(parser *P, vec3 c, const char *what)
{
    if (c.x < 0 || c.y < 0 || c.z < 0)
        return fail(P, P->num_line, "%s %g %g %g has a negative component", what, c.x, c.y, c.z);
    return true;
}

static bool out_of_memory(parser *P, int line)
{
    return fail(P, line, "out of memory");
}

/* Notes the first line that uses a later stage's feature (scene.h), so that
 * an earlier stage can refuse it by name. */
static void use_feature(parser *P, scene_feature f, int line)
{
    if (!P->s->feature_line[f])
        P->s->feature_line[f] = line;
}

/* ------------------------------------------------------------ v: the view */

static bool is_view_item(keyword k)
{
    return k >= KW_FROM && k <= KW_FOCUS;
}

/* One resolution number: a whole number of pixels in 1 .. SCENE_MAX_RES. */
static bool read_res(parser *P, int *px)
{
    double x;
    if (!read_num(P, &x))
        return false;
    if (x != floor(x))
        return fail(P, P->num_line, "resolution %g is not a whole number", x);
    if (x < 1 || x > SCENE_MAX_RES)
        return fail(P, P->num_line, "resolution %g is outside 1 .. %d", x, SCENE_MAX_RES);
    *px = (int)x;
    return true;
}

static bool read_view_item(parser *P, keyword k, view *w)
{
    switch (k) {
    case KW_FROM:
        begin(P, "from", "3");
        return read_vec(P, &w->from);
    case KW_AT:
        begin(P, "at", "3");
        return read_vec(P, &w->at);
    case KW_UP:
        begin(P, "up", "3");
        return read_vec(P, &w->up);
    case KW_ANGLE:
        begin(P, "angle", "1");
        if (!read_num(P, &w->angle_deg))
            return false;
        if (!(w->angle_deg > 0 && w->angle_deg < 180))
            return fail(P, P->num_line, "angle %g is outside (0, 180) degrees", w->angle_deg);
        return true;
    case KW_HITHER:
        begin(P, "hither", "1");
        if (!read_num(P, &w->hither))
            return false;
        if (w->hither < 0)
            return fail(P, P->num_line, "hither %g is negative", w->hither);
        return true;
    case KW_RESOLUTION:
        begin(P, "resolution", "2");
        return read_res(P, &w->xres) && read_res(P, &w->yres);
    /* Stage 11's thin lens (Cook, Porter and Carpenter 1984). */
    case KW_APERTURE:
        begin(P, "aperture", "1");
        if (!read_num(P, &w->aperture))
            return false;
        if (w->aperture < 0)
            return fail(P, P->num_line, "aperture %g is negative (the lens radius; 0: a pinhole)", w->aperture);
        return true;
    case KW_FOCUS:
        begin(P, "focus", "1");
        if (!read_num(P, &w->focus))
            return false;
        if (!(w->focus > 0))
            return fail(P, P->num_line, "focus distance must be > 0 (got %g)", w->focus);
        return true;
    default:
        assert(!"read_view_item takes view items only");
        return false;
    }
}

/* The camera needs a direction (from != at) and an up that is neither zero
 * nor along it; `lines` holds where each item stood. */
static bool check_view(parser *P, const view *w, const int *lines)
{
    vec3 d = v3_sub(w->at, w->from);
    double dl = v3_length(d), ul = v3_length(w->up);
    if (!(dl > 0))
        return fail(P, lines[KW_AT], "'from' and 'at' are the same point");
    if (!(ul > 0))
        return fail(P, lines[KW_UP], "'up' is the zero vector");
    /* |d × up| = |d| |up| sin(angle between them). */
    if (!(v3_length(v3_cross(d, w->up)) > NFF_MIN_UP_SINE * dl * ul))
        return fail(P, lines[KW_UP], "'up' is parallel to the view direction (at - from)");
    return true;
}

static bool not_keyword(parser *P, token t);

/* `v` and the items after it, in any order, each at most once. */
static bool parse_view(parser *P, token v)
{
    if (P->view_line)
        return fail(P, v.line, "a second 'v' block (the first is on line %d)", P->view_line);
    P->view_line = v.line;
    begin(P, "v", "0");
    int lines[KW_COUNT] = {0};
    view *w = &P->s->view;
    token t;
    while (peek(P, &t)) {
        keyword k = keyword_of(t);
        if (k == KW_NONE)
            return not_keyword(P, t);
        if (!is_view_item(k))
            break;
        next(P, &t);
        if (lines[k])
            return fail(P, t.line, "'%s' given twice in the 'v' block (first on line %d)", kw_names[k],
                        lines[k]);
        lines[k] = t.line;
        if (k == KW_APERTURE || k == KW_FOCUS)
            use_feature(P, k == KW_APERTURE ? FEATURE_APERTURE : FEATURE_FOCUS, t.line);
        if (!read_view_item(P, k, w))
            return false;
    }
    static const keyword required[] = {KW_FROM, KW_AT, KW_UP, KW_ANGLE, KW_RESOLUTION};
    for (size_t i = 0; i < sizeof required / sizeof required[0]; i++)
        if (!lines[required[i]])
            return fail(P, v.line, "the 'v' block has no '%s'", kw_names[required[i]]);
    if (!check_view(P, w, lines))
        return false;
    P->s->has_view = true;
    return true;
}

/* ------------------------------------------------------------ b, l, f */

static bool parse_background(parser *P)
{
    begin(P, "b", "3");
    vec3 c;
    if (!read_vec(P, &c) || !check_color(P, c, "background colour"))
        return false;
    P->s->background = c;
    return true;
}

/* `l x y z [r g b]`: the colour is there when a number follows the position
 * on the same line (the one optional part of NFF). */
static bool parse_light(parser *P, token kw)
{
    begin(P, "l", "3, or 6 with a colour");
    light l = {.has_color = false};
    if (!read_vec(P, &l.pos))
        return false;
    token t;
    if (peek(P, &t) && t.line == P->num_line && keyword_of(t) == KW_NONE) {
        if (!read_vec(P, &l.color) || !check_color(P, l.color, "light colour"))
            return false;
        l.has_color = true;
    }
    if (scene_add_light(P->s, l) < 0)
        return out_of_memory(P, kw.line);
    return true;
}

/* `f r g b Kd Ks Shine T ior`: the material of every primitive after it,
 * emitting nothing, with a perfect mirror and refraction (stage 11's emit,
 * gloss and translucency all zero). */
static bool parse_material(parser *P, token kw)
{
    static const char *const names[8] = {"r", "g", "b", "Kd", "Ks", "Shine", "T", "index of refraction"};
    begin(P, "f", "8");
    double x[8];
    int lines[8];
    for (int i = 0; i < 8; i++) {
        if (!read_num(P, &x[i]))
            return false;
        lines[i] = P->num_line;
    }
    for (int i = 0; i < 7; i++)
        if (x[i] < 0)
            return fail(P, lines[i], "'f': %s is negative (%g)", names[i], x[i]);
    /* The SPD generators write ior 0 for opaque surfaces (T = 0), where no
     * ray is refracted; store 1 (vacuum) so that no lesson divides by 0. */
    double ior = x[7];
    if (ior == 0 && x[6] == 0)
        ior = 1;
    if (!(ior > 0))
        return fail(P, lines[7], "'f': index of refraction must be > 0 (got %g)", x[7]);
    material m = {.color = v3(x[0], x[1], x[2]), .kd = x[3], .ks = x[4], .shine = x[5], .t = x[6],
                  .ior = ior};
    P->material = scene_add_material(P->s, m);
    P->material_used = false;
    P->emit_line = 0;
    if (P->material < 0)
        return out_of_memory(P, kw.line);
    return true;
}

/* ------------------------------------------------------------ primitives */

/* Appends p with the current material, adding NFF's default (white, purely
 * diffuse) for primitives that come before any `f`. */
static bool add_default_material(parser *P)
{
    material white = {.color = v3(1, 1, 1), .kd = 1, .ks = 0, .shine = 0, .t = 0, .ior = 1};
    P->material = scene_add_material(P->s, white);
    P->material_used = false;
    return P->material >= 0 || out_of_memory(P, P->line);
}

/* The kinds that may emit (stage 11's area lights): those a light sample
 * can pick a point on by area. */
#define EMITTING_KINDS (PRIM_BIT(PRIM_SPHERE) | PRIM_BIT(PRIM_POLYGON) | PRIM_BIT(PRIM_PATCH) | PRIM_BIT(PRIM_MESH))

/* A primitive of kind k on `line` takes the current material: refused when
 * that emits and k cannot. */
static bool check_emitter(parser *P, prim_kind k, int line)
{
    if (P->emit_line && !(EMITTING_KINDS & PRIM_BIT(k)))
        return fail(P, line,
                    "a %s cannot emit light, but the 'emit' on line %d applies to it (area lights are "
                    "spheres, polygons, patches and glTF triangles; 'emit 0 0 0' ends it)",
                    prim_kind_name(k), P->emit_line);
    return true;
}

/* The motion of the `move` waiting for the primitive being added, if one
 * does (a csg node has taken it before its operands were read). */
static void take_move(parser *P, vec3 *motion)
{
    if (P->move_line)
        *motion = P->move;
    P->move_line = 0;
}

static bool add_prim(parser *P, primitive p)
{
    if (P->material < 0 && !add_default_material(P))
        return false;
    if (!check_emitter(P, p.kind, p.line))
        return false;
    p.material = P->material;
    P->material_used = true;
    p.in_csg = P->csg_depth > 0;
    take_move(P, &p.motion);
    if (scene_add_prim(P->s, p) < 0)
        return out_of_memory(P, p.line);
    return true;
}

static bool parse_sphere(parser *P, token kw)
{
    begin(P, "s", "4");
    primitive p = {.kind = PRIM_SPHERE, .line = kw.line};
    if (!read_vec(P, &p.u.sphere.center) || !read_num(P, &p.u.sphere.radius))
        return false;
    if (!(p.u.sphere.radius > 0))
        return fail(P, P->num_line, "sphere radius must be > 0 (got %g)", p.u.sphere.radius);
    return add_prim(P, p);
}

/* `c base base_r apex apex_r`: radii both >= 0 (not both 0), or both <= 0
 * for a cone seen from inside. */
static bool parse_cone(parser *P, token kw)
{
    begin(P, "c", "8");
    vec3 base, apex;
    double br, ar;
    if (!read_vec(P, &base) || !read_num(P, &br) || !read_vec(P, &apex))
        return false;
    int apex_line = P->num_line;
    if (!read_num(P, &ar))
        return false;
    if (br == 0 && ar == 0)
        return fail(P, P->num_line, "cone radii are both zero");
    if ((br < 0 && ar > 0) || (br > 0 && ar < 0))
        return fail(P, P->num_line, "cone radii %g and %g have mixed signs (both negative: inside-out)",
                    br, ar);
    if (!(v3_length(v3_sub(apex, base)) > 0))
        return fail(P, apex_line, "cone base and apex are the same point");
    primitive p = {.kind = PRIM_CONE, .line = kw.line};
    p.u.cone.base = base;
    p.u.cone.apex = apex;
    p.u.cone.base_r = fabs(br);
    p.u.cone.apex_r = fabs(ar);
    p.u.cone.inside_out = br < 0 || ar < 0;
    return add_prim(P, p);
}

/* The item count of a list (begin_list): a whole number from l->min to
 * l->max. */
static bool read_count(parser *P, const list_shape *l, int *count)
{
    double n;
    if (!read_num(P, &n))
        return false;
    if (n != floor(n))
        return fail(P, P->num_line, "%s count %g is not a whole number", l->item, n);
    if (n < l->min)
        return fail(P, P->num_line, "%s needs at least %d %s (got %.0f)", l->owner, l->min,
                    l->min == 1 ? l->item : l->items, n);
    if (n > l->max)
        return fail(P, P->num_line, "%s count %.0f is %s (at most %d)", l->item, n, l->above_max, l->max);
    *count = (int)n;
    return true;
}

/* One vertex of a `pp`: position and the normal there, made unit length. */
static bool read_patch_vertex(parser *P, int i, vec3 *pos, vec3 *normal)
{
    if (!read_vec(P, pos) || !read_vec(P, normal))
        return false;
    double len = v3_length(*normal);
    if (!(len > 0))
        return fail(P, P->num_line, "'pp' vertex %d has a zero normal", i + 1);
    *normal = v3_scale(*normal, 1.0 / len);
    return true;
}

/* `p n` then n vertices, or `pp n` then n (vertex, normal) pairs. */
static bool parse_polygon(parser *P, token kw, bool patch)
{
    const char *name = patch ? "pp" : "p";
    int per = patch ? 6 : 3, count = 0;
    begin_list(P, name, &vertex_list, 0, per);
    if (!read_count(P, &vertex_list, &count))
        return false;
    begin_list(P, name, &vertex_list, count, per);
    primitive p = {.kind = patch ? PRIM_PATCH : PRIM_POLYGON, .line = kw.line};
    p.u.poly.first = P->s->nverts;
    p.u.poly.count = count;
    for (int i = 0; i < count; i++) {
        vec3 pos, normal = v3(0, 0, 0);
        if (patch ? !read_patch_vertex(P, i, &pos, &normal) : !read_vec(P, &pos))
            return false;
        if (scene_add_vertex(P->s, pos, normal) < 0)
            return out_of_memory(P, P->num_line);
    }
    return add_prim(P, p);
}

/* ------------------------------------------------------------ stage 07's surfaces */

/* Scales *v to unit length and *d (when given) by the same factor, dividing
 * by the largest component first so that |v|² neither underflows for tiny
 * components nor overflows.  False for the zero vector. */
static bool normalise(vec3 *v, double *d)
{
    double m = fmax(fabs(v->x), fmax(fabs(v->y), fabs(v->z)));
    if (!(m > 0))
        return false;
    vec3 w = v3(v->x / m, v->y / m, v->z / m);
    double len = v3_length(w); /* in [1, √3] */
    *v = v3_scale(w, 1 / len);
    if (d)
        *d = *d / m / len; /* may overflow: the caller checks */
    return true;
}

/* The corners of a box, `xmin ymin zmin xmax ymax zmax`; `what` names it in
 * the message when a max is not above its min. */
static bool read_box(parser *P, const char *what, vec3 *lo, vec3 *hi)
{
    double x[6];
    int lines[6];
    for (int i = 0; i < 6; i++) {
        if (!read_num(P, &x[i]))
            return false;
        lines[i] = P->num_line;
    }
    for (int a = 0; a < 3; a++)
        if (!(x[a] < x[a + 3]))
            return fail(P, lines[a + 3], "%s is empty: %c from %g to %g (the min must be below the max)", what,
                        "xyz"[a], x[a], x[a + 3]);
    *lo = v3(x[0], x[1], x[2]);
    *hi = v3(x[3], x[4], x[5]);
    return true;
}

/* `quadric a b c d e f g h i j  xmin ymin zmin  xmax ymax zmax`:
 * a x² + b y² + c z² + d xy + e xz + f yz + g x + h y + i z + j = 0 inside
 * the box, the solid where the left side is < 0. */
static bool parse_quadric(parser *P, token kw)
{
    begin(P, "quadric", "16: a .. j, then xmin ymin zmin xmax ymax zmax");
    primitive p = {.kind = PRIM_QUADRIC, .line = kw.line};
    bool surface = false;
    for (int k = 0; k < 10; k++) {
        if (!read_num(P, &p.u.quadric.coef[k]))
            return false;
        surface = surface || (k < 9 && p.u.quadric.coef[k] != 0);
    }
    if (!read_box(P, "quadric clip box", &p.u.quadric.lo, &p.u.quadric.hi))
        return false;
    if (!surface)
        return fail(P, kw.line, "quadric has no surface: a .. i are all zero");
    return add_prim(P, p);
}

static bool add_halfspace(parser *P, vec3 n, double d)
{
    if (scene_add_halfspace(P->s, (halfspace){n, d}) < 0)
        return out_of_memory(P, P->num_line);
    return true;
}

/* `box xmin ymin zmin xmax ymax zmax`: the polyhedron of six half-spaces,
 * stored in the order -x, +x, -y, +y, -z, +z (n·p <= d, unit n). */
static bool parse_box(parser *P, token kw)
{
    begin(P, "box", "6: xmin ymin zmin xmax ymax zmax");
    vec3 lo, hi;
    if (!read_box(P, "box", &lo, &hi))
        return false;
    primitive p = {.kind = PRIM_POLYHEDRON, .line = kw.line};
    p.u.polyhedron.first = P->s->nplanes;
    p.u.polyhedron.count = 6;
    for (int a = 0; a < 3; a++) {
        vec3 n = v3(a == 0, a == 1, a == 2);
        if (!add_halfspace(P, v3(-(a == 0), -(a == 1), -(a == 2)), -v3_axis(lo, a)) ||
            !add_halfspace(P, n, v3_axis(hi, a)))
            return false;
    }
    return add_prim(P, p);
}

/* A polyhedron must be a solid: some point lies in all of its half-spaces,
 * and the part they enclose is finite.  Its vertices decide both
 * (scene_halfspace_box, scene.c). */
static bool check_polyhedron(parser *P, primitive *p)
{
    vec3 lo = v3(INFINITY, INFINITY, INFINITY), hi = v3(-INFINITY, -INFINITY, -INFINITY);
    bool bounded = scene_halfspace_box(P->s->planes + p->u.polyhedron.first, p->u.polyhedron.count, &lo, &hi);
    if (bounded && lo.x > hi.x)
        return fail(P, p->line, "polyhedron is empty: no point lies in all of its %d half-spaces",
                    p->u.polyhedron.count);
    if (!bounded || !v3_is_finite(lo) || !v3_is_finite(hi))
        return fail(P, p->line, "polyhedron is unbounded: its half-spaces do not enclose a finite solid");
    vec3 far = v3_max(v3_neg(lo), hi);
    if (!(far.x <= NFF_MAX_ABS && far.y <= NFF_MAX_ABS && far.z <= NFF_MAX_ABS))
        return fail(P, p->line, "polyhedron reaches beyond 1e30 of the origin");
    return true;
}

/* `polyhedron n` then n half-spaces `nx ny nz d` (n·p <= d), stored with
 * unit normals. */
static bool parse_polyhedron(parser *P, token kw)
{
    int count = 0;
    begin_list(P, "polyhedron", &plane_list, 0, 4);
    if (!read_count(P, &plane_list, &count))
        return false;
    begin_list(P, "polyhedron", &plane_list, count, 4);
    primitive p = {.kind = PRIM_POLYHEDRON, .line = kw.line};
    p.u.polyhedron.first = P->s->nplanes;
    p.u.polyhedron.count = count;
    for (int k = 0; k < count; k++) {
        vec3 n;
        double d;
        if (!read_vec(P, &n))
            return false;
        int normal_line = P->num_line;
        if (!read_num(P, &d))
            return false;
        if (!normalise(&n, &d))
            return fail(P, normal_line, "polyhedron half-space %d has a zero normal", k + 1);
        if (!(fabs(d) <= NFF_MAX_ABS))
            return fail(P, P->num_line, "polyhedron half-space %d lies beyond 1e30 of the origin (d / |n| = %g)",
                        k + 1, d);
        if (!add_halfspace(P, n, d))
            return false;
    }
    return check_polyhedron(P, &p) && add_prim(P, p);
}

/* `torus cx cy cz  ax ay az  R r`, the axis stored unit length. */
static bool parse_torus(parser *P, token kw)
{
    begin(P, "torus", "8: centre, axis, R, r");
    primitive p = {.kind = PRIM_TORUS, .line = kw.line};
    vec3 axis;
    double R, r;
    if (!read_vec(P, &p.u.torus.center) || !read_vec(P, &axis))
        return false;
    int axis_line = P->num_line;
    if (!read_num(P, &R))
        return false;
    int R_line = P->num_line;
    if (!read_num(P, &r))
        return false;
    if (!normalise(&axis, NULL))
        return fail(P, axis_line, "torus axis is the zero vector");
    if (!(R > 0))
        return fail(P, R_line, "torus radius R (centre to tube) must be > 0 (got %g)", R);
    if (!(r > 0))
        return fail(P, P->num_line, "torus tube radius r must be > 0 (got %g)", r);
    if (!(r < R))
        return fail(P, P->num_line,
                    "torus tube radius r (%g) must be below R (%g): a horn or spindle torus intersects itself", r, R);
    p.u.torus.axis = axis;
    p.u.torus.R = R;
    p.u.torus.r = r;
    return add_prim(P, p);
}

/* `blob threshold n` then n balls `x y z radius strength`. */
static bool parse_blob(parser *P, token kw)
{
    begin_list(P, "blob", &ball_list, 0, 5);
    primitive p = {.kind = PRIM_BLOB, .line = kw.line};
    double threshold;
    int count = 0;
    if (!read_num(P, &threshold))
        return false;
    if (!(threshold > 0))
        return fail(P, P->num_line, "blob threshold must be > 0 (got %g)", threshold);
    if (!read_count(P, &ball_list, &count))
        return false;
    begin_list(P, "blob", &ball_list, count, 5);
    p.u.blob.first = P->s->nballs;
    p.u.blob.count = count;
    p.u.blob.threshold = threshold;
    for (int k = 0; k < count; k++) {
        blob_ball b;
        if (!read_vec(P, &b.center) || !read_num(P, &b.radius))
            return false;
        if (!(b.radius > 0))
            return fail(P, P->num_line, "blob ball %d: radius must be > 0 (got %g)", k + 1, b.radius);
        if (!read_num(P, &b.strength))
            return false;
        if (b.strength == 0)
            return fail(P, P->num_line, "blob ball %d: strength must not be 0 (a negative one subtracts)", k + 1);
        if (scene_add_ball(P->s, b) < 0)
            return out_of_memory(P, P->num_line);
    }
    return add_prim(P, p);
}

/* `bezier` then 16 control points, row by row (P[4 i + j] weighs
 * B_i(u) B_j(v)), stored as vertices with a zero normal. */
static bool parse_bezier(parser *P, token kw)
{
    begin(P, "bezier", "48: 16 control points of 3 numbers");
    primitive p = {.kind = PRIM_BEZIER, .line = kw.line};
    p.u.bezier.first = P->s->nverts;
    bool one_point = true;
    for (int k = 0; k < 16; k++) {
        vec3 c;
        if (!read_vec(P, &c))
            return false;
        if (scene_add_vertex(P->s, c, v3(0, 0, 0)) < 0)
            return out_of_memory(P, P->num_line);
        vec3 c0 = P->s->verts[p.u.bezier.first];
        one_point = one_point && c.x == c0.x && c.y == c0.y && c.z == c0.z;
    }
    if (one_point)
        return fail(P, kw.line, "bezier patch has all 16 control points at one place (no surface)");
    return add_prim(P, p);
}

/* What may stand in a csg, for messages. */
#define CSG_SOLIDS "(s, quadric, box, polyhedron, torus, csg)"

static bool parse_csg(parser *P, token kw);

/* `union`, `intersection` or `difference` after `csg`. */
static bool read_csg_op(parser *P, csg_op *op)
{
    static const char *const names[] = {
        [CSG_UNION] = "union", [CSG_INTERSECTION] = "intersection", [CSG_DIFFERENCE] = "difference"};
    char shown[48];
    token t;
    if (!next(P, &t))
        return fail(P, last_line(P), "truncated file: 'csg' needs union, intersection or difference");
    for (int k = 0; k < 3; k++)
        if (strlen(names[k]) == t.n && memcmp(names[k], t.s, t.n) == 0) {
            *op = (csg_op)k;
            return true;
        }
    return fail(P, t.line, "csg needs union, intersection or difference, not '%s'", show(t, shown));
}

/* One operand of the csg at `kw`, read as the keyword it is and added like
 * any primitive (in_csg, since csg_depth > 0); its index in *index.  A
 * number in the second operand's place is one too many for the first. */
static bool parse_operand(parser *P, token kw, bool second, int *index)
{
    char shown[48];
    token t;
    if (!next(P, &t))
        return fail(P, last_line(P), "truncated file: the csg on line %d needs two solids " CSG_SOLIDS, kw.line);
    bool ok;
    switch (keyword_of(t)) {
    case KW_S: ok = parse_sphere(P, t); break;
    case KW_QUADRIC: ok = parse_quadric(P, t); break;
    case KW_BOX: ok = parse_box(P, t); break;
    case KW_POLYHEDRON: ok = parse_polyhedron(P, t); break;
    case KW_TORUS: ok = parse_torus(P, t); break;
    case KW_CSG: ok = parse_csg(P, t); break;
    case KW_F:
    case KW_GLOSS:
    case KW_TRANSLUCENCY:
        return fail(P, t.line,
                    "'%s' inside a csg: its solids take the material current at 'csg' (give '%s' before it)",
                    kw_names[keyword_of(t)], kw_names[keyword_of(t)]);
    case KW_EMIT:
        return fail(P, t.line, "'emit' inside a csg: a csg cannot emit light");
    case KW_MOVE:
        return fail(P, t.line, "'move' inside a csg: a csg moves as a whole (give 'move' before 'csg')");
    default:
        if (second && looks_numeric(t))
            return not_keyword(P, t);
        return fail(P, t.line, "csg needs two solids " CSG_SOLIDS ", not '%s'", show(t, shown));
    }
    *index = P->s->nprims - 1;
    return ok;
}

/* `csg union|intersection|difference A B` in prefix notation, A and B
 * solids or csg nodes themselves: the operands first, then the node that
 * refers to them (difference: A minus B).  A `move` before `csg` moves the
 * node, which is all a ray meets: its operands stand still in its frame. */
static bool parse_csg(parser *P, token kw)
{
    if (P->csg_depth == NFF_MAX_CSG_DEPTH)
        return fail(P, kw.line, "csg nested more than %d deep", NFF_MAX_CSG_DEPTH);
    primitive p = {.kind = PRIM_CSG, .line = kw.line};
    if (!check_emitter(P, PRIM_CSG, kw.line))
        return false;
    take_move(P, &p.motion);
    if (!read_csg_op(P, &p.u.csg.op))
        return false;
    P->csg_depth++;
    bool ok = parse_operand(P, kw, false, &p.u.csg.left) && parse_operand(P, kw, true, &p.u.csg.right);
    P->csg_depth--;
    return ok && add_prim(P, p);
}

/* ------------------------------------------------------------ stage 11's keywords */

/* The current material, for emit, gloss or translucency to change: NFF's
 * default white before any `f` (as a primitive there would take), and a
 * copy once a primitive has it, so that a material never changes under a
 * primitive read before; NULL when out of memory. */
static material *material_to_change(parser *P, int line)
{
    if (P->material < 0 && !add_default_material(P))
        return NULL;
    if (P->material_used) {
        int copy = scene_add_material(P->s, P->s->materials[P->material]);
        if (copy < 0) {
            out_of_memory(P, line);
            return NULL;
        }
        P->material = copy;
        P->material_used = false;
    }
    return &P->s->materials[P->material];
}

/* `emit r g b`: the surfaces after it (until `f` or `emit 0 0 0`) emit
 * radiance (r, g, b), each an area light (Cook et al. 1984, "Distributed
 * Ray Tracing": soft shadows from lights of some size). */
static bool parse_emit(parser *P, token kw)
{
    begin(P, "emit", "3");
    use_feature(P, FEATURE_EMIT, kw.line);
    vec3 e;
    if (!read_vec(P, &e) || !check_color(P, e, "emitted radiance"))
        return false;
    material *m = material_to_change(P, kw.line);
    if (!m)
        return false;
    m->emit = e;
    P->emit_line = material_emits(m) ? kw.line : 0;
    return true;
}

/* `gloss g`, `translucency g`: the reflected (transmitted) rays of the
 * current material spread about the mirror (refracted) direction in a
 * Phong lobe cos^g; 0 keeps them perfect. */
static bool parse_lobe(parser *P, token kw, bool transmitted)
{
    const char *name = transmitted ? "translucency" : "gloss";
    begin(P, name, "1");
    use_feature(P, transmitted ? FEATURE_TRANSLUCENCY : FEATURE_GLOSS, kw.line);
    double g;
    if (!read_num(P, &g))
        return false;
    if (g < 0)
        return fail(P, P->num_line, "%s exponent %g is negative (0: perfect, larger: sharper)", name, g);
    material *m = material_to_change(P, kw.line);
    if (!m)
        return false;
    *(transmitted ? &m->translucency : &m->gloss) = g;
    return true;
}

/* `move dx dy dz`: the primitive right after it moves by (dx, dy, dz) over
 * the shutter [0, 1) (motion blur). */
static bool parse_move(parser *P, token kw)
{
    if (P->move_line)
        return fail(P, kw.line, "a second 'move' before one primitive (the first is on line %d)", P->move_line);
    begin(P, "move", "3");
    use_feature(P, FEATURE_MOVE, kw.line);
    if (!read_vec(P, &P->move))
        return false;
    P->move_line = kw.line;
    return true;
}

/* ------------------------------------------------------------ the file */

/* `gltf FILE`: the triangles of a glTF file (common/scene_gltf.h) with the
 * current material, each moving by the `move` before the line, if any.
 * FILE is relative to the scene file's folder and may not leave it (no
 * absolute path, no `..`), so a scene handed to a grader cannot read what
 * lies elsewhere. */
static bool parse_gltf(parser *P, token kw)
{
    token t;
    char shown[48], file[512], path[1024], msg[768];
    if (!next(P, &t))
        return fail(P, kw.line, "truncated file: 'gltf' needs a file name");
    if (t.n >= sizeof file)
        return fail(P, t.line, "gltf file name is too long");
    memcpy(file, t.s, t.n);
    file[t.n] = '\0';
    bool up = strcmp(file, "..") == 0 || strncmp(file, "../", 3) == 0 || strstr(file, "/../") ||
              (t.n >= 3 && strcmp(file + t.n - 3, "/..") == 0);
    if (file[0] == '/' || up || strchr(file, '\\'))
        return fail(P, t.line, "gltf file '%s' lies outside the scene's folder", show(t, shown));
    const char *slash = strrchr(P->name, '/');
    int dir = slash ? (int)(slash - P->name) + 1 : 0;
    snprintf(path, sizeof path, "%.*s%s", dir, P->name, file);
    if (P->material < 0 && !add_default_material(P))
        return false;
    int first = P->s->nprims;
    if (scene_add_gltf(P->s, path, P->material, kw.line, msg, sizeof msg) != 0)
        return fail(P, kw.line, "%s", msg);
    P->material_used = true;
    vec3 motion = v3(0, 0, 0);
    take_move(P, &motion);
    for (int i = first; i < P->s->nprims; i++)
        P->s->prims[i].motion = motion;
    return true;
}

/* A token in a keyword's place that is not one. */
static bool not_keyword(parser *P, token t)
{
    char shown[48], buf[96];
    if (!looks_numeric(t))
        return fail(P, t.line, "unknown keyword '%s'", show(t, shown));
    if (!P->kw)
        return fail(P, t.line, "number '%s' where a keyword is expected", show(t, shown));
    return fail(P, t.line, "too many numbers for '%s' (expects %s)", P->kw, expects(P, buf));
}

static bool is_primitive(keyword k)
{
    return k >= KW_C && k <= KW_GLTF;
}

/* A `move` stands right before the primitive it moves: anything else in
 * between (`f`, `l`, `emit` ...) would leave unclear what moves. */
static bool move_before_nothing(parser *P, token t)
{
    return fail(P, P->move_line,
                "'move' before nothing: '%s' on line %d is not a primitive (a 'move' stands right before the "
                "primitive it moves)",
                kw_names[keyword_of(t)], t.line);
}

static bool parse_entity(parser *P, token t)
{
    keyword k = keyword_of(t);
    if (k != KW_NONE && k != KW_MOVE && P->move_line && !is_primitive(k))
        return move_before_nothing(P, t);
    switch (k) {
    case KW_NONE: return not_keyword(P, t);
    case KW_V: return parse_view(P, t);
    case KW_B: return parse_background(P);
    case KW_L: return parse_light(P, t);
    case KW_F: return parse_material(P, t);
    case KW_C: return parse_cone(P, t);
    case KW_S: return parse_sphere(P, t);
    case KW_P: return parse_polygon(P, t, false);
    case KW_PP: return parse_polygon(P, t, true);
    case KW_QUADRIC: return parse_quadric(P, t);
    case KW_BOX: return parse_box(P, t);
    case KW_POLYHEDRON: return parse_polyhedron(P, t);
    case KW_TORUS: return parse_torus(P, t);
    case KW_BLOB: return parse_blob(P, t);
    case KW_BEZIER: return parse_bezier(P, t);
    case KW_CSG: return parse_csg(P, t);
    case KW_GLTF: return parse_gltf(P, t);
    case KW_EMIT: return parse_emit(P, t);
    case KW_GLOSS: return parse_lobe(P, t, false);
    case KW_TRANSLUCENCY: return parse_lobe(P, t, true);
    case KW_MOVE: return parse_move(P, t);
    default:
        return fail(P, t.line, "'%s' outside a 'v' block", kw_names[k]);
    }
}

static bool parse_all(parser *P)
{
    if (P->len > NFF_MAX_BYTES)
        return fail(P, 1, "scene text is larger than 1 GiB");
    token t;
    bool any = false;
    while (next(P, &t)) {
        any = true;
        if (!parse_entity(P, t))
            return false;
    }
    if (!any)
        return fail(P, last_line(P), "empty scene (nothing but white space and comments)");
    if (P->move_line)
        return fail(P, P->move_line, "'move' before nothing: the file ends without a primitive after it");
    if (!P->s->has_view)
        return fail(P, last_line(P), "no 'v' block: the scene has no view");
    return true;
}

int nff_parse(const char *text, size_t len, const char *name, scene *out, char *err, size_t errlen)
{
    if (!name)
        name = "(memory)";
    parser P = {.text = text, .len = len, .line = 1, .name = name, .s = out, .err = err,
                .errlen = errlen, .material = -1};
    if (err && errlen)
        err[0] = '\0';
    scene_init(out);
    snprintf(out->path, sizeof out->path, "%s", name);
    if (!parse_all(&P)) {
        scene_free(out);
        return 1;
    }
    return 0;
}

/* ------------------------------------------------------------ files */

NFF_PRINTF(4, 5)
static int file_fail(char *err, size_t errlen, const char *path, const char *fmt, ...)
{
    if (err && errlen) {
        int k = snprintf(err, errlen, "%s: ", path);
        if (k >= 0 && (size_t)k < errlen) {
            va_list ap;
            va_start(ap, fmt);
            vsnprintf(err + k, errlen - (size_t)k, fmt, ap);
            va_end(ap);
        }
    }
    return 1;
}

/* strerror() may share one buffer between threads; strerror_r does not. */
static const char *error_text(int e, char buf[128])
{
    if (strerror_r(e, buf, 128) != 0)
        snprintf(buf, 128, "error %d", e);
    return buf;
}

/* Doubles a full buffer, up to one byte past NFF_MAX_BYTES so that an
 * over-long input is noticed; frees it and returns NULL when out of memory. */
static char *grow_buffer(char *buf, size_t *cap)
{
    size_t bigger_cap = 2 * *cap > NFF_MAX_BYTES + 1 ? NFF_MAX_BYTES + 1 : 2 * *cap;
    char *bigger = realloc(buf, bigger_cap);
    if (!bigger)
        free(buf);
    *cap = bigger_cap;
    return bigger;
}

/* Reads the whole file into a malloc'ed buffer (at most NFF_MAX_BYTES). */
static int read_file(const char *path, char **data, size_t *len, char *err, size_t errlen)
{
    char msg[128];
    FILE *f = fopen(path, "rb");
    if (!f)
        return file_fail(err, errlen, path, "cannot open: %s", error_text(errno, msg));
    /* Size the buffer from the file's size when it has one (a pipe has
     * not): one byte more, so that the first read already meets the end. */
    struct stat st;
    size_t cap = 1 << 16, n = 0;
    if (fstat(fileno(f), &st) == 0 && S_ISREG(st.st_mode) && st.st_size >= 0)
        cap = (uint64_t)st.st_size >= NFF_MAX_BYTES ? NFF_MAX_BYTES + 1 : (size_t)st.st_size + 1;
    char *buf = malloc(cap);
    while (buf) {
        n += fread(buf + n, 1, cap - n, f);
        if (n < cap || n > NFF_MAX_BYTES)
            break;
        buf = grow_buffer(buf, &cap);
    }
    int rc = 0;
    if (!buf)
        rc = file_fail(err, errlen, path, "out of memory");
    else if (ferror(f))
        rc = file_fail(err, errlen, path, "cannot read: %s", error_text(errno, msg));
    else if (n > NFF_MAX_BYTES)
        rc = file_fail(err, errlen, path, "larger than 1 GiB");
    fclose(f);
    if (rc) {
        free(buf);
        return rc;
    }
    *data = buf;
    *len = n;
    return 0;
}

static const char *xz_error(lzma_ret r)
{
    switch (r) {
    case LZMA_FORMAT_ERROR: return "not in xz format";
    case LZMA_DATA_ERROR: return "corrupt xz data";
    case LZMA_BUF_ERROR: return "truncated xz data";
    case LZMA_OPTIONS_ERROR: return "unsupported xz options";
    case LZMA_MEM_ERROR: return "out of memory";
    default: return "xz decoder failure";
    }
}

/* Decompresses an xz stream (or several, concatenated) held in memory. */
static int unxz(const char *path, const char *in, size_t in_len, char **out, size_t *out_len,
                char *err, size_t errlen)
{
    lzma_stream z = LZMA_STREAM_INIT;
    lzma_ret r = lzma_stream_decoder(&z, UINT64_MAX, LZMA_CONCATENATED);
    if (r != LZMA_OK)
        return file_fail(err, errlen, path, "cannot decompress: %s", xz_error(r));
    size_t cap = 1 << 20, n = 0;
    char *buf = malloc(cap);
    z.next_in = (const uint8_t *)in;
    z.avail_in = in_len;
    while (buf) {
        z.next_out = (uint8_t *)buf + n;
        z.avail_out = cap - n;
        r = lzma_code(&z, LZMA_FINISH);
        n = cap - z.avail_out;
        if (r != LZMA_OK || n > NFF_MAX_BYTES)
            break;
        if (n == cap)
            buf = grow_buffer(buf, &cap);
    }
    lzma_end(&z);
    int rc = 0;
    if (!buf)
        rc = file_fail(err, errlen, path, "out of memory");
    else if (n > NFF_MAX_BYTES)
        rc = file_fail(err, errlen, path, "decompresses to more than 1 GiB");
    else if (r != LZMA_STREAM_END)
        rc = file_fail(err, errlen, path, "cannot decompress: %s", xz_error(r));
    if (rc) {
        free(buf);
        return rc;
    }
    *out = buf;
    *out_len = n;
    return 0;
}

static bool ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), k = strlen(suffix);
    return n >= k && strcmp(s + n - k, suffix) == 0;
}

int nff_load(const char *path, scene *out, char *err, size_t errlen)
{
    char *text = NULL;
    size_t len = 0;
    scene_init(out);
    if (err && errlen)
        err[0] = '\0';
    if (read_file(path, &text, &len, err, errlen))
        return 1;
    if (ends_with(path, ".xz")) {
        char *plain = NULL;
        size_t plain_len = 0;
        int rc = unxz(path, text, len, &plain, &plain_len, err, errlen);
        free(text);
        if (rc)
            return rc;
        text = plain;
        len = plain_len;
    }
    int rc = nff_parse(text, len, path, out, err, errlen);
    free(text);
    return rc;
}
