#!/bin/bash
# sanitized.sh — the C tests again with every tool built with ASan + UBSan (build/san,
# made by `make test`; `make test SANITIZE=1` builds everything that way). Any sanitizer
# report aborts the program, so it shows as a failed check.
. "$(dirname "$0")/../lib/lib.sh"
SAN="$ROOT/build/san"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
if [ ! -x "$SAN/bin/tablegen" ]; then
    not_ok "sanitized build exists in $SAN"
    tap_status
    exit
fi
scratch
# A machine whose kernel or tracer the sanitizer runtime cannot work with (a shadow
# memory clash, LeakSanitizer under ptrace) stops every sanitized program before main:
# that is said once, as a skip; any report from Iris' own code still fails.
"$SAN/bin/tablegen" --help >/dev/null 2>"$TMP/probe.err"
if [ $? -ne 0 ] && why=$(runtime_refuses "$TMP/probe.err"); then
    skip "[asan+ubsan] the C tests with ASan + UBSan" "$why"
    tap_status
    exit
fi
# sanitized CMD...: runs a test program or script, its checks become ours, labelled; a
# program stopped by a sanitizer before it reported a failure is a failure too.
sanitized() {
    "$@" >"$TMP/sub.txt" 2>&1
    rc=$?
    adopt "[asan+ubsan] " "$TMP/sub.txt"
    if [ "$rc" -ne 0 ] && ! grep -q '^not ok ' "$TMP/sub.txt"; then
        not_ok "[asan+ubsan] $* exited $rc"
    fi
}
if "$SAN/bin/tablegen" --rays 50000 --out "$TMP/tables" --quiet 2>"$TMP/tg.err"; then
    ok "[asan+ubsan] tablegen writes a table set"
else
    not_ok "[asan+ubsan] tablegen writes a table set: $(head -5 "$TMP/tg.err")"
fi
# The C tests tests/manifest tags san (the Makefile builds them so). Physics checks need
# the default rays' noise: they run on the regular tables, with the sanitized test
# program; the compositor's and the sun's tests run the sanitized tools on the set above.
for t in $("$ROOT/tests/manifest.sh" san unit); do
    case $t in
    test_tablegen) sanitized "$SAN/bin/$t" "${TABLES:-$ROOT/build/tables}" ;;
    test_compositor) BIN="$SAN/bin" TABLES="$TMP/tables" sanitized "$SAN/bin/$t" ;;
    test_sunlight) TABLES="$TMP/tables" sanitized "$SAN/bin/$t" ;;
    *) sanitized "$SAN/bin/$t" ;;
    esac
done
# A wave-optics table set through the whole writer (Mie over a gamma distribution).
if "$SAN/bin/tablegen" --model mie --sizes gamma --radius 10 --radii 4 --step 60 --lambda-samples 2 --out "$TMP/mie" --quiet 2>"$TMP/mie.err"; then
    ok "[asan+ubsan] tablegen writes a Mie table set"
else
    not_ok "[asan+ubsan] tablegen writes a Mie table set: $(head -5 "$TMP/mie.err")"
fi
BIN="$SAN/bin" sanitized bash "$ROOT/tests/cli/tablegen_cli.sh"
# the cache's cap, eviction and locks, and tablegen's option table, through the sanitized iris
BIN="$SAN/bin" sanitized bash "$ROOT/tests/cli/cache.sh"
BIN="$SAN/bin" sanitized bash "$ROOT/tests/cli/tablegen_options.sh"
# iris itself: a render, then the same again from its records (the cache's decisions), a
# refusal, --explain and --plan-json, every one with leak checks.
# With the tests' table set: the default set's key names the plain tablegen, and the
# sanitized iris would make the set again with its own, under every test reading it (the
# cause of tests/render/farm.sh's "iris_gamma.inc changed while it rendered").
iris_san() { # LOG ARGS...: the sanitized iris on the test scene at 32x24
    log=$1
    shift
    "$SAN/bin/iris" +I"$ROOT/tests/scenes/rainbow.pov" +W32 +H24 -A --bands-dir="$TMP/bands" --out="$TMP/out" \
        --tables="${TABLES:-$ROOT/build/tables}" "$@" >"$TMP/$log" 2>&1
}
for run in first cached; do
    if iris_san "iris_$run.log" && ! grep -q 'Sanitizer' "$TMP/iris_$run.log"; then
        ok "[asan+ubsan] iris renders ($run: $(grep -o '[0-9]* to render' "$TMP/iris_$run.log"))"
    else
        not_ok "[asan+ubsan] iris renders ($run): $(grep -m3 'Sanitizer\|ERROR\|render:' "$TMP/iris_$run.log" | tr '\n' ' ')"
    fi
done
# Polarized: the fast path through a filter with the Stokes images, and MODE=bands's
# passes along the bow and across it (the sanitized compositor under both).
for mode in fast bands; do
    if iris_san "iris_pol_$mode.log" --mode=$mode --polarizer=30 --extinction=0.01 --stokes=1 --rain-out=1 &&
        ! grep -q 'Sanitizer' "$TMP/iris_pol_$mode.log"; then
        ok "[asan+ubsan] iris renders through a polarizer with the Stokes images, MODE=$mode"
    else
        not_ok "[asan+ubsan] iris renders through a polarizer, MODE=$mode: $(grep -m3 'Sanitizer\|ERROR\|render:' "$TMP/iris_pol_$mode.log" | tr '\n' ' ')"
    fi
done
# Natural sunlight: the surfaces' colour from iris.inc, the rain's spectrum from the
# sanitized compositor (--illuminant sun).
if iris_san "iris_sun.log" --illuminant=sun --rain-out=1 && ! grep -q 'Sanitizer' "$TMP/iris_sun.log"; then
    ok "[asan+ubsan] iris renders with ILLUMINANT=sun"
elif why=$(runtime_refuses "$TMP/iris_sun.log"); then
    skip "[asan+ubsan] iris renders with ILLUMINANT=sun" "$why"
else
    not_ok "[asan+ubsan] iris renders with ILLUMINANT=sun: $(grep -m3 'Sanitizer\|ERROR\|render:' "$TMP/iris_sun.log" | tr '\n' ' ')"
fi
for opt in --explain --plan-json --mode=x; do
    iris_san "iris_opt.log" "$opt"
    rc=$?
    if ! grep -q 'Sanitizer' "$TMP/iris_opt.log" && { [ $rc = 0 ] || [ $rc = 2 ]; }; then
        ok "[asan+ubsan] iris $opt (exit $rc)"
    else
        not_ok "[asan+ubsan] iris $opt (exit $rc): $(grep -m3 'Sanitizer\|ERROR' "$TMP/iris_opt.log" | tr '\n' ' ')"
    fi
done
tap_status
