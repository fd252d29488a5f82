/* farm_cmd.h — what the farm's two halves share (farm.h's farm_run in farm_submit.c,
 * farm_task_main in farm_task.c): Slurm's commands run without a shell, their output
 * captured, and the farm's small text files written whole. Private to farm_*.c. */
#ifndef IRIS_FARM_CMD_H
#define IRIS_FARM_CMD_H

#include <signal.h>

/* Runs argv (argv[0] found on PATH) with stdin /dev/null, dying with iris (SIGKILL), its
 * signal mask *mask (NULL: nothing blocked). Its stdout (and stderr too with merge) into
 * *out, malloc'd, NUL-terminated; without merge its stderr into *err likewise (err NULL: to
 * /dev/null). One it cannot exec says "cannot run PROGRAM: REASON" there and exits 127.
 * Returns its exit status, or -1 (it could not run, or a signal ended it). */
int farm_cmd(char *const argv[], char **out, char **err, int merge, const sigset_t *mask);
/* TEXT written to PATH whole (write_file_atomic): 0 or -1 (errno). */
int farm_write_text(const char *path, const char *text);

#endif
