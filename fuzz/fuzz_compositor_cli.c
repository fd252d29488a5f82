/* fuzz_compositor_cli.c — libFuzzer target: the compositor's command-line parser. The input
 * is split at NUL and newline bytes into argv[1..]. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "../compositor/cli.h"
#include "split_args.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *argv[66];
    int argc;
    char *buf = split_args("compositor", data, size, argv, 66, &argc);
    if (buf) {
        CompositorOptions o;
        char err[512];
        cli_parse(&o, argc, argv, err, sizeof err);
        free(buf);
    }
    return 0;
}
