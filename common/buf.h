/* buf.h — a growing string: text appended piece by piece (bytes, strings, printf, all a
 * descriptor gives), always NUL-terminated, and taken whole as a malloc'd string at the end.
 * A buf starts as {0}. Out of memory, an append returns -1 and leaves the text as it was,
 * and the buf remembers it (failed) until it is cleared. */
#ifndef IRIS_BUF_H
#define IRIS_BUF_H

#include <stddef.h>

typedef struct {
    char *s;       /* the text, NUL-terminated (NULL while nothing was added) */
    size_t n, cap; /* its length, and the bytes allocated */
    int failed;    /* an append ran out of memory since the buf was made or cleared */
} buf;

/* Appends n bytes of s (NULs too). 0, or -1 out of memory. */
int buf_add(buf *b, const char *s, size_t n);
/* Appends the string s. */
int buf_str(buf *b, const char *s);
/* Appends what printf would print. */
int buf_printf(buf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* Appends what fd gives until its end (EINTR read again). 0, or -1: out of memory or a read
 * error (what came before it kept). */
int buf_read_fd(buf *b, int fd);
/* Empties b, keeping its memory (and forgets a failure). */
void buf_clear(buf *b);
/* b's text as a malloc'd string of its own ("" when empty; b emptied), or NULL when out of
 * memory. */
char *buf_take(buf *b);

#endif
