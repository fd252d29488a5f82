/* stage.c — the outputs staged beside their targets and renamed into place (stage.h). */
#define _POSIX_C_SOURCE 200809L
#include "stage.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "../common/interrupt.h"
#include "readlog.h"
#include "status.h"

/* Temporary outputs an interrupt must not leave behind, and their folders. */
static char tmp_paths[STAGE_MAX][4200], tmp_dirs[STAGE_MAX][4200];

static void remove_tmp(void)
{
    for (int k = 0; k < STAGE_MAX; k++) {
        if (tmp_paths[k][0])
            unlink(tmp_paths[k]);
        if (tmp_dirs[k][0])
            rmdir(tmp_dirs[k]);
    }
}

/* Whether process pid still runs: not gone, and not a zombie (a compositor killed with
 * iris, not yet reaped by its new parent). */
static int process_alive(long pid)
{
    char f[64], buf[512];
    snprintf(f, sizeof f, "/proc/%ld/stat", pid);
    FILE *st = fopen(f, "r");
    if (!st) /* no /proc: kill(2) alone */
        return !(kill((pid_t)pid, 0) != 0 && errno == ESRCH);
    size_t n = fread(buf, 1, sizeof buf - 1, st);
    fclose(st);
    buf[n] = '\0';
    char *open = strchr(buf, '('), *close = strrchr(buf, ')');
    if (!open || !close || close < open || close[1] != ' ')
        return 1;
    return close[2] != 'Z' && close[2] != 'X';
}

/* A stale staging folder at full (a folder of this user's, nothing followed): its files,
 * then itself. Anything else by that name (a file of an older compositor's) unlinked. */
static void remove_stage(const char *full)
{
    struct stat st;
    if (lstat(full, &st) != 0)
        return;
    if (!S_ISDIR(st.st_mode)) {
        unlink(full);
        return;
    }
    if (st.st_uid != geteuid())
        return;
    int fd = open(full, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    DIR *d = fd >= 0 ? fdopendir(fd) : NULL;
    if (!d) {
        if (fd >= 0)
            close(fd);
        return;
    }
    for (struct dirent *e; (e = readdir(d)) != NULL;)
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
            unlinkat(dirfd(d), e->d_name, 0);
    closedir(d);
    rmdir(full);
}

/* Temporary folders of path (".NAME.tmpPID.*") that a compositor killed outright (kill -9,
 * a crash) left behind: removed when their process is gone. */
static void remove_stale_tmp(const char *path)
{
    const char *slash = strrchr(path, '/'), *name = slash ? slash + 1 : path;
    char dir[4096], prefix[512];
    snprintf(dir, sizeof dir, "%.*s", slash ? (int)(slash - path) : 1, slash ? path : ".");
    if (slash == path)
        snprintf(dir, sizeof dir, "/");
    if (snprintf(prefix, sizeof prefix, ".%s.tmp", name) >= (int)sizeof prefix)
        return;
    DIR *d = opendir(dir);
    if (!d)
        return;
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        if (strncmp(e->d_name, prefix, strlen(prefix)) != 0)
            continue;
        char *end;
        long pid = strtol(e->d_name + strlen(prefix), &end, 10);
        if (end == e->d_name + strlen(prefix) || pid <= 0 || pid == (long)getpid())
            continue;
        if (!process_alive(pid)) {
            char full[4700];
            snprintf(full, sizeof full, "%s/%s", dir, e->d_name);
            remove_stage(full);
        }
    }
    closedir(d);
}

void stage_begin(void)
{
    interrupt_guard(remove_tmp);
}

/* The file in the staging folder has the target's extension, so the writer picks the
 * format; it is renamed over the target only when complete (stage_place). */
int stage_write(int k, const char *path, const Image *img, const ImageAttribute *attrs, int nattrs)
{
    char err[1024], *tmp = tmp_paths[k], *tdir = tmp_dirs[k];
    size_t tmplen = sizeof tmp_paths[k];
    const char *slash = strrchr(path, '/'), *dot = strrchr(path, '.');
    int dir = slash ? (int)(slash - path + 1) : 0;
    remove_stale_tmp(path);
    if (snprintf(tdir, tmplen, "%.*s.%s.tmp%ld.XXXXXX", dir, path, slash ? slash + 1 : path, (long)getpid()) >=
            (int)tmplen ||
        !mkdtemp(tdir)) {
        fprintf(stderr, "compositor: '%s' is not written, the old one is kept: cannot make a folder beside it: %s\n",
                path, strerror(errno));
        tdir[0] = '\0';
        return STATUS_IO;
    }
    snprintf(tmp, tmplen, "%s/out%s", tdir, dot && (!slash || dot > slash) ? dot : "");
    int wrc = image_write(tmp, img, attrs, nattrs, err, sizeof err);
    readlog_forget(tmp); /* read back by the writer, if at all: its own output */
    if (wrc != 0) {
        unlink(tmp);
        rmdir(tdir);
        tmp[0] = tdir[0] = '\0';
        fprintf(stderr, "compositor: '%s' is not written, the old one is kept: %s\n", path, err);
        return STATUS_IO;
    }
    return 0;
}

/* The staged tmp renamed over path, which must be absent or a regular file of this user's
 * (rename replaces a symlink itself, never what it points to; this refuses to, and to
 * replace a folder, a device or another user's file); tmp NULL: the check alone. 0, or -1
 * with errno set. */
static int output_place(const char *tmp, const char *path)
{
    struct stat st;
    if (lstat(path, &st) == 0 && (!S_ISREG(st.st_mode) || st.st_uid != geteuid())) {
        errno = S_ISLNK(st.st_mode) ? ELOOP : EEXIST;
        return -1;
    }
    return tmp ? rename(tmp, path) : 0;
}

int stage_place(const char *const finals[STAGE_MAX])
{
    for (int k = 0; k < STAGE_MAX; k++) /* each checked first: all replaced, or none */
        if (finals[k] && output_place(NULL, finals[k]) != 0) {
            fprintf(stderr, "compositor: '%s' is not replaced, nor the other outputs: %s\n", finals[k],
                    errno == ELOOP ? "it is a symlink (only a regular file of yours is replaced)"
                                   : "it is not a regular file of yours");
            return STATUS_IO;
        }
    for (int k = 0; k < STAGE_MAX; k++)
        if (finals[k] && output_place(tmp_paths[k], finals[k]) != 0) {
            fprintf(stderr, "compositor: '%s' is not replaced: %s\n", finals[k],
                    errno == ELOOP ? "it is a symlink (only a regular file of yours is replaced)"
                    : errno == EEXIST ? "it is not a regular file of yours"
                                      : strerror(errno));
            return STATUS_IO;
        } else if (finals[k])
            tmp_paths[k][0] = '\0';
    return 0;
}

void stage_end(void)
{
    remove_tmp();
    for (int k = 0; k < STAGE_MAX; k++)
        tmp_paths[k][0] = tmp_dirs[k][0] = '\0';
}
