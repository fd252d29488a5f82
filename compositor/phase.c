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
    int k = 0, bin = 0, cap = 0, lineno = 1, rc = 0;
    const char *line = text + len;
    for (; *line && !rc; line += len) {
        line += strspn(line, "\r\n");
        lineno++;
        len = strcspn(line, "\r\n");
        if (len == 0)
            continue;
        double lam, p, th_lo, th_hi;
        if (csv_field_value(line, len, cl, &lam) || csv_field_value(line, len, cp, &p) ||
            csv_field_value(line, len, clo, &th_lo) || csv_field_value(line, len, chi, &th_hi)) {
            rc = fail_at_line(err, errlen, "droplet.csv", lineno, "a field is missing or not a number");
            break;
        }
        if (k < b->count && fabs(lam - b->lambda_nm[k]) > 1e-6 && bin > 0) {
            if (k == 0 && !(ps->p = realloc(ps->p, sizeof(double) * (size_t)ps->nbins * b->count))) {
                rc = fail_at_line(err, errlen, "droplet.csv", lineno, "out of memory");
                break;
            }
            if (k > 0 && bin != ps->nbins) {
                rc = fail_at_line(err, errlen, "droplet.csv", lineno, "a band has fewer bins than the first");
                break;
            }
            k++;
            bin = 0;
        }
        double a_lo = 180.0 - th_hi, a_hi = 180.0 - th_lo;
        if (k >= b->count || fabs(lam - b->lambda_nm[k]) > 1e-6) {
            rc = fail_at_line(err, errlen, "droplet.csv", lineno, "its bands are not those of bands.csv, in order");
            break;
        }
        if (!(p >= 0) || !(a_hi > a_lo) || (bin == 0 && fabs(a_lo) > 1e-9) ||
            (bin > 0 && k == 0 && fabs(a_lo - ps->edge[bin]) > 1e-9)) {
            rc = fail_at_line(err, errlen, "droplet.csv", lineno, "bins do not run from 180 to 0 deg without gaps, or p < 0");
            break;
        }
        int r = add_row(ps, k, bin, a_lo, a_hi, p, &cap);
        if (r == -1)
            rc = fail_at_line(err, errlen, "droplet.csv", lineno, "out of memory");
        else if (r == -2)
            rc = fail_at_line(err, errlen, "droplet.csv", lineno, "bands have different bins (the compositor needs one layout)");
        bin++;
    }
    if (!rc && (k != b->count - 1 || bin != ps->nbins || ps->nbins == 0 ||
                fabs(ps->edge[ps->nbins] - 180.0) > 1e-9))
        rc = fail_at_line(err, errlen, "droplet.csv", lineno, "fewer bands or bins than bands.csv needs (0..180 deg in every band)");
    if (!rc && b->count == 1 && !(ps->p = realloc(ps->p, sizeof(double) * (size_t)ps->nbins)))
        rc = fail_at_line(err, errlen, "droplet.csv", lineno, "out of memory");
    if (!rc && phase_integrate(ps) != 0)
        rc = fail_at_line(err, errlen, "droplet.csv", lineno, "out of memory");
    if (rc)
        phase_free(ps);
    return rc;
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
