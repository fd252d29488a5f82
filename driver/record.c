/* record.c — a step's record of what it read, by content, and why it must run again
 * (record.h).
 *
 * Writing: the strace log's opens (read, absent, written), paths through the working
 * folder's links mapped to their targets, the folder's own files and the system's
 * dropped, each path once; then every read file hashed (or the zero hash for one changed
 * since the step began) and the record written whole (temporary file, fsync, rename).
 * Reading: the record parsed at once, then the checks in record.h's order, each file
 * hashed through a per-process cache keyed by path, device, inode, size and both times,
 * so a render's passes sharing tables and includes hash each of them once. */
#define _POSIX_C_SOURCE 200809L
#include "record.h"

#include "../common/files.h"

#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <openssl/evp.h>

#define HASH_LEN 64
#define RECORD_MAX (256L << 20)   /* a bigger "record" is no record of ours: damaged */

static const char zero_hash[REC_HASH_HEX] =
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

static int hexval(int c)
{
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    return -1;
}

/* Decodes escaped s into out (size n; out may be s itself; NULL only checks). Returns the
 * decoded length, or -1 (a bad escape, an unescaped byte that needed one, no room). */
static long unescape_to(const char *s, char *out, size_t n, int spaces)
{
    size_t len = 0;
    while (*s) {
        unsigned char c = (unsigned char)*s;
        if (c == '\\' && s[1] == '\\') {
            s += 2;
        } else if (c == '\\' && s[1] == 'x' && hexval(s[2]) >= 0 && hexval(s[3]) >= 0) {
            c = (unsigned char)(hexval(s[2]) * 16 + hexval(s[3]));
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

/* ---- hashing ---------------------------------------------------------------------------- */

static void to_hex(const unsigned char *md, char hex[REC_HASH_HEX])
{
    static const char digit[] = "0123456789abcdef";
    for (int i = 0; i < HASH_LEN / 2; i++)
        hex[2 * i] = digit[md[i] >> 4], hex[2 * i + 1] = digit[md[i] & 15];
    hex[HASH_LEN] = '\0';
}

int rec_sha256_mem(const void *data, size_t n, char hex[REC_HASH_HEX])
{
    unsigned char md[EVP_MAX_MD_SIZE];
    unsigned int len = 0;
    if (!EVP_Digest(data, n, md, &len, EVP_sha256(), NULL) || len != HASH_LEN / 2)
        return errno = EIO, -1;
    to_hex(md, hex);
    return 0;
}

/* Bytes this process has read to hash them (rec_bytes_hashed). */
static _Atomic unsigned long long bytes_hashed;

unsigned long long rec_bytes_hashed(void) { return bytes_hashed; }

/* The SHA-256 of what is left to read on fd. */
static int hash_fd(int fd, char hex[REC_HASH_HEX])
{
    enum { CHUNK = 1 << 16 };
    unsigned char *buf = malloc(CHUNK), md[EVP_MAX_MD_SIZE];
    EVP_MD_CTX *ctx = EVP_MD_CTX_new();
    int ok = buf && ctx && EVP_DigestInit_ex(ctx, EVP_sha256(), NULL), saved = ENOMEM;
    while (ok) {
        ssize_t got = read(fd, buf, CHUNK);
        if (got < 0 && errno == EINTR)
            continue;
        if (got <= 0) {
            ok = got == 0;
            saved = errno;
            break;
        }
        ok = EVP_DigestUpdate(ctx, buf, (size_t)got);
        bytes_hashed += (unsigned long long)got;
        saved = EIO;
    }
    unsigned int len = 0;
    if (ok && (!EVP_DigestFinal_ex(ctx, md, &len) || len != HASH_LEN / 2))
        ok = 0, saved = EIO;
    if (ok)
        to_hex(md, hex);
    EVP_MD_CTX_free(ctx);
    free(buf);
    return ok ? 0 : (errno = saved, -1);
}

/* ---- the hash cache --------------------------------------------------------------------- */

typedef struct {
    char *path;               /* NULL: an empty slot */
    dev_t dev;
    ino_t ino;
    off_t size;
    struct timespec mtim, ctim;
    char hex[REC_HASH_HEX];
} cache_entry;

static struct {
    cache_entry *e;
    size_t cap, n;            /* cap: 0 or a power of two */
} cache;
static pthread_mutex_t cache_lock = PTHREAD_MUTEX_INITIALIZER;

static uint64_t str_hash(const char *s)
{
    uint64_t h = 1469598103934665603u;
    for (; *s; s++)
        h = (h ^ (unsigned char)*s) * 1099511628211u;
    return h;
}

static int same_time(struct timespec a, struct timespec b) { return a.tv_sec == b.tv_sec && a.tv_nsec == b.tv_nsec; }

static int same_file(const cache_entry *e, const struct stat *st)
{
    return e->dev == st->st_dev && e->ino == st->st_ino && e->size == st->st_size &&
           same_time(e->mtim, st->st_mtim) && same_time(e->ctim, st->st_ctim);
}

/* PATH's slot in table e (cap a power of two, never full): its entry or an empty one. */
static cache_entry *slot_in(cache_entry *e, size_t cap, const char *path)
{
    size_t i = (size_t)str_hash(path) & (cap - 1);
    while (e[i].path && strcmp(e[i].path, path))
        i = (i + 1) & (cap - 1);
    return &e[i];
}

/* Doubles the table (kept at most half full). 0, or -1 out of memory. */
static int cache_grow(void)
{
    size_t cap = cache.cap ? 2 * cache.cap : 256;
    cache_entry *e = calloc(cap, sizeof *e);
    if (!e)
        return -1;
    for (size_t i = 0; i < cache.cap; i++)
        if (cache.e[i].path)
            *slot_in(e, cap, cache.e[i].path) = cache.e[i];
    free(cache.e);
    cache.e = e, cache.cap = cap;
    return 0;
}

static void store_load(void);
static int store_loaded;
static pthread_mutex_t store_lock = PTHREAD_MUTEX_INITIALIZER;

static int cache_get(const char *path, const struct stat *st, char hex[REC_HASH_HEX])
{
    int hit = 0;
    pthread_mutex_lock(&store_lock);
    if (!store_loaded)
        store_load();
    pthread_mutex_unlock(&store_lock);
    pthread_mutex_lock(&cache_lock);
    if (cache.cap) {
        cache_entry *e = slot_in(cache.e, cache.cap, path);
        if (e->path && same_file(e, st))
            memcpy(hex, e->hex, REC_HASH_HEX), hit = 1;
    }
    pthread_mutex_unlock(&cache_lock);
    return hit;
}

/* Keeps PATH's hash (out of memory: not kept, it is only a cache). */
static void cache_put(const char *path, const struct stat *st, const char hex[REC_HASH_HEX])
{
    pthread_mutex_lock(&cache_lock);
    if (2 * (cache.n + 1) <= cache.cap || cache_grow() == 0) {
        cache_entry *e = slot_in(cache.e, cache.cap, path);
        if (!e->path && (e->path = strdup(path)))
            cache.n++;
        if (e->path) {
            e->dev = st->st_dev, e->ino = st->st_ino, e->size = st->st_size;
            e->mtim = st->st_mtim, e->ctim = st->st_ctim;
            memcpy(e->hex, hex, REC_HASH_HEX);
        }
    }
    pthread_mutex_unlock(&cache_lock);
}

/* ---- the hashes kept between runs (rec_hash_store) ---- */

#define STORE_MIN_BYTES 65536 /* smaller files hash faster than the store reads */
#define STORE_MAX 1024
static char *store_path;
static int store_dirty;

static void store_load(void)
{
    store_loaded = 1;
    FILE *f = store_path ? fopen(store_path, "r") : NULL;
    char line[4300], hex[REC_HASH_HEX];
    while (f && fgets(line, sizeof line, f)) {
        unsigned long long dev, ino;
        long long size, ms, cs;
        long mn, cn;
        int at = 0;
        size_t n = strlen(line);
        if (n == 0 || line[n - 1] != '\n')
            continue;
        line[n - 1] = '\0';
        if (sscanf(line, "%64[0-9a-f] %llu %llu %lld %lld.%ld %lld.%ld %n", hex, &dev, &ino, &size, &ms, &mn, &cs, &cn,
                   &at) != 8 || at == 0 || strlen(hex) != 64 || line[at] != '/')
            continue;
        struct stat st = {0};
        st.st_dev = (dev_t)dev, st.st_ino = (ino_t)ino, st.st_size = (off_t)size;
        st.st_mtim.tv_sec = (time_t)ms, st.st_mtim.tv_nsec = mn, st.st_ctim.tv_sec = (time_t)cs, st.st_ctim.tv_nsec = cn;
        cache_entry *e = cache.cap ? slot_in(cache.e, cache.cap, line + at) : NULL;
        if (!(e && e->path)) /* what this run hashed itself comes first */
            cache_put(line + at, &st, hex);
    }
    if (f)
        fclose(f);
}

void rec_hash_store(const char *path)
{
    free(store_path);
    store_path = path ? strdup(path) : NULL;
    store_loaded = 0;
}

int rec_hash_store_save(void)
{
    if (!store_path || !store_dirty)
        return 0;
    char *text = NULL;
    size_t n = 0;
    FILE *f = open_memstream(&text, &n);
    int kept = 0;
    pthread_mutex_lock(&cache_lock);
    for (size_t i = 0; f && i < cache.cap && kept < STORE_MAX; i++) {
        const cache_entry *e = &cache.e[i];
        if (!e->path || e->size < STORE_MIN_BYTES || e->path[0] != '/' || strchr(e->path, '\n'))
            continue;
        fprintf(f, "%s %llu %llu %lld %lld.%09ld %lld.%09ld %s\n", e->hex, (unsigned long long)e->dev,
                (unsigned long long)e->ino, (long long)e->size, (long long)e->mtim.tv_sec, e->mtim.tv_nsec,
                (long long)e->ctim.tv_sec, e->ctim.tv_nsec, e->path);
        kept++;
    }
    pthread_mutex_unlock(&cache_lock);
    int ok = f && !ferror(f);
    if (f && fclose(f))
        ok = 0;
    int rc = ok && files_write_atomic(store_path, text, n) == 0 ? 0 : -1;
    free(text);
    store_dirty = 0;
    return rc;
}

void rec_cache_clear(void)
{
    pthread_mutex_lock(&cache_lock);
    for (size_t i = 0; i < cache.cap; i++)
        free(cache.e[i].path);
    free(cache.e);
    cache.e = NULL, cache.cap = cache.n = 0;
    pthread_mutex_unlock(&cache_lock);
}

/* Whether time t is more than a second before now. */
static int a_second_before(struct timespec t, struct timespec now)
{
    return t.tv_sec + 1 < now.tv_sec || (t.tv_sec + 1 == now.tv_sec && t.tv_nsec < now.tv_nsec);
}

static int not_regular(const struct stat *st)
{
    errno = S_ISDIR(st->st_mode) ? EISDIR : EINVAL;
    return -1;
}

/* rec_sha256_file of a file whose stat is ST (a hit costs no system call). */
static int hash_stat(const char *path, const struct stat *st, char hex[REC_HASH_HEX])
{
    struct stat before, after;
    if (!S_ISREG(st->st_mode))
        return not_regular(st);
    if (cache_get(path, st, hex))
        return 0;
    struct timespec now;
    clock_gettime(CLOCK_REALTIME, &now);
    int fd = open(path, O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0)
        return -1;
    int rc = fstat(fd, &before) ? -1 : !S_ISREG(before.st_mode) ? not_regular(&before) : hash_fd(fd, hex);
    int saved = errno;
    /* Kept only if it did not change as it was read, and not so lately that a second edit
     * could leave its size and times as they are. */
    if (rc == 0 && fstat(fd, &after) == 0 && same_time(before.st_mtim, after.st_mtim) &&
        same_time(before.st_ctim, after.st_ctim) && before.st_size == after.st_size &&
        a_second_before(before.st_mtim, now) && a_second_before(before.st_ctim, now))
        cache_put(path, &before, hex), store_dirty |= before.st_size >= STORE_MIN_BYTES;
    close(fd);
    errno = saved;
    return rc;
}

int rec_sha256_file(const char *path, char hex[REC_HASH_HEX])
{
    struct stat st;
    return stat(path, &st) ? -1 : hash_stat(path, &st, hex);
}

/* ---- string sets and lists -------------------------------------------------------------- */

/* A set of strings it owns (open addressing, at most half full). */
typedef struct {
    char **slot;
    size_t cap, n;
} strset;

static char **set_slot(char **slot, size_t cap, const char *s)
{
    size_t i = (size_t)str_hash(s) & (cap - 1);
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

/* What a step opened: each path once, in order. */
typedef struct {
    strset read_set, absent_set, written;
    plist reads, absent;
} deps;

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
    const rec_link *link;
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
    if (!d)
        return -1;
    while (*s && *s != '"') {
        if (*s != '\\') {
            d[n++] = *s++;
        } else if (s[1] == 'x' && hexval(s[2]) >= 0 && hexval(s[3]) >= 0) {
            d[n++] = (char)(hexval(s[2]) * 16 + hexval(s[3])), s += 4;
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

/* The log's opens into d. 0, or -1 with the reason in err. */
static int read_trace(const char *trace, const workdir *w, deps *d, char *err, size_t errlen)
{
    FILE *f = fopen(trace, "r");
    if (!f)
        return fail(err, errlen, "cannot read the trace %s: %s", trace, strerror(errno));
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
        return fail(err, errlen, "out of memory reading the trace %s", trace);
    if (bad)
        return fail(err, errlen, "cannot read the trace %s: %s", trace, strerror(errno ? errno : EIO));
    return 0;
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
static int read_hash(const char *path, struct timespec start, char hex[REC_HASH_HEX])
{
    struct stat st;
    memcpy(hex, zero_hash, REC_HASH_HEX);
    if (stat(path, &st))
        return 1;
    if (!S_ISREG(st.st_mode))
        return 0;
    /* by its change time alone: the kernel sets it on every change, where a modification
     * time may be set anywhere (one in the future would render every pass every time) */
    if (since(st.st_ctim, start) || hash_stat(path, &st, hex))
        memcpy(hex, zero_hash, REC_HASH_HEX);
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
static void put_record(FILE *f, const rec_key *key, const char *const *outputs, char (*out_hash)[REC_HASH_HEX],
                       int noutputs, const plist *reads, char (*rhash)[REC_HASH_HEX], const plist *absent)
{
    fputs("iris record 1\n", f);
    for (int i = 0; i < key->n; i++)
        put_line(f, "key", NULL, key->line[i], 1);
    for (int i = 0; i < noutputs; i++)
        put_line(f, "output", out_hash[i], outputs[i], 0);
    for (int i = 0; i < reads->n; i++)
        if (rhash[i][0])
            put_line(f, "read", rhash[i], reads->v[i], 0);
    for (int i = 0; absent && i < absent->n; i++)
        put_line(f, "absent", NULL, absent->v[i], 0);
    fputs("end\n", f);
}

/* Writes the lines to RECORD whole. 0, or -1 with the reason in err. */
static int save(const char *record, const rec_key *key, const char *const *outputs, char (*out_hash)[REC_HASH_HEX],
                int noutputs, const plist *reads, char (*rhash)[REC_HASH_HEX], const plist *absent, char *err,
                size_t errlen)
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
                        const plist *reads, const plist *absent, struct timespec start, char *err, size_t errlen)
{
    if (key->failed)
        return fail(err, errlen, "cannot write %s: its key is incomplete (out of memory)", record);
    char (*oh)[REC_HASH_HEX] = malloc((size_t)(noutputs + 1) * sizeof *oh);
    char (*rh)[REC_HASH_HEX] = malloc((size_t)(reads->n + 1) * sizeof *rh);
    int rc = oh && rh ? 0 : fail(err, errlen, "out of memory writing %s", record);
    for (int i = 0; rc == 0 && i < noutputs; i++)
        if (rec_sha256_file(outputs[i], oh[i]))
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

/* The files read and not also written, in order. 0, or -1 out of memory. */
static int only_read(const deps *d, plist *files)
{
    for (int i = 0; i < d->reads.n; i++)
        if (!set_has(&d->written, d->reads.v[i]) && list_push(files, d->reads.v[i]))
            return -1;
    return 0;
}

int rec_write(const char *record, const rec_key *key, const char *trace, const char *wdir,
              const rec_link *links, int nlinks, const char *const *outputs, int noutputs,
              struct timespec start, char *err, size_t errlen)
{
    workdir w = {wdir, trimmed_len(wdir), links, nlinks};
    deps d = {0};
    plist files = {0};
    int rc = read_trace(trace, &w, &d, err, errlen);
    if (rc == 0 && only_read(&d, &files))
        rc = fail(err, errlen, "out of memory writing %s", record);
    if (rc == 0)
        rc = write_record(record, key, outputs, noutputs, &files, &d.absent, start, err, errlen);
    free(files.v);
    deps_free(&d);
    return rc;
}

int rec_write_files(const char *record, const rec_key *key, const char *const *reads, int nreads,
                    const char *const *outputs, int noutputs, struct timespec start, char *err,
                    size_t errlen)
{
    deps d = {0};
    int rc = 0;
    for (int i = 0; rc == 0 && i < nreads; i++)
        if (deps_add(&d, HOW_READ, reads[i]))
            rc = fail(err, errlen, "out of memory writing %s", record);
    if (rc == 0)
        rc = write_record(record, key, outputs, noutputs, &d.reads, NULL, start, err, errlen);
    deps_free(&d);
    return rc;
}

/* ---- reading a record ------------------------------------------------------------------- */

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
        size_t n = trimmed_len(show_below);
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
        char hex[REC_HASH_HEX];
        if (k == r->n || rec_sha256_file(outputs[i], hex) || strcmp(hex, r->line[k].hash))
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
    char hex[REC_HASH_HEX];
    for (int k = 0; k < r->n; k++) {
        const rec_line *l = &r->line[k];
        if (l->kind != 'r')
            continue;
        if (stat(l->text, &st))
            return say_path(why, whylen, show_below, l->text, "is gone");
        if (!strcmp(l->hash, zero_hash))
            return say_path(why, whylen, show_below, l->text, "changed while it rendered");
        if (hash_stat(l->text, &st, hex) || strcmp(hex, l->hash))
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
