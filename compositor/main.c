/* main.c — compositor: per-band POV-Ray images → sRGB PNG + linear EXR.
 *
 * usage: compositor --bands bands.csv [options] IMAGE[:CHANNEL]...
 * One IMAGE argument per band, in band order; CHANNEL (default 0) picks the channel that
 * holds the band, so a packed render carrying three bands is named three times.
 *
 * The steps, each in a file of its own: the command line (cli.c); the bands' CIE weights
 * under the illuminant (illum.c); the light probe (probe.c: the rain's shadow, the scene's
 * tint, where the bows fall); the passes read and the grey passes decoded (load.c), the
 * rain's light and the scene's summed as CIE XYZ (mix.c); the outputs (output.c: through
 * the polarizer, polar.c; written all or none, stage.c). Each returns 0 or the exit
 * status it said (status.h); the files it read are listed by readlog.c. */
#include <stdio.h>
#include <stdlib.h>

#include "bandset.h"
#include "bowview.h"
#include "cli.h"
#include "illum.h"
#include "mix.h"
#include "output.h"
#include "probe.h"
#include "readlog.h"
#include "status.h"
#include "tint.h"

/* One band image per band (twice as many with --sp-bands: along the bow and across it),
 * or two sets of them (the water's light, Iris_Water). */
static int check_band_count(const CompositorOptions *o, const BandSet *bands)
{
    int per = o->sp_bands ? 2 : 1;
    if ((o->ninputs || ((o->png || o->exr || o->rain_out) && !o->grey && !o->scene)) &&
        o->ninputs != per * bands->count && o->ninputs != 2 * per * bands->count)
        return status_bad("%s lists %d bands but %d band images were given (%s)", o->bands_path, bands->count,
                          o->ninputs, o->ninputs < per * bands->count ? "missing bands" : "extra bands");
    return 0;
}

/* The light probe's report, then the scene's and the rain's light into *res. */
static int compose_image(const CompositorOptions *o, const BandSet *bands, const Colour *col, Result *res)
{
    BowAzimuth az = { 0 };
    Tint tint = { 0 };
    int rc = o->light_probe ? probe_report(o, &az, &tint) : 0;
    if (!rc)
        rc = mix_composite(o, bands, col, az.psi_deg ? &az : NULL, &tint, res);
    free(az.psi_deg);
    free(az.unknown);
    tint_free(&tint);
    return rc;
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
        return status_bad("%s", err);
    }
    if (bandset_load(o.bands_path, &bands, err, sizeof err) != 0)
        return status_bad("%s", err);
    int rc = check_band_count(&o, &bands);
    if (rc) {
        bands_free(&bands);
        return rc;
    }
    Result res = { 0 };
    int images = o.png || o.exr || o.rain_out;
    rc = illum_load(&o, &bands, &col);
    if (!rc)
        rc = illum_write_csv(&o, &bands, &col);
    if (!rc && images)
        mix_warn_spheroid(&o);
    if (!rc && images)
        rc = compose_image(&o, &bands, &col, &res);
    if (!rc && images)
        rc = output_write(&o, &bands, &col, &res);
    if (!rc && o.reads && readlog_write(o.reads) != 0)
        rc = status_io("cannot write '%s': %s", o.reads);
    if (!rc && !o.quiet && images)
        printf("compositor: %d bands, %dx%d, illuminant %s -> %s%s%s\n", bands.count, res.w, res.h, col.illum_name,
               o.png ? o.png : "", o.png && o.exr ? " " : "", o.exr ? o.exr : "");
    mix_free(&res);
    illum_free(&col);
    bands_free(&bands);
    return rc;
}
