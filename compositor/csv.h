/* csv.h — reading tablegen's CSV files: whole text, fields found by header name. */
#ifndef IRIS_CSV_H
#define IRIS_CSV_H

#include "../common/fail.h"

#include <stddef.h>

/* Index of the comma-separated field named name in header line h (len chars), or -1. */
int csv_field_index(const char *h, size_t len, const char *name);
/* The finite numeric value of field idx of line l (len chars). Returns 0 or -1. */
int csv_field_value(const char *l, size_t len, int idx, double *v);
/* The whole file as a NUL-terminated string (free it), or NULL with a one-line reason
 * naming what the file is (what) in err. */
char *csv_read_text(const char *path, const char *what, char *err, size_t errlen);

#endif
