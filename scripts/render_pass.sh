#!/bin/bash
# render_pass.sh — one POV-Ray pass of render.sh: bands FIRST..FIRST+COUNT-1 of NBANDS in
# the R, G, B channels of pass_PASS.exr. Written under a temporary name and renamed when
# POV-Ray succeeds, so an interrupted pass leaves no half image behind.
# usage (from render.sh's generated makefile): render_pass.sh PASS FIRST COUNT NPASSES NBANDS
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
pass=$1 first=$2 count=$3 nbands=$5
work=$IRIS_WORK
out=$(printf 'pass_%03d.exr' "$pass")
tmp=".$out.tmp$$.exr"
log=$(printf 'pass_%03d.log' "$pass")
cd "$work" || exit 1
trap 'rm -f "$tmp"' EXIT
trap 'rm -f "$tmp"; exit 130' INT TERM

t0=$(date +%s.%N)
# shellcheck disable=SC2086
if ! "$root/scripts/pov_scene.sh" "$IRIS_SCENE" "$tmp" "$IRIS_W" "$IRIS_H" "$IRIS_TABLES" "$IRIS_AA" \
    "$IRIS_THREADS" Declare=Iris_Pass="$first" Declare=Iris_Pass_Bands="$count" $IRIS_DECLARES \
    >"$log" 2>&1 || [ ! -s "$tmp" ]; then
    # One line for render.sh to report: POV-Ray's first error, with its file and line.
    # POV-Ray wraps its messages at 80 columns: join continuation lines first.
    why=$(awk '/^ / && NR > 1 { line = line $0; next } { if (line ~ /[Ee]rror/ && !done) { print line; done = 1 } line = $0 }
        END { if (line ~ /[Ee]rror/ && !done) print line }' "$log" | sed 's/  */ /g')
    echo "POV-Ray failed on $(basename "$IRIS_SCENE") (pass $pass, bands $((first + 1))-$((first + count)) of $nbands): ${why:-see $work/$log}" \
        >"progress/failed_$pass"
    exit 1
fi
mv "$tmp" "$out"
touch "progress/done_$pass"
t1=$(date +%s.%N)
done_passes=$(find progress -name 'done_*' | wc -l)
todo=$(cat progress/todo)
start=$(cat progress/start)
# A progress line per band of this pass: band k of N, wavelength, elapsed, ETA.
for ((k = first; k < first + count; k++)); do
    lambda=$(awk -F, -v k="$k" 'NR == k + 2 { print $2 }' "$IRIS_TABLES/bands.csv")
    awk -v k=$((k + 1)) -v n="$nbands" -v l="$lambda" -v a="$start" -v b="$t1" -v p="$t0" \
        -v d="$done_passes" -v t="$todo" 'BEGIN {
            e = b - a; eta = d > 0 ? e / d * (t - d) : 0
            printf "band %d of %d  %6.1f nm  pass %.1f s  elapsed %.1f s  ETA %.1f s\n", k, n, l, b - p, e, eta }'
done
