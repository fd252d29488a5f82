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
