/* radialcut.c — the colours along a radial cut through a rendered bow, for figure 6.
 * usage: radialcut VIEW XYZ.exr AZIMUTH_DEG ALPHA_FROM ALPHA_TO STEP
 * VIEW is iris_view.txt, XYZ.exr the compositor's --xyz output of the same render.
 * Prints CSV: alpha_deg,x,y,Y — CIE xy chromaticity and luminance at each angle from the
 * antisolar point along the cut (nearest pixel). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "../common/image_io.h"
#include "../common/view.h"

int main(int argc, char **argv)
{
    View v;
    Image img;
    char err[1024];
    if (argc != 7 || view_read(argv[1], &v) != 0) {
        fprintf(stderr, "usage: radialcut VIEW XYZ.exr AZIMUTH_DEG ALPHA_FROM ALPHA_TO STEP\n");
        return 2;
    }
    if (image_read(argv[2], &img, err, sizeof err) != 0 || img.channels < 3 || img.width != v.width ||
        img.height != v.height) {
        fprintf(stderr, "radialcut: %s: not a 3-channel image of the view's size\n", argv[2]);
        return 2;
    }
    double az = atof(argv[3]), from = atof(argv[4]), to = atof(argv[5]), step = atof(argv[6]);
    if (!(step > 0) || !(to > from)) {
        fprintf(stderr, "radialcut: need ALPHA_FROM < ALPHA_TO and STEP > 0\n");
        return 2;
    }
    puts("alpha_deg,x,y,Y");
    for (double a = from; a <= to + 1e-9; a += step) {
        double fi, fj;
        if (view_find(&v, a, az, &fi, &fj) != 0)
            continue;
        int i = (int)lround(fi), j = (int)lround(fj);
        if (i < 0 || j < 0 || i >= img.width || j >= img.height)
            continue;
        const float *p = img.pixels + ((size_t)j * img.width + i) * img.channels;
        double s = p[0] + p[1] + p[2];
        if (s > 0)
            printf("%.3f,%.6f,%.6f,%.6g\n", a, p[0] / s, p[1] / s, p[1]);
    }
    image_free(&img);
    return 0;
}
