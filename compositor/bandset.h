/* bandset.h — reads tablegen's bands.csv: the band list the band images belong to. */
#ifndef IRIS_BANDSET_H
#define IRIS_BANDSET_H

#include <stddef.h>

#include "../common/bands.h"

/* Fills *s (free with bands_free). Returns 0, or -1 with a one-line reason in err. */
int bandset_load(const char *path, BandSet *s, char *err, size_t errlen);
/* Same, from text in memory (the fuzz target's entry). */
int bandset_parse(const char *text, BandSet *s, char *err, size_t errlen);

#endif
