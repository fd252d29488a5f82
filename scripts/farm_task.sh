#!/bin/bash
# farm_task.sh — one Slurm array task of a render (scripts/farm_slurm.sh): line FIRST +
# SLURM_ARRAY_TASK_ID of LIST, run by scripts/run_task.sh with the task's CPUs. A task
# that fails is requeued once (Slurm runs it again, SLURM_RESTART_COUNT=1); its second
# failure ends it, and its message stays in the progress folder.
# usage: farm_task.sh LIST FIRST
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
line=$(sed -n "$(($2 + SLURM_ARRAY_TASK_ID + 1))p" "$1")
[ -n "$line" ] || { echo "farm_task: no task $((SLURM_ARRAY_TASK_ID + $2)) in $1" >&2; exit 2; }
export IRIS_THREADS=${SLURM_CPUS_PER_TASK:-1}
# shellcheck disable=SC2086
"$root/scripts/run_task.sh" $line && exit 0
rc=$?
if [ "${SLURM_RESTART_COUNT:-0}" = 0 ]; then
    echo "farm_task: failed (exit $rc); requeued for a second attempt" >&2
    scontrol requeue "${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}" && sleep 600
fi
exit "$rc"
