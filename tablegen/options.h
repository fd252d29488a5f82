/* options.h — tablegen's command line, parsed without side effects (no output, no files):
 * one table of options (options.c) gives the parser its options, --help its text and
 * docs/tablegen.md its table (tests/cli/tablegen_options.sh holds them together). */
#ifndef IRIS_OPTIONS_H
#define IRIS_OPTIONS_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "../common/sunlight.h"
#include "buckets.h"
#include "sizes.h"
#include "spheroid.h"
#include "wave.h"

#define IRIS_SPECTRA_MAX 8

typedef struct {
    double lambda_min_nm, lambda_max_nm, step_nm;
    int single_band;        /* --band given: one band at band_nm */
    double band_nm;
    uint64_t rays;          /* ray paths per band (one ray per area stratum) */
    uint64_t seed;
    const char *out_dir;
    int max_k;              /* highest internal-reflection order with its own column */
    double bucket_deg;      /* bin width across the bows, degrees */
    int coarse_factor;      /* voxels per bin outside the bows */
    int threads;            /* 0: one per online core */
    const char *cie_path;   /* CIE 1931 CMF table (bands must lie inside it) */
    const char *illuminant_path; /* illuminant the RGB → spectrum bases are fitted under */
    int noise_seeds;        /* > 0: estimate the table noise instead of writing files */
    int ray_paths;          /* > 0: write ray_paths.csv / ray_angles.csv for figures instead */
    int order_polarization; /* write droplet_orders.csv / descartes.csv for figures instead */
    int quiet;
    int stats;                /* summary as name=value pairs */
    WaveModel model;        /* geometric (default), mie or airy */
    SizesSpec sizes;        /* drop sizes, wave models only */
    double mie_max_radius_um; /* distributions: larger drops by Airy + diffraction */
    double nodes_per_ripple;  /* wave-optics quadrature density */
    double sun_deg;         /* apparent diameter of the sun, deg (0: a point) */
    /* Fine regions of the bins: the bows' first, then --fine's or, for small Mie drops,
     * the corona's near 0 deg and the glory's near 180 deg (options_layout). */
    int nfine;
    double fine_deg[IRIS_FINE_MAX][2];
    int fine_given;         /* --fine: the grey pass measures alpha from its first region */
    int lambda_samples;     /* wavelengths averaged per band, wave models; 0: from the ripple */
    SpheroidSpec drop;      /* the drops' shape (sphere by default), axis ratio, canting, and
                             * the sun's elevation a spheroid's tables depend on */
    SunAtmosphere atmosphere; /* the air the direct sun crosses (Iris_Sunlight, ILLUMINANT=sun) */
    int nspectra;           /* > 0: write sunlight_spectra.csv for these elevations instead */
    double spectra_deg[IRIS_SPECTRA_MAX];
} TablegenOptions;

enum { OPTIONS_RUN = 0, OPTIONS_HELP = 1, OPTIONS_VERSION = 3, OPTIONS_BAD = 2, OPTIONS_DOC = 4 };

/* Fills *o from argv. Returns OPTIONS_RUN, OPTIONS_HELP, OPTIONS_VERSION or OPTIONS_BAD
 * (with a one-line reason in err). */
int options_parse(TablegenOptions *o, int argc, char **argv, char *err, size_t errlen);
/* --help, and docs/tablegen.md's Markdown table (--doc-table): both from the one option
 * table, its defaults read from options_defaults' values. */
void options_usage(FILE *f);
void options_doc_table(FILE *f);

#endif
