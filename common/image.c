/* image.c · float RGB framebuffers and their files (PNG, PFM, PPM)
 *
 * Pixels are linear RGB floats; only the 8-bit formats see the sRGB curve,
 * applied on the way out (image_to_srgb8) and undone on the way in
 * (image_from_srgb8), so a PNG or PPM round trip is exact to 8-bit rounding
 * and a PFM round trip is exact.  Readers trust nothing in a file: every
 * header field is checked and every short read reported, as "path: message".
 * Writers go through atomic.h, so a failed write never leaves half an image.
 */
#include "image.h"

#include <errno.h>
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include <stb_image.h>
#include <stb_image_write.h>

#include "atomic.h"

/* Larger than any lecture render; smaller than what would overflow an int
 * row stride or make a corrupt header allocate gigabytes. */
#define IMAGE_MAX_SIDE 16384

static bool size_ok(int width, int height)
{
    return width > 0 && height > 0 && width <= IMAGE_MAX_SIDE && height <= IMAGE_MAX_SIDE;
}

int image_init(image *img, int width, int height)
{
    img->width = img->height = 0;
    img->rgb = NULL;
    if (!size_ok(width, height))
        return -1;
    /* calloc: all-zero bits are 0.0f, so the image starts black. */
    img->rgb = calloc((size_t)3 * width * height, sizeof *img->rgb);
    if (!img->rgb)
        return -1;
    img->width = width;
    img->height = height;
    return 0;
}

void image_free(image *img)
{
    free(img->rgb);
    img->rgb = NULL;
    img->width = img->height = 0;
}

/* ---------------------------------------------------------------- sRGB */

/* The sRGB transfer functions (IEC 61966-2-1): a line near black, a 2.4
 * power above.  Computed in double so the 8-bit round trip is exact. */
unsigned char image_to_srgb8(float linear)
{
    double v = linear;
    if (!(v > 0)) /* also NaN: lessons must not make one, but never crash on it */
        return 0;
    if (v >= 1)
        return 255;
    double s = v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1 / 2.4) - 0.055;
    return (unsigned char)(s * 255 + 0.5);
}

float image_from_srgb8(unsigned char v)
{
    double s = v / 255.0;
    return (float)(s <= 0.04045 ? s / 12.92 : pow((s + 0.055) / 1.055, 2.4));
}

/* ---------------------------------------------------------------- formats */

typedef enum { FORMAT_UNKNOWN, FORMAT_PNG, FORMAT_PFM, FORMAT_PPM } format;

static format format_of(const char *path)
{
    const char *slash = strrchr(path, '/');
    const char *dot = strrchr(slash ? slash : path, '.');
    if (!dot)
        return FORMAT_UNKNOWN;
    if (strcasecmp(dot, ".png") == 0)
        return FORMAT_PNG;
    if (strcasecmp(dot, ".pfm") == 0)
        return FORMAT_PFM;
    if (strcasecmp(dot, ".ppm") == 0)
        return FORMAT_PPM;
    return FORMAT_UNKNOWN;
}

bool image_has_extension(const char *path, const char *ext)
{
    size_t n = strlen(path), k = strlen(ext);
    return n > k && strcasecmp(path + n - k, ext) == 0;
}

static int refuse(char *why, size_t len, const char *message)
{
    snprintf(why, len, "%s", message);
    return -1;
}

/* ---------------------------------------------------------------- writing */

/* The whole image as 8-bit sRGB, rows from the top; NULL when out of memory. */
static unsigned char *to_srgb8(const image *img)
{
    size_t n = (size_t)3 * img->width * img->height;
    unsigned char *bytes = malloc(n);
    if (bytes)
        for (size_t i = 0; i < n; i++)
            bytes[i] = image_to_srgb8(img->rgb[i]);
    return bytes;
}

/* stb hands the encoded PNG over in pieces; write errors surface in
 * atomic_commit through ferror. */
static void png_sink(void *context, void *data, int size)
{
    fwrite(data, 1, (size_t)size, context);
}

static int write_png(const image *img, FILE *fp, char *why, size_t len)
{
    unsigned char *bytes = to_srgb8(img);
    if (!bytes)
        return refuse(why, len, "out of memory");
    int ok = stbi_write_png_to_func(png_sink, fp, img->width, img->height, 3, bytes, 3 * img->width);
    free(bytes);
    return ok ? 0 : refuse(why, len, "PNG encoding failed (out of memory?)");
}

static int write_ppm(const image *img, FILE *fp, char *why, size_t len)
{
    unsigned char *bytes = to_srgb8(img);
    if (!bytes)
        return refuse(why, len, "out of memory");
    fprintf(fp, "P6\n%d %d\n255\n", img->width, img->height);
    fwrite(bytes, 3, (size_t)img->width * img->height, fp);
    free(bytes);
    return 0;
}

/* Little-endian by shifting, not by memcpy, so the file is the same on any host. */
static void put_le32(unsigned char *p, float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    p[0] = (unsigned char)u;
    p[1] = (unsigned char)(u >> 8);
    p[2] = (unsigned char)(u >> 16);
    p[3] = (unsigned char)(u >> 24);
}

/* A negative scale says little-endian; PFM rows run bottom to top. */
static int write_pfm(const image *img, FILE *fp, char *why, size_t len)
{
    size_t row_floats = (size_t)3 * img->width;
    unsigned char *row = malloc(4 * row_floats);
    if (!row)
        return refuse(why, len, "out of memory");
    fprintf(fp, "PF\n%d %d\n-1.0\n", img->width, img->height);
    for (int y = img->height - 1; y >= 0; y--) {
        const float *src = img->rgb + row_floats * y;
        for (size_t i = 0; i < row_floats; i++)
            put_le32(row + 4 * i, src[i]);
        fwrite(row, 4, row_floats, fp);
    }
    free(row);
    return 0;
}

/* Checked again when writing (the folder may change meanwhile); this is
 * for finding a bad -o before the render rather than after it. */
int image_check_path(const char *path, char *err, size_t errlen)
{
    if (*path && format_of(path) == FORMAT_UNKNOWN) {
        snprintf(err, errlen, "%s: unknown image format (expected .png, .pfm or .ppm)", path);
        return -1;
    }
    return atomic_check(path, err, errlen);
}

int image_write(const image *img, const char *path, char *err, size_t errlen)
{
    char why[160];
    format f = format_of(path);
    if (f == FORMAT_UNKNOWN) {
        snprintf(err, errlen, "%s: unknown image format (expected .png, .pfm or .ppm)", path);
        return -1;
    }
    if (!img->rgb || !size_ok(img->width, img->height)) {
        snprintf(err, errlen, "%s: no image to write (%d x %d)", path, img->width, img->height);
        return -1;
    }

    atomic_file af;
    if (atomic_open(&af, path, err, errlen) != 0)
        return -1;
    int status = f == FORMAT_PNG   ? write_png(img, af.fp, why, sizeof why)
                 : f == FORMAT_PFM ? write_pfm(img, af.fp, why, sizeof why)
                                   : write_ppm(img, af.fp, why, sizeof why);
    if (status != 0) {
        atomic_abort(&af);
        snprintf(err, errlen, "%s: %s", path, why);
        return -1;
    }
    return atomic_commit(&af, err, errlen);
}

/* ---------------------------------------------------------------- reading */

static bool is_space(int c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

/* One header token into buf (at most len - 1 characters), consuming the
 * single whitespace character that ends it: after the last header field
 * that character is all that separates the header from the binary data.
 * Netpbm allows '#' comments to the end of a line between fields; PFM does not. */
static bool read_token(FILE *fp, char *buf, size_t len, bool comments)
{
    int c = getc(fp);
    while (is_space(c) || (comments && c == '#')) {
        if (c == '#')
            while (c != EOF && c != '\n')
                c = getc(fp);
        c = getc(fp);
    }
    size_t n = 0;
    bool fits = true;
    while (c != EOF && !is_space(c)) {
        if (n + 1 < len)
            buf[n++] = (char)c;
        else
            fits = false;
        c = getc(fp);
    }
    buf[n] = '\0';
    return fits && n > 0 && c != EOF;
}

/* A decimal integer of at most 9 digits (no sign, no blanks); -1 if not one. */
static long parse_count(const char *s)
{
    size_t n = strlen(s);
    if (n == 0 || n > 9 || strspn(s, "0123456789") != n)
        return -1;
    return strtol(s, NULL, 10);
}

/* Width and height, the fields PFM and PPM share after their magic. */
static int read_size(FILE *fp, bool comments, int *width, int *height, char *why, size_t len)
{
    char w[16], h[16];
    if (!read_token(fp, w, sizeof w, comments) || !read_token(fp, h, sizeof h, comments))
        return refuse(why, len, "malformed header (truncated or overlong field)");
    long wn = parse_count(w), hn = parse_count(h);
    if (wn < 0 || hn < 0)
        return refuse(why, len, "malformed header (width and height must be whole numbers)");
    if (wn == 0 || hn == 0 || wn > IMAGE_MAX_SIDE || hn > IMAGE_MAX_SIDE) {
        snprintf(why, len, "image size %s x %s is outside 1..%d a side", w, h, IMAGE_MAX_SIDE);
        return -1;
    }
    *width = (int)wn;
    *height = (int)hn;
    return 0;
}

/* Reads `size` bytes, telling a short file from an I/O error. */
static int read_exact(FILE *fp, void *buf, size_t size, char *why, size_t len)
{
    if (fread(buf, 1, size, fp) == size)
        return 0;
    return refuse(why, len, ferror(fp) ? "read error" : "truncated pixel data");
}

static float get32(const unsigned char *p, bool big_endian)
{
    uint32_t u = big_endian ? (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3]
                            : (uint32_t)p[3] << 24 | (uint32_t)p[2] << 16 | (uint32_t)p[1] << 8 | p[0];
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

/* The scale's sign gives the byte order (negative: little-endian) and its
 * magnitude multiplies the samples, as pbrt-v4 reads it. */
static int read_pfm(FILE *fp, image *img, char *why, size_t len)
{
    char magic[4], scale_text[32];
    int width, height;
    if (!read_token(fp, magic, sizeof magic, false) || strcmp(magic, "PF") != 0)
        return refuse(why, len, strcmp(magic, "Pf") == 0 ? "greyscale PFM (Pf) is not supported"
                                                        : "not a colour PFM file (no \"PF\" header)");
    if (read_size(fp, false, &width, &height, why, len) != 0)
        return -1;
    char *end = scale_text;
    double scale = 0;
    if (read_token(fp, scale_text, sizeof scale_text, false))
        scale = strtod(scale_text, &end);
    float factor = (float)fabs(scale);
    if (*end != '\0' || !(factor > 0 && isfinite(factor)))
        return refuse(why, len, "malformed header (scale must be a non-zero number)");
    bool big_endian = scale > 0;

    size_t row_floats = (size_t)3 * width;
    unsigned char *row = malloc(4 * row_floats);
    if (!row || image_init(img, width, height) != 0) {
        free(row);
        return refuse(why, len, "out of memory");
    }
    for (int y = height - 1; y >= 0; y--) {
        if (read_exact(fp, row, 4 * row_floats, why, len) != 0) {
            free(row);
            return -1;
        }
        float *dst = img->rgb + row_floats * y;
        for (size_t i = 0; i < row_floats; i++)
            dst[i] = factor * get32(row + 4 * i, big_endian); /* exact when factor is 1 */
    }
    free(row);
    return 0;
}

/* Fills rgb from 8-bit sRGB samples through a table: 256 pow calls, not 3 per pixel. */
static void from_srgb8(float *rgb, const unsigned char *bytes, size_t n)
{
    float linear[256];
    for (int i = 0; i < 256; i++)
        linear[i] = image_from_srgb8((unsigned char)i);
    for (size_t i = 0; i < n; i++)
        rgb[i] = linear[bytes[i]];
}

static int read_ppm(FILE *fp, image *img, char *why, size_t len)
{
    char magic[4], maxval[16];
    int width, height;
    if (!read_token(fp, magic, sizeof magic, true) || strcmp(magic, "P6") != 0)
        return refuse(why, len, "not a binary PPM file (no \"P6\" header)");
    if (read_size(fp, true, &width, &height, why, len) != 0)
        return -1;
    if (!read_token(fp, maxval, sizeof maxval, true) || parse_count(maxval) < 0)
        return refuse(why, len, "malformed header (maxval must be a whole number)");
    if (parse_count(maxval) != 255)
        return refuse(why, len, "only maxval 255 is supported");

    size_t n = (size_t)3 * width * height;
    unsigned char *bytes = malloc(n);
    if (!bytes || image_init(img, width, height) != 0) {
        free(bytes);
        return refuse(why, len, "out of memory");
    }
    int status = read_exact(fp, bytes, n, why, len);
    if (status == 0)
        from_srgb8(img->rgb, bytes, n);
    free(bytes);
    return status;
}

static int refuse_stb(char *why, size_t len)
{
    const char *reason = stbi_failure_reason();
    snprintf(why, len, "cannot decode PNG (%s)", reason ? reason : "unknown reason");
    return -1;
}

/* Asking stb for 3 channels makes it convert grey, grey + alpha, RGBA and
 * 16-bit files to 8-bit RGB (alpha is dropped, not composited). */
static int read_png(FILE *fp, image *img, char *why, size_t len)
{
    int width, height, channels;
    if (!stbi_info_from_file(fp, &width, &height, &channels)) {
        return refuse_stb(why, len);
    }
    /* Checked before decoding, so a forged header cannot make us allocate. */
    if (!size_ok(width, height)) {
        snprintf(why, len, "image size %d x %d is outside 1..%d a side", width, height, IMAGE_MAX_SIDE);
        return -1;
    }
    unsigned char *bytes = stbi_load_from_file(fp, &width, &height, &channels, 3);
    if (!bytes) {
        return refuse_stb(why, len);
    }
    int status = image_init(img, width, height);
    if (status == 0)
        from_srgb8(img->rgb, bytes, (size_t)3 * width * height);
    else
        refuse(why, len, "out of memory");
    stbi_image_free(bytes);
    return status;
}

int image_write_free(image *img, const char *path)
{
    char err[512];
    int status = image_write(img, path, err, sizeof err);
    if (status != 0)
        fprintf(stderr, "%s\n", err);
    image_free(img);
    return status != 0;
}

int image_read(const char *path, image *img, char *err, size_t errlen)
{
    char why[160];
    img->width = img->height = 0;
    img->rgb = NULL;
    format f = format_of(path);
    if (f == FORMAT_UNKNOWN) {
        snprintf(err, errlen, "%s: unknown image format (expected .png, .pfm or .ppm)", path);
        return -1;
    }
    FILE *fp = fopen(path, "rb");
    if (!fp) {
        int errnum = errno;
        if (strerror_r(errnum, why, sizeof why) != 0)
            snprintf(why, sizeof why, "error %d", errnum);
        snprintf(err, errlen, "%s: cannot open: %s", path, why);
        return -1;
    }
    int status = f == FORMAT_PNG   ? read_png(fp, img, why, sizeof why)
                 : f == FORMAT_PFM ? read_pfm(fp, img, why, sizeof why)
                                   : read_ppm(fp, img, why, sizeof why);
    fclose(fp);
    if (status != 0) {
        image_free(img);
        snprintf(err, errlen, "%s: %s", path, why);
        return -1;
    }
    return 0;
}
