/* composite.h — band radiances → CIE XYZ → linear sRGB (common/colour.h: the gamut
 * mapping and the sRGB curve), and the PNG's tone curves.
 *
 * Band k's pixel value v_k is radiance for a sun of 1 in every band. Its XYZ is
 * Σ v_k · W_k, with W_k = ∫_band CMF · illuminant (cie_band_weights), so a reflector of 1
 * in every band has Y = 1. XYZ → linear sRGB uses the sRGB primaries and the band set's
 * D65 white, which therefore maps exactly to (1, 1, 1).
 *
 * Out-of-gamut colours (rainbows are spectral, far outside sRGB) are desaturated towards
 * the grey of the same luminance Y until no channel is negative: hue and luminance stay,
 * saturation goes. Exposure (2^EV) is applied after; PNG clips at 1, EXR does not. */
#ifndef IRIS_COMPOSITE_H
#define IRIS_COMPOSITE_H

#include <stddef.h>

#include "../common/colour.h"

/* Tone curves for the PNG; the EXR stays linear. COMPOSITE_CLIP leaves the colour as it
 * is (the encoding clips each channel at 1, which turns a bright red towards yellow and
 * white). COMPOSITE_FILMIC rolls highlights off: linear up to COMPOSITE_KNEE, above it a
 * Reinhard shoulder k + (1 - k)(x - k)/(x - k + 1 - k), continuous in value and slope,
 * approaching 1 — applied to the pixel's largest channel, the same factor to all three,
 * so the channels' ratios (hue and saturation in linear sRGB, and CIELAB's hue angle) are
 * kept and no channel reaches 1. */
enum { COMPOSITE_CLIP, COMPOSITE_FILMIC };
#define COMPOSITE_KNEE 0.6
double composite_shoulder(double x);
void composite_tone(int curve, double rgb[3]);

#endif
