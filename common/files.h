/* files.h — a file written whole and a folder removed, written once for every program. */
#ifndef IRIS_FILES_H
#define IRIS_FILES_H

#include <stddef.h>

/* Writes DATA (n bytes) to PATH whole: a temporary file beside it that no one can foresee
 * (mkstemp: never through a symlink), mode 0666 less the umask, fsync, rename. 0, or -1
 * with errno set (PATH untouched). */
int files_write_atomic(const char *path, const void *data, size_t n);
/* A folder and everything in it, removed in this process (no rm): links are removed, never
 * followed. 0, or -1 (errno). A folder already gone is 0. */
int files_remove_tree(const char *dir);

#endif
