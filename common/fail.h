/* fail.h — the one way Iris' parsers report bad input: a one-line reason in the caller's
 * buffer, and a status to return. The programs print it after their own name. */
#ifndef IRIS_FAIL_H
#define IRIS_FAIL_H

#include <stddef.h>

/* Formats the reason into err and returns status. */
int fail_with(int status, char *err, size_t errlen, const char *fmt, ...) __attribute__((format(printf, 4, 5)));
/* "FILE line N: WHY", for a data file's parser; returns -1. */
int fail_at_line(char *err, size_t errlen, const char *file, int line, const char *why);

#endif
