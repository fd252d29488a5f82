/* cache.c — the cache kept under its cap (cache.h). */
#define _GNU_SOURCE
#include "cache.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <ftw.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "util.h"
#include "../common/files.h"

typedef struct {
    char *path;  /* the entry's folder */
    char *rel;   /* its name in the cache: bands/SCENE/SETTINGS, tables-... */
    char *lock;  /* its lock file */
    long long bytes;
    double used; /* seconds since the epoch */
} entry;

typedef struct {
    entry *v;
    int n, cap;
} entries;

static long long du_bytes;

static int du_one(const char *path, const struct stat *st, int type, struct FTW *f)
{
    (void)path, (void)type, (void)f;
    du_bytes += (long long)st->st_blocks * 512;
    return 0;
}

/* The bytes a folder takes on disk (links not followed). */
static long long du(const char *dir)
{
    du_bytes = 0;
    nftw(dir, du_one, 16, FTW_PHYS);
    return du_bytes;
}

static double mtime_of(const char *path)
{
    struct stat st;
    return stat(path, &st) ? 0 : (double)st.st_mtim.tv_sec + st.st_mtim.tv_nsec * 1e-9;
}

static int is_real_dir(const char *path)
{
    struct stat st;
    return lstat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

static void add(entries *e, char *path, char *rel, char *lock)
{
    if (e->n == e->cap)
        e->v = xrealloc(e->v, (size_t)(e->cap = e->cap ? 2 * e->cap : 16) * sizeof *e->v);
    double t = mtime_of(lock);
    e->v[e->n++] = (entry){path, rel, lock, du(path), t > 0 ? t : mtime_of(path)};
}

/* The folders in DIR (no dot names, no links). */
static int subdirs(const char *dir, char ***out)
{
    DIR *d = opendir(dir);
    int n = 0;
    *out = NULL;
    for (struct dirent *e; d && (e = readdir(d));) {
        char *f = xprintf("%s/%s", dir, e->d_name);
        if (e->d_name[0] != '.' && is_real_dir(f)) {
            *out = xrealloc(*out, (size_t)(n + 1) * sizeof **out);
            (*out)[n++] = xstrdup(e->d_name);
        }
        free(f);
    }
    if (d)
        closedir(d);
    return n;
}

static void collect(const char *cache, int installed, entries *e)
{
    char *bands = xprintf("%s/bands", cache), **scenes, **sets;
    int ns = subdirs(bands, &scenes);
    for (int i = 0; i < ns; i++) {
        char *sd = xprintf("%s/%s", bands, scenes[i]), **vars;
        int nv = subdirs(sd, &vars);
        for (int k = 0; k < nv; k++)
            add(e, xprintf("%s/%s", sd, vars[k]), xprintf("bands/%s/%s", scenes[i], vars[k]),
                xprintf("%s/%s/.lock", sd, vars[k]));
        for (int k = 0; k < nv; k++)
            free(vars[k]);
        free(vars);
        free(sd);
        free(scenes[i]);
    }
    free(scenes);
    free(bands);
    int nt = subdirs(cache, &sets);
    for (int i = 0; i < nt; i++) {
        if (!strncmp(sets[i], "tables-", 7) || (installed && !strcmp(sets[i], "tables")))
            add(e, xprintf("%s/%s", cache, sets[i]), xstrdup(sets[i]), xprintf("%s/locks/%s.lock", cache, sets[i]));
        free(sets[i]);
    }
    free(sets);
}

static void entries_free(entries *e)
{
    for (int i = 0; i < e->n; i++) {
        free(e->v[i].path);
        free(e->v[i].rel);
        free(e->v[i].lock);
    }
    free(e->v);
}

/* The entry's lock taken alone without waiting: its descriptor, -1 when a render holds it
 * (an entry without a lock file is held by none: -2). */
static int try_alone(const entry *x)
{
    int fd = open(x->lock, O_RDWR | O_CLOEXEC);
    if (fd < 0)
        return -2;
    if (flock(fd, LOCK_EX | LOCK_NB)) {
        close(fd);
        return -1;
    }
    return fd;
}

static int by_use(const void *a, const void *b)
{
    double x = ((const entry *)a)->used, y = ((const entry *)b)->used;
    return x < y ? -1 : x > y;
}

/* The cache's entries, least recently used first. */
static void collect_by_use(const char *cache, int installed, entries *e)
{
    collect(cache, installed, e);
    if (e->n > 1)
        qsort(e->v, (size_t)e->n, sizeof *e->v, by_use);
}

static int cache_lock_open(const char *cache)
{
    char *dir = xprintf("%s/locks", cache), *f = xprintf("%s/cache.lock", dir);
    int fd = mkdir_p(dir) ? -1 : open(f, O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    free(dir);
    free(f);
    return fd;
}

int cache_start(const char *cache)
{
    int fd = cache_lock_open(cache);
    if (fd >= 0)
        while (flock(fd, LOCK_SH) && errno == EINTR) {
        }
    return fd;
}

void cache_started(int fd)
{
    if (fd >= 0)
        close(fd);
}

void cache_touch(int fd)
{
    if (fd >= 0)
        futimens(fd, NULL);
}

void cache_hold_set(const char *cache, const char *set_dir)
{
    size_t n = strlen(cache);
    if (strncmp(set_dir, cache, n) || set_dir[n] != '/' || strchr(set_dir + n + 1, '/'))
        return;
    char *dir = xprintf("%s/locks", cache), *f = xprintf("%s/%s.lock", dir, set_dir + n + 1);
    int fd = mkdir_p(dir) ? -1 : open(f, O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd >= 0 && flock(fd, LOCK_SH) == 0)
        cache_touch(fd); /* kept open: held until iris exits */
    else if (fd >= 0)
        close(fd);
    free(dir);
    free(f);
}

static void when(double t, char *buf, size_t n)
{
    time_t s = (time_t)t;
    struct tm tm;
    strftime(buf, n, "%Y-%m-%d %H:%M:%S", localtime_r(&s, &tm));
}

int cache_trim(const char *cache, int installed, double cap_mib, int clean, FILE *report)
{
    if (!clean && cap_mib <= 0)
        return 0;
    int lk = cache_lock_open(cache);
    if (lk < 0 || flock(lk, LOCK_EX | LOCK_NB)) {
        if (lk >= 0)
            close(lk);
        return -1;
    }
    entries e = {0};
    collect_by_use(cache, installed, &e);
    long long total = 0, cap = (long long)(cap_mib * 1048576.0);
    for (int i = 0; i < e.n; i++)
        total += e.v[i].bytes;
    int gone = 0;
    for (int i = 0; i < e.n && (clean || total > cap); i++) {
        int fd = try_alone(&e.v[i]);
        if (fd == -1)
            continue; /* a render holds it */
        if (files_remove_tree(e.v[i].path) == 0) {
            if (fd >= 0)
                unlink(e.v[i].lock); /* a table set's, in locks/ (a band folder's went with it) */
            total -= e.v[i].bytes;
            gone++;
            if (report) {
                char t[64];
                when(e.v[i].used, t, sizeof t);
                fprintf(report, "cache: evicted %s (%.1f MiB, last used %s)\n", e.v[i].rel,
                        e.v[i].bytes / 1048576.0, t);
            }
            char *parent = path_dir(e.v[i].path);
            if (strncmp(e.v[i].rel, "bands/", 6) == 0)
                rmdir(parent); /* its scene's folder, when it was the last */
            free(parent);
        }
        if (fd >= 0)
            close(fd);
    }
    entries_free(&e);
    close(lk);
    return gone;
}

void cache_show(const char *cache, int installed, double cap_mib, FILE *f)
{
    entries e = {0};
    collect_by_use(cache, installed, &e);
    long long total = 0;
    fprintf(f, "folder %s\n", cache);
    for (int i = 0; i < e.n; i++) {
        int fd = try_alone(&e.v[i]);
        char t[64];
        when(e.v[i].used, t, sizeof t);
        fprintf(f, "entry %lld %.0f %s %s (%.1f MiB, last used %s)\n", e.v[i].bytes, e.v[i].used,
                fd == -1 ? "held" : "free", e.v[i].rel, e.v[i].bytes / 1048576.0, t);
        if (fd >= 0)
            close(fd);
        total += e.v[i].bytes;
    }
    fprintf(f, "total %lld bytes in %d entries (%.1f MiB)\n", total, e.n, total / 1048576.0);
    if (cap_mib > 0)
        fprintf(f, "cap %lld bytes (CACHE_MAX %g MiB)\n", (long long)(cap_mib * 1048576.0), cap_mib);
    else
        fprintf(f, "cap none (CACHE_MAX 0)\n");
    entries_free(&e);
}
