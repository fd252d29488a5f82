/* test_wave.c — wave-optics tables: the Airy function and its derivative, quadrature, Mie
 * phase functions against published values, energy, the geometric limit, supernumeraries
 * and fogbows, and their polarization (phase_s, phase_p: Rayleigh's limit, the bow, p's
 * fringes in Mie and in Airy's theory).
 * References: Bohren & Huffman (1983) appendix A (BHMIE sample output, m = 1.55,
 * x = 2π·0.525/0.6328); Wiscombe (1979) NCAR/TN-140 old MIEV0 cases (m = 1.5); Airy
 * function values as tabulated by Abramowitz & Stegun (1964) ch. 10 / DLMF §9, to the
 * digits given. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../tablegen/airy.h"
#include "../../tablegen/buckets.h"
#include "../../tablegen/droplet.h"
#include "../../tablegen/mie.h"
#include "../../tablegen/quad.h"
#include "../../tablegen/sizes.h"
#include "../../tablegen/sun.h"
#include "../../tablegen/tables.h"
#include "../../common/water.h"
#include "../../tablegen/wave.h"
#include "../lib/tap.h"

#include "../../common/maths.h"

/* ---- Airy function and quadrature ---------------------------------------------------- */

static void test_airy_function(void)
{
    static const double ref[][2] = {
        { 0, 0.3550280538878172 }, { 1, 0.1352924163128814 }, { -1, 0.5355608832923521 },
        { 2, 0.03492413042327438 }, { -2, 0.2274074282016856 }, { 5, 1.083444281360744e-4 },
        { -5, 0.3507610090241143 }, { 6, 9.947694360252889e-6 }, { 10, 1.104753255289869e-10 },
        { -7.5, 0.3217757163806479 }, { -8, -0.0527050503563862 }, { -8.5, -0.3302902376302089 },
        { -10, 0.04024123848644319 }, { -20, -0.1764061270779847 },
    };
    double worst = 0;
    for (size_t k = 0; k < sizeof ref / sizeof ref[0]; k++)
        worst = fmax(worst, fabs(airy_ai(ref[k][0]) - ref[k][1]));
    tap_ok(worst < 1e-9, "Ai(z) at 14 tabulated points, series and both asymptotic sides: worst error %.1e", worst);
    static const double zeros[] = { -2.338107410459767, -4.087949444130971, -5.520559828095551,
                                    -6.786708090071759, -7.944133587120853 };
    worst = 0;
    for (int k = 0; k < 5; k++)
        worst = fmax(worst, fabs(airy_ai(zeros[k])));
    tap_ok(worst < 1e-9, "Ai vanishes at its first five zeros: |Ai| <= %.1e", worst);
    double m = airy_ai(-1.018792971647471);
    tap_ok(fabs(m - 0.5356566560156999) < 1e-9 && airy_ai(-0.99) < m && airy_ai(-1.05) < m,
           "Ai(-z) peaks at z = 1.0187930 with 0.535656656 (got %.10f)", m);
}

/* Ai'(z) against the values of DLMF §9 (as mpmath gives them to 16 digits), and its zeros
 * a'_1..a'_8, where Ai² has its maxima: on the series' range and past it on both sides. */
static void test_airy_derivative(void)
{
    static const double ref[][2] = {
        { 0, -0.2588194037928068 }, { 1, -0.1591474412967932 }, { -1, -0.01016056711664521 },
        { 2, -0.05309038443365363 }, { -2, 0.6182590207416910 }, { 5, -2.474138908684625e-4 },
        { -5, 0.3271928185544431 }, { 6, -2.476520039703495e-5 }, { 10, -3.520633676738924e-10 },
        { -7.5, 0.3188095066985546 }, { -8, 0.9355609381983066 }, { -8.5, -0.03231334828463914 },
        { -10, 0.9962650441327901 }, { -20, 0.8928628567364712 },
    };
    double worst = 0;
    for (size_t k = 0; k < sizeof ref / sizeof ref[0]; k++)
        worst = fmax(worst, fabs(airy_aip(ref[k][0]) - ref[k][1]));
    tap_ok(worst < 1e-9, "Ai'(z) at 14 points, series and both asymptotic sides: worst error %.1e", worst);
    static const double zeros[] = { -1.018792971647471, -3.248197582179837, -4.820099211178736,
                                    -6.163307355639487, -7.372177255047770, -8.488486734019722,
                                    -9.535449052433547, -10.52766039695741 };
    worst = 0;
    for (int k = 0; k < 8; k++)
        worst = fmax(worst, fabs(airy_aip(zeros[k])));
    tap_ok(worst < 1e-9, "Ai' vanishes at its first eight zeros: |Ai'| <= %.1e", worst);
}

/* Airy's bow in each polarization averages to its two geometric rays, of amplitudes
 * a0 ± a1 u (airy.h), far on the lit side: Ai²(−z) to 1 / (2π √z), Ai'²(−z) to √z / (2π),
 * over whole fringes. At 0.25 mm and 550 nm (x = 2856) p's second term, a1's, outweighs
 * the first from z = (a0 x / (a1 γ))² on. */
static void test_airy_geometric_mean(void)
{
    AiryBow w = airy_bow(water_index(550), 1);
    double x = 2 * PI * 250 / 0.55, g = airy_gamma(&w, x), worst = 0;
    for (int pol = 0; pol < 2; pol++) {
        /* ζ = (2/3) z^(3/2) from 40π to 80π: 40 whole fringes of Ai² and of Ai'² */
        double z0 = pow(1.5 * 40 * PI, 2.0 / 3.0), z1 = pow(1.5 * 80 * PI, 2.0 / 3.0), e = 0;
        int n = 40000;
        for (int i = 0; i < n; i++) {
            double z = z0 + (z1 - z0) * (i + 0.5) / n;
            e += airy_energy_density(&w, x, z / g, pol) * (z1 - z0) / n / g;
        }
        worst = fmax(worst, fabs(e / airy_geometric_energy(&w, z0 / g, z1 / g, pol) - 1));
    }
    double zt = pow(x * w.amp[1] / (g * w.slope[1]), 2);
    tap_ok(worst < 0.01 && zt > 1 && zt < 2.34,
           "Airy's s and p bows average to their geometric rays a0 +- a1 u over 40 fringes (within %.1e); at 0.25 mm "
           "and 550 nm p's fringes turn over from z = %.2f on, before the first minimum (2.34)", worst, zt);
}

static void test_gauss_legendre(void)
{
    double t[QUAD_MAX_ORDER], w[QUAD_MAX_ORDER], worst = 0;
    for (int n = 1; n <= QUAD_MAX_ORDER; n++) {
        quad_gauss_legendre(n, t, w);
        for (int deg = 0; deg <= 2 * n - 1; deg++) {
            double s = 0;
            for (int k = 0; k < n; k++)
                s += w[k] * pow(t[k], deg);
            worst = fmax(worst, fabs(s - (deg % 2 ? 0.0 : 2.0 / (deg + 1))));
        }
    }
    tap_ok(worst < 1e-13, "Gauss-Legendre 1..%d points integrate x^0..x^(2n-1) exactly (worst %.1e)",
           QUAD_MAX_ORDER, worst);
    tap_ok(quad_gauss_legendre(0, t, w) != 0 && quad_gauss_legendre(QUAD_MAX_ORDER + 1, t, w) != 0,
           "Gauss-Legendre orders outside 1..%d are refused", QUAD_MAX_ORDER);
}

/* ---- Mie phase function against published tables ------------------------------------ */

static void test_bohren_huffman_phase(void)
{
    /* BHMIE sample output: S11 / S11(0) and POL = -S12 / S11 every 9 degrees. */
    static const double s11[21] = {
        0.100000e+01, 0.785390e+00, 0.356897e+00, 0.766119e-01, 0.355355e-01, 0.701845e-01,
        0.574313e-01, 0.219660e-01, 0.125959e-01, 0.173750e-01, 0.124601e-01, 0.679093e-02,
        0.954239e-02, 0.863419e-02, 0.227421e-02, 0.543998e-02, 0.160243e-01, 0.188852e-01,
        0.195254e-01, 0.301676e-01, 0.383189e-01 };
    static const double pol[21] = {
        0.0, -0.459811e-02, -0.458541e-01, -0.364744e+00, -0.534997e+00, 0.959953e-02,
        0.477927e-01, -0.440604e+00, -0.831996e+00, 0.341670e-01, 0.230462e+00, -0.713472e+00,
        -0.756255e+00, -0.281215e+00, -0.239612e+00, -0.850804e+00, -0.706334e+00, -0.891081e+00,
        -0.783319e+00, -0.196194e+00, 0.0 };
    MieSphere s;
    mie_sphere(&s, 1.55, 2 * PI * 0.525 / 0.6328);
    double complex a, b;
    mie_amplitudes(&s, 1.0, &a, &b);
    double s11_0 = 0.5 * (creal(a * conj(a)) + creal(b * conj(b)));
    int bad = 0;
    double worst_s = 0, worst_p = 0;
    for (int k = 0; k < 21; k++) {
        mie_amplitudes(&s, cos(k * 9.0 * PI / 180.0), &a, &b);
        double i1 = creal(a * conj(a)), i2 = creal(b * conj(b));
        double v = 0.5 * (i1 + i2) / s11_0, p = (i1 - i2) / (i1 + i2);
        double unit = pow(10.0, floor(log10(s11[k])) - 5); /* one unit in the 6th digit */
        double punit = pol[k] == 0 ? 1e-6 : pow(10.0, floor(log10(fabs(pol[k]))) - 5);
        worst_s = fmax(worst_s, fabs(v - s11[k]) / unit);
        worst_p = fmax(worst_p, fabs(p - pol[k]) / punit);
        bad += fabs(v - s11[k]) > unit || fabs(p - pol[k]) > punit;
    }
    tap_ok(bad == 0, "Bohren & Huffman m = 1.55, x = 5.213: S11 and polarization at 21 angles to the printed "
           "6 digits (worst %.2f and %.2f units of the last digit)", worst_s, worst_p);
    mie_free(&s);
}

static void test_backscatter_large_x(void)
{
    static const double ref[][2] = { { 1000, 2.576e6 }, { 5000, 2.378e8 } };
    for (int k = 0; k < 2; k++) {
        MieSphere s;
        mie_sphere(&s, 1.5, ref[k][0]);
        double complex a, b;
        mie_amplitudes(&s, -1.0, &a, &b);
        double v = creal(a * conj(a));
        tap_ok(fabs(v - ref[k][1]) <= 0.001e6 * (k ? 100 : 1),
               "Wiscombe m = 1.5, x = %g: |S1(180 deg)|^2 = %.4e (published %.3e)", ref[k][0], v, ref[k][1]);
        mie_free(&s);
    }
}

/* ---- tables ------------------------------------------------------------------------- */

static BucketLayout wave_layout;

static int make_table(DropletTable *t, WaveModel model, double lambda, const SizesSpec *spec, double npr)
{
    SizesNodes n;
    const char *why = sizes_nodes(spec, &n);
    if (why) {
        tap_ok(0, "drop sizes: %s", why);
        return -1;
    }
    WaveParams p = { model, lambda, &n, 500.0, npr, { lambda, 8, 400000, 1 }, lambda - 7.5, lambda + 7.5, 1 };
    int rc = wave_table(t, &wave_layout, &p);
    sizes_free(&n);
    return rc;
}

static SizesSpec single(double r)
{
    SizesSpec s = { SIZES_SINGLE, r, 0, 0, 0, 0, 1 };
    return s;
}

static SizesSpec narrow_gamma(double r)
{
    SizesSpec s = { SIZES_GAMMA, r, 0.0005, 0, 0, 0, 12 };
    return s;
}

static double bin_mid(int bin)
{
    return 0.5 * (buckets_theta_lo_deg(&wave_layout, bin) + buckets_theta_hi_deg(&wave_layout, bin));
}

/* Energy of polarization pol scattered into [lo, hi] deg; *solid gets their solid angle. */
static double window_energy(const DropletTable *t, double lo, double hi, int pol, double *solid)
{
    double e = 0, w = 0;
    for (int bin = 0; bin < t->nbins; bin++)
        if (bin_mid(bin) >= lo && bin_mid(bin) < hi) {
            double sa = buckets_solid_angle(&wave_layout, bin);
            e += droplet_phase(t, &wave_layout, -1, bin, pol) * sa;
            w += sa;
        }
    if (solid)
        *solid = w;
    return e;
}

/* Mean phase (unpolarized) over scattering angles [lo, hi] deg, solid-angle weighted. */
static double window_phase(const DropletTable *t, double lo, double hi)
{
    double w;
    double e = window_energy(t, lo, hi, 2, &w);
    return e / w;
}

/* Total energy of a table, unpolarized. */
static double total_energy(const DropletTable *t)
{
    return window_energy(t, 0, 180, 2, NULL);
}

static void test_energy(void)
{
    const double radii[] = { 1, 10, 100, 500 };
    for (int k = 0; k < 4; k++) {
        DropletTable t;
        SizesSpec s = single(radii[k]);
        if (make_table(&t, WAVE_MIE, 400, &s, 3.0) != 0)
            continue;
        tap_ok(fabs(total_energy(&t) - 1) < 1e-12 && t.norm_error < 1e-6,
               "Mie r = %g um, 400 nm (x = %.0f): bins integrate the series' C_sca within %.1e; "
               "the table's phase integrates to 1 within %.1e", radii[k], 2 * PI * radii[k] / 0.4,
               t.norm_error, fabs(total_energy(&t) - 1));
        droplet_free(&t);
    }
}

/* Largest relative change of any bow-region bin when the quadrature density doubles. */
static void test_quadrature_convergence(void)
{
    DropletTable a, b;
    SizesSpec s = single(500);
    if (make_table(&a, WAVE_MIE, 400, &s, 3.0) || make_table(&b, WAVE_MIE, 400, &s, 6.0))
        return;
    double worst = 0, sum = 0;
    for (int bin = 0; bin < a.nbins; bin++) {
        double pa = droplet_phase(&a, &wave_layout, -1, bin, 2), pb = droplet_phase(&b, &wave_layout, -1, bin, 2);
        if (bin_mid(bin) > 115 && bin_mid(bin) < 165) {
            worst = fmax(worst, fabs(pa - pb) / pb);
            sum += fabs(pa - pb) / pb;
        }
    }
    printf("# quadrature: r = 500 um, 400 nm: 3 vs 6 nodes per ripple, bow bins: worst %.2e, mean %.2e\n",
           worst, sum / 2500);
    tap_ok(worst < 1e-3, "Mie r = 500 um at 400 nm: doubling the angular quadrature changes no bow-region bin "
           "by more than %.1e (worst %.2e)", 1e-3, worst);
    droplet_free(&a);
    droplet_free(&b);
}

/* Moving average of polarization pol's phase (0 s, 1 p, 2 unpolarized) over 2h+1 fine
 * bins; bins outside the fine region are not smoothed. */
static double smooth_pol(const DropletTable *t, int bin, int h, int pol)
{
    double s = 0;
    int n = 0;
    for (int k = bin - h; k <= bin + h; k++)
        if (k >= 0 && k < t->nbins) {
            s += droplet_phase(t, &wave_layout, -1, k, pol);
            n++;
        }
    return s / n;
}

static double smooth_phase(const DropletTable *t, int bin, int h)
{
    return smooth_pol(t, bin, h, 2);
}

/* Scattering angle (deg) of the brightest (sign 1) or darkest (sign -1) smoothed bin of
 * polarization pol in [lo, hi]. */
static double extreme_pol(const DropletTable *t, double lo, double hi, int h, int pol, int sign, double *value)
{
    int best = -1;
    double bv = 0;
    for (int bin = 0; bin < t->nbins; bin++) {
        double m = bin_mid(bin);
        if (m >= lo && m <= hi) {
            double v = sign * smooth_pol(t, bin, h, pol);
            if (best < 0 || v > bv) {
                bv = v;
                best = bin;
            }
        }
    }
    if (value)
        *value = sign * bv;
    return bin_mid(best);
}

/* Scattering angle (deg) of the brightest smoothed bin in [lo, hi]. */
static double peak_in(const DropletTable *t, double lo, double hi, int h, double *value)
{
    return extreme_pol(t, lo, hi, h, 2, 1, value);
}

/* Airy's spacing between the primary and its first supernumerary, deg: the first two
 * maxima of Ai²(−z) are at z = 1.01879 and 3.24820. */
static double airy_spacing(double r_um, double lambda_nm)
{
    AiryBow w = airy_bow(water_index(lambda_nm), 1);
    return (3.248197582179837 - 1.018792971647471) / airy_gamma(&w, 2 * PI * r_um / (lambda_nm * 1e-3)) * 180 / PI;
}

/* The primary and its first supernumerary (scattering angles, deg): the brightest
 * smoothed bins in 136-150 deg and then 0.5 to 1.5 Airy spacings further inside. */
static void primary_and_supernumerary(const DropletTable *t, double r_um, int h, double *bow, double *sup)
{
    double sa = airy_spacing(r_um, t->lambda_nm);
    *bow = peak_in(t, 136, 150, h, NULL);
    *sup = peak_in(t, *bow + 0.5 * sa, *bow + 1.5 * sa, h, NULL);
}

static void test_geometric_limit(void)
{
    DropletTable g, m[2];
    DropletParams gp = { 550, 8, 4000000, 1 };
    SizesSpec s0 = single(100), s1 = single(500);
    if (droplet_trace(&g, &wave_layout, &gp) || make_table(&m[0], WAVE_MIE, 550, &s0, 3.0) ||
        make_table(&m[1], WAVE_MIE, 550, &s1, 3.0))
        return;
    /* per geometric cross-section: Mie's Qsca p against geometric optics' 1 p */
    static const double win[][2] = { { 15, 20 }, { 20, 30 }, { 30, 45 }, { 45, 60 }, { 60, 75 }, { 75, 90 },
                                     { 90, 105 }, { 105, 120 }, { 150, 160 }, { 160, 170 }, { 170, 175 } };
    double worst[2] = { 0, 0 };
    for (int r = 0; r < 2; r++)
        for (size_t k = 0; k < sizeof win / sizeof win[0]; k++) {
            double pg = window_phase(&g, win[k][0], win[k][1]);
            double pm = m[r].qsca * window_phase(&m[r], win[k][0], win[k][1]);
            worst[r] = fmax(worst[r], fabs(pm / pg - 1));
            printf("# geometric limit, r = %s um, %5.1f-%5.1f deg: Mie / geometric = %.4f\n",
                   r ? "500" : "100", win[k][0], win[k][1], pm / pg);
        }
    /* Finite-size corrections near caustics fall like x^(-2/3) (Airy): 5^(2/3) = 2.92 from
     * 100 to 500 um. */
    tap_ok(worst[1] < 0.05 && worst[0] / worst[1] > pow(5.0, 2.0 / 3.0),
           "Mie tends to geometric optics away from the forward peak and the bows: 5-15 deg windows over "
           "15-120 and 150-175 deg differ by at most %.1f %% at r = 500 um, %.1f %% at 100 um (shrinking "
           "%.1fx, Airy's x^(-2/3) scaling alone gives 2.9x)",
           100 * worst[1], 100 * worst[0], worst[0] / worst[1]);
    droplet_free(&g);
    droplet_free(&m[0]);
    droplet_free(&m[1]);
}

/* Degree of polarization (s − p)/(s + p) of the light scattered into [lo, hi] deg. */
static double polarization(const DropletTable *t, double lo, double hi)
{
    double es = window_energy(t, lo, hi, 0, NULL), ep = window_energy(t, lo, hi, 1, NULL);
    return (es - ep) / (es + ep);
}

/* Both polarizations: the rainbow ray meets the back of the drop near Brewster's angle,
 * so the bow is strongly s-polarized, in Mie as in geometric optics. */
static void test_polarization(void)
{
    DropletTable g, m;
    DropletParams gp = { 550, 8, 400000, 1 };
    SizesSpec s = single(500);
    if (droplet_trace(&g, &wave_layout, &gp) || make_table(&m, WAVE_MIE, 550, &s, 3.0))
        return;
    double pg = polarization(&g, 137.5, 139.5), pm = polarization(&m, 137.5, 139.5);
    double total_s = window_energy(&m, 0, 180, 0, NULL), total_p = window_energy(&m, 0, 180, 1, NULL);
    tap_ok(pg > 0.8 && fabs(pm - pg) < 0.03 && fabs(0.5 * (total_s + total_p) - 1) < 1e-12,
           "polarization across the primary (40.5-42.5 deg), r = 500 um: Mie %.3f, geometric %.3f; "
           "Mie's s and p tables average to 1 (s %.4f, p %.4f)", pm, pg, total_s, total_p);
    droplet_free(&g);
    droplet_free(&m);
}

/* Rayleigh's limit in the table: a sphere of x = 0.11 (10 nm at 550 nm, the smallest
 * radius tablegen takes) is nearly a dipole, so
 * phase_s is isotropic (3/2 of the mean, 1.5 / 4 pi per sr) and phase_p / phase_s is
 * cos^2(theta) averaged over each bin's solid angle, forward and backward (the two halves
 * come from one pass, S at theta and pi - theta): p vanishes at 90 deg. The series' first
 * correction is of order x^2. */
static void test_rayleigh_table(void)
{
    DropletTable t;
    SizesSpec s = single(0.01);
    if (make_table(&t, WAVE_MIE, 550, &s, 3.0) != 0)
        return;
    double x = 2 * PI * 0.01 / 0.55, worst_ratio = 0, worst_s = 0, dop90 = 1;
    for (int bin = 0; bin < t.nbins; bin++) {
        double cl = cos(buckets_theta_lo_deg(&wave_layout, bin) * PI / 180);
        double ch = cos(buckets_theta_hi_deg(&wave_layout, bin) * PI / 180);
        double want = (cl * cl * cl - ch * ch * ch) / (3 * (cl - ch)); /* mean cos^2 over the bin */
        double ps = droplet_phase(&t, &wave_layout, -1, bin, 0), pp = droplet_phase(&t, &wave_layout, -1, bin, 1);
        worst_ratio = fmax(worst_ratio, fabs(pp / ps - want));
        worst_s = fmax(worst_s, fabs(ps * 4 * PI / 1.5 - 1));
        if (buckets_theta_lo_deg(&wave_layout, bin) == 90 || buckets_theta_hi_deg(&wave_layout, bin) == 90)
            dop90 = fmin(dop90, (ps - pp) / (ps + pp));
    }
    tap_ok(worst_ratio < x * x && worst_s < x * x && dop90 > 0.9999,
           "Rayleigh limit in the table, x = %.3f: phase_p/phase_s is the bins' mean cos^2(theta) within %.1e, "
           "phase_s is isotropic 1.5/(4 pi) within %.1e (both < x^2 = %.1e); the bins at 90 deg are "
           "polarized %.6f", x, worst_ratio, worst_s, x * x, dop90);
    droplet_free(&t);
}

static void test_supernumeraries(void)
{
    const double radii[] = { 100, 200, 400 };
    double spacing[3];
    for (int k = 0; k < 3; k++) {
        DropletTable t;
        SizesSpec s = narrow_gamma(radii[k]);
        double bow, sup;
        if (make_table(&t, WAVE_MIE, 550, &s, 3.0))
            return;
        primary_and_supernumerary(&t, radii[k], 2, &bow, &sup);
        spacing[k] = sup - bow;
        printf("# supernumerary: r = %g um, 550 nm: primary %.2f deg, first supernumerary %.2f deg "
               "(from the antisolar point), spacing %.3f deg\n", radii[k], 180 - bow, 180 - sup, spacing[k]);
        droplet_free(&t);
    }
    /* Airy: spacing ∝ 1/γ ∝ r^(−2/3) */
    double q1 = spacing[0] / spacing[1], q2 = spacing[1] / spacing[2], airy = pow(2.0, 2.0 / 3.0);
    tap_ok(spacing[0] > spacing[1] && spacing[1] > spacing[2] && fabs(q1 / airy - 1) < 0.1 &&
           fabs(q2 / airy - 1) < 0.1,
           "supernumerary spacing shrinks with radius: %.3f, %.3f, %.3f deg at 100, 200, 400 um; "
           "ratios %.3f and %.3f per doubling (Airy: 2^(2/3) = %.3f)",
           spacing[0], spacing[1], spacing[2], q1, q2, airy);
}

/* Half-maximum points of Ai²(−z) around its main peak: z below and above 1.0188. */
static void airy_half_max(double *z_lo, double *z_hi)
{
    double peak = airy_ai(-1.018792971647471);
    double half = 0.5 * peak * peak, lo = -3, hi = 1.018792971647471;
    for (int it = 0; it < 60; it++) {
        double mid = 0.5 * (lo + hi), a = airy_ai(-mid);
        if (a * a < half) lo = mid; else hi = mid;
    }
    *z_lo = lo;
    lo = 1.018792971647471;
    hi = 2.338107410459767;
    for (int it = 0; it < 60; it++) {
        double mid = 0.5 * (lo + hi), a = airy_ai(-mid);
        if (a * a > half) lo = mid; else hi = mid;
    }
    *z_hi = lo;
}

/* Full width at half maximum of the smoothed primary, deg, and its peak angle. */
static double primary_width(const DropletTable *t, int h, double *peak_deg)
{
    double v;
    double bow = peak_in(t, 136, 155, h, &v);
    int bin = 0;
    while (bin_mid(bin) < bow)
        bin++;
    int lo = bin, hi = bin;
    while (lo > 0 && smooth_phase(t, lo, h) > 0.5 * v)
        lo--;
    while (hi + 1 < t->nbins && smooth_phase(t, hi, h) > 0.5 * v)
        hi++;
    *peak_deg = 180 - bow;
    return bin_mid(hi) - bin_mid(lo);
}

static void test_fogbow(void)
{
    DropletTable t;
    SizesSpec s = { SIZES_GAMMA, 20, 0.01, 0, 0, 0, 32 };
    if (make_table(&t, WAVE_MIE, 550, &s, 3.0))
        return;
    double peak, width = primary_width(&t, 2, &peak);
    AiryBow w = airy_bow(water_index(550), 1);
    double g = airy_gamma(&w, 2 * PI * 20 / 0.55), z_lo, z_hi;
    airy_half_max(&z_lo, &z_hi);
    double airy_peak = 180 - (w.theta_deg + 1.018792971647471 / g * 180 / PI);
    double airy_width = (z_hi - z_lo) / g * 180 / PI;
    printf("# fogbow: r_eff = 20 um (gamma, v = 0.01), 550 nm: Mie peak %.2f deg, FWHM %.2f deg; "
           "Airy theory %.2f deg, FWHM %.2f deg; Descartes %.2f deg\n",
           peak, width, airy_peak, airy_width, 180 - w.theta_deg);
    tap_ok(fabs(peak - airy_peak) < 0.3 && fabs(width / airy_width - 1) < 0.15 &&
           180 - w.theta_deg - peak > 1.5,
           "fogbow of 20 um drops at 550 nm: Mie puts it at %.2f deg, %.2f deg inside Descartes' bow, %.2f deg wide "
           "(FWHM); Airy's theory: %.2f deg, %.2f deg wide", peak, 180 - w.theta_deg - peak, width,
           airy_peak, airy_width);
    droplet_free(&t);
}

static void test_airy_against_mie(void)
{
    const double radii[] = { 20, 100, 250, 500 };
    for (int k = 0; k < 4; k++) {
        DropletTable a, m;
        SizesSpec s = narrow_gamma(radii[k]);
        if (make_table(&a, WAVE_AIRY, 550, &s, 3.0) || make_table(&m, WAVE_MIE, 550, &s, 3.0))
            return;
        double ba, sa, bm, sm, va, vm;
        primary_and_supernumerary(&a, radii[k], 2, &ba, &sa);
        primary_and_supernumerary(&m, radii[k], 2, &bm, &sm);
        peak_in(&a, 136, 150, 2, &va);
        peak_in(&m, 136, 150, 2, &vm);
        printf("# Airy vs Mie, r = %g um: primary %.2f / %.2f deg, supernumerary %.2f / %.2f deg, "
               "peak phase %.4f / %.4f\n", radii[k], 180 - ba, 180 - bm, 180 - sa, 180 - sm, va, vm);
        /* Airy's domain: measured, the primary is 0.14 deg and 5 % off at 100 um */
        if (radii[k] >= 250)
            tap_ok(fabs(ba - bm) < 0.1 && fabs(sa - sm) < 0.1 && fabs(va / vm - 1) < 0.05,
                   "Airy's theory matches Mie at r = %g um: primary %.2f vs %.2f deg, first supernumerary %.2f vs "
                   "%.2f deg, peak %.1f %% apart", radii[k], 180 - ba, 180 - bm, 180 - sa, 180 - sm,
                   100 * fabs(va / vm - 1));
        droplet_free(&a);
        droplet_free(&m);
    }
}

/* Degree of polarization (s - p)/(s + p) of the smoothed bins at scattering angle th. */
static double dop_at(const DropletTable *t, double th, int h)
{
    int bin = 0;
    while (bin + 1 < t->nbins && buckets_theta_hi_deg(&wave_layout, bin) <= th)
        bin++;
    double s = smooth_pol(t, bin, h, 0), p = smooth_pol(t, bin, h, 1);
    return (s - p) / (s + p);
}

/* Correlation of the smoothed s and p phases over scattering angles [lo, hi] deg. */
static double sp_correlation(const DropletTable *t, double lo, double hi, int h)
{
    double n = 0, ms = 0, mp = 0, ss = 0, pp = 0, sp = 0;
    for (int bin = 0; bin < t->nbins; bin++)
        if (bin_mid(bin) >= lo && bin_mid(bin) <= hi) {
            double s = smooth_pol(t, bin, h, 0), p = smooth_pol(t, bin, h, 1);
            n++;
            ms += s;
            mp += p;
            ss += s * s;
            pp += p * p;
            sp += s * p;
        }
    ms /= n;
    mp /= n;
    return (sp / n - ms * mp) / sqrt((ss / n - ms * ms) * (pp / n - mp * mp));
}

/* A table's bow in polarized light, smoothed over 2h + 1 bins (scattering angles, deg): s's
 * primary and first supernumerary, p's first supernumerary (the brightest p in the same
 * window, 0.5 to 1.5 Airy spacings inside s's primary), s's second minimum, the polarization
 * at s's primary, and the s and p fringes' correlation 1.9 to 3.7 Airy spacings inside it
 * (37.4-39.4 deg from the antisolar point at 0.25 mm). */
typedef struct {
    double bow, sup_s, sup_p, min2_s, dop, corr, corr_lo, corr_hi;
} PolarizedBow;

static PolarizedBow polarized_bow(const DropletTable *t, double r_um, int h)
{
    PolarizedBow b;
    double sa = airy_spacing(r_um, t->lambda_nm);
    b.bow = extreme_pol(t, 136, 150, h, 0, 1, NULL);
    b.sup_s = extreme_pol(t, b.bow + 0.5 * sa, b.bow + 1.5 * sa, h, 0, 1, NULL);
    b.sup_p = extreme_pol(t, b.bow + 0.5 * sa, b.bow + 1.5 * sa, h, 1, 1, NULL);
    b.min2_s = extreme_pol(t, b.sup_s, b.sup_s + sa, h, 0, -1, NULL);
    b.dop = dop_at(t, b.bow, h);
    b.corr_lo = b.bow + 1.9 * sa;
    b.corr_hi = b.bow + 3.7 * sa;
    b.corr = sp_correlation(t, b.corr_lo, b.corr_hi, h);
    return b;
}

/* Airy's bow in polarized light against Mie's, 550 nm, tables a and m of drops of radius r_um:
 * p's fringes in antiphase with s's as in Mie (correlation below -0.5), the polarization at
 * the primary's peak within 0.01 of Mie's and, if sup, p's first supernumerary within 0.1
 * deg of Mie's. With one Fresnel amplitude across the wavefront, the rainbow ray's, Airy's p
 * fringes were s's: correlations +0.98, the polarization at the peak 0.040, 0.022
 * and 0.014 below Mie's, p's first supernumerary 0.34 and 0.22 deg from Mie's at 0.25 and
 * 0.5 mm. */
static void airy_polarized_against_mie(const DropletTable *a, const DropletTable *m, double r_um, const char *sizes,
                                       int sup)
{
    PolarizedBow ba = polarized_bow(a, r_um, 2), bm = polarized_bow(m, r_um, 2);
    printf("# Airy vs Mie in polarized light, %g mm %s, 550 nm: first supernumerary s %.2f / %.2f deg, "
           "p %.2f / %.2f deg; polarization at the primary %.3f / %.3f\n", r_um / 1000, sizes, 180 - ba.sup_s,
           180 - bm.sup_s, 180 - ba.sup_p, 180 - bm.sup_p, ba.dop, bm.dop);
    int sup_ok = !sup || fabs(ba.sup_p - bm.sup_p) <= 0.1;
    tap_ok(ba.corr < -0.5 && bm.corr < -0.5 && fabs(ba.dop - bm.dop) < 0.01 && sup_ok,
           "Airy's p fringes turn over as Mie's at %g mm (%s): s and p correlation %.1f-%.1f deg from the antisolar "
           "point %+.2f (Mie %+.2f), polarization at the primary's peak %.3f (Mie %.3f), p's first "
           "supernumerary %.2f deg (Mie %.2f%s)", r_um / 1000, sizes, 180 - ba.corr_hi, 180 - ba.corr_lo, ba.corr,
           bm.corr, ba.dop, bm.dop, 180 - ba.sup_p, 180 - bm.sup_p, sup ? "" : ", not compared");
}

/* Supernumeraries in polarized light (Konnen & de Boer, Appl. Opt. 18, 1961, 1979). The two
 * rays of order 1 that interfere at an angle meet the back of the drop on either side of
 * the rainbow ray (impact parameter 0.860 at 550 nm); once the inner one's is below
 * Brewster's, n / sqrt(1 + n^2) = 0.800 (0.77 deg inside Descartes' bow, Airy's z = 1.6 for
 * 0.25 mm drops), its p amplitude has the other sign: the p fringes are shifted by half a
 * fringe, p's maxima on s's minima. At 0.25 mm the shift sets in between the primary
 * (z = 1.02) and s's first minimum (z = 2.34), which p's broad bow covers, so p's first
 * supernumerary maximum is s's second minimum (z = 4.09): farther from the bow than s's
 * first supernumerary (z = 3.25), by about half a fringe. */
static void test_polarized_supernumeraries(void)
{
    DropletTable m, a, g;
    SizesSpec s = narrow_gamma(250);
    DropletParams gp = { 550, 8, 400000, 1 };
    if (make_table(&m, WAVE_MIE, 550, &s, 3.0) || make_table(&a, WAVE_AIRY, 550, &s, 3.0) ||
        droplet_trace(&g, &wave_layout, &gp))
        return;
    PolarizedBow b = polarized_bow(&m, 250, 2);
    printf("# polarized supernumeraries, Mie r = 0.25 mm (narrow gamma), 550 nm, from the antisolar point: "
           "s bow %.2f deg, first supernumerary s %.2f deg, p %.2f deg (p - s = %+.2f deg), s's second minimum %.2f deg\n",
           180 - b.bow, 180 - b.sup_s, 180 - b.sup_p, b.sup_s - b.sup_p, 180 - b.min2_s);
    tap_ok(b.sup_p - b.sup_s >= wave_layout.voxel_deg && fabs(b.sup_p - b.min2_s) <= 0.1,
           "Mie, 0.25 mm: the first supernumerary maximum in p (%.2f deg from the antisolar point) lies %.2f deg "
           "farther from the bow than in s (%.2f deg), in s's second minimum (%.2f deg): the p fringes are shifted "
           "by half a fringe", 180 - b.sup_p, b.sup_p - b.sup_s, 180 - b.sup_s, 180 - b.min2_s);
    tap_ok(b.corr < -0.5, "Mie, 0.25 mm: s and p supernumeraries %.1f-%.1f deg from the antisolar point are in "
           "antiphase (correlation %.2f)", 180 - b.corr_hi, 180 - b.corr_lo, b.corr);
    /* Polarization at the bow: geometric optics at the k = 1 column's peak. */
    int gb = droplet_peak_bin(&g, &wave_layout, DROPLET_COL_K(1));
    double dg = (droplet_phase(&g, &wave_layout, -1, gb, 0) - droplet_phase(&g, &wave_layout, -1, gb, 1)) /
                (droplet_phase(&g, &wave_layout, -1, gb, 0) + droplet_phase(&g, &wave_layout, -1, gb, 1));
    AiryBow w = airy_bow(g.n, 1);
    double fresnel = (w.t[0] - w.t[1]) / (w.t[0] + w.t[1]);
    tap_ok(dg > 0.85 && fabs(b.dop - dg) < 0.03,
           "Mie, 0.25 mm: polarization at the primary's peak (%.2f deg) %.3f, geometric optics at its peak %.3f "
           "(Fresnel at the Descartes ray %.3f), within 0.03", 180 - b.bow, b.dop, dg, fresnel);
    airy_polarized_against_mie(&a, &m, 250, "narrow gamma", 1);
    droplet_free(&m);
    droplet_free(&a);
    droplet_free(&g);
}

/* The same for single drops of 0.5 and 1 mm, the sizes the scenes' tables give to Airy's
 * theory. At 1 mm p's fringes turn over at z = 3.9 (airy.h), between s's first supernumerary
 * (3.25) and second minimum (4.09): p's first supernumerary is flat, and not compared. */
static void test_airy_polarized_supernumeraries(void)
{
    const double radii[] = { 500, 1000 };
    for (int k = 0; k < 2; k++) {
        SizesSpec s = single(radii[k]);
        DropletTable m, a;
        if (make_table(&m, WAVE_MIE, 550, &s, 3.0) || make_table(&a, WAVE_AIRY, 550, &s, 3.0))
            return;
        airy_polarized_against_mie(&a, &m, radii[k], "single drop", k == 0);
        droplet_free(&m);
        droplet_free(&a);
    }
}

/* A point of light at 135 deg seen under a 0.53 deg sun: a semicircle profile of variance
 * rho^2 / 4 (plus the voxel's own width^2 / 12), no wider than the disc, centred where the
 * point was, its energy kept. */
static void test_solar_disc(void)
{
    DropletTable t;
    memset(&t, 0, sizeof t);
    t.ncols = 1;
    t.max_k = -1;
    t.nbins = wave_layout.nbins;
    t.energy = calloc(2 * (size_t)t.nbins, sizeof *t.energy);
    int src = 0;
    while (buckets_theta_hi_deg(&wave_layout, src) <= 135.0)
        src++;
    t.energy[2 * src] = t.energy[2 * src + 1] = 1.0;
    double err = sun_disc_blur(&t, &wave_layout, 0.53);
    double m = 0, v = 0, e = 0, reach = 0;
    for (int bin = 0; bin < t.nbins; bin++) {
        double w = droplet_energy(&t, 0, bin, 2), d = bin_mid(bin) - bin_mid(src);
        e += w;
        m += w * d;
        v += w * d * d;
        if (w > 0)
            reach = fmax(reach, fabs(d));
    }
    double rho = 0.265, want = rho * rho / 4 + 0.02 * 0.02 / 12;
    tap_ok(fabs(e - 1) < 1e-12 && fabs(m) < 1e-9 && fabs(v / want - 1) < 0.03 && reach <= rho + 0.02 &&
           err < 1e-12,
           "solar disc 0.53 deg: a point at 135 deg spreads into a semicircle, variance %.3e deg^2 (%.3e), "
           "reach %.3f deg, centre moved %.1e deg, energy kept to %.0e",
           v, want, reach, m, err);
    droplet_free(&t);
    /* The diffraction peak of a 0.3 mm drop, all in the first 0.5 deg bin: the disc spreads
     * it without changing the energy anywhere else (a convolution of p would add 3 %). */
    SizesSpec s = single(300);
    DropletTable a, b;
    if (make_table(&a, WAVE_AIRY, 550, &s, 3.0) || make_table(&b, WAVE_AIRY, 550, &s, 3.0))
        return;
    double e2 = sun_disc_blur(&b, &wave_layout, 0.53);
    double far_a = window_energy(&a, 5, 175, 2, NULL), far_b = window_energy(&b, 5, 175, 2, NULL);
    tap_ok(e2 < 1e-12 && fabs(far_b / far_a - 1) < 1e-4,
           "solar disc over a forward diffraction peak: energy kept to %.0e, energy at 5-175 deg changed by %.1e",
           e2, fabs(far_b / far_a - 1));
    droplet_free(&a);
    droplet_free(&b);
}

static void test_sizes(void)
{
    SizesSpec g = { SIZES_GAMMA, 20, 0.1, 0, 0, 0, 64 };
    SizesNodes n;
    sizes_nodes(&g, &n);
    double m2 = 0, m3 = 0, v = 0;
    for (int k = 0; k < n.count; k++) {
        double r = n.radius_um[k];
        m2 += n.number[k] * r * r;
        m3 += n.number[k] * r * r * r;
    }
    double reff = m3 / m2;
    for (int k = 0; k < n.count; k++)
        v += n.number[k] * n.radius_um[k] * n.radius_um[k] * pow(n.radius_um[k] - reff, 2);
    v /= m2 * reff * reff;
    tap_ok(fabs(reff / 20 - 1) < 0.005 && fabs(v / 0.1 - 1) < 0.02,
           "gamma sizes: the quadrature's effective radius %.3f um (20) and variance %.4f (0.1)", reff, v);
    sizes_free(&n);
    SizesSpec l = { SIZES_LOGNORMAL, 50, 0.3, 0, 0, 0, 64 };
    sizes_nodes(&l, &n);
    double ml = 0;
    for (int k = 0; k < n.count; k++)
        ml += n.number[k] * log(n.radius_um[k]);
    tap_ok(fabs(exp(ml) / 50 - 1) < 0.005, "log-normal sizes: geometric mean radius %.3f um (50)", exp(ml));
    sizes_free(&n);
    /* Marshall-Palmer: mean radius of an exponential truncated to [a, b], rate 2Λ per µm */
    SizesSpec mp = { SIZES_MARSHALL_PALMER, 0, 0, 5, 50, 2000, 256 };
    sizes_nodes(&mp, &n);
    double mean = 0, lam = 2 * 4.1 * pow(5, -0.21) * 1e-3, a = 50, b = 2000;
    for (int k = 0; k < n.count; k++)
        mean += n.number[k] * n.radius_um[k];
    double exact = (1 / lam) + (a * exp(-lam * a) - b * exp(-lam * b)) / (exp(-lam * a) - exp(-lam * b));
    tap_ok(fabs(mean / exact - 1) < 0.002, "Marshall-Palmer sizes at 5 mm/h, 50-2000 um: mean radius %.2f um "
           "(truncated exponential: %.2f)", mean, exact);
    sizes_free(&n);
    SizesSpec badg = { SIZES_GAMMA, 20, 0.5, 0, 0, 0, 32 };
    tap_ok(sizes_nodes(&badg, &n) != NULL, "a gamma distribution with variance 0.5 (>= 1/3) is refused");
}

int main(void)
{
    if (buckets_init_range(&wave_layout, 0.02, 25, IRIS_WAVE_FINE_LO_DEG, IRIS_WAVE_FINE_HI_DEG)) {
        puts("not ok 1 - wave layout");
        return 1;
    }
    test_airy_function();
    test_airy_derivative();
    test_airy_geometric_mean();
    test_gauss_legendre();
    test_bohren_huffman_phase();
    test_backscatter_large_x();
    test_energy();
    test_quadrature_convergence();
    test_geometric_limit();
    test_polarization();
    test_rayleigh_table();
    test_supernumeraries();
    test_fogbow();
    test_airy_against_mie();
    test_polarized_supernumeraries();
    test_airy_polarized_supernumeraries();
    test_solar_disc();
    test_sizes();
    buckets_free(&wave_layout);
    return tap_done();
}
