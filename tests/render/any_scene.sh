#!/bin/bash
# any_scene.sh — a scene of stock POV-Ray materials, written with no Iris wrapper
# (tests/scenes/stock.pov), through make render's pipeline: without rain it is what a plain
# POV-Ray render of the same file gives; with rain the bows are where the tables put them
# and the rest of the image changes only by the rain's light and its extinction; a
# coloured sun tints the rain as it tints a white card (tests/scenes/warm_sun.pov).
. "$(dirname "$0")/../lib/lib.sh"
scratch
export BIN BANDS="$TMP/bands" OUT="$TMP/out"
TABLES=${TABLES:-$ROOT/build/tables}
mkdir -p "$TMP/scene"
cp "$ROOT/tests/scenes/stock.pov" "$TMP/scene/"
# The image_map PNG beside the scene, as a user would keep it.
oiiotool --pattern checker:width=8:height=8:color1=0.9,0.2,0.1:color2=0.1,0.3,0.8 64x64 3 -d uint8 \
    -o "$TMP/scene/stock_texture.png"
scene=$TMP/scene/stock.pov

# 1. No rain: make render against one plain POV-Ray render of the same file, both with
# POV-Ray's adaptive anti-aliasing (0.3).
if DECLARES="Declare=Stock_No_Rain=1" OUT="$TMP/norain" "$ROOT/tests/lib/render.sh" "$scene" 160 120 >"$TMP/r1.log" 2>&1 &&
    DECLARES="Declare=Stock_No_Rain=1" "$ROOT/tests/lib/render_plain.sh" "$scene" 160 120 "$TMP/plain.exr"; then
    read -r _ mean _ max _ _ _ p99 _ < <("$BIN/deltae" "$TMP/norain/stock.exr" "$TMP/plain.exr")
    check "stock materials, no rain: make render vs plain POV-Ray, CIEDE2000 mean $mean < 0.5" awk -v m="$mean" 'BEGIN { exit !(m < 0.5) }'
    check "stock materials, no rain: 99th percentile CIEDE2000 $p99 < 2 (max $max)" awk -v m="$p99" 'BEGIN { exit !(m < 2) }'
else
    not_ok "stock.pov renders without rain ($(tail -1 "$TMP/r1.log"))"
fi

# 2. With rain: the default scene's bow checks on the rain's light, and what else changed.
# Radiosity's samples differ between a scene with and without the rain's container, and
# ground fog in front of the rain adds light the rain does not dim (so the rain's effect
# on a pixel is not one grey factor there): these renders leave both out, to compare
# pixels one for one.
plain="Declare=Stock_No_Radiosity=1 Declare=Stock_No_Fog=1"
d_rain="$plain" d_dry="Declare=Stock_No_Rain=1 $plain"
# Anti-aliasing is off (AA=0): it decides from colour, so it would sample edges near the
# rain differently in the two renders.
if AA=0 DECLARES="$d_rain" "$ROOT/tests/lib/render.sh" "$scene" 160 120 >"$TMP/r2.log" 2>&1 &&
    AA=0 DECLARES="$d_rain" RAIN_ONLY=1 OUT="$TMP/rainonly" "$ROOT/tests/lib/render.sh" "$scene" 160 120 >"$TMP/r3.log" 2>&1 &&
    AA=0 DECLARES="$d_dry" OUT="$TMP/dry" "$ROOT/tests/lib/render.sh" "$scene" 160 120 >>"$TMP/r3.log" 2>&1; then
    w=$(AA=0 DECLARES="$d_rain" band_dir "$scene" 160 120)
    wn=$(AA=0 DECLARES="$d_dry" band_dir "$scene" 160 120)
    nb=$(csv_rows "$TABLES/bands.csv")
    "$BIN/bowcheck" "$w/iris_view.txt" "$w/rain.exr:0" "$w/rain.exr:$((nb / 2))" "$w/rain.exr:$((nb - 1))" >"$TMP/bow.txt"
    adopt "stock materials with rain: " "$TMP/bow.txt"
    read -r _ same _ leak _ rest < <("$BIN/rainsplit" "$wn/pass_scene.exr" "$w/pass_scene.exr" "$TMP/dry/stock.exr" \
        "$w/pass_scene.exr" "$OUT/stock.exr" "$TMP/rainonly/stock.exr" "$w/iris_view.txt")
    check "stock materials with rain: the $same pixels the rain does not reach are as without rain (largest change $leak < 0.001)" \
        awk -v l="$leak" -v n="$same" 'BEGIN { exit !(l != "" && l < 0.001 && n > 1000) }'
    check "stock materials with rain: away from the bows the image is the scene plus the rain's light (rest $rest < 0.002)" \
        awk -v r="$rest" 'BEGIN { exit !(r != "" && r < 0.002) }'
else
    not_ok "stock.pov renders with rain ($(tail -1 "$TMP/r2.log") $(tail -1 "$TMP/r3.log"))"
fi

# 3. A warm sun tints the rain as it tints a white card: the rain's colour under the warm
# sun, 15-30 deg from the antisolar point (inside the primary, away from the bows), is its
# colour under a white sun times the card's colour. (The rain under a white sun is not
# white there: geometric optics makes it bluish, B/R about 1.2 inside the primary; that
# is printed, and why the rain is compared with the tinted white-sun rain.) Colours are
# scaled to the same luminance before CIEDE2000, so only chromaticity is compared.
warm() { # DECLARE OUT: a rain-only render of warm_sun.pov
    DECLARES="$1" RAIN_ONLY=1 OUT="$2" "$ROOT/tests/lib/render.sh" "$ROOT/tests/scenes/warm_sun.pov" 160 120
}
if warm "" "$TMP/warm" >"$TMP/w.log" 2>&1 && warm "Declare=White_Sun=1" "$TMP/white" >>"$TMP/w.log" 2>&1; then
    w=$(DECLARES="" band_dir "$ROOT/tests/scenes/warm_sun.pov" 160 120)
    read -r rr rg rb < <(rain_rgb "$w/iris_view.txt" "$TMP/warm/warm_sun.exr")
    read -r wr wg wb < <(rain_rgb "$w/iris_view.txt" "$TMP/white/warm_sun.exr")
    # The card: the brightest pixels of the warm render's scene pass (nothing else is lit).
    read -r cr cg cb < <(oiiotool "$w/pass_scene.exr" --printstats 2>/dev/null | awk '/Stats Max/ { print $3, $4, $5 }')
    same_y rain "$rr" "$rg" "$rb"
    same_y tinted "$(awk -v a="$wr" -v c="$cr" 'BEGIN { print a * c }')" "$(awk -v a="$wg" -v c="$cg" 'BEGIN { print a * c }')" \
        "$(awk -v a="$wb" -v c="$cb" 'BEGIN { print a * c }')"
    same_y card "$cr" "$cg" "$cb"
    read -r _ de _ < <("$BIN/deltae" "$TMP/rain.exr" "$TMP/tinted.exr")
    read -r _ raw _ < <("$BIN/deltae" "$TMP/rain.exr" "$TMP/card.exr")
    echo "# warm sun: rain $rr $rg $rb, under a white sun $wr $wg $wb, white card $cr $cg $cb; rain vs card itself: CIEDE2000 $raw"
    check "warm sun: the rain away from the bows is the white-sun rain tinted by the card's colour: CIEDE2000 $de < 1" \
        awk -v d="$de" 'BEGIN { exit !(d != "" && d < 1) }'
else
    not_ok "warm_sun.pov renders ($(tail -1 "$TMP/w.log"))"
fi
tap_status
