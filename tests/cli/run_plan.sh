#!/bin/bash
# run_plan.sh — tests/run.sh counts a test that stops before its plan line as failed, and one
# whose plan is not its number of checks; a whole test with its plan passes.
. "$(dirname "$0")/../lib/lib.sh"
scratch
mk() { printf '#!/bin/bash\n%s\n' "$2" >"$TMP/$1" && chmod +x "$TMP/$1"; }
mk whole.sh 'echo "ok 1 - a"; echo "ok 2 - b"; echo "1..2"'
mk halfway.sh 'echo "ok 1 - a"; exit 0'
mk lost.sh 'echo "ok 1 - a"; echo "1..3"'
TEST_JOBS=1 "$ROOT/tests/run.sh" "$TMP/whole.sh" >"$TMP/whole.log" 2>&1
check_log "$TMP/whole.log" "a whole test with its plan: 2 passed, 0 failed" grep -qx '2 passed, 0 failed' "$TMP/whole.log"
TEST_JOBS=1 "$ROOT/tests/run.sh" "$TMP/halfway.sh" >"$TMP/halfway.log" 2>&1
rc=$?
check_log "$TMP/halfway.log" "a test that exits 0 before its plan line: failed (exit $rc), saying it stopped" \
    bash -c "[ $rc -ne 0 ] && grep -q 'halfway.sh stopped before its end' '$TMP/halfway.log' && grep -qx '1 passed, 1 failed' '$TMP/halfway.log'"
TEST_JOBS=1 "$ROOT/tests/run.sh" "$TMP/lost.sh" >"$TMP/lost.log" 2>&1
rc=$?
check_log "$TMP/lost.log" "a test whose plan is not its number of checks: failed (exit $rc)" \
    bash -c "[ $rc -ne 0 ] && grep -q 'lost.sh planned 3 checks but ran 1' '$TMP/lost.log'"
tap_status
