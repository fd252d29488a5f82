/* fuzz_options.c — libFuzzer target: tablegen's command-line parser. The input is split at
 * NUL and newline bytes into argv[1..]. */
#include <stdint.h>
#include <stdlib.h>

#include "../tablegen/options.h"
#include "split_args.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *argv[66];
    int argc;
    char *buf = split_args("tablegen", data, size, argv, 66, &argc);
    if (buf) {
        TablegenOptions o;
        char err[512];
        options_parse(&o, argc, argv, err, sizeof err);
        free(buf);
    }
    return 0;
}
