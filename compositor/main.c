/* main.c — compositor: per-band POV-Ray images → sRGB PNG + linear EXR.
 *
 * usage: compositor --bands bands.csv [options] IMAGE[:CHANNEL]...
 * One IMAGE argument per band, in band order; CHANNEL (default 0) picks the channel that
 * holds the band, so a packed render carrying three bands is named three times. */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "../common/cie.h"
#include "../common/home.h"
#include "../common/interrupt.h"
#include "../common/sunlight.h"
#include "bandset.h"
#include "bowview.h"
#include "cli.h"
#include "compose.h"
#include "composite.h"
#include "csv.h"
#include "../common/image_io.h"
#include "phase.h"
#include "readlog.h"
#include "rain.h"
#include "tint.h"
#include "working.h"
#include "../common/fresnel.h"
#include "../common/water.h"

#define EXIT_BAD 2
#define EXIT_IO 1

/* Bad input: one line on stderr, exit status 2. */
static int bad(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static int bad(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fputs("compositor: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
    return EXIT_BAD;
}

/* A write that failed (disk full, unwritable folder): exit 1, with errno's reason. */
static int io_fail(const char *fmt, const char *path)
{
    const char *why = strerror(errno);
    fprintf(stderr, "compositor: ");
    fprintf(stderr, fmt, path, why);
    fputc('\n', stderr);
    return EXIT_IO;
}


typedef struct {
    double (*xyz_w)[3]; /* per band, illuminant as chosen */
    double m[3][3];     /* XYZ → linear sRGB */
    double white[3];    /* the band set's D65 white, XYZ */
    char illum_name[256];
    double sun_scale;   /* the sun's light per unit of --sun: 1, or with --illuminant sun
                         * the direct sun's luminance relative to the sun above the air */
} Colour;

/* 0 when the illuminant is a light over the bands' range: nowhere negative, somewhere
 * positive; -1 negative somewhere, 1 zero everywhere (its white would be 0/0). */
static int illuminant_check(const CieTable *t, const BandSet *bands)
{
    double lo = bands->lo_nm[0], hi = bands->hi_nm[bands->count - 1], top = 0;
    for (int i = 0; i < t->n; i++) {
        double lam = t->lambda0_nm + i, v = t->v[(size_t)i * t->ncomp];
        if (lam < lo - 1 || lam > hi + 1)
            continue;
        if (!(v >= 0))
            return -1;
        top = fmax(top, v);
    }
    return top > 0 ? 0 : 1;
}

/* --illuminant sun: the direct sun's spectrum at --sun-elevation through --atmosphere's
 * air (common/sunlight.c, the model tablegen's Iris_Sunlight_Rgb comes from), and its
 * luminance relative to the sun above the air, which scales --sun. */
static int direct_sun(const CompositorOptions *o, const CieTable *cmf, const BandSet *bands, CieTable *illum,
                      Colour *col, char *err, size_t errlen)
{
    SunAtmosphere a;
    SunData *d = malloc(sizeof *d);
    if (!d)
        return snprintf(err, errlen, "out of memory"), -1;
    int rc = sunlight_read(o->atmosphere, &a, err, errlen);
    if (!rc)
        rc = sunlight_load(d, home_data(), err, errlen);
    if (!rc && sunlight_table(d, &a, o->sun_elevation_deg, cmf, bands, illum, &col->sun_scale) != 0) {
        snprintf(err, errlen, "the bands reach outside the CIE or sunlight tables");
        rc = -1;
    }
    free(d);
    if (!rc)
        snprintf(col->illum_name, sizeof col->illum_name,
                 "the direct sun %.2f deg high (turbidity %g, angstrom %g, ozone %g cm, water %g cm, %g km up; "
                 "luminance %.4g of the sun above the air)",
                 o->sun_elevation_deg, a.turbidity, a.angstrom, a.ozone_cm, a.water_cm, a.altitude_km, col->sun_scale);
    return rc;
}

static int load_colour(const CompositorOptions *o, const BandSet *bands, Colour *col)
{
    CieTable cmf, d65, illum = { 0 };
    char err[1024];
    if (cie_load(&cmf, o->cmf_path, 3, err, sizeof err) != 0)
        return bad("%s", err);
    if (cie_load(&d65, o->d65_path, 1, err, sizeof err) != 0) {
        cie_free(&cmf);
        return bad("%s", err);
    }
    int rc = 0;
    col->sun_scale = 1.0;
    if (strcmp(o->illuminant, "sun") == 0) {
        rc = direct_sun(o, &cmf, bands, &illum, col, err, sizeof err);
    } else if (strcmp(o->illuminant, "d65") == 0 || strcmp(o->illuminant, "D65") == 0) {
        rc = cie_load(&illum, o->d65_path, 1, err, sizeof err);
        /* Iris's own table by its name in the data folder: no image holds a folder's path */
        const char *data = home_data(), *own = o->d65_path;
        size_t dn = strlen(data);
        if (!strncmp(own, data, dn) && own[dn] == '/')
            snprintf(col->illum_name, sizeof col->illum_name, "CIE D65 (Iris's data/%s)", own + dn + 1);
        else
            snprintf(col->illum_name, sizeof col->illum_name, "CIE D65 (%s)", own);
    } else if (strcmp(o->illuminant, "e") == 0 || strcmp(o->illuminant, "E") == 0) {
        rc = cie_illuminant_e(&illum, &cmf);
        snprintf(err, sizeof err, "out of memory");
        snprintf(col->illum_name, sizeof col->illum_name, "CIE E (equal energy)");
    } else {
        rc = cie_load(&illum, o->illuminant, 1, err, sizeof err);
        snprintf(col->illum_name, sizeof col->illum_name, "%s", o->illuminant);
    }
    if (rc == 0 && (rc = illuminant_check(&illum, bands)) != 0)
        snprintf(err, sizeof err, "'%s' is %s over the bands' %g-%g nm: a light's spectrum is positive somewhere "
                 "and nowhere negative (give a spectrum, or d65 or e)", o->illuminant,
                 rc < 0 ? "negative" : "zero everywhere", bands->lo_nm[0], bands->hi_nm[bands->count - 1]);
    if (rc != 0) {
        cie_free(&cmf);
        cie_free(&d65);
        cie_free(&illum);
        return bad("illuminant: %s", err);
    }
    double (*white)[3] = malloc(sizeof *white * (size_t)bands->count);
    col->xyz_w = malloc(sizeof *col->xyz_w * (size_t)bands->count);
    if (!white || !col->xyz_w)
        rc = bad("out of memory");
    else if (cie_band_weights(&cmf, &d65, bands, white) != 0 ||
             cie_band_weights(&cmf, &illum, bands, col->xyz_w) != 0)
        rc = bad("the bands in '%s' reach outside the CIE or illuminant tables", o->bands_path);
    if (!rc) {
        double w[3] = { 0, 0, 0 };
        for (int k = 0; k < bands->count; k++)
            for (int c = 0; c < 3; c++)
                w[c] += white[k][c];
        cie_srgb_matrix(w, col->m);
        memcpy(col->white, w, sizeof w);
    }
    free(white);
    cie_free(&cmf);
    cie_free(&d65);
    cie_free(&illum);
    return rc;
}

/* Reads an image whose pixels must all be finite (or are repaired, with --repair); with
 * marks, *marks gets one byte a pixel, 1 where a value was repaired (the caller frees it). */
static int read_checked_marked(const CompositorOptions *o, const char *what, const char *path, Image *img,
                               unsigned char **marks)
{
    char err[1024];
    if (image_read(path, img, err, sizeof err) != 0)
        return bad("%s %s", what, err);
    size_t n = (size_t)img->width * img->height * img->channels, nonfinite = 0;
    if (marks && !(*marks = calloc((size_t)img->width * img->height + 1, 1))) {
        image_free(img);
        return bad("out of memory");
    }
    for (size_t p = 0; p < n; p++)
        if (!isfinite(img->pixels[p])) {
            nonfinite++;
            img->pixels[p] = 0.0f;
            if (marks)
                (*marks)[p / (size_t)img->channels] = 1;
        }
    if (nonfinite && !o->repair) {
        image_free(img);
        if (marks) {
            free(*marks);
            *marks = NULL;
        }
        return bad("'%s' has NaN or infinite pixels (use --repair to replace them by 0)", path);
    }
    if (nonfinite)
        fprintf(stderr, "compositor: warning: %zu values of '%s' are NaN or infinite (POV-Ray's own numerical "
                        "fault, as its media can give): taken as 0, so those pixels may show too dark\n",
                nonfinite, path);
    if (img->channels < 1) {
        image_free(img);
        return bad("'%s' has no channels", path);
    }
    return 0;
}

/* A rain pass or its base, taken back to the scene's working space (working.h). */
static int read_checked(const CompositorOptions *o, const char *what, const char *path, Image *img)
{
    return read_checked_marked(o, what, path, img, NULL);
}

static int read_pass_marked(const CompositorOptions *o, const char *what, const char *path, Image *img,
                            unsigned char **marks)
{
    int rc = read_checked_marked(o, what, path, img, marks);
    if (!rc)
        working_image(img, o->working_gamma);
    return rc;
}

static int read_pass(const CompositorOptions *o, const char *what, const char *path, Image *img)
{
    return read_pass_marked(o, what, path, img, NULL);
}

static int check_size(const Image *img, const char *path, int w, int h, const char *what)
{
    if (img->width == w && img->height == h)
        return 0;
    return bad("'%s' is %dx%d but %s is %dx%d", path, img->width, img->height, what, w, h);
}

/* A file beside bands.csv (droplet.csv), unless the option named one. */
static const char *beside_bands(const CompositorOptions *o, const char *given, const char *name, char *buf,
                                size_t len)
{
    if (given)
        return given;
    const char *slash = strrchr(o->bands_path, '/');
    int dir = slash ? (int)(slash - o->bands_path + 1) : 0;
    snprintf(buf, len, "%.*s%s", dir, o->bands_path, name);
    return buf;
}

typedef struct {
    double *xyz;    /* [w · h · 3] */
    float *rain;    /* [w · h · nbands] with --rain-out */
    double *stokes; /* [w · h · 6] S1, S2 (CIE XYZ) with --polarizer or --stokes */
    float *rain_stokes; /* [w · h · nbands · 2] per band S1, S2 with --rain-out and --polarizer */
    int w, h;
} Result;

/* The grey pass, decoded against the base; the caller frees both images after it. */
static int decode_grey(const char *path, const Compose *cp, const Image *grey, const Image *base, RainGrey *g)
{
    if (grey->channels < 3)
        return bad("grey pass '%s' has %d channels, not 3", path, grey->channels);
    if (rain_decode_grey(grey, base, cp, g) != 0)
        return bad("out of memory");
    return 0;
}

/* Where the bows fall (bowview.h): on stderr for the author, and to --bows. The bows'
 * angles are the phase function's peaks in the middle band. */
static int report_bows(const CompositorOptions *o, const PhaseSet *ps, const RainGrey *g, const BowAzimuth *az,
                       const RainCanvas *c)
{
    BowView v;
    int k = ps->nbands / 2;
    double primary = bowview_peak_deg(ps, k, 30, 46.5), secondary = bowview_peak_deg(ps, k, 46.5, 60);
    if (bowview_measure(g, az, c->ss, primary, secondary, &v) != 0) {
        /* The grey pass sees no rain's light anywhere, mirrors and glass included, or a
         * few specks of it. */
        char few[96] = "";
        if (v.seen)
            snprintf(few, sizeof few, " but on %d of its %zu sub-pixels", v.seen, (size_t)g->w * (size_t)g->h);
        fprintf(stderr, "compositor: warning: no light of the rain reaches the image%s: the rain is out of view, "
                        "behind the scene's objects, or in their shadow wherever the camera sees it (a room's "
                        "walls, a dome, a roof), or the camera is inside an object that is not hollow (a box "
                        "round the room, an inverse plane, a sky made of a sphere), where POV-Ray renders no "
                        "media at all; put the rain where the camera sees it, light it with "
                        "Iris_Scene_Sun(Location, Colour, Eye) from inside what encloses it, and make what "
                        "encloses the camera hollow\n", few);
        return 0;
    }
    bowview_print(&v, c->w, c->h, stderr);
    bowview_warn(&v, stderr);
    if (o->bows && bowview_write(&v, c->w, c->h, o->bows) != 0)
        return io_fail("cannot write '%s': %s", o->bows);
    return 0;
}

/* Every band's light from the decoded grey pass, onto the canvas; with az (the sun's grey
 * pass), where the bows fall. */
/* Says so when much of the rain's light has no known direction along the bow. */
#define UNORIENTED_WARN 0.01
static void report_unoriented(const RainStats *st)
{
    if (st->light > 0 && st->unoriented_light > UNORIENTED_WARN * st->light)
        fprintf(stderr, "compositor: warning: %.1f %% of the rain's light (%zu sub-pixels) has no known direction "
                "along the bow (too few lit neighbours, or angles mixed in one pixel): it is taken as unpolarized "
                "there\n", 100.0 * st->unoriented_light / st->light, st->unoriented_pixels);
}

/* The phase functions the grey passes are weighted by, read once for the sun's light and
 * the water's: droplet.csv, and droplet_phi.csv with --grey-phi; the light polarized
 * along the bow too (phase_s) for the polarizer and the Stokes images. */
typedef struct {
    PhaseSet p, p_s;
    PhiSet phi, phi_s;
    RainPhase use;
} Phases;

static void phases_free(Phases *ph)
{
    phase_free(&ph->p);
    phase_free(&ph->p_s);
    phiset_free(&ph->phi);
    phiset_free(&ph->phi_s);
}

static int phases_phi(const CompositorOptions *o, const BandSet *bands, int pol, Phases *ph)
{
    char buf[4200], err[1024];
    const char *path = beside_bands(o, o->droplet_phi, "droplet_phi.csv", buf, sizeof buf);
    char *text = csv_read_text(path, "the table of p(theta, phi)", err, sizeof err);
    if (!text)
        return bad("%s (--grey-phi needs the tables' droplet_phi.csv: tables of drops that are not spheres)", err);
    int rc = phiset_parse(text, bands, &ph->p, "phase", &ph->phi, err, sizeof err);
    if (!rc && pol)
        rc = phiset_parse(text, bands, &ph->p, "phase_s", &ph->phi_s, err, sizeof err);
    free(text);
    if (rc)
        return bad("%s", err);
    ph->use.phi = &ph->phi;
    ph->use.phi_s = pol ? &ph->phi_s : NULL;
    return 0;
}

static int phases_load(const CompositorOptions *o, const BandSet *bands, int pol, Phases *ph)
{
    char buf[4200], err[1024];
    memset(ph, 0, sizeof *ph);
    char *text = csv_read_text(beside_bands(o, o->droplet, "droplet.csv", buf, sizeof buf), "droplet table", err,
                               sizeof err);
    if (!text)
        return bad("%s", err);
    int rc = phase_parse(text, bands, &ph->p, err, sizeof err);
    if (rc)
        rc = bad("%s", err);
    else if (pol && phase_parse_column(text, bands, "phase_s", &ph->p_s, err, sizeof err) != 0)
        rc = bad("%s (the polarizer and --stokes need droplet.csv's phase_s: make the tables again)", err);
    free(text);
    ph->use.p = &ph->p;
    ph->use.p_s = pol ? &ph->p_s : NULL;
    if (!rc && o->grey_phi)
        rc = phases_phi(o, bands, pol, ph);
    return rc;
}

/* Says so when the φ pass leaves much of the rain's light without its φ. */
static void report_phi_unknown(const RainStats *st)
{
    if (st->phi_light > 0 && st->phi_unknown_light > UNORIENTED_WARN * st->phi_light)
        fprintf(stderr, "compositor: warning: %.1f %% of the rain's light (%zu sub-pixels) has no known azimuth "
                "round the antisolar point (no light in the phi pass there, or azimuths mixed in one pixel): "
                "the mean of p over phi is taken there\n",
                100.0 * st->phi_unknown_light / st->phi_light, st->phi_unknown_pixels);
}

static int add_grey(const CompositorOptions *o, const Compose *cp, RainCanvas *c, const RainGrey *g,
                    const BowAzimuth *az, const Phases *ph)
{
    RainStats st;
    int rc = 0;
    if (rain_add_grey(c, g, cp, &ph->use, o->footprint, &st) != 0)
        rc = bad("out of memory");
    else if (st.mixed_pixels > st.rain_pixels / 1000) {
        /* Along most rays: not a mirror here and there but the rain's eye elsewhere. */
        int eye = st.mixed_pixels > st.rain_pixels / 2;
        fprintf(stderr, "compositor: warning: %zu of %zu rain pixels see the rain at %s up to %.1f deg%s\n",
                st.mixed_pixels, st.rain_pixels,
                eye ? "angles that vary along the ray (spread" : "several angles (spread", st.max_spread_deg,
                eye ? "): the rain is lit for an eye that is not the camera's; give the rain macro the "
                      "camera's location as Camera_Pos (or Iris_Eye)"
                    : ": mirrors, glass?); the phase function is averaged over that spread, MODE=bands "
                      "renders them as POV-Ray sees them");
    }
    if (!rc && c->stokes)
        report_unoriented(&st);
    if (!rc && ph->use.phi)
        report_phi_unknown(&st);
    if (!rc && az)
        rc = report_bows(o, &ph->p, g, az, c);
    return rc;
}

/* The band images, minus the base, onto the canvas. first is the first band's image,
 * already read (rain_first) at first_path; this takes it over. */
static int add_bands(const CompositorOptions *o, const Compose *cp, RainCanvas *c, const Image *base,
                     Image *first, const char *first_path, const RainGrey *orient, const RainGrey *orient_water,
                     const Tint *tint)
{
    char path[4096], loaded[4096];
    int rc = 0, ws = c->w * c->ss, hs = c->h * c->ss;
    /* sets of nbands images: the sun's light, the water's (Iris_Water); with --sp-bands of
     * the light polarized along the bow, then the same across it */
    int nsets = o->ninputs / c->nbands / (o->sp_bands ? 2 : 1);
    RainStats st = { 0 };
    Image img = *first;
    memset(first, 0, sizeof *first);
    snprintf(loaded, sizeof loaded, "%s", first_path);
    int undone = 0; /* the tint undone in img (its first band read) */
    for (int k = 0; k < o->ninputs && !rc; k++) {
        int set = k / c->nbands, p_set = set >= nsets, water = set % nsets == 1;
        int ch;
        if (cli_band_arg(o->inputs[k], path, sizeof path, &ch) != 0) {
            rc = bad("band image argument '%.200s' is too long or names a channel above %d", o->inputs[k],
                     CLI_MAX_CHANNEL);
            break;
        }
        if (strcmp(path, loaded) != 0) {
            image_free(&img);
            loaded[0] = '\0';
            char what[64];
            snprintf(what, sizeof what, "band %d:", k + 1);
            if ((rc = read_pass(o, what, path, &img)) != 0)
                break;
            snprintf(loaded, sizeof loaded, "%s", path);
            undone = 0;
        }
        if (img.width != ws || img.height != hs) {
            rc = bad("band image '%s' is %dx%d but the first band is %dx%d", path, img.width, img.height, ws, hs);
            break;
        }
        if (ch >= img.channels || (base && ch >= base->channels)) {
            rc = bad("'%s' has %d channels, no channel %d", ch >= img.channels ? path : o->base, ch >= img.channels
                     ? img.channels : base->channels, ch);
            break;
        }
        if (tint && base && !undone) {
            tint_undo(&img, base, tint);
            undone = 1;
        }
        /* A second set (the water's light, Iris_Water) adds to the same bands. */
        int band = k % c->nbands;
        const RainGrey *g = water ? orient_water : orient;
        rain_add_band(c, band, &img, ch, base, cp ? cp->rain_gain[band] : 1.0, g && g->at ? g : NULL,
                      !o->sp_bands ? 0.0 : p_set ? -1.0 : 1.0, &st);
    }
    image_free(&img);
    if (!rc && c->stokes)
        report_unoriented(&st);
    return rc;
}

/* The first rain image (the grey pass, or the first band's image), read once: it gives
 * the rain passes' size, and add_rain goes on from it. */
static int rain_first(const CompositorOptions *o, Image *img, char *path, size_t len)
{
    int ch;
    if (o->grey)
        snprintf(path, len, "%s", o->grey);
    else if (cli_band_arg(o->inputs[0], path, len, &ch) != 0)
        return bad("band image argument '%.200s' is too long or names a channel above %d", o->inputs[0],
                   CLI_MAX_CHANNEL);
    return read_pass(o, o->grey ? "grey pass" : "band 1:", path, img);
}

/* How iris.inc encoded the passes in the scene's working space (--pass-encoding). */
static void compose_encoding(Compose *cp, const CompositorOptions *o)
{
    cp->grey_gain *= o->gain_factor;
    for (int k = 0; k < cp->count; k++)
        cp->rain_gain[k] *= o->gain_factor;
    if (o->alpha_ref_deg >= 0) {
        cp->alpha_ref_deg = o->alpha_ref_deg;
        cp->alpha_sign = o->alpha_sign;
    }
}

/* What composite() reads and decodes, held between its steps. */
typedef struct {
    Image scene, base, first;      /* the scene pass, the base, the first rain image */
    char first_path[4096];
    const char *base_path;         /* the base: --base, or the scene pass without it */
    const Image *basep;
    RainGrey grey, water;          /* the grey passes, decoded */
    Compose cp;
    int have_cp, rain, ss, ws, hs; /* rain passes given; their size */
    double *sun;                   /* per band: the sun's spectrum */
    const Tint *tint;              /* the scene's tint of the rain's light, or NULL: none */
} Passes;

/* compose.csv (its gains as the passes were encoded) and the sun's spectrum per band
 * (times scale: the direct sun's luminance with --illuminant sun). */
static int passes_compose(const CompositorOptions *o, const BandSet *bands, double scale, Passes *P)
{
    char err[1024];
    if (!(P->sun = malloc(sizeof(double) * (size_t)bands->count)))
        return bad("out of memory");
    if (o->compose) {
        if (compose_load(o->compose, bands, &P->cp, err, sizeof err) != 0)
            return bad("%s", err);
        P->have_cp = 1;
        compose_encoding(&P->cp, o);
    }
    for (int k = 0; k < bands->count; k++)
        P->sun[k] = scale * (P->have_cp ? compose_sun(&P->cp, k, o->sun) : o->sun[0]);
    return 0;
}

/* The scene pass, the first rain image and the base, their sizes checked; r's size. */
static int passes_read(const CompositorOptions *o, Passes *P, Result *r)
{
    int rc = 0;
    if (o->scene)
        rc = read_checked(o, "scene pass", o->scene, &P->scene);
    if (!rc && P->rain)
        rc = rain_first(o, &P->first, P->first_path, sizeof P->first_path);
    P->ws = P->first.width;
    P->hs = P->first.height;
    if (!rc) {
        r->w = o->scene ? P->scene.width : P->ws / P->ss;
        r->h = o->scene ? P->scene.height : P->hs / P->ss;
        if (P->rain && (P->ws != r->w * P->ss || P->hs != r->h * P->ss))
            rc = bad("the rain passes are %dx%d, not %d times the output's %dx%d", P->ws, P->hs, P->ss, r->w, r->h);
    }
    /* Without --base the scene pass is the base: it is read once. */
    P->base_path = o->base ? o->base : (P->rain ? o->scene : NULL);
    P->basep = P->base_path == o->scene ? &P->scene : &P->base;
    if (!rc && P->base_path && P->base_path != o->scene && !(rc = read_pass(o, "base pass", P->base_path, &P->base)))
        rc = check_size(&P->base, P->base_path, P->ws, P->hs, "the rain passes");
    else if (!rc && P->base_path && P->base_path == o->scene)
        rc = check_size(&P->scene, P->base_path, P->ws, P->hs, "the rain passes");
    return rc;
}

/* The grey passes decoded against the base, then freed with it, before the canvas is made:
 * the compositor holds at most the three passes and the decoded samples at once. */
static int passes_decode(const CompositorOptions *o, Passes *P)
{
    int rc = 0;
    const Image *base = P->base_path ? P->basep : NULL;
    const Tint *t = base ? P->tint : NULL; /* undone in every pass that carries the rain */
    if (o->grey) {
        if (t)
            tint_undo(&P->first, base, t);
        rc = decode_grey(o->grey, &P->cp, &P->first, base, &P->grey);
        image_free(&P->first);
    }
    if (!rc && o->grey_water) {
        Image img = { 0 };
        if (!(rc = read_pass(o, "grey pass of the water's light", o->grey_water, &img)) &&
            !(rc = check_size(&img, o->grey_water, P->ws, P->hs, "the rain passes"))) {
            if (t)
                tint_undo(&img, base, t);
            rc = decode_grey(o->grey_water, &P->cp, &img, base, &P->water);
        }
        image_free(&img);
    }
    /* The grey passes' variants, into the same samples: the fine ones (a working space
     * other than linear: each sample's angle about the tables' reference, in place of the
     * grey pass's), then the φ ones. */
    typedef int (*variant_decode)(const Image *, const Image *, const Compose *, RainGrey *);
    static const struct {
        const char *what;
        variant_decode decode;
    } variant[2] = { { "fine grey pass", rain_decode_fine }, { "phi pass", rain_decode_phi } };
    const char *vpath[2][2] = { { o->grey_fine, o->grey_fine_water }, { o->grey_phi, o->grey_phi_water } };
    RainGrey *of[2] = { &P->grey, &P->water };
    for (int v = 0; v < 2 && !rc; v++)
        for (int i = 0; i < 2 && !rc; i++) {
            Image img = { 0 };
            if (vpath[v][i] && !(rc = read_pass(o, variant[v].what, vpath[v][i], &img)) &&
                !(rc = check_size(&img, vpath[v][i], P->ws, P->hs, "the rain passes"))) {
                if (t)
                    tint_undo(&img, base, t);
                if (img.channels < 3)
                    rc = bad("%s '%s' has %d channels, not 3", variant[v].what, vpath[v][i], img.channels);
                else if (variant[v].decode(&img, base, &P->cp, of[i]) != 0)
                    rc = bad("out of memory");
            }
            image_free(&img);
        }
    /* The band images' orientation: the grey passes, decoded the same way, the bow's
     * direction worked out once for every band image. */
    const char *orient[2] = { o->orientation, o->orientation_water };
    RainGrey *into[2] = { &P->grey, &P->water };
    for (int i = 0; i < 2 && !rc; i++) {
        Image img = { 0 };
        if (orient[i] && !(rc = read_pass(o, "orientation pass", orient[i], &img)) &&
            !(rc = check_size(&img, orient[i], P->ws, P->hs, "the rain passes"))) {
            if (t)
                tint_undo(&img, base, t);
            if (!(rc = decode_grey(orient[i], &P->cp, &img, base, into[i])) && rain_orient_all(into[i]) != 0)
                rc = bad("out of memory");
        }
        image_free(&img);
    }
    if (o->grey)
        image_free(&P->base); /* decoded: the band images below still need it */
    return rc;
}

/* The rain's light onto r: the grey passes (the sun's, and the water's light), or the
 * band images minus the base; az: the light probe's azimuth, or NULL. */
static int passes_add_rain(const CompositorOptions *o, const BandSet *bands, const Colour *col,
                           const BowAzimuth *az, Passes *P, Result *r)
{
    RainCanvas c = { r->w, r->h, P->ss, bands->count, (const double (*)[3])col->xyz_w, P->sun, r->xyz, r->rain,
                     r->stokes, r->rain_stokes };
    if (!o->grey)
        return add_bands(o, P->have_cp ? &P->cp : NULL, &c, P->base_path ? P->basep : NULL, &P->first,
                         P->first_path, &P->grey, &P->water, P->tint);
    Phases ph;
    int rc = phases_load(o, bands, c.stokes != NULL, &ph);
    if (!rc)
        rc = add_grey(o, &P->cp, &c, &P->grey, az, &ph);
    if (!rc && o->grey_water) {
        /* The same sun, times the water's unpolarized reflectance at its incidence. */
        for (int k = 0; k < bands->count; k++) {
            FresnelReflectance f = fresnel_dielectric(o->water_cos, water_index(bands->lambda_nm[k]));
            P->sun[k] *= 0.5 * (f.rs + f.rp);
        }
        rc = add_grey(o, &P->cp, &c, &P->water, NULL, &ph);
    }
    phases_free(&ph);
    return rc;
}

/* The scene pass (linear sRGB) onto r, as CIE XYZ. */
static int passes_add_scene(const CompositorOptions *o, const Colour *col, const Passes *P, Result *r)
{
    double inv[3][3];
    const Image *sc = &P->scene;
    if (sc->channels < 3)
        return bad("scene pass '%s' has %d channels, not 3", o->scene, sc->channels);
    colour_invert(col->m, inv);
    for (size_t p = 0; p < (size_t)r->w * (size_t)r->h; p++) {
        const float *v = sc->pixels + p * (size_t)sc->channels;
        for (int i = 0; i < 3; i++)
            r->xyz[3 * p + i] += inv[i][0] * v[0] + inv[i][1] * v[1] + inv[i][2] * v[2];
    }
    return 0;
}

static void passes_free(Passes *P)
{
    image_free(&P->scene);
    image_free(&P->base);
    image_free(&P->first);
    rain_grey_free(&P->grey);
    rain_grey_free(&P->water);
    if (P->have_cp)
        compose_free(&P->cp);
    free(P->sun);
}

/* The scene pass and the rain's light, as CIE XYZ: read, decoded, weighted per band and
 * added; az: the light probe's azimuth, or NULL. Returns 0 or an exit status. */
static int composite(const CompositorOptions *o, const BandSet *bands, const Colour *col, const BowAzimuth *az,
                     const Tint *tint, Result *r)
{
    Passes P = { .rain = o->grey || o->ninputs, .ss = o->supersample, .tint = tint && tint->present ? tint : NULL };
    memset(r, 0, sizeof *r);
    int rc = passes_compose(o, bands, col->sun_scale, &P);
    if (!rc)
        rc = passes_read(o, &P, r);
    if (!rc)
        rc = passes_decode(o, &P);
    size_t npix = (size_t)r->w * (size_t)r->h;
    if (!rc) {
        r->xyz = calloc(npix * 3, sizeof *r->xyz);
        r->rain = o->rain_out ? calloc(npix * (size_t)bands->count, sizeof *r->rain) : NULL;
        int pol = o->has_polarizer || o->stokes;
        r->stokes = pol ? calloc(npix * 6, sizeof *r->stokes) : NULL;
        int rain_pol = o->rain_out && o->has_polarizer;
        r->rain_stokes = rain_pol ? calloc(npix * (size_t)bands->count * 2, sizeof *r->rain_stokes) : NULL;
        if (!r->xyz || (o->rain_out && !r->rain) || (pol && !r->stokes) || (rain_pol && !r->rain_stokes))
            rc = bad("out of memory");
    }
    if (!rc && P.rain)
        rc = passes_add_rain(o, bands, col, az, &P, r);
    if (!rc && P.rain && P.tint) {
        /* the rain's light seen through the scene's tint, as the scene pass shows its own */
        double inv[3][3];
        colour_invert(col->m, inv);
        tint_apply(r->xyz, r->w, r->h, (const double (*)[3])col->m, (const double (*)[3])inv, P.tint);
    }
    rain_grey_free(&P.grey);
    rain_grey_free(&P.water);
    if (!rc && o->scene && !o->rain_only)
        rc = passes_add_scene(o, col, &P, r);
    passes_free(&P);
    if (rc) {
        free(r->xyz);
        free(r->rain);
        free(r->stokes);
        free(r->rain_stokes);
        memset(r, 0, sizeof *r);
    }
    return rc;
}

/* Temporary outputs an interrupt must not leave behind: each in a folder of its own
 * (".NAME.tmpPID.XXXXXX", made by mkdtemp: mode 0700, a name no one can foresee), so no
 * one else can plant a file or a symlink where the compositor writes. */
static char tmp_paths[3][4200], tmp_dirs[3][4200];

static void remove_tmp(void)
{
    for (int k = 0; k < 3; k++) {
        if (tmp_paths[k][0])
            unlink(tmp_paths[k]);
        if (tmp_dirs[k][0])
            rmdir(tmp_dirs[k]);
    }
}

/* Whether process pid still runs: not gone, and not a zombie (a compositor killed with
 * iris, not yet reaped by its new parent). */
static int process_alive(long pid)
{
    char f[64], buf[512];
    snprintf(f, sizeof f, "/proc/%ld/stat", pid);
    FILE *st = fopen(f, "r");
    if (!st) /* no /proc: kill(2) alone */
        return !(kill((pid_t)pid, 0) != 0 && errno == ESRCH);
    size_t n = fread(buf, 1, sizeof buf - 1, st);
    fclose(st);
    buf[n] = '\0';
    char *open = strchr(buf, '('), *close = strrchr(buf, ')');
    if (!open || !close || close < open || close[1] != ' ')
        return 1;
    return close[2] != 'Z' && close[2] != 'X';
}

/* A stale staging folder at full (a folder of this user's, nothing followed): its files,
 * then itself. Anything else by that name (a file of an older compositor's) unlinked. */
static void remove_stage(const char *full)
{
    struct stat st;
    if (lstat(full, &st) != 0)
        return;
    if (!S_ISDIR(st.st_mode)) {
        unlink(full);
        return;
    }
    if (st.st_uid != geteuid())
        return;
    int fd = open(full, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    DIR *d = fd >= 0 ? fdopendir(fd) : NULL;
    if (!d) {
        if (fd >= 0)
            close(fd);
        return;
    }
    for (struct dirent *e; (e = readdir(d)) != NULL;)
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
            unlinkat(dirfd(d), e->d_name, 0);
    closedir(d);
    rmdir(full);
}

/* Temporary folders of path (".NAME.tmpPID.*") that a compositor killed outright (kill -9,
 * a crash) left behind: removed when their process is gone. */
static void remove_stale_tmp(const char *path)
{
    const char *slash = strrchr(path, '/'), *name = slash ? slash + 1 : path;
    char dir[4096], prefix[512];
    snprintf(dir, sizeof dir, "%.*s", slash ? (int)(slash - path) : 1, slash ? path : ".");
    if (slash == path)
        snprintf(dir, sizeof dir, "/");
    if (snprintf(prefix, sizeof prefix, ".%s.tmp", name) >= (int)sizeof prefix)
        return;
    DIR *d = opendir(dir);
    if (!d)
        return;
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        if (strncmp(e->d_name, prefix, strlen(prefix)) != 0)
            continue;
        char *end;
        long pid = strtol(e->d_name + strlen(prefix), &end, 10);
        if (end == e->d_name + strlen(prefix) || pid <= 0 || pid == (long)getpid())
            continue;
        if (!process_alive(pid)) {
            char full[4700];
            snprintf(full, sizeof full, "%s/%s", dir, e->d_name);
            remove_stage(full);
        }
    }
    closedir(d);
}

/* Writes into a staging folder of its own beside the target (the file in it with the
 * target's extension, so the writer picks the format); renamed over the target only when
 * complete (output_place). */
static int write_atomic(const char *path, const Image *img, const ImageAttribute *a, int na, char *tmp, char *tdir,
                        size_t tmplen)
{
    char err[1024];
    const char *slash = strrchr(path, '/'), *dot = strrchr(path, '.');
    int dir = slash ? (int)(slash - path + 1) : 0;
    remove_stale_tmp(path);
    if (snprintf(tdir, tmplen, "%.*s.%s.tmp%ld.XXXXXX", dir, path, slash ? slash + 1 : path, (long)getpid()) >=
            (int)tmplen ||
        !mkdtemp(tdir)) {
        fprintf(stderr, "compositor: '%s' is not written, the old one is kept: cannot make a folder beside it: %s\n",
                path, strerror(errno));
        tdir[0] = '\0';
        return EXIT_IO;
    }
    snprintf(tmp, tmplen, "%s/out%s", tdir, dot && (!slash || dot > slash) ? dot : "");
    int wrc = image_write(tmp, img, a, na, err, sizeof err);
    readlog_forget(tmp); /* read back by the writer, if at all: its own output */
    if (wrc != 0) {
        unlink(tmp);
        rmdir(tdir);
        tmp[0] = tdir[0] = '\0';
        fprintf(stderr, "compositor: '%s' is not written, the old one is kept: %s\n", path, err);
        return EXIT_IO;
    }
    return 0;
}

/* The staged tmp renamed over path, which must be absent or a regular file of this user's
 * (rename replaces a symlink itself, never what it points to; this refuses to, and to
 * replace a folder, a device or another user's file); tmp NULL: the check alone. 0, or -1
 * with errno set. */
static int output_place(const char *tmp, const char *path)
{
    struct stat st;
    if (lstat(path, &st) == 0 && (!S_ISREG(st.st_mode) || st.st_uid != geteuid())) {
        errno = S_ISLNK(st.st_mode) ? ELOOP : EEXIST;
        return -1;
    }
    return tmp ? rename(tmp, path) : 0;
}

static void attr_list(char *buf, size_t len, const BandSet *b, const double *v, int stride, int n)
{
    size_t used = 0;
    buf[0] = '\0';
    for (int k = 0; k < b->count && used + 32 < len; k++)
        for (int c = 0; c < n; c++)
            used += (size_t)snprintf(buf + used, len - used, "%s%.9g", used ? "," : "", v[k * stride + c]);
}

/* What the polarizer passes, as weights of the Stokes parameters: S0 (the scene's light and
 * the rain's unpolarized part) at (1 + E) / 2, the polarized part S1 cos 2ψ + S2 sin 2ψ at
 * (1 − E) / 2 (E the extinction: an ideal polarizer has 0); without one, S0 alone. */
typedef struct {
    double s0, s1, s2;
} Filter;

static Filter filter_of(const CompositorOptions *o)
{
    if (!o->has_polarizer)
        return (Filter){ 1.0, 0.0, 0.0 };
    double a = 2.0 * o->polarizer_deg * (3.14159265358979323846 / 180.0), e = o->extinction;
    return (Filter){ 0.5 * (1.0 + e), 0.5 * (1.0 - e) * cos(a), 0.5 * (1.0 - e) * sin(a) };
}

/* Pixel p's light through the filter (CIE XYZ). */
static void filtered_xyz(const Filter *f, const Result *r, size_t p, double out[3])
{
    const double *v = r->xyz + 3 * p, *q = r->stokes ? r->stokes + 6 * p : NULL;
    for (int i = 0; i < 3; i++)
        out[i] = f->s0 * v[i] + (q ? f->s1 * q[i] + f->s2 * q[3 + i] : 0.0);
}

/* The rain's light per band through the polarizer, in place (--rain-out). */
static void filter_bands(const CompositorOptions *o, const Result *r, int nb)
{
    Filter f = filter_of(o);
    for (size_t i = 0; i < (size_t)r->w * (size_t)r->h * (size_t)nb; i++) {
        const float *q = r->rain_stokes + 2 * i;
        r->rain[i] = (float)(f.s0 * r->rain[i] + f.s1 * q[0] + f.s2 * q[1]);
    }
}

/* The EXR's channels after R, G, B with --stokes: the degree of polarization of the
 * luminance, and S0, S1, S2 per channel (in the order OpenImageIO reads EXR channels back:
 * R, G, B, then by name). */
#define STOKES_CHANNELS 10

/* The degree of polarization and the linear Stokes images of pixel p into v[0], v[1 ..
 * STOKES_CHANNELS): the light before the
 * polarizer, linear sRGB (or XYZ) by the plain matrix, not gamut-mapped, so that any
 * polarizer can be applied to them afterwards as the compositor does. */
static void stokes_pixel(const CompositorOptions *o, const Colour *col, const Result *r, size_t p, double gain,
                         float *v)
{
    const double *xyz[3] = { r->xyz + 3 * p, r->stokes + 6 * p, r->stokes + 6 * p + 3 };
    for (int s = 0; s < 3; s++)
        for (int c = 0; c < 3; c++) {
            double x = o->xyz_out ? xyz[s][c]
                                  : col->m[c][0] * xyz[s][0] + col->m[c][1] * xyz[s][1] + col->m[c][2] * xyz[s][2];
            v[1 + 3 * s + c] = (float)(gain * x);
        }
    double y0 = xyz[0][1], y1 = xyz[1][1], y2 = xyz[2][1];
    v[0] = y0 > 0 ? (float)fmin(1.0, sqrt(y1 * y1 + y2 * y2) / y0) : 0.0f;
}

#ifndef IRIS_VERSION
#define IRIS_VERSION "unknown"
#endif

/* How the image was made: the table set's key (.tables-key beside --bands: the hashes of
 * tablegen, raingen and the data, then the options) into key and opts ("unknown" without). */
static void tables_key(const CompositorOptions *o, char *key, size_t keylen, char *opts, size_t optslen)
{
    snprintf(key, keylen, "unknown");
    snprintf(opts, optslen, "unknown");
    char path[4200], line[2048];
    const char *slash = o->bands_path ? strrchr(o->bands_path, '/') : NULL;
    if (!o->bands_path ||
        snprintf(path, sizeof path, "%.*s.tables-key", slash ? (int)(slash - o->bands_path + 1) : 0, o->bands_path) >=
            (int)sizeof path)
        return;
    FILE *f = fopen(path, "r");
    size_t kn = 0;
    while (f && fgets(line, sizeof line, f)) {
        line[strcspn(line, "\r\n")] = '\0';
        for (char *c = line; *c; c++)
            if ((unsigned char)*c < 0x20)
                *c = ' ';
        if (!strncmp(line, "options ", 8))
            snprintf(opts, optslen, "%s", line + 8);
        else if (kn + strlen(line) + 2 < keylen)
            kn += (size_t)snprintf(key + kn, keylen - kn, "%s%s", kn ? ", " : "", line);
    }
    if (f)
        fclose(f);
}

/* The outputs' attributes: what the bands, colours, exposure and polarizer were, how the
 * image was made (iris's version, the table set's key and options, POV-Ray's version), and
 * with --stokes what the Stokes channels are. The texts live in static buffers. The PNG
 * gets attrs[2..7] (OUT_PNG_ATTRS), the rain's bands attrs[0..5]. */
#define OUT_ATTRS 15
#define OUT_PNG_ATTRS 6
static int out_attrs(const CompositorOptions *o, const BandSet *bands, const Colour *col, ImageAttribute *attrs)
{
    static char lam[65536], edges[65536], weights[200000], expo[64], pol[256], names[256], key[1024], opts[2048];
    tables_key(o, key, sizeof key, opts, sizeof opts);
    attr_list(lam, sizeof lam, bands, bands->lambda_nm, 1, 1);
    edges[0] = '\0';
    double *ed = malloc(sizeof(double) * 2 * (size_t)bands->count);
    for (int k = 0; ed && k < bands->count; k++) {
        ed[2 * k] = bands->lo_nm[k];
        ed[2 * k + 1] = bands->hi_nm[k];
    }
    if (ed)
        attr_list(edges, sizeof edges, bands, ed, 2, 2);
    free(ed);
    attr_list(weights, sizeof weights, bands, &col->xyz_w[0][0], 3, 3);
    snprintf(expo, sizeof expo, "%g", o->exposure_ev);
    if (o->has_polarizer)
        snprintf(pol, sizeof pol, "ideal linear polarizer, axis %.9g deg counter-clockwise from the image's "
                 "horizontal, extinction %.9g", o->polarizer_deg, o->extinction);
    else
        snprintf(pol, sizeof pol, "none");
    const char *l3[3] = { o->xyz_out ? "X" : "R", o->xyz_out ? "Y" : "G", o->xyz_out ? "Z" : "B" };
    snprintf(names, sizeof names, "%s,%s,%s,DoP,S0.%s,S0.%s,S0.%s,S1.%s,S1.%s,S1.%s,S2.%s,S2.%s,S2.%s", l3[0], l3[1],
             l3[2], l3[0], l3[1], l3[2], l3[0], l3[1], l3[2], l3[0], l3[1], l3[2]);
    const ImageAttribute all[OUT_ATTRS] = {
        { "iris:bands_nm", lam },
        { "iris:band_edges_nm", edges },
        { "iris:version", IRIS_VERSION },
        { "iris:tables", key },
        { "iris:tables_options", opts },
        { "iris:povray", o->povray_version ? o->povray_version : "unknown" },
        { "iris:cmf", "CIE 1931 2-degree standard observer, integrated over each band" },
        { "iris:illuminant", col->illum_name },
        { "iris:band_weights_xyz", weights },
        { "iris:colour_space", o->xyz_out ? "CIE XYZ" : "linear sRGB (BT.709 primaries, D65 white)" },
        { "iris:gamut_mapping", "desaturate towards equal-luminance grey" },
        { "iris:exposure_ev", expo },
        { "iris:polarizer", pol },
        { "iris:stokes", "S0, S1, S2: the linear Stokes parameters of the light before the polarizer, "
                         "S1 along the image's x axis (+) against y (-), S2 at +45 deg (counter-clockwise) "
                         "against -45 deg, per channel by the plain colour matrix (not gamut-mapped; "
                         "through an axis at psi: ((1+e) S0 + (1-e)(S1 cos 2psi + S2 sin 2psi)) / 2); "
                         "DoP: the degree of polarization of the luminance, sqrt(S1^2 + S2^2) / S0 of Y; "
                         "the scene's own light unpolarized" },
        { "iris:channel_names", names },
    };
    memcpy(attrs, all, sizeof all);
    return OUT_ATTRS - (o->stokes ? 0 : 2);
}

/* The EXR's pixels into out (3 channels, or 3 + STOKES_CHANNELS with --stokes): linear,
 * through the polarizer, gamut-mapped (or XYZ), times gain. */
static void exr_pixels(const CompositorOptions *o, const Colour *col, const Result *res, double gain, Image *out)
{
    size_t n = (size_t)out->channels;
    Filter f = filter_of(o);
    for (size_t p = 0; p < (size_t)res->w * (size_t)res->h; p++) {
        double rgb[3], v[3];
        filtered_xyz(&f, res, p, v);
        colour_xyz_to_srgb(col->m, v, rgb);
        for (int c = 0; c < 3; c++)
            out->pixels[n * p + c] = (float)(gain * (o->xyz_out ? v[c] : rgb[c]));
        if (o->stokes)
            stokes_pixel(o, col, res, p, gain, out->pixels + n * p + 3);
    }
}

/* The PNG's pixels into out (3 channels): as the EXR's, tone-mapped and sRGB-encoded. */
static void png_pixels(const CompositorOptions *o, const Colour *col, const Result *res, double gain, Image *out)
{
    Filter f = filter_of(o);
    for (size_t p = 0; p < (size_t)res->w * (size_t)res->h; p++) {
        double rgb[3], v[3];
        filtered_xyz(&f, res, p, v);
        colour_xyz_to_srgb(col->m, v, rgb);
        double toned[3] = { gain * rgb[0], gain * rgb[1], gain * rgb[2] };
        composite_tone(o->tonemap, toned);
        for (int c = 0; c < 3; c++)
            out->pixels[3 * p + c] = (float)colour_srgb_encode_clipped(toned[c]);
    }
}

static int write_outputs(const CompositorOptions *o, const BandSet *bands, const Colour *col,
                         const Result *res)
{
    int w = res->w, h = res->h, nexr = 3 + (o->stokes ? STOKES_CHANNELS : 0);
    size_t npix = (size_t)w * (size_t)h;
    /* One buffer: the linear EXR's pixels, then, once that is written, the PNG's. */
    Image out = { w, h, nexr, malloc(sizeof(float) * npix * (size_t)nexr) };
    if (!out.pixels)
        return bad("out of memory");
    double gain = pow(2.0, o->exposure_ev);
    ImageAttribute attrs[OUT_ATTRS];
    int na = out_attrs(o, bands, col, attrs);
    char *tmp_exr = tmp_paths[0], *tmp_png = tmp_paths[1], *tmp_rain = tmp_paths[2];
    int rc = 0;
    interrupt_guard(remove_tmp);
    if (o->exr) {
        exr_pixels(o, col, res, gain, &out);
        rc = write_atomic(o->exr, &out, attrs, na, tmp_exr, tmp_dirs[0], sizeof tmp_paths[0]);
    }
    out.channels = 3;
    if (!rc && o->png) {
        png_pixels(o, col, res, gain, &out);
        rc = write_atomic(o->png, &out, attrs + 2, OUT_PNG_ATTRS, tmp_png, tmp_dirs[1], sizeof tmp_paths[1]);
    }
    if (!rc && o->rain_out) {
        /* Per band radiance of the rain alone, linear, band k in channel k: through the
         * polarizer, if there is one. */
        Image rain = { w, h, bands->count, res->rain };
        if (res->rain_stokes)
            filter_bands(o, res, bands->count);
        rc = write_atomic(o->rain_out, &rain, attrs, OUT_PNG_ATTRS, tmp_rain, tmp_dirs[2], sizeof tmp_paths[2]);
    }
    const char *finals[3] = { o->exr, o->png, o->rain_out };
    for (int k = 0; !rc && k < 3; k++) /* each checked first: all replaced, or none */
        if (finals[k] && output_place(NULL, finals[k]) != 0) {
            fprintf(stderr, "compositor: '%s' is not replaced, nor the other outputs: %s\n", finals[k],
                    errno == ELOOP ? "it is a symlink (only a regular file of yours is replaced)"
                                   : "it is not a regular file of yours");
            rc = EXIT_IO;
        }
    for (int k = 0; !rc && k < 3; k++)
        if (finals[k] && output_place(tmp_paths[k], finals[k]) != 0) {
            fprintf(stderr, "compositor: '%s' is not replaced: %s\n", finals[k],
                    errno == ELOOP ? "it is a symlink (only a regular file of yours is replaced)"
                    : errno == EEXIST ? "it is not a regular file of yours"
                                      : strerror(errno));
            rc = EXIT_IO;
        } else if (finals[k])
            tmp_paths[k][0] = '\0';
    remove_tmp();
    for (int k = 0; k < 3; k++)
        tmp_paths[k][0] = tmp_dirs[k][0] = '\0';
    free(out.pixels);
    return rc;
}

/* Small CSVs for figures: what each band weighs, and the gamut the colours land in. */
static int write_tables_out(const CompositorOptions *o, const BandSet *bands, const Colour *col)
{
    FILE *f;
    if (o->weights) {
        if (!(f = fopen(o->weights, "w")))
            return io_fail("cannot write '%s': %s", o->weights);
        fputs("index,lambda_nm,lo_nm,hi_nm,X,Y,Z,r,g,b\n", f);
        for (int k = 0; k < bands->count; k++) {
            double rgb[3];
            colour_xyz_to_srgb(col->m, col->xyz_w[k], rgb);
            double top = fmax(rgb[0], fmax(rgb[1], rgb[2]));
            fprintf(f, "%d,%g,%g,%g,%.9g,%.9g,%.9g,%.6f,%.6f,%.6f\n", k, bands->lambda_nm[k], bands->lo_nm[k],
                    bands->hi_nm[k], col->xyz_w[k][0], col->xyz_w[k][1], col->xyz_w[k][2],
                    top > 0 ? colour_srgb_encode_clipped(rgb[0] / top) : 0, top > 0 ? colour_srgb_encode_clipped(rgb[1] / top) : 0,
                    top > 0 ? colour_srgb_encode_clipped(rgb[2] / top) : 0);
        }
        if (fclose(f) != 0)
            return io_fail("cannot write '%s': %s", o->weights);
    }
    if (o->gamut) {
        if (!(f = fopen(o->gamut, "w")))
            return io_fail("cannot write '%s': %s", o->gamut);
        double s = col->white[0] + col->white[1] + col->white[2];
        fprintf(f, "name,x,y\nR,%g,%g\nG,%g,%g\nB,%g,%g\nR,%g,%g\nwhite,%.6f,%.6f\n", cie_srgb_primaries[0][0],
                cie_srgb_primaries[0][1], cie_srgb_primaries[1][0], cie_srgb_primaries[1][1],
                cie_srgb_primaries[2][0], cie_srgb_primaries[2][1], cie_srgb_primaries[0][0],
                cie_srgb_primaries[0][1], col->white[0] / s, col->white[1] / s);
        if (fclose(f) != 0)
            return io_fail("cannot write '%s': %s", o->gamut);
    }
    return 0;
}

/* The light probe: how much of the sunlight the rain in view gets, against what it would
 * get if nothing shadowed it (the probe's light at the rain's eye). Says so when far less. */
#define LIGHT_SHADOWED 0.5
/* The probe's azimuth round the antisolar point (B / G, the rain's light alone), where the
 * rain's unshadowed light stands above the passes' rounding (half floats: 11 bits). */
static int probe_azimuth(const Image *img, const Image *base, const unsigned char *unknown, const Tint *tint,
                         BowAzimuth *az)
{
    size_t n = (size_t)img->width * img->height;
    double top = 0;
    az->w = img->width;
    az->h = img->height;
    if (!(az->psi_deg = malloc(sizeof(float) * (n ? n : 1))) || !(az->unknown = calloc(n + 1, 1)))
        return bad("out of memory");
    for (size_t i = 0; i < n; i++)
        top = fmax(top, img->pixels[i * img->channels + 1]);
    for (size_t i = 0; i < n; i++) {
        const float *p = img->pixels + i * (size_t)img->channels, *b = base->pixels + i * (size_t)base->channels;
        if (unknown[i]) { /* NaN in the probe or its base: whether it sees rain is not known */
            az->unknown[i] = 1;
            az->psi_deg[i] = NAN;
            continue;
        }
        double g = p[1] - b[1], floor = 4e-3 * fabs(p[1]) + 1e-6 * top;
        /* B / G through the scene's tint: times (green / red) / (blue / red) */
        double fx = (i % az->w + 0.5) / az->w, fy = (i / az->w + 0.5) / az->h;
        double untint = tint ? tint_at(tint, 1, fx, fy) / tint_at(tint, 2, fx, fy) : 1;
        az->psi_deg[i] = g > floor ? (float)fmin(360.0, fmax(0.0, 360.0 * untint * (p[2] - b[2]) / g)) : NAN;
    }
    return 0;
}

/* The tint probe (--light-tint) against the probe's base: the scene's tint of the rain's
 * light into *tint, said when there is one; nan marks the probe's and base's NaN pixels. */
static int measure_tint(const CompositorOptions *o, const Image *base, unsigned char *nan, Tint *tint)
{
    Image img = { 0 };
    unsigned char *nan_tint = NULL;
    int rc = read_pass_marked(o, "tint probe", o->light_tint, &img, &nan_tint);
    if (!rc)
        rc = check_size(&img, o->light_tint, base->width, base->height, "the light probe");
    if (!rc && img.channels < 3)
        rc = bad("tint probe '%s' has %d channels, not 3", o->light_tint, img.channels);
    for (size_t i = 0; !rc && i < (size_t)img.width * img.height; i++)
        nan[i] |= nan_tint[i];
    if (!rc && tint_measure(&img, base, nan, tint) != 0)
        rc = bad("out of memory");
    if (!rc && tint->present)
        fprintf(stderr, "compositor: the scene colours the rain's light on its way to the camera (green / red %.3f, "
                        "blue / red %.3f: a fog's filter, coloured media or glass): undone in the passes that carry "
                        "the rain's angles and bands in colour, and the rain's light coloured as the scene's own\n",
                tint->median[0], tint->median[1]);
    image_free(&img);
    free(nan_tint);
    return rc;
}

static int report_light(const CompositorOptions *o, BowAzimuth *az, Tint *tint)
{
    Image img = { 0 }, base = { 0 };
    unsigned char *nan_img = NULL, *nan_base = NULL;
    int rc = read_pass_marked(o, "light probe", o->light_probe, &img, &nan_img);
    if (!rc && !(rc = read_pass_marked(o, "light probe's base", o->light_base, &base, &nan_base)))
        rc = check_size(&base, o->light_base, img.width, img.height, "the light probe");
    if (!rc && (img.channels < 2 || base.channels < 2))
        rc = bad("light probe '%s' or its base has fewer than 2 channels", o->light_probe);
    /* a pixel with NaN in either is left out: its repaired 0 would read as light taken */
    for (size_t i = 0; !rc && i < (size_t)img.width * img.height; i++)
        nan_img[i] |= nan_base[i];
    /* A mesh camera (POV-Ray said so): its rays leave from its mesh's faces, and the probe,
     * a quarter of the size, is sent other faces' rays than the passes it would measure. */
    if (!rc && o->mesh_camera) {
        fprintf(stderr, "compositor: warning: the scene's camera is a mesh camera (POV-Ray says so): its rays leave "
                        "from its mesh's faces, not from the rain's eye, for which the rain is lit, so the rain's "
                        "bows are drawn at that eye's angles, not at its rays'; and the light probe, a quarter of "
                        "the size across, is sent other rays, so nothing is said of the rain's shadow, tint or "
                        "bows; render the rain with a camera at one eye\n");
        image_free(&img);
        image_free(&base);
        free(nan_img);
        free(nan_base);
        return 0;
    }
    if (!rc && o->light_tint)
        rc = measure_tint(o, &base, nan_img, tint);
    const Tint *t = tint->present ? tint : NULL;
    if (!rc && o->grey && img.channels >= 3 && base.channels >= 3)
        rc = probe_azimuth(&img, &base, nan_img, t, az);
    /* the sunlight (red) against the light at the eye (green), through the tint */
    double lit = 0, open = 0;
    for (size_t i = 0; !rc && i < (size_t)img.width * img.height; i++) {
        const float *p = img.pixels + i * (size_t)img.channels, *b = base.pixels + i * (size_t)base.channels;
        if (nan_img[i])
            continue;
        lit += (p[0] - b[0]) * (t ? tint_at(t, 1, (i % img.width + 0.5) / img.width, (i / img.width + 0.5) / img.height) : 1);
        open += p[1] - b[1];
    }
    image_free(&img);
    image_free(&base);
    free(nan_img);
    free(nan_base);
    if (rc)
        return rc;
    if (!(open > 0))
        return 0; /* no rain in view */
    double f = fmax(lit, 0.0) / open;
    if (f < LIGHT_SHADOWED)
        fprintf(stderr,
                "compositor: warning: the rain in view gets %s%.0f %% of the sunlight it would get "
                "unshadowed: something between the rain and the sun shadows it (a sky sphere or dome, "
                "a cloud plane or cloud objects above, a room's walls); light it from the scene's own "
                "sun with Iris_Scene_Sun(Location, Colour, Eye), a Location inside what encloses the scene, "
                "or make those objects no_shadow\n",
                f < 0.005 ? "no sunlight: " : "", 100.0 * f);
    return 0;
}

/* Tables of drops that are not spheres hold p(θ, φ) (droplet_phi.csv beside bands.csv):
 * band images follow φ (POV-Ray reads the tables' 2-D df3 maps), the grey pass only with
 * its φ variant (--grey-phi, which iris renders). Without it, it says so: the bows are
 * drawn from droplet.csv's mean over φ. */
static void warn_spheroid(const CompositorOptions *o)
{
    char buf[4200];
    if (o->grey && !o->grey_phi && access(beside_bands(o, NULL, "droplet_phi.csv", buf, sizeof buf), F_OK) == 0)
        fprintf(stderr, "compositor: warning: these tables are of drops that are not spheres (%s): their bows move "
                "with the azimuth round the antisolar point, which the grey pass alone does not give (no "
                "--grey-phi pass; iris renders one): the bows are drawn from the mean over it, the same at the "
                "bow's top and sides\n", buf);
}

int main(int argc, char **argv)
{
    CompositorOptions o;
    BandSet bands;
    Colour col = { 0 };
    char err[1024];
    switch (cli_parse(&o, argc, argv, err, sizeof err)) {
    case CLI_HELP:
        cli_usage(stdout);
        return 0;
    case CLI_BAD:
        return bad("%s", err);
    }
    int rc;
    if (bandset_load(o.bands_path, &bands, err, sizeof err) != 0)
        return bad("%s", err);
    int per = o.sp_bands ? 2 : 1; /* --sp-bands: each set twice, along the bow and across it */
    if ((o.ninputs || ((o.png || o.exr || o.rain_out) && !o.grey && !o.scene)) && o.ninputs != per * bands.count &&
        o.ninputs != 2 * per * bands.count) {
        int rc = bad("%s lists %d bands but %d band images were given (%s)", o.bands_path, bands.count,
                     o.ninputs, o.ninputs < per * bands.count ? "missing bands" : "extra bands");
        bands_free(&bands);
        return rc;
    }
    Result res = { 0 };
    int images = o.png || o.exr || o.rain_out;
    rc = load_colour(&o, &bands, &col);
    if (!rc)
        rc = write_tables_out(&o, &bands, &col);
    if (!rc && images)
        warn_spheroid(&o);
    BowAzimuth az = { 0 };
    Tint tint = { 0 };
    if (!rc && images && o.light_probe)
        rc = report_light(&o, &az, &tint);
    if (!rc && images)
        rc = composite(&o, &bands, &col, az.psi_deg ? &az : NULL, &tint, &res);
    free(az.psi_deg);
    free(az.unknown);
    tint_free(&tint);
    if (!rc && images)
        rc = write_outputs(&o, &bands, &col, &res);
    if (!rc && o.reads && readlog_write(o.reads) != 0)
        rc = io_fail("cannot write '%s': %s", o.reads);
    if (!rc && !o.quiet && images)
        printf("compositor: %d bands, %dx%d, illuminant %s -> %s%s%s\n", bands.count, res.w, res.h, col.illum_name,
               o.png ? o.png : "", o.png && o.exr ? " " : "", o.exr ? o.exr : "");
    free(res.xyz);
    free(res.rain);
    free(res.stokes);
    free(res.rain_stokes);
    free(col.xyz_w);
    bands_free(&bands);
    return rc;
}
