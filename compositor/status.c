/* status.c — the compositor's exit statuses and their lines on stderr (status.h). */
#include "status.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

int status_bad(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fputs("compositor: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
    return STATUS_BAD;
}

int status_io(const char *fmt, const char *path)
{
    const char *why = strerror(errno);
    fprintf(stderr, "compositor: ");
    fprintf(stderr, fmt, path, why);
    fputc('\n', stderr);
    return STATUS_IO;
}
