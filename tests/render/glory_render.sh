#!/bin/bash
# glory_render.sh — a glory through the whole pipeline (tests/scenes/glory.pov, 10 um
# drops with fine bins at 168-180 deg): in the rendered image the first two rings stand
# where the table has them, in every third band, with the fast path's angles measured from
# the fine range (the grey pass's reference angle), and the fast path agrees with
# MODE=bands. Each pixel's angle comes from POV-Ray itself (a calibration render, Calib=1).
. "$(dirname "$0")/../lib/lib.sh"
scratch
export BIN BANDS="$TMP/bands" OUT="$TMP/out"
# The scene's own table set (its sidecar tests/scenes/glory.tables), not make test's default.
export TABLES=
SCENE="$ROOT/tests/scenes/glory.pov"
W=200 H=150
rings() { # "alpha value" lines: the first two local maxima beyond 0.6 deg, parabola-refined
    awk '{ a[NR] = $1; v[NR] = $2 }
        END { for (i = 2; i < NR && n < 2; i++) if (a[i] > 0.6 && v[i] > v[i - 1] && v[i] >= v[i + 1]) {
                  d = v[i - 1] - 2 * v[i] + v[i + 1]
                  printf "%.3f ", a[i] + (d != 0 ? 0.5 * (a[i + 1] - a[i]) * (v[i - 1] - v[i + 1]) / d : 0); n++ } }'
}
if AA=0 RAIN_ONLY=1 "$ROOT/tests/lib/render.sh" "$SCENE" $W $H >"$TMP/fast.log" 2>&1 &&
    AA=0 DECLARES="Declare=Calib=1" "$ROOT/tests/lib/render_plain.sh" "$SCENE" $W $H "$TMP/calib.exr" >/dev/null 2>&1; then
    w=$(ls -d "$BANDS"/glory-*/${W}x$H-fast-*)
    TABLES=$(sed -n 's/^key tables //p' "$w/pass_grey.rec")
    ref=$(csv_value "$TABLES/compose.csv" 0 alpha_ref_deg)
    check "the glory's tables measure the grey pass's angles from $ref deg, the fine range's middle" \
        awk -v r="$ref" 'BEGIN { exit !(r == 6) }'
    nb=$(csv_rows "$TABLES/bands.csv")
    for ((k = 2; k < nb; k += 6)); do
        read -r i1 i2 < <("$BIN/bowcheck" --alpha-profile "$TMP/calib.exr:0" "$w/rain.exr:$k" | awk -F, 'NR > 1 { print $1, $2 }' | rings)
        read -r t1 t2 < <(table_profile $k | rings)
        lam=$(csv_value "$TABLES/bands.csv" $k lambda_nm)
        check "glory at $lam nm: rings at $i1 and $i2 deg from the antisolar point in the image, $t1 and $t2 deg in the table (within 0.1 deg)" \
            awk -v a="$i1" -v b="$i2" -v c="$t1" -v d="$t2" 'BEGIN { exit !(a > 0.6 && b > a && (a - c) ^ 2 < 0.01 && (b - d) ^ 2 < 0.01) }'
    done
    if AA=0 RAIN_ONLY=1 MODE=bands OUT="$TMP/bands-out" "$ROOT/tests/lib/render.sh" "$SCENE" $W $H >"$TMP/bands.log" 2>&1; then
        wb=$(ls -d "$BANDS"/glory-*/${W}x$H-bands-*)
        read -r band worst < <("$BIN/bowcheck" --worst-band --alpha-profile "$TMP/calib.exr:0" "$w/rain.exr" "$wb/rain.exr" 0 8)
        check "the glory, fast path against MODE=bands within 8 deg of the antisolar point: worst band $band differs by $worst of its peak (< 1 %)" \
            awk -v x="$worst" 'BEGIN { exit !(x != "" && x < 0.01) }'
    else
        not_ok "the glory renders in MODE=bands ($(tail -1 "$TMP/bands.log"))"
    fi
else
    not_ok "the glory test scene renders ($(tail -1 "$TMP/fast.log"))"
fi
tap_status
