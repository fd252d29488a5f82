/* droplet.c — the ray tracer behind every table: Snell, reflection, Fresnel, per order. */
#include "droplet.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../common/fresnel.h"
#include "rng.h"
#include "../common/water.h"

#include "../common/maths.h"

typedef struct {
    double *energy;
    int nbins;
    const int *vox_bin;
    int nvox;
    double vox_per_rad;
    uint64_t paths;
} Deposit;

/* Folds a deviation D ∈ [0, 2π) (rad) into the scattering angle θ ∈ [0, π] and adds
 * the path's s and p power to its bin. */
static inline void deposit(Deposit *d, int col, double dev, double ws, double wp)
{
    double th = dev > PI ? 2.0 * PI - dev : dev;
    int v = (int)(th * d->vox_per_rad);
    if (v >= d->nvox)
        v = d->nvox - 1;
    double *e = d->energy + 2 * ((size_t)col * (size_t)d->nbins + (size_t)d->vox_bin[v]);
    e[0] += ws;
    e[1] += wp;
    d->paths++;
}

/* One more internal reflection: the deviation grows by step < π, kept in [0, 2π). */
static inline double turn(double dev, double step)
{
    dev += step;
    return dev >= 2.0 * PI ? dev - 2.0 * PI : dev;
}

/* Orders beyond max_k: keep bouncing until the drop is (almost) empty. */
static void trace_tail(Deposit *d, int col, double dev, double step,
                       double ts, double tp, double rs, double rp,
                       double left_s, double left_p)
{
    for (int k = 0; k < DROPLET_TAIL_MAX_ORDERS && left_s + left_p > DROPLET_TAIL_EPS; k++) {
        deposit(d, col, dev, left_s * ts, left_p * tp);
        left_s *= rs;
        left_p *= rp;
        dev = turn(dev, step);
    }
    deposit(d, col, dev, left_s, left_p);
}

/* One ray at squared impact parameter u = b² (drop radius 1). */
static void trace_ray(Deposit *d, double n, int max_k, double u)
{
    double sin_i = sqrt(u), cos_i = sqrt(1.0 - u);
    double sin_r = sin_i / n;
    double inc = atan2(sin_i, cos_i);
    double ref = asin(sin_r);
    FresnelReflectance f = fresnel_dielectric(cos_i, n);
    double ts = 1.0 - f.rs, tp = 1.0 - f.rp;

    deposit(d, DROPLET_COL_EXT, PI - 2.0 * inc, f.rs, f.rp);

    double dev = 2.0 * (inc - ref);       /* deviation after entry and exit refraction */
    double step = PI - 2.0 * ref;         /* each internal reflection adds this */
    double ws = ts * ts, wp = tp * tp;    /* T · R^k · T */
    for (int k = 0; k <= max_k; k++) {
        deposit(d, DROPLET_COL_K(k), dev, ws, wp);
        ws *= f.rs;
        wp *= f.rp;
        dev = turn(dev, step);
    }
    /* Inside power after max_k + 1 reflections is T · R^(max_k+1) = ws / T. */
    trace_tail(d, DROPLET_COL_K(max_k + 1), dev, step, ts, tp, f.rs, f.rp,
               ws / ts, wp / tp);
}

uint64_t droplet_band_stream(uint64_t seed, double lambda_nm)
{
    uint64_t bits;
    memcpy(&bits, &lambda_nm, sizeof bits);
    uint64_t s = seed;
    uint64_t a = rng_next(&s);
    s = bits;
    return a ^ rng_next(&s);
}

int droplet_alloc(DropletTable *t, const BucketLayout *b, const DropletParams *p)
{
    memset(t, 0, sizeof *t);
    t->lambda_nm = p->lambda_nm;
    t->n = water_index(p->lambda_nm);
    t->max_k = p->max_k;
    t->ncols = p->max_k + 3;
    t->nbins = b->nbins;
    t->rays = p->rays;
    t->qsca = t->qext = 1.0; /* every ray that hits is scattered; water does not absorb */
    size_t len = 2 * (size_t)t->ncols * (size_t)t->nbins;
    t->energy = calloc(len, sizeof *t->energy);
    return t->energy ? 0 : -1;
}

int droplet_trace(DropletTable *t, const BucketLayout *b, const DropletParams *p)
{
    if (droplet_alloc(t, b, p) != 0)
        return -1;
    size_t len = 2 * (size_t)t->ncols * (size_t)t->nbins;

    Deposit d = { t->energy, b->nbins, b->vox_bin, b->nvox, b->nvox / PI, 0 };
    uint64_t rng = droplet_band_stream(p->seed, p->lambda_nm);
    double inv_rays = 1.0 / (double)p->rays;
    for (uint64_t j = 0; j < p->rays; j++)
        trace_ray(&d, t->n, p->max_k, ((double)j + rng_uniform(&rng)) * inv_rays);

    for (size_t k = 0; k < len; k++)
        t->energy[k] *= inv_rays;
    t->paths = d.paths;
    return 0;
}

void droplet_free(DropletTable *t)
{
    free(t->energy);
    memset(t, 0, sizeof *t);
}

double droplet_energy(const DropletTable *t, int col, int bin, int pol)
{
    const double *e = t->energy + 2 * ((size_t)col * (size_t)t->nbins + (size_t)bin);
    return pol < 2 ? e[pol] : 0.5 * (e[0] + e[1]);
}

double droplet_phase(const DropletTable *t, const BucketLayout *b, int col, int bin, int pol)
{
    double e = 0.0;
    if (col >= 0)
        e = droplet_energy(t, col, bin, pol);
    else
        for (int c = 0; c < t->ncols; c++)
            e += droplet_energy(t, c, bin, pol);
    return e / buckets_solid_angle(b, bin);
}

DescartesRay droplet_descartes(double n, int k)
{
    DescartesRay d;
    d.incidence = acos(sqrt((n * n - 1.0) / (k * k + 2.0 * k)));
    d.refraction = asin(sin(d.incidence) / n);
    d.deviation = 2.0 * (d.incidence - d.refraction) + k * (PI - 2.0 * d.refraction);
    return d;
}

int droplet_peak_bin(const DropletTable *t, const BucketLayout *b, int col)
{
    int best = 0;
    double best_p = -1.0;
    for (int bin = 0; bin < t->nbins; bin++) {
        double ph = droplet_phase(t, b, col, bin, 2);
        if (ph > best_p) {
            best_p = ph;
            best = bin;
        }
    }
    return best;
}
