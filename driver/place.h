/* place.h — where iris's files are: its home (common/home.h: iris.inc, data/, scenes/, the
 * programs it runs) and its cache, the one folder it writes besides the outputs:
 *
 *   CACHE/bands/      the passes, one band folder per scene and settings (setup.h)
 *   CACHE/tables*     the table sets made for scenes (tables.h)
 *   CACHE/ids, hashes, checked, locks, povhome   its small notes, locks and POV-Ray's home
 *
 * CACHE is CACHE_DIR (--cache-dir) when given, else a checkout's build/, else (installed)
 * $XDG_CACHE_HOME/iris, or ~/.cache/iris, as the XDG base directory specification has it. */
#ifndef IRIS_PLACE_H
#define IRIS_PLACE_H

#include "../common/home.h"

/* Iris's home for this program; ends iris (exit 2, one line) when it cannot be found. */
const home_dirs *place_home(void);
/* The cache folder, a full path, made (0700) if missing; GIVEN: CACHE_DIR, or "". Ends iris
 * when none can be made. malloc'd. */
char *place_cache(const char *given);

#endif
