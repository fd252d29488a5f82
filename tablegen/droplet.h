/* droplet.h — geometric-optics scattering by one spherical water drop, for one wavelength.
 *
 * Parallel unpolarized light falls on a sphere. Rays are spread uniformly over the
 * drop's cross-section (stratified in area, one jittered ray per stratum) and each is
 * followed through every scattering order: external reflection, then k = 0, 1, 2, …
 * internal reflections. The s and p polarized parts carry their own Fresnel weights
 * along the whole path. The energy each path leaves with is binned by scattering angle.
 * Orders above max_k are still traced (the "tail") until what is left inside the drop
 * is below 1e-12 of the ray, and that last remainder is put where the next exit would go,
 * so every ray hands out exactly its incident energy. */
#ifndef IRIS_DROPLET_H
#define IRIS_DROPLET_H

#include <stdint.h>

#include "buckets.h"

/* Column 0 is external reflection, column 1 + k is k internal reflections (k ≤ max_k),
 * the last column the tail of all higher orders. */
#define DROPLET_COL_EXT 0
#define DROPLET_COL_K(k) (1 + (k))

/* The tail: power left inside the drop (of 1 per polarization) when a ray is let go, and
 * the reflections after which it is let go whatever is left (grazing rays reflect ~1e4
 * times before they fade). Every tracer uses these. */
#define DROPLET_TAIL_EPS 1e-12
#define DROPLET_TAIL_MAX_ORDERS 100000

typedef struct {
    double lambda_nm;
    double n;           /* water index at lambda_nm */
    int max_k;          /* highest internal-reflection order with its own column */
    int ncols;          /* max_k + 3 */
    int nbins;
    uint64_t rays;
    uint64_t paths;     /* exit paths deposited (rays × orders, tail included) */
    double *energy;     /* [ncols][nbins][2]: fraction of incident power, s then p */
    /* Wave-optics tables (wave.h) have one column, the total, and max_k = -1. */
    double qsca, qext;  /* efficiencies: cross-sections over the drops' mean geometric area */
    double area_um2;    /* that mean area, µm² (0 for geometric optics: any size) */
    double norm_error;  /* Mie: largest |quadrature C_sca / series C_sca − 1| of the drops */
    int mie_drops, airy_drops; /* radii computed by each theory (times the wavelengths) */
    int lambda_samples;        /* wavelengths across the band averaged (wave models) */
    double sun_error;   /* energy the solar-disc convolution lost or gained, rescaled away */
} DropletTable;

typedef struct {
    double lambda_nm;
    int max_k;
    uint64_t rays;
    uint64_t seed;
} DropletParams;

/* An empty table for p's band on layout b (every tracer's start: water's index, the
 * columns, efficiencies 1). Returns 0, or -1 when out of memory. */
int droplet_alloc(DropletTable *t, const BucketLayout *b, const DropletParams *p);

/* Traces one band. Returns 0, or -1 when out of memory. */
int droplet_trace(DropletTable *t, const BucketLayout *b, const DropletParams *p);
void droplet_free(DropletTable *t);

/* The jitter's random stream for one band: the seed and the wavelength mixed, so bands
 * are independent and each is the same whichever thread traces it. */
uint64_t droplet_band_stream(uint64_t seed, double lambda_nm);

/* Fraction of incident power of polarization pol (0 = s, 1 = p, 2 = unpolarized mean)
 * in column col and bin. */
double droplet_energy(const DropletTable *t, int col, int bin, int pol);

/* Phase function per steradian: energy over the bin's solid angle; col < 0 sums all
 * columns. Integrates to 1 over the sphere for each polarization. */
double droplet_phase(const DropletTable *t, const BucketLayout *b, int col, int bin, int pol);

/* Descartes' minimum-deviation ray for k internal reflections in water of index n:
 * cos² i = (n² − 1) / (k² + 2k). Angles in radians; deviation = 2(i − r) + k(π − 2r),
 * not folded into [0, π]. */
typedef struct {
    double incidence, refraction, deviation;
} DescartesRay;
DescartesRay droplet_descartes(double n, int k);

/* Bin where column col peaks (the bow of that order). */
int droplet_peak_bin(const DropletTable *t, const BucketLayout *b, int col);

#endif
