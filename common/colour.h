/* colour.h — the colour arithmetic every program shares, written once: CIE XYZ → linear
 * sRGB with the compositor's gamut rule, the 3x3 inverse, and the sRGB transfer function
 * (IEC 61966-2-1), in both directions.
 *
 * Out-of-gamut colours (rainbows are spectral, far outside sRGB) are desaturated towards
 * the grey of the same luminance Y until no channel is negative: hue and luminance stay,
 * saturation goes. */
#ifndef IRIS_COLOUR_H
#define IRIS_COLOUR_H

/* Linear sRGB (rows of m: XYZ → RGB) after gamut mapping; Y of the colour is xyz[1]. */
void colour_xyz_to_srgb(const double m[3][3], const double xyz[3], double rgb[3]);
/* inv = m⁻¹. Returns 0, or -1 if m is singular. */
int colour_invert(const double m[3][3], double inv[3][3]);

/* The sRGB curve's constants, written once: colour.c's curve, and iris.inc's, which reads
 * them from the tables' iris_gamma.inc (tablegen writes them there as these texts). */
#define COLOUR_SRGB_LINEAR_KNEE 0.0031308  /* below it, linear: x times the slope */
#define COLOUR_SRGB_ENCODED_KNEE 0.04045   /* the same knee, encoded */
#define COLOUR_SRGB_SLOPE 12.92
#define COLOUR_SRGB_SCALE 1.055
#define COLOUR_SRGB_OFFSET 0.055
#define COLOUR_SRGB_POWER 2.4

/* The sRGB curve: linear → encoded, its linear part below 0.0031308 (negative values
 * too, as POV-Ray's SRGBGammaCurve), and encoded → linear. */
double colour_srgb_encode(double linear);
double colour_srgb_decode(double encoded);
/* The encoding of a linear value clipped to [0, 1] (an 8-bit image's). */
double colour_srgb_encode_clipped(double linear);

#endif
