#!/bin/bash
# pov_scene.sh — the one POV-Ray command line for an Iris scene, shared by the band passes
# (render_pass.sh) and the plain RGB reference (render_plain.sh), so the benchmark's
# baseline and the colour round trip render with exactly the settings the bands use.
# usage: pov_scene.sh SCENE OUT.exr W H TABLES AA THREADS [POV-Ray options...]
#   AA: POV-Ray's +A threshold, 0 = off. Writes OUT.exr (linear EXR) in the current folder.
root=$(cd "$(dirname "$0")/.." && pwd)
scene=$1 out=$2 w=$3 h=$4 tables=$5 aa=$6 threads=$7
shift 7
if [ "$aa" = 0 ]; then aa_opts=(-A); else aa_opts=(+A"$aa" +AM2 +R2); fi
exec "$root/scripts/povray.sh" +I"$scene" +O"$out" +FE +W"$w" +H"$h" \
    +L"$(dirname "$scene")" +L"$root/povinc" +L"$tables" "${aa_opts[@]}" +WT"$threads" -D -V -GS -GR "$@"
