#!/bin/bash
# render_plain.sh — the tests' plain RGB render (iris --plain: the scene alone in R, G and
# B, with the command line the passes get), with make's variables from the environment as
# tests/lib/render.sh takes them.
# usage: tests/lib/render_plain.sh SCENE.pov W H OUT.exr
[ $# -eq 4 ] || { echo "usage: tests/lib/render_plain.sh SCENE.pov W H OUT.exr" >&2; exit 2; }
exec "$(dirname "$0")/render.sh" --plain="$4" "$1" "$2" "$3"
