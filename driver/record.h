/* record.h — what a step read, by content, and whether its output is still up to date:
 * the one staleness rule of every step iris runs (POV-Ray passes, compositing).
 *
 * A pass runs under strace (run.c), which logs every file POV-Ray opened or tried to open
 * (strace.h reads that log). As gcc -MD does for make, what it opened becomes the step's
 * record, by content (SHA-256: hash.h):
 *
 *   iris record 1
 *   key <what> <value>          the step's key lines, in order (POV-Ray's and iris's
 *                               identity, the scene, the tables, the size, the options...)
 *   output <sha256> <path>      each output as the step wrote it (the pass's image)
 *   read <sha256> <path>        each file read (a file changed while the step ran, by its
 *                               content time or its inode's change time, which no edit can
 *                               set back, gets 64 zeros: the step runs again)
 *   absent <path>               each path tried and not found (one appearing is a file
 *                               found earlier on the search path)
 *   end
 *
 * Paths are escaped (rec_escape): '\\' as "\\\\", bytes below 0x21 and 0x7f..0xff as \xNN
 * (lowercase hex), so any name fits on a line; key lines likewise, but with their spaces
 * kept. A record without its "end" line (or anything after it), with a line it cannot
 * read, or with no "read" line (every pass reads its scene) is damaged or empty, and the
 * step runs again. Records are written to a temporary file in the record's folder
 * (RECORD.tmp.PID.N), flushed, fsynced and renamed, after the outputs are complete and
 * verified.
 *
 * All functions may be called from several threads (hash.h's cache has a lock). */
#ifndef IRIS_RECORD_H
#define IRIS_RECORD_H

#include <stddef.h>
#include <time.h>

#include "strace.h"

/* A step's key: "what value" lines (what: one word). Start from rec_key k = {0}. */
typedef struct {
    char **line;
    int n, cap;
    int failed;           /* an allocation failed: rec_write and rec_why refuse the key */
} rec_key;

/* Appends the line "WHAT VALUE" (VALUE NULL: ""). Returns 0, or -1 when out of memory (the
 * key is then marked failed, so a key missing a line can never match a record). */
int rec_key_add(rec_key *k, const char *what, const char *value);
void rec_key_free(rec_key *k);

/* Writes RECORD (a path) for a step that ran in WORKDIR (POV-Ray's working folder: relative
 * paths in the log are relative to it) from the strace log TRACE, started at START.
 * Of the log's opens, as strace_read (strace.h) finds them, through LINKS:
 *   - read, each path once in the log's order, except a file the step also wrote (not a
 *     dependency) and what is not a regular file now (a folder opened without
 *     O_DIRECTORY);
 *   - absent, each path once in the log's order.
 * A read file modified (content or inode change time) at START or later, or gone, gets the
 * zero hash; "at START" is up to 10 ms before it (the kernel stamps files with a clock a
 * tick behind), or START's second and the one before it for a time of whole seconds (a
 * filesystem keeping no finer times). So a file a step reads must be complete 10 ms
 * before it starts, or the step records it as changed and runs again next time.
 * outputs: the step's outputs (full paths), hashed as they are now.
 * Returns 0, or -1 with a one-line reason in err (RECORD is then left as it was). */
int rec_write(const char *record, const rec_key *key, const char *trace, const char *workdir,
              const strace_link *links, int nlinks, const char *const *outputs, int noutputs,
              struct timespec start, char *err, size_t errlen);

/* The same for a step that was not traced but knows what it reads (a frame's compositing):
 * READS (full paths, recorded as given, in order, each once, with START's zero-hash rule),
 * no absent line. */
int rec_write_files(const char *record, const rec_key *key, const char *const *reads, int nreads,
                    const char *const *outputs, int noutputs, struct timespec start, char *err,
                    size_t errlen);

/* Why the step whose record is RECORD must run again, one line into why (paths below
 * SHOW_BELOW, if not NULL, shown relative to it; escaped as key lines are, so the reason
 * stays one line), returning 1; or 0 when it is up to date. No process is started; each
 * file is hashed at most once per process (hash_file's cache).
 * outputs: what the step must have left (full paths). In this order:
 *   "not rendered yet"                       an output is missing
 *   "no record of the files it read"          RECORD cannot be opened
 *   "its record of the files it read is damaged"   a line it cannot read, no "end" line
 *   "its record of the files it read is empty"     0 bytes, or no "read" line
 *   "its image is not the one POV-Ray wrote (truncated or changed)"   an output's hash
 *                                            differs, or the record has none for it
 *   "<what> changed"                          the first key line that differs: the given
 *                                            key's first word ("options" when the record
 *                                            has more lines and the given ones all match)
 *   "<path> now exists, ahead of the file it read on the search path"   an absent path
 *   "<path> is gone" / "<path> changed while it rendered" / "<path> changed"   the first
 *                                            read line (in order) that no longer holds
 *   "out of memory" (or an unusable key)  */
int rec_why(const char *record, const rec_key *key, const char *const *outputs, int noutputs,
            const char *show_below, char *why, size_t whylen);

/* Escaping for record lines: writes s escaped into out (size n); returns 0, or -1 if it
 * does not fit (4 * strlen(s) + 1 bytes always do). rec_unescape is its inverse (out may
 * be s itself): -1 on a bad escape ("\\" not followed by '\\' or "xNN", or "\x00"), a byte
 * that should have been escaped, or no room (strlen(s) + 1 bytes always do). */
int rec_escape(const char *s, char *out, size_t n);
int rec_unescape(const char *s, char *out, size_t n);

#endif
