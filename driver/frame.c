/* frame.c — a frame's compositing (frame.h). */
#define _GNU_SOURCE
#include "frame.h"

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "povlog.h"
#include "sceneinfo.h"
#include "util.h"

/* The band images in band order: DIR/PREFIXnnn.exr:channel. */
static void band_images(const plan *p, const plan_frame *fr, const char *prefix, args_list *a)
{
    for (int k = 0; k < p->nbands; k++)
        list_pushf(a, "%s/%s%03d.exr:%d", fr->dir, prefix, k / p->pack, k % p->pack);
}

/* The polarizer: the command line's, else the scene's (Iris_Polarizer), if either has one. */
static void polarizer_args(const plan *p, const sceneinfo *si, args_list *a)
{
    if (p->has_polarizer || si->has_polarizer) {
        list_pushf(a, "--polarizer=%.17g", p->has_polarizer ? p->polarizer_deg : si->polarizer_deg);
        list_pushf(a, "--extinction=%.17g", p->extinction);
    }
}

/* The compositor's rain inputs: the grey passes (fast), or the band images (of all the
 * light, or along the bow and across it with the grey passes for its direction), and the
 * polarizer: the command line's, else the scene's (Iris_Polarizer). */
static void rain_args(const plan *p, const plan_frame *fr, const sceneinfo *si, args_list *a)
{
    int pol = p->has_polarizer || p->stokes || si->has_polarizer;
    if (p->fast) {
        list_pushf(a, "--grey=%s/pass_grey.exr", fr->dir);
        list_pushf(a, "--droplet=%s/droplet.csv", fr->tables);
        list_pushf(a, "--footprint=%s", p->footprint);
        /* the sun's height above the water: its incidence sets the water's reflectance */
        if (si->water) {
            list_pushf(a, "--grey-water=%s/pass_grey_water.exr", fr->dir);
            list_pushf(a, "--water-cos=%.12g", sceneinfo_sun_height(si));
        }
        /* a working space other than linear: the angle about tablegen's reference */
        if (sceneinfo_nonlinear(si)) {
            list_pushf(a, "--grey-fine=%s/pass_grey_fine.exr", fr->dir);
            if (si->water)
                list_pushf(a, "--grey-fine-water=%s/pass_grey_fine_water.exr", fr->dir);
        }
        /* drops that are not spheres: where round the antisolar point each pixel looks */
        if (p->phi) {
            list_pushf(a, "--grey-phi=%s/pass_grey_phi.exr", fr->dir);
            if (si->water)
                list_pushf(a, "--grey-phi-water=%s/pass_grey_phi_water.exr", fr->dir);
        }
    } else if (!pol) {
        band_images(p, fr, "pass_", a);
        if (si->water)
            band_images(p, fr, "pass_w", a);
    } else { /* the light along the bow and across it, and the grey passes for its direction */
        const char *sets[] = {"pass_s", "pass_sw", "pass_p", "pass_pw"};
        for (int i = 0; i < 4; i++)
            if (!(i % 2) || si->water)
                band_images(p, fr, sets[i], a);
        args_push(a, "--sp-bands");
        list_pushf(a, "--orientation=%s/pass_grey.exr", fr->dir);
        if (si->water)
            list_pushf(a, "--orientation-water=%s/pass_grey_water.exr", fr->dir);
    }
    polarizer_args(p, si, a);
    if (p->stokes)
        args_push(a, "--stokes");
}

/* The compositor's options of every frame, rain or none: POV-Ray's version (for the
 * outputs' metadata), exposure, tone curve, the scene pass, the outputs. */
static void output_args(const plan *p, const plan_frame *fr, const povlog_facts *log, args_list *a)
{
    if (*log->version)
        list_pushf(a, "--povray-version=POV-Ray %s", log->version);
    list_pushf(a, "--exposure=%.17g", p->ev);
    list_pushf(a, "--tonemap=%s", p->tonemap);
    list_pushf(a, "--scene=%s/pass_scene.exr", fr->dir);
    list_pushf(a, "--png=%s.png", fr->out);
    list_pushf(a, "--exr=%s.exr", fr->out);
    if (p->rain_out)
        list_pushf(a, "--rain-out=%s/rain.exr", fr->dir);
}

/* What the frame's scene pass recorded (iris_scene.txt; a scene without Iris_Sun recorded
 * nothing: all zeros, gamma 1) into si. 0, or -1 with the reason in err (damaged). */
static int scene_facts(const plan_frame *fr, sceneinfo *si, char *err, size_t errlen)
{
    char why[512];
    char *info = xprintf("%s/iris_scene.txt", fr->dir);
    int rc = sceneinfo_read(info, si, why, sizeof why);
    if (rc < 0)
        snprintf(err, errlen, "%s is damaged (%s): render again to renew it", info, why);
    free(info);
    if (rc == 1)
        memset(si, 0, sizeof *si), si->gamma = 1;
    return rc < 0 ? -1 : 0;
}

/* ILLUMINANT=sun, where the scene has no sun to compute the sunlight for. */
static const char no_sun[] = "ILLUMINANT=sun needs the scene's sun: it has no Iris_Sun (Iris_Sun(Direction, "
                             "Strength) gives the elevation the sunlight is computed for)";

/* The compositor's arguments for a scene without rain (no rain macro ran: the scene pass
 * is the picture, as POV-Ray renders it). 0, or -1 with the reason in err. */
static int plain_args(const plan *p, const plan_frame *fr, const sceneinfo *si, const povlog_facts *log,
                      args_list *a, char *err, size_t errlen)
{
    if (!si->has_sunlight && !strcmp(p->illuminant, "sun")) {
        snprintf(err, errlen, "%s", no_sun);
        return -1;
    }
    if (p->rain_only) {
        snprintf(err, errlen, "RAIN_ONLY=1 (--rain-only): the scene has no rain (no Iris_Rain, Iris_Rain_Fn or "
                 "Iris_Rain_Map ran in its scene pass); drop it, or add the rain");
        return -1;
    }
    output_args(p, fr, log, a);
    polarizer_args(p, si, a);
    return 0;
}

/* The rain's light: the sun's colour, and its spectrum. Natural sunlight (the scene's
 * Iris_Sunlight, or ILLUMINANT=sun): the rain gets the direct sun's spectrum at the
 * elevation the scene pass computed its colour for. 0, or -1 with the reason in err. */
static int light_args(const plan *p, const plan_frame *fr, const sceneinfo *si, args_list *a, char *err,
                      size_t errlen)
{
    if (si->has_sun)
        list_pushf(a, "--sun=%.9g,%.9g,%.9g", si->sun_rgb[0], si->sun_rgb[1], si->sun_rgb[2]);
    else
        args_push(a, "--sun=1,1,1");
    if (si->has_sunlight) {
        args_push(a, "--illuminant=sun");
        list_pushf(a, "--sun-elevation=%.9g", si->sunlight_deg);
        list_pushf(a, "--atmosphere=%s/atmosphere.csv", fr->tables);
    } else if (!strcmp(p->illuminant, "sun")) {
        snprintf(err, errlen, "%s", no_sun);
        return -1;
    } else {
        list_pushf(a, "--illuminant=%s", p->illuminant);
    }
    return 0;
}

int frame_argv(const plan *p, const plan_frame *fr, args_list *a, char *err, size_t errlen)
{
    sceneinfo si;
    if (scene_facts(fr, &si, err, errlen))
        return -1;
    /* what POV-Ray's own log of the scene pass says: its version, a mesh camera */
    povlog_facts log;
    char *lp = xprintf("%s/pass_scene.log", fr->dir);
    povlog_facts_read(lp, &log);
    free(lp);
    list_pushf(a, "%s/compositor", p->bin);
    args_push(a, "--quiet");
    list_pushf(a, "--reads=%s/composite.reads", fr->dir); /* what it read, for its record */
    args_push(a, "--repair"); /* a pass's NaN pixels (POV-Ray's): taken as 0, with a warning */
    list_pushf(a, "--bands=%s/bands.csv", fr->tables);
    if (!si.rain)
        return plain_args(p, fr, &si, &log, a, err, errlen);
    list_pushf(a, "--compose=%s/compose.csv", fr->tables);
    if (light_args(p, fr, &si, a, err, errlen))
        return -1;
    output_args(p, fr, &log, a);
    list_pushf(a, "--base=%s/pass_base.exr", fr->dir);
    list_pushf(a, "--supersample=%d", p->ss);
    rain_args(p, fr, &si, a);
    if (p->rain_only)
        args_push(a, "--rain-only");
    /* The scene's working space (assumed_gamma) and how the rain passes were encoded in it. */
    list_pushf(a, "--gamma=%.9g", si.has_gamma ? si.gamma : 1.0);
    list_pushf(a, "--light-probe=%s/pass_light.exr", fr->dir);
    list_pushf(a, "--light-base=%s/pass_light_base.exr", fr->dir);
    list_pushf(a, "--light-tint=%s/pass_light_tint.exr", fr->dir);
    /* Where the bows fall (the fast path's grey pass gives the angles): bows.txt. */
    if (p->fast)
        list_pushf(a, "--bows=%s/bows.txt", fr->dir);
    if (log.mesh_camera) /* its rays leave from no one eye, nor are they the probe's */
        args_push(a, "--mesh-camera");
    if (si.has_encoding)
        list_pushf(a, "--pass-encoding=%.12g,%.9g,%.9g", si.encoding[0], si.encoding[1], si.encoding[2]);
    return 0;
}

void frame_files(const plan *p, const plan_frame *fr, args_list *reads, args_list *outputs)
{
    list_pushf(reads, "%s/compositor", p->bin);
    list_pushf(reads, "%s/iris_image_io.so", p->bin);
    const char *csv[] = {"bands.csv", "compose.csv", "droplet.csv", "droplet_phi.csv"};
    for (int i = 0; i < 3 + (p->fast && p->phi); i++)
        list_pushf(reads, "%s/%s", fr->tables, csv[i]);
    for (int k = 0; k < fr->npass; k++) {
        char *img = plan_pass_image(fr, &fr->pass[k]);
        if (access(img, F_OK) == 0)
            args_push(reads, img);
        free(img);
    }
    list_pushf(reads, "%s/iris_scene.txt", fr->dir);
    list_pushf(reads, "%s/.tables-key", fr->tables);
    char *air = xprintf("%s/atmosphere.csv", fr->tables);
    if (access(air, F_OK) == 0)
        args_push(reads, air);
    free(air);
    if (p->illuminant[0] && access(p->illuminant, F_OK) == 0)
        args_push(reads, p->illuminant);
    list_pushf(outputs, "%s.png", fr->out);
    list_pushf(outputs, "%s.exr", fr->out);
    if (p->rain_out) {
        list_pushf(outputs, "%s/rain.exr", fr->dir);
        list_pushf(outputs, "%s/bands.txt", fr->dir);
    }
}

void frame_key(const args_list *argv, rec_key *key)
{
    for (int i = 0; i < argv->n; i++)
        rec_key_add(key, "arg", argv->v[i]);
}

/* The tables' sun elevation from their iris_bands.inc, or NAN (spheres: none). */
static double tables_sun_deg(const char *tables)
{
    char *inc = xprintf("%s/iris_bands.inc", tables);
    char *s = read_file(inc, NULL);
    free(inc);
    const char *key = "#declare Iris__Tables_Sun_Elevation_Deg = ";
    char *at = s ? strstr(s, key) : NULL;
    double e = at ? strtod(at + strlen(key), NULL) : NAN;
    free(s);
    return e;
}

int frame_warn_sun(const plan *p, const plan_frame *fr)
{
    sceneinfo si;
    char why[256];
    char *info = xprintf("%s/iris_scene.txt", fr->dir);
    int rc = sceneinfo_read(info, &si, why, sizeof why);
    free(info);
    double t = p->phi ? tables_sun_deg(fr->tables) : NAN;
    if (rc != 0 || !si.has_sun || isnan(t))
        return 0;
    double e = asin(fmax(-1.0, fmin(1.0, sceneinfo_sun_height(&si)))) * 180.0 / M_PI;
    if (fabs(e - t) <= FRAME_SUN_TOLERANCE_DEG)
        return 0;
    char frame[32] = "";
    if (fr->number >= 0)
        snprintf(frame, sizeof frame, "frame %04d: ", fr->number);
    fprintf(stderr, "render: warning: %sthe scene's sun is %.2f deg high, but the tables of drops that are not "
            "spheres in %s are for a sun %.2f deg high: their bows' tops are drawn for that sun; leave TABLES out "
            "(iris makes them for the scene's sun) or make them with --sun-elevation-deg %.1f\n",
            frame, e, fr->tables, t, e);
    return 1;
}
