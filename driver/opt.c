/* opt.c — Iris's settings table (opt.h) and what is made from it: the values' checks
 * (opt_set), iris --help, the Makefile's variables and iris arguments, and the README's
 * table. A setting is added here once; every list of settings comes from opt_table. */
#define _POSIX_C_SOURCE 200809L
#include "opt.h"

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
    OPT_ROW(OPT_STEP, "step", "STEP", NULL, OPT_NUM, 1, 60, NULL, "15", NULL, "nm",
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
            "the table set (default: the scene's sidecar SCENE.tables, else build/tables or "
            "build/tables-stepSTEP)"),
    OPT_ROW(OPT_JOBS, "jobs", "JOBS", NULL, OPT_INT, 1, 256, NULL, "", NULL, "parallel renders",
            "POV-Ray passes run at once (default: the cores; also -j N)"),
    OPT_ROW(OPT_BANDS_DIR, "bands-dir", "BANDS", NULL, OPT_PATH, 0, 0, NULL, "", NULL, NULL,
            "where the passes are kept (default: build/bands)"),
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
          "last one given winning; iris reads +I +W +H +A/-A +O +L Declare= and the animation's (+KFI\n"
          "+KFF +KI +KF +SF +EF +KC), refuses +SR/+ER/+SC/+EC and +F other than +FN/+FE, drops\n"
          "+D +P +V +G..., and passes every other one on to each POV-Ray pass.\n"
          "\n"
          "  --help, -h       this help\n"
          "  --explain        say which passes would render and why, and render nothing\n"
          "  --plan-json      print the plan (passes, frames) as JSON, and render nothing\n"
          "  -j N, --jobs N   run N POV-Ray passes at once (also -jN)\n"
          "  --make-vars, --make-args, --readme-table   the Makefile's and README's lists of settings\n"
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
