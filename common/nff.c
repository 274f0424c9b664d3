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

typedef struct {
    const char *s; /* not NUL-terminated */
    size_t n;
    int line;
} token;

typedef enum {
    KW_NONE, KW_V, KW_FROM, KW_AT, KW_UP, KW_ANGLE, KW_HITHER, KW_RESOLUTION,
    KW_B, KW_L, KW_F, KW_C, KW_S, KW_P, KW_PP, KW_COUNT
} keyword;

static const char *const kw_names[KW_COUNT] = {
    "", "v", "from", "at", "up", "angle", "hither", "resolution", "b", "l", "f", "c", "s", "p", "pp",
};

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
    const char *expects; /* how many numbers it takes; NULL for a polygon */
    int count, per;      /* a polygon's vertex count (0: not read yet), numbers a vertex */
    int num_line;        /* line of the last number read */
    int view_line;       /* line of the `v` keyword, 0 before it */
    int material;        /* index of the current `f`, -1 before the first */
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
    if (t.n == 0 || t.n > 10 || t.s[0] < 'a' || t.s[0] > 'z')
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

/* The same for `p` and `pp`, whose count is known once read; the message
 * is only formatted on an error (snprintf per polygon would be slow). */
static void begin_polygon(parser *P, const char *kw, int count, int per)
{
    P->kw = kw;
    P->expects = NULL;
    P->count = count;
    P->per = per;
}

static const char *expects(const parser *P, char buf[96])
{
    if (P->expects)
        return P->expects;
    if (P->count == 0)
        snprintf(buf, 96, "a vertex count, then %d numbers a vertex", P->per);
    else
        snprintf(buf, 96, "%d: a count, then %d vertices of %d numbers", 1 + P->count * P->per,
                 P->count, P->per);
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

/* ------------------------------------------------------------ v: the view */

static bool is_view_item(keyword k)
{
    return k >= KW_FROM && k <= KW_RESOLUTION;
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

/* `f r g b Kd Ks Shine T ior`: the material of every primitive after it. */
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
    if (P->material < 0)
        return out_of_memory(P, kw.line);
    return true;
}

/* ------------------------------------------------------------ primitives */

/* Appends p with the current material, adding NFF's default (white, purely
 * diffuse) for primitives that come before any `f`. */
static bool add_prim(parser *P, primitive p)
{
    if (P->material < 0) {
        material white = {.color = v3(1, 1, 1), .kd = 1, .ks = 0, .shine = 0, .t = 0, .ior = 1};
        P->material = scene_add_material(P->s, white);
        if (P->material < 0)
            return out_of_memory(P, p.line);
    }
    p.material = P->material;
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

/* The vertex count of `p` / `pp`: a whole number from 3 to NFF_MAX_VERTS. */
static bool read_count(parser *P, int *count)
{
    double n;
    if (!read_num(P, &n))
        return false;
    if (n != floor(n))
        return fail(P, P->num_line, "vertex count %g is not a whole number", n);
    if (n < 3)
        return fail(P, P->num_line, "a polygon needs at least 3 vertices (got %.0f)", n);
    if (n > NFF_MAX_VERTS)
        return fail(P, P->num_line, "vertex count %.0f is absurd (at most %d)", n, NFF_MAX_VERTS);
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
    begin_polygon(P, name, 0, per);
    if (!read_count(P, &count))
        return false;
    begin_polygon(P, name, count, per);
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

/* ------------------------------------------------------------ the file */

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

static bool parse_entity(parser *P, token t)
{
    keyword k = keyword_of(t);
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
