/* fuzz_driver_cmdline.c — libFuzzer target: iris's command line (driver/args.c), POV-Ray
 * switches, INI-style Key=Value words and long options, each piece one argument. */
#include <stdint.h>
#include <stdlib.h>

#include "split_args.h"

#include "../driver/args.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *argv[64], err[2048];
    int argc;
    char *buf = split_args("iris", data, size, argv, 64, &argc);
    if (!buf)
        return 0;
    args a;
    args_init(&a);
    args_parse(&a, argc, argv, err, sizeof err);
    args_free(&a);
    free(buf);
    return 0;
}
