/* sdlnames.c — iris.inc's own names kept out of a scene's way (test tool, and the rename).
 * POV-Ray resolves a macro's names through every scope, the scene's included: a function's
 * parameter cannot take a name the scene has declared, nor a #local (or loop variable) a
 * name the scene has declared as a macro. So every macro parameter, #local, #for variable
 * and function parameter of iris.inc is private: Iris__Name, function parameters
 * Iris__Arg_Name (never the name of anything else, since a function parameter cannot be
 * declared where its function is parsed), and iris.inc refuses, by name, a scene that
 * declares one of them (its "names" block, which this tool writes).
 * iris.inc is a front (the public macros, the names block) and its parts (--part FILE:
 * iris_internal.inc), whose names the front's block lists too; a part has no public macro.
 * usage: sdlnames rename IRIS.INC [--part PART...]   renames every name that is not
 *                                   private yet (Name -> Iris__Name, a function parameter
 *                                   -> Iris__Arg_Name) in each file, writes the names block
 *                                   into IRIS.INC, and puts Iris__Check_Names() first in
 *                                   every public macro (Iris_*); in place
 *        sdlnames check IRIS.INC [--part PART...] [INC...]   exit 1, each fault on stderr,
 *                                   unless every such name in all the files is private,
 *                                   every function parameter of them is in IRIS.INC's names
 *                                   block, the block is as rename writes it, every public
 *                                   macro of IRIS.INC checks the names first, and no part
 *                                   defines a public macro
 *        sdlnames names IRIS.INC [--part PART...]   the private names, one a line (the
 *                                   block's list)
 *        sdlnames plain IRIS.INC [--part PART...]   the same names without Iris__ / Iris__Arg_ (what they
 *                                   were called before they were private)
 *        sdlnames idents INC...     every identifier of the files not named Iris_*, one a
 *                                   line: POV-Ray's keywords, and any name of their own
 *                                   that is not private */
#define _POSIX_C_SOURCE 200809L
#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define BLOCK_BEGIN "// ---- names: iris.inc's own"
#define BLOCK_END "// ---- end of names ----"
#define ARG "Iris__Arg_"
#define PRIV "Iris__"

typedef struct {
    size_t at, len;
    int ident;   /* an identifier (else one character of punctuation) */
    int fparam;  /* index+1 of the function whose parameter it is, 0 if none */
} Tok;

typedef struct {
    char **v;
    size_t n, cap;
} Names;

static char *text;
static size_t text_len;
static Tok *toks;
static size_t ntok, captok;
static Names locals, fparams, macros_public;
static int faults;

static void fault(const char *file, const char *msg, const char *name)
{
    fprintf(stderr, "sdlnames: %s: %s%s%s\n", file, msg, name ? ": " : "", name ? name : "");
    faults++;
}

static int names_has(const Names *s, const char *n)
{
    for (size_t i = 0; i < s->n; i++)
        if (strcmp(s->v[i], n) == 0) return 1;
    return 0;
}

static void names_add(Names *s, const char *n)
{
    if (names_has(s, n)) return;
    if (s->n == s->cap) {
        s->cap = s->cap ? 2 * s->cap : 64;
        s->v = realloc(s->v, s->cap * sizeof *s->v);
        if (!s->v) exit(2);
    }
    s->v[s->n++] = strdup(n);
}

static int cmp_str(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }
static void names_sort(Names *s) { qsort(s->v, s->n, sizeof *s->v, cmp_str); }

static char *tok_str(size_t i)
{
    static char buf[256];
    size_t l = toks[i].len < sizeof buf - 1 ? toks[i].len : sizeof buf - 1;
    memcpy(buf, text + toks[i].at, l);
    buf[l] = 0;
    return buf;
}

static int tok_is(size_t i, const char *s)
{
    return i < ntok && toks[i].len == strlen(s) && memcmp(text + toks[i].at, s, toks[i].len) == 0;
}

static void read_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) { perror(path); exit(2); }
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    free(text);
    text = malloc((size_t)n + 1);
    if (!text || fread(text, 1, (size_t)n, f) != (size_t)n) { perror(path); exit(2); }
    text[n] = 0;
    text_len = (size_t)n;
    fclose(f);
}

static void push(size_t at, size_t len, int ident)
{
    if (ntok == captok) {
        captok = captok ? 2 * captok : 4096;
        toks = realloc(toks, captok * sizeof *toks);
        if (!toks) exit(2);
    }
    toks[ntok++] = (Tok){at, len, ident, 0};
}

/* Identifiers and the punctuation the analysis needs; comments and strings skipped. */
static void tokenize(void)
{
    ntok = 0;
    size_t i = 0;
    while (i < text_len) {
        char c = text[i];
        if (c == '/' && text[i + 1] == '/') {
            while (i < text_len && text[i] != '\n') i++;
        } else if (c == '/' && text[i + 1] == '*') {
            i += 2;
            while (i < text_len && !(text[i] == '*' && text[i + 1] == '/')) i++;
            i += 2;
        } else if (c == '"') {
            i++;
            while (i < text_len && text[i] != '"') i += text[i] == '\\' ? 2 : 1;
            i++;
        } else if (isdigit((unsigned char)c) || (c == '.' && isdigit((unsigned char)text[i + 1]))) {
            while (i < text_len && (isdigit((unsigned char)text[i]) || text[i] == '.')) i++;
            if ((text[i] == 'e' || text[i] == 'E') &&
                (isdigit((unsigned char)text[i + 1]) ||
                 ((text[i + 1] == '+' || text[i + 1] == '-') && isdigit((unsigned char)text[i + 2])))) {
                i += 2;
                while (i < text_len && isdigit((unsigned char)text[i])) i++;
            }
        } else if (isalpha((unsigned char)c) || c == '_') {
            size_t s = i;
            while (i < text_len && (isalnum((unsigned char)text[i]) || text[i] == '_')) i++;
            push(s, i - s, 1);
        } else {
            if (strchr("#(){},", c)) push(i, 1, 0);
            i++;
        }
    }
}

static int builtin_axis(const char *n) { return !strcmp(n, "x") || !strcmp(n, "y") || !strcmp(n, "z"); }

/* The names a file declares for macros and functions; function parameters' tokens marked. */
static void analyse(int record_public)
{
    int nfun = 0;
    for (size_t i = 0; i < ntok; i++) {
        if (tok_is(i, "#") && tok_is(i + 1, "macro") && toks[i + 2].ident && tok_is(i + 3, "(")) {
            const char *m = tok_str(i + 2);
            if (record_public && strncmp(m, "Iris_", 5) == 0 && strncmp(m, PRIV, 6) != 0) names_add(&macros_public, m);
            for (size_t j = i + 4; j < ntok && !tok_is(j, ")"); j++)
                if (toks[j].ident) names_add(&locals, tok_str(j));
        } else if (tok_is(i, "#") && tok_is(i + 1, "local") && toks[i + 2].ident) {
            names_add(&locals, tok_str(i + 2));
        } else if (tok_is(i, "#") && tok_is(i + 1, "for") && tok_is(i + 2, "(") && toks[i + 3].ident) {
            names_add(&locals, tok_str(i + 3));
        } else if (toks[i].ident && tok_is(i, "function") && tok_is(i + 1, "(")) {
            nfun++;
            size_t j = i + 2;
            for (; j < ntok && !tok_is(j, ")"); j++)
                if (toks[j].ident && !builtin_axis(tok_str(j))) {
                    names_add(&fparams, tok_str(j));
                    toks[j].fparam = nfun;
                }
            if (!tok_is(j + 1, "{")) continue;
            /* the body: a name of a parameter there is the parameter */
            size_t open = j + 1, k = open;
            int depth = 0;
            for (; k < ntok; k++) {
                if (tok_is(k, "{")) depth++;
                if (tok_is(k, "}") && --depth == 0) break;
            }
            for (size_t p = i + 2; p < j; p++) {
                if (!toks[p].fparam) continue;
                for (size_t q = open; q < k; q++)
                    if (toks[q].ident && toks[q].len == toks[p].len &&
                        memcmp(text + toks[q].at, text + toks[p].at, toks[p].len) == 0)
                        toks[q].fparam = nfun;
            }
        }
    }
}

/* Names whose plain private form is taken by a macro of iris.inc's own. */
static const char *const overrides[][2] = {
    {"Rain", "Iris__Rain_Density"}, /* Iris__Rain(..., Rain, Rain_F) */
    {"Sun_T", "Iris__Sun_T_Fn"},    /* #local Sun_T = Iris__Sun_T(...) */
};

static const char *private_local(const char *n)
{
    static char buf[300];
    if (strncmp(n, PRIV, 6) == 0) return n;
    for (size_t i = 0; i < sizeof overrides / sizeof overrides[0]; i++)
        if (!strcmp(n, overrides[i][0])) return overrides[i][1];
    snprintf(buf, sizeof buf, PRIV "%s", strncmp(n, "Iris_", 5) == 0 ? n + 5 : n);
    return buf;
}

static const char *private_arg(const char *n)
{
    static char buf[300];
    if (strncmp(n, ARG, strlen(ARG)) == 0) return n;
    snprintf(buf, sizeof buf, ARG "%s", strncmp(n, PRIV, 6) == 0 ? n + 6 : strncmp(n, "Iris_", 5) == 0 ? n + 5 : n);
    return buf;
}

/* The names block for these (private) names. */
static void write_block(FILE *f, Names *loc, Names *arg)
{
    names_sort(loc);
    names_sort(arg);
    fputs(BLOCK_BEGIN " (tests/tools/sdlnames.c writes this block: build/bin/sdlnames rename povinc/iris.inc --part povinc/iris_internal.inc) ----\n"
          "// Every macro parameter, #local, loop variable and function parameter in this file is\n"
          "// private (Iris__*; a function's parameters Iris__Arg_*, nothing else's name), so a scene's\n"
          "// names never meet them: POV-Ray refuses a function parameter the scene has declared, and\n"
          "// a #local the scene has declared as a macro. A scene that declares one is told so here.\n"
          "#macro Iris__Name_Clash(Iris__Name)\n"
          "  #error concat(\"iris.inc: the scene declares \", Iris__Name, \", which iris.inc uses internally: rename it\")\n"
          "#end\n"
          "// The functions' parameters, checked again at the start of each public macro.\n"
          "#macro Iris__Check_Names()\n", f);
    for (size_t i = 0; i < arg->n; i++)
        fprintf(f, "  #ifdef (%s) Iris__Name_Clash(\"%s\") #end\n", arg->v[i], arg->v[i]);
    fputs("#end\n"
          "Iris__Check_Names()\n"
          "// The macros' parameters, #locals and loop variables.\n", f);
    for (size_t i = 0; i < loc->n; i++)
        fprintf(f, "#ifdef (%s) Iris__Name_Clash(\"%s\") #end\n", loc->v[i], loc->v[i]);
    fputs(BLOCK_END "\n", f);
}

/* Where the block is (or goes: after the include guard's #version line). */
static void block_span(size_t *b, size_t *e)
{
    char *s = strstr(text, BLOCK_BEGIN), *t;
    if (s && (t = strstr(s, BLOCK_END))) {
        *b = (size_t)(s - text);
        *e = (size_t)(t - text) + strlen(BLOCK_END) + 1;
        return;
    }
    s = strstr(text, "#declare Iris__Inc_Temp = version;\n#version 3.7;\n");
    if (!s) { fprintf(stderr, "sdlnames: no include guard to put the names block after\n"); exit(2); }
    *b = *e = (size_t)(s - text) + strlen("#declare Iris__Inc_Temp = version;\n#version 3.7;\n");
}

static int block_start_tok(size_t i, size_t b, size_t e) { return toks[i].at >= b && toks[i].at < e; }

/* The text with the names block and every public macro's check as rename writes them. */
static int part_mode; /* the text is a part of iris.inc: no names block of its own */

static char *renamed(size_t *out_len)
{
    size_t b = text_len + 1, e = text_len + 1;
    if (!part_mode) block_span(&b, &e);
    /* the file's other names (not locals, not function parameters), to refuse a rename
     * onto one: a local may share a name with other macros' locals, never with a global
     * or a macro */
    Names all = {0};
    for (size_t i = 0; i < ntok; i++)
        if (toks[i].ident && !block_start_tok(i, b, e) && !toks[i].fparam && !names_has(&locals, tok_str(i)))
            names_add(&all, tok_str(i));
    Names loc = {0}, arg = {0};
    names_add(&loc, "Iris__Name"); /* the block's own macro's parameter */
    for (size_t i = 0; i < locals.n; i++) {
        const char *p = private_local(locals.v[i]);
        if (strcmp(p, locals.v[i]) && names_has(&all, p)) fault("rename", "would meet a name the file has", p);
        names_add(&loc, p);
    }
    for (size_t i = 0; i < fparams.n; i++) {
        const char *p = private_arg(fparams.v[i]);
        if (strcmp(p, fparams.v[i]) && names_has(&all, p)) fault("rename", "would meet a name the file has", p);
        names_add(&arg, p);
    }
    char *out;
    FILE *f = open_memstream(&out, out_len);
    size_t at = 0;
    for (size_t i = 0; i < ntok; i++) {
        if (toks[i].at < at) continue; /* inside the old block */
        if (block_start_tok(i, b, e)) continue;
        if (toks[i].at >= e && at <= b) {
            fwrite(text + at, 1, b - at, f);
            write_block(f, &loc, &arg);
            at = e;
        }
        fwrite(text + at, 1, toks[i].at - at, f);
        at = toks[i].at;
        if (toks[i].ident) {
            const char *n = tok_str(i);
            const char *p = toks[i].fparam ? private_arg(n) : names_has(&locals, n) ? private_local(n) : n;
            fputs(p, f);
            at += toks[i].len;
            /* a public macro's parameter list: Iris__Check_Names() first in its body */
            if (i >= 2 && tok_is(i - 1, "macro") && tok_is(i - 2, "#") && names_has(&macros_public, n)) {
                size_t j = i + 1;
                while (j < ntok && !tok_is(j, ")")) j++;
                if (j + 1 < ntok && !tok_is(j + 1, "Iris__Check_Names")) {
                    for (size_t q = i + 1; q <= j; q++) {
                        const char *m = toks[q].ident ? tok_str(q) : NULL;
                        fwrite(text + at, 1, toks[q].at - at, f);
                        fputs(m ? private_local(m) : tok_str(q), f);
                        at = toks[q].at + toks[q].len;
                    }
                    i = j;
                    fputs(" Iris__Check_Names()", f);
                }
            }
        } else {
            fwrite(text + at, 1, toks[i].len, f);
            at += toks[i].len;
        }
    }
    fwrite(text + at, 1, text_len - at, f);
    fclose(f);
    return out;
}

static void load(const char *path, int record_public)
{
    read_file(path);
    tokenize();
    analyse(record_public);
}

/* The command line: IRIS.INC, its parts (--part FILE) and other includes, in order. */
typedef struct {
    const char *front;
    char **parts, **incs;
    int nparts, nincs;
} Args;

static Args args_read(int argc, char **argv)
{
    Args a = {argv[2], calloc((size_t)argc, sizeof(char *)), calloc((size_t)argc, sizeof(char *)), 0, 0};
    if (!a.parts || !a.incs) exit(2);
    for (int i = 3; i < argc; i++) {
        if (!strcmp(argv[i], "--part") && i + 1 < argc) a.parts[a.nparts++] = argv[++i];
        else a.incs[a.nincs++] = argv[i];
    }
    return a;
}

/* Each part as rename leaves it: written in place (WRITE), else a fault where it is not;
 * its private locals and function parameters added to LOC and ARG for the front's block. */
static void parts_pass(const Args *a, int write, Names *loc, Names *arg)
{
    for (int k = 0; k < a->nparts; k++) {
        const char *path = a->parts[k];
        locals.n = fparams.n = macros_public.n = 0;
        load(path, 1);
        if (macros_public.n) fault(path, "a public macro (Iris_*) belongs in iris.inc's front, not in a part", macros_public.v[0]);
        part_mode = 1;
        size_t n;
        char *out = renamed(&n);
        part_mode = 0;
        for (size_t i = 0; i < locals.n; i++) names_add(loc, private_local(locals.v[i]));
        for (size_t i = 0; i < fparams.n; i++) names_add(arg, private_arg(fparams.v[i]));
        if (write) {
            FILE *f = fopen(path, "wb");
            if (!f || fwrite(out, 1, n, f) != n || fclose(f)) { perror(path); exit(2); }
        } else if (n != text_len || memcmp(out, text, n)) {
            fault(path, "not as `sdlnames rename` leaves it (a name not private)", NULL);
        }
        free(out);
    }
    locals.n = fparams.n = macros_public.n = 0;
}

/* The front loaded, with its parts' names for its block. */
static void front_load(const Args *a, const Names *loc, const Names *arg)
{
    load(a->front, 1);
    for (size_t i = 0; i < loc->n; i++) names_add(&locals, loc->v[i]);
    for (size_t i = 0; i < arg->n; i++) names_add(&fparams, arg->v[i]);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: sdlnames rename|check|names|plain IRIS.INC [--part PART...] [INC...]; sdlnames idents INC...\n");
        return 2;
    }
    const char *mode = argv[1], *inc = argv[2];
    if (!strcmp(mode, "idents")) {
        Names all = {0};
        for (int a = 2; a < argc; a++) {
            read_file(argv[a]);
            tokenize();
            for (size_t i = 0; i < ntok; i++)
                if (toks[i].ident && strncmp(tok_str(i), "Iris_", 5)) names_add(&all, tok_str(i));
        }
        names_sort(&all);
        for (size_t i = 0; i < all.n; i++) puts(all.v[i]);
        return 0;
    }
    Args av = args_read(argc, argv);
    Names part_loc = {0}, part_arg = {0};
    if (!strcmp(mode, "names") || !strcmp(mode, "plain")) {
        parts_pass(&av, 0, &part_loc, &part_arg);
        faults = 0; /* listing, not checking */
        front_load(&av, &part_loc, &part_arg);
        Names all = {0};
        for (size_t i = 0; i < locals.n; i++) names_add(&all, locals.v[i]);
        for (size_t i = 0; i < fparams.n; i++) names_add(&all, fparams.v[i]);
        names_sort(&all);
        for (size_t i = 0; i < all.n; i++) {
            const char *n = all.v[i];
            if (!strcmp(mode, "plain")) {
                for (size_t k = 0; k < sizeof overrides / sizeof overrides[0]; k++)
                    if (!strcmp(n, overrides[k][1])) puts(overrides[k][0]);
                if (!strncmp(n, ARG, strlen(ARG))) n += strlen(ARG);
                else if (!strncmp(n, PRIV, 6)) n += 6;
            }
            puts(n);
        }
        return 0;
    }
    if (!strcmp(mode, "rename")) {
        parts_pass(&av, 1, &part_loc, &part_arg);
        front_load(&av, &part_loc, &part_arg);
        size_t n;
        char *out = renamed(&n);
        if (faults) return 1;
        FILE *f = fopen(inc, "wb");
        if (!f || fwrite(out, 1, n, f) != n || fclose(f)) { perror(inc); return 2; }
        return 0;
    }
    if (strcmp(mode, "check")) { fprintf(stderr, "sdlnames: unknown mode %s\n", mode); return 2; }
    parts_pass(&av, 0, &part_loc, &part_arg);
    /* every file's names private; function parameters Iris__Arg_ and in iris.inc's block */
    Names args_all = {0};
    int nfiles = 1 + av.nparts + av.nincs;
    for (int a = nfiles - 1; a >= 0; a--) {
        const char *path = a == 0 ? av.front : a <= av.nparts ? av.parts[a - 1] : av.incs[a - 1 - av.nparts];
        locals.n = fparams.n = 0;
        load(path, a == 0);
        for (size_t i = 0; i < locals.n; i++)
            if (strncmp(locals.v[i], PRIV, 6)) fault(path, "a macro parameter, #local or loop variable not named Iris__*", locals.v[i]);
            else if (!strncmp(locals.v[i], ARG, strlen(ARG))) fault(path, "Iris__Arg_* is for function parameters alone, here a macro's name", locals.v[i]);
        for (size_t i = 0; i < fparams.n; i++) {
            if (strncmp(fparams.v[i], ARG, strlen(ARG))) fault(path, "a function parameter not named Iris__Arg_*", fparams.v[i]);
            names_add(&args_all, fparams.v[i]);
        }
        /* a function parameter's name anywhere else breaks its function's parse */
        for (size_t i = 0; i < ntok; i++)
            if (toks[i].ident && !toks[i].fparam && !strncmp(text + toks[i].at, ARG, strlen(ARG))) {
                size_t b, e;
                if (a == 0) { block_span(&b, &e); if (toks[i].at >= b && toks[i].at < e) continue; }
                fault(path, "a function parameter's name used outside its function", tok_str(i));
            }
    }
    /* iris.inc (loaded last): its block as rename would write it, with every file's
     * parameters and its parts' locals */
    for (size_t i = 0; i < args_all.n; i++) names_add(&fparams, args_all.v[i]);
    for (size_t i = 0; i < part_loc.n; i++) names_add(&locals, part_loc.v[i]);
    size_t n;
    char *out = renamed(&n);
    if (n != text_len || memcmp(out, text, n)) {
        /* say where */
        size_t k = 0;
        while (k < n && k < text_len && out[k] == text[k]) k++;
        size_t line = 1;
        for (size_t q = 0; q < k; q++) line += text[q] == '\n';
        char where[64];
        snprintf(where, sizeof where, "line %zu", line);
        fault(inc, "not as `sdlnames rename` leaves it (its names block, a public macro's check, or a name) from", where);
    }
    return faults ? 1 : 0;
}
