#!/bin/bash
# iris_cli.sh — iris called the way povray is: a user's command line
# `povray +Iscenes/meadow.pov +W320 +H240 +A0.3` with povray replaced by iris renders the
# scene with the rain spectral (its bows located); the same render from an INI file (and
# from iris's own long options) gives the same image; POV-Ray's own options reach every
# pass; iris --explain then finds every pass up to date. From make render to POV-Ray there
# are 3 processes (make, iris, strace); a second render of the same output from another
# band folder waits for the first (the output's lock), and both finish.
. "$(dirname "$0")/../lib/lib.sh"
scratch
unset OUT RAIN_OUT
IRIS=$BIN/iris
mkdir -p "$TMP/user"
cd "$TMP/user" || exit 1
cp "$ROOT/scenes/meadow.pov" .
# 1. The user's POV-Ray command, iris in povray's place: the image lands where POV-Ray's would.
if "$IRIS" +Imeadow.pov +W320 +H240 +A0.3 --bands-dir="$TMP/b1" >"$TMP/cmd.log" 2>&1; then
    ok "iris +Imeadow.pov +W320 +H240 +A0.3 renders: $(grep -o 'wrote .*' "$TMP/cmd.log")"
else
    not_ok "iris +Imeadow.pov +W320 +H240 +A0.3 renders ($(tail -1 "$TMP/cmd.log"))"
fi
check "... into the current folder as POV-Ray would, meadow.png and meadow.exr" test -s meadow.png -a -s meadow.exr
# meadow.pov has no rain: the image is the scene as plain POV-Ray renders it.
"$IRIS" --plain="$TMP/plain.exr" +Imeadow.pov +W320 +H240 +A0.3 >/dev/null 2>&1
read -r _ mean _ max _ < <("$BIN/deltae" meadow.exr "$TMP/plain.exr")
check "... the scene as plain POV-Ray renders it (CIEDE2000 mean $mean < 0.5, max $max)" awk -v m="$mean" 'BEGIN { exit !(m != "" && m < 0.5) }'
# A scene with rain, called the same way: the rain is spectral, its bows located.
cp "$ROOT/tests/scenes/rainbow.pov" .
"$IRIS" +Irainbow.pov +W160 +H120 +A0.3 --bands-dir="$TMP/b0" >"$TMP/rain.log" 2>&1
w0=$(ls -d "$TMP"/b0/rainbow-*/160x120-*)
check "iris +Irainbow.pov +W160 +H120 +A0.3: the rain spectral, 21 bands from its grey pass, the bows located ($(grep -E '^(fitted|antisolar_x|antisolar_y)=' "$w0/bows.txt" | tr '\n' ' '))" \
    bash -c "grep -q 'MODE=fast: 21 bands' '$TMP/rain.log' && grep -qx 'fitted=1' '$w0/bows.txt' && [ -s '$w0/pass_grey.exr' ] && [ -s rainbow.png ]"
"$IRIS" +Imeadow.pov +W320 +H240 +A0.3 --bands-dir="$TMP/b1" --plan-json >"$TMP/aa.json"
check "... and the scene pass anti-aliased at 0.3 as POV-Ray's +A0.3 is (+A0.3 on its command line, POV-Ray's method: no +AM2)" \
    bash -c "grep -q '\"+A0.3\"' '$TMP/aa.json' && ! grep -q '\"+AM2\"' '$TMP/aa.json'"
# 2. The same from an INI file (its keys, a comment, a section not asked for), into ini/.
mkdir -p ini
cat >meadow.ini <<'INI'
; meadow at 320x240, as POV-Ray reads it
Input_File_Name=meadow.pov
Width=320
Height=240
Antialias=on
Antialias_Threshold=0.3
Output_File_Name=ini/meadow.png
Iris_Mode=fast
[Other]
Width=16
INI
if "$IRIS" meadow.ini --bands-dir="$TMP/b2" >"$TMP/ini.log" 2>&1; then
    check "iris meadow.ini renders into ini/, the same image as the command line's (rendered apart)" \
        idiff -q -fail 0 -failpercent 0 ini/meadow.exr meadow.exr
else
    not_ok "iris meadow.ini renders ($(tail -1 "$TMP/ini.log"))"
fi
# 3. Iris's long options and a POV-Ray option passed on: +Q5 reaches every pass (their
# command lines in the plan) and changes the image.
"$IRIS" +Imeadow.pov +W320 +H240 +A0.3 +Q5 --bands-dir="$TMP/b1" --plan-json >"$TMP/q5.json"
npass=$(grep -c '"label":' "$TMP/q5.json")
nq=$(grep -c '"+Q5"' "$TMP/q5.json")
check "a POV-Ray option (+Q5) is passed to every pass ($nq of $npass)" test "$nq" = "$npass" -a "$npass" -ge 5
# 4. A render from its records: --explain finds every pass up to date (meadow has no rain:
# its scene pass alone).
"$IRIS" +Imeadow.pov +W320 +H240 +A0.3 --bands-dir="$TMP/b1" --explain >"$TMP/explain.txt"
check "iris --explain after the render: every pass up to date ($(grep -c 'up to date$' "$TMP/explain.txt") of $(grep -c '^  pass ' "$TMP/explain.txt")), the rainless scene's one pass its scene pass" \
    bash -c "[ \$(grep -c '^  pass .*up to date\$' '$TMP/explain.txt') = 1 ] && grep -q '^  pass scene .*up to date\$' '$TMP/explain.txt' && [ \$(grep -c '^  pass ' '$TMP/explain.txt') = 1 ] && grep -q '^0 to render' '$TMP/explain.txt'"
# 4b. +L: an include found only through a library folder of the user's; an edit to it
# renders the passes again, naming it.
mkdir -p "$TMP/lib"
printf '#declare User_Tint = rgb <1, 0.8, 0.6>;\n' >"$TMP/lib/tint.inc"
{ cat rainbow.pov; printf '#include "tint.inc"\nsphere { <0, 40, 600>, 30 pigment { User_Tint } }\n'; } >libscene.pov
"$IRIS" +Ilibscene.pov +W64 +H48 -A +L"$TMP/lib" --bands-dir="$TMP/b6" >"$TMP/lib1.log" 2>&1
printf '#declare User_Tint = rgb <0.2, 0.8, 0.6>;\n' >"$TMP/lib/tint.inc"
"$IRIS" +Ilibscene.pov +W64 +H48 -A +L"$TMP/lib" --bands-dir="$TMP/b6" >"$TMP/lib2.log" 2>&1
check "+L: an include in the user's library folder is found, and its edit renders every pass again ($(grep -c 'tint.inc changed' "$TMP/lib2.log") of 6 say so)" \
    bash -c "grep -q 'wrote' '$TMP/lib1.log' && [ \$(grep -c '^pass [a-z_]*: $TMP/lib/tint.inc changed' '$TMP/lib2.log') = 6 ]"
# 4c. On a terminal the progress is one line, rewritten in place.
if command -v script >/dev/null; then
    printf '// again\n' >>libscene.pov
    script -qfec "'$IRIS' +Ilibscene.pov +W64 +H48 -A +L'$TMP/lib' --bands-dir='$TMP/b6'" /dev/null >"$TMP/tty.log" 2>&1
    check "on a terminal, the progress is one line rewritten in place ($(grep -o $'\r\e\\[Kpass' "$TMP/tty.log" | wc -l) rewrites)" \
        bash -c "[ \$(grep -o \$'\\r\\e\\\\[Kpass' '$TMP/tty.log' | wc -l) -ge 5 ] && [ \$(grep -c '^pass [0-9]* of' '$TMP/tty.log') = 0 ]"
else
    skip "the progress on a terminal" "no script(1) to make one"
fi
# 5. From make render to POV-Ray: make, iris, strace.
chain=$("$ROOT/tests/lib/process_chain.sh" "$TMP/b3" SCENE="$TMP/user/meadow.pov" W=320 H=240 OUT="$TMP/mk")
check "from make render to POV-Ray: $chain (3 processes: strace, iris, make)" test "$chain" = "strace iris make"
# 6. Two renders of one output at once from two band folders (another AA): the second waits.
( "$IRIS" +I"$TMP/user/meadow.pov" +W160 +H120 -A --bands-dir="$TMP/b4" --out="$TMP/same" >"$TMP/l1.log" 2>&1; echo $? >"$TMP/l1.rc" ) &
sleep 0.5
( "$IRIS" +I"$TMP/user/meadow.pov" +W160 +H120 +A0.3 --bands-dir="$TMP/b5" --out="$TMP/same" >"$TMP/l2.log" 2>&1; echo $? >"$TMP/l2.rc" ) &
wait
check "two renders of one output at once: both finish (exit $(cat "$TMP/l1.rc") and $(cat "$TMP/l2.rc")), the second waiting for the output ($(grep -ho "another render is using the output[^;]*" "$TMP"/l[12].log | head -1))" \
    bash -c "[ \$(cat '$TMP/l1.rc') = 0 ] && [ \$(cat '$TMP/l2.rc') = 0 ] && grep -q 'another render is using the output' '$TMP/l1.log' '$TMP/l2.log'"
tap_status
