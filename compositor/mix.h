/* mix.h — the scene's light and the rain's, per pixel, as CIE XYZ: the rain's from the
 * grey passes (the sun's and the water's light, each band's weighted by its phase
 * function, droplet.csv) or from the band images minus the base; each band's light times
 * its CIE weights (illum.h); the scene pass (linear sRGB) taken to XYZ and added. With a
 * polarizer or --stokes the rain's light also adds its linear Stokes parameters; with
 * --rain-out each band's light is kept too. */
#ifndef IRIS_MIX_H
#define IRIS_MIX_H

#include "../common/bands.h"
#include "bowview.h"
#include "cli.h"
#include "illum.h"
#include "tint.h"

typedef struct {
    double *xyz;    /* [w · h · 3] */
    float *rain;    /* [w · h · nbands] with --rain-out */
    double *stokes; /* [w · h · 6] S1, S2 (CIE XYZ) with --polarizer or --stokes */
    float *rain_stokes; /* [w · h · nbands · 2] per band S1, S2 with --rain-out and --polarizer */
    int w, h;
} Result;

/* The scene pass and the rain's light into *r: read, decoded, weighted per band and added;
 * az: the light probe's azimuth (where the bows fall, said), or NULL; tint: the scene's
 * tint of the rain's light (probe.h). Returns 0 or an exit status (status.h), said; on
 * failure r is empty. */
int mix_composite(const CompositorOptions *o, const BandSet *bands, const Colour *col, const BowAzimuth *az,
                  const Tint *tint, Result *r);
void mix_free(Result *r);

/* Tables of drops that are not spheres (droplet_phi.csv beside bands.csv) with a grey pass
 * but no --grey-phi: says that the bows are drawn from the mean over φ. */
void mix_warn_spheroid(const CompositorOptions *o);

#endif
