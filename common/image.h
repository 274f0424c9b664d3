/* image.h · float RGB framebuffers and their files
 *
 * An image is width × height pixels of three floats (linear RGB), rows from
 * the top, stored in `rgb[3 * (y * width + x) + c]`.
 *
 * Files: the extension chooses the format.
 *   .png  8-bit sRGB through stb_image_write (tone map: clamp to [0, 1], then
 *         the sRGB transfer curve); read through stb_image (decoded back to linear)
 *   .pfm  32-bit float little-endian "PF" (linear, exact); read and written.
 *         PFM stores rows bottom to top; the reader and writer flip.
 *   .ppm  8-bit binary "P6" sRGB like PNG; read and written.
 * Writing goes to a temporary file beside the target, which is renamed over
 * it only when complete: an interrupted or failed write never leaves a
 * truncated image.  Errors return non-zero and write "path: message" to err.
 *
 *   image_init(img, w, h)     allocates a black image; 0 on success
 *   image_free(img)           releases it (safe on a zeroed image)
 *   image_get/image_set       one pixel
 *   image_write(img, path, err, errlen), image_read(path, img, err, errlen)
 *   image_write_free(img, path)
 *                             image_write, its message (if any) on stderr, then
 *                             image_free(img): for a tool's one extra picture;
 *                             0, or 1 when it was not written
 *   image_check_path(path, err, errlen)
 *                             whether image_write could write path now: a known
 *                             extension and a writable folder (atomic_check);
 *                             0, or -1 with "path: why" in err
 *   image_has_extension(path, ext)
 *                             whether path ends in ext (".pfm"), in any case:
 *                             how a file's format is chosen
 *   image_to_srgb8(linear)    one channel: clamp to [0, 1], sRGB-encode, round to 0..255
 *   image_from_srgb8(byte)    the inverse (to linear)
 */
#ifndef RT_IMAGE_H
#define RT_IMAGE_H

#include <stdbool.h>
#include <stddef.h>

#include "vec3.h"

typedef struct {
    int width, height;
    float *rgb;
} image;

int image_init(image *img, int width, int height);
void image_free(image *img);

static inline vec3 image_get(const image *img, int x, int y)
{
    const float *p = img->rgb + 3 * ((size_t)y * img->width + x);
    return v3(p[0], p[1], p[2]);
}
static inline void image_set(image *img, int x, int y, vec3 c)
{
    float *p = img->rgb + 3 * ((size_t)y * img->width + x);
    p[0] = (float)c.x; p[1] = (float)c.y; p[2] = (float)c.z;
}

int image_write(const image *img, const char *path, char *err, size_t errlen);
int image_write_free(image *img, const char *path);
int image_read(const char *path, image *img, char *err, size_t errlen);
int image_check_path(const char *path, char *err, size_t errlen);
bool image_has_extension(const char *path, const char *ext);
unsigned char image_to_srgb8(float linear);
float image_from_srgb8(unsigned char v);

#endif
