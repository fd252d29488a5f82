/* phase.c — droplet.csv as running integrals in α, and pixel means of p (see phase.h).
 * Outside 0..180° p is continued as an even function about each end, as α folds there:
 * a pixel across the antisolar point sees α on both sides of 0 as the same angles. */
#include "phase.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csv.h"

void phase_free(PhaseSet *ps)
{
    free(ps->edge);
    free(ps->p);
    free(ps->c1);
    free(ps->c2);
    memset(ps, 0, sizeof *ps);
}

/* Rows of band k: bins in increasing α; band 0 sets the edges, the others must share them. */
static int add_row(PhaseSet *ps, int k, int bin, double a_lo, double a_hi, double p, int *cap)
{
    if (k == 0) {
        if (bin + 2 > *cap) {
            int c = *cap ? 2 * *cap : 1024;
            double *e = realloc(ps->edge, sizeof(double) * (size_t)c), *q;
            if (!e)
                return -1;
            ps->edge = e;
            if (!(q = realloc(ps->p, sizeof(double) * (size_t)c)))
                return -1;
            ps->p = q;
            *cap = c;
        }
        if (bin == 0)
            ps->edge[0] = a_lo;
        ps->edge[bin + 1] = a_hi;
        ps->p[bin] = p;
        ps->nbins = bin + 1;
        return 0;
    }
    if (bin >= ps->nbins || fabs(ps->edge[bin] - a_lo) > 1e-9 || fabs(ps->edge[bin + 1] - a_hi) > 1e-9)
        return -2;
    ps->p[(size_t)k * ps->nbins + bin] = p;
    return 0;
}

int phase_integrate(PhaseSet *ps)
{
    size_t ne = (size_t)ps->nbins + 1;
    ps->c1 = malloc(sizeof(double) * ne * (size_t)ps->nbands);
    ps->c2 = malloc(sizeof(double) * ne * (size_t)ps->nbands);
    if (!ps->c1 || !ps->c2)
        return -1;
    for (int k = 0; k < ps->nbands; k++) {
        double *c1 = ps->c1 + k * ne, *c2 = ps->c2 + k * ne;
        const double *p = ps->p + (size_t)k * ps->nbins;
        c1[0] = c2[0] = 0.0;
        for (int i = 0; i < ps->nbins; i++) {
            double w = ps->edge[i + 1] - ps->edge[i];
            c1[i + 1] = c1[i] + p[i] * w;
            c2[i + 1] = c2[i] + c1[i] * w + 0.5 * p[i] * w * w;
        }
    }
    return 0;
}

/* Where droplet.csv's rows are while its rows are read: band k, bin bin of it. */
typedef struct {
    PhaseSet *ps;
    const BandSet *b;
    int k, bin, cap;
} PhaseRows;

/* One row: λ, p and its θ bin (deg). NULL, or why the row cannot be taken. */
static const char *phase_row(PhaseRows *r, double lam, double p, double th_lo, double th_hi)
{
    PhaseSet *ps = r->ps;
    const BandSet *b = r->b;
    if (r->k < b->count && fabs(lam - b->lambda_nm[r->k]) > 1e-6 && r->bin > 0) {
        if (r->k == 0 && !(ps->p = realloc(ps->p, sizeof(double) * (size_t)ps->nbins * b->count)))
            return "out of memory";
        if (r->k > 0 && r->bin != ps->nbins)
            return "a band has fewer bins than the first";
        r->k++;
        r->bin = 0;
    }
    double a_lo = 180.0 - th_hi, a_hi = 180.0 - th_lo;
    if (r->k >= b->count || fabs(lam - b->lambda_nm[r->k]) > 1e-6)
        return "its bands are not those of bands.csv, in order";
    if (!(p >= 0) || !(a_hi > a_lo) || (r->bin == 0 && fabs(a_lo) > 1e-9) ||
        (r->bin > 0 && r->k == 0 && fabs(a_lo - ps->edge[r->bin]) > 1e-9))
        return "bins do not run from 180 to 0 deg without gaps, or p < 0";
    int rc = add_row(ps, r->k, r->bin, a_lo, a_hi, p, &r->cap);
    r->bin++;
    if (rc == -1)
        return "out of memory";
    if (rc == -2)
        return "bands have different bins (the compositor needs one layout)";
    return NULL;
}

/* After the last row: every band there, with every bin; then the running integrals. NULL,
 * or why not. */
static const char *phase_rows_end(PhaseRows *r)
{
    PhaseSet *ps = r->ps;
    const BandSet *b = r->b;
    if (r->k != b->count - 1 || r->bin != ps->nbins || ps->nbins == 0 || fabs(ps->edge[ps->nbins] - 180.0) > 1e-9)
        return "fewer bands or bins than bands.csv needs (0..180 deg in every band)";
    if (b->count == 1 && !(ps->p = realloc(ps->p, sizeof(double) * (size_t)ps->nbins)))
        return "out of memory";
    if (phase_integrate(ps) != 0)
        return "out of memory";
    return NULL;
}

int phase_parse_column(const char *text, const BandSet *b, const char *column, PhaseSet *ps, char *err,
                       size_t errlen)
{
    memset(ps, 0, sizeof *ps);
    size_t len = strcspn(text, "\r\n");
    int cl = csv_field_index(text, len, "lambda_nm"), cp = csv_field_index(text, len, column);
    int clo = csv_field_index(text, len, "theta_lo_deg"), chi = csv_field_index(text, len, "theta_hi_deg");
    if (cl < 0 || cp < 0 || clo < 0 || chi < 0) {
        char why[160];
        snprintf(why, sizeof why, "header lacks lambda_nm,%.40s,theta_lo_deg,theta_hi_deg", column);
        return fail_at_line(err, errlen, "droplet.csv", 1, why);
    }
    ps->nbands = b->count;
    PhaseRows rows = { ps, b, 0, 0, 0 };
    int lineno = 1;
    const char *why = NULL;
    for (const char *line = text + len; *line && !why; line += len) {
        line += strspn(line, "\r\n");
        lineno++;
        len = strcspn(line, "\r\n");
        if (len == 0)
            continue;
        double lam, p, th_lo, th_hi;
        if (csv_field_value(line, len, cl, &lam) || csv_field_value(line, len, cp, &p) ||
            csv_field_value(line, len, clo, &th_lo) || csv_field_value(line, len, chi, &th_hi))
            why = "a field is missing or not a number";
        else
            why = phase_row(&rows, lam, p, th_lo, th_hi);
    }
    if (!why)
        why = phase_rows_end(&rows);
    if (!why)
        return 0;
    phase_free(ps);
    return fail_at_line(err, errlen, "droplet.csv", lineno, why);
}

int phase_parse(const char *text, const BandSet *b, PhaseSet *ps, char *err, size_t errlen)
{
    return phase_parse_column(text, b, "phase", ps, err, errlen);
}

/* The bin holding α (0 ≤ α ≤ 180). */
static int find_bin(const PhaseSet *ps, double a)
{
    int lo = 0, hi = ps->nbins - 1;
    while (lo < hi) {
        int mid = (lo + hi + 1) / 2;
        if (ps->edge[mid] <= a)
            lo = mid;
        else
            hi = mid - 1;
    }
    return lo;
}

/* A point where C1 and C2 are wanted: α folded into 0..180, with its bin. */
typedef struct {
    double a;
    int bin, side; /* side: -1 below 0, 0 inside, +1 above 180 */
} Probe;

static Probe probe(const PhaseSet *ps, double a)
{
    Probe q = { a, 0, 0 };
    if (a < 0) {
        q.a = fmin(-a, 180.0);
        q.side = -1;
    } else if (a > 180) {
        q.a = fmax(360.0 - a, 0.0);
        q.side = 1;
    }
    q.bin = find_bin(ps, q.a);
    return q;
}

static void at(const PhaseSet *ps, int k, const Probe *q, double *c1, double *c2)
{
    size_t ne = (size_t)ps->nbins + 1;
    const double *C1 = ps->c1 + k * ne, *C2 = ps->c2 + k * ne;
    double d = q->a - ps->edge[q->bin], p = ps->p[(size_t)k * ps->nbins + q->bin];
    double v1 = C1[q->bin] + p * d, v2 = C2[q->bin] + C1[q->bin] * d + 0.5 * p * d * d;
    if (q->side < 0) { /* even continuation about 0: C1(-x) = -C1(x), C2(-x) = C2(x) */
        *c1 = -v1;
        *c2 = v2;
    } else if (q->side > 0) { /* about 180: x = 180 + t, v at 180 - t */
        double t = 180.0 - q->a;
        *c1 = 2.0 * C1[ps->nbins] - v1;
        *c2 = 2.0 * C1[ps->nbins] * t + v2;
    } else {
        *c1 = v1;
        *c2 = v2;
    }
}

void phase_mean(const PhaseSet *ps, double alpha, double wa, double wb, double *out)
{
    double a = fmax(fabs(wa), fabs(wb)), b = fmin(fabs(wa), fabs(wb));
    if (a < 1e-9) { /* a point */
        Probe q = probe(ps, alpha);
        for (int k = 0; k < ps->nbands; k++)
            out[k] = ps->p[(size_t)k * ps->nbins + q.bin];
        return;
    }
    if (b < 1e-4 * a) { /* a box of width a */
        Probe hi = probe(ps, alpha + 0.5 * a), lo = probe(ps, alpha - 0.5 * a);
        for (int k = 0; k < ps->nbands; k++) {
            double h1, h2, l1, l2;
            at(ps, k, &hi, &h1, &h2);
            at(ps, k, &lo, &l1, &l2);
            out[k] = (h1 - l1) / a;
        }
        return;
    }
    /* a trapezoid: the box of width a smeared by one of width b */
    Probe q[4] = { probe(ps, alpha + 0.5 * (a + b)), probe(ps, alpha + 0.5 * (a - b)),
                   probe(ps, alpha - 0.5 * (a - b)), probe(ps, alpha - 0.5 * (a + b)) };
    for (int k = 0; k < ps->nbands; k++) {
        double c1, c2[4];
        for (int i = 0; i < 4; i++)
            at(ps, k, &q[i], &c1, &c2[i]);
        out[k] = (c2[0] - c2[1] - c2[2] + c2[3]) / (a * b);
    }
}
