#!/bin/bash
# spheroid_render.sh — flattened raindrops rendered: tables of spheroids of axis ratio 0.95
# under a sun 2 deg high (tablegen --shape spheroid), rain all round the eye seen by an
# upright camera on the antisolar point (cameras.pov Cam=4). Every pixel's angle from the
# antisolar point and its azimuth round it come from POV-Ray itself (Calib=2).
#   1. The fast path follows phi (the grey pass's phi variant): the primary's top stands
#      5.4 +- 0.3 deg inside its sides in red light, as a 2-D trace through the drop's
#      vertical section puts it (tests/unit/test_spheroid.c), and every band's top and sides
#      where the tables' own slices put them.
#   2. MODE=bands (2-D df3 maps) against the fast path, sampled alike, sector by sector.
#   3. The water's light and the polarizer with such drops: the phi passes of both lights,
#      and no warning of unknown phi.
#   4. An animation whose sun rises: each frame's tables for its own sun.
#   5. scenes/twinned.pov: two primaries at the top, one at the sides.
. "$(dirname "$0")/../lib/lib.sh"
scratch
export BIN BANDS="$TMP/bands"
S="$ROOT/tests/scenes/cameras.pov"
OB="$ROOT/tests/scenes/oblate.pov"   # cameras.pov's rain with oblate.tables: spheroids of 0.95
CAM="Declare=Cam=4 Declare=Sun_Elev=2"

# The scene's tables follow its sun: iris reads it off the scene (2 deg at clock 0); no
# TABLES, so that iris makes the scene's own set (in build/, kept as make render keeps it).
T=$(env -u TABLES AA=0 DECLARES="Declare=Cam=4" "$ROOT/tests/lib/render.sh" --explain "$OB" 480 480 2>"$TMP/explain.log" | sed -n 's/^tables //p')
check "the scene's own sun sets its tables of spheroids: $(basename "${T:-none}") ($(grep -o 'tables for the scene.*' "$TMP/explain.log"))" \
    bash -c "[ -s '$T/droplet_phi.csv' ] && grep -q 'Iris__Tables_Sun_Elevation_Deg = 2;' '$T/iris_bands.inc' && grep -q \"tables for the scene's sun 2.0 deg high\" '$TMP/explain.log'"
[ -s "$T/bands.csv" ] || { tap_status; exit; }
nb=$(csv_rows "$T/bands.csv")

# peak: the primary's peak (30-46 deg) in "alpha,value" lines, by a parabola through the
# brightest bin and its neighbours
peak() {
    awk -F, '$1 > 30 && $1 < 46 { a[++n] = $1; v[n] = $2 }
        END { b = 1; for (i = 1; i <= n; i++) if (v[i] > v[b]) b = i
              d = v[b - 1] - 2 * v[b] + v[b + 1]; o = d < 0 ? 0.5 * (v[b - 1] - v[b + 1]) / d : 0
              printf "%.3f\n", a[b] + o * (a[b + 1] - a[b]) }'
}
# table_peak K PHI_LO PHI_HI [TABLES]: the primary's peak in band K of droplet_phi.csv, over
# the slices from PHI_LO to PHI_HI deg (their mean)
table_peak() {
    local T=${4:-$T}
    lam=$(csv_value "$T/bands.csv" "$1" lambda_nm)
    awk -F, -v l="$lam" -v lo="$2" -v hi="$3" 'NR > 1 && $1 == l && $2 >= lo && $3 <= hi {
            a = 180 - 0.5 * ($4 + $5); if (!(a in s)) o[++n] = a; s[a] += $6 }
        END { for (i = n; i >= 1; i--) printf "%.4f,%.6g\n", o[i], s[o[i]] }' "$T/droplet_phi.csv" | peak
}
# profile RAIN K AZ_LO AZ_HI [CALIB]: band K's light against alpha within that azimuth sector
profile() { "$BIN/bowcheck" --alpha-profile "${5:-$TMP/calib.exr}:0" "$1:$2" 1 "$3" "$4" | tail -n +2; }

# 1. The fast path, 0.25 deg a pixel.
AA=0 DECLARES="$CAM Declare=Calib=2" TABLES="$T" "$ROOT/tests/lib/render_plain.sh" "$S" 480 480 "$TMP/calib.exr" >"$TMP/calib.log" 2>&1 ||
    not_ok "the calibration render ($(tail -1 "$TMP/calib.log"))"
if env -u TABLES AA=0 RAIN_ONLY=1 RAIN_OUT=1 OUT="$TMP/out" DECLARES="Declare=Cam=4" \
    "$ROOT/tests/lib/render.sh" "$OB" 480 480 >"$TMP/fast.log" 2>&1; then
    dir=$(ls -d "$BANDS"/oblate-*/480x480-fast-*)
    check "the fast path renders the grey pass's phi variant (pass_grey_phi.exr) and composites with it" \
        bash -c "[ -s '$dir/pass_grey_phi.exr' ] && grep -q -- '--grey-phi=$dir/pass_grey_phi.exr' '$dir/composite.rec'"
    check_log "$TMP/fast.log" "no warning: the rain's phi is known everywhere it matters" \
        bash -c "! grep -q 'warn' '$TMP/fast.log'"
    # The compositor again, as the record has it, its outputs elsewhere: --droplet-phi naming
    # the tables' droplet_phi.csv (its default, beside --bands) gives the same rain; naming
    # no file, it stops and names it.
    mapfile -t argv < <(sed -n 's/^key arg //p' "$dir/composite.rec" | grep -v '^--\(reads\|png\|exr\|rain-out\)=')
    "${argv[@]}" --exr="$TMP/dphi.exr" --rain-out="$TMP/dphi_rain.exr" --droplet-phi="$T/droplet_phi.csv" >"$TMP/dphi.log" 2>&1
    check_log "$TMP/dphi.log" "the compositor with --droplet-phi naming the tables' own: the same rain, bit for bit" \
        bash -c "idiff -fail 0 -failpercent 0 '$TMP/dphi_rain.exr' '$dir/rain.exr' >/dev/null"
    "${argv[@]}" --exr="$TMP/dphi2.exr" --droplet-phi="$TMP/nothing.csv" >"$TMP/dphi2.log" 2>&1
    rc=$?
    check_log "$TMP/dphi2.log" "... and naming no file: exit 2 ($rc), the file named, no image" \
        bash -c "[ $rc -eq 2 ] && grep -q 'nothing.csv' '$TMP/dphi2.log' && ! test -e '$TMP/dphi2.exr'"
    for k in 0 $((nb / 2)) $((nb - 1)); do
        top=$(profile "$dir/rain.exr" $k -5 5 | peak)
        left=$(profile "$dir/rain.exr" $k 85 95 | peak) right=$(profile "$dir/rain.exr" $k -95 -85 | peak)
        t_top=$(table_peak $k 0 5) t_side=$(table_peak $k 85 90)
        lam=$(csv_value "$T/bands.csv" $k lambda_nm)
        shift=$(awk -v t="$top" -v l="$left" -v r="$right" 'BEGIN { printf "%.3f", 0.5 * (l + r) - t }')
        check "band $lam nm: the primary's top at $top deg, its sides at $left and $right deg ($shift deg inside); the tables' slices put them at $t_top and $t_side deg (each within 0.1 deg)" \
            awk -v t="$top" -v l="$left" -v r="$right" -v a="$t_top" -v b="$t_side" \
            'function ok(x, y) { return x - y < 0.1 && y - x < 0.1 } BEGIN { exit !(ok(t, a) && ok(l, b) && ok(r, b)) }'
        [ $k = $((nb - 1)) ] &&
            check "red light ($lam nm): the primary's top $shift deg inside its sides (5.4 +- 0.3 deg)" \
                awk -v s="$shift" 'BEGIN { exit !(s > 5.1 && s < 5.7) }'
    done
else
    not_ok "the fast path renders spheroidal drops ($(tail -1 "$TMP/fast.log"))"
fi

# 2. MODE=bands against the fast path read as the df3 maps are (FOOTPRINT=df3, 3x3
# sub-pixels), each band's profile in each sector within 1 % of its peak.
ok=1
for mode in fast bands; do
    MODE=$mode FOOTPRINT=df3 SS=3 AA=0 RAIN_ONLY=1 RAIN_OUT=1 TABLES="$T" OUT="$TMP/o-$mode" BANDS="$TMP/b3" \
        DECLARES="$CAM" "$ROOT/tests/lib/render.sh" "$S" 160 160 >"$TMP/m-$mode.log" 2>&1 &&
        cp "$(ls -d "$TMP"/b3/cameras-*/160x160-$mode-*)/rain.exr" "$TMP/m-$mode.exr" || ok=0
done
if [ $ok = 1 ] && AA=0 DECLARES="$CAM Declare=Calib=2" TABLES="$T" "$ROOT/tests/lib/render_plain.sh" "$S" 160 160 \
    "$TMP/calib160.exr" >/dev/null 2>&1; then
    check "MODE=bands reads no mean over phi: no warning" bash -c "! grep -q 'warn' '$TMP/m-bands.log'"
    for sector in "top -5 5" "left 85 95" "right -95 -85" "bottom 170 180" "oblique 40 50"; do
        set -- $sector
        read -r at worst < <("$BIN/bowcheck" --worst-band --alpha-profile "$TMP/calib160.exr:0" --az 1 "$2" "$3" \
            "$TMP/m-fast.exr" "$TMP/m-bands.exr" 30 56)
        check "the bows' $1 (azimuth $2..$3 deg): fast vs MODE=bands, every band within 1 % of its peak (worst: band $at, $worst)" \
            awk -v w="$worst" 'BEGIN { exit !(w < 0.01) }'
    done
else
    not_ok "the fast path and MODE=bands render spheroidal drops ($(tail -1 "$TMP/m-bands.log"))"
fi

# 3. The water's light (a lake: the rain seen in the water and lit from below) and a
# polarizer: each light's phi pass, no warning.
if AA=0 TABLES="$T" OUT="$TMP/lake" POLARIZER=0 "$ROOT/tests/lib/render.sh" "$ROOT/scenes/lake.pov" 160 120 \
    >"$TMP/lake.log" 2>&1; then
    dir=$(ls -d "$BANDS"/lake-*/160x120-fast-*)
    check "a lake through a polarizer: the phi passes of the sun's light and the water's" \
        bash -c "[ -s '$dir/pass_grey_phi.exr' ] && [ -s '$dir/pass_grey_phi_water.exr' ]"
    check_log "$TMP/lake.log" "a lake through a polarizer: no warning but that the tables (for a sun 2 deg high) are not for the lake's sun" \
        bash -c "[ \$(grep -c 'warn' '$TMP/lake.log') = 1 ] && grep -q 'warning: the scene.s sun is .* but the tables of drops that are not spheres' '$TMP/lake.log'"
else
    not_ok "a lake renders with spheroidal drops ($(tail -1 "$TMP/lake.log"))"
fi
# 4. An animation whose sun rises (2 deg to 6 deg): each frame's tables for its own sun, and
# each frame's bow top where its own tables put it.
k=$((nb / 2))
if env -u TABLES FRAMES=1-2 AA=0 RAIN_ONLY=1 RAIN_OUT=1 OUT="$TMP/anim" DECLARES="Declare=Cam=4" \
    "$ROOT/tests/lib/render.sh" "$OB" 240 240 >"$TMP/anim.log" 2>&1; then
    check "the sun rising over 2 frames: tables for 2.0 and 6.0 deg ($(grep -o 'tables for the scene.*' "$TMP/anim.log"))" \
        grep -q "tables for the scene's sun from 2.0 to 6.0 deg high" "$TMP/anim.log"
    tops=""
    for f in 1 2; do
        e=$((2 + 4 * (f - 1)))
        fd=$(ls -d "$BANDS"/oblate-*/240x240-fast-*/frame_000$f)
        ft=$(readlink -f "$fd/in/tables")
        AA=0 DECLARES="Declare=Cam=4 Declare=Sun_Elev=$e Declare=Calib=2" TABLES="$ft" "$ROOT/tests/lib/render_plain.sh" \
            "$S" 240 240 "$TMP/calib-$f.exr" >/dev/null 2>&1
        top=$(profile "$fd/rain.exr" $k -5 5 "$TMP/calib-$f.exr" | peak) want=$(table_peak $k 0 5 "$ft")
        tops="$tops $top"
        check "frame $f: the sun $e deg high, tables $(basename "$ft"): the primary's top at $top deg, its tables' at $want deg (within 0.15 deg)" \
            awk -v a="$top" -v b="$want" -v e="$e" -v t="$ft" 'BEGIN { exit !(a - b < 0.15 && b - a < 0.15 && t ~ ("sun" e ".0$")) }'
    done
else
    not_ok "an animation of spheroidal drops renders ($(tail -1 "$TMP/anim.log"))"
fi
# 5. scenes/twinned.pov (its own tables: spheres and 0.55 mm drops flattened to 0.978, half
# each, for its sun 3 deg high), the rain alone, 0.175 deg a pixel: two primaries at the
# top, separated by at least twice their width, one down each side.
# peaks LO HI: the peaks of "alpha,value" lines whose prominence (height above the higher of
# the troughs either side) is over 30 % of their value: "n=N A1 W1 A2 W2 ...", each one's
# alpha and full width at half its prominence
peaks() {
    awk -F, -v LO="$1" -v HI="$2" '
$1 > LO && $1 < HI { a[++n] = $1; v[n] = $2 }
END {
    m = 0
    for (i = 2; i < n; i++) {
        if (!(v[i] > v[i - 1] && v[i] >= v[i + 1])) continue
        l = v[i]; for (j = i - 1; j >= 1 && v[j] <= v[i]; j--) if (v[j] < l) l = v[j]
        r = v[i]; for (j = i + 1; j <= n && v[j] <= v[i]; j++) if (v[j] < r) r = v[j]
        base = l > r ? l : r
        if (v[i] - base < 0.3 * v[i]) continue
        half = base + 0.5 * (v[i] - base)
        for (j = i; j > 1 && v[j - 1] > half; j--) ; x0 = a[j - 1] + (half - v[j - 1]) / (v[j] - v[j - 1]) * (a[j] - a[j - 1])
        for (j = i; j < n && v[j + 1] > half; j++) ; x1 = a[j] + (v[j] - half) / (v[j] - v[j + 1]) * (a[j + 1] - a[j])
        m++; out = out sprintf(" %.3f %.3f", a[i], x1 - x0)
    }
    printf "n=%d%s\n", m, out
}
'
}
if env -u TABLES AA=0 RAIN_ONLY=1 OUT="$TMP/twin" DECLARES="" \
    "$ROOT/tests/lib/render.sh" "$ROOT/scenes/twinned.pov" 640 480 >"$TMP/twin.log" 2>&1; then
    view=$(ls "$BANDS"/twinned-*/640x480-fast-*/iris_view.txt)
    top=$("$BIN/bowcheck" --profile "$view" "$TMP/twin/twinned.exr:1" -4 4 | tail -n +2 | peaks 35 44)
    check "twinned.pov's top (azimuth -4..4 deg): two primaries ($top: alpha and width, deg), at least twice the wider's width apart" \
        awk -v t="$top" 'BEGIN { split(t, f, " "); w = f[3] > f[5] ? f[3] : f[5]
            exit !(f[1] == "n=2" && f[4] - f[2] >= 2 * w && w > 0) }'
    for side in "left -80 -70" "right 70 80"; do
        set -- $side
        one=$("$BIN/bowcheck" --profile "$view" "$TMP/twin/twinned.exr:1" "$2" "$3" | tail -n +2 | peaks 35 44)
        check "twinned.pov's $1 side (azimuth $2..$3 deg): one primary ($one), at the spheres' angle (41-42.3 deg)" \
            awk -v t="$one" 'BEGIN { split(t, f, " "); exit !(f[1] == "n=1" && f[2] > 41 && f[2] < 42.3) }'
    done
    check_log "$TMP/twin.log" "twinned.pov renders without a warning" bash -c "! grep -q warn '$TMP/twin.log'"
else
    not_ok "scenes/twinned.pov renders ($(tail -1 "$TMP/twin.log"))"
fi
tap_status
