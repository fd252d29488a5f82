/* output.c — the EXR's and PNG's pixels and attributes, written (output.h). */
#include "output.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../common/colour.h"
#include "composite.h"
#include "polar.h"
#include "stage.h"
#include "status.h"

#ifndef IRIS_VERSION
#define IRIS_VERSION "unknown"
#endif

static void attr_list(char *buf, size_t len, const BandSet *b, const double *v, int stride, int n)
{
    size_t used = 0;
    buf[0] = '\0';
    for (int k = 0; k < b->count && used + 32 < len; k++)
        for (int c = 0; c < n; c++)
            used += (size_t)snprintf(buf + used, len - used, "%s%.9g", used ? "," : "", v[k * stride + c]);
}

/* How the image was made: the table set's key (.tables-key beside --bands: the hashes of
 * tablegen, raingen and the data, then the options) into key and opts ("unknown" without). */
static void tables_key(const CompositorOptions *o, char *key, size_t keylen, char *opts, size_t optslen)
{
    snprintf(key, keylen, "unknown");
    snprintf(opts, optslen, "unknown");
    char path[4200], line[2048];
    const char *slash = o->bands_path ? strrchr(o->bands_path, '/') : NULL;
    if (!o->bands_path ||
        snprintf(path, sizeof path, "%.*s.tables-key", slash ? (int)(slash - o->bands_path + 1) : 0, o->bands_path) >=
            (int)sizeof path)
        return;
    FILE *f = fopen(path, "r");
    size_t kn = 0;
    while (f && fgets(line, sizeof line, f)) {
        line[strcspn(line, "\r\n")] = '\0';
        for (char *c = line; *c; c++)
            if ((unsigned char)*c < 0x20)
                *c = ' ';
        if (!strncmp(line, "options ", 8))
            snprintf(opts, optslen, "%s", line + 8);
        else if (kn + strlen(line) + 2 < keylen)
            kn += (size_t)snprintf(key + kn, keylen - kn, "%s%s", kn ? ", " : "", line);
    }
    if (f)
        fclose(f);
}

/* The bands' edges, lo and hi of each, as one list. */
static void band_edges(const BandSet *bands, char *buf, size_t len)
{
    buf[0] = '\0';
    double *ed = malloc(sizeof(double) * 2 * (size_t)bands->count);
    for (int k = 0; ed && k < bands->count; k++) {
        ed[2 * k] = bands->lo_nm[k];
        ed[2 * k + 1] = bands->hi_nm[k];
    }
    if (ed)
        attr_list(buf, len, bands, ed, 2, 2);
    free(ed);
}

/* The outputs' attributes: what the bands, colours, exposure and polarizer were, how the
 * image was made (iris's version, the table set's key and options, POV-Ray's version), and
 * with --stokes what the Stokes channels are. The texts live in static buffers. The PNG
 * gets attrs[2..7] (OUT_PNG_ATTRS), the rain's bands attrs[0..5]. */
#define OUT_ATTRS 15
#define OUT_PNG_ATTRS 6
static int out_attrs(const CompositorOptions *o, const BandSet *bands, const Colour *col, ImageAttribute *attrs)
{
    static char lam[65536], edges[65536], weights[200000], expo[64], pol[256], names[256], key[1024], opts[2048];
    tables_key(o, key, sizeof key, opts, sizeof opts);
    attr_list(lam, sizeof lam, bands, bands->lambda_nm, 1, 1);
    band_edges(bands, edges, sizeof edges);
    attr_list(weights, sizeof weights, bands, &col->xyz_w[0][0], 3, 3);
    snprintf(expo, sizeof expo, "%g", o->exposure_ev);
    polar_describe(o, pol, sizeof pol);
    polar_channel_names(o, names, sizeof names);
    const ImageAttribute all[OUT_ATTRS] = {
        { "iris:bands_nm", lam },
        { "iris:band_edges_nm", edges },
        { "iris:version", IRIS_VERSION },
        { "iris:tables", key },
        { "iris:tables_options", opts },
        { "iris:povray", o->povray_version ? o->povray_version : "unknown" },
        { "iris:cmf", "CIE 1931 2-degree standard observer, integrated over each band" },
        { "iris:illuminant", col->illum_name },
        { "iris:band_weights_xyz", weights },
        { "iris:colour_space", o->xyz_out ? "CIE XYZ" : "linear sRGB (BT.709 primaries, D65 white)" },
        { "iris:gamut_mapping", "desaturate towards equal-luminance grey" },
        { "iris:exposure_ev", expo },
        { "iris:polarizer", pol },
        { "iris:stokes", "S0, S1, S2: the linear Stokes parameters of the light before the polarizer, "
                         "S1 along the image's x axis (+) against y (-), S2 at +45 deg (counter-clockwise) "
                         "against -45 deg, per channel by the plain colour matrix (not gamut-mapped; "
                         "through an axis at psi: ((1+e) S0 + (1-e)(S1 cos 2psi + S2 sin 2psi)) / 2); "
                         "DoP: the degree of polarization of the luminance, sqrt(S1^2 + S2^2) / S0 of Y; "
                         "the scene's own light unpolarized" },
        { "iris:channel_names", names },
    };
    memcpy(attrs, all, sizeof all);
    return OUT_ATTRS - (o->stokes ? 0 : 2);
}

/* The EXR's pixels into out (3 channels, or 3 + POLAR_STOKES_CHANNELS with --stokes):
 * linear, through the polarizer, gamut-mapped (or XYZ), times gain. */
static void exr_pixels(const CompositorOptions *o, const Colour *col, const Result *res, double gain, Image *out)
{
    size_t n = (size_t)out->channels;
    PolarFilter f = polar_filter(o);
    for (size_t p = 0; p < (size_t)res->w * (size_t)res->h; p++) {
        double rgb[3], v[3];
        polar_xyz(&f, res, p, v);
        colour_xyz_to_srgb(col->m, v, rgb);
        for (int c = 0; c < 3; c++)
            out->pixels[n * p + c] = (float)(gain * (o->xyz_out ? v[c] : rgb[c]));
        if (o->stokes)
            polar_stokes_pixel(o, col, res, p, gain, out->pixels + n * p + 3);
    }
}

/* The PNG's pixels into out (3 channels): as the EXR's, tone-mapped and sRGB-encoded. */
static void png_pixels(const CompositorOptions *o, const Colour *col, const Result *res, double gain, Image *out)
{
    PolarFilter f = polar_filter(o);
    for (size_t p = 0; p < (size_t)res->w * (size_t)res->h; p++) {
        double rgb[3], v[3];
        polar_xyz(&f, res, p, v);
        colour_xyz_to_srgb(col->m, v, rgb);
        double toned[3] = { gain * rgb[0], gain * rgb[1], gain * rgb[2] };
        composite_tone(o->tonemap, toned);
        for (int c = 0; c < 3; c++)
            out->pixels[3 * p + c] = (float)colour_srgb_encode_clipped(toned[c]);
    }
}

int output_write(const CompositorOptions *o, const BandSet *bands, const Colour *col, const Result *res)
{
    int w = res->w, h = res->h, nexr = 3 + (o->stokes ? POLAR_STOKES_CHANNELS : 0);
    size_t npix = (size_t)w * (size_t)h;
    /* One buffer: the linear EXR's pixels, then, once that is written, the PNG's. */
    Image out = { w, h, nexr, malloc(sizeof(float) * npix * (size_t)nexr) };
    if (!out.pixels)
        return status_bad("out of memory");
    double gain = pow(2.0, o->exposure_ev);
    ImageAttribute attrs[OUT_ATTRS];
    int na = out_attrs(o, bands, col, attrs);
    int rc = 0;
    stage_begin();
    if (o->exr) {
        exr_pixels(o, col, res, gain, &out);
        rc = stage_write(0, o->exr, &out, attrs, na);
    }
    out.channels = 3;
    if (!rc && o->png) {
        png_pixels(o, col, res, gain, &out);
        rc = stage_write(1, o->png, &out, attrs + 2, OUT_PNG_ATTRS);
    }
    if (!rc && o->rain_out) {
        /* Per band radiance of the rain alone, linear, band k in channel k: through the
         * polarizer, if there is one. */
        Image rain = { w, h, bands->count, res->rain };
        if (res->rain_stokes)
            polar_bands(o, res, bands->count);
        rc = stage_write(2, o->rain_out, &rain, attrs, OUT_PNG_ATTRS);
    }
    const char *const finals[STAGE_MAX] = { o->exr, o->png, o->rain_out };
    if (!rc)
        rc = stage_place(finals);
    stage_end();
    free(out.pixels);
    return rc;
}
