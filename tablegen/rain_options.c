/* rain_options.c — raingen's options: --out, --size, --seed, --edge. */
#include "rain_options.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

void rain_options_usage(FILE *f)
{
    fputs("usage: raingen [--out DIR] [--size N] [--seed S] [--edge F]\n"
          "Writes DIR/rain_curtain.df3 (build/tables), a soft-edged, streaky rain curtain:\n"
          "N (2..512, 64) voxels a side, 16-bit; soft edges F (0..0.5, 0.2) of the cube wide.\n"
          "Exit status: 0 done, 1 write failure, 2 bad input.\n",
          f);
}

static int fail(char *err, size_t errlen, const char *what, const char *arg)
{
    snprintf(err, errlen, "%s: '%s' is not %s", what, arg,
             strcmp(what, "--size") == 0   ? "a whole number in 2..512"
             : strcmp(what, "--seed") == 0 ? "an unsigned 64-bit integer"
                                           : "a number in (0, 0.5]");
    return RAIN_BAD;
}

int rain_options_parse(RainOptions *o, int argc, char **argv, char *err, size_t errlen)
{
    o->out = "build/tables";
    o->size = 64;
    o->seed = 1;
    o->edge = 0.2;
    for (int k = 1; k < argc; k++) {
        const char *a = argv[k], *v = k + 1 < argc ? argv[k + 1] : NULL;
        char *end;
        if (strcmp(a, "--help") == 0)
            return RAIN_HELP;
        if (strcmp(a, "--out") != 0 && strcmp(a, "--size") != 0 && strcmp(a, "--seed") != 0 &&
            strcmp(a, "--edge") != 0) {
            snprintf(err, errlen, "unknown option '%s' (see --help)", a);
            return RAIN_BAD;
        }
        if (!v) {
            snprintf(err, errlen, "option '%s' needs a value", a);
            return RAIN_BAD;
        }
        k++;
        errno = 0;
        if (strcmp(a, "--out") == 0) {
            if (!*v) {
                snprintf(err, errlen, "--out: empty folder name");
                return RAIN_BAD;
            }
            o->out = v;
        } else if (strcmp(a, "--size") == 0) {
            long n = strtol(v, &end, 10);
            if (end == v || *end || errno || n < 2 || n > 512)
                return fail(err, errlen, a, v);
            o->size = (int)n;
        } else if (strcmp(a, "--seed") == 0) {
            unsigned long long n = strtoull(v, &end, 10);
            if (*v < '0' || *v > '9' || *end || errno)
                return fail(err, errlen, a, v);
            o->seed = n;
        } else {
            double e = strtod(v, &end);
            if (end == v || *end || errno || !(e > 0 && e <= 0.5))
                return fail(err, errlen, a, v);
            o->edge = e;
        }
    }
    return RAIN_RUN;
}
