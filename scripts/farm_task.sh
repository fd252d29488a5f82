#!/bin/bash
# farm_task.sh — one Slurm array task of a render (scripts/farm_slurm.sh): line FIRST +
# SLURM_ARRAY_TASK_ID of LIST, run by scripts/run_task.sh with the task's CPUs. A task
# that fails is requeued once (Slurm runs it again, SLURM_RESTART_COUNT=1); its second
# failure ends it, and its message stays in the progress folder.
# usage: farm_task.sh LIST FIRST
set -uo pipefail
# sbatch runs a copy of this script from its spool folder: the project is IRIS_ROOT.
root=$IRIS_ROOT
line=$(sed -n "$(($2 + SLURM_ARRAY_TASK_ID + 1))p" "$1")
[ -n "$line" ] || { echo "farm_task: no task $((SLURM_ARRAY_TASK_ID + $2)) in $1" >&2; exit 2; }
export IRIS_THREADS=${SLURM_CPUS_PER_TASK:-1}
# shellcheck disable=SC2086
"$root/scripts/run_task.sh" $line && exit 0
rc=$?
# Slurm ends a requeued task at once and ignores how it exits; it runs it again after the
# cluster's credential lifetime (cred_expire, 2 minutes by default).
if [ "${SLURM_RESTART_COUNT:-0}" = 0 ]; then
    echo "farm_task: failed (exit $rc); requeued for a second attempt" >&2
    echo "$line" >"$IRIS_PROGRESS/retried_${SLURM_ARRAY_JOB_ID}_$SLURM_ARRAY_TASK_ID"
    scontrol requeue "${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}" && exit 0
fi
# A task that failed before it could say why (run_task.sh writes POV-Ray's and the
# compositor's messages) leaves this.
compgen -G "$IRIS_PROGRESS/failed_*" >/dev/null ||
    echo "a farm task ($line) failed with exit $rc on $(hostname); see its log in $IRIS_TOP/farm/logs" \
        >"$IRIS_PROGRESS/failed_task_${SLURM_ARRAY_JOB_ID}_$SLURM_ARRAY_TASK_ID"
exit "$rc"
