/* composite.c — the per-pixel colour arithmetic of the compositor. */
#include "composite.h"

#include <math.h>

double composite_shoulder(double x)
{
    const double k = COMPOSITE_KNEE;
    return x <= k ? x : k + (1.0 - k) * (x - k) / (x - k + 1.0 - k);
}

void composite_tone(int curve, double rgb[3])
{
    double top = fmax(rgb[0], fmax(rgb[1], rgb[2]));
    if (curve != COMPOSITE_FILMIC || top <= COMPOSITE_KNEE)
        return;
    double f = composite_shoulder(top) / top;
    for (int c = 0; c < 3; c++)
        rgb[c] *= f;
}
