#!/bin/bash
# farm_slurm.sh — render.sh's plan rendered by a Slurm cluster instead of this machine.
#
# It assumes what a render farm has: the band folder (build/bands or BANDS), the output
# folder, the project and the scene's files on a filesystem every node shares, at the
# same paths, and POV-Ray and OpenImageIO installed on the nodes. It submits, with sbatch:
#   iris-pass   job arrays of the plan's passes (frames x passes, one task each; 1000 per
#               array at most, Slurm's default MaxArraySize)
#   iris-water  an array of the passes that wait for their frame's scene pass (the water's
#               light, when the scene pass has not said yet whether the scene has water),
#               after iris-pass (--dependency=afterok)
#   iris-frame  an array of the frames' compositing, after all passes (afterok, and
#               --kill-on-invalid-dep so a failed pass cancels it instead of leaving it
#               pending)
# Every task is --requeue (Slurm runs a preempted task or one on a failed node again) and
# a task that fails is requeued once by itself (scripts/farm_task.sh). It then waits,
# printing progress as passes and frames finish, until no job of its own is left. A
# second render submits only what is missing: the plan has only the stale passes.
# usage: farm_slurm.sh PLAN      (render.sh runs it with FARM=slurm)
# environment: IRIS_* (as scripts/run_task.sh), FARM_OPTS (more sbatch options, e.g.
#   "--partition=render --cpus-per-task=4"; POV-Ray uses the task's CPUs), and Slurm's own
#   SBATCH_* variables.
# Exit status: 0 done, 1 a task failed (its message in IRIS_PROGRESS/failed_*), 2 sbatch
# refused the jobs, 130 interrupted (the jobs are cancelled; finished passes are kept).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
. "$root/scripts/progress.sh"
plan=$1
farm=$IRIS_TOP/farm
progress=$IRIS_PROGRESS
rm -rf "$farm"
mkdir -p "$farm/logs"
awk '$1 == "pass" && $3 != "if-water"' "$plan" >"$farm/passes.txt"
awk '$1 == "pass" && $3 == "if-water"' "$plan" >"$farm/water.txt"
awk '$1 == "frame"' "$plan" >"$farm/frames.txt"
read -r -a opts <<<"${FARM_OPTS:-}"
# Every job id submitted, one a line: what an interrupt or a refusal cancels, what is waited for.
: >"$farm/jobs.txt"
cancel() { [ ! -s "$farm/jobs.txt" ] || xargs -r scancel <"$farm/jobs.txt" 2>/dev/null || true; }
# arrays NAME LIST [sbatch options]: LIST's lines as arrays of 1000 tasks at most; prints
# their ids, colon-separated (for --dependency)
arrays() {
    local name=$1 list=$2 n first id ids=""
    shift 2
    n=$(wc -l <"$list")
    for ((first = 0; first < n; first += 1000)); do
        id=$(sbatch --parsable --job-name="$name" --array=0-$((n - first < 1000 ? n - first - 1 : 999)) --requeue \
            --export=ALL --output="$farm/logs/${name}_%A_%a.out" --chdir="$IRIS_TOP" "${opts[@]}" "$@" \
            "$root/scripts/farm_task.sh" "$list" "$first" 2>"$farm/sbatch.err") || {
            echo "render: sbatch refused the $name jobs: $(awk 'NF { print; exit }' "$farm/sbatch.err")" >&2
            cancel
            exit 2
        }
        id=${id%%;*}
        echo "$id" >>"$farm/jobs.txt"
        ids+=":$id"
    done
    echo "${ids#:}"
}
trap 'trap - INT TERM HUP; cancel; echo "render: interrupted; the farm'"'"'s jobs are cancelled, finished passes are kept, run again to resume" >&2; exit 130' INT TERM HUP
after=""
[ ! -s "$farm/passes.txt" ] || after=$(arrays iris-pass "$farm/passes.txt")
if [ -s "$farm/water.txt" ]; then
    ids=$(arrays iris-water "$farm/water.txt" ${after:+--dependency=afterok:$after --kill-on-invalid-dep=yes})
    after=${after:+$after:}$ids
fi
arrays iris-frame "$farm/frames.txt" ${after:+--dependency=afterok:$after} --kill-on-invalid-dep=yes >/dev/null
echo "render: submitted to Slurm: jobs $(paste -sd, "$farm/jobs.txt") ($(wc -l <"$farm/passes.txt") + $(wc -l <"$farm/water.txt") passes, $(wc -l <"$farm/frames.txt") frames); logs in $farm/logs"

# Waiting: squeue lists a job while it is pending, running or requeued; an ended one is
# left out by the state filter, and one Slurm has forgotten (MinJobAge) is an invalid id.
# squeue failing otherwise (slurmctld unreachable) for a minute ends the wait.
queued() { # sets n, the jobs not ended
    local out
    if out=$(squeue -h -j "$(paste -sd, "$farm/jobs.txt")" -t PD,R,CG,CF,S,RQ,RF,RH,RS,SO -o %i 2>&1); then
        unreachable=0
        n=$(grep -c . <<<"$out" || true)
    elif [[ $out == *"Invalid job id"* ]]; then
        n=0
    else
        unreachable=$((unreachable + 1))
        [ "$unreachable" -lt 60 ] || { cancel; echo "render: squeue failed for a minute: $out" >&2; exit 2; }
        n=1
    fi
}
unreachable=0
frames=$(wc -l <"$farm/frames.txt") last=""
while :; do
    queued
    progress_count "$progress"
    now="$done_passes $done_frames $retried"
    if [ "$now" != "$last" ]; then
        again=""
        [ "$retried" = 0 ] || again="  ($retried tasks failed once, requeued)"
        echo "farm: passes $done_passes of $todo, frames $done_frames of $frames  $(progress_eta "$progress")$again"
        last=$now
    fi
    [ "$n" -gt 0 ] || break
    sleep 1
done
trap - INT TERM HUP
# Failures stay in progress/failed_* (a retried task that succeeded removed its own). A
# shared filesystem may show a node's last files some seconds late (NFS attribute caches).
for _ in $(seq 30); do
    if compgen -G "$progress/failed_*" >/dev/null; then exit 1; fi
    progress_count "$progress"
    [ "$done_frames" -lt "$frames" ] || break
    sleep 1
done
[ "$done_frames" -ge "$frames" ] || {
    echo "the farm's jobs ended with $done_frames of $frames frames done and no task's message (see $farm/logs)" >"$progress/failed_farm"
    exit 1
}
