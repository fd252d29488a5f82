/* options.c — getopt_long parsing and range checks for every tablegen option. */
#define _POSIX_C_SOURCE 200809L /* strtok_r */
#include "options.h"
#include "../common/defaults.h"
#include "../common/fail.h"
#include "../common/home.h"

#include <errno.h>
#include <stddef.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>



/* Defaults that hang on other options (the model, the distribution), written once here and
 * shown by --help and the doc table through IRIS_STR. */
#define TG_WAVE_BUCKET_DEG 0.02
#define TG_WAVE_COARSE 25
#define TG_GAMMA_WIDTH 0.1
#define TG_LOGNORMAL_WIDTH 0.3
#define TG_MP_RMIN_UM 50
#define TG_MP_RMAX_UM 2000

static void options_defaults(TablegenOptions *o)
{
    memset(o, 0, sizeof *o);
    o->lambda_min_nm = 400.0;
    o->lambda_max_nm = 700.0;
    o->step_nm = IRIS_STEP_NM;
    o->rays = 400000;
    o->seed = 1;
    o->out_dir = "build/tables";
    o->max_k = 8;
    o->bucket_deg = 0.05;
    o->coarse_factor = 10;
    static char cie[HOME_PATH_MAX + 64], d65[HOME_PATH_MAX + 64];
    o->cie_path = home_data_file("cie1931_2deg_1nm.csv", cie, sizeof cie);
    o->illuminant_path = home_data_file("cie_d65_1nm.csv", d65, sizeof d65);
    o->model = WAVE_GEOMETRIC;
    o->sizes.kind = SIZES_SINGLE;
    o->sizes.nodes = 32;
    o->mie_max_radius_um = 500.0;
    o->nodes_per_ripple = 3.0;
    o->nfine = 1;
    o->lambda_samples = 0;
    o->drop.shape = SPHEROID_SHAPE_SPHERE;
    o->drop.axis_ratio = 1.0;
    o->drop.axis_rule = SPHEROID_AXIS_FIXED;
    sunlight_defaults(&o->atmosphere);
}

#define fail(err, errlen, ...) fail_with(OPTIONS_BAD, err, errlen, __VA_ARGS__)

/* A finite number filling the whole argument. */
static int parse_real(const char *s, double *v)
{
    char *end;
    errno = 0;
    *v = strtod(s, &end);
    return end != s && *end == '\0' && errno == 0 && isfinite(*v);
}

/* A whole number in [lo, hi]; scientific notation (1e6) is accepted. */
static int parse_whole(const char *s, double lo, double hi, double *v)
{
    return parse_real(s, v) && *v >= lo && *v <= hi && floor(*v) == *v;
}

enum { O_LMIN = 256, O_LMAX, O_STEP, O_BAND, O_RAYS, O_SEED, O_OUT, O_ORDERS,
       O_BUCKET, O_COARSE, O_THREADS, O_CIE, O_ILLUM, O_NOISE, O_PATHS, O_ORDERPOL, O_QUIET, O_STATS, O_HELP, O_VERSION,
       O_MODEL, O_RADIUS, O_SIZES, O_WIDTH, O_RATE, O_RMIN, O_RMAX, O_RADII, O_MIEMAX, O_NPR, O_SUN,
       O_FINE, O_LSAMPLES, O_SHAPE, O_AXIS, O_ELEV, O_CANT, O_TURB, O_ANGSTROM, O_OZONE, O_WATER, O_ALT,
       O_SPECTRA, O_DOC };

/* ---- the option table: the parser's long options, --help and docs/tablegen.md's table ---- */

typedef enum { T_NONE, T_REAL, T_INT, T_U64, T_STR, T_ENUM } opt_kind;

#define AT(field) offsetof(TablegenOptions, field)
typedef struct {
    int code;
    const char *name, *arg;  /* "--rays N": "rays", "N"; arg NULL: a flag */
    opt_kind kind;           /* how its default is read from options_defaults' values */
    size_t at;               /* where (T_ENUM: an int indexing names) */
    const char *const *names;
    const char *note;        /* after the default read (or alone, T_NONE), or NULL */
    const char *help;        /* one paragraph; --help wraps it */
    const char *head;        /* a paragraph before this row, or NULL */
} tg_opt;

static const tg_opt tg_opts[] = {
    { O_LMIN, "lambda-min", "NM", T_REAL, AT(lambda_min_nm), NULL, NULL, "the first band's centre, nm", NULL },
    { O_LMAX, "lambda-max", "NM", T_REAL, AT(lambda_max_nm), NULL, NULL, "the last band's centre at most, nm", NULL },
    { O_STEP, "step", "NM", T_REAL, AT(step_nm), NULL, NULL, "the bands' spacing and width, nm: each band spans its centre +- step/2", NULL },
    { O_BAND, "band", "NM", T_NONE, 0, NULL, NULL, "one band only, centred at NM, width --step (the same bytes as that band in a full set)", NULL },
    { O_RAYS, "rays", "N", T_U64, AT(rays), NULL, NULL, "rays per band, 1..1e10, stratified in area over the drop's cross-section", NULL },
    { O_SEED, "seed", "S", T_U64, AT(seed), NULL, NULL, "the jitter's seed, an unsigned integer: the same options and seed give byte-identical files", NULL },
    { O_OUT, "out", "DIR", T_STR, AT(out_dir), NULL, NULL, "the output folder (made if missing; written whole or not at all)", NULL },
    { O_ORDERS, "orders", "K", T_INT, AT(max_k), NULL, NULL, "internal reflections tabulated one by one, 2..64; higher orders are traced too and summed in 'tail'", NULL },
    { O_BUCKET, "bucket-deg", "D", T_REAL, AT(bucket_deg), NULL, "; " IRIS_STR(TG_WAVE_BUCKET_DEG) " for wave models", "the bins' width across the bows (125-145 deg of scattering angle; 115-165 for wave models and shapes), deg", NULL },
    { O_COARSE, "coarse-factor", "C", T_INT, AT(coarse_factor), NULL, "; " IRIS_STR(TG_WAVE_COARSE) " for wave models", "bins elsewhere are C times wider, 1..100", NULL },
    { O_THREADS, "threads", "T", T_NONE, 0, NULL, "one per core", "worker threads, 1..256 (the bands are traced in parallel)", NULL },
    { O_CIE, "cie", "FILE", T_NONE, 0, NULL, "DATA/cie1931_2deg_1nm.csv", "the CIE 1931 table; the bands lie inside its wavelengths (DATA: Iris's data folder, which iris --library-path's first line holds)", NULL },
    { O_ILLUM, "illuminant", "FILE", T_NONE, 0, NULL, "DATA/cie_d65_1nm.csv", "the illuminant the RGB -> spectrum bases are fitted under", NULL },
    { O_NOISE, "noise", "M", T_NONE, 0, NULL, NULL, "write nothing; print the primary peak's noise over M seeds, 2..1000", NULL },
    { O_PATHS, "ray-paths", "N", T_NONE, 0, NULL, NULL, "write only ray_paths.csv (N rays per order through the middle band's drop) and ray_angles.csv, for figures 1 and 2", NULL },
    { O_ORDERPOL, "order-polarization", NULL, T_NONE, 0, NULL, NULL, "write only droplet_orders.csv (each order's phase in s and p, every band and bin) and descartes.csv (each order's Descartes ray and its Fresnel polarization), for figure 9", NULL },
    { O_MODEL, "model", "M", T_ENUM, AT(model), wave_model_names, NULL, "geometric (ray optics, any drop size), mie (Lorenz-Mie, exact for spheres) or airy (Airy's theory near the bows, ray optics elsewhere, Fraunhofer diffraction; within 0.05 deg of Mie for r >= 0.25 mm, 0.15 deg at 0.1 mm)", "Wave optics and drop sizes:" },
    { O_RADIUS, "radius", "UM", T_NONE, 0, NULL, NULL, "the drop radius, um (0.01..5000): the radius (single), effective radius (gamma) or median radius (lognormal); mie and airy need it", NULL },
    { O_SIZES, "sizes", "D", T_ENUM, AT(sizes.kind), sizes_names, NULL, "single, gamma, lognormal or marshall-palmer", NULL },
    { O_WIDTH, "width", "W", T_NONE, 0, NULL, IRIS_STR(TG_GAMMA_WIDTH) " (gamma), " IRIS_STR(TG_LOGNORMAL_WIDTH) " (lognormal)", "gamma: the effective variance; lognormal: the sigma of ln r", NULL },
    { O_RATE, "rain-rate", "R", T_NONE, 0, NULL, NULL, "marshall-palmer: the rain rate, mm/h (0.01..500)", NULL },
    { O_RMIN, "radius-min", "UM", T_NONE, 0, NULL, "the distribution's (marshall-palmer: " IRIS_STR(TG_MP_RMIN_UM) ")", "the smallest radius averaged over, um", NULL },
    { O_RMAX, "radius-max", "UM", T_NONE, 0, NULL, "the distribution's (marshall-palmer: " IRIS_STR(TG_MP_RMAX_UM) ")", "the largest radius averaged over, um", NULL },
    { O_RADII, "radii", "N", T_NONE, 0, NULL, "from the ripple (at most 400); " IRIS_STR(SPHEROID_DEFAULT_RADII) " with a shape", "radius quadrature points for distributions, 2..1000: by default enough that neighbouring radii differ by at most 1.5 in size parameter; with a shape each radius is traced with its own (at most 64)", NULL },
    { O_MIEMAX, "mie-max-radius", "UM", T_REAL, AT(mie_max_radius_um), NULL, NULL, "distributions, --model mie: larger drops by Airy's theory and diffraction", NULL },
    { O_NPR, "nodes-per-ripple", "Q", T_REAL, AT(nodes_per_ripple), NULL, NULL, "the wave optics' angular quadrature density, 1..32", NULL },
    { O_FINE, "fine", "LO:HI,...", T_NONE, 0, NULL, "none (Mie drops of 15 um or less: 0:F and 180-F:180, F = 80 deg / radius_um within 5..20 deg)", "more fine bins (--bucket-deg wide), deg of scattering angle (0 forward, 180 back), e.g. 0:8,172:180 for a corona and a glory; the grey pass then measures angles from the first range's middle", NULL },
    { O_LSAMPLES, "lambda-samples", "N", T_NONE, 0, NULL, "auto", "wave models: each band's table is the mean over N wavelengths spread evenly across the band, 1..256, or auto: where there are fine bins at 0 or 180 deg and the drops are 50 um or less, enough to follow Mie's ripple (40 per unit of size parameter across the band for one drop size, 8 for a distribution; at most 256), else 1", NULL },
    { O_SUN, "sun-deg", "D", T_REAL, AT(sun_deg), NULL, NULL, "the sun's apparent diameter, deg, 0..5: the tables seen under its disc (0: a point sun; the real sun's is 0.53)", NULL },
    { O_SHAPE, "shape", "S", T_ENUM, AT(drop.shape), spheroid_shape_names, NULL, "sphere, spheroid or beard-chuang: falling drops flattened by the air, their axis vertical, traced in 3-D in geometric optics (with --model airy and drop sizes, each size's bows get their interference from the drop's plane sections: docs/drops.md); their tables depend on where the light goes around the sun's direction: droplet_phi.csv holds p(theta, phi), droplet.csv its mean over phi. beard-chuang: each drop size's equilibrium outline (Beard & Chuang 1987; its cosine series, Chuang & Beard 1990 Table 1), up to 5.5 mm diameter; needs drop sizes", "Drops that are not spheres:" },
    { O_AXIS, "axis-ratio", "A", T_NONE, 0, NULL, NULL, "spheroid: the vertical over the horizontal semi-axis, 0.5..1; or A1:F1,A2:F2,... a mixture of populations (A = 1: spheres), F each one's share of the scattering cross-section, adding up to 1 (two populations make a twinned bow); or beard-chuang: each drop size's axis ratio from the fit 1.0048 + 5.7e-4 D - 2.628e-2 D^2 + 3.682e-3 D^3 - 1.677e-4 D^4 (D the equal-volume diameter, mm, 1..7; Brandes et al. 2002), 1 for small drops; needs drop sizes. With drop sizes each radius is traced with its own shape, weighted by number times shadow; a table of P populations is traced with min(P, 3) x --rays rays, shared out by weight", NULL },
    { O_ELEV, "sun-elevation-deg", "E", T_REAL, AT(drop.sun_elevation_deg), NULL, NULL, "the sun above the horizon, -89..89 deg: a spheroid's tables depend on it, a sphere's do not", NULL },
    { O_CANT, "cant-deg", "C", T_REAL, AT(drop.cant_deg), NULL, NULL, "spheroid: the drops wobble, each horizontal component of the axis's tilt Gaussian with this standard deviation, 0..60 deg", NULL },
    { O_TURB, "turbidity", "B", T_REAL, AT(atmosphere.turbidity), NULL, NULL, "Angstrom's beta, the aerosol's optical depth at 1 um, 0..2 (the default 0.084 at 500 nm; clean air 0.02, hazy 0.2)", "The direct sun's light at every elevation (iris.inc's Iris_Sunlight, iris's ILLUMINANT=sun; Bird & Riordan's SPECTRL2 transmittance, Kasten & Young's air mass), written into iris_bands.inc and atmosphere.csv; the defaults are ASTM G-173's air:" },
    { O_ANGSTROM, "angstrom", "A", T_REAL, AT(atmosphere.angstrom), NULL, NULL, "Angstrom's exponent alpha, 0..4 (the default: rural aerosol)", NULL },
    { O_OZONE, "ozone", "CM", T_REAL, AT(atmosphere.ozone_cm), NULL, NULL, "the ozone column, atm-cm, 0..1", NULL },
    { O_WATER, "water-vapour", "CM", T_REAL, AT(atmosphere.water_cm), NULL, NULL, "precipitable water, cm, 0..10", NULL },
    { O_ALT, "altitude", "KM", T_REAL, AT(atmosphere.altitude_km), NULL, NULL, "the observer's height above sea level, 0..11 km", NULL },
    { O_SPECTRA, "sunlight-spectra", "E1,E2,...", T_NONE, 0, NULL, NULL, "write only sunlight_spectra.csv: the direct sun's spectrum, W m-2 nm-1, 300-1070 nm, at up to 8 elevations in 0..90 deg and above the air (figure 11)", NULL },
    { O_QUIET, "quiet", NULL, T_NONE, 0, NULL, NULL, "no summary on stdout", "Output:" },
    { O_STATS, "stats", NULL, T_NONE, 0, NULL, NULL, "the summary as one line of name=value pairs (bands, rays, paths, seconds, model, mie_drops, airy_drops), for scripts", NULL },
    { O_HELP, "help", NULL, T_NONE, 0, NULL, NULL, "this help", NULL },
    { O_DOC, "doc-table", NULL, T_NONE, 0, NULL, NULL, "docs/tablegen.md's table of these options (Markdown)", NULL },
    { O_VERSION, "version", NULL, T_NONE, 0, NULL, NULL, "tablegen's version", NULL },
};
#define TG_NOPTS ((int)(sizeof tg_opts / sizeof *tg_opts))

/* getopt_long's table, from tg_opts. */
static const struct option *long_opts(void)
{
    static struct option v[TG_NOPTS + 1];
    for (int i = 0; i < TG_NOPTS && !v[0].name; i++) /* once */
        for (int k = 0; k < TG_NOPTS; k++)
            v[k] = (struct option){ tg_opts[k].name, tg_opts[k].arg ? required_argument : no_argument, NULL,
                                    tg_opts[k].code };
    return v;
}

/* Row r's default as text, read from options_defaults' values (or its def). */
static void default_text(const tg_opt *r, const TablegenOptions *d, char *buf, size_t n)
{
    const char *at = (const char *)d + r->at;
    buf[0] = '\0';
    switch (r->kind) {
    case T_REAL: snprintf(buf, n, "%.10g", *(const double *)(const void *)at); break;
    case T_INT: snprintf(buf, n, "%d", *(const int *)(const void *)at); break;
    case T_U64: snprintf(buf, n, "%llu", (unsigned long long)*(const uint64_t *)(const void *)at); break;
    case T_STR: snprintf(buf, n, "%s", *(const char *const *)(const void *)at); break;
    case T_ENUM: snprintf(buf, n, "%s", r->names[*(const int *)(const void *)at]); break;
    default: break;
    }
    size_t l = strlen(buf);
    if (r->note)
        snprintf(buf + l, n - l, "%s", r->note);
}

/* TEXT wrapped at 80 columns from column COL, its next lines indented by IN. */
static void wrap(FILE *f, const char *text, int col, int in)
{
    int start = col;
    const char *w = text;
    while (*w) {
        const char *e = w;
        while (*e && *e != ' ')
            e++;
        int len = (int)(e - w);
        if (col > start && col + 1 + len > 80) {
            fprintf(f, "\n%*s", in, "");
            col = start = in;
        } else if (col > start) {
            fputc(' ', f);
            col++;
        }
        fwrite(w, 1, (size_t)len, f);
        col += len;
        w = *e ? e + 1 : e;
    }
    fputc('\n', f);
}

void options_usage(FILE *f)
{
    TablegenOptions d;
    options_defaults(&d);
    fputs("usage: tablegen [options]\n"
          "Writes spectral droplet phase-function tables (CSV, POV-Ray includes, df3 maps).\n\n",
          f);
    for (int i = 0; i < TG_NOPTS; i++) {
        const tg_opt *r = &tg_opts[i];
        char head[64], def[256], text[2048];
        if (r->head)
            wrap(f, r->head, 0, 0);
        int n = snprintf(head, sizeof head, "  --%s%s%s", r->name, r->arg ? " " : "", r->arg ? r->arg : "");
        default_text(r, &d, def, sizeof def);
        snprintf(text, sizeof text, "%s%s%s%s", r->help, *def ? " (default: " : "", def, *def ? ")" : "");
        fputs(head, f);
        if (n >= 21) {
            fputs("\n                      ", f);
            n = 22;
        } else {
            fprintf(f, "%*s", 22 - n, "");
            n = 22;
        }
        wrap(f, text, n, 22);
    }
    fputs("Exit status: 0 done, 1 write failure, 2 bad input.\n", f);
}

/* TEXT in a Markdown cell: '|' escaped. */
static void cell(FILE *f, const char *text)
{
    for (const char *c = text; *c; c++) {
        if (*c == '|')
            fputc('\\', f);
        fputc(*c, f);
    }
}

void options_doc_table(FILE *f)
{
    TablegenOptions d;
    options_defaults(&d);
    fputs("| option | default | what |\n|---|---|---|\n", f);
    for (int i = 0; i < TG_NOPTS; i++) {
        const tg_opt *r = &tg_opts[i];
        char def[256];
        default_text(r, &d, def, sizeof def);
        fprintf(f, "| `--%s%s%s` | ", r->name, r->arg ? " " : "", r->arg ? r->arg : "");
        cell(f, *def ? def : "-");
        fputs(" | ", f);
        cell(f, r->help);
        fputs(" |\n", f);
    }
}

static int parse_seed(const char *s, uint64_t *seed)
{
    char *end;
    if (*s < '0' || *s > '9')
        return 0;
    errno = 0;
    unsigned long long v = strtoull(s, &end, 10);
    *seed = (uint64_t)v;
    return *end == '\0' && errno == 0;
}

/* Index of name in names[count], or -1. */
static int lookup(const char *name, const char *const *names, int count)
{
    for (int k = 0; k < count; k++)
        if (strcmp(name, names[k]) == 0)
            return k;
    return -1;
}

static int take_wave(TablegenOptions *o, int c, const char *arg, char *err, size_t errlen)
{
    double v;
    int k;
    switch (c) {
    case O_MODEL:
        if ((k = lookup(arg, wave_model_names, 3)) < 0)
            return fail(err, errlen, "--model: '%s' is not geometric, mie or airy", arg);
        o->model = (WaveModel)k;
        break;
    case O_SIZES:
        if ((k = lookup(arg, sizes_names, 4)) < 0)
            return fail(err, errlen, "--sizes: '%s' is not single, gamma, lognormal or marshall-palmer", arg);
        o->sizes.kind = (SizesKind)k;
        break;
    case O_RADIUS:
        if (!parse_real(arg, &o->sizes.radius_um) || o->sizes.radius_um < 0.01 || o->sizes.radius_um > 5000)
            return fail(err, errlen, "--radius: '%s' is not a drop radius in 0.01..5000 um", arg);
        break;
    case O_WIDTH:
        if (!parse_real(arg, &o->sizes.width) || o->sizes.width <= 0 || o->sizes.width > 2)
            return fail(err, errlen, "--width: '%s' is not a distribution width in (0, 2]", arg);
        break;
    case O_RATE:
        if (!parse_real(arg, &o->sizes.rain_rate_mm_h) || o->sizes.rain_rate_mm_h < 0.01 ||
            o->sizes.rain_rate_mm_h > 500)
            return fail(err, errlen, "--rain-rate: '%s' is not a rain rate in 0.01..500 mm/h", arg);
        break;
    case O_RMIN:
    case O_RMAX:
        if (!parse_real(arg, &v) || v <= 0 || v > 1e4)
            return fail(err, errlen, "--radius-%s: '%s' is not a radius in (0, 10000] um",
                        c == O_RMIN ? "min" : "max", arg);
        *(c == O_RMIN ? &o->sizes.r_min_um : &o->sizes.r_max_um) = v;
        break;
    case O_RADII:
        if (!parse_whole(arg, 2, 1000, &v))
            return fail(err, errlen, "--radii: '%s' is not a whole number in 2..1000", arg);
        o->sizes.nodes = (int)v;
        break;
    case O_MIEMAX:
        if (!parse_real(arg, &o->mie_max_radius_um) || o->mie_max_radius_um <= 0 || o->mie_max_radius_um > 5000)
            return fail(err, errlen, "--mie-max-radius: '%s' is not a radius in (0, 5000] um", arg);
        break;
    case O_NPR:
        if (!parse_real(arg, &o->nodes_per_ripple) || o->nodes_per_ripple < 1 || o->nodes_per_ripple > 32)
            return fail(err, errlen, "--nodes-per-ripple: '%s' is not a number in 1..32", arg);
        break;
    }
    return OPTIONS_RUN;
}

/* One population A:F of --axis-ratio's mixture. */
static int parse_population(SpheroidSpec *d, char *r, char *err, size_t errlen)
{
    char *colon = strchr(r, ':');
    if (!colon)
        return fail(err, errlen, "--axis-ratio: '%s' is not A:F (an axis ratio and its share of the scattering "
                    "cross-section)", r);
    *colon = '\0';
    double a, f;
    if (!parse_real(r, &a) || a < 0.5 || a > 1)
        return fail(err, errlen, "--axis-ratio: '%s' is not an axis ratio (vertical over horizontal) in 0.5..1", r);
    if (!parse_real(colon + 1, &f) || !(f > 0) || f > 1)
        return fail(err, errlen, "--axis-ratio: '%s' is not a share of the scattering cross-section in (0, 1]", colon + 1);
    if (d->npop == SPHEROID_POPULATIONS_MAX)
        return fail(err, errlen, "--axis-ratio: at most %d populations", SPHEROID_POPULATIONS_MAX);
    d->pop_axis_ratio[d->npop] = a;
    d->pop_share[d->npop++] = f;
    return OPTIONS_RUN;
}

/* --axis-ratio A, beard-chuang, or A1:F1,A2:F2,... whose shares add up to 1 (to 1e-6). */
static int parse_axis(SpheroidSpec *d, const char *arg, char *err, size_t errlen)
{
    d->npop = 0;
    if (strcmp(arg, "beard-chuang") == 0) {
        d->axis_rule = SPHEROID_AXIS_BEARD_CHUANG;
        return OPTIONS_RUN;
    }
    if (!strchr(arg, ':')) {
        d->axis_rule = SPHEROID_AXIS_FIXED;
        if (!parse_real(arg, &d->axis_ratio) || d->axis_ratio < 0.5 || d->axis_ratio > 1)
            return fail(err, errlen, "--axis-ratio: '%s' is not an axis ratio (vertical over horizontal) in 0.5..1, "
                        "beard-chuang, or a mixture A1:F1,A2:F2,...", arg);
        return OPTIONS_RUN;
    }
    char buf[2048];
    if (strlen(arg) >= sizeof buf)
        return fail(err, errlen, "--axis-ratio: '%.40s...' is too long", arg);
    strcpy(buf, arg);
    d->axis_rule = SPHEROID_AXIS_MIXTURE;
    double sum = 0;
    for (char *save = NULL, *r = strtok_r(buf, ",", &save); r; r = strtok_r(NULL, ",", &save)) {
        if (parse_population(d, r, err, errlen) != OPTIONS_RUN)
            return OPTIONS_BAD;
        sum += d->pop_share[d->npop - 1];
    }
    if (d->npop == 0)
        return fail(err, errlen, "--axis-ratio: '%s' gives no population", arg);
    if (fabs(sum - 1.0) > 1e-6)
        return fail(err, errlen, "--axis-ratio: the populations' shares add up to %.9g, not 1: give each one's share "
                    "of the scattering cross-section, e.g. 1:0.5,0.95:0.5", sum);
    return OPTIONS_RUN;
}

static int take_shape(TablegenOptions *o, int c, const char *arg, char *err, size_t errlen)
{
    int k;
    switch (c) {
    case O_SHAPE:
        if ((k = lookup(arg, spheroid_shape_names, 3)) < 0)
            return fail(err, errlen, "--shape: '%s' is not sphere, spheroid or beard-chuang", arg);
        o->drop.shape = (SpheroidShape)k;
        break;
    case O_AXIS:
        return parse_axis(&o->drop, arg, err, errlen);
    case O_ELEV:
        if (!parse_real(arg, &o->drop.sun_elevation_deg) || fabs(o->drop.sun_elevation_deg) > 89)
            return fail(err, errlen, "--sun-elevation-deg: '%s' is not an elevation in -89..89 deg", arg);
        break;
    case O_CANT:
        if (!parse_real(arg, &o->drop.cant_deg) || o->drop.cant_deg < 0 || o->drop.cant_deg > 60)
            return fail(err, errlen, "--cant-deg: '%s' is not a canting spread in 0..60 deg", arg);
        break;
    }
    return OPTIONS_RUN;
}

/* --fine LO:HI[,LO:HI...]: fine regions in deg of theta (0 forward, 180 back), after the
 * bows' own (regions 1.. of o->fine_deg). */
static int parse_fine(TablegenOptions *o, const char *arg, char *err, size_t errlen)
{
    char buf[256];
    if (strlen(arg) >= sizeof buf)
        return fail(err, errlen, "--fine: '%.40s...' is too long", arg);
    strcpy(buf, arg);
    o->nfine = 1;
    for (char *save = NULL, *r = strtok_r(buf, ",", &save); r; r = strtok_r(NULL, ",", &save)) {
        char *colon = strchr(r, ':');
        double lo, hi;
        if (!colon)
            return fail(err, errlen, "--fine: '%s' is not LO:HI (degrees of scattering angle)", r);
        *colon = '\0';
        if (!parse_real(r, &lo) || !parse_real(colon + 1, &hi) || lo < 0 || hi > 180 || !(lo < hi))
            return fail(err, errlen, "--fine: '%s:%s' is not a range LO:HI within 0..180 deg, LO below HI", r, colon + 1);
        if (o->nfine == IRIS_FINE_MAX)
            return fail(err, errlen, "--fine: at most %d ranges", IRIS_FINE_MAX - 1);
        o->fine_deg[o->nfine][0] = lo;
        o->fine_deg[o->nfine][1] = hi;
        o->nfine++;
    }
    if (o->nfine == 1)
        return fail(err, errlen, "--fine: '%s' gives no range", arg);
    o->fine_given = 1;
    return OPTIONS_RUN;
}

/* The bins' fine regions: the bows' (wider for wave models, and for spheroids, whose bows
 * move with φ: at axis ratio 0.9 the primary's top is near 28 deg), then --fine's; without
 * --fine, Mie drops of 15 um or less (cloud drops: coronas, glories) get fine
 * bins out to 80 deg / r_um from 0 and 180 deg (5..20 deg, on the coarse grid), where
 * their rings lie (the first corona minimum is near 0.6 lambda / r rad: 2.4 deg at
 * 10 um in red). */
static void options_layout(TablegenOptions *o)
{
    int wide = o->model != WAVE_GEOMETRIC || o->drop.shape != SPHEROID_SHAPE_SPHERE;
    o->fine_deg[0][0] = wide ? IRIS_WAVE_FINE_LO_DEG : IRIS_FINE_LO_DEG;
    o->fine_deg[0][1] = wide ? IRIS_WAVE_FINE_HI_DEG : IRIS_FINE_HI_DEG;
    if (o->fine_given)
        return;
    o->nfine = 1;
    if (o->model != WAVE_MIE || o->sizes.kind == SIZES_MARSHALL_PALMER || o->sizes.radius_um > 15.0)
        return;
    double coarse = o->bucket_deg * o->coarse_factor;
    double f = fmin(20.0, fmax(5.0, 80.0 / o->sizes.radius_um));
    f = coarse * ceil(f / coarse - 1e-9);
    o->fine_deg[1][0] = 0.0;
    o->fine_deg[1][1] = f;
    o->fine_deg[2][0] = 180.0 - f;
    o->fine_deg[2][1] = 180.0;
    o->nfine = 3;
}

/* After all options: wave-model defaults and the checks that need several options. */
/* Which options the command line gave: their defaults depend on the model. */
typedef struct {
    int bucket, coarse, width, radius, sizes, radii, axis, cant;
} Given;

/* Whether the command line gave drop sizes. */
static int sized(const TablegenOptions *o, const Given *given)
{
    const SizesSpec *s = &o->sizes;
    return given->radius || given->sizes || given->width || given->radii || s->rain_rate_mm_h > 0 ||
           s->r_min_um > 0 || s->r_max_um > 0;
}

/* A spheroid needs its axis ratio (a size needs the Beard-Chuang rule, which needs sizes)
 * and geometric optics; a sphere has neither axis ratio nor canting; a Beard-Chuang drop
 * takes its outline from its size. */
static int finish_shape(const TablegenOptions *o, const Given *given, char *err, size_t errlen)
{
    const SpheroidSpec *d = &o->drop;
    int sizes = sized(o, given);
    if (d->shape == SPHEROID_SHAPE_SPHERE) {
        if (given->axis || given->cant)
            return fail(err, errlen, "--axis-ratio and --cant-deg describe a spheroid: give --shape spheroid");
        return OPTIONS_RUN;
    }
    if (o->model == WAVE_MIE)
        return fail(err, errlen, "--shape %s has no Mie series: --model airy gives its bows' interference "
                    "(each size's plane sections), --model geometric none", spheroid_shape_names[d->shape]);
    if (o->model == WAVE_AIRY && !sizes)
        return fail(err, errlen, "--model airy with --shape %s needs drop sizes: --radius UM, or --sizes gamma, "
                    "lognormal or marshall-palmer", spheroid_shape_names[d->shape]);
    if (o->model == WAVE_AIRY && d->axis_rule == SPHEROID_AXIS_MIXTURE)
        return fail(err, errlen, "--model airy takes one axis ratio (or beard-chuang) for every drop size: a mixture "
                    "of populations has no size of its own");
    if (o->model == WAVE_AIRY && given->cant)
        return fail(err, errlen, "--model airy with --shape spheroid takes the drops' axes vertical: drop --cant-deg");
    if (d->shape == SPHEROID_SHAPE_BEARD_CHUANG) {
        if (given->axis)
            return fail(err, errlen, "--shape beard-chuang takes each drop's outline from its size: drop --axis-ratio");
        if (given->cant)
            return fail(err, errlen, "--cant-deg is traced for --shape spheroid only, not beard-chuang");
        if (!sizes)
            return fail(err, errlen, "--shape beard-chuang needs drop sizes: --radius UM, or --sizes gamma, lognormal "
                        "or marshall-palmer");
    } else if (!given->axis) {
        return fail(err, errlen, "--shape spheroid needs --axis-ratio (vertical over horizontal semi-axis, 0.5..1; "
                    "A1:F1,... a mixture; or beard-chuang)");
    } else if (d->axis_rule == SPHEROID_AXIS_BEARD_CHUANG && !sizes) {
        return fail(err, errlen, "--axis-ratio beard-chuang sets each drop's axis ratio by its size: give drop sizes "
                    "(--radius UM, or --sizes gamma, lognormal or marshall-palmer)");
    } else if (d->axis_rule != SPHEROID_AXIS_BEARD_CHUANG && sizes && o->model == WAVE_GEOMETRIC) {
        return fail(err, errlen, "drop sizes change a spheroid's geometric tables only through its shape, which a "
                    "%s does not tie to size: give --axis-ratio beard-chuang%s, or no sizes",
                    d->axis_rule == SPHEROID_AXIS_MIXTURE ? "mixture" : "fixed axis ratio",
                    d->axis_rule == SPHEROID_AXIS_MIXTURE ? "" : ", --model airy (their interference)");
    }
    if (o->noise_seeds || o->ray_paths || o->order_polarization)
        return fail(err, errlen, "--noise, --ray-paths and --order-polarization are for spheres");
    return OPTIONS_RUN;
}

/* The distribution's own defaults: its width, Marshall-Palmer's range, the radius the
 * others need. */
static int sizes_defaults(TablegenOptions *o, const Given *given, char *err, size_t errlen)
{
    SizesSpec *s = &o->sizes;
    if (!given->width)
        s->width = s->kind == SIZES_LOGNORMAL ? TG_LOGNORMAL_WIDTH : TG_GAMMA_WIDTH;
    if (s->kind == SIZES_MARSHALL_PALMER) {
        if (!(s->rain_rate_mm_h > 0))
            return fail(err, errlen, "--sizes marshall-palmer needs --rain-rate (mm/h)");
        if (s->r_min_um == 0)
            s->r_min_um = TG_MP_RMIN_UM;
        if (s->r_max_um == 0)
            s->r_max_um = TG_MP_RMAX_UM;
    } else if (!given->radius) {
        return fail(err, errlen, "--sizes %s needs the drop radius (--radius, um)", sizes_names[s->kind]);
    }
    return OPTIONS_RUN;
}

/* The air the direct sun crosses (sunlight.h), and the spectra for figures. */
static int take_atmosphere(TablegenOptions *o, int c, const char *arg, char *err, size_t errlen)
{
    static const struct {
        int c;
        const char *name, *what;
        double max;
    } rows[] = {
        { O_TURB, "turbidity", "Angstrom's beta (the aerosol's optical depth at 1 um)", SUNLIGHT_MAX_TURBIDITY },
        { O_ANGSTROM, "angstrom", "Angstrom's exponent alpha", SUNLIGHT_MAX_ANGSTROM },
        { O_OZONE, "ozone", "an ozone column in atm-cm (0.34 = 340 Dobson units)", SUNLIGHT_MAX_OZONE_CM },
        { O_WATER, "water-vapour", "a precipitable water column in cm", SUNLIGHT_MAX_WATER_CM },
        { O_ALT, "altitude", "a height above sea level in km", SUNLIGHT_MAX_ALTITUDE_KM },
    };
    double *field[] = { &o->atmosphere.turbidity, &o->atmosphere.angstrom, &o->atmosphere.ozone_cm,
                        &o->atmosphere.water_cm, &o->atmosphere.altitude_km };
    if (c == O_SPECTRA) {
        const char *p = arg;
        o->nspectra = 0;
        for (;;) {
            char *end;
            errno = 0;
            double e = strtod(p, &end);
            if (end == p || errno || !(e >= 0 && e <= 90) || (*end != ',' && *end != '\0') ||
                o->nspectra == IRIS_SPECTRA_MAX)
                return fail(err, errlen, "--sunlight-spectra: '%s' is not a list of at most %d elevations in 0..90 deg",
                            arg, IRIS_SPECTRA_MAX);
            o->spectra_deg[o->nspectra++] = e;
            if (*end == '\0')
                return OPTIONS_RUN;
            p = end + 1;
        }
    }
    for (size_t i = 0; i < sizeof rows / sizeof *rows; i++)
        if (rows[i].c == c) {
            if (!parse_real(arg, field[i]) || *field[i] < 0 || *field[i] > rows[i].max)
                return fail(err, errlen, "--%s: '%s' is not %s in 0..%g", rows[i].name, arg, rows[i].what, rows[i].max);
            return OPTIONS_RUN;
        }
    return fail(err, errlen, "unknown option");
}

/* Non-spherical drops of several sizes (geometric optics): each radius a trace of its
 * own, so a few tens of them, within the shapes' range of sizes. */
static int finish_shape_sizes(TablegenOptions *o, const Given *given, char *err, size_t errlen)
{
    SizesSpec *s = &o->sizes;
    if (sizes_defaults(o, given, err, errlen) != OPTIONS_RUN)
        return OPTIONS_BAD;
    if (!given->radii)
        s->nodes = SPHEROID_DEFAULT_RADII;
    else if (s->nodes > SPHEROID_POPULATIONS_MAX)
        return fail(err, errlen, "--radii: at most %d radii for non-spherical drops (each is traced on its own)",
                    SPHEROID_POPULATIONS_MAX);
    SizesNodes n;
    const char *why = sizes_nodes(s, &n);
    double hi = n.hi_um;
    sizes_free(&n);
    if (why)
        return fail(err, errlen, "%s", why);
    if (o->drop.shape == SPHEROID_SHAPE_SPHEROID && hi > 500.0 * DROPSHAPE_FIT_MAX_MM)
        return fail(err, errlen, "drops up to %.0f um radius: the Beard-Chuang axis-ratio fit holds up to %g mm "
                    "diameter (--radius-max %.0f)", hi, DROPSHAPE_FIT_MAX_MM, 500.0 * DROPSHAPE_FIT_MAX_MM);
    if (o->drop.shape == SPHEROID_SHAPE_BEARD_CHUANG && hi > 500.0 * DROPSHAPE_SERIES_MAX_MM)
        return fail(err, errlen, "drops up to %.0f um radius: Beard-Chuang outlines turn concave past %g mm diameter, "
                    "which the tracer does not follow (--radius-max %.0f)", hi, DROPSHAPE_SERIES_MAX_MM,
                    500.0 * DROPSHAPE_SERIES_MAX_MM);
    return OPTIONS_RUN;
}

static int finish_wave(TablegenOptions *o, const Given *given, char *err, size_t errlen)
{
    SizesSpec *s = &o->sizes;
    if (o->model == WAVE_GEOMETRIC) {
        if (!sized(o, given))
            return OPTIONS_RUN;
        if (o->drop.shape == SPHEROID_SHAPE_SPHERE)
            return fail(err, errlen, "drop sizes (--radius, --sizes, ...) need --model mie or airy, or a drop shape "
                        "(--shape): geometric optics does not depend on a sphere's size");
        return finish_shape_sizes(o, given, err, errlen);
    }
    if (!given->bucket)
        o->bucket_deg = TG_WAVE_BUCKET_DEG;
    if (!given->coarse)
        o->coarse_factor = TG_WAVE_COARSE;
    if (!given->radius && s->kind != SIZES_MARSHALL_PALMER)
        return fail(err, errlen, "--model %s needs the drop radius (--radius, um)", wave_model_names[o->model]);
    if (sizes_defaults(o, given, err, errlen) != OPTIONS_RUN)
        return OPTIONS_BAD;
    int nodes;
    const char *why = sizes_ripple_nodes(s, o->lambda_min_nm, &nodes);
    if (why)
        return fail(err, errlen, "%s", why);
    if (!given->radii)
        s->nodes = nodes;
    return OPTIONS_RUN;
}

/* The bands: their wavelengths and width. */
static int take_bands(TablegenOptions *o, int c, const char *arg, char *err, size_t errlen)
{
    double v;
    switch (c) {
    case O_LMIN:
        if (!parse_real(arg, &o->lambda_min_nm) || o->lambda_min_nm <= 0)
            return fail(err, errlen, "--lambda-min: '%s' is not a positive number of nm", arg);
        break;
    case O_LMAX:
        if (!parse_real(arg, &o->lambda_max_nm) || o->lambda_max_nm <= 0)
            return fail(err, errlen, "--lambda-max: '%s' is not a positive number of nm", arg);
        break;
    case O_STEP:
        if (!parse_real(arg, &o->step_nm) || o->step_nm <= 0)
            return fail(err, errlen, "--step: '%s' is not a positive number of nm", arg);
        break;
    case O_BAND:
        if (!parse_real(arg, &o->band_nm) || o->band_nm <= 0)
            return fail(err, errlen, "--band: '%s' is not a positive number of nm", arg);
        o->single_band = 1;
        break;
    case O_LSAMPLES:
        if (strcmp(arg, "auto") == 0)
            o->lambda_samples = 0;
        else if (parse_whole(arg, 1, 256, &v))
            o->lambda_samples = (int)v;
        else
            return fail(err, errlen, "--lambda-samples: '%s' is not auto or a whole number in 1..256", arg);
        break;
    default:
        break;
    }
    return OPTIONS_RUN;
}

/* How the drops are traced and binned: rays, seed, orders, bins, threads, the sun's disc. */
static int take_tracing(TablegenOptions *o, int c, const char *arg, char *err, size_t errlen)
{
    double v;
    switch (c) {
    case O_RAYS:
        if (!parse_whole(arg, 1, 1e10, &v))
            return fail(err, errlen, "--rays: '%s' is not a whole number in 1..1e10", arg);
        o->rays = (uint64_t)v;
        break;
    case O_SEED:
        if (!parse_seed(arg, &o->seed))
            return fail(err, errlen, "--seed: '%s' is not an unsigned 64-bit integer", arg);
        break;
    case O_ORDERS:
        if (!parse_whole(arg, 2, 64, &v))
            return fail(err, errlen, "--orders: '%s' is not a whole number in 2..64", arg);
        o->max_k = (int)v;
        break;
    case O_BUCKET:
        if (!parse_real(arg, &o->bucket_deg) || o->bucket_deg <= 0 || o->bucket_deg > 1)
            return fail(err, errlen, "--bucket-deg: '%s' is not a number of degrees in (0, 1]", arg);
        break;
    case O_COARSE:
        if (!parse_whole(arg, 1, 100, &v))
            return fail(err, errlen, "--coarse-factor: '%s' is not a whole number in 1..100", arg);
        o->coarse_factor = (int)v;
        break;
    case O_THREADS:
        if (!parse_whole(arg, 1, 256, &v))
            return fail(err, errlen, "--threads: '%s' is not a whole number in 1..256", arg);
        o->threads = (int)v;
        break;
    case O_SUN:
        if (!parse_real(arg, &o->sun_deg) || o->sun_deg < 0 || o->sun_deg > 5)
            return fail(err, errlen, "--sun-deg: '%s' is not a solar diameter in 0..5 deg", arg);
        break;
    case O_FINE:
        return parse_fine(o, arg, err, errlen);
    default:
        break;
    }
    return OPTIONS_RUN;
}

/* The files read and written, and what tablegen does instead of writing tables. */
static int take_io(TablegenOptions *o, int c, const char *arg, char *err, size_t errlen)
{
    double v;
    switch (c) {
    case O_OUT:
        if (!*arg)
            return fail(err, errlen, "--out: empty folder name");
        o->out_dir = arg;
        break;
    case O_CIE:
        o->cie_path = arg;
        break;
    case O_ILLUM:
        o->illuminant_path = arg;
        break;
    case O_NOISE:
        if (!parse_whole(arg, 2, 1000, &v))
            return fail(err, errlen, "--noise: '%s' is not a whole number of seeds in 2..1000", arg);
        o->noise_seeds = (int)v;
        break;
    case O_PATHS:
        if (!parse_whole(arg, 1, 10000, &v))
            return fail(err, errlen, "--ray-paths: '%s' is not a whole number of rays in 1..10000", arg);
        o->ray_paths = (int)v;
        break;
    case O_ORDERPOL:
        o->order_polarization = 1;
        break;
    case O_QUIET:
        o->quiet = 1;
        break;
    case O_STATS:
        o->stats = 1;
        break;
    default:
        break;
    }
    return OPTIONS_RUN;
}

/* One option's value, by its group. */
static int take(TablegenOptions *o, int c, const char *arg, char *err, size_t errlen)
{
    switch (c) {
    case O_LMIN: case O_LMAX: case O_STEP: case O_BAND: case O_LSAMPLES:
        return take_bands(o, c, arg, err, errlen);
    case O_RAYS: case O_SEED: case O_ORDERS: case O_BUCKET: case O_COARSE: case O_THREADS: case O_SUN: case O_FINE:
        return take_tracing(o, c, arg, err, errlen);
    case O_OUT: case O_CIE: case O_ILLUM: case O_NOISE: case O_PATHS: case O_ORDERPOL: case O_QUIET: case O_STATS:
        return take_io(o, c, arg, err, errlen);
    case O_SHAPE: case O_AXIS: case O_ELEV: case O_CANT:
        return take_shape(o, c, arg, err, errlen);
    case O_TURB: case O_ANGSTROM: case O_OZONE: case O_WATER: case O_ALT: case O_SPECTRA:
        return take_atmosphere(o, c, arg, err, errlen);
    default:
        return take_wave(o, c, arg, err, errlen);
    }
}

int options_parse(TablegenOptions *o, int argc, char **argv, char *err, size_t errlen)
{
    options_defaults(o);
    opterr = 0;
    optind = 0; /* GNU getopt: 0 re-initializes fully, so the parser can run again */
    int c;
    Given given = { 0 };
    while ((c = getopt_long(argc, argv, ":", long_opts(), NULL)) != -1) {
        given.bucket |= c == O_BUCKET;
        given.coarse |= c == O_COARSE;
        given.width |= c == O_WIDTH;
        given.radius |= c == O_RADIUS;
        given.sizes |= c == O_SIZES;
        given.radii |= c == O_RADII;
        given.axis |= c == O_AXIS;
        given.cant |= c == O_CANT;
        if (c == O_HELP)
            return OPTIONS_HELP;
        if (c == O_VERSION)
            return OPTIONS_VERSION;
        if (c == O_DOC)
            return OPTIONS_DOC;
        if (c == ':')
            return fail(err, errlen, "option '%s' needs a value", argv[optind - 1]);
        if (c == '?')
            return fail(err, errlen, "unknown option '%s' (see --help)", argv[optind - 1]);
        if (take(o, c, optarg, err, errlen) != OPTIONS_RUN)
            return OPTIONS_BAD;
    }
    if (optind < argc)
        return fail(err, errlen, "unexpected argument '%s' (see --help)", argv[optind]);
    if (o->single_band)
        o->lambda_min_nm = o->lambda_max_nm = o->band_nm;
    if (o->lambda_min_nm > o->lambda_max_nm)
        return fail(err, errlen, "--lambda-min %g is greater than --lambda-max %g",
                    o->lambda_min_nm, o->lambda_max_nm);
    if (finish_shape(o, &given, err, errlen) != OPTIONS_RUN || finish_wave(o, &given, err, errlen) != OPTIONS_RUN)
        return OPTIONS_BAD;
    options_layout(o);
    return OPTIONS_RUN;
}
