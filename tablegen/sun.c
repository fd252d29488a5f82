/* sun.c — convolution of a droplet table with the solar disc's semicircle profile. */
#include "sun.h"

#include <math.h>
#include <stdlib.h>

#include "../common/maths.h"

/* ∫ √(R² − u²) du from −R to u (u clipped to [−R, R]). */
static double semicircle_area(double u, double r)
{
    u = fmax(-r, fmin(r, u));
    return 0.5 * (u * sqrt(r * r - u * u) + r * r * asin(u / r)) + 0.25 * PI * r * r;
}

/* Voxel v's index after reflection at 0° and 180° (the table is even about both). */
static int reflect(int v, int n)
{
    while (v < 0 || v >= n)
        v = v < 0 ? -1 - v : 2 * n - 1 - v;
    return v;
}

static double voxel_solid_angle(const BucketLayout *b, int v)
{
    double lo = v * b->voxel_deg * PI / 180.0, hi = (v + 1) * b->voxel_deg * PI / 180.0;
    return 2.0 * PI * (cos(lo) - cos(fmin(hi, PI)));
}

double sun_disc_blur(DropletTable *t, const BucketLayout *b, double diameter_deg)
{
    if (!(diameter_deg > 0))
        return 0.0;
    double r = 0.5 * diameter_deg / b->voxel_deg; /* disc radius, voxels */
    int k = (int)ceil(r - 0.5), n = b->nvox;
    double *w = malloc(sizeof *w * (size_t)(2 * k + 1)), *pv = malloc(sizeof *pv * (size_t)n);
    double *out = calloc((size_t)t->nbins, sizeof *out);
    if (!w || !pv || !out) {
        free(w);
        free(pv);
        free(out);
        return -1.0;
    }
    double wsum = 0;
    for (int j = -k; j <= k; j++)
        wsum += w[j + k] = semicircle_area(j + 0.5, r) - semicircle_area(j - 0.5, r);
    for (int j = 0; j <= 2 * k; j++)
        w[j] /= wsum;
    double worst = 0;
    for (int pol = 0; pol < 2; pol++) {
        double before = 0, after = 0;
        for (int col = 0; col < t->ncols; col++) {
            /* energy per voxel (p constant over a bin's voxels): spreading energy, not p,
             * keeps it where the 1-D profile fails, next to 0° and 180°, where a bin's
             * solid angle changes across the disc (the diffraction peak sits there) */
            for (int v = 0; v < n; v++)
                pv[v] = droplet_energy(t, col, b->vox_bin[v], pol) / buckets_solid_angle(b, b->vox_bin[v]) *
                        voxel_solid_angle(b, v);
            for (int bin = 0; bin < t->nbins; bin++)
                out[bin] = 0;
            for (int v = 0; v < n; v++) {
                double q = 0;
                for (int j = -k; j <= k; j++)
                    q += w[j + k] * pv[reflect(v + j, n)];
                out[b->vox_bin[v]] += q;
            }
            for (int bin = 0; bin < t->nbins; bin++) {
                double *e = t->energy + 2 * ((size_t)col * (size_t)t->nbins + (size_t)bin) + pol;
                before += *e;
                after += out[bin];
                *e = out[bin];
            }
        }
        for (int col = 0; col < t->ncols; col++)
            for (int bin = 0; bin < t->nbins; bin++)
                t->energy[2 * ((size_t)col * (size_t)t->nbins + (size_t)bin) + pol] *= before / after;
        worst = fmax(worst, fabs(after / before - 1));
    }
    free(w);
    free(pv);
    free(out);
    return worst;
}
