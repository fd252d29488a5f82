/* test_image_native.c — image_native.c (OpenEXRCore, libpng) against OpenImageIO
 * (image_io.cpp): the EXR and PNG it writes hold, bit for bit, the pixels OpenImageIO
 * writes; the EXRs it reads (OpenImageIO's, in each compression and pixel type it
 * handles) and the 8-bit PNGs it reads give the pixels OpenImageIO reads, bit for bit; what
 * it does not handle (a 16-bit PNG) is NATIVE_NO, a
 * damaged file NATIVE_ERR. */
#define _POSIX_C_SOURCE 200809L
#include "../../common/image_io.h"
#include "../../common/image_native.h"
#include "../lib/tap.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char dir[] = "/tmp/iris_native_XXXXXX";

static char *at(const char *name)
{
    static char buf[8][512];
    static int k;
    char *p = buf[k++ % 8];
    snprintf(p, 512, "%s/%s", dir, name);
    return p;
}

static uint32_t rng = 12345;
static uint32_t next(void)
{
    rng ^= rng << 13, rng ^= rng >> 17, rng ^= rng << 5;
    return rng;
}

/* Values a half rounds in every way: ties, subnormals, overflow, negatives, [0, 1]. */
static float value(int png)
{
    uint32_t r = next();
    if (png)
        return (float)(r % 1200) / 1000.0f - 0.1f;
    switch (r % 6) {
    case 0: return (float)(next() % 100000) / 65536.0f;
    case 1: { uint32_t b = 0x38000000u + (next() % 0x10000000u); float f; memcpy(&f, &b, 4); return f; }
    case 2: return ldexpf((float)(next() % 2048) + 0.5f, -24 - (int)(next() % 4));
    case 3: return -(float)(next() % 1000) / 7.0f;
    case 4: return 65504.0f + (float)(next() % 64);
    default: return (float)(next() % 2049) / 2048.0f;
    }
}

static Image make(int w, int h, int nch, int png)
{
    Image im = {w, h, nch, malloc(sizeof(float) * (size_t)w * (size_t)h * (size_t)nch)};
    for (size_t i = 0; i < (size_t)w * (size_t)h * (size_t)nch; i++)
        im.pixels[i] = value(png);
    return im;
}

static int same(const Image *a, const Image *b)
{
    return a->width == b->width && a->height == b->height && a->channels == b->channels &&
           !memcmp(a->pixels, b->pixels, sizeof(float) * (size_t)a->width * (size_t)a->height * (size_t)a->channels);
}

/* Both readers on one file: the pixels, the same. */
static void read_both(const char *path, Image *oiio, Image *nat, const char *what)
{
    char err[512];
    int r1 = image_read(path, oiio, err, sizeof err);
    int r2 = native_read(path, nat, err, sizeof err);
    tap_ok(r1 == 0 && r2 == 0, "%s: read by OpenImageIO and natively (%s)", what, r2 ? err : "ok");
    tap_ok(r1 == 0 && r2 == 0 && same(oiio, nat), "%s: the same pixels, bit for bit", what);
}

int main(void)
{
    if (!mkdtemp(dir)) {
        perror("mkdtemp");
        return 1;
    }
    char err[512], cmd[2048];
    const ImageAttribute attrs[] = {{"iris:scene", "a.pov"}, {"Software", "Iris"}, {"zeta", "last"}, {"abc", "x,y"}};
    static const struct { int w, h, nch; const char *names; } shapes[] = {
        {37, 23, 3, NULL}, {16, 16, 4, "R,G,B,A"}, {5, 40, 5, NULL}, {64, 33, 6, "R,G,B,S1.R,S1.G,S1.B"}, {1, 1, 1, NULL},
    };
    for (size_t s = 0; s < sizeof shapes / sizeof shapes[0]; s++) {
        Image im = make(shapes[s].w, shapes[s].h, shapes[s].nch, 0);
        ImageAttribute a[5];
        int na = 4;
        memcpy(a, attrs, sizeof attrs);
        if (shapes[s].names)
            a[na++] = (ImageAttribute){"iris:channel_names", shapes[s].names};
        char what[128];
        snprintf(what, sizeof what, "EXR %dx%d, %d channels", im.width, im.height, im.channels);
        int r1 = native_write(at("n.exr"), &im, a, na, err, sizeof err);
        tap_ok(r1 == 0, "%s: written natively (%s)", what, r1 ? err : "ok");
        int r2 = image_write(at("o.exr"), &im, a, na, err, sizeof err);
        tap_ok(r2 == 0, "%s: written by OpenImageIO (%s)", what, r2 ? err : "ok");
        Image n1 = {0}, n2 = {0}, o1 = {0}, o2 = {0};
        if (shapes[s].names && strchr(shapes[s].names, '.')) {
            /* R, G, B among other names: OpenImageIO's own channel order, so its reading */
            tap_ok(native_read(at("n.exr"), &n1, err, sizeof err) == NATIVE_NO, "%s: left to OpenImageIO to read", what);
            int ok = image_read(at("n.exr"), &o1, err, sizeof err) == 0 && image_read(at("o.exr"), &o2, err, sizeof err) == 0;
            tap_ok(ok && same(&o1, &o2), "%s: native and OpenImageIO files hold the same pixels", what);
        } else {
            read_both(at("n.exr"), &o1, &n1, what);
            read_both(at("o.exr"), &o2, &n2, what);
            tap_ok(same(&o1, &o2), "%s: native and OpenImageIO files hold the same pixels", what);
        }
        /* the attributes, as strings, and the channels' names, as OpenImageIO reports them */
        snprintf(cmd, sizeof cmd, "cd %s && iinfo -v n.exr | grep -v -e n.exr -e '^ *compression' -e '^ *oiio:' -e '^ *DateTime:' > n.txt && "
                 "iinfo -v o.exr | grep -v -e o.exr -e '^ *compression' -e '^ *oiio:' -e '^ *DateTime:' > o.txt && cmp -s n.txt o.txt", dir);
        tap_ok(system(cmd) == 0, "%s: iinfo -v reports the same header (channels, attributes)", what);
        if (s == 0) {
            /* OpenImageIO's other compressions and pixel types, read natively */
            static const char *const variants[][2] = {{"none", "half"}, {"rle", "half"}, {"zips", "half"}, {"zip", "float"},
                                                      {"rle", "float"}, {"zips", "float"}};
            for (size_t v = 0; v < sizeof variants / sizeof variants[0]; v++) {
                snprintf(cmd, sizeof cmd, "oiiotool %s --compression %s -d %s -o %s", at("o.exr"), variants[v][0],
                         variants[v][1], at("v.exr"));
                char vw[160];
                snprintf(vw, sizeof vw, "OpenImageIO's EXR, %s, %s", variants[v][0], variants[v][1]);
                tap_ok(system(cmd) == 0, "%s: made by oiiotool", vw);
                Image a1, a2;
                read_both(at("v.exr"), &a1, &a2, vw);
                image_free(&a1);
                image_free(&a2);
            }
            /* not handled natively: tiled (OpenImageIO's); damaged: an error */
            snprintf(cmd, sizeof cmd, "oiiotool %s --tile 16 16 -o %s", at("o.exr"), at("t.exr"));
            Image t;
            tap_ok(system(cmd) == 0 && native_read(at("t.exr"), &t, err, sizeof err) == NATIVE_NO,
                   "a tiled EXR is left to OpenImageIO");
            snprintf(cmd, sizeof cmd, "oiiotool %s -d uint32 -o %s", at("o.exr"), at("u.exr"));
            tap_ok(system(cmd) == 0 && native_read(at("u.exr"), &t, err, sizeof err) == NATIVE_NO,
                   "an EXR of UINT channels is left to OpenImageIO (it scales them to [0, 1])");
            snprintf(cmd, sizeof cmd, "head -c 600 %s > %s", at("o.exr"), at("cut.exr"));
            int rc = system(cmd) == 0 ? native_read(at("cut.exr"), &t, err, sizeof err) : 0;
            tap_ok(rc == NATIVE_ERR && strstr(err, "truncated"), "a truncated EXR is an error (%s)", err);
            tap_ok(native_read(at("missing.exr"), &t, err, sizeof err) == NATIVE_ERR, "a missing EXR is an error (%s)", err);
            tap_ok(native_read(at("x.tif"), &t, err, sizeof err) == NATIVE_NO, "a TIFF is left to OpenImageIO");
        }
        image_free(&n1), image_free(&n2), image_free(&o1), image_free(&o2), image_free(&im);
    }
    for (int nch = 1; nch <= 5; nch++) {
        Image im = make(29, 17, nch, 1);
        char what[64];
        snprintf(what, sizeof what, "PNG, %d channels", nch);
        const ImageAttribute pa[] = {attrs[0], attrs[1], attrs[2], attrs[3], {"iris:channel_names", nch == 3 ? "R,G,B" : "Y"}};
        int r1 = native_write(at("n.png"), &im, pa, 5, err, sizeof err);
        int mine = nch == 1 || nch == 3; /* alpha (2, 4): OpenImageIO unassociates the colours */
        tap_ok(mine ? r1 == 0 : r1 == NATIVE_NO, "%s: %s (%s)", what, mine ? "written natively" : "left to OpenImageIO",
               r1 > 0 ? "no" : r1 ? err : "ok");
        if (mine) {
            tap_ok(image_write(at("o.png"), &im, pa, 5, err, sizeof err) == 0, "%s: written by OpenImageIO", what);
            Image a1, a2;
            int ok = image_read(at("n.png"), &a1, err, sizeof err) == 0 && image_read(at("o.png"), &a2, err, sizeof err) == 0;
            tap_ok(ok && same(&a1, &a2), "%s: the same pixels as OpenImageIO's, bit for bit", what);
            snprintf(cmd, sizeof cmd, "cd %s && iinfo -v n.png | grep -e Software -e iris: -e zeta -e abc > n.txt && "
                     "iinfo -v o.png | grep -e Software -e iris: -e zeta -e abc > o.txt && cmp -s n.txt o.txt", dir);
            tap_ok(ok && system(cmd) == 0, "%s: the same text attributes", what);
            if (ok)
                image_free(&a1), image_free(&a2);
            char wr[96];
            snprintf(wr, sizeof wr, "%s (OpenImageIO's file)", what);
            read_both(at("o.png"), &a1, &a2, wr); /* iris's read-back of its PNGs, natively */
            image_free(&a1), image_free(&a2);
        }
        image_free(&im);
    }
    {
        Image t;
        snprintf(cmd, sizeof cmd, "cd %s && oiiotool --pattern checker 8x8 3 -d uint16 -o w.png", dir);
        tap_ok(system(cmd) == 0 && native_read(at("w.png"), &t, err, sizeof err) == NATIVE_NO,
               "a 16-bit PNG is left to OpenImageIO");
        snprintf(cmd, sizeof cmd, "cd %s && head -c 300 o.png > cut.png", dir);
        int rc = system(cmd) == 0 ? native_read(at("cut.png"), &t, err, sizeof err) : 0;
        tap_ok(rc == NATIVE_ERR, "a truncated PNG is an error (%s)", err);
    }
    tap_ok(native_write("/nonexistent/dir/x.exr", &(Image){1, 1, 3, (float[3]){0}}, NULL, 0, err, sizeof err) == NATIVE_ERR,
           "an EXR that cannot be written is an error (%s)", err);
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    if (system(cmd))
        return 1;
    return tap_done();
}
