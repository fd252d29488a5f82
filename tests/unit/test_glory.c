/* test_glory.c — glories and coronas in the wave tables: the rings of 10 um drops in the
 * red band against an independent Mie computation written here (Bohren & Huffman's BHMIE
 * algorithm, 1983, appendix A: its own recurrences, its own angles), averaged over the
 * same wavelengths and bins; the corona's 1/r scaling (10 against 20 um); and in-band
 * wavelength sampling converging (N against 2N in the glory's ring contrast).
 * Rings are the local maxima of the phase function, away from the central peak, with a
 * parabola through the three bins around each: corona rings in theta from the sun,
 * glory rings in alpha = 180 deg - theta from the antisolar point. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../common/water.h"
#include "../../tablegen/buckets.h"
#include "../../tablegen/droplet.h"
#include "../../tablegen/sizes.h"
#include "../../tablegen/wave.h"
#include "../lib/tap.h"

#include "../../common/maths.h"

#define BAND_NM 655.0 /* the default band set's red band, 647.5-662.5 nm */
#define BAND_LO 647.5
#define BAND_HI 662.5
#define RING_LO_DEG 0.6 /* rings are looked for beyond the central peak's flank */
#define RING_HI_DEG 9.5

static BucketLayout layout;

/* ---- independent Mie: BHMIE ------------------------------------------------------------ */

/* |S1|^2 + |S2|^2 over 2 at cos theta = mu, for real index m and size parameter x. */
static double bhmie_intensity(double m, double x, double mu)
{
    int nstop = (int)(x + 4.0 * cbrt(x) + 2.0);
    double y = m * x;
    int nmx = (int)fmax(nstop, fabs(y)) + 16;
    double *d = calloc((size_t)nmx + 1, sizeof *d);
    for (int n = nmx; n >= 1; n--) /* logarithmic derivative, downward, real m */
        d[n - 1] = n / y - 1.0 / (d[n] + n / y);
    double psi0 = cos(x), psi1 = sin(x), chi0 = -sin(x), chi1 = cos(x);
    double complex xi1 = psi1 - I * chi1;
    double pi0 = 0.0, pi1 = 1.0;
    double complex s1 = 0, s2 = 0;
    for (int n = 1; n <= nstop; n++) {
        double fn = (2.0 * n + 1.0) / (n * (n + 1.0));
        double psi = (2.0 * n - 1.0) * psi1 / x - psi0;
        double chi = (2.0 * n - 1.0) * chi1 / x - chi0;
        double complex xi = psi - I * chi;
        double complex an = ((d[n] / m + n / x) * psi - psi1) / ((d[n] / m + n / x) * xi - xi1);
        double complex bn = ((m * d[n] + n / x) * psi - psi1) / ((m * d[n] + n / x) * xi - xi1);
        double pin = pi1, tau = n * mu * pin - (n + 1.0) * pi0;
        s1 += fn * (an * pin + bn * tau);
        s2 += fn * (an * tau + bn * pin);
        psi0 = psi1, psi1 = psi, chi0 = chi1, chi1 = chi, xi1 = psi1 - I * chi1;
        double p = ((2.0 * n + 1.0) * mu * pi1 - (n + 1.0) * pi0) / n;
        pi0 = pi1, pi1 = p;
    }
    free(d);
    return 0.5 * (creal(s1 * conj(s1)) + creal(s2 * conj(s2)));
}

/* The differential cross-section (um^2/sr) of a drop of r_um, averaged over nl
 * wavelengths spread evenly across the band and over bin [lo, hi] deg of theta. */
static double bhmie_bin(double r_um, int nl, double lo_deg, double hi_deg)
{
    double sum = 0.0, wsum = 0.0;
    for (int j = 0; j < nl; j++) {
        double lambda = BAND_LO + (BAND_HI - BAND_LO) * (j + 0.5) / nl, k = 2.0 * PI / (lambda * 1e-3);
        for (int q = 0; q < 6; q++) {
            double th = (lo_deg + (hi_deg - lo_deg) * (q + 0.5) / 6) * PI / 180.0;
            sum += sin(th) * bhmie_intensity(water_index(lambda), k * r_um, cos(th)) / (k * k);
            wsum += sin(th);
        }
    }
    return sum / wsum;
}

/* ---- the rings ---------------------------------------------------------------------- */

typedef struct {
    int n;
    double angle[16];                        /* deg from the sun (corona) or antisolar point */
    double peak[16], trough[16];            /* the ring's value and the minimum inside it */
} Rings;

/* Rings of profile v[i] at angles a[i] (increasing), between RING_LO and RING_HI. */
static Rings find_rings(const double *a, const double *v, int n)
{
    Rings r = { 0 };
    double low = v[0];
    for (int i = 1; i + 1 < n && r.n < 16; i++) {
        low = fmin(low, v[i]);
        if (a[i] < RING_LO_DEG || a[i] > RING_HI_DEG || !(v[i] > v[i - 1] && v[i] >= v[i + 1]))
            continue;
        double den = v[i - 1] - 2 * v[i] + v[i + 1], h = a[i + 1] - a[i];
        r.angle[r.n] = a[i] + (den != 0 ? 0.5 * h * (v[i - 1] - v[i + 1]) / den : 0.0);
        r.peak[r.n] = v[i];
        r.trough[r.n] = low;
        r.n++;
        low = v[i];
    }
    return r;
}

/* The phase profile (per sr) of a table near the sun (glory 0) or the antisolar point
 * (glory 1), at increasing angle from it; returns the number of bins. */
static int table_profile(const DropletTable *t, int glory, double *a, double *v)
{
    int n = 0;
    for (int i = 0; i < layout.nbins; i++) {
        int bin = glory ? layout.nbins - 1 - i : i;
        double lo = buckets_theta_lo_deg(&layout, bin), hi = buckets_theta_hi_deg(&layout, bin);
        double mid = 0.5 * (lo + hi), ang = glory ? 180.0 - mid : mid;
        if (ang > 10.0)
            break;
        a[n] = ang;
        v[n++] = 0.5 * (t->energy[2 * bin] + t->energy[2 * bin + 1]) / buckets_solid_angle(&layout, bin);
    }
    return n;
}

static int mie_table(DropletTable *t, double r_um, int samples)
{
    SizesSpec spec = { SIZES_SINGLE, r_um, 0, 0, 0, 0, 1 };
    SizesNodes sz;
    if (sizes_nodes(&spec, &sz))
        return -1;
    WaveParams p = { WAVE_MIE, BAND_NM, &sz, 500.0, 3.0, { BAND_NM, 8, 1000, 1 }, BAND_LO, BAND_HI, samples };
    int rc = wave_table(t, &layout, &p);
    sizes_free(&sz);
    return rc;
}

static void test_rings(void)
{
    DropletTable t;
    if (mie_table(&t, 10.0, 0) != 0) {
        tap_ok(0, "Mie table of 10 um drops");
        return;
    }
    int nl = t.lambda_samples;
    tap_ok(nl >= 40 && nl <= 256, "10 um drops, %g-%g nm: %d wavelengths chosen from Mie's ripple (40 per unit of x)",
           BAND_LO, BAND_HI, nl);
    double a[600], v[600], w[600];
    for (int glory = 0; glory <= 1; glory++) {
        int n = table_profile(&t, glory, a, v);
        for (int i = 0; i < n; i++) {
            double th = glory ? 180.0 - a[i] : a[i], h = 0.5 * layout.voxel_deg;
            w[i] = bhmie_bin(10.0, nl, th - h, th + h);
        }
        Rings rt = find_rings(a, v, n), rb = find_rings(a, w, n);
        const char *what = glory ? "glory" : "corona";
        for (int k = 0; k < 2; k++)
            tap_ok(rt.n > k && rb.n > k && fabs(rt.angle[k] - rb.angle[k]) < 0.1,
                   "%s of 10 um drops, red band (%g nm, %d wavelengths): ring %d at %.3f deg in the table, "
                   "%.3f deg by an independent Mie series (within 0.1 deg)",
                   what, BAND_NM, nl, k + 1, rt.n > k ? rt.angle[k] : -1, rb.n > k ? rb.angle[k] : -1);
    }
    droplet_free(&t);
}

/* Fraunhofer: a corona's rings scale as lambda / r, so 20 um drops give half the radii. */
static void test_corona_scaling(void)
{
    DropletTable t10, t20;
    double a[600], v[600];
    if (mie_table(&t10, 10.0, 0) || mie_table(&t20, 20.0, 0)) {
        tap_ok(0, "Mie tables of 10 and 20 um drops");
        return;
    }
    Rings r10 = find_rings(a, v, table_profile(&t10, 0, a, v));
    Rings r20 = find_rings(a, v, table_profile(&t20, 0, a, v));
    double q = r20.n && r10.n ? r10.angle[0] / r20.angle[0] : 0;
    tap_ok(fabs(q / 2.0 - 1.0) < 0.05, "corona: the first ring at %.3f deg for 10 um drops, %.3f deg for 20 um: "
           "ratio %.3f (1/r: 2 within 5 %%)", r10.n ? r10.angle[0] : -1, r20.n ? r20.angle[0] : -1, q);
    droplet_free(&t10);
    droplet_free(&t20);
}

/* The glory's first ring contrast, (peak - trough) / (peak + trough), with N and 2N
 * wavelengths per band. */
static void test_lambda_convergence(void)
{
    DropletTable t;
    double a[600], v[600], c[2] = { 0, 0 };
    int nl = 0;
    for (int pass = 0; pass < 2; pass++) {
        if (mie_table(&t, 10.0, pass ? 2 * nl : 0) != 0)
            return (void)tap_ok(0, "Mie table of 10 um drops");
        if (pass == 0)
            nl = t.lambda_samples;
        Rings r = find_rings(a, v, table_profile(&t, 1, a, v));
        c[pass] = r.n ? (r.peak[0] - r.trough[0]) / (r.peak[0] + r.trough[0]) : 0;
        droplet_free(&t);
    }
    tap_ok(c[0] > 0 && fabs(c[0] / c[1] - 1.0) < 0.01,
           "glory of 10 um drops: first ring contrast %.4f with %d wavelengths per band, %.4f with %d "
           "(within 1 %%)", c[0], nl, c[1], 2 * nl);
    /* One wavelength (the band's centre) is not the band: the contrast differs more. */
    mie_table(&t, 10.0, 1);
    Rings r = find_rings(a, v, table_profile(&t, 1, a, v));
    double c1 = r.n ? (r.peak[0] - r.trough[0]) / (r.peak[0] + r.trough[0]) : 0;
    printf("# glory of 10 um drops: first ring contrast %.4f at the band's centre wavelength alone\n", c1);
    droplet_free(&t);
}

int main(void)
{
    const double fine[3][2] = { { 115, 165 }, { 0, 10 }, { 170, 180 } };
    if (buckets_init_regions(&layout, 0.02, 25, fine, 3)) {
        puts("not ok 1 - layout with fine bins at 0 and 180 deg");
        return 1;
    }
    tap_ok(layout.nbins == 500 + 500 + 2500 + (115 - 10 + 170 - 165) * 2, "a layout with fine bins at 0-10, "
           "115-165 and 170-180 deg: %d bins", layout.nbins);
    test_rings();
    test_corona_scaling();
    test_lambda_convergence();
    buckets_free(&layout);
    return tap_done();
}
