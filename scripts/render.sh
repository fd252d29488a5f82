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
# An animation (FRAMES=..., or POV-Ray's own +KFI/+KFF in DECLARES; scripts/animation.sh)
# renders each frame's passes in frame_FFFF/ of the band folder with POV-Ray's animation
# options for that frame, and composites each frame (scripts/composite.sh) into
# OUT/NAME/NAME_FFFF.png and .exr; MOVIE=1 encodes them (scripts/movie.sh).
# The work is written as a plan (plan.txt: the stale passes, then each frame's
# compositing), each line run by scripts/run_task.sh: here through make, the passes in
# parallel; with FARM=slurm as Slurm job arrays (scripts/farm_slurm.sh).
# Each pass keeps a record of every file POV-Ray read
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
#   passes are kept; build/bands), FRAMES, CLOCK, SUBSET, CYCLIC (an animation, see
#   scripts/animation.sh), MOVIE (1: also an MP4), FPS (24), FARM (local, or slurm: see
#   scripts/farm_slurm.sh; FARM_OPTS)
# Exit status: 0 done, 2 bad input (one line on stderr), 130 interrupted (finished
# passes are kept; the next run renders only the rest).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
die() { echo "render: $*" >&2; exit 2; }
. "$root/scripts/csv.sh"
. "$root/scripts/scene_key.sh"
. "$root/scripts/scene_info.sh"
. "$root/scripts/animation.sh"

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
FARM=${FARM:-}
MOVIE=${MOVIE:-0}
FPS=${FPS:-24}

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
case "$FARM" in "" | local) FARM="" ;; slurm) ;; *) die "FARM must be local or slurm, not '$FARM'" ;; esac
case "$MOVIE" in 0 | 1) ;; *) die "MOVIE must be 0 or 1, not '$MOVIE'" ;; esac
[[ $FPS =~ ^[0-9]+([.][0-9]+)?$ ]] && awk -v f="$FPS" 'BEGIN { exit !(f >= 1 && f <= 240) }' ||
    die "FPS must be a frame rate of 1..240 frames per second, not '$FPS'"
anim_parse
[ "$MOVIE" = 0 ] || [ "$anim" = 1 ] || die "MOVIE=1 needs an animation: give FRAMES=A-B too"
[ "$MOVIE" = 0 ] || command -v ffmpeg >/dev/null || die "MOVIE=1 needs ffmpeg (not on PATH): run make deps as root, or apt-get install ffmpeg"
if [ "$FARM" = slurm ]; then
    for c in sbatch squeue scancel scontrol; do
        command -v $c >/dev/null || die "FARM=slurm needs Slurm's $c on PATH (Debian: slurm-client), on a machine that can submit jobs"
    done
fi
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
# One render at a time in a band folder: a second waits for the first (and then finds its
# passes done) instead of the two deleting each other's work. The lock is held by every
# process of the render (make, the passes), so it lasts as long as any of them.
exec 9>"$work/.lock" || die "cannot lock the band folder '$work'"
if ! flock -n 9; then
    echo "render: another render is using '$work'; waiting for it to finish" >&2
    flock 9 || die "cannot lock the band folder '$work'"
fi
"$root/scripts/povray.sh" --conf || die "cannot write POV-Ray's settings under '$root/build/povhome'"
"$root/scripts/pov_scene.sh" --links "$work/in" "$scene" "$TABLES" || die "cannot make the link folder '$work/in'"
# The output folder is made only when there is an image to put in it.
probe=$OUT
while [ ! -e "$probe" ]; do probe=$(dirname "$probe"); done
[ -d "$probe" ] && [ -w "$probe" ] && [ "$(cd "$probe" && pwd -P)" != /proc ] ||
    die "cannot write to the output folder '$OUT'"

# The frames: a still is one frame, rendered in the band folder itself; frame F of an
# animation is rendered in frame_FFFF/ (its passes' labels start fFFFF-) with POV-Ray's
# animation options for that frame alone, and written as OUT/NAME/NAME_FFFF.png and .exr.
frames=(.)
if [ "$anim" = 1 ]; then
    frames=()
    for ((f = anim_from; f <= anim_to; f++)); do frames+=("$(printf 'frame_%04d' "$f")"); done
fi
nframes=${#frames[@]}

# The passes: "image kind width height aa label options" (kind as iris.inc's Iris__Pass_Kind).
# The scene pass, as written, with the user's anti-aliasing; it also records the sun and
# the view. Rain passes and their base sample every pixel the same way: no adaptive
# anti-aliasing (it decides from colour, and the rain changes the colour), SS x SS pixels.
ws=$((W * SS)) hs=$((H * SS))
# rain_passes IMAGE_PREFIX LABEL [OPTIONS]: the rain passes of one light, on stdout, one a
# line: the grey pass, or PACK bands per pass (image PREFIX000.exr, ...).
rain_passes() {
    if [ "$MODE" = fast ]; then
        echo "$1.exr 1 $ws $hs 0 $2 ${3:-}"
        return
    fi
    for ((first = 0; first < nbands; first += PACK)); do
        count=$((nbands - first < PACK ? nbands - first : PACK))
        echo "$(printf '%s%03d.exr' "$1" $((first / PACK))) 2 $ws $hs 0 $2_$((first + 1))-$((first + count)) Declare=Iris__Pass=$first Declare=Iris__Pass_Bands=$count ${3:-}"
    done
}
# frame_passes DIR: frame DIR's passes, "FLAG PASS" a line. With Iris_Water (the scene
# pass records it in iris_scene.txt) the rain has a second light, the sunlight the water
# reflects onto it, with passes of its own (Iris__Light=1). Before a frame's scene pass has
# ever run, that is not known: those passes get FLAG if-water, wait for the scene pass and
# render only if it found water. The rain passes come first: make starts passes in this
# order, and they are the long ones.
frame_passes() {
    local d=$1 fl="" opts="" water=""
    if [ "$d" != . ]; then
        fl=$(printf 'f%04d-' $((10#${d#frame_})))
        opts=$(anim_frame_opts $((10#${d#frame_})))
    fi
    if has_water "$work/$d"; then water=-; elif [ ! -f "$work/$d/iris_scene.txt" ]; then water=if-water; fi
    if [ -n "$water" ] && [ "$MODE" = fast ]; then
        rain_passes pass_grey_water "${fl}grey_water" "Declare=Iris__Light=1 $opts" | sed "s/^/$water /"
    elif [ -n "$water" ]; then
        rain_passes pass_w "${fl}water" "Declare=Iris__Light=1 $opts" | sed "s/^/$water /"
    fi
    if [ "$MODE" = fast ]; then rain_passes pass_grey "${fl}grey" "$opts"; else rain_passes pass_ "${fl}bands" "$opts"; fi | sed 's/^/- /'
    echo "- pass_scene.exr 0 $W $H $AA ${fl}scene Declare=Iris__Write_Info=1 $opts"
    # The compositor's base: the scene sampled as the rain passes are, and as they render
    # it (iris.inc's kind 3): the rain lit there casts no shadow (iris.inc's sunlight
    # through the rain), so the base's rain casts none either, and it dims by its physical
    # extinction in any working space; the scene pass keeps the rain's shadows.
    echo "- pass_base.exr 3 $ws $hs 0 ${fl}base $opts"
    # The light probe (iris.inc's kind 4), a quarter of the size, and its own base: how
    # much sunlight the rain in view gets against what it would get if nothing beyond its
    # box shadowed it.
    echo "- pass_light.exr 4 $(((W + 3) / 4)) $(((H + 3) / 4)) 0 ${fl}light $opts"
    echo "- pass_light_base.exr 3 $(((W + 3) / 4)) $(((H + 3) / 4)) 0 ${fl}light_base $opts"
}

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
# plan_frame DIR: which of frame DIR's passes need rendering (stale, with the reasons why),
# added to the plan ("pass DIR FLAG PASS" lines, then "frame DIR", its compositing); each
# stale pass gets its key file (pass_NAME.key.new). The frame's settings for its
# compositing (scripts/composite.sh) go to DIR/frame.conf.
plan=()
reasons=()
npasses=0 maybe=0 # passes, and water passes that render if the scene pass finds water
plan_frame() {
    local d=$1 dir=$work/$1 lines flag f kind pw ph paa label extra why p
    [ "$d" = . ] || { mkdir -p "$dir" && ln -sfn ../in "$dir/in"; } || die "cannot create the frame folder '$dir'"
    readarray -t lines < <(frame_passes "$d")
    for p in "${lines[@]}"; do
        read -r flag f kind pw ph paa label extra <<<"$p"
        if [ "$flag" = if-water ]; then maybe=$((maybe + 1)); else npasses=$((npasses + 1)); fi
        printf '%s\n' "$pov_id" "$iris_id" "scene $scene" "tables $TABLES" "size ${pw}x$ph" "antialiasing $paa" \
            "options Declare=Iris__Pass_Kind=$kind ${extra:-} $DECLARES" >"$dir/${f%.exr}.key.new"
        why=$("$root/scripts/passdeps.sh" why "$dir/${f%.exr}" "$(dirname -- "$scene")")
        if [ "$f" = pass_scene.exr ]; then
            if [ ! -f "$dir/iris_scene.txt" ]; then
                why=${why:-its record of the scene (iris_scene.txt) is missing}
            elif ! scene_info_ok "$dir"; then
                why=${why:-its record of the scene (iris_scene.txt) is damaged}
            fi
        fi
        if [ "$trace" = 0 ]; then why=${why:-its record cannot be kept}; fi
        if [ -n "$why" ]; then
            plan+=("pass $d $flag ${p#* }")
            [ "$flag" = if-water ] || reasons+=("pass $label: $why")
        else
            rm -f "$dir/${f%.exr}.key.new"
        fi
    done
    plan+=("frame $d")
    local out=$OUT/$NAME
    [ "$d" = . ] || out=$OUT/$NAME/$(printf '%s_%04d' "$NAME" $((10#${d#frame_})))
    {
        for v in BIN TABLES MODE PACK nbands SS RAIN_ONLY RAIN_OUT EV ILLUMINANT TONEMAP; do printf '%s=%q\n' "$v" "${!v}"; done
        printf 'FOOTPRINT=%q\nout=%q\nframe=%q\n' "${FOOTPRINT:-pixel}" "$out" "${d#.}"
    } >"$dir/frame.conf.tmp"
    mv "$dir/frame.conf.tmp" "$dir/frame.conf"
}
for d in "${frames[@]}"; do plan_frame "$d"; done
todo=${#reasons[@]} # every stale pass but those waiting for water has its reason
also=""
[ "$maybe" = 0 ] || also=" (and $maybe if the scene has water: its scene pass will say)"
printf '%s\n' "${plan[@]}" >"$work/plan.txt.tmp"
mv "$work/plan.txt.tmp" "$work/plan.txt"

export IRIS_ROOT="$root" IRIS_SCENE="$scene" IRIS_TOP="$work" IRIS_THREADS="$JOBS" IRIS_DECLARES="$DECLARES" \
    IRIS_TRACE="$trace" IRIS_PROGRESS="$work/progress" IRIS_FRAMES=$((anim ? nframes : 0))
if [ "$anim" = 1 ]; then
    echo "render: $name, frames $anim_from-$anim_to of $anim_first-$anim_last ($nframes) at ${W}x${H}, MODE=$MODE: $nbands bands, $npasses POV-Ray passes, $todo to render$also, $JOBS jobs${FARM:+, FARM=$FARM}"
else
    echo "render: $name at ${W}x${H}, MODE=$MODE: $nbands bands, $npasses POV-Ray passes, $todo to render$also, $JOBS jobs${FARM:+, FARM=$FARM}"
fi
# One line per stale pass; an animation's first render would list every pass of every frame.
if [ ${#reasons[@]} -gt 0 ] && { [ "$anim" = 0 ] || [ ${#reasons[@]} -le 12 ]; }; then
    printf '%s\n' "${reasons[@]}"
elif [ ${#reasons[@]} -gt 0 ]; then
    printf '%s\n' "${reasons[@]:0:6}" "... and $((${#reasons[@]} - 6)) more passes"
fi
rm -rf "$work/progress"
mkdir -p "$work/progress"
date +%s.%N >"$work/progress/start"
echo "$todo" >"$work/progress/todo"

# write_makefile: the plan as a make file, one target per stale pass and one per frame
# (its compositing, after its passes); a pass waiting for water waits for its scene pass.
# make -j would start every frame's passes before any frame's compositing: so the passes
# of frame i wait for frame i - window's compositing, window frames kept busy enough to
# fill JOBS (frames come out in order, as they are rendered).
write_makefile() {
    local mk="$work/passes.mk" p kind d flag rest ft t i=0 fts=() window
    window=$((2 + (JOBS * nframes + todo - 1) / (todo > 0 ? todo : 1)))
    {
        echo "# generated by scripts/render.sh from plan.txt — POV-Ray passes, then each frame's compositing"
        echo "all:"
        for p in "${plan[@]}"; do
            read -r kind d flag rest <<<"$p"
            if [ "$d" = . ]; then ft=frame; else ft=$d; fi
            if [ "$kind" = frame ]; then
                printf '.PHONY: %s\nall: %s\n%s:\n\t@"$$IRIS_ROOT/scripts/run_task.sh" frame %s\n' "$ft" "$ft" "$ft" "$d"
                fts+=("$ft")
                i=$((i + 1))
                continue
            fi
            t=${rest%% *}
            [ "$d" = . ] || t=$d/$t
            printf '.PHONY: %s\n%s: %s\n' "$t" "$ft" "$t"
            [ "$i" -lt "$window" ] || printf '%s: | %s\n' "$t" "${fts[i - window]}"
            # The frame's other passes wait for its scene pass when it may leave radiosity's
            # cache for them to load (render_pass.sh: unless its last run left an empty
            # one, no radiosity), and to learn whether the scene has water (if-water).
            if [ "${t##*/}" != pass_scene.exr ] && { [ "$flag" = if-water ] || [ ! -f "$work/$d/pass_scene.rca" ] || [ -s "$work/$d/pass_scene.rca" ]; }; then
                if [ "$d" = . ]; then printf '%s: pass_scene.exr\n' "$t"; else printf '%s: %s/pass_scene.exr\n' "$t" "$d"; fi
            fi
            printf '%s:\n\t@"$$IRIS_ROOT/scripts/run_task.sh" pass %s %s %s\n' "$t" "$d" "$flag" "$rest"
        done
    } >"$mk.tmp"
    mv "$mk.tmp" "$mk"
}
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
    find "$work" -maxdepth 2 \( -name '.pass_*' -o -name 'pass_*.tmp' \) -delete 2>/dev/null
    echo "render: interrupted; $(find "$work/progress" -name 'done_*' | wc -l) passes finished are kept, run again to resume" >&2
    exit 130
}
# pov_warnings: POV-Ray's warnings in the render's pass logs (a cached pass's too: its image
# is in the render), each once, after the passes that raised it; told apart by file, line
# and words, not numbers (an isosurface's max_gradient warning comes once for each copy).
pov_warnings() {
    local d lines p flag f label
    for d in "${frames[@]}"; do
        readarray -t lines < <(frame_passes "$d")
        for p in "${lines[@]}"; do
            read -r flag f _ _ _ _ label _ <<<"$p"
            [ ! -f "$work/$d/${f%.exr}.log" ] || printf '%s\t%s\n' "$label" "$work/$d/${f%.exr}.log"
        done
    done | while IFS=$'\t' read -r label log; do
        IRIS_SCENE=$scene awk -f "$root/scripts/pov_log.awk" "$log" | awk -F'\t' -v l="$label" '$1 == "warning" { print l "\t" $2 }'
    done | awk -F'\t' '
        { loc = ""; msg = $2
          if (match(msg, /^[^:]* line [0-9]+: /)) { loc = substr(msg, 1, RLENGTH); msg = substr(msg, RLENGTH + 1) }
          gsub(/[0-9]+(\.[0-9]+)?/, "#", msg)
          key = loc msg
          if (!(key in text)) { order[++n] = key; text[key] = $2 }
          p = $1; sub(/^f[0-9]+-/, "", p)
          if (!((key, p) in times)) passes[key] = passes[key] (passes[key] == "" ? "" : ", ") p
          if (++times[key, p] > most[key]) most[key] = times[key, p] }
        END { for (i = 1; i <= n; i++) { k = order[i]
            printf "render: POV-Ray warns (pass%s %s%s): %s\n", (index(passes[k], ",") ? "es" : ""), passes[k],
                (most[k] > 1 ? sprintf("; %d times in a pass, the first shown", most[k]) : ""), text[k] } }' >&2
}
failure() { # the first failed task's message, or where to look
    local why
    pov_warnings
    why=$(awk 'NR == 1 { print; exit }' "$work"/progress/failed_* 2>/dev/null || true)
    die "${why:-$1}"
}
if [ "$FARM" = slurm ]; then
    "$root/scripts/farm_slurm.sh" "$work/plan.txt" || case $? in 130) exit 130 ;; 2) exit 2 ;; *) failure "the farm's jobs failed (see $work/farm/logs)" ;; esac
else
    write_makefile
    trap interrupted INT TERM HUP
    # make's own messages go to make.err; the tasks' warnings to the user (fd 3)
    setsid make -s -C "$work" -f passes.mk -j "$JOBS" all 3>&2 2>"$work/make.err" &
    make_pid=$!
    if ! wait "$make_pid"; then
        make_pid=
        failure "a render failed (see $work/make.err)"
    fi
    make_pid=
    trap - INT TERM HUP
fi

pov_warnings
t0=$(cat "$work/progress/start")
secs=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
if [ "$anim" = 0 ]; then
    echo "render: wrote $OUT/$NAME.png and $OUT/$NAME.exr in $secs s"
    exit 0
fi
first=$(printf '%s_%04d' "$NAME" "$anim_from") last=$(printf '%04d' "$anim_to")
echo "render: wrote $nframes frames, $OUT/$NAME/$first..$last.png and .exr, in $secs s"
if [ "$MOVIE" = 1 ]; then
    "$root/scripts/movie.sh" "$OUT/$NAME" "$NAME" "$anim_from" "$anim_to" "$FPS" || exit 2
fi
