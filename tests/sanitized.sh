#!/bin/bash
# sanitized.sh — the C tests again with every tool built with ASan + UBSan (build/san,
# made by `make test`; `make test SANITIZE=1` builds everything that way). Any sanitizer
# report aborts the program, so it shows as a failed check.
. "$(dirname "$0")/lib.sh"
SAN="$ROOT/build/san"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
if [ ! -x "$SAN/bin/tablegen" ]; then
    not_ok "sanitized build exists in $SAN"
    tap_status
    exit
fi
scratch
relabel() { sed -e 's/^ok [0-9]* - /ok - [asan+ubsan] /' -e 's/^not ok [0-9]* - /not ok - [asan+ubsan] /'; }
count() {
    while read -r line; do
        case "$line" in "ok - "*) ok "${line#ok - }" ;; "not ok - "*) not_ok "${line#not ok - }" ;; *) echo "$line" ;; esac
    done
}
if "$SAN/bin/tablegen" --rays 50000 --out "$TMP/tables" --quiet 2>"$TMP/tg.err"; then
    ok "[asan+ubsan] tablegen writes a table set"
else
    not_ok "[asan+ubsan] tablegen writes a table set: $(head -5 "$TMP/tg.err")"
fi
# Physics checks need the default rays' noise; they run on the regular tables, with the
# sanitized test program. The CLI and compositor tests run the sanitized tools.
"$SAN/bin/test_tablegen" "${TABLES:-$ROOT/build/tables}" 2>&1 | relabel | count
BIN="$SAN/bin" TABLES="$TMP/tables" "$SAN/bin/test_compositor" 2>&1 | relabel | count
"$SAN/bin/test_mie" 2>&1 | relabel | count
"$SAN/bin/test_wave" 2>&1 | relabel | count
# A wave-optics table set through the whole writer (Mie over a gamma distribution).
if "$SAN/bin/tablegen" --model mie --sizes gamma --radius 10 --radii 4 --step 60 --out "$TMP/mie" --quiet 2>"$TMP/mie.err"; then
    ok "[asan+ubsan] tablegen writes a Mie table set"
else
    not_ok "[asan+ubsan] tablegen writes a Mie table set: $(head -5 "$TMP/mie.err")"
fi
BIN="$SAN/bin" bash "$ROOT/tests/tablegen_cli.sh" 2>&1 | relabel | count
tap_status
