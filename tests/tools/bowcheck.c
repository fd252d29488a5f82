/* bowcheck.c — measures the bows in rendered band images (test tool).
 *
 * usage: bowcheck VIEW BLUE[:CH] GREEN[:CH] RED[:CH]
 * VIEW is iris_view.txt (written by Iris_Camera in the band folder); the three images
 * are the shortest, middle and longest band of a rain-only render (Iris_Rain_Only).
 * For every pixel it recomputes the camera ray as POV-Ray does, and so the angle alpha from
 * the antisolar point and the azimuth around it (0 = up, + = right). It prints TAP lines
 * for the physics a rainbow must show in the default scene's geometry: a lit sector
 * left of the antisolar point (azimuth -50..-15 deg) and a sector in the ridge's shadow
 * on the right (+30..+60 deg).
 *
 * usage: bowcheck --profile [--bin-deg D] VIEW IMAGE[:CH] AZ_LO AZ_HI
 * prints the image's mean over azimuths AZ_LO..AZ_HI (deg) against alpha as CSV
 * (alpha_deg,mean,pixels: the bin's centre, its pixels' mean and how many, for the bins of
 * 3 pixels or more), for scenes of any geometry (tests/render/wave_scenes.sh). The bins are
 * D deg wide (0.02..10; 0.25 if not given), from alpha 0 to 100 deg.
 *
 * usage: bowcheck --alpha-profile [--bin-deg D] ALPHA[:CH] IMAGE[:CH] [AZ_CH AZ_LO AZ_HI]
 * the same profile over all pixels, alpha read per pixel from an image (degrees / 180):
 * a render of the scene whose sky encodes each ray's angle from the antisolar point, so
 * any camera (fisheye, rolled) is measured without a camera model here; with AZ_CH, only
 * the pixels whose azimuth in that channel of ALPHA ((deg + 180) / 360) lies in
 * AZ_LO..AZ_HI deg.
 *
 * usage: bowcheck --worst-band [--bin-deg D] (--profile VIEW AZ_LO AZ_HI
 *                 | --alpha-profile ALPHA[:CH] [--az AZ_CH AZ_LO AZ_HI]) A.exr B.exr [LO HI]
 * the profile above of every channel (band) of A and of B, in one run: prints "band worst",
 * the band (from 1) whose profiles differ most and by how much, as a fraction of B's peak,
 * over the bins both have (3 pixels or more), with alpha in LO..HI deg if given.
 *
 * usage: bowcheck --bows VIEW RAIN[:CH] PRIMARY_DEG SECONDARY_DEG
 * where the camera model puts the bows, for the compositor's report (bowview.c) to be
 * checked against: prints "X Y P S", the antisolar point in pixels from the image's top
 * left corner (pixel centres at .5), and the shares of the circles at PRIMARY_DEG and
 * SECONDARY_DEG in view, in 5 deg bins of azimuth: a bin counts where the circle crosses a
 * pixel with rain light in RAIN (above 1e-4 of its largest). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../compositor/cli.h"
#include "../../common/image_io.h"
#include "../../common/view.h"
#include "../lib/tap.h"

#include "../../common/maths.h"
#define MAX_BINS 5000 /* alpha 0..100 deg in bins of 0.02 deg or more */

/* The profiles' bin width (deg) and how many bins cover alpha 0..100 deg (--bin-deg). */
static double bin_deg = 0.25;
static int nbins = 400;

typedef struct {
    double sum[MAX_BINS];
    int count[MAX_BINS];
} Profile;

static double mean(const Profile *p, int b) { return p->count[b] ? p->sum[b] / p->count[b] : 0.0; }

/* Bin centre (deg) of the largest mean in [lo, hi) deg. */
static double peak(const Profile *p, double lo, double hi, double *value)
{
    int best = -1;
    for (int b = (int)(lo / bin_deg); b < (int)(hi / bin_deg); b++)
        if (p->count[b] >= 3 && (best < 0 || mean(p, b) > mean(p, best)))
            best = b;
    *value = best < 0 ? 0.0 : mean(p, best);
    return best < 0 ? -1.0 : (best + 0.5) * bin_deg;
}

static double average(const Profile *p, double lo, double hi)
{
    double s = 0;
    int n = 0;
    for (int b = (int)(lo / bin_deg); b < (int)(hi / bin_deg); b++) {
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

/* Each pixel's alpha bin (-1: left out), by the view's camera over azimuths lo..hi deg.
 * NULL if the view cannot be read; *w, *h its size. */
static int *view_bins(const char *path, double lo, double hi, int *w, int *h)
{
    View v;
    if (view_read(path, &v) != 0)
        return NULL;
    int *bin = malloc(sizeof(int) * (size_t)v.width * (size_t)v.height);
    for (int j = 0; bin && j < v.height; j++)
        for (int i = 0; i < v.width; i++) {
            double alpha, az, ray_y;
            view_pixel(&v, i, j, &alpha, &az, &ray_y);
            int b = (int)(alpha / bin_deg);
            bin[(size_t)j * v.width + i] = (b >= nbins || az < lo || az > hi) ? -1 : b;
        }
    *w = v.width, *h = v.height;
    return bin;
}

/* The same from an alpha image (deg / 180) ALPHA[:CH]; with caz >= 0, only pixels whose
 * azimuth in that channel ((deg + 180) / 360) lies in lo..hi deg. */
static int *alpha_bins(const char *arg, int caz, double lo, double hi, int *w, int *h)
{
    Image a;
    int ca;
    if (load(arg, &a, &ca) != 0)
        return NULL;
    if (caz >= a.channels) {
        fprintf(stderr, "bowcheck: '%s' has no channel %d\n", arg, caz);
        image_free(&a);
        return NULL;
    }
    int *bin = malloc(sizeof(int) * (size_t)a.width * (size_t)a.height);
    for (size_t i = 0; bin && i < (size_t)a.width * a.height; i++) {
        int b = (int)(180.0 * a.pixels[i * a.channels + ca] / bin_deg);
        double az = caz >= 0 ? 360.0 * a.pixels[i * a.channels + caz] - 180.0 : 0.0;
        bin[i] = (b < 0 || b >= nbins || (caz >= 0 && (az < lo || az > hi))) ? -1 : b;
    }
    *w = a.width, *h = a.height;
    image_free(&a);
    return bin;
}

/* Mean of image channel ch per alpha bin, over the pixels bin[] keeps. */
static void channel_profile(const Image *img, int ch, const int *bin, Profile *p)
{
    memset(p, 0, sizeof *p);
    for (size_t i = 0; i < (size_t)img->width * img->height; i++)
        if (bin[i] >= 0) {
            p->sum[bin[i]] += img->pixels[i * img->channels + ch];
            p->count[bin[i]]++;
        }
}

/* Prints IMAGE[:CH]'s profile over the pixels bin[] keeps (a w x h image) as CSV. */
static int print_profile(const int *bin, int w, int h, const char *arg)
{
    Image img;
    int ch;
    Profile p;
    if (load(arg, &img, &ch) != 0 || img.width != w || img.height != h)
        return 2;
    channel_profile(&img, ch, bin, &p);
    puts("alpha_deg,mean,pixels");
    for (int b = 0; b < nbins; b++)
        if (p.count[b] >= 3)
            printf("%.3f,%.6g,%d\n", (b + 0.5) * bin_deg, mean(&p, b), p.count[b]);
    image_free(&img);
    return 0;
}

static int profile(int argc, char **argv)
{
    int w = 0, h = 0, *bin = argc == 6 ? view_bins(argv[2], atof(argv[4]), atof(argv[5]), &w, &h) : NULL;
    int rc = bin ? print_profile(bin, w, h, argv[3]) : 2;
    if (rc)
        fprintf(stderr, "usage: bowcheck --profile [--bin-deg D] VIEW IMAGE[:CH] AZ_LO AZ_HI\n");
    free(bin);
    return rc;
}

/* --alpha-profile ALPHA[:CH] IMAGE[:CH] [AZ_CH LO HI]: IMAGE's mean per bin of the angle
 * ALPHA holds (deg / 180); with AZ_CH, only pixels whose azimuth in that channel of ALPHA
 * ((deg + 180) / 360) lies in LO..HI deg. */
static int alpha_profile(int argc, char **argv)
{
    int w = 0, h = 0, *bin = NULL;
    if (argc == 4)
        bin = alpha_bins(argv[2], -1, 0, 0, &w, &h);
    else if (argc == 7 && atoi(argv[4]) >= 0)
        bin = alpha_bins(argv[2], atoi(argv[4]), atof(argv[5]), atof(argv[6]), &w, &h);
    int rc = bin ? print_profile(bin, w, h, argv[3]) : 2;
    if (rc)
        fprintf(stderr, "usage: bowcheck --alpha-profile [--bin-deg D] ALPHA[:CH] IMAGE[:CH] [AZ_CH LO HI]\n");
    free(bin);
    return rc;
}

/* How --worst-band bins each pixel: by the view's camera within an azimuth sector, or by
 * an alpha image; *next is the argument after that choice. */
static int *bins_of(int argc, char **argv, int *next, int *w, int *h)
{
    if (argc > 5 && strcmp(argv[2], "--profile") == 0) {
        *next = 6;
        return view_bins(argv[3], atof(argv[4]), atof(argv[5]), w, h);
    }
    if (argc > 7 && strcmp(argv[2], "--alpha-profile") == 0 && strcmp(argv[4], "--az") == 0) {
        *next = 8;
        return alpha_bins(argv[3], atoi(argv[5]), atof(argv[6]), atof(argv[7]), w, h);
    }
    if (argc > 3 && strcmp(argv[2], "--alpha-profile") == 0) {
        *next = 4;
        return alpha_bins(argv[3], -1, 0, 0, w, h);
    }
    return NULL;
}

static int worst_band(int argc, char **argv)
{
    int next = 0, w = 0, h = 0;
    int *bin = bins_of(argc, argv, &next, &w, &h);
    Image a, b;
    char err[1024];
    if (!bin || (argc != next + 2 && argc != next + 4) || image_read(argv[next], &a, err, sizeof err) != 0 ||
        image_read(argv[next + 1], &b, err, sizeof err) != 0 || a.width != w || a.height != h ||
        b.width != w || b.height != h || a.channels != b.channels) {
        fprintf(stderr, "usage: bowcheck --worst-band [--bin-deg D] (--profile VIEW AZ_LO AZ_HI | "
                        "--alpha-profile ALPHA[:CH]) A.exr B.exr [LO HI] (same size and channels)\n");
        free(bin);
        return 2;
    }
    double lo = argc == next + 4 ? atof(argv[next + 2]) : 0, hi = argc == next + 4 ? atof(argv[next + 3]) : 180;
    int at = 0;
    double worst = 0;
    for (int k = 0; k < a.channels; k++) {
        Profile pa, pb;
        channel_profile(&a, k, bin, &pa);
        channel_profile(&b, k, bin, &pb);
        double d = 0, top = 0;
        for (int i = 0; i < nbins; i++) {
            double c = (i + 0.5) * bin_deg;
            if (pa.count[i] < 3 || pb.count[i] < 3 || c <= lo || c >= hi)
                continue;
            d = fmax(d, fabs(mean(&pa, i) - mean(&pb, i)));
            top = fmax(top, mean(&pb, i));
        }
        double r = top > 0 ? d / top : 1.0;
        if (k == 0 || r > worst)
            worst = r, at = k;
    }
    printf("%d %.5f\n", at + 1, worst);
    free(bin);
    image_free(&a);
    image_free(&b);
    return 0;
}

/* The share of 5 deg azimuth bins in which the circle at alpha_deg meets rain in img. */
static double circle_in_view(const View *v, const Image *img, int ch, double lit, double alpha_deg)
{
    int hit = 0;
    for (int b = 0; b < 72; b++) {
        int seen = 0;
        for (double psi = 5.0 * b + 0.125; psi < 5.0 * (b + 1) && !seen; psi += 0.25) {
            double i, j; /* bowview's azimuth: counter-clockwise from the right; view's: clockwise from up */
            if (view_find(v, alpha_deg, 90.0 - psi, &i, &j) != 0)
                continue;
            int x = (int)floor(i + 0.5), y = (int)floor(j + 0.5);
            if (x >= 0 && y >= 0 && x < img->width && y < img->height &&
                img->pixels[((size_t)y * img->width + x) * img->channels + ch] > lit)
                seen = 1;
        }
        hit += seen;
    }
    return hit / 72.0;
}

static int bows(int argc, char **argv)
{
    View v;
    Image img;
    int ch;
    if (argc != 6 || view_read(argv[2], &v) != 0 || load(argv[3], &img, &ch) != 0 || img.width != v.width ||
        img.height != v.height) {
        fprintf(stderr, "usage: bowcheck --bows VIEW RAIN[:CH] PRIMARY_DEG SECONDARY_DEG\n");
        return 2;
    }
    double top = 0, x, y;
    for (size_t p = 0; p < (size_t)img.width * img.height; p++)
        top = fmax(top, img.pixels[p * img.channels + ch]);
    if (view_find(&v, 0, 0, &x, &y) != 0)
        x = y = NAN;
    printf("%.3f %.3f %.4f %.4f\n", x + 0.5, y + 0.5, circle_in_view(&v, &img, ch, 1e-4 * top, atof(argv[4])),
           circle_in_view(&v, &img, ch, 1e-4 * top, atof(argv[5])));
    image_free(&img);
    return 0;
}

/* MODE --bin-deg D ...: sets the profiles' bin width and takes the option out of argv.
 * 0 if there is none or D is a width 0.02..10 deg, -1 otherwise. */
static int bin_option(int *argc, char **argv)
{
    if (*argc < 3 || strcmp(argv[2], "--bin-deg") != 0)
        return 0;
    char *end = NULL;
    double d = *argc > 3 ? strtod(argv[3], &end) : 0.0;
    if (!end || end == argv[3] || *end != '\0' || !(d >= 100.0 / MAX_BINS && d <= 10.0)) {
        fprintf(stderr, "bowcheck: --bin-deg wants a width of %.2f..10 deg, not '%s'\n", 100.0 / MAX_BINS,
                *argc > 3 ? argv[3] : "");
        return -1;
    }
    bin_deg = d;
    nbins = (int)(100.0 / d + 1e-9);
    for (int i = 4; i <= *argc; i++) /* argv[argc] is NULL */
        argv[i - 2] = argv[i];
    *argc -= 2;
    return 0;
}

int main(int argc, char **argv)
{
    if (argc > 1 && (strcmp(argv[1], "--profile") == 0 || strcmp(argv[1], "--alpha-profile") == 0 ||
                     strcmp(argv[1], "--worst-band") == 0) && bin_option(&argc, argv) != 0)
        return 2;
    if (argc > 1 && strcmp(argv[1], "--bows") == 0)
        return bows(argc, argv);
    if (argc > 1 && strcmp(argv[1], "--worst-band") == 0)
        return worst_band(argc, argv);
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
            int b = (int)(alpha / bin_deg);
            if (b >= nbins)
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
    for (int b = (int)(36 / bin_deg); b < (int)(57 / bin_deg); b++) {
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
