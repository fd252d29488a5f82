/* polar.h — the polarizer on the camera (--polarizer, --extinction) and the Stokes images
 * (--stokes).
 *
 * What the polarizer passes, as weights of the Stokes parameters: S0 (the scene's light and
 * the rain's unpolarized part) at (1 + E) / 2, the polarized part S1 cos 2ψ + S2 sin 2ψ at
 * (1 − E) / 2 (E the extinction: an ideal polarizer has 0); without one, S0 alone. */
#ifndef IRIS_POLAR_H
#define IRIS_POLAR_H

#include <stddef.h>

#include "cli.h"
#include "illum.h"
#include "mix.h"

typedef struct {
    double s0, s1, s2;
} PolarFilter;

/* The polarizer the options give (or none: S0 alone). */
PolarFilter polar_filter(const CompositorOptions *o);

/* Pixel p's light through the filter (CIE XYZ). */
void polar_xyz(const PolarFilter *f, const Result *r, size_t p, double out[3]);

/* The rain's light per band through the polarizer, in place (--rain-out): r->rain from its
 * unpolarized light and r->rain_stokes. */
void polar_bands(const CompositorOptions *o, const Result *r, int nbands);

/* The EXR's channels after R, G, B with --stokes: the degree of polarization of the
 * luminance, and S0, S1, S2 per channel (in the order OpenImageIO reads EXR channels back:
 * R, G, B, then by name). */
#define POLAR_STOKES_CHANNELS 10

/* The degree of polarization and the linear Stokes images of pixel p, times gain, into
 * v[0], v[1 .. POLAR_STOKES_CHANNELS): the light before the polarizer, linear sRGB (or XYZ)
 * by the plain matrix, not gamut-mapped, so that any polarizer can be applied to them
 * afterwards as the compositor does. */
void polar_stokes_pixel(const CompositorOptions *o, const Colour *col, const Result *r, size_t p, double gain,
                        float *v);

/* For the outputs' attributes: the polarizer in words (iris:polarizer), and the EXR's
 * channel names with --stokes (iris:channel_names). */
void polar_describe(const CompositorOptions *o, char *buf, size_t len);
void polar_channel_names(const CompositorOptions *o, char *buf, size_t len);

#endif
