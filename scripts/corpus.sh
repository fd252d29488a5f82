#!/bin/bash
# corpus.sh — every sample scene of Debian's povray-examples that plain POV-Ray renders at
# 160x120 in under 20 s, with rain added by one automatic wrapper (the README's recipe: the
# scene included unedited, then iris.inc, a sun that puts the primary's top at the view's
# centre, rain in an Iris_Bow_Shell round the eye), rendered by iris (make corpus; make bench
# runs it). Per scene: rendered or failed (the error's first line), the primary's outer
# edge in band 11 against the table's (each pixel's angle from a calibration render of
# POV-Ray itself), each warning iris printed and whether it is true, and the difference
# outside the rain from plain POV-Ray (CIEDE2000 mean).
#   scripts/corpus.sh [SCENE.pov...]     default: every scene of the examples
#   scripts/corpus.sh --report           the table again from what build/corpus/work/ holds
#   scripts/corpus.sh --rejudge NAME     NAME's warnings judged again (then --report)
# Environment: EXAMPLES (/usr/share/doc/povray/examples), CORPUS_JOBS (2: scenes at a time),
# LIMIT (20 s), README=1 (write the table into docs/corpus.md between its markers).
# Writes build/corpus/: povray_times.tsv (plain POV-Ray's time per scene, keyed by the
# scene's content: reruns skip the measurement), corpus.tsv, corpus.md, and per scene its
# wrapper, logs and images under work/.
set -uo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BIN=${BIN:-$ROOT/build/bin}
EX=${EXAMPLES:-/usr/share/doc/povray/examples}
INC=/usr/share/povray-3.7/include
OUTD=${CORPUS_OUT:-$ROOT/build/corpus}
LIMIT=${LIMIT:-20}
PAR=${CORPUS_JOBS:-2}
W=160 H=120
export ROOT BIN EX INC OUTD LIMIT W H
mkdir -p "$OUTD/work" "$OUTD/times"

# measure SCENE (relative to EX): plain POV-Ray at 160x120 with a timeout, from a copy of the
# scene's folder; one line "key scene status seconds note" in times/KEY.tsv.
measure() {
    local rel=$1 key t0 t1 rc d note status
    key=$(sha256sum "$EX/$rel" | cut -c1-16)
    [ -s "$OUTD/times/$key.tsv" ] && return 0
    d=$(mktemp -d "${TMPDIR:-/tmp}/corpus.XXXXXX")
    cp -r "$EX/$(dirname "$rel")/." "$d/"
    t0=$(date +%s.%N)
    (cd "$d" && timeout "$LIMIT" nice -n 10 povray +I"$(basename "$rel")" +W$W +H$H -D -GA +FN +O"$d/plain.png" \
        +L"$EX/$(dirname "$rel")" +L"$INC" >"$d/log" 2>&1)
    rc=$?
    t1=$(date +%s.%N)
    note=""
    if [ $rc = 124 ]; then status=timeout
    elif [ $rc = 0 ] && [ -s "$d/plain.png" ]; then status=ok
    else
        status=failed
        note=$(grep -m1 -i 'error' "$d/log" | tr '\t' ' ' | cut -c1-200)
        [ -n "$note" ] || note="exit $rc"
        local ini="$EX/${rel%.pov}.ini"
        [ -f "$ini" ] && note="fails without its own INI ($(basename "$ini")), not tried with it: $note"
    fi
    printf '%s\t%s\t%s\t%.2f\t%s\n' "$key" "$rel" "$status" "$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')" "$note" \
        >"$OUTD/times/$key.tsv"
    rm -rf "$d"
}
export -f measure
if [ "${1:-}" = --measure-one ]; then measure "$2"; exit; fi

# 2. The rain, per scene that POV-Ray rendered in time.
. "$ROOT/tests/lib/lib.sh" # edge, table_profile, band_dir; TABLES, RAIN_OUT=1
export JOBS=1          # iris's passes one at a time: with JOBS scenes at a time, at most JOBS POV-Rays
nb=$(csv_rows "$TABLES/bands.csv")
K=$((nb > 10 ? 10 : nb / 2)) # band 11: 550 nm with the default 15 nm step
TAB=$(table_profile $K | edge)
export K TAB
# The sun: Iris_Bow_Sun where iris.inc has it, else the tests' Bow_Sun (the antisolar point
# 42 deg below the view's centre along the camera's up).
if grep -q '#macro Iris_Bow_Sun' "$ROOT/povinc/iris.inc"; then SUNMACRO=1; else SUNMACRO=0; fi
export SUNMACRO

# scene_version FILE: the scene's own #version line (tests/lib/sample_wrapper.sh, the README's
# recipe: the wrapper's first line, so POV-Ray sees no declarations before it).
eval "$(grep '^scene_version()' "$ROOT/tests/lib/sample_wrapper.sh")"
export -f scene_version
# wrapper REL CAMERA_SDL: the wrapper, the README's recipe, for the scene REL.
wrapper() {
    scene_version "$EX/$1"
    cat <<SDL
// Rain added to POV-Ray's $1 by scripts/corpus.sh: the scene included unedited, its
// camera read from its text (its own identifiers resolve here), then iris.inc, a sun that
// puts the primary's top at the view's centre, rain in an Iris_Bow_Shell round the eye.
#include "$(basename "$1")"
#ifndef (No_Rain)
#include "iris.inc"
// POV-Ray's default camera, then the scene's camera's items as POV-Ray applies them.
#declare Corpus__Loc = <0, 0, 0>; #declare Corpus__Dir = z; #declare Corpus__Right = 1.33 * x;
#declare Corpus__Up = y; #declare Corpus__Sky = y; #declare Corpus__Size = -1;
#macro Corpus__Angle(Corpus__A)
  #declare Corpus__Dir = vnormalize(Corpus__Dir) * vlength(Corpus__Right) / tan(radians(Corpus__A) / 2) / 2;
#end
#macro Corpus__Look_At(Corpus__P)
  #local Corpus__DL = vlength(Corpus__Dir); #local Corpus__UL = vlength(Corpus__Up); #local Corpus__RL = vlength(Corpus__Right);
  #local Corpus__H = vdot(vcross(Corpus__Up, Corpus__Dir), Corpus__Right);
  #declare Corpus__Dir = vnormalize(Corpus__P - Corpus__Loc);
  #local Corpus__R = vcross(Corpus__Sky, Corpus__Dir);
  #if (vlength(Corpus__R) > 1e-10) #declare Corpus__Right = vnormalize(Corpus__R); #else #declare Corpus__Right = vnormalize(Corpus__Right); #end
  #declare Corpus__Up = vcross(Corpus__Dir, Corpus__Right) * Corpus__UL;
  #declare Corpus__Dir = Corpus__Dir * Corpus__DL;
  #declare Corpus__Right = Corpus__Right * (Corpus__H > 0 ? Corpus__RL : -Corpus__RL);
  #declare Corpus__Size = vlength(Corpus__P - Corpus__Loc);
#end
#macro Corpus__Rotate(Corpus__V)
  #declare Corpus__Loc = vrotate(Corpus__Loc, Corpus__V); #declare Corpus__Dir = vrotate(Corpus__Dir, Corpus__V);
  #declare Corpus__Right = vrotate(Corpus__Right, Corpus__V); #declare Corpus__Up = vrotate(Corpus__Up, Corpus__V);
#end
#macro Corpus__Scale(Corpus__V)
  #declare Corpus__Loc = Corpus__Loc * Corpus__V; #declare Corpus__Dir = Corpus__Dir * Corpus__V;
  #declare Corpus__Right = Corpus__Right * Corpus__V; #declare Corpus__Up = Corpus__Up * Corpus__V;
  #if (Corpus__Size > 0) #declare Corpus__Size = Corpus__Size * vlength(Corpus__V) / sqrt(3); #end
#end
SDL
    if grep -q Corpus__Transform <<<"$2"; then
        cat <<'SDL'
#include "transforms.inc" // vtransform: a camera's matrix or transform
#macro Corpus__Transform(Corpus__T)
  #local Corpus__O = vtransform(<0, 0, 0>, Corpus__T);
  #declare Corpus__Loc = vtransform(Corpus__Loc, Corpus__T); #declare Corpus__Dir = vtransform(Corpus__Dir, Corpus__T) - Corpus__O;
  #declare Corpus__Right = vtransform(Corpus__Right, Corpus__T) - Corpus__O; #declare Corpus__Up = vtransform(Corpus__Up, Corpus__T) - Corpus__O;
#end
SDL
    fi
    cat <<SDL
$2
#declare Corpus__View = vnormalize(Corpus__Dir);
#declare Iris_Bow_Sky = Corpus__Sky; // the camera's sky (balcony's is z): the bow's "below"
#declare Corpus__Look = Corpus__Loc + Corpus__Dir;
#declare Corpus__Angle_Deg = degrees(2 * atan2(vlength(Corpus__Right) / 2, vlength(Corpus__Dir)));
// The scene's size: the look_at point's distance, else the camera's from the origin, else 10.
#if (Corpus__Size <= 0) #declare Corpus__Size = (vlength(Corpus__Loc) > 0 ? vlength(Corpus__Loc) : 10); #end
SDL
    if [ "$SUNMACRO" = 1 ]; then
        echo '#declare Corpus__Sun = vnormalize(Iris_Bow_Sun(Corpus__Loc, Corpus__Look, Corpus__Angle_Deg));'
    else
        cat <<'SDL'
#declare Corpus__Upv = vnormalize(Corpus__Up - vdot(Corpus__Up, Corpus__View) * Corpus__View);
#declare Corpus__Sun = -vnormalize(cos(radians(42)) * Corpus__View - sin(radians(42)) * Corpus__Upv);
SDL
    fi
    cat <<'SDL'
// The sun stands 4 sizes away: what lies beyond it does not shadow the rain.
Iris_Scene_Sun(Corpus__Loc + 4 * Corpus__Size * Corpus__Sun, rgb 1, Corpus__Loc)
#declare Corpus__Rain = Iris_Bow_Shell(Corpus__Loc, 0.2 * Corpus__Size, 0.7 * Corpus__Size)
#ifndef (Calib)
  Iris_Rain(Corpus__Rain, Iris_Eye, 0.5 / Corpus__Size)
#elseif (Calib = 1 | Calib = 6)
  // Every ray's angle from the antisolar point / 180 deg in red, on a sphere round the eye;
  // green 0.5 and blue 0.25 everywhere: what POV-Ray writes for them gives its working
  // space's curve, by which corpus.sh reads red back (iris.inc's guess of it not used).
  // Calib=6: the same on the rain's shape, by each point's direction from the eye: where
  // the rain is seen directly it is Calib=1's, where in a mirror or through glass not.
  #declare Corpus__Ax = -Iris_Sun_Dir.x; #declare Corpus__Ay = -Iris_Sun_Dir.y; #declare Corpus__Az = -Iris_Sun_Dir.z;
  #declare Corpus__Ex = Corpus__Loc.x; #declare Corpus__Ey = Corpus__Loc.y; #declare Corpus__Ez = Corpus__Loc.z;
  object { #if (Calib = 1) sphere { Corpus__Loc, 1e-4 * Corpus__Size hollow } #else Corpus__Rain #end no_shadow
    pigment { function { acos(max(-1, min(1, ((x - Corpus__Ex) * Corpus__Ax + (y - Corpus__Ey) * Corpus__Ay + (z - Corpus__Ez) * Corpus__Az) /
      max(1e-30, sqrt((x - Corpus__Ex) * (x - Corpus__Ex) + (y - Corpus__Ey) * (y - Corpus__Ey) + (z - Corpus__Ez) * (z - Corpus__Ez)))))) / pi }
              color_map { [0 rgb <0, 0.5, 0.25>] [1 rgb <1, 0.5, 0.25>] } }
    normal { bumps 0 } finish { ambient 0 diffuse 0 emission 1 brilliance 1 crand 0 phong 0 specular 0 reflection 0 } }
#elseif (Calib = 9)
  // Calib=1's sphere in <0.5, 1, 1>: against it, Calib=1's colours with what the scene
  // does to every colour on the way (a fog's filter) taken out (corpus.sh's untint).
  sphere { Corpus__Loc, 1e-4 * Corpus__Size hollow no_shadow
    pigment { rgb <0.5, 1, 1> } normal { bumps 0 } finish { ambient 0 diffuse 0 emission 1 brilliance 1 crand 0 phong 0 specular 0 reflection 0 } }
#elseif (Calib = 8)
  // Media round the eye, emitting 100 along every ray: none where the camera is inside
  // an object that is not hollow (POV-Ray renders no media there).
  sphere { Corpus__Loc, 1e-3 * Corpus__Size hollow pigment { rgbt 1 } interior { media { emission 100 / (1e-3 * Corpus__Size) } } }
#elseif (Calib = 7)
  // The rain's shape as a white surface lit by the rain's sun alone (its light_group), 100
  // times as strong, which the scene's objects shadow as they shadow the rain: where it is
  // seen and below 1, no sunlight reaches the rain's near side (a scene's radiosity, which
  // it does not pass on, gives it the scene's own levels).
  light_group {
    object { Corpus__Rain no_shadow no_radiosity double_illuminate
      pigment { rgb 1 } normal { bumps 0 } finish { ambient 0 diffuse 1 emission 0 brilliance 1 crand 0 phong 0 specular 0 reflection 0 } }
    light_source { Corpus__Loc + 4 * Corpus__Size * Corpus__Sun, rgb 100 parallel point_at Corpus__Loc }
    global_lights off
  }
#else
  // The rain's shape itself in a colour no scene shows (Calib=2): where the render differs
  // from the scene's own, the rain; the same not seen in mirrors (4): where that differs
  // less, rain seen reflected.
  object { Corpus__Rain no_shadow #if (Calib = 4) no_reflection #end
    pigment { rgb <0.1234, 0.8765, 0.4321> } normal { bumps 0 } finish { ambient 0 diffuse 0 emission 1 brilliance 1 crand 0 phong 0 specular 0 reflection 0 } }
#end
#end
SDL
}
export -f wrapper

# field TEXT: TEXT fit for one TSV field (no tabs or newlines)
field() { tr '\t\n' '  ' <<<"$1" | sed 's/  */ /g; s/^ //; s/ $//'; }
export -f field

# run_one REL SECONDS: the scene's wrapper and renders under work/NAME; one TSV line in
# work/NAME/result.tsv.
run_one() {
    local rel=$1 secs=$2 name d src cam status="" err="" edge="" bow="" de="" px="" warns="" w bows="" curve="" offsph="" aim=""
    name=$(sed 's|\.pov$||; s|/|_|g' <<<"$rel")
    d=$OUTD/work/$name
    rm -rf "$d"
    mkdir -p "$d/src"
    cp -r "$EX/$(dirname "$rel")/." "$d/src/"
    src=$d/src/$(basename "$rel")
    cam=$(perl "$ROOT/scripts/corpus_camera.pl" "$src")
    # "camera ok[ KIND]": KIND, a camera that is not perspective, noted with the result
    local kind=${cam%%$'\n'*}
    kind=${kind#camera ok}
    kind=${kind# }
    if [[ "${cam%%$'\n'*}" != "camera ok"* ]]; then
        printf '%s\t%s\tcamera unread\t%s\t\t\t\t\t\t\t\t\t\t\n' "$rel" "$secs" "$(field "${cam#camera no: }")" >"$d/result.tsv"
        return 0
    fi
    wrapper "$rel" "$(tail -n +2 <<<"$cam")" >"$d/src/corpus_rain.pov"
    local wrap=$d/src/corpus_rain.pov
    export BANDS=$d/bands OUT=$d/out AA=0 TONEMAP=clip RAIN_OUT=1
    plainr() { DECLARES="$1" timeout 120 nice -n 10 "$ROOT/tests/lib/render_plain.sh" "$wrap" $W $H "$2" >/dev/null 2>&1; }
    if DECLARES="Declare=Iris_Rain_Shadows=0" NAME=iris timeout 600 nice -n 10 "$ROOT/tests/lib/render.sh" "$wrap" $W $H >"$d/iris.log" 2>&1; then
        status=rendered
    else
        status=failed
        # POV-Ray's failure line (after any "Possible Parse Error" warnings), with the
        # warning before it when the failure itself names no place
        err=$(grep -m1 'POV-Ray failed on' "$d/iris.log")
        [ -n "$err" ] || err=$(grep -m1 -i 'error' "$d/iris.log")
        [ -n "$err" ] || err=$(tail -1 "$d/iris.log")
        if grep -q 'Uncategorized error\|Fatal error in parser' <<<"$err"; then
            local before
            before=$(grep -B1 -F "$err" "$d/iris.log" | head -1)
            [ "$before" = "$err" ] || err="$err (after: $before)"
        fi
        if grep -q 'iris\.inc line [0-9]*: Parse Error: Parse halted by #error' <<<"$err"; then status="refused by iris.inc"
        elif grep -q 'iris\.inc' <<<"$err"; then status="failed in iris.inc"; fi
    fi
    # Failed in the scene itself, which plain POV-Ray rendered: the scene may not be
    # includable (a top-level #local loop: the recipe's note). The README's other way, the
    # rain added to the scene itself: its text in place of the wrapper's #include.
    local inlined=""
    if [ "$status" = failed ] && grep -q "$(basename "$rel") line [0-9]*:" <<<"$err"; then
        local inl=$d/src/corpus_rain_inline.pov
        awk -v inc="#include \"$(basename "$rel")\"" -v f="$src" '$0 == inc { while ((getline l < f) > 0) print l; next } { print }' "$wrap" >"$inl"
        if DECLARES="Declare=Iris_Rain_Shadows=0" NAME=iris timeout 600 nice -n 10 "$ROOT/tests/lib/render.sh" "$inl" $W $H >"$d/iris_inline.log" 2>&1; then
            inlined="the scene included fails ($(sed 's/.*: Parse Error: //' <<<"$err" | cut -c1-60)): its text in the wrapper"
            status=rendered wrap=$inl err=""
            mv "$d/iris_inline.log" "$d/iris.log"
        fi
    fi
    if [ "$status" = rendered ] && [ -n "$kind" ]; then err="the camera: $kind"; echo "$kind" >"$d/camera_kind"; fi
    [ -z "$inlined" ] || err="${err:+$err; }$inlined"
    if [ "$status" = rendered ]; then
        w=$(DECLARES="Declare=Iris_Rain_Shadows=0" NAME=iris band_dir "$wrap" $W $H)
        echo "$w" >"$d/band_dir"
        if plainr "Declare=No_Rain=1" "$d/plain.exr" && plainr "Declare=Calib=1" "$d/c1.exr" &&
            plainr "Declare=Calib=2" "$d/c2.exr" && rain_mask "$d/c2.exr" "$d/plain.exr" "$d/mask.exr"; then
            decode_alpha "$d/c1.exr" "$d/alpha.exr" >"$d/curve.txt"
            IFS='|' read -r curve offsph aim <"$d/curve.txt"
            # Its green and blue fit no curve: the scene tints every colour on the way (a
            # fog's filter, as interior/fog_f.pov's): Calib=1 divided by Calib=9 (untint).
            if [ "${curve#no curve}" != "$curve" ] && plainr "Declare=Calib=9" "$d/c9.exr" &&
                untint "$d/c1.exr" "$d/c9.exr" "$d/c1_untinted.exr" &&
                decode_alpha "$d/c1_untinted.exr" "$d/alpha_untinted.exr" >"$d/curve_untinted.txt" &&
                IFS="|" read -r ucurve uoff uaim <"$d/curve_untinted.txt" && [ "${ucurve#no curve}" = "$ucurve" ] &&
                # (its green a curve's c(0.5), not 1: the sphere seen in neither render)
                awk -v c="$ucurve" 'BEGIN { sub(/.*green /, "", c); exit !(c + 0 > 0.05 && c + 0 < 0.95) }'; then
                mv "$d/alpha_untinted.exr" "$d/alpha.exr"
                curve="$ucurve, the scene's tint taken out (Calib=9)" offsph=$uoff aim=$uaim
                printf '%s|%s|%s\n' "$curve" "$offsph" "$aim" >"$d/curve.txt"
            fi
            # The bow's edge measured on the rain seen directly, where the scene shows rain
            # in mirrors, water or through glass (whose bows stand elsewhere, as they bend
            # the rays), if a tenth of the rain or more is seen directly.
            local alpha=$d/alpha.exr direct=""
            if plainr "Declare=Calib=6" "$d/c6.exr" && direct=$(alpha_direct "$d/c6.exr" "$d/alpha.exr" "$d/curve.txt" "$d/mask.exr" "$d/alpha_direct.exr"); then
                echo "$direct" >"$d/direct.txt"
                read -r dn dall <<<"$direct"
                if [ "$dn" -lt "$dall" ] && [ $((10 * dn)) -ge "$dall" ]; then alpha=$d/alpha_direct.exr; fi
            fi
            # Rain seen in mirrors (where iris says some rain is seen at several angles): the
            # mask with the rain no_reflection falls short of it.
            if grep -q 'see the rain at several angles' "$d/iris.log" && plainr "Declare=Calib=4" "$d/c4.exr" &&
                rain_mask "$d/c4.exr" "$d/plain.exr" "$d/mask_direct.exr" &&
                oiiotool "$d/mask.exr" "$d/mask_direct.exr" --sub --ch 0 --rangecheck -1 0.05 >"$d/reflected.log" 2>&1; then
                awk '$2 == ">" { print $1 }' "$d/reflected.log" >"$d/reflected.txt"
            fi
            read -r _ de _ _ _ px _ < <("$BIN/deltae" --mask "$d/mask.exr" "$d/out/iris.exr" "$d/plain.exr" 2>"$d/deltae.err")
            [ -n "$de" ] || { de=none; px=0; } # the rain fills the view (deltae: no pixel to compare)
            edge=$("$BIN/bowcheck" --alpha-profile "$alpha" "$w/rain.exr:$K" 2>/dev/null | awk -F, 'NR > 1 { print $1, $2 }' | edge 2>/dev/null)
            if awk -v a="$edge" -v b="$TAB" 'BEGIN { d = a - b; exit !(a != "" && a != "nan" && a + 0 > 30 && d < 0.25 && d > -0.25) }'; then bow=within
            elif [ -n "$edge" ] && awk -v a="$edge" 'BEGIN { exit !(a + 0 > 30) }'; then bow=off
            else bow=none; edge=""; fi
            # The calibration not seen on most pixels: the wrapper's camera is not the
            # scene's, or something lies nearer the eye than its sphere.
            if [ -n "$offsph" ] && [ "$offsph" -gt $((W * H / 20)) ] || [ "${curve#no curve}" != "$curve" ]; then bow="uncalibrated"; fi
        else
            bow=uncalibrated
        fi
        warns=$(judge "$d" "$w")
        bows=$(grep -m1 '^compositor: bows:' "$d/iris.log" | sed 's/^compositor: bows: //' | cut -c1-240)
    fi
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$rel" "$secs" "$status" "$(field "$err")" "$edge" "$TAB" "$bow" "$de" "$px" "$(field "$warns")" "$(field "$bows")" "$aim" "$offsph" "$curve" \
        >"$d/result.tsv"
}
export -f run_one

# rain_mask CALIB PLAIN OUT: 1 where the calibration render differs from the plain one (the
# rain's shape seen there), else 0.
rain_mask() {
    oiiotool "$1" "$2" --absdiff --chsum -o "$3.tmp.exr" >/dev/null 2>&1 &&
        oiiotool "$3.tmp.exr" --subc 1e-4 --mulc 1e9 --clamp:min=0:max=1 -o "$3" >/dev/null 2>&1 && rm -f "$3.tmp.exr"
}
export -f rain_mask

# decode_alpha C1 OUT: the calibration's red channel back through POV-Ray's working space's
# curve, told by its green (0.5) and blue (0.25), each taken as its commonest value: linear,
# sRGB or a power; pixels whose green is not that (something nearer the eye than the
# calibration's sphere, or a camera elsewhere) set to 0. Prints "curve|pixels off the
# sphere|the view centre's angle from the antisolar point".
# untint C1 C9 OUT: Calib=1's colours with the scene's tint taken out: C1 / C9 is (c(a) /
# c(0.5), c(0.5), c(0.25)) for POV-Ray's working-space curve c and any tint, so OUT =
# (C1 / C9) times (its green, 1, 1) is Calib=1 untinted, (c(a), c(0.5), c(0.25)).
untint() {
    oiiotool "$1" "$2" --div -o "$3.q.exr" >/dev/null 2>&1 &&
        oiiotool "$3.q.exr" "$3.q.exr" --ch "R=G,G=1.0,B=1.0" --mul -o "$3" >/dev/null 2>&1
    local rc=$?
    rm -f "$3.q.exr"
    return $rc
}
export -f untint

# red_through CURVE G IN OUT: IN's red channel back through POV-Ray's working-space curve
# CURVE (linear, sRGB, else the power whose decoding of 0.5 is G, its green) into OUT.
red_through() {
    local p
    case $1 in
    linear) oiiotool "$3" --ch R -o "$4" ;;
    sRGB) oiiotool "$3" --ch R --colorconvert linear sRGB -o "$4" ;;
    *) p=$(awk -v g="$2" 'BEGIN { printf "%.6f", (g > 0 && g < 1) ? log(0.5) / log(g) : 1 }')
       oiiotool "$3" --ch R --powc "$p" -o "$4" ;;
    esac
}
export -f red_through

decode_alpha() {
    local g b curve off aim
    # (a pixel black in all three: no ray there, outside a fisheye's disc, not counted off)
    read -r g b off < <(oiiotool --dumpdata "$1" 2>/dev/null | awk '/Pixel/ { n++; k = sprintf("%.4f %.4f", $(NF - 1), $NF); c[k]++; v[n] = $(NF - 1)
              z[n] = ($(NF - 2) == 0 && $(NF - 1) == 0 && $NF == 0) }
        END { for (k in c) if (c[k] > best) { best = c[k]; m = k }
              split(m, q, " "); for (i = 1; i <= n; i++) if (!z[i] && (v[i] - q[1] > 2e-3 || q[1] - v[i] > 2e-3)) o++
              print q[1], q[2], o + 0 }')
    if awk -v g="$g" 'BEGIN { exit !(g > 0.49 && g < 0.51) }'; then curve="linear"
    elif awk -v g="$g" -v b="$b" 'BEGIN { exit !(g > 0.2130 && g < 0.2150 && b > 0.0503 && b < 0.0513) }'; then curve="sRGB"
    else curve="power $(awk -v g="$g" 'BEGIN { printf "%.4f", (g > 0 && g < 1) ? log(g) / log(0.5) : 1 }')"; fi
    red_through "$curve" "$g" "$1" "$2.raw.exr"
    # A power's blue is its green squared: else no curve of POV-Ray's gives them (fog or
    # media between the eye and the sphere, a camera elsewhere)
    if [ "${curve#power}" != "$curve" ] && ! awk -v g="$g" -v b="$b" 'BEGIN { d = b - g * g; exit !(d < 0.01 * g * g + 2e-4 && -d < 0.01 * g * g + 2e-4) }'; then
        curve="no curve"
    fi
    # 1 where the green is the sphere's, else 0
    oiiotool "$1" --ch G --subc "$g" --abs --subc 2e-3 --mulc -1e9 --clamp:min=0:max=1 -o "$2.ok.exr" >/dev/null 2>&1
    oiiotool "$2.raw.exr" "$2.ok.exr" --mul -o "$2" >/dev/null 2>&1
    aim=$(oiiotool "$2" --cut 2x2+$((W / 2 - 1))+$((H / 2 - 1)) --printstats 2>/dev/null | awk '/Stats Avg:/ { printf "%.2f", 180 * $3; exit }')
    rm -f "$2.raw.exr" "$2.ok.exr"
    echo "$curve (green $g, blue $b)|$off|$aim"
}
export -f decode_alpha

# alpha_direct C6 ALPHA CURVE_TXT MASK OUT: ALPHA (Calib=1's angles) where the rain is seen
# directly: MASK's rain pixels where C6 (the rain's shape in the same colours, by each
# point's direction from the eye), read through CURVE_TXT's curve, shows its green and
# blue and the same angle within 0.25 deg; -1 (no angle: left out) elsewhere, where the
# rain is seen in mirrors, water or through glass (or behind fog). Prints how many pixels
# of MASK's rain it keeps and how many there are.
alpha_direct() {
    local g b curve
    curve=$(sed 's/ (green.*//' "$3")
    g=$(sed 's/.*(green \([^,]*\),.*/\1/' "$3")
    b=$(sed 's/.*blue \([^)]*\)).*/\1/' "$3")
    [ "$curve" != "no curve" ] && red_through "$curve" "$g" "$1" "$5.raw.exr" || return 1
    # 1 where C6 shows the marker colours, the same angle as ALPHA, and MASK's rain
    oiiotool "$1" --ch G --subc "$g" --abs --subc 2e-3 --mulc -1e9 --clamp:min=0:max=1 \
        "$1" --ch B --subc "$b" --abs --subc 2e-3 --mulc -1e9 --clamp:min=0:max=1 --mul \
        "$5.raw.exr" "$2" --absdiff --subc "$(awk 'BEGIN { printf "%.8f", 0.25 / 180 }')" --mulc -1e9 --clamp:min=0:max=1 --mul \
        "$4" --ch 0 --mul -o "$5.ok.exr" >/dev/null 2>&1 &&
        oiiotool "$2" "$5.ok.exr" --mul "$5.ok.exr" --addc -1 --add -o "$5" >/dev/null 2>&1
    local rc=$?
    [ $rc = 0 ] && paste <(oiiotool --dumpdata "$5.ok.exr" 2>/dev/null | awk '/Pixel/ { s += $NF } END { print s + 0 }') \
        <(oiiotool --dumpdata "$4" 2>/dev/null | awk '/Pixel/ { s += ($NF > 0.5) } END { print s + 0 }') | tr '\t' ' '
    rm -f "$5.raw.exr" "$5.ok.exr"
    return $rc
}
export -f alpha_direct

# lit_range DIR BANDDIR: "LO HI", the calibration's angles (deg) of the pixels where band K's
# rain is lit (above 1 % of its brightest); nothing when none is.
lit_range() {
    awk -v k="$K" 'FNR == 1 { f++; next }
        f == 1 { a[FNR] = 180 * $NF; next }
        f == 2 { r[FNR] = $(k + 4); if (r[FNR] > top) top = r[FNR] }
        END { lo = 999; hi = -1
              for (i in r) if (r[i] > 0.01 * top && a[i] > 0) { if (a[i] < lo) lo = a[i]; if (a[i] > hi) hi = a[i] }
              if (hi >= 0) printf "%.1f %.1f", lo, hi }' \
        <(oiiotool --dumpdata "$1/alpha.exr" 2>/dev/null) <(oiiotool --dumpdata "$2/rain.exr" 2>/dev/null)
}
export -f lit_range

# shape_lit DIR: "LIT SEEN", of the pixels where the rain's shape is seen (its mask), how
# many its sun alone lights (Calib=7, rendered once into DIR/c7.exr, against the plain
# render: lit where it is brighter than the scene there by more than 1, of the sun's 100,
# so that the scene's own light in front of the shape, its media's glow, does not count);
# nothing if it cannot.
shape_lit() {
    [ -s "$1/mask.exr" ] && [ -s "$1/plain.exr" ] || return 0
    [ -s "$1/c7.exr" ] || plainr "Declare=Calib=7" "$1/c7.exr" 2>/dev/null || return 0
    oiiotool "$1/c7.exr" "$1/plain.exr" --sub -o "$1/c7_lit.exr" >/dev/null 2>&1 || return 0
    paste <(oiiotool --dumpdata "$1/c7_lit.exr" 2>/dev/null | awk '/Pixel/ { print ($(NF - 2) + $(NF - 1) + $NF > 1) }') \
        <(oiiotool --dumpdata "$1/mask.exr" 2>/dev/null | awk '/Pixel/ { print ($NF > 0.5) }') |
        awk '$2 { n++; l += $1 } END { printf "%d %d", l, n }'
}
export -f shape_lit

# off_eye DIR: the scene's camera (DIR/camera_kind) sends its rays from points other than
# one eye: orthographic, a cylinder whose viewpoint moves along its axis (3, 4), a mesh
# camera, focal blur (across its aperture).
off_eye() { grep -qE '^(orthographic|cylinder[34]|mesh)|focal blur' "$1/camera_kind" 2>/dev/null; }
export -f off_eye

# judge DIR BANDDIR: each warning the render printed, with whether it is true, "; "-separated.
judge() {
    local d=$1 w=$2 line v
    while IFS= read -r line; do
        v=unjudged
        case "$line" in
        *"other declarations preceding the first #version"*) v="true: declarations precede the scene's first #version (a scene without one)" ;;
        *"of the sunlight it would get unshadowed"*)
            # Against the light probe's passes (red: the rain lit as rendered, green: lit
            # by a light at its eye, each minus its base), summed here again.
            local said got
            said=$(grep -o 'gets [a-z: ]*[0-9.]* %' <<<"$line" | grep -o '[0-9.]* %' | tr -d ' %')
            if [ -f "$w/pass_light.exr" ] && [ -f "$w/pass_light_base.exr" ] &&
                oiiotool "$w/pass_light.exr" "$w/pass_light_base.exr" --sub -o "$d/light_diff.exr" 2>/dev/null; then
                got=$(oiiotool --stats "$d/light_diff.exr" 2>/dev/null | awk '/Stats Avg:/ { if ($4 > 0) printf "%.1f", 100 * ($3 > 0 ? $3 : 0) / $4; exit }')
                # and against the rain's shape lit by its sun alone (Calib=7): lit on less
                # than half the pixels it is seen on
                local lit sl sn
                lit=$(shape_lit "$d")
                read -r sl sn <<<"${lit:-0 0}"
                local shape="the rain's shape, lit by its sun alone, is lit on $sl of the $sn pixels it is seen on"
                if [ -z "$got" ]; then :
                elif ! awk -v a="$got" -v b="$said" 'BEGIN { exit !(a < 50 && (a - b < 1 && b - a < 1)) }'; then
                    v="false: the light probe gives $got %"
                elif [ "$sn" = 0 ]; then v="unjudged: the light probe gives $got %; the rain's shape is seen on no pixel"
                elif [ $((2 * sl)) -lt "$sn" ]; then v="true: the light probe gives $got %; $shape"
                else
                    # The shape is the rain's near side only: an object inside the rain's
                    # volume shadows what lies beyond it, which that side does not show.
                    v="unjudged: the light probe gives $got %, but the rain's near side, lit by its sun alone, is lit on $sl of the $sn pixels it is seen on"
                fi
            fi ;;
        *"POV-Ray warns"*)
            local what
            what=$(sed 's/^[^)]*): //; s/.*line [0-9]*: //' <<<"$line" | cut -c1-60)
            if tr '\n' ' ' <"$d/plain.exr.log" 2>/dev/null | sed 's/  */ /g' | grep -qF "$what"; then v="true: POV-Ray's own, in the plain render too"; fi ;;
        *"no bow is in view: the lit rain seen directly lies"*)
            # Against the calibration: the angles of the pixels where band K's rain is lit
            # (above 1 % of its brightest), and whether each bow's angle falls outside them.
            local p s got
            read -r p s < <(sed 's/.*primary (\([0-9.]*\) deg) and the secondary (\([0-9.]*\) deg).*/\1 \2/' <<<"$line")
            if [ -s "$d/alpha.exr" ] && [ -f "$w/rain.exr" ]; then
                got=$(lit_range "$d" "$w")
                if [ -n "$got" ] && awk -v g="$got" -v p="$p" -v s="$s" 'BEGIN { split(g, q, " ")
                        exit !((p < q[1] - 0.5 || p > q[2] + 0.5) && (s < q[1] - 0.5 || s > q[2] + 0.5)) }'; then
                    v="true: the calibration gives the lit rain at ${got/ /-} deg"
                elif [ -n "$got" ]; then v="false: the calibration gives the lit rain at ${got/ /-} deg"; fi
            fi ;;
        *"no light of the rain reaches the image"*)
            # Against the rain's shape lit by its sun alone (Calib=7): true when it is dark
            # wherever it is seen (the rain mask), false when lit on a hundredth of it, but
            # true where POV-Ray renders no media for the camera's rays (Calib=8: media
            # round the eye emitting 100 show on no pixel).
            local sun media
            if [ -s "$d/plain.exr" ] && { [ -s "$d/c8.exr" ] || plainr "Declare=Calib=8" "$d/c8.exr" 2>/dev/null; }; then
                media=$(oiiotool "$d/c8.exr" "$d/plain.exr" --sub --printstats 2>/dev/null | awk '/Stats Avg:/ { print ($3 > 50 ? "yes" : "no"); exit }')
            fi
            if [ "${media:-}" = no ]; then
                v="true: POV-Ray renders no media for the camera's rays (media round the eye show on no pixel)"
            elif sun=$(shape_lit "$d") && [ -n "$sun" ]; then
                read -r sl sn <<<"$sun"
                if [ "${sn:-0}" -gt 0 ] && [ $((100 * sl)) -lt "$sn" ]; then
                    v="true: the rain's shape, lit by its sun alone, is dark on $((sn - sl)) of the $sn pixels it is seen on"
                elif [ "${sn:-0}" -gt 0 ]; then v="false: the rain's shape, lit by its sun alone, is lit on $sl of the $sn pixels it is seen on"
                else v="true: the rain's shape is seen on no pixel"; fi
            fi ;;
        *"the scene's camera is a mesh camera (POV-Ray says so)"*)
            if grep -q '^mesh' "$d/camera_kind" 2>/dev/null; then v="true: the scene's camera: $(cat "$d/camera_kind")"
            else v="false: the scene's camera is not a mesh camera"; fi ;;
        *"reads the angles of the rain seen directly unsettled"*)
            # True where the scene has media or fog of its own (or its camera's rays do not
            # leave from the rain's eye); glass not measured.
            if grep -qE '(^|[^A-Za-z_])(media|fog)[[:space:]]*\{' "$d"/src/*.pov "$d"/src/*.inc 2>/dev/null; then
                v="true: the scene has media or fog of its own"
            elif off_eye "$d"; then v="true: the scene's camera ($(cat "$d/camera_kind")) sends its rays from points other than the rain's eye"
            else v="unjudged: no media or fog of the scene's own; glass not measured"; fi ;;
        *"gives an angle no ray can have"*)
            # True where the scene (its folder's files) has media or fog of its own.
            if grep -qE '(^|[^A-Za-z_])(media|fog)[[:space:]]*\{' "$d"/src/*.pov "$d"/src/*.inc 2>/dev/null; then
                v="true: the scene has media or fog of its own"
            else v="false: the scene has no media or fog"; fi ;;
        *"rain pixels see the rain at several angles"*)
            local refl
            refl=$(cat "$d/reflected.txt" 2>/dev/null)
            if [ -n "$refl" ] && [ "$refl" -gt 0 ]; then v="true: $refl pixels see the rain in a mirror (its mask with and without no_reflection)"
            elif off_eye "$d"; then v="true: the scene's camera ($(cat "$d/camera_kind")) sends its rays from points other than the rain's eye, so each crosses the rain at angles from the eye that vary along it"
            elif [ -n "$refl" ]; then v="unjudged: no rain seen in a mirror; glass or the scene's noise not measured"; fi ;;
        esac
        printf '%s [%s] || ' "$(cut -c1-300 <<<"$line")" "$v"
    done < <(grep -i 'warning\|warns' "$d/iris.log" | grep -v '^ *$')
    # The bows line's "primary (P deg) 0 % of its circle in view": against the calibration,
    # true when the lit rain's angles keep 0.5 deg clear of P.
    line=$(grep -m1 '^compositor: bows: .*primary ([0-9.]* deg) 0 % of its circle in view' "$d/iris.log")
    if [ -n "$line" ] && [ -s "$d/alpha.exr" ] && [ -f "$w/rain.exr" ]; then
        local pp got
        pp=$(sed 's/.*primary (\([0-9.]*\) deg) 0 % of its circle.*/\1/' <<<"$line")
        got=$(lit_range "$d" "$w")
        v=unjudged
        if [ -n "$got" ] && awk -v g="$got" -v p="$pp" 'BEGIN { split(g, q, " "); exit !(p < q[1] - 0.5 || p > q[2] + 0.5) }'; then
            v="true: the calibration gives the lit rain at ${got/ /-} deg"
        elif [ -n "$got" ]; then v="false: the calibration gives the lit rain at ${got/ /-} deg"; fi
        printf '%s [%s] || ' "$(cut -c1-300 <<<"$line")" "$v"
    fi
    # The bows line's word on a camera that is not perspective: true when the scene's is not.
    line=$(grep -m1 "^compositor: bows: .*\\(another kind of camera\\|an eye that is not the camera's\\|the rain's eye is not the camera's\\)" "$d/iris.log")
    if [ -n "$line" ]; then
        if [ -s "$d/camera_kind" ]; then v="true: the scene's camera: $(cat "$d/camera_kind")"
        elif grep -q 'another kind of camera' <<<"$line"; then v="false: the scene's camera is perspective"
        else v="unjudged: a perspective camera (glass or an eye elsewhere not measured)"; fi
        printf '%s [%s] || ' "$(cut -c1-300 <<<"$line")" "$v"
    fi
}
export -f judge

# recalib NAME: a scene's calibration read again from its images (work/NAME's c1.exr and rain
# pass), its result's bow fields rewritten: for results made before the calibration's
# curve was measured from its commonest green.
recalib() {
    local d=$OUTD/work/$1 w curve offsph aim edge bow
    [ -s "$d/c1.exr" ] && [ -s "$d/band_dir" ] || return 0
    w=$(cat "$d/band_dir")
    decode_alpha "$d/c1.exr" "$d/alpha.exr" >"$d/curve.txt"
    IFS='|' read -r curve offsph aim <"$d/curve.txt"
    edge=$("$BIN/bowcheck" --alpha-profile "$d/alpha.exr" "$w/rain.exr:$K" 2>/dev/null | awk -F, 'NR > 1 { print $1, $2 }' | edge 2>/dev/null)
    if awk -v a="$edge" -v b="$TAB" 'BEGIN { d = a - b; exit !(a != "" && a != "nan" && a + 0 > 30 && d < 0.25 && d > -0.25) }'; then bow=within
    elif [ -n "$edge" ] && awk -v a="$edge" 'BEGIN { exit !(a + 0 > 30) }'; then bow=off
    else bow=none; edge=""; fi
    if [ -n "$offsph" ] && [ "$offsph" -gt $((W * H / 20)) ] || [ "${curve#no curve}" != "$curve" ]; then bow="uncalibrated"; fi
    awk -F'\t' -v OFS='\t' -v e="$edge" -v b="$bow" -v a="$aim" -v o="$offsph" -v c="$curve" '{ $5 = e; $7 = b; $12 = a; $13 = o; $14 = c; print }' \
        "$d/result.tsv" >"$d/result.new" && mv "$d/result.new" "$d/result.tsv"
}
export -f recalib
if [ "${1:-}" = --recalib ]; then recalib "$2"; exit; fi

# rejudge NAME: a scene's warnings judged again from what work/NAME holds (its log, images
# and calibration), its result's warnings field rewritten: for results made before a judge
# was added.
rejudge() {
    local d=$OUTD/work/$1 w warns wrap
    [ -s "$d/band_dir" ] && [ -s "$d/result.tsv" ] || return 0
    w=$(cat "$d/band_dir")
    wrap=$d/src/corpus_rain.pov # the judges' own renders (plainr) of the wrapper
    export BANDS=$d/bands OUT=$d/out AA=0 TONEMAP=clip RAIN_OUT=1
    plainr() { DECLARES="$1" timeout 120 nice -n 10 "$ROOT/tests/lib/render_plain.sh" "$wrap" $W $H "$2" >/dev/null 2>&1; }
    warns=$(judge "$d" "$w")
    awk -F'\t' -v OFS='\t' -v x="$(field "$warns")" '{ $10 = x; print }' "$d/result.tsv" >"$d/result.new" &&
        mv "$d/result.new" "$d/result.tsv"
}
export -f rejudge
if [ "${1:-}" = --rejudge ]; then rejudge "$2"; exit; fi
if [ "${1:-}" = --run-one ]; then run_one "$2" "$3"; exit; fi

REPORT=0
[ "${1:-}" != --report ] || { REPORT=1; shift; } # the table again from work/, nothing rendered
if [ $REPORT = 1 ]; then
    mapfile -t scenes <"$OUTD/asked.txt"
    cat "$OUTD"/times/*.tsv | LC_ALL=C sort -t$'\t' -k2,2 >"$OUTD/povray_times.tsv"
elif [ $# -gt 0 ]; then
    scenes=()
    for s in "$@"; do scenes+=("${s#"$EX"/}"); done
else
    mapfile -t scenes < <(cd "$EX" && find . -name '*.pov' | sed 's|^\./||' | LC_ALL=C sort)
fi

if [ $REPORT = 0 ]; then
# 1. Plain POV-Ray's time per scene (cached by content).
printf '%s\n' "${scenes[@]}" | xargs -d '\n' -P "$PAR" -n 1 "$0" --measure-one
cat "$OUTD"/times/*.tsv | LC_ALL=C sort -t$'\t' -k2,2 >"$OUTD/povray_times.tsv"


# 2. The rain: each scene POV-Ray rendered in time.
awk -F'\t' '$3 == "ok" { print $2 "\t" $4 }' "$OUTD/povray_times.tsv" >"$OUTD/in_time.tsv"
printf '%s\n' "${scenes[@]}" | LC_ALL=C sort >"$OUTD/asked.txt"
# Quickest first (the most scenes done if it is cut short); CORPUS_RESUME=1: the scenes with
# a result already left as they are.
awk -F'\t' 'NR == FNR { want[$1] = 1; next } ($1 in want) { print $1 "\t" $2 }' "$OUTD/asked.txt" "$OUTD/in_time.tsv" |
    sort -t$'\t' -k2,2g | while IFS=$'\t' read -r r s; do
        [ "${CORPUS_RESUME:-0}" = 1 ] && [ -s "$OUTD/work/$(sed 's|\.pov$||; s|/|_|g' <<<"$r")/result.tsv" ] && continue
        printf '%s\t%s\n' "$r" "$s"
    done |
    xargs -d '\n' -P "$PAR" -n 1 bash -c 'IFS=$'"'"'\t'"'"' read -r r s <<<"$1"; "'"$0"'" --run-one "$r" "$s"' _
fi

# 3. The table: corpus.tsv (every scene asked), corpus.md (the README's table), the counts.
{
    printf 'scene\tpovray_s\tstatus\terror\tedge_deg\ttable_deg\tbow\tdeltae_mean\toutside_px\twarnings\tbows\taim_deg\toff_sphere_px\tworking_curve\tiris_working_space\n'
    while IFS= read -r rel; do
        name=$(sed 's|\.pov$||; s|/|_|g' <<<"$rel")
        if [ -s "$OUTD/work/$name/result.tsv" ] && grep -qF "$rel" "$OUTD/in_time.tsv"; then
            # and the working space iris took (its scene pass's record: 0 = sRGB), against
            # the calibration's, POV-Ray's own
            ig=""
            [ -s "$OUTD/work/$name/band_dir" ] && ig=$(awk '$1 == "gamma" { printf "%g", $2 }' "$(cat "$OUTD/work/$name/band_dir")/iris_scene.txt" 2>/dev/null)
            awk -F'\t' -v OFS='\t' -v ig="$ig" '{ $15 = (ig == "" ? "" : (ig == 0 ? "sRGB" : (ig == 1 ? "linear" : "power " ig))); print }' "$OUTD/work/$name/result.tsv"
        else
            awk -F'\t' -v r="$rel" -v lim="$LIMIT" '$2 == r {
                s = ($3 == "timeout") ? "povray over " lim " s" : ($3 == "failed" ? "povray failed" : "not run")
                if ($3 == "ok") s = "not run"
                printf "%s\t%s\t%s\t%s\t\t\t\t\t\t\t\t\t\t\t\n", r, $4, s, $5 }' "$OUTD/povray_times.tsv"
        fi
    done <"$OUTD/asked.txt"
} >"$OUTD/corpus.tsv"

# said why: the bow not within 0.25 deg and iris said a true thing of it (a warning of its
# own judged true); warned: only warnings the script could not judge; silent: neither;
# not tried: the wrapper could not read the camera (iris never ran: nothing said).
summary=$(awk -F'\t' -v lim="$LIMIT" 'NR > 1 { n++
        if ($3 !~ /^povray/) t++
        if ($3 == "rendered") r++
        iw = $10; gsub(/render: POV-Ray warns[^|]*\|\|/, "", iw) # iris'"'"'s own warnings only
        if ($7 == "within") b++
        else if ($3 == "rendered" && iw ~ /compositor: (warning|bows)[^|]*\[true/) why++
        else if ($3 == "camera unread") unread++
        else if ($3 == "rendered" && iw ~ /compositor: warning/) warned++
        else if ($3 == "rendered") silent++
        if ($3 ~ /^failed|^refused/) f++
        if ($3 == "failed in iris.inc") e++
        if ($3 == "refused by iris.inc") rf++
        if ($3 == "not run") nr++ }
    END { printf "%d scenes tried, %d rendered by POV-Ray in under %d s at 160x120, %d rendered by iris, %d with the bow within 0.25 deg, %d said why (%d more warned of something unjudged, %d said nothing), %d failed (%d errors inside iris.inc, %d refused by an #error of iris.inc), %d not tried (a camera the wrapper cannot read)%s\n",
        n, t, lim, r, b, why, warned, silent, f, e, rf, unread, nr ? sprintf("; %d not run yet (the run cut short)", nr) : "" }' "$OUTD/corpus.tsv")

{
    echo "$summary ($(date -u +%Y-%m-%d), \`make corpus\`; build/corpus/corpus.tsv has every scene)."
    echo
    echo "| scene | POV-Ray s | iris | band 11's primary edge (table $TAB°) | view centre from the antisolar point | ΔE00 outside the rain | warnings (each: true, false or unjudged) |"
    echo "|---|---|---|---|---|---|---|"
    awk -F'\t' 'NR > 1 && $3 !~ /^povray/ {
        st = $3; if ($4 != "") st = st ": " substr($4, 1, 120)
        bow = ($5 != "") ? sprintf("%.2f° (%s)", $5, $7) : $7
        # the working space POV-Ray used (the calibration curve) against the one iris took
        pc = $14; sub(/ \(.*/, "", pc); ic = $15
        if (pc != "" && ic != "" && pc != ic && !(pc ~ /^power/ && ic ~ /^power/ && (substr(pc, 7) - substr(ic, 7))^2 < 1e-4))
            bow = bow "; iris took the working space as " ic ", POV-Ray'"'"'s is " pc
        # each warning in short (after its "warning:" or POV-Ray'"'"'s "Parse Warning:"), its verdict
        n = split($10, a, / \|\| ?/); ws = ""
        for (i = 1; i <= n; i++) {
            if (a[i] !~ /\[/) continue
            v = a[i]; sub(/.*\[/, "", v); sub(/[]:].*/, "", v)
            t = a[i]; sub(/ \[[^[]*$/, "", t)
            if (t ~ /(Warning|warning): /) sub(/.*(Warning|warning): /, "", t)
            if (length(t) > 70) t = substr(t, 1, 67) "..."
            gsub(/\|/, "\\|", t)
            ws = ws (ws == "" ? "" : "; ") t " (" v ")"
        }
        gsub(/\|/, "\\|", st)
        aim = ($12 != "") ? $12 "°" : ""
        if ($7 == "uncalibrated") aim = aim " (" ($14 ~ /^no curve/ ? "its green and blue fit no curve" : $13 " px not the calibration") ")"
        printf "| %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, st, bow, aim, $8, ws }' "$OUTD/corpus.tsv"
    n=$(awk -F'\t' 'NR > 1 && $3 ~ /^povray/' "$OUTD/corpus.tsv" | wc -l)
    echo
    echo "Not rendered by plain POV-Ray in under $LIMIT s at 160x120 ($n): $(awk -F'\t' 'NR > 1 && $3 ~ /^povray/ { printf "%s%s (%s)", n++ ? ", " : "", $1, $3 }' "$OUTD/corpus.tsv")."
} >"$OUTD/corpus.md"
echo "corpus: $summary"
echo "corpus: build/corpus/corpus.tsv, build/corpus/corpus.md"

if [ "${README:-0}" = 1 ]; then
    awk -v f="$OUTD/corpus.md" '/<!-- BEGIN corpus -->/ { print; while ((getline l < f) > 0) print l; skip = 1; next }
        /<!-- END corpus -->/ { skip = 0 } !skip' "$ROOT/docs/corpus.md" >"$OUTD/corpus_doc.new" &&
        mv "$OUTD/corpus_doc.new" "$ROOT/docs/corpus.md"
    echo "corpus: docs/corpus.md's table written"
fi
