/* wave.c — Mie and Airy bin integrals, and their average over a drop-size distribution. */
#define _XOPEN_SOURCE 700 /* j1() */
#include "wave.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "airy.h"
#include "quad.h"
#include "../common/water.h"

#include "../common/maths.h"
#define BLK 64          /* nodes summed together: the inner loop's length */
#define GL_MAX 32       /* longest Gauss–Legendre rule used; wider segments are split */


/* Quadrature nodes over θ ∈ [90°, 180°] and, by mirror, [0°, 90°]. */
typedef struct {
    int count, cap;     /* count padded to a multiple of BLK with zero weights */
    double *nu;         /* cos(π − θ) ≥ 0: the forward mirror's cos θ */
    double *w;          /* dμ weight (same for the mirror) */
    int *bin_back, *bin_fwd;
} Nodes;

static void nodes_free(Nodes *n)
{
    free(n->nu);
    free(n->w);
    free(n->bin_back);
    free(n->bin_fwd);
    memset(n, 0, sizeof *n);
}

static int nodes_push(Nodes *n, double nu, double w, int back, int fwd)
{
    if (n->count == n->cap) {
        int cap = n->cap ? 2 * n->cap : 4096;
        double *a = realloc(n->nu, sizeof *a * (size_t)cap), *b = a ? realloc(n->w, sizeof *b * (size_t)cap) : NULL;
        if (a)
            n->nu = a;
        if (b)
            n->w = b;
        int *c = b ? realloc(n->bin_back, sizeof *c * (size_t)cap) : NULL;
        if (c)
            n->bin_back = c;
        int *d = c ? realloc(n->bin_fwd, sizeof *d * (size_t)cap) : NULL;
        if (!d)
            return -1;
        n->bin_fwd = d;
        n->cap = cap;
    }
    n->nu[n->count] = nu;
    n->w[n->count] = w;
    n->bin_back[n->count] = back;
    n->bin_fwd[n->count] = fwd;
    n->count++;
    return 0;
}

/* A composite Gauss–Legendre rule of about `need` nodes: m equal pieces of q nodes each,
 * q <= GL_MAX. */
static void composite_rule(double need, int *m, int *q)
{
    *m = (int)ceil(need / GL_MAX);
    *q = (int)ceil(need / *m);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Segments between bin edges and their mirrors (in voxel units), backward half only;
 * Gauss–Legendre in θ on each, dense enough for ripples of period π/x. */
static int nodes_build(Nodes *nd, const BucketLayout *b, double x, double per_ripple)
{
    memset(nd, 0, sizeof *nd);
    int ne = 0;
    double *e = malloc(sizeof *e * (size_t)(2 * b->nbins + 3));
    if (!e)
        return -1;
    double half = 0.5 * b->nvox;
    e[ne++] = half;
    e[ne++] = b->nvox;
    for (int k = 0; k < b->nbins; k++) {
        double v = b->bin_vox_lo[k];
        e[ne++] = v >= half ? v : b->nvox - v;
    }
    qsort(e, (size_t)ne, sizeof *e, cmp_double);
    double rad = b->voxel_deg * PI / 180.0, t[GL_MAX], gw[GL_MAX];
    int rc = 0;
    for (int i = 0; i + 1 < ne && rc == 0; i++) {
        double lo = e[i], hi = e[i + 1];
        if (hi - lo < 1e-9 || lo < half)
            continue;
        int back = b->vox_bin[(int)floor(lo)];
        int fwd = b->vox_bin[(int)floor(b->nvox - hi + 1e-9)];
        double width = (hi - lo) * rad;
        double need = per_ripple * x * width / PI + 2.0;
        int m, q;
        composite_rule(need, &m, &q);
        quad_gauss_legendre(q, t, gw);
        double sub = width / m;
        for (int s = 0; s < m && rc == 0; s++)
            for (int k = 0; k < q && rc == 0; k++) {
                double th = lo * rad + sub * (s + 0.5 * (t[k] + 1.0));
                rc = nodes_push(nd, -cos(th), 0.5 * sub * gw[k] * sin(th), back, fwd);
            }
    }
    while (rc == 0 && nd->count % BLK)
        rc = nodes_push(nd, 0.0, 0.0, 0, 0);
    free(e);
    if (rc)
        nodes_free(nd);
    return rc;
}

/* Σ over n of the Mie series for BLK nodes at once, split by the parity of n so that
 * one pass gives S(ν) and S(−ν). Sums: U = a π, V = b τ, W = a τ, Z = b π (with the
 * factor (2n+1)/(n(n+1)) folded into a, b), re and im, even and odd n. */
__attribute__((target_clones("avx2", "default")))
static void mie_block(int nterms, const double *coef, const double *nu, double acc[2][8][BLK])
{
    double p0[BLK], p1[BLK];
    for (int j = 0; j < BLK; j++) {
        p0[j] = 0.0;
        p1[j] = 1.0;
    }
    memset(acc, 0, sizeof(double) * 2 * 8 * BLK);
    for (int n = 1; n <= nterms; n++) {
        const double *c = coef + 4 * (n - 1);
        double ar = c[0], ai = c[1], br = c[2], bi = c[3];
        double cn = n, cn1 = n + 1.0, up1 = (2.0 * n + 1.0) / n, up2 = (n + 1.0) / n;
        double (*A)[BLK] = acc[n & 1];
        for (int j = 0; j < BLK; j++) {
            double pi = p1[j], tau = cn * nu[j] * pi - cn1 * p0[j];
            A[0][j] += ar * pi;
            A[1][j] += ai * pi;
            A[2][j] += br * tau;
            A[3][j] += bi * tau;
            A[4][j] += ar * tau;
            A[5][j] += ai * tau;
            A[6][j] += br * pi;
            A[7][j] += bi * pi;
            double next = up1 * nu[j] * pi - up2 * p0[j];
            p0[j] = pi;
            p1[j] = next;
        }
    }
}

static double sq(double re, double im) { return re * re + im * im; }

/* Mie bin integrals for one sphere of size parameter s->x at wavelength lambda_nm.
 * d->cs, d->cp must hold layout->nbins. Returns 0 or -1 (memory). */
static int wave_mie_drop(const MieSphere *s, double lambda_nm, const BucketLayout *b,
                  double nodes_per_ripple, WaveDrop *d)
{
    Nodes nd;
    int nt = s->nterms;
    double *coef = malloc(sizeof(double) * 4 * (size_t)nt);
    if (!coef || nodes_build(&nd, b, s->x, nodes_per_ripple) != 0) {
        free(coef);
        return -1;
    }
    for (int n = 1; n <= nt; n++) {
        double f = (2.0 * n + 1.0) / (n * (n + 1.0));
        coef[4 * (n - 1) + 0] = f * creal(s->a[n - 1]);
        coef[4 * (n - 1) + 1] = f * cimag(s->a[n - 1]);
        coef[4 * (n - 1) + 2] = f * creal(s->b[n - 1]);
        coef[4 * (n - 1) + 3] = f * cimag(s->b[n - 1]);
    }
    memset(d->cs, 0, sizeof(double) * (size_t)b->nbins);
    memset(d->cp, 0, sizeof(double) * (size_t)b->nbins);
    double k = 2.0 * PI / (lambda_nm * 1e-3);   /* 1/µm */
    double to_area = 2.0 * PI / (k * k);         /* ∫|S|² dμ → µm² */
    static _Thread_local double acc[2][8][BLK];
    for (int j0 = 0; j0 < nd.count; j0 += BLK) {
        mie_block(nt, coef, nd.nu + j0, acc);
        for (int j = 0; j < BLK; j++) {
            double (*E)[BLK] = acc[0], (*O)[BLK] = acc[1];
            double w = nd.w[j0 + j] * to_area;
            /* forward mirror, μ = ν */
            double s1r = E[0][j] + O[0][j] + E[2][j] + O[2][j], s1i = E[1][j] + O[1][j] + E[3][j] + O[3][j];
            double s2r = E[4][j] + O[4][j] + E[6][j] + O[6][j], s2i = E[5][j] + O[5][j] + E[7][j] + O[7][j];
            d->cs[nd.bin_fwd[j0 + j]] += w * sq(s1r, s1i);
            d->cp[nd.bin_fwd[j0 + j]] += w * sq(s2r, s2i);
            /* backward node, μ = −ν: S1 = (U_o − U_e) − (V_o − V_e), S2 = (Z_o − Z_e) − (W_o − W_e) */
            s1r = (O[0][j] - E[0][j]) - (O[2][j] - E[2][j]);
            s1i = (O[1][j] - E[1][j]) - (O[3][j] - E[3][j]);
            s2r = (O[6][j] - E[6][j]) - (O[4][j] - E[4][j]);
            s2i = (O[7][j] - E[7][j]) - (O[5][j] - E[5][j]);
            d->cs[nd.bin_back[j0 + j]] += w * sq(s1r, s1i);
            d->cp[nd.bin_back[j0 + j]] += w * sq(s2r, s2i);
        }
    }
    double a_um = s->x / k, area = PI * a_um * a_um;
    d->csca = 0.0;
    for (int bin = 0; bin < b->nbins; bin++)
        d->csca += 0.5 * (d->cs[bin] + d->cp[bin]);
    d->cext = s->qext * area;
    d->qsca_series = s->qsca;
    d->nodes = 2L * nd.count;
    nodes_free(&nd);
    free(coef);
    return 0;
}

/* ---- Airy's bows and Fraunhofer diffraction ------------------------------------------ */

typedef double (*Integrand)(const void *ctx, double v);

/* ∫ f over [lo, hi] by composite Gauss–Legendre with about `need` nodes in all. */
static double integrate(Integrand f, const void *ctx, double lo, double hi, double need)
{
    double t[GL_MAX], w[GL_MAX], sum = 0.0;
    int m, q;
    composite_rule(need, &m, &q);
    quad_gauss_legendre(q, t, w);
    double sub = (hi - lo) / m;
    for (int s = 0; s < m; s++)
        for (int k = 0; k < q; k++)
            sum += 0.5 * sub * w[k] * f(ctx, lo + sub * (s + 0.5 * (t[k] + 1.0)));
    return sum;
}

typedef struct {
    const AiryBow *bow;
    double x;
    int pol;
} AiryCtx;

static double airy_integrand(const void *c, double delta)
{
    const AiryCtx *a = c;
    return airy_energy_density(a->bow, a->x, delta, a->pol);
}

/* 1 within WAVE_AIRY_FULL_DEG of the rainbow ray, a cosine step to 0 at WAVE_AIRY_FADE_DEG. */
static double airy_fade(double delta_deg)
{
    double d = fabs(delta_deg);
    if (d <= WAVE_AIRY_FULL_DEG)
        return 1.0;
    if (d >= WAVE_AIRY_FADE_DEG)
        return 0.0;
    return 0.5 * (1.0 + cos(PI * (d - WAVE_AIRY_FULL_DEG) / (WAVE_AIRY_FADE_DEG - WAVE_AIRY_FULL_DEG)));
}

/* Energy of order w->k in a bin: the geometric value, modulated by Airy's interference
 * (Airy over the quadratic-deviation geometric value, which it matches on average) near
 * the bow, and Airy's own on the dark side where geometric optics has nothing. */
static double airy_bin(const AiryBow *bow, double geo, double th_lo, double th_hi, double x, int pol)
{
    double tr = bow->theta_deg * PI / 180.0;
    double d0 = bow->lit_sign * (th_lo - tr), d1 = bow->lit_sign * (th_hi - tr);
    if (d0 > d1) {
        double s = d0;
        d0 = d1;
        d1 = s;
    }
    double f = airy_fade(0.5 * (d0 + d1) * 180.0 / PI);
    if (f == 0.0)
        return geo;
    double g = airy_gamma(bow, x);
    double zmax = g * fmax(fabs(d0), fabs(d1));
    double need = 4.0 + 2.0 * g * sqrt(zmax) * (d1 - d0);
    AiryCtx c = { bow, x, pol };
    double e_airy = integrate(airy_integrand, &c, d0, d1, need);
    double e_quad = airy_geometric_energy(bow, d0, d1, pol);
    if (e_quad > 0.0)
        return geo * (1.0 + f * (e_airy / e_quad - 1.0));
    return f * e_airy;
}

typedef struct {
    double x;
} DiffCtx;

/* Fraunhofer diffraction by the drop's disc with Kirchhoff's obliquity factor, per dθ
 * (unnormalized): [2 J1(u)/u]² ((1 + cos θ)/2)² sin θ, u = x sin θ. */
static double diff_integrand(const void *c, double th)
{
    double x = ((const DiffCtx *)c)->x, u = x * sin(th);
    double a = u < 1e-8 ? 1.0 : 2.0 * j1(u) / u, ob = 0.5 * (1.0 + cos(th));
    return a * a * ob * ob * sin(th);
}

/* Share of the diffracted power in each bin (sums to 1). */
static void diffraction_bins(const BucketLayout *b, double x, double per_ripple, double *e)
{
    DiffCtx c = { x };
    double sum = 0.0;
    for (int bin = 0; bin < b->nbins; bin++) {
        double lo = buckets_theta_lo_deg(b, bin) * PI / 180.0, hi = buckets_theta_hi_deg(b, bin) * PI / 180.0;
        e[bin] = integrate(diff_integrand, &c, lo, hi, per_ripple * x * (hi - lo) / PI + 2.0);
        sum += e[bin];
    }
    for (int bin = 0; bin < b->nbins; bin++)
        e[bin] /= sum;
}

/* One drop by Airy's model: geometric table geo with its k = 1 … max_k columns re-shaped
 * near their bows (the higher orders' caustics are as sharp as the primary's: the fifth
 * sits in Alexander's band), renormalized to Q = 1, plus diffraction (Q = 1). */
static void airy_drop(const DropletTable *geo, const BucketLayout *b, double r_um,
                      double per_ripple, double *diff, WaveDrop *d)
{
    double x = 2.0 * PI * r_um / (geo->lambda_nm * 1e-3), area = PI * r_um * r_um;
    AiryBow bows[WAVE_AIRY_MAX_K];
    int nk = geo->max_k < WAVE_AIRY_MAX_K ? geo->max_k : WAVE_AIRY_MAX_K;
    for (int k = 0; k < nk; k++)
        bows[k] = airy_bow(geo->n, k + 1);
    diffraction_bins(b, x, per_ripple, diff);
    for (int pol = 0; pol < 2; pol++) {
        double *c = pol ? d->cp : d->cs, sum = 0.0;
        for (int bin = 0; bin < b->nbins; bin++) {
            double lo = buckets_theta_lo_deg(b, bin) * PI / 180.0, hi = buckets_theta_hi_deg(b, bin) * PI / 180.0;
            double e = 0.0;
            for (int col = 0; col < geo->ncols; col++)
                e += droplet_energy(geo, col, bin, pol);
            for (int k = 0; k < nk; k++) {
                double g = droplet_energy(geo, DROPLET_COL_K(k + 1), bin, pol);
                e += airy_bin(&bows[k], g, lo, hi, x, pol) - g;
            }
            c[bin] = e;
            sum += e;
        }
        for (int bin = 0; bin < b->nbins; bin++)
            c[bin] = area * (c[bin] / sum + diff[bin]);
    }
    d->csca = d->cext = 2.0 * area;
    d->qsca_series = 2.0;
    d->nodes = 0;
}

/* ---- the band: average over the drop sizes --------------------------------------------- */

/* Whether the drop of radius r gets Mie's series; otherwise Airy + diffraction. */
static int uses_mie(const WaveParams *p, double r_um)
{
    return p->model == WAVE_MIE && (p->sizes->count == 1 || r_um <= p->mie_max_radius_um);
}

/* The wavelengths a band's table averages: p->lambda_samples if given; else, for Mie
 * drops of 50 um or less in a layout with fine bins at 0 or 180 deg (coronas and glories),
 * the rate above times the band's span in size parameter (at most WAVE_SAMPLES_MAX);
 * else 1 (a bow of larger drops, or of a distribution, does not resolve the ripple). */
static int wave_lambda_samples(const WaveParams *p, const BucketLayout *b)
{
    if (p->lambda_samples > 0)
        return p->lambda_samples;
    int poles = 0;
    for (int i = 0; i < b->nfine; i++)
        poles |= b->fine_deg[i][0] <= 0.0 || b->fine_deg[i][1] >= 180.0;
    const SizesNodes *sz = p->sizes;
    double r_max = 0.0;
    for (int i = 0; i < sz->count; i++)
        if (uses_mie(p, sz->radius_um[i]))
            r_max = fmax(r_max, sz->radius_um[i]);
    if (!poles || p->model != WAVE_MIE || r_max <= 0.0 || r_max > 50.0 || !(p->band_hi_nm > p->band_lo_nm))
        return 1;
    double dx = 2.0 * PI * r_max * (1.0 / (p->band_lo_nm * 1e-3) - 1.0 / (p->band_hi_nm * 1e-3));
    int n = (int)ceil(dx * (sz->count == 1 ? WAVE_SAMPLES_PER_X_SINGLE : WAVE_SAMPLES_PER_X_SIZES));
    return n < 1 ? 1 : n > WAVE_SAMPLES_MAX ? WAVE_SAMPLES_MAX : n;
}

/* One drop of radius R at LAMBDA by Lorenz-Mie (index N) into D; T counts it and keeps
 * its cross-section's worst normalization error. */
static int wave_mie_one(DropletTable *t, const BucketLayout *b, const WaveParams *p, double lambda, double r,
                        double n, WaveDrop *d)
{
    MieSphere s;
    int rc = mie_sphere(&s, n, 2.0 * PI * r / (lambda * 1e-3));
    if (rc == 0)
        rc = wave_mie_drop(&s, lambda, b, p->nodes_per_ripple, d);
    if (rc == 0) {
        double err = fabs(d->csca / (s.qsca * PI * r * r) - 1.0);
        t->norm_error = fmax(t->norm_error, err);
        t->mie_drops++;
    }
    mie_free(&s);
    return rc;
}

/* One drop of radius R by Airy's theory from the band centre's ray trace GEO into D
 * (WORK: a scratch of the layout's bins). */
static int wave_airy_one(DropletTable *t, const BucketLayout *b, const WaveParams *p, const DropletTable *geo,
                         double r, double *work, WaveDrop *d)
{
    airy_drop(geo, b, r, p->nodes_per_ripple, work, d);
    t->airy_drops++;
    return 0;
}

/* SUM (s and p interleaved, NB bins) += WN times drop D's cross-sections. */
static void wave_add(double *sum, size_t nb, double wn, const WaveDrop *d)
{
    for (size_t k = 0; k < nb; k++) {
        sum[2 * k] += wn * d->cs[k];
        sum[2 * k + 1] += wn * d->cp[k];
    }
}

/* T's energy per bin from the summed cross-sections SUM[0..N) (s and p) over the
 * distribution's scattering cross-section CSCA; its efficiencies over the drops' AREA. */
static void wave_normalize(DropletTable *t, const double *sum, size_t n, double csca, double cext, double area)
{
    for (size_t k = 0; k < n; k++)
        t->energy[k] = sum[k] / csca;
    t->qsca = csca / area;
    t->qext = cext / area;
    t->area_um2 = area;
}

int wave_table(DropletTable *t, const BucketLayout *b, const WaveParams *p)
{
    memset(t, 0, sizeof *t);
    t->lambda_nm = p->lambda_nm;
    t->n = water_index(p->lambda_nm);
    t->ncols = 1;
    t->max_k = -1;
    t->nbins = b->nbins;
    const SizesNodes *sz = p->sizes;
    int use_airy = 0; /* Airy's drops start from the ray-traced table */
    for (int i = 0; i < sz->count && !use_airy; i++)
        use_airy = !uses_mie(p, sz->radius_um[i]);
    DropletTable geo = { 0 };
    size_t nb = (size_t)b->nbins;
    double *sum = calloc(2 * nb, sizeof *sum), *cs = malloc(sizeof *cs * 3 * nb);
    t->energy = calloc(2 * nb, sizeof *t->energy);
    int rc = (!sum || !cs || !t->energy) ? -1 : 0;
    if (rc == 0 && use_airy)
        rc = droplet_trace(&geo, b, &p->trace);
    double csca = 0, cext = 0, area = 0;
    WaveDrop d = { cs, cs + nb, 0, 0, 0, 0 };
    int nl = wave_lambda_samples(p, b);
    t->lambda_samples = nl;
    for (int j = 0; j < nl * sz->count && rc == 0; j++) {
        int i = j % sz->count;
        /* the wavelength sample's centre in the band (the band's centre when nl = 1) */
        double lambda = nl == 1 ? p->lambda_nm
                                : p->band_lo_nm + (p->band_hi_nm - p->band_lo_nm) * ((j / sz->count) + 0.5) / nl;
        double r = sz->radius_um[i];
        int mie = uses_mie(p, r);
        /* Airy's drops come from the band centre's trace: the same at every wavelength
         * sample, so computed once and weighted for all of them. */
        if (!mie && j >= sz->count)
            continue;
        if (mie)
            rc = wave_mie_one(t, b, p, lambda, r, nl == 1 ? t->n : water_index(lambda), &d);
        else
            rc = wave_airy_one(t, b, p, &geo, r, cs + 2 * nb, &d);
        t->paths += (uint64_t)d.nodes;
        double wn = sz->number[i] * (mie ? 1 : nl);
        if (rc == 0)
            wave_add(sum, nb, wn, &d);
        csca += wn * d.csca;
        cext += wn * d.cext;
        area += wn * PI * r * r;
    }
    if (rc == 0) {
        wave_normalize(t, sum, 2 * nb, csca, cext, area);
        t->rays = geo.rays;
    }
    droplet_free(&geo);
    free(sum);
    free(cs);
    if (rc)
        droplet_free(t);
    return rc;
}
