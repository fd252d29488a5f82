/* mix.c — the scene's light and the rain's as CIE XYZ (mix.h). */
#define _POSIX_C_SOURCE 200809L
#include "mix.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "../common/colour.h"
#include "../common/fresnel.h"
#include "../common/water.h"
#include "csv.h"
#include "load.h"
#include "phase.h"
#include "phiset.h"
#include "rain.h"
#include "status.h"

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
        return status_io("cannot write '%s': %s", o->bows);
    return 0;
}

/* Says so when much of the rain's light has no known direction along the bow. */
#define UNORIENTED_WARN 0.01
static void report_unoriented(const RainStats *st)
{
    if (st->light > 0 && st->unoriented_light > UNORIENTED_WARN * st->light)
        fprintf(stderr, "compositor: warning: %.1f %% of the rain's light (%zu sub-pixels) has no known direction "
                "along the bow (too few lit neighbours, or angles mixed in one pixel): it is taken as unpolarized "
                "there\n", 100.0 * st->unoriented_light / st->light, st->unoriented_pixels);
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

/* Says so when the grey pass sees several angles along many rays: mirrors and glass here
 * and there, or, along most rays, the rain lit for an eye that is not the camera's. */
static void report_mixed(const RainStats *st)
{
    if (st->mixed_pixels <= st->rain_pixels / 1000)
        return;
    int eye = st->mixed_pixels > st->rain_pixels / 2;
    fprintf(stderr, "compositor: warning: %zu of %zu rain pixels see the rain at %s up to %.1f deg%s\n",
            st->mixed_pixels, st->rain_pixels,
            eye ? "angles that vary along the ray (spread" : "several angles (spread", st->max_spread_deg,
            eye ? "): the rain is lit for an eye that is not the camera's; give the rain macro the "
                  "camera's location as Camera_Pos (or Iris_Eye)"
                : ": mirrors, glass?); the phase function is averaged over that spread, MODE=bands "
                  "renders them as POV-Ray sees them");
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
    const char *path = load_beside_bands(o, o->droplet_phi, "droplet_phi.csv", buf, sizeof buf);
    char *text = csv_read_text(path, "the table of p(theta, phi)", err, sizeof err);
    if (!text)
        return status_bad("%s (--grey-phi needs the tables' droplet_phi.csv: tables of drops that are not spheres)",
                          err);
    int rc = phiset_parse(text, bands, &ph->p, "phase", &ph->phi, err, sizeof err);
    if (!rc && pol)
        rc = phiset_parse(text, bands, &ph->p, "phase_s", &ph->phi_s, err, sizeof err);
    free(text);
    if (rc)
        return status_bad("%s", err);
    ph->use.phi = &ph->phi;
    ph->use.phi_s = pol ? &ph->phi_s : NULL;
    return 0;
}

static int phases_load(const CompositorOptions *o, const BandSet *bands, int pol, Phases *ph)
{
    char buf[4200], err[1024];
    memset(ph, 0, sizeof *ph);
    char *text = csv_read_text(load_beside_bands(o, o->droplet, "droplet.csv", buf, sizeof buf), "droplet table",
                               err, sizeof err);
    if (!text)
        return status_bad("%s", err);
    int rc = phase_parse(text, bands, &ph->p, err, sizeof err);
    if (rc)
        rc = status_bad("%s", err);
    else if (pol && phase_parse_column(text, bands, "phase_s", &ph->p_s, err, sizeof err) != 0)
        rc = status_bad("%s (the polarizer and --stokes need droplet.csv's phase_s: make the tables again)", err);
    free(text);
    ph->use.p = &ph->p;
    ph->use.p_s = pol ? &ph->p_s : NULL;
    if (!rc && o->grey_phi)
        rc = phases_phi(o, bands, pol, ph);
    return rc;
}

/* One decoded grey pass's light onto the canvas, and what it says of it; with az (the
 * sun's grey pass), where the bows fall. */
static int add_grey(const CompositorOptions *o, const Compose *cp, RainCanvas *c, const RainGrey *g,
                    const BowAzimuth *az, const Phases *ph)
{
    RainStats st;
    if (rain_add_grey(c, g, cp, &ph->use, o->footprint, &st) != 0)
        return status_bad("out of memory");
    report_mixed(&st);
    if (c->stokes)
        report_unoriented(&st);
    if (ph->use.phi)
        report_phi_unknown(&st);
    return az ? report_bows(o, &ph->p, g, az, c) : 0;
}

/* Band image k, read as img (path), checked against the rain passes' size and channel ch. */
static int check_band(const CompositorOptions *o, const RainCanvas *c, const Image *img, const char *path,
                      const Image *base, int ch)
{
    int ws = c->w * c->ss, hs = c->h * c->ss;
    if (img->width != ws || img->height != hs)
        return status_bad("band image '%s' is %dx%d but the first band is %dx%d", path, img->width, img->height, ws,
                          hs);
    if (ch >= img->channels || (base && ch >= base->channels))
        return status_bad("'%s' has %d channels, no channel %d", ch >= img->channels ? path : o->base,
                          ch >= img->channels ? img->channels : base->channels, ch);
    return 0;
}

/* The band images, minus the base, onto the canvas. first is the first band's image,
 * already read (load.h) at first_path; this takes it over. orient, orient_water: the
 * decoded orientation passes of the sun's and the water's set (with --sp-bands). */
static int add_bands(const CompositorOptions *o, const Compose *cp, RainCanvas *c, const Image *base,
                     Image *first, const char *first_path, const RainGrey *orient, const RainGrey *orient_water,
                     const Tint *tint)
{
    char path[4096], loaded[4096];
    int rc = 0;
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
        if ((rc = load_band_arg(o->inputs[k], path, sizeof path, &ch)) != 0)
            break;
        if (strcmp(path, loaded) != 0) {
            image_free(&img);
            loaded[0] = '\0';
            char what[64];
            snprintf(what, sizeof what, "band %d:", k + 1);
            if ((rc = load_pass(o, what, path, &img, NULL)) != 0)
                break;
            snprintf(loaded, sizeof loaded, "%s", path);
            undone = 0;
        }
        if ((rc = check_band(o, c, &img, path, base, ch)) != 0)
            break;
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

/* The rain's light onto r: the grey passes (the sun's, and the water's light), or the
 * band images minus the base; az: the light probe's azimuth, or NULL. */
static int add_rain(const CompositorOptions *o, const BandSet *bands, const Colour *col, const BowAzimuth *az,
                    Passes *P, Result *r)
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
static int add_scene(const CompositorOptions *o, const Colour *col, const Passes *P, Result *r)
{
    double inv[3][3];
    const Image *sc = &P->scene;
    if (sc->channels < 3)
        return status_bad("scene pass '%s' has %d channels, not 3", o->scene, sc->channels);
    colour_invert(col->m, inv);
    for (size_t p = 0; p < (size_t)r->w * (size_t)r->h; p++) {
        const float *v = sc->pixels + p * (size_t)sc->channels;
        for (int i = 0; i < 3; i++)
            r->xyz[3 * p + i] += inv[i][0] * v[0] + inv[i][1] * v[1] + inv[i][2] * v[2];
    }
    return 0;
}

/* r's images, zeroed, at its size: those the options ask for. */
static int alloc_result(const CompositorOptions *o, const BandSet *bands, Result *r)
{
    size_t npix = (size_t)r->w * (size_t)r->h;
    r->xyz = calloc(npix * 3, sizeof *r->xyz);
    r->rain = o->rain_out ? calloc(npix * (size_t)bands->count, sizeof *r->rain) : NULL;
    int pol = o->has_polarizer || o->stokes;
    r->stokes = pol ? calloc(npix * 6, sizeof *r->stokes) : NULL;
    int rain_pol = o->rain_out && o->has_polarizer;
    r->rain_stokes = rain_pol ? calloc(npix * (size_t)bands->count * 2, sizeof *r->rain_stokes) : NULL;
    if (!r->xyz || (o->rain_out && !r->rain) || (pol && !r->stokes) || (rain_pol && !r->rain_stokes))
        return status_bad("out of memory");
    return 0;
}

int mix_composite(const CompositorOptions *o, const BandSet *bands, const Colour *col, const BowAzimuth *az,
                  const Tint *tint, Result *r)
{
    Passes P;
    memset(r, 0, sizeof *r);
    int rc = load_passes(o, bands, col->sun_scale, tint, &P, &r->w, &r->h);
    if (!rc)
        rc = alloc_result(o, bands, r);
    if (!rc && P.rain)
        rc = add_rain(o, bands, col, az, &P, r);
    if (!rc && P.rain && P.tint) {
        /* the rain's light seen through the scene's tint, as the scene pass shows its own */
        double inv[3][3];
        colour_invert(col->m, inv);
        tint_apply(r->xyz, r->w, r->h, (const double (*)[3])col->m, (const double (*)[3])inv, P.tint);
    }
    rain_grey_free(&P.grey);
    rain_grey_free(&P.water);
    if (!rc && o->scene && !o->rain_only)
        rc = add_scene(o, col, &P, r);
    load_free(&P);
    if (rc)
        mix_free(r);
    return rc;
}

void mix_free(Result *r)
{
    free(r->xyz);
    free(r->rain);
    free(r->stokes);
    free(r->rain_stokes);
    memset(r, 0, sizeof *r);
}

/* Tables of drops that are not spheres hold p(θ, φ) (droplet_phi.csv beside bands.csv):
 * band images follow φ (POV-Ray reads the tables' 2-D df3 maps), the grey pass only with
 * its φ variant (--grey-phi, which iris renders). Without it, it says so: the bows are
 * drawn from droplet.csv's mean over φ. */
void mix_warn_spheroid(const CompositorOptions *o)
{
    char buf[4200];
    if (o->grey && !o->grey_phi &&
        access(load_beside_bands(o, NULL, "droplet_phi.csv", buf, sizeof buf), F_OK) == 0)
        fprintf(stderr, "compositor: warning: these tables are of drops that are not spheres (%s): their bows move "
                "with the azimuth round the antisolar point, which the grey pass alone does not give (no "
                "--grey-phi pass; iris renders one): the bows are drawn from the mean over it, the same at the "
                "bow's top and sides\n", buf);
}
