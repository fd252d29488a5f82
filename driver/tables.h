/* tables.h — the table set a scene renders with, made when missing or out of date. The
 * one place that decides whether tables are stale, by content: a set is made again when
 * tablegen's or raingen's binary, the data they read (data/) or the options differ from
 * the key it was made with (.tables-key in its folder), never because of a time stamp.
 *
 * A scene that needs other tables than the default (a wave-optics model, a drop size) says
 * so in a sidecar file beside it: SCENE.tables holds tablegen options (lines starting with
 * # are comments), e.g. scenes/fogbow.tables; its set is BUILD/tables-KEY-stepSTEP (KEY:
 * tables_scene_key). Any other scene gets the default set: BUILD/tables, or
 * BUILD/tables-stepSTEP for another band spacing. Every set includes the rain curtain
 * (raingen). make tables asks the same (iris --make-tables [SCENE|- [STEP|- [BUILD]]], which prints the set's folder). */
#ifndef IRIS_TABLES_H
#define IRIS_TABLES_H

#include <stddef.h>

/* The name a scene's renders and table sets are kept under: its file name made safe
 * (letters, digits, . _ -) and 12 hex digits of the SHA-256 of its full path. */
char *tables_scene_key(const char *scene_full);
/* The folder of SCENE's table set (scene NULL: the default) in BUILD (the cache, place.h),
 * made with BIN's tablegen and raingen, keyed by the data in DATA, if needed; the default
 * set is SHIPPED (installed with iris: "" or NULL for none) when its key is the same. NULL
 * with the reason in err. */
char *tables_for(const char *data, const char *shipped, const char *bin, const char *build, const char *scene,
                 const char *step, char *err, size_t errlen);
/* Whether SCENE's sidecar asks for drops that are not spheres (--shape other than sphere,
 * --axis-ratio) without --sun-elevation-deg: their tables then follow the scene's sun. */
int tables_need_sun(const char *scene);
/* SCENE's set for the sun SUN_ELEVATION_DEG high (to 0.1 deg: the sidecar's options and
 * --sun-elevation-deg), in BUILD/tables-KEY-stepSTEP-sunE: one set per elevation, kept. */
char *tables_for_sun(const char *data, const char *bin, const char *build, const char *scene, const char *step,
                     double sun_elevation_deg, char *err, size_t errlen);

#endif
