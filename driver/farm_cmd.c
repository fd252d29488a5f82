/* farm_cmd.c — Slurm's commands (sbatch, squeue, scancel, scontrol) run for the farm, and
 * its text files written (farm_cmd.h). Prefix farm_. */
#define _GNU_SOURCE
#include "farm_cmd.h"

#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "../common/spawn.h"
#include "util.h"

/* In the child, before exec: SIGPIPE as by default (iris ignores it), and the mask the
 * command gets (the farm blocks its signals while it waits). */
static void farm_child_signals(void *arg)
{
    sigset_t none;
    const sigset_t *mask = arg;
    if (!mask) {
        sigemptyset(&none);
        mask = &none;
    }
    signal(SIGPIPE, SIG_DFL);
    sigprocmask(SIG_SETMASK, mask, NULL);
}

/* All that fd gives, into *to (malloc'd; to NULL: dropped); fd closed. */
static void farm_collect(int fd, char **to)
{
    if (fd < 0)
        return;
    buf b = {0};
    buf_read_fd(&b, fd);
    close(fd);
    char *s = xbuf_take(&b);
    if (to)
        *to = s;
    else
        free(s);
}

int farm_cmd(char *const argv[], char **out, char **err, int merge, const sigset_t *mask)
{
    int po[2], pe[2] = {-1, -1};
    if (pipe2(po, O_CLOEXEC))
        return -1;
    if (!merge && err && pipe2(pe, O_CLOEXEC)) {
        close(po[0]);
        close(po[1]);
        return -1;
    }
    spawn_opts o = {.out = po[1], .err = merge ? po[1] : pe[1] >= 0 ? pe[1] : SPAWN_NULL, .in_null = 1,
                    .death_signal = SIGKILL, .search = 1, .say_exec_error = 1,
                    .before_exec = farm_child_signals, .arg = (void *)mask};
    fflush(stdout);
    fflush(stderr);
    pid_t pid = spawn_start(argv, &o);
    close(po[1]);
    if (pe[1] >= 0)
        close(pe[1]);
    /* Output and errors are read in turn; the commands run here write a few lines, far
     * less than a pipe holds. */
    farm_collect(po[0], out);
    farm_collect(pe[0], err);
    return pid < 0 ? -1 : spawn_wait(pid);
}

int farm_write_text(const char *path, const char *text) { return write_file_atomic(path, text, strlen(text)); }
