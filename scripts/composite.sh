#!/bin/bash
# composite.sh — one frame's compositing: the POV-Ray passes in a frame folder through the
# compositor into the frame's PNG (sRGB) and EXR (linear), with the settings render.sh
# wrote to FRAME_DIR/frame.conf. Run as the last task of each frame, by render.sh's make
# file or as a Slurm task. The rain's light per band goes to FRAME_DIR/rain.exr, listed per
# band in bands.txt, with RAIN_OUT=1.
# An animation's frame is composited again only when something it is made from changed:
# composite.stamp holds the compositor's command line and the size and time of every
# file it read and wrote (the passes are renamed into place whole, so a new pass is a new
# time).
# usage: composite.sh FRAME_DIR     environment: IRIS_PROGRESS, IRIS_FRAMES (frames in all)
# Exit status: 0 done, 1 the compositor failed (its message in IRIS_PROGRESS/failed_*).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
. "$root/scripts/scene_info.sh"
. "$root/scripts/progress.sh"
dir=$1
. "$dir/frame.conf"
progress=${IRIS_PROGRESS:-$dir/progress}
label=${frame:-still}
band_images() { # IMAGE_PREFIX: the compositor's band arguments, in band order
    for ((k = 0; k < nbands; k++)); do printf '%s/%s%03d.exr:%d\n' "$dir" "$1" $((k / PACK)) $((k % PACK)); done
}
scene_info_ok "$dir" || {
    echo "$dir/iris_scene.txt is damaged (not as iris.inc writes it): render again to renew it" >"$progress/failed_composite_$label"
    exit 1
}
rain_args=()
water=0
if has_water "$dir"; then water=1; fi
if [ "$MODE" = fast ]; then
    rain_args=(--grey "$dir/pass_grey.exr" --droplet "$TABLES/droplet.csv" --footprint "$FOOTPRINT")
    # the sun's height above the water: its incidence sets the water's reflectance
    [ $water = 0 ] || rain_args+=(--grey-water "$dir/pass_grey_water.exr" --water-cos "$(sun_height "$dir")")
else
    readarray -t rain_args < <(band_images pass_)
    [ $water = 0 ] || readarray -t -O ${#rain_args[@]} rain_args < <(band_images pass_w)
fi
[ "$RAIN_ONLY" = 0 ] || rain_args+=(--rain-only)
# The scene's working space (assumed_gamma) and how the rain passes were encoded in it.
rain_args+=(--gamma "$(scene_gamma "$dir")" --light-probe "$dir/pass_light.exr" --light-base "$dir/pass_light_base.exr")
# Where the bows fall (the fast path's grey pass gives the angles): bows.txt, for scripts.
[ "$MODE" != fast ] || rain_args+=(--bows "$dir/bows.txt")
enc=$(scene_encoding "$dir")
[ -z "$enc" ] || rain_args+=(--pass-encoding "$enc")
rain_out=()
outputs=("$out.png" "$out.exr")
if [ "$RAIN_OUT" = 1 ]; then
    rain_out=(--rain-out "$dir/rain.exr")
    outputs+=("$dir/rain.exr" "$dir/bands.txt")
else
    rm -f "$dir/rain.exr" "$dir/bands.txt"
fi
cmd=("$BIN/compositor" --quiet --bands "$TABLES/bands.csv" --compose "$TABLES/compose.csv" --sun "$(sun_colour "$dir")"
    --illuminant "$ILLUMINANT" --exposure "$EV" --tonemap "$TONEMAP" --scene "$dir/pass_scene.exr" --base "$dir/pass_base.exr"
    --supersample "$SS" --png "$out.png" --exr "$out.exr" "${rain_out[@]}" "${rain_args[@]}")

# stamp: what this frame's outputs are made from, and the outputs themselves
stamp() {
    printf '%s\n' "${cmd[@]}"
    stat -c '%n %s %y' -- "$BIN/compositor" "$TABLES"/*.csv "$dir"/pass_*.exr "$dir/iris_scene.txt" "${outputs[@]}" 2>&1
}
report() { # a finished frame, for the progress of an animation
    touch "$progress/frame_${label#frame_}"
    [ -n "$frame" ] || return 0
    progress_count "$progress"
    echo "frame ${frame#frame_} $1 ($done_frames of ${IRIS_FRAMES:-?} frames done)"
}
if [ -n "$frame" ] && [ -f "$dir/composite.stamp" ] && stamp | cmp -s - "$dir/composite.stamp"; then
    report "is up to date: $out.png"
    exit 0
fi
rm -f "$dir/composite.stamp"
mkdir -p "$(dirname -- "$out")" 2>/dev/null || {
    echo "cannot create the output folder '$(dirname -- "$out")'" >"$progress/failed_composite_$label"
    exit 1
}
# The compositor's warnings reach the user: render.sh's make hands its stderr on as fd 3.
warn() { if { true >&3; } 2>/dev/null; then cat "$dir/composite.err" >&3; else cat "$dir/composite.err" >&2; fi; }
if ! "${cmd[@]}" 2>"$dir/composite.err"; then
    { head -1 "$dir/composite.err"; echo "the compositor failed on $label"; } | awk 'NF { print; exit }' >"$progress/failed_composite_$label"
    warn
    exit 1
fi
warn
# bands.txt: each band's rain light, "image:channel" in band order — what the figures and
# tests read back.
if [ "$RAIN_OUT" = 1 ]; then
    for ((k = 0; k < nbands; k++)); do printf '%s/rain.exr:%d\n' "$dir" $k; done >"$dir/bands.txt.tmp"
    mv "$dir/bands.txt.tmp" "$dir/bands.txt"
fi
if [ -n "$frame" ]; then
    stamp >"$dir/composite.stamp.tmp"
    mv "$dir/composite.stamp.tmp" "$dir/composite.stamp"
fi
report "wrote $out.png and .exr"
