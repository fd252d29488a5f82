/* spawn.h — one way to run a child program: its argv, its folder, where its output goes,
 * what it does in the child before exec (an environment of its own), dying with its parent
 * (PR_SET_PDEATHSIG), and its exit status. */
#ifndef IRIS_SPAWN_H
#define IRIS_SPAWN_H

#include <sys/types.h>

#define SPAWN_INHERIT (-1) /* an output left as the parent's */
#define SPAWN_NULL (-2)    /* an output to /dev/null */

typedef struct {
    const char *dir;      /* the child's folder, or NULL: the parent's */
    const char *log;      /* stdout and stderr both into this file (made, truncated; never through
                             a symlink), or NULL: out and err below */
    int out, err;         /* a descriptor, SPAWN_INHERIT or SPAWN_NULL (0 in a literal: inherit) */
    int in_null;          /* stdin from /dev/null */
    int death_signal;     /* sent to the child when the parent dies (0: none) */
    int search;           /* find argv[0] on PATH (execvp), else argv[0] is a path */
    int say_exec_error;   /* when exec fails, "cannot run ARGV0: REASON" on the child's stderr, */
    const char *who;      /* after "WHO: " when this is not NULL */
    void (*before_exec)(void *arg); /* run in the child just before exec, or NULL */
    void *arg;
} spawn_opts;

/* Starts argv (NULL-terminated) as o says: its pid, or -1 (errno). A child that cannot be
 * set up or exec'd exits 127. */
pid_t spawn_start(char *const argv[], const spawn_opts *o);
/* Waits for pid: its exit status, or -1 (killed by a signal, or no such child). */
int spawn_wait(pid_t pid);
/* spawn_start then spawn_wait. */
int spawn_run(char *const argv[], const spawn_opts *o);

#endif
