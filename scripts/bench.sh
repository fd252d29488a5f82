#!/bin/bash
# bench.sh — prints Iris' speed figures (make bench). Figures, not pass/fail: targets are
# stated beside them for the reader.
#   tablegen paths/s/core  single-threaded trace of the default band set (target >= 5e7)
#   default set wall time  whole tablegen run, all cores, files written (target < 1 s)
set -e
BIN=${BIN:-build/bin}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

line=$("$BIN/tablegen" --threads 1 --out "$tmp/one")
paths=$(echo "$line" | sed -n 's/.*rays, \([0-9]*\) paths in \([0-9.]*\) s.*/\1/p')
secs=$(echo "$line" | sed -n 's/.*paths in \([0-9.]*\) s.*/\1/p')
awk -v p="$paths" -v s="$secs" 'BEGIN { printf "tablegen: %.3g ray paths/s/core (%d paths in %.3f s on 1 thread; target >= 5e7)\n", p / s, p, s }'

best=
for k in 1 2 3; do
    t0=$(date +%s.%N)
    "$BIN/tablegen" --quiet --out "$tmp/all"
    t1=$(date +%s.%N)
    t=$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')
    best=$(awk -v a="$best" -v b="$t" 'BEGIN { print (a == "" || b < a) ? b : a }')
done
awk -v t="$best" -v n="$(nproc)" 'BEGIN { printf "tablegen: default 21-band set in %.3f s wall, %d cores, best of 3 (target < 1 s)\n", t, n }'
"$BIN/tablegen" --noise 16 | sed 's/^/tablegen: /'

# make render at 640x480: all passes from scratch, against one plain RGB POV-Ray render of
# the same scene (same media, one pass), and the compositor's share.
root=$(cd "$(dirname "$0")/.." && pwd)
scene=${SCENE:-$root/scenes/rainbow.pov}
t0=$(date +%s.%N)
BANDS="$tmp/bands" OUT="$tmp/out" "$root/scripts/render.sh" "$scene" 640 480 >"$tmp/render.log"
t1=$(date +%s.%N)
"$root/scripts/render_plain.sh" "$scene" 640 480 "$tmp/plain.exr"
t2=$(date +%s.%N)
work=$(ls -d "$tmp"/bands/*/640x480-*)
mapfile -t inputs <"$work/bands.txt"
nb=${#inputs[@]}
t3=$(date +%s.%N)
"$BIN/compositor" --quiet --bands "$root/build/tables/bands.csv" --png "$tmp/c.png" --exr "$tmp/c.exr" "${inputs[@]}"
t4=$(date +%s.%N)
awk -v r="$(awk -v a="$t0" -v b="$t1" 'BEGIN{print b-a}')" -v p="$(awk -v a="$t1" -v b="$t2" 'BEGIN{print b-a}')" \
    -v c="$(awk -v a="$t3" -v b="$t4" 'BEGIN{print b-a}')" -v n="$nb" 'BEGIN {
    printf "render: 640x480 spectral render (%d bands, 3 per pass) %.2f s wall\n", n, r
    printf "render: one plain RGB POV-Ray render of the same scene %.2f s; ratio %.2f (target <= 7.5)\n", p, r / p
    printf "render: compositor %.3f s = %.2f %% of the spectral render (target < 1 %%)\n", c, 100 * c / r }'
