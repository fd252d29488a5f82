#!/bin/bash
# faults.sh — the render's faults of issue 25 that the driver of today mends, each as it
# was reproduced (each check fails on the code before): a lost (emptied) pass record; a
# render without strace leaving the old records to vouch for its new images; a truncated
# cached pass image; a damaged iris_scene.txt read as a sun of 1; an illuminant of zeros;
# two renders of one scene at once; a table rebuild stopped halfway under its old key; a
# killed compositor's temporary image; an include edited during a pass with its time
# kept; a scene without Iris_Sun taken for one with a lost record; POV-Ray's settings
# file made while the first passes ran. The scene: a copy of tests/scenes/rainbow.pov with an include of its own.
. "$(dirname "$0")/../lib/lib.sh"
scratch
export BIN OUT="$TMP/out" AA=0
TABLES=${TABLES:-$ROOT/build/tables}
mkdir -p "$TMP/s"
cp "$ROOT/tests/scenes/rainbow.pov" "$TMP/s/f.pov"
printf '#declare Fault_Tint = rgb 1;\n' >"$TMP/s/tint.inc"
printf '#include "tint.inc"\nsphere { <0, 40, 600>, 30 pigment { Fault_Tint } }\n' >>"$TMP/s/f.pov"
cp "$ROOT"/tests/scenes/*.df3 "$TMP/s/" 2>/dev/null
render() { # NAME [ENV...]: a render of the copy (RW x RH, 64x48) into band folder B (TMP/bNAME), its log TMP/NAME.log
    local n=$1
    shift
    env "$@" BANDS="${B:-$TMP/b$n}" NAME="$n" REPORT="$TMP/$n.json" "$ROOT/tests/lib/render.sh" "$TMP/s/f.pov" "${RW:-64}" "${RH:-48}" >"$TMP/$n.log" 2>&1
}
same() { idiff -q -fail 0 -failpercent 0 "$OUT/$1.exr" "$OUT/$2.exr" >/dev/null 2>&1; }
pass_dir() { ls -d "${B:-$TMP/b$1}"/f-*/64x48-*; }
render ref || { not_ok "the scene renders ($(tail -1 "$TMP/ref.log"))"; tap_status; exit; }

# 1. A lost record: emptied, the pass is not taken for up to date.
B=$TMP/b1 render one && : >"$(B=$TMP/b1 pass_dir)/pass_grey.rec" && B=$TMP/b1 render one2
check "an emptied record: the pass renders again ($(grep -o 'pass grey: .*' "$TMP/one2.log" | head -1))" \
    bash -c "grep -q 'pass grey: its record of the files it read is empty' '$TMP/one2.log' && [ '$(stale_passes "$TMP/one2.json")' = grey ]"

# ... deleted, and garbled (a line no record has): the same.
: >"$TMP/one3.log"
rm "$(B=$TMP/b1 pass_dir)/pass_base.rec" && B=$TMP/b1 render one3
check "a deleted record: the pass renders again ($(grep -o 'pass base: .*' "$TMP/one3.log" | head -1))" \
    bash -c "grep -q 'pass base: no record of the files it read' '$TMP/one3.log' && [ '$(stale_passes "$TMP/one3.json")' = base ]"
sed -i 's/^read \([0-9a-f]*\) /read \1garbage /' "$(B=$TMP/b1 pass_dir)/pass_light.rec" && B=$TMP/b1 render one4
check "a garbled record: the pass renders again ($(grep -o 'pass light: .*' "$TMP/one4.log" | head -1))" \
    bash -c "grep -q 'pass light: its record of the files it read is damaged' '$TMP/one4.log' && [ '$(stale_passes "$TMP/one4.json")' = light ]"
check "... and the image is the scene's" same one4 ref

# 2. Rendered without strace, an edit reverted, rendered with it: the reverted edit must
# not stay in the image (the untraced render's images kept the old records).
mkdir -p "$TMP/nostrace"
printf '#!/bin/sh\nexit 1\n' >"$TMP/nostrace/strace"
chmod +x "$TMP/nostrace/strace"
B=$TMP/b2 render two
printf '#declare Fault_Tint = rgb <1, 0, 0>;\n' >"$TMP/s/tint.inc"
B=$TMP/b2 render two_untraced PATH="$TMP/nostrace:$PATH"
printf '#declare Fault_Tint = rgb 1;\n' >"$TMP/s/tint.inc"
B=$TMP/b2 render two_back
check "an untraced render leaves no record: after the edit is reverted the passes render again ($(to_render "$TMP/two_back.json") to render)" \
    test "$(to_render "$TMP/two_back.json")" -gt 0
check "... and the image is the scene as it is again" same two_back ref

# 3. A cached pass image truncated: rendered again, not a failure every time after.
B=$TMP/b3 render three
w=$(B=$TMP/b3 pass_dir three)
head -c 2000 "$w/pass_base.exr" >"$w/pass_base.exr.cut" && mv "$w/pass_base.exr.cut" "$w/pass_base.exr"
B=$TMP/b3 render three2
rc=$?
check "a truncated pass image renders again (exit $rc: $(grep -o 'pass base: .*' "$TMP/three2.log" | head -1))" \
    bash -c "[ $rc = 0 ] && grep -q 'pass base: its image is not the one POV-Ray wrote' '$TMP/three2.log'"
check "... and the image is the scene's" same three2 ref

# 4. A damaged iris_scene.txt: the scene pass renders again, not a sun of 1.
B=$TMP/b4 render four
w=$(B=$TMP/b4 pass_dir four)
printf 'sun garbage\n' >"$w/iris_scene.txt"
B=$TMP/b4 render four2
rc=$?
check "a damaged iris_scene.txt: the scene pass renders again (exit $rc: $(grep -o 'pass scene: .*' "$TMP/four2.log" | head -1))" \
    bash -c "[ $rc = 0 ] && grep -q 'pass scene: iris_scene.txt is not the one it wrote' '$TMP/four2.log'"
check "... and the image is the scene's, its sun as the scene says" same four2 ref

# 5. An illuminant of zeros: refused before any pass, no NaN image.
{ echo "wavelength,s"; for l in $(seq 360 830); do echo "$l,0"; done; } >"$TMP/zero.csv"
B=$TMP/b5 render five ILLUMINANT="$TMP/zero.csv"
rc=$?
check "an illuminant of zeros: exit 2 before rendering ($(tail -1 "$TMP/five.log"))" \
    bash -c "[ $rc = 2 ] && tail -1 '$TMP/five.log' | grep -q 'is zero everywhere over the bands' && [ ! -e '$OUT/five.png' ] && [ ! -d '$TMP/b5' ]"

# 6. Two renders of the scene at once, in one band folder: both finish, the later waits,
# and both images equal one made alone.
( B=$TMP/b6 render six_a; echo $? >"$TMP/six_a.rc" ) &
sleep 0.3
( B=$TMP/b6 render six_b; echo $? >"$TMP/six_b.rc" ) &
wait
check "two renders at once: both finish (exit $(cat "$TMP/six_a.rc") and $(cat "$TMP/six_b.rc"))" \
    test "$(cat "$TMP/six_a.rc")$(cat "$TMP/six_b.rc")" = 00
check "... one of them waited for the other" grep -q "^render: another render is using .*; waiting for it to finish" "$TMP/six_a.log" "$TMP/six_b.log"
check "... and both images equal one made alone" bash -c "$(declare -f same); OUT='$OUT' same six_a ref && OUT='$OUT' same six_b ref"

# 8. A table rebuild stopped after tablegen (raingen failing): the set keeps no key, so
# going back to the old options makes their tables again instead of taking the new ones.
mkdir -p "$TMP/bin8" "$TMP/t8"
ln -s "$BIN/tablegen" "$TMP/bin8/tablegen"
cp "$BIN/iris" "$TMP/bin8/iris" # iris takes tablegen and raingen from its own folder (IRIS_HOME: the rest)
printf '#!/bin/sh\nexit 1\n' >"$TMP/bin8/raingen"
chmod +x "$TMP/bin8/raingen"
cp "$TMP/s/f.pov" "$TMP/t8/g.pov"
echo "--rays 20000" >"$TMP/t8/g.tables"
d8=$("$BIN/iris" --make-tables "$TMP/t8/g.pov" 15 "$TMP/t8/build" 2>/dev/null)
echo "--rays 30000" >"$TMP/t8/g.tables"
IRIS_HOME="$ROOT" "$TMP/bin8/iris" --make-tables "$TMP/t8/g.pov" 15 "$TMP/t8/build" >"$TMP/t8/halfway.log" 2>&1
check_log "$TMP/t8/halfway.log" "the rebuild with a raingen that fails stops after tablegen, saying so" grep -q 'raingen failed' "$TMP/t8/halfway.log"
echo "--rays 20000" >"$TMP/t8/g.tables"
"$BIN/iris" --make-tables "$TMP/t8/g.pov" 15 "$TMP/t8/build" >/dev/null 2>&1
check "a table rebuild stopped halfway, the options put back: their own tables again ($(grep -o 'Iris__Rays_Per_Band = [0-9]*' "$d8/iris_bands.inc"))" \
    grep -q 'Iris__Rays_Per_Band = 20000;' "$d8/iris_bands.inc"

# 10. A compositor killed outright leaves its temporary image: the next one removes it
# (its process is gone), not another's that still runs.
sleep 0 & dead=$!
wait "$dead"
touch "$OUT/.ten.png.tmp$dead.png" "$OUT/.ten.png.tmp$$.png"
B=$TMP/b10 render ten
check "a dead compositor's temporary image removed, a live one's kept ($(cd "$OUT" && ls -A | grep -c '^\.ten') left)" \
    bash -c "[ ! -e '$OUT/.ten.png.tmp$dead.png' ] && [ -e '$OUT/.ten.png.tmp$$.png' ]"
rm -f "$OUT/.ten.png.tmp$$.png"

# 11. An include edited while a pass renders, its content time kept (cp -p): the pass
# that read the old version renders again next time.
printf '#declare Fault_Tint = rgb <1, 0, 0>;\n' >"$TMP/red.inc"
touch -r "$TMP/s/tint.inc" "$TMP/red.inc"
( AA=0.3 RW=320 RH=240 B=$TMP/b11 render eleven ) & # anti-aliased: a scene pass long enough
r11=$!
for _ in $(seq 1 400); do
    grep -qs 'Rendering' "$TMP"/b11/f-*/320x240-*/pass_scene.log && break # parsed: tint.inc read
    sleep 0.05
done
cp -p "$TMP/red.inc" "$TMP/s/tint.inc"
wait "$r11"
AA=0.3 RW=320 RH=240 B=$TMP/b11 render eleven2
AA=0.3 RW=320 RH=240 B=$TMP/b11r render eleven_ref
check "an include edited during a pass, its time kept: that pass renders again ($(grep -o 'pass scene: .*' "$TMP/eleven2.log" | head -1))" \
    grep -q 'pass scene: tint.inc changed while it rendered' "$TMP/eleven2.log"
check "... and the image is the scene as it is now" same eleven2 eleven_ref
printf '#declare Fault_Tint = rgb 1;\n' >"$TMP/s/tint.inc"

# 12. A scene without Iris_Sun (no rain, no iris.inc): its second render renders nothing
# (its scene pass, recording no sun, was taken for one whose record is missing).
printf '#version 3.7;\nglobal_settings { assumed_gamma 1 }\ncamera { location <0, 1, -4> look_at 0 }\nlight_source { <2, 4, -3>, rgb 1 }\nsphere { 0, 1 pigment { rgb <0.8, 0.5, 0.2> } }\n' >"$TMP/plain.pov"
BANDS=$TMP/b12 NAME=twelve "$ROOT/tests/lib/render.sh" "$TMP/plain.pov" 48 36 >"$TMP/twelve.log" 2>&1
BANDS=$TMP/b12 NAME=twelve REPORT="$TMP/twelve2.json" "$ROOT/tests/lib/render.sh" "$TMP/plain.pov" 48 36 >"$TMP/twelve2.log" 2>&1
check "a scene without Iris_Sun: its second render renders nothing ($(to_render "$TMP/twelve2.json") to render: $(grep -o 'pass [a-z_]*: .*' "$TMP/twelve2.log" | head -1))" \
    test "$(to_render "$TMP/twelve2.json")" = 0

# 7. POV-Ray's settings file (build/povhome) missing: made before the passes, so the
# first render's records hold and the next render renders nothing.
rm -rf "$ROOT/build/povhome"
B=$TMP/b7 render seven && B=$TMP/b7 render seven2
check "with POV-Ray's settings made by the first render, the next renders nothing ($(to_render "$TMP/seven2.json") to render: $(grep -o 'pass [a-z_]*: .*' "$TMP/seven2.log" | head -1))" \
    test "$(to_render "$TMP/seven2.json")" = 0
tap_status
