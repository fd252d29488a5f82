/* outdir.c — staging folder, then rename: the only way tablegen puts files on disk. */
#define _POSIX_C_SOURCE 200809L
#include "outdir.h"
#include "interrupt.h"

#include <dirent.h>
#include <errno.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

static char *join(const char *dir, const char *name)
{
    size_t n = strlen(dir) + strlen(name) + 2;
    char *p = malloc(n);
    if (p)
        snprintf(p, n, "%s/%s", dir, name);
    return p;
}

static void free_list(char **list, int n)
{
    for (int k = 0; k < n; k++)
        free(list[k]);
    free(list);
}

/* mkdir -p, remembering each folder it made so a failed run can take them back. */
static int make_dirs(OutDir *d, const char *path)
{
    char *p = strdup(path);
    if (!p)
        return -1;
    size_t len = strlen(p);
    d->made_dirs = calloc(len + 1, sizeof *d->made_dirs);
    if (!d->made_dirs) {
        free(p);
        return -1;
    }
    for (size_t k = 1; k <= len; k++) {
        if (p[k] != '/' && p[k] != '\0')
            continue;
        char keep = p[k];
        p[k] = '\0';
        if (mkdir(p, 0777) == 0) {
            d->made_dirs[d->nmade++] = strdup(p);
        } else if (errno != EEXIST) {
            free(p);
            return -1;
        }
        p[k] = keep;
    }
    free(p);
    struct stat st;
    if (stat(path, &st) != 0)
        return -1;
    if (!S_ISDIR(st.st_mode)) {
        errno = ENOTDIR;
        return -1;
    }
    return 0;
}

static OutDir *volatile guarded;

/* Async-signal-safe: unlink and rmdir only; paths are rebuilt on the stack. */
static void remove_guarded(void)
{
    OutDir *d = guarded;
    if (d && d->staging) {
        char path[4096];
        size_t n = strlen(d->staging);
        for (int k = 0; k < d->count && n + strlen(d->names[k]) + 2 < sizeof path; k++) {
            memcpy(path, d->staging, n);
            path[n] = '/';
            memcpy(path + n + 1, d->names[k], strlen(d->names[k]) + 1);
            unlink(path);
        }
        rmdir(d->staging);
        for (int k = d->nmade - 1; k >= 0; k--)
            rmdir(d->made_dirs[k]);
    }
}

void outdir_guard_signals(OutDir *d)
{
    guarded = d;
    interrupt_guard(remove_guarded);
}

/* A staging folder's files, then itself (nothing in it is a folder). */
static void remove_tree(const char *dir)
{
    DIR *dd = opendir(dir);
    for (struct dirent *e; dd && (e = readdir(dd));) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
            continue;
        char *f = join(dir, e->d_name);
        if (f)
            unlink(f);
        free(f);
    }
    if (dd)
        closedir(dd);
    rmdir(dir);
}

/* The staging folders of tablegens killed outright (kill -9: no handler ran) in out:
 * ".tablegen-PID-XXXXXX" whose process is gone, and those of older tablegens
 * (".tablegen-XXXXXX", no PID) untouched for a day. */
static void remove_stale(const char *out)
{
    DIR *dd = opendir(out);
    time_t now = time(NULL);
    for (struct dirent *e; dd && (e = readdir(dd));) {
        if (strncmp(e->d_name, ".tablegen-", 10))
            continue;
        char *f = join(out, e->d_name), *end;
        struct stat st;
        long pid = strtol(e->d_name + 10, &end, 10);
        int stale = 0;
        if (f && lstat(f, &st) == 0 && S_ISDIR(st.st_mode) && st.st_uid == geteuid()) {
            if (end != e->d_name + 10 && *end == '-' && pid > 0)
                stale = pid != (long)getpid() && kill((pid_t)pid, 0) != 0 && errno == ESRCH;
            else
                stale = now - st.st_mtime > 86400;
        }
        if (stale)
            remove_tree(f);
        free(f);
    }
    if (dd)
        closedir(dd);
}

int outdir_begin(OutDir *d, const char *out, char *err, size_t errlen)
{
    memset(d, 0, sizeof *d);
    d->out = strdup(out);
    if (!d->out || make_dirs(d, out) != 0) {
        snprintf(err, errlen, "cannot create output folder '%s': %s", out, strerror(errno));
        outdir_abort(d);
        return -1;
    }
    remove_stale(out);
    char name[64];
    snprintf(name, sizeof name, ".tablegen-%ld-XXXXXX", (long)getpid());
    d->staging = join(out, name);
    if (!d->staging || !mkdtemp(d->staging)) {
        snprintf(err, errlen, "cannot write to output folder '%s': %s", out, strerror(errno));
        free(d->staging);
        d->staging = NULL;
        outdir_abort(d);
        return -1;
    }
    return 0;
}

FILE *outdir_open(OutDir *d, const char *name)
{
    if (d->count == d->cap) {
        int cap = d->cap ? 2 * d->cap : 64;
        char **names = realloc(d->names, sizeof *names * (size_t)cap);
        if (!names)
            return NULL;
        d->names = names;
        d->cap = cap;
    }
    char *path = join(d->staging, name);
    if (!path)
        return NULL;
    FILE *f = fopen(path, "wb");
    free(path);
    if (f && !(d->names[d->count] = strdup(name))) {
        fclose(f);
        return NULL;
    }
    if (f)
        d->count++;
    return f;
}

int outdir_close(FILE *f)
{
    int bad = ferror(f);
    if (fflush(f) != 0)
        bad = 1;
    int saved = errno;
    if (fclose(f) != 0 || bad) {
        if (bad && saved)
            errno = saved;
        if (!errno)
            errno = EIO;
        return -1;
    }
    return 0;
}

int outdir_commit(OutDir *d, char *err, size_t errlen)
{
    /* The renames run with signals held, so an interrupt cannot leave half a set. */
    sigset_t old;
    interrupt_hold(&old);
    int rc = 0;
    for (int k = 0; k < d->count && rc == 0; k++) {
        char *from = join(d->staging, d->names[k]);
        char *to = join(d->out, d->names[k]);
        int ok = from && to && rename(from, to) == 0;
        free(from);
        free(to);
        if (!ok) {
            snprintf(err, errlen, "cannot move '%s' into '%s': %s", d->names[k], d->out,
                     strerror(errno));
            rc = -1;
        }
    }
    if (rc) {
        interrupt_release(&old);
        return -1;
    }
    rmdir(d->staging);
    free(d->staging);
    d->staging = NULL;
    free_list(d->made_dirs, d->nmade); /* the folders now hold good output: keep them */
    d->made_dirs = NULL;
    d->nmade = 0;
    outdir_abort(d);
    interrupt_release(&old);
    return 0;
}

void outdir_abort(OutDir *d)
{
    if (guarded == d)
        guarded = NULL;
    if (d->staging) {
        for (int k = 0; k < d->count; k++) {
            char *p = join(d->staging, d->names[k]);
            if (p)
                unlink(p);
            free(p);
        }
        rmdir(d->staging);
    }
    for (int k = d->nmade - 1; k >= 0; k--)
        rmdir(d->made_dirs[k]);
    free_list(d->names, d->count);
    free_list(d->made_dirs, d->nmade);
    free(d->staging);
    free(d->out);
    memset(d, 0, sizeof *d);
}
