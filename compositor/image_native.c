/* image_native.c — image_native.h: the EXR and PNG files Iris itself reads and writes, with
 * zlib alone.
 *
 * Opening OpenImageIO (iris_image_io.so) costs 0.3-1 s of the dynamic loader's time (its
 * 260 libraries, 168 000 relocations), more than a small POV-Ray render takes; every image
 * of a render is one of these:
 *   read   OpenEXR scanline images, one part, not deep, no subsampling, compression NONE,
 *          RLE, ZIPS or ZIP (POV-Ray's and Iris's own: ZIP), HALF, FLOAT or UINT channels
 *          named R, G, B [, A] (returned in that order) or none of those (returned in the
 *          file's order, which is by name), as OpenImageIO returns them;
 *   write  EXR as HALF with ZIP compression, and PNG with 8 bits a channel (1 to 4
 *          channels), with the same header OpenImageIO writes for them (the attributes as
 *          EXR strings; in a PNG as tEXt chunks).
 * Anything else is left to OpenImageIO (NATIVE_NO). */
#define _POSIX_C_SOURCE 200809L
#include "image_native.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

static int failf(char *err, size_t errlen, const char *fmt, const char *path, const char *why)
{
    snprintf(err, errlen, fmt, path, why);
    return NATIVE_ERR;
}

static int ends_with(const char *s, const char *tail)
{
    size_t n = strlen(s), m = strlen(tail);
    return n >= m && strcmp(s + n - m, tail) == 0;
}

/* ---- half floats (IEEE 754 binary16) ---- */

static float half_to_float(uint16_t h)
{
    uint32_t s = (uint32_t)(h >> 15) << 31, e = (h >> 10) & 0x1f, m = h & 0x3ff, bits;
    if (e == 0) {
        if (m == 0) {
            bits = s;
        } else { /* subnormal: normalise */
            e = 127 - 15 + 1;
            while (!(m & 0x400)) {
                m <<= 1;
                e--;
            }
            m &= 0x3ff;
            bits = s | (e << 23) | (m << 13);
        }
    } else if (e == 31) {
        bits = s | 0x7f800000u | (m << 13);
    } else {
        bits = s | ((e + 127 - 15) << 23) | (m << 13);
    }
    float f;
    memcpy(&f, &bits, sizeof f);
    return f;
}

/* Rounded to nearest, ties to even (as Imath's half(float)). */
static uint16_t float_to_half(float f)
{
    uint32_t x;
    memcpy(&x, &f, sizeof x);
    uint32_t sign = (x >> 16) & 0x8000, ax = x & 0x7fffffffu;
    if (ax >= 0x7f800000u) /* inf or NaN */
        return (uint16_t)(sign | 0x7c00 | (ax > 0x7f800000u ? 0x200 | ((ax >> 13) & 0x3ff) : 0));
    if (ax >= 0x477ff000u) /* rounds to or beyond 65520: overflow */
        return (uint16_t)(sign | 0x7c00);
    if (ax < 0x38800000u) { /* below the smallest normal half: subnormal or zero */
        if (ax < 0x33000000u)
            return (uint16_t)sign;
        uint32_t e = ax >> 23, m = (ax & 0x7fffff) | 0x800000;
        int shift = 126 - (int)e; /* 14 .. 24 */
        uint32_t r = m >> shift, rem = m & ((1u << shift) - 1), half = 1u << (shift - 1);
        if (rem > half || (rem == half && (r & 1)))
            r++;
        return (uint16_t)(sign | r);
    }
    uint32_t r = ((ax - 0x38000000u) >> 13), rem = ax & 0x1fff;
    if (rem > 0x1000 || (rem == 0x1000 && (r & 1)))
        r++;
    return (uint16_t)(sign | r);
}

/* ---- files ---- */

static unsigned char *slurp(const char *path, size_t *n, char *err, size_t errlen)
{
    int fd = open(path, O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        failf(err, errlen, "cannot read '%s': %s", path, strerror(errno));
        return NULL;
    }
    struct stat st;
    if (fstat(fd, &st) || !S_ISREG(st.st_mode)) {
        close(fd);
        failf(err, errlen, "cannot read '%s': %s", path, "not a regular file");
        return NULL;
    }
    size_t size = (size_t)st.st_size, got = 0;
    unsigned char *buf = malloc(size ? size : 1);
    while (buf && got < size) {
        ssize_t r = read(fd, buf + got, size - got);
        if (r < 0 && errno == EINTR)
            continue;
        if (r <= 0)
            break;
        got += (size_t)r;
    }
    close(fd);
    if (!buf || got != size) {
        free(buf);
        failf(err, errlen, "cannot read '%s': %s", path, buf ? "short read" : "out of memory");
        return NULL;
    }
    *n = size;
    return buf;
}

static uint32_t le32(const unsigned char *p) { return p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24; }
static uint64_t le64(const unsigned char *p) { return le32(p) | (uint64_t)le32(p + 4) << 32; }

/* ---- EXR reading ---- */

typedef struct {
    char name[256];
    int type; /* 0 UINT, 1 HALF, 2 FLOAT */
} Chan;

#define MAX_CHAN 1024

/* ZIP/RLE's byte order and predictor undone: raw (n bytes) back into out. */
static void unpredict(unsigned char *raw, size_t n, unsigned char *out)
{
    for (size_t i = 1; i < n; i++)
        raw[i] = (unsigned char)(raw[i - 1] + raw[i] - 128);
    const unsigned char *t1 = raw, *t2 = raw + (n + 1) / 2;
    for (size_t i = 0; i < n; i++)
        out[i] = (i & 1) ? *t2++ : *t1++;
}

static int rle_decode(const unsigned char *in, size_t n, unsigned char *out, size_t outn)
{
    size_t o = 0, i = 0;
    while (i < n) {
        int c = (signed char)in[i++];
        if (c < 0) {
            size_t k = (size_t)-c;
            if (i + k > n || o + k > outn)
                return -1;
            memcpy(out + o, in + i, k);
            i += k, o += k;
        } else {
            size_t k = (size_t)c + 1;
            if (i >= n || o + k > outn)
                return -1;
            memset(out + o, in[i++], k);
            o += k;
        }
    }
    return o == outn ? 0 : -1;
}

int native_read(const char *path, Image *img, char *err, size_t errlen)
{
    memset(img, 0, sizeof *img);
    if (!ends_with(path, ".exr"))
        return NATIVE_NO;
    size_t n;
    unsigned char *f = slurp(path, &n, err, errlen);
    if (!f)
        return NATIVE_ERR;
    int rc = NATIVE_NO;
    Chan *ch = malloc(sizeof(Chan) * MAX_CHAN);
    unsigned char *raw = NULL, *tmp = NULL;
    float *px = NULL;
    int nch = 0, comp = -1, x0 = 0, y0 = 0, x1 = -1, y1 = -1, have_dw = 0, sampled = 0;
    if (!ch || n < 8 || le32(f) != 20000630u || (f[4] != 2) || (le32(f + 4) & 0x1a00u))
        goto done; /* not a single-part scanline EXR (tiled, deep, multi-part): OpenImageIO */
    size_t p = 8;
    for (;;) {
        if (p >= n)
            goto trunc;
        if (f[p] == 0) {
            p++;
            break;
        }
        const char *name = (const char *)f + p;
        size_t nl = strnlen(name, n - p);
        if (p + nl >= n)
            goto trunc;
        const char *type = name + nl + 1;
        size_t tl = strnlen(type, n - (p + nl + 1));
        size_t v = p + nl + 1 + tl + 1;
        if (v + 4 > n)
            goto trunc;
        uint32_t size = le32(f + v);
        v += 4;
        if (size > n - v)
            goto trunc;
        const unsigned char *val = f + v;
        if (!strcmp(name, "channels") && !strcmp(type, "chlist")) {
            size_t q = 0;
            while (q < size && val[q]) {
                size_t l = strnlen((const char *)val + q, size - q);
                if (q + l + 17 > size || l >= sizeof ch[0].name || nch >= MAX_CHAN)
                    goto done;
                memcpy(ch[nch].name, val + q, l + 1);
                q += l + 1;
                ch[nch].type = (int)le32(val + q);
                if (le32(val + q + 8) != 1 || le32(val + q + 12) != 1)
                    sampled = 1;
                if (ch[nch].type < 0 || ch[nch].type > 2)
                    goto done;
                q += 16;
                nch++;
            }
        } else if (!strcmp(name, "compression") && size == 1) {
            comp = val[0];
        } else if (!strcmp(name, "dataWindow") && size == 16) {
            x0 = (int)le32(val), y0 = (int)le32(val + 4), x1 = (int)le32(val + 8), y1 = (int)le32(val + 12);
            have_dw = 1;
        }
        p = v + size;
    }
    if (!have_dw || nch < 1 || sampled || comp < 0 || comp > 3 || x1 < x0 || y1 < y0)
        goto done;
    /* The order OpenImageIO gives: R, G, B, A first when the file has them; others then. */
    int order[MAX_CHAN], k = 0, named = 0;
    static const char *const rgba[4] = {"R", "G", "B", "A"};
    for (int c = 0; c < nch; c++)
        for (int r = 0; r < 4; r++)
            if (!strcmp(ch[c].name, rgba[r]))
                named++;
    if (named) {
        if (named != nch || (nch != 3 && nch != 4))
            goto done; /* a mixture (layers, Y, DoP...): OpenImageIO's own order */
        for (int r = 0; r < nch; r++)
            for (int c = 0; c < nch; c++)
                if (!strcmp(ch[c].name, rgba[r]))
                    order[k++] = c;
        if (k != nch)
            goto done;
    } else {
        for (int c = 0; c < nch; c++)
            order[c] = c;
    }
    int where[MAX_CHAN]; /* the file's channel c goes to output channel where[c] */
    for (int c = 0; c < nch; c++)
        where[order[c]] = c;
    long w = (long)x1 - x0 + 1, h = (long)y1 - y0 + 1;
    if (w > 1 << 20 || h > 1 << 20 || (double)w * (double)h * nch > 1e9)
        goto done;
    size_t line = 0;
    for (int c = 0; c < nch; c++)
        line += (size_t)w * (ch[c].type == 1 ? 2 : 4);
    int lpc = comp == 3 ? 16 : 1;
    long nchunks = (h + lpc - 1) / lpc;
    if (p + 8 * (size_t)nchunks > n)
        goto trunc;
    px = malloc(sizeof(float) * (size_t)w * (size_t)h * (size_t)nch);
    raw = malloc(line * (size_t)lpc);
    tmp = malloc(line * (size_t)lpc);
    if (!px || !raw || !tmp) {
        rc = failf(err, errlen, "out of memory reading '%s'%s", path, "");
        goto done;
    }
    unsigned char *seen = calloc((size_t)nchunks, 1);
    if (!seen) {
        rc = failf(err, errlen, "out of memory reading '%s'%s", path, "");
        goto done;
    }
    for (long c = 0; c < nchunks; c++) {
        uint64_t off = le64(f + p + 8 * (size_t)c);
        if (off > n || n - off < 8) {
            free(seen);
            goto trunc;
        }
        long y = (long)(int32_t)le32(f + off);
        uint32_t size = le32(f + off + 4);
        if (size > n - off - 8 || (y - y0) % lpc || y < y0 || y > y1 || seen[(y - y0) / lpc]) {
            free(seen);
            goto trunc;
        }
        seen[(y - y0) / lpc] = 1;
        long lines = y1 - y + 1 < lpc ? y1 - y + 1 : lpc;
        size_t want = line * (size_t)lines;
        const unsigned char *data = f + off + 8;
        const unsigned char *use = data;
        if (size != want) {
            if (comp == 0) {
                free(seen);
                goto trunc;
            }
            if (comp == 1) {
                if (rle_decode(data, size, tmp, want)) {
                    free(seen);
                    goto trunc;
                }
            } else {
                uLongf got = (uLongf)want;
                if (uncompress(tmp, &got, data, size) != Z_OK || got != want) {
                    free(seen);
                    goto trunc;
                }
            }
            unpredict(tmp, want, raw);
            use = raw;
        }
        /* line by line, channel by channel */
        size_t q = 0;
        for (long l = 0; l < lines; l++) {
            float *row = px + (size_t)(y - y0 + l) * (size_t)w * (size_t)nch;
            for (int cc = 0; cc < nch; cc++) {
                int o = where[cc];
                for (long x = 0; x < w; x++) {
                    float v;
                    if (ch[cc].type == 1) {
                        v = half_to_float((uint16_t)(use[q] | use[q + 1] << 8));
                        q += 2;
                    } else if (ch[cc].type == 2) {
                        uint32_t b = le32(use + q);
                        memcpy(&v, &b, sizeof v);
                        q += 4;
                    } else {
                        v = (float)le32(use + q);
                        q += 4;
                    }
                    row[(size_t)x * (size_t)nch + (size_t)o] = v;
                }
            }
        }
    }
    free(seen);
    img->width = (int)w;
    img->height = (int)h;
    img->channels = nch;
    img->pixels = px;
    px = NULL;
    rc = 0;
    goto done;
trunc:
    rc = failf(err, errlen, "cannot read the pixels of '%s' (truncated?): %s", path, "damaged or incomplete EXR");
done:
    free(px);
    free(raw);
    free(tmp);
    free(ch);
    free(f);
    return rc;
}

/* ---- writing ---- */

typedef struct {
    unsigned char *d;
    size_t n, cap;
    int bad;
} Buf;

static void put(Buf *b, const void *s, size_t n)
{
    if (b->bad)
        return;
    if (b->n + n > b->cap) {
        size_t cap = b->cap ? 2 * b->cap : 4096;
        while (cap < b->n + n)
            cap *= 2;
        unsigned char *d = realloc(b->d, cap);
        if (!d) {
            b->bad = 1;
            return;
        }
        b->d = d, b->cap = cap;
    }
    memcpy(b->d + b->n, s, n);
    b->n += n;
}

static void put32(Buf *b, uint32_t v)
{
    unsigned char c[4] = {(unsigned char)v, (unsigned char)(v >> 8), (unsigned char)(v >> 16), (unsigned char)(v >> 24)};
    put(b, c, 4);
}

static void put64(Buf *b, uint64_t v)
{
    put32(b, (uint32_t)v);
    put32(b, (uint32_t)(v >> 32));
}

static void put_attr(Buf *b, const char *name, const char *type, const void *v, uint32_t size)
{
    put(b, name, strlen(name) + 1);
    put(b, type, strlen(type) + 1);
    put32(b, size);
    put(b, v, size);
}

/* The channels' names, as image_io.h gives them. */
static int names_of(const Image *img, const ImageAttribute *attrs, int nattrs, char (*names)[256])
{
    for (int k = 0; k < nattrs; k++) {
        if (strcmp(attrs[k].name, "iris:channel_names"))
            continue;
        const char *s = attrs[k].value;
        int c = 0;
        for (;;) {
            const char *e = strchr(s, ',');
            size_t l = e ? (size_t)(e - s) : strlen(s);
            if (c < img->channels && l < 256) {
                memcpy(names[c], s, l);
                names[c][l] = '\0';
            }
            c++;
            if (!e)
                break;
            s = e + 1;
        }
        if (c == img->channels)
            return 0;
    }
    for (int c = 0; c < img->channels; c++)
        if (img->channels == 3)
            snprintf(names[c], 256, "%s", c == 0 ? "R" : c == 1 ? "G" : "B");
        else
            snprintf(names[c], 256, "band%03d", c);
    return 0;
}

static int cmp_name(const void *a, const void *b, void *names)
{
    return strcmp(((char (*)[256])names)[*(const int *)a], ((char (*)[256])names)[*(const int *)b]);
}

/* Sorting the few channels by name (EXR keeps them so): insertion sort. */
static void sort_channels(int *idx, int n, char (*names)[256])
{
    for (int i = 1; i < n; i++)
        for (int j = i; j > 0 && cmp_name(&idx[j - 1], &idx[j], names) > 0; j--) {
            int t = idx[j];
            idx[j] = idx[j - 1];
            idx[j - 1] = t;
        }
}

static int exr_encode(const Image *img, const ImageAttribute *attrs, int nattrs, Buf *b)
{
    int nch = img->channels, w = img->width, h = img->height;
    if (nch < 1 || nch > MAX_CHAN || w < 1 || h < 1)
        return -1;
    char (*names)[256] = malloc(256 * (size_t)nch);
    int *idx = malloc(sizeof(int) * (size_t)nch);
    if (!names || !idx) {
        free(names);
        free(idx);
        return -1;
    }
    names_of(img, attrs, nattrs, names);
    for (int c = 0; c < nch; c++)
        idx[c] = c;
    sort_channels(idx, nch, names);
    static const unsigned char magic[8] = {0x76, 0x2f, 0x31, 0x01, 2, 0, 0, 0};
    put(b, magic, 8);
    /* the attributes, in the order OpenImageIO writes them (OpenEXR's: by name) */
    Buf cl = {0};
    for (int c = 0; c < nch; c++) {
        put(&cl, names[idx[c]], strlen(names[idx[c]]) + 1);
        put32(&cl, 1);                       /* HALF */
        put32(&cl, 0);                       /* pLinear, reserved */
        put32(&cl, 1), put32(&cl, 1);        /* sampling */
    }
    put(&cl, "", 1);
    put_attr(b, "channels", "chlist", cl.d, (uint32_t)cl.n);
    int clbad = cl.bad;
    free(cl.d);
    unsigned char zip = 3, order = 0;
    put_attr(b, "compression", "compression", &zip, 1);
    Buf box = {0};
    put32(&box, 0), put32(&box, 0), put32(&box, (uint32_t)(w - 1)), put32(&box, (uint32_t)(h - 1));
    if (!box.bad) {
        put_attr(b, "dataWindow", "box2i", box.d, 16);
        put_attr(b, "displayWindow", "box2i", box.d, 16);
    }
    int boxbad = box.bad;
    free(box.d);
    /* the strings, by name, between displayWindow and lineOrder as OpenEXR sorts them */
    int *ai = malloc(sizeof(int) * (size_t)(nattrs > 0 ? nattrs : 1)), na = 0;
    for (int k = 0; ai && k < nattrs; k++)
        if (strcmp(attrs[k].name, "iris:channel_names"))
            ai[na++] = k;
    for (int i = 1; ai && i < na; i++)
        for (int j = i; j > 0 && strcmp(attrs[ai[j - 1]].name, attrs[ai[j]].name) > 0; j--) {
            int t = ai[j];
            ai[j] = ai[j - 1];
            ai[j - 1] = t;
        }
    int done_lo = 0;
    for (int i = 0; ai && i < na; i++) {
        const ImageAttribute *a = &attrs[ai[i]];
        if (!done_lo && strcmp(a->name, "lineOrder") > 0) {
            put_attr(b, "lineOrder", "lineOrder", &order, 1);
            done_lo = 1;
        }
        put_attr(b, a->name, "string", a->value, (uint32_t)strlen(a->value));
    }
    if (!done_lo)
        put_attr(b, "lineOrder", "lineOrder", &order, 1);
    free(ai);
    float one = 1.0f, zero2[2] = {0, 0};
    put_attr(b, "pixelAspectRatio", "float", &one, 4);
    put_attr(b, "screenWindowCenter", "v2f", zero2, 8);
    put_attr(b, "screenWindowWidth", "float", &one, 4);
    put(b, "", 1);
    int nchunks = (h + 15) / 16;
    size_t table = b->n;
    for (int c = 0; c < nchunks; c++)
        put64(b, 0);
    size_t line = (size_t)w * 2 * (size_t)nch;
    unsigned char *raw = malloc(line * 16), *pre = malloc(line * 16);
    uLong zcap = compressBound((uLong)(line * 16));
    unsigned char *z = malloc(zcap);
    int rc = (raw && pre && z && !clbad && !boxbad) ? 0 : -1;
    for (int c = 0; !rc && c < nchunks; c++) {
        int y = 16 * c, lines = h - y < 16 ? h - y : 16;
        size_t q = 0;
        for (int l = 0; l < lines; l++) {
            const float *row = img->pixels + (size_t)(y + l) * (size_t)w * (size_t)nch;
            for (int k = 0; k < nch; k++)
                for (int x = 0; x < w; x++) {
                    uint16_t v = float_to_half(row[(size_t)x * (size_t)nch + (size_t)idx[k]]);
                    raw[q++] = (unsigned char)v;
                    raw[q++] = (unsigned char)(v >> 8);
                }
        }
        /* OpenEXR's ZIP: bytes split into even and odd halves, then differences */
        unsigned char *t1 = pre, *t2 = pre + (q + 1) / 2;
        for (size_t i = 0; i < q; i++)
            *((i & 1) ? t2++ : t1++) = raw[i];
        int prev = pre[0];
        for (size_t i = 1; i < q; i++) {
            int d = (int)pre[i] - prev + (128 + 256);
            prev = pre[i];
            pre[i] = (unsigned char)d;
        }
        uLongf zn = zcap;
        if (compress2(z, &zn, pre, (uLong)q, 4) != Z_OK) {
            rc = -1;
            break;
        }
        uint64_t off = b->n;
        memcpy(b->d + table + 8 * (size_t)c, (unsigned char[8]){(unsigned char)off, (unsigned char)(off >> 8),
               (unsigned char)(off >> 16), (unsigned char)(off >> 24), (unsigned char)(off >> 32),
               (unsigned char)(off >> 40), (unsigned char)(off >> 48), (unsigned char)(off >> 56)}, 8);
        put32(b, (uint32_t)y);
        if (zn < q) {
            put32(b, (uint32_t)zn);
            put(b, z, zn);
        } else {
            put32(b, (uint32_t)q);
            put(b, raw, q);
        }
        if (b->bad)
            rc = -1;
    }
    free(raw);
    free(pre);
    free(z);
    free(names);
    free(idx);
    return rc || b->bad ? -1 : 0;
}

static void put_be32(Buf *b, uint32_t v)
{
    unsigned char c[4] = {(unsigned char)(v >> 24), (unsigned char)(v >> 16), (unsigned char)(v >> 8), (unsigned char)v};
    put(b, c, 4);
}

static void png_chunk(Buf *b, const char *type, const void *data, size_t n)
{
    put_be32(b, (uint32_t)n);
    size_t at = b->n;
    put(b, type, 4);
    put(b, data, n);
    if (b->bad)
        return;
    uLong crc = crc32(0L, b->d + at, (uInt)(n + 4));
    put_be32(b, (uint32_t)crc);
}

static int png_encode(const Image *img, const ImageAttribute *attrs, int nattrs, Buf *b)
{
    int nch = img->channels, w = img->width, h = img->height;
    static const int colour[5] = {0, 0, 4, 2, 6};
    if (nch < 1 || nch > 4 || w < 1 || h < 1)
        return -1;
    static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    put(b, sig, 8);
    unsigned char ihdr[13] = {(unsigned char)(w >> 24), (unsigned char)(w >> 16), (unsigned char)(w >> 8), (unsigned char)w,
                              (unsigned char)(h >> 24), (unsigned char)(h >> 16), (unsigned char)(h >> 8), (unsigned char)h,
                              8, (unsigned char)colour[nch], 0, 0, 0};
    png_chunk(b, "IHDR", ihdr, 13);
    for (int k = 0; k < nattrs; k++) {
        size_t kl = strlen(attrs[k].name), vl = strlen(attrs[k].value);
        if (kl < 1 || kl > 79 || !strcmp(attrs[k].name, "iris:channel_names"))
            continue;
        char *t = malloc(kl + 1 + vl);
        if (!t)
            return -1;
        memcpy(t, attrs[k].name, kl + 1);
        memcpy(t + kl + 1, attrs[k].value, vl);
        png_chunk(b, "tEXt", t, kl + 1 + vl);
        free(t);
    }
    size_t row = 1 + (size_t)w * (size_t)nch, rawn = row * (size_t)h;
    unsigned char *raw = malloc(rawn);
    uLong zcap = compressBound((uLong)rawn);
    unsigned char *z = malloc(zcap);
    if (!raw || !z) {
        free(raw);
        free(z);
        return -1;
    }
    /* each row with the Sub filter (1): the difference from the pixel to the left */
    for (int y = 0; y < h; y++) {
        unsigned char *r = raw + (size_t)y * row;
        const float *src = img->pixels + (size_t)y * (size_t)w * (size_t)nch;
        r[0] = 1;
        for (size_t i = 0; i < (size_t)w * (size_t)nch; i++) {
            float v = src[i];
            int q = !(v > 0.0f) ? 0 : v >= 1.0f ? 255 : (int)(v * 255.0f + 0.5f);
            r[1 + i] = (unsigned char)q;
        }
        for (size_t i = (size_t)w * (size_t)nch; i >= (size_t)nch + 1; i--)
            r[i] = (unsigned char)(r[i] - r[i - (size_t)nch]);
    }
    uLongf zn = zcap;
    int rc = compress2(z, &zn, raw, (uLong)rawn, 6) == Z_OK ? 0 : -1;
    if (!rc)
        png_chunk(b, "IDAT", z, zn);
    png_chunk(b, "IEND", "", 0);
    free(raw);
    free(z);
    return rc || b->bad ? -1 : 0;
}

/* The bytes onto the disk, flushed, and read back the same, or the write failed. */
static int write_verified(const char *path, const Buf *b, char *err, size_t errlen)
{
    int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0)
        return failf(err, errlen, "cannot write '%s': %s", path, strerror(errno));
    size_t done = 0;
    while (done < b->n) {
        ssize_t r = write(fd, b->d + done, b->n - done);
        if (r < 0 && errno == EINTR)
            continue;
        if (r <= 0) {
            int e = r < 0 ? errno : ENOSPC;
            close(fd);
            return failf(err, errlen, "cannot write '%s': %s", path, strerror(e));
        }
        done += (size_t)r;
    }
    if (fsync(fd) || close(fd))
        return failf(err, errlen, "cannot write '%s': %s", path, strerror(errno));
    size_t n;
    unsigned char *back = slurp(path, &n, err, errlen);
    if (!back)
        return NATIVE_ERR;
    int same = n == b->n && memcmp(back, b->d, n) == 0;
    free(back);
    if (!same)
        return failf(err, errlen, "cannot write '%s': %s", path, "it does not read back as written");
    return 0;
}

int native_write(const char *path, const Image *img, const ImageAttribute *attrs, int nattrs, char *err,
                 size_t errlen)
{
    int exr = ends_with(path, ".exr"), png = ends_with(path, ".png");
    if (!exr && !png)
        return NATIVE_NO;
    if (png && (img->channels < 1 || img->channels > 4))
        return NATIVE_NO;
    Buf b = {0};
    int rc = exr ? exr_encode(img, attrs, nattrs, &b) : png_encode(img, attrs, nattrs, &b);
    if (rc) {
        free(b.d);
        return failf(err, errlen, "cannot write '%s': %s", path, "out of memory");
    }
    rc = write_verified(path, &b, err, errlen);
    free(b.d);
    return rc;
}
