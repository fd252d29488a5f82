#!/bin/bash
# dropin.sh — iris in povray's place: for POV-Ray's own INI files (quickres.ini with a
# quoted section and without one, res320.ini, low.ini from /usr/share/povray-3.7/ini, found
# through povray.ini's Library_Path as povray finds them) and one animation INI
# (animations/clockd), `iris` and `povray` with the same arguments on a scene without rain
# write the same file names in the same place (iris's EXR beside each PNG), at the same
# size, and the same picture (CIEDE2000 mean < 0.05, TONEMAP=clip); +O read as POV-Ray
# reads it; INI syntax as POV-Ray parses it ('#' comments, several switches a line,
# Key = "Value", '//' refused); POVINI read first and in the cache's key; a scene without
# rain (without iris.inc, or with it and no rain macro) renders one POV-Ray pass, and rain
# its text does not name still renders (its passes after the scene pass says so).
. "$(dirname "$0")/../lib/lib.sh"
scratch
IRIS=$BIN/iris
INI=/usr/share/povray-3.7/ini
CLOCKD=/usr/share/doc/povray/examples/animations/clockd
if ! command -v povray >/dev/null || [ ! -f "$INI/quickres.ini" ]; then
    skip "iris against povray" "no povray or no $INI/quickres.ini (Debian: povray)"
    tap_status
    exit
fi
# The scene: no rain, no iris.inc; anti-aliasing's edges and a specular highlight.
cat >"$TMP/plain.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1, -4> look_at <0, 0.5, 0> }
light_source { <3, 5, -3> rgb 1 }
sphere { <0, 0.7, 0>, 0.7 pigment { rgb <0.8, 0.3, 0.2> } finish { specular 0.5 } }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.2 } }
POV
size() { oiiotool --info "$1" 2>/dev/null | sed -n 's/.* : *\([0-9]*\) x *\([0-9]*\),.*/\1x\2/p'; }
# files DIR: the files below DIR (not the scene), one a line, sorted
files() { (cd "$1" && find . -type f ! -name '*.pov' ! -name '*.ini' | sed 's|^\./||' | LC_ALL=C sort); }
# same CASE WHAT: povray's and iris's folders for CASE: the same names (iris's .exr beside
# each .png), the same sizes, the same pictures
same() {
    local c=$2 p="$TMP/pov/$1" i="$TMP/iris/$1" sizes=1 worst=0 n=0
    local want have
    want=$( { files "$p"; files "$p" | sed -n 's/\.png$/.exr/p'; } | LC_ALL=C sort)
    have=$(files "$i")
    check "$c: iris writes povray's files in povray's place, an EXR beside each PNG ($(files "$p" | tr '\n' ' '))" \
        test -n "$want" -a "$want" = "$have"
    for f in $(files "$p"); do
        [ "$(size "$p/$f")" = "$(size "$i/$f")" ] || sizes=0
        m=$("$BIN/deltae" "$p/$f" "$i/$f" 2>/dev/null | awk '{ print $2 }')
        worst=$(awk -v a="$worst" -v b="${m:-99}" 'BEGIN { print (b > a ? b : a) }')
        n=$((n + 1))
    done
    check "$c: the same size ($(size "$p/$(files "$p" | head -1)"))" test "$sizes" = 1 -a "$n" -gt 0
    check "$c: the same picture (largest CIEDE2000 mean of its $n images $worst < 0.05)" \
        awk -v m="$worst" 'BEGIN { exit !(m < 0.05) }'
}
# run CASE ARGS...: povray and iris, each in its own copy of the scene's folder (scene/),
# from the folder above it
run() {
    local c=$1
    shift
    for who in pov iris; do
        mkdir -p "$TMP/$who/$c/scene"
        cp "$TMP/plain.pov" "$TMP/$who/$c/scene/"
    done
    (cd "$TMP/pov/$c" && povray -D "$@" >"$TMP/$c.pov.log" 2>&1)
    (cd "$TMP/iris/$c" && "$IRIS" "$@" --tonemap=clip --bands-dir="$TMP/bands" >"$TMP/$c.iris.log" 2>&1) ||
        sed 's/^/# /' "$TMP/$c.iris.log" | tail -3
}

# 1. POV-Ray's INI files; the scene in scene/, no +O: the image beside the scene.
run quoted +Iscene/plain.pov '"quickres.ini[320x240, AA 0.3]"'
same quoted 'quickres.ini with a quoted section, "quickres.ini[320x240, AA 0.3]"'
run nosection +Iscene/plain.pov quickres.ini
same nosection "quickres.ini without a section (povray.ini's 800x600)"
run res320 +Iscene/plain.pov res320.ini
same res320 res320.ini
run low +Iscene/plain.pov low.ini
same low "low.ini (Quality=4)"
# 2. +O as POV-Ray reads it: a folder, a name without extension, a name with .png.
mkdir -p "$TMP/pov/o_dir/outdir" "$TMP/iris/o_dir/outdir"
run o_dir +Iscene/plain.pov +W64 +H48 +Ooutdir/
same o_dir "+Ooutdir/"
run o_name +Iscene/plain.pov +W64 +H48 +Opicture
same o_name "+Opicture"
run o_png +Iscene/plain.pov +W64 +H48 +Oscene/pic.png
same o_png "+Oscene/pic.png"
# 3. The animation INI: clockd.ini (Antialias_Depth, Cyclic_Animation), three frames.
for who in pov iris; do mkdir -p "$TMP/$who/clockd" && cp "$CLOCKD"/clockd.pov "$CLOCKD"/clockd.ini "$TMP/$who/clockd/"; done
(cd "$TMP/pov/clockd" && povray -D clockd.ini +KFF3 +W80 +H60 >"$TMP/clockd.pov.log" 2>&1)
(cd "$TMP/iris/clockd" && "$IRIS" clockd.ini +KFF3 +W80 +H60 --tonemap=clip --bands-dir="$TMP/bands" >"$TMP/clockd.iris.log" 2>&1)
same clockd "clockd.ini +KFF3 (frames clockd1..3)"
# 4. INI syntax as POV-Ray parses it.
printf '# a comment\n+W96 +H72 ; two switches\nAntialias = "on"\n' >"$TMP/syntax.ini"
for who in pov iris; do mkdir -p "$TMP/$who/syntax"; cp "$TMP/syntax.ini" "$TMP/$who/syntax/"; done
run syntax +Iscene/plain.pov syntax.ini
same syntax "an INI file with '#' and ';' comments, two switches on a line, Antialias = \"on\""
printf '// no comment to POV-Ray\nWidth=96\n' >"$TMP/slashes.ini"
(cd "$TMP" && povray -D +Iplain.pov slashes.ini >/dev/null 2>&1)
prc=$?
(cd "$TMP" && "$IRIS" +Iplain.pov slashes.ini --bands-dir="$TMP/bands" >/dev/null 2>"$TMP/slashes.err")
irc=$?
check "'//' in an INI file: povray refuses it (exit $prc), so does iris (exit $irc) in one line naming the line: $(head -c 160 "$TMP/slashes.err")" \
    bash -c "[ $prc != 0 ] && [ $irc = 2 ] && [ \$(wc -l <'$TMP/slashes.err') = 1 ] && grep -q 'slashes.ini line 1: .//.' '$TMP/slashes.err'"
# 5. POVINI: read first, as povray reads it; its change renders again.
printf 'Width=48\nHeight=36\n' >"$TMP/my.ini"
for who in pov iris; do mkdir -p "$TMP/$who/povini/scene"; cp "$TMP/plain.pov" "$TMP/$who/povini/scene/"; done
(cd "$TMP/pov/povini" && POVINI="$TMP/my.ini" povray -D +Iscene/plain.pov >/dev/null 2>&1)
(cd "$TMP/iris/povini" && POVINI="$TMP/my.ini" "$IRIS" +Iscene/plain.pov --tonemap=clip --bands-dir="$TMP/bands" >"$TMP/povini1.log" 2>&1)
same povini "POVINI=my.ini (Width=48, Height=36)"
# the same settings in another file, then that file edited (a comment): the pass's key
# holds the povray.ini read, so each renders the scene pass again, saying why
cp "$TMP/my.ini" "$TMP/other.ini"
(cd "$TMP/iris/povini" && POVINI="$TMP/other.ini" "$IRIS" +Iscene/plain.pov --tonemap=clip --bands-dir="$TMP/bands" --report="$TMP/povini2.json" >"$TMP/povini2.log" 2>&1)
printf '; edited\n' >>"$TMP/other.ini"
(cd "$TMP/iris/povini" && POVINI="$TMP/other.ini" "$IRIS" +Iscene/plain.pov --tonemap=clip --bands-dir="$TMP/bands" --report="$TMP/povini3.json" >"$TMP/povini3.log" 2>&1)
(cd "$TMP/iris/povini" && POVINI="$TMP/other.ini" "$IRIS" +Iscene/plain.pov --tonemap=clip --bands-dir="$TMP/bands" --report="$TMP/povini4.json" >"$TMP/povini4.log" 2>&1)
check "POVINI names another file, then that file is edited: the scene pass renders again each time ($(to_render "$TMP/povini2.json"), $(to_render "$TMP/povini3.json"): $(grep -o '^pass scene: .*' "$TMP/povini3.log")), then not ($(to_render "$TMP/povini4.json"))" \
    bash -c "[ '$(to_render "$TMP/povini2.json")' = 1 ] && [ '$(to_render "$TMP/povini3.json")' = 1 ] && grep -q '^pass scene: povray.ini changed' '$TMP/povini3.log' && [ '$(to_render "$TMP/povini4.json")' = 0 ]"
# POVINI unset again: POV-Ray reads another povray.ini (or none): the scene pass renders
# again (in the folder of its other options, or as "povray.ini changed"), never "up to date".
(cd "$TMP/iris/povini" && env -u POVINI "$IRIS" +Iscene/plain.pov +W48 +H36 --tonemap=clip --bands-dir="$TMP/bands" --report="$TMP/povini5.json" >"$TMP/povini5.log" 2>&1)
check "POVINI unset after it was set: the scene pass renders again ($(to_render "$TMP/povini5.json"): $(grep -o '^pass scene: .*' "$TMP/povini5.log"))" \
    bash -c "[ '$(to_render "$TMP/povini5.json")' = 1 ] && grep -q '^pass scene: \(povray.ini changed\|not rendered yet\)' '$TMP/povini5.log'"
# POVINC (POV-Ray's own include path from the environment) set: the scene pass renders again.
(cd "$TMP/iris/povini" && env -u POVINI "$IRIS" +Iscene/plain.pov +W48 +H36 --tonemap=clip --bands-dir="$TMP/bands" >/dev/null 2>&1)
(cd "$TMP/iris/povini" && env -u POVINI POVINC="$TMP" "$IRIS" +Iscene/plain.pov +W48 +H36 --tonemap=clip --bands-dir="$TMP/bands" >"$TMP/povinc.log" 2>&1)
check "POVINC set: the scene pass renders again ($(grep -o '^pass scene: .*' "$TMP/povinc.log"))" grep -q '^pass scene: POVINC changed' "$TMP/povinc.log"
# 6. No rain: one POV-Ray pass, without iris.inc and with it but no rain macro.
{ sed 's/^#version 3.7;$/#version 3.7;\n#include "iris.inc"/' "$TMP/plain.pov"; echo 'Iris_Sun(<1, 2, -1>, 1)'; } >"$TMP/sun_only.pov"
for s in plain sun_only; do
    b="$TMP/onepass-$s"
    "$IRIS" +I"$TMP/$s.pov" +W64 +H48 --bands-dir="$b" --plan-json >"$TMP/$s.before.json" 2>/dev/null
    "$IRIS" +I"$TMP/$s.pov" +W64 +H48 --bands-dir="$b" --out="$TMP/onepass-out" >"$TMP/$s.log" 2>&1
    "$IRIS" +I"$TMP/$s.pov" +W64 +H48 --bands-dir="$b" --plan-json >"$TMP/$s.after.json" 2>/dev/null
    # before: the scene pass renders, the rest wait for it to say the scene has rain
    before=$(python3 -c 'import json,sys; p=json.load(open(sys.argv[1]))["frames"][0]["passes"]; print(" ".join(x["label"] for x in p if not x["if_scene"]))' "$TMP/$s.before.json" 2>&1)
    ran=$(find "$b" -path '*/progress/done_*' | wc -l)
    after=$(python3 -c 'import json,sys; p=json.load(open(sys.argv[1]))["frames"][0]["passes"]; print(len(p), p[0]["label"], p[0]["stale"])' "$TMP/$s.after.json" 2>&1)
    check "$s.pov (no rain macro): its first render runs the scene pass alone ($before; $ran POV-Ray run), and its plan after is that one pass ($after)" \
        test "$before" = scene -a "$ran" = 1 -a "$after" = "1 scene False"
done
# 7. Rain the scene's text does not name (its macro reached through a macro of its own):
# the rain passes wait for the scene pass, which says it has rain, and then render; the
# image is the one the same rain gives when named.
mkdir -p "$TMP/hidden"
cp "$ROOT/tests/scenes/rainbow.pov" "$TMP/hidden/named.pov"
sed -e 's|^Iris_Rain_Map(|My_Map(|' -e '0,/#include "iris.inc"/s||#include "iris.inc"\
#macro My_Map(S, E, G, F) #local Lo = min_extent(S); #local Size = max_extent(S) - Lo;\
  Iris__Rain(S, E, G, density { density_file df3 F interpolate 1 scale Size translate Lo },\
    function { pattern { density_file df3 F interpolate 1 scale Size translate Lo } }) #end|' \
    "$ROOT/tests/scenes/rainbow.pov" >"$TMP/hidden/hidden.pov"
(cd "$TMP/hidden" && "$IRIS" +Ihidden.pov +W64 +H48 --bands-dir="$TMP/hb" --report="$TMP/hidden.json" >"$TMP/hidden.log" 2>&1 &&
    "$IRIS" +Inamed.pov +W64 +H48 --bands-dir="$TMP/nb" >"$TMP/named.log" 2>&1)
m=$("$BIN/deltae" "$TMP/hidden/hidden.exr" "$TMP/hidden/named.exr" 2>/dev/null | awk '{ print $2 }')
check "rain the scene's text does not name: first the scene pass alone ($(jq -r '[.frames[].passes[] | select(.if_scene | not) | .label] | join(" ")' "$TMP/hidden.json" 2>/dev/null) of its passes planned, $(to_render "$TMP/hidden.json") to render), then its rain passes ($(grep -c '^pass [0-9]* of' "$TMP/hidden.log") passes ran); the image is the named rain's (CIEDE2000 mean ${m:-none} < 0.01)" \
    bash -c "[ '$(to_render "$TMP/hidden.json")' = 1 ] && [ '$(jq -r '[.frames[].passes[] | select(.if_scene | not) | .label] | join(" ")' "$TMP/hidden.json" 2>/dev/null)' = scene ] && [ \$(grep -c '^pass [0-9]* of' '$TMP/hidden.log') = 6 ] && grep -q 'My_Map' '$TMP/hidden/hidden.pov' && ! grep -q 'Iris_Rain' '$TMP/hidden/hidden.pov' && awk -v m='${m:-99}' 'BEGIN { exit !(m < 0.01) }'"
tap_status
