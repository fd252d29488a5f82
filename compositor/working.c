/* working.c — POV-Ray's working colour space (see working.h). */
#include "working.h"

#include <math.h>

#include "../common/colour.h"
#include <stddef.h>

int working_gamma_valid(double gamma) { return isfinite(gamma) && (gamma == WORKING_SRGB || (gamma > 0.0 && gamma < 100.0)); }

/* A linear value (what POV-Ray wrote) as the working value it came from. */
static double working_encode(double x, double gamma)
{
    if (gamma == WORKING_SRGB) /* POV-Ray's SRGBGammaCurve, its linear part for x < 0 too */
        return colour_srgb_encode(x);
    if (gamma == 1.0)
        return x;
    return pow(fmax(x, 0.0), 1.0 / gamma);
}

void working_image(Image *img, double gamma)
{
    if (gamma == 1.0)
        return;
    size_t n = (size_t)img->width * (size_t)img->height * (size_t)img->channels;
    for (size_t i = 0; i < n; i++)
        img->pixels[i] = (float)working_encode(img->pixels[i], gamma);
}
