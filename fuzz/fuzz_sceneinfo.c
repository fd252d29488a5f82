/* fuzz_sceneinfo.c — libFuzzer target: iris_scene.txt as the driver reads it
 * (driver/sceneinfo.c): damaged is refused, never read as a sun. */
#include <stdint.h>

#include "tmpfile.h"

#include "../driver/sceneinfo.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *f = fuzz_file(data, size, 0, ".txt");
    if (!f)
        return 0;
    sceneinfo s;
    char why[512];
    sceneinfo_read(f, &s, why, sizeof why);
    return 0;
}
