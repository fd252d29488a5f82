/* util.h — the small things every part of iris needs: checked allocation, formatted
 * strings, paths, and files written whole (temp file in the same folder, fsync, rename). */
#ifndef IRIS_UTIL_H
#define IRIS_UTIL_H

#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>

#include "../common/buf.h"
#include "args.h"

void *xmalloc(size_t n);
void *xrealloc(void *p, size_t n);
char *xstrdup(const char *s);
/* A malloc'd string, as printf would print it. */
char *xprintf(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* b's text as a malloc'd string (b emptied), as buf_take; when b ran out of memory, iris
 * exits as xmalloc does. */
char *xbuf_take(buf *b);
char *vxprintf(const char *fmt, va_list ap);

/* The folder part of a path ("." when none) and the file part, malloc'd. */
char *path_dir(const char *path);
char *path_base(const char *path);
/* PATH's full path through its folder's physical location (the file itself need not be a
 * real path, a link stays a link); NULL when its folder does not exist. */
char *path_full(const char *path);
/* mkdir -p; 0 or -1 (errno). */
int mkdir_p(const char *path);
int file_exists(const char *path);
int dir_exists(const char *path);

/* Writes TEXT (n bytes) to PATH whole: PATH.tmpPID, fsync, rename. 0 or -1 (errno). */
int write_file_atomic(const char *path, const char *text, size_t n);
/* The whole content of a file, NUL-terminated, malloc'd (NULL on error, errno set). */
char *read_file(const char *path, size_t *n);

/* One process at a time holds FILE's lock (flock, closed on exec): a second waits, saying
 * "render: another render is using WHAT; waiting for it to finish". The descriptor, or -1
 * (errno). */
int lock_file(const char *file, const char *what);

/* l's strings as a NULL-terminated argv (the array malloc'd, the strings l's). */
char **list_argv(const args_list *l);
/* Frees an args_list's strings and array and empties it. */
void list_free(args_list *l);

/* iris's own executable's full path (NULL when /proc cannot tell). */
char *exe_path(void);
/* A file's size in bytes, -1 when it does not exist. */
long file_size(const char *path);
/* Appends a printf-formatted string to l. */
void list_pushf(args_list *l, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* Seconds since an arbitrary start (CLOCK_MONOTONIC) and since the epoch. */
double now_s(void);

#endif
