/* opt.h — Iris's settings, written once: one table (name, type, range, default, help) from
 * which `iris --help`, the Makefile's variables (`iris --make-vars`) and the README's option
 * table (`iris --readme-table`) all come; tests/cli/options.sh fails when they differ.
 *
 * Every setting has a long option (--mode=bands or --mode bands) and an INI key
 * (Iris_Mode=bands, case-insensitive, '-' written '_'); most have a make variable
 * (make render MODE=bands). The POV-Ray options iris reads itself (+I, +W, +H, +A, +O)
 * are rows too, with their POV-Ray spelling, so the README lists them beside the rest. */
#ifndef IRIS_OPT_H
#define IRIS_OPT_H

#include <stddef.h>
#include <stdio.h>

typedef enum {
    OPT_INT,    /* a whole number in [min, max] */
    OPT_NUM,    /* a number in [min, max] */
    OPT_ENUM,   /* one of choices ("fast|bands") */
    OPT_BOOL,   /* 0/1, on/off, true/false, yes/no: stored as "0" or "1" */
    OPT_TEXT,   /* any text, checked by whoever uses it (an illuminant, a frame range) */
    OPT_PATH,   /* a file or folder */
    OPT_ARGS    /* make only: more POV-Ray options, split into words (DECLARES) */
} opt_type;

/* The settings, in table order; opt_table[OPT_X] describes setting OPT_X. */
typedef enum {
    OPT_SCENE, OPT_WIDTH, OPT_HEIGHT, OPT_ANTIALIAS, OPT_OUT, OPT_NAME, OPT_DECLARES,
    OPT_MODE, OPT_STEP, OPT_PACK, OPT_EV, OPT_TONEMAP, OPT_ILLUMINANT, OPT_SS,
    OPT_POLARIZER, OPT_EXTINCTION, OPT_STOKES, OPT_RAIN_ONLY, OPT_RAIN_OUT, OPT_FOOTPRINT, OPT_TABLES, OPT_JOBS, OPT_BANDS_DIR,
    OPT_CACHE_DIR, OPT_CACHE_MAX, OPT_REPORT,
    OPT_FRAMES, OPT_CLOCK, OPT_SUBSET, OPT_CYCLIC, OPT_FARM, OPT_FARM_OPTS, OPT_MOVIE, OPT_FPS,
    OPT_COUNT
} opt_id;

typedef struct {
    const char *name;     /* long option without "--"; the INI key is "Iris_" + name */
    const char *make_var; /* make render's variable, or NULL */
    const char *pov;      /* the POV-Ray spelling iris reads for it ("+W", "+I"), or NULL */
    opt_type type;
    double min, max;      /* OPT_INT, OPT_NUM */
    const char *choices;  /* OPT_ENUM: "fast|bands" */
    const char *def;      /* the default, as text; "" = unset (help says what that means) */
    const char *make_def; /* make's default when it is not def (SCENE), else NULL */
    const char *help;     /* one line */
    const char *unit;     /* OPT_INT, OPT_NUM: the unit messages name ("pixels"), or NULL */
} opt_spec;

extern const opt_spec opt_table[OPT_COUNT];

/* The values of one render: text as given (validated), and the number for INT/NUM/BOOL. */
typedef struct {
    char *text[OPT_COUNT];   /* malloc'd; never NULL after opt_defaults */
    double num[OPT_COUNT];
    int given[OPT_COUNT];    /* set by the user (command line, INI) rather than defaulted */
} opt_values;

/* Fills every setting with its default. */
void opt_defaults(opt_values *v);
void opt_free(opt_values *v);
/* The setting called NAME: a long option's name ("rain-only") or an INI key
 * ("Iris_Rain_Only", any case); -1 when there is none. */
int opt_find(const char *name);
/* Sets setting id from text, checking its type and range (a 0|1 setting is stored "0" or
 * "1", a choice as the table spells it), and marks it given. An empty text unsets a
 * setting whose default is "" and is refused for any other. Returns 0, or -1 with a
 * one-line reason in err naming the setting (make variable and long option), the value
 * and what it must be; v is then unchanged. */
int opt_set(opt_values *v, int id, const char *text, char *err, size_t errlen);
/* POV-Ray's and Iris's booleans: 1 for 1/on/true/yes, 0 for 0/off/false/no (any case),
 * -1 for anything else. */
int opt_parse_bool(const char *text);

/* What iris is asked to do besides rendering: flags, each a row (--help, the manual page and
 * the argument reader come from it). */
typedef enum {
    FLAG_HELP, FLAG_VERSION, FLAG_EXPLAIN, FLAG_PLAN_JSON, FLAG_CACHE, FLAG_CACHE_CLEAN, FLAG_LIBRARY_PATH,
    FLAG_MAN, FLAG_MAKE_VARS, FLAG_MAKE_ARGS, FLAG_README_TABLE,
    FLAG_COUNT
} opt_flag_id;

typedef struct {
    const char *name;   /* "--help" */
    const char *alias;  /* "-h", or NULL */
    const char *help;   /* one line */
} opt_flag_spec;

extern const opt_flag_spec opt_flags[FLAG_COUNT];
/* The flag spelled W ("--help", "-h"), or -1. */
int opt_find_flag(const char *w);

/* POV-Ray's options as iris takes them: read, refused (with why), dropped, passed on. */
typedef struct {
    const char *what;   /* "read", "refused", "dropped", "passed on" */
    const char *opts;   /* "+I +W +H" */
    const char *why;
} opt_pov_spec;

extern const opt_pov_spec opt_pov_table[];
extern const int opt_pov_count;

/* iris's version ("0.9.0"). */
extern const char opt_version[];

/* iris --help: the flags, POV-Ray's options and the table of settings. */
void opt_print_help(FILE *f);
/* iris --man: the manual page, iris(1), in man(7) roff, from the same tables. */
void opt_print_man(FILE *f);
/* The Makefile's block of variables: "VAR ?= default" a line (make's default; "VAR ?="
 * when empty), in table order. */
void opt_print_make_vars(FILE *f);
/* make render's arguments to iris, the definition "IRIS_ARGS = \" and then one a line:
 * --name="$(VAR)" for paths and text, --name=$(VAR) for the rest, the scene as
 * --scene="$$IRIS_SCENE_ARG" (make exports SCENE unexpanded), and $(DECLARES) last, its
 * words plain arguments. */
void opt_print_make_args(FILE *f);
/* The README's Markdown table: | make | iris | POV-Ray | default | what |. */
void opt_print_readme_table(FILE *f);

#endif
