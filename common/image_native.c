/* image_native.c — image_native.h: the EXR and PNG files Iris itself reads and writes, with
 * OpenEXR's C library (OpenEXRCore) and libpng, not OpenImageIO.
 *
 * Opening OpenImageIO (iris_image_io.so) costs 0.3-1 s of the dynamic loader's time (its
 * 260 libraries, 168 000 relocations), more than a small POV-Ray render takes; OpenEXRCore,
 * libpng and zlib are three. Every image of a render is one of these:
 *   read   OpenEXR scanline images, one part, not deep, no subsampling, compression NONE,
 *          RLE, ZIPS or ZIP (POV-Ray's and Iris's own: ZIP), HALF or FLOAT channels named
 *          R, G, B [, A] (returned in that order) or none of those (returned in the file's
 *          order, which is by name), as OpenImageIO returns them;
 *   write  EXR as HALF with ZIP compression, and PNG with 8 bits a channel (grey or RGB),
 *          with the header OpenImageIO writes for them (the attributes as EXR strings; in
 *          a PNG as tEXt chunks).
 * UINT channels (which OpenImageIO scales to [0, 1]) and PNGs with alpha (whose colours
 * OpenImageIO stores unassociated) would not give OpenImageIO's pixels: they are its.
 * Anything else is left to OpenImageIO (NATIVE_NO). Each file is encoded in memory, then
 * written, flushed and read back (write_verified). */
#define _POSIX_C_SOURCE 200809L
#include "image_native.h"

#include <errno.h>
#include <fcntl.h>
#include <openexr.h>
#include <png.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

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


/* ---- memory streams for OpenEXRCore ---- */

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


/* OpenEXRCore's stream: the file's bytes in memory (reading) or a growing buffer
 * (writing), and its last error message. */
typedef struct {
    const unsigned char *in;
    size_t n;
    Buf out;
    char msg[200];
} Stream;

static void exr_error(exr_const_context_t ctx, exr_result_t code, const char *msg)
{
    void *u = NULL;
    if (exr_get_user_data(ctx, &u) == EXR_ERR_SUCCESS && u)
        snprintf(((Stream *)u)->msg, sizeof ((Stream *)u)->msg, "%s", msg ? msg : exr_get_default_error_message(code));
}

static int64_t exr_mem_read(exr_const_context_t ctx, void *u, void *buf, uint64_t sz, uint64_t off,
                            exr_stream_error_func_ptr_t error_cb)
{
    (void)ctx, (void)error_cb;
    const Stream *s = u;
    if (off >= s->n)
        return 0;
    if (sz > s->n - off)
        sz = s->n - off;
    memcpy(buf, s->in + off, sz);
    return (int64_t)sz;
}

static int64_t exr_mem_size(exr_const_context_t ctx, void *u)
{
    (void)ctx;
    return (int64_t)((const Stream *)u)->n;
}

static int64_t exr_mem_write(exr_const_context_t ctx, void *u, const void *buf, uint64_t sz, uint64_t off,
                             exr_stream_error_func_ptr_t error_cb)
{
    (void)ctx, (void)error_cb;
    Buf *b = &((Stream *)u)->out;
    if (off > b->n) { /* a gap (the chunk table, written last): zeros for now */
        size_t gap = (size_t)off - b->n;
        unsigned char zero[256] = {0};
        while (gap && !b->bad) {
            size_t k = gap < sizeof zero ? gap : sizeof zero;
            put(b, zero, k);
            gap -= k;
        }
    }
    if (off + sz > b->n) {
        size_t keep = b->n;
        b->n = (size_t)off; /* put appends: overwrite from off, then extend */
        put(b, buf, (size_t)sz);
        if (b->bad)
            b->n = keep;
    } else {
        memcpy(b->d + off, buf, (size_t)sz);
    }
    return b->bad ? -1 : (int64_t)sz;
}

static exr_context_initializer_t exr_init(Stream *s)
{
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    init.error_handler_fn = exr_error;
    init.user_data = s;
    init.read_fn = exr_mem_read;
    init.size_fn = exr_mem_size;
    init.write_fn = exr_mem_write;
    init.flags = EXR_CONTEXT_FLAG_SILENT_HEADER_PARSE;
    return init;
}

/* ---- EXR reading ---- */

static uint32_t le32(const unsigned char *p) { return p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24; }

/* ---- PNG reading: 8 bits a channel, each value / 255 as OpenImageIO gives it (no gamma
 * applied: the classic libpng API applies none unless asked); 16-bit files left to it ---- */

typedef struct {
    const unsigned char *in;
    size_t n, at;
} PngIn;

static void png_in_read(png_structp png, png_bytep out, png_size_t len)
{
    PngIn *r = png_get_io_ptr(png);
    if (len > r->n - r->at)
        png_error(png, "the file ends early");
    memcpy(out, r->in + r->at, len);
    r->at += len;
}

static int png_read_native(const char *path, Image *img, char *err, size_t errlen)
{
    size_t n;
    unsigned char *f = slurp(path, &n, err, errlen);
    if (!f)
        return NATIVE_ERR;
    if (n < 8 || png_sig_cmp(f, 0, 8)) {
        free(f);
        return NATIVE_NO;
    }
    PngIn in = {f, n, 0};
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    float *volatile px = NULL;
    volatile int rc = NATIVE_ERR;
    if (!png || !info) {
        snprintf(err, errlen, "cannot read '%s': out of memory", path);
    } else if (setjmp(png_jmpbuf(png))) {
        snprintf(err, errlen, "cannot read '%s': not a whole PNG image", path);
        free(px);
        px = NULL;
    } else {
        png_set_read_fn(png, &in, png_in_read);
        png_read_info(png, info);
        if (png_get_bit_depth(png, info) == 16) {
            rc = NATIVE_NO;
        } else {
            png_set_expand(png); /* palette to RGB, low-bit grey to 8 bits, tRNS to alpha */
            png_read_update_info(png, info);
            png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
            int ch = png_get_channels(png, info);
            size_t row = png_get_rowbytes(png, info);
            unsigned char *buf = malloc(row ? row : 1);
            px = buf && w && h && ch ? malloc(sizeof(float) * (size_t)w * h * (size_t)ch) : NULL;
            if (!px) {
                free(buf);
                png_error(png, "out of memory");
            }
            for (png_uint_32 y = 0; y < h; y++) {
                png_read_row(png, buf, NULL);
                for (size_t k = 0; k < (size_t)w * (size_t)ch; k++)
                    px[(size_t)y * w * (size_t)ch + k] = buf[k] * (1.0f / 255.0f); /* as OpenImageIO converts */
            }
            png_read_end(png, NULL);
            free(buf);
            *img = (Image){(int)w, (int)h, ch, px};
            rc = 0;
        }
    }
    png_destroy_read_struct(png ? &png : NULL, info ? &info : NULL, NULL);
    free(f);
    return rc;
}

/* How reading an EXR ends: its pixels, or OpenImageIO's file (NATIVE_NO), or damaged or
 * truncated, or out of memory. */
enum { EXR_READ_OK, EXR_READ_THEIRS, EXR_READ_DAMAGED, EXR_READ_NOMEM };

/* What the pixels' decoding needs of an EXR's header. */
typedef struct {
    exr_attr_box2i_t dw;          /* the data window */
    const exr_attr_chlist_t *cl;  /* the channels */
    int nch, lpc;                 /* how many; scanlines per chunk */
} ExrLayout;

/* The header: one scanline part, HALF or FLOAT channels sampled at every pixel, a
 * compression up to ZIP; else OpenImageIO's. */
static int exr_layout(exr_context_t ctx, ExrLayout *L)
{
    int parts = 0;
    exr_storage_t storage;
    exr_compression_t comp;
    if (exr_get_count(ctx, &parts) || parts != 1 || exr_get_storage(ctx, 0, &storage) ||
        storage != EXR_STORAGE_SCANLINE)
        return EXR_READ_THEIRS;
    if (exr_get_compression(ctx, 0, &comp) || exr_get_data_window(ctx, 0, &L->dw) ||
        exr_get_channels(ctx, 0, &L->cl) || exr_get_scanlines_per_chunk(ctx, 0, &L->lpc))
        return EXR_READ_DAMAGED;
    L->nch = L->cl->num_channels;
    if (L->nch < 1 || comp > EXR_COMPRESSION_ZIP || L->dw.max.x < L->dw.min.x || L->dw.max.y < L->dw.min.y ||
        L->lpc < 1)
        return EXR_READ_THEIRS;
    for (int c = 0; c < L->nch; c++)
        if (L->cl->entries[c].x_sampling != 1 || L->cl->entries[c].y_sampling != 1 ||
            (L->cl->entries[c].pixel_type != EXR_PIXEL_HALF && L->cl->entries[c].pixel_type != EXR_PIXEL_FLOAT))
            return EXR_READ_THEIRS; /* UINT: OpenImageIO scales it to [0, 1] its own way */
    return EXR_READ_OK;
}

/* The order OpenImageIO gives: R, G, B, A first when the file has them; others then. The
 * file's channel c goes to output channel where[c]; a mixture is OpenImageIO's. */
static int exr_channel_order(const ExrLayout *L, int *where)
{
    static const char *const rgba[4] = {"R", "G", "B", "A"};
    int nch = L->nch, named = 0;
    for (int c = 0; c < nch; c++) {
        where[c] = c;
        for (int r = 0; r < 4; r++)
            if (!strcmp(L->cl->entries[c].name.str, rgba[r]))
                named++, where[c] = r;
    }
    if (named && (named != nch || (nch != 3 && nch != 4)))
        return EXR_READ_THEIRS; /* a mixture (layers, Y, DoP...): OpenImageIO's own order */
    if (named)
        for (int c = 0; c < nch; c++)
            for (int d = 0; d < c; d++)
                if (where[c] == where[d] || where[c] >= nch)
                    return EXR_READ_THEIRS;
    return EXR_READ_OK;
}

/* Each chunk decoded a channel a plane (tmp: w x lpc x nch), then interleaved into px in
 * OpenImageIO's order: OpenEXRCore 3.1's four-channel interleaving unpacker ignores where
 * each channel goes. */
static int exr_decode_chunks(exr_context_t ctx, const ExrLayout *L, const int *where, float *tmp, float *px)
{
    exr_decode_pipeline_t dec = EXR_DECODE_PIPELINE_INITIALIZER;
    int have_dec = 0, rc = EXR_READ_OK, nch = L->nch;
    long w = (long)L->dw.max.x - L->dw.min.x + 1;
    for (long y = L->dw.min.y; y <= L->dw.max.y && rc == EXR_READ_OK; y += L->lpc) {
        exr_chunk_info_t ci;
        rc = EXR_READ_DAMAGED;
        if (exr_read_scanline_chunk_info(ctx, 0, (int)y, &ci))
            break;
        if (have_dec ? exr_decoding_update(ctx, 0, &ci, &dec) : exr_decoding_initialize(ctx, 0, &ci, &dec))
            break;
        have_dec = 1;
        if (dec.channel_count != nch || ci.start_y < L->dw.min.y || ci.height < 1 || ci.height > L->lpc ||
            ci.start_y + ci.height - 1 > L->dw.max.y)
            break;
        size_t plane = (size_t)w * (size_t)ci.height;
        for (int c = 0; c < nch; c++) {
            exr_coding_channel_info_t *ch = &dec.channels[c];
            ch->decode_to_ptr = (uint8_t *)(tmp + plane * (size_t)c);
            ch->user_pixel_stride = (int32_t)sizeof(float);
            ch->user_line_stride = (int32_t)(sizeof(float) * (size_t)w);
            ch->user_data_type = EXR_PIXEL_FLOAT;
            ch->user_bytes_per_element = sizeof(float);
        }
        if (exr_decoding_choose_default_routines(ctx, 0, &dec) || exr_decoding_run(ctx, 0, &dec))
            break;
        float *out = px + (size_t)(ci.start_y - L->dw.min.y) * (size_t)w * (size_t)nch;
        for (int c = 0; c < nch; c++) {
            const float *in = tmp + plane * (size_t)c;
            for (size_t i = 0; i < plane; i++)
                out[i * (size_t)nch + (size_t)where[c]] = in[i];
        }
        rc = EXR_READ_OK;
    }
    if (have_dec)
        exr_decoding_destroy(ctx, &dec);
    return rc;
}

/* An EXR's pixels into *img, from the file's n bytes f (a single-part scanline EXR by its
 * magic and version). */
static int exr_read_native(const char *path, const unsigned char *f, size_t n, Image *img, char *err,
                           size_t errlen)
{
    Stream s = {.in = f, .n = n};
    exr_context_initializer_t init = exr_init(&s);
    exr_context_t ctx = NULL;
    ExrLayout L;
    float *px = NULL, *tmp = NULL;
    int *where = NULL;
    int rc = exr_start_read(&ctx, path, &init) != EXR_ERR_SUCCESS ? EXR_READ_DAMAGED : exr_layout(ctx, &L);
    if (rc == EXR_READ_OK && !(where = malloc(sizeof(int) * (size_t)L.nch)))
        rc = EXR_READ_NOMEM;
    if (rc == EXR_READ_OK)
        rc = exr_channel_order(&L, where);
    long w = rc == EXR_READ_OK ? (long)L.dw.max.x - L.dw.min.x + 1 : 0;
    long h = rc == EXR_READ_OK ? (long)L.dw.max.y - L.dw.min.y + 1 : 0;
    if (rc == EXR_READ_OK && (w > 1 << 20 || h > 1 << 20 || (double)w * (double)h * L.nch > 1e9))
        rc = EXR_READ_THEIRS;
    if (rc == EXR_READ_OK) {
        px = malloc(sizeof(float) * (size_t)w * (size_t)h * (size_t)L.nch);
        tmp = malloc(sizeof(float) * (size_t)w * (size_t)L.lpc * (size_t)L.nch);
        if (!px || !tmp)
            rc = EXR_READ_NOMEM;
    }
    if (rc == EXR_READ_OK && (rc = exr_decode_chunks(ctx, &L, where, tmp, px)) == EXR_READ_OK) {
        *img = (Image){(int)w, (int)h, L.nch, px};
        px = NULL;
    }
    int ret = rc == EXR_READ_OK ? 0 : rc == EXR_READ_THEIRS ? NATIVE_NO
              : rc == EXR_READ_NOMEM ? failf(err, errlen, "out of memory reading '%s'%s", path, "")
              : failf(err, errlen, "cannot read the pixels of '%s' (truncated?): %s", path,
                      s.msg[0] ? s.msg : "damaged or incomplete EXR");
    exr_finish(&ctx);
    free(where);
    free(tmp);
    free(px);
    return ret;
}

int native_read(const char *path, Image *img, char *err, size_t errlen)
{
    memset(img, 0, sizeof *img);
    if (ends_with(path, ".png"))
        return png_read_native(path, img, err, errlen);
    if (!ends_with(path, ".exr"))
        return NATIVE_NO;
    size_t n;
    unsigned char *f = slurp(path, &n, err, errlen);
    if (!f)
        return NATIVE_ERR;
    /* not a single-part scanline EXR (tiled, deep, multi-part, not an EXR): OpenImageIO */
    int rc = n < 8 || le32(f) != 20000630u || f[4] != 2 || (le32(f + 4) & 0x1a00u) ? NATIVE_NO
             : exr_read_native(path, f, n, img, err, errlen);
    free(f);
    return rc;
}

/* ---- writing ---- */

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


/* The part's header: its size, ZIP, the channels as HALF by name, every attribute (and
 * iris:channel_names, as OpenImageIO writes it); src[c], the image's channel of the file's
 * channel c (OpenEXR keeps the channels by name). 0, or -1. */
static int exr_header(exr_context_t ctx, int part, const Image *img, char (*names)[256], const ImageAttribute *attrs,
                      int nattrs, int *src)
{
    int nch = img->channels;
    const exr_attr_chlist_t *cl = NULL;
    if (exr_initialize_required_attr_simple(ctx, part, img->width, img->height, EXR_COMPRESSION_ZIP))
        return -1;
    for (int c = 0; c < nch; c++)
        if (exr_add_channel(ctx, part, names[c], EXR_PIXEL_HALF, EXR_PERCEPTUALLY_LOGARITHMIC, 1, 1))
            return -1;
    for (int k = 0; k < nattrs; k++) /* all of them, iris:channel_names too, as OpenImageIO */
        if (exr_attr_set_string(ctx, part, attrs[k].name, attrs[k].value))
            return -1;
    if (exr_get_channels(ctx, part, &cl) || cl->num_channels != nch)
        return -1;
    for (int c = 0; c < nch; c++) {
        src[c] = -1;
        for (int k = 0; k < nch && src[c] < 0; k++)
            if (!strcmp(cl->entries[c].name.str, names[k]))
                src[c] = k;
        if (src[c] < 0)
            return -1;
    }
    return 0;
}

/* The pixels, a chunk of scanlines at a time, the file's channel c from the image's src[c]. */
static int exr_encode_chunks(exr_context_t ctx, int part, const Image *img, const int *src)
{
    int nch = img->channels, w = img->width, lpc = 0, rc = 0;
    exr_encode_pipeline_t enc = EXR_ENCODE_PIPELINE_INITIALIZER;
    int have_enc = 0;
    if (exr_write_header(ctx) || exr_get_scanlines_per_chunk(ctx, part, &lpc) || lpc < 1)
        return -1;
    for (int y = 0; y < img->height && !rc; y += lpc) {
        exr_chunk_info_t ci;
        rc = -1;
        if (exr_write_scanline_chunk_info(ctx, part, y, &ci))
            break;
        if (have_enc ? exr_encoding_update(ctx, part, &ci, &enc) : exr_encoding_initialize(ctx, part, &ci, &enc))
            break;
        have_enc = 1;
        const float *row = img->pixels + (size_t)y * (size_t)w * (size_t)nch;
        for (int c = 0; c < nch; c++) {
            exr_coding_channel_info_t *ch = &enc.channels[c];
            ch->encode_from_ptr = (const uint8_t *)(row + src[c]);
            ch->user_pixel_stride = (int32_t)(sizeof(float) * (size_t)nch);
            ch->user_line_stride = (int32_t)(sizeof(float) * (size_t)nch * (size_t)w);
            ch->user_data_type = EXR_PIXEL_FLOAT;
            ch->user_bytes_per_element = sizeof(float);
        }
        if (exr_encoding_choose_default_routines(ctx, part, &enc) || exr_encoding_run(ctx, part, &enc))
            break;
        rc = 0;
    }
    if (have_enc)
        exr_encoding_destroy(ctx, &enc);
    return rc;
}

static int exr_encode(const Image *img, const ImageAttribute *attrs, int nattrs, Stream *s, const char *path)
{
    int nch = img->channels, w = img->width, h = img->height;
    if (nch < 1 || nch > 1024 || w < 1 || h < 1)
        return -1;
    char (*names)[256] = malloc(256 * (size_t)nch);
    int *src = malloc(sizeof(int) * (size_t)nch);
    if (!names || !src) {
        free(names);
        free(src);
        return -1;
    }
    names_of(img, attrs, nattrs, names);
    exr_context_initializer_t init = exr_init(s);
    init.zip_level = 4; /* as the hand-written codec had it: zlib's 6 took twice the time for 7 % less */
    exr_context_t ctx = NULL;
    int part = 0, rc = -1;
    if (!exr_start_write(&ctx, path, EXR_WRITE_FILE_DIRECTLY, &init) &&
        !exr_add_part(ctx, NULL, EXR_STORAGE_SCANLINE, &part) && !exr_header(ctx, part, img, names, attrs, nattrs, src))
        rc = exr_encode_chunks(ctx, part, img, src);
    if (exr_finish(&ctx))
        rc = -1;
    free(src);
    free(names);
    return rc || s->out.bad ? -1 : 0;
}

static void png_write_mem(png_structp p, png_bytep data, size_t n) { put(png_get_io_ptr(p), data, n); }
static void png_flush_mem(png_structp p) { (void)p; }

static void png_error_msg(png_structp p, png_const_charp msg)
{
    Stream *s = png_get_error_ptr(p);
    snprintf(s->msg, sizeof s->msg, "%s", msg);
    png_longjmp(p, 1);
}

static void png_warning_msg(png_structp p, png_const_charp msg) { (void)p, (void)msg; }

static int png_encode(const Image *img, const ImageAttribute *attrs, int nattrs, Stream *s)
{
    int nch = img->channels, w = img->width, h = img->height;
    if ((nch != 1 && nch != 3) || w < 1 || h < 1)
        return -1;
    png_text *text = calloc((size_t)(nattrs > 0 ? nattrs : 1), sizeof *text);
    unsigned char *row = malloc((size_t)w * (size_t)nch);
    png_structp p = text && row ? png_create_write_struct(PNG_LIBPNG_VER_STRING, s, png_error_msg, png_warning_msg) : NULL;
    png_infop info = p ? png_create_info_struct(p) : NULL;
    volatile int rc = -1; /* kept across libpng's longjmp */
    if (!info)
        goto done;
    if (setjmp(png_jmpbuf(p)))
        goto done;
    png_set_write_fn(p, &s->out, png_write_mem, png_flush_mem);
    png_set_filter(p, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB); /* one filter, not libpng's trial of five a row */
    png_set_IHDR(p, info, (png_uint_32)w, (png_uint_32)h, 8, nch == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    int nt = 0;
    for (int k = 0; k < nattrs; k++) {
        size_t kl = strlen(attrs[k].name);
        if (kl < 1 || kl > 79)
            continue;
        text[nt].compression = PNG_TEXT_COMPRESSION_NONE;
        text[nt].key = (char *)attrs[k].name;
        text[nt].text = (char *)attrs[k].value;
        text[nt].text_length = strlen(attrs[k].value);
        nt++;
    }
    if (nt)
        png_set_text(p, info, text, nt);
    png_write_info(p, info);
    for (int y = 0; y < h; y++) {
        const float *src = img->pixels + (size_t)y * (size_t)w * (size_t)nch;
        for (size_t i = 0; i < (size_t)w * (size_t)nch; i++) {
            float v = src[i]; /* as OpenImageIO quantises: rounded, clamped */
            row[i] = (unsigned char)(!(v > 0.0f) ? 0 : v >= 1.0f ? 255 : (int)(v * 255.0f + 0.5f));
        }
        png_write_row(p, row);
    }
    png_write_end(p, info);
    rc = 0;
done:
    if (p)
        png_destroy_write_struct(&p, info ? &info : NULL);
    free(row);
    free(text);
    return rc || s->out.bad ? -1 : 0;
}

/* A write that failed with errno E: its reason and, as image_io.cpp says it, the free space
 * on the disk holding PATH (a full disk is the usual cause). */
static int write_failed(const char *path, int e, char *err, size_t errlen)
{
    char dir[4096];
    const char *slash = strrchr(path, '/');
    snprintf(dir, sizeof dir, "%.*s", slash ? (int)(slash - path + 1) : 1, slash ? path : ".");
    struct statvfs st;
    if (statvfs(dir, &st) != 0)
        return failf(err, errlen, "cannot write '%s': %s", path, strerror(e));
    char why[256];
    snprintf(why, sizeof why, "%s; %.1f MiB free on its disk", strerror(e), (double)st.f_bavail * st.f_frsize / 1048576.0);
    return failf(err, errlen, "cannot write '%s': %s", path, why);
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
            return write_failed(path, e, err, errlen);
        }
        done += (size_t)r;
    }
    if (fsync(fd) || close(fd))
        return write_failed(path, errno, err, errlen);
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
    if (png && img->channels != 1 && img->channels != 3)
        return NATIVE_NO; /* alpha: OpenImageIO stores the colours unassociated from it */
    Stream s = {0};
    int rc = exr ? exr_encode(img, attrs, nattrs, &s, path) : png_encode(img, attrs, nattrs, &s);
    if (rc) {
        free(s.out.d);
        return failf(err, errlen, "cannot write '%s': %s", path, s.out.bad || !s.msg[0] ? "out of memory" : s.msg);
    }
    rc = write_verified(path, &s.out, err, errlen);
    free(s.out.d);
    return rc;
}
