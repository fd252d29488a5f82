/* cli.c — getopt_long parsing and range checks for the compositor's options. */
#include "cli.h"
#include "composite.h"
#include "working.h"
#include "../common/fail.h"
#include "../common/home.h"

#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>


#define fail(err, errlen, ...) fail_with(CLI_BAD, err, errlen, __VA_ARGS__)

/* The usage text (--help), a string per group of options, in the order printed. */
static const char *const usage_text[] = {
    "usage: compositor --bands FILE [options] [IMAGE[:CHANNEL]...]\n"
    "Adds the rain's light, one spectrum per pixel weighted by the CIE 1931 2-degree\n"
    "CMFs times the illuminant (each integrated over its band), to a scene rendered in\n"
    "RGB, and writes sRGB PNG and linear EXR.\n"
    "\n",
    /* the passes and the tables that say how to read them */
    "  --bands FILE        tablegen's bands.csv (required); one IMAGE per band, in order:\n"
    "                      band k's light (times compose.csv's rain_gain, plus the base);\n"
    "                      a second set of as many adds the water's light (Iris_Water)\n"
    "  --scene FILE        the scene pass (linear RGB), added as it is\n"
    "  --base FILE         the scene sampled as the rain passes, subtracted from them\n"
    "                      (default: --scene)\n"
    "  --grey FILE         the grey rain pass instead of band images (needs --compose)\n"
    "  --droplet FILE      droplet.csv for --grey (default: beside --bands)\n"
    "  --grey-water FILE   the grey pass of the sunlight still water reflects onto the\n"
    "                      rain (Iris_Water); needs --grey and --water-cos\n"
    "  --water-cos C       cosine of the sun's incidence on the water (its height's sine):\n"
    "                      the water's Fresnel reflectance per band scales --grey-water\n"
    "  --grey-phi FILE     drops that are not spheres: the grey pass's phi variant (the\n"
    "                      azimuth round the antisolar point), so p(theta, phi) of\n"
    "                      droplet_phi.csv weighs each pixel (--grey-phi-water FILE: of\n"
    "                      --grey-water's light; --droplet-phi FILE: default beside --bands)\n"
    "  --grey-fine FILE    a working space other than linear: the grey pass's fine variant\n"
    "                      (the angle about compose.csv's reference, in parts above and\n"
    "                      below it), which places each pixel's angle instead of --grey\n"
    "                      (--grey-fine-water FILE: of --grey-water's light)\n"
    "  --compose FILE      tablegen's compose.csv: the passes' gains, the sun's spectrum\n"
    "  --sun R,G,B         the sun's colour and strength (1,1,1)\n"
    "  --supersample N     rain passes and base are N times the output size (1)\n"
    "  --gamma G           the scene's working space (assumed_gamma): the rain passes and\n"
    "                      their base are taken back through it (1; 0 or srgb: sRGB curve)\n"
    "  --pass-encoding F,REF,SIGN  as iris.inc rendered the passes in that space: gains\n"
    "                      times F, the grey pass's angle from REF deg with SIGN (1,-,1)\n",
    /* the probes: the rain's light, shadow and tint */
    "  --light-probe FILE  the rain lit by the sun as rendered (R) and as nothing outside\n"
    "                      the rain's box shadows it (G): warns when the rain gets far less;\n"
    "                      with the grey pass, says where the bows fall (B: their azimuth)\n"
    "  --bows FILE         that report as name=value lines, for scripts\n"
    "  --light-base FILE   the scene sampled as --light-probe, subtracted from it (required)\n"
    "  --mesh-camera       the scene's camera is a mesh camera (POV-Ray said so): its rays do\n"
    "                      not leave from the rain's eye, nor are they the light probe's; said\n"
    "  --light-tint FILE   the tint probe (the rain lit white at its eye, at the probe's size):\n"
    "                      how the scene colours the rain's light on its way (a fog's filter,\n"
    "                      coloured media): undone in the rain passes, applied to the rain\n"
    "  --povray-version V  POV-Ray's version, for the outputs' metadata (iris:povray)\n",
    /* how the grey pass reads p, and polarization */
    "  --footprint F       grey pass: 'pixel' (default) averages p over the angles each\n"
    "                      (sub-)pixel spans; 'point' takes p at its centre angle;\n"
    "                      'df3' as POV-Ray's band passes read it, through the df3's\n"
    "                      interpolation (for comparing the two modes)\n"
    "  --polarizer DEG     a linear polarizer on the camera, its axis DEG counter-clockwise\n"
    "                      from the image's horizontal: the scene's light passes at one\n"
    "                      half, the rain's by its polarization along and across the bow\n"
    "  --extinction E      the polarizer passes E (0..1) of the light across its axis,\n"
    "                      relative to along it (0: ideal)\n"
    "  --stokes            add the linear Stokes images S1, S2 (image axes; per RGB\n"
    "                      channel) and the degree of polarization to the EXR\n"
    "  --sp-bands          the band images are of the light polarized along the bow, then\n"
    "                      as many of the light across it (needs --orientation)\n"
    "  --orientation FILE  a grey pass giving the bow's direction in the image for the\n"
    "                      band images (--orientation-water FILE: for the water's set)\n",
    /* what it writes */
    "  --rain-only         leave the scene out: the rain's light alone\n"
    "  --rain-out FILE     write each band's rain light (EXR, one channel per band)\n"
    "  --png FILE          sRGB 8-bit output\n"
    "  --exr FILE          linear half-float output, bands/CMF/illuminant in attributes\n",
    /* the colours */
    "  --illuminant I      d65 (default), e (equal energy), a 1 nm CSV file, or sun: the\n"
    "                      direct sun's spectrum --sun-elevation high through the air of\n"
    "                      --atmosphere; --sun then scales the sun above the atmosphere\n"
    "  --sun-elevation DEG the sun's height above the horizon, -90..90 (below 0: no sun)\n"
    "  --atmosphere FILE   tablegen's atmosphere.csv, the air the direct sun crosses\n"
    "  --exposure EV       scale by 2^EV before writing (0)\n"
    "  --tonemap CURVE     the PNG's tone curve: clip (each channel at 1; the default) or\n"
    "                      filmic (highlights rolled off, the channels' ratios kept);\n"
    "                      the EXR is linear either way\n"
    "  --xyz               write CIE XYZ instead of linear sRGB into the EXR\n",
    /* the other files it writes, NaN repaired, the CIE tables */
    "  --reads FILE        at the end, every file it read (one absolute path a line)\n"
    "  --weights FILE      write the per-band weights (CSV: XYZ, display sRGB); with no\n"
    "                      --png/--exr no images are needed\n"
    "  --gamut FILE        write the sRGB primaries and white as CIE xy (CSV)\n"
    "  --repair            replace NaN/infinite pixels by 0 (and say how many);\n"
    "                      without it such images are refused\n"
    "  --cmf FILE          CIE 1931 table (DATA/cie1931_2deg_1nm.csv)\n"
    "  --d65 FILE          D65 table, also the sRGB white (DATA/cie_d65_1nm.csv)\n"
    "                      (DATA: Iris's data folder, `iris --library-path` names it)\n"
    "  --quiet, --help\n",
    /* the gamut rule, the exit statuses */
    "Out-of-gamut colours are desaturated towards the grey of equal luminance.\n"
    "Exit status: 0 done, 1 write failure, 2 bad input (nothing written).\n",
};

void cli_usage(FILE *f)
{
    for (size_t i = 0; i < sizeof usage_text / sizeof *usage_text; i++)
        fputs(usage_text[i], f);
}

/* Three numbers "A,B,C" into v; 0, or -1 when arg is not that. */
static int three_numbers(const char *arg, double v[3])
{
    char *end;
    const char *p = arg;
    for (int i = 0; i < 3; i++, p = end + 1) {
        errno = 0;
        v[i] = strtod(p, &end);
        if (end == p || errno || !isfinite(v[i]) || *end != (i < 2 ? ',' : '\0'))
            return -1;
    }
    return 0;
}

/* --footprint and --tonemap: a name from a list. */
static int take_name(CompositorOptions *o, int c, const char *arg, char *err, size_t errlen)
{
    if (c == 'f') {
        if (strcmp(arg, "pixel") == 0)
            o->footprint = 0;
        else if (strcmp(arg, "point") == 0)
            o->footprint = 1;
        else if (strcmp(arg, "df3") == 0)
            o->footprint = 2;
        else
            return fail(err, errlen, "--footprint: '%s' is not pixel, point or df3", arg);
        return CLI_RUN;
    }
    if (strcmp(arg, "clip") == 0)
        o->tonemap = COMPOSITE_CLIP;
    else if (strcmp(arg, "filmic") == 0)
        o->tonemap = COMPOSITE_FILMIC;
    else
        return fail(err, errlen, "--tonemap: '%s' is not clip or filmic", arg);
    return CLI_RUN;
}

/* --sun and --pass-encoding: three numbers. */
static int take_three(CompositorOptions *o, int c, const char *arg, char *err, size_t errlen)
{
    if (c == 's') {
        if (three_numbers(arg, o->sun) != 0 || !(o->sun[0] >= 0 && o->sun[0] <= 1e9) ||
            !(o->sun[1] >= 0 && o->sun[1] <= 1e9) || !(o->sun[2] >= 0 && o->sun[2] <= 1e9))
            return fail(err, errlen, "--sun: '%s' is not three colour values R,G,B (0..1e9)", arg);
        return CLI_RUN;
    }
    double v[3];
    if (three_numbers(arg, v) != 0)
        return fail(err, errlen, "--pass-encoding: '%s' is not F,REF_DEG,SIGN", arg);
    if (!(v[0] > 0 && v[0] <= 1) || !(v[1] >= 0 && v[1] <= 180) || (v[2] != 1 && v[2] != -1))
        return fail(err, errlen, "--pass-encoding: '%s' needs F in (0, 1], REF_DEG in 0..180 and SIGN 1 or -1", arg);
    o->gain_factor = v[0];
    o->alpha_ref_deg = v[1];
    o->alpha_sign = v[2];
    return CLI_RUN;
}

/* The options that carry one number: parsed and range-checked. */
static int take_number(CompositorOptions *o, int c, const char *arg, char *err, size_t errlen)
{
    char *end;
    errno = 0;
    switch (c) {
    case 'n': {
        long v = strtol(arg, &end, 10);
        if (end == arg || *end || errno || v < 1 || v > 8)
            return fail(err, errlen, "--supersample: '%s' is not a whole number 1..8", arg);
        o->supersample = (int)v;
        return CLI_RUN;
    }
    case 'y':
        o->working_gamma = strcmp(arg, "srgb") == 0 ? WORKING_SRGB : strtod(arg, &end);
        if (strcmp(arg, "srgb") != 0 && (end == arg || *end || errno || !working_gamma_valid(o->working_gamma)))
            return fail(err, errlen, "--gamma: '%s' is not a working gamma (a number > 0, or 0 or srgb for sRGB)", arg);
        return CLI_RUN;
    case 'P':
        o->polarizer_deg = strtod(arg, &end);
        if (end == arg || *end || errno || !(fabs(o->polarizer_deg) <= 1e6))
            return fail(err, errlen, "--polarizer: '%s' is not an angle in degrees (-1e6..1e6)", arg);
        o->has_polarizer = 1;
        return CLI_RUN;
    case 'X':
        o->extinction = strtod(arg, &end);
        if (end == arg || *end || errno || !(o->extinction >= 0 && o->extinction <= 1))
            return fail(err, errlen, "--extinction: '%s' is not a fraction 0..1", arg);
        return CLI_RUN;
    case 'Z':
        o->sun_elevation_deg = strtod(arg, &end);
        if (end == arg || *end || errno || !(o->sun_elevation_deg >= -90 && o->sun_elevation_deg <= 90))
            return fail(err, errlen, "--sun-elevation: '%s' is not an elevation in -90..90 deg", arg);
        o->has_sun_elevation = 1;
        return CLI_RUN;
    case 'W':
        o->water_cos = strtod(arg, &end);
        if (end == arg || *end || errno || !(o->water_cos > 0 && o->water_cos <= 1))
            return fail(err, errlen, "--water-cos: '%s' is not a cosine in (0, 1]", arg);
        return CLI_RUN;
    default: /* 'x' */
        o->exposure_ev = strtod(arg, &end);
        if (end == arg || *end || errno || !isfinite(o->exposure_ev) || fabs(o->exposure_ev) > 40)
            return fail(err, errlen, "--exposure: '%s' is not a number of stops in -40..40", arg);
        return CLI_RUN;
    }
}

/* The options that carry a number or a name (VALUE_OPTIONS): parsed and range-checked. */
#define VALUE_OPTIONS "fsnxtWyEPXZ"
static int take_value(CompositorOptions *o, int c, const char *arg, char *err, size_t errlen)
{
    if (c == 'f' || c == 't')
        return take_name(o, c, arg, err, errlen);
    if (c == 's' || c == 'E')
        return take_three(o, c, arg, err, errlen);
    return take_number(o, c, arg, err, errlen);
}

/* What the options ask for together must make sense. */
static int check_combination(const CompositorOptions *o, char *err, size_t errlen)
{
    if (!o->bands_path)
        return fail(err, errlen, "--bands FILE is required (tablegen's bands.csv)");
    if (!o->png && !o->exr && !o->weights && !o->gamut && !o->rain_out)
        return fail(err, errlen, "nothing to write: give --png, --exr, --rain-out, --weights or --gamut");
    if (o->grey && o->ninputs)
        return fail(err, errlen, "--grey replaces the band images: give one or the other");
    if (o->grey && !o->compose)
        return fail(err, errlen, "--grey needs --compose (tablegen's compose.csv)");
    if (!o->compose && !(o->sun[0] == o->sun[1] && o->sun[1] == o->sun[2]))
        return fail(err, errlen, "a coloured --sun needs --compose (its spectrum comes from the bases there)");
    int sun = strcmp(o->illuminant, "sun") == 0;
    if (sun && (!o->has_sun_elevation || !o->atmosphere))
        return fail(err, errlen, "--illuminant sun needs --sun-elevation DEG and --atmosphere FILE (the table set's "
                    "atmosphere.csv)");
    if (!sun && (o->has_sun_elevation || o->atmosphere))
        return fail(err, errlen, "--sun-elevation and --atmosphere are for --illuminant sun");
    if (o->supersample > 1 && !o->base)
        return fail(err, errlen, "--supersample needs --base (the scene at the rain passes' size)");
    if (o->grey_phi && !o->grey)
        return fail(err, errlen, "--grey-phi is the grey pass's phi variant: it needs --grey");
    if (o->grey_phi_water && !(o->grey_water && o->grey_phi))
        return fail(err, errlen, "--grey-phi-water needs --grey-water and --grey-phi");
    if (o->grey_water && o->grey_phi && !o->grey_phi_water)
        return fail(err, errlen, "--grey-phi with --grey-water needs --grey-phi-water (the phi of the water's light)");
    if (o->grey_fine && !o->grey)
        return fail(err, errlen, "--grey-fine is the grey pass's fine variant: it needs --grey");
    if (!o->grey_fine_water != !(o->grey_water && o->grey_fine))
        return fail(err, errlen, "--grey-fine-water goes with --grey-water and --grey-fine, and they with it");
    if (o->droplet_phi && !o->grey_phi)
        return fail(err, errlen, "--droplet-phi goes with --grey-phi");
    if (o->grey_water && (!o->grey || o->water_cos < 0))
        return fail(err, errlen, "--grey-water needs --grey and --water-cos");
    if (o->working_gamma != 1.0 && (o->grey || o->ninputs) && !o->base)
        return fail(err, errlen, "--gamma other than 1 needs --base (the scene pass is not taken back through it)");
    if (!o->light_probe != !o->light_base)
        return fail(err, errlen, "--light-probe and --light-base go together (the probe minus the scene at its size)");
    if (o->light_tint && !o->light_probe)
        return fail(err, errlen, "--light-tint needs --light-probe and --light-base (its base)");
    if (o->bows && !(o->light_probe && o->grey))
        return fail(err, errlen, "--bows needs --light-probe and --grey (the azimuth and the angle of the rain's pixels)");
    if (o->sp_bands && (o->grey || !o->orientation))
        return fail(err, errlen, "--sp-bands goes with band images and needs --orientation (a grey pass: the bow's "
                    "direction)");
    if ((o->orientation || o->orientation_water) && !o->sp_bands)
        return fail(err, errlen, "--orientation is for --sp-bands (the grey pass gives its own direction)");
    if (o->orientation_water && !o->orientation)
        return fail(err, errlen, "--orientation-water needs --orientation");
    if (o->stokes && !o->exr)
        return fail(err, errlen, "--stokes needs --exr (the Stokes images are channels of the EXR)");
    if (o->rain_only && !o->grey && !o->ninputs)
        return fail(err, errlen, "--rain-only needs rain: --grey or band images");
    return CLI_RUN;
}

/* The long options, each with its getopt letter. */
static const struct option cli_options[] = {
    { "bands", required_argument, NULL, 'b' }, { "png", required_argument, NULL, 'p' },
    { "exr", required_argument, NULL, 'e' },   { "illuminant", required_argument, NULL, 'i' },
    { "exposure", required_argument, NULL, 'x' }, { "xyz", no_argument, NULL, 'z' },
    { "repair", no_argument, NULL, 'r' },      { "cmf", required_argument, NULL, 'c' },
    { "d65", required_argument, NULL, 'd' },   { "quiet", no_argument, NULL, 'q' },
    { "help", no_argument, NULL, 'h' },        { "weights", required_argument, NULL, 'w' },
    { "gamut", required_argument, NULL, 'g' }, { "scene", required_argument, NULL, 'S' },
    { "base", required_argument, NULL, 'B' },  { "grey", required_argument, NULL, 'G' },
    { "droplet", required_argument, NULL, 'D' }, { "compose", required_argument, NULL, 'C' },
    { "sun", required_argument, NULL, 's' },   { "supersample", required_argument, NULL, 'n' },
    { "rain-only", no_argument, NULL, 'o' },   { "rain-out", required_argument, NULL, 'R' },
    { "footprint", required_argument, NULL, 'f' }, { "tonemap", required_argument, NULL, 't' },
    { "grey-water", required_argument, NULL, 'H' }, { "water-cos", required_argument, NULL, 'W' },
    { "gamma", required_argument, NULL, 'y' }, { "pass-encoding", required_argument, NULL, 'E' },
    { "light-probe", required_argument, NULL, 'L' }, { "light-base", required_argument, NULL, 'K' },
    { "light-tint", required_argument, NULL, 'k' }, { "mesh-camera", no_argument, NULL, 'm' },
    { "bows", required_argument, NULL, 'V' },
    { "polarizer", required_argument, NULL, 'P' }, { "extinction", required_argument, NULL, 'X' },
    { "stokes", no_argument, NULL, 'Q' },      { "sp-bands", no_argument, NULL, 'A' },
    { "orientation", required_argument, NULL, 'O' }, { "orientation-water", required_argument, NULL, 'U' },
    { "grey-phi", required_argument, NULL, 'F' }, { "grey-phi-water", required_argument, NULL, 'I' },
    { "droplet-phi", required_argument, NULL, 'J' },
    { "grey-fine", required_argument, NULL, 'N' }, { "grey-fine-water", required_argument, NULL, 'Y' },
    { "sun-elevation", required_argument, NULL, 'Z' }, { "atmosphere", required_argument, NULL, 'M' },
    { "reads", required_argument, NULL, 'T' }, { "povray-version", required_argument, NULL, 'v' },
    { NULL, 0, NULL, 0 },
};

/* The defaults, where they are not 0 or NULL. */
static void cli_defaults(CompositorOptions *o)
{
    memset(o, 0, sizeof *o);
    static char cmf[HOME_PATH_MAX + 64], d65[HOME_PATH_MAX + 64];
    o->cmf_path = home_data_file("cie1931_2deg_1nm.csv", cmf, sizeof cmf);
    o->d65_path = home_data_file("cie_d65_1nm.csv", d65, sizeof d65);
    o->illuminant = "d65";
    o->sun[0] = o->sun[1] = o->sun[2] = 1.0;
    o->supersample = 1;
    o->water_cos = -1;
    o->working_gamma = 1.0;
    o->gain_factor = 1.0;
    o->alpha_ref_deg = -1.0;
    o->alpha_sign = 1.0;
}

/* The options that name a file (or a text): into o; 0 when c is none of them. */
static int take_path(CompositorOptions *o, int c, const char *arg)
{
    switch (c) {
    case 'b': o->bands_path = arg; break;
    case 'p': o->png = arg; break;
    case 'e': o->exr = arg; break;
    case 'i': o->illuminant = arg; break;
    case 'c': o->cmf_path = arg; break;
    case 'd': o->d65_path = arg; break;
    case 'w': o->weights = arg; break;
    case 'T': o->reads = arg; break;
    case 'g': o->gamut = arg; break;
    case 'S': o->scene = arg; break;
    case 'B': o->base = arg; break;
    case 'G': o->grey = arg; break;
    case 'H': o->grey_water = arg; break;
    case 'D': o->droplet = arg; break;
    case 'C': o->compose = arg; break;
    case 'R': o->rain_out = arg; break;
    case 'L': o->light_probe = arg; break;
    case 'K': o->light_base = arg; break;
    case 'k': o->light_tint = arg; break;
    case 'v': o->povray_version = arg; break;
    case 'V': o->bows = arg; break;
    case 'O': o->orientation = arg; break;
    case 'U': o->orientation_water = arg; break;
    case 'F': o->grey_phi = arg; break;
    case 'N': o->grey_fine = arg; break;
    case 'Y': o->grey_fine_water = arg; break;
    case 'I': o->grey_phi_water = arg; break;
    case 'J': o->droplet_phi = arg; break;
    case 'M': o->atmosphere = arg; break;
    default: return 0;
    }
    return 1;
}

/* The options without a value: into o; 0 when c is none of them. */
static int take_flag(CompositorOptions *o, int c)
{
    switch (c) {
    case 'z': o->xyz_out = 1; break;
    case 'r': o->repair = 1; break;
    case 'q': o->quiet = 1; break;
    case 'o': o->rain_only = 1; break;
    case 'm': o->mesh_camera = 1; break;
    case 'Q': o->stokes = 1; break;
    case 'A': o->sp_bands = 1; break;
    default: return 0;
    }
    return 1;
}

int cli_parse(CompositorOptions *o, int argc, char **argv, char *err, size_t errlen)
{
    cli_defaults(o);
    opterr = 0;
    optind = 0; /* GNU getopt: 0 re-initializes fully, so the parser can run again */
    int c;
    while ((c = getopt_long(argc, argv, ":", cli_options, NULL)) != -1) {
        if (c == 'h')
            return CLI_HELP;
        if (c == ':')
            return fail(err, errlen, "option '%s' needs a value", argv[optind - 1]);
        if (take_path(o, c, optarg) || take_flag(o, c))
            continue;
        if (!c || !strchr(VALUE_OPTIONS, c))
            return fail(err, errlen, "unknown option '%s' (see --help)", argv[optind - 1]);
        if (take_value(o, c, optarg, err, errlen) != CLI_RUN)
            return CLI_BAD;
    }
    o->inputs = argv + optind;
    o->ninputs = argc - optind;
    return check_combination(o, err, errlen);
}

int cli_band_arg(const char *arg, char *path, size_t len, int *channel)
{
    const char *colon = strrchr(arg, ':');
    size_t n = strlen(arg);
    *channel = 0;
    if (colon && colon[1] && strspn(colon + 1, "0123456789") == strlen(colon + 1)) {
        errno = 0;
        long ch = strtol(colon + 1, NULL, 10);
        if (errno || ch > CLI_MAX_CHANNEL)
            return -1;
        *channel = (int)ch;
        n = (size_t)(colon - arg);
    }
    if (n >= len)
        return -1;
    memcpy(path, arg, n);
    path[n] = '\0';
    return 0;
}
