/* sunbow.c — the colour of a rendered bow lit by the direct sun (test tool).
 *
 * usage: sunbow OUT.exr RAIN.exr TABLES ELEV_DEG FOV_DEG LO_DEG HI_DEG
 * OUT.exr is a render (linear sRGB) by a perspective camera FOV_DEG wide, centred on the
 * antisolar point; RAIN.exr its rain's light per band (RAIN_OUT=1); TABLES the table set
 * (bands.csv, atmosphere.csv). Over the pixels LO_DEG..HI_DEG from the image's centre it
 * prints
 *   image U V         CIE u'v' of the image (sRGB's BT.709 primaries, D65 white)
 *   light U V SHARE   u'v' of the rain's light, each band's light times the direct sun's
 *                     spectrum at ELEV_DEG (common/sunlight.c) and the CMFs summed here
 *                     nanometre by nanometre; SHARE its energy in the bands centred below
 *                     500 nm over all the bands' */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../common/cie.h"
#include "../../common/sunlight.h"
#include "../../common/maths.h"
#include "../../common/image_io.h"

#ifndef IRIS_DATA_DIR
#define IRIS_DATA_DIR "data"
#endif

static void uv(const double xyz[3], double *u, double *v)
{
    double s = xyz[0] + 15 * xyz[1] + 3 * xyz[2];
    *u = s > 0 ? 4 * xyz[0] / s : 0;
    *v = s > 0 ? 9 * xyz[1] / s : 0;
}

int main(int argc, char **argv)
{
    if (argc != 8) {
        fprintf(stderr, "usage: sunbow OUT.exr RAIN.exr TABLES ELEV_DEG FOV_DEG LO_DEG HI_DEG\n");
        return 2;
    }
    double elev = atof(argv[4]), fov = atof(argv[5]), lo = atof(argv[6]), hi = atof(argv[7]);
    Image out, rain;
    char err[1024], path[4096];
    if (image_read(argv[1], &out, err, sizeof err) || image_read(argv[2], &rain, err, sizeof err)) {
        fprintf(stderr, "sunbow: %s\n", err);
        return 2;
    }
    /* the bands' edges */
    snprintf(path, sizeof path, "%s/bands.csv", argv[3]);
    FILE *f = fopen(path, "r");
    char line[4096];
    double blo[1000], bhi[1000], bmid[1000];
    int nb = 0;
    while (f && fgets(line, sizeof line, f) && nb < 1000) {
        int k;
        if (sscanf(line, "%d,%lf,%lf,%lf", &k, &bmid[nb], &blo[nb], &bhi[nb]) == 4)
            nb++;
    }
    if (f)
        fclose(f);
    SunAtmosphere a;
    SunData *d = malloc(sizeof *d);
    CieTable cmf;
    snprintf(path, sizeof path, "%s/atmosphere.csv", argv[3]);
    if (!d || nb != rain.channels || out.width != rain.width || out.height != rain.height ||
        sunlight_read(path, &a, err, sizeof err) || sunlight_load(d, IRIS_DATA_DIR, err, sizeof err) ||
        cie_load(&cmf, IRIS_DATA_DIR "/cie1931_2deg_1nm.csv", 3, err, sizeof err)) {
        fprintf(stderr, "sunbow: %s (or %d bands against %d channels, or the images' sizes differ)\n", err, nb,
                rain.channels);
        return 2;
    }
    /* each band's energy and XYZ per unit of its light: the direct sun's spectrum over the
     * band, whole nanometres (half weight at edges that fall on one) */
    double (*bxyz)[4] = calloc((size_t)nb, sizeof *bxyz);
    for (int k = 0; k < nb; k++)
        for (int l = (int)ceil(blo[k]); l <= (int)floor(bhi[k]); l++) {
            double w = (l == blo[k] || l == bhi[k]) ? 0.5 : 1.0, e = w * sunlight_direct(d, &a, elev, l);
            const double *c = cmf.v + (size_t)(l - (int)cmf.lambda0_nm) * 3;
            bxyz[k][0] += e * c[0];
            bxyz[k][1] += e * c[1];
            bxyz[k][2] += e * c[2];
            bxyz[k][3] += e;
        }
    /* linear sRGB (BT.709, D65) to XYZ */
    static const double m[3][3] = { { 0.4124, 0.3576, 0.1805 }, { 0.2126, 0.7152, 0.0722 }, { 0.0193, 0.1192, 0.9505 } };
    double f_px = 0.5 * out.width / tan(0.5 * fov * PI / 180.0), img[3] = { 0, 0, 0 }, lit[3] = { 0, 0, 0 };
    double blue = 0, all = 0;
    long n = 0;
    for (int y = 0; y < out.height; y++)
        for (int x = 0; x < out.width; x++) {
            double dx = x + 0.5 - 0.5 * out.width, dy = y + 0.5 - 0.5 * out.height;
            double ang = atan(hypot(dx, dy) / f_px) * 180.0 / PI;
            if (ang < lo || ang > hi)
                continue;
            n++;
            const float *p = out.pixels + ((size_t)y * out.width + x) * (size_t)out.channels;
            for (int r = 0; r < 3; r++)
                img[r] += m[r][0] * p[0] + m[r][1] * p[1] + m[r][2] * p[2];
            const float *q = rain.pixels + ((size_t)y * rain.width + x) * (size_t)rain.channels;
            for (int k = 0; k < nb; k++) {
                for (int c = 0; c < 3; c++)
                    lit[c] += q[k] * bxyz[k][c];
                all += q[k] * bxyz[k][3];
                blue += bmid[k] < 500 ? q[k] * bxyz[k][3] : 0;
            }
        }
    double u, v;
    uv(img, &u, &v);
    printf("pixels %ld\nimage %.5f %.5f\n", n, u, v);
    uv(lit, &u, &v);
    printf("light %.5f %.5f %.5f\n", u, v, all > 0 ? blue / all : 0);
    free(bxyz);
    free(d);
    cie_free(&cmf);
    image_free(&out);
    image_free(&rain);
    return n > 0 && all > 0 ? 0 : 1;
}
