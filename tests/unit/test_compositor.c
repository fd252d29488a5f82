/* test_compositor.c — the compositor binary on synthetic band images.
 * Needs $BIN (compositor) and $TABLES (bands.csv). Flat spectrum → white, one band → its
 * spectral-locus chromaticity, linearity, and every bad input refused with nothing written. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "../../compositor/bandset.h"
#include "../../compositor/composite.h"
#include "../../common/image_io.h"
#include "../../common/cie.h"
#include "../lib/tap.h"

#define W 8
#define H 4

static char dir[256], bin[1024], bands_csv[1024];
static BandSet bands;

static void write_band(const char *name, int channels, float (*fn)(int x, int y, int c))
{
    float px[W * H * 4];
    char path[512], err[512];
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            for (int c = 0; c < channels; c++)
                px[(y * W + x) * channels + c] = fn(x, y, c);
    Image img = { W, H, channels, px };
    snprintf(path, sizeof path, "%s/%s", dir, name);
    if (image_write(path, &img, NULL, 0, err, sizeof err) != 0)
        fprintf(stderr, "# %s\n", err);
}

static float one(int x, int y, int c) { (void)x; (void)y; (void)c; return 1.0f; }
static float zero(int x, int y, int c) { (void)x; (void)y; (void)c; return 0.0f; }
static float ramp_a(int x, int y, int c) { (void)c; return 0.1f + 0.05f * x + 0.02f * y; }
static float ramp_b(int x, int y, int c) { (void)c; return 0.9f - 0.07f * x + 0.03f * y; }
static float nan_px(int x, int y, int c) { (void)c; return x == 3 && y == 1 ? NAN : 0.5f; }
static float inf_px(int x, int y, int c) { (void)c; return x == 0 && y == 0 ? INFINITY : 0.5f; }

/* Runs the compositor with the given image list; returns its exit status. */
static int run(const char *opts, const char *images, const char *stderr_file)
{
    char cmd[16384];
    snprintf(cmd, sizeof cmd, "cd %s && %s/compositor --quiet --bands %s %s %s 2>%s", dir, bin, bands_csv, opts,
             images, stderr_file ? stderr_file : "/dev/null");
    int rc = system(cmd);
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

/* "b00.exr b01.exr ..." with band `special` replaced by `name` (NULL: none). */
static void list(char *buf, size_t len, int n, int special, const char *name)
{
    buf[0] = '\0';
    for (int k = 0; k < n; k++) {
        char one_name[64];
        snprintf(one_name, sizeof one_name, "%s ", k == special && name ? name : "zero.exr");
        strncat(buf, one_name, len - strlen(buf) - 1);
    }
}

static int read_rgb(const char *name, Image *img)
{
    char path[512], err[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    return image_read(path, img, err, sizeof err);
}

static void test_flat(void)
{
    char images[8192];
    Image exr, png;
    write_band("one.exr", 1, one);
    images[0] = '\0';
    for (int k = 0; k < bands.count; k++)
        strcat(images, "one.exr ");
    int rc = run("--png flat.png --exr flat.exr", images, NULL);
    double worst = 1, worst_png = 1;
    if (rc == 0 && read_rgb("flat.exr", &exr) == 0 && read_rgb("flat.png", &png) == 0) {
        worst = 0;
        worst_png = 0;
        for (int p = 0; p < W * H * 3; p++) {
            worst = fmax(worst, fabs(exr.pixels[p] - 1.0));
            worst_png = fmax(worst_png, fabs(png.pixels[p] - 1.0));
        }
        image_free(&exr);
        image_free(&png);
    }
    tap_ok(worst <= 1e-3, "flat unit spectrum gives linear sRGB (1, 1, 1) (worst %.1e)", worst);
    tap_ok(worst_png == 0, "... and PNG (255, 255, 255)");
}

/* ∫ over [lo, hi] of cmf_c · D65, by fine midpoint sums of the linearly interpolated data. */
static void band_xyz(const CieTable *cmf, const CieTable *d65, double lo, double hi, double xyz[3])
{
    int n = 2000;
    double h = (hi - lo) / n;
    xyz[0] = xyz[1] = xyz[2] = 0;
    for (int k = 0; k < n; k++) {
        double l = lo + (k + 0.5) * h;
        double fc = l - cmf->lambda0_nm, fd = l - d65->lambda0_nm;
        int ic = (int)fc, id = (int)fd;
        double e = d65->v[id] + (fd - id) * (d65->v[id + 1] - d65->v[id]);
        for (int c = 0; c < 3; c++) {
            double a = cmf->v[ic * 3 + c], b = cmf->v[(ic + 1) * 3 + c];
            xyz[c] += (a + (fc - ic) * (b - a)) * e * h;
        }
    }
}

static void test_single_band(void)
{
    CieTable cmf, d65;
    char err[512], images[8192], path[1024];
    snprintf(path, sizeof path, "%s/cie1931_2deg_1nm.csv", IRIS_DATA_DIR);
    int ok = cie_load(&cmf, path, 3, err, sizeof err) == 0;
    snprintf(path, sizeof path, "%s/cie_d65_1nm.csv", IRIS_DATA_DIR);
    ok = ok && cie_load(&d65, path, 1, err, sizeof err) == 0;
    write_band("zero.exr", 1, zero);
    double worst = 1;
    int bands_tried = 0;
    for (int k = 0; ok && k < bands.count; k += 4) {
        list(images, sizeof images, bands.count, k, "one.exr");
        Image img;
        if (run("--xyz --exr band.exr", images, NULL) != 0 || read_rgb("band.exr", &img) != 0)
            break;
        double want[3];
        band_xyz(&cmf, &d65, bands.lo_nm[k], bands.hi_nm[k], want);
        double s = img.pixels[0] + img.pixels[1] + img.pixels[2], sw = want[0] + want[1] + want[2];
        double dx = fabs(img.pixels[0] / s - want[0] / sw), dy = fabs(img.pixels[1] / s - want[1] / sw);
        worst = bands_tried ? fmax(worst, fmax(dx, dy)) : fmax(dx, dy);
        bands_tried++;
        image_free(&img);
    }
    tap_ok(bands_tried > 3 && worst < 2e-3,
           "one band alone has the chromaticity of CMF x D65 over that band (%d bands, worst dxy %.1e)",
           bands_tried, worst);
    if (ok) {
        cie_free(&cmf);
        cie_free(&d65);
    }
}

static float ramp_a2(int x, int y, int c) { return 2 * ramp_a(x, y, c); }
static float ramp_b3(int x, int y, int c) { return 3 * ramp_b(x, y, c); }

/* "zero.exr ..." with name_a at band ka and name_b at band kb. */
static void list2(char *buf, size_t len, int ka, const char *name_a, int kb, const char *name_b)
{
    buf[0] = '\0';
    for (int k = 0; k < bands.count; k++) {
        strncat(buf, k == ka ? name_a : k == kb ? name_b : "zero.exr", len - strlen(buf) - 2);
        strcat(buf, " ");
    }
}

static void test_linear(void)
{
    char a[8192], b[8192], m[8192];
    Image ia, ib, im;
    int ka = 7, kb = bands.count - 6;
    write_band("a.exr", 1, ramp_a);
    write_band("b.exr", 1, ramp_b);
    write_band("a2.exr", 1, ramp_a2);
    write_band("b3.exr", 1, ramp_b3);
    list2(a, sizeof a, ka, "a.exr", -1, NULL);
    list2(b, sizeof b, -1, NULL, kb, "b.exr");
    list2(m, sizeof m, ka, "a2.exr", kb, "b3.exr");
    double worst = 1;
    if (run("--xyz --exr la.exr", a, NULL) == 0 && run("--xyz --exr lb.exr", b, NULL) == 0 &&
        run("--xyz --exr lm.exr", m, NULL) == 0 && read_rgb("la.exr", &ia) == 0 && read_rgb("lb.exr", &ib) == 0 &&
        read_rgb("lm.exr", &im) == 0) {
        worst = 0;
        for (int p = 0; p < W * H * 3; p++) {
            double want = 2 * ia.pixels[p] + 3 * ib.pixels[p];
            worst = fmax(worst, fabs(im.pixels[p] - want) / fmax(1e-3, fabs(want)));
        }
        image_free(&ia);
        image_free(&ib);
        image_free(&im);
    }
    tap_ok(worst < 3e-3, "composite(2a in band %d + 3b in band %d) = 2 composite(a) + 3 composite(b) "
                         "(worst relative %.1e, half floats)", ka, kb, worst);
}

static void file_digest(const char *name, char *buf, size_t len)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "rb");
    size_t n = f ? fread(buf, 1, len, f) : 0;
    if (f)
        fclose(f);
    if (n < len)
        memset(buf + n, 0, len - n);
}

/* Exit 2, one stderr line naming the compositor, keep.png untouched, no new outputs. */
static void refuse(const char *what, const char *opts, const char *images)
{
    char before[4096], after[4096], errf[600], line[1024], cmdopts[1024];
    file_digest("keep.png", before, sizeof before);
    snprintf(errf, sizeof errf, "%s/err.txt", dir);
    snprintf(cmdopts, sizeof cmdopts, "--png keep.png --exr new.exr %s", opts);
    int rc = run(cmdopts, images, errf);
    file_digest("keep.png", after, sizeof after);
    FILE *f = fopen(errf, "r");
    int lines = 0, named = 0;
    while (f && fgets(line, sizeof line, f)) {
        if (lines == 0) {
            named = strncmp(line, "compositor: ", 12) == 0;
            line[strcspn(line, "\n")] = '\0';
        }
        lines++;
    }
    if (f)
        fclose(f);
    char newp[512];
    snprintf(newp, sizeof newp, "%s/new.exr", dir);
    struct stat st;
    int clean = stat(newp, &st) != 0 && memcmp(before, after, sizeof before) == 0;
    tap_ok(rc == 2 && lines == 1 && named && clean, "refuses %s (exit %d): %s", what, rc, lines ? line : "");
}

static void test_bad(void)
{
    char ok_list[8192], img[8192], path[512];
    write_band("zero.exr", 1, zero);
    list(ok_list, sizeof ok_list, bands.count, -1, NULL);
    run("--png keep.png", ok_list, NULL); /* a good earlier output that must survive */
    list(img, sizeof img, bands.count - 1, -1, NULL);
    refuse("a missing band", "", img);
    list(img, sizeof img, bands.count + 1, -1, NULL);
    refuse("an extra band", "", img);
    float (*fn)(int, int, int) = zero;
    float px[W * 2 * H];
    for (int k = 0; k < W * 2 * H; k++)
        px[k] = fn(0, 0, 0);
    Image wide = { W * 2, H, 1, px };
    char err[256];
    snprintf(path, sizeof path, "%s/wide.exr", dir);
    image_write(path, &wide, NULL, 0, err, sizeof err);
    list(img, sizeof img, bands.count, 3, "wide.exr");
    refuse("images of different sizes", "", img);
    snprintf(path, sizeof path, "%s/text.exr", dir);
    FILE *f = fopen(path, "w");
    if (f) {
        fputs("not an image\n", f);
        fclose(f);
    }
    list(img, sizeof img, bands.count, 2, "text.exr");
    refuse("an unreadable band image", "", img);
    char cmd[1200];
    snprintf(cmd, sizeof cmd, "cd %s && head -c 300 a.exr > cut.exr", dir);
    if (system(cmd) != 0)
        fputs("# could not make cut.exr\n", stderr);
    list(img, sizeof img, bands.count, 2, "cut.exr");
    refuse("a truncated band image", "", img);
    list(img, sizeof img, bands.count, 4, "nothere.exr");
    refuse("a band image that does not exist", "", img);
    write_band("nan.exr", 1, nan_px);
    list(img, sizeof img, bands.count, 5, "nan.exr");
    refuse("NaN pixels", "", img);
    write_band("inf.exr", 1, inf_px);
    list(img, sizeof img, bands.count, 5, "inf.exr");
    refuse("infinite pixels", "", img);
    list(img, sizeof img, bands.count, 5, "zero.exr:3");
    refuse("a channel the image lacks", "", img);
    list(img, sizeof img, bands.count, -1, NULL);
    refuse("a bad exposure", "--exposure much", img);
    refuse("an unknown option", "--sparkle", img);
    refuse("a polarizer angle that is not a number", "--polarizer north", img);
    refuse("an extinction above 1", "--polarizer 0 --extinction 1.5", img);
    refuse("band images of both polarizations without the bow's direction", "--sp-bands", img);
    refuse("the bow's direction without band images of both polarizations", "--orientation g.exr", img);
    refuse("a missing illuminant file", "--illuminant nowhere.csv", img);
    list(img, sizeof img, bands.count, 5, "nan.exr");
    int rc = run("--repair --exr repaired.exr", img, NULL);
    tap_ok(rc == 0, "--repair composites an image with NaN pixels (exit %d)", rc);
}

static void test_gamut(void)
{
    CieTable cmf, d65;
    char err[512], path[1024];
    snprintf(path, sizeof path, "%s/cie1931_2deg_1nm.csv", IRIS_DATA_DIR);
    if (cie_load(&cmf, path, 3, err, sizeof err) != 0)
        return;
    snprintf(path, sizeof path, "%s/cie_d65_1nm.csv", IRIS_DATA_DIR);
    if (cie_load(&d65, path, 1, err, sizeof err) != 0)
        return;
    double (*w)[3] = malloc(sizeof *w * (size_t)bands.count), white[3] = { 0, 0, 0 }, m[3][3];
    cie_band_weights(&cmf, &d65, &bands, w);
    for (int k = 0; k < bands.count; k++)
        for (int c = 0; c < 3; c++)
            white[c] += w[k][c];
    cie_srgb_matrix(white, m);
    int nonneg = 1;
    double lum_err = 0;
    for (int k = 0; k < bands.count; k++) {
        double rgb[3];
        colour_xyz_to_srgb(m, w[k], rgb);
        nonneg &= rgb[0] >= 0 && rgb[1] >= 0 && rgb[2] >= 0;
        /* luminance of the mapped colour through the inverse of m's Y row: white has Y 1 */
        double grey[3] = { w[k][1] * white[0], w[k][1] * white[1], w[k][1] * white[2] }, g[3];
        colour_xyz_to_srgb(m, grey, g);
        lum_err = fmax(lum_err, fabs(g[0] - w[k][1]));
    }
    tap_ok(nonneg, "gamut mapping leaves no negative channel for any single band");
    tap_ok(lum_err < 1e-9, "a grey of luminance Y maps to (Y, Y, Y) (worst %.1e)", lum_err);
    free(w);
    cie_free(&cmf);
    cie_free(&d65);
}

int main(void)
{
    const char *b = getenv("BIN"), *t = getenv("TABLES");
    char err[512];
    snprintf(bin, sizeof bin, "%s", b ? b : "build/bin");
    snprintf(bands_csv, sizeof bands_csv, "%s/bands.csv", t ? t : "build/tables");
    snprintf(dir, sizeof dir, "/tmp/iris-compositor-XXXXXX");
    if (!mkdtemp(dir) || !tap_ok(bandset_load(bands_csv, &bands, err, sizeof err) == 0, "read %s", bands_csv))
        return tap_done();
    test_flat();
    test_single_band();
    test_linear();
    test_bad();
    test_gamut();
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    if (system(cmd) != 0)
        fprintf(stderr, "# could not remove %s\n", dir);
    bands_free(&bands);
    return tap_done();
}
