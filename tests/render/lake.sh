#!/bin/bash
# lake.sh — Iris_Water (tests/scenes/lake.pov): the bow seen in the water at its true
# angle, measured with the mirrored ray, for an eye 2 m and 60 m above the water; the
# reflection rainbow's centre, radius and brightness against the water's Fresnel
# reflectance; and the one eye the rain is lit for. Each pixel's angle comes from POV-Ray
# itself: calibration renders of the same camera whose sky codes it (Calib=1..3).
. "$(dirname "$0")/../lib/lib.sh"
scratch
export BIN BANDS="$TMP/bands" OUT="$TMP/out"
TABLES=${TABLES:-$ROOT/build/tables}
SCENE="$ROOT/tests/scenes/lake.pov"
nb=$(csv_rows "$TABLES/bands.csv")
mid=$((nb / 2))
S=240 # pixels across the fisheye

render_lake() { # HEIGHT [DECLARE]: the fast render; prints its pass folder
    d="Declare=Eye_Height=$1${2:+ $2}"
    AA=0 DECLARES="$d" render_dir "$TMP/render$1.log" "$SCENE" $S $S
}
calib() { # HEIGHT C OUT
    AA=0 DECLARES="Declare=Eye_Height=$1 Declare=Calib=$2" "$ROOT/tests/lib/render_plain.sh" "$SCENE" $S $S "$3" >/dev/null 2>&1
}
profile() { "$BIN/bowcheck" --alpha-profile "$@" | awk -F, 'NR > 1 { print $1, $2 }'; }

# The bow in the water: its outer edge, against the angle of the ray the water reflects,
# where the table has it.
for h in 2 60; do
    # Calib=1 codes every ray's angle, reflected rays after their reflection; Calib=4 is 1
    # on the water's pixels: their product leaves the water's (the others at 0 deg).
    if w=$(render_lake $h) && calib $h 1 "$TMP/c1all_$h.exr" && calib $h 4 "$TMP/c4_$h.exr" &&
        oiiotool "$TMP/c1all_$h.exr" "$TMP/c4_$h.exr" --mul -o "$TMP/c1_$h.exr"; then
        for k in 0 $mid $((nb - 1)); do
            img=$(profile "$TMP/c1_$h.exr" "$w/rain.exr:$k" | edge)
            tab=$(table_profile $k | edge)
            check "eye $h m above the water: band $((k + 1))'s bow in the water ends at $img deg from the antisolar point along the mirrored ray, the table's at $tab deg (within 0.25 deg)" \
                within "$img" "$tab" 0.25
        done
        [ $h = 2 ] && w2=$w
    else
        not_ok "lake.pov renders with the eye $h m above the water ($(tail -1 "$TMP/render$h.log"))"
    fi
done

# The reflection rainbow alone: the pipeline's rain minus the sun's (the compositor on the
# same passes without the water's grey pass).
if [ -n "${w2:-}" ] && calib 2 2 "$TMP/c2.exr" && calib 2 3 "$TMP/c3.exr" &&
    "$BIN/compositor" --quiet --bands "$TABLES/bands.csv" --compose "$TABLES/compose.csv" --scene "$w2/pass_scene.exr" \
        --grey "$w2/pass_grey.exr" --droplet "$TABLES/droplet.csv" --rain-out "$TMP/sun_rain.exr" &&
    oiiotool "$w2/rain.exr" "$TMP/sun_rain.exr" --sub -o "$TMP/water_rain.exr"; then
    # Its radius (the outer edge, as above) in five sectors around the mirrored antisolar
    # point (azimuth from up): r(phi) = R + a cos phi + b sin phi, (a, b) how far its
    # centre is from that point.
    for az in -60 -30 0 30 60; do
        echo "$az $(profile "$TMP/c2.exr" "$TMP/water_rain.exr:$mid" 1 $((az - 12)) $((az + 12)) | edge)"
    done >"$TMP/sectors.txt"
    tab=$(table_profile $mid | edge)
    read -r R off < <(awk '{ f = $1 * atan2(1, 1) / 45; c = cos(f); s = sin(f); r = $2
            n++; Sc += c; Ss += s; Scc += c * c; Sss += s * s; Scs += c * s; Sr += r; Src += r * c; Srs += r * s }
        END { # normal equations of r = R + a c + b s, by Cramer
            m11 = n; m12 = Sc; m13 = Ss; m22 = Scc; m23 = Scs; m33 = Sss
            det = m11 * (m22 * m33 - m23 * m23) - m12 * (m12 * m33 - m23 * m13) + m13 * (m12 * m23 - m22 * m13)
            R = (Sr * (m22 * m33 - m23 * m23) - m12 * (Src * m33 - m23 * Srs) + m13 * (Src * m23 - m22 * Srs)) / det
            a = (m11 * (Src * m33 - m23 * Srs) - Sr * (m12 * m33 - m23 * m13) + m13 * (m12 * Srs - Src * m13)) / det
            b = (m11 * (m22 * Srs - Src * m23) - m12 * (m12 * Srs - Src * m13) + Sr * (m12 * m23 - m22 * m13)) / det
            printf "%.3f %.3f\n", R, sqrt(a * a + b * b) }' "$TMP/sectors.txt")
    echo "# reflection rainbow, band $((mid + 1)) ($(csv_value "$TABLES/bands.csv" $mid lambda_nm) nm), outer edge by sector (azimuth deg, radius deg): $(tr '\n' ';' <"$TMP/sectors.txt")"
    check "reflection rainbow: its centre is $off deg from the mirrored antisolar point (within 0.5 deg)" \
        awk -v o="$off" 'BEGIN { exit !(o != "" && o < 0.5) }'
    check "reflection rainbow: its radius (outer edge) at $(csv_value "$TABLES/bands.csv" $mid lambda_nm) nm is $R deg (42 +- 0.5; the table's $tab)" \
        within "$R" 42 0.5
    # Its brightness against the direct bow's, both seen through the same 400 m of rain:
    # the water's unpolarized Fresnel reflectance at the sun's incidence, computed here
    # from the band's index (bands.csv) independently of Iris.
    read -r _ pw < <(profile "$TMP/c2.exr" "$TMP/water_rain.exr:$mid" | bow_peak)
    read -r _ pd < <(profile "$TMP/c3.exr" "$TMP/sun_rain.exr:$mid" | bow_peak)
    n=$(csv_value "$TABLES/bands.csv" $mid n)
    fres=$(awk -v n="$n" 'BEGIN { ci = 0.36 / sqrt(1 + 0.36 * 0.36); si = sqrt(1 - ci * ci); ct = sqrt(1 - si * si / (n * n))
        rs = ((ci - n * ct) / (ci + n * ct)) ^ 2; rp = ((n * ci - ct) / (n * ci + ct)) ^ 2; printf "%.5f", (rs + rp) / 2 }')
    ratio=$(awk -v a="$pw" -v b="$pd" 'BEGIN { printf "%.5f", (b > 0 ? a / b : 0) }')
    check "reflection rainbow: its peak is $ratio of the direct bow's, the water's reflectance at the sun's incidence $fres (within 10 %)" \
        awk -v r="$ratio" -v f="$fres" 'BEGIN { exit !(r > 0.9 * f && r < 1.1 * f) }'
else
    not_ok "the reflection rainbow's images ($(tail -1 "$TMP/render2.log"))"
fi

# The reference: MODE=bands (POV-Ray computes each band, with a second set of band passes
# for the water's light) against the fast path, sampled alike (FOOTPRINT=df3, as
# tests/render/fast_path.sh does), under the sun's 0.53 deg disc (a point sun's caustic is a step
# finer than these fisheye pixels), band by band, in the rain's profile around
# the antisolar point (direct rays, Calib=3) and along the mirrored ray (the water's
# pixels, Calib=1 on the water): within 1 % of the bow's peak.
band_worst() { # ALPHA FAST BANDS: "band worst" over the bands, the largest profile difference / B's peak
    "$BIN/bowcheck" --worst-band --alpha-profile "$1" "$2" "$3" 20 60
}
C=120 # pixels across, for this comparison
ok_modes=1
"$BIN/tablegen" --quiet --sun-deg 0.53 --out "$TMP/disc" || ok_modes=0
for mode in fast bands; do
    TABLES=$TMP/disc AA=0 MODE=$mode FOOTPRINT=df3 DECLARES="Declare=Eye_Height=2" OUT="$TMP/out-$mode" \
        "$ROOT/tests/lib/render.sh" "$SCENE" $C $C >"$TMP/$mode.log" 2>&1 || { ok_modes=0; not_ok "lake.pov renders in MODE=$mode ($(tail -1 "$TMP/$mode.log"))"; }
done
if [ $ok_modes = 1 ] && S=$C TABLES=$TMP/disc calib 2 3 "$TMP/m3.exr" && S=$C TABLES=$TMP/disc calib 2 1 "$TMP/m1.exr" &&
    S=$C TABLES=$TMP/disc calib 2 4 "$TMP/m4.exr" &&
    oiiotool "$TMP/m1.exr" "$TMP/m4.exr" --mul -o "$TMP/m1w.exr"; then
    wf=$(TABLES=$TMP/disc AA=0 MODE=fast DECLARES="Declare=Eye_Height=2" band_dir "$SCENE" $C $C)
    wb=$(TABLES=$TMP/disc AA=0 MODE=bands DECLARES="Declare=Eye_Height=2" band_dir "$SCENE" $C $C)
    for c in "m3.exr|directly" "m1w.exr|in the water"; do
        read -r at worst < <(band_worst "$TMP/${c%|*}" "$wf/rain.exr" "$wb/rain.exr")
        check "lake, fast vs MODE=bands, the rain seen ${c#*|}: every band's profile within 1 % of its peak (worst: band $at, $worst)" \
            awk -v w="$worst" 'BEGIN { exit !(w < 0.01) }'
    done
fi

# One eye: rain lit for an eye away from the camera's is warned of, naming both points;
# Iris_Eye (the camera's) is not. POV-Ray says so while it parses: a plain render at a
# stamp's size is enough.
if AA=0 DECLARES="Declare=Eye_Height=2 Declare=Wrong_Eye=1" "$ROOT/tests/lib/render_plain.sh" "$SCENE" 16 16 "$TMP/eye.exr" >/dev/null 2>&1 &&
    AA=0 DECLARES="Declare=Eye_Height=2" "$ROOT/tests/lib/render_plain.sh" "$SCENE" 16 16 "$TMP/eye0.exr" >/dev/null 2>&1; then
    # POV-Ray wraps its messages at 80 columns: joined first.
    said=$(tr '\n' ' ' <"$TMP/eye.exr.log" | sed 's/  */ /g' | grep -o 'the rain is lit for an eye at <[^>]*> but Iris_Camera is at <[^>]*>' | head -1)
    check "an eye 10 m from the camera is warned of, naming both points: $said" \
        test "$said" = "the rain is lit for an eye at <10.000, 2.000, 0.000> but Iris_Camera is at <0.000, 2.000, 0.000>"
    check "the rain lit for the camera's eye (Iris_Eye) is not warned of" bash -c "! grep -q 'the rain is lit for an eye' '$TMP/eye0.exr.log'"
else
    not_ok "lake.pov renders with Wrong_Eye=1 ($(tail -1 "$TMP/eye.exr.log"))"
fi
tap_status
