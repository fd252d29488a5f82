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
    const double fine[1][2] = { { fine_lo_deg, fine_hi_deg } };
    return buckets_init_regions(b, voxel_deg, coarse_factor, fine, 1);
}

static int by_start(const void *a, const void *b)
{
    const double *x = a, *y = b;
    return (x[0] > y[0]) - (x[0] < y[0]);
}

/* Whether voxel v lies in a fine region (given in voxels, sorted). */
static int in_fine(const long (*fine)[2], int n, long v)
{
    for (int i = 0; i < n; i++)
        if (v >= fine[i][0] && v < fine[i][1])
            return 1;
    return 0;
}

/* The fine ranges FINE_DEG in voxels, sorted, overlapping or touching ones merged: VOX[0..N);
 * NULL, or why they cannot be (each coarse stretch between them must hold whole coarse bins). */
static const char *fine_voxels(double voxel_deg, long nvox, int coarse_factor, const double (*fine_deg)[2],
                               int nfine, long (*vox)[2], int *nout)
{
    double sorted[IRIS_FINE_MAX][2];
    memcpy(sorted, fine_deg, sizeof sorted[0] * (size_t)nfine);
    qsort(sorted, (size_t)nfine, sizeof sorted[0], by_start);
    int n = 0;
    for (int i = 0; i < nfine; i++) {
        long lo = whole(sorted[i][0] / voxel_deg), hi = whole(sorted[i][1] / voxel_deg);
        if (lo < 0 || hi < 0)
            return "--bucket-deg must divide every fine range (125-145 deg; 115-165 deg for wave models; "
                   "--fine) into whole voxels";
        if (!(lo < hi) || hi > nvox)
            return "a fine range must lie in 0-180 deg, its start below its end";
        if (n > 0 && lo <= vox[n - 1][1]) { /* overlapping or touching: one region */
            if (hi > vox[n - 1][1])
                vox[n - 1][1] = hi;
            continue;
        }
        vox[n][0] = lo;
        vox[n][1] = hi;
        n++;
    }
    *nout = n;
    /* Every coarse stretch, between fine regions and the ends, in whole coarse bins. */
    for (int i = 0; i <= n; i++) {
        long from = i == 0 ? 0 : vox[i - 1][1], to = i == n ? nvox : vox[i][0];
        if ((to - from) % coarse_factor)
            return "--coarse-factor must divide the voxels between the fine ranges (125-145 deg; "
                   "115-165 deg for wave models; --fine) and the ends evenly";
    }
    return NULL;
}

/* Each voxel's bin and each bin's voxels: one voxel a bin in the fine regions VOX[0..N),
 * coarse_factor elsewhere. */
static void map_bins(BucketLayout *b, const long (*vox)[2], int n)
{
    int bin = 0;
    for (int v = 0; v < b->nvox; bin++) {
        int width = in_fine(vox, n, v) ? 1 : b->coarse_factor;
        b->bin_vox_lo[bin] = v;
        for (int k = 0; k < width; k++)
            b->vox_bin[v++] = bin;
        b->bin_vox_hi[bin] = v;
    }
}

const char *buckets_init_regions(BucketLayout *b, double voxel_deg, int coarse_factor,
                                 const double (*fine_deg)[2], int nfine)
{
    memset(b, 0, sizeof *b);
    if (!(voxel_deg > 0.0) || voxel_deg > 1.0)
        return "--bucket-deg must be in (0, 1] degrees";
    if (coarse_factor < 1 || coarse_factor > 100)
        return "--coarse-factor must be a whole number in 1..100";
    if (nfine < 1 || nfine > IRIS_FINE_MAX)
        return "at most 8 fine regions (--fine)";
    long nvox = whole(180.0 / voxel_deg);
    if (nvox < 0)
        return "--bucket-deg must divide 180 degrees into whole voxels";
    if (nvox > 65535)
        return "--bucket-deg too small: a df3 map holds at most 65535 voxels";
    long vox[IRIS_FINE_MAX][2];
    int n;
    const char *why = fine_voxels(voxel_deg, nvox, coarse_factor, fine_deg, nfine, vox, &n);
    if (why)
        return why;
    b->voxel_deg = voxel_deg;
    b->nfine = n;
    for (int i = 0; i < n; i++) {
        b->fine_deg[i][0] = vox[i][0] * voxel_deg;
        b->fine_deg[i][1] = vox[i][1] * voxel_deg;
    }
    b->coarse_factor = coarse_factor;
    b->nvox = (int)nvox;
    long fine_vox = 0;
    for (int i = 0; i < n; i++)
        fine_vox += vox[i][1] - vox[i][0];
    b->nbins = (int)(fine_vox + (nvox - fine_vox) / coarse_factor);
    b->vox_bin = malloc(sizeof(int) * (size_t)nvox);
    b->bin_vox_lo = malloc(sizeof(int) * (size_t)b->nbins);
    b->bin_vox_hi = malloc(sizeof(int) * (size_t)b->nbins);
    if (!b->vox_bin || !b->bin_vox_lo || !b->bin_vox_hi) {
        buckets_free(b);
        return "out of memory";
    }
    map_bins(b, (const long (*)[2])vox, n);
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
