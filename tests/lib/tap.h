/* tap.h — the smallest test protocol: one "ok N - what" / "not ok N - what" line per check.
 * tests/run.sh counts these lines over every test program and prints the summary. */
#ifndef IRIS_TAP_H
#define IRIS_TAP_H

#include <stdarg.h>
#include <stdio.h>

static int tap_count, tap_failed;

static inline int tap_ok(int cond, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    printf("%s %d - ", cond ? "ok" : "not ok", ++tap_count);
    vprintf(fmt, ap);
    putchar('\n');
    va_end(ap);
    if (!cond)
        tap_failed++;
    return cond;
}

/* The plan line "1..N" (TAP's, at the end: tests/run.sh fails a program that stops before
 * it) and the exit status: 1 when a check failed. */
static inline int tap_done(void)
{
    printf("1..%d\n", tap_count);
    fflush(stdout);
    return tap_failed ? 1 : 0;
}

#endif
