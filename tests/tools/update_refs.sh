#!/bin/bash
# update_refs.sh — regenerates the reference images in tests/ref on purpose, after a change
# that is meant to change the pictures. Review the new images before committing them.
# usage: tests/tools/update_refs.sh   (after make)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$root/tests/ref"
for spec in rainbow_96x72 meadow_96x72 fogbow_96x72 supernumerary_96x72; do
    scene=${spec%_*} size=${spec##*_}
    # scenes with a sidecar SCENE.tables render with their own table set
    own=$("$root/build/bin/iris" --make-tables "$(if [ -f "$root/tests/scenes/$scene.pov" ]; then echo "$root/tests/scenes/$scene.pov"; else echo "$root/scenes/$scene.pov"; fi)" 15 "$root/build")
    TABLES=${own:-$root/build/tables} AA=0 BANDS="$tmp/bands" OUT="$tmp" "$root/tests/lib/render.sh" "$(if [ -f "$root/tests/scenes/$scene.pov" ]; then echo "$root/tests/scenes/$scene.pov"; else echo "$root/scenes/$scene.pov"; fi)" "${size%x*}" "${size#*x}"
    cp "$tmp/$scene.exr" "$root/tests/ref/$spec.exr"
    cp "$tmp/$scene.png" "$root/tests/ref/$spec.png"
    echo "updated tests/ref/$spec.exr"
done
