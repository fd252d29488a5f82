/* buf.c — a growing string (buf.h). */
#define _POSIX_C_SOURCE 200809L
#include "buf.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* Room for n more bytes and the NUL: 0, or -1 (out of memory: b->failed). */
static int reserve(buf *b, size_t n)
{
    if (b->n + n + 1 <= b->cap)
        return 0;
    size_t cap = b->cap ? b->cap : 64;
    while (cap < b->n + n + 1)
        cap *= 2;
    char *p = realloc(b->s, cap);
    if (!p)
        return b->failed = 1, -1;
    b->s = p;
    b->cap = cap;
    return 0;
}

int buf_add(buf *b, const char *s, size_t n)
{
    if (reserve(b, n))
        return -1;
    memcpy(b->s + b->n, s, n);
    b->n += n;
    b->s[b->n] = '\0';
    return 0;
}

int buf_str(buf *b, const char *s) { return buf_add(b, s, strlen(s)); }

int buf_printf(buf *b, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (n < 0 || reserve(b, (size_t)n))
        return -1;
    va_start(ap, fmt);
    vsnprintf(b->s + b->n, (size_t)n + 1, fmt, ap);
    va_end(ap);
    b->n += (size_t)n;
    return 0;
}

int buf_read_fd(buf *b, int fd)
{
    for (;;) {
        if (reserve(b, 4096))
            return -1;
        ssize_t r = read(fd, b->s + b->n, b->cap - b->n - 1);
        if (r > 0)
            b->n += (size_t)r;
        b->s[b->n] = '\0';
        if (r == 0 || (r < 0 && errno != EINTR))
            return r < 0 ? -1 : 0;
    }
}

void buf_clear(buf *b)
{
    b->n = 0;
    b->failed = 0;
    if (b->s)
        b->s[0] = '\0';
}

char *buf_take(buf *b)
{
    char *s = b->s ? b->s : strdup("");
    *b = (buf){0};
    return s;
}
