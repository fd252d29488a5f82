#!/bin/bash
# run.sh — runs every test program and script, counts their "ok"/"not ok" lines and ends
# with the one summary line CI reads: "N passed, N failed". A check this machine cannot
# run ("ok ... # SKIP reason") is neither: it is listed, with its reason, before that
# line; so is a check known to fail ("not ok ... # TODO why": its bound not yet met), listed
# with its reason. Each test ends with TAP's plan line "1..N" (lib.sh's tap_status, tap.h's
# tap_done): a test without it stopped before its end, and one whose N is not the number of
# checks it printed lost some; both count as failed. Exit status 1 on any failure.
# The tests are independent (each works in its own scratch folder), so TEST_JOBS of them
# (3) run at once, each one's output shown whole when it ends; those tests/manifest tags
# "alone" run by themselves after the rest: one that changes what others read
# (build/povhome: tests/render/faults.sh), and tests/render/radiosity.sh, which checks
# that two multi-threaded POV-Ray passes loading one radiosity cache agree exactly (under
# the load of other tests POV-Ray's threads once gathered a few samples of their own in
# another order: max 0.005 in one CI run).
# Usage: tests/run.sh SUITE     a suite of tests/manifest (test: make test's, check: make
#                               check's), longest first; its C tests from BIN (build/bin)
#        tests/run.sh TEST...   these (each an executable printing TAP-style lines)
jobs=${TEST_JOBS:-3}
here=$(cd "$(dirname "$0")" && pwd)
rel=${here#"$PWD"/} # tests/ as the caller names it (from the checkout: tests)
# The tests' table set unless the caller names one (the C tests read TABLES too).
export TABLES=${TABLES:-$(cd "$here/.." && pwd)/build/tables}
# manifest_tests TAG: the manifest's tests tagged TAG as paths to run
manifest_tests() {
    local list p
    list=$("$here/manifest.sh" "$1") || exit 2
    for p in $list; do
        case $p in
        unit/*) p=${p#unit/} && echo "${BIN:-$here/../build/bin}/${p%.c}" ;;
        *) echo "$rel/$p" ;;
        esac
    done
}
if [ $# -eq 1 ] && [[ $1 != */* ]] && [ ! -e "$1" ]; then
    suite=$1
    mapfile -t tests < <(manifest_tests "$suite")
    [ ${#tests[@]} -gt 0 ] || { echo "tests/run.sh: no test in tests/manifest is tagged '$suite' (test, check)" >&2; exit 2; }
    set -- "${tests[@]}"
fi
# run alone, after the rest (tests/manifest's "alone")
serial=" $(manifest_tests alone | tr '\n' ' ') "
logs=$(mktemp -d)
trap 'rm -rf "$logs"' EXIT
passed=0
failed=0
skipped=()
todo=()
n=0
run_one() { # INDEX TEST: its output and exit status in logs/INDEX.*
    local t0=$SECONDS
    "$2" >"$logs/$1.out" 2>&1
    echo $? >"$logs/$1.rc"
    echo $((SECONDS - t0)) >"$logs/$1.secs"
}
report() { # INDEX TEST
    local log=$logs/$1.out rc p s f
    rc=$(cat "$logs/$1.rc")
    echo "== $2"
    cat "$log"
    p=$(grep '^ok ' "$log" | grep -vc ' # SKIP')
    s=$(grep -c '^ok .* # SKIP' "$log")
    while IFS= read -r line; do skipped+=("$line"); done < <(grep '^ok .* # SKIP' "$log")
    f=$(grep '^not ok ' "$log" | grep -vc ' # TODO ')
    while IFS= read -r line; do todo+=("$2: $line"); done < <(grep '^not ok .* # TODO ' "$log")
    if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then
        echo "not ok - $2 exited $rc"
        f=1
    fi
    if [ $((p + f + s)) -eq 0 ]; then
        echo "not ok - $2 ran no test"
        f=1
    fi
    # TAP's plan, "1..N" after the checks: without it the test stopped before its end
    local plan lines
    plan=$(grep -E '^1\.\.[0-9]+$' "$log" | tail -1)
    lines=$(grep -cE '^(not )?ok ' "$log")
    if [ -z "$plan" ]; then
        echo "not ok - $2 stopped before its end (no plan line '1..N' after $lines checks)"
        f=$((f + 1))
    elif [ "${plan#1..}" -ne "$lines" ]; then
        echo "not ok - $2 planned ${plan#1..} checks but ran $lines"
        f=$((f + 1))
    fi
    passed=$((passed + p))
    failed=$((failed + f))
    echo "# $2: $(cat "$logs/$1.secs") s"
}
# The parallel ones: started in order, reported in order as they end.
declare -A running=()
names=()
reported=0
drain() { # reports, in order, every test that has ended; waits while LIMIT or more run
    local limit=$1
    while :; do
        while [ "$reported" -lt ${#names[@]} ] && [ -f "$logs/$reported.rc" ]; do
            report "$reported" "${names[$reported]}"
            unset "running[$reported]"
            reported=$((reported + 1))
        done
        local live=0 i
        for i in "${!running[@]}"; do [ -f "$logs/$i.rc" ] || live=$((live + 1)); done
        [ "$live" -ge "$limit" ] || break
        sleep 0.2
    done
}
for t in "$@"; do
    [[ $serial == *" $t "* ]] && continue
    names[n]=$t
    run_one "$n" "$t" &
    running[$n]=1
    n=$((n + 1))
    drain "$jobs"
done
while [ "$reported" -lt ${#names[@]} ]; do drain 1; sleep 0.2; done
wait
for t in "$@"; do
    [[ $serial == *" $t "* ]] || continue
    names[n]=$t
    run_one "$n" "$t"
    report "$n" "$t"
    reported=$((reported + 1))
    n=$((n + 1))
done
if [ ${#skipped[@]} -gt 0 ]; then
    echo "${#skipped[@]} skipped, each with the reason this machine cannot run it:"
    printf '  %s\n' "${skipped[@]}"
fi
if [ ${#todo[@]} -gt 0 ]; then
    echo "${#todo[@]} known to fail (TAP's TODO: a bound not yet met, each with why):"
    printf '  %s\n' "${todo[@]}"
fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
