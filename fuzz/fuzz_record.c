/* fuzz_record.c — libFuzzer target: a step's record as rec_why loads it, and a strace log
 * as rec_write turns it into one (driver/record.c, reading the log with driver/strace.c:
 * fuzz_strace.c fuzzes that reader alone). The input is split at its first NUL: the
 * record's text, then the log's. */
#include <stdint.h>
#include <string.h>

#include "tmpfile.h"

#include "../driver/record.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const uint8_t *nul = memchr(data, 0, size);
    size_t n1 = nul ? (size_t)(nul - data) : size;
    const char *rec = fuzz_file(data, n1, 0, ".rec");
    const char *log = fuzz_file(nul ? nul + 1 : data, nul ? size - n1 - 1 : 0, 1, ".log");
    const char *out = fuzz_file((const uint8_t *)"image", 5, 2, ".exr");
    if (!rec || !log || !out)
        return 0;
    rec_key k = {0};
    rec_key_add(&k, "povray", "3.7.0.10 unix");
    rec_key_add(&k, "size", "32x24");
    const char *outs[1] = {out};
    char why[1024], err[1024];
    rec_why(rec, &k, outs, 1, "/tmp", why, sizeof why);
    struct timespec start = {0, 0};
    rec_write(fuzz_file((const uint8_t *)"", 0, 3, ".rec2"), &k, log, "/tmp", NULL, 0, outs, 1, start, err,
              sizeof err);
    rec_key_free(&k);
    return 0;
}
