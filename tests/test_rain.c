/* test_rain.c — the compositor's fast path on synthetic inputs: the phase function's
 * pixel means (phase.c), compose.csv and the sun's spectrum (compose.c), and the grey
 * pass decoded into band light (rain.c). Needs $TABLES (bands.csv, compose.csv) for the
 * sun's spectrum against the real bases. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../compositor/compose.h"
#include "../compositor/composite.h"
#include "../compositor/phase.h"
#include "../compositor/rain.h"
#include "../common/cie.h"
#include "tap.h"

#ifndef IRIS_DATA_DIR
#define IRIS_DATA_DIR "data"
#endif

/* Two bands, 18 bins of 10 deg in alpha with a p that differs per bin and band. */
static double synthetic_p(int k, int bin) { return 0.01 * (1 + bin) * (k ? 2.0 : 1.0) + (bin == 4 ? 0.5 : 0.0); }

static char *synthetic_csv(void)
{
    char *t = malloc(1 << 16);
    size_t n = (size_t)sprintf(t, "lambda_nm,n,cos_lo,cos_hi,phase,theta_lo_deg,theta_hi_deg\n");
    for (int k = 0; k < 2; k++)
        for (int bin = 0; bin < 18; bin++) /* increasing cos: theta from 180 down */
            n += (size_t)sprintf(t + n, "%d,1.33,0,0,%.10g,%d,%d\n", k ? 600 : 500, synthetic_p(k, bin),
                                 170 - 10 * bin, 180 - 10 * bin);
    return t;
}

/* p at alpha, continued evenly about 0 and 180 deg. */
static double p_at(int k, double a)
{
    if (a < 0)
        a = -a;
    if (a > 180)
        a = 360 - a;
    int bin = (int)(a / 10);
    return synthetic_p(k, bin > 17 ? 17 : bin);
}

/* Brute force: the mean of p over alpha + U(wa) + U(wb). */
static double brute(int k, double alpha, double wa, double wb)
{
    const int n = 2000;
    double s = 0;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < (wb > 0 ? 200 : 1); j++)
            s += p_at(k, alpha + wa * ((i + 0.5) / n - 0.5) + (wb > 0 ? wb * ((j + 0.5) / 200 - 0.5) : 0));
    return s / (n * (wb > 0 ? 200 : 1));
}

static void test_phase(const BandSet *b2)
{
    PhaseSet ps;
    char err[256], *csv = synthetic_csv();
    int rc = phase_parse(csv, b2, &ps, err, sizeof err);
    free(csv);
    if (!tap_ok(rc == 0, "phase: a synthetic droplet.csv parses (%s)", rc ? err : "18 bins, 2 bands"))
        return;
    double out[2], worst = 0;
    const double cases[][3] = { { 45, 0, 0 },   { 45, 3, 0 },  { 41, 6, 2.5 }, { 2, 8, 1 },
                                { 178, 7, 3 },  { 90, 0.3, 0.2 }, { 39.9, 0.4, 0.0001 } };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        phase_mean(&ps, cases[c][0], cases[c][1], cases[c][2], out);
        for (int k = 0; k < 2; k++) {
            double want = cases[c][1] == 0 ? p_at(k, cases[c][0]) : brute(k, cases[c][0], cases[c][1], cases[c][2]);
            worst = fmax(worst, fabs(out[k] - want) / want);
        }
    }
    tap_ok(worst < 1e-3, "phase: pixel means over points, boxes and trapezoids, across 0 and 180 deg, match brute force (worst %.1e)", worst);
    phase_mean(&ps, 45, 0.5, 0, out);
    tap_ok(fabs(out[0] - synthetic_p(0, 4)) < 1e-12, "phase: a box inside one bin is that bin's p (%.6g)", out[0]);
    phase_free(&ps);
    char bad[] = "lambda_nm,phase,theta_lo_deg,theta_hi_deg\n500,0.1,170,180\n500,0.1,150,160\n";
    tap_ok(phase_parse(bad, b2, &ps, err, sizeof err) != 0 && strstr(err, "line 3"),
           "phase: a gap between bins is refused, naming its line (%s)", err);
    char neg[] = "lambda_nm,phase,theta_lo_deg,theta_hi_deg\n500,-0.1,0,180\n600,0.1,0,180\n";
    tap_ok(phase_parse(neg, b2, &ps, err, sizeof err) != 0, "phase: a negative phase is refused (%s)", err);
    phase_parse((csv = synthetic_csv()), b2, &ps, err, sizeof err);
    free(csv);

    /* The grey pass: a row of 8 pixels whose alpha steps by 0.75 deg across the bin edge
     * at 40 deg, S = 0.5 on a scene of 0.3, and one pixel mixing two angles. */
    enum { W = 8 };
    double gain = 1024, ref = 46, scale[2] = { 3.14159, 3.14159 };
    double rain_gain[2] = { 1, 1 }, *basis[UPSAMPLE_BASES] = { 0 };
    Compose cp = { 2, rain_gain, scale, { 0 }, gain, ref, 0.05, 1 };
    (void)basis;
    float gp[W * 3], bp[W * 3];
    for (int x = 0; x < W; x++) {
        double a = 37.5 + 0.75 * x, u = (a - ref) / 180, s = 0.5, u2 = u * u;
        if (x == 6) /* half the samples at a - 5, half at a + 5: same mean, variance 25 */
            u2 = 0.5 * (pow((a - 5 - ref) / 180, 2) + pow((a + 5 - ref) / 180, 2));
        for (int c = 0; c < 3; c++)
            bp[3 * x + c] = 0.3f;
        gp[3 * x] = (float)(0.3 + gain * s);
        gp[3 * x + 1] = (float)(0.3 + gain * s * u);
        gp[3 * x + 2] = (float)(0.3 + gain * s * u2);
    }
    Image grey = { W, 1, 3, gp }, base = { W, 1, 3, bp };
    double xyz_w[2][3] = { { 1, 0, 0 }, { 0, 1, 0 } }, sun[2] = { 1, 1 }, xyz[W * 3] = { 0 };
    float bands_out[W * 2] = { 0 };
    RainCanvas cv = { W, 1, 1, 2, (const double (*)[3])xyz_w, sun, xyz, bands_out };
    RainStats st;
    RainGrey dec;
    tap_ok(rain_decode_grey(&grey, &base, &cp, &dec) == 0 && dec.w == W && dec.h == 1,
           "rain: the grey pass decodes to one sample per sub-pixel");
    rain_add_grey(&cv, &dec, &cp, &ps, 0, &st);
    rain_grey_free(&dec);
    worst = 0;
    for (int x = 1; x < W - 1; x++) {
        if (x == 6)
            continue;
        double a = 37.5 + 0.75 * x;
        for (int k = 0; k < 2; k++)
            worst = fmax(worst, fabs(bands_out[2 * x + k] - scale[k] * 0.5 * brute(k, a, 0.75, 0)) /
                                    (scale[k] * 0.5 * brute(k, a, 0.75, 0)));
    }
    tap_ok(worst < 2e-3, "rain: grey pass minus base gives S p over each pixel's footprint (worst %.1e)", worst);
    tap_ok(st.rain_pixels == W && st.mixed_pixels == 1,
           "rain: the pixel seeing two angles 10 deg apart is counted as mixed (%zu of %zu, spread %.1f deg)",
           st.mixed_pixels, st.rain_pixels, st.max_spread_deg);
    tap_ok(fabs(xyz[3 * 2 + 1] - bands_out[2 * 2 + 1]) < 1e-6 && xyz[3 * 2 + 2] == 0,
           "rain: band light reaches XYZ through each band's weights");
    phase_free(&ps);
}

static void test_sun(void)
{
    const char *t = getenv("TABLES");
    char path[1024], err[1024];
    BandSet b;
    Compose cp;
    CieTable cmf, d65;
    snprintf(path, sizeof path, "%s/bands.csv", t ? t : "build/tables");
    if (!tap_ok(bandset_load(path, &b, err, sizeof err) == 0, "compose: read %s", path))
        return;
    snprintf(path, sizeof path, "%s/compose.csv", t ? t : "build/tables");
    if (!tap_ok(compose_load(path, &b, &cp, err, sizeof err) == 0, "compose: read %s", path)) {
        bands_free(&b);
        return;
    }
    cie_load(&cmf, IRIS_DATA_DIR "/cie1931_2deg_1nm.csv", 3, err, sizeof err);
    cie_load(&d65, IRIS_DATA_DIR "/cie_d65_1nm.csv", 1, err, sizeof err);
    double (*w)[3] = malloc(sizeof *w * (size_t)b.count), white[3] = { 0, 0, 0 }, m[3][3], inv[3][3];
    cie_band_weights(&cmf, &d65, &b, w);
    for (int k = 0; k < b.count; k++)
        for (int c = 0; c < 3; c++)
            white[c] += w[k][c];
    cie_srgb_matrix(white, m);
    const double suns[][3] = { { 1, 1, 1 }, { 1, 0.8, 0.55 }, { 0.6, 0.8, 1.2 }, { 3, 3, 3 } };
    double worst = 0;
    for (int s = 0; s < 4; s++) {
        double xyz[3] = { 0, 0, 0 }, rgb[3];
        for (int k = 0; k < b.count; k++)
            for (int c = 0; c < 3; c++)
                xyz[c] += w[k][c] * compose_sun(&cp, k, suns[s]);
        composite_srgb(m, xyz, rgb);
        for (int c = 0; c < 3; c++)
            worst = fmax(worst, fabs(rgb[c] - suns[s][c]) / suns[s][c]);
    }
    tap_ok(worst < 0.01, "compose: a sun's spectrum (white, warm, bluish, 3x white) composites back to its RGB colour (worst %.1e)", worst);
    tap_ok(composite_invert(m, inv) == 0, "composite: the sRGB matrix inverts");
    double id = 0;
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) {
            double s = 0;
            for (int i = 0; i < 3; i++)
                s += m[r][i] * inv[i][c];
            id = fmax(id, fabs(s - (r == c)));
        }
    tap_ok(id < 1e-12, "composite: M times its inverse is the identity (worst %.1e)", id);
    compose_free(&cp);
    char hdr[] = "index,lambda_nm,rain_gain\n0,400,1\n";
    tap_ok(compose_parse(hdr, &b, &cp, err, sizeof err) != 0 && strstr(err, "header"),
           "compose: a compose.csv without the bases is refused (%s)", err);
    free(w);
    cie_free(&cmf);
    cie_free(&d65);
    bands_free(&b);
}

/* The filmic tone curve: value and slope continuous at the knee, rising, below 1, and
 * the channels' ratios kept. */
static void test_tone(void)
{
    const double k = COMPOSITE_KNEE, h = 1e-6;
    double jump = fabs(composite_shoulder(k + h) - composite_shoulder(k - h));
    double slope = (composite_shoulder(k + h) - composite_shoulder(k)) / h;
    int rising = 1;
    double prev = 0, top = 0;
    for (double x = 0.01; x < 1e4; x *= 1.01) {
        double f = composite_shoulder(x);
        rising &= f > prev;
        prev = f;
        top = fmax(top, f);
    }
    tap_ok(jump < 1e-5 && fabs(slope - 1) < 1e-4, "tone: the shoulder joins the line at the knee (jump %.1e, slope %.6f)", jump, slope);
    tap_ok(rising && top < 1, "tone: the shoulder rises everywhere and stays below 1 (largest %.6f up to 1e4)", top);
    double rgb[3] = { 4.0, 1.0, 0.25 }, clip[3] = { 4.0, 1.0, 0.25 };
    composite_tone(COMPOSITE_FILMIC, rgb);
    composite_tone(COMPOSITE_CLIP, clip);
    tap_ok(rgb[0] < 1 && fabs(rgb[1] / rgb[0] - 0.25) < 1e-12 && fabs(rgb[2] / rgb[0] - 0.0625) < 1e-12 && clip[0] == 4.0,
           "tone: filmic scales a bright red below 1 keeping its ratios (%.4f %.4f %.4f); clip leaves it", rgb[0], rgb[1], rgb[2]);
}

int main(void)
{
    double lam[2] = { 500, 600 }, lo[2] = { 450, 550 }, hi[2] = { 550, 650 };
    BandSet b2 = { 2, 100, lam, lo, hi };
    test_phase(&b2);
    test_sun();
    test_tone();
    return tap_done();
}
