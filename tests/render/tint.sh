#!/bin/bash
# tint.sh — a scene that colours the rain's light on its way to the camera (a fog with
# filter: POV-Ray's interior/fog_f.pov has one) is rendered right: iris's tint probe
# (pass_light_tint: the rain lit white at its eye) measures the fog's filter, the
# compositor undoes it in the passes that carry the rain's angle and bands in colour
# channels, and colours the rain's light as POV-Ray colours light from media seen through
# that fog. Checked against the same scene without the fog: the tint said as plain
# POV-Ray's own sunlit media show it through the fog (a shell of isotropic media where the
# rain is, with and without the fog), the rain's angles and the bows' shares where the clear
# scene has them, no shadow said, and the rain's light alone (RAIN_ONLY) per channel the
# clear scene's times that tint, in MODE=fast and MODE=bands.
. "$(dirname "$0")/../lib/lib.sh"
scratch
export BIN BANDS="$TMP/bands" OUT="$TMP/out" AA=0 TONEMAP=clip
val() { awk -F= -v k="$1" '$1 == k { print $2 }' "$2"; }
cat >"$TMP/tint.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 }
#include "iris.inc"
#declare Eye = <0, 1, 0>;
#declare Look = <0, 1, 1>;
camera { location Eye look_at Look angle 60 right x * image_width / image_height }
#declare Sun = Iris_Bow_Sun(Eye, Look, 60);
Iris_Sun(Sun, 1)
plane { y, 0 pigment { rgb 0.3 } finish { ambient 0 diffuse 0.8 } }
sky_sphere { pigment { rgb <0.2, 0.25, 0.3> } }
#ifdef (Probe)
  // POV-Ray's own sunlit media where the rain is: isotropic, white, lit by the sun alone
  // (Probe=2: unlit, the same shell in the way of the fog: the base)
  light_group {
    object { Iris_Bow_Shell(Eye, 50, 100) hollow pigment { rgbt 1 } interior { media { scattering { 1, rgb 0.004 extinction 0 } } } }
    light_source { Eye + 1e4 * vnormalize(Sun), rgb (Probe = 1) parallel point_at Eye }
    global_lights off
  }
#elseif (!No_Rain)
  Iris_Rain(Iris_Bow_Shell(Eye, 50, 100), Eye, 0.004)
#end
#ifdef (Fog) fog { colour rgbft <0.3, 0.5, 0.2, 1, 0> distance 1e5 } #end
POV
# render NAME DECLARES [MODE]: the rain's light alone into $OUT/NAME.exr (EV 6: above the half
# floats' subnormals through the fog), its log NAME.log
render() { NAME=$1 DECLARES="Declare=No_Rain=0 $2" MODE=${3:-fast} RAIN_ONLY=1 EV=6 "$ROOT/tests/lib/render.sh" "$TMP/tint.pov" 96 72 >"$TMP/$1.log" 2>&1; }
# plain NAME DECLARES: plain POV-Ray into $OUT/NAME.exr
plain() { DECLARES="Declare=No_Rain=1 $2" "$ROOT/tests/lib/render_plain.sh" "$TMP/tint.pov" 96 72 "$OUT/$1.exr" >"$TMP/$1.log" 2>&1; }
# chan_sums A [B]: per channel, the mean of A (minus B) ("R G B")
chan_sums() { oiiotool "$@" ${2:+--sub} --printstats 2>/dev/null | awk '/Stats Avg:/ { print $3, $4, $5; exit }'; }
# times A B F: A per channel within 2 % of B times F (each "R G B")
times() { awk -v a="$1" -v b="$2" -v f="$3" 'BEGIN { split(a, x, " "); split(b, y, " "); split(f, z, " ")
    for (i = 1; i <= 3; i++) if (!(y[i] > 0) || (x[i] / (y[i] * z[i]) - 1)^2 > 4e-4) exit 1 }'; }
mkdir -p "$OUT"
if render clear "" && render fog "Declare=Fog=1" && plain p0 "Declare=Probe=2" && plain p1 "Declare=Probe=1" &&
    plain f0 "Declare=Fog=1 Declare=Probe=2" && plain f1 "Declare=Fog=1 Declare=Probe=1"; then
    # POV-Ray's sunlit media through the fog against without it, per channel
    read -r pr pg pb < <(chan_sums "$OUT/p1.exr" "$OUT/p0.exr")
    read -r qr qg qb < <(chan_sums "$OUT/f1.exr" "$OUT/f0.exr")
    f=$(awk -v a="$qr $qg $qb" -v b="$pr $pg $pb" 'BEGIN { split(a, x, " "); split(b, y, " "); printf "%.5f %.5f %.5f", x[1] / y[1], x[2] / y[2], x[3] / y[3] }')
    read -r fr fg fb <<<"$f"
    line=$(grep -m1 '^compositor: the scene colours the rain' "$TMP/fog.log")
    read -r tg tb < <(sed -n 's/.*green \/ red \([0-9.]*\), blue \/ red \([0-9.]*\).*/\1 \2/p' <<<"$line")
    check "the fog's tint said (green / red ${tg:-none}, blue / red ${tb:-none}), as POV-Ray's own sunlit media show it through the fog ($f: $(awk -v r="$fr" -v g="$fg" -v b="$fb" 'BEGIN { printf "%.3f, %.3f", g / r, b / r }')), within 1 %" \
        awk -v r="$fr" -v g="$fg" -v b="$fb" -v tg="$tg" -v tb="$tb" 'BEGIN { exit !(tg != "" && r > 0 && (tg / (g / r) - 1)^2 < 1e-4 && (tb / (b / r) - 1)^2 < 1e-4) }'
    check "the clear scene: no tint said" bash -c "! grep -q 'colours the rain' '$TMP/clear.log'"
    check "through the fog: no shadow said (the light probe's channels untinted)" bash -c "! grep -q 'of the sunlight it would get' '$TMP/fog.log'"
    bc=$(RAIN_ONLY=1 DECLARES="Declare=No_Rain=0" band_dir "$TMP/tint.pov" 96 72)/bows.txt
    bf=$(RAIN_ONLY=1 DECLARES="Declare=No_Rain=0 Declare=Fog=1" band_dir "$TMP/tint.pov" 96 72)/bows.txt
    check "through the fog the rain's angle at the view's centre, nearest the antisolar point, $(val nearest_deg "$bf") deg: the clear scene's $(val nearest_deg "$bc"), within 0.05 deg" \
        within "$(val nearest_deg "$bf")" "$(val nearest_deg "$bc")" 0.05
    check "through the fog the antisolar point, 40 px below the view, where the clear scene has it: ($(val antisolar_x "$bf"), $(val antisolar_y "$bf")) against ($(val antisolar_x "$bc"), $(val antisolar_y "$bc")), within 1 px" \
        bash -c "within '$(val antisolar_x "$bf")' '$(val antisolar_x "$bc")' 1 && within '$(val antisolar_y "$bf")' '$(val antisolar_y "$bc")' 1"
    check "through the fog the primary's and secondary's shares of their circles in view ($(val primary_in_view "$bf"), $(val secondary_in_view "$bf")) the clear scene's ($(val primary_in_view "$bc"), $(val secondary_in_view "$bc")), within 0.03" \
        bash -c "within '$(val primary_in_view "$bf")' '$(val primary_in_view "$bc")' 0.03 && within '$(val secondary_in_view "$bf")' '$(val secondary_in_view "$bc")' 0.03"
    c=$(chan_sums "$OUT/clear.exr") g=$(chan_sums "$OUT/fog.exr")
    check "MODE=fast: the rain's light through the fog per channel ($g) the clear scene's ($c) times the media's tint ($f), within 2 %" times "$g" "$c" "$f"
    # MODE=bands: each band's light (--rain-out, before the tint colours it in RGB, where
    # the bands' rounding through the fog, amplified by the sRGB matrix's negative lobes,
    # is 3 % in red) the clear scene's times the red's tint, every band, as a band in any
    # channel of its pass carries it once its channel's tint is undone
    if RAIN_OUT=1 render clearb "" bands && RAIN_OUT=1 render fogb "Declare=Fog=1" bands; then
        ratios=$(paste <(oiiotool "$(MODE=bands RAIN_ONLY=1 DECLARES="Declare=No_Rain=0 Declare=Fog=1" band_dir "$TMP/tint.pov" 96 72)/rain.exr" --printstats | awk '/Stats Avg:/ { for (i = 3; i <= NF; i++) print $i; exit }') \
            <(oiiotool "$(MODE=bands RAIN_ONLY=1 DECLARES="Declare=No_Rain=0" band_dir "$TMP/tint.pov" 96 72)/rain.exr" --printstats | awk '/Stats Avg:/ { for (i = 3; i <= NF; i++) print $i; exit }') |
            awk '$2 > 0 { printf "%s%.4f", n++ ? " " : "", $1 / $2 }')
        check "MODE=bands: every band's light through the fog the clear scene's times the red's tint ($fr), within 1 % ($ratios)" \
            awk -v r="$ratios" -v f="$fr" 'BEGIN { n = split(r, a, " "); if (n < 10) exit 1; for (i = 1; i <= n; i++) if ((a[i] / f - 1)^2 > 1e-4) exit 1 }'
    else
        not_ok "the scene renders in MODE=bands ($(tail -1 "$TMP/fogb.log"))"
    fi
else
    not_ok "the scene renders with and without its fog, and plain POV-Ray's media ($(tail -qn1 "$TMP"/*.log | tr '\n' ' '))"
fi
tap_status
