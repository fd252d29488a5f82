/* image_dl.c — image_io.h for the compositor, with OpenImageIO loaded only when an image
 * is first read or written.
 *
 * Linking OpenImageIO costs about 0.4 s and 130 MiB before main (the start-up code of the
 * many libraries it pulls in), which the compositor's option check and its table-only
 * runs (--weights, --gamut) do not need. The OpenImageIO side (image_io.cpp) is built as
 * the plugin iris_image_io.so beside the compositor, and opened on demand. */
#define _DEFAULT_SOURCE /* realpath, mkdtemp, symlink */
#define _POSIX_C_SOURCE 200809L
#include "image_io.h"
#include "image_native.h"

#include <dlfcn.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef int (*ReadFn)(const char *, Image *, char *, size_t);
typedef int (*WriteFn)(const char *, const Image *, const ImageAttribute *, int, char *, size_t);

static ReadFn read_fn;
static WriteFn write_fn;

/* The plugin beside this executable, or (an installed bin/iris) in ../libexec/iris/
 * (IRIS_IMAGE_IO overrides its path). */
static int load(char *err, size_t errlen)
{
    if (read_fn && write_fn)
        return 0;
    char path[PATH_MAX + 32];
    const char *env = getenv("IRIS_IMAGE_IO");
    if (env) {
        snprintf(path, sizeof path, "%s", env);
    } else {
        ssize_t n = readlink("/proc/self/exe", path, PATH_MAX);
        if (n <= 0) {
            snprintf(err, errlen, "cannot find the compositor's own folder to load iris_image_io.so");
            return -1;
        }
        path[n] = '\0';
        char *slash = strrchr(path, '/'), *name = slash ? slash + 1 : path;
        size_t room = sizeof path - (size_t)(name - path);
        snprintf(name, room, "iris_image_io.so");
        if (access(path, R_OK))
            snprintf(name, room, "../libexec/iris/iris_image_io.so");
    }
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        snprintf(err, errlen, "cannot load the image library: %s", dlerror());
        return -1;
    }
    /* POSIX: a function pointer read back from dlsym's object pointer. */
    void *r = dlsym(h, "image_read"), *w = dlsym(h, "image_write");
    if (!r || !w) {
        snprintf(err, errlen, "'%s' lacks image_read/image_write", path);
        return -1;
    }
    memcpy(&read_fn, &r, sizeof read_fn);
    memcpy(&write_fn, &w, sizeof write_fn);
    return 0;
}

/* OpenImageIO takes a '?' in a file's name for the start of its options ("a.exr?opt"):
 * such a file is read through a link of a plain name ("in" and its extension) in a folder
 * of its own (mkdtemp, under $TMPDIR or /tmp), any name POV-Ray accepts working. */
static int read_plain_name(const char *path, Image *img, char *err, size_t errlen)
{
    const char *t = getenv("TMPDIR"), *slash = strrchr(path, '/'), *dot = strrchr(path, '.');
    char dir[PATH_MAX], link[PATH_MAX + 64];
    char *full = realpath(path, NULL);
    if (!full || snprintf(dir, sizeof dir, "%s/iris-image.XXXXXX", t && *t == '/' ? t : "/tmp") >= (int)sizeof dir ||
        !mkdtemp(dir)) {
        snprintf(err, errlen, "cannot read '%s': %s", path, full ? "no folder for a link to it" : "it is not there");
        free(full);
        return -1;
    }
    snprintf(link, sizeof link, "%s/in%s", dir, dot && (!slash || dot > slash) && !strchr(dot, '?') ? dot : "");
    int rc = symlink(full, link) ? (snprintf(err, errlen, "cannot read '%s': no link to it", path), -1)
                                 : read_fn(link, img, err, errlen);
    unlink(link);
    rmdir(dir);
    free(full);
    return rc;
}

int image_read(const char *path, Image *img, char *err, size_t errlen)
{
    int rc = native_read(path, img, err, errlen);
    if (rc != NATIVE_NO)
        return rc ? -1 : 0;
    memset(img, 0, sizeof *img);
    if (load(err, errlen))
        return -1;
    return strchr(path, '?') ? read_plain_name(path, img, err, errlen) : read_fn(path, img, err, errlen);
}

void image_free(Image *img)
{
    free(img->pixels);
    memset(img, 0, sizeof *img);
}

int image_write(const char *path, const Image *img, const ImageAttribute *attrs, int nattrs, char *err,
                size_t errlen)
{
    int rc = native_write(path, img, attrs, nattrs, err, errlen);
    if (rc != NATIVE_NO)
        return rc ? -1 : 0;
    return load(err, errlen) ? -1 : write_fn(path, img, attrs, nattrs, err, errlen);
}
