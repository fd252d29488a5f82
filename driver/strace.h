/* strace.h — what a step opened, from the log strace wrote while it ran: the files it read
 * and the paths it tried and did not find, for its record (record.h).
 *
 * A pass runs under strace (run.c), which logs every file POV-Ray opened or tried to open
 * (`strace -f -xx -e trace=open,openat,creat -o LOG`: "PID openat(AT_FDCWD, "\x2f...",
 * O_RDONLY) = 3", paths in hex, a call another thread interrupted as "<unfinished ...>"
 * and "<... openat resumed>"; "[pid PID] " and octal or C escapes are read too).
 *
 * Nothing here reads a file but the log: what the paths hold is the record's business. */
#ifndef IRIS_STRACE_H
#define IRIS_STRACE_H

/* A folder POV-Ray reads through a link in its working folder (run.c's link folder "in/"):
 * paths starting "in/NAME/" (or equal to "in/NAME") are taken for TARGET's. */
typedef struct {
    const char *name;     /* "scene.pov", "dir", "povinc", "tables", "lib1", ... */
    const char *target;   /* its full path */
} strace_link;

/* Paths in order (the strings are the strace_opens' own). */
typedef struct {
    const char **v;
    int n;
} strace_paths;

/* What a step opened, each path once, in the order it first opened it. */
typedef struct {
    strace_paths read;             /* opened (whether or not it also wrote it) */
    strace_paths absent;           /* tried and not found */
    struct strace_sets *sets;      /* the strings, and which paths it wrote (strace_wrote) */
} strace_opens;

/* The opens in the strace log TRACE of a step that ran in WORKDIR (its working folder:
 * relative paths in the log are relative to it). Of the log's calls (a call with
 * O_DIRECTORY is not an open):
 *   - written: creat, or O_WRONLY, O_RDWR or O_CREAT (whatever the result);
 *   - absent: failed with ENOENT; read: succeeded (other failures are ignored);
 *   - paths "in/NAME..." (relative, "./in/NAME...", or WORKDIR/in/NAME...) are the
 *     links' targets' (TARGET + the rest as given: "in/dir/../x" is TARGET/../x); other
 *     paths below WORKDIR (relative ones not climbing out of it with "..") are left out,
 *     as is a relative path of an openat on another folder than AT_FDCWD (POV-Ray opens
 *     none), and the system's files (/proc, /sys, /dev, /etc/ld.so.*, /etc/localtime,
 *     locales, the C library's gconv modules; shared libraries are not the system's:
 *     they are read like any file).
 * Returns 0; -1 when the log cannot be read (errno); -2 out of memory. Either way OPENS is
 * to be freed with strace_free. */
int strace_read(const char *trace, const char *workdir, const strace_link *links, int nlinks,
                strace_opens *opens);

/* The opens of a step that was not traced but knows what it read: PATHS, as given, each
 * once, in order; nothing absent, nothing written. Returns 0, or -2 out of memory (OPENS
 * to be freed with strace_free either way). */
int strace_known(const char *const *paths, int n, strace_opens *opens);

/* Whether the step opened PATH (as the opens have it) to write it. */
int strace_wrote(const strace_opens *opens, const char *path);

void strace_free(strace_opens *opens);

#endif
