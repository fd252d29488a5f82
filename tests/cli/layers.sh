#!/bin/bash
# layers.sh — no program includes another program's folder or tests/ (scripts/layers.sh),
# and the check fails on a planted include of each kind.
. "$(dirname "$0")/../lib/lib.sh"
scratch
"$ROOT/scripts/layers.sh" "$ROOT" >"$TMP/tree.log" 2>&1
check_log "$TMP/tree.log" "the tree's includes point one way: common/ its own, each program its own and common/'s" \
    test -z "$(cat "$TMP/tree.log")"
for d in common tablegen compositor driver figures; do mkdir -p "$TMP/copy/$d" && cp "$ROOT/$d"/*.[ch]* "$TMP/copy/$d/"; done
printf '#include "../compositor/composite.h"\n' >>"$TMP/copy/tablegen/sizes.c"
printf '#include "../tests/lib/tap.h"\n' >>"$TMP/copy/driver/opt.h"
printf '#include "../common/maths.h"\n' >>"$TMP/copy/common/fail.c"
"$ROOT/scripts/layers.sh" "$TMP/copy" >"$TMP/planted.log" 2>&1
rc=$?
check_log "$TMP/planted.log" "planted: tablegen including compositor/, the driver tests/, common/ itself by ../common/: exit 1 ($rc), each named" \
    bash -c "[ $rc -eq 1 ] && grep -q '^tablegen/sizes.c:.*compositor/composite.h' '$TMP/planted.log' && grep -q '^driver/opt.h:.*tests/lib/tap.h' '$TMP/planted.log' && grep -q '^common/fail.c:' '$TMP/planted.log' && [ \$(wc -l <'$TMP/planted.log') -eq 3 ]"
tap_status
