/* test_sunlight.c — the direct sun's spectrum (common/sunlight.c) against published values:
 * Kasten & Young's air mass table, the US Standard Atmosphere's pressure (and its O2 pair
 * column against the integral), ASTM G-173's
 * direct spectrum at air mass 1.5 in its own atmosphere, and the sunset's reddening; and
 * the table set's sunlight (tablegen's iris_bands.inc and atmosphere.csv in $TABLES) made
 * of the same numbers. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <unistd.h>
#include <stdlib.h>
#include <string.h>

#include "../../common/bands.h"
#include "../../common/cie.h"
#include "../../common/sunlight.h"
#include "../../common/colour.h"
#include "../lib/tap.h"

#ifndef IRIS_DATA_DIR
#define IRIS_DATA_DIR "data"
#endif

/* Kasten & Young 1989, Table II: relative optical air mass at solar altitude (deg). */
static const double ky_table[][2] = { { 0, 38.0868 }, { 1, 26.2595 }, { 5, 10.3164 }, { 10, 5.5841 }, { 90, 1.0 } };

static void air_mass(void)
{
    double worst = 0;
    char list[256] = "";
    for (size_t i = 0; i < sizeof ky_table / sizeof *ky_table; i++) {
        double m = sunlight_air_mass(ky_table[i][0]), d = m / ky_table[i][1] - 1;
        worst = fmax(worst, fabs(d));
        snprintf(list + strlen(list), sizeof list - strlen(list), "%s%g deg %.4f (%.4f)", i ? ", " : "",
                 ky_table[i][0], m, ky_table[i][1]);
    }
    tap_ok(worst < 0.005, "air mass within 0.5 %% of Kasten & Young's table (worst %.2f %%): %s", 100 * worst, list);
    double prev = 0;
    int rising = 1;
    for (double e = 90; e >= 0; e -= 0.25) {
        double m = sunlight_air_mass(e);
        rising = rising && m > prev && isfinite(m);
        prev = m;
    }
    tap_ok(rising, "the air mass grows as the sun sinks, from 1 at the zenith to %.2f at the horizon", prev);
}

static void pressure(void)
{
    /* US Standard Atmosphere 1976: 898.76 hPa at 1 km, 540.48 hPa at 5 km. */
    double p1 = sunlight_pressure_ratio(1), p5 = sunlight_pressure_ratio(5);
    tap_ok(fabs(p1 * 1013.25 - 898.76) < 0.5 && fabs(p5 * 1013.25 - 540.48) < 0.5,
           "pressure at 1 km %.2f hPa (898.76), at 5 km %.2f hPa (540.48)", p1 * 1013.25, p5 * 1013.25);
}

/* The O2 pair column's closed form against ∫ n_O2² dz summed in 1 m steps to 80 km: n from
 * sunlight_pressure_ratio and T = 288.15 - 6.5 z K up to 11 km, isothermal (216.65 K,
 * scale height 6.34 km) above. */
static void pair_column(void)
{
    double worst = 0, sea = sunlight_o2_pair_column(0);
    for (double h = 0; h <= 9; h += 3) {
        double s = 0, p11 = sunlight_pressure_ratio(11), dz = 0.001;
        for (double z = h + 0.5 * dz; z < 80; z += dz) {
            double t = z < 11 ? 288.15 - 6.5 * z : 216.65;
            double p = z < 11 ? sunlight_pressure_ratio(z) : p11 * exp(-(z - 11) * 6.5 * 5.255877 / 216.65);
            double n = 0.2095 * 101325 / (1.380649e-23 * t) * 1e-6 * p; /* P0 p / (k_B T), per cm³ */
            s += n * n * dz * 1e5;
        }
        worst = fmax(worst, fabs(sunlight_o2_pair_column(h) / s - 1));
    }
    tap_ok(worst < 1e-4 && sea > 1.3e43 && sea < 1.34e43, "the O2 pair column: %.4g molecules^2 cm^-5 at sea level, "
           "within %.1e of the standard atmosphere's integral at 0-9 km", sea, worst);
}

/* ∫ f over [a, b] on the 1 nm rows (trapezoid). */
static double band_sum(const double *f, int a, int b)
{
    double s = 0;
    for (int l = a; l <= b; l++)
        s += (l == a || l == b ? 0.5 : 1.0) * f[l - SUNLIGHT_LO_NM];
    return s;
}

/* ASTM G-173's direct + circumsolar column on the grid. */
static int g173_direct(double *ref)
{
    FILE *f = fopen(IRIS_DATA_DIR "/astm_g173.csv", "r");
    char line[256];
    int got = 0;
    if (!f)
        return -1;
    while (fgets(line, sizeof line, f)) {
        double w, etr, glob, dir;
        if (sscanf(line, "%lf,%lf,%lf,%lf", &w, &etr, &glob, &dir) == 4 && w == floor(w) && w >= SUNLIGHT_LO_NM &&
            w <= SUNLIGHT_HI_NM) {
            ref[(int)w - SUNLIGHT_LO_NM] = dir;
            got++;
        }
    }
    fclose(f);
    return got == SUNLIGHT_N ? 0 : -1;
}

/* G-173's conditions: air mass 1.5 (its zenith angle 48.236 deg; by Kasten & Young's
 * formula 48.259 deg), its atmosphere (the defaults). */
static void astm_g173(const SunData *d)
{
    SunAtmosphere a;
    sunlight_defaults(&a);
    double lo = 30, hi = 60, ref[SUNLIGHT_N], mod[SUNLIGHT_N];
    for (int i = 0; i < 60; i++) {
        double mid = 0.5 * (lo + hi);
        *(sunlight_air_mass(mid) > 1.5 ? &lo : &hi) = mid;
    }
    double e = 0.5 * (lo + hi);
    tap_ok(fabs(90 - e - 48.236) < 0.05, "air mass 1.5 is the sun %.3f deg high (zenith %.3f deg; G-173's 48.236)", e,
           90 - e);
    if (!tap_ok(g173_direct(ref) == 0, "ASTM G-173's direct column read"))
        return;
    for (int l = SUNLIGHT_LO_NM; l <= SUNLIGHT_HI_NM; l++)
        mod[l - SUNLIGHT_LO_NM] = sunlight_direct(d, &a, e, l);
    char list[2048] = "";
    double worst = 0, oxygen = 0;
    int worst_at = 0;
    for (int b = 400; b < 700; b += 10) {
        double r = band_sum(mod, b, b + 10) / band_sum(ref, b, b + 10) - 1;
        /* 620-630 nm, checked on its own: it holds O2-O2's 630 nm band (Thalman &
         * Volkamer's, in the model) and the O2 gamma band and water lines at 622-632 nm,
         * which SPECTRL2's coefficients (none between 610 and 690 nm) leave out and the
         * model does not add: what is left of them is this band's +2.2 % */
        if (b == 620)
            oxygen = r;
        else if (fabs(r) > fabs(worst))
            worst = r, worst_at = b;
        snprintf(list + strlen(list), sizeof list - strlen(list), " %d:%+.1f", b, 100 * r);
    }
    printf("# direct normal against ASTM G-173 (model / G-173 - 1, %%, per 10 nm band from):%s\n", list);
    tap_ok(fabs(worst) < 0.03, "air mass 1.5: every other 10 nm band of 400-700 nm within 3 %% of ASTM G-173's "
           "direct spectrum (worst %+.2f %% at %d-%d nm)", 100 * worst, worst_at, worst_at + 10);
    tap_ok(fabs(oxygen) < 0.03, "air mass 1.5: 620-630 nm (O2-O2's 630 nm band; no O2 gamma band or water lines) "
           "within 3 %% of ASTM G-173's direct spectrum (%+.2f %%)", 100 * oxygen);
    double all = band_sum(mod, 400, 700) / band_sum(ref, 400, 700) - 1;
    tap_ok(fabs(all) < 0.01, "air mass 1.5: 400-700 nm as a whole within 1 %% (%+.2f %%)", 100 * all);
}

static void uv(const double xyz[3], double out[2])
{
    double s = xyz[0] + 15 * xyz[1] + 3 * xyz[2];
    out[0] = 4 * xyz[0] / s;
    out[1] = 9 * xyz[1] / s;
}

static void reddening(const SunData *d, const CieTable *cmf, const BandSet *bands)
{
    SunAtmosphere a;
    sunlight_defaults(&a);
    const double elev[] = { 60, 20, 5, 2, 1 };
    const double red[2] = { 0.6234, 0.5065 }; /* u'v' of the spectral locus at 700 nm */
    double prev_d = INFINITY, prev_u = 0, prev_y = INFINITY;
    int toward = 1, dimmer = 1;
    char list[512] = "";
    for (size_t i = 0; i < sizeof elev / sizeof *elev; i++) {
        double xyz[3], c[2];
        if (sunlight_xyz(d, &a, elev[i], cmf, bands, xyz)) {
            tap_ok(0, "the sun's colour at %g deg", elev[i]);
            return;
        }
        uv(xyz, c);
        double dist = hypot(c[0] - red[0], c[1] - red[1]);
        toward = toward && dist < prev_d && c[0] > prev_u;
        dimmer = dimmer && xyz[1] < prev_y;
        prev_d = dist, prev_u = c[0], prev_y = xyz[1];
        snprintf(list + strlen(list), sizeof list - strlen(list), "%s%g deg (%.4f, %.4f) Y %.4f", i ? ", " : "",
                 elev[i], c[0], c[1], xyz[1]);
    }
    tap_ok(toward, "u'v' moves towards red (u' up, nearer 700 nm's) at every step as the sun sets: %s", list);
    tap_ok(dimmer, "and the direct sun dims at every step");
    /* The light between the bands' edges, by energy: the part below 500 nm. */
    double lo = bands->lo_nm[0], hi = bands->hi_nm[bands->count - 1], blue = 0, all = 0;
    for (int l = (int)ceil(lo); l <= (int)floor(hi); l++) {
        double e = sunlight_direct(d, &a, 1.0, l);
        all += e;
        blue += l < 500 ? e : 0;
    }
    SunAtmosphere noon = a;
    double b60 = 0, a60 = 0;
    for (int l = (int)ceil(lo); l <= (int)floor(hi); l++) {
        double e = sunlight_direct(d, &noon, 60.0, l);
        a60 += e;
        b60 += l < 500 ? e : 0;
    }
    tap_ok(blue / all < 0.10 && b60 / a60 > 0.25, "the sun 1 deg high: below 500 nm %.2f %% of the light's energy "
           "over %g-%g nm (the sun 60 deg high: %.1f %%)", 100 * blue / all, lo, hi, 100 * b60 / a60);
    SunAtmosphere hill = a;
    hill.altitude_km = 3;
    double xs[3], xh[3];
    sunlight_xyz(d, &a, 5, cmf, bands, xs);
    sunlight_xyz(d, &hill, 5, cmf, bands, xh);
    tap_ok(xh[1] > xs[1] * 1.05, "3 km up the sun 5 deg high is brighter (Y %.4f against %.4f at sea level)", xh[1],
           xs[1]);
    SunAtmosphere hazy = a;
    hazy.turbidity *= 4;
    double xz[3];
    sunlight_xyz(d, &hazy, 5, cmf, bands, xz);
    tap_ok(xz[1] < xs[1] * 0.8, "four times the turbidity dims the sun 5 deg high (Y %.4f against %.4f)", xz[1], xs[1]);
    double below[3];
    sunlight_xyz(d, &a, -0.5, cmf, bands, below);
    tap_ok(below[0] == 0 && below[1] == 0 && below[2] == 0, "below the horizon there is no direct sun");
}

static void settings(void)
{
    SunAtmosphere a;
    char err[256];
    sunlight_defaults(&a);
    tap_ok(sunlight_check(&a, err, sizeof err) == 0, "the defaults (ASTM G-173's atmosphere) are accepted");
    a.turbidity = -0.1;
    tap_ok(sunlight_check(&a, err, sizeof err) == -1 && strstr(err, "turbidity -0.1") && strstr(err, "give 0..2"),
           "a negative turbidity is refused: %s", err);
    sunlight_defaults(&a);
    a.altitude_km = 20;
    tap_ok(sunlight_check(&a, err, sizeof err) == -1 && strstr(err, "altitude 20"), "20 km up is refused: %s", err);
    sunlight_defaults(&a);
    char path[] = "/tmp/test_sunlight_XXXXXX";
    int fd = mkstemp(path);
    FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
    if (f) {
        a.ozone_cm = 0.3;
        sunlight_write(f, &a);
        fclose(f);
    }
    SunAtmosphere b;
    int rc = sunlight_read(path, &b, err, sizeof err);
    tap_ok(rc == 0 && memcmp(&a, &b, sizeof a) == 0, "atmosphere.csv reads back as written");
    f = fopen(path, "w");
    if (f) {
        fputs("turbidity,angstrom,ozone_cm,water_cm,altitude_km\n0.1,1.3,nan,1,0\n", f);
        fclose(f);
    }
    rc = sunlight_read(path, &b, err, sizeof err);
    tap_ok(rc == -1 && strstr(err, "make the tables again"), "a damaged atmosphere.csv is refused: %s", err);
    remove(path);
}

/* tablegen's Iris__Sunlight_Rgb (iris_bands.inc) at a few elevations against this model. */
static void table_set(const SunData *d, const CieTable *cmf, const CieTable *d65)
{
    const char *dir = getenv("TABLES");
    char path[4096], err[256];
    if (!dir)
        dir = "build/tables";
    snprintf(path, sizeof path, "%s/atmosphere.csv", dir);
    SunAtmosphere a;
    if (!tap_ok(sunlight_read(path, &a, err, sizeof err) == 0, "the table set's atmosphere.csv: %s", err))
        return;
    snprintf(path, sizeof path, "%s/bands.csv", dir);
    FILE *f = fopen(path, "r");
    double lo = 0, hi = 0, step = 0, first = -1, last = 0;
    char line[4096];
    while (f && fgets(line, sizeof line, f)) {
        int k;
        double lam, l0, l1;
        if (sscanf(line, "%d,%lf,%lf,%lf", &k, &lam, &l0, &l1) == 4) {
            if (first < 0)
                first = lam, lo = l0;
            last = lam, hi = l1;
        }
    }
    if (f)
        fclose(f);
    step = hi - lo > 0 && last > first ? (hi - lo) - (last - first) : 0;
    BandSet bands;
    if (!tap_ok(step > 0 && !bands_init(&bands, first, last, step), "the table set's bands (%g-%g nm)", first, last))
        return;
    snprintf(path, sizeof path, "%s/iris_bands.inc", dir);
    f = fopen(path, "r");
    int per = 0, found = 0, n = 0;
    double worst = 0;
    double rgbs[1000][3];
    while (f && fgets(line, sizeof line, f)) {
        if (sscanf(line, "#declare Iris__Sunlight_Steps_Per_Deg = %d;", &per) == 1)
            continue;
        if (strstr(line, "#declare Iris__Sunlight_Rgb = array[")) {
            found = 1;
            continue;
        }
        if (found && n < 1000 && sscanf(line, " <%lf, %lf, %lf>", &rgbs[n][0], &rgbs[n][1], &rgbs[n][2]) == 3)
            n++;
    }
    if (f)
        fclose(f);
    if (!tap_ok(per > 0 && n == 90 * per + 1, "iris_bands.inc holds Iris__Sunlight_Rgb, %d rows at %d a degree", n,
                per)) {
        bands_free(&bands);
        return;
    }
    double white[3] = { 0, 0, 0 }, m[3][3];
    double (*w)[3] = malloc(sizeof *w * (size_t)bands.count);
    cie_band_weights(cmf, d65, &bands, w);
    for (int k = 0; k < bands.count; k++)
        for (int c = 0; c < 3; c++)
            white[c] += w[k][c];
    free(w);
    cie_srgb_matrix(white, m);
    const double at[] = { 0, 0.5, 1, 2, 5, 10, 30, 60, 90 };
    for (size_t i = 0; i < sizeof at / sizeof *at; i++) {
        double xyz[3], rgb[3];
        sunlight_xyz(d, &a, at[i], cmf, &bands, xyz);
        colour_xyz_to_srgb(m, xyz, rgb);
        const double *t = rgbs[(int)lround(at[i] * per)];
        for (int c = 0; c < 3; c++)
            worst = fmax(worst, fabs(t[c] - rgb[c]) / fmax(1e-6, fmax(rgb[0], fmax(rgb[1], rgb[2]))));
    }
    tap_ok(worst < 1e-6, "its rows are this model's sRGB over the table set's bands (worst %.1e of the brightest "
           "channel)", worst);
    /* Between the rows iris.inc interpolates linearly: how far that is from the model. */
    double interp = 0, interp_at = 0;
    for (int j = 0; j < 90 * per; j++) {
        double e = (j + 0.5) / per, xyz[3], rgb[3];
        sunlight_xyz(d, &a, e, cmf, &bands, xyz);
        colour_xyz_to_srgb(m, xyz, rgb);
        double y = 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
        double yi = 0.5 * (0.2126 * (rgbs[j][0] + rgbs[j + 1][0]) + 0.7152 * (rgbs[j][1] + rgbs[j + 1][1]) +
                           0.0722 * (rgbs[j][2] + rgbs[j + 1][2]));
        if (fabs(yi / y - 1) > interp)
            interp = fabs(yi / y - 1), interp_at = e;
    }
    tap_ok(interp < 0.005, "iris.inc's linear interpolation between rows is within 0.5 %% of the model's luminance "
           "(worst %.3f %% at %.2f deg)", 100 * interp, interp_at);
    bands_free(&bands);
}

int main(void)
{
    SunData *d = malloc(sizeof *d);
    CieTable cmf, d65;
    char err[512] = "";
    BandSet bands;
    air_mass();
    pressure();
    pair_column();
    if (!tap_ok(d && sunlight_load(d, IRIS_DATA_DIR, err, sizeof err) == 0, "data/'s sunlight tables load %s", err))
        return tap_done();
    if (!tap_ok(cie_load(&cmf, IRIS_DATA_DIR "/cie1931_2deg_1nm.csv", 3, err, sizeof err) == 0 &&
                    cie_load(&d65, IRIS_DATA_DIR "/cie_d65_1nm.csv", 1, err, sizeof err) == 0 &&
                    bands_init(&bands, 400, 700, 15) == NULL,
                "the CIE tables"))
        return tap_done();
    astm_g173(d);
    reddening(d, &cmf, &bands);
    settings();
    table_set(d, &cmf, &d65);
    bands_free(&bands);
    cie_free(&cmf);
    cie_free(&d65);
    free(d);
    return tap_done();
}
