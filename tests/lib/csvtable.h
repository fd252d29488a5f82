/* csvtable.h — test-only reader for tablegen's droplet.csv (header + numeric rows). */
#ifndef IRIS_CSVTABLE_H
#define IRIS_CSVTABLE_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define CSV_MAX_COLS 80

typedef struct {
    int ncols, nrows;
    char names[CSV_MAX_COLS][32];
    double *v; /* [nrows][ncols] */
} CsvTable;

static inline int csv_col(const CsvTable *t, const char *name)
{
    for (int c = 0; c < t->ncols; c++)
        if (strcmp(t->names[c], name) == 0)
            return c;
    return -1;
}

static inline double csv_at(const CsvTable *t, int row, int col)
{
    return t->v[(size_t)row * (size_t)t->ncols + (size_t)col];
}

/* Reads the whole file; returns 0 or -1. */
static inline int csv_read(CsvTable *t, const char *path)
{
    FILE *f = fopen(path, "r");
    char line[8192];
    memset(t, 0, sizeof *t);
    if (!f || !fgets(line, sizeof line, f)) {
        if (f)
            fclose(f);
        return -1;
    }
    for (char *tok = strtok(line, ",\n"); tok && t->ncols < CSV_MAX_COLS; tok = strtok(NULL, ",\n"))
        snprintf(t->names[t->ncols++], sizeof t->names[0], "%s", tok);
    size_t cap = 1024;
    t->v = malloc(cap * (size_t)t->ncols * sizeof(double));
    while (t->v && fgets(line, sizeof line, f)) {
        if ((size_t)t->nrows == cap) {
            cap *= 2;
            t->v = realloc(t->v, cap * (size_t)t->ncols * sizeof(double));
            if (!t->v)
                break;
        }
        char *p = line;
        for (int c = 0; c < t->ncols; c++) {
            t->v[(size_t)t->nrows * (size_t)t->ncols + (size_t)c] = strtod(p, &p);
            if (*p == ',')
                p++;
        }
        t->nrows++;
    }
    fclose(f);
    return t->v ? 0 : -1;
}

#endif
