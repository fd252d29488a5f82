/* opt.c — Iris's settings table (opt.h) and what is made from it: the values' checks
 * (opt_set), iris --help, the Makefile's variables and iris arguments, and the README's
 * table. A setting is added here once; every list of settings comes from opt_table. */
#define _POSIX_C_SOURCE 200809L
#include "opt.h"

#include "../common/defaults.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#define OPT_ROW(id, nm, var, pv, ty, lo, hi, ch, df, mdf, un, hl) \
    [id] = {.name = nm, .make_var = var, .pov = pv, .type = ty, .min = lo, .max = hi, .choices = ch, \
            .def = df, .make_def = mdf, .help = hl, .unit = un}

const opt_spec opt_table[OPT_COUNT] = {
    OPT_ROW(OPT_SCENE, "scene", "SCENE", "+I", OPT_PATH, 0, 0, NULL, "", "scenes/rainbow.pov", NULL,
            "the scene: any .pov file, or the name of a scene in scenes/ (e.g. fogbow)"),
    OPT_ROW(OPT_WIDTH, "width", "W", "+W", OPT_INT, 1, 16384, NULL, "160", "640", "pixels",
            "the image's width, pixels (iris: POV-Ray's, its povray.ini's or else 160)"),
    OPT_ROW(OPT_HEIGHT, "height", "H", "+H", OPT_INT, 1, 16384, NULL, "120", "480", "pixels",
            "the image's height, pixels (iris: POV-Ray's, its povray.ini's or else 120)"),
    OPT_ROW(OPT_ANTIALIAS, "antialias", "AA", "+A", OPT_NUM, 0, 3, NULL, "0", "0.3", NULL,
            "the scene pass's anti-aliasing threshold, 0 = off: iris's default POV-Ray's (off; +A alone "
            "0.3, +AM/+R as given, else method 1, depth 3); --antialias (make's AA) also +AM2 +R2 unless "
            "+AM/+R are given"),
    OPT_ROW(OPT_OUT, "out", "OUT", "+O", OPT_PATH, 0, 0, NULL, "", "out", NULL,
            "the output folder: iris's default POV-Ray's, the scene's folder; make render's out/ "
            "(+Oname.png: NAME in the current folder, +Ofolder/: the folder, as POV-Ray reads +O)"),
    OPT_ROW(OPT_NAME, "name", "NAME", NULL, OPT_TEXT, 0, 0, NULL, "", NULL, NULL,
            "the output's name, OUT/NAME.png and .exr beside it; an animation's frames OUT/NAMEnn.png "
            "(the number as wide as the last frame's, as POV-Ray) (default: the scene's file name)"),
    OPT_ROW(OPT_DECLARES, "declares", "DECLARES", NULL, OPT_ARGS, 0, 0, NULL, "", NULL, NULL,
            "make only: more POV-Ray options for every pass, split into words "
            "(Declare=Rain=2, +KFI1 +KFF24); on iris's command line they are plain arguments"),
    OPT_ROW(OPT_MODE, "mode", "MODE", NULL, OPT_ENUM, 0, 0, "fast|bands", "fast", NULL, NULL,
            "fast: one grey rain pass, each band's phase function applied by the compositor; "
            "bands: one POV-Ray pass per PACK bands (the reference)"),
    OPT_ROW(OPT_STEP, "step", "STEP", NULL, OPT_NUM, 1, 60, NULL, IRIS_STEP_NM_TEXT, NULL, "nm",
            "the bands' spacing, nm"),
    OPT_ROW(OPT_PACK, "pack", "PACK", NULL, OPT_INT, 1, 3, NULL, "3", NULL, "bands per pass",
            "bands per POV-Ray pass in MODE=bands"),
    OPT_ROW(OPT_EV, "ev", "EV", NULL, OPT_NUM, -20, 20, NULL, "0", NULL, "stops",
            "exposure, stops"),
    OPT_ROW(OPT_TONEMAP, "tonemap", "TONEMAP", NULL, OPT_ENUM, 0, 0, "filmic|clip", "filmic", NULL, NULL,
            "the PNG's tone curve: filmic rolls highlights off and keeps hues, clip clips "
            "(the EXR stays linear)"),
    OPT_ROW(OPT_ILLUMINANT, "illuminant", "ILLUMINANT", NULL, OPT_TEXT, 0, 0, NULL, "d65", NULL, NULL,
            "the sunlight's spectrum: d65, e, a CSV file, or sun: the direct sun at the scene's sun "
            "elevation through the table set's air, its colour on the surfaces and its spectrum in the rain "
            "(a scene's own Iris_Sunlight does this whatever ILLUMINANT says)"),
    OPT_ROW(OPT_SS, "ss", "SS", NULL, OPT_INT, 1, 8, NULL, "1", NULL, "samples per pixel along each axis",
            "rain passes' samples per pixel along each axis"),
    OPT_ROW(OPT_POLARIZER, "polarizer", "POLARIZER", NULL, OPT_NUM, -360, 360, NULL, "", NULL, "deg",
            "a linear polarizer on the camera, its axis deg counter-clockwise from the image's "
            "horizontal (default: the scene's Iris_Polarizer, else none)"),
    OPT_ROW(OPT_EXTINCTION, "extinction", "EXTINCTION", NULL, OPT_NUM, 0, 1, NULL, "0", NULL, NULL,
            "the polarizer's leak: the light across its axis it passes, relative to along it (0: ideal)"),
    OPT_ROW(OPT_STOKES, "stokes", "STOKES", NULL, OPT_BOOL, 0, 0, NULL, "0", NULL, NULL,
            "1: the EXR also holds the Stokes images S0, S1, S2 per channel and the degree of polarization"),
    OPT_ROW(OPT_RAIN_ONLY, "rain-only", "RAIN_ONLY", NULL, OPT_BOOL, 0, 0, NULL, "0", NULL, NULL,
            "1: the rain's light alone, without the scene"),
    OPT_ROW(OPT_RAIN_OUT, "rain-out", "RAIN_OUT", NULL, OPT_BOOL, 0, 0, NULL, "0", NULL, NULL,
            "1: also the rain's light per band, rain.exr in the band folder"),
    OPT_ROW(OPT_FOOTPRINT, "footprint", "FOOTPRINT", NULL, OPT_ENUM, 0, 0, "pixel|point|df3", "pixel", NULL,
            NULL,
            "MODE=fast: pixel averages the phase function over the angles a pixel spans, point "
            "takes it at the pixel's centre, df3 reads the df3 tables as MODE=bands does"),
    OPT_ROW(OPT_TABLES, "tables", "TABLES", NULL, OPT_PATH, 0, 0, NULL, "", NULL, NULL,
            "the table set (default: the scene's sidecar SCENE.tables, else the default set, made in "
            "the cache at another STEP)"),
    OPT_ROW(OPT_JOBS, "jobs", "JOBS", NULL, OPT_INT, 1, 256, NULL, "", NULL, "parallel renders",
            "POV-Ray passes run at once (default: the cores; also -j N)"),
    OPT_ROW(OPT_BANDS_DIR, "bands-dir", "BANDS", NULL, OPT_PATH, 0, 0, NULL, "", NULL, NULL,
            "where the passes are kept (default: CACHE_DIR's bands/)"),
    OPT_ROW(OPT_CACHE_DIR, "cache-dir", "CACHE_DIR", NULL, OPT_PATH, 0, 0, NULL, "", NULL, NULL,
            "where passes and table sets are kept (default: a checkout's build/; installed, "
            "$XDG_CACHE_HOME/iris, else ~/.cache/iris)"),
    OPT_ROW(OPT_CACHE_MAX, "cache-max", "CACHE_MAX", NULL, OPT_NUM, 0, 1e9, NULL, "4096", NULL, "MiB",
            "the cache's cap, MiB: after a render the band folders and table sets used least recently go "
            "until it fits, never one a running render holds; 0: no cap"),
    OPT_ROW(OPT_REPORT, "report", "REPORT", NULL, OPT_PATH, 0, 0, NULL, "", NULL, NULL,
            "a file for the render's plan as JSON, as --plan-json prints it (every pass, whether it "
            "renders and why, to_render: how many do), written as the render starts: for scripts"),
    OPT_ROW(OPT_FRAMES, "frames", "FRAMES", NULL, OPT_TEXT, 0, 0, NULL, "", NULL, NULL,
            "an animation's frames: A-B, or N for 1-N (POV-Ray's +KFI/+KFF)"),
    OPT_ROW(OPT_CLOCK, "clock", "CLOCK", NULL, OPT_TEXT, 0, 0, NULL, "", NULL, NULL,
            "C0-C1: the clock at the first and last frame (+KI/+KF; default 0-1)"),
    OPT_ROW(OPT_SUBSET, "subset", "SUBSET", NULL, OPT_TEXT, 0, 0, NULL, "", NULL, NULL,
            "A-B: render only these frames of the animation (+SF/+EF)"),
    OPT_ROW(OPT_CYCLIC, "cyclic", "CYCLIC", NULL, OPT_BOOL, 0, 0, NULL, "0", NULL, NULL,
            "1: a cyclic animation (+KC: the last frame's clock is one step short of C1)"),
    OPT_ROW(OPT_FARM, "farm", "FARM", NULL, OPT_ENUM, 0, 0, "local|slurm", "local", NULL, NULL,
            "where the passes run: local, or slurm (Slurm job arrays)"),
    OPT_ROW(OPT_FARM_OPTS, "farm-opts", "FARM_OPTS", NULL, OPT_TEXT, 0, 0, NULL, "", NULL, NULL,
            "more sbatch options for FARM=slurm"),
    OPT_ROW(OPT_MOVIE, "movie", "MOVIE", NULL, OPT_BOOL, 0, 0, NULL, "0", NULL, NULL,
            "1: also encode an animation's frames as an MP4 (needs ffmpeg)"),
    OPT_ROW(OPT_FPS, "fps", "FPS", NULL, OPT_NUM, 1, 240, NULL, "24", NULL, "frames per second",
            "the movie's frame rate, frames per second"),
};

#ifndef IRIS_VERSION
#define IRIS_VERSION "unknown"
#endif
const char opt_version[] = IRIS_VERSION;

const opt_flag_spec opt_flags[FLAG_COUNT] = {
    [FLAG_HELP] = {"--help", "-h", "this help"},
    [FLAG_VERSION] = {"--version", NULL, "iris's version, and POV-Ray's it runs"},
    [FLAG_EXPLAIN] = {"--explain", NULL, "say which passes would render and why, and render nothing"},
    [FLAG_PLAN_JSON] = {"--plan-json", NULL, "print the plan (passes, frames) as JSON, and render nothing"},
    [FLAG_CACHE] = {"--cache", NULL, "show the cache: its folder, each band folder and table set, their sizes, the cap"},
    [FLAG_CACHE_CLEAN] = {"--cache-clean", NULL, "empty the cache of everything no running render holds"},
    [FLAG_LIBRARY_PATH] = {"--library-path", NULL,
                           "print the Library_Path= lines plain povray needs to find iris.inc and its tables"},
    [FLAG_MAN] = {"--man", NULL, "print this manual page (roff)"},
    [FLAG_MAKE_VARS] = {"--make-vars", NULL, "the Makefile's block of settings"},
    [FLAG_MAKE_ARGS] = {"--make-args", NULL, "the Makefile's arguments to iris"},
    [FLAG_README_TABLE] = {"--readme-table", NULL, "the README's table of settings"},
};

int opt_find_flag(const char *w)
{
    for (int i = 0; i < FLAG_COUNT; i++)
        if (!strcmp(w, opt_flags[i].name) || (opt_flags[i].alias && !strcmp(w, opt_flags[i].alias)))
            return i;
    return -1;
}

const opt_pov_spec opt_pov_table[] = {
    {"read", "+I +W +H +A/-A +O", "the scene, the size, the scene pass's anti-aliasing and the output (settings of their own)"},
    {"read", "+L", "library folders: POV-Ray's includes are looked for there in every pass"},
    {"read", "Declare=", "passed on to every pass, in order"},
    {"read", "+KFI +KFF +KI +KF +SF +EF +KC", "an animation's frames, clock, subset and cycle"},
    {"refused", "+SR +ER +SC +EC", "a part of the image cannot be composited"},
    {"refused", "+F other than +FN, +FE", "iris writes OUT/NAME.png and .exr itself"},
    {"refused", "+O-", "iris writes files, not standard output"},
    {"dropped", "+D +P +V +G...", "display, pause, verbosity and the console streams are iris's own"},
    {"passed on", "any other", "to each POV-Ray pass, in order, as given"},
};
const int opt_pov_count = sizeof opt_pov_table / sizeof *opt_pov_table;

static char *opt_dup(const char *s)
{
    char *d = strdup(s);
    if (!d) {
        fputs("iris: out of memory\n", stderr);
        exit(1);
    }
    return d;
}

void opt_defaults(opt_values *v)
{
    for (int i = 0; i < OPT_COUNT; i++) {
        v->text[i] = opt_dup(opt_table[i].def);
        v->num[i] = opt_table[i].type == OPT_INT || opt_table[i].type == OPT_NUM || opt_table[i].type == OPT_BOOL
                        ? atof(opt_table[i].def)
                        : 0;
        v->given[i] = 0;
    }
}

void opt_free(opt_values *v)
{
    for (int i = 0; i < OPT_COUNT; i++) {
        free(v->text[i]);
        v->text[i] = NULL;
    }
}

/* Equal, case aside and with '-' and '_' the same. */
static int opt_key_eq(const char *a, const char *b)
{
    for (; *a && *b; a++, b++) {
        int x = *a == '_' ? '-' : tolower((unsigned char)*a), y = *b == '_' ? '-' : tolower((unsigned char)*b);
        if (x != y)
            return 0;
    }
    return *a == *b;
}

int opt_find(const char *name)
{
    if (!name)
        return -1;
    int ini = strncasecmp(name, "Iris_", 5) == 0;
    for (int i = 0; i < OPT_COUNT; i++)
        if (ini ? opt_key_eq(name + 5, opt_table[i].name) : strcmp(name, opt_table[i].name) == 0)
            return i;
    return -1;
}

int opt_parse_bool(const char *text)
{
    static const char *const yes[] = {"1", "on", "true", "yes"}, *const no[] = {"0", "off", "false", "no"};
    for (int i = 0; i < 4; i++) {
        if (strcasecmp(text, yes[i]) == 0)
            return 1;
        if (strcasecmp(text, no[i]) == 0)
            return 0;
    }
    return -1;
}

/* "MODE (--mode)", "W (--width, +W)": how a message names setting id. */
static void opt_label(int id, char *buf, size_t n)
{
    const opt_spec *s = &opt_table[id];
    const char *pov = s->pov ? s->pov : "";
    if (s->make_var)
        snprintf(buf, n, "%s (--%s%s%s)", s->make_var, s->name, *pov ? ", " : "", pov);
    else
        snprintf(buf, n, "--%s%s%s%s", s->name, *pov ? " (" : "", pov, *pov ? ")" : "");
}

static int opt_fail(char *err, size_t errlen, int id, const char *fmt, ...) __attribute__((format(printf, 4, 5)));
static int opt_fail(char *err, size_t errlen, int id, const char *fmt, ...)
{
    if (!err || !errlen)
        return -1;
    char label[96];
    opt_label(id, label, sizeof label);
    int k = snprintf(err, errlen, "%s ", label);
    size_t off = k < 0 ? 0 : (size_t)k < errlen ? (size_t)k : errlen - 1;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err + off, errlen - off, fmt, ap);
    va_end(ap);
    return -1;
}

/* " (pixels)" or "" */
static void opt_unit(int id, char *buf, size_t n)
{
    const char *u = opt_table[id].unit;
    snprintf(buf, n, " (%s)", u ? u : "");
    if (!u)
        buf[0] = '\0';
}

/* A decimal number, whole text: [-+]digits[.digits][e[-+]digits] (no inf, nan or hex). */
static int opt_is_number(const char *s, int whole)
{
    int digits = 0;
    if (*s == '-' || *s == '+')
        s++;
    while (*s >= '0' && *s <= '9')
        s++, digits++;
    if (!whole && *s == '.') {
        s++;
        while (*s >= '0' && *s <= '9')
            s++, digits++;
    }
    if (!digits)
        return 0;
    if (!whole && (*s == 'e' || *s == 'E')) {
        s++;
        if (*s == '-' || *s == '+')
            s++;
        if (!(*s >= '0' && *s <= '9'))
            return 0;
        while (*s >= '0' && *s <= '9')
            s++;
    }
    return *s == '\0';
}

static int opt_check_number(int id, const char *text, double *out, char *err, size_t errlen)
{
    const opt_spec *s = &opt_table[id];
    int whole = s->type == OPT_INT;
    char unit[64];
    opt_unit(id, unit, sizeof unit);
    errno = 0;
    double x = opt_is_number(text, whole) ? strtod(text, NULL) : NAN;
    if (errno || !isfinite(x) || x < s->min || x > s->max)
        return opt_fail(err, errlen, id, "must be %s %g..%g%s, not '%s'", whole ? "a whole number" : "a number",
                        s->min, s->max, unit, text);
    *out = x;
    return 0;
}

/* "fast or bands", "pixel, point or df3" */
static void opt_choices_text(const char *choices, char *buf, size_t n)
{
    size_t len = 0, k = 0, count = 1;
    for (const char *c = choices; *c; c++)
        count += *c == '|';
    buf[0] = '\0';
    for (const char *c = choices; *c && len + 8 < n; k++) {
        size_t w = strcspn(c, "|");
        const char *sep = k == 0 ? "" : k + 1 == count ? " or " : ", ";
        len += (size_t)snprintf(buf + len, n - len, "%s%.*s", sep, (int)w, c);
        c += w + (c[w] == '|');
    }
}

/* The choice text names (any case), as the table spells it; NULL when none. */
static const char *opt_choice(const char *choices, const char *text, size_t *len)
{
    for (const char *c = choices; *c;) {
        size_t w = strcspn(c, "|");
        if (w == strlen(text) && strncasecmp(c, text, w) == 0) {
            *len = w;
            return c;
        }
        c += w + (c[w] == '|');
    }
    return NULL;
}

static void opt_store(opt_values *v, int id, char *text, double num)
{
    free(v->text[id]);
    v->text[id] = text;
    v->num[id] = num;
    v->given[id] = 1;
}

static int opt_set_enum(opt_values *v, int id, const char *text, char *err, size_t errlen)
{
    size_t len = 0;
    const char *c = opt_choice(opt_table[id].choices, text, &len);
    if (!c) {
        char list[128];
        opt_choices_text(opt_table[id].choices, list, sizeof list);
        return opt_fail(err, errlen, id, "must be %s, not '%s'", list, text);
    }
    char *t = opt_dup(c);
    t[len] = '\0';
    opt_store(v, id, t, 0);
    return 0;
}

static int opt_set_text(opt_values *v, int id, const char *text, char *err, size_t errlen)
{
    const opt_spec *s = &opt_table[id];
    if (s->type != OPT_ARGS && strpbrk(text, "\n\r"))
        return opt_fail(err, errlen, id, "has a line break in it; %s",
                        s->type == OPT_PATH ? "rename the file or its folder" : "give it on one line");
    if (!*text && *s->def)
        return opt_fail(err, errlen, id, "must not be empty (its default is '%s')", s->def);
    if (id == OPT_NAME && (strchr(text, '/') || !strcmp(text, ".") || !strcmp(text, "..")))
        return opt_fail(err, errlen, id, "must be a file name for the output, without a folder, not '%s'", text);
    opt_store(v, id, opt_dup(text), 0);
    return 0;
}

int opt_set(opt_values *v, int id, const char *text, char *err, size_t errlen)
{
    if (id < 0 || id >= OPT_COUNT || !text) {
        if (err && errlen)
            snprintf(err, errlen, "no such setting");
        return -1;
    }
    const opt_spec *s = &opt_table[id];
    double x = 0;
    if (!*text && !*s->def && s->type != OPT_TEXT && s->type != OPT_PATH && s->type != OPT_ARGS) {
        opt_store(v, id, opt_dup(""), 0); /* unset: whoever uses it picks (JOBS: the cores) */
        return 0;
    }
    switch (s->type) {
    case OPT_INT:
    case OPT_NUM:
        if (opt_check_number(id, text, &x, err, errlen))
            return -1;
        opt_store(v, id, opt_dup(text), x);
        return 0;
    case OPT_BOOL: {
        int b = opt_parse_bool(text);
        if (b < 0)
            return opt_fail(err, errlen, id, "must be 0 or 1 (or on/off, true/false, yes/no), not '%s'", text);
        opt_store(v, id, opt_dup(b ? "1" : "0"), b);
        return 0;
    }
    case OPT_ENUM:
        return opt_set_enum(v, id, text, err, errlen);
    default:
        return opt_set_text(v, id, text, err, errlen);
    }
}

/* ---- the lists made from the table ---- */

static const char *opt_make_default(int id)
{
    return opt_table[id].make_def ? opt_table[id].make_def : opt_table[id].def;
}

/* "int 1..16384", "fast|bands", "0|1", "path" */
static void opt_type_text(int id, char *buf, size_t n)
{
    const opt_spec *s = &opt_table[id];
    switch (s->type) {
    case OPT_INT: snprintf(buf, n, "int %g..%g", s->min, s->max); break;
    case OPT_NUM: snprintf(buf, n, "num %g..%g", s->min, s->max); break;
    case OPT_ENUM: snprintf(buf, n, "%s", s->choices); break;
    case OPT_BOOL: snprintf(buf, n, "0|1"); break;
    case OPT_TEXT: snprintf(buf, n, "text"); break;
    case OPT_PATH: snprintf(buf, n, "path"); break;
    case OPT_ARGS: snprintf(buf, n, "words"); break;
    }
}

void opt_print_help(FILE *f)
{
    fputs("usage: iris +Iscene.pov +W640 +H480 +A0.3 +Oout/scene.png [Declare=...] [file.ini] [--option=value]...\n"
          "       iris scene.pov [POV-Ray options] [file.ini[Section]] [--option=value]...\n"
          "Renders a POV-Ray scene with Iris's spectral rain and composites it: OUT/NAME.png and .exr.\n"
          "POV-Ray's options (+X/-X switches, Key=Value, INI files) are read as POV-Ray reads them, the\n"
          "last one given winning:\n",
          f);
    for (int i = 0; i < opt_pov_count; i++)
        fprintf(f, "  %-9s %-31s %s\n", opt_pov_table[i].what, opt_pov_table[i].opts, opt_pov_table[i].why);
    fputs("\n", f);
    for (int i = 0; i < FLAG_COUNT; i++) {
        char names[64];
        snprintf(names, sizeof names, "%s%s%s", opt_flags[i].name, opt_flags[i].alias ? ", " : "",
                 opt_flags[i].alias ? opt_flags[i].alias : "");
        fprintf(f, "  %-16s %s\n", names, opt_flags[i].help);
    }
    fputs("  -j N             as --jobs N (also -jN)\n"
          "\n"
          "Settings: --name=value or --name value (a 0|1 one alone means 1); in an INI file\n"
          "Iris_Name=value (any case, '-' written '_'); make render VAR=value.\n",
          f);
    fprintf(f, "  %-14s %-16s %-7s %s [make]\n", "option", "type", "default", "what");
    for (int i = 0; i < OPT_COUNT; i++) {
        const opt_spec *s = &opt_table[i];
        char opt[64], type[64], def[64];
        snprintf(opt, sizeof opt, "--%s", s->name);
        opt_type_text(i, type, sizeof type);
        snprintf(def, sizeof def, "%s", *s->def ? s->def : "-");
        fprintf(f, "  %-14s %-16s %-7s %s", opt, type, def, s->help);
        if (s->pov && !strstr(s->help, s->pov))
            fprintf(f, " (%s)", s->pov);
        if (s->make_var)
            fprintf(f, " [%s]", s->make_var);
        fputc('\n', f);
    }
}

void opt_print_make_vars(FILE *f)
{
    for (int i = 0; i < OPT_COUNT; i++) {
        const char *d = opt_make_default(i);
        if (opt_table[i].make_var)
            fprintf(f, "%s ?=%s%s\n", opt_table[i].make_var, *d ? " " : "", d);
    }
}

/* Every variable reaches iris through the environment, unexpanded ($(value): make
 * expands nothing of it) and as one argument ("$$IRIS_ARG_..." in the recipe's shell,
 * whose expansion runs nothing), so no character in a setting can run a command or change
 * another setting. DECLARES is split into words by iris itself (--declares). */
void opt_print_make_args(FILE *f)
{
    /* the variables themselves not exported (make would expand a command line's value to
     * put it in the recipe's environment: its $(shell ...) would run) */
    fputs("unexport", f);
    for (int i = 0; i < OPT_COUNT; i++)
        if (opt_table[i].make_var)
            fprintf(f, " %s", opt_table[i].make_var);
    fputs("\n", f);
    for (int i = 0; i < OPT_COUNT; i++)
        if (opt_table[i].make_var)
            fprintf(f, "export IRIS_ARG_%s := $(value %s)\n", opt_table[i].make_var, opt_table[i].make_var);
    fputs("IRIS_ARGS = \\\n", f);
    for (int i = 0; i < OPT_COUNT; i++) {
        const opt_spec *s = &opt_table[i];
        if (s->make_var && i != OPT_DECLARES)
            fprintf(f, "\t--%s=\"$$IRIS_ARG_%s\" \\\n", s->name, s->make_var);
    }
    /* last, as its words came before: they may set what the others set */
    fprintf(f, "\t--%s=\"$$IRIS_ARG_%s\"\n", opt_table[OPT_DECLARES].name, opt_table[OPT_DECLARES].make_var);
}

/* A Markdown cell: TEXT with '|' escaped, in backticks when code. */
static void opt_cell(FILE *f, const char *text, int code)
{
    fputs(" ", f);
    if (code && *text)
        fputc('`', f);
    for (const char *c = text; *c; c++) {
        if (*c == '|')
            fputc('\\', f);
        fputc(*c, f);
    }
    if (code && *text)
        fputc('`', f);
    fputs(" |", f);
}

void opt_print_readme_table(FILE *f)
{
    fputs("| make | iris | POV-Ray | default | what |\n|---|---|---|---|---|\n", f);
    for (int i = 0; i < OPT_COUNT; i++) {
        const opt_spec *s = &opt_table[i];
        char opt[64];
        snprintf(opt, sizeof opt, "--%s", s->name);
        fputs("|", f);
        opt_cell(f, s->make_var ? s->make_var : "", 1);
        opt_cell(f, opt, 1);
        opt_cell(f, s->pov ? s->pov : "", 1);
        opt_cell(f, opt_make_default(i), 1);
        opt_cell(f, s->help, 0);
        fputc('\n', f);
    }
}

/* ---- the manual page ---- */

/* TEXT for roff: backslashes and hyphens escaped, a line never starting with '.' or '\''. */
static void man_text(FILE *f, const char *text)
{
    if (*text == '.' || *text == '\'')
        fputs("\\&", f);
    for (const char *c = text; *c; c++)
        if (*c == '\\')
            fputs("\\e", f);
        else if (*c == '-')
            fputs("\\-", f);
        else
            fputc(*c, f);
}

static void man_para(FILE *f, const char *head, const char *body)
{
    fputs(".TP\n.B ", f);
    man_text(f, head);
    fputc('\n', f);
    man_text(f, body);
    fputc('\n', f);
}

static void man_settings(FILE *f)
{
    for (int i = 0; i < OPT_COUNT; i++) {
        const opt_spec *s = &opt_table[i];
        char type[64];
        opt_type_text(i, type, sizeof type);
        fputs(".TP\n.BR \"", f);
        fprintf(f, "\\-\\-");
        man_text(f, s->name);
        fputs("=\" \"", f);
        man_text(f, type);
        fputs("\"\n", f);
        man_text(f, s->help);
        fputs(".\n.br\nDefault: ", f);
        man_text(f, *s->def ? s->def : "none");
        fputs("; INI key Iris_", f);
        for (const char *c = s->name; *c; c++) /* Iris_Rain_Only */
            fputc(*c == '-' ? '_' : c == s->name || c[-1] == '-' ? toupper((unsigned char)*c) : *c, f);
        if (s->make_var) {
            fputs("; make ", f);
            man_text(f, s->make_var);
        }
        if (s->pov) {
            fputs("; POV-Ray ", f);
            man_text(f, s->pov);
        }
        fputs(".\n", f);
    }
}

/* The manual page's ENVIRONMENT, FILES and EXIT STATUS. */
static void man_environment_files(FILE *f)
{
    fputs(".SH ENVIRONMENT\n", f);
    man_para(f, "IRIS_HOME", "the folder of iris.inc, data/ and scenes/ (an installed PREFIX/share/iris, or a "
                             "checkout), when they are not where iris finds them from its own path");
    man_para(f, "XDG_CACHE_HOME", "the cache is XDG_CACHE_HOME/iris (a full path; else HOME/.cache/iris), "
                                  "unless CACHE_DIR is given or iris runs from a checkout (its build/)");
    man_para(f, "POVINI", "POV-Ray's povray.ini, read first, as povray reads it");
    man_para(f, "PATH", "povray, strace (to know a pass up to date), ffmpeg (MOVIE=1), Slurm's sbatch (FARM=slurm)");
    fputs(".SH FILES\n", f);
    man_para(f, "PREFIX/share/iris/iris.inc", "the macros scenes call (Iris_Sun, Iris_Camera, Iris_Rain...); "
                                              "its internals in iris_internal.inc beside it");
    man_para(f, "PREFIX/share/iris/tables/", "the default table set (its includes: iris_bands.inc...)");
    man_para(f, "PREFIX/share/iris/scenes/", "Iris's scenes: iris +Irainbow renders scenes/rainbow.pov");
    man_para(f, "PREFIX/share/iris/data/", "the CIE 1931 functions, D65 and the sunlight's data");
    man_para(f, "PREFIX/libexec/iris/", "tablegen, raingen and the compositor, which iris runs");
    man_para(f, "CACHE/bands/", "the passes, a band folder per scene and settings");
    man_para(f, "CACHE/tables-*/", "the table sets made for scenes (SCENE.tables) and band steps");
    man_para(f, "SCENE.tables", "beside a scene: tablegen options for its own table set (wave optics, "
                                "drop sizes, shapes)");
    fputs(".SH EXIT STATUS\n", f);
    man_para(f, "0", "rendered, or the outputs were up to date");
    man_para(f, "2", "bad input or a failed step: one line on standard error says which, and the old "
                     "outputs are kept");
    man_para(f, "130", "interrupted: the passes that finished are kept, and the next render renders the rest");
}

void opt_print_man(FILE *f)
{
    fprintf(f, ".TH IRIS 1 \"\" \"iris %s\" \"User Commands\"\n.nh\n", opt_version);
    fputs(".SH NAME\niris \\- render a POV-Ray scene with physically based, spectral rainbows\n"
          ".SH SYNOPSIS\n.B iris\n+I\\fIscene.pov\\fR [\\fIPOV-Ray options\\fR] [\\fIfile.ini\\fR[\\fISection\\fR]] "
          "[\\fB\\-\\-\\fIoption\\fB=\\fIvalue\\fR]...\n.br\n.B iris\n\\fIfile.ini\\fR\n"
          ".SH DESCRIPTION\n"
          "iris is called as povray is. It renders the scene as written, in RGB, and the light of Iris's rain "
          "(the macros of iris.inc) apart, spectrally, from tables of the drops' phase functions; it weights "
          "the bands by the CIE 1931 functions and writes OUT/NAME.png (sRGB) and OUT/NAME.exr (linear), "
          "by default beside the scene, as POV-Ray does. Passes and table sets are kept in a cache: a second "
          "render renders only what changed.\n"
          ".PP\nA scene needs only\n.B #include \\(dqiris.inc\\(dq\n"
          "(iris gives every pass its own library folder). For plain povray, the lines\n"
          ".B iris \\-\\-library\\-path\nprints go in an INI file or povray.ini; installed, they are\n"
          ".PP\n.nf\nLibrary_Path=PREFIX/share/iris\nLibrary_Path=PREFIX/share/iris/tables\n.fi\n"
          ".PP\nand POV-Ray then renders the rain in R, G and B from the default tables.\n"
          ".SH OPTIONS\n",
          f);
    for (int i = 0; i < FLAG_COUNT; i++) {
        char names[64];
        snprintf(names, sizeof names, "%s%s%s", opt_flags[i].name, opt_flags[i].alias ? ", " : "",
                 opt_flags[i].alias ? opt_flags[i].alias : "");
        man_para(f, names, opt_flags[i].help);
    }
    man_para(f, "-j N", "as --jobs N (also -jN)");
    fputs(".SH SETTINGS\nEach setting is a long option (\\fB\\-\\-name=value\\fR or \\fB\\-\\-name value\\fR; "
          "a 0|1 one alone means 1), an INI key (Iris_Name=value, any case, '\\-' written '_') and most a "
          "variable of make render in a checkout.\n",
          f);
    man_settings(f);
    fputs(".SH POV-RAY OPTIONS\nPOV-Ray's switches (+X/\\-X), Key=Value lines and INI files "
          "(file.ini[Section]) are read as POV-Ray reads them, the last one given winning.\n",
          f);
    for (int i = 0; i < opt_pov_count; i++) {
        char head[128];
        snprintf(head, sizeof head, "%s: %s", opt_pov_table[i].what, opt_pov_table[i].opts);
        man_para(f, head, opt_pov_table[i].why);
    }
    man_environment_files(f);
    fputs(".SH SEE ALSO\n.BR povray (1)\n", f);
}
