/* bands.c — band centres and edges, and the CIE data range they must stay inside. */
#include "bands.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *bands_init(BandSet *s, double lambda_min, double lambda_max, double step)
{
    memset(s, 0, sizeof *s);
    if (!(step > 0.0))
        return "--step must be a positive number of nm";
    if (!(lambda_min > 0.0) || !(lambda_max > 0.0))
        return "wavelengths must be positive numbers of nm";
    if (lambda_min > lambda_max)
        return "--lambda-min is greater than --lambda-max";
    double span = (lambda_max - lambda_min) / step;
    if (span + 1.0 > BANDS_MAX)
        return "too many bands (more than 1000): raise --step";
    int count = (int)floor(span + 1e-9) + 1;
    s->lambda_nm = malloc(sizeof(double) * (size_t)count);
    s->lo_nm = malloc(sizeof(double) * (size_t)count);
    s->hi_nm = malloc(sizeof(double) * (size_t)count);
    if (!s->lambda_nm || !s->lo_nm || !s->hi_nm) {
        bands_free(s);
        return "out of memory";
    }
    s->count = count;
    s->step_nm = step;
    for (int k = 0; k < count; k++) {
        s->lambda_nm[k] = lambda_min + k * step;
        s->lo_nm[k] = s->lambda_nm[k] - 0.5 * step;
        s->hi_nm[k] = s->lambda_nm[k] + 0.5 * step;
    }
    return NULL;
}

void bands_free(BandSet *s)
{
    free(s->lambda_nm);
    free(s->lo_nm);
    free(s->hi_nm);
    memset(s, 0, sizeof *s);
}
