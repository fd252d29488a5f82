/* phase.h — the droplet phase function of every band, from tablegen's droplet.csv at its
 * full resolution, averaged over the range of angles a pixel sees.
 *
 * Angles are α = 180° − θ, degrees from the antisolar point. The bins of droplet.csv are
 * kept as they are (piecewise-constant p, 1/sr), with running integrals of p over α
 * (C1) and of C1 (C2), so a pixel's mean of p over a box or a trapezoid of α is exact. */
#ifndef IRIS_PHASE_H
#define IRIS_PHASE_H

#include <stddef.h>

#include "bandset.h"

typedef struct {
    int nbands, nbins;
    double *edge;   /* [nbins + 1] bin edges in α, 0 .. 180 deg, shared by every band */
    double *p;      /* [nbands][nbins] */
    double *c1;     /* [nbands][nbins + 1]: ∫ p dα from 0 */
    double *c2;     /* [nbands][nbins + 1]: ∫ C1 dα from 0 */
} PhaseSet;

int phase_parse(const char *text, const BandSet *b, PhaseSet *ps, char *err, size_t errlen);
/* The same for another column of droplet.csv: "phase_s" is the light polarized along the
 * bow (perpendicular to the scattering plane), phase = (phase_s + phase_p) / 2. */
int phase_parse_column(const char *text, const BandSet *b, const char *column, PhaseSet *ps, char *err,
                       size_t errlen);
void phase_free(PhaseSet *ps);
/* The running integrals c1 and c2 of a set whose edge and p are filled. 0, or -1 (out of
 * memory). */
int phase_integrate(PhaseSet *ps);

/* out[k] = the mean of band k's p over α = alpha + U1 + U2, U1 and U2 uniform of widths
 * wa and wb (deg): a pixel whose α changes by wa across it one way and wb the other. */
void phase_mean(const PhaseSet *ps, double alpha, double wa, double wb, double *out);

#endif
