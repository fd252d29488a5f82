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
 *          says the pixel mixes angles (rain seen directly and in a mirror).
 * Polarization: with a Stokes canvas, each sub-pixel's light also adds its linear Stokes
 * parameters S1, S2 in the image's axes (x right, y up): light polarized along the bow
 * (I_s) less light across it (I_p), at the bow's local direction t in the image, which is
 * perpendicular to how α changes across the image (rain_orientation). */
#ifndef IRIS_RAIN_H
#define IRIS_RAIN_H

#include <stddef.h>

#include "compose.h"
#include "../common/image_io.h"
#include "phase.h"
#include "phiset.h"

typedef struct {
    int w, h, ss, nbands;
    const double (*xyz_w)[3]; /* per band: CIE weights */
    const double *sun;        /* per band: the sun's spectrum */
    double *xyz;              /* [w · h · 3] the rain's light, CIE XYZ */
    float *bands;             /* [w · h · nbands] per band radiance, or NULL */
    double *stokes;           /* [w · h · 6] the rain's S1 then S2, CIE XYZ, or NULL */
    float *bands_stokes;      /* [w · h · nbands · 2] per band S1, S2 (with stokes), or NULL */
} RainCanvas;

typedef struct {
    size_t rain_pixels;  /* sub-pixels with rain light above the rounding floor */
    size_t mixed_pixels; /* of those, seeing α spread far wider than their footprint */
    double max_spread_deg;
    size_t unoriented_pixels; /* with a Stokes canvas: whose bow direction is unknown
                               * (taken as unpolarized) */
    double light, unoriented_light; /* their rain light (Y), all and unoriented */
    size_t phi_unknown_pixels; /* with p(θ, φ): sub-pixels whose φ the φ pass does not give
                                * (no light there, or φ spread wide): the mean over φ */
    double phi_light, phi_unknown_light; /* their rain light (Y), all and φ unknown */
} RainStats;

typedef struct RainGrey RainGrey;

/* Adds band k's light: (pass channel ch − base channel ch) / gain. With a Stokes canvas
 * and orient (a decoded grey pass of the same size giving the bow's direction), that light
 * is polarized along the bow (pol_weight 1: a pass of the s light) or across it (-1: the p
 * light), and adds to S1 and S2 too; 0: unpolarized as far as this pass says. st counts
 * the sub-pixels without a direction. */
void rain_add_band(RainCanvas *c, int k, const Image *pass, int ch, const Image *base, double gain,
                   const RainGrey *orient, double pol_weight, RainStats *st);

/* How the grey pass reads p for a sub-pixel: averaged over the angles it spans (the
 * default), at its mean angle, or at its mean angle as POV-Ray's band passes read the
 * df3, which interpolates linearly across one voxel (a box one voxel wide). */
enum { RAIN_PIXEL = 0, RAIN_POINT = 1, RAIN_DF3 = 2 };

/* The grey pass decoded, one entry per sub-pixel: the images can be freed before the
 * rain's light is made from it. s = 0 where the rain's light is below the rounding floor. */
typedef struct {
    float s, alpha, var; /* S, mean α (deg), measured α variance (deg²) */
    float var_noise;     /* the variance's rounding error, deg² */
    float phi;           /* mean φ (deg, phiset.h) from the grey pass's φ variant; NAN: unknown */
} RainSample;

struct RainGrey {
    int w, h;
    RainSample *at; /* [h][w] */
    float *dir;     /* [h][w][2] the bow's direction, cos 2t and sin 2t (NAN: unknown), once
                     * rain_orient_all has worked it out; else NULL */
};

/* Decodes grey − base (base may be NULL). Returns 0, or -1 (out of memory). */
int rain_decode_grey(const Image *grey, const Image *base, const Compose *cp, RainGrey *out);
/* The grey pass's φ variant (S, S q, S q², q = φ / 180 deg) − base into g's samples' phi,
 * where both have light and φ spreads by at most RAIN_PHI_SPREAD_DEG (one standard
 * deviation) in the sub-pixel. Returns 0, or -1 (out of memory). */
#define RAIN_PHI_SPREAD_DEG 15.0
int rain_decode_phi(const Image *phi, const Image *base, const Compose *cp, RainGrey *g);
/* The grey pass's fine variant (S u+, S u-, S u², u = (α − fine_ref_deg) / 180 deg and
 * u+, u- its parts above and below 0) − base: each lit sample's α and variance, from u
 * about the reference over the grey pass's S. Returns 0. */
int rain_decode_fine(const Image *fine, const Image *base, const Compose *cp, RainGrey *g);
void rain_grey_free(RainGrey *g);

/* How α changes across sub-pixel (x, y) of g, towards its lit neighbours (deg per
 * sub-pixel): along x into *gx, along y into *gy; 0 along an axis with none. */
void rain_footprint(const RainGrey *g, int x, int y, double *gx, double *gy);

/* Sub-pixel (x, y)'s measured α variance beyond what its footprint spans (deg²): about 0
 * where one angle is seen, but for the passes' rounding; NAN where it is unlit or its
 * footprint is not known (an edge of the rain). */
double rain_extra_var(const RainGrey *g, int x, int y);

/* Whether lit sub-pixel (x, y) of g sees α spread far wider than its footprint (angles
 * mixed along its ray or within it: a mirror or glass, or an eye not the camera's), as
 * rain_add_grey counts mixed_pixels; tail: rain_noise_tail(g), the scene's noise. */
double rain_noise_tail(const RainGrey *g);
int rain_mixed(const RainGrey *g, int x, int y, double tail);

/* The bow's local direction t at sub-pixel (x, y), as cos 2t and sin 2t (t from the image's
 * x axis towards its top): perpendicular to the gradient of α fitted over the lit
 * sub-pixels within RAIN_ORIENT_REACH of it. Returns 0, or -1 where it is unknown (too
 * few lit neighbours, or α flat there). */
#define RAIN_ORIENT_REACH 2
int rain_orientation(const RainGrey *g, int x, int y, double *cos2t, double *sin2t);
/* Works out the bow's direction at every sub-pixel once, into g->dir, for the band images
 * that each read it. Returns 0, or -1 (out of memory). */
int rain_orient_all(RainGrey *g);

/* The phase functions the grey pass's light is weighted by: p over θ (droplet.csv) and,
 * for drops that are not spheres, p(θ, φ) (droplet_phi.csv), or NULL; each with its light
 * polarized along the bow (phase_s) for a Stokes canvas, or NULL. */
typedef struct {
    const PhaseSet *p, *p_s;
    const PhiSet *phi, *phi_s;
} RainPhase;

/* Adds every band's light from the decoded grey pass; with a Stokes canvas, ph->p_s gives
 * its polarization. Returns 0, or -1 (out of memory). */
int rain_add_grey(RainCanvas *c, const RainGrey *g, const Compose *cp, const RainPhase *ph, int footprint,
                  RainStats *st);

#endif
