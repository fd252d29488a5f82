/* strace.c — what a step opened, from its strace log (strace.h).
 *
 * The log is read a line at a time: a call another thread interrupted is held by its pid
 * until its "resumed" line completes it; each complete open's path is decoded (strace's
 * C string, every byte \xNN), classed (read, absent, written), mapped through the working
 * folder's links, dropped when it is the folder's own or the system's, and noted once in
 * a set of its class, the first of each in a list in the log's order. */
#define _POSIX_C_SOURCE 200809L
#include "strace.h"

#include "hash.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>

/* ---- string sets and lists -------------------------------------------------------------- */

/* A set of strings it owns (open addressing, at most half full). */
typedef struct {
    char **slot;
    size_t cap, n;
} strset;

static char **set_slot(char **slot, size_t cap, const char *s)
{
    size_t i = (size_t)hash_str(s) & (cap - 1);
    while (slot[i] && strcmp(slot[i], s))
        i = (i + 1) & (cap - 1);
    return &slot[i];
}

static int set_has(const strset *s, const char *str) { return s->cap && *set_slot(s->slot, s->cap, str); }

static int set_grow(strset *s)
{
    size_t cap = s->cap ? 2 * s->cap : 64;
    char **slot = calloc(cap, sizeof *slot);
    if (!slot)
        return -1;
    for (size_t i = 0; i < s->cap; i++)
        if (s->slot[i])
            *set_slot(slot, cap, s->slot[i]) = s->slot[i];
    free(s->slot);
    s->slot = slot, s->cap = cap;
    return 0;
}

/* Adds a copy of str; returns the set's copy (*added 1 if new), or NULL out of memory. */
static const char *set_add(strset *s, const char *str, int *added)
{
    *added = 0;
    if (2 * (s->n + 1) > s->cap && set_grow(s))
        return NULL;
    char **at = set_slot(s->slot, s->cap, str);
    if (!*at) {
        if (!(*at = strdup(str)))
            return NULL;
        s->n++, *added = 1;
    }
    return *at;
}

static void set_free(strset *s)
{
    for (size_t i = 0; i < s->cap; i++)
        free(s->slot[i]);
    free(s->slot);
    memset(s, 0, sizeof *s);
}

/* Strings in order (borrowed). */
typedef struct {
    const char **v;
    int n, cap;
} plist;

static int list_push(plist *l, const char *s)
{
    if (l->n == l->cap) {
        int cap = l->cap ? 2 * l->cap : 64;
        const char **v = realloc(l->v, (size_t)cap * sizeof *v);
        if (!v)
            return -1;
        l->v = v, l->cap = cap;
    }
    l->v[l->n++] = s;
    return 0;
}

/* What a step opened: each path once, in order (strace_opens' sets). */
struct strace_sets {
    strset read_set, absent_set, written;
    plist reads, absent;
};
typedef struct strace_sets deps;

static void deps_free(deps *d)
{
    set_free(&d->read_set);
    set_free(&d->absent_set);
    set_free(&d->written);
    free(d->reads.v);
    free(d->absent.v);
}

typedef enum { HOW_READ, HOW_ABSENT, HOW_WRITTEN } open_how;

/* Notes an open of PATH. 0, or -1 out of memory. */
static int deps_add(deps *d, open_how how, const char *path)
{
    strset *set = how == HOW_READ ? &d->read_set : how == HOW_ABSENT ? &d->absent_set : &d->written;
    plist *list = how == HOW_READ ? &d->reads : how == HOW_ABSENT ? &d->absent : NULL;
    int added;
    const char *s = set_add(set, path, &added);
    if (!s)
        return -1;
    return added && list ? list_push(list, s) : 0;
}

/* ---- paths ------------------------------------------------------------------------------ */

static int starts(const char *s, const char *prefix) { return strncmp(s, prefix, strlen(prefix)) == 0; }

static int ends(const char *s, const char *suffix)
{
    size_t a = strlen(s), b = strlen(suffix);
    return a >= b && strcmp(s + a - b, suffix) == 0;
}

/* Not a dependency, by where the system keeps it (never by its name's shape: a scene in
 * a folder "proj.so.1" is the scene's): the kernel's files, the loader's cache, locales and
 * the C library's character set modules. Shared libraries are dependencies, by content, as
 * POV-Ray's own program is (a library updated renders again). */
static int system_file(const char *p)
{
    static const char *const prefix[] = {"/proc/", "/sys/", "/dev/", "/etc/ld.so.", "/usr/lib/locale/",
                                         "/usr/share/locale/"};
    for (size_t i = 0; i < sizeof prefix / sizeof prefix[0]; i++)
        if (starts(p, prefix[i]))
            return 1;
    if (!strcmp(p, "/etc/localtime"))
        return 1;
    return (starts(p, "/usr/lib/") || starts(p, "/lib/")) && strstr(p, "/gconv/");
}

/* Whether relative path REL leaves its folder ("..", "a/../.."). */
static int climbs_out(const char *rel)
{
    int depth = 0;
    while (*rel) {
        size_t len = strcspn(rel, "/");
        if (len == 2 && rel[0] == '.' && rel[1] == '.') {
            if (--depth < 0)
                return 1;
        } else if (len && !(len == 1 && rel[0] == '.')) {
            depth++;
        }
        rel += len;
        rel += *rel == '/';
    }
    return 0;
}

/* A + B + C, malloc'd (NULL out of memory). */
static char *join3(const char *a, size_t alen, const char *b, const char *c)
{
    size_t blen = strlen(b), clen = strlen(c);
    char *s = malloc(alen + blen + clen + 1);
    if (s) {
        memcpy(s, a, alen);
        memcpy(s + alen, b, blen);
        memcpy(s + alen + blen, c, clen + 1);
    }
    return s;
}

static size_t trimmed_len(const char *dir)
{
    size_t n = strlen(dir);
    while (n > 1 && dir[n - 1] == '/')
        n--;
    return n;
}

/* Where the step's folder is, and its links. */
typedef struct {
    const char *dir;
    size_t len;
    const strace_link *link;
    int nlinks;
} workdir;

/* REL, relative to the working folder: its link's target's path, or NULL in *out when it
 * is the folder's own. 0, or -1 out of memory. */
static int resolve_relative(const workdir *w, const char *rel, char **out)
{
    *out = NULL;
    while (rel[0] == '.' && rel[1] == '/')
        for (rel += 2; *rel == '/'; rel++) {}
    if (starts(rel, "in/")) {
        const char *name = rel + 3, *rest = name + strcspn(name, "/");
        for (int i = 0; i < w->nlinks; i++)
            if (strlen(w->link[i].name) == (size_t)(rest - name) && !strncmp(w->link[i].name, name, rest - name)) {
                const char *t = w->link[i].target;
                return (*out = join3(t, trimmed_len(t), rest, "")) ? 0 : -1;
            }
        return 0;
    }
    if (climbs_out(rel))
        return (*out = join3(w->dir, w->len, "/", rel)) ? 0 : -1;
    return 0;
}

/* What the log's PATH is recorded as (malloc'd into *out), or NULL: not recorded. 0, or -1
 * out of memory. */
static int resolve(const workdir *w, const char *path, char **out)
{
    *out = NULL;
    int rc;
    if (path[0] != '/')
        rc = resolve_relative(w, path, out);
    else if (!strncmp(path, w->dir, w->len) && (path[w->len] == '/' || !path[w->len]))
        rc = resolve_relative(w, path + w->len + (path[w->len] == '/'), out);
    else
        rc = (*out = strdup(path)) ? 0 : -1;
    if (*out && system_file(*out))
        free(*out), *out = NULL;
    return rc;
}

/* ---- the strace log --------------------------------------------------------------------- */

/* Decodes the C string literal at s (just after its '"'), as strace writes it (-xx: every
 * byte \xNN), into a malloc'd *out; *end: just after its closing '"'. 1, 0 (not one), or
 * -1 out of memory. */
static int decode_quoted(const char *s, char **out, const char **end)
{
    char *d = malloc(strlen(s) + 1);
    size_t n = 0;
    int byte;
    if (!d)
        return -1;
    while (*s && *s != '"') {
        if (*s != '\\') {
            d[n++] = *s++;
        } else if (s[1] == 'x' && (byte = hash_hex_byte(s + 2)) >= 0) {
            d[n++] = (char)byte, s += 4;
        } else if (s[1] >= '0' && s[1] <= '7') {
            int v = 0, k = 1;
            for (; k <= 3 && s[k] >= '0' && s[k] <= '7'; k++)
                v = v * 8 + s[k] - '0';
            d[n++] = (char)v, s += k;
        } else if (s[1] && strchr("\\\"nrtvfab", s[1])) {
            static const char from[] = "\\\"nrtvfab", to[] = "\\\"\n\r\t\v\f\a\b";
            d[n++] = to[strchr(from, s[1]) - from], s += 2;
        } else {
            break;
        }
    }
    d[n] = '\0';
    if (*s != '"' || strlen(d) != n || !n) {
        free(d);
        return 0;
    }
    *out = d, *end = s + 1;
    return 1;
}

/* Whether the call's result (after its arguments) is a file descriptor: "... = 3". */
static int returned_fd(const char *rest)
{
    const char *eq = NULL;
    for (const char *s = strstr(rest, " = "); s; s = strstr(s + 1, " = "))
        eq = s;
    if (!eq || !eq[3])
        return 0;
    for (eq += 3; *eq; eq++)
        if (*eq < '0' || *eq > '9')
            return 0;
    return 1;
}

/* An open call's path and what it did (CALL: the line after the pid). 1, 0 (not an open,
 * or one that does not count), or -1 out of memory. */
static int parse_open(const char *call, char **path, open_how *how)
{
    int creat = starts(call, "creat("), at = starts(call, "openat(");
    if (!creat && !at && !starts(call, "open("))
        return 0;
    const char *args = strchr(call, '(') + 1, *q = strchr(args, '"'), *rest;
    int cwd = !at || starts(args, "AT_FDCWD");
    if (!q)
        return 0;
    int rc = decode_quoted(q + 1, path, &rest);
    if (rc <= 0)
        return rc;
    if ((!cwd && (*path)[0] != '/') || strstr(rest, "O_DIRECTORY")) {
        free(*path);
        return 0;
    }
    if (creat || strstr(rest, "O_WRONLY") || strstr(rest, "O_RDWR") || strstr(rest, "O_CREAT"))
        *how = HOW_WRITTEN;
    else if (strstr(rest, "= -1 ENOENT"))
        *how = HOW_ABSENT;
    else if (returned_fd(rest))
        *how = HOW_READ;
    else {
        free(*path);
        return 0;
    }
    return 1;
}

/* Calls another thread interrupted, by pid, until resumed. */
typedef struct {
    long *pid;
    char **text;
    int n, cap;
} pending;

static int pending_take(pending *p, long pid, char **text)
{
    for (int i = 0; i < p->n; i++)
        if (p->pid[i] == pid) {
            *text = p->text[i];
            p->pid[i] = p->pid[--p->n], p->text[i] = p->text[p->n];
            return 1;
        }
    return 0;
}

static int pending_put(pending *p, long pid, const char *text, size_t len)
{
    char *old;
    if (pending_take(p, pid, &old))
        free(old);
    if (p->n == p->cap) {
        int cap = p->cap ? 2 * p->cap : 16;
        long *pids = realloc(p->pid, (size_t)cap * sizeof *pids);
        if (pids)
            p->pid = pids;
        char **texts = pids ? realloc(p->text, (size_t)cap * sizeof *texts) : NULL;
        if (!texts)
            return -1;
        p->text = texts, p->cap = cap;
    }
    char *s = malloc(len + 1);
    if (!s)
        return -1;
    memcpy(s, text, len);
    s[len] = '\0';
    p->pid[p->n] = pid, p->text[p->n++] = s;
    return 0;
}

static void pending_free(pending *p)
{
    for (int i = 0; i < p->n; i++)
        free(p->text[i]);
    free(p->pid);
    free(p->text);
}

/* The line's pid ("123 call", "[pid 123] call"; 0 when none) and where its call starts. */
static const char *split_pid(const char *line, long *pid)
{
    const char *s = line + (starts(line, "[pid ") ? 5 : 0);
    char *end;
    *pid = 0;
    if (*s >= '0' && *s <= '9') {
        long v = strtol(s, &end, 10);
        if (*end == ']')
            end++;
        if (*end == ' ') {
            *pid = v;
            for (s = end; *s == ' '; s++) {}
            return s;
        }
    }
    return line;
}

/* One call (complete), noted in d. 0, or -1 out of memory. */
static int note_call(deps *d, const workdir *w, const char *call)
{
    char *path, *rec;
    open_how how;
    int rc = parse_open(call, &path, &how);
    if (rc <= 0)
        return rc;
    rc = resolve(w, path, &rec);
    free(path);
    if (rc == 0 && rec)
        rc = deps_add(d, how, rec);
    free(rec);
    return rc;
}

/* One line of the log. 0, or -1 out of memory. */
static int note_line(deps *d, pending *p, const workdir *w, const char *line)
{
    static const char unfinished[] = " <unfinished ...>";
    long pid;
    const char *call = split_pid(line, &pid);
    if (ends(call, unfinished))
        return pending_put(p, pid, call, strlen(call) - (sizeof unfinished - 1));
    if (!starts(call, "<... ") || !strstr(call, " resumed>"))
        return note_call(d, w, call);
    char *head, *whole;
    if (!pending_take(p, pid, &head))
        return 0;
    const char *tail = strstr(call, " resumed>") + 9;
    whole = join3(head, strlen(head), tail, "");
    free(head);
    if (!whole)
        return -1;
    int rc = note_call(d, w, whole);
    free(whole);
    return rc;
}

/* The log's opens into d. 0, -1 when it cannot be read (errno), or -2 out of memory. */
static int read_trace(const char *trace, const workdir *w, deps *d)
{
    FILE *f = fopen(trace, "r");
    if (!f)
        return -1;
    pending p = {0};
    char *line = NULL;
    size_t cap = 0;
    ssize_t len;
    int rc = 0;
    errno = 0;
    while (rc == 0 && (len = getline(&line, &cap, f)) >= 0) {
        if (len && line[len - 1] == '\n')
            line[--len] = '\0';
        if ((size_t)len == strlen(line))
            rc = note_line(d, &p, w, line);
    }
    int bad = rc == 0 && ferror(f);
    free(line);
    pending_free(&p);
    fclose(f);
    if (rc)
        return -2;
    if (bad)
        return errno = errno ? errno : EIO, -1;
    return 0;
}

/* ---- the opens -------------------------------------------------------------------------- */

/* OPENS empty, with their sets (NULL out of memory). */
static deps *opens_start(strace_opens *opens)
{
    memset(opens, 0, sizeof *opens);
    return opens->sets = calloc(1, sizeof *opens->sets);
}

/* OPENS' lists as their sets have them; returns rc. */
static int opens_done(strace_opens *opens, int rc)
{
    deps *d = opens->sets;
    if (d) {
        opens->read = (strace_paths){d->reads.v, d->reads.n};
        opens->absent = (strace_paths){d->absent.v, d->absent.n};
    }
    return rc;
}

int strace_read(const char *trace, const char *wdir, const strace_link *links, int nlinks, strace_opens *opens)
{
    workdir w = {wdir, trimmed_len(wdir), links, nlinks};
    deps *d = opens_start(opens);
    return opens_done(opens, d ? read_trace(trace, &w, d) : -2);
}

int strace_known(const char *const *paths, int n, strace_opens *opens)
{
    deps *d = opens_start(opens);
    int rc = d ? 0 : -2;
    for (int i = 0; rc == 0 && i < n; i++)
        if (deps_add(d, HOW_READ, paths[i]))
            rc = -2;
    return opens_done(opens, rc);
}

int strace_wrote(const strace_opens *opens, const char *path)
{
    return opens->sets && set_has(&opens->sets->written, path);
}

void strace_free(strace_opens *opens)
{
    if (opens->sets)
        deps_free(opens->sets);
    free(opens->sets);
    memset(opens, 0, sizeof *opens);
}

