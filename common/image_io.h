/* image_io.h — the compositor's only door to OpenImageIO: a C interface over its C++ API.
 * Pixels are float, interleaved, top row first. */
#ifndef IRIS_IMAGE_IO_H
#define IRIS_IMAGE_IO_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    int width, height, channels;
    float *pixels; /* [height][width][channels], free with image_free */
} Image;

typedef struct {
    const char *name, *value;
} ImageAttribute;

/* Reads a whole image (any format OpenImageIO knows). Returns 0, or -1 with a one-line
 * reason in err (missing, unreadable, truncated, not an image). */
int image_read(const char *path, Image *img, char *err, size_t errlen);
void image_free(Image *img);

/* Writes img to path, format from the extension: ".exr" as half float, anything else as
 * 8 bits per channel (values are clamped to [0, 1] by the caller); channels other than
 * R, G, B are named band000, band001, … in order, unless the attribute
 * iris:channel_names lists as many names ("R,G,B,S1.R,…"). Attributes are stored
 * as string metadata. The file is flushed to its disk and read back whole before it
 * counts as written (a full disk that the format's writer did not report). Returns 0, or
 * -1 with err set; a failed write may leave a partial file at path, so callers write to a
 * temporary name and rename. */
int image_write(const char *path, const Image *img, const ImageAttribute *attrs, int nattrs,
                char *err, size_t errlen);

#ifdef __cplusplus
}
#endif

#endif
