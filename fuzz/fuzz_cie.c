/* fuzz_cie.c — libFuzzer target: the CIE table reader, and band weights over what it read. */
#include <stdint.h>
#include <stdlib.h>

#include "../common/cie.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    CieTable cmf, e;
    char err[512];
    if (cie_parse(&cmf, (const char *)data, size, 3, err, sizeof err) != 0)
        return 0;
    BandSet bands;
    if (!bands_init(&bands, 500, 520, 10) && !cie_illuminant_e(&e, &cmf)) {
        double w[3][3];
        cie_band_weights(&cmf, &e, &bands, w);
        cie_free(&e);
    }
    bands_free(&bands);
    cie_free(&cmf);
    return 0;
}
