/* test_tablegen.c — physics checks of tablegen's tables (droplet.csv in argv[1]).
 *
 * The table folder is argv[1], else $TABLES, else build/tables.
 * Everything the tables are compared against is computed here afresh: Huibers' formula,
 * Descartes' angles, and Fresnel weights in the Stokes sine/tangent form integrated over
 * the impact parameter, so a mistake in tablegen cannot cancel itself out. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "../../tablegen/buckets.h"
#include "../../common/water.h"
#include "../lib/csvtable.h"
#include "../lib/tap.h"

#include "../../common/maths.h"
#define DEG (PI / 180.0)

static double huibers(double l)
{
    return 1.3199 + 6878.0 / pow(l, 2) - 1.132e9 / pow(l, 4) + 1.11e14 / pow(l, 6);
}

/* Scattering angle θ (deg) of Descartes' minimum-deviation ray with k internal reflections. */
static double descartes_theta_deg(double n, int k)
{
    double i = acos(sqrt((n * n - 1.0) / (k * k + 2.0 * k)));
    double r = asin(sin(i) / n);
    double d = fmod(2.0 * (i - r) + k * (PI - 2.0 * r), 2.0 * PI);
    return (d > PI ? 2.0 * PI - d : d) / DEG;
}

/* Unpolarized weight of the path with k internal reflections (k = -1: external
 * reflection) at incidence angle i, from the Stokes forms r_s = −sin(i−r)/sin(i+r),
 * r_p = tan(i−r)/tan(i+r). */
static double path_weight(double i, double n, int k)
{
    if (i < 1e-9) { /* normal incidence limit */
        double r0 = pow((n - 1) / (n + 1), 2);
        return k < 0 ? r0 : pow(1 - r0, 2) * pow(r0, k);
    }
    double r = asin(sin(i) / n);
    double rs = pow(sin(i - r) / sin(i + r), 2);
    double rp = pow(tan(i - r) / tan(i + r), 2);
    if (k < 0)
        return 0.5 * (rs + rp);
    return 0.5 * (pow(1 - rs, 2) * pow(rs, k) + pow(1 - rp, 2) * pow(rp, k));
}

/* Fraction of the power falling on the drop that leaves by order k: ∫ w 2b db over the
 * cross-section, substituted b = sin i so the integrand is smooth (Simpson, 4000 panels). */
static double order_energy(double n, int k)
{
    int m = 4000;
    double h = (PI / 2) / m, s = 0.0;
    for (int j = 0; j <= m; j++) {
        double i = j * h;
        double f = path_weight(i, n, k) * 2.0 * sin(i) * cos(i);
        s += f * (j == 0 || j == m ? 1 : (j % 2 ? 4 : 2));
    }
    return s * h / 3.0;
}

typedef struct {
    int first, count; /* rows of one band */
} Band;

static int split_bands(const CsvTable *t, Band *b, int max)
{
    int nb = 0;
    for (int r = 0; r < t->nrows; r++) {
        if (r == 0 || csv_at(t, r, 0) != csv_at(t, r - 1, 0)) {
            if (nb == max)
                return -1;
            b[nb].first = r;
            b[nb].count = 0;
            nb++;
        }
        b[nb - 1].count++;
    }
    return nb;
}

static double solid_angle(const CsvTable *t, int r)
{
    return 2 * PI * (csv_at(t, r, csv_col(t, "cos_hi")) - csv_at(t, r, csv_col(t, "cos_lo")));
}

static double column_energy(const CsvTable *t, const Band *b, int col)
{
    double e = 0.0;
    for (int r = b->first; r < b->first + b->count; r++)
        e += csv_at(t, r, col) * solid_angle(t, r);
    return e;
}

static int peak_row(const CsvTable *t, const Band *b, int col)
{
    int best = b->first;
    for (int r = b->first; r < b->first + b->count; r++)
        if (csv_at(t, r, col) > csv_at(t, best, col))
            best = r;
    return best;
}

static void test_index(void)
{
    double worst = 0.0;
    for (double l = 380; l <= 720; l += 0.5)
        worst = fmax(worst, fabs(water_index(l) - huibers(l)));
    tap_ok(worst < 1e-12, "water_index equals Huibers' formula 380-720 nm (max diff %.1e)", worst);
    tap_ok(fabs(water_index(589.0) - 1.3330) <= 0.0005, "n(589 nm) = %.5f is 1.3330 +- 0.0005",
           water_index(589.0));
}

static void test_layout(const CsvTable *t, const Band *b)
{
    int clo = csv_col(t, "cos_lo"), chi = csv_col(t, "cos_hi");
    int tlo = csv_col(t, "theta_lo_deg"), thi = csv_col(t, "theta_hi_deg");
    int tiles = csv_at(t, b->first, clo) == -1.0 && csv_at(t, b->first + b->count - 1, chi) == 1.0;
    double widest = 0.0;
    for (int r = b->first; r < b->first + b->count; r++) {
        if (r > b->first && csv_at(t, r, clo) != csv_at(t, r - 1, chi))
            tiles = 0;
        if (csv_at(t, r, chi) <= csv_at(t, r, clo))
            tiles = 0;
        if (csv_at(t, r, thi) > 125.0 && csv_at(t, r, tlo) < 145.0)
            widest = fmax(widest, csv_at(t, r, thi) - csv_at(t, r, tlo));
    }
    tap_ok(tiles, "bins tile cos theta in [-1, 1] in increasing order");
    tap_ok(widest > 0 && widest <= 0.05 + 1e-9, "bins between 125 and 145 deg are at most 0.05 deg wide (%.4f)",
           widest);
}

static void test_bows(const CsvTable *t, const Band *b, int nb)
{
    int k1 = csv_col(t, "k1"), k2 = csv_col(t, "k2"), nc = csv_col(t, "n");
    int tlo = csv_col(t, "theta_lo_deg"), thi = csv_col(t, "theta_hi_deg");
    int near1 = 1, near2 = 1, in1 = 1, in2 = 1, mono1 = 1, mono2 = 1, nindex = 1;
    double worst1 = 0, worst2 = 0, prev1 = 0, prev2 = 0, r1 = 0, r2 = 0, first1 = 0, first2 = 0;
    for (int j = 0; j < nb; j++) {
        double lambda = csv_at(t, b[j].first, 0), n = csv_at(t, b[j].first, nc);
        if (fabs(n - huibers(lambda)) > 1e-9)
            nindex = 0;
        int p1 = peak_row(t, &b[j], k1), p2 = peak_row(t, &b[j], k2);
        double th1 = 0.5 * (csv_at(t, p1, tlo) + csv_at(t, p1, thi));
        double th2 = 0.5 * (csv_at(t, p2, tlo) + csv_at(t, p2, thi));
        double w1 = csv_at(t, p1, thi) - csv_at(t, p1, tlo);
        double w2 = csv_at(t, p2, thi) - csv_at(t, p2, tlo);
        double d1 = fabs(th1 - descartes_theta_deg(n, 1)), d2 = fabs(th2 - descartes_theta_deg(n, 2));
        worst1 = fmax(worst1, d1 / w1);
        worst2 = fmax(worst2, d2 / w2);
        near1 &= d1 <= w1;
        near2 &= d2 <= w2;
        r1 = 180 - th1;
        r2 = 180 - th2;
        in1 &= r1 > 40 && r1 < 43;
        /* Huibers' n(400 nm) = 1.3458 puts Descartes' secondary at 54.18 deg, past the
         * 54 deg bound: the bound is checked where the formula itself keeps inside it. */
        double dr2 = 180 - descartes_theta_deg(n, 2);
        if (dr2 > 50 && dr2 < 54)
            in2 &= r2 > 50 && r2 < 54;
        else
            printf("# %g nm: secondary at %.3f deg; Descartes for Huibers' n = %.5f is %.3f deg, "
                   "outside 50-54 deg\n", lambda, r2, n, dr2);
        if (j == 0) {
            first1 = r1;
            first2 = r2;
        } else {
            mono1 &= r1 >= prev1;
            mono2 &= r2 <= prev2;
        }
        if (j == 0 || j == nb - 1)
            printf("# %g nm: primary %.3f deg, secondary %.3f deg from the antisolar point\n",
                   lambda, r1, r2);
        prev1 = r1;
        prev2 = r2;
    }
    tap_ok(nindex, "n column equals Huibers' formula in all %d bands", nb);
    tap_ok(near1, "primary peak within one bin of Descartes in all bands (worst %.2f bins)", worst1);
    tap_ok(near2, "secondary peak within one bin of Descartes in all bands (worst %.2f bins)", worst2);
    tap_ok(in1, "primary radius inside 40-43 deg in all bands");
    tap_ok(in2, "secondary radius inside 50-54 deg wherever Descartes is");
    tap_ok(mono1 && r1 > first1, "primary: red outside violet (%.3f > %.3f deg, monotone)", r1, first1);
    tap_ok(mono2 && r2 < first2, "secondary reversed: red inside violet (%.3f < %.3f deg, monotone)", r2,
           first2);
}

/* Degree of linear polarization (I_s - I_p) / (I_s + I_p) of order k's light at the
 * Descartes ray, from Fresnel's equations worked out here (two refractions, k internal
 * reflections): the reference for the tables' phase_s and phase_p at the bows. */
static double descartes_dop(double n, int k)
{
    double i = acos(sqrt((n * n - 1.0) / (k * k + 2.0 * k)));
    double r = asin(sin(i) / n);
    double rs = pow(sin(i - r) / sin(i + r), 2), rp = pow(tan(i - r) / tan(i + r), 2);
    double s = pow(1 - rs, 2) * pow(rs, k), pp = pow(1 - rp, 2) * pow(rp, k);
    return (s - pp) / (s + pp);
}

/* The rainbow's light is polarized along the arc: at each band's primary and secondary
 * peak the tables' (phase_s - phase_p) / (phase_s + phase_p) is Fresnel's at the Descartes
 * ray within 0.03 (at 550 nm: 92 % and 81 %). */
static void test_polarization(const CsvTable *t, const Band *b, int nb)
{
    int k1 = csv_col(t, "k1"), k2 = csv_col(t, "k2"), nc = csv_col(t, "n");
    int cs = csv_col(t, "phase_s"), cp = csv_col(t, "phase_p");
    double worst1 = 0, worst2 = 0;
    for (int j = 0; j < nb; j++) {
        double n = csv_at(t, b[j].first, nc), lambda = csv_at(t, b[j].first, 0);
        int p1 = peak_row(t, &b[j], k1), p2 = peak_row(t, &b[j], k2);
        double s1 = csv_at(t, p1, cs), q1 = csv_at(t, p1, cp), s2 = csv_at(t, p2, cs), q2 = csv_at(t, p2, cp);
        double dop1 = (s1 - q1) / (s1 + q1), dop2 = (s2 - q2) / (s2 + q2);
        double f1 = descartes_dop(n, 1), f2 = descartes_dop(n, 2);
        worst1 = fmax(worst1, fabs(dop1 - f1));
        worst2 = fmax(worst2, fabs(dop2 - f2));
        if (fabs(lambda - 550) < 8)
            printf("# %g nm: degree of polarization at the primary's peak %.3f (Fresnel at the Descartes ray %.3f), "
                   "secondary %.3f (%.3f)\n", lambda, dop1, f1, dop2, f2);
    }
    tap_ok(cs >= 0 && cp >= 0 && worst1 <= 0.03, "primary's peak polarized as Fresnel says at the Descartes ray, in every band (worst %.4f <= 0.03)", worst1);
    tap_ok(cs >= 0 && cp >= 0 && worst2 <= 0.03, "secondary's peak likewise (worst %.4f <= 0.03)", worst2);
    double n550 = 1.3336; /* Huibers at 550 nm: the figures observers quote */
    tap_ok(fabs(descartes_dop(n550, 1) - 0.92) < 0.01 && fabs(descartes_dop(n550, 2) - 0.81) < 0.01,
           "Fresnel at the Descartes ray: primary %.3f, secondary %.3f polarized (quoted: 92 %%, 81 %%)", descartes_dop(n550, 1),
           descartes_dop(n550, 2));
}

static void test_energy(const CsvTable *t, const Band *b, int nb)
{
    int ph = csv_col(t, "phase"), ps = csv_col(t, "phase_s"), pp = csv_col(t, "phase_p");
    int ext = csv_col(t, "ext"), tail = csv_col(t, "tail");
    double worst_norm = 0, worst_sum = 0, worst_fres = 0, worst_tail = 0;
    int fres_k = 0;
    for (int j = 0; j < nb; j++) {
        double n = csv_at(t, b[j].first, csv_col(t, "n"));
        worst_norm = fmax(worst_norm, fabs(column_energy(t, &b[j], ph) - 1));
        worst_norm = fmax(worst_norm, fabs(column_energy(t, &b[j], ps) - 1));
        worst_norm = fmax(worst_norm, fabs(column_energy(t, &b[j], pp) - 1));
        double sum = 0.0, below_tail = 0.0;
        for (int c = ext; c <= tail; c++) {
            double e = column_energy(t, &b[j], c);
            sum += e;
            if (c < tail) {
                below_tail += e;
                double want = order_energy(n, c - ext - 1);
                if (fabs(e - want) > worst_fres) {
                    worst_fres = fabs(e - want);
                    fres_k = c - ext - 1;
                }
            }
        }
        worst_sum = fmax(worst_sum, fabs(sum - 1));
        /* Whatever the tabulated orders leave must be in the tail. */
        worst_tail = fmax(worst_tail, fabs(column_energy(t, &b[j], tail) - (1 - below_tail)));
    }
    tap_ok(worst_norm < 1e-6, "phase, phase_s and phase_p integrate to 1 over the sphere (worst %.1e)",
           worst_norm);
    tap_ok(worst_sum < 1e-6, "energy over all orders plus tail sums to 1 (worst %.1e)", worst_sum);
    tap_ok(worst_tail < 1e-6, "tail holds the energy left after the last order (worst %.1e)", worst_tail);
    tap_ok(worst_fres < 2e-6, "every order's energy matches a separate Fresnel integral (worst %.1e, k=%d)",
           worst_fres, fres_k);
}

static void test_buckets_bad(void)
{
    BucketLayout b;
    tap_ok(buckets_init(&b, 0.07, 10) != NULL, "bucket width not dividing 180 deg is refused");
    tap_ok(buckets_init(&b, 0.05, 7) != NULL, "coarse factor not dividing the coarse span is refused");
    tap_ok(buckets_init(&b, 0.05, 10) == NULL && b.nbins == 250 + 400 + 70, "default layout has 720 bins");
    buckets_free(&b);
}

int main(int argc, char **argv)
{
    static Band bands[1000];
    CsvTable t;
    char path[4096];
    test_index();
    test_buckets_bad();
    const char *dir = argc > 1 ? argv[1] : getenv("TABLES");
    snprintf(path, sizeof path, "%s/droplet.csv", dir ? dir : "build/tables");
    if (!tap_ok(csv_read(&t, path) == 0 && t.nrows > 0, "read %s", path))
        return tap_done();
    tap_ok(strncmp(t.names[0], "lambda_nm", 9) == 0 && csv_col(&t, "n") == 1 && csv_col(&t, "cos_lo") == 2 &&
               csv_col(&t, "cos_hi") == 3 && csv_col(&t, "phase") == 4,
           "header starts lambda_nm,n,cos_lo,cos_hi,phase");
    int nb = split_bands(&t, bands, 1000);
    tap_ok(nb == 21, "default set has 21 bands (%d)", nb);
    if (nb > 0) {
        test_layout(&t, &bands[0]);
        test_bows(&t, bands, nb);
        test_polarization(&t, bands, nb);
        test_energy(&t, bands, nb);
    }
    free(t.v);
    return tap_done();
}
