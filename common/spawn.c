/* spawn.c — one way to run a child program (spawn.h). */
#define _GNU_SOURCE
#include "spawn.h"

#include <errno.h>
#include <fcntl.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

/* FD onto TARGET (0, 1, 2): SPAWN_NULL opens /dev/null, SPAWN_INHERIT (or 0) leaves it. */
static int put(int fd, int target)
{
    if (fd == SPAWN_NULL) {
        int n = open("/dev/null", target == 0 ? O_RDONLY : O_WRONLY);
        return n < 0 || dup2(n, target) < 0 ? -1 : (n != target ? close(n) : 0, 0);
    }
    return fd <= 0 || fd == target || dup2(fd, target) >= 0 ? 0 : -1;
}

static void child(char *const argv[], const spawn_opts *o)
{
    if (o->death_signal)
        prctl(PR_SET_PDEATHSIG, o->death_signal);
    int log = -1;
    if (o->log && (log = open(o->log, O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0666)) < 0)
        _exit(127);
    if ((o->dir && chdir(o->dir)) || (o->in_null && put(SPAWN_NULL, 0)) ||
        put(log >= 0 ? log : o->out, 1) || put(log >= 0 ? log : o->err, 2))
        _exit(127);
    if (o->before_exec)
        o->before_exec(o->arg);
    if (o->search)
        execvp(argv[0], argv);
    else
        execv(argv[0], argv);
    if (o->say_exec_error)
        dprintf(2, "%s%scannot run %s: %s\n", o->who ? o->who : "", o->who ? ": " : "", argv[0], strerror(errno));
    _exit(127);
}

pid_t spawn_start(char *const argv[], const spawn_opts *o)
{
    static const spawn_opts none;
    pid_t pid = fork();
    if (pid == 0)
        child(argv, o ? o : &none);
    return pid;
}

int spawn_wait(pid_t pid)
{
    int st;
    while (waitpid(pid, &st, 0) < 0)
        if (errno != EINTR)
            return -1;
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

int spawn_run(char *const argv[], const spawn_opts *o)
{
    pid_t pid = spawn_start(argv, o);
    return pid < 0 ? -1 : spawn_wait(pid);
}
