#!/bin/bash
# render.sh — renders any POV-Ray scene with Iris' spectral rain and composites it.
#
# The scene renders as written, in RGB (the scene pass, with the rain's extinction), and
# the rain's in-scattered light is rendered apart and made spectral:
#   MODE=fast   (default) one grey rain pass: per pixel the rain's light S for a grey sun
#               and the scattering angle it was seen at; the compositor applies each band's
#               phase function from droplet.csv, averaged over the pixel's angles.
#   MODE=bands  the reference: one POV-Ray pass per PACK bands, the rain's light in each
#               band computed by POV-Ray through the df3 tables.
# Each rain pass is the scene plus the rain's light times a gain; the compositor subtracts
# a scene pass sampled the same way (the base: anti-aliasing off, SS x SS samples per
# pixel), weights the bands by the CIE CMFs x illuminant x the sun's spectrum and adds
# them to the scene pass in linear light: OUT/<scene>.png (sRGB) and .exr (linear). The
# rain's light per band is kept in <band folder>/rain.exr, listed per band in bands.txt,
# with RAIN_OUT=1 (the tests and figures read it; a 61-band one costs 0.5 s at 640x480).
# Passes run in parallel through make. Each pass keeps a record of every file POV-Ray read
# for it and of its options (scripts/passdeps.sh): it renders again exactly when one of
# those changed in content, and render.sh says which, one line per pass. Band folders are
# keyed by the scene's full path and the options: build/bands/<name>-<path hash>/<options>.
#
# usage: scripts/render.sh SCENE.pov [W [H]]     SCENE may be any path, or a name in scenes/
# environment: MODE (fast), TABLES (the scene's sidecar table set, else build/tables or
#   build/tables-stepSTEP), STEP (15, nm), OUT (out), NAME (the output's name: OUT/NAME.png;
#   the scene's file name without .pov), PACK (3; bands per pass in
#   MODE=bands), JOBS (cores), EV (exposure, stops; 0), ILLUMINANT (d65; the sunlight's
#   spectrum), AA (the scene pass's POV-Ray +A threshold; 0.3; 0 = off), SS (rain passes'
#   samples per pixel along each axis, 1..8; 1), RAIN_ONLY (1: the rain's light alone),
#   RAIN_OUT (1: also the rain's light per band, rain.exr in the band folder),
#   TONEMAP (the PNG's tone curve: filmic, the default, rolls highlights off and keeps
#   hues; clip; the EXR stays linear), FOOTPRINT (fast path: pixel, the default, averages
#   the phase function over the angles a pixel spans; point takes it at the pixel's centre
#   angle; df3 as MODE=bands reads it),
#   DECLARES (extra POV-Ray Declare=Name=value options), BIN (build/bin), BANDS (where
#   passes are kept; build/bands)
# Exit status: 0 done, 2 bad input (one line on stderr), 130 interrupted (finished
# passes are kept; the next run renders only the rest).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
die() { echo "render: $*" >&2; exit 2; }
. "$root/scripts/csv.sh"
. "$root/scripts/scene_key.sh"

[ $# -ge 1 ] || die "usage: scripts/render.sh SCENE.pov [W [H]]"
scene_arg=$1
# A name without folder and .pov is a scene of the project (SCENE=fogbow).
[ -e "$scene_arg" ] || [ ! -f "$root/scenes/$scene_arg.pov" ] || scene_arg=$root/scenes/$scene_arg.pov
W=${2:-640}
H=${3:-480}
STEP=${STEP:-15}
OUT=${OUT:-$root/out}
PACK=${PACK:-3}
JOBS=${JOBS:-$(nproc)}
EV=${EV:-0}
TONEMAP=${TONEMAP:-filmic}
ILLUMINANT=${ILLUMINANT:-d65}
AA=${AA:-0.3}
SS=${SS:-1}
MODE=${MODE:-fast}
RAIN_ONLY=${RAIN_ONLY:-0}
RAIN_OUT=${RAIN_OUT:-0}
DECLARES=${DECLARES:-}
BIN=${BIN:-$root/build/bin}

case "$scene_arg" in *$'\n'*) die "the scene's path has a line break in it; rename the file or its folder" ;; esac
[ -f "$scene_arg" ] || die "scene '$scene_arg' does not exist"
scene=$(full_path "$scene_arg")
[ -r "$scene" ] || die "scene '$scene_arg' is not readable"
name=$(basename -- "$scene" .pov)
NAME=${NAME:-$name}
case "$NAME" in "" | */* | . | ..) die "NAME must be a file name for the output, without a folder, not '$NAME'" ;; esac
case "$W$H" in *[!0-9]*) die "width and height must be whole numbers of pixels, not '$W' x '$H'" ;; esac
[ "$W" -ge 1 ] && [ "$W" -le 16384 ] && [ "$H" -ge 1 ] && [ "$H" -le 16384 ] ||
    die "width and height must be 1..16384 pixels"
case "$AA" in *[!0-9.]* | "") die "AA must be a number (0 = off), not '$AA'" ;; esac
case "$PACK" in 1 | 2 | 3) ;; *) die "PACK must be 1, 2 or 3 bands per render, not '$PACK'" ;; esac
case "$SS" in [1-8]) ;; *) die "SS must be 1..8 samples per pixel along each axis, not '$SS'" ;; esac
case "$MODE" in fast | bands) ;; *) die "MODE must be fast or bands, not '$MODE'" ;; esac
case "$RAIN_ONLY" in 0 | 1) ;; *) die "RAIN_ONLY must be 0 or 1, not '$RAIN_ONLY'" ;; esac
case "$RAIN_OUT" in 0 | 1) ;; *) die "RAIN_OUT must be 0 or 1, not '$RAIN_OUT'" ;; esac
case "${FOOTPRINT:-pixel}" in pixel | point | df3) ;; *) die "FOOTPRINT must be pixel, point or df3, not '$FOOTPRINT'" ;; esac
command -v povray >/dev/null || die "POV-Ray is not installed (povray not on PATH): run make deps as root"
[[ $STEP =~ ^[0-9]+([.][0-9]+)?$ ]] || die "STEP must be a band spacing in nm, not '$STEP'"
if [ -z "${TABLES:-}" ]; then
    TABLES=$(BIN=$BIN "$root/scripts/tables.sh" "$scene" "$STEP" "$root/build") || exit 2
fi
[ -d "$TABLES" ] && TABLES=$(cd -- "$TABLES" && pwd)
[ -f "$TABLES/bands.csv" ] && [ -f "$TABLES/iris_bands.inc" ] && [ -f "$TABLES/compose.csv" ] ||
    die "no tables in '$TABLES' (or tables from an older tablegen): run make tables"
[ -x "$BIN/compositor" ] || die "no compositor in '$BIN': run make"

case "$JOBS" in "" | *[!0-9]*) die "JOBS must be a whole number of parallel renders, not '$JOBS'" ;; esac
[ "$JOBS" -ge 1 ] && [ "$JOBS" -le 256 ] || die "JOBS must be 1..256"
# The compositor checks its own options (EV, ILLUMINANT) now, not after an hour of rendering.
if ! why=$("$BIN/compositor" --bands "$TABLES/bands.csv" --compose "$TABLES/compose.csv" \
    --illuminant "$ILLUMINANT" --exposure "$EV" --tonemap "$TONEMAP" --weights /dev/null 2>&1); then
    die "${why#compositor: }"
fi
nbands=$(csv_rows "$TABLES/bands.csv")
tag=$(printf '%s|%s' "$TABLES" "$DECLARES" | cksum | cut -d' ' -f1)
BANDS=${BANDS:-$root/build/bands}
if [ "$MODE" = bands ]; then pack_tag="-pack$PACK"; else pack_tag=""; fi
work="$BANDS/$(scene_key "$scene")/${W}x${H}-$MODE$pack_tag-aa$AA-ss$SS-t$tag"
mkdir -p "$work" 2>/dev/null || die "cannot create the band folder '$work'"
"$root/scripts/pov_scene.sh" --links "$work/in" "$scene" "$TABLES" || die "cannot make the link folder '$work/in'"
# The output folder is made only when there is an image to put in it.
probe=$OUT
while [ ! -e "$probe" ]; do probe=$(dirname "$probe"); done
[ -d "$probe" ] && [ -w "$probe" ] && [ "$(cd "$probe" && pwd -P)" != /proc ] ||
    die "cannot write to the output folder '$OUT'"

# The passes: "image kind width height aa label declares" (kind as iris.inc's Iris_Pass_Kind).
# The scene pass, as written, with the user's anti-aliasing; it also records the sun and
# the view. Rain passes and their base sample every pixel the same way: no adaptive
# anti-aliasing (it decides from colour, and the rain changes the colour), SS x SS pixels.
ws=$((W * SS)) hs=$((H * SS))
# rain_passes IMAGE_PREFIX LABEL [DECLARE]: the rain passes of one light, on stdout, one a
# line: the grey pass, or PACK bands per pass (image PREFIX000.exr, ...).
rain_passes() {
    if [ "$MODE" = fast ]; then
        echo "$1.exr 1 $ws $hs 0 $2 ${3:-}"
        return
    fi
    for ((first = 0; first < nbands; first += PACK)); do
        count=$((nbands - first < PACK ? nbands - first : PACK))
        echo "$(printf '%s%03d.exr' "$1" $((first / PACK))) 2 $ws $hs 0 $2_$((first + 1))-$((first + count)) Declare=Iris_Pass=$first Declare=Iris_Pass_Bands=$count ${3:-}"
    done
}
# band_images IMAGE_PREFIX: the compositor's band arguments for those passes, in band order.
band_images() {
    for ((k = 0; k < nbands; k++)); do printf '%s/%s%03d.exr:%d\n' "$work" "$1" $((k / PACK)) $((k % PACK)); done
}
# With Iris_Water (the scene pass records it in iris_scene.txt) the rain has a second light,
# the sunlight the water reflects onto it, with passes of its own (Iris_Light=1): a first
# render of a scene finds that out from its scene pass and renders them after the others.
if [ "$MODE" = fast ]; then
    readarray -t water_passes < <(rain_passes pass_grey_water grey_water Declare=Iris_Light=1)
else
    readarray -t water_passes < <(rain_passes pass_w water Declare=Iris_Light=1)
fi
has_water() { [ -f "$work/iris_scene.txt" ] && awk '$1 == "water" && $3 == 1 { w = 1 } END { exit !w }' "$work/iris_scene.txt"; }
# The rain passes come first: make starts passes in this order, and they are the long ones.
passes=()
if has_water; then passes+=("${water_passes[@]}"); fi
if [ "$MODE" = fast ]; then
    readarray -t -O ${#passes[@]} passes < <(rain_passes pass_grey grey)
else
    readarray -t -O ${#passes[@]} passes < <(rain_passes pass_ bands)
fi
passes+=("pass_scene.exr 0 $W $H $AA scene Declare=Iris_Write_Info=1")
base=pass_scene.exr
if [ "$AA" != 0 ] || [ "$SS" != 1 ]; then
    passes+=("pass_base.exr 0 $ws $hs 0 base")
    base=pass_base.exr
fi
npasses=${#passes[@]}

# What each pass depends on beyond the files POV-Ray reads: POV-Ray itself, the way Iris
# runs it, and the options; a pass's key (pass_NAME.key) is compared line by line.
# POV-Ray's version is its binary's content (asking povray --version costs 0.25 s).
pov_id="povray $(sha256sum <"$(readlink -f "$(command -v povray)")" | cut -c1-16)"
iris_id="iris $(cat "$root/scripts/pov_scene.sh" "$root/scripts/povray.sh" | sha256sum | cut -c1-16)"
# Recording what POV-Ray reads needs strace, and ptrace permitted (some containers forbid it).
trace=1
if ! "$root/scripts/povray.sh" --can-trace; then
    trace=0
    echo "render: strace cannot trace POV-Ray here, so no pass can be known up to date: all render" >&2
fi
# plan_passes PASS...: which of them need rendering (stale, with the reasons why), written
# as the make file run_passes runs; each stale pass gets its key file (pass_NAME.key.new).
plan_passes() {
    stale=()
    reasons=()
    for p in "$@"; do
        read -r f kind pw ph paa label extra <<<"$p"
        printf '%s\n' "$pov_id" "$iris_id" "scene $scene" "tables $TABLES" "size ${pw}x$ph" "antialiasing $paa" \
            "options Declare=Iris_Pass_Kind=$kind ${extra:-} $DECLARES" >"$work/${f%.exr}.key.new"
        why=$("$root/scripts/passdeps.sh" why "$work/${f%.exr}" "$(dirname -- "$scene")")
        if [ "$trace" = 0 ]; then why=${why:-its record cannot be kept}; fi
        if [ -n "$why" ]; then
            stale+=("$p")
            reasons+=("pass $label: $why")
        else
            rm -f "$work/${f%.exr}.key.new"
        fi
    done
    mk="$work/passes.mk"
    {
        echo "# generated by scripts/render.sh — one target per POV-Ray pass to render"
        echo "all:"
        for p in "${stale[@]}"; do
            f=${p%% *}
            printf '.PHONY: %s\nall: %s\n%s:\n\t@"$$IRIS_ROOT/scripts/render_pass.sh" %s\n' "$f" "$f" "$f" "$p"
        done
    } >"$mk.tmp"
    mv "$mk.tmp" "$mk"
}

export IRIS_ROOT="$root" IRIS_SCENE="$scene" IRIS_WORK="$work" IRIS_THREADS="$JOBS" IRIS_DECLARES="$DECLARES" IRIS_TRACE="$trace"
# make runs in its own process group, so an interrupt can stop every POV-Ray it started;
# each pass cleans up its own temporary image (render_pass.sh).
interrupted() {
    trap - INT TERM HUP
    if [ -n "${make_pid:-}" ]; then
        kill -TERM -- -"$make_pid" 2>/dev/null || true
        # Wait (up to 10 s) until every process of the pass group, POV-Ray too, is gone.
        for _ in $(seq 1 100); do kill -0 -- -"$make_pid" 2>/dev/null || break; sleep 0.1; done
        kill -KILL -- -"$make_pid" 2>/dev/null || true
    fi
    wait 2>/dev/null
    find "$work" -maxdepth 1 \( -name '.pass_*' -o -name 'pass_*.tmp' \) -delete 2>/dev/null
    echo "render: interrupted; $(find "$work/progress" -name 'done_*' | wc -l) passes finished are kept, run again to resume" >&2
    exit 130
}
run_passes() { # the passes plan_passes wrote
    trap interrupted INT TERM HUP
    setsid make -s -C "$work" -f passes.mk -j "$JOBS" all 2>"$work/make.err" &
    make_pid=$!
    if ! wait "$make_pid"; then
        make_pid=
        why=$(awk 'NR == 1 { print; exit }' "$work"/progress/failed_* 2>/dev/null || true)
        die "${why:-a band render failed (see $work/make.err)}"
    fi
    make_pid=
}

plan_passes "${passes[@]}"
todo=${#stale[@]}
echo "render: $name at ${W}x${H}, MODE=$MODE: $nbands bands, $npasses POV-Ray passes, $todo to render, $JOBS jobs"
[ "$todo" -eq 0 ] || printf '%s\n' "${reasons[@]}"
rm -rf "$work/progress"
mkdir -p "$work/progress"
date +%s.%N >"$work/progress/start"
echo "$todo" >"$work/progress/todo"
run_passes
# The scene pass has now said whether the scene has water; its passes follow if that was
# not known before.
if has_water && [[ " ${passes[*]} " != *" ${water_passes[0]} "* ]]; then
    passes+=("${water_passes[@]}")
    npasses=${#passes[@]}
    plan_passes "${water_passes[@]}"
    echo "render: the scene has water: ${#water_passes[@]} more POV-Ray passes, for the sunlight it reflects onto the rain"
    [ ${#stale[@]} -eq 0 ] || printf '%s\n' "${reasons[@]}"
    echo $((todo + ${#stale[@]})) >"$work/progress/todo"
    run_passes
fi

# The sun the scene pass recorded (Iris_Sun): its colour lights the rain.
sun=1,1,1
if [ -f "$work/iris_scene.txt" ]; then
    sun=$(awk '$1 == "sun" { printf "%s,%s,%s", $2, $3, $4; exit }' "$work/iris_scene.txt")
fi
rain_args=()
water=0
if has_water; then water=1; fi
if [ "$MODE" = fast ]; then
    rain_args=(--grey "$work/pass_grey.exr" --droplet "$TABLES/droplet.csv" --footprint "${FOOTPRINT:-pixel}")
    if [ $water = 1 ]; then
        # the sun's height above the water: its incidence sets the water's reflectance
        rain_args+=(--grey-water "$work/pass_grey_water.exr" --water-cos "$(awk '$1 == "sun" { print $6; exit }' "$work/iris_scene.txt")")
    fi
else
    readarray -t rain_args < <(band_images pass_)
    if [ $water = 1 ]; then readarray -t -O ${#rain_args[@]} rain_args < <(band_images pass_w); fi
fi
[ "$RAIN_ONLY" = 1 ] && rain_args+=(--rain-only)
rain_out=()
if [ "$RAIN_OUT" = 1 ]; then rain_out=(--rain-out "$work/rain.exr"); else rm -f "$work/rain.exr" "$work/bands.txt"; fi
trap - INT TERM HUP
mkdir -p "$OUT" 2>/dev/null || die "cannot create the output folder '$OUT'"
"$BIN/compositor" --quiet --bands "$TABLES/bands.csv" --compose "$TABLES/compose.csv" --sun "${sun:-1,1,1}" \
    --illuminant "$ILLUMINANT" --exposure "$EV" --tonemap "$TONEMAP" --scene "$work/pass_scene.exr" --base "$work/$base" \
    --supersample "$SS" --png "$OUT/$NAME.png" --exr "$OUT/$NAME.exr" "${rain_out[@]}" "${rain_args[@]}"
# bands.txt: each band's rain light, "image:channel" in band order — what the figures and
# tests read back.
if [ "$RAIN_OUT" = 1 ]; then
    for ((k = 0; k < nbands; k++)); do printf '%s/rain.exr:%d\n' "$work" $k; done >"$work/bands.txt.tmp"
    mv "$work/bands.txt.tmp" "$work/bands.txt"
fi
t0=$(cat "$work/progress/start")
awk -v a="$t0" -v b="$(date +%s.%N)" -v o="$OUT/$NAME" 'BEGIN { printf "render: wrote %s.png and %s.exr in %.1f s\n", o, o, b - a }'
