#!/bin/bash
# sunlight.sh — natural sunlight, rendered: the direct sun's light at the scene's sun
# elevation (common/sunlight.c), asked for by iris's ILLUMINANT=sun or by the scene's
# Iris_Sunlight, on the surfaces (their RGB, iris.inc) and in the rain (its spectrum, the
# compositor) alike.
#   1. The bow reddens as the sun sets: tests/scenes/cameras.pov's rain all round the eye,
#      an upright camera on the antisolar point, the sun 20, 5, 2 and 1 deg high, ILLUMINANT=sun:
#      the u'v' of the primary (40-42.5 deg from the antisolar point) moves towards red at
#      every step, in the image and in the rain's light per band times the sun's spectrum,
#      and with the sun 1 deg high the bands below 500 nm carry less than 10 % of that
#      light's energy.
#   2. The scene's own Iris_Sunlight (Iris_Sun(Sun, Iris_Sunlight(Sun))) renders what
#      ILLUMINANT=sun does, and iris_scene.txt records the elevation.
#   3. Red on the ground and in the bow alike: tests/scenes/warm_sun.pov with the sun 2 deg
#      high in natural sunlight, its white card and the rain away from the bows (as
#      tests/render/any_scene.sh checks a warm sun).
#   4. ILLUMINANT=sun with a scene whose sun is Iris_Scene_Sun, or that has no Iris_Sun, is
#      refused in one line.
. "$(dirname "$0")/../lib/lib.sh"
scratch
CAM="$ROOT/tests/scenes/cameras.pov"

# 1. The sunset.
cam() { # ELEV OUT [more DECLARES]: cameras.pov, Cam=4, the sun ELEV deg high
    local e=$1 out=$2
    shift 2
    DECLARES="Declare=Cam=4 Declare=Sun_Elev=$e $*" OUT="$out" NAME=cam "$ROOT/tests/lib/render.sh" "$CAM" 160 120
}
prev_u=0
prev_d=9
prev_lu=0
steps=ok
for e in 20 5 2 1; do
    if ! ILLUMINANT=sun cam "$e" "$TMP/e$e" >"$TMP/e$e.log" 2>&1; then
        not_ok "cameras.pov renders with ILLUMINANT=sun, the sun $e deg high: $(tail -1 "$TMP/e$e.log")"
        steps=
        continue
    fi
    bd=$(ILLUMINANT=sun DECLARES="Declare=Cam=4 Declare=Sun_Elev=$e" band_dir "$CAM" 160 120)
    "$BIN/sunbow" "$TMP/e$e/cam.exr" "$bd/rain.exr" "$TABLES" "$e" 120 40 42.5 >"$TMP/bow$e.txt"
    read -r _ u v < <(grep '^image ' "$TMP/bow$e.txt")
    read -r _ lu lv share < <(grep '^light ' "$TMP/bow$e.txt")
    eval "share$e=$share"
    d=$(awk -v u="$u" -v v="$v" 'BEGIN { printf "%.5f", sqrt((u - 0.6234) ^ 2 + (v - 0.5065) ^ 2) }')
    echo "# the sun $e deg high: the primary's u'v' in the image $u $v ($d from 700 nm's), of its light $lu $lv; below 500 nm $(awk -v s="$share" 'BEGIN { printf "%.2f", 100 * s }') % of the light's energy"
    if ! awk -v u="$u" -v d="$d" -v lu="$lu" -v pu="$prev_u" -v pd="$prev_d" -v plu="$prev_lu" \
        'BEGIN { exit !(u > pu && d < pd && lu > plu) }'; then
        steps="no at $e deg"
    fi
    prev_u=$u prev_d=$d prev_lu=$lu
done
check "the bow's u'v' moves towards red at every step as the sun sets 20, 5, 2, 1 deg (u' up, nearer 700 nm's; in the image and in the light): $steps" \
    test "$steps" = ok
check "the sun 1 deg high: the bands below 500 nm carry $(awk -v s="${share1:-1}" 'BEGIN { printf "%.2f", 100 * s }') % of the bow's light (< 10 %; 20 deg high: $(awk -v s="${share20:-0}" 'BEGIN { printf "%.1f", 100 * s }') %)" \
    awk -v s="${share1:-1}" -v t="${share20:-0}" 'BEGIN { exit !(s < 0.10 && t > 0.15) }'

# 2. The scene's own Iris_Sunlight.
if cam 2 "$TMP/scene" Declare=Sunlight=1 >"$TMP/scene.log" 2>&1; then
    sd=$(DECLARES="Declare=Cam=4 Declare=Sun_Elev=2 Declare=Sunlight=1" band_dir "$CAM" 160 120)
    check "the scene's Iris_Sunlight: iris_scene.txt records the sun's elevation ($(grep sunlight "$sd/iris_scene.txt"))" \
        awk '$1 == "sunlight" { f = ($2 > 1.999 && $2 < 2.001) } END { exit !f }' "$sd/iris_scene.txt"
    out=$(oiiotool "$TMP/scene/cam.exr" "$TMP/e2/cam.exr" --diff 2>&1)
    diff=$(echo "$out" | awk '/Max error/ { print $3 }')
    [ -z "$diff" ] && echo "$out" | grep -q '^PASS' && diff=0
    check "Iris_Sun(Sun, Iris_Sunlight(Sun)) renders what ILLUMINANT=sun renders (largest difference ${diff:-none})" \
        awk -v d="${diff:-1}" 'BEGIN { exit !(d < 1e-6) }'
else
    not_ok "cameras.pov renders with Iris_Sunlight: $(tail -1 "$TMP/scene.log")"
fi

# 3. The ground and the bow alike, the sun 2 deg high.
warm() { # DECLARES OUT: a rain-only render of warm_sun.pov
    DECLARES="Declare=Sun_Elev=2 $1" RAIN_ONLY=1 OUT="$2" "$ROOT/tests/lib/render.sh" \
        "$ROOT/tests/scenes/warm_sun.pov" 160 120
}
if warm "Declare=Sunlight=1" "$TMP/sunset" >"$TMP/w.log" 2>&1 && warm "Declare=White_Sun=1" "$TMP/white" >>"$TMP/w.log" 2>&1; then
    w=$(DECLARES="Declare=Sun_Elev=2 Declare=Sunlight=1" RAIN_ONLY=1 band_dir "$ROOT/tests/scenes/warm_sun.pov" 160 120)
    read -r rr rg rb < <(rain_rgb "$w/iris_view.txt" "$TMP/sunset/warm_sun.exr")
    read -r wr wg wb < <(rain_rgb "$w/iris_view.txt" "$TMP/white/warm_sun.exr")
    read -r cr cg cb < <(oiiotool "$w/pass_scene.exr" --printstats 2>/dev/null | awk '/Stats Max/ { print $3, $4, $5 }')
    same_y rain "$rr" "$rg" "$rb"
    same_y tinted "$(awk -v a="$wr" -v c="$cr" 'BEGIN { print a * c }')" "$(awk -v a="$wg" -v c="$cg" 'BEGIN { print a * c }')" \
        "$(awk -v a="$wb" -v c="$cb" 'BEGIN { print a * c }')"
    same_y white "$wr" "$wg" "$wb"
    read -r _ de _ < <("$BIN/deltae" "$TMP/rain.exr" "$TMP/tinted.exr")
    read -r _ raw _ < <("$BIN/deltae" "$TMP/rain.exr" "$TMP/white.exr")
    echo "# the sun 2 deg high: rain $rr $rg $rb, under a white sun $wr $wg $wb, white card $cr $cg $cb; sunset rain against white-sun rain: CIEDE2000 $raw"
    check "the sun 2 deg high: the card is red (R/G $(awk -v r="$cr" -v g="$cg" 'BEGIN { printf "%.2f", r / g }') > 2, no blue: $cb)" \
        awk -v r="$cr" -v g="$cg" -v b="$cb" 'BEGIN { exit !(r > 2 * g && b < 0.01 * r) }'
    check "and the rain away from the bows is the white-sun rain tinted by the card's colour: CIEDE2000 $de < 1 (against the untinted rain $raw)" \
        awk -v d="$de" -v r="$raw" 'BEGIN { exit !(d != "" && d < 1 && r > 20) }'
else
    not_ok "warm_sun.pov renders the sun 2 deg high in natural sunlight ($(tail -1 "$TMP/w.log"))"
fi

# 4. Scenes ILLUMINANT=sun cannot light.
cat >"$TMP/scene_sun.pov" <<'EOF'
#version 3.7;
global_settings { assumed_gamma 1 }
#include "iris.inc"
light_source { <0, 100, -1000> rgb 1 }
Iris_Scene_Sun(<0, 100, -1000>, rgb 1, <0, 2, 0>)
camera { location <0, 2, 0> look_at <0, 2, 1> }
Iris_Rain(box { <-100, 0, 100>, <100, 100, 200> }, Iris_Eye, 0.002)
EOF
cat >"$TMP/no_sun.pov" <<'EOF'
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2, 0> look_at <0, 2, 1> }
light_source { <0, 100, -1000> rgb 1 }
plane { y, 0 pigment { rgb 0.5 } }
EOF
for s in scene_sun no_sun; do
    ILLUMINANT=sun OUT="$TMP/o_$s" "$ROOT/tests/lib/render.sh" "$TMP/$s.pov" 32 24 >"$TMP/$s.log" 2>&1
    rc=$?
    why=$(grep -m1 'ILLUMINANT=sun' "$TMP/$s.log")
    check "ILLUMINANT=sun with $s.pov is refused (exit $rc): $why" test "$rc" -ne 0 -a -n "$why" -a ! -e "$TMP/o_$s/$s.png"
done
# 5. scenes/redbow.pov: its sun placed by sunpos.inc (Zurich, 21 June 2026, 21:07 CEST:
# 1.8 deg high by sunpos.inc's own formulas), its light natural sunlight, without a warning.
if env -u TABLES OUT="$TMP/red" BANDS="$TMP/red-bands" "$ROOT/tests/lib/render.sh" "$ROOT/scenes/redbow.pov" 80 60 \
    >"$TMP/red.log" 2>&1; then
    info=$(ls "$TMP"/red-bands/redbow-*/80x60-fast-*/iris_scene.txt)
    el=$(awk '$1 == "sunlight" { print $2 }' "$info")
    check "scenes/redbow.pov: sunpos.inc's sun $el deg high (1.7-1.9), lit as natural sunlight" \
        awk -v e="$el" 'BEGIN { exit !(e > 1.7 && e < 1.9) }'
    check_log "$TMP/red.log" "scenes/redbow.pov renders without a warning" bash -c "! grep -q warn '$TMP/red.log'"
else
    not_ok "scenes/redbow.pov renders ($(tail -1 "$TMP/red.log"))"
fi
tap_status
