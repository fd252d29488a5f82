/* compose.h — tablegen's compose.csv: how the rain passes store their light, and the
 * RGB → spectrum bases that give the sun's colour a spectrum.
 *
 * A bands pass holds rain_gain[k] × band k's in-scattered radiance (sun of 1) on top of
 * the scene; the grey pass holds grey_gain × (S, S u, S u²), u = (α − alpha_ref_deg) /
 * 180°, α the angle from the antisolar point; band k's light is then grey_scale[k] ·
 * p_k(α) · S. */
#ifndef IRIS_COMPOSE_H
#define IRIS_COMPOSE_H

#include <stddef.h>

#include "../common/upsample.h"
#include "bandset.h"

typedef struct {
    int count;
    double *rain_gain;               /* [count] */
    double *grey_scale;              /* [count]: radiance = grey_scale · p (1/sr) · S */
    double *basis[UPSAMPLE_BASES];   /* [count] each */
    double grey_gain, alpha_ref_deg;
    double voxel_deg; /* the df3 voxel POV-Ray's band passes interpolate p across */
    double alpha_sign; /* the grey pass stores S · sign · u (1 unless --pass-encoding says) */
    double fine_ref_deg; /* the grey pass's fine variant's reference: compose.csv's, always */
} Compose;

/* Reads compose.csv for the band set b. Returns 0, or -1 with a one-line reason. */
int compose_load(const char *path, const BandSet *b, Compose *c, char *err, size_t errlen);
int compose_parse(const char *text, const BandSet *b, Compose *c, char *err, size_t errlen);
void compose_free(Compose *c);

/* Band k of the spectrum of a sun of colour rgb (Smits' decomposition over the bases). */
double compose_sun(const Compose *c, int k, const double rgb[3]);

#endif
