#!/bin/bash
# kill.sh — iris stopped by any signal stops everything it started (issue 25's fault 8):
# kill -9 of make render's whole process group, TERM to make alone, kill -9 of iris alone
# while POV-Ray renders and while the compositor runs. After each, no POV-Ray, strace or
# compositor of the render is left running, the last good image is untouched, and the
# next render finishes, leaves no temporary file and equals one made without a kill.
. "$(dirname "$0")/../lib/lib.sh"
scratch
export BIN OUT="$TMP/out" AA=0 SS=2
mkdir -p "$TMP/s"
cp "$ROOT/tests/scenes/rainbow.pov" "$TMP/s/k.pov"
W=240 H=180
# mine NAME: the PIDs of processes called NAME working for this test (their folder or
# command line is in TMP; a tablegen, whose are not, by its parent, an iris of the test).
mine() {
    local p
    for p in $(pgrep -x "$1"); do
        if [[ $(readlink "/proc/$p/cwd" 2>/dev/null) == "$TMP"* ]] || { tr '\0' ' ' <"/proc/$p/cmdline"; } 2>/dev/null | grep -q "$TMP" ||
            { [ "$1" = tablegen ] && mine iris | grep -qx "$(ps -o ppid= -p "$p" | tr -d ' ')"; }; then
            echo "$p"
        fi
    done
}
wait_for() { # NAME: until a process NAME of this test runs (up to 30 s)
    for _ in $(seq 300); do [ -n "$(mine "$1")" ] && return 0; sleep 0.1; done
    return 1
}
left_now() { # what is left: a count of each, and the first one's command line
    local n p all=
    for n in povray strace compositor iris; do
        p=$(mine $n)
        all="$all$(echo "$p" | grep -c .) $n, "
        [ -z "$p" ] || all="$all[$(tr '\0' ' ' <"/proc/$(echo "$p" | head -1)/cmdline" 2>/dev/null | cut -c1-120)] "
    done
    echo "${all%, } left"
}
gone_all() { # after up to 5 s, none of this test's povray, strace, compositor or iris is left
    for _ in $(seq 50); do
        [ -z "$(mine povray)$(mine strace)$(mine compositor)$(mine iris)" ] && { LEFT="none left"; return 0; }
        sleep 0.1
    done
    LEFT="after 5 s: $(left_now)"
    return 1
}
render() { BANDS="$TMP/bands" "$ROOT/tests/lib/render.sh" "$TMP/s/k.pov" $W $H; } # the render, in the foreground
digest() { sha256sum <"$OUT/k.png" | cut -c1-16; }
render >"$TMP/ref.log" 2>&1 || { not_ok "the scene renders ($(tail -1 "$TMP/ref.log"))"; tap_status; exit; }
cp "$OUT/k.exr" "$TMP/ref.exr"
good=$(digest)
# stale: the scene edited, so the next render renders every pass again
stale() { printf '// %s\n' "$1" >>"$TMP/s/k.pov"; }
after() { # WHAT: the checks after a kill, then the next render's
    gone_all
    local gone=$?
    check "$1: no POV-Ray, strace, compositor or iris of the render left running ($LEFT)" test $gone = 0
    check "$1: the last good image is untouched" test "$(digest)" = "$good"
    render >"$TMP/next.log" 2>&1
    local rc=$? left
    left=$(find "$TMP/bands" "$OUT" -name '.*tmp*' -o -name '.*.trace*' | wc -l)
    check "$1: the next render finishes (exit $rc) and leaves no temporary file ($left)" \
        bash -c "[ $rc = 0 ] && [ $left = 0 ]"
    check "$1: ... and its image equals one made without a kill" idiff -q -fail 0 "$OUT/k.exr" "$TMP/ref.exr"
    good=$(digest)
}

# 1. kill -9 of make render's process group (a terminal's job being killed).
stale one
setsid make -s -C "$ROOT" render SCENE="$TMP/s/k.pov" W=$W H=$H BANDS="$TMP/bands" >"$TMP/m1.log" 2>&1 &
pgid=$!
wait_for povray && kill -9 -- -"$pgid"
{ wait "$pgid"; } 2>/dev/null
after "kill -9 of make render's process group while POV-Ray renders"

# 2. TERM to make alone: iris learns it from its parent's death and stops its passes.
stale two
setsid make -s -C "$ROOT" render SCENE="$TMP/s/k.pov" W=$W H=$H BANDS="$TMP/bands" >"$TMP/m2.log" 2>&1 &
mpid=$!
wait_for povray && kill -TERM "$mpid"
{ wait "$mpid"; } 2>/dev/null
after "TERM to make alone while POV-Ray renders"

# 3. kill -9 of iris alone: each strace and POV-Ray dies with it.
stale three
render >"$TMP/i3.log" 2>&1 &
ipid=$!
wait_for povray && kill -9 $(mine iris)
{ wait "$ipid"; } 2>/dev/null
after "kill -9 of iris alone while POV-Ray renders"

# 4. kill -9 of iris while the compositor runs.
stale four
render >"$TMP/i4.log" 2>&1 &
ipid=$!
wait_for compositor && kill -9 $(mine iris)
{ wait "$ipid"; } 2>/dev/null
after "kill -9 of iris alone while the compositor runs"

# 5. kill -9 of iris while tablegen makes the scene's own table set (a sidecar asking for
# many rays): tablegen dies with it, and the set is made whole by the next render.
cp "$TMP/s/k.pov" "$TMP/s/t.pov"
echo "--rays 20000000" >"$TMP/s/t.tables"
BANDS="$TMP/tbands" TABLES= "$ROOT/tests/lib/render.sh" "$TMP/s/t.pov" 32 24 >"$TMP/t5.log" 2>&1 &
ipid=$!
wait_for tablegen && kill -9 $(mine iris)
{ wait "$ipid"; } 2>/dev/null
gone_all && [ -z "$(mine tablegen)" ]
gone=$?
check "kill -9 of iris while tablegen makes tables: no tablegen or POV-Ray left ($(mine tablegen | wc -l) tablegen; $LEFT)" test $gone = 0
BANDS="$TMP/tbands" TABLES= "$ROOT/tests/lib/render.sh" "$TMP/s/t.pov" 32 24 >"$TMP/t5b.log" 2>&1
rc=$?
check "... and the next render makes the set and renders (exit $rc: $(grep -o 'tables for t: tablegen [^$]*' "$TMP/t5b.log" | head -1))" \
    bash -c "[ $rc = 0 ] && grep -q 'tables for t: tablegen --rays 20000000' '$TMP/t5b.log'"
# The scene's set lives in build/ (named by the scene's path): removed with the test.
set5=$(TABLES= "$ROOT/tests/lib/render.sh" --explain "$TMP/s/t.pov" 32 24 2>/dev/null | sed -n 's/^tables //p')
[[ $set5 == "$ROOT"/build/tables-t-* ]] && rm -rf "$set5"
tap_status
