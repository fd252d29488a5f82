/* load.c — the passes read and checked, the grey passes decoded (load.h). */
#include "load.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "status.h"
#include "working.h"

/* Reads the image at path; what names it in messages ("scene pass", "band 3:"). With
 * marks, *marks gets one byte a pixel, 1 where a value was repaired (the caller frees
 * it). Returns 0 or an exit status (status.h), said. */
static int load_image(const CompositorOptions *o, const char *what, const char *path, Image *img, unsigned char **marks)
{
    char err[1024];
    if (image_read(path, img, err, sizeof err) != 0)
        return status_bad("%s %s", what, err);
    size_t n = (size_t)img->width * img->height * img->channels, nonfinite = 0;
    if (marks && !(*marks = calloc((size_t)img->width * img->height + 1, 1))) {
        image_free(img);
        return status_bad("out of memory");
    }
    for (size_t p = 0; p < n; p++)
        if (!isfinite(img->pixels[p])) {
            nonfinite++;
            img->pixels[p] = 0.0f;
            if (marks)
                (*marks)[p / (size_t)img->channels] = 1;
        }
    if (nonfinite && !o->repair) {
        image_free(img);
        if (marks) {
            free(*marks);
            *marks = NULL;
        }
        return status_bad("'%s' has NaN or infinite pixels (use --repair to replace them by 0)", path);
    }
    if (nonfinite)
        fprintf(stderr, "compositor: warning: %zu values of '%s' are NaN or infinite (POV-Ray's own numerical "
                        "fault, as its media can give): taken as 0, so those pixels may show too dark\n",
                nonfinite, path);
    if (img->channels < 1) {
        image_free(img);
        return status_bad("'%s' has no channels", path);
    }
    return 0;
}

int load_pass(const CompositorOptions *o, const char *what, const char *path, Image *img, unsigned char **marks)
{
    int rc = load_image(o, what, path, img, marks);
    if (!rc)
        working_image(img, o->working_gamma);
    return rc;
}

int load_check_size(const Image *img, const char *path, int w, int h, const char *what)
{
    if (img->width == w && img->height == h)
        return 0;
    return status_bad("'%s' is %dx%d but %s is %dx%d", path, img->width, img->height, what, w, h);
}

const char *load_beside_bands(const CompositorOptions *o, const char *given, const char *name, char *buf,
                              size_t len)
{
    if (given)
        return given;
    const char *slash = strrchr(o->bands_path, '/');
    int dir = slash ? (int)(slash - o->bands_path + 1) : 0;
    snprintf(buf, len, "%.*s%s", dir, o->bands_path, name);
    return buf;
}

int load_band_arg(const char *arg, char *path, size_t len, int *channel)
{
    if (cli_band_arg(arg, path, len, channel) == 0)
        return 0;
    return status_bad("band image argument '%.200s' is too long or names a channel above %d", arg, CLI_MAX_CHANNEL);
}

/* How iris.inc encoded the passes in the scene's working space (--pass-encoding). */
static void compose_encoding(Compose *cp, const CompositorOptions *o)
{
    cp->grey_gain *= o->gain_factor;
    for (int k = 0; k < cp->count; k++)
        cp->rain_gain[k] *= o->gain_factor;
    if (o->alpha_ref_deg >= 0) {
        cp->alpha_ref_deg = o->alpha_ref_deg;
        cp->alpha_sign = o->alpha_sign;
    }
}

/* compose.csv (its gains as the passes were encoded) and the sun's spectrum per band
 * (times scale: the direct sun's luminance with --illuminant sun). */
static int read_compose(const CompositorOptions *o, const BandSet *bands, double scale, Passes *P)
{
    char err[1024];
    if (!(P->sun = malloc(sizeof(double) * (size_t)bands->count)))
        return status_bad("out of memory");
    if (o->compose) {
        if (compose_load(o->compose, bands, &P->cp, err, sizeof err) != 0)
            return status_bad("%s", err);
        P->have_cp = 1;
        compose_encoding(&P->cp, o);
    }
    for (int k = 0; k < bands->count; k++)
        P->sun[k] = scale * (P->have_cp ? compose_sun(&P->cp, k, o->sun) : o->sun[0]);
    return 0;
}

/* The first rain image (the grey pass, or the first band's image), read once: it gives
 * the rain passes' size, and the band images go on from it. */
static int read_first(const CompositorOptions *o, Image *img, char *path, size_t len)
{
    int ch;
    if (o->grey)
        snprintf(path, len, "%s", o->grey);
    else if (load_band_arg(o->inputs[0], path, len, &ch) != 0)
        return STATUS_BAD;
    return load_pass(o, o->grey ? "grey pass" : "band 1:", path, img, NULL);
}

/* The scene pass, the first rain image and the base, their sizes checked; the output's. */
static int read_passes(const CompositorOptions *o, Passes *P, int *w, int *h)
{
    int rc = 0;
    if (o->scene)
        rc = load_image(o, "scene pass", o->scene, &P->scene, NULL);
    if (!rc && P->rain)
        rc = read_first(o, &P->first, P->first_path, sizeof P->first_path);
    P->ws = P->first.width;
    P->hs = P->first.height;
    if (!rc) {
        *w = o->scene ? P->scene.width : P->ws / P->ss;
        *h = o->scene ? P->scene.height : P->hs / P->ss;
        if (P->rain && (P->ws != *w * P->ss || P->hs != *h * P->ss))
            rc = status_bad("the rain passes are %dx%d, not %d times the output's %dx%d", P->ws, P->hs, P->ss, *w,
                            *h);
    }
    /* Without --base the scene pass is the base: it is read once. */
    P->base_path = o->base ? o->base : (P->rain ? o->scene : NULL);
    P->basep = P->base_path == o->scene ? &P->scene : &P->base;
    if (!rc && P->base_path && P->base_path != o->scene &&
        !(rc = load_pass(o, "base pass", P->base_path, &P->base, NULL)))
        rc = load_check_size(&P->base, P->base_path, P->ws, P->hs, "the rain passes");
    else if (!rc && P->base_path && P->base_path == o->scene)
        rc = load_check_size(&P->scene, P->base_path, P->ws, P->hs, "the rain passes");
    return rc;
}

/* A grey pass, decoded against the base; the caller frees both images after it. */
static int decode_grey(const char *path, const Compose *cp, const Image *grey, const Image *base, RainGrey *g)
{
    if (grey->channels < 3)
        return status_bad("grey pass '%s' has %d channels, not 3", path, grey->channels);
    if (rain_decode_grey(grey, base, cp, g) != 0)
        return status_bad("out of memory");
    return 0;
}

/* A rain pass after the first (the rain passes' size), read with the tint t undone. */
static int read_more(const CompositorOptions *o, const Passes *P, const char *what, const char *path,
                     const Image *base, const Tint *t, Image *img)
{
    int rc = load_pass(o, what, path, img, NULL);
    if (!rc)
        rc = load_check_size(img, path, P->ws, P->hs, "the rain passes");
    if (!rc && t)
        tint_undo(img, base, t);
    return rc;
}

/* The grey pass at path (what: its name in messages) decoded into g; with orient, the
 * bow's direction worked out at every sub-pixel, for the band images. */
static int decode_more(const CompositorOptions *o, Passes *P, const char *what, const char *path,
                       const Image *base, const Tint *t, RainGrey *g, int orient)
{
    Image img = { 0 };
    int rc = read_more(o, P, what, path, base, t, &img);
    if (!rc)
        rc = decode_grey(path, &P->cp, &img, base, g);
    if (!rc && orient && rain_orient_all(g) != 0)
        rc = status_bad("out of memory");
    image_free(&img);
    return rc;
}

/* The grey passes' variants, into the same samples: the fine ones (a working space other
 * than linear: each sample's angle about the tables' reference, in place of the grey
 * pass's), then the φ ones. */
static int decode_variants(const CompositorOptions *o, Passes *P, const Image *base, const Tint *t)
{
    typedef int (*variant_decode)(const Image *, const Image *, const Compose *, RainGrey *);
    static const struct {
        const char *what;
        variant_decode decode;
    } variant[2] = { { "fine grey pass", rain_decode_fine }, { "phi pass", rain_decode_phi } };
    const char *vpath[2][2] = { { o->grey_fine, o->grey_fine_water }, { o->grey_phi, o->grey_phi_water } };
    RainGrey *of[2] = { &P->grey, &P->water };
    int rc = 0;
    for (int v = 0; v < 2 && !rc; v++)
        for (int i = 0; i < 2 && !rc; i++) {
            if (!vpath[v][i])
                continue;
            Image img = { 0 };
            rc = read_more(o, P, variant[v].what, vpath[v][i], base, t, &img);
            if (!rc && img.channels < 3)
                rc = status_bad("%s '%s' has %d channels, not 3", variant[v].what, vpath[v][i], img.channels);
            else if (!rc && variant[v].decode(&img, base, &P->cp, of[i]) != 0)
                rc = status_bad("out of memory");
            image_free(&img);
        }
    return rc;
}

/* The grey passes decoded against the base, then freed with it, before the canvas is made:
 * the compositor holds at most the three passes and the decoded samples at once. */
static int decode_passes(const CompositorOptions *o, Passes *P)
{
    int rc = 0;
    const Image *base = P->base_path ? P->basep : NULL;
    const Tint *t = base ? P->tint : NULL; /* undone in every pass that carries the rain */
    if (o->grey) {
        if (t)
            tint_undo(&P->first, base, t);
        rc = decode_grey(o->grey, &P->cp, &P->first, base, &P->grey);
        image_free(&P->first);
    }
    if (!rc && o->grey_water)
        rc = decode_more(o, P, "grey pass of the water's light", o->grey_water, base, t, &P->water, 0);
    if (!rc)
        rc = decode_variants(o, P, base, t);
    /* The band images' orientation: the grey passes, decoded the same way, the bow's
     * direction worked out once for every band image. */
    if (!rc && o->orientation)
        rc = decode_more(o, P, "orientation pass", o->orientation, base, t, &P->grey, 1);
    if (!rc && o->orientation_water)
        rc = decode_more(o, P, "orientation pass", o->orientation_water, base, t, &P->water, 1);
    if (o->grey)
        image_free(&P->base); /* decoded: the band images below still need it */
    return rc;
}

int load_passes(const CompositorOptions *o, const BandSet *bands, double sun_scale, const Tint *tint, Passes *P,
                int *w, int *h)
{
    memset(P, 0, sizeof *P);
    P->rain = o->grey || o->ninputs;
    P->ss = o->supersample;
    P->tint = tint && tint->present ? tint : NULL;
    int rc = read_compose(o, bands, sun_scale, P);
    if (!rc)
        rc = read_passes(o, P, w, h);
    if (!rc)
        rc = decode_passes(o, P);
    return rc;
}

void load_free(Passes *P)
{
    image_free(&P->scene);
    image_free(&P->base);
    image_free(&P->first);
    rain_grey_free(&P->grey);
    rain_grey_free(&P->water);
    if (P->have_cp)
        compose_free(&P->cp);
    free(P->sun);
}
