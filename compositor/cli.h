/* cli.h — the compositor's command line, parsed without side effects (no output, no
 * exit), so it can be tested and fuzzed. */
#ifndef IRIS_CLI_H
#define IRIS_CLI_H

#include <stddef.h>
#include <stdio.h>

typedef struct {
    const char *bands_path, *cmf_path, *d65_path, *illuminant, *png, *exr, *weights, *gamut;
    const char *reads; /* --reads: every file read, one a line, written at the end (readlog.c) */
    const char *scene, *base, *grey, *grey_water, *droplet, *compose, *rain_out;
    double exposure_ev, sun[3];
    double water_cos; /* the sun's incidence on the water, cosine (--water-cos), or -1 */
    /* --illuminant sun: the direct sun --sun-elevation DEG high through the air of
     * --atmosphere FILE (tablegen's atmosphere.csv) */
    int has_sun_elevation;
    double sun_elevation_deg;
    const char *atmosphere;
    double working_gamma; /* the scene's working space (--gamma): 1 linear, 0 sRGB, else a power */
    double gain_factor, alpha_ref_deg, alpha_sign; /* --pass-encoding (alpha_ref_deg < 0: compose.csv's) */
    const char *light_probe, *light_base; /* --light-probe: the rain lit as rendered (R) and
                                           * unshadowed (G), and the azimuth round the antisolar
                                           * point (B / G); --light-base: the scene at its size */
    const char *light_tint; /* --light-tint: the rain lit white at its eye (tint.h) */
    int mesh_camera;        /* --mesh-camera: the scene's camera is a mesh camera */
    const char *povray_version; /* --povray-version: POV-Ray's, for the outputs' metadata */
    const char *bows; /* --bows FILE: where the bows fall (bowview.h), as name=value lines */
    /* Polarization: a linear polarizer in front of the camera (--polarizer, its axis in deg
     * counter-clockwise from the image's horizontal; --extinction, the light across its axis
     * it lets through, relative to along it), the Stokes images (--stokes). With band
     * images, --sp-bands: they are of the light polarized along the bow, then as many of the
     * light across it; --orientation (and --orientation-water): grey passes giving the
     * bow's direction. */
    int has_polarizer, stokes, sp_bands;
    double polarizer_deg, extinction;
    const char *orientation, *orientation_water;
    /* Drops that are not spheres: the grey pass's φ variant (--grey-phi, --grey-phi-water
     * for --grey-water's light) and droplet_phi.csv (--droplet-phi; default beside --bands) */
    const char *grey_phi, *grey_phi_water, *droplet_phi;
    const char *grey_fine, *grey_fine_water; /* the grey passes' fine variants */
    int repair, xyz_out, quiet, rain_only, supersample;
    int footprint; /* RAIN_PIXEL, RAIN_POINT or RAIN_DF3 (rain.h) */
    int tonemap;   /* COMPOSITE_CLIP or COMPOSITE_FILMIC (composite.h): the PNG's tone curve */
    char **inputs;
    int ninputs;
} CompositorOptions;

enum { CLI_RUN = 0, CLI_HELP = 1, CLI_BAD = 2 };

/* Fills *o from argv; on CLI_BAD err holds a one-line reason. */
int cli_parse(CompositorOptions *o, int argc, char **argv, char *err, size_t errlen);
void cli_usage(FILE *f);

/* Splits a band argument "PATH[:CHANNEL]" (a trailing ":digits"; channel 0 without it).
 * Returns 0, or -1 if PATH does not fit in len or CHANNEL is above CLI_MAX_CHANNEL. */
#define CLI_MAX_CHANNEL 1023
int cli_band_arg(const char *arg, char *path, size_t len, int *channel);

#endif
