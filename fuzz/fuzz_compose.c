/* fuzz_compose.c — libFuzzer target: the compositor's compose.csv parser, for a fixed set
 * of two bands (500 and 600 nm). */
#include <stdint.h>
#include <stdlib.h>

#include "text.h"

#include "../compositor/compose.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static double lam[2] = { 500, 600 }, lo[2] = { 450, 550 }, hi[2] = { 550, 650 };
    BandSet b = { 2, 100, lam, lo, hi };
    char *text = fuzz_text(data, size), err[512];
    if (!text)
        return 0;
    Compose c;
    if (compose_parse(text, &b, &c, err, sizeof err) == 0) {
        double rgb[3] = { 1, 0.8, 0.5 };
        (void)compose_sun(&c, 1, rgb);
        compose_free(&c);
    }
    free(text);
    return 0;
}
