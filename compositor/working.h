/* working.h — POV-Ray's working colour space (a scene's assumed_gamma) and back.
 *
 * POV-Ray computes a scene's colours linearly in its working space and writes each EXR
 * pixel through that space's curve: out = Decode(w), pow(w, gamma) for a power law (a
 * negative w clipped to 0), the sRGB curve for gamma 0 (`assumed_gamma srgb`, and a pre-3.7
 * scene without assumed_gamma). The rain passes encode the rain's light linearly in w, so
 * the compositor takes every rain pass and its base back to w before it decodes them:
 * w = Encode(out). povinc/iris.inc records the scene's curve in iris_scene.txt. */
#ifndef IRIS_WORKING_H
#define IRIS_WORKING_H

#include "../common/image_io.h"

#define WORKING_SRGB 0.0 /* the gamma value that names the sRGB curve */

/* Every value of img, in place, back to the working space (nothing for gamma 1). */
void working_image(Image *img, double gamma);
/* Whether gamma names a curve POV-Ray has: 0 (sRGB) or a finite power > 0. */
int working_gamma_valid(double gamma);

#endif
