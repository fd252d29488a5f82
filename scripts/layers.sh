#!/bin/sh
# layers.sh — the layers point one way: common/ includes only common/; each program's folder
# (tablegen/, compositor/, driver/, figures/) includes its own headers and common/'s, never
# another program's folder nor tests/. Prints each include that crosses, and exits 1 if any
# does. Only the test and fuzz harnesses (tests/, fuzz/) include the programs' headers.
# usage: scripts/layers.sh [ROOT]        (make check runs it through tests/cli/layers.sh)
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
for dir in common tablegen compositor driver figures; do
    for f in "$root/$dir"/*.c "$root/$dir"/*.h "$root/$dir"/*.cpp; do
        [ -f "$f" ] || continue
        # #include "../X/..." (and "X/..." written from the root) naming another folder
        grep -n '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' "$f" | while IFS= read -r line; do
            inc=$(printf '%s\n' "$line" | sed 's/^[0-9]*:[^"]*"\([^"]*\)".*/\1/')
            case "$inc" in
            ../common/*) [ "$dir" = common ] && echo "${f#$root/}:${line%%:*}: includes \"$inc\" (common/ includes its own headers by name)" ;;
            ../*) echo "${f#$root/}:${line%%:*}: includes \"$inc\": $dir/ may include only its own headers and ../common/" ;;
            */*) echo "${f#$root/}:${line%%:*}: includes \"$inc\": $dir/ may include only its own headers and ../common/" ;;
            esac
        done
    done
done | { out=$(cat); [ -z "$out" ] || { printf '%s\n' "$out"; exit 1; }; }
