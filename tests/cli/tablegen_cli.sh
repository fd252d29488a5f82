#!/bin/bash
# tablegen_cli.sh — command-line behaviour: bad input is refused cleanly, output is
# deterministic, the noise target holds.
. "$(dirname "$0")/../lib/lib.sh"
scratch
TG="$BIN/tablegen"
fast="--rays 20000"

"$TG" $fast --out "$TMP/good" --quiet
good=$(tree_digest "$TMP/good")
touch "$TMP/afile"

# refuse NAME ARGS...: exit 2, one line on stderr naming tablegen, nothing created or replaced.
refuse() {
    name=$1; shift
    rm -rf "$TMP/new"
    "$TG" "$@" >"$TMP/stdout" 2>"$TMP/stderr"
    rc=$?
    lines=$(wc -l <"$TMP/stderr")
    if [ $rc -eq 2 ] && [ "$lines" -eq 1 ] && grep -q '^tablegen: ' "$TMP/stderr" &&
        [ ! -e "$TMP/new" ] && [ "$(tree_digest "$TMP/good")" = "$good" ] &&
        [ ! -s "$TMP/stdout" ]; then
        ok "refuses $name: $(cat "$TMP/stderr")"
    else
        not_ok "refuses $name (exit $rc, $lines stderr lines: $(head -c 300 "$TMP/stderr"))"
    fi
}
for out in "$TMP/new" "$TMP/good"; do
    where=$(basename "$out")
    refuse "zero rays ($where)" --rays 0 --out "$out"
    refuse "negative rays ($where)" --rays -5 --out "$out"
    refuse "zero step ($where)" --step 0 --out "$out"
    refuse "negative step ($where)" --step -15 --out "$out"
    refuse "lambda below the CIE data ($where)" --lambda-min 300 --out "$out"
    refuse "lambda above the CIE data ($where)" --lambda-max 900 --out "$out"
    refuse "min > max ($where)" --lambda-min 600 --lambda-max 500 --out "$out"
    refuse "unknown option ($where)" --frobnicate --out "$out"
    refuse "non-numeric rays ($where)" --rays lots --out "$out"
done
refuse "unwritable --out (a file in the way)" $fast --out "$TMP/afile/sub"
refuse "unwritable --out (/proc)" $fast --out /proc/iris-tables
refuse "missing CIE table" $fast --cie "$TMP/nope.csv" --out "$TMP/new"
refuse "stray argument" $fast extra --out "$TMP/new"
refuse "bucket width not dividing 180 deg" $fast --bucket-deg 0.07 --out "$TMP/new"
refuse "a negative turbidity" $fast --turbidity -0.1 --out "$TMP/new"
refuse "an ozone column of 5 cm" $fast --ozone 5 --out "$TMP/new"
refuse "an observer 20 km up" $fast --altitude 20 --out "$TMP/new"
refuse "a sunlight spectrum 95 deg high" --sunlight-spectra 10,95 --out "$TMP/new"

# The direct sun's light: the air it crossed, and its colour by elevation, in the set.
turb=$(csv_value "$TMP/good/atmosphere.csv" 0 turbidity)
ozone=$(csv_value "$TMP/good/atmosphere.csv" 0 ozone_cm)
check "the set records ASTM G-173's air in atmosphere.csv (turbidity $turb at 1 um, ozone $ozone cm)" \
    test "$turb,$ozone" = "0.038115804523320758,0.34379999999999999"
"$TG" $fast --turbidity 0.2 --altitude 2 --out "$TMP/hazy" --quiet
green() { awk -v j="$2" '/Iris__Sunlight_Rgb = array/ { f = NR } f && NR == f + 1 + j { gsub(/[<>,]/, " "); print $2 }' "$1/iris_bands.inc"; }
hazy=$(green "$TMP/hazy" 50)
clear=$(green "$TMP/good" 50)
check "a hazier sky at 2 km: the sun 5 deg high dimmer (green $hazy against $clear)" \
    awk -v a="$hazy" -v b="$clear" 'BEGIN { exit !(a > 0 && a < 0.7 * b) }'
"$TG" --sunlight-spectra 60,10,2,0.5 --out "$TMP/spectra"
check "--sunlight-spectra writes the spectra alone (lambda_nm, extraterrestrial, e60, e10, e2, e0.5)" \
    bash -c "[ \"\$(ls '$TMP/spectra')\" = sunlight_spectra.csv ] && head -1 '$TMP/spectra/sunlight_spectra.csv' | grep -qx 'lambda_nm,extraterrestrial,e60,e10,e2,e0.5'"
check "its 550 nm row falls with the sun: $(awk -F, '$1 == 550' "$TMP/spectra/sunlight_spectra.csv")" \
    awk -F, '$1 == 550 { f = ($2 > $3 && $3 > $4 && $4 > $5 && $5 > $6 && $6 > 0) } END { exit !f }' "$TMP/spectra/sunlight_spectra.csv"

check "--help exits 0 and lists --rays" bash -c "'$TG' --help | grep -q -- --rays"
check "--version names the table format" bash -c "'$TG' --version | grep -q 'table format'"

"$TG" $fast --out "$TMP/again" --quiet
check "same options and seed give byte-identical files" diff -r "$TMP/good" "$TMP/again"
"$TG" $fast --out "$TMP/threads1" --threads 1 --quiet
check "thread count does not change the bytes" diff -r "$TMP/good" "$TMP/threads1"
"$TG" $fast --seed 2 --out "$TMP/seed2" --quiet
check "another seed gives other jitter" bash -c "! cmp -s '$TMP/good/droplet.csv' '$TMP/seed2/droplet.csv'"
"$TG" $fast --band 550 --out "$TMP/one" --quiet
check "--band 550 gives the 550 nm band of the full set" \
    bash -c "diff <(grep '^550,' '$TMP/good/droplet.csv') <(tail -n +2 '$TMP/one/droplet.csv')"
check "no staging folders are left behind" bash -c "! ls -a '$TMP/good' '$TMP/one' | grep -q tablegen-"
# The staging folders of tablegens killed outright (kill -9) are removed by the next run
# into that folder: its PID's process gone, or (an older tablegen's, no PID) a day old;
# a running one's kept.
sh -c 'exit 0' & dead=$!
wait "$dead"
mkdir -p "$TMP/stale/.tablegen-$dead-abcdef" "$TMP/stale/.tablegen-XyZ123" "$TMP/stale/.tablegen-$$-livexx"
touch "$TMP/stale/.tablegen-$dead-abcdef/droplet.csv"
touch -d '-2 days' "$TMP/stale/.tablegen-XyZ123"
"$TG" $fast --band 550 --out "$TMP/stale" --quiet
check "a killed tablegen's staging folders removed by the next run, a running one's kept ($(ls -A "$TMP/stale" | grep tablegen- | tr '\n' ' '))" \
    test "$(ls -A "$TMP/stale" | grep tablegen-)" = ".tablegen-$$-livexx"

# Wave-optics tables: deterministic too, recorded as such, and the geometric columns nan.
wave="--model mie --sizes gamma --radius 15 --width 0.05 --radii 8 --step 60 --lambda-samples 2"
"$TG" $wave --out "$TMP/mie1" --threads 1 --quiet
"$TG" $wave --out "$TMP/mie2" --quiet
check "Mie tables: the same options give byte-identical files on 1 and on all threads" diff -r "$TMP/mie1" "$TMP/mie2"
check "Mie tables record model and sizes in iris_bands.inc, the band includes and both CSVs" bash -c "
    grep -q '^#declare Iris__Model = \"mie\";' '$TMP/mie1/iris_bands.inc' &&
    grep -q '^#declare Iris__Drop_Sizes = \"gamma\";' '$TMP/mie1/iris_bands.inc' &&
    grep -q '^#declare Iris__Drop_Radius_um = 15;' '$TMP/mie1/iris_bands.inc' &&
    grep -q '^#declare Iris__Model = \"mie\";' '$TMP/mie1/droplet_000.inc' &&
    ! csv_select '$TMP/mie1/droplet.csv' radius_um model sizes | grep -vqx '15,mie,gamma' &&
    csv_select '$TMP/mie1/bands.csv' model qsca csca_um2 | awk -F, '!(\$1 == \"mie\" && \$2 > 1.9 && \$2 < 2.2 && \$3 > 0) { bad = 1 } END { exit bad }'"
check "Mie tables have no order columns: k1 is nan" \
    awk -F, 'NR == 1 { for (c = 1; c <= NF; c++) if ($c == "k1") k = c; next } $k != "nan" { bad = 1 } END { exit bad || !k }' "$TMP/mie1/droplet.csv"
"$TG" $fast --band 550 --sun-deg 0.53 --out "$TMP/sun" --quiet
b_point=$(csv_value "$TMP/one/bands.csv" 0 bow1_deg) b_disc=$(csv_value "$TMP/sun/bands.csv" 0 bow1_deg)
check "--sun-deg 0.53 is recorded and moves the primary inwards (point sun $b_point, disc $b_disc deg)" bash -c "
    grep -q '^#declare Iris__Sun_Diameter_Deg = 0.53;' '$TMP/sun/iris_bands.inc' &&
    awk -v a='$b_point' -v b='$b_disc' 'BEGIN { exit !(b < a && b > a - 0.27) }'"
check "geometric tables record model geometric, efficiencies 1" bash -c "
    grep -q '^#declare Iris__Model = \"geometric\";' '$TMP/good/iris_bands.inc' &&
    ! csv_select '$TMP/good/bands.csv' qsca qext model | grep -vqx '1,1,geometric'"

# --order-polarization: the same trace as the tables, split by order and polarization.
"$TG" $fast --band 550 --order-polarization --out "$TMP/orders"
check "--order-polarization writes only droplet_orders.csv and descartes.csv" \
    test "$(ls "$TMP/orders" | tr '\n' ' ')" = "descartes.csv droplet_orders.csv "
check "droplet_orders.csv is droplet.csv split: each column's s and p average to its column, the s (p) columns sum to phase_s (phase_p)" \
    awk -F, 'FNR == 1 { for (c = 1; c <= NF; c++) col[FILENAME == ARGV[1], $c] = c; next }
        function off(a, b) { return (a - b) ^ 2 > (1e-9 * (a + b)) ^ 2 + 1e-300 }
        FILENAME == ARGV[1] { k1[FNR] = $col[1, "k1"]; ps[FNR] = $col[1, "phase_s"]; pp[FNR] = $col[1, "phase_p"]; th[FNR] = $col[1, "theta_lo_deg"]; next }
        { s = 0; p = 0; for (c = col[0, "ext_s"]; c <= NF; c += 2) { s += $c; p += $(c + 1) }
          if (off(0.5 * ($col[0, "k1_s"] + $col[0, "k1_p"]), k1[FNR]) || off(s, ps[FNR]) || off(p, pp[FNR]) ||
              $col[0, "theta_lo_deg"] != th[FNR]) bad = 1; n++ }
        END { exit bad || n == 0 }' "$TMP/one/droplet.csv" "$TMP/orders/droplet_orders.csv"
dops=$(awk -F, 'NR == 1 { for (c = 1; c <= NF; c++) col[$c] = c; next }
    { for (k = 1; k <= 2; k++) { s = $col["k" k "_s"]; p = $col["k" k "_p"]
          if (s + p > best[k]) { best[k] = s + p; dop[k] = (s - p) / (s + p) } } }
    END { printf "%.4f %.4f", dop[1], dop[2] }' "$TMP/orders/droplet_orders.csv")
fres=$(csv_select "$TMP/orders/descartes.csv" k dop | awk -F, '$1 <= 2 { printf "%s%s", (NR > 1 ? " " : ""), $2 }')
check "each order's polarization at its peak ($dops) is Fresnel's at its Descartes ray in descartes.csv ($fres) within 0.03" \
    awk -v a="$dops" -v b="$fres" 'BEGIN { split(a, x, " "); split(b, y, " ")
        exit !((x[1] - y[1]) ^ 2 < 0.03 ^ 2 && (x[2] - y[2]) ^ 2 < 0.03 ^ 2 && y[1] > 0.9 && y[2] > 0.78) }'
refuse "--order-polarization for a wave model" --order-polarization --model mie --radius 100 --out "$TMP/new"

# Spheroids (flattened falling drops): their options refused cleanly where they do not
# apply; p(theta, phi) in droplet_phi.csv, droplet.csv its mean over phi.
refuse "a shape it does not know" $fast --shape cube --out "$TMP/new"
refuse "a spheroid without its axis ratio" $fast --shape spheroid --out "$TMP/new"
refuse "an axis ratio below 0.5" $fast --shape spheroid --axis-ratio 0.4 --out "$TMP/new"
refuse "an axis ratio above 1" $fast --shape spheroid --axis-ratio 1.2 --out "$TMP/new"
refuse "an axis ratio for a sphere" $fast --axis-ratio 0.9 --out "$TMP/new"
refuse "canting for a sphere" $fast --cant-deg 5 --out "$TMP/new"
refuse "negative canting" $fast --shape spheroid --axis-ratio 0.9 --cant-deg -2 --out "$TMP/new"
refuse "the sun at the zenith" $fast --shape spheroid --axis-ratio 0.9 --sun-elevation-deg 90 --out "$TMP/new"
refuse "a spheroid in Mie's theory" --shape spheroid --axis-ratio 0.9 --model mie --radius 100 --out "$TMP/new"
refuse "a spheroid's interference without drop sizes" --shape spheroid --axis-ratio 0.9 --model airy --out "$TMP/new"
refuse "a mixture of axis ratios with interference" --shape spheroid --axis-ratio 1:0.5,0.95:0.5 --model airy --radius 250 --out "$TMP/new"
refuse "canted drops with interference" --shape spheroid --axis-ratio 0.95 --cant-deg 5 --model airy --radius 250 --out "$TMP/new"
refuse "--noise for a spheroid" --shape spheroid --axis-ratio 0.9 --noise 4 --out "$TMP/new"
"$TG" $fast --sun-elevation-deg 30 --out "$TMP/sphere30" --quiet
check "a sphere's tables do not depend on the sun's elevation (the same bytes) and have no droplet_phi.csv" \
    diff -r "$TMP/good" "$TMP/sphere30"
sph="--shape spheroid --axis-ratio 0.9 --sun-elevation-deg 10 --cant-deg 5 --rays 20000 --step 60"
"$TG" $sph --out "$TMP/sph1" --quiet
"$TG" $sph --out "$TMP/sph2" --threads 1 --quiet
check "spheroid tables: the same options give byte-identical files on 1 and on all threads" diff -r "$TMP/sph1" "$TMP/sph2"
check "spheroid tables record their shape and sun in iris_bands.inc" bash -c "
    grep -q '^#declare Iris__Drop_Shape = \"spheroid\";' '$TMP/sph1/iris_bands.inc' &&
    grep -q '^#declare Iris__Drop_Axis_Ratio = 0.9;' '$TMP/sph1/iris_bands.inc' &&
    grep -q '^#declare Iris__Drop_Cant_Deg = 5;' '$TMP/sph1/iris_bands.inc' &&
    grep -q '^#declare Iris__Tables_Sun_Elevation_Deg = 10;' '$TMP/sph1/iris_bands.inc' &&
    grep -q '^#declare Iris__Phi_Bins = 36;' '$TMP/sph1/iris_bands.inc'"
check "droplet_phi.csv: 36 slices of 5 deg over 0-180 deg, droplet.csv's bins in each, for every band" \
    awk -F, 'NR == FNR { if (FNR > 1) { bins[$1]++; th[$1, bins[$1]] = $6 "," $7 } next }
        FNR == 1 { ok = $0 == "lambda_nm,phi_lo_deg,phi_hi_deg,theta_lo_deg,theta_hi_deg,phase,phase_s,phase_p"; next }
        { r = (FNR - 2) % bins[$1] + 1; j = int((FNR - 2) / bins[$1]) % 36
          if ($2 != 5 * j || $3 != 5 * j + 5 || $4 "," $5 != th[$1, r]) ok = 0; n++ }
        END { exit !(ok && n == 36 * (NR - n - 2)) }' "$TMP/sph1/droplet.csv" "$TMP/sph1/droplet_phi.csv"
# iris renders the grey pass's phi variant for such tables and says nothing; the
# compositor given the grey pass alone says the bows are drawn from the mean over phi.
"$BIN/raingen" --out "$TMP/sph1" >/dev/null
AA=0 TABLES="$TMP/sph1" BANDS="$TMP/sph-bands" OUT="$TMP/sph-out" "$ROOT/tests/lib/render.sh" \
    "$ROOT/tests/scenes/rainbow.pov" 32 24 >"$TMP/sph-render.log" 2>&1
sd=$(ls -d "$TMP"/sph-bands/rainbow-*/32x24-fast-*)
check "a render with spheroids' tables renders the phi pass" test -s "$sd/pass_grey_phi.exr"
# ... and says (alone) that those tables, for a sun 10 deg high, are not for the scene's sun
check_log "$TMP/sph-render.log" "it warns that the tables are for a sun 10 deg high, not the scene's, and of nothing else" \
    bash -c "[ \$(grep -c warn '$TMP/sph-render.log') = 1 ] && grep -q \"warning: the scene's sun is .* deg high, but the tables of drops that are not spheres in $TMP/sph1 are for a sun 10.00 deg high\" '$TMP/sph-render.log'"
"$BIN/compositor" --bands "$TMP/sph1/bands.csv" --compose "$TMP/sph1/compose.csv" --grey "$sd/pass_grey.exr" \
    --scene "$sd/pass_scene.exr" --base "$sd/pass_base.exr" --png "$TMP/sph-grey.png" >"$TMP/sph-grey.log" 2>&1
check "the compositor given such tables' grey pass without its phi variant says the bows are drawn from the mean over phi" \
    grep -q "tables are of drops that are not spheres.*no --grey-phi pass.*drawn from the mean over it" "$TMP/sph-grey.log"
check "droplet.csv is droplet_phi.csv's mean over phi (phase, phase_s, phase_p)" \
    awk -F, 'NR == FNR { if (FNR > 1) for (c = 6; c <= 8; c++) s[$1, $4, c] += $c / 36; next }
        FNR > 1 { for (c = 5; c <= 9; c += (c == 5 ? 3 : 1)) { m = s[$1, $6, c == 5 ? 6 : c - 1]
              if ((m - $c) ^ 2 > (1e-9 * $c) ^ 2 + 1e-300) bad = 1 } n++ }
        END { exit bad || n == 0 }' "$TMP/sph1/droplet_phi.csv" "$TMP/sph1/droplet.csv"

# Drop populations (issue 27): mixtures for twinned bows, and drop sizes whose shapes
# follow Beard & Chuang's; refused cleanly where they do not apply.
refuse "mixture shares not adding up to 1" $fast --shape spheroid --axis-ratio 1:0.5,0.95:0.4 --out "$TMP/new"
refuse "mixture shares adding up to 1.00001" $fast --shape spheroid --axis-ratio 1:0.5,0.95:0.50001 --out "$TMP/new"
refuse "a mixture's axis ratio below 0.5" $fast --shape spheroid --axis-ratio 0.4:0.5,0.95:0.5 --out "$TMP/new"
refuse "a mixture's axis ratio above 1" $fast --shape spheroid --axis-ratio 1.1:0.5,0.95:0.5 --out "$TMP/new"
refuse "a population without its share" $fast --shape spheroid --axis-ratio 1:0.5,0.95 --out "$TMP/new"
refuse "a share of 0" $fast --shape spheroid --axis-ratio 1:1,0.95:0 --out "$TMP/new"
refuse "a mixture for a sphere" $fast --axis-ratio 1:0.5,0.95:0.5 --out "$TMP/new"
refuse "beard-chuang axis ratios for a sphere" $fast --axis-ratio beard-chuang --sizes marshall-palmer --rain-rate 5 --out "$TMP/new"
refuse "beard-chuang axis ratios without drop sizes" $fast --shape spheroid --axis-ratio beard-chuang --out "$TMP/new"
refuse "drop sizes with a fixed axis ratio" $fast --shape spheroid --axis-ratio 0.9 --sizes marshall-palmer --rain-rate 5 --out "$TMP/new"
refuse "drop sizes with a mixture" $fast --shape spheroid --axis-ratio 1:0.5,0.95:0.5 --radius 1000 --out "$TMP/new"
refuse "drop sizes for geometric spheres" $fast --sizes marshall-palmer --rain-rate 5 --out "$TMP/new"
refuse "Marshall-Palmer spheroids without a rain rate" $fast --shape spheroid --axis-ratio beard-chuang --sizes marshall-palmer --out "$TMP/new"
refuse "drops past the axis-ratio fit (7 mm)" $fast --shape spheroid --axis-ratio beard-chuang --radius 3600 --out "$TMP/new"
refuse "more radii than populations" $fast --shape spheroid --axis-ratio beard-chuang --sizes marshall-palmer --rain-rate 5 --radii 65 --out "$TMP/new"
refuse "a Beard-Chuang outline without drop sizes" $fast --shape beard-chuang --out "$TMP/new"
refuse "a Beard-Chuang outline with an axis ratio" $fast --shape beard-chuang --axis-ratio 0.9 --radius 1000 --out "$TMP/new"
refuse "a Beard-Chuang outline canted" $fast --shape beard-chuang --cant-deg 5 --radius 1000 --out "$TMP/new"
refuse "a Beard-Chuang outline past 5.5 mm (concave)" $fast --shape beard-chuang --radius 3000 --out "$TMP/new"
refuse "a Beard-Chuang outline in wave optics" --shape beard-chuang --radius 1000 --model mie --out "$TMP/new"
check "the refusal of shares not adding up to 1 says what they add up to and what F is" bash -c "
    '$TG' --shape spheroid --axis-ratio 1:0.5,0.95:0.4 2>&1 | grep -q \"shares add up to 0.9, not 1: give each one's share of the scattering cross-section\""

mix="--step 60 --rays 20000 --shape spheroid"
"$TG" $mix --axis-ratio 0.95 --out "$TMP/a95" --quiet
"$TG" $mix --axis-ratio 0.95:1 --out "$TMP/m95" --quiet
check "a mixture of one population (0.95:1) is that spheroid's tables, byte for byte (droplet.csv, droplet_phi.csv)" \
    bash -c "cmp '$TMP/a95/droplet.csv' '$TMP/m95/droplet.csv' && cmp '$TMP/a95/droplet_phi.csv' '$TMP/m95/droplet_phi.csv'"
"$TG" $mix --axis-ratio 1:0.5,0.95:0.5 --out "$TMP/twin" --quiet
check "a mixture records its populations in iris_bands.inc: rule, axis ratios, shares, rays" bash -c "
    grep -q '^#declare Iris__Drop_Shape = \"spheroid\";' '$TMP/twin/iris_bands.inc' &&
    grep -q '^#declare Iris__Drop_Axis_Rule = \"mixture\";' '$TMP/twin/iris_bands.inc' &&
    grep -q '^#declare Iris__Drop_Axis_Ratio = 0.975;' '$TMP/twin/iris_bands.inc' &&
    grep -q '^#declare Iris__Drop_Populations = 2;' '$TMP/twin/iris_bands.inc' &&
    grep -q '^#declare Iris__Drop_Population_Axis_Ratio = array\[2\] {1, 0.95};' '$TMP/twin/iris_bands.inc' &&
    grep -q '^#declare Iris__Drop_Population_Share = array\[2\] {0.5, 0.5};' '$TMP/twin/iris_bands.inc' &&
    grep -q '^#declare Iris__Drop_Population_Rays = array\[2\] {20000, 20000};' '$TMP/twin/iris_bands.inc'"
check "a fixed axis ratio records rule fixed and one population of all the rays" bash -c "
    grep -q '^#declare Iris__Drop_Axis_Rule = \"fixed\";' '$TMP/a95/iris_bands.inc' &&
    grep -q '^#declare Iris__Drop_Population_Rays = array\[1\] {20000};' '$TMP/a95/iris_bands.inc'"

bc="--lambda-min 450 --lambda-max 650 --step 100 --rays 20000 --shape spheroid --axis-ratio beard-chuang --sizes marshall-palmer --rain-rate 5"
"$TG" $bc --out "$TMP/bc1" --threads 1 --quiet
"$TG" $bc --out "$TMP/bc2" --threads 2 --quiet
check "Beard-Chuang spheroids of Marshall-Palmer sizes: byte-identical files on 1 and 2 threads" diff -r "$TMP/bc1" "$TMP/bc2"
check "they record the sizes in bands.csv and droplet.csv (sizes marshall-palmer, model geometric), the rule and rain rate in iris_bands.inc" bash -c "
    ! csv_select '$TMP/bc1/bands.csv' model sizes | grep -vqx 'geometric,marshall-palmer' &&
    ! csv_select '$TMP/bc1/droplet.csv' model sizes | grep -vqx 'geometric,marshall-palmer' &&
    grep -q '^#declare Iris__Drop_Axis_Rule = \"beard-chuang\";' '$TMP/bc1/iris_bands.inc' &&
    grep -q '^#declare Iris__Drop_Sizes = \"marshall-palmer\";' '$TMP/bc1/iris_bands.inc' &&
    grep -q '^#declare Iris__Rain_Rate_mm_h = 5;' '$TMP/bc1/iris_bands.inc' &&
    grep -q '^#declare Iris__Drop_Radius_Hi_um = 2000;' '$TMP/bc1/iris_bands.inc'"
check "its populations' shares add up to 1, the first the spheres (axis ratio 1), the others flatter as they grow" \
    awk -F'[{}]' '/^#declare Iris__Drop_Population_Share/ { n = split($2, s, ", "); for (i = 1; i <= n; i++) t += s[i] }
        /^#declare Iris__Drop_Population_Axis_Ratio/ { m = split($2, a, ", "); ok = a[1] == 1
            for (i = 2; i <= m; i++) ok = ok && a[i] < a[i - 1] }
        END { exit !(ok && m > 3 && (t - 1) ^ 2 < 1e-18) }' "$TMP/bc1/iris_bands.inc"
check "droplet.csv stays a phase function: p integrates to 1 over the sphere in every band" \
    awk -F, 'NR > 1 { pi = atan2(0, -1); s[$1] += $5 * 2 * pi * ($4 - $3) } END { for (l in s) { n++; if ((s[l] - 1) ^ 2 > 1e-18) bad = 1 } exit bad || !n }' \
    "$TMP/bc1/droplet.csv"
"$TG" --band 550 --rays 20000 --shape beard-chuang --radius 1500 --out "$TMP/bco" --stats >"$TMP/bco.stats"
check "a Beard-Chuang outline of 1.5 mm radius: one population, its own axis ratio recorded, no crossing unconverged" bash -c "
    grep -q '^#declare Iris__Drop_Shape = \"beard-chuang\";' '$TMP/bco/iris_bands.inc' &&
    grep -q '^#declare Iris__Drop_Population_Shape = array\[1\] {\"beard-chuang\"};' '$TMP/bco/iris_bands.inc' &&
    grep -q 'shape=beard-chuang axis_rule=beard-chuang axis_ratio_lo=0.8' '$TMP/bco.stats' &&
    grep -q ' unconverged=0$' '$TMP/bco.stats'"

noise=$("$TG" --noise 8 | sed -n 's/.*relative std \([0-9.]*\) %.*/\1/p')
check "default tables are quiet: primary-peak noise ${noise} % < 0.5 %" \
    awk -v n="$noise" 'BEGIN { exit !(n != "" && n < 0.5) }'
tap_status
