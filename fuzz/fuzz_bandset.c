/* fuzz_bandset.c — libFuzzer target: the compositor's bands.csv parser. */
#include <stdint.h>
#include <stdlib.h>

#include "text.h"

#include "../compositor/bandset.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = fuzz_text(data, size), err[512];
    if (!text)
        return 0;
    BandSet s;
    if (bandset_parse(text, &s, err, sizeof err) == 0)
        bands_free(&s);
    free(text);
    return 0;
}
