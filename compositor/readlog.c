/* readlog.c — every file the compositor opens for reading, as it opens it: fopen and open
 * are wrapped at link time (-Wl,--wrap=fopen,--wrap=open, the compositor's own objects
 * only), so no input can be left out of iris's record of the compositing by a list kept
 * by hand. --reads=FILE writes them, one absolute path a line, at the end (readlog.h). */
#define _GNU_SOURCE
#include "readlog.h"

#include <fcntl.h>
#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

FILE *__real_fopen(const char *path, const char *mode);
int __real_open(const char *path, int flags, ...);

static char **seen;
static size_t nseen, capseen;

/* The kernel's files (the compositor's own /proc/PID/stat look-ups) are no input. */
static void note(const char *path)
{
    if (!path || !strncmp(path, "/proc/", 6) || !strncmp(path, "/sys/", 5) || !strncmp(path, "/dev/", 5))
        return;
    char *full = realpath(path, NULL);
    if (!full)
        return; /* not there: the open fails, and so does the compositor */
    for (size_t i = 0; i < nseen; i++)
        if (!strcmp(seen[i], full)) {
            free(full);
            return;
        }
    if (nseen == capseen) {
        size_t cap = capseen ? 2 * capseen : 32;
        char **s = realloc(seen, cap * sizeof *s);
        if (!s) {
            free(full);
            return;
        }
        seen = s, capseen = cap;
    }
    seen[nseen++] = full;
}

FILE *__wrap_fopen(const char *path, const char *mode)
{
    if (mode && mode[0] == 'r' && !strchr(mode, '+'))
        note(path);
    return __real_fopen(path, mode);
}

int __wrap_open(const char *path, int flags, ...)
{
    mode_t m = 0;
    if (flags & O_CREAT) {
        va_list ap;
        va_start(ap, flags);
        m = (mode_t)va_arg(ap, int);
        va_end(ap);
    }
    if ((flags & O_ACCMODE) == O_RDONLY && !(flags & O_DIRECTORY))
        note(path);
    return __real_open(path, flags, m);
}

void readlog_forget(const char *path)
{
    char *full = realpath(path, NULL);
    for (size_t i = 0; full && i < nseen; i++)
        if (!strcmp(seen[i], full)) {
            free(seen[i]);
            seen[i] = seen[--nseen];
            break;
        }
    free(full);
}

int readlog_write(const char *out)
{
    char tmp[PATH_MAX + 32];
    if (snprintf(tmp, sizeof tmp, "%s.tmpXXXXXX", out) >= (int)sizeof tmp)
        return -1;
    int fd = mkstemp(tmp);
    FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
    if (!f) {
        if (fd >= 0)
            close(fd), unlink(tmp);
        return -1;
    }
    for (size_t i = 0; i < nseen; i++)
        if (!strchr(seen[i], '\n'))
            fprintf(f, "%s\n", seen[i]);
    if (ferror(f) | (fclose(f) != 0) || rename(tmp, out) != 0) {
        unlink(tmp);
        return -1;
    }
    return 0;
}
