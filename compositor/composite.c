/* composite.c — the per-pixel colour arithmetic of the compositor. */
#include "composite.h"

#include <math.h>

void composite_add_band(double *xyz, size_t npix, const float *src, int stride, int channel,
                        const double weight[3])
{
    for (size_t p = 0; p < npix; p++) {
        double v = src[p * (size_t)stride + (size_t)channel];
        xyz[3 * p + 0] += v * weight[0];
        xyz[3 * p + 1] += v * weight[1];
        xyz[3 * p + 2] += v * weight[2];
    }
}

void composite_srgb(const double m[3][3], const double xyz[3], double rgb[3])
{
    double lo = INFINITY;
    for (int r = 0; r < 3; r++) {
        rgb[r] = m[r][0] * xyz[0] + m[r][1] * xyz[1] + m[r][2] * xyz[2];
        lo = fmin(lo, rgb[r]);
    }
    if (lo >= 0.0)
        return;
    double y = xyz[1];
    if (y <= 0.0) {
        rgb[0] = rgb[1] = rgb[2] = 0.0;
        return;
    }
    /* Luminance of (y, y, y) is y, and luminance is linear: mixing keeps it. */
    double t = y / (y - lo);
    for (int r = 0; r < 3; r++)
        rgb[r] = fmax(0.0, y + t * (rgb[r] - y));
}

double composite_srgb_encode(double v)
{
    if (!(v > 0.0))
        return 0.0;
    if (v >= 1.0)
        return 1.0;
    return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - 0.055;
}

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

int composite_invert(const double m[3][3], double inv[3][3])
{
    double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                 m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                 m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    if (!(fabs(det) > 1e-300))
        return -1;
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) {
            /* cofactor of (c, r), transposed */
            int r1 = (c + 1) % 3, r2 = (c + 2) % 3, c1 = (r + 1) % 3, c2 = (r + 2) % 3;
            inv[r][c] = (m[r1][c1] * m[r2][c2] - m[r1][c2] * m[r2][c1]) / det;
        }
    return 0;
}
