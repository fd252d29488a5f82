/* buckets.c — fine bins across the bows, coarse bins elsewhere, on one voxel grid. */
#include "buckets.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../common/maths.h"

/* n if x is (to rounding) the whole number n, else -1. */
static long whole(double x)
{
    double r = floor(x + 0.5);
    return fabs(x - r) < 1e-6 ? (long)r : -1;
}

const char *buckets_init(BucketLayout *b, double voxel_deg, int coarse_factor)
{
    return buckets_init_range(b, voxel_deg, coarse_factor, IRIS_FINE_LO_DEG, IRIS_FINE_HI_DEG);
}

const char *buckets_init_range(BucketLayout *b, double voxel_deg, int coarse_factor,
                               double fine_lo_deg, double fine_hi_deg)
{
    memset(b, 0, sizeof *b);
    if (!(voxel_deg > 0.0) || voxel_deg > 1.0)
        return "--bucket-deg must be in (0, 1] degrees";
    if (coarse_factor < 1 || coarse_factor > 100)
        return "--coarse-factor must be a whole number in 1..100";
    long nvox = whole(180.0 / voxel_deg);
    long lo = whole(fine_lo_deg / voxel_deg);
    long hi = whole(fine_hi_deg / voxel_deg);
    if (nvox < 0 || lo < 0 || hi < 0)
        return "--bucket-deg must divide 180 degrees and the fine range (125-145 deg; 115-165 deg "
               "for wave models) into whole voxels";
    if (nvox > 65535)
        return "--bucket-deg too small: a df3 map holds at most 65535 voxels";
    if (lo % coarse_factor || (nvox - hi) % coarse_factor)
        return "--coarse-factor must divide the voxels below and above the fine range (125-145 deg; "
               "115-165 deg for wave models) evenly";
    b->voxel_deg = voxel_deg;
    b->fine_lo_deg = fine_lo_deg;
    b->fine_hi_deg = fine_hi_deg;
    b->coarse_factor = coarse_factor;
    b->nvox = (int)nvox;
    b->nbins = (int)(lo / coarse_factor + (hi - lo) + (nvox - hi) / coarse_factor);
    b->vox_bin = malloc(sizeof(int) * (size_t)nvox);
    b->bin_vox_lo = malloc(sizeof(int) * (size_t)b->nbins);
    b->bin_vox_hi = malloc(sizeof(int) * (size_t)b->nbins);
    if (!b->vox_bin || !b->bin_vox_lo || !b->bin_vox_hi) {
        buckets_free(b);
        return "out of memory";
    }
    int bin = 0;
    for (int v = 0; v < nvox; bin++) {
        int width = (v >= lo && v < hi) ? 1 : coarse_factor;
        b->bin_vox_lo[bin] = v;
        for (int k = 0; k < width; k++)
            b->vox_bin[v++] = bin;
        b->bin_vox_hi[bin] = v;
    }
    return NULL;
}

void buckets_free(BucketLayout *b)
{
    free(b->vox_bin);
    free(b->bin_vox_lo);
    free(b->bin_vox_hi);
    memset(b, 0, sizeof *b);
}

double buckets_theta_lo_deg(const BucketLayout *b, int bin)
{
    return b->bin_vox_lo[bin] * b->voxel_deg;
}

double buckets_theta_hi_deg(const BucketLayout *b, int bin)
{
    return b->bin_vox_hi[bin] == b->nvox ? 180.0 : b->bin_vox_hi[bin] * b->voxel_deg;
}

double buckets_solid_angle(const BucketLayout *b, int bin)
{
    double lo = buckets_theta_lo_deg(b, bin) * PI / 180.0;
    double hi = buckets_theta_hi_deg(b, bin) * PI / 180.0;
    return 2.0 * PI * (cos(lo) - cos(hi));
}
