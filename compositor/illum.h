/* illum.h — what each band weighs in the image: the CIE 1931 functions times the
 * illuminant (--illuminant: D65, E, a spectrum from a file, or the direct sun through the
 * table set's air), integrated over the band; and the matrix from CIE XYZ to linear sRGB
 * for the band set's D65 white. Also the small CSVs for figures (--weights, --gamut). */
#ifndef IRIS_ILLUM_H
#define IRIS_ILLUM_H

#include "../common/bands.h"
#include "cli.h"

typedef struct {
    double (*xyz_w)[3]; /* per band, illuminant as chosen */
    double m[3][3];     /* XYZ → linear sRGB */
    double white[3];    /* the band set's D65 white, XYZ */
    char illum_name[256];
    double sun_scale;   /* the sun's light per unit of --sun: 1, or with --illuminant sun
                         * the direct sun's luminance relative to the sun above the air */
} Colour;

/* Fills *col (free with illum_free). Returns 0 or an exit status (status.h), said. */
int illum_load(const CompositorOptions *o, const BandSet *bands, Colour *col);
void illum_free(Colour *col);

/* --weights (each band's XYZ and display colour) and --gamut (the sRGB primaries and
 * white, CIE xy), if asked for. Returns 0 or an exit status, said. */
int illum_write_csv(const CompositorOptions *o, const BandSet *bands, const Colour *col);

#endif
