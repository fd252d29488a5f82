#!/bin/bash
# pov_scene.sh — the one POV-Ray command line for an Iris scene, shared by the passes
# (render_pass.sh) and the plain RGB reference (render_plain.sh), so the benchmark's
# baseline and the colour round trip render with exactly the settings the passes use.
#
# POV-Ray 3.7 takes no path with a double quote or a non-ASCII letter on its command line
# (and one with a space only quoted), while a scene may live anywhere. So POV-Ray gets
# no user path at all: a link folder IN holds scene.pov (the scene), dir (its folder, the
# first +L folder, where its own includes and image maps are found), povinc and tables,
# and POV-Ray reads them by these relative names from the folder it runs in.
# usage: pov_scene.sh --links IN SCENE TABLES      makes (or renews) the link folder IN
#        pov_scene.sh IN OUT.exr W H AA THREADS [POV-Ray options...]
#   IN relative to the current folder, which gets OUT.exr (linear EXR); AA: POV-Ray's +A
#   threshold, 0 = off.
root=$(cd "$(dirname "$0")/.." && pwd)
if [ "$1" = --links ]; then
    in=$2 scene=$3 tables=$4
    mkdir -p "$in" || exit 1
    # Each link is made aside and renamed into place: a pass of another render of the
    # same scene may be reading through it.
    link() { ln -sfn -- "$1" "$in/.$2.$$" && mv -Tf -- "$in/.$2.$$" "$in/$2"; }
    link "$scene" scene.pov && link "$(dirname -- "$scene")" dir && link "$root/povinc" povinc && link "$tables" tables
    exit
fi
in=$1 out=$2 w=$3 h=$4 aa=$5 threads=$6
shift 6
if [ "$aa" = 0 ]; then aa_opts=(-A); else aa_opts=(+A"$aa" +AM2 +R2); fi
exec "$root/scripts/povray.sh" +I"$in/scene.pov" +O"$out" +FE +W"$w" +H"$h" \
    +L"$in/dir" +L"$in/povinc" +L"$in/tables" "${aa_opts[@]}" +WT"$threads" -D -V -GS -GR "$@"
