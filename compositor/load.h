/* load.h — the passes POV-Ray rendered, read for compositing.
 *
 * Every image is checked as it is read: its pixels finite (NaN or infinite values refused,
 * or with --repair taken as 0 and counted), at least one channel. The rain passes and their
 * base are taken back to the scene's working space (working.h) and must be the same size:
 * --supersample times the output's. compose.csv gives the passes' gains as they were
 * encoded (--pass-encoding), and the sun's spectrum per band. The grey passes (the sun's,
 * the water's, their fine and φ variants, and the band images' orientation) are decoded
 * against the base as they are read, the scene's tint undone in each, so that no more than
 * a few images are held at once. */
#ifndef IRIS_LOAD_H
#define IRIS_LOAD_H

#include <stddef.h>

#include "../common/bands.h"
#include "../common/image_io.h"
#include "cli.h"
#include "compose.h"
#include "rain.h"
#include "tint.h"

/* Reads the image at path (load.c's load_image: what names it in messages, "band 3:"),
 * for a rain pass or its base: then taken back to the scene's working space. */
int load_pass(const CompositorOptions *o, const char *what, const char *path, Image *img, unsigned char **marks);
/* 0 when img is w x h; else STATUS_BAD, said ("'path' is .. but what is .."). */
int load_check_size(const Image *img, const char *path, int w, int h, const char *what);
/* A file beside bands.csv (name, e.g. droplet.csv) into buf, unless the option gave one. */
const char *load_beside_bands(const CompositorOptions *o, const char *given, const char *name, char *buf,
                              size_t len);
/* A band image argument "PATH[:CHANNEL]" split (cli_band_arg); 0, or STATUS_BAD, said. */
int load_band_arg(const char *arg, char *path, size_t len, int *channel);

/* What the compositing reads and decodes, held from load_passes to load_free. */
typedef struct {
    Image scene, base, first;      /* the scene pass, the base, the first rain image */
    char first_path[4096];
    const char *base_path;         /* the base: --base, or the scene pass without it */
    const Image *basep;
    RainGrey grey, water;          /* the grey passes, decoded */
    Compose cp;
    int have_cp, rain, ss, ws, hs; /* rain passes given; their size */
    double *sun;                   /* per band: the sun's spectrum */
    const Tint *tint;              /* the scene's tint of the rain's light, or NULL: none */
} Passes;

/* compose.csv and the sun's spectrum per band (times sun_scale: illum.h), the scene pass
 * and the first rain image read, the output's size into *w, *h, the grey passes decoded
 * (the grey pass itself and, with it, the base freed once decoded: the band images still
 * need the base). tint: the scene's tint (tint.h), or NULL. Returns 0 or an exit status,
 * said; either way P is for load_free. */
int load_passes(const CompositorOptions *o, const BandSet *bands, double sun_scale, const Tint *tint, Passes *P,
                int *w, int *h);
void load_free(Passes *P);

#endif
