/* rainsplit.c — what the rain changes in a scene (test tool).
 *
 * usage: rainsplit DRY_BASE RAIN_BASE DRY_FINAL RAIN_SCENE RAIN_FINAL RAIN_ONLY [VIEW]
 * Two renders of one scene, without rain (DRY) and with it: their base passes (the scene
 * sampled without adaptive anti-aliasing), the dry output, the rain render's scene pass
 * and output, and its rain light alone (RAIN_ONLY=1); all linear sRGB EXR. Prints
 *   unchanged N  pixels the rain does not reach: the two base passes agree to 1e-4
 *   leak L       the largest |RAIN_FINAL - DRY_FINAL| there, over DRY_FINAL's brightest
 *                channel (no rain light or extinction where there is no rain)
 *   rest R       the largest |RAIN_FINAL - RAIN_SCENE - RAIN_ONLY| over RAIN_FINAL's
 *                brightest channel: the output is the scene plus the rain's light
 * With iris_view.txt (VIEW), pixels near the bows (36..56 deg from the antisolar point)
 * are left out of "rest": the bows' spectral colours lie outside sRGB, and the gamut
 * mapping of a sum is not the sum of the mappings. */
#include <math.h>
#include <stdio.h>

#include "../../common/image_io.h"
#include "../../common/view.h"

#define NIMG 6

static double top3(const float *v) { return fmax(fabs(v[0]), fmax(fabs(v[1]), fabs(v[2]))); }

int main(int argc, char **argv)
{
    Image im[NIMG];
    View view;
    char err[1024];
    if ((argc != NIMG + 1 && argc != NIMG + 2) || (argc == NIMG + 2 && view_read(argv[NIMG + 1], &view) != 0)) {
        fprintf(stderr, "usage: rainsplit DRY_BASE RAIN_BASE DRY_FINAL RAIN_SCENE RAIN_FINAL RAIN_ONLY [VIEW]\n");
        return 2;
    }
    for (int k = 0; k < NIMG; k++)
        if (image_read(argv[k + 1], &im[k], err, sizeof err) != 0) {
            fprintf(stderr, "rainsplit: %s\n", err);
            return 2;
        }
    for (int k = 0; k < NIMG; k++)
        if (im[k].channels < 3 || im[k].width != im[2].width || im[k].height != im[2].height) {
            fprintf(stderr, "rainsplit: %s is not a 3-channel image of the output's size\n", argv[k + 1]);
            return 2;
        }
    double leak = 0, rest = 0;
    size_t unchanged = 0, n = (size_t)im[2].width * im[2].height;
    for (size_t p = 0; p < n; p++) {
        const float *v[NIMG];
        for (int k = 0; k < NIMG; k++)
            v[k] = im[k].pixels + p * im[k].channels;
        int same = 1;
        for (int c = 0; c < 3; c++)
            same = same && fabs(v[0][c] - v[1][c]) <= 1e-4 * fmax(fabs(v[0][c]), 1e-3);
        if (same) {
            unchanged++;
            for (int c = 0; c < 3; c++)
                leak = fmax(leak, fabs(v[4][c] - v[2][c]) / fmax(top3(v[2]), 0.01));
        }
        if (argc == NIMG + 2) {
            double alpha, az, ray_y;
            view_pixel(&view, (double)(p % (size_t)im[2].width), (double)(p / (size_t)im[2].width), &alpha, &az,
                       &ray_y);
            if (alpha >= 36 && alpha <= 56)
                continue;
        }
        for (int c = 0; c < 3; c++)
            rest = fmax(rest, fabs(v[4][c] - v[3][c] - v[5][c]) / fmax(top3(v[4]), 1e-6));
    }
    printf("unchanged %zu leak %.6f rest %.6f\n", unchanged, leak, rest);
    for (int k = 0; k < NIMG; k++)
        image_free(&im[k]);
    return 0;
}
