/* stage.h — the outputs written all or none: each into a staging folder of its own beside
 * its target (".NAME.tmpPID.XXXXXX", made by mkdtemp: mode 0700, a name no one can foresee,
 * so no one else can plant a file or a symlink where the compositor writes), then, once
 * every one is complete, each checked to replace only a regular file of this user's, and
 * all renamed over their targets. An interrupt removes the staged files (interrupt.h);
 * staging folders a compositor killed outright left behind are removed when their process
 * is gone. */
#ifndef IRIS_STAGE_H
#define IRIS_STAGE_H

#include "../common/image_io.h"

#define STAGE_MAX 3 /* outputs staged at once: the EXR, the PNG, the rain's bands */

/* Guards the staged files against an interrupt, from here to stage_end. */
void stage_begin(void);

/* Writes img (the writer picks the format by path's extension) into slot k's staging
 * folder beside path. Returns 0, or STATUS_IO (status.h), said: the old file is kept. */
int stage_write(int k, const char *path, const Image *img, const ImageAttribute *attrs, int nattrs);

/* Renames each staged file over finals[k] (NULL: slot k unused), after checking every one
 * can be replaced (absent, or a regular file of this user's). Returns 0, or STATUS_IO,
 * said. */
int stage_place(const char *const finals[STAGE_MAX]);

/* Removes whatever is still staged, and the staging folders. */
void stage_end(void);

#endif
