/* image_native.h — the EXR and PNG images Iris reads and writes, without OpenImageIO
 * (image_native.c says which): image_dl.c tries these first. */
#ifndef IRIS_IMAGE_NATIVE_H
#define IRIS_IMAGE_NATIVE_H

#include "image_io.h"

#define NATIVE_ERR (-1) /* failed: err says why (missing, truncated, a full disk) */
#define NATIVE_NO 1     /* not a file these handle: OpenImageIO's */

/* As image_read and image_write (image_io.h): 0, NATIVE_ERR or NATIVE_NO. */
int native_read(const char *path, Image *img, char *err, size_t errlen);
int native_write(const char *path, const Image *img, const ImageAttribute *attrs, int nattrs, char *err,
                 size_t errlen);

#endif
