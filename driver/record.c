/* record.c — a step's record of what it read, by content, and why it must run again
 * (record.h): the record's text, written and read back.
 *
 * Writing: what the step opened (strace.c: from its strace log, or as the step gives it),
 * less the files it also wrote; then every read file hashed (hash.c; the zero hash for one
 * changed since the step began) and the record written whole (temporary file, fsync,
 * rename). Reading: the record parsed at once, then the checks in record.h's order, each
 * file hashed through hash.c's per-process cache, so a render's passes sharing tables
 * and includes hash each of them once. */
#define _POSIX_C_SOURCE 200809L
#include "record.h"

#include "../common/files.h"
#include "hash.h"

#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define HASH_LEN 64
#define RECORD_MAX (256L << 20)   /* a bigger "record" is no record of ours: damaged */

static const char zero_hash[HASH_HEX] =
    "0000000000000000000000000000000000000000000000000000000000000000";

static int fail(char *err, size_t errlen, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static int fail(char *err, size_t errlen, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    if (err && errlen)
        vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
    return -1;
}

/* ---- escaping ------------------------------------------------------------------------- */

/* Whether byte c stands for itself in an escaped text (spaces: key lines keep theirs). */
static int plain(unsigned char c, int spaces)
{
    return c != '\\' && c < 0x7f && (c > 0x20 || (spaces && c == 0x20));
}

/* Writes c's escaped form into e (up to 4 bytes and a NUL); returns its length. */
static int escape_byte(unsigned char c, int spaces, char e[5])
{
    static const char hex[] = "0123456789abcdef";
    if (plain(c, spaces)) {
        e[0] = (char)c, e[1] = '\0';
        return 1;
    }
    if (c == '\\') {
        e[0] = e[1] = '\\', e[2] = '\0';
        return 2;
    }
    e[0] = '\\', e[1] = 'x', e[2] = hex[c >> 4], e[3] = hex[c & 15], e[4] = '\0';
    return 4;
}

/* s escaped into out (size n); 0, or -1 when it does not fit. */
static int escape_to(const char *s, char *out, size_t n, int spaces)
{
    size_t len = 0;
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        char e[5];
        size_t w = (size_t)escape_byte(*p, spaces, e);
        if (len + w >= n) {
            if (n)
                out[0] = '\0';
            return -1;
        }
        memcpy(out + len, e, w);
        len += w;
    }
    if (!n)
        return -1;
    out[len] = '\0';
    return 0;
}

/* s escaped, malloc'd (NULL when out of memory). */
static char *escaped(const char *s, int spaces)
{
    size_t n = 4 * strlen(s) + 1;
    char *e = malloc(n);
    if (e && escape_to(s, e, n, spaces))
        e[0] = '\0';
    return e;
}

/* Decodes escaped s into out (size n; out may be s itself; NULL only checks). Returns the
 * decoded length, or -1 (a bad escape, an unescaped byte that needed one, no room). */
static long unescape_to(const char *s, char *out, size_t n, int spaces)
{
    size_t len = 0;
    int byte;
    while (*s) {
        unsigned char c = (unsigned char)*s;
        if (c == '\\' && s[1] == '\\') {
            s += 2;
        } else if (c == '\\' && s[1] == 'x' && (byte = hash_hex_byte(s + 2)) >= 0) {
            c = (unsigned char)byte;
            s += 4;
            if (!c)
                return -1;
        } else if (plain(c, spaces)) {
            s++;
        } else {
            return -1;
        }
        if (out) {
            if (len + 1 >= n)
                return -1;
            out[len] = (char)c;
        }
        len++;
    }
    if (out)
        out[len] = '\0';
    return (long)len;
}

int rec_escape(const char *s, char *out, size_t n) { return escape_to(s, out, n, 0); }

int rec_unescape(const char *s, char *out, size_t n)
{
    if (!n)
        return -1;
    return unescape_to(s, out, n, 0) < 0 ? -1 : 0;
}

/* Whether RAW, escaped, is ESC (no allocation). */
static int escaped_equal(const char *raw, const char *esc, int spaces)
{
    for (const unsigned char *p = (const unsigned char *)raw; *p; p++) {
        char e[5];
        size_t w = (size_t)escape_byte(*p, spaces, e);
        if (strncmp(esc, e, w))
            return 0;
        esc += w;
    }
    return *esc == '\0';
}

/* ---- the key ---------------------------------------------------------------------------- */

static int key_failed(rec_key *k)
{
    k->failed = 1;
    return -1;
}

int rec_key_add(rec_key *k, const char *what, const char *value)
{
    if (k->failed)
        return -1;
    if (!value)
        value = "";
    if (k->n == k->cap) {
        int cap = k->cap ? 2 * k->cap : 16;
        char **line = realloc(k->line, (size_t)cap * sizeof *line);
        if (!line)
            return key_failed(k);
        k->line = line, k->cap = cap;
    }
    size_t a = strlen(what), b = strlen(value);
    char *s = malloc(a + b + 2);
    if (!s)
        return key_failed(k);
    memcpy(s, what, a);
    s[a] = ' ';
    memcpy(s + a + 1, value, b + 1);
    k->line[k->n++] = s;
    return 0;
}

void rec_key_free(rec_key *k)
{
    for (int i = 0; i < k->n; i++)
        free(k->line[i]);
    free(k->line);
    memset(k, 0, sizeof *k);
}

/* ---- writing a record ------------------------------------------------------------------- */

/* How far behind the clock a file's times may be stamped: the kernel stamps them with its
 * coarse clock, which lags by up to a tick (twice that, and at least 10 ms, to be safe). */
static long stamp_lag_ns(void)
{
    struct timespec r;
    long lag = clock_getres(CLOCK_REALTIME_COARSE, &r) == 0 && r.tv_sec == 0 ? 2 * r.tv_nsec : 0;
    return lag > 10000000 ? lag : 10000000;
}

/* Whether file time t may come from START or later. A time of whole seconds is taken for
 * one of a filesystem that keeps no more (its second, or FAT's two, may hold START). */
static int since(struct timespec t, struct timespec start)
{
    if (t.tv_nsec == 0)
        return t.tv_sec + 2 > start.tv_sec;
    long long ns = (long long)(t.tv_sec - start.tv_sec) * 1000000000LL + (t.tv_nsec - start.tv_nsec);
    return ns >= -stamp_lag_ns();
}

/* The hash recorded for a file read: zeros when it changed since START or is gone. Returns
 * 1, or 0 when it is not a regular file (not recorded). */
static int read_hash(const char *path, struct timespec start, char hex[HASH_HEX])
{
    struct stat st;
    memcpy(hex, zero_hash, HASH_HEX);
    if (stat(path, &st))
        return 1;
    if (!S_ISREG(st.st_mode))
        return 0;
    /* by its change time alone: the kernel sets it on every change, where a modification
     * time may be set anywhere (one in the future would render every pass every time) */
    if (since(st.st_ctim, start) || hash_file_stat(path, &st, hex))
        memcpy(hex, zero_hash, HASH_HEX);
    return 1;
}

static int put_escaped(FILE *f, const char *s, int spaces)
{
    char e[5];
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        escape_byte(*p, spaces, e);
        if (fputs(e, f) == EOF)
            return -1;
    }
    return 0;
}

static void put_line(FILE *f, const char *kind, const char *hash, const char *text, int spaces)
{
    fputs(kind, f);
    if (hash)
        fprintf(f, " %s", hash);
    putc(' ', f);
    put_escaped(f, text, spaces);
    putc('\n', f);
}

/* The record's lines into f (errors: ferror(f)). */
static void put_record(FILE *f, const rec_key *key, const char *const *outputs, char (*out_hash)[HASH_HEX],
                       int noutputs, const strace_paths *reads, char (*rhash)[HASH_HEX], const strace_paths *absent)
{
    fputs("iris record 1\n", f);
    for (int i = 0; i < key->n; i++)
        put_line(f, "key", NULL, key->line[i], 1);
    for (int i = 0; i < noutputs; i++)
        put_line(f, "output", out_hash[i], outputs[i], 0);
    for (int i = 0; i < reads->n; i++)
        if (rhash[i][0])
            put_line(f, "read", rhash[i], reads->v[i], 0);
    for (int i = 0; i < absent->n; i++)
        put_line(f, "absent", NULL, absent->v[i], 0);
    fputs("end\n", f);
}

/* Writes the lines to RECORD whole. 0, or -1 with the reason in err. */
static int save(const char *record, const rec_key *key, const char *const *outputs, char (*out_hash)[HASH_HEX],
                int noutputs, const strace_paths *reads, char (*rhash)[HASH_HEX], const strace_paths *absent,
                char *err, size_t errlen)
{
    char *text = NULL;
    size_t n = 0;
    FILE *f = open_memstream(&text, &n);
    int ok = f != NULL;
    if (f) {
        put_record(f, key, outputs, out_hash, noutputs, reads, rhash, absent);
        ok = !ferror(f);
        ok = fclose(f) == 0 && ok;
    }
    ok = ok && files_write_atomic(record, text, n) == 0;
    int saved = errno;
    free(text);
    return ok ? 0 : fail(err, errlen, "cannot write %s: %s", record, strerror(saved ? saved : EIO));
}

/* Hashes outputs and reads, then saves. 0, or -1 with the reason in err. */
static int write_record(const char *record, const rec_key *key, const char *const *outputs, int noutputs,
                        const strace_paths *reads, const strace_paths *absent, struct timespec start, char *err,
                        size_t errlen)
{
    if (key->failed)
        return fail(err, errlen, "cannot write %s: its key is incomplete (out of memory)", record);
    char (*oh)[HASH_HEX] = malloc((size_t)(noutputs + 1) * sizeof *oh);
    char (*rh)[HASH_HEX] = malloc((size_t)(reads->n + 1) * sizeof *rh);
    int rc = oh && rh ? 0 : fail(err, errlen, "out of memory writing %s", record);
    for (int i = 0; rc == 0 && i < noutputs; i++)
        if (hash_file(outputs[i], oh[i]))
            rc = fail(err, errlen, "cannot read the output %s: %s", outputs[i], strerror(errno));
    for (int i = 0; rc == 0 && i < reads->n; i++)
        if (!read_hash(reads->v[i], start, rh[i]))
            rh[i][0] = '\0';
    if (rc == 0)
        rc = save(record, key, outputs, oh, noutputs, reads, rh, absent, err, errlen);
    free(oh);
    free(rh);
    return rc;
}

/* The files the step read and did not also write, in order (the strings the opens'), into
 * files. 0, or -1 out of memory. */
static int only_read(const strace_opens *o, strace_paths *files)
{
    files->n = 0;
    if (!(files->v = malloc(((size_t)o->read.n + 1) * sizeof *files->v)))
        return -1;
    for (int i = 0; i < o->read.n; i++)
        if (!strace_wrote(o, o->read.v[i]))
            files->v[files->n++] = o->read.v[i];
    return 0;
}

int rec_write(const char *record, const rec_key *key, const char *trace, const char *wdir,
              const strace_link *links, int nlinks, const char *const *outputs, int noutputs,
              struct timespec start, char *err, size_t errlen)
{
    strace_opens o;
    strace_paths files = {0};
    int rc = strace_read(trace, wdir, links, nlinks, &o);
    if (rc == -1)
        rc = fail(err, errlen, "cannot read the trace %s: %s", trace, strerror(errno));
    else if (rc)
        rc = fail(err, errlen, "out of memory reading the trace %s", trace);
    else if (only_read(&o, &files))
        rc = fail(err, errlen, "out of memory writing %s", record);
    if (rc == 0)
        rc = write_record(record, key, outputs, noutputs, &files, &o.absent, start, err, errlen);
    free(files.v);
    strace_free(&o);
    return rc;
}

int rec_write_files(const char *record, const rec_key *key, const char *const *reads, int nreads,
                    const char *const *outputs, int noutputs, struct timespec start, char *err,
                    size_t errlen)
{
    strace_opens o;
    int rc = strace_known(reads, nreads, &o) ? fail(err, errlen, "out of memory writing %s", record) : 0;
    if (rc == 0)
        rc = write_record(record, key, outputs, noutputs, &o.read, &o.absent, start, err, errlen);
    strace_free(&o);
    return rc;
}

/* ---- reading a record ------------------------------------------------------------------- */

static int starts(const char *s, const char *prefix) { return strncmp(s, prefix, strlen(prefix)) == 0; }

typedef struct {
    char kind;                /* 'k' key, 'o' output, 'r' read, 'a' absent */
    const char *hash;         /* 'o', 'r' */
    char *text;               /* 'k': as escaped; the others: the path, unescaped */
} rec_line;

typedef struct {
    char *buf;
    rec_line *line;
    int n, reads;
} record;

typedef enum { LOAD_OK, LOAD_MISSING, LOAD_DAMAGED, LOAD_EMPTY, LOAD_NOMEM } load_rc;

/* The whole of FD's file, NUL-terminated, into *buf (*n bytes). */
static load_rc slurp(int fd, char **buf, size_t *n)
{
    struct stat st;
    size_t cap = fstat(fd, &st) == 0 && st.st_size > 0 && st.st_size < RECORD_MAX ? (size_t)st.st_size + 1 : 4096;
    *n = 0;
    if (!(*buf = malloc(cap)))
        return LOAD_NOMEM;
    for (;;) {
        if (*n + 1 >= cap) {
            char *b = cap < (size_t)RECORD_MAX ? realloc(*buf, 2 * cap) : NULL;
            if (!b)
                return cap < (size_t)RECORD_MAX ? LOAD_NOMEM : LOAD_DAMAGED;
            *buf = b, cap *= 2;
        }
        ssize_t got = read(fd, *buf + *n, cap - 1 - *n);
        if (got < 0 && errno == EINTR)
            continue;
        if (got < 0)
            return LOAD_MISSING;
        if (got == 0)
            break;
        *n += (size_t)got;
    }
    (*buf)[*n] = '\0';
    return LOAD_OK;
}

static int is_hash(const char *s)
{
    for (int i = 0; i < HASH_LEN; i++)
        if (!((s[i] >= '0' && s[i] <= '9') || (s[i] >= 'a' && s[i] <= 'f')))
            return 0;
    return s[HASH_LEN] == ' ';
}

/* One line (NUL-terminated, in place). 0, or -1 when it cannot be read. */
static int parse_line(char *s, rec_line *l)
{
    static const struct {
        const char *word;
        char kind;
        int hashed;
    } kinds[] = {{"key ", 'k', 0}, {"output ", 'o', 1}, {"read ", 'r', 1}, {"absent ", 'a', 0}};
    for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++) {
        if (!starts(s, kinds[i].word))
            continue;
        s += strlen(kinds[i].word);
        l->kind = kinds[i].kind, l->hash = NULL, l->text = s;
        if (kinds[i].hashed) {
            if (!is_hash(s))
                return -1;
            l->hash = s, s[HASH_LEN] = '\0', l->text = s += HASH_LEN + 1;
        }
        if (l->kind == 'k')
            return unescape_to(s, NULL, 0, 1) < 0 ? -1 : 0;
        return *s && unescape_to(s, s, strlen(s) + 1, 0) > 0 ? 0 : -1;
    }
    return -1;
}

/* The lines of buf (n bytes): "iris record 1", the rest, "end" last. */
static load_rc parse_record(record *r, size_t n)
{
    static const char head[] = "iris record 1\n", tail[] = "\nend\n";
    char *buf = r->buf;
    if (n == 0)
        return LOAD_EMPTY;
    if (strlen(buf) != n || !starts(buf, head) || n < sizeof head + 3 || strcmp(buf + n - 5, tail))
        return LOAD_DAMAGED;
    buf[n - 4] = '\0';        /* the last line before "end" ends there */
    int lines = 0;
    for (char *s = buf + sizeof head - 1; *s; s++)
        lines += *s == '\n';
    if (!(r->line = malloc(((size_t)lines + 1) * sizeof *r->line)))
        return LOAD_NOMEM;
    for (char *s = buf + sizeof head - 1; *s;) {
        char *nl = strchr(s, '\n');
        *nl = '\0';
        if (parse_line(s, &r->line[r->n]))
            return LOAD_DAMAGED;
        r->reads += r->line[r->n++].kind == 'r';
        s = nl + 1;
    }
    return r->reads ? LOAD_OK : LOAD_EMPTY;
}

static load_rc load_record(const char *path, record *r)
{
    memset(r, 0, sizeof *r);
    int fd = open(path, O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return LOAD_MISSING;
    size_t n;
    load_rc rc = slurp(fd, &r->buf, &n);
    close(fd);
    return rc == LOAD_OK ? parse_record(r, n) : rc;
}

static void record_free(record *r)
{
    free(r->buf);
    free(r->line);
}

/* ---- why -------------------------------------------------------------------------------- */

/* "PATH TAIL" into why, PATH shown below SHOW_BELOW and escaped; returns 1. */
static int say_path(char *why, size_t whylen, const char *show_below, const char *path, const char *tail)
{
    if (show_below && *show_below) {
        size_t n = strlen(show_below);
        while (n > 1 && show_below[n - 1] == '/') /* its trailing slashes */
            n--;
        if (!strncmp(path, show_below, n) && path[n] == '/' && path[n + 1])
            path += n + 1;
    }
    char *e = escaped(path, 1);
    snprintf(why, whylen, "%s %s", e ? e : "a file", tail);
    free(e);
    return 1;
}

static int say(char *why, size_t whylen, const char *text)
{
    snprintf(why, whylen, "%s", text);
    return 1;
}

static const char *const image_changed = "its image is not the one POV-Ray wrote (truncated or changed)";

/* Whether each output is as the record has it: -1 if so, else the first that is not. */
static int outputs_hold(const record *r, const char *const *outputs, int noutputs)
{
    for (int i = 0; i < noutputs; i++) {
        int k = 0;
        while (k < r->n && !(r->line[k].kind == 'o' && !strcmp(r->line[k].text, outputs[i])))
            k++;
        char hex[HASH_HEX];
        if (k == r->n || hash_file(outputs[i], hex) || strcmp(hex, r->line[k].hash))
            return i;
    }
    return -1;
}

/* The first key line that differs: 1 with "<what> changed" in why, or 0. */
static int key_differs(const record *r, const rec_key *key, char *why, size_t whylen)
{
    int i = 0;
    for (int k = 0; k < r->n; k++) {
        if (r->line[k].kind != 'k')
            continue;
        if (i == key->n)
            return say(why, whylen, "options changed");
        if (!escaped_equal(key->line[i], r->line[k].text, 1))
            break;
        i++;
    }
    if (i == key->n)
        return 0;
    const char *what = key->line[i];
    char *word = strndup(what, strcspn(what, " ")), *e = word ? escaped(word, 0) : NULL;
    snprintf(why, whylen, "%s changed", e && *e ? e : "options");
    free(word);
    free(e);
    return 1;
}

static int absent_appeared(const record *r, const char *show_below, char *why, size_t whylen)
{
    struct stat st;
    for (int k = 0; k < r->n; k++)
        if (r->line[k].kind == 'a' && stat(r->line[k].text, &st) == 0)
            return say_path(why, whylen, show_below, r->line[k].text,
                            "now exists, ahead of the file it read on the search path");
    return 0;
}

static int read_changed(const record *r, const char *show_below, char *why, size_t whylen)
{
    struct stat st;
    char hex[HASH_HEX];
    for (int k = 0; k < r->n; k++) {
        const rec_line *l = &r->line[k];
        if (l->kind != 'r')
            continue;
        if (stat(l->text, &st))
            return say_path(why, whylen, show_below, l->text, "is gone");
        if (!strcmp(l->hash, zero_hash))
            return say_path(why, whylen, show_below, l->text, "changed while it rendered");
        if (hash_file_stat(l->text, &st, hex) || strcmp(hex, l->hash))
            return say_path(why, whylen, show_below, l->text, "changed");
    }
    return 0;
}

/* The record's own state: 1 with the reason when it cannot be used, or 0. */
static int record_unusable(load_rc rc, char *why, size_t whylen)
{
    switch (rc) {
    case LOAD_OK:
        return 0;
    case LOAD_MISSING:
        return say(why, whylen, "no record of the files it read");
    case LOAD_DAMAGED:
        return say(why, whylen, "its record of the files it read is damaged");
    case LOAD_EMPTY:
        return say(why, whylen, "its record of the files it read is empty");
    default:
        return say(why, whylen, "out of memory");
    }
}

int rec_why(const char *path, const rec_key *key, const char *const *outputs, int noutputs,
            const char *show_below, char *why, size_t whylen)
{
    struct stat st;
    if (whylen)
        why[0] = '\0';
    for (int i = 0; i < noutputs; i++)
        if (stat(outputs[i], &st))
            return say(why, whylen, "not rendered yet");
    if (key->failed)
        return say(why, whylen, "out of memory (its key is incomplete)");
    record r;
    int stale = record_unusable(load_record(path, &r), why, whylen);
    int bad = stale ? -1 : outputs_hold(&r, outputs, noutputs);
    if (bad == 0)
        stale = say(why, whylen, image_changed);
    else if (bad > 0) { /* a file the step wrote for later steps (the scene pass's iris_scene.txt) */
        const char *b = strrchr(outputs[bad], '/');
        snprintf(why, whylen, "%s is not the one it wrote (emptied, cut short or changed)", b ? b + 1 : outputs[bad]);
        stale = 1;
    }
    if (!stale)
        stale = key_differs(&r, key, why, whylen) || absent_appeared(&r, show_below, why, whylen) ||
                read_changed(&r, show_below, why, whylen);
    record_free(&r);
    return stale;
}
