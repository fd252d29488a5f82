#!/bin/bash
# sample_scenes.sh — a rainbow in POV-Ray's own sample scenes (Debian's povray-examples),
# each as it ships: a wrapper beside a copy of its folder includes the unedited original
# and appends iris.inc, the rain's sun and a rain shell around the eye over the left half
# of the view. Chosen for variety: old gammas (1.2, 1.3, 2.2, and a #version 3.6 scene
# with none), a #version 3.6 scene with assumed_gamma 1 (skysph1, linear: it was taken as
# sRGB), a sky sphere, a sky object (mtmand), a room with radiosity and an area
# light, isosurfaces, height fields, crand's per-pixel noise, a panoramic camera, a 360 deg
# fisheye (at 480x480: its pixels span 0.75 deg), media clouds (mediasky). In the fisheye
# and mediasky the rain stays above the scene's reflecting floor and water: a surface
# inside the rain reflects it even with Iris_Rain_Reflected=0 (a reflected ray carries the
# media it starts in), at the direct ray's angle, which the render warns of as mixing.
#   - Without rain (the original through make render): no Iris warning.
#   - The rain lit by the scene's own sun (Iris_Scene_Sun, its light_source's location and
#     colour): the render succeeds, says nothing of a shadowed sun, and the pixels the rain
#     does not reach equal a plain POV-Ray render of the original (CIEDE2000 mean < 0.5).
#   - Iris_Sun far beyond a sky object or a room (mtmand, cornell): the shadowed rain is
#     warned of.
#   - The rain lit by a sun placed so that the antisolar point lies 42 deg below the view
#     (the primary crosses the view's centre): the primary's outer edge in band 11 lies
#     within 0.25 deg of the table's, each pixel's angle from a calibration render of
#     POV-Ray itself (a tiny sphere round the eye coding it, for any camera).
. "$(dirname "$0")/../lib/lib.sh"
scratch
export BIN BANDS="$TMP/bands" OUT="$TMP/out"
TABLES=${TABLES:-$ROOT/build/tables}
EX=/usr/share/doc/povray/examples
nb=$(csv_rows "$TABLES/bands.csv")
k=$((nb > 10 ? 10 : nb / 2)) # band 11: 550 nm with the default 15 nm step
tab=$(table_profile $k | edge)

# name|file|camera location|look_at|the scene's sun: location|its colour|scene size[|W H[|rain above]]
# mediasky's sun stands 1e6 away beyond its clouds, media in transparent shells; POV-Ray
# dims the light that reaches media through other media (the rain is media, the ground is
# not), so its light is given below the clouds, 500 along its direction, as the README
# says for a sun beyond what encloses the scene; its rain only above its water.
scenes=(
    "isocacti|advanced/isocacti.pov|<5, 10, -10>|<0, 0, 0>|<-20, 30, -30> * 3|White * 1.5|15"
    "biscuit|advanced/biscuit.pov|<20, 40, 28>|<0, 2, 0>|<-140, 200, 300>|rgb <1, 1, 0.95> * 1.5|50"
    "sunsethf|advanced/sunsethf.pov|<0, 80, -300>|<0, 30, 200>|<-150, 250, -400>|MediumGoldenrod|500|192 144"
    "woodbox|advanced/woodbox.pov|<-5, 10, -15>|<0, 0, 0>|<-50, 25, -50>|White|18"
    "cornell|radiosity/cornell.pov|<27.8, 27.3, -80>|<27.8, 27.3, 0>|<27.8, 54.88, 27.95>|LightColor * 7|80"
    "ash|incdemo/woods/ash.pov|<0, 10, -20>|<0, 1.5, 0>|<50, 30, -20>|White|20"
    "panoramic|camera/panoramic.pov|<8, 10, 5>|<0, 10, 0>|<100, 120, 130>|White * 2|12|192 144"
    "mtmand|advanced/mtmand.pov|<-150, 300, -650>|<-40, 150, 0>|<-400, 300, -60>|MainLight|300|160 120"
    "mediasky|advanced/mediasky.pov|<-5, 1, -25>|<0, 7.5, 0>|vnormalize(vrotate(z, <-12, 8, 0>)) * 500|White * 2|30||0.2"
    "fisheye|camera/fisheye.pov|<1, 4, 3>|<0, 1, 2>|<-5, 10, 10>|White * 2|12|480 480|0.05"
    "skysph1|interior/skysph1.pov|<0, 2.5, -4>|<0, 4, 0>|<5, 10, -60>|White|40"
)
# Scenes whose sun stands inside a sky object (mtmand's sphere of radius 1200), a room
# (the Cornell box) or below clouds (mediasky's, media that POV-Ray dims the light to
# other media by): Iris_Sun, 1e7 away, lights no rain there, or far less.
domes="cornell mtmand mediasky"
[ -d "$EX" ] || { skip "POV-Ray's sample scenes" "$EX is missing (Debian's povray-examples)"; tap_status; exit; }

. "$ROOT/tests/lib/sample_wrapper.sh"
plain() { # NAME DECLARES OUT: a plain POV-Ray render of the wrapper
    AA=0 DECLARES="$2" "$ROOT/tests/lib/render_plain.sh" "$TMP/$1/rain_$1.pov" $W $H "$3" >/dev/null 2>&1
}
render() { # NAME DECLARES OUT_NAME: make render's pipeline on the wrapper; its log in TMP
    AA=0 DECLARES="$2" NAME=$3 "$ROOT/tests/lib/render.sh" "$TMP/$1/rain_$1.pov" $W $H >"$TMP/$3.log" 2>&1
}
pass_dir() { AA=0 DECLARES="$2" band_dir "$TMP/$1/rain_$1.pov" $W $H; }

for entry in "${scenes[@]}"; do
    IFS='|' read -r name file eye look sun colour size wh above <<<"$entry"
    read -r W H <<<"${wh:-96 72}" # finer where the bow's pixels are few (wide cameras, a height field cutting the rain)
    cp -r "$EX/$(dirname "$file")" "$TMP/$name"
    wrapper "$name" "$file" "$eye" "$look" "$sun" "$colour" "$size" "$above" >"$TMP/$name/rain_$name.pov"

    # Plain POV-Ray on the wrapper (with rain; 8x6 pixels, the warning is the parser's):
    # no "other declarations preceding the first #version", the wrapper's first line being
    # the scene's own #version, and Declare= on the command line counting as none.
    if (cd "$TMP/$name" && povray "+Irain_$name.pov" +W8 +H6 -A -D -V -F "+L$ROOT/povinc" "+L$TABLES" \
        Declare=Far_Sun=0) >"$TMP/${name}_pov.log" 2>&1; then
        check "$name: plain povray on the wrapper, no warning of declarations before the first #version" \
            bash -c "! grep -q 'preceding the first #version' '$TMP/${name}_pov.log'"
    else
        not_ok "$name: plain povray renders the wrapper ($(grep -m1 -i 'error' "$TMP/${name}_pov.log"))"
    fi
    # Without rain: no Iris warning, none of declarations before the first #version.
    if render "$name" "Declare=No_Rain=1" "${name}_dry"; then
        check "$name without rain: no Iris warning ($(grep -c 'warning' "$TMP/${name}_dry.log") lines)" \
            bash -c "! grep -q 'compositor: warning\|iris.inc\|preceding the first #version' '$TMP/${name}_dry.log'"
    else
        not_ok "$name without rain renders ($(tail -1 "$TMP/${name}_dry.log"))"
    fi

    # The scene's own sun: no shadow warning, and the image outside the rain is POV-Ray's.
    # The rain's shadow on the scene, real as it is, is left out here (Iris_Rain_Shadows=0).
    if render "$name" "Declare=Iris_Rain_Shadows=0" "${name}_own" && plain "$name" "Declare=No_Rain=1" "$TMP/${name}_plain.exr" &&
        plain "$name" "Declare=Calib=2" "$TMP/${name}_c2.exr" && plain "$name" "Declare=Calib=3" "$TMP/${name}_c3.exr" &&
        oiiotool "$TMP/${name}_c2.exr" "$TMP/${name}_c3.exr" --absdiff -o "$TMP/${name}_mask.exr" 2>/dev/null; then
        check "$name with the scene's own sun: no warning of a shadowed sun" \
            bash -c "! grep -q 'sunlight it would get' '$TMP/${name}_own.log'"
        read -r _ mean _ max _ px _ < <("$BIN/deltae" --mask "$TMP/${name}_mask.exr" "$OUT/${name}_own.exr" "$TMP/${name}_plain.exr")
        check "$name with the scene's own sun: outside the rain ($px pixels) as POV-Ray renders the original, CIEDE2000 mean $mean < 0.5 (max $max)" \
            awk -v m="$mean" -v n="$px" 'BEGIN { exit !(m != "" && m < 0.5 && n > 200) }'
    else
        not_ok "$name renders with rain under its own sun ($(tail -1 "$TMP/${name}_own.log"))"
    fi

    # Iris' own sun, far beyond a sky object or a room's walls the scene's sun stands in:
    # the render says the rain is shadowed.
    case " $domes " in *" $name "*)
        if render "$name" "Declare=Far_Sun=1" "${name}_far"; then
            check "$name with Iris_Sun 1e7 away: the shadowed rain is warned of (it $(grep -o 'gets [^(]*unshadowed' "$TMP/${name}_far.log" | head -1))" \
                grep -q 'compositor: warning: the rain in view gets .* of the sunlight it would get unshadowed' "$TMP/${name}_far.log"
        else
            not_ok "$name renders with Iris_Sun far away ($(tail -1 "$TMP/${name}_far.log"))"
        fi ;;
    esac

    # The bow's place, from a sun that puts it in view, the rain seen directly (a mirror
    # would show it at the direct ray's angle: Iris_Rain_Reflected=0).
    if render "$name" "Declare=Bow_Sun=1 Declare=Iris_Rain_Reflected=0" "${name}_bow" &&
        plain "$name" "Declare=Bow_Sun=1 Declare=Calib=1" "$TMP/${name}_c1.exr"; then
        w=$(pass_dir "$name" "Declare=Bow_Sun=1 Declare=Iris_Rain_Reflected=0")
        check "$name: no Iris warning with the rain seen directly" bash -c "! grep -q 'compositor: warning\|iris.inc' '$TMP/${name}_bow.log'"
        img=$("$BIN/bowcheck" --alpha-profile "$TMP/${name}_c1.exr" "$w/rain.exr:$k" | awk -F, 'NR > 1 { print $1, $2 }' | edge)
        check "$name: band $((k + 1))'s primary ends at $img deg from the antisolar point, the table's at $tab deg (within 0.25 deg)" \
            within "$img" "$tab" 0.25
    else
        not_ok "$name renders with the bow in view ($(tail -1 "$TMP/${name}_bow.log"))"
    fi
done
tap_status
