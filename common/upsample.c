/* upsample.c — Smits-style basis spectra by coordinate descent on a convex box QP. */
#include "upsample.h"

#include <math.h>

#define FIT_WEIGHT 1e4    /* colour error against roughness: colour wins by far */
#define SWEEPS 20000

const char *const upsample_names[UPSAMPLE_BASES] = { "White", "Cyan", "Magenta", "Yellow",
                                                     "Red", "Green", "Blue" };
const double upsample_targets[UPSAMPLE_BASES][3] = {
    { 1, 1, 1 }, { 0, 1, 1 }, { 1, 0, 1 }, { 1, 1, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
};

static double clamp01(double v) { return v < 0 ? 0 : v > 1 ? 1 : v; }

/* min FIT_WEIGHT |Σ q_k b_k − t|² + Σ (b_{k+1} − b_k)²  over b ∈ [0, 1]^n */
static void fit(const double (*q)[3], int n, const double t[3], double *b)
{
    double s[3] = { 0, 0, 0 };
    for (int k = 0; k < n; k++) {
        b[k] = 0.5;
        for (int c = 0; c < 3; c++)
            s[c] += q[k][c] * b[k];
    }
    for (int sweep = 0; sweep < SWEEPS; sweep++) {
        for (int k = 0; k < n; k++) {
            double g = 0.0, h = 0.0;
            for (int c = 0; c < 3; c++) {
                g += FIT_WEIGHT * q[k][c] * (s[c] - t[c]);
                h += FIT_WEIGHT * q[k][c] * q[k][c];
            }
            if (k > 0) {
                g += b[k] - b[k - 1];
                h += 1.0;
            }
            if (k < n - 1) {
                g += b[k] - b[k + 1];
                h += 1.0;
            }
            if (h <= 0.0)
                continue;
            double nb = clamp01(b[k] - g / h);
            for (int c = 0; c < 3; c++)
                s[c] += q[k][c] * (nb - b[k]);
            b[k] = nb;
        }
    }
}

void upsample_bases(const double (*srgb_weights)[3], int nbands, double **basis,
                    double residual[UPSAMPLE_BASES])
{
    for (int b = 0; b < UPSAMPLE_BASES; b++) {
        if (b == UPSAMPLE_WHITE)
            for (int k = 0; k < nbands; k++)
                basis[b][k] = 1.0;
        else
            fit(srgb_weights, nbands, upsample_targets[b], basis[b]);
        residual[b] = 0.0;
        for (int c = 0; c < 3; c++) {
            double s = 0.0;
            for (int k = 0; k < nbands; k++)
                s += srgb_weights[k][c] * basis[b][k];
            residual[b] = fmax(residual[b], fabs(s - upsample_targets[b][c]));
        }
    }
}

/* The smallest channel is the white part; of the other two the smaller makes the
 * secondary (cyan, magenta, yellow) and the rest the primary (red, green, blue). */
double upsample_colour(double *const basis[UPSAMPLE_BASES], int k, const double rgb[3])
{
    static const int secondary_without[3] = { UPSAMPLE_CYAN, UPSAMPLE_MAGENTA, UPSAMPLE_YELLOW };
    static const int primary[3] = { UPSAMPLE_RED, UPSAMPLE_GREEN, UPSAMPLE_BLUE };
    int lo = 0;
    for (int c = 1; c < 3; c++)
        if (rgb[c] < rgb[lo])
            lo = c;
    int a = (lo + 1) % 3, b = (lo + 2) % 3; /* the two larger channels */
    int mid = rgb[a] <= rgb[b] ? a : b, top = mid == a ? b : a;
    return rgb[lo] * basis[UPSAMPLE_WHITE][k] + (rgb[mid] - rgb[lo]) * basis[secondary_without[lo]][k] +
           (rgb[top] - rgb[mid]) * basis[primary[top]][k];
}
