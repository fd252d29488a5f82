#!/bin/bash
# tables.sh — the table set a scene renders with, made when missing or out of date; prints
# its folder. The one place that decides whether tables are stale (make tables and
# render.sh both ask it), by content, as render.sh decides for passes: a set is made again
# when tablegen's or raingen's binary, the data they read (data/) or the options differ
# from the key it was made with (.tables-key in its folder), never because of a time stamp.
#
# A scene that needs other tables than the default (a wave-optics model, a drop size)
# says so in a sidecar file beside it: SCENE.tables holds tablegen options (lines
# starting with # are comments), e.g. scenes/fogbow.tables; its set is
# BUILD/tables-NAME-HASH-stepSTEP (HASH of the scene's full path, scene_key.sh). Any other
# scene (or SCENE "-") gets the default set: BUILD/tables, or BUILD/tables-stepSTEP for
# another band spacing. Every set includes the rain curtain (raingen).
# usage: scripts/tables.sh SCENE.pov|- STEP BUILD_DIR     environment: BIN (build/bin)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
die() { echo "render: $*" >&2; exit 2; }
[ $# -eq 3 ] || die "usage: scripts/tables.sh SCENE.pov|- STEP BUILD_DIR"
scene=$1 step=$2 build=$3
BIN=${BIN:-$root/build/bin}
args=()
sidecar=
[ "$scene" = - ] || sidecar="${scene%.pov}.tables"
if [ -n "$sidecar" ] && [ -f "$sidecar" ]; then
    . "$root/scripts/scene_key.sh"
    dir="$build/tables-$(scene_key "$scene")-step$step"
    # Options are whitespace-separated words; no glob expansion of them.
    set -f
    # shellcheck disable=SC2207
    args=($(grep -v '^[[:space:]]*#' "$sidecar"))
    set +f
    what="tables for $(basename -- "$scene" .pov)"
elif [ "$step" = 15 ]; then
    dir="$build/tables" what="default tables"
else
    dir="$build/tables-step$step" what="default tables at $step nm"
fi
[ -x "$BIN/tablegen" ] && [ -x "$BIN/raingen" ] || die "no tablegen or raingen in '$BIN': run make"
key=$(printf 'tablegen %s\nraingen %s\ndata %s\noptions %s --step %s\n' \
    "$(sha256sum <"$BIN/tablegen" | cut -c1-16)" "$(sha256sum <"$BIN/raingen" | cut -c1-16)" \
    "$(cat "$root"/data/*.csv | sha256sum | cut -c1-16)" "${args[*]}" "$step")
if [ -f "$dir/iris_bands.inc" ] && [ -f "$dir/rain_curtain.df3" ] && [ "$(cat "$dir/.tables-key" 2>/dev/null)" = "$key" ]; then
    echo "$dir"
    exit 0
fi
echo "render: $what: tablegen ${args[*]} --step $step" >&2
if ! "$BIN/tablegen" "${args[@]}" --step "$step" --quiet --out "$dir" >&2; then
    die "tablegen failed on the options${sidecar:+ in $sidecar}"
fi
# tablegen replaces the set whole or not at all; once it has, the old key goes: a rebuild
# stopped here (raingen failing, an interrupt) leaves a set with no key, made again next
# time, never new tables under the old key.
rm -f "$dir/.tables-key" || die "cannot renew the tables in '$dir'"
"$BIN/raingen" --out "$dir" >/dev/null || die "raingen failed for $dir"
printf '%s\n' "$key" >"$dir/.tables-key.tmp" && mv "$dir/.tables-key.tmp" "$dir/.tables-key"
echo "$dir"
