/* hash.c — files and texts by content (hash.h): SHA-256 through OpenSSL's EVP interface,
 * the per-process cache of file hashes, and the store that keeps large files' hashes
 * between runs.
 *
 * The cache is an open-addressing table keyed by path (at most half full, under one
 * lock); an entry answers only while the file's device, inode, size and both times are
 * the ones it was hashed with, and a file changed within a second of its hashing is never
 * entered (a second edit in that second could leave all of them as they were). The store
 * is a text file, one "HASH DEV INO SIZE MTIME CTIME PATH" line a file, read into the
 * cache the first time the cache is asked and written whole by hash_store_save. */
#define _POSIX_C_SOURCE 200809L
#include "hash.h"

#include "../common/files.h"

#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <openssl/evp.h>

#define HASH_LEN 64

/* ---- hex digits and string hashes ------------------------------------------------------- */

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

int hash_hex_byte(const char *s)
{
    int hi = hexval(s[0]);
    int lo = hi >= 0 ? hexval(s[1]) : -1;
    return lo >= 0 ? hi * 16 + lo : -1;
}

uint64_t hash_str(const char *s)
{
    uint64_t h = 1469598103934665603u;
    for (; *s; s++)
        h = (h ^ (unsigned char)*s) * 1099511628211u;
    return h;
}

/* ---- hashing ---------------------------------------------------------------------------- */

static void to_hex(const unsigned char *md, char hex[HASH_HEX])
{
    static const char digit[] = "0123456789abcdef";
    for (int i = 0; i < HASH_LEN / 2; i++)
        hex[2 * i] = digit[md[i] >> 4], hex[2 * i + 1] = digit[md[i] & 15];
    hex[HASH_LEN] = '\0';
}

int hash_mem(const void *data, size_t n, char hex[HASH_HEX])
{
    unsigned char md[EVP_MAX_MD_SIZE];
    unsigned int len = 0;
    if (!EVP_Digest(data, n, md, &len, EVP_sha256(), NULL) || len != HASH_LEN / 2)
        return errno = EIO, -1;
    to_hex(md, hex);
    return 0;
}

/* Bytes this process has read to hash them (hash_bytes_read). */
static _Atomic unsigned long long bytes_hashed;

unsigned long long hash_bytes_read(void) { return bytes_hashed; }

/* The SHA-256 of what is left to read on fd. */
static int hash_fd(int fd, char hex[HASH_HEX])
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
    char hex[HASH_HEX];
} cache_entry;

static struct {
    cache_entry *e;
    size_t cap, n;            /* cap: 0 or a power of two */
} cache;
static pthread_mutex_t cache_lock = PTHREAD_MUTEX_INITIALIZER;

static int same_time(struct timespec a, struct timespec b) { return a.tv_sec == b.tv_sec && a.tv_nsec == b.tv_nsec; }

static int same_file(const cache_entry *e, const struct stat *st)
{
    return e->dev == st->st_dev && e->ino == st->st_ino && e->size == st->st_size &&
           same_time(e->mtim, st->st_mtim) && same_time(e->ctim, st->st_ctim);
}

/* PATH's slot in table e (cap a power of two, never full): its entry or an empty one. */
static cache_entry *slot_in(cache_entry *e, size_t cap, const char *path)
{
    size_t i = (size_t)hash_str(path) & (cap - 1);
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

static int cache_get(const char *path, const struct stat *st, char hex[HASH_HEX])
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
            memcpy(hex, e->hex, HASH_HEX), hit = 1;
    }
    pthread_mutex_unlock(&cache_lock);
    return hit;
}

/* Keeps PATH's hash (out of memory: not kept, it is only a cache). */
static void cache_put(const char *path, const struct stat *st, const char hex[HASH_HEX])
{
    pthread_mutex_lock(&cache_lock);
    if (2 * (cache.n + 1) <= cache.cap || cache_grow() == 0) {
        cache_entry *e = slot_in(cache.e, cache.cap, path);
        if (!e->path && (e->path = strdup(path)))
            cache.n++;
        if (e->path) {
            e->dev = st->st_dev, e->ino = st->st_ino, e->size = st->st_size;
            e->mtim = st->st_mtim, e->ctim = st->st_ctim;
            memcpy(e->hex, hex, HASH_HEX);
        }
    }
    pthread_mutex_unlock(&cache_lock);
}

/* ---- the hashes kept between runs (hash_store) ------------------------------------------ */

#define STORE_MIN_BYTES 65536 /* smaller files hash faster than the store reads */
#define STORE_MAX 1024
static char *store_path;
static int store_dirty;

static void store_load(void)
{
    store_loaded = 1;
    FILE *f = store_path ? fopen(store_path, "r") : NULL;
    char line[4300], hex[HASH_HEX];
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

void hash_store(const char *path)
{
    free(store_path);
    store_path = path ? strdup(path) : NULL;
    store_loaded = 0;
}

int hash_store_save(void)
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

void hash_cache_clear(void)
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

int hash_file_stat(const char *path, const struct stat *st, char hex[HASH_HEX])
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

int hash_file(const char *path, char hex[HASH_HEX])
{
    struct stat st;
    return stat(path, &st) ? -1 : hash_file_stat(path, &st, hex);
}

