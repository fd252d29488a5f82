/* tables.h — a traced band set and the files it is written as.
 *
 * droplet.csv  every band, one row per bin in increasing cos θ (tests, plots)
 * bands.csv    one row per band: edges, n, bows found, file names (compositor, figures)
 * droplet_NNN.df3 / .inc   per band: phase function on the uniform voxel grid in θ,
 *              and the POV-Ray declarations that turn df3 values back into 1/sr
 * iris_bands.inc  the band list, so scenes and scripts never hard-code it
 * compose.csv  per band: the rain passes' gains and the RGB → spectrum bases (compositor)
 * atmosphere.csv  the air the direct sun crosses (compositor: ILLUMINANT=sun, Iris_Sunlight)
 * droplet_phi.csv  non-spherical drops only: every band, φ slice and bin, p(θ, φ) and its s
 *              and p parts (droplet.csv, and all else, then holds the mean over φ)
 */
#ifndef IRIS_TABLES_H
#define IRIS_TABLES_H

#include <stdint.h>

#include "../common/bands.h"
#include "buckets.h"
#include "droplet.h"
#include "../common/outdir.h"
#include "populations.h"
#include "sizes.h"
#include "spheroid.h"
#include "../common/sunlight.h"
#include "../common/upsample.h"
#include "wave.h"

#ifndef IRIS_VERSION
#define IRIS_VERSION "unknown" /* the Makefile gives VERSION's */
#endif
#define IRIS_TABLE_FORMAT 7 /* bump when an include's declarations change meaning */

typedef struct {
    int bow1_bin, bow2_bin;   /* peaks of the k = 1 and k = 2 columns */
    double phase_max;         /* largest total phase, 1/sr: the df3 scale */
} BandSummary;

/* The band set's RGB → spectrum bases (see upsample.h). */
typedef struct {
    int nbands;
    double *basis[UPSAMPLE_BASES];   /* [nbands] each */
    double residual[UPSAMPLE_BASES];
    int preview[3];   /* band weighing most in sRGB R, G, B: plain RGB renders use these */
} Upsampling;

/* xyz[k]: band k's normalized CIE weights (cie_band_weights). Returns 0 or -1 (memory). */
int upsampling_init(Upsampling *u, const double (*xyz)[3], int nbands);
void upsampling_free(Upsampling *u);

typedef struct {
    const BandSet *bands;
    const BucketLayout *layout;
    DropletTable *tables;     /* [bands->count] */
    BandSummary *summary;     /* [bands->count] */
    const Upsampling *up;
    uint64_t rays, seed;
    int max_k;
    WaveModel model;
    const SizesSpec *sizes;       /* the drop sizes asked for (wave models) */
    const SizesNodes *radii;      /* and the radii they were averaged over */
    double sun_deg;               /* the sun's apparent diameter the tables are seen under */
    double alpha_ref_deg;         /* the grey pass's reference angle (< 0: the bows' mean) */
    const SpheroidSpec *drop;     /* the drops' shape */
    const SpheroidSlices *phi;    /* [bands->count] p(θ, φ) for spheroids, else NULL */
    const Populations *pops;      /* the drops of non-spherical tables (count 0 for spheres) */
    int sized;                    /* the tables average over drop sizes (radii) */
    const SunAtmosphere *atmosphere; /* the air the direct sun crosses */
    const double (*sunlight_rgb)[3]; /* [90 * SUNLIGHT_STEPS_PER_DEG + 1]: its sRGB by elevation */
} TableSet;

/* Rows of the direct sun's colour per degree of elevation, 0..90 deg (iris_bands.inc). */
#define SUNLIGHT_STEPS_PER_DEG 10
#define SUNLIGHT_ROWS (90 * SUNLIGHT_STEPS_PER_DEG + 1)

/* Radius of a bin's centre from the antisolar point, degrees (180° − θ). */
double tables_bin_bow_deg(const BucketLayout *b, int bin);

void tables_summarize(TableSet *s);
/* Writes every file into the staging folder. Returns 0, or -1 with err set. */
int tables_write_all(const TableSet *s, OutDir *d, char *err, size_t errlen);

#endif
