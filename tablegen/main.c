/* main.c — tablegen: options → bands → traced droplet tables (in parallel) → files. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "../common/bands.h"
#include "../common/colour.h"
#include "../common/sunlight.h"
#include "buckets.h"
#include "../common/cie.h"
#include "../common/home.h"
#include "droplet.h"
#include "options.h"
#include "orders.h"
#include "populations.h"
#include "../common/outdir.h"
#include "raypath.h"
#include "spheroid.h"
#include "sun.h"
#include "tables.h"
#include "../common/water.h"
#include "wave.h"

#include "../common/maths.h"

typedef struct {
    const BandSet *bands;
    const BucketLayout *layout;
    const TablegenOptions *opt;
    const SizesNodes *sizes;
    const Populations *pops; /* the drops of non-spherical tables */
    DropletTable *tables;
    SpheroidSlices *phi;  /* [bands] for spheroids, else NULL */
    pthread_mutex_t lock;
    int next;   /* next band to trace */
    int failed;
} Work;

static int bad_input(const char *msg)
{
    fprintf(stderr, "tablegen: %s\n", msg);
    return 2;
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* A spheroid's band: p(theta, phi) in w->phi[k], its mean over phi in w->tables[k]. */
static int spheroid_band(Work *w, int k, const DropletParams *p)
{
    SpheroidParams sp = { *p, w->opt->drop, SPHEROID_PHI_BINS, w->pops->pop, w->pops->count,
                          w->opt->model == WAVE_AIRY };
    if (spheroid_trace(&w->tables[k], &w->phi[k], w->layout, &sp) != 0)
        return -1;
    w->tables[k].sun_error = spheroid_sun_blur(&w->tables[k], &w->phi[k], w->layout, w->opt->sun_deg);
    return w->tables[k].sun_error < 0 ? -1 : 0;
}

static void *worker(void *arg)
{
    Work *w = arg;
    for (;;) {
        pthread_mutex_lock(&w->lock);
        int k = w->next++;
        pthread_mutex_unlock(&w->lock);
        if (k >= w->bands->count)
            return NULL;
        const TablegenOptions *o = w->opt;
        DropletParams p = { w->bands->lambda_nm[k], o->max_k, o->rays, o->seed };
        WaveParams wp = { o->model, p.lambda_nm, w->sizes, o->mie_max_radius_um, o->nodes_per_ripple, p,
                          w->bands->lo_nm[k], w->bands->hi_nm[k], o->lambda_samples };
        int rc;
        if (w->phi) {
            rc = spheroid_band(w, k, &p);
        } else {
            rc = o->model == WAVE_GEOMETRIC ? droplet_trace(&w->tables[k], w->layout, &p)
                                            : wave_table(&w->tables[k], w->layout, &wp);
            if (rc == 0 && (w->tables[k].sun_error = sun_disc_blur(&w->tables[k], w->layout, o->sun_deg)) < 0)
                rc = -1;
        }
        if (rc != 0) {
            pthread_mutex_lock(&w->lock);
            w->failed = 1;
            pthread_mutex_unlock(&w->lock);
        }
    }
}

static int thread_count(const TablegenOptions *o, int bands)
{
    long n = o->threads ? o->threads : sysconf(_SC_NPROCESSORS_ONLN);
    if (n < 1)
        n = 1;
    return (int)(n < bands ? n : bands);
}

/* Traces every band; each band is one job, so the result does not depend on threads.
 * phi: [bands->count] slices for spheroids, else NULL. */
static int trace_all(const BandSet *bands, const BucketLayout *layout, const TablegenOptions *o,
                     const SizesNodes *sizes, const Populations *pops, DropletTable *tables, SpheroidSlices *phi)
{
    Work w = { bands, layout, o, sizes, pops, tables, phi, PTHREAD_MUTEX_INITIALIZER, 0, 0 };
    int nt = thread_count(o, bands->count);
    /* One slot per thread: the core count has no upper bound (a fixed array overflowed
     * past 256 cores). Without memory for it, this thread does all the work. */
    pthread_t *th = malloc(sizeof *th * (size_t)nt);
    int started = 0;
    for (; th && started < nt; started++)
        if (pthread_create(&th[started], NULL, worker, &w) != 0)
            break;
    if (started == 0)
        worker(&w);
    for (int k = 0; k < started; k++)
        pthread_join(th[k], NULL);
    free(th);
    return w.failed ? -1 : 0;
}

/* The band set's colour: CMF × illuminant weights, sRGB matrix, and the RGB → spectrum
 * bases (compose.csv). Returns 0 or exit status 2. */
static int band_colour(const TablegenOptions *o, const BandSet *bands, Upsampling *up)
{
    CieTable cmf, illum;
    char msg[1024];
    if (cie_load(&cmf, o->cie_path, 3, msg, sizeof msg) != 0)
        return bad_input(msg);
    if (cie_load(&illum, o->illuminant_path, 1, msg, sizeof msg) != 0) {
        cie_free(&cmf);
        return bad_input(msg);
    }
    double need_lo = bands->lo_nm[0], need_hi = bands->hi_nm[bands->count - 1];
    int rc = 0;
    double (*xyz)[3] = malloc(sizeof *xyz * (size_t)bands->count);
    if (!xyz) {
        rc = bad_input("out of memory");
    } else if (cie_band_weights(&cmf, &illum, bands, xyz) != 0) {
        snprintf(msg, sizeof msg,
                 "bands span %g-%g nm but the CIE data '%s' covers only %g-%g nm and '%s' %g-%g nm",
                 need_lo, need_hi, o->cie_path, cmf.lambda0_nm, cmf.lambda0_nm + cmf.n - 1,
                 o->illuminant_path, illum.lambda0_nm, illum.lambda0_nm + illum.n - 1);
        rc = bad_input(msg);
    } else if (upsampling_init(up, xyz, bands->count) != 0) {
        rc = bad_input("out of memory");
    }
    free(xyz);
    cie_free(&cmf);
    cie_free(&illum);
    return rc;
}


/* The direct sun's colour at every elevation row (tables.h), as the compositor would show
 * that light: its XYZ over the bands, into linear sRGB with the band set's D65 white and
 * the compositor's gamut rule (colour_xyz_to_srgb). Returns 0 or exit status 2. */
static int sunlight_colours(const TablegenOptions *o, const BandSet *bands, double (*rgb)[3])
{
    CieTable cmf, d65;
    char msg[1024], d65_path[HOME_PATH_MAX + 64];
    SunData *d = malloc(sizeof *d);
    double (*w)[3] = malloc(sizeof *w * (size_t)bands->count);
    if (!d || !w) {
        free(d);
        free(w);
        return bad_input("out of memory");
    }
    int rc = 0;
    if (sunlight_load(d, home_data(), msg, sizeof msg) != 0) {
        rc = bad_input(msg);
    } else if (cie_load(&cmf, o->cie_path, 3, msg, sizeof msg) != 0) {
        rc = bad_input(msg);
    } else {
        if (cie_load(&d65, home_data_file("cie_d65_1nm.csv", d65_path, sizeof d65_path), 1, msg, sizeof msg) != 0)
            rc = bad_input(msg);
        else if (cie_band_weights(&cmf, &d65, bands, w) != 0)
            rc = bad_input("the bands reach outside the CIE tables");
        double white[3] = { 0, 0, 0 }, m[3][3];
        for (int k = 0; !rc && k < bands->count; k++)
            for (int c = 0; c < 3; c++)
                white[c] += w[k][c];
        if (!rc)
            cie_srgb_matrix(white, m);
        for (int j = 0; !rc && j < SUNLIGHT_ROWS; j++) {
            double xyz[3];
            if (sunlight_xyz(d, &o->atmosphere, (double)j / SUNLIGHT_STEPS_PER_DEG, &cmf, bands, xyz) != 0)
                rc = bad_input("the bands reach outside the sunlight's tables (300-1070 nm)");
            else
                colour_xyz_to_srgb((const double (*)[3])m, xyz, rgb[j]);
        }
        cie_free(&d65);
        cie_free(&cmf);
    }
    free(w);
    free(d);
    return rc;
}

/* --sunlight-spectra: the direct sun's spectrum at each elevation, and above the air. */
static int sunlight_spectra(const TablegenOptions *o)
{
    char err[1024];
    SunData *sd = malloc(sizeof *sd);
    if (!sd)
        return bad_input("out of memory");
    if (sunlight_load(sd, home_data(), err, sizeof err) != 0) {
        free(sd);
        return bad_input(err);
    }
    OutDir d;
    if (outdir_begin(&d, o->out_dir, err, sizeof err) != 0) {
        free(sd);
        return bad_input(err);
    }
    outdir_guard_signals(&d);
    FILE *f = outdir_open(&d, "sunlight_spectra.csv");
    if (f) {
        fputs("lambda_nm,extraterrestrial", f);
        for (int i = 0; i < o->nspectra; i++)
            fprintf(f, ",e%g", o->spectra_deg[i]);
        fputc('\n', f);
        for (int l = SUNLIGHT_LO_NM; l <= SUNLIGHT_HI_NM; l++) {
            fprintf(f, "%d,%.6g", l, sd->etr[l - SUNLIGHT_LO_NM]);
            for (int i = 0; i < o->nspectra; i++)
                fprintf(f, ",%.6g", sunlight_direct(sd, &o->atmosphere, o->spectra_deg[i], l));
            fputc('\n', f);
        }
    }
    free(sd);
    if (!f || outdir_close(f) != 0 || outdir_commit(&d, err, sizeof err) != 0) {
        fprintf(stderr, "tablegen: cannot write sunlight_spectra.csv in '%s'\n", o->out_dir);
        outdir_abort(&d);
        return 1;
    }
    return 0;
}

/* Relative spread of the primary-peak bin over independent seeds, for the middle band. */
static int estimate_noise(const BandSet *bands, const BucketLayout *layout,
                          const TablegenOptions *o)
{
    int band = bands->count / 2;
    int bin = -1;
    double sum = 0.0, sum2 = 0.0;
    for (int s = 0; s < o->noise_seeds; s++) {
        DropletTable t;
        DropletParams p = { bands->lambda_nm[band], o->max_k, o->rays, o->seed + (uint64_t)s };
        if (droplet_trace(&t, layout, &p) != 0)
            return bad_input("out of memory");
        if (bin < 0)
            bin = droplet_peak_bin(&t, layout, DROPLET_COL_K(1));
        double v = droplet_phase(&t, layout, -1, bin, 2);
        sum += v;
        sum2 += v * v;
        droplet_free(&t);
    }
    int m = o->noise_seeds;
    double mean = sum / m;
    double sd = sqrt(fmax(0.0, (sum2 - m * mean * mean) / (m - 1)));
    printf("noise: lambda %g nm, primary peak bin at %.3f deg from antisolar, %d seeds x %llu rays: "
           "mean %.6e /sr, relative std %.4f %%\n",
           bands->lambda_nm[band], tables_bin_bow_deg(layout, bin), m,
           (unsigned long long)o->rays, mean, 100.0 * sd / mean);
    return 0;
}

/* Ray geometry for the figures: a fan of rays per order through the middle band's drop,
 * and the angles of Descartes' primary ray. */
static void write_ray_paths(FILE *f, double n, int rays)
{
    fputs("ray,b,order,point,x,y\n", f);
    for (int k = -1; k <= 3; k++)
        for (int r = 0; r < rays; r++) {
            double b = (r + 0.5) / rays;
            RayPath p;
            if (raypath_trace(n, b, k, 1.6, 2.5, &p) != 0)
                continue;
            for (int q = 0; q < p.npoints; q++)
                fprintf(f, "%d,%.6f,%d,%d,%.6f,%.6f\n", r, b, k, q, p.x[q], p.y[q]);
        }
}

static void write_ray_angles(FILE *f, double lambda, double n)
{
    DescartesRay d = droplet_descartes(n, 1);
    double inc = d.incidence, ref = d.refraction, dev = d.deviation;
    RayPath p;
    raypath_trace(n, sin(inc), 1, 1.6, 1.6, &p);
    fputs("lambda_nm,n,b,incidence_deg,refraction_deg,deviation_deg,bow_deg", f);
    for (int q = 0; q < p.npoints; q++)
        fprintf(f, ",x%d,y%d", q, q);
    fprintf(f, "\n%g,%.8f,%.8f,%.6f,%.6f,%.6f,%.6f", lambda, n, sin(inc), inc * 180 / PI,
            ref * 180 / PI, dev * 180 / PI, 180 - dev * 180 / PI);
    for (int q = 0; q < p.npoints; q++)
        fprintf(f, ",%.6f,%.6f", p.x[q], p.y[q]);
    fputc('\n', f);
}

static int ray_paths(const TablegenOptions *o, const BandSet *bands)
{
    char err[1024];
    OutDir d;
    double lambda = bands->lambda_nm[bands->count / 2], n = water_index(lambda);
    if (outdir_begin(&d, o->out_dir, err, sizeof err) != 0)
        return bad_input(err);
    outdir_guard_signals(&d);
    FILE *f = outdir_open(&d, "ray_paths.csv");
    if (f)
        write_ray_paths(f, n, o->ray_paths);
    int rc = !f || outdir_close(f) != 0;
    if (!rc && (f = outdir_open(&d, "ray_angles.csv")) != NULL)
        write_ray_angles(f, lambda, n);
    rc = rc || !f || outdir_close(f) != 0 || outdir_commit(&d, err, sizeof err) != 0;
    if (rc) {
        fprintf(stderr, "tablegen: cannot write ray paths in '%s'\n", o->out_dir);
        outdir_abort(&d);
    }
    return rc;
}

/* Each order's polarization for the figures: the bands traced as for the tables (same
 * tracer, options and solar disc), their per-column s and p and each order's Descartes ray
 * (orders.h). */
static int order_polarization(const TablegenOptions *o, const BandSet *bands, const BucketLayout *layout,
                              DropletTable *tables)
{
    char err[1024];
    OutDir d;
    SizesNodes none = { 0 };
    Populations no_pops = { 0 };
    if (outdir_begin(&d, o->out_dir, err, sizeof err) != 0)
        return bad_input(err);
    outdir_guard_signals(&d);
    if (trace_all(bands, layout, o, &none, &no_pops, tables, NULL) != 0) {
        fprintf(stderr, "tablegen: out of memory\n");
        outdir_abort(&d);
        return 1;
    }
    FILE *f = outdir_open(&d, "droplet_orders.csv");
    if (f)
        orders_write_csv(f, bands, layout, tables);
    int rc = !f || outdir_close(f) != 0;
    if (!rc && (f = outdir_open(&d, "descartes.csv")) != NULL)
        orders_write_descartes(f, bands, tables);
    rc = rc || !f || outdir_close(f) != 0 || outdir_commit(&d, err, sizeof err) != 0;
    if (rc) {
        fprintf(stderr, "tablegen: cannot write the order polarization in '%s'\n", o->out_dir);
        outdir_abort(&d);
    }
    return rc;
}

/* Non-spherical drops: the populations' least and greatest axis ratio, the rays that
 * missed a Beard-Chuang drop's shadow cover and the crossings left unconverged. */
typedef struct {
    double axis_lo, axis_hi;
    uint64_t missed, unconverged;
} ShapeSummary;

static ShapeSummary shape_summary(const Populations *pops, const SpheroidSlices *phi, int bands)
{
    ShapeSummary m = { 1e9, -1e9, 0, 0 };
    for (int c = 0; c < pops->count; c++) {
        m.axis_lo = fmin(m.axis_lo, pops->pop[c].axis_ratio);
        m.axis_hi = fmax(m.axis_hi, pops->pop[c].axis_ratio);
    }
    for (int k = 0; phi && k < bands; k++) {
        m.missed += phi[k].missed;
        m.unconverged += phi[k].unconverged;
    }
    return m;
}

/* The drops of a non-spherical table, for the summary. */
static void describe_drops(char *buf, size_t len, const TablegenOptions *o, const SizesNodes *sizes,
                           const Populations *pops, const ShapeSummary *m)
{
    const SpheroidSpec *g = &o->drop;
    if (g->shape == SPHEROID_SHAPE_SPHEROID && g->axis_rule == SPHEROID_AXIS_FIXED) {
        snprintf(buf, len, "spheroids of axis ratio %g (canting %g deg)", g->axis_ratio, g->cant_deg);
    } else if (g->axis_rule == SPHEROID_AXIS_MIXTURE && g->shape == SPHEROID_SHAPE_SPHEROID) {
        int n = snprintf(buf, len, "a mixture of %d spheroid populations (axis ratio:share", pops->count);
        for (int c = 0; c < pops->count && n > 0 && (size_t)n < len; c++)
            n += snprintf(buf + n, len - (size_t)n, "%s %g:%g", c ? "," : "", g->pop_axis_ratio[c], g->pop_share[c]);
        if (n > 0 && (size_t)n < len)
            snprintf(buf + n, len - (size_t)n, "; canting %g deg)", g->cant_deg);
    } else {
        snprintf(buf, len, "%s drops %.4g..%.4g um (%d radii) as Beard-Chuang %s, axis ratio %.4f..%.4f, in %d "
                 "populations", sizes_names[o->sizes.kind], sizes->lo_um, sizes->hi_um, sizes->count,
                 g->shape == SPHEROID_SHAPE_BEARD_CHUANG ? "outlines" : "spheroids", m->axis_lo, m->axis_hi,
                 pops->count);
    }
}

static void report(const TablegenOptions *o, const BandSet *bands, const DropletTable *tables,
                   const SizesNodes *sizes, const Populations *pops, const SpheroidSlices *phi, double seconds)
{
    uint64_t paths = 0;
    double norm = 0, sun = 0;
    int mie = 0, airy = 0;
    for (int k = 0; k < bands->count; k++) {
        paths += tables[k].paths;
        norm = fmax(norm, tables[k].norm_error);
        sun = fmax(sun, tables[k].sun_error);
        mie += tables[k].mie_drops;
        airy += tables[k].airy_drops;
    }
    const SpheroidSpec *g = &o->drop;
    ShapeSummary m = shape_summary(pops, phi, bands->count);
    if (o->stats) { /* for scripts: name=value, nothing to parse out of prose */
        printf("bands=%d rays=%llu paths=%llu seconds=%.6f model=%s mie_drops=%d airy_drops=%d lambda_samples=%d",
               bands->count, (unsigned long long)o->rays, (unsigned long long)paths, seconds,
               wave_model_names[o->model], mie, airy, tables[0].lambda_samples);
        if (g->shape != SPHEROID_SHAPE_SPHERE)
            printf(" shape=%s axis_rule=%s axis_ratio_lo=%g axis_ratio_hi=%g populations=%d sun_elevation_deg=%g "
                   "cant_deg=%g missed=%llu unconverged=%llu", spheroid_shape_names[g->shape],
                   spheroid_axis_rule_names[g->shape == SPHEROID_SHAPE_BEARD_CHUANG ? SPHEROID_AXIS_BEARD_CHUANG : g->axis_rule],
                   m.axis_lo, m.axis_hi, pops->count, g->sun_elevation_deg, g->cant_deg, (unsigned long long)m.missed,
                   (unsigned long long)m.unconverged);
        putchar('\n');
        return;
    }
    char disc[96] = "", what[1024];
    if (o->sun_deg > 0)
        snprintf(disc, sizeof disc, " under a %g deg sun (energy kept to %.0e)", o->sun_deg, sun);
    if (g->shape != SPHEROID_SHAPE_SPHERE) {
        describe_drops(what, sizeof what, o, sizes, pops, &m);
        printf("tablegen: %s, sun %g deg high: %d bands x %llu rays, %llu paths in %.3f s%s, wrote %s\n", what,
               g->sun_elevation_deg, bands->count, (unsigned long long)o->rays, (unsigned long long)paths, seconds,
               disc, o->out_dir);
        return;
    }
    if (o->model == WAVE_GEOMETRIC) {
        printf("tablegen: %d bands x %llu rays, %llu paths in %.3f s%s, wrote %s\n",
               bands->count, (unsigned long long)o->rays, (unsigned long long)paths, seconds, disc,
               o->out_dir);
        return;
    }
    printf("tablegen: %s, %s drops %.4g..%.4g um (%d radii), %d wavelengths per band: %d bands in %.3f s "
           "(%.3f s per band); %d Mie and %d Airy drop tables",
           wave_model_names[o->model], sizes_names[o->sizes.kind], sizes->lo_um, sizes->hi_um,
           sizes->count, tables[0].lambda_samples, bands->count, seconds, seconds / bands->count, mie, airy);
    if (mie)
        printf(", %llu Mie angles, quadrature C_sca within %.1e of the series", (unsigned long long)paths, norm);
    printf("%s; wrote %s\n", disc, o->out_dir);
}

/* Whether the tables average over drop sizes: wave optics, and non-spherical drops whose
 * shape follows their size. */
static int uses_sizes(const TablegenOptions *o)
{
    return o->model != WAVE_GEOMETRIC || o->drop.shape == SPHEROID_SHAPE_BEARD_CHUANG ||
           (o->drop.shape == SPHEROID_SHAPE_SPHEROID && o->drop.axis_rule == SPHEROID_AXIS_BEARD_CHUANG);
}

/* The radius nodes and the drop populations the options ask for. Returns 0 or exit status 2. */
static int drops(const TablegenOptions *o, SizesNodes *sizes, Populations *pops)
{
    memset(pops, 0, sizeof *pops);
    const char *why = uses_sizes(o) ? sizes_nodes(&o->sizes, sizes) : NULL;
    if (!why && o->drop.shape != SPHEROID_SHAPE_SPHERE)
        why = o->model == WAVE_AIRY ? populations_build_sized(&o->drop, sizes, o->rays, pops)
                                    : populations_build(&o->drop, uses_sizes(o) ? sizes : NULL, o->rays, pops);
    if (why) {
        sizes_free(sizes);
        return bad_input(why);
    }
    return 0;
}

static int write_tables(const TablegenOptions *o, const BandSet *bands,
                        const BucketLayout *layout, DropletTable *tables, const Upsampling *up)
{
    SizesNodes sizes = { 0 };
    Populations pops;
    if (drops(o, &sizes, &pops) != 0)
        return 2;
    char err[1024];
    OutDir d;
    if (outdir_begin(&d, o->out_dir, err, sizeof err) != 0)
        return bad_input(err);
    outdir_guard_signals(&d);
    double (*sun_rgb)[3] = malloc(sizeof *sun_rgb * SUNLIGHT_ROWS);
    if (!sun_rgb || sunlight_colours(o, bands, sun_rgb) != 0) {
        outdir_abort(&d);
        free(sun_rgb);
        populations_free(&pops);
        sizes_free(&sizes);
        return sun_rgb ? 2 : bad_input("out of memory");
    }
    BandSummary *summary = calloc((size_t)bands->count, sizeof *summary);
    int spheroid = o->drop.shape != SPHEROID_SHAPE_SPHERE;
    SpheroidSlices *phi = spheroid ? calloc((size_t)bands->count, sizeof *phi) : NULL;
    double t0 = now_s();
    int rc = 0;
    if (!summary || (spheroid && !phi) || trace_all(bands, layout, o, &sizes, &pops, tables, phi) != 0) {
        snprintf(err, sizeof err, "out of memory");
        rc = 1;
    }
    double t1 = now_s();
    TableSet set = { bands, layout, tables, summary, up, o->rays, o->seed, o->max_k,
                     o->model, &o->sizes, &sizes, o->sun_deg,
                     o->fine_given ? 180.0 - 0.5 * (o->fine_deg[1][0] + o->fine_deg[1][1]) : -1.0, &o->drop, phi,
                     &pops, uses_sizes(o), &o->atmosphere, (const double (*)[3])sun_rgb };
    if (rc == 0) {
        tables_summarize(&set);
        if (tables_write_all(&set, &d, err, sizeof err) != 0 ||
            outdir_commit(&d, err, sizeof err) != 0)
            rc = 1;
    }
    if (rc) {
        fprintf(stderr, "tablegen: %s\n", err);
        outdir_abort(&d);
    } else if (!o->quiet) {
        report(o, bands, tables, &sizes, &pops, phi, t1 - t0);
    }
    for (int k = 0; phi && k < bands->count; k++)
        spheroid_free(&phi[k]);
    free(phi);
    populations_free(&pops);
    sizes_free(&sizes);
    free(summary);
    free(sun_rgb);
    return rc;
}

int main(int argc, char **argv)
{
    TablegenOptions o;
    char err[512];
    switch (options_parse(&o, argc, argv, err, sizeof err)) {
    case OPTIONS_HELP:
        options_usage(stdout);
        return 0;
    case OPTIONS_VERSION:
        printf("tablegen (Iris) %s, table format %d\n", IRIS_VERSION, IRIS_TABLE_FORMAT);
        return 0;
    case OPTIONS_DOC:
        options_doc_table(stdout);
        return 0;
    case OPTIONS_BAD:
        return bad_input(err);
    }
    BandSet bands;
    BucketLayout layout;
    const char *why = bands_init(&bands, o.lambda_min_nm, o.lambda_max_nm, o.step_nm);
    if (why)
        return bad_input(why);
    int wave = o.model != WAVE_GEOMETRIC;
    if ((why = buckets_init_regions(&layout, o.bucket_deg, o.coarse_factor, (const double (*)[2])o.fine_deg,
                                    o.nfine)) != NULL) {
        bands_free(&bands);
        return bad_input(why);
    }
    Upsampling up = { 0 };
    if (o.nspectra) {
        buckets_free(&layout);
        bands_free(&bands);
        return sunlight_spectra(&o);
    }
    int rc = wave && (o.noise_seeds || o.ray_paths || o.order_polarization)
                 ? bad_input("--noise, --ray-paths and --order-polarization are for the geometric model (ray tracing)")
                 : band_colour(&o, &bands, &up);
    DropletTable *tables = calloc((size_t)bands.count, sizeof *tables);
    if (!rc && !tables)
        rc = bad_input("out of memory");
    if (!rc)
        rc = o.noise_seeds  ? estimate_noise(&bands, &layout, &o)
             : o.ray_paths ? ray_paths(&o, &bands)
             : o.order_polarization ? order_polarization(&o, &bands, &layout, tables)
                           : write_tables(&o, &bands, &layout, tables, &up);
    for (int k = 0; tables && k < bands.count; k++)
        droplet_free(&tables[k]);
    free(tables);
    upsampling_free(&up);
    buckets_free(&layout);
    bands_free(&bands);
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "tablegen: cannot write to standard output: %s\n", strerror(errno));
        return 1;
    }
    return rc;
}
