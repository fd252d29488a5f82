/* frame.h — a frame's compositing: the compositor's command line from the plan and what
 * the frame's scene pass recorded (iris_scene.txt), the files it reads and writes, and
 * the key of its record (an animation's frame is composited again only when one of them
 * changed: record.h's rule). */
#ifndef IRIS_FRAME_H
#define IRIS_FRAME_H

#include <stddef.h>

#include "plan.h"

/* The compositor's argv (argv[0] its path). Returns 0, or -1 with the reason in err (the
 * frame's iris_scene.txt is damaged). */
int frame_argv(const plan *p, const plan_frame *fr, args_list *argv, char *err, size_t errlen);
/* What the compositing reads (binary, plugin, tables, passes, iris_scene.txt) and writes. */
void frame_files(const plan *p, const plan_frame *fr, args_list *reads, args_list *outputs);
/* Its key: the command line, one argument a line. */
void frame_key(const args_list *argv, rec_key *key);
/* Tables of drops that are not spheres hold one sun elevation (iris_bands.inc's
 * Iris__Tables_Sun_Elevation_Deg): when the frame's scene pass recorded a sun more than
 * FRAME_SUN_TOLERANCE_DEG from it (TABLES given by hand), one warning line on stderr says
 * so and how to mend it. Returns 1 when it warned. */
#define FRAME_SUN_TOLERANCE_DEG 0.25
int frame_warn_sun(const plan *p, const plan_frame *fr);

#endif
