/* fuzz_driver_ini.c — libFuzzer target: an INI file as iris reads it (driver/args.c, as
 * POV-Ray 3.7's processoptions.cpp parses it: sections, comments, several switches a line,
 * quoted values), given on the command line as "FILE.ini" and as "FILE.ini[Section]". */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "tmpfile.h"

#include "../driver/args.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *ini = fuzz_file(data, size, 0, ".ini");
    if (!ini)
        return 0;
    char sect[600], err[2048];
    snprintf(sect, sizeof sect, "%s[Low]", ini);
    for (int k = 0; k < 2; k++) {
        char *argv[3] = {"iris", k ? sect : (char *)ini, NULL};
        args a;
        args_init(&a);
        args_parse(&a, 2, argv, err, sizeof err);
        args_free(&a);
    }
    return 0;
}
