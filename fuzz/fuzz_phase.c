/* fuzz_phase.c — libFuzzer target: the compositor's droplet.csv parser and the pixel
 * means over what it parsed, for a fixed set of two bands (500 and 600 nm). */
#include <stdint.h>
#include <stdlib.h>

#include "text.h"

#include "../compositor/phase.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static double lam[2] = { 500, 600 }, lo[2] = { 450, 550 }, hi[2] = { 550, 650 };
    BandSet b = { 2, 100, lam, lo, hi };
    char *text = fuzz_text(data, size), err[512];
    if (!text)
        return 0;
    PhaseSet ps;
    if (phase_parse(text, &b, &ps, err, sizeof err) == 0) {
        double out[2];
        phase_mean(&ps, 42, 0.3, 0.1, out);
        phase_mean(&ps, -1, 5, 0, out);
        phase_mean(&ps, 179, 4, 3, out);
        phase_free(&ps);
    }
    free(text);
    return 0;
}
