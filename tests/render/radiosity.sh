#!/bin/bash
# radiosity.sh — radiosity is computed once a render, by the scene pass: the other passes
# load its cache (render_pass.sh, pass_scene.rca) and see the same indirect light, so the
# grey pass and its base agree exactly where there is no rain (each pass computing its own
# radiosity, they differed there by POV-Ray's run-to-run noise, about 0.5 % of the light);
# the rain's light is still there; a scene without radiosity leaves an empty cache and its
# passes are not made to wait for the scene pass in its next render.
. "$(dirname "$0")/../lib/lib.sh"
scratch
export BIN BANDS="$TMP/bands" OUT="$TMP/out"
TABLES=${TABLES:-$ROOT/build/tables}
stats() { # IMAGE_A IMAGE_B CUT: the mean and max of |A - B| over CUT, and A's mean (first channel)
    oiiotool "$1" "$2" --absdiff --cut "$3" --printstats 2>/dev/null | awk '/Stats Avg/ { a = $3 } /Stats Max/ { m = $3 } END { print a, m }'
}
# One POV-Ray thread a pass (+WT1): with two, the threads of a pass that loads the cache
# still gathered a few samples of their own now and then, in an order that differs from
# run to run (max 0.0009 of the light, in 2 of about 10 CI runs): that is POV-Ray's thread
# scheduling, which the compositor's noise estimate (rain.c: pass_noise) allows for; what
# this checks is that the passes share one radiosity solution.
if AA=0 DECLARES="+WT1" "$ROOT/tests/lib/render.sh" "$ROOT/tests/scenes/radiosity.pov" 96 72 >"$TMP/r.log" 2>&1; then
    w=$(ls -d "$BANDS"/radiosity-*/96x72-fast-*)
    check "the scene pass saved radiosity's cache ($(wc -l <"$w/pass_scene.rca") samples)" test -s "$w/pass_scene.rca"
    read -r mean max < <(stats "$w/pass_grey.exr" "$w/pass_base.exr" 32x72+64+0)
    check "no rain in the view's right third: the grey pass equals its base there (mean |difference| $mean, max $max)" \
        awk -v m="$max" 'BEGIN { exit !(m != "" && m == 0) }'
    read -r mean max < <(stats "$w/pass_grey.exr" "$w/pass_base.exr" 32x72+0+0)
    check "the rain on the view's left: the grey pass above its base there (mean $mean)" \
        awk -v m="$mean" 'BEGIN { exit !(m != "" && m > 1) }'
else
    not_ok "the radiosity scene renders ($(tail -1 "$TMP/r.log"))"
fi
# Without radiosity: an empty cache, and the next render's passes do not wait for the scene pass.
if AA=0 "$ROOT/tests/lib/render.sh" "$ROOT/tests/scenes/rainbow.pov" 64 48 >"$TMP/p.log" 2>&1; then
    w=$(ls -d "$BANDS"/rainbow-*/64x48-fast-*)
    check "a scene without radiosity: its scene pass leaves an empty cache" bash -c "[ -f '$w/pass_scene.rca' ] && [ ! -s '$w/pass_scene.rca' ]"
    rm -f "$w"/pass_*.exr
    AA=0 "$ROOT/tests/lib/render.sh" --plan-json "$ROOT/tests/scenes/rainbow.pov" 64 48 >"$TMP/p2.json" 2>&1
    check "a scene without radiosity: in its next render no pass waits for the scene pass ($(grep -c '"after_scene":.*true' "$TMP/p2.json") do, of $(grep -c '"stale":.*true' "$TMP/p2.json") to render)" \
        bash -c "! grep -q '\"after_scene\":.*true' '$TMP/p2.json' && [ \$(grep -c '\"stale\":.*true' '$TMP/p2.json') = 6 ]"
    rm -f "$w/pass_scene.rca"
    AA=0 "$ROOT/tests/lib/render.sh" --plan-json "$ROOT/tests/scenes/rainbow.pov" 64 48 >"$TMP/p3.json" 2>&1
    check "... while with no cache recorded, the 5 other passes wait for it ($(grep -c '"after_scene":.*true' "$TMP/p3.json"))" \
        test "$(grep -c '"after_scene":.*true' "$TMP/p3.json")" = 5
else
    not_ok "the classic scene renders ($(tail -1 "$TMP/p.log"))"
fi
tap_status
