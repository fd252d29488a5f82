#!/bin/bash
# run.sh — runs every test program and script, counts their "ok"/"not ok" lines and ends
# with the one summary line CI reads: "N passed, N failed". Exit status 1 on any failure.
# Usage: tests/run.sh TEST...   (each an executable printing TAP-style lines)
passed=0
failed=0
for t in "$@"; do
    echo "== $t"
    log=$(mktemp)
    "$t" 2>&1 | tee "$log"
    rc=${PIPESTATUS[0]}
    p=$(grep -c '^ok ' "$log")
    f=$(grep -c '^not ok ' "$log")
    if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then
        echo "not ok - $t exited $rc"
        f=1
    fi
    if [ $((p + f)) -eq 0 ]; then
        echo "not ok - $t ran no test"
        f=1
    fi
    passed=$((passed + p))
    failed=$((failed + f))
    rm -f "$log"
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
