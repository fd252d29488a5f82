/* output.h — the images the compositor writes (stage.h: all or none): the linear EXR
 * (--exr: through the polarizer, gamut-mapped linear sRGB or CIE XYZ, times 2^EV; with
 * --stokes the Stokes images too), the PNG (--png: the same, tone-mapped and sRGB-encoded)
 * and the rain's light per band (--rain-out); each with attributes saying how it was made:
 * the bands, colours, exposure and polarizer, iris's version, the table set's key and
 * POV-Ray's version. */
#ifndef IRIS_OUTPUT_H
#define IRIS_OUTPUT_H

#include "../common/bands.h"
#include "cli.h"
#include "illum.h"
#include "mix.h"

/* Returns 0 or an exit status (status.h), said. */
int output_write(const CompositorOptions *o, const BandSet *bands, const Colour *col, const Result *res);

#endif
