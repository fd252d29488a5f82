/* outdir.h — all-or-nothing output: files are written into a staging folder inside the
 * output folder and renamed into place only when every one of them was written whole.
 * A failed run removes what it staged (and any folder it created), so existing good
 * outputs are never clobbered by half-written ones. */
#ifndef IRIS_OUTDIR_H
#define IRIS_OUTDIR_H

#include <stddef.h>
#include <stdio.h>

typedef struct {
    char *out;
    char *staging;
    char **names;       /* staged files, committed in this order */
    int count, cap;
    char **made_dirs;   /* folders this run created, innermost last */
    int nmade;
} OutDir;

/* Creates --out if needed and a staging folder in it. Returns 0, or -1 with err set. */
int outdir_begin(OutDir *d, const char *out, char *err, size_t errlen);
/* Opens a staged file for writing; NULL with errno on failure. */
FILE *outdir_open(OutDir *d, const char *name);
/* Closes a staged file, reporting any earlier write error. Returns 0 or -1 (errno). */
int outdir_close(FILE *f);
/* Renames every staged file into --out. Returns 0, or -1 with err set. */
int outdir_commit(OutDir *d, char *err, size_t errlen);
/* Removes everything staged. Safe after a failed begin or commit. */
void outdir_abort(OutDir *d);
/* While d is staging, SIGINT, SIGTERM and SIGHUP remove the staged files and exit 130. */
void outdir_guard_signals(OutDir *d);

#endif
