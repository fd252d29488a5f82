#!/bin/bash
# fuzz_plant.sh — the fuzz targets find a planted defect: iris_scene.txt's parser
# (driver/sceneinfo.c) with one bound loosened (a line's fields stored one past the array's
# end), built as make fuzz builds fuzz_sceneinfo, run from the committed seed corpus: the
# fuzzer stops with AddressSanitizer's report within the time make fuzz gives a target, and
# the input it found runs clean through the parser as it is (make fuzz's own fuzz_sceneinfo).
. "$(dirname "$0")/../lib/lib.sh"
scratch
CC="clang -std=c11 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined"
mkdir -p "$TMP/driver" "$TMP/fuzz" "$TMP/work"
cp "$ROOT/driver/sceneinfo.c" "$ROOT/driver/sceneinfo.h" "$TMP/driver/"
cp "$ROOT/fuzz/fuzz_sceneinfo.c" "$ROOT"/fuzz/*.h "$TMP/fuzz/"
sed -i 's/        if (n++ < MAX_FIELDS)/        if (n++ <= MAX_FIELDS)/' "$TMP/driver/sceneinfo.c"
check "the defect is planted (split's bound: <= MAX_FIELDS)" grep -q 'if (n++ <= MAX_FIELDS)' "$TMP/driver/sceneinfo.c"
$CC -o "$TMP/planted" "$TMP/fuzz/fuzz_sceneinfo.c" "$TMP/driver/sceneinfo.c" -lm >"$TMP/cc.log" 2>&1
check_log "$TMP/cc.log" "the planted parser builds as fuzz_sceneinfo" test -x "$TMP/planted"
secs=60
"$TMP/planted" -max_total_time=$secs -timeout=10 -artifact_prefix="$TMP/work/" "$TMP/work" \
    "$ROOT/fuzz/corpus/sceneinfo" >"$TMP/planted.log" 2>&1
rc=$?
check_log "$TMP/planted.log" "the fuzzer finds it within $secs s (exit $rc: $(grep -m1 -o 'AddressSanitizer: [a-z-]*' "$TMP/planted.log"))" \
    bash -c "[ $rc -ne 0 ] && grep -q 'ERROR: AddressSanitizer: stack-buffer-overflow' '$TMP/planted.log' && ls '$TMP/work/'crash-* >/dev/null 2>&1"
crash=$(ls "$TMP/work/"crash-* 2>/dev/null | head -1)
if [ -n "$crash" ]; then
    "$ROOT/build/fuzz/fuzz_sceneinfo" "$crash" >"$TMP/fixed.log" 2>&1
    rc=$?
    check_log "$TMP/fixed.log" "... and the input it found runs clean through the parser as it is (exit $rc)" test $rc -eq 0
fi
tap_status
