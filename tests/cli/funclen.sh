#!/bin/bash
# funclen.sh — no function of Iris's programs is over 60 lines without its reason written
# above it ("Kept long: ..."; scripts/funclen.sh), and the check fails on a planted one.
. "$(dirname "$0")/../lib/lib.sh"
scratch
"$ROOT/scripts/funclen.sh" --check "$ROOT" >"$TMP/tree.log" 2>&1
rc=$?
longest=$("$ROOT/scripts/funclen.sh" "$ROOT" | head -1)
check_log "$TMP/tree.log" "every function over 60 lines says why above it (exit $rc; the longest: $longest)" \
    test "$rc" -eq 0 -a -z "$(cat "$TMP/tree.log")"
for d in common tablegen compositor driver figures; do mkdir -p "$TMP/copy/$d" && cp "$ROOT/$d"/*.c "$TMP/copy/$d/"; done
long() { # NAME [COMMENT]: a function of 70 lines, with COMMENT above it
    [ -z "${2:-}" ] || printf '/* %s */\n' "$2"
    printf 'static int %s(int x)\n{\n' "$1"
    for _ in $(seq 66); do printf '    x += 1;\n'; done
    printf '    return x;\n}\n'
}
long planted_long >>"$TMP/copy/tablegen/sizes.c"
long planted_kept "Kept long: a planted function that says why." >>"$TMP/copy/driver/opt.c"
"$ROOT/scripts/funclen.sh" --check "$TMP/copy" >"$TMP/planted.log" 2>&1
rc=$?
check_log "$TMP/planted.log" "planted: a 70-line function without a reason fails (exit $rc), named; one with 'Kept long:' above it does not" \
    bash -c "[ $rc -eq 1 ] && grep -q '^tablegen/sizes.c:[0-9]*: planted_long is 70 lines' '$TMP/planted.log' && ! grep -q planted_kept '$TMP/planted.log'"
tap_status
