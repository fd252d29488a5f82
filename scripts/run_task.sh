#!/bin/bash
# run_task.sh — one task of a render's plan (render.sh's plan.txt), run the same wherever
# it runs: by render.sh's make file on this machine, or as a Slurm array task
# (scripts/farm_task.sh) on a node that shares the band folder.
#   run_task.sh pass DIR FLAG IMAGE KIND W H AA LABEL [OPTIONS...]
#       one POV-Ray pass (scripts/render_pass.sh) in the frame folder IRIS_TOP/DIR; with
#       FLAG if-water only when that frame's scene pass recorded water (else it is skipped)
#   run_task.sh frame DIR   the frame's compositing (scripts/composite.sh)
# environment: IRIS_TOP (the band folder), IRIS_PROGRESS, and render_pass.sh's IRIS_*.
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
. "$root/scripts/scene_info.sh"
kind=$1 dir=$IRIS_TOP/$2
case "$kind" in
pass)
    flag=$3
    shift 3
    if [ "$flag" = if-water ]; then
        # no water after all: nothing to render
        has_water "$dir" || { rm -f "$dir/${1%.exr}.key.new"; exit 0; }
        # water: one pass more to render than the plan knew (progress/todo)
        touch "$IRIS_PROGRESS/more_$6"
    fi
    IRIS_WORK=$dir exec "$root/scripts/render_pass.sh" "$@"
    ;;
frame) exec "$root/scripts/composite.sh" "$dir" ;;
*) echo "run_task: unknown task '$kind'" >&2; exit 2 ;;
esac
