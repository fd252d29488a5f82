/* run.h — a plan rendered on this machine: a pool of JOBS processes (POV-Ray passes and
 * frames' compositing) started in the plan's order as their inputs are ready, one
 * progress line, and every process stopped on any exit path.
 *
 * Process tree: iris → strace → POV-Ray (strace execs `iris --exec` which only sets
 * PR_SET_PDEATHSIG and execs povray in place, so a POV-Ray dies with its strace, and each
 * strace and compositor with iris, whatever signal ends it, kill -9 included). */
#ifndef IRIS_RUN_H
#define IRIS_RUN_H

#include "plan.h"

/* Renders p's stale passes and composites its frames. Returns 0, 1 (a step failed: the
 * first failure's reason is run_failure()), or 130 (interrupted: finished passes kept). */
int run_local(plan *p);

/* iris --exec PROGRAM ARGS...: under strace, sets the parent-death signal and execs. */
int run_exec_child(int argc, char **argv);

/* One pass and one frame, as a farm's task runs them (farm_task.c): 0 done, 1 failed (the
 * reason printed, and kept: run_failure), 130 interrupted. A water pass whose scene has
 * no water is done without rendering. */
int run_one_pass(plan *p, int frame, int pass);
int run_one_frame(plan *p, int frame);

const char *run_failure(void);
/* How many frames were composited (the others' outputs were up to date). */
int run_composited(void);
/* The farm's failure, to be the render's last line. */
void run_set_failure(const char *why);


#endif
