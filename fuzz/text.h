/* text.h — fuzz input as the NUL-terminated text the CSV parsers take. */
#ifndef IRIS_FUZZ_TEXT_H
#define IRIS_FUZZ_TEXT_H

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* A copy of data with a NUL after it (free it), or NULL without memory. */
static inline char *fuzz_text(const uint8_t *data, size_t size)
{
    char *text = malloc(size + 1);
    if (text) {
        memcpy(text, data, size);
        text[size] = '\0';
    }
    return text;
}

#endif
