#!/bin/bash
# render_pipeline.sh — POV-Ray integration tests of the whole pipeline at small sizes:
# the scene pass equals a plain render, the physics in the image, the rain recovered from
# a scene equals the rain rendered alone, packed = unpacked bands, make-style reuse of
# unchanged passes, reference images (idiff), and the driver's refusals.
. "$(dirname "$0")/../lib/lib.sh"
scratch
export TABLES=${TABLES:-$ROOT/build/tables} BIN BANDS="$TMP/bands" OUT="$TMP/out"
render() { "$ROOT/tests/lib/render.sh" "$@" >"$TMP/render.log" 2>&1; }
# pass_of WORK K: "image:channel" of band K, from the render's own bands.txt.
pass_of() { sed -n "$(($2 + 1))p" "$1/bands.txt"; }
nb=$(csv_rows "$TABLES/bands.csv")

# Colour round trip: a rain-free scene through make render's pipeline against one plain
# RGB POV-Ray render of the same file (both with anti-aliasing 0.3): the scene pass is the
# scene as written, so they must agree. CIEDE2000 per pixel on the linear EXRs.
if render "$ROOT/scenes/meadow.pov" 96 72 && "$ROOT/tests/lib/render_plain.sh" "$ROOT/scenes/meadow.pov" 96 72 "$TMP/plain.exr"; then
    read -r _ mean _ max _ _ _ p99 _ < <("$BIN/deltae" "$OUT/meadow.exr" "$TMP/plain.exr")
    check "colour round trip: mean CIEDE2000 $mean < 0.5" awk -v m="$mean" 'BEGIN { exit !(m != "" && m < 0.5) }'
    check "colour round trip: 99th percentile CIEDE2000 $p99 < 2 (max $max)" awk -v m="$p99" 'BEGIN { exit !(m != "" && m < 2) }'
else
    not_ok "colour round trip renders ($(tail -2 "$TMP/render.log"))"
fi
check "CIEDE2000 tool reproduces Sharma et al.'s pair 1 (2.0425)" test "$("$BIN/deltae" -)" = "2.0425"

# Physics in the image: the rain's light (rain.exr) of the default scene, bands 0, middle, last.
if AA=0 DECLARES="" render "$ROOT/tests/scenes/rainbow.pov" 160 120; then
    w=$(ls -d "$BANDS"/rainbow-*/160x120-fast-*)
    "$BIN/bowcheck" "$w/iris_view.txt" "$(pass_of "$w" 0)" "$(pass_of "$w" $((nb / 2)))" "$(pass_of "$w" $((nb - 1)))" \
        >"$TMP/bow.txt"
    adopt "" "$TMP/bow.txt"
else
    not_ok "rain-only render of rainbow.pov ($(tail -2 "$TMP/render.log"))"
fi

# The default scene (scenes/rainbow.pov) with its own tables (its sidecar: Marshall-Palmer
# rain under the sun's disc) passes the same bow checks, and with TONEMAP=filmic at EV=0
# no channel of its PNG is clipped on more than 0.1 % of the pixels.
if own=$("$BIN/iris" --make-tables "$ROOT/scenes/rainbow.pov" 15 "$ROOT/build" 2>"$TMP/own.log") &&
    TABLES=$own AA=0 TONEMAP=filmic OUT="$TMP/default" DECLARES="" render "$ROOT/scenes/rainbow.pov" 160 120; then
    w=$(TABLES=$own AA=0 DECLARES="" band_dir "$ROOT/scenes/rainbow.pov" 160 120)
    "$BIN/bowcheck" "$w/iris_view.txt" "$(pass_of "$w" 0)" "$(pass_of "$w" $((nb / 2)))" "$(pass_of "$w" $((nb - 1)))" \
        >"$TMP/bow_default.txt"
    adopt "default scene, $(csv_value "$own/bands.csv" 0 sizes) rain: " "$TMP/bow_default.txt"
    read -r _ _ _ _ _ _ _ _ _ _ clip _ < <("$BIN/deltae" --hue "$TMP/default/rainbow.exr" "$TMP/default/rainbow.png")
    check "default scene, TONEMAP=filmic: $clip % of the PNG's pixels have a clipped channel (< 0.1 %)" \
        awk -v c="$clip" 'BEGIN { exit !(c != "" && c < 0.1) }'
else
    not_ok "the default scene renders with its own tables ($(tail -1 "$TMP/own.log") $(tail -1 "$TMP/render.log"))"
fi

# Tone curves, on the same passes (only the compositor runs again) at EV=+3, where the
# bow's brightest bands pass white: TONEMAP=clip clips channels (a bright red turns
# yellow), filmic keeps each colourful pixel's CIELAB hue angle within 2 deg of the linear
# EXR's and clips no channel on more than 0.1 % of the pixels (deltae --hue).
for t in clip filmic; do
    AA=0 EV=3 TONEMAP=$t OUT="$TMP/tone-$t" DECLARES="" render "$ROOT/tests/scenes/rainbow.pov" 160 120
    read -r _ _ mean _ max _ _ n _ _ clip _ < <("$BIN/deltae" --hue "$TMP/tone-$t/rainbow.exr" "$TMP/tone-$t/rainbow.png")
    eval "h_$t=\$max c_$t=\$clip n_$t=\$n m_$t=\$mean"
done
check "TONEMAP=filmic at EV=+3: hues kept (mean $m_filmic, max $h_filmic deg over $n_filmic pixels), $c_filmic % clipped (< 0.1 %)" \
    awk -v h="$h_filmic" -v c="$c_filmic" 'BEGIN { exit !(h != "" && h < 2 && c < 0.1) }'
check "TONEMAP=clip at EV=+3 does shift them (max $h_clip deg, $c_clip % clipped): the check above can fail" \
    awk -v h="$h_clip" -v c="$c_clip" 'BEGIN { exit !(h > 5 && c > 1) }'

# The rain's light recovered from the scene (band pass minus scene pass, MODE=bands) equals
# the rain rendered alone, as the pipeline did before scenes rendered in RGB: the same
# scene with every Iris_Colour black (Iris_Rain_Only), whose base is black. Per band,
# within 1 % of that band's brightest rain; Alexander's dark band keeps its contrast.
if AA=0 MODE=bands DECLARES="" render "$ROOT/tests/scenes/rainbow.pov" 160 120 &&
    AA=0 MODE=bands DECLARES="Declare=Iris_Rain_Only=1" render "$ROOT/tests/scenes/rainbow.pov" 160 120; then
    rec=$(AA=0 MODE=bands DECLARES="" band_dir "$ROOT/tests/scenes/rainbow.pov" 160 120)
    dir=$(AA=0 MODE=bands DECLARES="Declare=Iris_Rain_Only=1" band_dir "$ROOT/tests/scenes/rainbow.pov" 160 120)
    worst=$("$BIN/bandcmp" "$rec/rain.exr" "$dir/rain.exr" | awk '$1 == "worst" { print $3 }')
    check "rain recovered from the scene = rain rendered alone: worst band off by $worst of its peak (< 1 %)" \
        awk -v w="$worst" 'BEGIN { exit !(w != "" && w < 0.01) }'
    "$BIN/bowcheck" "$rec/iris_view.txt" "$(pass_of "$rec" 0)" "$(pass_of "$rec" $((nb / 2)))" "$(pass_of "$rec" $((nb - 1)))" >"$TMP/bow_rec.txt"
    cp "$rec/iris_view.txt" "$dir/iris_view.txt"
    "$BIN/bowcheck" "$dir/iris_view.txt" "$(pass_of "$dir" 0)" "$(pass_of "$dir" $((nb / 2)))" "$(pass_of "$dir" $((nb - 1)))" >"$TMP/bow_dir.txt"
    # contrast: dark band over inside the primary, from bowcheck's line "...(33-39): A < B"
    contrast() { sed -n 's/.*dark band.*(33-39): \([0-9.e+-]*\) < \([0-9.e+-]*\).*/\1 \2/p' "$1" | awk '{ printf "%.4f", $1 / $2 }'; }
    c_rec=$(contrast "$TMP/bow_rec.txt") c_dir=$(contrast "$TMP/bow_dir.txt")
    check "Alexander's dark band: contrast $c_rec recovered, $c_dir rendered alone (within 1 %)" \
        awk -v a="$c_rec" -v b="$c_dir" 'BEGIN { exit !(a != "" && b > 0 && a / b > 0.99 && a / b < 1.01) }'
else
    not_ok "MODE=bands renders of rainbow.pov, with and without its scene ($(tail -2 "$TMP/render.log"))"
fi

# Packed (3 bands per render) and unpacked bands agree: iris.inc samples media at fixed
# points, so a band's value must not depend on the bands sharing its render: the only
# differences allowed are float rounding (the band scales are divided by a different
# maximum) flipping a half-float value by one step, which is 4.9e-4 just below 1. idiff
# fails any pixel off by more than that.
if AA=0 MODE=bands PACK=3 render "$ROOT/tests/scenes/rainbow.pov" 80 60 && AA=0 MODE=bands PACK=1 render "$ROOT/tests/scenes/rainbow.pov" 80 60; then
    p3=$(ls -d "$BANDS"/rainbow-*/80x60-bands-pack3-*) p1=$(ls -d "$BANDS"/rainbow-*/80x60-bands-pack1-*)
    # Each mode's bands gathered into one image, band k in channel k (one oiiotool run
    # each: OpenImageIO takes half a second to start).
    gather() { # WORK OUT
        local args=() k c
        for ((k = 0; k < nb; k++)); do
            c=$(pass_of "$1" $k)
            args+=("${c%:*}" --ch "b$k=${c##*:}")
            [ $k -eq 0 ] || args+=(--chappend)
        done
        oiiotool "${args[@]}" -o "$2"
    }
    if gather "$p3" "$TMP/p3.exr" && gather "$p1" "$TMP/p1.exr"; then
        n=$(oiiotool "$TMP/p3.exr" --printinfo 2>/dev/null | grep -o '[0-9]* channel' | cut -d' ' -f1)
        agree() { [ "$n" = "$nb" ] && images_within "$TMP/p3.exr" "$TMP/p1.exr" -fail 4.9e-4; }
        check "packed and unpacked renders agree in all $nb bands (idiff of $n-channel images, -fail 4.9e-4)" agree
    else
        not_ok "packed and unpacked bands gathered into one image each"
    fi
else
    not_ok "packed and unpacked renders ($(tail -2 "$TMP/render.log"))"
fi

# Only what changed is rendered again.
AA=0 MODE=bands PACK=3 REPORT="$TMP/again.json" render "$ROOT/tests/scenes/rainbow.pov" 80 60
check "nothing changed: no pass rendered again ($(to_render "$TMP/again.json") to render)" test "$(to_render "$TMP/again.json")" = 0
rm "$p3/pass_002.exr"
AA=0 MODE=bands PACK=3 REPORT="$TMP/removed.json" render "$ROOT/tests/scenes/rainbow.pov" 80 60
check "one pass removed: only it is rendered again ($(stale_passes "$TMP/removed.json"))" test "$(stale_passes "$TMP/removed.json")" = bands_7-9

# Reference images (tests/ref, made by tests/tools/update_refs.sh): the composite (linear EXR)
# must be within 0.01 of the reference on all but 0.5 % of the pixels, and within 0.002
# on all but 5 % (two idiff runs).
for ref in "$ROOT"/tests/ref/*.exr; do
    name=$(basename "$ref" .exr)
    scene=${name%_*}
    size=${name##*_}
    own=$("$BIN/iris" --make-tables "$(scene_path "$scene")" 15 "$ROOT/build" 2>/dev/null) # sidecar scenes
    if TABLES=${own:-$TABLES} AA=0 render "$(scene_path "$scene")" "${size%x*}" "${size#*x}"; then
        if images_within "$ref" "$OUT/$scene.exr" -fail 0.01 -failpercent 0.5 &&
            images_within "$ref" "$OUT/$scene.exr" -fail 0.002 -failpercent 5; then
            ok "$scene at $size matches tests/ref/$name.exr (idiff)"
        else
            not_ok "$scene at $size matches tests/ref/$name.exr: $(idiff "$ref" "$OUT/$scene.exr" | grep -E 'Max error|over' | tr '\n' ' ')"
        fi
    else
        not_ok "render $scene for its reference ($(tail -2 "$TMP/render.log"))"
    fi
done

# A scene anywhere on disk, with its own include beside it; the EXR names its colorimetry.
mkdir -p "$TMP/elsewhere"
printf '#declare My_Green = rgb <0.2, 0.5, 0.2>;\n' >"$TMP/elsewhere/mine.inc"
sed 's/rgb <0.3, 0.7, 0.35>/My_Green/; s/#include "iris.inc"/#include "iris.inc"\n#include "mine.inc"/' \
    "$ROOT/scenes/meadow.pov" >"$TMP/elsewhere/own.pov"
check "a user's scene outside the project renders (own.pov in $TMP/elsewhere)" \
    bash -c "AA=0 '$ROOT/tests/lib/render.sh' '$TMP/elsewhere/own.pov' 32 24 >/dev/null 2>&1 && test -s '$OUT/own.png'"
check "the EXR carries bands, CMF and illuminant as attributes" \
    bash -c "iinfo -v '$OUT/own.exr' | grep -q 'iris:bands_nm: \"400,415' && iinfo -v '$OUT/own.exr' | grep -q 'iris:illuminant: \"CIE D65' && iinfo -v '$OUT/own.exr' | grep -q 'iris:cmf'"

# The driver refuses bad input before rendering anything.
refuse_render() {
    what=$1; shift
    if "$ROOT/tests/lib/render.sh" "$@" >"$TMP/stdout" 2>"$TMP/stderr"; then
        not_ok "render.sh refuses $what (it succeeded)"
    else
        check "render.sh refuses $what: $(head -1 "$TMP/stderr")" grep -q '^render: ' "$TMP/stderr"
    fi
}
refuse_render "a scene that does not exist" "$TMP/none.pov" 80 60
refuse_render "a width that is not a number" "$ROOT/tests/scenes/rainbow.pov" wide 60
printf '#version 3.7;\n#include "iris.inc"\nsphere { 0 1 pigment { Iris_Colour(rgb 1) }\n' >"$TMP/broken.pov"
refuse_render "a scene that does not parse" "$TMP/broken.pov" 40 30
check "no image is written for a scene that does not parse" test ! -e "$OUT/broken.png" -a ! -e "$OUT/broken.exr"
tap_status
