/* fail.c — formatting of the reasons parsers give for bad input. */
#include "fail.h"

#include <stdarg.h>
#include <stdio.h>

int fail_with(int status, char *err, size_t errlen, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
    return status;
}

int fail_at_line(char *err, size_t errlen, const char *file, int line, const char *why)
{
    return fail_with(-1, err, errlen, "%s line %d: %s", file, line, why);
}
