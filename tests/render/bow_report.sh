#!/bin/bash
# bow_report.sh — each render says where the bows fall (compositor/bowview.c, from the grey
# pass's angles and the light probe's azimuths), checked against the camera model of
# common/view.c (bowcheck --bows): in the classic scene the antisolar point within 0.25
# pixel of where the camera puts it, and the primary's and secondary's shares of their
# circles in view within 0.03 of the circles' crossings with the rain's pixels; a camera
# that is not a perspective one (a fisheye) gets no made-up point, only the rain pixel
# nearest to it, and its bows' shares still; Iris_Bow_Shell puts rain where the bows are,
# both whole in that view, and none nearer the antisolar point; its edges fade (no step).
# Iris_Bow_Where predicts what the render locates, Iris_Bow_Sun puts the primary in view
# (or warns why it cannot); rain seen in a mirror is counted apart and said to be.
. "$(dirname "$0")/../lib/lib.sh"
scratch
export BIN BANDS="$TMP/bands" OUT="$TMP/out"
TABLES=${TABLES:-$ROOT/build/tables}
val() { awk -F= -v k="$1" '$1 == k { print $2 }' "$2"; }
if AA=0 "$ROOT/tests/lib/render.sh" "$ROOT/tests/scenes/rainbow.pov" 160 120 >"$TMP/r.log" 2>&1; then
    w=$(ls -d "$BANDS"/rainbow-*/160x120-fast-*)
    b=$w/bows.txt
    check "the render says where the bows fall" grep -q '^compositor: bows: the antisolar point is at pixel ([0-9]*, [0-9]*), in the view; primary' "$TMP/r.log"
    read -r x y p s < <("$BIN/bowcheck" --bows "$w/iris_view.txt" "$w/rain.exr:10" "$(val primary_deg "$b")" "$(val secondary_deg "$b")")
    check "the antisolar point at ($(val antisolar_x "$b"), $(val antisolar_y "$b")), the camera's at ($x, $y), within 0.25 px (fit error $(val fit_rms_px "$b") px)" \
        bash -c "within '$(val antisolar_x "$b")' '$x' 0.25 && within '$(val antisolar_y "$b")' '$y' 0.25"
    check "the primary ($(val primary_deg "$b") deg): $(val primary_in_view "$b") of its circle in view, the camera model's $p (within 0.03)" \
        within "$(val primary_in_view "$b")" "$p" 0.03
    check "the secondary ($(val secondary_deg "$b") deg): $(val secondary_in_view "$b") of its circle in view, the camera model's $s (within 0.03)" \
        within "$(val secondary_in_view "$b")" "$s" 0.03
    check "the bows are partly in view (shares between 0.1 and 0.9)" \
        awk -v p="$p" -v s="$s" 'BEGIN { exit !(p > 0.1 && p < 0.9 && s > 0.1 && s < 0.9) }'
else
    not_ok "the classic scene renders ($(tail -1 "$TMP/r.log"))"
fi
# The classic scene's compositor run again on its passes, changed: its command line from its
# record (composite.rec), the outputs into $TMP. recompose NAME [FILE=REPLACEMENT...]: each
# pass FILE of the band folder replaced; NAME.log, NAME.bows.
recompose() {
    local name=$1 a args=()
    shift
    while IFS= read -r a; do
        case "$a" in --png=* | --exr=* | --rain-out=* | --bows=* | --reads=* | --quiet) continue ;; esac
        for r in "$@"; do [[ $a == *"/${r%%=*}" ]] && a="${a%%=*}=${r#*=}"; done
        args+=("$a")
    done < <(sed -n 's/^key arg //p' "$w/composite.rec")
    "${args[@]}" --exr="$TMP/$name.exr" --bows="$TMP/$name.bows" >"$TMP/$name.log" 2>&1
}
if [ -n "${w:-}" ] && [ -s "$w/composite.rec" ]; then
    # NaN in the light probe's left half (POV-Ray's media can give them, advanced/abyss.pov's
    # do): that rain's way of being seen is not known, not "in a mirror".
    read -r pw ph < <(oiiotool --info "$w/pass_light.exr" | sed -n 's/.* \([0-9]*\) x *\([0-9]*\),.*/\1 \2/p')
    oiiotool --pattern constant:color=nan,nan,nan $((pw / 2))x"$ph" 3 "$w/pass_light.exr" --paste +0+0 -o "$TMP/nan_light.exr"
    if recompose nan "pass_light.exr=$TMP/nan_light.exr"; then
        check "NaN in half the light probe: that rain counted as not known ($(val rain_unknown_subpixels "$TMP/nan.bows") of $(val rain_seen_subpixels "$TMP/nan.bows") sub-pixels, over a third), none more said seen in a mirror ($(val rain_mirrored_subpixels "$TMP/nan.bows"), as without: $(val rain_mirrored_subpixels "$b"))" \
            awk -v u="$(val rain_unknown_subpixels "$TMP/nan.bows")" -v n="$(val rain_seen_subpixels "$TMP/nan.bows")" -v m="$(val rain_mirrored_subpixels "$TMP/nan.bows")" -v m0="$(val rain_mirrored_subpixels "$b")" \
            'BEGIN { exit !(u != "" && u > n / 3 && m <= m0) }'
        check "NaN in half the light probe: the report says so, and the antisolar point is still located from the other half ($(val antisolar_x "$TMP/nan.bows"), $(val antisolar_y "$TMP/nan.bows")), within 0.25 px of where it is without ($(val antisolar_x "$b"), $(val antisolar_y "$b"))" \
            bash -c "grep -q '^compositor: bows: [0-9]* % of the rain in view lies where the light probe has NaN values' '$TMP/nan.log' && within '$(val antisolar_x "$TMP/nan.bows")' '$(val antisolar_x "$b")' 0.25 && within '$(val antisolar_y "$TMP/nan.bows")' '$(val antisolar_y "$b")' 0.25"
    else
        not_ok "the compositor runs on a light probe with NaN ($(tail -1 "$TMP/nan.log"))"
    fi
    # The scene's own media inside the rain's container, lit otherwise with the rain in them
    # than without (advanced/abyss.pov's sea), add to the grey pass's moments: 1 % of S added
    # to S u (green media) moves every angle by 1.8 deg and makes every variance read below
    # its footprint's, and a warning says so; the classic scene has none.
    oiiotool "$w/pass_grey.exr" "$w/pass_base.exr" --sub --ch "R=0.0,G=R,B=0.0" --mulc 0.01 "$w/pass_grey.exr" --add -o "$TMP/grey_media.exr"
    if recompose media "pass_grey.exr=$TMP/grey_media.exr"; then
        check "1 % of the rain's light added to the grey pass's S u: the angles said unsettled (median $(val unsettled_deg2 "$TMP/media.bows") deg^2 off the footprint's; the classic scene's $(val unsettled_deg2 "$b")), MODE=bands advised" \
            bash -c "grep -q '^compositor: warning: the grey pass reads the angles of the rain seen directly unsettled .* MODE=bands' '$TMP/media.log' && ! grep -q 'unsettled' '$TMP/r.log'"
    else
        not_ok "the compositor runs on a grey pass with media in it ($(tail -1 "$TMP/media.log"))"
    fi
    # A grey pass whose angles are unsettled (the scene's own media: S u ten times S) over a
    # band of columns: from a twentieth of the rain on, a warning; below, none.
    read -r gw gh < <(oiiotool --info "$w/pass_grey.exr" | sed -n 's/.* \([0-9]*\) x *\([0-9]*\),.*/\1 \2/p')
    for cols in $((gw / 4)) 2; do
        oiiotool "$w/pass_grey.exr" "$w/pass_base.exr" --sub --ch "R=0.0,G=R,B=0.0" --mulc 10 "$w/pass_grey.exr" --add \
            --cut "${cols}x$gh+$((gw / 2))+0" "$w/pass_grey.exr" --paste +$((gw / 2))+0 -o "$TMP/grey_$cols.exr"
        if recompose "unsettled_$cols" "pass_grey.exr=$TMP/grey_$cols.exr"; then
            u=$(val rain_unreadable_subpixels "$TMP/unsettled_$cols.bows") n=$(val rain_seen_subpixels "$TMP/unsettled_$cols.bows")
            if [ "$cols" -gt 2 ]; then
                check "a grey pass unsettled over $cols columns: $u of $n rain sub-pixels at no angle a ray has (a twentieth or more), and a warning says the bows may be off" \
                    bash -c "awk -v u='$u' -v n='$n' 'BEGIN { exit !(u != \"\" && n > 0 && 20 * u > n && 2 * u < n) }' && grep -q '^compositor: warning: [0-9]* % of what the grey pass sees as the rain.s light gives an angle no ray can have: .* moves the bows off their angles' '$TMP/unsettled_$cols.log'"
            else
                check "a grey pass unsettled over $cols columns: $u of $n rain sub-pixels (under a twentieth), no warning" \
                    bash -c "awk -v u='$u' -v n='$n' 'BEGIN { exit !(u != \"\" && u > 0 && 20 * u <= n) }' && ! grep -q 'gives an angle no ray can have' '$TMP/unsettled_$cols.log'"
            fi
        else
            not_ok "the compositor runs on an unsettled grey pass ($(tail -1 "$TMP/unsettled_$cols.log"))"
        fi
    done
fi
# A 180 deg fisheye looking at the antisolar point: the rain all round it.
cat >"$TMP/fisheye.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 }
#include "iris.inc"
#declare Eye = <0, 0, 0>;
camera { fisheye location Eye look_at <0, 0, 1> angle 180 }
Iris_Sun(<0, 0, -1>, 1)
Iris_Rain(difference { sphere { Eye, 100 } sphere { Eye, 50 } }, Eye, 0.002)
POV
if AA=0 "$ROOT/tests/lib/render.sh" "$TMP/fisheye.pov" 96 96 >"$TMP/f.log" 2>&1; then
    b=$(ls -d "$BANDS"/fisheye-*/96x96-fast-*)/bows.txt
    check "a fisheye: no antisolar point made up (fitted=$(val fitted "$b"), fit error $(val fit_rms_px "$b") px)" test "$(val fitted "$b")" = 0
    check "a fisheye: the rain pixel nearest the antisolar point sees it $(val nearest_deg "$b") deg away (< 2), at ($(val nearest_x "$b"), $(val nearest_y "$b")), the image's centre" \
        bash -c "within '$(val nearest_deg "$b")' 1 1 && within '$(val nearest_x "$b")' 48 2 && within '$(val nearest_y "$b")' 48 2"
    check "a fisheye: the whole primary in view ($(val primary_in_view "$b"))" within "$(val primary_in_view "$b")" 1 0.001
    check "a fisheye: the report says it" grep -q '^compositor: bows: the antisolar point is [0-9.]* deg from the rain pixel .* (not located: the rain.s angles fit no perspective camera' "$TMP/f.log"
else
    not_ok "a fisheye renders ($(tail -1 "$TMP/f.log"))"
fi
# Iris_Bow_Shell: the rain only where the bows are, both whole under the same fisheye.
sed -i 's/^Iris_Rain(.*/Iris_Rain(Iris_Bow_Shell(Eye, 50, 100), Eye, 0.002)/' "$TMP/fisheye.pov"
if AA=0 "$ROOT/tests/lib/render.sh" "$TMP/fisheye.pov" 96 96 >"$TMP/s.log" 2>&1; then
    b=$(ls -td "$BANDS"/fisheye-*/96x96-fast-* | head -1)/bows.txt
    lo=$(awk '/Iris__Band_Bow1_Deg/ { gsub(/.*\{|\}.*/, ""); n = split($0, a, ","); m = a[1]; for (i = 2; i <= n; i++) if (a[i] + 0 < m + 0) m = a[i]; print m }' "$TABLES/iris_bands.inc")
    check "Iris_Bow_Shell: no rain nearer the antisolar point than 8 deg inside the primary, where its fade ends ($(val nearest_deg "$b") deg, primary $lo deg at the shortest band)" \
        awk -v n="$(val nearest_deg "$b")" -v lo="$lo" 'BEGIN { exit !(n != "" && n > lo - 8 - 1.5 && n < lo - 8 + 1.5) }'
    check "Iris_Bow_Shell: both bows whole in view ($(val primary_in_view "$b"), $(val secondary_in_view "$b"))" \
        bash -c "within '$(val primary_in_view "$b")' 1 0.001 && within '$(val secondary_in_view "$b")' 1 0.001"
else
    not_ok "a fisheye with Iris_Bow_Shell renders ($(tail -1 "$TMP/s.log"))"
fi
# Iris_Bow_Where's prediction against the render's located bow, for a few cameras (rain
# all round the eye, so each circle's share of the view is the camera's): the antisolar
# point's pixel within 0.5 px, each circle's share of the view within 0.03; Iris_Bow_Sun
# (cameras 0, 3 and 5) puts the primary in view, its top (azimuth 90) among its arcs, with
# the sun above the horizon even for a camera looking up 50 deg (camera 3), and for one
# looking straight down its sky (camera 5: POV-Ray keeps its right vector then, as
# Iris_Bow_Sun does).
cat >"$TMP/where.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 }
#include "iris.inc"
#declare Eye = <0, 0, 0>;
#switch (Cam)
  #case (0) #declare Look = <0, 0.1, 1>; #declare Ang = 90; #declare Sun = Iris_Bow_Sun(Eye, Look, Ang); #break
  #case (1) #declare Look = <0.3, 0.2, 1>; #declare Ang = 100; #declare Sun = <0.5, 0.4, -1>; #break
  #case (2) #declare Look = <-1, -0.3, 0.4>; #declare Ang = 70; #declare Sun = <1, 0.7, 0.2>; #break
  #case (3) #declare Look = <0, tan(radians(50)), 1>; #declare Ang = 90; #declare Sun = Iris_Bow_Sun(Eye, Look, Ang); #break
  #case (4) #declare Look = <0, tan(radians(80)), 1>; #declare Ang = 30; #declare Sun = Iris_Bow_Sun(Eye, Look, Ang); #break
  #case (5) #declare Look = <0, -1, 0>; #declare Ang = 90; #declare Sun = Iris_Bow_Sun(Eye, Look, Ang); #break
#end
#debug concat("where-test: sun ", vstr(3, vnormalize(Sun), " ", 0, 6), "\n")
Iris_Bow_Where(Eye, Look, Ang, Sun)
camera { location Eye look_at Look angle Ang right x * image_width / image_height }
Iris_Sun(Sun, 1)
Iris_Rain(difference { sphere { Eye, 100 } sphere { Eye, 50 } }, Eye, 0.002)
POV
for cam in 0 1 2 3 5; do
    if w=$(AA=0 DECLARES="Declare=Cam=$cam" render_dir "$TMP/w$cam.log" "$TMP/where.pov" 160 120); then
        b=$w/bows.txt
        # The #debug line of the scene pass, as POV-Ray wraps it, joined.
        line=$(tr -d '\n' <"$w/pass_scene.log" | grep -o 'iris.inc: Iris_Bow_Where: [^%]*%[^%]*% of its circle' | head -1)
        px=$(sed -n 's/.*pixel (\([-0-9.]*\), \([-0-9.]*\)).*/\1 \2/p' <<<"$line")
        pp=$(sed -n 's/.*primary ([0-9.]* deg) in view, \([0-9]*\) %.*/\1/p' <<<"$line")
        ps=$(sed -n 's/.*secondary ([0-9.]* deg) in view, \([0-9]*\) %.*/\1/p' <<<"$line")
        read -r x y <<<"$px"
        if [ "$cam" = 1 ]; then
            said=$(grep '^render: iris.inc: Iris_Bow_Where: ' "$TMP/w1.log")
            check "camera 1: iris says Iris_Bow_Where's line once, as it is in the scene pass's log" \
                test -n "$line" -a "$said" = "render: $line"
        fi
        check "camera $cam: Iris_Bow_Where's antisolar point ($x, $y) where the render locates it ($(val antisolar_x "$b"), $(val antisolar_y "$b")), within 0.5 px" \
            bash -c "within '$(val antisolar_x "$b")' '$x' 0.5 && within '$(val antisolar_y "$b")' '$y' 0.5"
        check "camera $cam: Iris_Bow_Where's primary $pp % of its circle in view, the render's $(val primary_in_view "$b") (within 0.03)" \
            within "$(val primary_in_view "$b")" "$(awk -v p="$pp" 'BEGIN { if (p != "") print p / 100 }')" 0.03
        check "camera $cam: Iris_Bow_Where's secondary $ps % of its circle in view, the render's $(val secondary_in_view "$b") (within 0.03)" \
            within "$(val secondary_in_view "$b")" "$(awk -v p="$ps" 'BEGIN { if (p != "") print p / 100 }')" 0.03
        if [ "$cam" = 5 ]; then
            # Looking straight down no bow's top can be in view: the primary passes through
            # the view's centre, the antisolar point its radius below it (towards the
            # image's bottom, 80 px a unit of tan at 90 deg over 160 px), the sun above the horizon.
            sy=$(tr -d '\n' <"$w/pass_scene.log" | sed -n 's/.*where-test: sun [-0-9.]* \([-0-9.]*\) .*/\1/p' | head -1)
            want=$(awk -v p="$(val primary_deg "$b")" 'BEGIN { printf "%.2f", 60 + 80 * sin(p * atan2(0, -1) / 180) / cos(p * atan2(0, -1) / 180) }')
            check "camera 5 (straight down): Iris_Bow_Sun's sun above the horizon (y $sy), the primary through the view's centre (antisolar point at y $(val antisolar_y "$b"), $want wanted, within 1 px)" \
                bash -c "within '$(val antisolar_y "$b")' '$want' 1 && within '$(val antisolar_x "$b")' 80 1 && awk -v sy='$sy' 'BEGIN { exit !(sy > 0) }'"
        fi
        if [ "$cam" = 0 ] || [ "$cam" = 3 ]; then
            sy=$(tr -d '\n' <"$w/pass_scene.log" | sed -n 's/.*where-test: sun [-0-9.]* \([-0-9.]*\) .*/\1/p' | head -1)
            arcs=$(grep '^primary_arc' "$b" | cut -d= -f2 | tr '\n' ' ')
            check "camera $cam: Iris_Bow_Sun's sun above the horizon (y $sy), the primary in view ($(val primary_in_view "$b")), its top among its arcs ($arcs)" \
                awk -v sy="$sy" -v p="$(val primary_in_view "$b")" -v a="$arcs" 'BEGIN { top = 0; n = split(a, r, " ")
                    for (i = 1; i <= n; i++) { split(r[i], e, "-"); f = e[1] + 0; t = e[2] + 0
                        if ((f <= t && f <= 90 && 90 <= t) || (f > t && (90 >= f || 90 <= t))) top = 1 }
                    exit !(sy != "" && sy > 0 && p > 0.1 && top) }'
        fi
    else
        not_ok "camera $cam renders ($(tail -1 "$TMP/w$cam.log"))"
    fi
done
# Iris_Bow_Shell's edges fade: along a row from the antisolar point (the image's centre,
# 130 deg wide, 480 px: 0.15-0.6 deg a pixel), each band's largest pixel-to-pixel jump of
# the rain's light (RAIN_OUT=1's rain.exr) inside the shell's inner edge (3 deg inside the
# shortest band's primary on) under 0.15 of that band's largest across its primary, and
# outside its outer edge under 0.02 (the hard-edged shell: 0.36 and 0.053).
cat >"$TMP/fade.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 }
#include "iris.inc"
#declare Eye = <0, 0, 0>;
Iris_Sun(<0, 0, -1>, 1)
Iris_Camera(Eye, <0, 0, 1>, 130)
#declare Unused = Iris_Bow_Shell(Eye, 10, 20);  // a shell made twice: the last one counts
Iris_Rain(Iris_Bow_Shell(Eye, 50, 100), Eye, 0.004)
POV
if w=$(AA=0 RAIN_OUT=1 render_dir "$TMP/fade.log" "$TMP/fade.pov" 480 12); then
    b1=$(sed -n 's/.*Iris__Band_Bow1_Deg = array\[[0-9]*\] {\(.*\)};/\1/p' "$TABLES/iris_bands.inc" | tr -d ' ')
    b2=$(sed -n 's/.*Iris__Band_Bow2_Deg = array\[[0-9]*\] {\(.*\)};/\1/p' "$TABLES/iris_bands.inc" | tr -d ' ')
    read -r ri ki ro ko < <(oiiotool --dumpdata "$w/rain.exr" | awk -v W=480 -v H=12 -v F=130 -v B1="$b1" -v B2="$b2" -f "$ROOT/tests/lib/shell_jumps.awk")
    check "Iris_Bow_Shell's inner edge fades: its largest jump $ri of the primary's (band $ki) < 0.15" \
        awk -v r="$ri" 'BEGIN { exit !(r != "" && r < 0.15) }'
    check "Iris_Bow_Shell's outer edge fades: its largest jump $ro of the primary's (band $ko) < 0.02" \
        awk -v r="$ro" 'BEGIN { exit !(r != "" && r < 0.02) }'
else
    not_ok "Iris_Bow_Shell seen from its antisolar point renders ($(tail -1 "$TMP/fade.log"))"
fi
# A camera looking up 80 deg with a 30 deg lens: no sun above the horizon puts the primary
# in view; Iris_Bow_Sun warns and gives the sun 1 deg above the horizon behind the camera.
if w=$(AA=0 DECLARES="Declare=Cam=4" render_dir "$TMP/w4.log" "$TMP/where.pov" 32 24); then
    sy=$(tr -d '\n' <"$w/pass_scene.log" | sed -n 's/.*where-test: sun [-0-9.]* \([-0-9.]*\) .*/\1/p' | head -1)
    check "camera 4 (80 deg up): Iris_Bow_Sun warns that no sun above the horizon puts the primary in view, its sun 1 deg up (y $sy)" \
        bash -c "grep -q 'Iris_Bow_Sun: the camera looks 80.0 deg up.*no sun above the horizon puts the primary in view' '$TMP/w4.log' &&
                 awk -v sy='$sy' 'BEGIN { exit !(sy > 0.0170 && sy < 0.0180) }'"
else
    not_ok "camera 4 renders ($(tail -1 "$TMP/w4.log"))"
fi
# Rain seen in a mirror: the report counts only the rain seen directly (the light probe
# sees no rain in mirrors) and says how much is seen in mirrors, not a kind of camera. A
# mirror across 85 % of the view (the rain behind the camera in it, the rest seen directly
# on either side): the antisolar point located from that rest where Iris_Bow_Where puts
# it, within 0.5 px; a mirror across all of it: no rain seen directly, said so.
cat >"$TMP/mirror.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 }
#include "iris.inc"
#declare Eye = <0, 0, 0>;
#declare Look = <0, 0, 1>;
camera { location Eye look_at Look angle 60 right x * image_width / image_height }
#declare Sun = Iris_Bow_Sun(Eye, Look, 60);
Iris_Sun(Sun, 1)
Iris_Bow_Where(Eye, Look, 60, Sun)
#ifndef (Half) #declare Half = 2.45; #end
box { <-Half, -10, 5>, <Half, 10, 5.01> pigment { rgb 0 } finish { ambient 0 diffuse 0 reflection 1 } }
Iris_Rain(difference { sphere { Eye, 100 } sphere { Eye, 50 } }, Eye, 0.002)
POV
if w=$(AA=0 render_dir "$TMP/m1.log" "$TMP/mirror.pov" 160 120); then
    b=$w/bows.txt
    line=$(grep -m1 '^compositor: bows:' "$TMP/m1.log")
    check "a mirror across 85 % of the view: the report says how much of the rain is seen directly, the rest in mirrors (${line#compositor: bows: })" \
        grep -q '^compositor: bows: the antisolar point is at pixel ([0-9]*, [0-9]*), below the view; of the rain seen directly (1[0-9] % of the rain in view; the rest seen in mirrors or water): primary' "$TMP/m1.log"
    check "a mirror across 85 % of the view: $(val rain_mirrored_subpixels "$b") of $(val rain_seen_subpixels "$b") rain sub-pixels seen in it (over 75 %)" \
        awk -v m="$(val rain_mirrored_subpixels "$b")" -v n="$(val rain_seen_subpixels "$b")" 'BEGIN { exit !(n > 0 && m > 0.75 * n) }'
    px=$(tr -d '\n' <"$w/pass_scene.log" | sed -n 's/.*Iris_Bow_Where: .*pixel (\([-0-9.]*\), \([-0-9.]*\)).*/\1 \2/p' | head -1)
    read -r x y <<<"$px"
    check "a mirror across 85 % of the view: the antisolar point located from the rain seen directly ($(val antisolar_x "$b"), $(val antisolar_y "$b")) where Iris_Bow_Where puts it ($x, $y), within 0.5 px" \
        bash -c "within '$(val antisolar_x "$b")' '$x' 0.5 && within '$(val antisolar_y "$b")' '$y' 0.5"
else
    not_ok "a mirror across 85 % of the view renders ($(tail -1 "$TMP/m1.log"))"
fi
if AA=0 DECLARES="Declare=Half=10" "$ROOT/tests/lib/render.sh" "$TMP/mirror.pov" 160 120 >"$TMP/m2.log" 2>&1; then
    line=$(grep -m1 '^compositor: bows:' "$TMP/m2.log")
    check "a mirror across the whole view: no rain seen directly, said so, no kind of camera named (${line#compositor: bows: })" \
        bash -c "grep -q '^compositor: bows: no rain is seen directly: all the rain in view is seen in mirrors or water' '$TMP/m2.log' && ! grep -q 'kind of camera' '$TMP/m2.log'"
else
    not_ok "a mirror across the whole view renders ($(tail -1 "$TMP/m2.log"))"
fi
# Rain seen through a glass ball filling the view of a perspective camera: not located,
# and the report says glass, not another kind of camera.
cat >"$TMP/glass.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 10 }
#include "iris.inc"
#declare Eye = <0, 0, 0>;
camera { location Eye look_at z angle 60 right x * image_width / image_height }
Iris_Sun(Iris_Bow_Sun(Eye, z, 60), 1)
sphere { 10 * z, 7 pigment { rgbf 1 } finish { ambient 0 diffuse 0 } interior { ior 1.5 } }
Iris_Rain(difference { sphere { Eye, 100 } sphere { Eye, 50 } }, Eye, 0.002)
POV
if AA=0 "$ROOT/tests/lib/render.sh" "$TMP/glass.pov" 160 120 >"$TMP/g.log" 2>&1; then
    line=$(grep -m1 '^compositor: bows:' "$TMP/g.log")
    check "a glass ball filling a perspective camera's view: glass said, no kind of camera named (${line#compositor: bows: })" \
        bash -c "grep -q '^compositor: bows: .*through glass' '$TMP/g.log' && ! grep -q 'kind of camera' '$TMP/g.log'"
else
    not_ok "a glass ball renders ($(tail -1 "$TMP/g.log"))"
fi
# A lens too narrow for the bows (40 deg, looking at the antisolar point): no bow in view,
# and a warning says so with the lit rain's angles, the view's own: 0 at its centre, at
# its corners atan(1.25 tan 20 deg) = 24.46 deg (4:3). The classic scene has no such warning.
cat >"$TMP/narrow.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 }
#include "iris.inc"
#declare Eye = <0, 0, 0>;
camera { location Eye look_at <0, 0, 1> angle 40 right 4/3 * x up y }
Iris_Sun(<0, 0, -1>, 1)
Iris_Rain(difference { sphere { Eye, 100 } sphere { Eye, 50 } }, Eye, 0.002)
POV
if AA=0 "$ROOT/tests/lib/render.sh" "$TMP/narrow.pov" 80 60 >"$TMP/n.log" 2>&1; then
    b=$(ls -d "$BANDS"/narrow-*/80x60-fast-*)/bows.txt
    corner=$(awk 'BEGIN { printf "%.3f", atan2(1.25 * sin(20 * atan2(0, -1) / 180) / cos(20 * atan2(0, -1) / 180), 1) * 180 / atan2(0, -1) }')
    check "a lens too narrow for the bows: a warning that no bow is in view" \
        grep -q '^compositor: warning: no bow is in view: the lit rain seen directly lies [0-9.]* to [0-9.]* deg' "$TMP/n.log"
    check "its lit rain from $(val nearest_deg "$b") deg (the view's centre: < 1) to $(val farthest_deg "$b") deg (its corner: $corner, within 0.5)" \
        bash -c "within '$(val nearest_deg "$b")' 0 1 && within '$(val farthest_deg "$b")' '$corner' 0.5"
    check "the classic scene, its bows in view, has no such warning" bash -c "! grep -q 'no bow is in view' '$TMP/r.log'"
else
    not_ok "a narrow lens renders ($(tail -1 "$TMP/n.log"))"
fi
# A mesh camera (each pixel's ray from a face of its mesh, here a plane of small triangles in
# front of the eye): POV-Ray's own warning names it, and iris says that its rays do not
# leave from the rain's eye and that the light probe is sent other rays, and reports no bows
# (before, the probe's other rays read as all the rain seen in mirrors).
cat >"$TMP/mesh.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 }
#include "iris.inc"
#declare Eye = <0, 1, 0>;
camera {
  mesh_camera { 1 0
    mesh {
      #for (J, 0, 17)
        #for (I, 0, 23)
          #local P = Eye + <(I - 11.5) / 12, (8.5 - J) / 12, 0>;
          triangle { P, P + <0.01, 0, 0>, P + <0, 0.01, 0> }
        #end
      #end
    }
  }
  location <0, 0, 0.001>
  direction <0, 0, 1>
}
Iris_Sun(<0, 0.3, -1>, 1)
plane { y, 0 pigment { rgb 0.3 } finish { ambient 0 diffuse 0.8 } }
Iris_Rain(Iris_Bow_Shell(Eye, 50, 100), Eye, 0.004)
POV
if AA=0 "$ROOT/tests/lib/render.sh" "$TMP/mesh.pov" 24 18 >"$TMP/mesh.log" 2>&1; then
    check "a mesh camera: iris says its rays do not leave from the rain's eye and the probe is sent other rays, and reports no bows" \
        bash -c "grep -q '^compositor: warning: the scene.s camera is a mesh camera (POV-Ray says so): .*not from the rain.s eye.* the light probe, a quarter of the size across, is sent other rays' '$TMP/mesh.log' && ! grep -q '^compositor: bows:' '$TMP/mesh.log'"
    check "the classic scene's camera is not said to be a mesh camera" bash -c "! grep -q 'mesh camera' '$TMP/r.log'"
else
    not_ok "a mesh camera renders ($(tail -1 "$TMP/mesh.log"))"
fi
# Rain in a closed room, the sun outside: no light of the rain reaches the image, and a
# warning says so (before, nothing was said).
cat >"$TMP/room.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 }
#include "iris.inc"
#declare Eye = <0, 1, 0>;
camera { location Eye look_at <0, 1, 1> angle 90 right 4/3 * x up y }
Iris_Sun(<0, 1, -1>, 1)
Iris_Rain(box { <-4, 0.1, 1>, <4, 2.9, 4> }, Eye, 0.2)
difference { box { <-5, 0, -5>, <5, 3, 5> } box { <-4.9, 0.05, -4.9>, <4.9, 2.95, 4.9> }
  pigment { rgb 0.5 } finish { Iris_Matte } }
POV
if AA=0 "$ROOT/tests/lib/render.sh" "$TMP/room.pov" 80 60 >"$TMP/room.log" 2>&1; then
    check "rain in a closed room, the sun outside: a warning that no light of the rain reaches the image" \
        grep -q '^compositor: warning: no light of the rain reaches the image' "$TMP/room.log"
    check "the classic scene, its rain lit, has no such warning" bash -c "! grep -q 'no light of the rain' '$TMP/r.log'"
else
    not_ok "rain in a closed room renders ($(tail -1 "$TMP/room.log"))"
fi
# The same room with a window in its ceiling, the rain's box reaching up through the
# ceiling: the light probe's unshadowed light stands at the eye, so the walls and ceiling
# cutting through the rain's box take their share too (before, it stood beyond the box,
# above the ceiling, shadowed as the sun is: nothing was said).
sed 's|Iris_Rain(box { <-4, 0.1, 1>, <4, 2.9, 4> }, Eye, 0.2)|Iris_Rain(box { <-4, 0.1, 1>, <4, 8, 4> }, Eye, 0.2)|
     s|box { <-4.9, 0.05, -4.9>, <4.9, 2.95, 4.9> }|box { <-4.9, 0.05, -4.9>, <4.9, 2.95, 4.9> } box { <-3, 2.9, 1.5>, <3, 3.1, 2.5> }|' \
    "$TMP/room.pov" >"$TMP/window.pov"
if AA=0 "$ROOT/tests/lib/render.sh" "$TMP/window.pov" 80 60 >"$TMP/window.log" 2>&1; then
    pct=$(grep -o 'the rain in view gets [0-9.]* %' "$TMP/window.log" | grep -o '[0-9.]* %' | tr -d ' %')
    check "a window in the ceiling, the rain's box through it: the rain gets ${pct:-no word of its} % of the sunlight (0 < N < 50)" \
        awk -v p="$pct" 'BEGIN { exit !(p != "" && p > 0 && p < 50) }'
else
    not_ok "rain in a room with a window renders ($(tail -1 "$TMP/window.log"))"
fi
tap_status
