/* exec_child.c — iris_exec PROGRAM ARGS...: strace's child, which becomes POV-Ray with the
 * parent-death signal set (a POV-Ray that outlived its strace would render on unseen). As
 * iris --exec does, without starting iris again (its libraries: 10 ms a pass). */
#define _GNU_SOURCE
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <sys/prctl.h>
#include <unistd.h>

int main(int argc, char **argv)
{
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() == 1 || argc < 2)
        return 127;
    execvp(argv[1], argv + 1);
    fprintf(stderr, "iris: cannot run %s: %s\n", argv[1], strerror(errno));
    return 127;
}
