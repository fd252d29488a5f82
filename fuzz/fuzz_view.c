/* fuzz_view.c — libFuzzer target: the iris_view.txt parser and the camera it builds. */
#include <stdint.h>

#include "../common/view.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    View v;
    if (view_parse((const char *)data, size, &v) == 0) {
        double a, z, y, i, j;
        view_pixel(&v, 0, 0, &a, &z, &y);
        view_find(&v, 42.0, -30.0, &i, &j);
    }
    return 0;
}
