/* csv.c — the comma-separated text tablegen writes: whole files, fields by header name. */
#define _POSIX_C_SOURCE 200809L
#include "csv.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Index of the comma-separated field named name in header line h, or -1. */
int csv_field_index(const char *h, size_t len, const char *name)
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
int csv_field_value(const char *l, size_t len, int idx, double *v)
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


char *csv_read_text(const char *path, const char *what, char *err, size_t errlen)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, errlen, "cannot read %s '%s': %s", what, path, strerror(errno));
        return NULL;
    }
    size_t cap = 1 << 16, n = 0;
    char *text = malloc(cap + 1);
    while (text) {
        size_t got = fread(text + n, 1, cap - n, f);
        n += got;
        if (n < cap)
            break;
        char *t = cap > (1u << 28) ? NULL : realloc(text, 2 * cap + 1);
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
        snprintf(err, errlen, "%s '%s' is too large", what, path);
        return NULL;
    }
    text[n] = '\0';
    if (strlen(text) != n) {
        free(text);
        snprintf(err, errlen, "%s '%s' is not text", what, path);
        return NULL;
    }
    return text;
}
