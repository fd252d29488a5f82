/* sunlight.c — the direct sun's spectrum (see sunlight.h). */
#define _POSIX_C_SOURCE 200809L
#include "sunlight.h"
#include "fail.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "maths.h"

#define DEG (PI / 180.0)
#define LOSCHMIDT_CM3 2.6867811e19 /* molecules per cm³ at 0 °C and 1 atm: 1 atm-cm of a gas */
#define OZONE_HEIGHT_KM 22.0       /* Bird & Riordan's ozone layer */
#define EARTH_RADIUS_KM 6370.0
/* The US Standard Atmosphere 1976's troposphere (as sunlight_pressure_ratio) and what the
 * O2 pair column takes of it. */
#define SEA_LEVEL_K 288.15
#define LAPSE_K_PER_KM 6.5
#define TROPOPAUSE_KM 11.0
#define STD_EXPONENT 5.255877     /* g M / (R Γ): P ∝ T^5.255877 */
#define SEA_LEVEL_CM3 2.546916e19 /* n = P0 / (k_B T0), 101325 Pa and 288.15 K */
#define O2_FRACTION 0.2095        /* O2's share of dry air by volume */

void sunlight_defaults(SunAtmosphere *a)
{
    a->angstrom = 1.14;
    a->turbidity = 0.084 * pow(0.5, a->angstrom);
    a->ozone_cm = 0.3438;
    a->water_cm = 1.4164;
    a->altitude_km = 0.0;
}

static int range(double v, double hi, const char *name, const char *what, char *err, size_t errlen)
{
    if (v >= 0 && v <= hi)
        return 0;
    return fail_with(-1, err, errlen, "%s %g is not %s: give 0..%g", name, v, what, hi);
}

int sunlight_check(const SunAtmosphere *a, char *err, size_t errlen)
{
    return range(a->turbidity, SUNLIGHT_MAX_TURBIDITY, "turbidity", "Angstrom's beta, the aerosol's optical depth at 1 um", err, errlen) ||
           range(a->angstrom, SUNLIGHT_MAX_ANGSTROM, "angstrom", "Angstrom's exponent alpha", err, errlen) ||
           range(a->ozone_cm, SUNLIGHT_MAX_OZONE_CM, "ozone", "an ozone column in atm-cm (0.34 = 340 DU)", err, errlen) ||
           range(a->water_cm, SUNLIGHT_MAX_WATER_CM, "water-vapour", "a precipitable water column in cm", err, errlen) ||
           range(a->altitude_km, SUNLIGHT_MAX_ALTITUDE_KM, "altitude", "a height above sea level in km", err, errlen)
               ? -1
               : 0;
}

/* ---- reading data/ ---------------------------------------------------------------- */

typedef struct {
    double *v; /* [rows][cols] */
    int rows, cols;
} Csv;

/* A CSV of numbers: skip lines before the header (the first line whose first field is not
 * a number and that names `first`), then numeric rows of at least `cols` fields. */
static int csv_numbers(const char *path, const char *first, int cols, Csv *c, char *err, size_t errlen)
{
    memset(c, 0, sizeof *c);
    FILE *f = fopen(path, "r");
    if (!f)
        return fail_with(-1, err, errlen, "cannot read '%s': %s", path, strerror(errno));
    char *line = NULL;
    size_t cap = 0;
    int lineno = 0, header = 0, rc = 0, alloc = 0;
    while (!rc && getline(&line, &cap, f) >= 0) {
        lineno++;
        if (!header) {
            header = strncmp(line, first, strlen(first)) == 0;
            continue;
        }
        if (strspn(line, " \t\r\n") == strlen(line))
            continue;
        if (c->rows == alloc) {
            alloc = alloc ? 2 * alloc : 1024;
            double *v = realloc(c->v, sizeof(double) * (size_t)alloc * (size_t)cols);
            if (!v) {
                rc = fail_at_line(err, errlen, path, lineno, "out of memory");
                break;
            }
            c->v = v;
        }
        char *p = line, *end;
        for (int k = 0; k < cols; k++, p = end + 1) {
            double x = strtod(p, &end);
            if (end == p || !isfinite(x) || (*end != ',' && k < cols - 1)) {
                rc = fail_at_line(err, errlen, path, lineno, "a field is missing or not a number");
                break;
            }
            c->v[(size_t)c->rows * (size_t)cols + (size_t)k] = x;
        }
        c->rows++;
    }
    free(line);
    fclose(f);
    if (!rc && (!header || c->rows < 2))
        rc = fail_with(-1, err, errlen, "'%s' has no header line starting '%s' or fewer than two rows", path, first);
    if (rc) {
        free(c->v);
        memset(c, 0, sizeof *c);
    }
    c->cols = cols;
    return rc;
}

static int increasing(const Csv *c, const char *path, char *err, size_t errlen)
{
    for (int r = 1; r < c->rows; r++)
        if (!(c->v[(size_t)r * (size_t)c->cols] > c->v[(size_t)(r - 1) * (size_t)c->cols]))
            return fail_with(-1, err, errlen, "'%s': its wavelengths do not increase (row %d)", path, r + 1);
    return 0;
}

/* G-173's extraterrestrial column at every whole nanometre of the grid. */
static int load_etr(SunData *d, const char *path, char *err, size_t errlen)
{
    Csv c;
    if (csv_numbers(path, "wavelength", 4, &c, err, errlen) || increasing(&c, path, err, errlen)) {
        free(c.v);
        return -1;
    }
    int got = 0;
    for (int r = 0; r < c.rows; r++) {
        double w = c.v[4 * r], e = c.v[4 * r + 1];
        if (w == floor(w) && w >= SUNLIGHT_LO_NM && w <= SUNLIGHT_HI_NM) {
            d->etr[(int)w - SUNLIGHT_LO_NM] = e;
            got++;
        }
    }
    free(c.v);
    if (got != SUNLIGHT_N)
        return fail_with(-1, err, errlen, "'%s' lacks some whole-nanometre rows in %d..%d nm", path, SUNLIGHT_LO_NM,
                         SUNLIGHT_HI_NM);
    return 0;
}

/* SPECTRL2's water and mixed-gas coefficients: each node's value over its interval,
 * halfway to its neighbours. */
static int load_spectrl2(SunData *d, const char *path, char *err, size_t errlen)
{
    Csv c;
    if (csv_numbers(path, "wavelength_nm", 5, &c, err, errlen) || increasing(&c, path, err, errlen)) {
        free(c.v);
        return -1;
    }
    for (int l = SUNLIGHT_LO_NM; l <= SUNLIGHT_HI_NM; l++) {
        int j = 0;
        while (j + 1 < c.rows && l >= 0.5 * (c.v[5 * j] + c.v[5 * (j + 1)]))
            j++;
        d->water[l - SUNLIGHT_LO_NM] = c.v[5 * j + 2];
        d->mixed[l - SUNLIGHT_LO_NM] = c.v[5 * j + 4];
    }
    int ok = c.v[0] <= SUNLIGHT_LO_NM && c.v[5 * (c.rows - 1)] >= SUNLIGHT_HI_NM;
    free(c.v);
    return ok ? 0 : fail_with(-1, err, errlen, "'%s' does not cover %d..%d nm", path, SUNLIGHT_LO_NM, SUNLIGHT_HI_NM);
}

/* Bogumil et al.'s cross-section, averaged over [l − 0.5, l + 0.5) nm, per atm-cm. */
static int load_ozone(SunData *d, const char *path, char *err, size_t errlen)
{
    Csv c;
    if (csv_numbers(path, "wavelength_nm", 2, &c, err, errlen) || increasing(&c, path, err, errlen)) {
        free(c.v);
        return -1;
    }
    int r = 0, rc = 0;
    for (int l = SUNLIGHT_LO_NM; !rc && l <= SUNLIGHT_HI_NM; l++) {
        double s = 0;
        int n = 0;
        while (r < c.rows && c.v[2 * r] < l - 0.5)
            r++;
        for (int q = r; q < c.rows && c.v[2 * q] < l + 0.5; q++, n++)
            s += c.v[2 * q + 1];
        if (n == 0)
            rc = fail_with(-1, err, errlen, "'%s' has no sample within 0.5 nm of %d nm", path, l);
        else
            d->ozone[l - SUNLIGHT_LO_NM] = fmax(0.0, s / n) * LOSCHMIDT_CM3;
    }
    free(c.v);
    return rc;
}

/* O2–O2's cross-section averaged over [l − 0.5, l + 0.5) nm for every nanometre that lies
 * wholly within the file's range (0 where it gives no sample: Thalman & Volkamer leave out
 * 389–428 and 496–509 nm, between the bands); `per_cm`: the first column is a (vacuum)
 * wavenumber in cm⁻¹, HITRAN's, else a wavelength in nm. Negative values (the noise about
 * zero between the bands) average out; a negative mean is taken as 0. */
static int load_o4_file(SunData *d, const char *path, int per_cm, char *err, size_t errlen)
{
    Csv c;
    if (csv_numbers(path, per_cm ? "wavenumber_cm1" : "wavelength_nm", 2, &c, err, errlen) ||
        increasing(&c, path, err, errlen)) {
        free(c.v);
        return -1;
    }
    double sum[SUNLIGHT_N] = { 0 }, first = c.v[0], last = c.v[2 * (c.rows - 1)];
    double lo_nm = per_cm ? 1e7 / last : first, hi_nm = per_cm ? 1e7 / first : last;
    int n[SUNLIGHT_N] = { 0 };
    for (int r = 0; r < c.rows; r++) {
        int l = (int)floor((per_cm ? 1e7 / c.v[2 * r] : c.v[2 * r]) + 0.5) - SUNLIGHT_LO_NM;
        if (l >= 0 && l < SUNLIGHT_N)
            sum[l] += c.v[2 * r + 1], n[l]++;
    }
    free(c.v);
    for (int l = SUNLIGHT_LO_NM; l <= SUNLIGHT_HI_NM; l++) {
        int i = l - SUNLIGHT_LO_NM;
        if (l - 0.5 >= lo_nm && l + 0.5 <= hi_nm)
            d->o4[i] = n[i] ? fmax(0.0, sum[i] / n[i]) : 0.0;
    }
    return 0;
}

/* Thalman & Volkamer's 293 K measurement (335.7–600.8 nm) and their 630 nm band at 287 K
 * (600.1–654 nm, as HITRAN has it). */
static int load_o4_293k(SunData *d, const char *path, char *err, size_t errlen)
{
    return load_o4_file(d, path, 0, err, errlen);
}

static int load_o4_630nm(SunData *d, const char *path, char *err, size_t errlen)
{
    return load_o4_file(d, path, 1, err, errlen);
}

int sunlight_load(SunData *d, const char *data_dir, char *err, size_t errlen)
{
    memset(d, 0, sizeof *d);
    static const char *const names[5] = { "astm_g173.csv", "spectrl2_coefficients.csv", "o3_bogumil2003_243k.csv",
                                          "o4_thalman2013_293k.csv", "o4_thalman2013_287k_630nm.csv" };
    int (*const load[5])(SunData *, const char *, char *, size_t) = { load_etr, load_spectrl2, load_ozone,
                                                                      load_o4_293k, load_o4_630nm };
    for (int i = 0; i < 5; i++) {
        char path[4096];
        if ((size_t)snprintf(path, sizeof path, "%s/%s", data_dir, names[i]) >= sizeof path)
            return fail_with(-1, err, errlen, "the data folder's path is too long");
        if (load[i](d, path, err, errlen))
            return -1;
    }
    return 0;
}

/* ---- the model ---------------------------------------------------------------------- */

double sunlight_air_mass(double elevation_deg)
{
    return 1.0 / (sin(elevation_deg * DEG) + 0.50572 * pow(elevation_deg + 6.07995, -1.6364));
}

/* The ozone layer's air mass (Bird & Riordan eq. 2-10). */
static double sunlight_ozone_mass(double elevation_deg)
{
    double h = OZONE_HEIGHT_KM / EARTH_RADIUS_KM, s = sin(elevation_deg * DEG);
    return (1.0 + h) / sqrt(s * s + 2.0 * h);
}

double sunlight_pressure_ratio(double altitude_km)
{
    return pow(1.0 - 0.0065 * altitude_km * 1000.0 / 288.15, 5.255877);
}

/* ∫ n_O2² dz over the US Standard Atmosphere 1976 above altitude_km, in closed form (the
 * formula in sunlight.h): the troposphere's polytrope, then the isothermal layer above. */
double sunlight_o2_pair_column(double altitude_km)
{
    double th = SEA_LEVEL_K - LAPSE_K_PER_KM * altitude_km, tt = SEA_LEVEL_K - LAPSE_K_PER_KM * TROPOPAUSE_KM;
    double k = STD_EXPONENT - 1, e = 2 * k + 1; /* n ∝ T^k, so n² dz = −n² dT / Γ ∝ T^(e−1) */
    double nh = O2_FRACTION * SEA_LEVEL_CM3 * pow(th / SEA_LEVEL_K, k), nt = nh * pow(tt / th, k);
    double troposphere_km = th / (LAPSE_K_PER_KM * e) * (1.0 - pow(tt / th, e));
    double scale_km = tt / (LAPSE_K_PER_KM * STD_EXPONENT); /* R T / (M g) above the tropopause */
    return (nh * nh * troposphere_km + nt * nt * 0.5 * scale_km) * 1e5;
}

/* The transmittance along the sun's path at grid wavelength lambda_nm (an integer in the
 * grid), for a sun elevation_deg high; 0 below the horizon. */
static double sunlight_transmittance(const SunData *d, const SunAtmosphere *a, double elevation_deg, int lambda_nm)
{
    if (!(elevation_deg >= 0) || lambda_nm < SUNLIGHT_LO_NM || lambda_nm > SUNLIGHT_HI_NM)
        return 0.0;
    int i = lambda_nm - SUNLIGHT_LO_NM;
    double um = lambda_nm / 1000.0, l2 = um * um;
    double m = sunlight_air_mass(elevation_deg), mp = m * sunlight_pressure_ratio(a->altitude_km);
    double tau_r = mp / (l2 * l2 * (115.6406 - 1.3366 / l2));
    double tau_a = a->turbidity * pow(um, -a->angstrom) * m;
    double tau_o = d->ozone[i] * a->ozone_cm * sunlight_ozone_mass(elevation_deg);
    double aw = d->water[i] * a->water_cm * m, au = d->mixed[i] * mp;
    double tau_w = 0.2385 * aw / pow(1.0 + 20.07 * aw, 0.45);
    double tau_u = 1.41 * au / pow(1.0 + 118.3 * au, 0.45);
    double tau_o4 = d->o4[i] * sunlight_o2_pair_column(a->altitude_km) * m;
    return exp(-(tau_r + tau_a + tau_o + tau_w + tau_u + tau_o4));
}

double sunlight_direct(const SunData *d, const SunAtmosphere *a, double elevation_deg, int lambda_nm)
{
    if (lambda_nm < SUNLIGHT_LO_NM || lambda_nm > SUNLIGHT_HI_NM)
        return 0.0;
    return d->etr[lambda_nm - SUNLIGHT_LO_NM] * sunlight_transmittance(d, a, elevation_deg, lambda_nm);
}

/* The spectrum above the atmosphere (top) or through it, as a table over the grid. */
static int spectrum(const SunData *d, const SunAtmosphere *a, double elevation_deg, int top, CieTable *t)
{
    memset(t, 0, sizeof *t);
    if (!(t->v = malloc(sizeof(double) * SUNLIGHT_N)))
        return -1;
    t->n = SUNLIGHT_N;
    t->ncomp = 1;
    t->lambda0_nm = SUNLIGHT_LO_NM;
    for (int l = SUNLIGHT_LO_NM; l <= SUNLIGHT_HI_NM; l++)
        t->v[l - SUNLIGHT_LO_NM] = top ? d->etr[l - SUNLIGHT_LO_NM] : sunlight_direct(d, a, elevation_deg, l);
    return 0;
}

/* Σ over the bands of cie_band_xyz(cmf, t): the light's XYZ as the compositor sums it. */
static int bands_xyz(const CieTable *cmf, const CieTable *t, const BandSet *b, double xyz[3])
{
    double lo = b->lo_nm[0], hi = b->hi_nm[b->count - 1];
    if (lo < cmf->lambda0_nm || hi > cmf->lambda0_nm + cmf->n - 1 || lo < t->lambda0_nm ||
        hi > t->lambda0_nm + t->n - 1)
        return -1;
    xyz[0] = xyz[1] = xyz[2] = 0;
    for (int k = 0; k < b->count; k++) {
        double w[3];
        cie_band_xyz(cmf, t, b->lo_nm[k], b->hi_nm[k], w);
        for (int c = 0; c < 3; c++)
            xyz[c] += w[c];
    }
    return 0;
}

int sunlight_xyz(const SunData *d, const SunAtmosphere *a, double elevation_deg, const CieTable *cmf,
                 const BandSet *bands, double xyz[3])
{
    CieTable top, sun;
    double t[3];
    if (spectrum(d, a, elevation_deg, 1, &top))
        return -1;
    if (spectrum(d, a, elevation_deg, 0, &sun)) {
        cie_free(&top);
        return -1;
    }
    int rc = bands_xyz(cmf, &top, bands, t) || bands_xyz(cmf, &sun, bands, xyz) ? -1 : 0;
    for (int c = 0; !rc && c < 3; c++)
        xyz[c] /= t[1];
    cie_free(&top);
    cie_free(&sun);
    return rc;
}

int sunlight_table(const SunData *d, const SunAtmosphere *a, double elevation_deg, const CieTable *cmf,
                   const BandSet *bands, CieTable *out, double *luminance)
{
    double xyz[3];
    if (luminance) {
        if (sunlight_xyz(d, a, elevation_deg, cmf, bands, xyz))
            return -1;
        *luminance = xyz[1];
    }
    return spectrum(d, a, fmax(elevation_deg, 0.0), 0, out);
}

/* ---- the table set's record ------------------------------------------------------------ */

#define ATMOSPHERE_HEADER "turbidity,angstrom,ozone_cm,water_cm,altitude_km"

void sunlight_write(FILE *f, const SunAtmosphere *a)
{
    fprintf(f, ATMOSPHERE_HEADER "\n%.17g,%.17g,%.17g,%.17g,%.17g\n", a->turbidity, a->angstrom, a->ozone_cm,
            a->water_cm, a->altitude_km);
}

int sunlight_read(const char *path, SunAtmosphere *a, char *err, size_t errlen)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return fail_with(-1, err, errlen, "cannot read '%s': %s (make the tables again)", path, strerror(errno));
    char line[1024], row[1024];
    int ok = fgets(line, sizeof line, f) && strcmp(line, ATMOSPHERE_HEADER "\n") == 0 && fgets(row, sizeof row, f);
    fclose(f);
    double v[5];
    char *p = row, *end = row;
    for (int k = 0; ok && k < 5; k++, p = end + 1) {
        errno = 0;
        v[k] = strtod(p, &end);
        ok = end != p && !errno && isfinite(v[k]) && *end == (k < 4 ? ',' : '\n');
    }
    if (!ok)
        return fail_with(-1, err, errlen, "'%s' is not tablegen's atmosphere (a '" ATMOSPHERE_HEADER
                         "' header and one row of numbers): make the tables again", path);
    *a = (SunAtmosphere){ .turbidity = v[0], .angstrom = v[1], .ozone_cm = v[2], .water_cm = v[3], .altitude_km = v[4] };
    return sunlight_check(a, err, errlen);
}
