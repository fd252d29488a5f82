/* tint.h — how the scene colours the rain's light on its way to the camera, from iris's
 * tint probe (iris.inc's light probe with Iris__Pass_Tint: the rain lit by a white light at
 * its eye alone, alike in every channel). A fog with filter, coloured media or coloured
 * glass between the rain and the camera pass its channels unequally, which the passes that
 * carry the rain's angle or its bands in colour channels would read as angle or spectrum;
 * the tint, tau_c = T_c / T_red per pixel, undoes that and then colours the rain's light as
 * the scene colours everything else seen through the same fog. */
#ifndef IRIS_TINT_H
#define IRIS_TINT_H

#include "../common/image_io.h"

/* A tint under TINT_MIN (green/red and blue/red within 1 % of 1 at the median) is none:
 * the passes are taken as they are, as without a tint probe. */
#define TINT_MIN 0.01

typedef struct {
    int w, h;         /* the probe's size */
    float *tau;       /* [h][w][2] green / red, blue / red; NaN where not measured */
    double median[2]; /* over the pixels measured; 1 where none is */
    int measured;     /* pixels measured */
    int present;      /* the median differs from 1 by TINT_MIN or more */
} Tint;

/* Measures the tint from the tint probe and its base (the scene without the rain's light,
 * the same size); unknown[i] set: pixel i has NaN in either (left unmeasured). Returns 0,
 * or -1 out of memory. */
int tint_measure(const Image *probe, const Image *base, const unsigned char *unknown, Tint *t);

/* tau_c (c = 1 green, 2 blue; 0 red is 1) at (fx, fy), a point of the image in [0, 1)²:
 * bilinear over the measured probe pixels round it, else the median. */
double tint_at(const Tint *t, int c, double fx, double fy);

/* img (a pass carrying the rain's light in its channels, base its base, the same size)
 * with each channel's rain light, img - base, divided by tau_c: every channel then
 * carries it as the red one does. */
void tint_undo(Image *img, const Image *base, const Tint *t);

/* The rain's light, xyz [h][w][3] (CIE XYZ), coloured by the tint in linear RGB (m: XYZ to
 * it, inv: back), as the scene's own light is coloured on the same way. */
void tint_apply(double *xyz, int w, int h, const double m[3][3], const double inv[3][3], const Tint *t);

void tint_free(Tint *t);

#endif
