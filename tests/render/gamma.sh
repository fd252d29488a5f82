#!/bin/bash
# gamma.sh — the rain's light does not depend on the scene's assumed_gamma: the classic
# scene (tests/scenes/rainbow.pov, through tests/scenes/gamma.pov) at gamma 1.3 and 2.2
# against gamma 1, every band's radial profile within 1 % of its peak, the render
# succeeding at 2.2 (POV-Ray's half floats overflowed there before), no Iris warning.
. "$(dirname "$0")/../lib/lib.sh"
scratch
export BIN BANDS="$TMP/bands" OUT="$TMP/out"
TABLES=${TABLES:-$ROOT/build/tables}
SCENE="$ROOT/tests/scenes/gamma.pov"
render() { # GAMMA: the fast render; prints its pass folder
    local d="Declare=Scene_Gamma=$1"
    AA=0 DECLARES="$d" render_dir "$TMP/g$1.log" "$SCENE" 160 120
}
if ref=$(render 1); then
    check "assumed_gamma 1: no fine grey pass (a linear working space)" test ! -e "$ref/pass_grey_fine.exr"
    for g in 1.3 2.2; do
        if w=$(render $g); then
            check "assumed_gamma $g: POV-Ray's working space recorded as $(awk '$1 == "gamma" { print $2 }' "$w/iris_scene.txt")" \
                awk -v g="$g" '$1 == "gamma" { f = ($2 - g < 1e-4 && g - $2 < 1e-4) } END { exit !f }' "$w/iris_scene.txt"
            read -r band worst < <("$BIN/bowcheck" --worst-band --profile "$w/iris_view.txt" -180 180 "$w/rain.exr" "$ref/rain.exr")
            what="assumed_gamma $g: the rain's light in every band within 1 % of its peak at gamma 1 (worst: band $band, $worst)"
            # (the grey pass's fine variant centres the angle, which the grey pass cannot
            # in a working space other than linear: 1.03-1.11 % without it)
            check "$what" awk -v d="$worst" 'BEGIN { exit !(d != "" && d < 0.01) }'
            check "assumed_gamma $g: the grey pass's fine variant rendered" test -s "$w/pass_grey_fine.exr"
            check "assumed_gamma $g: no Iris warning" bash -c "! grep -q 'warning' '$TMP/g$g.log'"
        else
            not_ok "the classic scene renders at assumed_gamma $g ($(tail -1 "$TMP/g$g.log"))"
        fi
    done
else
    not_ok "the classic scene renders at assumed_gamma 1 ($(tail -1 "$TMP/g1.log"))"
fi
tap_status
