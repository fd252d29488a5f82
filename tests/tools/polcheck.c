/* polcheck.c — measures the rain's polarization in rendered images (test tool).
 *
 * Every pixel's angle α from the antisolar point and its azimuth round it come from a
 * calibration render of the same camera (cameras.pov's Calib=2: R = α / 180 deg, G =
 * (azimuth + 180) / 360, 0 the bows' top), so any camera is measured without a camera
 * model here. The bow's local direction t in the image is worked out here from that
 * image alone: perpendicular to the gradient of α (central differences, y up).
 * Luminance is Y of linear sRGB; the Stokes EXR is the compositor's --stokes output
 * (R, G, B, DoP, S0.RGB, S1.RGB, S2.RGB).
 *
 * usage: polcheck --peak CALIB STOKES AZ_LO AZ_HI A_LO A_HI
 *   over pixels with azimuth in AZ_LO..AZ_HI deg: the α bin (0.1 deg) of the largest mean
 *   S0 luminance within A_LO..A_HI, and the degree of polarization of the light there,
 *   |Σ S1, Σ S2| / Σ S0 of the luminance after turning each pixel's S1, S2 into the bow's
 *   own axes: prints "peak_deg P dop D pixels N".
 *
 * usage: polcheck --filter CALIB STOKES FILTERED PSI AZ_LO AZ_HI A_LO A_HI
 *   the luminance the polarizer at PSI deg lets through (FILTERED, an EXR of the same
 *   render through it) over the unfiltered (STOKES's S0), summed over the pixels chosen as
 *   above with light above 2 % of their largest; and what an ideal polarizer passes of
 *   light of the measured degree of polarization D polarized along t: the mean over those
 *   pixels, by their light, of (1 + D cos 2(PSI - t)) / 2. Also the worst difference (deg)
 *   between each pixel's angle of polarization, 1/2 atan2(S2, S1), and t.
 *   prints "ratio R expect E dop D chi_worst_deg C pixels N".
 *
 * usage: polcheck --band-peak CALIB ALONG ACROSS K AZ_LO AZ_HI A_LO A_HI BIN_DEG
 *   band K (channel K of rain.exr files: the filter along the bow, and across it) over the
 *   pixels chosen as above, in bins of BIN_DEG: the bin of the largest mean of both within
 *   A_LO..A_HI, and there (along - across) / (along + across): prints
 *   "peak_deg P dop D pixels N". */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../common/image_io.h"
#include "../../common/maths.h"

enum { CH_DOP = 3, CH_S0 = 4, CH_S1 = 7, CH_S2 = 10, STOKES_CH = 13 };

static double luma(const float *rgb) { return 0.2126729 * rgb[0] + 0.7151522 * rgb[1] + 0.0721750 * rgb[2]; }

static int load(const char *path, Image *img, int channels)
{
    char err[1024];
    if (image_read(path, img, err, sizeof err) != 0) {
        fprintf(stderr, "polcheck: %s\n", err);
        return -1;
    }
    if (img->channels < channels) {
        fprintf(stderr, "polcheck: '%s' has %d channels, not %d\n", path, img->channels, channels);
        return -1;
    }
    return 0;
}

static double alpha_at(const Image *c, int x, int y) { return 180.0 * c->pixels[((size_t)y * c->width + x) * c->channels]; }

/* The bow's direction at (x, y) from the calibration's α: 2t as an angle (rad). */
static int bow_dir2(const Image *c, int x, int y, double *two_t)
{
    if (x < 1 || y < 1 || x + 1 >= c->width || y + 1 >= c->height)
        return -1;
    double gx = 0.5 * (alpha_at(c, x + 1, y) - alpha_at(c, x - 1, y));
    double gy = -0.5 * (alpha_at(c, x, y + 1) - alpha_at(c, x, y - 1)); /* y up */
    if (!(gx * gx + gy * gy > 0))
        return -1;
    *two_t = 2.0 * (atan2(gy, gx) + 0.5 * PI);
    return 0;
}

typedef struct {
    double az_lo, az_hi, a_lo, a_hi;
} Sel;

static int chosen(const Image *c, size_t i, const Sel *s)
{
    double a = 180.0 * c->pixels[i * c->channels], az = 360.0 * c->pixels[i * c->channels + 1] - 180.0;
    return a >= s->a_lo && a <= s->a_hi && az >= s->az_lo && az <= s->az_hi;
}

static int peak(const Image *c, const Image *st, const Sel *s)
{
    enum { NB = 1800 };
    static double s0[NB], q[NB];
    static int n[NB];
    for (int y = 0; y < c->height; y++)
        for (int x = 0; x < c->width; x++) {
            size_t i = (size_t)y * c->width + x;
            double two_t;
            if (!chosen(c, i, s) || bow_dir2(c, x, y, &two_t) != 0)
                continue;
            const float *p = st->pixels + i * st->channels;
            int b = (int)(alpha_at(c, x, y) / 0.1);
            if (b < 0 || b >= NB)
                continue;
            /* S1, S2 in the bow's axes: along the bow (+) against across it */
            double s1 = luma(p + CH_S1), s2 = luma(p + CH_S2);
            s0[b] += luma(p + CH_S0);
            q[b] += s1 * cos(two_t) + s2 * sin(two_t);
            n[b]++;
        }
    int best = -1;
    for (int b = (int)(s->a_lo / 0.1); b <= (int)(s->a_hi / 0.1) && b < NB; b++)
        if (n[b] >= 3 && (best < 0 || s0[b] / n[b] > s0[best] / n[best]))
            best = b;
    if (best < 0) {
        fprintf(stderr, "polcheck: no lit pixels in the selection\n");
        return 1;
    }
    printf("peak_deg %.2f dop %.5f pixels %d\n", (best + 0.5) * 0.1, q[best] / s0[best], n[best]);
    return 0;
}

static int filter(const Image *c, const Image *st, const Image *f, double psi_deg, const Sel *s)
{
    double top = 0;
    for (size_t i = 0; i < (size_t)c->width * c->height; i++)
        if (chosen(c, i, s))
            top = fmax(top, luma(st->pixels + i * st->channels + CH_S0));
    double open = 0, through = 0, expect = 0, dop = 0, chi_worst = 0;
    int n = 0;
    for (int y = 0; y < c->height; y++)
        for (int x = 0; x < c->width; x++) {
            size_t i = (size_t)y * c->width + x;
            const float *p = st->pixels + i * st->channels;
            double two_t, y0 = luma(p + CH_S0);
            if (!chosen(c, i, s) || !(y0 > 0.02 * top) || bow_dir2(c, x, y, &two_t) != 0)
                continue;
            double s1 = luma(p + CH_S1), s2 = luma(p + CH_S2), d = sqrt(s1 * s1 + s2 * s2) / y0;
            open += y0;
            through += luma(f->pixels + i * f->channels);
            expect += y0 * 0.5 * (1.0 + d * cos(2.0 * psi_deg * PI / 180.0 - two_t));
            dop += y0 * d;
            if (d > 0.3) { /* the angle of polarization against the bow's direction */
                double e = fabs(remainder(atan2(s2, s1) - two_t, 2.0 * PI)) * 0.5 * 180.0 / PI;
                chi_worst = fmax(chi_worst, e);
            }
            n++;
        }
    if (!n) {
        fprintf(stderr, "polcheck: no lit pixels in the selection\n");
        return 1;
    }
    printf("ratio %.5f expect %.5f dop %.5f chi_worst_deg %.3f pixels %d\n", through / open, expect / open,
           dop / open, chi_worst, n);
    return 0;
}

static int band_peak(const Image *c, const Image *along, const Image *across, int k, const Sel *s, double bin_deg)
{
    enum { NB = 20000 };
    static double sa[NB], sc[NB];
    static int n[NB];
    if (k < 0 || k >= along->channels || k >= across->channels || !(bin_deg >= 0.01)) {
        fprintf(stderr, "polcheck: no band %d, or a bin under 0.01 deg\n", k);
        return 1;
    }
    for (size_t i = 0; i < (size_t)c->width * c->height; i++) {
        int b = (int)(180.0 * c->pixels[i * c->channels] / bin_deg);
        if (!chosen(c, i, s) || b < 0 || b >= NB)
            continue;
        sa[b] += along->pixels[i * along->channels + k];
        sc[b] += across->pixels[i * across->channels + k];
        n[b]++;
    }
    int best = -1;
    for (int b = (int)(s->a_lo / bin_deg); b <= (int)(s->a_hi / bin_deg) && b < NB; b++)
        if (n[b] >= 3 && (best < 0 || (sa[b] + sc[b]) / n[b] > (sa[best] + sc[best]) / n[best]))
            best = b;
    if (best < 0 || !(sa[best] + sc[best] > 0)) {
        fprintf(stderr, "polcheck: no lit pixels in the selection\n");
        return 1;
    }
    printf("peak_deg %.4f dop %.5f pixels %d\n", (best + 0.5) * bin_deg, (sa[best] - sc[best]) / (sa[best] + sc[best]),
           n[best]);
    return 0;
}

int main(int argc, char **argv)
{
    if (argc == 11 && !strcmp(argv[1], "--band-peak")) {
        Image c, a, b;
        if (load(argv[2], &c, 2) || load(argv[3], &a, 1) || load(argv[4], &b, 1))
            return 1;
        if (a.width != c.width || a.height != c.height || b.width != c.width || b.height != c.height) {
            fprintf(stderr, "polcheck: the images differ in size\n");
            return 1;
        }
        Sel s = { atof(argv[6]), atof(argv[7]), atof(argv[8]), atof(argv[9]) };
        int rc = band_peak(&c, &a, &b, atoi(argv[5]), &s, atof(argv[10]));
        image_free(&c);
        image_free(&a);
        image_free(&b);
        return rc;
    }
    int is_peak = argc == 8 && !strcmp(argv[1], "--peak"), is_filter = argc == 10 && !strcmp(argv[1], "--filter");
    if (!is_peak && !is_filter) {
        fputs("usage: polcheck --peak CALIB STOKES AZ_LO AZ_HI A_LO A_HI\n"
              "       polcheck --filter CALIB STOKES FILTERED PSI AZ_LO AZ_HI A_LO A_HI\n"
              "       polcheck --band-peak CALIB ALONG ACROSS K AZ_LO AZ_HI A_LO A_HI BIN_DEG\n",
              stderr);
        return 2;
    }
    Image c, st, f = { 0 };
    const char *const *a = (const char *const *)argv + (is_peak ? 4 : 6);
    Sel s = { atof(a[0]), atof(a[1]), atof(a[2]), atof(a[3]) };
    if (load(argv[2], &c, 2) || load(argv[3], &st, STOKES_CH) || (is_filter && load(argv[4], &f, 3)))
        return 1;
    if (c.width != st.width || c.height != st.height || (is_filter && (f.width != c.width || f.height != c.height))) {
        fprintf(stderr, "polcheck: the images differ in size\n");
        return 1;
    }
    int rc = is_peak ? peak(&c, &st, &s) : filter(&c, &st, &f, atof(argv[5]), &s);
    image_free(&c);
    image_free(&st);
    image_free(&f);
    return rc;
}
