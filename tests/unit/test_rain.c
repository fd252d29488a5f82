/* test_rain.c — the compositor's fast path on synthetic inputs: the phase function's
 * pixel means (phase.c), compose.csv and the sun's spectrum (compose.c), the grey
 * pass decoded into band light (rain.c), and where the bows fall (bowview.c) for a
 * pinhole camera and a fisheye worked out here. Needs $TABLES (bands.csv, compose.csv)
 * for the sun's spectrum against the real bases. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../compositor/bowview.h"
#include "../../compositor/compose.h"
#include "../../compositor/composite.h"
#include "../../compositor/phase.h"
#include "../../compositor/phiset.h"
#include "../../compositor/rain.h"
#include "../../common/cie.h"
#include "../../common/maths.h"
#include "../lib/tap.h"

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
    Compose cp = { 2, rain_gain, scale, { 0 }, gain, ref, 0.05, 1, ref };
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
    RainCanvas cv = { W, 1, 1, 2, (const double (*)[3])xyz_w, sun, xyz, bands_out, NULL, NULL };
    RainStats st;
    RainGrey dec;
    tap_ok(rain_decode_grey(&grey, &base, &cp, &dec) == 0 && dec.w == W && dec.h == 1,
           "rain: the grey pass decodes to one sample per sub-pixel");
    RainPhase ph = { &ps, NULL, NULL, NULL };
    rain_add_grey(&cv, &dec, &cp, &ph, 0, &st);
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
        colour_xyz_to_srgb(m, xyz, rgb);
        for (int c = 0; c < 3; c++)
            worst = fmax(worst, fabs(rgb[c] - suns[s][c]) / suns[s][c]);
    }
    tap_ok(worst < 0.01, "compose: a sun's spectrum (white, warm, bluish, 3x white) composites back to its RGB colour (worst %.1e)", worst);
    tap_ok(colour_invert(m, inv) == 0, "composite: the sRGB matrix inverts");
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

/* A camera looking along +z (x right, y up in the image), the antisolar direction A at
 * (ax, ay) in the image's tangent plane: each pixel's α and ψ round A, ψ from the right
 * of A (U = the image's right made perpendicular to A) counter-clockwise, as iris.inc's
 * probe gives it. fisheye = 1: an equidistant fisheye (radius ∝ angle) of 180 deg. */
typedef struct {
    int w, h, fisheye;
    double f;   /* focal length, pixels (pinhole), or pixels per radian (fisheye) */
    double a[3], u[3], v[3];
} TestCam;

static void tc_norm(double *d)
{
    double l = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (int i = 0; i < 3; i++)
        d[i] /= l;
}

static void tc_ray(const TestCam *c, double px, double py, double d[3])
{
    double x = px - 0.5 * c->w, y = 0.5 * c->h - py;
    if (!c->fisheye) {
        d[0] = x, d[1] = y, d[2] = c->f;
    } else {
        double r = sqrt(x * x + y * y), t = r / c->f;
        d[0] = r > 0 ? sin(t) * x / r : 0, d[1] = r > 0 ? sin(t) * y / r : 0, d[2] = cos(t);
    }
    tc_norm(d);
}

static void tc_angles(const TestCam *c, const double d[3], double *alpha, double *psi)
{
    double ca = d[0] * c->a[0] + d[1] * c->a[1] + d[2] * c->a[2];
    *alpha = acos(fmax(-1, fmin(1, ca))) * 180 / PI;
    double p = atan2(d[0] * c->v[0] + d[1] * c->v[1] + d[2] * c->v[2], d[0] * c->u[0] + d[1] * c->u[1] + d[2] * c->u[2]);
    *psi = fmod(p * 180 / PI + 360, 360);
}

static TestCam tc_make(int w, int h, int fisheye, double f, double ax, double ay)
{
    TestCam c = { w, h, fisheye, f, { 0 }, { 0 }, { 0 } };
    tc_ray(&c, ax, ay, c.a);
    double right[3] = { 1, 0, 0 }, k = c.a[0]; /* U: right minus its part along A */
    for (int i = 0; i < 3; i++)
        c.u[i] = right[i] - k * c.a[i];
    tc_norm(c.u);
    c.v[0] = c.a[1] * c.u[2] - c.a[2] * c.u[1]; /* V = A x U: up, for a left-handed view */
    c.v[1] = c.a[2] * c.u[0] - c.a[0] * c.u[2];
    c.v[2] = c.a[0] * c.u[1] - c.a[1] * c.u[0];
    if (c.v[1] < 0)
        for (int i = 0; i < 3; i++)
            c.v[i] = -c.v[i];
    return c;
}

/* The camera's view rendered as the grey pass (SS 1, rain everywhere) and the probe (a
 * quarter of the size) would give it; rain only where keep says. */
static void tc_passes(const TestCam *c, RainGrey *g, BowAzimuth *az, int (*keep)(double alpha))
{
    g->w = c->w, g->h = c->h;
    g->at = calloc((size_t)c->w * c->h, sizeof *g->at);
    g->dir = NULL;
    az->w = (c->w + 3) / 4, az->h = (c->h + 3) / 4;
    az->psi_deg = malloc(sizeof(float) * (size_t)az->w * az->h);
    az->unknown = NULL;
    double d[3], a, p;
    for (int y = 0; y < c->h; y++)
        for (int x = 0; x < c->w; x++) {
            tc_ray(c, x + 0.5, y + 0.5, d);
            tc_angles(c, d, &a, &p);
            if (keep(a) && (!c->fisheye || hypot(x + 0.5 - 0.5 * c->w, y + 0.5 - 0.5 * c->h) < 0.5 * c->w))
                g->at[(size_t)y * c->w + x] = (RainSample){ 1.0f, (float)a, 0, 0, NAN };
        }
    for (int y = 0; y < az->h; y++)
        for (int x = 0; x < az->w; x++) {
            double px = (x + 0.5) * c->w / az->w, py = (y + 0.5) * c->h / az->h;
            tc_ray(c, px, py, d);
            tc_angles(c, d, &a, &p);
            int in = keep(a) && (!c->fisheye || hypot(px - 0.5 * c->w, py - 0.5 * c->h) < 0.5 * c->w);
            az->psi_deg[(size_t)y * az->w + x] = in ? (float)p : NAN;
        }
}

static int keep_all(double alpha) { (void)alpha; return 1; }
static int keep_shell(double alpha) { return alpha > 36 && alpha < 58; }

/* The share of 5 deg bins of the circle at alpha_deg that fall inside the image, by
 * stepping round it in the camera's own geometry. */
static double tc_circle_in_view(const TestCam *c, double alpha_deg)
{
    int hit = 0;
    for (int b = 0; b < 72; b++) {
        int seen = 0;
        for (double psi = 5.0 * b + 0.05; psi < 5.0 * (b + 1) && !seen; psi += 0.1) {
            double t = alpha_deg * PI / 180, q = psi * PI / 180, d[3];
            for (int i = 0; i < 3; i++)
                d[i] = cos(t) * c->a[i] + sin(t) * (cos(q) * c->u[i] + sin(q) * c->v[i]);
            if (d[2] <= 0)
                continue;
            double x = 0.5 * c->w + c->f * d[0] / d[2], y = 0.5 * c->h - c->f * d[1] / d[2];
            seen = x >= 0 && y >= 0 && x < c->w && y < c->h;
        }
        hit += seen;
    }
    return hit / 72.0;
}

static void test_bowview(void)
{
    RainGrey g;
    BowAzimuth az;
    BowView v;
    /* A pinhole, 96x72, 60 deg across; the antisolar point below the image. */
    double f = 48 / tan(30 * PI / 180);
    TestCam c = tc_make(96, 72, 0, f, 40.3, 101.7);
    tc_passes(&c, &g, &az, keep_all);
    int rc = bowview_measure(&g, &az, 1, 42.0, 51.0, &v);
    tap_ok(rc == 0 && v.fitted && fabs(v.x_px - 40.3) < 0.3 && fabs(v.y_px - 101.7) < 0.3 && !v.behind,
           "bowview: a pinhole's antisolar point found at (%.2f, %.2f), truly (40.3, 101.7), below the view "
           "(fit error %.3f px)", v.x_px, v.y_px, v.fit_rms_px);
    double p = tc_circle_in_view(&c, 42.0), s = tc_circle_in_view(&c, 51.0);
    tap_ok(fabs(v.primary.in_view - p) <= 1.5 / 72 && fabs(v.secondary.in_view - s) <= 1.5 / 72,
           "bowview: the primary's share in view %.3f (camera %.3f), the secondary's %.3f (%.3f)",
           v.primary.in_view, p, v.secondary.in_view, s);
    tap_ok(v.primary.narcs == 1 && v.primary.arc_from[0] < 90 && v.primary.arc_to[0] > 90,
           "bowview: the primary's arc in view holds its top (azimuth %d-%d)", v.primary.arc_from[0],
           v.primary.arc_to[0]);
    /* A few specks of rain light (4 of 6912 sub-pixels, as a scene's noise leaves): no bow
     * to report on, but how many there are. */
    for (size_t i = 0; i < (size_t)g.w * g.h; i++)
        if (i % 2000 != 7)
            g.at[i].s = 0;
    rc = bowview_measure(&g, &az, 1, 42.0, 51.0, &v);
    tap_ok(rc == -1 && v.seen == 4, "bowview: a few specks of rain light are no rain in view (rc %d, %d sub-pixels)", rc,
           v.seen);
    rain_grey_free(&g);
    free(az.psi_deg);
    /* Behind the camera: the sun in front. */
    c = tc_make(96, 72, 0, f, 48, 36);
    for (int i = 0; i < 3; i++)
        c.a[i] = -c.a[i], c.u[i] = -c.u[i];
    tc_passes(&c, &g, &az, keep_all);
    rc = bowview_measure(&g, &az, 1, 42.0, 51.0, &v);
    tap_ok(rc == 0 && v.fitted && v.behind && v.primary.in_view == 0,
           "bowview: the antisolar point behind the camera said so (fitted %d, behind %d), no bow in view (%.3f)",
           v.fitted, v.behind, v.primary.in_view);
    rain_grey_free(&g);
    free(az.psi_deg);
    /* A 180 deg fisheye looking at the antisolar point, rain only round the bows: no point
     * made up, both bows whole, the rain nearest the point at 36 deg. */
    c = tc_make(96, 96, 1, 48 / (PI / 2), 48, 48);
    tc_passes(&c, &g, &az, keep_shell);
    rc = bowview_measure(&g, &az, 1, 42.0, 51.0, &v);
    tap_ok(rc == 0 && !v.fitted && v.primary.in_view == 1 && v.secondary.in_view == 1 && v.nearest_deg > 36 &&
               v.nearest_deg < 38,
           "bowview: a fisheye not fitted (%.1f px off), both bows whole (%.3f, %.3f), nearest rain %.2f deg",
           v.fit_rms_px, v.primary.in_view, v.secondary.in_view, v.nearest_deg);
    rain_grey_free(&g);
    free(az.psi_deg);
    /* A mirror across the right three quarters: the probe sees no rain there (iris.inc's
     * probe sees the rain directly only), the grey pass the rain it reflects. The point
     * is located from the rest (within 1 px: the fit from a quarter of the view), and the
     * report says how much is seen in mirrors. */
    c = tc_make(96, 72, 0, f, 40.3, 101.7);
    tc_passes(&c, &g, &az, keep_all);
    for (int y = 0; y < az.h; y++)
        for (int x = az.w / 4; x < az.w; x++)
            az.psi_deg[(size_t)y * az.w + x] = NAN;
    rc = bowview_measure(&g, &az, 1, 42.0, 51.0, &v);
    char line[1024] = "";
    FILE *t = tmpfile();
    if (t) {
        bowview_print(&v, 96, 72, t);
        rewind(t);
        if (!fgets(line, sizeof line, t))
            line[0] = 0;
        fclose(t);
    }
    tap_ok(rc == 0 && v.fitted && fabs(v.x_px - 40.3) < 1 && fabs(v.y_px - 101.7) < 1 &&
               v.mirrored > 0.7 * v.seen && v.rain + v.mirrored + v.mixed == v.seen &&
               strstr(line, "of the rain seen directly (2") && strstr(line, "the rest seen in mirrors or water"),
           "bowview: rain mostly in a mirror: located from the rest at (%.2f, %.2f), %d of %d sub-pixels in the "
           "mirror: %s", v.x_px, v.y_px, v.mirrored, v.seen, line);
    /* The whole view a mirror: no rain seen directly, said so, no kind of camera named. */
    for (size_t i = 0; i < (size_t)az.w * az.h; i++)
        az.psi_deg[i] = NAN;
    rc = bowview_measure(&g, &az, 1, 42.0, 51.0, &v);
    line[0] = 0;
    if ((t = tmpfile())) {
        bowview_print(&v, 96, 72, t);
        rewind(t);
        if (!fgets(line, sizeof line, t))
            line[0] = 0;
        fclose(t);
    }
    tap_ok(rc == 0 && v.rain == 0 && !v.fitted && strstr(line, "no rain is seen directly") && !strstr(line, "camera"),
           "bowview: all the rain in a mirror: %s", line);
    rain_grey_free(&g);
    free(az.psi_deg);
    /* No rain at all. */
    c = tc_make(16, 12, 0, 16, 8, 6);
    tc_passes(&c, &g, &az, keep_all);
    for (int i = 0; i < 16 * 12; i++)
        g.at[i].s = 0;
    tap_ok(bowview_measure(&g, &az, 1, 42.0, 51.0, &v) == -1 && v.rain == 0, "bowview: no rain, no report");
    rain_grey_free(&g);
    free(az.psi_deg);
    /* Angles no ray can have (the scene's media unsettling the grey pass: media1.pov gave
     * 215-252 deg): left out, counted apart, and past half of the rain a warning. A
     * quarter of the view first (the point still located from the rest), then all. */
    c = tc_make(96, 72, 0, f, 40.3, 101.7);
    tc_passes(&c, &g, &az, keep_all);
    for (int y = 0; y < 72; y++)
        for (int x = 72; x < 96; x++)
            g.at[(size_t)y * 96 + x].alpha = 215.0f + (float)x;
    rc = bowview_measure(&g, &az, 1, 42.0, 51.0, &v);
    tap_ok(rc == 0 && v.fitted && fabs(v.x_px - 40.3) < 1 && fabs(v.y_px - 101.7) < 1 && v.unreadable == 72 * 24 &&
               v.rain + v.mirrored + v.mixed + v.unreadable == v.seen && v.farthest_deg <= 180,
           "bowview: impossible angles in a quarter of the view left out (%d sub-pixels), the point located from "
           "the rest at (%.2f, %.2f), the farthest angle kept %.1f deg", v.unreadable, v.x_px, v.y_px,
           v.farthest_deg);
    for (size_t i = 0; i < (size_t)96 * 72; i++)
        g.at[i].alpha = -40.0f;
    rc = bowview_measure(&g, &az, 1, 42.0, 51.0, &v);
    line[0] = 0;
    if ((t = tmpfile())) {
        bowview_warn(&v, t);
        rewind(t);
        if (!fgets(line, sizeof line, t))
            line[0] = 0;
        fclose(t);
    }
    tap_ok(rc == 0 && v.rain == 0 && v.unreadable == v.seen && strstr(line, "compositor: warning: 100 % of what the grey pass sees"),
           "bowview: every angle impossible: warned (%s)", line);
    rain_grey_free(&g);
    free(az.psi_deg);
}

/* rain_orientation on circles of α round a point below the image (a bow's centre): the bow's
 * direction is the circle's tangent, worked out here from the geometry. */
static void test_orientation(void)
{
    enum { W = 41, H = 31 };
    RainGrey g = { W, H, calloc(W * H, sizeof(RainSample)), NULL };
    double cx = 20, cy = 60, worst = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            g.at[y * W + x].s = (x < 30 || y < 10) ? 1.0f : 0.0f; /* a corner unlit */
            g.at[y * W + x].alpha = (float)(0.1 * hypot(x - cx, y - cy));
        }
    int unknown = 0;
    double worst_edge = 0; /* within the reach of the lit region's edge: a one-sided fit */
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            if (!(g.at[y * W + x].s > 0))
                continue;
            double c2, s2, t = atan2(-(y - cy), x - cx) + PI / 2; /* y up */
            if (rain_orientation(&g, x, y, &c2, &s2) != 0) {
                unknown++;
                continue;
            }
            double e = fmax(fabs(c2 - cos(2 * t)), fabs(s2 - sin(2 * t)));
            int inner = x >= 2 && y >= 2 && x < W - 2 && y < H - 2 && (x < 28 || y < 8);
            if (inner)
                worst = fmax(worst, e);
            else
                worst_edge = fmax(worst_edge, e);
        }
    tap_ok(unknown == 0 && worst < 2e-3 && worst_edge < 0.1, "rain: the bow's direction is the tangent of the "
           "circles of alpha (worst cos/sin 2t error %.5f inside, %.4f at the lit region's edges; %d unknown)",
           worst, worst_edge, unknown);
    /* worked out once for the band images: the same at every sub-pixel */
    double same = 0;
    int mism = rain_orient_all(&g);
    for (int y = 0; y < H && g.dir; y++)
        for (int x = 0; x < W; x++) {
            double a, b, c, d;
            float *dir = g.dir;
            g.dir = NULL;
            int r1 = rain_orientation(&g, x, y, &a, &b);
            g.dir = dir;
            int r2 = rain_orientation(&g, x, y, &c, &d);
            mism += (r1 != r2) && g.at[y * W + x].s > 0;
            if (r1 == 0 && r2 == 0)
                same = fmax(same, fmax(fabs(a - c), fabs(b - d)));
        }
    tap_ok(g.dir && mism == 0 && same < 1e-6, "rain: the directions worked out once are those of each sub-pixel (%.1e)", same);
    free(g.dir);
    g.dir = NULL;
    double c2 = 0, s2 = 0;
    rain_orientation(&g, 20, 0, &c2, &s2);
    tap_ok(fabs(c2 - 1) < 1e-6 && fabs(s2) < 1e-6, "rain: at the bow's top its direction is horizontal (%.6f, %.6f)",
           c2, s2);
    for (int i = 0; i < W * H; i++)
        g.at[i].s = 0;
    g.at[5 * W + 5].s = 1;
    tap_ok(rain_orientation(&g, 5, 5, &c2, &s2) == -1, "rain: a lone lit sub-pixel has no known direction");
    for (int i = 0; i < W * H; i++)
        g.at[i] = (RainSample){ 1.0f, 42.0f, 0, 0, NAN };
    tap_ok(rain_orientation(&g, 5, 5, &c2, &s2) == -1, "rain: where alpha is flat the direction is unknown");
    free(g.at);
}

/* Stokes images from the grey pass: α rising to the right (a bow's side: its direction is
 * vertical, t = 90 deg) and phase_s = 1.5 p, so I_s - I_p = 0.5 I, all in -S1. */
static void test_stokes(const BandSet *b2)
{
    char *t = malloc(1 << 16);
    size_t n = (size_t)sprintf(t, "lambda_nm,n,cos_lo,cos_hi,phase,theta_lo_deg,theta_hi_deg,phase_s\n");
    for (int k = 0; k < 2; k++)
        for (int bin = 0; bin < 18; bin++)
            n += (size_t)sprintf(t + n, "%d,1.33,0,0,%.10g,%d,%d,%.10g\n", k ? 600 : 500, synthetic_p(k, bin),
                                 170 - 10 * bin, 180 - 10 * bin, 1.5 * synthetic_p(k, bin));
    PhaseSet ps, ps_s;
    char err[256];
    int ok = phase_parse(t, b2, &ps, err, sizeof err) == 0 &&
             phase_parse_column(t, b2, "phase_s", &ps_s, err, sizeof err) == 0;
    tap_ok(ok, "rain: droplet.csv's phase_s column loads (%s)", ok ? "" : err);
    free(t);
    if (!ok)
        return;
    enum { W = 12, H = 5 };
    RainGrey g = { W, H, calloc(W * H, sizeof(RainSample)), NULL };
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            g.at[y * W + x] = (RainSample){ 2.0f, (float)(38.0 + 0.5 * x), 0.5f * 0.5f / 12, 0, NAN };
    double cs[2] = { 1, 1 }, gs[2] = { 1, 1 }, rg[2] = { 1, 1 }, *bases[UPSAMPLE_BASES] = { 0 };
    Compose cp = { 2, rg, gs, { 0 }, 1, 0, 0.05, 1, 0 };
    (void)cs;
    (void)bases;
    double xyz_w[2][3] = { { 0, 1, 0 }, { 0, 1, 0 } }, sun[2] = { 1, 1 }, xyz[W * H * 3] = { 0 },
           stokes[W * H * 6] = { 0 };
    RainCanvas cv = { W, H, 1, 2, (const double (*)[3])xyz_w, sun, xyz, NULL, stokes, NULL };
    RainStats st;
    RainPhase ph = { &ps, &ps_s, NULL, NULL };
    rain_add_grey(&cv, &g, &cp, &ph, RAIN_PIXEL, &st);
    double worst = 0;
    for (int i = 0; i < W * H; i++)
        worst = fmax(worst, fmax(fabs(stokes[6 * i + 1] + 0.5 * xyz[3 * i + 1]), fabs(stokes[6 * i + 4])) /
                                xyz[3 * i + 1]);
    tap_ok(worst < 1e-9 && st.unoriented_pixels == 0,
           "rain: a bow's side polarized along the bow gives S1 = -(I_s - I_p), S2 = 0 (worst %.2g of I)", worst);
    phase_free(&ps);
    phase_free(&ps_s);
    free(g.at);
}

/* droplet_phi.csv of the two bands' 18 bins in 4 slices of 45 deg: slice j's p is the
 * synthetic p times (1 + j). */
static char *synthetic_phi_csv(int bad)
{
    char *t = malloc(1 << 17);
    size_t n = (size_t)sprintf(t, "lambda_nm,phi_lo_deg,phi_hi_deg,theta_lo_deg,theta_hi_deg,phase,phase_s,phase_p\n");
    for (int k = 0; k < 2; k++)
        for (int j = 0; j < 4; j++)
            for (int bin = 0; bin < 18; bin++) {
                double p = synthetic_p(k, bin) * (1 + j);
                n += (size_t)sprintf(t + n, "%d,%d,%d,%d,%d,%.10g,%.10g,%.10g\n", k ? 600 : 500, 45 * j, 45 * j + 45,
                                     170 - 10 * bin - (bad && bin == 3), 180 - 10 * bin, p, p, p);
            }
    return t;
}

/* p(θ, φ) (phiset.c) and the grey pass's φ variant decoded (rain.c). */
static void test_phi(const BandSet *b2)
{
    PhaseSet ps;
    PhiSet phi;
    char err[256], *csv = synthetic_csv(), *pcsv = synthetic_phi_csv(0);
    int rc = phase_parse(csv, b2, &ps, err, sizeof err) || phiset_parse(pcsv, b2, &ps, "phase", &phi, err, sizeof err);
    free(csv);
    free(pcsv);
    if (!tap_ok(rc == 0 && phi.nphi == 4, "phi: a synthetic droplet_phi.csv parses (%s)", rc ? err : "4 slices"))
        return;
    /* slice centres at 22.5, 67.5, 112.5, 157.5 deg: linear between, flat outside */
    const double at[][2] = { { 0, 1 }, { 22.5, 1 }, { 45, 1.5 }, { 90, 2.5 }, { 150, 3.8333333333 }, { 180, 4 } };
    double out[2], tmp[2], worst = 0;
    for (int c = 0; c < 6; c++) {
        phiset_mean(&phi, at[c][0], 45, 0, 0, tmp, out);
        for (int k = 0; k < 2; k++)
            worst = fmax(worst, fabs(out[k] / (synthetic_p(k, 4) * at[c][1]) - 1));
    }
    tap_ok(worst < 1e-9, "phi: p at phi is linear between the slices' centres and flat beyond them (worst %.1e)", worst);
    phiset_free(&phi);
    char *bad = synthetic_phi_csv(1);
    rc = phiset_parse(bad, b2, &ps, "phase", &phi, err, sizeof err);
    free(bad);
    tap_ok(rc != 0 && strstr(err, "droplet_phi.csv") && strstr(err, "not droplet.csv's"),
           "phi: a droplet_phi.csv whose bins are not droplet.csv's is refused (%s)", err);
    phase_free(&ps);

    /* The φ pass: S, S q, S q² over a base of 0.2; one sub-pixel spreads φ by 40 deg. */
    enum { W = 4 };
    float gp[3 * W], bp[3 * W], pp[3 * W];
    double q[W] = { 0.0, 0.25, 0.9, 0.5 }, gain = 1024.0;
    for (int x = 0; x < W; x++) {
        double var = x == 3 ? (40.0 / 180) * (40.0 / 180) : 0.0;
        for (int c = 0; c < 3; c++)
            bp[3 * x + c] = 0.2f;
        gp[3 * x] = (float)(0.2 + gain * 0.01), gp[3 * x + 1] = (float)(0.2 + gain * 0.01 * 0.5), gp[3 * x + 2] = (float)(0.2 + gain * 0.01 * 0.25);
        pp[3 * x] = (float)(0.2 + gain * 0.01);
        pp[3 * x + 1] = (float)(0.2 + gain * 0.01 * q[x]);
        pp[3 * x + 2] = (float)(0.2 + gain * 0.01 * (q[x] * q[x] + var));
    }
    Image grey = { W, 1, 3, gp }, base = { W, 1, 3, bp }, ph = { W, 1, 3, pp };
    double rg[2] = { 1, 1 }, gs[2] = { 1, 1 };
    Compose cp = { 2, rg, gs, { 0 }, gain, 0, 0.05, 1, 0 };
    RainGrey g;
    rc = rain_decode_grey(&grey, &base, &cp, &g) || rain_decode_phi(&ph, &base, &cp, &g);
    double e = 0;
    for (int x = 0; x < 3; x++)
        e = fmax(e, fabs(g.at[x].phi - 180 * q[x]));
    tap_ok(rc == 0 && e < 0.2 && isnan(g.at[3].phi),
           "phi: the pass decodes to each sub-pixel's phi (within %.3f deg of 0, 45, 162), unknown where it spreads 40 deg", e);
    rain_grey_free(&g);
}

/* v as a half float stores it: 11 significant bits. */
static float half_rounded(double v)
{
    int e;
    double m = frexp(v, &e);
    return (float)ldexp(nearbyint(m * 2048.0) / 2048.0, e);
}

/* The grey pass's fine variant, as iris.inc encodes it in a working space other than
 * linear: the grey pass's angle from 0 deg (all >= 0), the fine pass's S u+, S u-, S u²
 * about the reference 46 deg, every value rounded as a half float stores it over a base of
 * 0.3. The fine pass places each pixel's angle to far better than the grey pass alone, on
 * both sides of the reference, and still tells the pixel that mixes two angles. */
static void test_fine(void)
{
    enum { W = 16 };
    double gain = 64, ref = 46, scale[2] = { 1, 1 }, rain_gain[2] = { 1, 1 };
    Compose cp = { 2, rain_gain, scale, { 0 }, gain, 0, 0.05, 1, ref };
    float gp[W * 3], fp[W * 3], bp[W * 3];
    double a[W];
    for (int x = 0; x < W; x++) {
        double s = 0.37 + 0.01 * x, u = 0, v = 0, v2 = 0;
        a[x] = 38.123 + 0.977 * x; /* 38.1 .. 52.8 deg, the reference between */
        double at[2] = { a[x], a[x] };
        if (x == 5) { at[0] = a[x] - 5; at[1] = a[x] + 5; } /* two angles 10 deg apart */
        double m0 = 0, m1 = 0, mp = 0, mn = 0, mq = 0;
        for (int j = 0; j < 2; j++) {
            u = at[j] / 180;
            v = (at[j] - ref) / 180;
            v2 = v * v;
            m0 += 0.5 * u;
            m1 += 0.5 * u * u;
            mp += 0.5 * fmax(v, 0);
            mn += 0.5 * fmax(-v, 0);
            mq += 0.5 * v2;
        }
        double g[3] = { s, s * m0, s * m1 }, f[3] = { s * mp, s * mn, s * mq };
        for (int c = 0; c < 3; c++) {
            bp[3 * x + c] = 0.3f;
            gp[3 * x + c] = half_rounded(0.3 + gain * g[c]);
            fp[3 * x + c] = half_rounded(0.3 + gain * f[c]);
        }
    }
    Image grey = { W, 1, 3, gp }, fine = { W, 1, 3, fp }, base = { W, 1, 3, bp };
    RainGrey coarse, dec;
    double worst_coarse = 0, worst = 0;
    int ok = rain_decode_grey(&grey, &base, &cp, &coarse) == 0 && rain_decode_grey(&grey, &base, &cp, &dec) == 0 &&
             rain_decode_fine(&fine, &base, &cp, &dec) == 0;
    for (int x = 0; ok && x < W; x++)
        if (x != 5) {
            worst_coarse = fmax(worst_coarse, fabs(coarse.at[x].alpha - a[x]));
            worst = fmax(worst, fabs(dec.at[x].alpha - a[x]));
        }
    tap_ok(ok && worst < 1e-2 && worst_coarse > 4 * worst,
           "fine: the fine pass places each pixel's angle within %.1e deg on both sides of the reference (the grey "
           "pass from 0 deg alone: %.1e)", worst, worst_coarse);
    tap_ok(ok && fabs(dec.at[5].alpha - a[5]) < 1e-2 && fabs(dec.at[5].var - 25) <= dec.at[5].var_noise &&
               dec.at[5].var_noise < 1,
           "fine: the pixel seeing two angles 10 deg apart keeps its mean and its variance of 25 deg^2 (%.3f, "
           "rounding %.3f)", ok ? dec.at[5].var : 0.0, ok ? dec.at[5].var_noise : 0.0);
    int within = 1;
    double spread = 0;
    for (int x = 0; ok && x < W; x++)
        if (x != 5) {
            within &= fabs(dec.at[x].var) <= dec.at[x].var_noise;
            spread = fmax(spread, fabs(dec.at[x].var));
        }
    tap_ok(ok && within, "fine: a pixel of one angle has no variance beyond its rounding (worst %.4f deg^2)", spread);
    rain_grey_free(&coarse);
    rain_grey_free(&dec);
}

int main(void)
{
    test_bowview();
    test_orientation();
    double lam[2] = { 500, 600 }, lo[2] = { 450, 550 }, hi[2] = { 550, 650 };
    BandSet b2 = { 2, 100, lam, lo, hi };
    test_phase(&b2);
    test_stokes(&b2);
    test_phi(&b2);
    test_fine();
    test_sun();
    test_tone();
    return tap_done();
}
