#!/bin/bash
# rain_samples.sh — optically thick rain: iris.inc's media samples chosen by the optical
# depth the camera's rays see, and the midpoint rule's exponential taken out, against a
# closed form worked out here, independently of iris.inc.
#
# A slab of rain z0 < z < z0 + T on black, seen along v through a 0.2 deg camera, lit
# by a sun of strength 1000 towards L = (0, 0.864, -0.504), geometric tables (Qsca =
# Qext = 1). The sunlight enters by the near face (L.z < 0), so a drop at depth s along
# the view ray sees the rain before it along the view (optical depth t s) and along the
# sunlight (t s v.z / |L.z|), t = Sigma rho / v.z per unit of depth. The single-scattered
# radiance is
#   pi F p(theta) (Qsca / Qext) (1 - exp(-kappa tau_v)) / kappa,  kappa = 1 + v.z / |L.z|,
# tau_v = Sigma Qext (integral of rho dz) / v.z the view's optical depth across the slab,
# theta the scattering angle (cos theta = L . v). It holds for any density that depends
# on z alone (both exponents grow with the same integral): a uniform slab and one whose
# density rises tenfold from its near face to its far face have the same closed form.
. "$(dirname "$0")/../lib/lib.sh"
scratch
export BIN
TABLES=${TABLES:-$ROOT/build/tables}
LZ=0.503774
k=$(csv_select "$TABLES/bands.csv" index lambda_nm | awk -F, '$2 == 550 { print $1 }')

cat >"$TMP/slab.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 }
#include "iris.inc"
Iris_Sun(<0, 0.863836, -0.503774>, 1000)
#ifndef (View_Deg) #declare View_Deg = 0; #end
Iris_Camera(<0, 0, 0>, <sin(radians(View_Deg)), 0, cos(radians(View_Deg))>, 0.2)
#declare Slab = box { <-100, -50, 10>, <100, 50, 10 + Thick> }
#ifndef (Profile) #declare Profile = 0; #end
#if (Profile = 1)
  // 0.1 at the near face to 1 at the far face: its mean is 0.55.
  Iris_Rain_Fn(Slab, <0, 0, 0>, Slab_Sigma, function(x, y, z) { 0.1 + 0.9 * (z - 10) / Thick })
#elseif (Profile = 2)
  // A layer, 0.1 at both faces and 1 in the middle, mean 0.55.
  Iris_Rain_Fn(Slab, <0, 0, 0>, Slab_Sigma, function(x, y, z) { 0.55 - 0.45 * cos(2 * pi * (z - 10) / Thick) })
#else
  Iris_Rain(Slab, <0, 0, 0>, Slab_Sigma)
#end
#ifdef (Iris_Rain_Samples_Used)
  #fopen Chosen "chosen.txt" write
  #write (Chosen, str(Iris_Rain_Samples_Used, 0, 0), " ", str(Iris_Rain_Depth_Seen, 0, 6), "\n")
  #fclose Chosen
#end
POV

# expect TAU_NORMAL VIEW_DEG: the closed form's radiance at 550 nm (tau_normal: Sigma Qext
# times the integral of rho dz across the slab) and the view's optical depth.
expect() {
    { csv_select "$TABLES/bands.csv" lambda_nm qsca qext | sed 's/^/band,/'
        csv_select "$TABLES/droplet.csv" lambda_nm theta_lo_deg theta_hi_deg phase; } |
        awk -F, -v tn="$1" -v deg="$2" -v lz="$LZ" '
        BEGIN { pi = 3.14159265358979; vz = cos(deg * pi / 180)
            c = -lz * vz; theta = atan2(sqrt(1 - c * c), c) * 180 / pi }
        $1 == "band" { if ($2 == 550) { qs = $3; qe = $4 } next }
        $1 == 550 && $2 <= theta && theta < $3 { s += $4; n++ }
        END { tv = tn / vz; kappa = 1 + vz / lz
            printf "%.6g %.4g\n", 1000 * pi * (s / n) * qs / qe * (1 - exp(-kappa * tv)) / kappa, tv }'
}
# render NAME MODE DECLARES...: the slab's light at 550 nm (the mean of its 8 x 8 pixels),
# and iris.inc's choice ("samples depth") in $TMP/NAME.chosen.
render() {
    name=$1 mode=$2
    shift 2
    if ! TABLES=$TABLES MODE=$mode AA=0 BANDS="$TMP/b-$name" OUT="$TMP/o-$name" DECLARES="$*" \
        "$ROOT/tests/lib/render.sh" "$TMP/slab.pov" 8 8 >"$TMP/$name.log" 2>&1; then
        echo "render failed: $(tail -1 "$TMP/$name.log")" >&2
        return 1
    fi
    work=$(ls -d "$TMP/b-$name"/slab-*/8x8-"$mode"-*)
    cat "$work/chosen.txt" >"$TMP/$name.chosen" 2>/dev/null || echo "? ?" >"$TMP/$name.chosen"
    oiiotool "$work/rain.exr" --ch "$k" --printstats 2>/dev/null | sed -n 's/.*Stats Avg: *\([0-9.e+-]*\) .*/\1/p'
}
# slab NAME MODE TAU_NORMAL VIEW_DEG LIMIT [DECLARES...]: a render against the closed form
# (the ratio kept in $TMP/NAME.ratio).
slab() {
    name=$1 mode=$2 tn=$3 deg=$4 lim=$5
    shift 5
    thick=10
    read -r e tv < <(expect "$tn" "$deg")
    sigma=$(awk -v t="$tn" -v th="$thick" -v g="${PROFILE:-0}" 'BEGIN { printf "%.8g", t / th / (g ? 0.55 : 1) }')
    extra="Declare=Thick=$thick Declare=Slab_Sigma=$sigma Declare=View_Deg=$deg Declare=Profile=${PROFILE:-0}"
    img=$(render "$name" "$mode" $extra "$@")
    read -r n seen <"$TMP/$name.chosen"
    ratio=$(awk -v a="$img" -v b="$e" 'BEGIN { if (a == "" || b <= 0) print "nan"; else printf "%.4f", a / b }')
    how="a ${KIND:-uniform} slab of optical depth $tn"
    [ "$deg" = 0 ] || how="$how seen $deg deg off its normal ($tv along the view)"
    check "$how, MODE=$mode: $img against the closed form's $e, ratio $ratio (within $lim); $n media samples for the depth seen, $seen" \
        awk -v r="$ratio" -v l="$lim" 'BEGIN { exit !(r + 0 == r && r > 1 - l && r < 1 + l) }'
    echo "$ratio" >"$TMP/$name.ratio"
}

# ---- iris.inc's choice, read back from POV-Ray ------------------------------------------
# choose DECLARES...: "samples depth" and the warnings of a parse of the slab.
choose() {
    rm -f "$TMP/chosen.txt"
    (cd "$TMP" && "$BIN/iris" --povray +L"$ROOT/povinc" +L"$TABLES" +Islab.pov +W8 +H8 -D -F -GS -GR "$@" >pov.log 2>&1)
    cat "$TMP/chosen.txt" 2>/dev/null
}
for case in "0.1 6" "1 6" "3 12" "10 40"; do
    read -r tn want <<<"$case"
    read -r n seen < <(choose Declare=Thick=10 Declare=Slab_Sigma="$(awk -v t="$tn" 'BEGIN { print t / 10 }')" Declare=View_Deg=0)
    check "a slab of optical depth $tn: the camera's rays see $seen (within 0.1 %), and get $n media samples: $want or one more (intervals of 0.25 at most, 6 at least)" \
        awk -v s="$seen" -v t="$tn" -v n="$n" -v w="$want" 'BEGIN { exit !(s > 0.999 * t && s < 1.001 * t && (n == w || n == w + 1) && s / n <= 0.25) }'
done
read -r n seen < <(choose Declare=Thick=10 Declare=Slab_Sigma=10 Declare=View_Deg=0)
msg=$(tr '\n' ' ' <"$TMP/pov.log" | tr -s ' ' | grep -o "iris.inc: this rain's optical depth along the camera's rays reaches [^:]*: its 256 media samples")
check "optical depth 100: the cap of 256 samples ($n), with a warning (\"${msg:-none}...\")" test "$n" = 256 -a -n "$msg"
read -r n seen < <(choose Declare=Thick=10 Declare=Slab_Sigma=1 Declare=View_Deg=0 Declare=Iris_Rain_Samples=6)
msg=$(tr '\n' ' ' <"$TMP/pov.log" | tr -s ' ' | grep -o "iris.inc: Iris_Rain_Samples=6 leaves this rain's intervals an optical depth of up to 1.67")
check "optical depth 10 with the scene's Iris_Rain_Samples=6: 6 samples ($n), with a warning (\"${msg:-none}...\")" test "$n" = 6 -a -n "$msg"
read -r n seen < <(choose Declare=Thick=10 Declare=Slab_Sigma=0.1 Declare=View_Deg=0 Declare=Iris_Rain_Samples=6)
check "optical depth 1 with Iris_Rain_Samples=6: 6 samples ($n) and no warning" \
    bash -c "[ '$n' = 6 ] && ! grep -q 'iris.inc: Iris_Rain_Samples' '$TMP/pov.log'"
printf '#version 3.7;\n#declare Iris_Rain_Interval_Depth = 0;\n#include "iris.inc"\n' >"$TMP/bad.pov"
if (cd "$TMP" && ! "$BIN/iris" --povray +L"$ROOT/povinc" +L"$TABLES" +Ibad.pov +W1 +H1 -D -F -GS -GR 2>bad.log) &&
    tr '\n' ' ' <"$TMP/bad.log" | tr -s ' ' | grep -q "Iris_Rain_Interval_Depth=0\.0* is not an optical depth > 0"; then
    ok "Iris_Rain_Interval_Depth=0 is refused with a message naming it"
else
    not_ok "Iris_Rain_Interval_Depth=0 is refused with a message naming it ($(grep -i error "$TMP/bad.log" | head -1))"
fi

# ---- the light, against the closed form -------------------------------------------------
for tn in 0.1 1 3 10; do
    lim=0.01
    [ "$tn" != 10 ] || lim=0.02
    for mode in bands fast; do slab "u$tn-$mode" "$mode" "$tn" 0 "$lim"; done
done
# Slant rays: the view 59.65 deg off the slab's normal (twice the way through it), at
# 104.75 deg from the sun, the middle of a table bin.
for tn in 3 10; do
    lim=0.01
    [ "$tn" != 10 ] || lim=0.02
    slab "s$tn" fast "$tn" 59.65 "$lim"
done
# Densities that change along the ray: rising tenfold from the near face to the far face
# (the exponential's correction is exact for a density linear along each interval), and
# in four layers, where the samples must follow the optical depth.
for profile in "1 graded" "2 layered"; do
    read -r PROFILE KIND <<<"$profile"
    export PROFILE KIND
    for tn in 3 10; do
        lim=0.01
        [ "$tn" != 10 ] || lim=0.02
        slab "p$PROFILE-$tn" fast "$tn" 0 "$lim"
    done
done
PROFILE=2 KIND=layered slab "p2-10-fixed6" fast 10 0 1 Declare=Iris_Rain_Samples=6
a=$(cat "$TMP/p2-10.ratio") b=$(cat "$TMP/p2-10-fixed6.ratio")
check "the layered slab at optical depth 10 needs its samples: with Iris_Rain_Samples=6 it comes out $b of the closed form, off by more than 2 %, and by more than with iris.inc's choice ($a)" \
    awk -v a="$a" -v b="$b" 'BEGIN { da = a - 1; if (da < 0) da = -da; db = b - 1; if (db < 0) db = -db; exit !(db > da && db > 0.02) }'
# ---- the look, where 6 samples were fine already ---------------------------------------
# Against the method before (6 midpoints: Iris_Rain_Samples=6 and the test scene's
# Test_Midpoint) and a converged render (128 midpoints): the classic scene
# (tests/scenes/rainbow.pov: thin rain, 6 samples still, the interval's integral alone)
# within 0.5 % of the converged rain light in the mean and nearer it bin by bin than
# before; the default scene (scenes/rainbow.pov, its own tables; 9 samples now) as a whole
# as it was, CIEDE2000 mean under 0.5 and 99th percentile under 2, as a plain POV-Ray
# render is held to.
OLD="Declare=Iris_Rain_Samples=6 Declare=Test_Midpoint=1"
classic() { # NAME DECLARES: the pass folder of a 160x120 fast render of the classic scene
    local d="$2"
    TABLES=$TABLES MODE=fast AA=0 BANDS="$TMP/b-classic" OUT="$TMP/o-classic-$1" DECLARES="$d" \
        render_dir "$TMP/classic-$1.log" "$ROOT/tests/scenes/rainbow.pov" 160 120
}
mean_light() { oiiotool "$1" --printstats 2>/dev/null | awk '/Stats Avg/ { for (i = 3; i <= NF; i++) if ($i + 0 == $i) { s += $i; n++ } } END { if (n) printf "%.7g", s / n }'; }
if new=$(classic new "") && old=$(classic old "$OLD") && ref=$(classic ref "Declare=Iris_Rain_Samples=128 Declare=Test_Midpoint=1"); then
    read -r _ wn < <("$BIN/bowcheck" --worst-band --profile "$new/iris_view.txt" -180 180 "$new/rain.exr" "$ref/rain.exr")
    read -r _ wo < <("$BIN/bowcheck" --worst-band --profile "$new/iris_view.txt" -180 180 "$old/rain.exr" "$ref/rain.exr")
    mn=$(mean_light "$new/rain.exr") mo=$(mean_light "$old/rain.exr") mr=$(mean_light "$ref/rain.exr")
    check "the classic scene's thin rain: its mean light $mn within 0.5 % of 128 midpoints' $mr (6 midpoints: $mo)" \
        awk -v a="$mn" -v r="$mr" 'BEGIN { exit !(a != "" && r > 0 && a / r > 0.995 && a / r < 1.005) }'
    check "the classic scene's thin rain: nearer 128 midpoints' in its worst band's worst bin ($wn of the peak) than 6 midpoints ($wo)" \
        awk -v n="$wn" -v o="$wo" 'BEGIN { exit !(n != "" && o != "" && n < o) }'
else
    not_ok "the classic scene renders ($(tail -1 "$TMP/classic-new.log"))"
fi
look() { # NAME DECLARES: scenes/rainbow.pov at 240x180, MODE=fast, with its own tables
    env -u TABLES MODE=fast AA=0 BANDS="$TMP/b-look" OUT="$TMP/look-$1" DECLARES="$2" \
        "$ROOT/tests/lib/render.sh" "$ROOT/scenes/rainbow.pov" 240 180 >"$TMP/look-$1.log" 2>&1
}
if look new "" && look old "$OLD"; then
    read -r _ mean _ max _ _ _ p99 _ < <("$BIN/deltae" "$TMP/look-new/rainbow.exr" "$TMP/look-old/rainbow.exr")
    check "the default scene looks as it did with 6 midpoints: CIEDE2000 mean $mean (< 0.5), 99th percentile $p99 (< 2), max $max" \
        awk -v m="$mean" -v p="$p99" 'BEGIN { exit !(m != "" && m < 0.5 && p < 2) }'
else
    not_ok "the default scene renders ($(tail -1 "$TMP/look-new.log"; tail -1 "$TMP/look-old.log" 2>/dev/null))"
fi
tap_status
