/* bandset.c — bands.csv parser: header names the columns, one row per band in order. */
#define _POSIX_C_SOURCE 200809L
#include "bandset.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int fail(char *err, size_t errlen, int line, const char *why)
{
    snprintf(err, errlen, "bands.csv line %d: %s", line, why);
    return -1;
}

/* Index of the comma-separated field named name in header line h, or -1. */
static int field_index(const char *h, size_t len, const char *name)
{
    size_t n = strlen(name);
    int idx = 0;
    for (size_t k = 0; k <= len; idx++) {
        size_t end = k;
        while (end < len && h[end] != ',')
            end++;
        if (end - k == n && strncmp(h + k, name, n) == 0)
            return idx;
        k = end + 1;
    }
    return -1;
}

/* The numeric value of field idx of line l. */
static int field_value(const char *l, size_t len, int idx, double *v)
{
    size_t k = 0;
    for (int f = 0; f < idx; f++) {
        while (k < len && l[k] != ',')
            k++;
        if (k >= len)
            return -1;
        k++;
    }
    char buf[64];
    size_t end = k;
    while (end < len && l[end] != ',')
        end++;
    if (end - k == 0 || end - k >= sizeof buf)
        return -1;
    memcpy(buf, l + k, end - k);
    buf[end - k] = '\0';
    char *stop;
    errno = 0;
    *v = strtod(buf, &stop);
    return (*stop == '\0' && errno == 0 && isfinite(*v)) ? 0 : -1;
}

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
    int ci = field_index(line, len, "index"), cl = field_index(line, len, "lambda_nm");
    int clo = field_index(line, len, "lo_nm"), chi = field_index(line, len, "hi_nm");
    if (ci != 0 || cl < 0 || clo < 0 || chi < 0)
        return fail(err, errlen, 1, "header lacks index,lambda_nm,lo_nm,hi_nm");
    int cap = 0, lineno = 1;
    for (line += len; *line; line += len) {
        line += strspn(line, "\r\n");
        lineno++;
        len = strcspn(line, "\r\n");
        if (len == 0)
            continue;
        double idx, lam, lo, hi;
        if (field_value(line, len, ci, &idx) || field_value(line, len, cl, &lam) ||
            field_value(line, len, clo, &lo) || field_value(line, len, chi, &hi)) {
            bands_free(s);
            return fail(err, errlen, lineno, "a band field is missing or not a number");
        }
        if (idx != s->count || !(lo < lam && lam < hi) || lo <= 0 ||
            (s->count && fabs(lo - s->hi_nm[s->count - 1]) > 1e-6)) {
            bands_free(s);
            return fail(err, errlen, lineno, "bands are not numbered in order with adjoining edges");
        }
        if (s->count == BANDS_MAX) {
            bands_free(s);
            return fail(err, errlen, lineno, "more than 1000 bands");
        }
        if (s->count == cap && grow(s, cap = cap ? 2 * cap : 32) != 0) {
            bands_free(s);
            return fail(err, errlen, lineno, "out of memory");
        }
        s->lambda_nm[s->count] = lam;
        s->lo_nm[s->count] = lo;
        s->hi_nm[s->count] = hi;
        s->count++;
    }
    if (s->count == 0)
        return fail(err, errlen, lineno, "no bands");
    s->step_nm = s->hi_nm[0] - s->lo_nm[0];
    return 0;
}

int bandset_load(const char *path, BandSet *s, char *err, size_t errlen)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, errlen, "cannot read band list '%s': %s", path, strerror(errno));
        return -1;
    }
    size_t cap = 1 << 16, n = 0;
    char *text = malloc(cap + 1);
    while (text) {
        size_t got = fread(text + n, 1, cap - n, f);
        n += got;
        if (n < cap)
            break;
        char *t = cap > (1u << 24) ? NULL : realloc(text, 2 * cap + 1);
        if (!t) {
            free(text);
            text = NULL;
            break;
        }
        text = t;
        cap *= 2;
    }
    fclose(f);
    if (!text) {
        snprintf(err, errlen, "band list '%s' is too large", path);
        return -1;
    }
    text[n] = '\0';
    if (strlen(text) != n) {
        free(text);
        snprintf(err, errlen, "band list '%s' is not text", path);
        return -1;
    }
    int rc = bandset_parse(text, s, err, errlen);
    free(text);
    return rc;
}
