/* bandcmp.c — compares two per-band rain images (rain.exr: band k in channel k), band by
 * band, against the second image's brightest pixel in that band (test tool).
 *
 * usage: bandcmp A.exr B.exr
 * prints per band "band K peak P max M p99 Q" (M, Q: the largest and the 99th-percentile
 * |A - B| over all pixels, as fractions of P), then "worst max M p99 Q" over the bands. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "../../common/image_io.h"

static int by_value(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv)
{
    Image a, b;
    char err[1024];
    if (argc != 3) {
        fprintf(stderr, "usage: bandcmp A.exr B.exr\n");
        return 2;
    }
    if (image_read(argv[1], &a, err, sizeof err) || image_read(argv[2], &b, err, sizeof err)) {
        fprintf(stderr, "bandcmp: %s\n", err);
        return 2;
    }
    if (a.width != b.width || a.height != b.height || a.channels != b.channels) {
        fprintf(stderr, "bandcmp: the images differ in size or channels\n");
        return 2;
    }
    size_t n = (size_t)a.width * a.height;
    double *d = malloc(sizeof(double) * n), worst_max = 0, worst_p99 = 0;
    if (!d)
        return 2;
    for (int k = 0; k < a.channels; k++) {
        double peak = 0, mx = 0;
        for (size_t p = 0; p < n; p++) {
            double va = a.pixels[p * a.channels + k], vb = b.pixels[p * b.channels + k];
            peak = fmax(peak, vb);
            d[p] = fabs(va - vb);
            mx = fmax(mx, d[p]);
        }
        qsort(d, n, sizeof *d, by_value);
        double p99 = d[(n - 1) * 99 / 100];
        if (peak <= 0)
            peak = 1;
        printf("band %d peak %.6g max %.6f p99 %.6f\n", k, peak, mx / peak, p99 / peak);
        worst_max = fmax(worst_max, mx / peak);
        worst_p99 = fmax(worst_p99, p99 / peak);
    }
    printf("worst max %.6f p99 %.6f\n", worst_max, worst_p99);
    free(d);
    image_free(&a);
    image_free(&b);
    return 0;
}
