#!/bin/bash
# run.sh — runs every test program and script, counts their "ok"/"not ok" lines and ends
# with the one summary line CI reads: "N passed, N failed". A check this machine cannot
# run ("ok ... # SKIP reason") is neither: it is listed, with its reason, before that
# line. Exit status 1 on any failure.
# Usage: tests/run.sh TEST...   (each an executable printing TAP-style lines)
passed=0
failed=0
skipped=()
for t in "$@"; do
    echo "== $t"
    t0=$SECONDS
    log=$(mktemp)
    "$t" 2>&1 | tee "$log"
    rc=${PIPESTATUS[0]}
    p=$(grep '^ok ' "$log" | grep -vc ' # SKIP')
    s=$(grep -c '^ok .* # SKIP' "$log")
    while IFS= read -r line; do skipped+=("$line"); done < <(grep '^ok .* # SKIP' "$log")
    f=$(grep -c '^not ok ' "$log")
    if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then
        echo "not ok - $t exited $rc"
        f=1
    fi
    if [ $((p + f + s)) -eq 0 ]; then
        echo "not ok - $t ran no test"
        f=1
    fi
    passed=$((passed + p))
    failed=$((failed + f))
    rm -f "$log"
    echo "# $t: $((SECONDS - t0)) s"
done
if [ ${#skipped[@]} -gt 0 ]; then
    echo "${#skipped[@]} skipped, each with the reason this machine cannot run it:"
    printf '  %s\n' "${skipped[@]}"
fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
