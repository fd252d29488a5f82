/* options.c — getopt_long parsing and range checks for every tablegen option. */
#include "options.h"

#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef IRIS_DATA_DIR
#define IRIS_DATA_DIR "data"
#endif

void options_defaults(TablegenOptions *o)
{
    memset(o, 0, sizeof *o);
    o->lambda_min_nm = 400.0;
    o->lambda_max_nm = 700.0;
    o->step_nm = 15.0;
    o->rays = 400000;
    o->seed = 1;
    o->out_dir = "build/tables";
    o->max_k = 8;
    o->bucket_deg = 0.05;
    o->coarse_factor = 10;
    o->cie_path = IRIS_DATA_DIR "/cie1931_2deg_1nm.csv";
    o->illuminant_path = IRIS_DATA_DIR "/cie_d65_1nm.csv";
}

void options_usage(FILE *f)
{
    fputs("usage: tablegen [options]\n"
          "Writes spectral droplet phase-function tables (CSV, POV-Ray includes, df3 maps).\n"
          "\n"
          "  --lambda-min NM     first band centre, nm (400)\n"
          "  --lambda-max NM     last band centre at most, nm (700)\n"
          "  --step NM           band spacing and width, nm (15)\n"
          "  --band NM           one band only, centred at NM (width --step)\n"
          "  --rays N            rays per band, 1..1e10 (400000)\n"
          "  --seed S            jitter seed, unsigned integer (1)\n"
          "  --out DIR           output folder (build/tables)\n"
          "  --orders K          internal reflections tabulated one by one, 2..64 (8);\n"
          "                      higher orders are traced too and summed in 'tail'\n"
          "  --bucket-deg D      bin width across the bows 125-145 deg, degrees (0.05)\n"
          "  --coarse-factor C   bins elsewhere are C times wider (10)\n"
          "  --threads T         worker threads, 1..256 (one per core)\n"
          "  --cie FILE          CIE CMF table bounding the bands (" IRIS_DATA_DIR "/cie1931_2deg_1nm.csv)\n"
          "  --illuminant FILE   illuminant for the RGB -> spectrum bases (" IRIS_DATA_DIR "/cie_d65_1nm.csv)\n"
          "  --noise M           write nothing; estimate the primary-peak noise over M seeds\n"
          "  --ray-paths N       write nothing else; ray_paths.csv (N rays per order through\n"
          "                      the middle band's drop) and ray_angles.csv, for figures\n"
          "  --quiet             no summary on stdout\n"
          "  --help, --version\n"
          "Exit status: 0 done, 1 write failure, 2 bad input.\n",
          f);
}

static int fail(char *err, size_t errlen, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
    return OPTIONS_BAD;
}

/* A finite number filling the whole argument. */
static int parse_real(const char *s, double *v)
{
    char *end;
    errno = 0;
    *v = strtod(s, &end);
    return end != s && *end == '\0' && errno == 0 && isfinite(*v);
}

/* A whole number in [lo, hi]; scientific notation (1e6) is accepted. */
static int parse_whole(const char *s, double lo, double hi, double *v)
{
    return parse_real(s, v) && *v >= lo && *v <= hi && floor(*v) == *v;
}

enum { O_LMIN = 256, O_LMAX, O_STEP, O_BAND, O_RAYS, O_SEED, O_OUT, O_ORDERS,
       O_BUCKET, O_COARSE, O_THREADS, O_CIE, O_ILLUM, O_NOISE, O_PATHS, O_QUIET, O_HELP, O_VERSION };

static const struct option long_opts[] = {
    { "lambda-min", required_argument, NULL, O_LMIN },
    { "lambda-max", required_argument, NULL, O_LMAX },
    { "step", required_argument, NULL, O_STEP },
    { "band", required_argument, NULL, O_BAND },
    { "rays", required_argument, NULL, O_RAYS },
    { "seed", required_argument, NULL, O_SEED },
    { "out", required_argument, NULL, O_OUT },
    { "orders", required_argument, NULL, O_ORDERS },
    { "bucket-deg", required_argument, NULL, O_BUCKET },
    { "coarse-factor", required_argument, NULL, O_COARSE },
    { "threads", required_argument, NULL, O_THREADS },
    { "cie", required_argument, NULL, O_CIE },
    { "illuminant", required_argument, NULL, O_ILLUM },
    { "noise", required_argument, NULL, O_NOISE },
    { "ray-paths", required_argument, NULL, O_PATHS },
    { "quiet", no_argument, NULL, O_QUIET },
    { "help", no_argument, NULL, O_HELP },
    { "version", no_argument, NULL, O_VERSION },
    { NULL, 0, NULL, 0 },
};

static int parse_seed(const char *s, uint64_t *seed)
{
    char *end;
    if (*s < '0' || *s > '9')
        return 0;
    errno = 0;
    unsigned long long v = strtoull(s, &end, 10);
    *seed = (uint64_t)v;
    return *end == '\0' && errno == 0;
}

static int take(TablegenOptions *o, int c, const char *arg, char *err, size_t errlen)
{
    double v;
    switch (c) {
    case O_LMIN:
        if (!parse_real(arg, &o->lambda_min_nm) || o->lambda_min_nm <= 0)
            return fail(err, errlen, "--lambda-min: '%s' is not a positive number of nm", arg);
        break;
    case O_LMAX:
        if (!parse_real(arg, &o->lambda_max_nm) || o->lambda_max_nm <= 0)
            return fail(err, errlen, "--lambda-max: '%s' is not a positive number of nm", arg);
        break;
    case O_STEP:
        if (!parse_real(arg, &o->step_nm) || o->step_nm <= 0)
            return fail(err, errlen, "--step: '%s' is not a positive number of nm", arg);
        break;
    case O_BAND:
        if (!parse_real(arg, &o->band_nm) || o->band_nm <= 0)
            return fail(err, errlen, "--band: '%s' is not a positive number of nm", arg);
        o->single_band = 1;
        break;
    case O_RAYS:
        if (!parse_whole(arg, 1, 1e10, &v))
            return fail(err, errlen, "--rays: '%s' is not a whole number in 1..1e10", arg);
        o->rays = (uint64_t)v;
        break;
    case O_SEED:
        if (!parse_seed(arg, &o->seed))
            return fail(err, errlen, "--seed: '%s' is not an unsigned 64-bit integer", arg);
        break;
    case O_OUT:
        if (!*arg)
            return fail(err, errlen, "--out: empty folder name");
        o->out_dir = arg;
        break;
    case O_ORDERS:
        if (!parse_whole(arg, 2, 64, &v))
            return fail(err, errlen, "--orders: '%s' is not a whole number in 2..64", arg);
        o->max_k = (int)v;
        break;
    case O_BUCKET:
        if (!parse_real(arg, &o->bucket_deg) || o->bucket_deg <= 0 || o->bucket_deg > 1)
            return fail(err, errlen, "--bucket-deg: '%s' is not a number of degrees in (0, 1]", arg);
        break;
    case O_COARSE:
        if (!parse_whole(arg, 1, 100, &v))
            return fail(err, errlen, "--coarse-factor: '%s' is not a whole number in 1..100", arg);
        o->coarse_factor = (int)v;
        break;
    case O_THREADS:
        if (!parse_whole(arg, 1, 256, &v))
            return fail(err, errlen, "--threads: '%s' is not a whole number in 1..256", arg);
        o->threads = (int)v;
        break;
    case O_CIE:
        o->cie_path = arg;
        break;
    case O_ILLUM:
        o->illuminant_path = arg;
        break;
    case O_NOISE:
        if (!parse_whole(arg, 2, 1000, &v))
            return fail(err, errlen, "--noise: '%s' is not a whole number of seeds in 2..1000", arg);
        o->noise_seeds = (int)v;
        break;
    case O_PATHS:
        if (!parse_whole(arg, 1, 10000, &v))
            return fail(err, errlen, "--ray-paths: '%s' is not a whole number of rays in 1..10000", arg);
        o->ray_paths = (int)v;
        break;
    case O_QUIET:
        o->quiet = 1;
        break;
    }
    return OPTIONS_RUN;
}

int options_parse(TablegenOptions *o, int argc, char **argv, char *err, size_t errlen)
{
    options_defaults(o);
    opterr = 0;
    optind = 0; /* GNU getopt: 0 re-initializes fully, so the parser can run again */
    int c;
    while ((c = getopt_long(argc, argv, ":", long_opts, NULL)) != -1) {
        if (c == O_HELP)
            return OPTIONS_HELP;
        if (c == O_VERSION)
            return OPTIONS_VERSION;
        if (c == ':')
            return fail(err, errlen, "option '%s' needs a value", argv[optind - 1]);
        if (c == '?')
            return fail(err, errlen, "unknown option '%s' (see --help)", argv[optind - 1]);
        if (take(o, c, optarg, err, errlen) != OPTIONS_RUN)
            return OPTIONS_BAD;
    }
    if (optind < argc)
        return fail(err, errlen, "unexpected argument '%s' (see --help)", argv[optind]);
    if (o->single_band)
        o->lambda_min_nm = o->lambda_max_nm = o->band_nm;
    if (o->lambda_min_nm > o->lambda_max_nm)
        return fail(err, errlen, "--lambda-min %g is greater than --lambda-max %g",
                    o->lambda_min_nm, o->lambda_max_nm);
    return OPTIONS_RUN;
}
