/* buckets.h — the angular bins of the droplet table.
 *
 * Bins are laid on a uniform grid of "voxels" of width voxel_deg in scattering angle
 * θ (0° = forward, 180° = straight back), the same grid the df3 maps use. Inside the
 * bow region [IRIS_FINE_LO_DEG, IRIS_FINE_HI_DEG] (and any further fine regions) every
 * voxel is its own bin; outside, coarse_factor voxels are merged so that the forward and
 * backward lobes stay quiet.
 * Bins are indexed here in increasing θ; writers flip to increasing cos θ. */
#ifndef IRIS_BUCKETS_H
#define IRIS_BUCKETS_H

#define IRIS_FINE_LO_DEG 125.0 /* the primary (≈138°) and secondary (≈129°) bows lie inside */
#define IRIS_FINE_HI_DEG 145.0
/* Wave optics: small drops move the bows and spread supernumeraries well inside the
 * primary and outside the secondary, so the fine region is wider. */
#define IRIS_WAVE_FINE_LO_DEG 115.0
#define IRIS_WAVE_FINE_HI_DEG 165.0

#define IRIS_FINE_MAX 8 /* fine regions in one layout */

typedef struct {
    double voxel_deg;   /* fine width, degrees */
    int nfine;          /* fine regions, sorted, not overlapping */
    double fine_deg[IRIS_FINE_MAX][2];
    int coarse_factor;  /* voxels per bin outside the fine regions */
    int nvox;           /* voxels over 0–180° */
    int nbins;
    int *vox_bin;       /* [nvox] bin holding each voxel */
    int *bin_vox_lo;    /* [nbins] first voxel of a bin */
    int *bin_vox_hi;    /* [nbins] one past its last voxel */
} BucketLayout;

/* Builds the layout; on bad parameters returns a static message and leaves *b empty. */
const char *buckets_init(BucketLayout *b, double voxel_deg, int coarse_factor);
/* The same with the fine region [fine_lo_deg, fine_hi_deg]. */
const char *buckets_init_range(BucketLayout *b, double voxel_deg, int coarse_factor,
                               double fine_lo_deg, double fine_hi_deg);
/* The same with several fine regions ([lo, hi] deg each, in any order; overlapping or
 * touching ones are merged): the bows' and, for small drops, the corona's near 0 deg and
 * the glory's near 180 deg. */
const char *buckets_init_regions(BucketLayout *b, double voxel_deg, int coarse_factor,
                                 const double (*fine_deg)[2], int nfine);
void buckets_free(BucketLayout *b);

double buckets_theta_lo_deg(const BucketLayout *b, int bin);
double buckets_theta_hi_deg(const BucketLayout *b, int bin);
/* Solid angle of a bin, sr: 2π (cos θ_lo − cos θ_hi). */
double buckets_solid_angle(const BucketLayout *b, int bin);

#endif
