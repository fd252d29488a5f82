/* wave.h — wave-optics droplet tables: Lorenz–Mie and Airy theory, over a drop-size
 * distribution, on the same angular bins as the geometric tracer.
 *
 * A band's table holds, per bin and polarization, the share of the scattered power
 * that goes into the bin, averaged over the drops with weights number × C_sca — the
 * table of a unit volume of rain. Mie's share is the bin integral of |S1|² (s) or |S2|²
 * (p) by Gauss–Legendre quadrature in θ, with enough nodes per bin to follow the finest
 * ripple (period ≈ π/x rad); the forward diffraction peak is part of it (Q_sca → 2 for
 * large drops). Airy's model is the geometric table with every order's bow (up to
 * --orders) replaced by Airy's theory near its rainbow angle (airy.h), plus Fraunhofer
 * diffraction, so it too has Q_sca = 2.
 *
 * The Mie amplitudes are summed for a node θ ≥ 90° and its mirror π − θ at once (π_n
 * and τ_n are even or odd in cos θ), over blocks of nodes, so the inner loop vectorizes. */
#ifndef IRIS_WAVE_H
#define IRIS_WAVE_H

#include "buckets.h"
#include "droplet.h"
#include "mie.h"
#include "sizes.h"

typedef enum { WAVE_GEOMETRIC, WAVE_MIE, WAVE_AIRY } WaveModel;
static const char *const wave_model_names[3] = { "geometric", "mie", "airy" };

/* Airy's bows replace the geometric ones up to WAVE_AIRY_FULL_DEG from the rainbow ray
 * and fade into them by WAVE_AIRY_FADE_DEG. */
#define WAVE_AIRY_MAX_K 64  /* orders given Airy's bows: every tabulated one */
#define WAVE_AIRY_FULL_DEG 4.0
#define WAVE_AIRY_FADE_DEG 8.0

typedef struct {
    WaveModel model;
    double lambda_nm;
    const SizesNodes *sizes;
    double mie_max_radius_um;  /* distributions: larger drops use Airy + diffraction */
    double nodes_per_ripple;   /* quadrature nodes per ripple period (π/x) of a bin */
    DropletParams trace;       /* the geometric trace Airy's model starts from */
    double band_lo_nm, band_hi_nm; /* the band's edges */
    int lambda_samples;        /* wavelengths across the band averaged; 0: wave_lambda_samples */
} WaveParams;

/* In-band wavelength sampling: Mie's ripple is a comb of resonances far narrower than its
 * quasi-period in size parameter (0.82 for water; Chylek, JOSA 66, 285, 1976), and a
 * glory's rings follow it. Measured on 10 um drops in the red band (tests/unit/test_glory.c),
 * the glory's first-ring contrast settles to 1 % with 40 wavelengths per unit of x across
 * the band for one drop size, and with 8 for a gamma distribution (v = 0.01), whose
 * radius quadrature samples the ripple too. */
#define WAVE_SAMPLES_PER_X_SINGLE 40.0
#define WAVE_SAMPLES_PER_X_SIZES 8.0
#define WAVE_SAMPLES_MAX 256

/* Per-bin scattering cross-sections of one drop, µm², s and p (unpolarized = mean). */
typedef struct {
    double *cs, *cp;   /* [nbins] */
    double csca, cext; /* µm² */
    double qsca_series; /* Mie: the series' Q_sca, to check the quadrature against */
    long nodes;        /* angles evaluated */
} WaveDrop;


/* The band's table: t->energy holds one column, the total; qsca/qext/area are set. With
 * several wavelengths (wave_lambda_samples) it is their mean, each weighted alike: every
 * wavelength's scattered power is summed over the drops, then over the wavelengths.
 * Returns 0 or -1 (memory). */
int wave_table(DropletTable *t, const BucketLayout *b, const WaveParams *p);

#endif
