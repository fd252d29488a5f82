/* farm.h — a plan rendered by a Slurm cluster instead of this machine.
 *
 * It assumes what a render farm has: the band folder, the output folder, the project and
 * the scene's files on a filesystem every node shares, at the same paths, and POV-Ray and
 * OpenImageIO on the nodes. iris submits with sbatch job arrays of its stale passes
 * (iris-pass), of the passes that wait for their frame's scene pass (iris-water,
 * afterok), and of the frames' compositing (iris-frame, afterok, --kill-on-invalid-dep);
 * each array task runs FARM_DIR/task.sh, `iris --task FARM_DIR LIST FIRST`, which builds
 * the same plan from the same command line (FARM_DIR/argv, FARM_DIR/cwd) and runs one
 * step: line FIRST + $SLURM_ARRAY_TASK_ID of FARM_DIR/LIST ("pass FRAME PASS",
 * "water FRAME PASS", "frame FRAME"; FRAME the frame's folder, "." for a still), with
 * $SLURM_CPUS_PER_TASK threads. Every task is --requeue, and one that fails is requeued
 * once by itself; a failure leaves its message in WORK/progress/failed_LABEL. iris then
 * waits, printing progress, until no job of its own is left. */
#ifndef IRIS_FARM_H
#define IRIS_FARM_H

#include "plan.h"

/* Submits p's steps and waits. 0 done, 1 a task failed (its message printed), 2 sbatch
 * refused, 130 interrupted (the jobs cancelled). */
int farm_run(plan *p);
/* iris --task FARM_DIR LIST FIRST (on a node): 0 done (or requeued), else the step's status. */
int farm_task_main(int argc, char **argv);
/* The command line iris was called with, kept for the tasks (main calls it first). */
void farm_keep_argv(int argc, char **argv);

#endif
