/* povlog.h — POV-Ray's messages in a pass's log, and the warnings of a whole render.
 *
 * POV-Ray writes messages as "Parse Warning: ...", "File 'x.pov' line 6: Parse Error: ...",
 * "Fatal error in parser: ...", "Possible Parse Error: ..." (a warning), wrapped at 80
 * columns (continuation lines start with a space), sometimes after a line
 * "File: isocacti.pov  Line: 81" that says where a render-time message comes from. Each
 * becomes one message: its wrapped lines joined, runs of spaces made one, "FILE line N: "
 * in front when it names a place, and paths through the pass folder's links named as the
 * user knows them: "in/scene.pov" as the scene's path, "in/dir/" as the scene's folder,
 * "in/povinc/" as iris.inc's folder (inc + "/"). */
#ifndef IRIS_POVLOG_H
#define IRIS_POVLOG_H

#include <stddef.h>
#include <stdio.h>

/* POVLOG_NOTE: a line iris.inc itself says (#debug "iris.inc: ..."), for the user. */
typedef enum { POVLOG_WARNING, POVLOG_ERROR, POVLOG_NOTE } povlog_kind;

typedef struct {
    povlog_kind kind;
    char *text;
} povlog_msg;

typedef struct {
    povlog_msg *msg;
    int n, cap;
} povlog;

/* Reads LOG's messages, appending them to l (start from povlog l = {0}). scene: the scene's
 * full path (NULL or "": in/scene.pov and in/dir/ kept); inc: iris.inc's folder (NULL or "":
 * in/povinc/ kept). A link path is renamed only where a path can start (at the start, or
 * after a space, a quote...: "domain/scene.pov" is not in/scene.pov). Returns 0, or -1
 * (errno) when LOG cannot be read or memory runs out: the messages read so far stay in l. */
int povlog_read(povlog *l, const char *log, const char *scene, const char *inc);
void povlog_free(povlog *l);
/* The notes of l (POVLOG_NOTE), each on a line "render: TEXT" to f. */
void povlog_notes_print(const povlog *l, FILE *f);
/* The first error's text, or NULL. */
const char *povlog_first_error(const povlog *l);

/* The log LOG is of a POV-Ray whose front end gave up starting its render threads (it
 * waits a fixed time, which a busy machine can exceed) before parsing anything: running it
 * again is all it needs. */
int povlog_start_timed_out(const char *log);

/* What a scene pass's log says of the render itself, read once: whether it used a mesh
 * camera ("This rendering uses the following experimental feature(s): mesh camera", the
 * lines POV-Ray wraps read with their whitespace as one space) and POV-Ray's version ("Ray
 * Tracer Version 3.7.0.10.unofficial": "3.7.0.10.unofficial"; "" when it says none). */
typedef struct {
    int mesh_camera;
    char version[65];
} povlog_facts;
/* 0, or -1 (errno) when LOG cannot be read: f then says nothing. */
int povlog_facts_read(const char *log, povlog_facts *f);

/* The warnings of a render, each once, with the passes that raised it. */
typedef struct {
    char *key;        /* "FILE line N: " and the words, numbers replaced by '#' */
    char *text;       /* the first one's text */
    char *passes;     /* "grey, scene, base": the passes' labels, frame prefix fNNNN- removed */
    int most;         /* the most times it came in one pass */
    /* private: the passes' labels (as in passes) and the times in the latest log of each */
    char **pass_names; int *pass_times; int npass;
} povlog_warning;

typedef struct {
    povlog_warning *w;
    int n, cap;
} povlog_summary;

/* Adds the warnings of one pass's log l, LABEL (start from povlog_summary s = {0}).
 * Warnings are told apart by file, line and words, not by the numbers in them (an
 * isosurface's max_gradient warning comes once per copy). Each call is one pass: "most"
 * counts within one call, so an animation's frames (f0001-grey, f0002-grey: one pass
 * "grey" in the list) each count on their own. Returns 0, or -1 when memory runs out
 * (s stays consistent, to be freed). */
int povlog_summary_add(povlog_summary *s, const char *label, const povlog *l);
/* One line per warning, in the order first seen:
 * "render: POV-Ray warns (pass[es] P1, P2[; N times in a pass, the first shown]): TEXT" */
void povlog_summary_print(const povlog_summary *s, FILE *f);
void povlog_summary_free(povlog_summary *s);

#endif
