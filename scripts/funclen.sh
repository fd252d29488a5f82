#!/bin/sh
# funclen.sh — the C functions of Iris's programs by length (signature to closing brace).
# usage: scripts/funclen.sh [ROOT]            every function, longest first: LINES FILE:LINE NAME
#        scripts/funclen.sh --check [ROOT]    exit 1, naming each, when a function is over
#                                             FUNCLEN_MAX lines (60) with no "Kept long:" and
#                                             its reason in the comment right above it
# A function is what C's style here writes: its signature from column 0, its body's braces
# at column 0 (one-line helpers are never long).
check=0
[ "${1:-}" = --check ] && { check=1; shift; }
root=${1:-$(dirname "$0")/..}
max=${FUNCLEN_MAX:-60}
cd "$root" || exit 2
prog='
FNR == 1 { infn = 0; sig = ""; cblock = "" }
/^[ \t]*(\/\*|\*|\/\/)/ || /\*\/[ \t]*$/ { if (!infn) cblock = cblock $0 "\n"; next }
/^[A-Za-z_].*\(/ && !/;[ \t]*$/ && !/^(typedef|struct|enum|union|#)/ && !infn {
    sig = $0; sigline = FNR; sigblock = cblock; cblock = ""; next }
/^\{/ && sig != "" && !infn { infn = 1; name = sig; sub(/\(.*/, "", name); n = split(name, a, /[ *]+/); name = a[n]; next }
/^\}/ && infn {
    len = FNR - sigline + 1
    if (!check) printf "%d %s:%d %s\n", len, FILENAME, sigline, name
    else if (len > max && sigblock !~ /Kept long:/) { printf "%s:%d: %s is %d lines (over %d) with no \"Kept long:\" reason above it\n", FILENAME, sigline, name, len, max; bad = 1 }
    infn = 0; sig = ""; next }
!infn && !/^[ \t]/ && !/^$/ { cblock = "" }
END { exit bad }
'
files=""
for f in common/*.c tablegen/*.c compositor/*.c driver/*.c figures/*.c; do [ -f "$f" ] && files="$files $f"; done
# shellcheck disable=SC2086 # the file names are the tree's own, without spaces
if [ "$check" = 1 ]; then awk -v max="$max" -v check=1 "$prog" $files
else awk -v max="$max" -v check=0 "$prog" $files | sort -rn; fi
