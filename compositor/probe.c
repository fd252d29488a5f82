/* probe.c — the light probe and the tint probe (probe.h). */
#include "probe.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "load.h"
#include "status.h"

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
        return status_bad("out of memory");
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
    int rc = load_pass(o, "tint probe", o->light_tint, &img, &nan_tint);
    if (!rc)
        rc = load_check_size(&img, o->light_tint, base->width, base->height, "the light probe");
    if (!rc && img.channels < 3)
        rc = status_bad("tint probe '%s' has %d channels, not 3", o->light_tint, img.channels);
    for (size_t i = 0; !rc && i < (size_t)img.width * img.height; i++)
        nan[i] |= nan_tint[i];
    if (!rc && tint_measure(&img, base, nan, tint) != 0)
        rc = status_bad("out of memory");
    if (!rc && tint->present)
        fprintf(stderr, "compositor: the scene colours the rain's light on its way to the camera (green / red %.3f, "
                        "blue / red %.3f: a fog's filter, coloured media or glass): undone in the passes that carry "
                        "the rain's angles and bands in colour, and the rain's light coloured as the scene's own\n",
                tint->median[0], tint->median[1]);
    image_free(&img);
    free(nan_tint);
    return rc;
}

/* The light probe and its base, the same size, at least 2 channels each; *nan_img marks
 * the pixels with NaN in either. */
static int read_probe(const CompositorOptions *o, Image *img, Image *base, unsigned char **nan_img,
                      unsigned char **nan_base)
{
    int rc = load_pass(o, "light probe", o->light_probe, img, nan_img);
    if (!rc && !(rc = load_pass(o, "light probe's base", o->light_base, base, nan_base)))
        rc = load_check_size(base, o->light_base, img->width, img->height, "the light probe");
    if (!rc && (img->channels < 2 || base->channels < 2))
        rc = status_bad("light probe '%s' or its base has fewer than 2 channels", o->light_probe);
    /* a pixel with NaN in either is left out: its repaired 0 would read as light taken */
    for (size_t i = 0; !rc && i < (size_t)img->width * img->height; i++)
        (*nan_img)[i] |= (*nan_base)[i];
    return rc;
}

/* The sunlight the rain gets (red), through the tint t, and the light at its eye (green),
 * summed over the probe's pixels without NaN; said when the one is far below the other. */
static void report_shadow(const Image *img, const Image *base, const unsigned char *nan, const Tint *t)
{
    double lit = 0, open = 0;
    for (size_t i = 0; i < (size_t)img->width * img->height; i++) {
        const float *p = img->pixels + i * (size_t)img->channels, *b = base->pixels + i * (size_t)base->channels;
        if (nan[i])
            continue;
        lit += (p[0] - b[0]) * (t ? tint_at(t, 1, (i % img->width + 0.5) / img->width, (i / img->width + 0.5) / img->height) : 1);
        open += p[1] - b[1];
    }
    if (!(open > 0))
        return; /* no rain in view */
    double f = fmax(lit, 0.0) / open;
    if (f < LIGHT_SHADOWED)
        fprintf(stderr,
                "compositor: warning: the rain in view gets %s%.0f %% of the sunlight it would get "
                "unshadowed: something between the rain and the sun shadows it (a sky sphere or dome, "
                "a cloud plane or cloud objects above, a room's walls); light it from the scene's own "
                "sun with Iris_Scene_Sun(Location, Colour, Eye), a Location inside what encloses the scene, "
                "or make those objects no_shadow\n",
                f < 0.005 ? "no sunlight: " : "", 100.0 * f);
}

int probe_report(const CompositorOptions *o, BowAzimuth *az, Tint *tint)
{
    Image img = { 0 }, base = { 0 };
    unsigned char *nan_img = NULL, *nan_base = NULL;
    int rc = read_probe(o, &img, &base, &nan_img, &nan_base);
    if (!rc && o->mesh_camera) {
        /* A mesh camera (POV-Ray said so): its rays leave from its mesh's faces, and the
         * probe, a quarter of the size, is sent other faces' rays than the passes it would
         * measure. */
        fprintf(stderr, "compositor: warning: the scene's camera is a mesh camera (POV-Ray says so): its rays leave "
                        "from its mesh's faces, not from the rain's eye, for which the rain is lit, so the rain's "
                        "bows are drawn at that eye's angles, not at its rays'; and the light probe, a quarter of "
                        "the size across, is sent other rays, so nothing is said of the rain's shadow, tint or "
                        "bows; render the rain with a camera at one eye\n");
    } else {
        if (!rc && o->light_tint)
            rc = measure_tint(o, &base, nan_img, tint);
        const Tint *t = tint->present ? tint : NULL;
        if (!rc && o->grey && img.channels >= 3 && base.channels >= 3)
            rc = probe_azimuth(&img, &base, nan_img, t, az);
        if (!rc)
            report_shadow(&img, &base, nan_img, t);
    }
    image_free(&img);
    image_free(&base);
    free(nan_img);
    free(nan_base);
    return rc;
}
