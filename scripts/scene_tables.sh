#!/bin/bash
# scene_tables.sh — the table set a scene renders with, made if missing or stale.
#
# A scene that needs other tables than the default (a wave-optics model, a drop size)
# says so in a sidecar file beside it: SCENE.tables holds tablegen options (lines
# starting with # are comments), e.g. scenes/fogbow.tables. Its tables are made in
# BUILD/tables-NAME-HASH-stepSTEP (HASH of the scene's full path, scene_key.sh), with the
# rain curtain, and made again whenever the options, the step or tablegen change. Prints
# the folder. A scene without a sidecar uses the default tables, and this prints nothing.
# usage: scripts/scene_tables.sh SCENE.pov STEP BUILD_DIR
# environment: BIN (build/bin)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
die() { echo "render: $*" >&2; exit 2; }
[ $# -eq 3 ] || die "usage: scripts/scene_tables.sh SCENE.pov STEP BUILD_DIR"
scene=$1 step=$2 build=$3
BIN=${BIN:-$root/build/bin}
sidecar="${scene%.pov}.tables"
[ -f "$sidecar" ] || exit 0
. "$root/scripts/scene_key.sh"
dir="$build/tables-$(scene_key "$(cd -P -- "$(dirname -- "$scene")" && pwd)/$(basename -- "$scene")")-step$step"
name=$(basename -- "$scene" .pov)
# Options are whitespace-separated words; no glob expansion of them.
set -f
# shellcheck disable=SC2207
args=($(grep -v '^[[:space:]]*#' "$sidecar"))
set +f
want="${args[*]} --step $step"
if [ -f "$dir/iris_bands.inc" ] && [ -f "$dir/rain_curtain.df3" ] && [ "$(cat "$dir/.tablegen-args" 2>/dev/null)" = "$want" ] &&
    [ ! "$BIN/tablegen" -nt "$dir/iris_bands.inc" ]; then
    echo "$dir"
    exit 0
fi
echo "render: tables for $name: tablegen ${want}" >&2
if ! "$BIN/tablegen" "${args[@]}" --step "$step" --out "$dir" >&2; then
    die "tablegen failed on the options in $sidecar"
fi
"$BIN/raingen" --out "$dir" >&2 || die "raingen failed for $dir"
printf '%s\n' "$want" >"$dir/.tablegen-args.tmp" && mv "$dir/.tablegen-args.tmp" "$dir/.tablegen-args"
echo "$dir"
