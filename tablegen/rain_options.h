/* rain_options.h — raingen's command line, parsed without side effects. */
#ifndef IRIS_RAIN_OPTIONS_H
#define IRIS_RAIN_OPTIONS_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

typedef struct {
    const char *out;
    int size;      /* voxels per side */
    uint64_t seed;
    double edge;   /* width of the soft edge, fraction of the cube */
} RainOptions;

enum { RAIN_RUN = 0, RAIN_HELP = 1, RAIN_BAD = 2 };

int rain_options_parse(RainOptions *o, int argc, char **argv, char *err, size_t errlen);
void rain_options_usage(FILE *f);

#endif
