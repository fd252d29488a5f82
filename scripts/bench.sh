#!/bin/bash
# bench.sh — prints Iris' speed figures (make bench). Figures, not pass/fail: targets are
# stated beside them for the reader.
#   tablegen paths/s/core  single-threaded trace of the default band set (target >= 5e7)
#   default set wall time  whole tablegen run, all cores, files written (target < 1 s)
#   wave-optics tables     time per band at the default angular sampling (0.02 deg across
#                          115-165 deg): Mie for single radii on one core (target < 1 s per
#                          band at 0.5 mm), and distributions on all cores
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

# Wave optics: the trace time tablegen reports (tables computed, before writing).
wave() { # LABEL THREADS OPTIONS...
    label=$1 th=$2
    shift 2
    "$BIN/tablegen" --threads "$th" "$@" --out "$tmp/wave" | awk -v l="$label" -v th="$th" '
        { match($0, /: [0-9]+ bands in [0-9.]+ s/); split(substr($0, RSTART + 2, RLENGTH - 2), a, " ")
          n = a[1]; s = a[4]; per = s / n
          if (th == 1) printf "tablegen: %-34s %.3f s per band on one core (%d bands in %.2f s)\n", l, per, n, s
          else printf "tablegen: %-34s %.3f s per band wall on %d threads, %.3f s per band per core (%d bands in %.2f s)\n", l, per, th, per * th, n, s }'
}
wave "Mie r = 10 um" 1 --model mie --radius 10
wave "Mie r = 0.1 mm" 1 --model mie --radius 100
wave "Mie r = 0.5 mm (target < 1 s)" 1 --model mie --radius 500
wave "Airy r = 0.5 mm" 1 --model airy --radius 500
wave "Mie fog, gamma 20 um, v 0.02" "$(nproc)" --model mie --sizes gamma --radius 20 --width 0.02
wave "Mie Marshall-Palmer 5 mm/h" "$(nproc)" --model mie --sizes marshall-palmer --rain-rate 5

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
