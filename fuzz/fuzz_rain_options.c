/* fuzz_rain_options.c — libFuzzer target: raingen's command-line parser. */
#include <stdint.h>
#include <stdlib.h>

#include "../tablegen/rain_options.h"
#include "split_args.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *argv[66];
    int argc;
    char *buf = split_args("raingen", data, size, argv, 66, &argc);
    if (buf) {
        RainOptions o;
        char err[512];
        rain_options_parse(&o, argc, argv, err, sizeof err);
        free(buf);
    }
    return 0;
}
