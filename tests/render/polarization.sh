#!/bin/bash
# polarization.sh — the rain's polarization as rendered: through a polarizer on the camera
# and in the Stokes images (STOKES=1). Every pixel's angle from the antisolar point and its
# azimuth round it come from POV-Ray itself (cameras.pov's Calib=2), and polcheck works out
# the bow's local direction in the image from that calibration alone, never from the
# compositor's own estimate.
#   1. Upright camera on the antisolar point: with the filter's axis horizontal the top of
#      the primary keeps its brightness x (1 + DoP) / 2 and the sides fall to (1 - DoP) / 2,
#      the reverse at 90 deg, and every pixel's angle of polarization is along the bow.
#   2. A rolled camera (the filter turned with it) and a fisheye give the same filtered bow
#      at the bow's top and sides.
#   3. Per band, the degree of polarization at the primary's and secondary's peaks against
#      the tables' (phase_s - phase_p) / (phase_s + phase_p) there and against Fresnel's
#      equations at the Descartes ray, worked out here.
#   4. The fast path against MODE=bands through the filter at 0, 45 and 90 deg.
#   5. 0.25 mm Mie drops: the first supernumerary inside the primary (where I_s peaks) in
#      I_s and in I_p, against the tables averaged into the render's 0.05 deg bins.
#   6. The scene's own Iris_Polarizer (turned by the clock in an animation, in both modes;
#      POLARIZER overrides it), the extinction ratio, the Stokes EXR's channels and
#      attributes, and the warning where the bow's direction is unknown (a mirror).
. "$(dirname "$0")/../lib/lib.sh"
scratch
export BIN BANDS="$TMP/bands"
TABLES=${TABLES:-$ROOT/build/tables}
BUILD=${BUILD_DIR:-$ROOT/build}
S="$ROOT/tests/scenes/cameras.pov"
P="$BIN/polcheck"

# render NAME SIZE CAM [VAR=VALUE...]: the rain alone through cameras.pov's camera CAM
# into $TMP/NAME.exr (and its calibration $TMP/calib-CAM-SIZE.exr).
render() {
    name=$1 size=$2 cam=$3
    shift 3
    calib="$TMP/calib-$cam-$size.exr"
    [ -f "$calib" ] || AA=0 DECLARES="Declare=Cam=$cam Declare=Calib=2 ${CAM_OPTS:-}" \
        "$ROOT/tests/lib/render_plain.sh" "$S" "$size" "$size" "$calib" >"$TMP/$name.log" 2>&1 || return 1
    env AA=0 RAIN_ONLY=1 OUT="$TMP/$name" DECLARES="Declare=Cam=$cam ${CAM_OPTS:-}" "$@" \
        "$ROOT/tests/lib/render.sh" "$S" "$size" "$size" >>"$TMP/$name.log" 2>&1 &&
        mv "$TMP/$name/cameras.exr" "$TMP/$name.exr"
}
# field TEXT KEY: the number after KEY in polcheck's output
field() { echo "$1" | awk -v k="$2" '{ for (i = 1; i < NF; i++) if ($i == k) print $(i + 1) }'; }

# 1. The upright camera.
ok=1
render up 160 4 STOKES=1 && render up0 160 4 POLARIZER=0 && render up90 160 4 POLARIZER=90 || ok=0
if [ $ok = 1 ]; then
    c="$TMP/calib-4-160.exr"
    # within 3 deg of the top and of each side, where the bow's direction is within 3 deg
    # of horizontal or vertical: the filter along it or across it to cos 6 deg
    for part in "top -3 3" "left 87 93" "right -93 -87"; do
        set -- $part
        for psi in 0 90; do
            out=$("$P" --filter "$c" "$TMP/up.exr" "$TMP/up$psi.exr" "$psi" "$2" "$3" 40.5 42.5)
            ratio=$(field "$out" ratio) dop=$(field "$out" dop) chi=$(field "$out" chi_worst_deg)
            eval "ratio_${1}_$psi=$ratio dop_${1}_$psi=$dop"
            # the filter along the bow (0 deg at the top, 90 at the sides) or across it
            sign=-
            { [ "$1" = top ] && [ $psi = 0 ]; } || { [ "$1" != top ] && [ $psi = 90 ]; } && sign=+
            want=$(awk -v d="$dop" -v s="$sign" 'BEGIN { printf "%.5f", s == "+" ? (1 + d) / 2 : (1 - d) / 2 }')
            check "upright camera, primary's $1 through the filter at $psi deg: x $ratio of its light, (1 $sign DoP) / 2 = $want (DoP $dop; within 3 %)" \
                within_rel "$ratio" "$want" 0.03
        done
        check "upright camera, primary's $1: every pixel's angle of polarization along the bow (worst $chi deg < 2)" \
            awk -v c="$chi" 'BEGIN { exit !(c < 2) }'
    done
else
    not_ok "cameras.pov renders through the upright camera ($(tail -1 "$TMP/up.log"))"
fi

# 2. The rolled camera, the filter turned with it (the image turns clockwise by Roll =
# 30 deg, so the top's direction is -30 deg), and the fisheye, at the bow's top and sides.
for cam in 5 1; do
    label=$([ $cam = 5 ] && echo "camera rolled 30 deg, filter at -30 and 60" || echo "fisheye")
    turn=$([ $cam = 5 ] && echo -30 || echo 0)
    if render "c$cam" 160 $cam STOKES=1 && render "c${cam}a" 160 $cam POLARIZER=$turn &&
        render "c${cam}b" 160 $cam POLARIZER=$((turn + 90)) && [ $ok = 1 ]; then
        c="$TMP/calib-$cam-160.exr"
        for part in "top -3 3" "left 87 93"; do
            set -- $part
            for f in a b; do
                psi=$([ $f = a ] && echo $turn || echo $((turn + 90))) up_psi=$([ $f = a ] && echo 0 || echo 90)
                out=$("$P" --filter "$c" "$TMP/c$cam.exr" "$TMP/c$cam$f.exr" "$psi" "$2" "$3" 40.5 42.5)
                ratio=$(field "$out" ratio) dop=$(field "$out" dop)
                want=$(eval echo "\$ratio_${1}_$up_psi") want_dop=$(eval echo "\$dop_${1}_$up_psi")
                # the filter's effect relative to the bow, cos 2(psi - t) = (2 ratio - 1) / DoP,
                # apart from how much the pixels' footprints mix angles (the DoP)
                read -r e e0 < <(awk -v r="$ratio" -v d="$dop" -v r0="$want" -v d0="$want_dop" \
                    'BEGIN { printf "%.4f %.4f\n", (2 * r - 1) / d, (2 * r0 - 1) / d0 }')
                check "$label: the primary's $1 through the filter at $psi deg passes x $ratio of its light, the upright camera's at $up_psi deg x $want (within 0.03); relative to the bow cos 2(psi - t) = $e, upright $e0 (within 0.02)" \
                    awk -v a="$ratio" -v b="$want" -v e="$e" -v f="$e0" 'BEGIN { exit !((a - b) ^ 2 < 0.0009 && (e - f) ^ 2 < 0.0004) }'
            done
        done
    else
        not_ok "cameras.pov renders through camera $cam and the upright one ($(tail -1 "$TMP/c$cam.log"))"
    fi
done

# 3. Per band at the bows' top (a narrow upright camera: 0.05 deg a pixel, the filter along
# the bow and across it), the degree of polarization at each bow's peak (0.05 deg bins).
# table_dop K LO HI: band K's (s - p) / (s + p) from droplet.csv over alpha LO..HI deg
table_dop() {
    awk -F, -v k="$1" -v lo="$2" -v hi="$3" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        $c["lambda_nm"] != last { last = $c["lambda_nm"]; band++ }
        band == k + 1 { a0 = 180 - $c["theta_hi_deg"]; a1 = 180 - $c["theta_lo_deg"]
            w = (a1 < hi ? a1 : hi) - (a0 > lo ? a0 : lo)
            if (w > 0) { s += w * $c["phase_s"]; p += w * $c["phase_p"] } }
        END { printf "%.5f\n", (s - p) / (s + p) }' "$TABLES/droplet.csv"
}
# fresnel_dop N ORDER: geometric optics at the Descartes ray: (f_s - f_p) / (f_s + f_p),
# f = (1 - R)^2 R^ORDER with R of each polarization at the ray's incidence
fresnel_dop() {
    awk -v n="$1" -v k="$2" 'BEGIN { ci = sqrt((n * n - 1) / (k * k + 2 * k)); si = sqrt(1 - ci * ci)
        sr = si / n; cr = sqrt(1 - sr * sr)
        rs = ((ci - n * cr) / (ci + n * cr)) ^ 2; rp = ((n * ci - cr) / (n * ci + cr)) ^ 2
        fs = (1 - rs) ^ 2 * rs ^ k; fp = (1 - rp) ^ 2 * rp ^ k; printf "%.5f\n", (fs - fp) / (fs + fp) }'
}
# the band folder's rain.exr (RAIN_OUT=1) of the last render of SIZE, copied to $TMP/FILE
keep_rain() { cp "$(ls -td "$BANDS"/cameras-*/"$1x$1"-fast-* | head -1)/rain.exr" "$TMP/$2"; }
if render top0 480 6 POLARIZER=0 RAIN_OUT=1 && keep_rain 480 rain0.exr &&
    render top90 480 6 POLARIZER=90 RAIN_OUT=1 && keep_rain 480 rain90.exr; then
    nb=$(csv_rows "$TABLES/bands.csv")
    for k in 0 $((nb / 2)) $((nb - 1)); do
        n=$(csv_value "$TABLES/bands.csv" "$k" n) lam=$(csv_value "$TABLES/bands.csv" "$k" lambda_nm)
        for bow in "primary 36 45 1" "secondary 48 56 2"; do
            set -- $bow
            out=$("$P" --band-peak "$TMP/calib-6-480.exr" "$TMP/rain0.exr" "$TMP/rain90.exr" "$k" -3 3 "$2" "$3" 0.05)
            a=$(field "$out" peak_deg) dop=$(field "$out" dop)
            # the bin, widened by half a pixel's footprint each way
            tab=$(table_dop $k "$(awk -v a="$a" 'BEGIN { print a - 0.05 }')" "$(awk -v a="$a" 'BEGIN { print a + 0.05 }')")
            fr=$(fresnel_dop "$n" "$4")
            check "$lam nm, $1 bow's peak (alpha $a deg): rendered DoP $dop, the tables' $tab there (within 0.02)" \
                awk -v a="$dop" -v b="$tab" 'BEGIN { exit !(a != "" && a - b < 0.02 && b - a < 0.02) }'
            check "$lam nm, $1 bow's peak: rendered DoP $dop, Fresnel at the Descartes ray $fr (within 0.03)" \
                awk -v a="$dop" -v b="$fr" 'BEGIN { exit !(a != "" && a - b < 0.03 && b - a < 0.03) }'
        done
    done
else
    not_ok "cameras.pov renders through the narrow camera ($(tail -1 "$TMP/top0.log"))"
fi

# 4. The fast path against MODE=bands through the filter (the default scene, sampled
# alike as in fast_path.sh, under the real sun's disc: under a point sun the bow's outer
# edge is a caustic spike whose sampling moves the filtered bow's peak by over 1 %, at
# 90 deg 1.16 % of it): every band's radial profile within 1 % of the filtered bow's peak.
"$BIN/tablegen" --sun-deg 0.53 --out "$TMP/disc" --quiet && "$BIN/raingen" --out "$TMP/disc" >/dev/null
for psi in 0 45 90; do
    for mode in fast bands; do
        if ! TABLES="$TMP/disc" MODE=$mode FOOTPRINT=df3 SS=3 POLARIZER=$psi RAIN_OUT=1 \
            DECLARES="" OUT="$TMP/out-$mode" BANDS="$TMP/bands-fb" \
            "$ROOT/tests/lib/render.sh" "$(scene_path rainbow)" 96 72 >"$TMP/fb-$mode.log" 2>&1; then
            not_ok "the default scene renders in MODE=$mode through the filter ($(tail -1 "$TMP/fb-$mode.log"))"
            continue 2
        fi
        cp "$(ls -d "$TMP/bands-fb"/rainbow-*/96x72-$mode-*)/rain.exr" "$TMP/fb-$mode.exr"
    done
    wb=$(ls -d "$TMP/bands-fb"/rainbow-*/96x72-bands-*)
    read -r at worst < <("$BIN/bowcheck" --worst-band --profile "$wb/iris_view.txt" -60 60 "$TMP/fb-fast.exr" "$TMP/fb-bands.exr")
    check "the filter at $psi deg, fast vs MODE=bands: every band's radial profile within 1 % of its peak (worst: band $at, $worst)" \
        awk -v w="$worst" 'BEGIN { exit !(w < 0.01) }'
done

# 5. 0.25 mm Mie drops (the supernumerary scene's tables) at the bow's top, 0.05 deg a
# pixel: the first supernumerary inside the primary through the filter along the bow (I_s)
# and across it (I_p), each where the tables' phase_s and phase_p have it, and the shift
# between the two. The primary's peak is where I_s peaks, for both filters (in the render
# the I_s image's, in the tables phase_s's), and from there each profile's first maximum
# inwards is its first supernumerary. I_p's own primary is weak (a shoulder near the I_s
# peak, not a maximum) and I_p ripples with a period of ~0.75 deg (maxima near 40.6, 39.6,
# 38.85 and 38.1 deg, 1.3-1.5 x the minima between), half a fringe off I_s: its first
# maximum inside the I_s peak lies in the I_s primary's dark fringe, ~0.55 deg outside the
# I_s supernumerary. I_p's largest value is no mark of the primary: it is one of two ripple
# maxima (38.1 and 38.85) equal in the tables within 0.02 %, which of them wins in a render
# hangs on trends under 1 % across the view. The render is binned at 0.05 deg (bowcheck
# --bin-deg; ~50 pixels a bin, where 0.25 deg bins alias the ripple) and the tables' 0.02
# deg rows averaged into the same bins, so both go through the same reading.
mie=$("$BIN/iris" --make-tables "$ROOT/scenes/supernumerary.pov" 15 "$BUILD" 2>"$TMP/mie.log")
k=$(($(csv_rows "$mie/bands.csv") / 2)) lam=$(csv_value "$mie/bands.csv" "$(($(csv_rows "$mie/bands.csv") / 2))" lambda_nm)
SUPER_BIN=0.05
# first_super PEAK_DEG < "ALPHA VALUE" lines: the first maximum going inwards from the bin
# at PEAK_DEG, one the profile then falls 2 % below before rising above it again (not a
# shoulder: phase_p's is 5e-5 deep, its ripple's 25 % and more)
first_super() {
    sort -n | awk -v peak="$1" '{ a[NR] = $1; v[NR] = $2; d = (a[NR] - peak) ^ 2; if (NR == 1 || d < best) { best = d; pk = NR } }
        END { for (i = pk - 1; i > 1; i--) if (v[i] > v[i - 1] && v[i] >= v[i + 1]) {
                  for (j = i - 1; j >= 1 && v[j] <= v[i]; j--) if (v[j] < 0.98 * v[i]) { printf "%.3f\n", a[i]; exit }
              } }'
}
# table_super COLUMN: band k's COLUMN against alpha, averaged into the render's bins
# (SUPER_BIN deg from alpha 0, weighted by each row's overlap), the bins 36..43 deg
table_super() {
    awk -F, -v k="$k" -v col="$1" -v d="$SUPER_BIN" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        $c["lambda_nm"] != last { last = $c["lambda_nm"]; band++ }
        band == k + 1 { lo = 180 - $c["theta_hi_deg"]; hi = 180 - $c["theta_lo_deg"]; if (hi <= 36 || lo >= 43) next
            for (b = int(lo / d); b * d < hi; b++) {
                x = lo > b * d ? lo : b * d; y = hi < (b + 1) * d ? hi : (b + 1) * d
                if (y > x) { s[b] += (y - x) * $c[col]; w[b] += y - x }
            } }
        END { for (b in w) if (w[b] > 0.999 * d && (b + 0.5) * d > 36 && (b + 0.5) * d < 43) printf "%.3f %.6g\n", (b + 0.5) * d, s[b] / w[b] }' \
        "$mie/droplet.csv" | sort -n
}
export CAM_OPTS="Declare=Cam_Angle=8 Declare=Cam_Centre=40"
if [ -n "$mie" ] && render sup0 160 6 TABLES="$mie" POLARIZER=0 RAIN_OUT=1 && keep_rain 160 sup0.exr &&
    render sup90 160 6 TABLES="$mie" POLARIZER=90 RAIN_OUT=1 && keep_rain 160 sup90.exr; then
    prof() { "$BIN/bowcheck" --alpha-profile --bin-deg "$SUPER_BIN" "$TMP/calib-6-160.exr" "$1:$k" 1 -2 2 | awk -F, 'NR > 1 && $3 >= 3 { print $1, $2 }'; }
    table_super phase_s >"$TMP/tab_s" && table_super phase_p >"$TMP/tab_p"
    prof "$TMP/sup0.exr" >"$TMP/ren_s" && prof "$TMP/sup90.exr" >"$TMP/ren_p"
    rpk=$(bow_peak <"$TMP/ren_s" | cut -d' ' -f1) tpk=$(bow_peak <"$TMP/tab_s" | cut -d' ' -f1)
    rs=$(first_super "$rpk" <"$TMP/ren_s") rp=$(first_super "$rpk" <"$TMP/ren_p")
    ts=$(first_super "$tpk" <"$TMP/tab_s") tp=$(first_super "$tpk" <"$TMP/tab_p")
    check "0.25 mm drops, $lam nm, $SUPER_BIN deg bins: inside the primary's peak (I_s: rendered $rpk deg, the tables' $tpk) the first supernumerary at $rs deg in I_s and $rp in I_p, the tables' at $ts and $tp (each within 0.1 deg)" \
        awk -v a="$rs" -v b="$rp" -v c="$ts" -v d="$tp" 'BEGIN { exit !(a != "" && b != "" && c != "" && d != "" && (a - c) ^ 2 < 0.01 && (b - d) ^ 2 < 0.01) }'
    check "0.25 mm drops: the supernumerary's shift between I_s and I_p rendered $(awk -v a="$rs" -v b="$rp" 'BEGIN { print a - b }') deg, the tables' $(awk -v a="$ts" -v b="$tp" 'BEGIN { print a - b }') (within 0.1 deg, and not 0)" \
        awk -v a="$rs" -v b="$rp" -v c="$ts" -v d="$tp" 'BEGIN { x = a - b; y = c - d; exit !(a != "" && b != "" && c != "" && d != "" && (x - y) ^ 2 < 0.01 && (y > 0.02 || y < -0.02)) }'
else
    not_ok "the supernumerary scene's tables and renders ($(tail -1 "$TMP/mie.log") $(tail -1 "$TMP/sup0.log" 2>/dev/null))"
fi
unset CAM_OPTS

# 6. The scene's Iris_Polarizer. same LABEL A.exr B.exr: CIEDE2000 max below 0.01
same() {
    read -r _ _ _ max _ < <("$BIN/deltae" "$2" "$3")
    check "$1 (CIEDE2000 max $max)" awk -v m="$max" 'BEGIN { exit !(m != "" && m < 0.01) }'
}
for mode in fast bands; do
    b="$TMP/b6-$mode" o="AA=0 RAIN_ONLY=1 MODE=$mode BANDS=$b"
    if env $o OUT="$TMP/anim-$mode" FRAMES=2 DECLARES="Declare=Cam=6 Declare=Pol_Clock=1" \
        "$ROOT/tests/lib/render.sh" "$S" 48 48 >"$TMP/anim-$mode.log" 2>&1 &&
        env $o OUT="$TMP/p0-$mode" POLARIZER=0 DECLARES="Declare=Cam=6" "$ROOT/tests/lib/render.sh" "$S" 48 48 >/dev/null 2>&1 &&
        env $o OUT="$TMP/p90-$mode" POLARIZER=90 DECLARES="Declare=Cam=6" "$ROOT/tests/lib/render.sh" "$S" 48 48 >/dev/null 2>&1 &&
        env $o OUT="$TMP/over-$mode" POLARIZER=0 DECLARES="Declare=Cam=6 Declare=Iris_Polarizer=90" \
            "$ROOT/tests/lib/render.sh" "$S" 48 48 >/dev/null 2>&1; then
        same "MODE=$mode: an animation's Iris_Polarizer = clock * 90, frame 1 as POLARIZER=0" \
            "$TMP/anim-$mode/cameras1.exr" "$TMP/p0-$mode/cameras.exr"
        same "MODE=$mode: ... frame 2 as POLARIZER=90" "$TMP/anim-$mode/cameras2.exr" "$TMP/p90-$mode/cameras.exr"
        same "MODE=$mode: POLARIZER=0 overrides the scene's Iris_Polarizer = 90" "$TMP/over-$mode/cameras.exr" \
            "$TMP/p0-$mode/cameras.exr"
    else
        not_ok "MODE=$mode renders with the scene's Iris_Polarizer ($(tail -1 "$TMP/anim-$mode.log"))"
    fi
done
check "MODE=bands, first render: the passes of the polarized light waited for the scene pass to find Iris_Polarizer" \
    grep -q "if its scene pass finds \(rain and \)\?a polarizer\|if the scene has rain, water, a polarizer or a working space other than linear" "$TMP/anim-bands.log"

# The extinction ratio: a real filter passes E of the light across its axis.
if [ -f "$TMP/up.exr" ] && render upe 160 4 POLARIZER=90 EXTINCTION=0.01; then
    c="$TMP/calib-4-160.exr"
    r0=$(field "$("$P" --filter "$c" "$TMP/up.exr" "$TMP/up90.exr" 90 -3 3 40.5 42.5)" ratio)
    re=$(field "$("$P" --filter "$c" "$TMP/up.exr" "$TMP/upe.exr" 90 -3 3 40.5 42.5)" ratio)
    want=$(awk -v r="$r0" 'BEGIN { printf "%.5f", r + 0.01 * (1 - r) }')
    check "EXTINCTION=0.01: the primary's top across the filter passes x $re, the ideal filter's $r0 plus 1 % of the rest, $want (within 1e-4)" \
        awk -v a="$re" -v b="$want" 'BEGIN { d = a - b; exit !(d < 1e-4 && d > -1e-4) }'
else
    not_ok "the upright camera renders with EXTINCTION=0.01"
fi
info=$(iinfo -v "$TMP/up.exr" 2>/dev/null)
check "STOKES=1: the EXR's channels R, G, B, DoP, S0, S1, S2 per channel" \
    grep -q "channel list: R, G, B, DoP, S0.R, S0.G, S0.B, S1.R, S1.G, S1.B, S2.R, S2.G, S2.B" <<<"$info"
check "STOKES=1: its attributes say what the Stokes images are and that no polarizer was on" \
    bash -c 'grep -q "iris:stokes: \"S0, S1, S2: the linear Stokes parameters" <<<"$1" && grep -q "iris:polarizer: \"none\"" <<<"$1"' _ "$info"
check "the filtered EXR names its polarizer" \
    bash -c 'iinfo -v "$1" | grep -q "iris:polarizer: \"ideal linear polarizer, axis 90 deg"' _ "$TMP/up90.exr"

# Where the bow's direction cannot be known (rain seen in a mirror mixes angles), it says so.
AA=0 POLARIZER=0 OUT="$TMP/mirror" "$ROOT/tests/lib/render.sh" "$ROOT/tests/scenes/mirror.pov" 96 72 >"$TMP/mirror.log" 2>&1
check "a mirror beside the rain: the compositor says how much of the rain's light has no known direction ($(grep -o '[0-9.]* % of the rain.s light' "$TMP/mirror.log"))" \
    grep -q "has no known direction along the bow" "$TMP/mirror.log"
check "the rain seen directly: no such warning" bash -c "! grep -q 'no known direction' '$TMP/up.log' '$TMP/up0.log'"
tap_status
