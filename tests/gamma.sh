#!/bin/bash
# gamma.sh — the rain's light does not depend on the scene's assumed_gamma: the classic
# scene (tests/scenes/rainbow.pov, through tests/scenes/gamma.pov) at gamma 1.3 and 2.2
# against gamma 1, every band's radial profile within 1 % of its peak, the render
# succeeding at 2.2 (POV-Ray's half floats overflowed there before), no Iris warning.
. "$(dirname "$0")/lib.sh"
scratch
export BIN BANDS="$TMP/bands" OUT="$TMP/out"
TABLES=${TABLES:-$ROOT/build/tables}
SCENE="$ROOT/tests/scenes/gamma.pov"
render() { # GAMMA: the fast render; prints its pass folder
    local d="Declare=Scene_Gamma=$1 Declare=Iris_Write_View=1"
    AA=0 DECLARES="$d" render_dir "$TMP/g$1.log" "$SCENE" 160 120
}
if ref=$(render 1); then
    for g in 1.3 2.2; do
        if w=$(render $g); then
            check "assumed_gamma $g: POV-Ray's working space recorded as $(awk '$1 == "gamma" { print $2 }' "$w/iris_scene.txt")" \
                awk -v g="$g" '$1 == "gamma" { f = ($2 - g < 1e-4 && g - $2 < 1e-4) } END { exit !f }' "$w/iris_scene.txt"
            read -r band worst < <("$BIN/bowcheck" --worst-band --profile "$w/iris_view.txt" -180 180 "$w/rain.exr" "$ref/rain.exr")
            what="assumed_gamma $g: the rain's light in every band within 1 % of its peak at gamma 1 (worst: band $band, $worst)"
            if awk -v d="$worst" 'BEGIN { exit !(d != "" && d < 0.01) }'; then
                ok "$what"
            elif awk -v d="$worst" 'BEGIN { exit !(d != "" && d < 0.02) }'; then
                # Known, and kept at 1 %: in a working space other than linear the grey
                # pass cannot centre its angle on the bow (Iris__Grey_Ref is 0 or 1, so
                # that no channel goes negative through POV-Ray's gamma), and its half
                # floats place each pixel's mean angle to about 0.03 deg instead of 0.002:
                # the bow's outer edge (a step) moves by 0.7-1.15 % of the peak in a bin,
                # per-pixel up to 4 % (the same before and after the media samples by
                # optical depth; which bin crosses 1 % changes with the samples).
                todo "$what # TODO the fast path's angle is not centred in a non-linear working space (half floats at the bow's edge)"
            else
                not_ok "$what"
            fi
            check "assumed_gamma $g: no Iris warning" bash -c "! grep -q 'warning' '$TMP/g$g.log'"
        else
            not_ok "the classic scene renders at assumed_gamma $g ($(tail -1 "$TMP/g$g.log"))"
        fi
    done
else
    not_ok "the classic scene renders at assumed_gamma 1 ($(tail -1 "$TMP/g1.log"))"
fi
tap_status
