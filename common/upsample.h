/* upsample.h — RGB → reflectance spectrum bases for the band set (after Smits 1999).
 *
 * Smits writes any RGB colour as white plus at most two of cyan, magenta, yellow, red,
 * green, blue, each a smooth spectrum in [0, 1]. Iris computes those seven spectra for
 * the actual bands and illuminant: each is the smoothest band vector in [0, 1] whose
 * composite (the compositor's own band weights and sRGB matrix) is its target colour,
 * by box-constrained least squares. White is exactly 1, so grey stays grey. */
#ifndef IRIS_UPSAMPLE_H
#define IRIS_UPSAMPLE_H

enum { UPSAMPLE_WHITE, UPSAMPLE_CYAN, UPSAMPLE_MAGENTA, UPSAMPLE_YELLOW, UPSAMPLE_RED,
       UPSAMPLE_GREEN, UPSAMPLE_BLUE, UPSAMPLE_BASES };

extern const char *const upsample_names[UPSAMPLE_BASES];
extern const double upsample_targets[UPSAMPLE_BASES][3];

/* srgb_weights[k]: linear sRGB of a reflector of 1 in band k alone (sums to white).
 * Fills basis[b][k] for every basis b and band k < nbands, and residual[b] = the largest
 * |composite − target| over the three channels. */
void upsample_bases(const double (*srgb_weights)[3], int nbands, double **basis,
                    double residual[UPSAMPLE_BASES]);

/* Smits' decomposition of any colour (r, g, b ≥ 0, any scale) over the bases: its value
 * in band k, white plus at most two of the others. A sun of colour rgb has this
 * spectrum (times the illuminant); the compositor lights the rain with it. */
double upsample_colour(double *const basis[UPSAMPLE_BASES], int k, const double rgb[3]);

#endif
