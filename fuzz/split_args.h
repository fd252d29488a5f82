/* split_args.h — turns fuzz input into argv for the CLI targets: argv[0] = prog, then one
 * argument per NUL- or newline-separated piece (at most max - 2), NULL-terminated, count
 * in *argc. Returns the buffer the arguments live in (free it), or NULL. */
#ifndef IRIS_SPLIT_ARGS_H
#define IRIS_SPLIT_ARGS_H

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static inline char *split_args(const char *prog, const uint8_t *data, size_t size, char **argv, int max,
                               int *argc_out)
{
    char *buf = malloc(size + 1);
    int argc = 1;
    if (!buf)
        return NULL;
    memcpy(buf, data, size);
    buf[size] = '\0';
    argv[0] = (char *)prog;
    for (size_t k = 0, start = 0; k <= size && argc < max - 1; k++)
        if (buf[k] == '\0' || buf[k] == '\n') {
            buf[k] = '\0';
            argv[argc++] = buf + start;
            start = k + 1;
        }
    argv[argc] = NULL;
    *argc_out = argc;
    return buf;
}

#endif
