/* rain.h — the rain's light per band and pixel, from the rain passes POV-Ray rendered.
 *
 * Each rain pass is the scene plus the rain's in-scattered light times a gain; the base
 * (a scene pass sampled exactly as the rain passes) is subtracted, so only the rain's
 * light is left. Rain passes may be rendered SS times larger than the output in each
 * direction; each output pixel is the mean of its SS × SS sub-pixels.
 *   bands: image k (one channel) holds band k's light times rain_gain[k].
 *   grey:  one image holds S, S u, S u² times grey_gain (compose.h); band k's light is
 *          grey_scale[k] · p̄_k · S, p̄_k the phase function averaged over the α the
 *          sub-pixel sees: its mean from S u / S, its spread from how the mean changes to
 *          the neighbouring sub-pixels (a pixel's footprint), or from S u² where that
 *          says the pixel mixes angles (rain seen directly and in a mirror). */
#ifndef IRIS_RAIN_H
#define IRIS_RAIN_H

#include <stddef.h>

#include "compose.h"
#include "image_io.h"
#include "phase.h"

typedef struct {
    int w, h, ss, nbands;
    const double (*xyz_w)[3]; /* per band: CIE weights */
    const double *sun;        /* per band: the sun's spectrum */
    double *xyz;              /* [w · h · 3] the rain's light, CIE XYZ */
    float *bands;             /* [w · h · nbands] per band radiance, or NULL */
} RainCanvas;

typedef struct {
    size_t rain_pixels;  /* sub-pixels with rain light above the rounding floor */
    size_t mixed_pixels; /* of those, seeing α spread far wider than their footprint */
    double max_spread_deg;
} RainStats;

/* Adds band k's light: (pass channel ch − base channel ch) / gain. */
void rain_add_band(RainCanvas *c, int k, const Image *pass, int ch, const Image *base, double gain);

/* How the grey pass reads p for a sub-pixel: averaged over the angles it spans (the
 * default), at its mean angle, or at its mean angle as POV-Ray's band passes read the
 * df3, which interpolates linearly across one voxel (a box one voxel wide). */
enum { RAIN_PIXEL = 0, RAIN_POINT = 1, RAIN_DF3 = 2 };

/* The grey pass decoded, one entry per sub-pixel: the images can be freed before the
 * rain's light is made from it. s = 0 where the rain's light is below the rounding floor. */
typedef struct {
    float s, alpha, var; /* S, mean α (deg), measured α variance (deg²) */
    float var_noise;     /* the variance's rounding error, deg² */
} RainSample;

typedef struct {
    int w, h;
    RainSample *at; /* [h][w] */
} RainGrey;

/* Decodes grey − base (base may be NULL). Returns 0, or -1 (out of memory). */
int rain_decode_grey(const Image *grey, const Image *base, const Compose *cp, RainGrey *out);
void rain_grey_free(RainGrey *g);

/* How α changes across sub-pixel (x, y) of g, towards its lit neighbours (deg per
 * sub-pixel): along x into *gx, along y into *gy; 0 along an axis with none. */
void rain_footprint(const RainGrey *g, int x, int y, double *gx, double *gy);

/* Adds every band's light from the decoded grey pass. Returns 0, or -1 (out of memory). */
int rain_add_grey(RainCanvas *c, const RainGrey *g, const Compose *cp, const PhaseSet *ps, int footprint,
                  RainStats *st);

#endif
