/* fuzz_options.c — libFuzzer target: tablegen's command-line parser. The input is split at
 * NUL and newline bytes into argv[1..]. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "../tablegen/options.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *buf = malloc(size + 1), *argv[66] = { "tablegen" };
    int argc = 1;
    if (!buf)
        return 0;
    memcpy(buf, data, size);
    buf[size] = '\0';
    for (size_t k = 0, start = 0; k <= size && argc < 65; k++)
        if (buf[k] == '\0' || buf[k] == '\n') {
            buf[k] = '\0';
            argv[argc++] = buf + start;
            start = k + 1;
        }
    argv[argc] = NULL;
    TablegenOptions o;
    char err[512];
    options_parse(&o, argc, argv, err, sizeof err);
    free(buf);
    return 0;
}
