/* tables.c — turns traced bands into droplet.csv, bands.csv, df3 maps and POV-Ray includes. */
#include "tables.h"

#include "../common/defaults.h"
#include "../common/colour.h"
#include "../common/passes.h"
#include "../common/fresnel.h"
#include "../common/water.h"

#include <stdlib.h>
#include "../common/cie.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "../common/fresnel.h"
#include "../common/maths.h"
#include "../common/water.h"
#define DF3_MAX 4294967295.0 /* 32-bit voxels: POV-Ray reads them as value / (2^32 − 1) */

double tables_bin_bow_deg(const BucketLayout *b, int bin)
{
    return 180.0 - 0.5 * (buckets_theta_lo_deg(b, bin) + buckets_theta_hi_deg(b, bin));
}

/* Descartes' minimum-deviation bow radius for k internal reflections, degrees. */
static double tables_descartes_bow_deg(double n, int k)
{
    double dev = fmod(droplet_descartes(n, k).deviation, 2.0 * PI);
    double theta = dev > PI ? 2.0 * PI - dev : dev;
    return 180.0 - theta * 180.0 / PI;
}

/* How the rain passes store their light (povinc/iris.inc renders them, the compositor
 * decodes them). POV-Ray writes half floats, which hold 11 bits and at most 65504; a rain
 * pass is recovered as (pass − scene pass) / gain, so the gain lifts the rain well above
 * the scene's own light while keeping the brightest rain radiance under RAIN_CEILING. */
#define GREY_GAIN 1024.0
#define RAIN_CEILING 8192.0
#define RAIN_GAIN_MAX 1024.0

/* The rain passes' encoding: band k's gain, the grey pass's gain, and the reference angle
 * (deg from the antisolar point) the grey pass measures alpha from. */
static double tables_rain_gain(const DropletTable *t, const BandSummary *m)
{
    /* In-scattered radiance for a sun of 1 is at most pi p_max Qsca / Qext (optically thick). */
    double top = PI * m->phase_max * t->qsca / t->qext, g = RAIN_GAIN_MAX;
    while (g > 1.0 && g * top > RAIN_CEILING)
        g *= 0.5;
    return g;
}

/* The grey pass stores S * (alpha - alpha_ref): its rounding error grows with the distance
 * from alpha_ref, so alpha_ref sits between the two bows, where the phase function is
 * steepest. Mean over bands of the two bows' midpoints, deg from the antisolar point. */
static double tables_alpha_ref_deg(const TableSet *s)
{
    /* Half floats keep angles best near the reference: a corona's or a glory's table
     * measures them from its own fine region (--fine), a rainbow's from its bows. */
    if (s->alpha_ref_deg >= 0.0)
        return s->alpha_ref_deg;
    double sum = 0.0;
    for (int k = 0; k < s->bands->count; k++)
        sum += 0.5 * (tables_bin_bow_deg(s->layout, s->summary[k].bow1_bin) +
                      tables_bin_bow_deg(s->layout, s->summary[k].bow2_bin));
    return sum / s->bands->count;
}

/* Extinction efficiency averaged over the bands: the scene pass is RGB, so the rain dims
 * it by one extinction (the same in every band in geometric optics, within 1 % in wave
 * optics). */
static double qext_mean(const TableSet *s)
{
    double sum = 0.0;
    for (int k = 0; k < s->bands->count; k++)
        sum += s->tables[k].qext;
    return sum / s->bands->count;
}

int upsampling_init(Upsampling *u, const double (*xyz)[3], int nbands)
{
    double white[3] = { 0, 0, 0 }, m[3][3];
    memset(u, 0, sizeof *u);
    for (int k = 0; k < nbands; k++)
        for (int c = 0; c < 3; c++)
            white[c] += xyz[k][c];
    cie_srgb_matrix(white, m);
    double (*q)[3] = malloc(sizeof *q * (size_t)nbands);
    int ok = q != NULL;
    for (int b = 0; b < UPSAMPLE_BASES; b++)
        ok = ok && (u->basis[b] = malloc(sizeof(double) * (size_t)nbands)) != NULL;
    if (!ok) {
        free(q);
        upsampling_free(u);
        return -1;
    }
    for (int k = 0; k < nbands; k++)
        for (int r = 0; r < 3; r++)
            q[k][r] = m[r][0] * xyz[k][0] + m[r][1] * xyz[k][1] + m[r][2] * xyz[k][2];
    u->nbands = nbands;
    for (int c = 0; c < 3; c++)
        for (int k = 0; k < nbands; k++)
            if (q[k][c] > q[u->preview[c]][c])
                u->preview[c] = k;
    upsample_bases((const double (*)[3])q, nbands, u->basis, u->residual);
    free(q);
    return 0;
}

void upsampling_free(Upsampling *u)
{
    for (int b = 0; b < UPSAMPLE_BASES; b++)
        free(u->basis[b]);
    memset(u, 0, sizeof *u);
}

/* Brightest bin of the smoothed total phase between theta_lo and theta_hi (deg): a wave table has
 * no order columns, so each bow is the brightest bin on its lit side of Descartes' ray
 * (small drops move it up to ~10° inwards; the dark side gets 1.5° for rounding). */
#define PEAK_SMOOTH 5 /* bins either side: a residual interference ripple must not win */

static double smoothed(const DropletTable *t, const BucketLayout *b, int bin)
{
    double s = 0;
    int n = 0;
    for (int k = bin - PEAK_SMOOTH; k <= bin + PEAK_SMOOTH; k++)
        if (k >= 0 && k < t->nbins) {
            s += droplet_phase(t, b, -1, k, 2);
            n++;
        }
    return s / n;
}

static int peak_between(const DropletTable *t, const BucketLayout *b, double lo, double hi)
{
    int best = -1;
    double best_p = 0;
    for (int bin = 0; bin < t->nbins; bin++) {
        double th = 0.5 * (buckets_theta_lo_deg(b, bin) + buckets_theta_hi_deg(b, bin));
        double p = th >= lo && th <= hi ? smoothed(t, b, bin) : -1;
        if (p >= 0 && (best < 0 || p > best_p)) {
            best = bin;
            best_p = p;
        }
    }
    return best < 0 ? 0 : best;
}

void tables_summarize(TableSet *s)
{
    for (int k = 0; k < s->bands->count; k++) {
        const DropletTable *t = &s->tables[k];
        BandSummary *m = &s->summary[k];
        if (t->max_k >= 0) {
            m->bow1_bin = droplet_peak_bin(t, s->layout, DROPLET_COL_K(1));
            m->bow2_bin = droplet_peak_bin(t, s->layout, DROPLET_COL_K(2));
        } else {
            double d1 = 180.0 - tables_descartes_bow_deg(t->n, 1), d2 = 180.0 - tables_descartes_bow_deg(t->n, 2);
            m->bow1_bin = peak_between(t, s->layout, d1 - 1.5, d1 + 12.0);
            m->bow2_bin = peak_between(t, s->layout, d2 - 12.0, d2 + 1.5);
        }
        m->phase_max = 0.0;
        for (int bin = 0; bin < t->nbins; bin++) {
            double p = droplet_phase(t, s->layout, -1, bin, 2);
            if (p > m->phase_max)
                m->phase_max = p;
        }
        /* p(θ, φ) peaks above its mean over φ: the 2-D df3 maps are scaled to its peak */
        for (int j = 0; s->phi && j < s->phi[k].nphi; j++)
            for (int bin = 0; bin < t->nbins; bin++)
                m->phase_max = fmax(m->phase_max, droplet_phase(&s->phi[k].slice[j], s->layout, -1, bin, 2));
    }
}

static void band_name(char *buf, size_t len, int k, const char *ext)
{
    snprintf(buf, len, "droplet_%03d.%s", k, ext);
}

/* The drop sizes as recorded in every file: radius (µm, 0 = geometric optics of any
 * size) and width as asked for; non-spherical drops of several sizes (their shapes
 * follow their sizes) are recorded as wave optics' are. */
static double recorded_radius(const TableSet *s)
{
    if (!s->sized)
        return 0.0;
    return s->sizes->kind == SIZES_MARSHALL_PALMER ? 0.0 : s->sizes->radius_um;
}

static const char *recorded_sizes(const TableSet *s)
{
    return !s->sized ? "any" : sizes_names[s->sizes->kind];
}

static void write_csv(FILE *f, const TableSet *s)
{
    const BucketLayout *b = s->layout;
    fputs("lambda_nm,n,cos_lo,cos_hi,phase,theta_lo_deg,theta_hi_deg,phase_s,phase_p,ext", f);
    for (int k = 0; k <= s->max_k; k++)
        fprintf(f, ",k%d", k);
    /* Wave tables have no orders: those columns are nan. Strings last, for readers that
     * stop at the first non-number. */
    fputs(",tail,radius_um,model,sizes\n", f);
    for (int band = 0; band < s->bands->count; band++) {
        const DropletTable *t = &s->tables[band];
        for (int bin = b->nbins - 1; bin >= 0; bin--) {
            double th_lo = buckets_theta_lo_deg(b, bin), th_hi = buckets_theta_hi_deg(b, bin);
            fprintf(f, "%.10g,%.10f,%.15g,%.15g,%.10e,%.10g,%.10g,%.10e,%.10e", t->lambda_nm,
                    t->n, cos(th_hi * PI / 180.0), cos(th_lo * PI / 180.0),
                    droplet_phase(t, b, -1, bin, 2), th_lo, th_hi,
                    droplet_phase(t, b, -1, bin, 0), droplet_phase(t, b, -1, bin, 1));
            if (t->max_k >= 0)
                for (int c = 0; c < t->ncols; c++)
                    fprintf(f, ",%.10e", droplet_phase(t, b, c, bin, 2));
            else
                for (int c = 0; c < s->max_k + 3; c++)
                    fputs(",nan", f);
            fprintf(f, ",%.10g,%s,%s\n", recorded_radius(s), wave_model_names[s->model], recorded_sizes(s));
        }
    }
}

/* droplet_phi.csv: p(θ, φ) of every band, φ slice and bin (bins in droplet.csv's order,
 * increasing cos θ). φ is the azimuth around the antisolar point of where the light is
 * seen, 0 at the bow's top, 180 at its bottom, left and right folded together. */
static void write_phi_csv(FILE *f, const TableSet *s)
{
    const BucketLayout *b = s->layout;
    fputs("lambda_nm,phi_lo_deg,phi_hi_deg,theta_lo_deg,theta_hi_deg,phase,phase_s,phase_p\n", f);
    for (int band = 0; band < s->bands->count; band++) {
        const SpheroidSlices *p = &s->phi[band];
        for (int j = 0; j < p->nphi; j++)
            for (int bin = b->nbins - 1; bin >= 0; bin--)
                fprintf(f, "%.10g,%.10g,%.10g,%.10g,%.10g,%.10e,%.10e,%.10e\n", s->tables[band].lambda_nm,
                        spheroid_phi_lo_deg(p, j), spheroid_phi_hi_deg(p, j), buckets_theta_lo_deg(b, bin),
                        buckets_theta_hi_deg(b, bin), droplet_phase(&p->slice[j], b, -1, bin, 2),
                        droplet_phase(&p->slice[j], b, -1, bin, 0), droplet_phase(&p->slice[j], b, -1, bin, 1));
    }
}

/* compose.csv: what the compositor needs per band beyond bands.csv — the rain passes'
 * encoding, the df3 voxel (POV-Ray interpolates p linearly across one voxel, which the
 * compositor can mimic to compare the fast path with band passes) and the RGB → spectrum
 * bases that turn the sun's colour into a spectrum. */
static void write_compose_csv(FILE *f, const TableSet *s)
{
    fputs("index,lambda_nm,rain_gain,grey_gain,alpha_ref_deg,qext_mean,grey_scale,voxel_deg", f);
    for (int b = 0; b < UPSAMPLE_BASES; b++)
        fprintf(f, ",basis_%c%s", upsample_names[b][0] + ('a' - 'A'), upsample_names[b] + 1);
    fputc('\n', f);
    double ref = tables_alpha_ref_deg(s), q = qext_mean(s);
    for (int k = 0; k < s->bands->count; k++) {
        /* grey_scale turns p (1/sr) into radiance per unit S of the grey pass: POV-Ray lights
         * a white diffuse surface to the light's colour, so its light is irradiance / pi. */
        fprintf(f, "%d,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g", k, s->tables[k].lambda_nm,
                tables_rain_gain(&s->tables[k], &s->summary[k]), GREY_GAIN, ref, q, PI * s->tables[k].qsca,
                s->layout->voxel_deg);
        for (int b = 0; b < UPSAMPLE_BASES; b++)
            fprintf(f, ",%.10g", s->up->basis[b][k]);
        fputc('\n', f);
    }
}

static void write_bands_csv(FILE *f, const TableSet *s)
{
    fputs("index,lambda_nm,lo_nm,hi_nm,n,bow1_deg,bow2_deg,descartes1_deg,descartes2_deg,"
          "phase_scale,include,df3,qsca,qext,csca_um2,cext_um2,radius_um,model,sizes\n", f);
    for (int k = 0; k < s->bands->count; k++) {
        const DropletTable *t = &s->tables[k];
        const BandSummary *m = &s->summary[k];
        char inc[64], df3[64];
        band_name(inc, sizeof inc, k, "inc");
        band_name(df3, sizeof df3, k, "df3");
        fprintf(f, "%d,%.10g,%.10g,%.10g,%.10f,%.6f,%.6f,%.6f,%.6f,%.10e,%s,%s,%.10g,%.10g,%.10g,%.10g,%.10g,%s,%s\n", k,
                t->lambda_nm, s->bands->lo_nm[k], s->bands->hi_nm[k], t->n,
                tables_bin_bow_deg(s->layout, m->bow1_bin),
                tables_bin_bow_deg(s->layout, m->bow2_bin), tables_descartes_bow_deg(t->n, 1),
                tables_descartes_bow_deg(t->n, 2), m->phase_max, inc, df3, t->qsca, t->qext,
                t->qsca * t->area_um2, t->qext * t->area_um2, recorded_radius(s),
                wave_model_names[s->model], recorded_sizes(s));
    }
}

static void put_be(FILE *f, uint32_t v, int bytes)
{
    for (int k = bytes - 1; k >= 0; k--)
        fputc((int)((v >> (8 * k)) & 0xFF), f);
}

/* nvox × nphi × 1 voxels (nphi 1 for spheres; else droplet_phi.csv's slices of φ along y);
 * voxel (v, j) covers θ ∈ [v, v + 1) · voxel_deg and holds its bin's phase in slice j: of
 * all the light (pol 2), or of the light polarized along the bow alone (pol 0: phase_s / 2)
 * or across it (pol 1: phase_p / 2), which add up to it, on the same scale. */
static void write_df3(FILE *f, const TableSet *s, int band, int pol)
{
    const BucketLayout *b = s->layout;
    double scale = s->summary[band].phase_max, part = pol == 2 ? 1.0 : 0.5;
    int nphi = s->phi ? s->phi[band].nphi : 1;
    put_be(f, (uint32_t)b->nvox, 2);
    put_be(f, (uint32_t)nphi, 2);
    put_be(f, 1, 2);
    for (int j = 0; j < nphi; j++) {
        const DropletTable *t = s->phi ? &s->phi[band].slice[j] : &s->tables[band];
        for (int v = 0; v < b->nvox; v++) {
            double p = part * droplet_phase(t, b, -1, b->vox_bin[v], pol);
            put_be(f, (uint32_t)llround(fmin(p / scale, 1.0) * DF3_MAX), 4);
        }
    }
}

/* Each include reads itself at #version 3.7 and gives the scene its own back, unless
 * iris.inc found the scene has no #version (Iris__No_Version, iris_gamma.inc's probe):
 * any #version would then change how POV-Ray takes the scene. */
static void guard_open(FILE *f, const char *name)
{
    fprintf(f, "#ifndef (%s_Inc_Temp)\n#declare %s_Inc_Temp = version;\n"
               "#ifndef (Iris__No_Version) #declare Iris__No_Version = false; #end\n"
               "#if (!Iris__No_Version) #version 3.7; #end\n\n",
            name, name);
}

static void guard_close(FILE *f, const char *name)
{
    fprintf(f, "\n#if (!Iris__No_Version) #version %s_Inc_Temp; #end\n#end\n", name);
}

static void write_band_inc(FILE *f, const TableSet *s, int band)
{
    const DropletTable *t = &s->tables[band];
    const BandSummary *m = &s->summary[band];
    const BucketLayout *b = s->layout;
    char df3[64];
    band_name(df3, sizeof df3, band, "df3");
    fprintf(f, "// droplet_%03d.inc — Iris droplet phase function, band %d of %d.\n"
               "// Written by tablegen %s; do not edit. Included through povinc/iris.inc.\n",
            band, band + 1, s->bands->count, IRIS_VERSION);
    guard_open(f, "Iris__Droplet");
    fprintf(f, "#declare Iris__Droplet_Format = %d;\n", IRIS_TABLE_FORMAT);
    fprintf(f, "#declare Iris__Band_Index = %d;\n", band);
    fprintf(f, "#declare Iris__Lambda_nm = %.10g;\n", t->lambda_nm);
    fprintf(f, "#declare Iris__Band_Lo_nm = %.10g;\n", s->bands->lo_nm[band]);
    fprintf(f, "#declare Iris__Band_Hi_nm = %.10g;\n", s->bands->hi_nm[band]);
    fprintf(f, "#declare Iris__Water_n = %.10f;\n", t->n);
    fprintf(f, "#declare Iris__Model = \"%s\";\n", wave_model_names[s->model]);
    fputs("// Efficiencies: cross-section over the drops' mean geometric area Iris__Drop_Area_um2\n"
          "// (0 for geometric optics, which holds for any size); C = Q * area, um^2.\n", f);
    fprintf(f, "#declare Iris__Qsca = %.10g;\n", t->qsca);
    fprintf(f, "#declare Iris__Qext = %.10g;\n", t->qext);
    fprintf(f, "#declare Iris__Drop_Area_um2 = %.10g;\n", t->area_um2);
    fputs("// Phase function p(θ) in 1/sr, θ = scattering angle (0 forward, 180 back), on the\n"
          "// df3's x axis: x = θ / 180 deg, voxel v holds θ in [v, v+1) * Deg_Per_Voxel.\n"
          "// p = (df3 value in 0..1) * Iris__Phase_Scale; values are exact to Iris__Phase_Quantum.\n",
          f);
    fprintf(f, "#declare Iris__Phase_Df3 = \"%s\";\n", df3);
    fprintf(f, "#declare Iris__Phase_Df3_Voxels = %d;\n", b->nvox);
    fprintf(f, "#declare Iris__Phase_Deg_Per_Voxel = %.10g;\n", b->voxel_deg);
    fprintf(f, "#declare Iris__Phase_Scale = %.10e;\n", m->phase_max);
    fprintf(f, "#declare Iris__Phase_Quantum = %.10e;\n", m->phase_max / DF3_MAX);
    fputs("// POV-Ray lights a white diffuse surface to radiance = light colour, so its light\n"
          "// colour is irradiance / pi; in-scattered radiance sigma_s p E ds is then\n"
          "// sigma_s (pi p) C ds for isotropic media. Scale for POV-Ray media density:\n", f);
    fprintf(f, "#declare Iris__Phase_Scale_Pov = %.10e;\n", PI * m->phase_max);
    fputs("// Bow radii found in the table: angle from the antisolar point, deg.\n", f);
    fprintf(f, "#declare Iris__Bow1_Deg = %.6f;\n",
            tables_bin_bow_deg(b, m->bow1_bin));
    fprintf(f, "#declare Iris__Bow2_Deg = %.6f;\n",
            tables_bin_bow_deg(b, m->bow2_bin));
    guard_close(f, "Iris__Droplet");
}

static void write_array(FILE *f, const char *name, int n, const double *v)
{
    fprintf(f, "#declare %s = array[%d] {", name, n);
    for (int k = 0; k < n; k++)
        fprintf(f, "%s%.10g", k ? ", " : "", v[k]);
    fputs("};\n", f);
}

static void write_names(FILE *f, const char *name, int n, const char *ext)
{
    fprintf(f, "#declare %s = array[%d] {", name, n);
    for (int k = 0; k < n; k++)
        fprintf(f, "%s\"droplet_%03d%s\"", k ? ", " : "", k, ext);
    fputs("};\n", f);
}

/* Non-spherical drops: the shape, the axis ratio's rule and the populations mixed.
 * Returns 0, or -1 when out of memory. */
static int write_shape(FILE *f, const TableSet *s)
{
    const SpheroidSpec *d = s->drop;
    const Populations *p = s->pops;
    SpheroidAxisRule rule = d->shape == SPHEROID_SHAPE_BEARD_CHUANG ? SPHEROID_AXIS_BEARD_CHUANG : d->axis_rule;
    double mean = 0;
    for (int c = 0; c < p->count; c++)
        mean += p->pop[c].weight * p->pop[c].axis_ratio;
    fputs("// The drops are not spheres: their shape (spheroid, or beard-chuang: Beard & Chuang's equilibrium\n"
          "// outline of each size), where the axis ratio (vertical over horizontal) comes from (fixed, a mixture\n"
          "// of populations, or beard-chuang: each size's), the axis's canting spread and the sun's elevation the\n"
          "// tables hold, deg; droplet_phi.csv has p(theta, phi) in Iris__Phi_Bins slices of phi over 0..180 deg,\n"
          "// these includes' tables its mean. Iris__Drop_Axis_Ratio: the fixed one, else the populations' mean\n"
          "// weighted by their shares.\n", f);
    fprintf(f, "#declare Iris__Drop_Shape = \"%s\";\n", spheroid_shape_names[d->shape]);
    fprintf(f, "#declare Iris__Drop_Axis_Rule = \"%s\";\n", spheroid_axis_rule_names[rule]);
    fprintf(f, "#declare Iris__Drop_Axis_Ratio = %.10g;\n", rule == SPHEROID_AXIS_FIXED ? d->axis_ratio : mean);
    fprintf(f, "#declare Iris__Drop_Cant_Deg = %.10g;\n", d->cant_deg);
    fprintf(f, "#declare Iris__Tables_Sun_Elevation_Deg = %.10g;\n", d->sun_elevation_deg);
    fprintf(f, "#declare Iris__Phi_Bins = %d;\n", s->phi[0].nphi);
    fputs("// The populations mixed: each one's shape (\"spheroid\": a spheroid, axis ratio 1 a sphere; \"beard-chuang\":\n"
          "// an outline, its axis ratio its height over width), axis ratio, the equal-volume radius it stands for (um,\n"
          "// 0: any size), its share of the rain's scattering cross-section (they add up to 1) and its rays per band.\n", f);
    fprintf(f, "#declare Iris__Drop_Populations = %d;\n", p->count);
    fprintf(f, "#declare Iris__Drop_Population_Shape = array[%d] {", p->count);
    for (int c = 0; c < p->count; c++)
        fprintf(f, "%s\"%s\"", c ? ", " : "", spheroid_shape_names[p->pop[c].shape]);
    fputs("};\n", f);
    double *v = malloc(sizeof(double) * 4 * (size_t)p->count);
    if (!v)
        return -1;
    for (int c = 0; c < p->count; c++) {
        v[c] = p->pop[c].axis_ratio;
        v[p->count + c] = p->pop[c].radius_um;
        v[2 * p->count + c] = p->pop[c].weight;
        v[3 * p->count + c] = (double)p->pop[c].rays;
    }
    write_array(f, "Iris__Drop_Population_Axis_Ratio", p->count, v);
    write_array(f, "Iris__Drop_Population_Radius_um", p->count, v + p->count);
    write_array(f, "Iris__Drop_Population_Share", p->count, v + 2 * p->count);
    write_array(f, "Iris__Drop_Population_Rays", p->count, v + 3 * p->count);
    free(v);
    return 0;
}

static int write_model(FILE *f, const TableSet *s)
{
    const SizesSpec *z = s->sizes;
    fputs("// Scattering model and drop sizes. Radius (um): the single radius, the effective radius\n"
          "// (gamma) or the median radius (lognormal); 0 for geometric optics (any size) and\n"
          "// Marshall-Palmer (by rain rate). Radii averaged over: Lo..Hi.\n", f);
    fprintf(f, "#declare Iris__Model = \"%s\";\n", wave_model_names[s->model]);
    fprintf(f, "#declare Iris__Drop_Sizes = \"%s\";\n", recorded_sizes(s));
    fprintf(f, "#declare Iris__Drop_Radius_um = %.10g;\n", recorded_radius(s));
    int wave = s->sized;
    fprintf(f, "#declare Iris__Drop_Width = %.10g;\n", wave && z->kind != SIZES_SINGLE ? z->width : 0.0);
    fprintf(f, "#declare Iris__Rain_Rate_mm_h = %.10g;\n",
            wave && z->kind == SIZES_MARSHALL_PALMER ? z->rain_rate_mm_h : 0.0);
    fprintf(f, "#declare Iris__Drop_Radius_Lo_um = %.10g;\n", wave ? s->radii->lo_um : 0.0);
    fprintf(f, "#declare Iris__Drop_Radius_Hi_um = %.10g;\n", wave ? s->radii->hi_um : 0.0);
    fprintf(f, "#declare Iris__Drop_Area_um2 = %.10g;\n", s->tables[0].area_um2);
    fputs("// The sun's apparent diameter the tables are seen under, deg (0: a point sun).\n", f);
    fprintf(f, "#declare Iris__Sun_Diameter_Deg = %.10g;\n", s->sun_deg);
    if (s->drop->shape == SPHEROID_SHAPE_SPHERE)
        return 0;
    return write_shape(f, s);
}

/* Per band efficiencies and cross-sections, for the rain macro. */
static int write_efficiencies(FILE *f, const TableSet *s)
{
    int n = s->bands->count;
    double *v = malloc(sizeof(double) * 4 * (size_t)n);
    if (!v)
        return -1;
    for (int k = 0; k < n; k++) {
        const DropletTable *t = &s->tables[k];
        v[k] = t->qsca;
        v[n + k] = t->qext;
        v[2 * n + k] = t->qsca * t->area_um2;
        v[3 * n + k] = t->qext * t->area_um2;
    }
    fputs("// Scattering and extinction efficiencies per band (1 in geometric optics), and the\n"
          "// cross-sections per drop, um^2 (0 in geometric optics: any size). Iris_Rain's Sigma\n"
          "// is the drops' geometric cross-section per unit volume; it scatters Sigma * Qsca and\n"
          "// extinguishes Sigma * Qext.\n", f);
    write_array(f, "Iris__Band_Qsca", n, v);
    write_array(f, "Iris__Band_Qext", n, v + n);
    write_array(f, "Iris__Band_Csca_um2", n, v + 2 * n);
    write_array(f, "Iris__Band_Cext_um2", n, v + 3 * n);
    free(v);
    return 0;
}

/* The rain passes' encoding (see tables_rain_gain), as compose.csv gives it the compositor. */
static int write_pass_encoding(FILE *f, const TableSet *s)
{
    int n = s->bands->count;
    double *g = malloc(sizeof(double) * (size_t)n);
    if (!g)
        return -1;
    for (int k = 0; k < n; k++)
        g[k] = tables_rain_gain(&s->tables[k], &s->summary[k]);
    fputs("// Rain passes: band k's in-scattered light is stored times Iris__Band_Rain_Gain[k]; the\n"
          "// grey pass stores Iris__Grey_Gain * S, S * u and S * u^2, u = (alpha - Iris__Alpha_Ref_Deg)\n"
          "// / 180 deg. The RGB scene pass dims by the band-mean extinction Iris__Qext_Mean.\n", f);
    write_array(f, "Iris__Band_Rain_Gain", n, g);
    fprintf(f, "#declare Iris__Grey_Gain = %.10g;\n", GREY_GAIN);
    fprintf(f, "#declare Iris__Alpha_Ref_Deg = %.10g;\n", tables_alpha_ref_deg(s));
    fprintf(f, "#declare Iris__Qext_Mean = %.10g;\n", qext_mean(s));
    fputs("// The brightest value a rain pass may store (a half float holds up to 65504): with a\n"
          "// scene's assumed_gamma other than 1 POV-Ray writes its working values through that\n"
          "// gamma, so iris.inc scales the gains by Encode(ceiling) / ceiling.\n", f);
    fprintf(f, "#declare Iris__Pass_Ceiling = %.10g;\n", RAIN_CEILING);
    free(g);
    return 0;
}

/* Still water, for iris.inc's Iris_Water: its index at 550 nm (POV-Ray's reflection
 * takes one ior) and, per band, the unpolarized Fresnel reflectance of the water at the
 * incidence angles 0, 1, ..., 90 deg: the strength of the sunlight it reflects onto the
 * rain (the reflection rainbow). */
#define WATER_R_STEPS 90
static void write_water(FILE *f, const TableSet *s)
{
    int n = s->bands->count;
    fputs("// Still water (Iris_Water): index at 550 nm; per band, unpolarized reflectance at\n"
          "// incidence j * 90 / Iris__Water_R_Steps deg.\n", f);
    fprintf(f, "#declare Iris__Water_Ior = %.10g;\n", water_index(550.0));
    fprintf(f, "#declare Iris__Water_R_Steps = %d;\n", WATER_R_STEPS);
    fprintf(f, "#declare Iris__Band_Water_R = array[%d][%d] {\n", n, WATER_R_STEPS + 1);
    for (int k = 0; k < n; k++) {
        double eta = water_index(s->bands->lambda_nm[k]);
        fputs("  {", f);
        for (int j = 0; j <= WATER_R_STEPS; j++) {
            FresnelReflectance r = fresnel_dielectric(cos(j * (PI / 2) / WATER_R_STEPS), eta);
            fprintf(f, "%s%.6g", j ? ", " : "", 0.5 * (r.rs + r.rp));
        }
        fprintf(f, "}%s\n", k + 1 < n ? "," : "");
    }
    fputs("};\n", f);
}

/* The gamma probe: POV-Ray computes in the scene's working colour space (assumed_gamma)
 * and converts to it every image it reads. A 16-bit greyscale PGM of two known linear
 * values (declared with gamma 1.0 in iris.inc) comes back as Encode(value): iris.inc
 * learns the working curve from it, which no SDL expression can tell. It reads the same
 * whether gamma handling is off (a scene of #version < 3.7 without assumed_gamma) or
 * assumed_gamma is 1, so two more probes tell POV-Ray 3.7's modes apart (its parser,
 * parstxtr.cpp's Parse_Image): the same levels as a PNG whose gAMA chunk says decoding
 * gamma 2, read with no gamma keyword, come back as they are with gamma handling off and
 * through that gamma (squared) with it on; and a TGA (no gamma information of its own)
 * comes back as it is in a pre-3.7 scene (gamma handling off, or assumed_gamma given
 * before #version 3.7, where files default to the working gamma) and through the sRGB
 * curve in a 3.7 one (files default to sRGB), which tells iris.inc at its top whether
 * the scene set a #version at all (POV-Ray's `version` reads 3.7 either way). */
#define IRIS_GAMMA_PROBE "iris_gamma.pgm"
#define IRIS_GAMMA_PROBE_PNG "iris_gamma.png"
#define IRIS_GAMMA_PROBE_TGA "iris_gamma.tga"
static const int gamma_probe_levels[2] = { 32768, 3277 };
static const int gamma_probe_tga_levels[2] = { 128, 32 };

static void write_gamma_probe(FILE *f)
{
    fprintf(f, "P2\n2 1\n65535\n%d %d\n", gamma_probe_levels[0], gamma_probe_levels[1]);
}

static unsigned long png_crc(unsigned long c, const unsigned char *b, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        c ^= b[i];
        for (int k = 0; k < 8; k++)
            c = (c >> 1) ^ (0xEDB88320UL & (0UL - (c & 1UL)));
    }
    return c;
}

static void put_be32(unsigned char *p, unsigned long v)
{
    p[0] = (unsigned char)(v >> 24); p[1] = (unsigned char)(v >> 16);
    p[2] = (unsigned char)(v >> 8); p[3] = (unsigned char)v;
}

static void png_chunk(FILE *f, const char *type, const unsigned char *data, size_t n)
{
    unsigned char b[8];
    put_be32(b, (unsigned long)n);
    memcpy(b + 4, type, 4);
    fwrite(b, 1, 8, f);
    if (n)
        fwrite(data, 1, n, f);
    unsigned long c = png_crc(0xFFFFFFFFUL, (const unsigned char *)type, 4);
    c = png_crc(c, data, n) ^ 0xFFFFFFFFUL;
    put_be32(b, c);
    fwrite(b, 1, 4, f);
}

/* The PNG probe: 2x1, 16-bit grey, gAMA 0.5 (decoding gamma 2), its one row stored as an
 * uncompressed deflate block. */
static void write_gamma_probe_png(FILE *f)
{
    static const unsigned char sig[8] = { 0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n' };
    unsigned char ihdr[13] = { 0, 0, 0, 2, 0, 0, 0, 1, 16, 0, 0, 0, 0 };
    unsigned char gama[4];
    unsigned char row[5] = { 0, (unsigned char)(gamma_probe_levels[0] >> 8), (unsigned char)gamma_probe_levels[0],
                             (unsigned char)(gamma_probe_levels[1] >> 8), (unsigned char)gamma_probe_levels[1] };
    unsigned char idat[2 + 5 + sizeof row + 4] = { 0x78, 0x01, 1, sizeof row, 0, (unsigned char)~sizeof row, 0xFF };
    unsigned long a = 1, b = 0; /* Adler-32 of the row */
    for (size_t i = 0; i < sizeof row; i++) {
        a = (a + row[i]) % 65521UL;
        b = (b + a) % 65521UL;
    }
    memcpy(idat + 7, row, sizeof row);
    put_be32(idat + 7 + sizeof row, (b << 16) | a);
    put_be32(gama, 50000);
    fwrite(sig, 1, sizeof sig, f);
    png_chunk(f, "IHDR", ihdr, sizeof ihdr);
    png_chunk(f, "gAMA", gama, sizeof gama);
    png_chunk(f, "IDAT", idat, sizeof idat);
    png_chunk(f, "IEND", NULL, 0);
}

/* The TGA probe: 2x1, uncompressed 24-bit, grey levels gamma_probe_tga_levels / 255. */
static void write_gamma_probe_tga(FILE *f)
{
    unsigned char h[18] = { 0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 0, 1, 0, 24, 0x20 };
    fwrite(h, 1, sizeof h, f);
    for (int i = 0; i < 2; i++)
        for (int c = 0; c < 3; c++)
            fputc(gamma_probe_tga_levels[i], f);
}

static void write_gamma_probe_names(FILE *f)
{
    fputs("// The gamma probes (2x1 images: a linear PGM, a PNG of decoding gamma 2, a TGA), their\n"
          "// two pixels' values as written (iris_gamma.inc, with no #version of its own, iris.inc\n"
          "// reads first, to tell whether the scene has one).\n", f);
    fprintf(f, "#declare Iris__Gamma_Probe_File = \"%s\";\n", IRIS_GAMMA_PROBE);
    fprintf(f, "#declare Iris__Gamma_Probe_Values = array[2] {%d / 65535, %d / 65535};\n", gamma_probe_levels[0],
            gamma_probe_levels[1]);
    fprintf(f, "#declare Iris__Gamma_Probe_Png = \"%s\";\n", IRIS_GAMMA_PROBE_PNG);
    fprintf(f, "#declare Iris__Gamma_Probe_Png_Gamma = 2;\n");
    fprintf(f, "#declare Iris__Gamma_Probe_Tga = \"%s\";\n", IRIS_GAMMA_PROBE_TGA);
    fprintf(f, "#declare Iris__Gamma_Probe_Tga_Values = array[2] {%d / 255, %d / 255};\n", gamma_probe_tga_levels[0],
            gamma_probe_tga_levels[1]);
    fputs("// The sRGB curve's constants (common/colour.h).\n"
          "#declare Iris__Srgb_Linear_Knee = " IRIS_STR(COLOUR_SRGB_LINEAR_KNEE) ";\n"
          "#declare Iris__Srgb_Encoded_Knee = " IRIS_STR(COLOUR_SRGB_ENCODED_KNEE) ";\n"
          "#declare Iris__Srgb_Slope = " IRIS_STR(COLOUR_SRGB_SLOPE) ";\n"
          "#declare Iris__Srgb_Scale = " IRIS_STR(COLOUR_SRGB_SCALE) ";\n"
          "#declare Iris__Srgb_Offset = " IRIS_STR(COLOUR_SRGB_OFFSET) ";\n"
          "#declare Iris__Srgb_Power = " IRIS_STR(COLOUR_SRGB_POWER) ";\n",
          f);
}

/* The direct sun's colour for iris.inc's Iris_Sunlight: linear sRGB by elevation, relative
 * to the sun above the atmosphere (luminance 1 there), and the air it crossed. */
static void write_sunlight(FILE *f, const TableSet *s)
{
    const SunAtmosphere *a = s->atmosphere;
    fputs("// The direct sun (Iris_Sunlight): its linear sRGB at elevation j / Iris__Sunlight_Steps_Per_Deg\n"
          "// deg, relative to the sun above the atmosphere (luminance 1), through this air\n"
          "// (Bird & Riordan's SPECTRL2 with Kasten & Young's air mass; atmosphere.csv).\n", f);
    fprintf(f, "#declare Iris__Sunlight_Turbidity = %.10g;\n", a->turbidity);
    fprintf(f, "#declare Iris__Sunlight_Angstrom = %.10g;\n", a->angstrom);
    fprintf(f, "#declare Iris__Sunlight_Ozone_cm = %.10g;\n", a->ozone_cm);
    fprintf(f, "#declare Iris__Sunlight_Water_cm = %.10g;\n", a->water_cm);
    fprintf(f, "#declare Iris__Sunlight_Altitude_km = %.10g;\n", a->altitude_km);
    fprintf(f, "#declare Iris__Sunlight_Steps_Per_Deg = %d;\n", SUNLIGHT_STEPS_PER_DEG);
    fprintf(f, "#declare Iris__Sunlight_Rgb = array[%d] {\n", SUNLIGHT_ROWS);
    for (int j = 0; j < SUNLIGHT_ROWS; j++)
        fprintf(f, "  <%.9g, %.9g, %.9g>%s\n", s->sunlight_rgb[j][0], s->sunlight_rgb[j][1], s->sunlight_rgb[j][2],
                j + 1 < SUNLIGHT_ROWS ? "," : "");
    fputs("};\n", f);
}

/* Per band, as in droplet_NNN.inc: POV-Ray's media scale and the bows found (deg). */
static int write_band_bows(FILE *f, const TableSet *s)
{
    int n = s->bands->count;
    double *scale = malloc(sizeof(double) * (size_t)n), *bow1 = malloc(sizeof(double) * (size_t)n),
           *bow2 = malloc(sizeof(double) * (size_t)n);
    int rc = scale && bow1 && bow2 ? 0 : -1;
    for (int k = 0; !rc && k < n; k++) {
        scale[k] = PI * s->summary[k].phase_max;
        bow1[k] = tables_bin_bow_deg(s->layout, s->summary[k].bow1_bin);
        bow2[k] = tables_bin_bow_deg(s->layout, s->summary[k].bow2_bin);
    }
    if (!rc) {
        fputs("// Per band, as in droplet_NNN.inc: POV-Ray media scale and the bows found (deg).\n", f);
        write_array(f, "Iris__Band_Phase_Scale_Pov", n, scale);
        write_array(f, "Iris__Band_Bow1_Deg", n, bow1);
        write_array(f, "Iris__Band_Bow2_Deg", n, bow2);
    }
    free(scale);
    free(bow1);
    free(bow2);
    return rc;
}

static int write_master_inc(FILE *f, const TableSet *s)
{
    int n = s->bands->count;
    fprintf(f, "// iris_bands.inc — the wavelength bands of this Iris table set.\n"
               "// Written by tablegen %s; do not edit. iris.inc reads the band list from\n"
               "// here (band k: centre Iris__Band_Lambda[k], edges Lo/Hi, nm).\n",
            IRIS_VERSION);
    guard_open(f, "Iris__Bands");
    fprintf(f, "#declare Iris__Table_Format = %d;\n", IRIS_TABLE_FORMAT);
    fprintf(f, "#declare Iris__Tablegen_Version = \"%s\";\n", IRIS_VERSION);
    fprintf(f, "#declare Iris__Band_Count = %d;\n", n);
    fprintf(f, "#declare Iris__Band_Step_nm = %.10g;\n", s->bands->step_nm);
    fprintf(f, "#declare Iris__Rays_Per_Band = %llu;\n", (unsigned long long)s->rays);
    fprintf(f, "#declare Iris__Seed = %llu;\n", (unsigned long long)s->seed);
    fprintf(f, "#declare Iris__Max_Internal_Reflections = %d;\n", s->max_k);
    fputs("// The pass kinds iris gives (Declare=" IRIS_SDL_PASS_KIND "=K: common/passes.h).\n", f);
#define IRIS_KIND_DECLARE_(name, k, sdl) fprintf(f, "#declare " IRIS_SDL_KIND_PREFIX sdl " = %d;\n", k);
    IRIS_PASS_KINDS(IRIS_KIND_DECLARE_)
#undef IRIS_KIND_DECLARE_
    if (write_model(f, s) != 0)
        return -1;
    write_array(f, "Iris__Band_Lambda", n, s->bands->lambda_nm);
    write_array(f, "Iris__Band_Lo", n, s->bands->lo_nm);
    write_array(f, "Iris__Band_Hi", n, s->bands->hi_nm);
    if (write_band_bows(f, s) != 0)
        return -1;
    fprintf(f, "#declare Iris__Phase_Df3_Voxels = %d;\n", s->layout->nvox);
    fprintf(f, "#declare Iris__Phase_Deg_Per_Voxel = %.10g;\n", s->layout->voxel_deg);
    fprintf(f, "// Bands weighing most in sRGB R, G and B: a plain RGB render uses these three.\n");
    fprintf(f, "#declare Iris__Preview_Band = array[3] {%d, %d, %d};\n", s->up->preview[0],
            s->up->preview[1], s->up->preview[2]);
    if (write_efficiencies(f, s) || write_pass_encoding(f, s))
        return -1;
    write_water(f, s);
    write_sunlight(f, s);
    write_gamma_probe_names(f); /* also here, for an iris.inc that does not read iris_gamma.inc */
    write_names(f, "Iris__Band_Include", n, ".inc");
    write_names(f, "Iris__Band_Df3", n, ".df3");
    fprintf(f, "// The same of the light polarized along the bow (phase_s / 2) and across it (phase_p / 2),\n"
               "// on the same scale: they add up to the light.\n");
    write_names(f, "Iris__Band_Df3_S", n, "_s.df3");
    write_names(f, "Iris__Band_Df3_P", n, "_p.df3");
    guard_close(f, "Iris__Bands");
    return 0;
}

typedef int (*WriteFn)(FILE *f, const TableSet *s, int band);

static int stage(OutDir *d, const char *name, WriteFn fn, const TableSet *s, int band,
                 char *err, size_t errlen)
{
    FILE *f = outdir_open(d, name);
    int made = f ? fn(f, s, band) : 0;
    if (!f || outdir_close(f) != 0) {
        snprintf(err, errlen, "cannot write '%s' in '%s': %s", name, d->out, strerror(errno));
        return -1;
    }
    if (made != 0) {
        snprintf(err, errlen, "out of memory writing '%s'", name);
        return -1;
    }
    return 0;
}

static int csv_fn(FILE *f, const TableSet *s, int band) { (void)band; write_csv(f, s); return 0; }
static int bands_fn(FILE *f, const TableSet *s, int band) { (void)band; write_bands_csv(f, s); return 0; }
static int compose_fn(FILE *f, const TableSet *s, int band) { (void)band; write_compose_csv(f, s); return 0; }
static int phi_fn(FILE *f, const TableSet *s, int band) { (void)band; write_phi_csv(f, s); return 0; }
static int master_fn(FILE *f, const TableSet *s, int band) { (void)band; return write_master_inc(f, s); }
static int df3_fn(FILE *f, const TableSet *s, int band) { write_df3(f, s, band, 2); return 0; }
static int df3_s_fn(FILE *f, const TableSet *s, int band) { write_df3(f, s, band, 0); return 0; }
static int df3_p_fn(FILE *f, const TableSet *s, int band) { write_df3(f, s, band, 1); return 0; }
static int band_inc_fn(FILE *f, const TableSet *s, int band) { write_band_inc(f, s, band); return 0; }
static int probe_fn(FILE *f, const TableSet *s, int band) { (void)s; (void)band; write_gamma_probe(f); return 0; }
static int probe_inc_fn(FILE *f, const TableSet *s, int band) { (void)s; (void)band; write_gamma_probe_names(f); return 0; }
static int probe_png_fn(FILE *f, const TableSet *s, int band) { (void)s; (void)band; write_gamma_probe_png(f); return 0; }
static int probe_tga_fn(FILE *f, const TableSet *s, int band) { (void)s; (void)band; write_gamma_probe_tga(f); return 0; }
static int atmosphere_fn(FILE *f, const TableSet *s, int band) { (void)band; sunlight_write(f, s->atmosphere); return 0; }

int tables_write_all(const TableSet *s, OutDir *d, char *err, size_t errlen)
{
    char name[64];
    for (int k = 0; k < s->bands->count; k++) {
        band_name(name, sizeof name, k, "df3");
        if (stage(d, name, df3_fn, s, k, err, errlen))
            return -1;
        band_name(name, sizeof name, k, "df3");
        memcpy(strrchr(name, '.'), "_s.df3", 7);
        if (stage(d, name, df3_s_fn, s, k, err, errlen))
            return -1;
        memcpy(strrchr(name, '_'), "_p.df3", 7);
        if (stage(d, name, df3_p_fn, s, k, err, errlen))
            return -1;
        band_name(name, sizeof name, k, "inc");
        if (stage(d, name, band_inc_fn, s, k, err, errlen))
            return -1;
    }
    if (stage(d, "droplet.csv", csv_fn, s, 0, err, errlen) ||
        stage(d, "bands.csv", bands_fn, s, 0, err, errlen) ||
        stage(d, "compose.csv", compose_fn, s, 0, err, errlen) ||
        stage(d, IRIS_GAMMA_PROBE, probe_fn, s, 0, err, errlen) ||
        stage(d, IRIS_GAMMA_PROBE_PNG, probe_png_fn, s, 0, err, errlen) ||
        stage(d, "iris_gamma.inc", probe_inc_fn, s, 0, err, errlen) ||
        stage(d, IRIS_GAMMA_PROBE_TGA, probe_tga_fn, s, 0, err, errlen) ||
        stage(d, "atmosphere.csv", atmosphere_fn, s, 0, err, errlen) ||
        (s->phi && stage(d, "droplet_phi.csv", phi_fn, s, 0, err, errlen)) ||
        stage(d, "iris_bands.inc", master_fn, s, 0, err, errlen)) /* last: the set's seal */
        return -1;
    return 0;
}
