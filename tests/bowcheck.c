/* bowcheck.c — measures the bows in rendered band images (test tool).
 *
 * usage: bowcheck VIEW BLUE[:CH] GREEN[:CH] RED[:CH]
 * VIEW is iris_view.txt (written by Iris_Camera with Iris_Write_View); the three images
 * are the shortest, middle and longest band of a rain-only render (Iris_Rain_Only).
 * For every pixel it recomputes the camera ray as POV-Ray does, and so the angle alpha from
 * the antisolar point and the azimuth around it (0 = up, + = right). It prints TAP lines
 * for the physics a rainbow must show in the default scene's geometry: a lit sector
 * left of the antisolar point (azimuth -50..-15 deg) and a sector in the ridge's shadow
 * on the right (+30..+60 deg).
 *
 * usage: bowcheck --profile VIEW IMAGE[:CH] AZ_LO AZ_HI
 * prints the image's mean over azimuths AZ_LO..AZ_HI (deg) against alpha as CSV
 * (alpha_deg,mean,pixels), for scenes of any geometry (tests/wave_scenes.sh).
 *
 * usage: bowcheck --alpha-profile ALPHA[:CH] IMAGE[:CH]
 * the same profile over all pixels, alpha read per pixel from an image (degrees / 180):
 * a render of the scene whose sky encodes each ray's angle from the antisolar point, so
 * any camera (fisheye, rolled) is measured without a camera model here. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../compositor/cli.h"
#include "../compositor/image_io.h"
#include "view.h"
#include "tap.h"

#include "../common/maths.h"
#define BIN_DEG 0.25
#define NBINS 400 /* alpha 0..100 deg */

typedef struct {
    double sum[NBINS];
    int count[NBINS];
} Profile;

static double mean(const Profile *p, int b) { return p->count[b] ? p->sum[b] / p->count[b] : 0.0; }

/* Bin centre (deg) of the largest mean in [lo, hi) deg. */
static double peak(const Profile *p, double lo, double hi, double *value)
{
    int best = -1;
    for (int b = (int)(lo / BIN_DEG); b < (int)(hi / BIN_DEG); b++)
        if (p->count[b] >= 3 && (best < 0 || mean(p, b) > mean(p, best)))
            best = b;
    *value = best < 0 ? 0.0 : mean(p, best);
    return best < 0 ? -1.0 : (best + 0.5) * BIN_DEG;
}

static double average(const Profile *p, double lo, double hi)
{
    double s = 0;
    int n = 0;
    for (int b = (int)(lo / BIN_DEG); b < (int)(hi / BIN_DEG); b++) {
        s += p->sum[b];
        n += p->count[b];
    }
    return n ? s / n : 0.0;
}

static int load(const char *arg, Image *img, int *ch)
{
    char path[4096], err[1024];
    if (cli_band_arg(arg, path, sizeof path, ch) != 0 || image_read(path, img, err, sizeof err) != 0) {
        fprintf(stderr, "bowcheck: %s\n", err);
        return -1;
    }
    return *ch < img->channels ? 0 : -1;
}

/* Mean of image channel ch over the sector, per alpha bin. */
static void sector(const View *v, const Image *img, int ch, double az_lo, double az_hi, Profile *p)
{
    for (int j = 0; j < v->height; j++)
        for (int i = 0; i < v->width; i++) {
            double alpha, az, ray_y;
            view_pixel(v, i, j, &alpha, &az, &ray_y);
            int b = (int)(alpha / BIN_DEG);
            if (b >= NBINS || az < az_lo || az > az_hi)
                continue;
            p->sum[b] += img->pixels[((size_t)j * v->width + i) * img->channels + ch];
            p->count[b]++;
        }
}

static int profile(int argc, char **argv)
{
    View v;
    Image img;
    int ch;
    Profile p;
    memset(&p, 0, sizeof p);
    if (argc != 6 || view_read(argv[2], &v) != 0 || load(argv[3], &img, &ch) != 0 ||
        img.width != v.width || img.height != v.height) {
        fprintf(stderr, "usage: bowcheck --profile VIEW IMAGE[:CH] AZ_LO AZ_HI\n");
        return 2;
    }
    sector(&v, &img, ch, atof(argv[4]), atof(argv[5]), &p);
    puts("alpha_deg,mean,pixels");
    for (int b = 0; b < NBINS; b++)
        if (p.count[b] >= 3)
            printf("%.3f,%.6g,%d\n", (b + 0.5) * BIN_DEG, mean(&p, b), p.count[b]);
    image_free(&img);
    return 0;
}

/* --alpha-profile ALPHA[:CH] IMAGE[:CH] [AZ_CH LO HI]: IMAGE's mean per bin of the angle
 * ALPHA holds (deg / 180); with AZ_CH, only pixels whose azimuth in that channel of ALPHA
 * ((deg + 180) / 360) lies in LO..HI deg. */
static int alpha_profile(int argc, char **argv)
{
    Image a, img;
    int ca, ch, caz = -1;
    double lo = -180, hi = 180;
    Profile p;
    memset(&p, 0, sizeof p);
    if ((argc != 4 && argc != 7) || load(argv[2], &a, &ca) != 0 || load(argv[3], &img, &ch) != 0 ||
        a.width != img.width || a.height != img.height) {
        fprintf(stderr, "usage: bowcheck --alpha-profile ALPHA[:CH] IMAGE[:CH] [AZ_CH LO HI]\n");
        return 2;
    }
    if (argc == 7) {
        caz = atoi(argv[4]);
        lo = atof(argv[5]);
        hi = atof(argv[6]);
        if (caz < 0 || caz >= a.channels) {
            fprintf(stderr, "bowcheck: '%s' has no channel %d\n", argv[2], caz);
            return 2;
        }
    }
    for (size_t i = 0; i < (size_t)a.width * a.height; i++) {
        int b = (int)(180.0 * a.pixels[i * a.channels + ca] / BIN_DEG);
        if (b < 0 || b >= NBINS)
            continue;
        if (caz >= 0) {
            double az = 360.0 * a.pixels[i * a.channels + caz] - 180.0;
            if (az < lo || az > hi)
                continue;
        }
        p.sum[b] += img.pixels[i * img.channels + ch];
        p.count[b]++;
    }
    puts("alpha_deg,mean,pixels");
    for (int b = 0; b < NBINS; b++)
        if (p.count[b] >= 3)
            printf("%.3f,%.6g,%d\n", (b + 0.5) * BIN_DEG, mean(&p, b), p.count[b]);
    image_free(&a);
    image_free(&img);
    return 0;
}

int main(int argc, char **argv)
{
    if (argc > 1 && strcmp(argv[1], "--profile") == 0)
        return profile(argc, argv);
    if (argc > 1 && strcmp(argv[1], "--alpha-profile") == 0)
        return alpha_profile(argc, argv);
    View v;
    Image img[3];
    int ch[3];
    Profile lit[3], shade[3];
    memset(lit, 0, sizeof lit);
    memset(shade, 0, sizeof shade);
    if (argc != 5 || view_read(argv[1], &v) != 0) {
        fprintf(stderr, "usage: bowcheck VIEW BLUE[:CH] GREEN[:CH] RED[:CH]\n");
        return 2;
    }
    for (int k = 0; k < 3; k++)
        if (load(argv[2 + k], &img[k], &ch[k]) != 0 || img[k].width != v.width || img[k].height != v.height)
            return 2;
    for (int j = 0; j < v.height; j++)
        for (int i = 0; i < v.width; i++) {
            double alpha, az, ray_y;
            view_pixel(&v, i, j, &alpha, &az, &ray_y);
            if (ray_y < 0.01) /* ground: no rain seen there */
                continue;
            int b = (int)(alpha / BIN_DEG);
            if (b >= NBINS)
                continue;
            Profile *p = (az > -50 && az < -15) ? lit : (az > 30 && az < 60) ? shade : NULL;
            if (!p)
                continue;
            for (int k = 0; k < 3; k++) {
                size_t idx = ((size_t)j * v.width + i) * img[k].channels + ch[k];
                p[k].sum[b] += img[k].pixels[idx];
                p[k].count[b]++;
            }
        }
    double pv, p1[3], p2[3], top = 0;
    for (int k = 0; k < 3; k++) {
        p1[k] = peak(&lit[k], 36, 46, &pv);
        if (k == 1)
            top = pv;
        p2[k] = peak(&lit[k], 48, 57, &pv);
    }
    printf("# primary peaks (deg): blue %.2f green %.2f red %.2f; secondary: %.2f %.2f %.2f\n", p1[0], p1[1],
           p1[2], p2[0], p2[1], p2[2]);
    tap_ok(p1[2] > p1[0], "primary: red band peaks outside the violet one (%.2f > %.2f deg)", p1[2], p1[0]);
    tap_ok(p1[1] >= 41 && p1[1] <= 43, "primary of the middle band at about 42 deg (%.2f)", p1[1]);
    tap_ok(p2[2] < p2[0], "secondary reversed: red inside the violet one (%.2f < %.2f deg)", p2[2], p2[0]);
    tap_ok(p2[1] >= 50 && p2[1] <= 52.5, "secondary of the middle band at about 51 deg (%.2f)", p2[1]);
    double dark = average(&lit[1], 44, 49), inside = average(&lit[1], 33, 39);
    tap_ok(dark < inside, "Alexander's dark band (44-49 deg) darker than inside the primary (33-39): %.4g < %.4g",
           dark, inside);
    double shade_max = 0.0;
    int shade_px = 0;
    for (int b = (int)(36 / BIN_DEG); b < (int)(57 / BIN_DEG); b++) {
        shade_max = fmax(shade_max, mean(&shade[1], b));
        shade_px += shade[1].count[b];
    }
    tap_ok(shade_px > 50 && top > 0 && shade_max < 0.02 * top,
           "rain in the ridge's shadow shows no bow: max %.3g vs lit peak %.3g over %d pixels", shade_max, top,
           shade_px);
    for (int k = 0; k < 3; k++)
        image_free(&img[k]);
    return tap_done();
}
