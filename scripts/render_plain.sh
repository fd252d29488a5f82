#!/bin/bash
# render_plain.sh — one ordinary RGB POV-Ray render of an Iris scene (no bands): the
# reference for the colour round trip and the benchmark's baseline. iris.inc then uses,
# for R, G and B, the three bands weighing most in sRGB.
# usage: scripts/render_plain.sh SCENE.pov W H OUT.exr   (env: TABLES, AA, JOBS, DECLARES)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
[ $# -eq 4 ] || { echo "usage: scripts/render_plain.sh SCENE.pov W H OUT.exr" >&2; exit 2; }
. "$root/scripts/scene_key.sh"
scene=$(full_path "$1")
out_dir=$(cd "$(dirname -- "$4")" && pwd)
out=$(basename -- "$4")
TABLES=${TABLES:-$root/build/tables}
AA=${AA:-0.3}
cd "$out_dir"
tmp=".plain.tmp$$.exr" in=".plain.in$$"
trap 'rm -rf "$tmp" "$in"' EXIT
"$root/scripts/pov_scene.sh" --links "$in" "$scene" "$TABLES" || exit 1
# shellcheck disable=SC2086
"$root/scripts/pov_scene.sh" "$in" "$tmp" "$2" "$3" "$AA" "${JOBS:-$(nproc)}" ${DECLARES:-} \
    >"$out.log" 2>&1 ||
    { echo "render_plain: POV-Ray failed on $1 (log: $out_dir/$out.log)" >&2; exit 1; }
mv "$tmp" "$out"
