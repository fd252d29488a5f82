/* deltae.c — CIEDE2000 between two linear-sRGB images (test tool).
 * usage: deltae A.exr B.exr  → prints "mean M max X" (ΔE00, D65 white, Y = 1 at white).
 *        deltae --mask MASK.exr A B  → the same over the pixels where MASK's first channel
 *        is below 0.5 only (e.g. those the rain does not reach)
 *        deltae --hue LINEAR.exr ENCODED.png → how a tone curve kept hues: CIELAB hue
 *        angle of each colourful pixel (chroma above 20 in LINEAR) against the same pixel
 *        of the sRGB-encoded PNG decoded, and the share of PNG pixels with a clipped
 *        channel: "hue mean M max X deg over N pixels; clipped C %".
 * Colour science written here from the CIE formulas, independent of the compositor. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../common/colour.h"
#include "../../common/image_io.h"

#include "../../common/maths.h"

static double lab_f(double t)
{
    return t > 216.0 / 24389.0 ? cbrt(t) : (24389.0 / 27.0 * t + 16.0) / 116.0;
}

/* Linear sRGB (IEC 61966-2-1 matrix) → CIELAB under D65. */
static void lab(const float *rgb, double out[3])
{
    double r = rgb[0], g = rgb[1], b = rgb[2];
    double x = 0.4124564 * r + 0.3575761 * g + 0.1804375 * b;
    double y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
    double z = 0.0193339 * r + 0.1191920 * g + 0.9503041 * b;
    double fx = lab_f(x / 0.95047), fy = lab_f(y), fz = lab_f(z / 1.08883);
    out[0] = 116 * fy - 16;
    out[1] = 500 * (fx - fy);
    out[2] = 200 * (fy - fz);
}

static int by_value(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double deg(double r) { return r * 180.0 / PI; }
static double rad(double d) { return d * PI / 180.0; }

/* Sharma, Wu, Dalal (2005) formulation of CIEDE2000. */
static double de2000(const double l1[3], const double l2[3])
{
    double c1 = hypot(l1[1], l1[2]), c2 = hypot(l2[1], l2[2]), cm = 0.5 * (c1 + c2);
    double g = 0.5 * (1 - sqrt(pow(cm, 7) / (pow(cm, 7) + pow(25.0, 7))));
    double a1 = (1 + g) * l1[1], a2 = (1 + g) * l2[1];
    double cp1 = hypot(a1, l1[2]), cp2 = hypot(a2, l2[2]);
    double h1 = (a1 == 0 && l1[2] == 0) ? 0 : deg(atan2(l1[2], a1));
    double h2 = (a2 == 0 && l2[2] == 0) ? 0 : deg(atan2(l2[2], a2));
    if (h1 < 0) h1 += 360;
    if (h2 < 0) h2 += 360;
    double dl = l2[0] - l1[0], dc = cp2 - cp1, dh = 0;
    if (cp1 * cp2 != 0) {
        dh = h2 - h1;
        if (dh > 180) dh -= 360;
        else if (dh < -180) dh += 360;
    }
    double dH = 2 * sqrt(cp1 * cp2) * sin(rad(dh) / 2);
    double lm = 0.5 * (l1[0] + l2[0]), cpm = 0.5 * (cp1 + cp2), hm = h1 + h2;
    if (cp1 * cp2 != 0) {
        if (fabs(h1 - h2) <= 180) hm = 0.5 * (h1 + h2);
        else hm = (h1 + h2 < 360) ? 0.5 * (h1 + h2 + 360) : 0.5 * (h1 + h2 - 360);
    }
    double t = 1 - 0.17 * cos(rad(hm - 30)) + 0.24 * cos(rad(2 * hm)) + 0.32 * cos(rad(3 * hm + 6)) -
               0.20 * cos(rad(4 * hm - 63));
    double dtheta = 30 * exp(-pow((hm - 275) / 25, 2));
    double rc = 2 * sqrt(pow(cpm, 7) / (pow(cpm, 7) + pow(25.0, 7)));
    double sl = 1 + 0.015 * pow(lm - 50, 2) / sqrt(20 + pow(lm - 50, 2));
    double sc = 1 + 0.045 * cpm, sh = 1 + 0.015 * cpm * t;
    double rt = -sin(rad(2 * dtheta)) * rc;
    return sqrt(pow(dl / sl, 2) + pow(dc / sc, 2) + pow(dH / sh, 2) + rt * (dc / sc) * (dH / sh));
}


static int hue_report(const Image *a, const Image *b)
{
    size_t n = (size_t)a->width * a->height, count = 0, clipped = 0;
    double sum = 0, worst = 0;
    for (size_t p = 0; p < n; p++) {
        const float *e = b->pixels + p * b->channels;
        float lin[3];
        int clip = 0;
        for (int c = 0; c < 3; c++) {
            lin[c] = (float)colour_srgb_decode(e[c]);
            clip |= e[c] >= 254.5f / 255.0f;
        }
        clipped += clip;
        double la[3], lb[3];
        lab(a->pixels + p * a->channels, la);
        lab(lin, lb);
        if (hypot(la[1], la[2]) < 20 || hypot(lb[1], lb[2]) < 1)
            continue;
        double d = fabs(deg(atan2(la[2], la[1]) - atan2(lb[2], lb[1])));
        if (d > 180)
            d = 360 - d;
        sum += d;
        worst = fmax(worst, d);
        count++;
    }
    printf("hue mean %.3f max %.3f deg over %zu pixels; clipped %.4f %%\n", count ? sum / count : 0, worst, count,
           100.0 * clipped / n);
    return 0;
}

int main(int argc, char **argv)
{
    Image a, b, mask = { 0 };
    char err[1024];
    if (argc == 5 && strcmp(argv[1], "--mask") == 0) {
        if (image_read(argv[2], &mask, err, sizeof err)) {
            fprintf(stderr, "deltae: %s\n", err);
            return 2;
        }
        argv += 2;
        argc -= 2;
    }
    int hue = argc == 4 && strcmp(argv[1], "--hue") == 0;
    if (hue) {
        argv++;
        argc--;
    }
    if (argc == 2 && argv[1][0] == '-') { /* self-check on Sharma et al.'s published pair 1 */
        double l1[3] = { 50.0, 2.6772, -79.7751 }, l2[3] = { 50.0, 0.0, -82.7485 };
        printf("%.4f\n", de2000(l1, l2)); /* published: 2.0425 */
        return 0;
    }
    if (argc != 3) {
        fprintf(stderr, "usage: deltae A B\n");
        return 2;
    }
    if (image_read(argv[1], &a, err, sizeof err) || image_read(argv[2], &b, err, sizeof err)) {
        fprintf(stderr, "deltae: %s\n", err);
        return 2;
    }
    if (a.width != b.width || a.height != b.height || a.channels < 3 || b.channels < 3) {
        fprintf(stderr, "deltae: images differ in size or have fewer than 3 channels\n");
        return 2;
    }
    if (hue)
        return hue_report(&a, &b);
    if (mask.pixels && (mask.width != a.width || mask.height != a.height)) {
        fprintf(stderr, "deltae: the mask differs in size from the images\n");
        return 2;
    }
    double sum = 0, worst = 0;
    size_t n = (size_t)a.width * a.height, at = 0;
    double *all = malloc(sizeof(double) * n);
    if (!all) {
        fprintf(stderr, "deltae: out of memory\n");
        return 2;
    }
    size_t used = 0;
    for (size_t p = 0; p < n; p++) {
        double la[3], lb[3];
        if (mask.pixels && !(mask.pixels[p * (size_t)mask.channels] < 0.5f))
            continue;
        lab(a.pixels + p * a.channels, la);
        lab(b.pixels + p * b.channels, lb);
        double d = de2000(la, lb);
        sum += d;
        if (d > worst) {
            worst = d;
            at = p;
        }
        all[used++] = d;
    }
    if (!used) {
        fprintf(stderr, "deltae: the mask leaves no pixel to compare\n");
        return 2;
    }
    n = used;
    qsort(all, n, sizeof *all, by_value);
    /* "mean M max X pixels N p99 P at COLUMN ROW": the worst pixel's place last. */
    printf("mean %.4f max %.4f pixels %zu p99 %.4f at %zu %zu\n", sum / n, worst, n, all[(n - 1) * 99 / 100],
           at % (size_t)a.width, at / (size_t)a.width);
    free(all);
    image_free(&a);
    image_free(&b);
    image_free(&mask);
    return 0;
}
