/* bands.h — the wavelength bands a table set covers.
 *
 * Band centres run lambda_min, lambda_min + step, … up to lambda_max. Each band owns
 * the interval [centre − step/2, centre + step/2]: the bands tile the spectrum without
 * gaps, so the compositor's per-band CMF integrals add up to the whole visible range. */
#ifndef IRIS_BANDS_H
#define IRIS_BANDS_H

typedef struct {
    int count;
    double step_nm;
    double *lambda_nm; /* band centres */
    double *lo_nm;     /* band edges */
    double *hi_nm;
} BandSet;

#define BANDS_MAX 1000

/* Returns NULL, or a static message naming what is wrong. */
const char *bands_init(BandSet *s, double lambda_min, double lambda_max, double step);
void bands_free(BandSet *s);

#endif
