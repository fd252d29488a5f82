/* tmpfile.h — fuzz input as a file, for the parsers that read a path (an INI file, a
 * record, iris_scene.txt, a strace log): one file per process and suffix, rewritten each
 * input, under $TMPDIR or /tmp. */
#ifndef IRIS_FUZZ_TMPFILE_H
#define IRIS_FUZZ_TMPFILE_H

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* The path of a file holding data (NULL if it cannot be written). */
static inline const char *fuzz_file(const uint8_t *data, size_t size, int slot, const char *suffix)
{
    static char path[4][512];
    if (!path[slot][0]) {
        const char *t = getenv("TMPDIR");
        snprintf(path[slot], sizeof path[slot], "%s/iris-fuzz-%ld-%d%s", t && *t ? t : "/tmp", (long)getpid(), slot,
                 suffix);
    }
    FILE *f = fopen(path[slot], "wb");
    if (!f)
        return NULL;
    int ok = fwrite(data, 1, size, f) == size;
    if (fclose(f) || !ok)
        return NULL;
    return path[slot];
}

#endif
