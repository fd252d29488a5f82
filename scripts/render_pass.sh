#!/bin/bash
# render_pass.sh — one POV-Ray pass of render.sh into OUT (pass_*.exr): the scene file with
# Declare=Iris_Pass_Kind=KIND (0 scene, 1 grey rain, 2 bands; see povinc/iris.inc).
# Written under a temporary name and renamed when POV-Ray succeeds, so an interrupted pass
# leaves no half image behind.
# usage (from render.sh's generated makefile): render_pass.sh OUT KIND W H AA LABEL [Declare=...]
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=$1 kind=$2 w=$3 h=$4 aa=$5 label=$6
shift 6
work=$IRIS_WORK
tmp=".$out.tmp$$.exr"
log="${out%.exr}.log"
cd "$work" || exit 1
trap 'rm -f "$tmp"' EXIT
trap 'rm -f "$tmp"; exit 130' INT TERM

t0=$(date +%s.%N)
# shellcheck disable=SC2086
if ! "$root/scripts/pov_scene.sh" "$IRIS_SCENE" "$tmp" "$w" "$h" "$IRIS_TABLES" "$aa" "$IRIS_THREADS" \
    Declare=Iris_Pass_Kind="$kind" "$@" $IRIS_DECLARES >"$log" 2>&1 || [ ! -s "$tmp" ]; then
    # One line for render.sh to report: POV-Ray's first error, with its file and line.
    # POV-Ray wraps its messages at 80 columns: join continuation lines first.
    why=$(awk '/^ / && NR > 1 { line = line $0; next } { if (line ~ /[Ee]rror/ && !done) { print line; done = 1 } line = $0 }
        END { if (line ~ /[Ee]rror/ && !done) print line }' "$log" | sed 's/  */ /g')
    echo "POV-Ray failed on $(basename "$IRIS_SCENE") (pass $label): ${why:-see $work/$log}" >"progress/failed_$label"
    exit 1
fi
mv "$tmp" "$out"
touch "progress/done_$label"
t1=$(date +%s.%N)
done_passes=$(find progress -name 'done_*' | wc -l)
awk -v l="$label" -v a="$(cat progress/start)" -v b="$t1" -v p="$t0" -v d="$done_passes" -v t="$(cat progress/todo)" 'BEGIN {
    e = b - a; eta = d > 0 ? e / d * (t - d) : 0
    printf "pass %d of %d  %-12s %.1f s  elapsed %.1f s  ETA %.1f s\n", d, t, l, b - p, e, eta }'
