#!/bin/bash
# render_pass.sh — one POV-Ray pass of render.sh into OUT (pass_*.exr): the scene file with
# Declare=Iris__Pass_Kind=KIND (0 scene, 1 grey rain, 2 bands; see povinc/iris.inc).
# Written under a temporary name and renamed when POV-Ray succeeds, so an interrupted pass
# leaves no half image behind. With IRIS_TRACE=1, POV-Ray runs under strace and the files
# it read become the pass's record (scripts/passdeps.sh), with the key render.sh wrote
# for it (pass_NAME.key.new: POV-Ray's version and the options) as pass_NAME.key.
# An animation's frame F renders with +SFF +EFF among the options: POV-Ray then numbers
# its output file (the temporary name plus F), which is looked for under that name.
# usage (through scripts/run_task.sh): render_pass.sh OUT KIND W H AA LABEL [Declare=...]
# environment: IRIS_WORK (the pass folder, with its link folder in/), IRIS_THREADS,
#   IRIS_DECLARES, IRIS_TRACE, IRIS_SCENE (the scene's path, for messages), IRIS_PROGRESS
#   (where progress and failures are kept; IRIS_WORK/progress), IRIS_FRAMES (frames in
#   all, for the progress line of an animation)
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
. "$root/scripts/progress.sh"
out=$1 kind=$2 w=$3 h=$4 aa=$5 label=$6
shift 6
work=$IRIS_WORK
pass=${out%.exr}
tmp=".$pass.tmp$$-.exr"
trace=".$pass.trace$$"
log="$pass.log"
progress=${IRIS_PROGRESS:-$work/progress}
cd "$work" || exit 1
cleanup() { rm -f "$trace" ".$pass.tmp$$-"* ".$pass.rca.tmp$$"; } # the image, POV-Ray's .pov-state
trap cleanup EXIT
trap 'cleanup; exit 130' INT TERM
# A retried pass (a farm's second attempt) has no failure until it fails again.
rm -f "$progress/failed_$label"

# The image there is out of date (render.sh runs only such passes): gone before its new
# record is written, so an interrupt between the two cannot pair them.
rm -f "$out"
# Radiosity is computed once, by the scene pass, as the scene asks: its cache
# (pass_scene.rca; empty without radiosity) is loaded by the frame's other passes, which
# then gather almost no samples of their own (iris.inc's Iris__Radiosity_Cache) and see
# the same indirect light, so their differences are the rain's light alone.
radiosity=()
if [ "$out" = pass_scene.exr ]; then
    # What the scene pass records of the scene (iris_scene.txt, iris.inc's) is its own.
    rm -f pass_scene.rca iris_scene.txt
    radiosity=(+RFO +RF".$pass.rca.tmp$$")
elif [ -s pass_scene.rca ]; then
    radiosity=(+RFI +RFpass_scene.rca Declare=Iris__Radiosity_Cache=1)
fi
t0=$(date +%s.%N)
if [ "${IRIS_TRACE:-0}" = 1 ]; then export IRIS_TRACE="$work/$trace"; else unset IRIS_TRACE; fi
# numbered_output: the image POV-Ray wrote, under the temporary name (renamed to it if
# POV-Ray numbered it as an animation's frame).
numbered_output() {
    local f
    for f in ".$pass.tmp$$-"[0-9]*.exr; do [ -s "$f" ] && mv -f -- "$f" "$tmp"; done
    [ -s "$tmp" ]
}
# shellcheck disable=SC2086
if ! "$root/scripts/pov_scene.sh" in "$tmp" "$w" "$h" "$aa" "$IRIS_THREADS" \
    Declare=Iris__Pass_Kind="$kind" "${radiosity[@]}" "$@" $IRIS_DECLARES >"$log" 2>&1 || ! numbered_output; then
    # One line for render.sh to report: POV-Ray's first error, with its file and line
    # (named as the user knows them, not through the link folder).
    why=$(awk -f "$root/scripts/pov_log.awk" "$log" | awk -F'\t' '$1 == "error" { print $2; exit }')
    echo "POV-Ray failed on $(basename -- "$IRIS_SCENE") (pass $label): ${why:-see $work/$log}" >"$progress/failed_$label"
    exit 1
fi
# The image is renamed into place last: a pass counts as rendered only with its record,
# which holds the image's own hash. Rendered untraced, it has no record at all: the old
# one, of the files an earlier render read, would pass for this image's.
if [ -n "${IRIS_TRACE:-}" ]; then
    sha256sum <"$tmp" | cut -c1-64 >"$pass.image.new" && mv "$pass.image.new" "$pass.image" &&
        "$root/scripts/passdeps.sh" record "$trace" "$pass" "$t0" && mv "$pass.key.new" "$pass.key" || exit 1
else
    rm -f "$pass.deps" "$pass.absent" "$pass.key" "$pass.image" || exit 1
fi
[ ! -f ".$pass.rca.tmp$$" ] || mv -f ".$pass.rca.tmp$$" "$pass.rca"
# A scene without Iris_Sun records nothing: an empty record says so (a missing one would
# render its scene pass again every time).
[ "$out" != pass_scene.exr ] || [ -f iris_scene.txt ] || : >iris_scene.txt || exit 1
mv "$tmp" "$out"
t1=$(date +%s.%N)
# progress/done_LABEL holds the pass's wall time, s (make bench reads it).
awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f\n", b - a }' >"$progress/done_$label"
progress_count "$progress"
frames_done=""
[ "${IRIS_FRAMES:-0}" = 0 ] || frames_done="  frames done $done_frames of $IRIS_FRAMES"
printf 'pass %d of %d  %-12s %s s  %s%s\n' "$done_passes" "$todo" "$label" \
    "$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }')" "$(progress_eta "$progress")" "$frames_done"
