/* args.h — iris's command line, read as POV-Ray reads its own, and INI files.
 *
 *   iris [+Iscene.pov | scene.pov] [+Wn] [+Hn] [+A[x] | -A] [+Oout/name.png] [+Ldir]...
 *        [Declare=Name=value]... [file.ini | file.ini[Section]]... [--iris-option=value]...
 *        [any other POV-Ray option, passed to every pass]
 *
 * POV-Ray's switches (+X / -X, case-insensitive) and Key=Value options may come on the
 * command line or in INI files, in any order; the last one given wins, as in POV-Ray.
 * POV-Ray's povray.ini comes first (args_povray_ini). INI files are parsed as POV-Ray 3.7
 * parses them (args.c: ';' and '#' comments, several switches a line, one Key = Value, a
 * quoted "file.ini[Section]" on the command line; '//' refused), found here or in the
 * library folders given so far; without a [Section] in its argument only the lines before
 * its first section are read, with one, that section's.
 * Iris's own settings are long options (opt.h) or INI keys Iris_Name=value.
 * iris reads itself: the scene (+I, Input_File_Name), the size (+W +H, Width Height), the
 * scene pass's anti-aliasing (+A, -A, Antialias, Antialias_Threshold), the output
 * (+O, Output_File_Name, read as POV-Ray reads it: its folder is --out, its name --name;
 * without it, beside the scene), library folders (+L,
 * Library_Path), Declare=, and the animation (+KFI +KFF +KI +KF +SF +EF +KC, and their INI
 * keys Initial_Frame, ...). Options that would break the passes (+SC +EC +SR +ER: a part
 * of the image; +F other than PNG/EXR) are refused with the reason. Display, pause and
 * verbosity (+D +P +V, the +G streams, Output_to_File) are the driver's, and dropped.
 * Everything else is passed on, in order, as given (+K<clock> too).
 * Arguments: a word ending in .pov is the scene; a word that is no option (neither +X/-X,
 * --name nor Key=Value) is an INI file. Long options take "--name=value" or "--name value";
 * a 0|1 setting alone ("--rain-only") means 1. The jobs are also "-j N" and "-jN" (lower
 * case only: "-J" / "+J" are POV-Ray's jitter, passed on). Flags: opt_flags (--help, -h,
 * --explain...). */
#ifndef IRIS_ARGS_H
#define IRIS_ARGS_H

#include <stddef.h>
#include "opt.h"

typedef struct {
    char **v;
    int n, cap;
} args_list;

typedef struct {
    opt_values opt;       /* Iris's settings and the POV-Ray ones it reads (opt.h) */
    args_list declares;   /* "Declare=Name=value", in order (a value may hold spaces) */
    args_list libs;       /* +L folders, in order */
    args_list pov;        /* every other POV-Ray option, for every pass, in order */
    /* The animation, as POV-Ray's options gave it ("" = not given): */
    char *kfi, *kff, *ki, *kf, *sf, *ef;
    int cyclic;           /* -1 not given, 0, 1 */
    /* The scene pass's anti-aliasing as +A/-A/Antialias=/Antialias_Threshold= and
     * --antialias left it; opt.text[OPT_ANTIALIAS] follows (0 when off), set only when one
     * of them was given: */
    int aa_on;            /* -1 not given, 0 off, 1 on */
    char *aa_threshold;   /* the last threshold given (malloc'd), NULL = none (0.3) */
    int aa_iris;          /* the last of them was iris's --antialias (make's AA): the scene
                             pass then takes +AM2 +R2 unless +AM/+R are given; POV-Ray's
                             +A/Antialias= take POV-Ray's (method 1, depth 3) */
    char *povini;         /* the povray.ini read first (args_povray_ini), or NULL */
    /* What iris is asked to do besides rendering: */
    int flag[FLAG_COUNT]; /* opt.h's flags given (--help, --explain...) */
} args;

void args_init(args *a);        /* opt_defaults too */
void args_free(args *a);
void args_push(args_list *l, const char *s);
/* Reads argv[1..argc-1] (INI files among them, read where they come). Returns 0, or 2
 * with a one-line reason in err (a bad value, an unreadable INI file and its line, an
 * option iris cannot honour and what to do instead). */
int args_parse(args *a, int argc, char **argv, char *err, size_t errlen);
/* One option, as on the command line or as an INI line ("Width=320", "+W320",
 * "--mode=bands", "Iris_Mode=bands", or a scene.pov or file.ini to read); where names the
 * source for messages ("file.ini line 3"; NULL: none). A line of several switches is
 * several calls; "--name value" is one word, "--name=value". */
/* POV-Ray's povray.ini, found as povray finds it (POVINI, ./povray.ini, the user's, the
 * system's) and read as the first options; a->povini names it. Returns 0 or 2 (err). */
int args_povray_ini(args *a, char *err, size_t errlen);
int args_option(args *a, const char *opt, const char *where, char *err, size_t errlen);

#endif
