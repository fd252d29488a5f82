/* colour.c — the colour arithmetic every program shares (colour.h). */
#include "colour.h"

#include <math.h>

void colour_xyz_to_srgb(const double m[3][3], const double xyz[3], double rgb[3])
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

int colour_invert(const double m[3][3], double inv[3][3])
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

double colour_srgb_encode(double x)
{
    return x <= COLOUR_SRGB_LINEAR_KNEE ? COLOUR_SRGB_SLOPE * x
                                        : COLOUR_SRGB_SCALE * pow(x, 1.0 / COLOUR_SRGB_POWER) - COLOUR_SRGB_OFFSET;
}

double colour_srgb_decode(double w)
{
    return w < COLOUR_SRGB_ENCODED_KNEE ? w / COLOUR_SRGB_SLOPE
                                        : pow((w + COLOUR_SRGB_OFFSET) / COLOUR_SRGB_SCALE, COLOUR_SRGB_POWER);
}

double colour_srgb_encode_clipped(double v)
{
    if (!(v > 0.0))
        return 0.0;
    return v >= 1.0 ? 1.0 : colour_srgb_encode(v);
}
