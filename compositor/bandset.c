/* bandset.c — bands.csv parser: header names the columns, one row per band in order. */
#define _POSIX_C_SOURCE 200809L
#include "bandset.h"
#include "csv.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int grow(BandSet *s, int cap)
{
    double *a = realloc(s->lambda_nm, sizeof(double) * (size_t)cap);
    if (a)
        s->lambda_nm = a;
    double *b = realloc(s->lo_nm, sizeof(double) * (size_t)cap);
    if (b)
        s->lo_nm = b;
    double *c = realloc(s->hi_nm, sizeof(double) * (size_t)cap);
    if (c)
        s->hi_nm = c;
    return a && b && c ? 0 : -1;
}

int bandset_parse(const char *text, BandSet *s, char *err, size_t errlen)
{
    memset(s, 0, sizeof *s);
    const char *line = text;
    size_t len = strcspn(line, "\r\n");
    int ci = csv_field_index(line, len, "index"), cl = csv_field_index(line, len, "lambda_nm");
    int clo = csv_field_index(line, len, "lo_nm"), chi = csv_field_index(line, len, "hi_nm");
    if (ci != 0 || cl < 0 || clo < 0 || chi < 0)
        return fail_at_line(err, errlen, "bands.csv", 1, "header lacks index,lambda_nm,lo_nm,hi_nm");
    int cap = 0, lineno = 1;
    for (line += len; *line; line += len) {
        line += strspn(line, "\r\n");
        lineno++;
        len = strcspn(line, "\r\n");
        if (len == 0)
            continue;
        double idx, lam, lo, hi;
        if (csv_field_value(line, len, ci, &idx) || csv_field_value(line, len, cl, &lam) ||
            csv_field_value(line, len, clo, &lo) || csv_field_value(line, len, chi, &hi)) {
            bands_free(s);
            return fail_at_line(err, errlen, "bands.csv", lineno, "a band field is missing or not a number");
        }
        if (idx != s->count || !(lo < lam && lam < hi) || lo <= 0 ||
            (s->count && fabs(lo - s->hi_nm[s->count - 1]) > 1e-6)) {
            bands_free(s);
            return fail_at_line(err, errlen, "bands.csv", lineno, "bands are not numbered in order with adjoining edges");
        }
        if (s->count == BANDS_MAX) {
            bands_free(s);
            return fail_at_line(err, errlen, "bands.csv", lineno, "more than 1000 bands");
        }
        if (s->count == cap && grow(s, cap = cap ? 2 * cap : 32) != 0) {
            bands_free(s);
            return fail_at_line(err, errlen, "bands.csv", lineno, "out of memory");
        }
        s->lambda_nm[s->count] = lam;
        s->lo_nm[s->count] = lo;
        s->hi_nm[s->count] = hi;
        s->count++;
    }
    if (s->count == 0)
        return fail_at_line(err, errlen, "bands.csv", lineno, "no bands");
    s->step_nm = s->hi_nm[0] - s->lo_nm[0];
    return 0;
}

int bandset_load(const char *path, BandSet *s, char *err, size_t errlen)
{
    char *text = csv_read_text(path, "band list", err, errlen);
    if (!text)
        return -1;
    int rc = bandset_parse(text, s, err, errlen);
    free(text);
    return rc;
}
