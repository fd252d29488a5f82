#!/bin/bash
# pov_warnings.sh — POV-Ray's own warnings reach the terminal, once each a render, with the
# passes that raised them, the scene named by its own path: a #warning of the scene's, and
# an isosurface's max_gradient warning that POV-Ray gives once for each of three copies in
# every pass (once a render, with how often it came); and the same when the passes are
# cached (their images are in the render). A failed render names its error, in the scene.
. "$(dirname "$0")/../lib/lib.sh"
scratch
export BIN BANDS="$TMP/bands" OUT="$TMP/out"
TABLES=${TABLES:-$ROOT/build/tables}
mkdir -p "$TMP/my scenes"
scene="$TMP/my scenes/warns.pov"
cat >"$scene" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 }
#include "iris.inc"
camera { location <0, 1, -6> look_at <0, 1, 0> angle 60 }
Iris_Sun(<0, 0.3, -1>, 1)
#warning "a warning of the scene's own"
#for (I, 0, 2)
  isosurface { function { x * x + y * y + z * z - 1 + 0.3 * sin(9 * x) } contained_by { box { -2, 2 } }
               max_gradient 0.5 translate <3 * I - 3, 1, 2> pigment { rgb 1 } }
#end
Iris_Rain(box { <-10, 0, 5>, <10, 8, 8> }, <0, 1, -6>, 0.01)
plane { y, 0 pigment { rgb 0.3 } }
POV
passes="grey, scene, base, light, light_tint, light_base"
for run in first cached; do
    if AA=0 REPORT="$TMP/$run.json" "$ROOT/tests/lib/render.sh" "$scene" 48 36 >"$TMP/$run.log" 2>&1; then
        n=$(grep -c "a warning of the scene's own" "$TMP/$run.log")
        check "$run render: the scene's #warning once ($n lines), from every pass, at its line in the scene" \
            grep -qxF "render: POV-Ray warns (passes $passes): $scene line 6: Parse Warning: a warning of the scene's own" "$TMP/$run.log"
        check "$run render: ... and only once" test "$n" = 1
        n=$(grep -c 'max_gradient' "$TMP/$run.log")
        check "$run render: the isosurface's max_gradient warning once ($n lines), its three copies in each pass counted" \
            bash -c "[ $n = 1 ] && grep -q '^render: POV-Ray warns (passes $passes; 3 times in a pass, the first shown): .*warns.pov line 8: .*max_gradient' '$TMP/$run.log'"
    else
        not_ok "$run render of a scene POV-Ray warns of ($(tail -1 "$TMP/$run.log"))"
    fi
done
check "the second render's passes were all cached ($(to_render "$TMP/cached.json") to render)" test "$(to_render "$TMP/cached.json")" = 0
# A failed pass: POV-Ray's error, at its line in the scene.
sed -i 's/^plane/plane_oops/' "$scene"
AA=0 "$ROOT/tests/lib/render.sh" "$scene" 48 36 >"$TMP/fail.log" 2>&1
rc=$?
check "a parse error: exit 2, its message naming the scene's line 12 ($(tail -1 "$TMP/fail.log"))" \
    bash -c "[ $rc = 2 ] && tail -1 '$TMP/fail.log' | grep -qF 'POV-Ray failed on warns.pov (pass' && tail -1 '$TMP/fail.log' | grep -qF '$scene line 12: Parse Error:'"
tap_status
