#!/bin/bash
# fuzz.sh — bounded libFuzzer runs over Iris' parsers, from the committed seed corpus in
# fuzz/corpus/<target>/ (new inputs go to build/fuzz/corpus-<target>, never into git).
# usage: FUZZ=build/fuzz FUZZ_SECONDS=60 scripts/fuzz.sh TARGET...
# Prints one line per target: executions reached and whether anything was found.
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
FUZZ=${FUZZ:-$root/build/fuzz}
secs=${FUZZ_SECONDS:-60}
status=0
for t in "$@"; do
    work="$FUZZ/corpus-$t"
    mkdir -p "$work" "$FUZZ/crashes-$t"
    "$FUZZ/fuzz_$t" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 \
        -artifact_prefix="$FUZZ/crashes-$t/" "$work" "$root/fuzz/corpus/$t" >"$FUZZ/$t.log" 2>&1
    rc=$?
    runs=$(sed -n 's/^Done \([0-9]*\) runs.*/\1/p' "$FUZZ/$t.log" | tail -1)
    if [ $rc -eq 0 ] && [ -n "$runs" ]; then
        echo "fuzz $t: ${runs} executions in ${secs} s, nothing found"
    else
        echo "fuzz $t: FAILED (exit $rc) — see $FUZZ/$t.log and $FUZZ/crashes-$t/"
        grep -m3 -E 'ERROR|SUMMARY|runtime error' "$FUZZ/$t.log"
        status=1
    fi
done
exit $status
