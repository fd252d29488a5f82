/* cie.c — CIE tables, band integrals and the sRGB matrix. */
#define _POSIX_C_SOURCE 200809L
#include "cie.h"
#include "fail.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


static int parse_stream(CieTable *t, FILE *f, const char *path, int ncomp, char *err, size_t errlen);

int cie_load(CieTable *t, const char *path, int ncomp, char *err, size_t errlen)
{
    memset(t, 0, sizeof *t);
    FILE *f = fopen(path, "r");
    if (!f) {
        snprintf(err, errlen, "cannot read '%s': %s", path, strerror(errno));
        return -1;
    }
    return parse_stream(t, f, path, ncomp, err, errlen);
}

int cie_parse(CieTable *t, const char *text, size_t len, int ncomp, char *err, size_t errlen)
{
    memset(t, 0, sizeof *t);
    FILE *f = len ? fmemopen((void *)text, len, "r") : NULL;
    if (!f) {
        snprintf(err, errlen, "empty table");
        return -1;
    }
    return parse_stream(t, f, "(memory)", ncomp, err, errlen);
}

/* Reads and closes f. */
static int parse_stream(CieTable *t, FILE *f, const char *path, int ncomp, char *err, size_t errlen)
{
    char line[512];
    int cap = 0, lineno = 1, rc = 0;
    if (!fgets(line, sizeof line, f))
        rc = fail_at_line(err, errlen, path, lineno, "empty file");
    while (!rc && fgets(line, sizeof line, f)) {
        lineno++;
        char *p = line, *end;
        double w = strtod(p, &end);
        if (end == p) {
            rc = fail_at_line(err, errlen, path, lineno, "row does not start with a wavelength");
            break;
        }
        if (t->n == 0)
            t->lambda0_nm = w;
        else if (fabs(w - (t->lambda0_nm + t->n)) > 1e-9) {
            rc = fail_at_line(err, errlen, path, lineno, "wavelengths are not in 1 nm steps");
            break;
        }
        if (t->n == cap) {
            cap = cap ? 2 * cap : 512;
            double *v = realloc(t->v, sizeof(double) * (size_t)cap * (size_t)ncomp);
            if (!v) {
                rc = fail_at_line(err, errlen, path, lineno, "out of memory");
                break;
            }
            t->v = v;
        }
        for (int c = 0; c < ncomp; c++) {
            p = end;
            if (*p != ',') {
                rc = fail_at_line(err, errlen, path, lineno, "too few columns");
                break;
            }
            double x = strtod(p + 1, &end);
            if (end == p + 1 || !isfinite(x)) {
                rc = fail_at_line(err, errlen, path, lineno, "a value is not a number");
                break;
            }
            t->v[(size_t)t->n * (size_t)ncomp + (size_t)c] = x;
        }
        t->n++;
    }
    fclose(f);
    t->ncomp = ncomp;
    if (!rc && t->n < 2)
        rc = fail_at_line(err, errlen, path, lineno, "fewer than two rows");
    if (rc)
        cie_free(t);
    return rc;
}

int cie_illuminant_e(CieTable *t, const CieTable *like)
{
    memset(t, 0, sizeof *t);
    t->v = malloc(sizeof(double) * (size_t)like->n);
    if (!t->v)
        return -1;
    t->n = like->n;
    t->ncomp = 1;
    t->lambda0_nm = like->lambda0_nm;
    for (int k = 0; k < t->n; k++)
        t->v[k] = 1.0;
    return 0;
}

void cie_free(CieTable *t)
{
    free(t->v);
    memset(t, 0, sizeof *t);
}

/* Linear interpolation of component c at wavelength l (inside the table). */
static double at(const CieTable *t, int c, double l)
{
    double x = l - t->lambda0_nm;
    int k = (int)floor(x);
    if (k >= t->n - 1)
        k = t->n - 2;
    if (k < 0)
        k = 0;
    double f = x - k;
    const double *v = t->v + (size_t)k * (size_t)t->ncomp + (size_t)c;
    return v[0] * (1.0 - f) + v[t->ncomp] * f;
}

void cie_band_xyz(const CieTable *cmf, const CieTable *illum, double lo_nm, double hi_nm,
                  double xyz[3])
{
    for (int c = 0; c < 3; c++) {
        double s = 0.0, l0 = lo_nm, f0 = at(cmf, c, lo_nm) * at(illum, 0, lo_nm);
        while (l0 < hi_nm) {
            double l1 = fmin(floor(l0) + 1.0, hi_nm);
            double f1 = at(cmf, c, l1) * at(illum, 0, l1);
            s += 0.5 * (f0 + f1) * (l1 - l0);
            l0 = l1;
            f0 = f1;
        }
        xyz[c] = s;
    }
}

static int covers(const CieTable *t, double lo, double hi)
{
    return lo >= t->lambda0_nm && hi <= t->lambda0_nm + (t->n - 1);
}

int cie_band_weights(const CieTable *cmf, const CieTable *illum, const BandSet *bands,
                     double (*weights)[3])
{
    double lo = bands->lo_nm[0], hi = bands->hi_nm[bands->count - 1];
    if (!covers(cmf, lo, hi) || !covers(illum, lo, hi))
        return -1;
    double y = 0.0;
    for (int k = 0; k < bands->count; k++) {
        cie_band_xyz(cmf, illum, bands->lo_nm[k], bands->hi_nm[k], weights[k]);
        y += weights[k][1];
    }
    for (int k = 0; k < bands->count; k++)
        for (int c = 0; c < 3; c++)
            weights[k][c] /= y;
    return 0;
}

static void invert3(const double a[3][3], double m[3][3])
{
    double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                 a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                 a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) {
            int r1 = (c + 1) % 3, r2 = (c + 2) % 3, c1 = (r + 1) % 3, c2 = (r + 2) % 3;
            m[r][c] = (a[r1][c1] * a[r2][c2] - a[r1][c2] * a[r2][c1]) / det;
        }
}

const double cie_srgb_primaries[3][2] = { { 0.64, 0.33 }, { 0.30, 0.60 }, { 0.15, 0.06 } };

void cie_srgb_matrix(const double white_xyz[3], double m[3][3])
{
    const double (*prim)[2] = cie_srgb_primaries;
    double p[3][3], pinv[3][3], s[3], rgb_to_xyz[3][3];
    for (int c = 0; c < 3; c++) { /* columns: XYZ of each primary at Y = 1 */
        p[0][c] = prim[c][0] / prim[c][1];
        p[1][c] = 1.0;
        p[2][c] = (1.0 - prim[c][0] - prim[c][1]) / prim[c][1];
    }
    invert3(p, pinv);
    for (int r = 0; r < 3; r++)
        s[r] = pinv[r][0] * white_xyz[0] + pinv[r][1] * white_xyz[1] + pinv[r][2] * white_xyz[2];
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            rgb_to_xyz[r][c] = p[r][c] * s[c];
    invert3(rgb_to_xyz, m);
}
