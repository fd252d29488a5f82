/* args.c — iris's command line and INI files, read as POV-Ray reads its own (args.h).
 *
 * Every word goes through args_word: a long option (--mode=bands), a POV-Ray switch
 * (+W320, -A), a Key=Value option (Width=320, Iris_Mode=bands, Declare=Rain=2), a scene
 * (*.pov) or an INI file (file.ini, file.ini[Section]) whose lines are words again. What
 * iris reads itself lands in a->opt and the other fields; what it does not know goes to
 * a->pov unchanged. Options are applied in the order given, so the last one wins. */
#define _POSIX_C_SOURCE 200809L
#include "args.h"

#include <ctype.h>
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#define ARGS_INI_DEPTH 16 /* INI files naming INI files, at most this deep */
/* Debian's POV-Ray 3.7: POVCONFDIR, POVCONFDIR_BACKWARD, POVLIBDIR */
#define ARGS_SYSINI "/etc/povray/3.7/povray.ini"
#define ARGS_SYSINI_OLD "/etc/povray.ini"
#define ARGS_POVLIBDIR "/usr/share/povray-3.7"

/* Where a word came from, for messages, and where the reason goes. */
typedef struct {
    const char *where; /* "file.ini line 3", or NULL on the command line */
    char *err;
    size_t errlen;
    int depth;         /* INI files open around this word */
} args_ctx;

static int args_word(args *a, const char *w, const args_ctx *c);
static int args_ini(args *a, const char *arg, const args_ctx *c);

static int args_is_pov(const char *w)
{
    size_t n = strlen(w);
    return n > 4 && !strcasecmp(w + n - 4, ".pov");
}

/* ---- small things ---- */

static void *args_oom(void *p)
{
    if (!p) {
        fputs("iris: out of memory\n", stderr);
        exit(1);
    }
    return p;
}

static char *args_dup(const char *s) { return args_oom(strdup(s)); }
static char *args_dupn(const char *s, size_t n) { return args_oom(strndup(s, n)); }

static void args_replace(char **field, const char *s)
{
    free(*field);
    *field = args_dup(s);
}

/* S without one pair of surrounding double quotes (POV-Ray's INI quoting), malloc'd. */
static char *args_unquote(const char *s)
{
    size_t n = strlen(s);
    if (n >= 2 && s[0] == '"' && s[n - 1] == '"')
        return args_dupn(s + 1, n - 2);
    return args_dup(s);
}

/* Writes "where: " to err; returns where the reason goes on. */
static size_t args_where(const args_ctx *c)
{
    if (!c->where)
        return 0;
    int k = snprintf(c->err, c->errlen, "%s: ", c->where);
    return k < 0 ? 0 : (size_t)k < c->errlen ? (size_t)k : c->errlen - 1;
}

static int args_fail(const args_ctx *c, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static int args_fail(const args_ctx *c, const char *fmt, ...)
{
    if (!c->err || !c->errlen)
        return 2;
    size_t off = args_where(c);
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(c->err + off, c->errlen - off, fmt, ap);
    va_end(ap);
    return 2;
}

/* Does S start with P, case aside? */
static int args_prefix(const char *s, const char *p) { return strncasecmp(s, p, strlen(p)) == 0; }

static int args_digitish(char ch) { return isdigit((unsigned char)ch) || ch == '.'; }

void args_push(args_list *l, const char *s)
{
    if (l->n == l->cap) {
        int cap = l->cap ? 2 * l->cap : 8;
        l->v = args_oom(realloc(l->v, (size_t)cap * sizeof *l->v));
        l->cap = cap;
    }
    l->v[l->n++] = args_dup(s);
}

static void args_list_clear(args_list *l)
{
    for (int i = 0; i < l->n; i++)
        free(l->v[i]);
    free(l->v);
    l->v = NULL;
    l->n = l->cap = 0;
}

void args_init(args *a)
{
    memset(a, 0, sizeof *a);
    opt_defaults(&a->opt);
    char **anim[] = {&a->kfi, &a->kff, &a->ki, &a->kf, &a->sf, &a->ef};
    for (size_t i = 0; i < sizeof anim / sizeof *anim; i++)
        *anim[i] = args_dup("");
    a->cyclic = -1;
    a->aa_on = -1;
}

void args_free(args *a)
{
    opt_free(&a->opt);
    args_list_clear(&a->declares);
    args_list_clear(&a->libs);
    args_list_clear(&a->pov);
    char **strs[] = {&a->kfi, &a->kff, &a->ki, &a->kf, &a->sf, &a->ef, &a->aa_threshold, &a->povini};
    for (size_t i = 0; i < sizeof strs / sizeof *strs; i++) {
        free(*strs[i]);
        *strs[i] = NULL;
    }
}

/* ---- what iris reads ---- */

/* opt_set, its reason after where. */
static int args_opt(args *a, int id, const char *value, const args_ctx *c)
{
    size_t off = c->err && c->errlen ? args_where(c) : 0;
    char *why = c->err && c->errlen ? c->err + off : NULL;
    return opt_set(&a->opt, id, value, why, why ? c->errlen - off : 0) ? 2 : 0;
}

/* The scene pass's anti-aliasing: ON (-1 unchanged, 0 off, 1 on) and a threshold (NULL
 * unchanged); OPT_ANTIALIAS follows them (0 when off, the threshold or POV-Ray's 0.3 when
 * on). As in POV-Ray, a threshold alone (Antialias_Threshold=) does not turn it on. */
static int args_aa(args *a, int on, const char *threshold, const args_ctx *c)
{
    if (threshold) {
        if (args_opt(a, OPT_ANTIALIAS, threshold, c))
            return 2;
        args_replace(&a->aa_threshold, threshold);
    }
    a->aa_iris = 0;
    if (on >= 0)
        a->aa_on = on;
    else if (a->aa_on < 0)
        a->aa_on = atof(opt_table[OPT_ANTIALIAS].def) != 0;
    /* on without a threshold: POV-Ray's, 0.3 */
    const char *t = a->aa_on ? (a->aa_threshold ? a->aa_threshold : "0.3") : "0";
    return args_opt(a, OPT_ANTIALIAS, t, c);
}

/* +O as POV-Ray 3.7 reads it (frontend/imageprocessing.cpp, GetOutputFilename): a path
 * ending in '/' names the folder (the name stays the scene's); any other, a file, relative
 * to the current folder, its name without a ".png" (or iris's other output, ".exr") or a
 * final '.'; another extension stays in the name (+Oa.tga: a.tga.png, as povray). */
static int args_output(args *a, const char *path, const args_ctx *c)
{
    if (!*path)
        return args_fail(c, "+O (Output_File_Name) needs a path, e.g. +Oout/scene.png");
    if (!strcmp(path, "-"))
        return args_fail(c, "iris writes files, not standard output: drop '+O-' (or give +Oname.png)");
    const char *slash = strrchr(path, '/');
    size_t dn = slash ? (size_t)(slash - path) : 0;
    while (dn > 0 && path[dn - 1] == '/')
        dn--;
    char *dir = slash ? args_dupn(path, dn ? dn : 1) : args_dup(".");
    const char *file = slash ? slash + 1 : path;
    if (!*file) { /* a folder: the name stays as it was (the scene's) */
        int rc = args_opt(a, OPT_OUT, dir, c);
        free(dir);
        return rc;
    }
    size_t n = strlen(file);
    if (n > 4 && (!strcmp(file + n - 4, ".png") || !strcmp(file + n - 4, ".exr")))
        n -= 4;
    else if (n > 1 && file[n - 1] == '.')
        n--;
    char *name = args_dupn(file, n);
    int rc = args_opt(a, OPT_OUT, dir, c);
    if (!rc)
        rc = args_opt(a, OPT_NAME, name, c);
    free(dir);
    free(name);
    return rc;
}

static int args_lib(args *a, const char *dir, const args_ctx *c)
{
    if (!*dir)
        return args_fail(c, "+L (Library_Path) needs a folder, e.g. +Lpovinc");
    args_push(&a->libs, dir);
    return 0;
}

static int args_declare(args *a, const char *nv, const args_ctx *c)
{
    const char *eq = strchr(nv, '=');
    if (!eq || eq == nv)
        return args_fail(c, "Declare= needs Name=value, e.g. Declare=Rain=2, not 'Declare=%s'", nv);
    size_t n = strlen(nv);
    char *d = args_oom(malloc(n + 9));
    memcpy(d, "Declare=", 8);
    memcpy(d + 8, nv, n + 1);
    args_push(&a->declares, d);
    free(d);
    return 0;
}

static int args_words(args *a, int n, char *const *words, const args_ctx *c);

/* WORDS split at spaces (inside double quotes kept when QUOTES) into L. */
static void args_split(const char *words, int quotes, args_list *l)
{
    for (const char *p = words;;) {
        while (isspace((unsigned char)*p))
            p++;
        if (!*p)
            return;
        const char *q = p;
        int quoted = 0;
        for (; *q && (quoted || !isspace((unsigned char)*q)); q++)
            if (quotes && *q == '"')
                quoted = !quoted;
        char *w = args_dupn(p, (size_t)(q - p));
        args_push(l, w);
        free(w);
        p = q;
    }
}

/* --declares / Iris_Declares: more options, split into words, read as a command line's. */
static int args_declares(args *a, const char *words, const args_ctx *c)
{
    if (args_opt(a, OPT_DECLARES, words, c))
        return 2;
    if (c->depth >= ARGS_INI_DEPTH)
        return args_fail(c, "DECLARES holds --declares more than %d deep", ARGS_INI_DEPTH);
    args_list l = {0};
    args_split(words, 0, &l);
    args_ctx inner = *c;
    inner.depth++;
    int rc = args_words(a, l.n, l.v, &inner);
    args_list_clear(&l);
    return rc;
}

/* Setting id from its long option or Iris_ key. */
static int args_setting(args *a, int id, const char *value, const args_ctx *c)
{
    if (id == OPT_ANTIALIAS) {
        if (args_opt(a, OPT_ANTIALIAS, value, c))
            return 2;
        int rc = a->opt.num[OPT_ANTIALIAS] == 0 ? args_aa(a, 0, NULL, c) : args_aa(a, 1, value, c);
        a->aa_iris = 1;
        return rc;
    }
    if (id == OPT_DECLARES)
        return args_declares(a, value, c);
    return args_opt(a, id, value, c);
}

/* A setting iris reads from a POV-Ray option, its value unquoted. */
static int args_pov_value(args *a, int id, const char *value, const args_ctx *c)
{
    char *v = args_unquote(value);
    int rc;
    if (id == OPT_OUT)
        rc = args_output(a, v, c);
    else if (id == OPT_ANTIALIAS)
        rc = args_aa(a, -1, v, c);
    else
        rc = args_opt(a, id, v, c);
    free(v);
    return rc;
}

static void args_anim(char **field, const char *value)
{
    free(*field);
    *field = args_unquote(value);
}

/* ---- POV-Ray's switches: +X / -X ---- */

static int args_refuse_part(const char *opt, const args_ctx *c)
{
    return args_fail(c, "iris renders whole frames: a part of the image (+SR/+ER/+SC/+EC) cannot be composited; "
                        "drop '%s'", opt);
}

static int args_refuse_type(const char *opt, const args_ctx *c)
{
    return args_fail(c, "iris writes OUT/NAME.png and .exr itself; drop '%s'", opt);
}

/* +F, +FN, +FN16, +FE (PNG or EXR: iris's own) are dropped; another file type is refused. */
static int args_file_type(const char *opt, const char *type, const args_ctx *c)
{
    if (!*type || !strcasecmp(type, "E"))
        return 0;
    if (toupper((unsigned char)type[0]) == 'N') {
        const char *d = type + 1;
        while (isdigit((unsigned char)*d))
            d++;
        if (!*d)
            return 0;
    }
    return args_refuse_type(opt, c);
}

/* The animation's switches; 1 when S was not one of them. */
static int args_anim_switch(args *a, const char *s, const char *b)
{
    if (!strcasecmp(b, "KC"))
        a->cyclic = s[0] == '+';
    else if (args_prefix(b, "KFI"))
        args_anim(&a->kfi, b + 3);
    else if (args_prefix(b, "KFF"))
        args_anim(&a->kff, b + 3);
    else if (args_prefix(b, "KF"))
        args_anim(&a->kf, b + 2);
    else if (args_prefix(b, "KI"))
        args_anim(&a->ki, b + 2);
    else if (args_prefix(b, "SF"))
        args_anim(&a->sf, b + 2);
    else if (args_prefix(b, "EF"))
        args_anim(&a->ef, b + 2);
    else
        return 1;
    return 0;
}

/* Display, pause, verbosity and the console streams: the driver's, dropped. */
static int args_dropped_switch(const char *b)
{
    return toupper((unsigned char)b[0]) == 'D' || toupper((unsigned char)b[0]) == 'G' || !strcasecmp(b, "P") ||
           !strcasecmp(b, "V");
}

static int args_switch(args *a, const char *s, const args_ctx *c)
{
    const char *b = s + 1;
    int up = toupper((unsigned char)b[0]);
    if (args_anim_switch(a, s, b) == 0)
        return 0;
    if (args_prefix(b, "SC") || args_prefix(b, "SR") || args_prefix(b, "EC") || args_prefix(b, "ER") ||
        ((up == 'S' || up == 'E') && args_digitish(b[1])))
        return args_refuse_part(s, c);
    if ((up == 'W' || up == 'H') && (!b[1] || args_digitish(b[1]) || b[1] == '-' || b[1] == '+'))
        return args_pov_value(a, up == 'W' ? OPT_WIDTH : OPT_HEIGHT, b + 1, c);
    if (up == 'A' && !b[1])
        return args_aa(a, s[0] == '+', NULL, c);
    if (up == 'A' && (args_digitish(b[1]) || b[1] == '-' || b[1] == '+')) {
        char *v = args_unquote(b + 1);
        int rc = args_aa(a, s[0] == '+', v, c);
        free(v);
        return rc;
    }
    if (up == 'I')
        return args_pov_value(a, OPT_SCENE, b + 1, c);
    if (up == 'O')
        return args_pov_value(a, OPT_OUT, b + 1, c);
    if (up == 'L') {
        char *v = args_unquote(b + 1);
        int rc = args_lib(a, v, c);
        free(v);
        return rc;
    }
    if (up == 'F')
        return args_file_type(s, b + 1, c);
    if (args_dropped_switch(b))
        return 0;
    args_push(&a->pov, s);
    return 0;
}

/* ---- Key=Value ---- */

static int args_dropped_key(const char *k)
{
    static const char *const keys[] = {
        "Display", "Pause_When_Done", "Verbose", "Output_to_File", "All_Console", "All_File", "Debug_Console",
        "Debug_File", "Fatal_Console", "Fatal_File", "Render_Console", "Render_File", "Statistic_Console",
        "Statistic_File", "Warning_Console", "Warning_File"};
    for (size_t i = 0; i < sizeof keys / sizeof *keys; i++)
        if (!strcasecmp(k, keys[i]))
            return 1;
    return 0;
}

static int args_bool_key(const char *key, const char *v, const args_ctx *c)
{
    char *u = args_unquote(v);
    int b = opt_parse_bool(u);
    if (b < 0)
        args_fail(c, "%s must be on or off (or 1/0, true/false, yes/no), not '%s'", key, u);
    free(u);
    return b;
}

static int args_lib_key(args *a, const char *v, const args_ctx *c)
{
    char *u = args_unquote(v);
    int rc = args_lib(a, u, c);
    free(u);
    return rc;
}

/* Antialias= and Cyclic_Animation=, booleans. */
static int args_onoff_key(args *a, const char *k, const char *v, const args_ctx *c)
{
    int b = args_bool_key(k, v, c);
    if (b < 0)
        return 2;
    if (!strcasecmp(k, "Antialias"))
        return args_aa(a, b, NULL, c);
    a->cyclic = b;
    return 0;
}

/* The POV-Ray keys iris reads: 0 and *rc its outcome, or 1 when K is none of them. */
static int args_known_key(args *a, const char *k, const char *v, const args_ctx *c, int *rc)
{
    static const struct { const char *key; int id; } vals[] = {
        {"Input_File_Name", OPT_SCENE}, {"Width", OPT_WIDTH}, {"Height", OPT_HEIGHT},
        {"Antialias_Threshold", OPT_ANTIALIAS}, {"Output_File_Name", OPT_OUT}};
    static const char *const anim_keys[] = {"Initial_Frame", "Final_Frame", "Initial_Clock",
                                            "Final_Clock", "Subset_Start_Frame", "Subset_End_Frame"};
    char **anim[] = {&a->kfi, &a->kff, &a->ki, &a->kf, &a->sf, &a->ef};
    *rc = 0;
    for (size_t i = 0; i < sizeof vals / sizeof *vals; i++)
        if (!strcasecmp(k, vals[i].key)) {
            *rc = args_pov_value(a, vals[i].id, v, c);
            return 0;
        }
    for (size_t i = 0; i < sizeof anim_keys / sizeof *anim_keys; i++)
        if (!strcasecmp(k, anim_keys[i])) {
            args_anim(anim[i], v);
            return 0;
        }
    if (!strcasecmp(k, "Antialias") || !strcasecmp(k, "Cyclic_Animation"))
        *rc = args_onoff_key(a, k, v, c);
    else if (!strcasecmp(k, "Library_Path"))
        *rc = args_lib_key(a, v, c);
    else
        return 1;
    return 0;
}

static int args_keyval(args *a, const char *k, const char *v, const char *whole, const args_ctx *c)
{
    int rc = 0;
    if (!strcasecmp(k, "Declare"))
        return args_declare(a, v, c);
    if (args_known_key(a, k, v, c, &rc) == 0)
        return rc;
    if (args_prefix(k, "Iris_")) {
        int id = opt_find(k);
        if (id < 0)
            return args_fail(c, "unknown Iris setting '%s' (iris --help lists them)", k);
        char *u = args_unquote(v);
        rc = args_setting(a, id, u, c);
        free(u);
        return rc;
    }
    if (!strcasecmp(k, "Start_Column") || !strcasecmp(k, "End_Column") || !strcasecmp(k, "Start_Row") ||
        !strcasecmp(k, "End_Row"))
        return args_refuse_part(whole, c);
    if (!strcasecmp(k, "Output_File_Type")) {
        char *u = args_unquote(v);
        rc = *u ? args_file_type(whole, u, c) : args_refuse_type(whole, c);
        free(u);
        return rc;
    }
    if (args_dropped_key(k))
        return 0;
    args_push(&a->pov, whole);
    return 0;
}

/* "Key=Value" or "Key = Value"; 1 when W is not one (no '=', or no name before it). */
static int args_try_keyval(args *a, const char *w, const args_ctx *c, int *rc)
{
    const char *eq = strchr(w, '=');
    if (!eq)
        return 1;
    size_t kn = (size_t)(eq - w);
    while (kn > 0 && isspace((unsigned char)w[kn - 1]))
        kn--;
    if (!kn || !(isalpha((unsigned char)w[0]) || w[0] == '_'))
        return 1;
    for (size_t i = 0; i < kn; i++)
        if (!isalnum((unsigned char)w[i]) && w[i] != '_')
            return 1;
    const char *v = eq + 1;
    while (isspace((unsigned char)*v))
        v++;
    int spaced = kn != (size_t)(eq - w) || v != eq + 1;
    char *k = args_dupn(w, kn), *whole = NULL;
    if (spaced) { /* passed on as Key=Value, POV-Ray's words having no spaces about '=' */
        whole = args_oom(malloc(kn + strlen(v) + 2));
        sprintf(whole, "%s=%s", k, v);
    }
    *rc = args_keyval(a, k, v, whole ? whole : w, c);
    free(k);
    free(whole);
    return 0;
}

/* ---- long options and flags ---- */

static int *args_flag(args *a, const char *w)
{
    int id = opt_find_flag(w);
    return id < 0 ? NULL : &a->flag[id];
}

static int args_unknown(const char *opt, const args_ctx *c)
{
    return args_fail(c, "unknown option '%s' (iris --help lists the options)", opt);
}

/* --name=value, or --name alone (a 0|1 setting: 1). */
static int args_long(args *a, const char *w, const args_ctx *c)
{
    const char *eq = strchr(w, '=');
    char *name = args_dupn(w + 2, eq ? (size_t)(eq - w - 2) : strlen(w + 2));
    int id = opt_find(name);
    free(name);
    if (id < 0 || strncasecmp(w + 2, "iris_", 5) == 0) { /* Iris_Name is an INI key */
        char *opt = args_dupn(w, eq ? (size_t)(eq - w) : strlen(w));
        int rc = args_unknown(opt, c);
        free(opt);
        return rc;
    }
    if (eq)
        return args_setting(a, id, eq + 1, c);
    if (opt_table[id].type == OPT_BOOL)
        return args_setting(a, id, "1", c);
    return args_fail(c, "--%s needs a value: --%s=VALUE or --%s VALUE", opt_table[id].name, opt_table[id].name,
                     opt_table[id].name);
}

/* ---- INI files ---- */

/* An INI file as POV-Ray 3.7 reads it (source/base/processoptions.cpp, ParseFile): a line
 * is a [Section] header, a comment (';' or '#' first), switches (+X / -X, several to a
 * line, each up to a space, ';' or '#', a quoted value after one kept with it), one
 * Key=Value (spaces about '=' allowed; the value quoted, or up to a space, ',' ';' or '#',
 * or to the line's end or comment when what follows is no key or switch: an unquoted path
 * with spaces; values after commas each an option), a quoted string (a file, as on the
 * command line), or a file name. Nothing continues a line. "//" is no comment to POV-Ray
 * (it refuses the file), nor to iris, which says so. Lines starting "--" are iris's long
 * options. */

static int args_ini_end(int ch) { return !ch || isspace((unsigned char)ch) || ch == ';' || ch == '#'; }

/* A token from *P up to a space, ',', ';', '#', a quote or one of STOP; malloc'd. */
static char *args_ini_token(const char **p, const char *stop)
{
    const char *s = *p, *q = s;
    while (*q && !args_ini_end(*q) && *q != ',' && *q != '"' && *q != '\'' && !strchr(stop, *q))
        q++;
    *p = q;
    return args_dupn(s, (size_t)(q - s));
}

/* A quoted string at *P (its opening quote): "..." or '...', with the quotes; NULL when it
 * does not close on the line. */
static char *args_ini_quoted(const char **p)
{
    const char *close = strchr(*p + 1, **p);
    if (!close)
        return NULL;
    char *s = args_dupn(*p, (size_t)(close - *p + 1));
    *p = close + 1;
    return s;
}

static void args_ini_space(const char **p)
{
    while (**p == ' ' || **p == '\t')
        (*p)++;
}

/* Is the word at P POV-Ray's: a switch (+/- and a letter) or Key= (a name and '=')? Smart
 * mode's test of whether an unquoted value ends before it. */
static int args_ini_next_option(const char *p)
{
    if ((*p == '+' || *p == '-') && isalpha((unsigned char)p[1]))
        return 1;
    if (!isalnum((unsigned char)*p) && *p != '_')
        return 0;
    while (isalnum((unsigned char)*p) || *p == '_')
        p++;
    args_ini_space(&p);
    return *p == '=';
}

/* Key=Value at *P (KEY read); each value (after commas too) one option "Key=value". */
static int args_ini_keyval(args *a, const char *key, const char **p, const args_ctx *c)
{
    args_ini_space(p);
    if (**p != '=')
        return 1;
    (*p)++;
    for (;;) {
        args_ini_space(p);
        char *v;
        if (**p == '"' || **p == '\'') {
            if (!(v = args_ini_quoted(p)))
                return args_fail(c, "%s's value opens a quote (%c) that does not close on its line", key, **p);
        } else {
            const char *s = *p;
            free(args_ini_token(p, ""));
            const char *after = *p;
            args_ini_space(&after);
            /* an unquoted value with spaces, to the line's end or its comment */
            if (*after && *after != ';' && *after != '#' && *after != ',' && !args_ini_next_option(after)) {
                const char *e = strpbrk(after, ";#");
                e = e ? e : after + strlen(after);
                while (e > after && isspace((unsigned char)e[-1]))
                    e--;
                *p = e;
            }
            v = args_dupn(s, (size_t)(*p - s));
        }
        char *w = args_oom(malloc(strlen(key) + strlen(v) + 2));
        sprintf(w, "%s=%s", key, v);
        free(v);
        int rc = args_word(a, w, c);
        free(w);
        if (rc)
            return rc;
        args_ini_space(p);
        if (**p != ',')
            return 0;
        (*p)++;
    }
}

/* Iris's own words from P to the line's end or comment: "--mode bands", "-j 3". */
static int args_ini_iris(args *a, const char *p, const args_ctx *c)
{
    char *rest = args_dup(p);
    int quoted = 0;
    for (char *q = rest; *q; q++) {
        if (*q == '"')
            quoted = !quoted;
        else if ((*q == ';' || *q == '#') && !quoted) {
            *q = '\0';
            break;
        }
    }
    args_list words = {0};
    args_split(rest, 1, &words);
    int rc = args_words(a, words.n, words.v, c);
    args_list_clear(&words);
    free(rest);
    return rc;
}

/* One line of an INI file (its section's, trimmed, not empty). */
/* A +X / -X switch at *PP, its value quoted or not. */
static int args_ini_switch(args *a, const char **pp, const args_ctx *c)
{
    const char *s = (*pp)++;
    free(args_ini_token(pp, "[]="));
    char *sw = args_dupn(s, (size_t)(*pp - s)), *q = NULL;
    if ((**pp == '"' || **pp == '\'') && !(q = args_ini_quoted(pp))) {
        int rc = args_fail(c, "the switch '%s' opens a quote that does not close on its line", sw);
        free(sw);
        return rc;
    }
    char *w = args_oom(malloc(strlen(sw) + (q ? strlen(q) : 0) + 1));
    sprintf(w, "%s%s", sw, q ? q : "");
    free(sw);
    free(q);
    int rc = strlen(w) < 2 ? args_fail(c, "'%s' alone is no switch: write +X or -X with X an option's letter", w)
                           : args_word(a, w, c);
    free(w);
    return rc;
}

/* A word at *PP that starts with a letter: Key=Value (the line's one option: *DONE), or a
 * scene or INI file's name. */
static int args_ini_name(args *a, const char **pp, const args_ctx *c, int *done)
{
    const char *s = *pp;
    char *key = args_ini_token(pp, "[]=");
    const char *q = *pp;
    args_ini_space(&q);
    if (*q == '=') {
        int rc = args_ini_keyval(a, key, &q, c);
        free(key);
        *done = 1; /* one option a line, as POV-Ray */
        return rc;
    }
    free(key);
    *pp = s;
    char *w = args_ini_token(pp, "");
    int rc = args_word(a, w, c);
    free(w);
    return rc;
}

/* Any other word at *PP: a quoted one, or one POV-Ray reads on a command line. */
static int args_ini_other(args *a, const char **pp, const args_ctx *c, int *done)
{
    if (**pp == '"' || **pp == '\'') {
        char *q = args_ini_quoted(pp);
        if (!q) {
            *done = 1;
            return args_fail(c, "a quote (%c) that does not close on its line", **pp);
        }
        char *w = args_unquote(q);
        free(q);
        int rc = args_word(a, w, c);
        free(w);
        return rc;
    }
    char *w = args_ini_token(pp, "");
    int rc;
    if (!*w)
        rc = args_fail(c, "'%s' is no option POV-Ray reads in an INI file", *pp);
    else
        rc = strchr(w, '=') ? args_fail(c, "'%s' is no Key=Value POV-Ray reads", w) : args_word(a, w, c);
    free(w);
    return rc;
}

static int args_ini_line(args *a, const char *line, const args_ctx *c)
{
    if (!strncmp(line, "//", 2))
        return args_fail(c, "'//' starts no comment in POV-Ray's INI files (povray refuses the file too): "
                            "start the line with ';'");
    const char *p = line;
    int rc = 0, done = 0;
    while (!rc && !done && *p && *p != ';' && *p != '#') {
        /* iris's long options and -j N, to the line's end (words POV-Ray has not) */
        if (!strncmp(p, "--", 2) || (!strncmp(p, "-j", 2) && (!p[2] || isspace((unsigned char)p[2]) ||
                                                             isdigit((unsigned char)p[2]))))
            return args_ini_iris(a, p, c);
        if (*p == '+' || *p == '-')
            rc = args_ini_switch(a, &p, c);
        else if (isalnum((unsigned char)*p) || *p == '_')
            rc = args_ini_name(a, &p, c, &done);
        else
            rc = args_ini_other(a, &p, c, &done);
        args_ini_space(&p);
    }
    return rc;
}

/* "where" for line n of FILE, malloc'd. */
static char *args_ini_where(const char *file, long n)
{
    size_t len = strlen(file) + 32;
    char *w = args_oom(malloc(len));
    snprintf(w, len, "%s line %ld", file, n);
    return w;
}

/* Reads FILE's lines before its first section (SECTION NULL), or those of [SECTION]
 * (its name as written, case aside, as POV-Ray compares them). */
static int args_ini_read(args *a, FILE *f, const char *file, const char *section, const args_ctx *c, int *found,
                         char **near)
{
    char *buf = NULL;
    size_t cap = 0;
    long n = 0;
    int in = section == NULL, rc = 0;
    while (rc == 0 && getline(&buf, &cap, f) >= 0) {
        char *line = buf;
        if (++n == 1 && !strncmp(line, "\xEF\xBB\xBF", 3))
            line += 3; /* a UTF-8 byte order mark */
        while (isspace((unsigned char)*line))
            line++;
        size_t len = strlen(line);
        while (len > 0 && isspace((unsigned char)line[len - 1]))
            line[--len] = '\0';
        if (!len || line[0] == ';' || line[0] == '#')
            continue;
        if (line[0] == '[') {
            char *close = strchr(line + 1, ']');
            if (close)
                *close = '\0';
            in = section && !strcasecmp(line + 1, section);
            *found |= in;
            if (section && !in && !*near) { /* the same name but for spaces about it */
                const char *s = line + 1;
                while (isspace((unsigned char)*s))
                    s++;
                size_t k = strlen(s), m = strlen(section);
                while (k > 0 && isspace((unsigned char)s[k - 1]))
                    k--;
                const char *t = section;
                while (isspace((unsigned char)*t))
                    t++, m--;
                while (m > 0 && isspace((unsigned char)t[m - 1]))
                    m--;
                if (k == m && !strncasecmp(s, t, k))
                    *near = args_dup(line + 1);
            }
            continue;
        }
        if (!in)
            continue;
        char *where = args_ini_where(file, n);
        args_ctx inner = {where, c->err, c->errlen, c->depth + 1};
        rc = args_ini_line(a, line, &inner);
        free(where);
    }
    free(buf);
    return rc;
}

/* An INI file, "file.ini" or "file.ini[Section]" (the section from the first '[' to the
 * first ']' after it, as POV-Ray splits it). */
static int args_ini(args *a, const char *arg, const args_ctx *c)
{
    if (c->depth >= ARGS_INI_DEPTH)
        return args_fail(c, "INI files name each other more than %d deep: '%s'", ARGS_INI_DEPTH, arg);
    const char *open = strchr(arg, '['), *close = open ? strchr(open, ']') : NULL;
    if (open && !close)
        return args_fail(c, "'%s' opens a section ('[') it does not close: write file.ini[Section]", arg);
    char *file = args_dupn(arg, open ? (size_t)(open - arg) : strlen(arg));
    char *section = open ? args_dupn(open + 1, (size_t)(close - open - 1)) : NULL;
    int rc, found = 0;
    char *near = NULL;
    FILE *f = fopen(file, "r");
    int e = errno;
    /* not here: in the library folders given so far, as POV-Ray looks for it */
    for (int i = 0; !f && file[0] != '/' && i < a->libs.n; i++) {
        char *in = args_oom(malloc(strlen(a->libs.v[i]) + strlen(file) + 2));
        sprintf(in, "%s/%s", a->libs.v[i], file);
        if ((f = fopen(in, "r"))) {
            free(file);
            file = in;
        } else {
            free(in);
        }
    }
    if (!f) {
        rc = args_fail(c, "cannot read the INI file '%s'%s: %s", file,
                       file[0] != '/' && a->libs.n ? " (here or in the library folders, +L)" : "", strerror(e));
    } else {
        rc = args_ini_read(a, f, file, section, c, &found, &near);
        if (!rc && ferror(f))
            rc = args_fail(c, "cannot read the INI file '%s': %s", file, strerror(errno));
        else if (!rc && section && !found && near)
            rc = args_fail(c, "the INI file '%s' has no section [%s]; it has [%s]: POV-Ray matches a section's name as "
                              "written, spaces too (write %.*s[%s])", file, section, near, (int)(open - arg), arg, near);
        else if (!rc && section && !found)
            rc = args_fail(c, "the INI file '%s' has no section [%s]", file, section);
        fclose(f);
    }
    free(file);
    free(section);
    free(near);
    return rc;
}

/* ---- words ---- */


/* A quoted word ("file.ini[Section]" as POV-Ray's documentation writes it, or 'x.pov'):
 * a file, as POV-Ray reads a quoted string, a scene or an INI file. */
static int args_quoted_word(args *a, const char *w, const args_ctx *c)
{
    size_t n = strlen(w);
    if (n < 2 || w[n - 1] != w[0])
        return args_fail(c, "'%s' opens a quote (%c) it does not close", w, w[0]);
    char *u = args_dupn(w + 1, n - 2);
    int rc = args_is_pov(u) ? args_opt(a, OPT_SCENE, u, c) : args_ini(a, u, c);
    free(u);
    return rc;
}

static int args_word(args *a, const char *w, const args_ctx *c)
{
    if (w[0] == '"' || w[0] == '\'')
        return args_quoted_word(a, w, c);
    int *flag = args_flag(a, w), rc = 0;
    if (flag)
        return *flag = 1, 0;
    if (!strncmp(w, "-j", 2)) {
        if (!w[2])
            return args_fail(c, "-j needs a number of jobs: -j N or -jN");
        return args_opt(a, OPT_JOBS, w + 2, c);
    }
    if (!strncmp(w, "--", 2))
        return args_long(a, w, c);
    if ((w[0] == '+' || w[0] == '-') && w[1])
        return args_switch(a, w, c);
    if (args_try_keyval(a, w, c, &rc) == 0)
        return rc;
    if (args_is_pov(w))
        return args_opt(a, OPT_SCENE, w, c);
    if (!*w)
        return 0; /* an empty word (make's empty variables) */
    if (w[0] == '-' || w[0] == '+') {
        args_push(&a->pov, w);
        return 0;
    }
    return args_ini(a, w, c);
}

int args_option(args *a, const char *opt, const char *where, char *err, size_t errlen)
{
    args_ctx c = {where, err, errlen, 0};
    return args_word(a, opt, &c);
}

/* "--name value" and "-j N", "--jobs N": does W take the next word as its value? */
static int args_takes_next(const char *w)
{
    if (!strcmp(w, "-j"))
        return 1;
    if (strncmp(w, "--", 2) || strchr(w, '='))
        return 0;
    int id = opt_find(w + 2);
    return id >= 0 && opt_table[id].type != OPT_BOOL && strncasecmp(w + 2, "iris_", 5);
}

/* Words as on a command line: "--name value", "-j N" take the next word. */
static int args_words(args *a, int n, char *const *words, const args_ctx *c)
{
    for (int i = 0; i < n; i++) {
        const char *w = words[i];
        int rc;
        if (args_takes_next(w)) {
            int id = !strcmp(w, "-j") ? OPT_JOBS : opt_find(w + 2);
            if (i + 1 >= n)
                return args_fail(c, "%s needs a value: %s VALUE", w, w);
            rc = args_setting(a, id, words[++i], c);
        } else {
            rc = args_word(a, w, c);
        }
        if (rc)
            return rc;
    }
    return 0;
}

int args_parse(args *a, int argc, char **argv, char *err, size_t errlen)
{
    args_ctx c = {NULL, err, errlen, 0};
    return argc > 1 ? args_words(a, argc - 1, argv + 1, &c) : 0;
}

/* POV-Ray's own settings file, looked up as vfe/unix/unixoptions.cpp's Process_povray_ini
 * does: POVINI (a warning when it names no file), ./povray.ini, ~/.povray/3.7/povray.ini,
 * /etc/povray/3.7/povray.ini, ~/.povrayrc, /etc/povray.ini; the first found alone. */
int args_povray_ini(args *a, char *err, size_t errlen)
{
    const char *env = getenv("POVINI"), *home = getenv("HOME");
    free(a->povini);
    a->povini = NULL;
    if (env && *env) {
        if (access(env, R_OK) == 0)
            a->povini = args_dup(env);
        else
            fprintf(stderr, "iris: POVINI environment: cannot open %s: %s (as povray, iris reads the next "
                            "povray.ini it finds)\n", env, strerror(errno));
    }
    char *cand[5] = {args_dup("./povray.ini"), NULL, args_dup(ARGS_SYSINI), NULL, args_dup(ARGS_SYSINI_OLD)};
    if (home && *home) {
        cand[1] = args_oom(malloc(strlen(home) + 32));
        sprintf(cand[1], "%s/.povray/3.7/povray.ini", home);
        cand[3] = args_oom(malloc(strlen(home) + 16));
        sprintf(cand[3], "%s/.povrayrc", home);
    }
    for (int i = 0; i < 5; i++) {
        if (!a->povini && cand[i] && access(cand[i], F_OK) == 0)
            a->povini = args_dup(cand[i]);
        free(cand[i]);
    }
    if (!a->povini) {
        if (access(ARGS_POVLIBDIR "/include", F_OK) == 0) {
            fprintf(stderr, "iris: cannot open an INI file, adding default library path (as povray)\n");
            args_push(&a->libs, ARGS_POVLIBDIR "/include");
        }
        return 0;
    }
    args_ctx c = {NULL, err, errlen, 0};
    int rc = args_ini(a, a->povini, &c);
    /* Its library folders that are not there are no error, as to povray (a +L given
     * on the command line that names nothing is) */
    int n = 0;
    for (int i = 0; i < a->libs.n; i++) {
        if (access(a->libs.v[i], F_OK) == 0)
            a->libs.v[n++] = a->libs.v[i];
        else
            free(a->libs.v[i]);
    }
    a->libs.n = n;
    return rc;
}
