#!/bin/bash
# working_space.sh — the working space as POV-Ray 3.7 decides it: the classic scene
# (tests/scenes/rainbow.pov) written as a user would, its first line `#version V;` for V in
# 3.5, 3.6, 3.7 (or none at all) and its global_settings' assumed_gamma absent, 1, 1.5, 2.2
# or srgb. POV-Ray's rule (parse.cpp): gamma handling is on whenever assumed_gamma is given,
# whatever the #version; with none given it is assumed_gamma 1 at 3.7 and off below, and
# with no #version, taken as 3.62 (colours and images not converted, the PNG the working
# values as they are, the EXR their sRGB decoding). In every case POV-Ray accepts:
#   - iris_scene.txt's gamma is that rule's (0 = sRGB, which is also gamma handling off),
#     and POV-Ray's own EXR of a card of colour rgb 0.5 is that gamma's decoding of 0.5
#     (what the compositor assumes of the passes);
#   - the rain's light in every band within 1 % of its peak in the #version 3.7 /
#     assumed_gamma 1 render, and the primary's outer edge in band 11 within 0.25 deg of it;
#   - the scene's own colours as POV-Ray shows them: iris's EXR against plain povray's of
#     the same file, CIEDE2000 over the pixels without the rain's light;
#   - no Iris warning and no POV-Ray warning.
# IRIS_INC=FILE tries another iris.inc (put beside the scenes, which POV-Ray reads first):
# the iris.inc before this test took #version 3.6 with assumed_gamma 1 for sRGB.
. "$(dirname "$0")/../lib/lib.sh"
scratch
export BIN BANDS="$TMP/bands" OUT="$TMP/out"
TABLES=${TABLES:-$ROOT/build/tables}
mkdir -p "$TMP/scenes"
[ -z "${IRIS_INC:-}" ] || cp "$IRIS_INC" "$TMP/scenes/iris.inc"
body=$(sed '/^#version/d; s/assumed_gamma 1 //' "$ROOT/tests/scenes/rainbow.pov")

# scene V G: writes the scene for #version V and assumed_gamma G (- = none); prints its path
scene() {
    local f="$TMP/scenes/ws_${1}_$2.pov"
    { [ "$1" = none ] || echo "#version $1;"; [ "$2" = - ] || echo "global_settings { assumed_gamma $2 }"; echo "$body"; } >"$f"
    echo "$f"
}
# expected V G: the working gamma POV-Ray's rule gives (0 = sRGB or gamma handling off)
# (a scene with no #version POV-Ray takes as 3.62)
expected() { case "$2" in -) awk -v v="$1" 'BEGIN { print (v == "none" || v < 3.7 ? 0 : 1) }' ;; srgb) echo 0 ;; *) echo "$2" ;; esac; }
# decode X G: X through the working curve G back to linear, as compositor/working.c does
decode() {
    awk -v x="$1" -v g="$2" 'BEGIN { if (g == 0) y = (x < 0.04045 ? x / 12.92 : ((x + 0.055) / 1.055) ^ 2.4)
        else y = x ^ g; printf "%.6f", y }'
}
render() { # V G: the fast render; prints its band folder
    local d=""
    AA=0 TONEMAP=clip DECLARES="$d" render_dir "$TMP/r_$1_$2.log" "$(scene "$1" "$2")" 160 120
}
# plain SCENE OUT.exr: plain POV-Ray, as a user would run it (the scene's folder current)
plain() {
    (cd "$(dirname "$1")" && povray "+I$1" +W160 +H120 -A +FE "+O$2" "+L$ROOT/povinc" "+L$TABLES" -D -V) 2>"${2%.exr}.log"
}
# check_warnings WHAT: no warning of Iris's in the render's log, and each of POV-Ray's that
# iris passes on is one plain povray gives for the scene's first lines alone (the card,
# without iris.inc: the scene's own). With no #version and assumed_gamma 1, POV-Ray warns
# of iris.inc's PNG probe (iris.inc cannot set a #version to avoid it there) and iris.inc
# says so, with the fix.
check_warnings() {
    local l="$TMP/r_${v}_$g.log" p="$TMP/card_${v}_$g.log" n=0 bad="" known=""
    [ "$v $g" = "none 1" ] && known="PNG input image default gamma|iris.inc: POV-Ray's warning above"
    while IFS= read -r line; do
        n=$((n + 1))
        text=$(sed 's/^render: POV-Ray warns ([^)]*): //; s/^.* line [0-9]*: //; s/^\(Possible \)\?Parse \(Warning\|Error\): //' <<<"$line" | cut -c1-40)
        grep -qF "$text" "$p" || { [ -n "$known" ] && grep -qE "$known" <<<"$text"; } || bad="$bad${bad:+; }$text"
    done < <(grep '^render: POV-Ray warns' "$l")
    check "$1: no warning of Iris's ($(grep -v '^render: POV-Ray warns' "$l" | grep -ci 'warning') lines)" \
        bash -c "! grep -v '^render: POV-Ray warns' '$l' | grep -qi 'warning'"
    check "$1: POV-Ray's $n warnings are the scene's own${known:+ and iris.inc's PNG probe's}${bad:+ (not: $bad)}" test -z "$bad"
}
edge11() { "$BIN/bowcheck" --profile "$1/iris_view.txt" "$1/rain.exr:11" -180 180 | awk -F, 'NR > 1 { print $1, $2 }' | edge; }

ref=$(render 3.7 1) || { not_ok "the scene renders at #version 3.7, assumed_gamma 1 ($(tail -1 "$TMP/r_3.7_1.log"))"; tap_status; exit; }
ref_edge=$(edge11 "$ref")
# The pixels the rain's light reaches (any band), left out of the colour comparison.
oiiotool "$ref/rain.exr" --chsum --mulc 1e6 --clamp:min=0:max=1 -o "$TMP/rainmask.exr"
echo "# reference (#version 3.7, assumed_gamma 1): band 11's outer edge at $ref_edge deg"
printf '# %-7s %-6s %-7s %-9s %-22s %-9s %s\n' version gamma working "EXR(0.5)" "worst band" "edge11" "dE00 mean/max outside the rain"
for v in none 3.5 3.6 3.7; do
    for g in - 1 1.5 2.2 srgb; do
        what="#version $v, assumed_gamma $g"
        [ "$g" = - ] && what="#version $v, no assumed_gamma"
        [ "$v" = none ] && what="no #version, ${what#*, }"
        s=$(scene "$v" "$g")
        # POV-Ray's own output of a known colour in this case: an emitting card of rgb 0.5.
        card="$TMP/scenes/card_${v}_$g.pov"
        n=0; [ "$v" = none ] || n=$((n + 1)); [ "$g" = - ] || n=$((n + 1))
        { head -n "$n" "$s"
          echo 'camera { orthographic location <0, 0, -1> look_at 0 right x up y }'
          echo 'plane { z, 0 pigment { rgb 0.5 } finish { ambient 0 emission 1 diffuse 0 } }'; } >"$card"
        if ! (cd "$TMP/scenes" && povray "+I$card" +W4 +H4 -A +FE "+O$TMP/card_${v}_$g.exr" -D -V) 2>"$TMP/card_${v}_$g.log"; then
            skip "$what" "POV-Ray refuses it: $(grep -m1 -i 'error' "$TMP/card_${v}_$g.log")"
            continue
        fi
        want=$(expected "$v" "$g")
        card_exr=$(oiiotool "$TMP/card_${v}_$g.exr" --printinfo:stats=1 2>&1 | awk '/Stats Avg/ { print $3; exit }')
        check "$what: POV-Ray's EXR of rgb 0.5 is $card_exr, the decoding of 0.5 through gamma $want ($(decode 0.5 "$want"))" \
            awk -v a="$card_exr" -v b="$(decode 0.5 "$want")" 'BEGIN { exit !(a - b < 0.001 && b - a < 0.001) }'
        if [ "$v $g" = "3.7 1" ]; then w=$ref; elif ! w=$(render "$v" "$g"); then
            not_ok "$what: the scene renders ($(tail -1 "$TMP/r_${v}_$g.log"))"
            continue
        fi
        got=$(awk '$1 == "gamma" { print $2 + 0 }' "$w/iris_scene.txt")
        check "$what: the working gamma recorded is $got, POV-Ray's $want (0 = sRGB, or gamma handling off)" \
            awk -v a="$got" -v b="$want" 'BEGIN { exit !(a - b < 1e-4 && b - a < 1e-4) }'
        read -r band worst < <("$BIN/bowcheck" --worst-band --profile "$w/iris_view.txt" -180 180 "$w/rain.exr" "$ref/rain.exr")
        e=$(edge11 "$w")
        if plain "$s" "$TMP/plain_${v}_$g.exr"; then
            read -r _ de_mean _ de_max _ < <("$BIN/deltae" --mask "$TMP/rainmask.exr" "$OUT/ws_${v}_$g.exr" "$TMP/plain_${v}_$g.exr")
        else
            de_mean="" de_max="povray failed: $(grep -m1 -i error "$TMP/plain_${v}_$g.log")"
        fi
        printf '# %-7s %-6s %-7s %-9s %-22s %-9s %s\n' "$v" "$g" "$got" "$card_exr" "band $band, $worst" "$e" "$de_mean / $de_max"
        [ "$v $g" = "3.7 1" ] && { check "$what: plain POV-Ray's colours outside the rain, CIEDE2000 mean $de_mean < 0.5" \
            awk -v m="$de_mean" 'BEGIN { exit !(m != "" && m < 0.5) }'; check_warnings "$what"; continue; }
        what1="$what: the rain's light in every band within 1 % of its peak at 3.7 / gamma 1 (worst: band $band, $worst)"
        check "$what1" awk -v d="$worst" 'BEGIN { exit !(d != "" && d < 0.01) }'
        check "$what: band 11's outer edge at $e deg, within 0.25 deg of $ref_edge" \
            awk -v a="$e" -v b="$ref_edge" 'BEGIN { exit !(a != "" && a - b < 0.25 && b - a < 0.25) }'
        check "$what: plain POV-Ray's colours outside the rain, CIEDE2000 mean $de_mean < 0.5 (max $de_max)" \
            awk -v m="$de_mean" 'BEGIN { exit !(m != "" && m < 0.5) }'
        check_warnings "$what"
    done
done
tap_status
