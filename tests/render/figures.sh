#!/bin/bash
# figures.sh — make figures' code path at low resolution: every figure exists as a PNG of
# the requested size that is not blank, and as SVG; the numbers behind them are right.
. "$(dirname "$0")/../lib/lib.sh"
scratch
export TABLES=${TABLES:-$ROOT/build/tables} BIN
fig="$TMP/fig"
if ! FIGURES="$fig" SIZE=320,240 W=64 H=48 "$ROOT/scripts/figures.sh" >"$TMP/log" 2>&1; then
    not_ok "scripts/figures.sh runs ($(tail -3 "$TMP/log"))"
    # Figure 7: the bow moves inwards as drops shrink (the brightest point within 34-44 deg).
bow_of() { awk -v lo=34 -v hi=44 '$2 >= lo && $2 <= hi && $3 > m { m = $3; a = $2 } END { print a }' "$fig/data/$1.dat"; }
b10=$(bow_of mie-10) b100=$(bow_of mie-100) b500=$(bow_of mie-500) bg=$(bow_of geometric)
check "figure 7's primary moves in as drops shrink: $b10 (10 um) < $b100 (0.1 mm) < $b500 (0.5 mm) < $bg deg (geometric)" \
    awk -v a="$b10" -v b="$b100" -v c="$b500" -v d="$bg" 'BEGIN { exit !(a < b && b < c && c < d) }'
tap_status
    exit
fi
ok "scripts/figures.sh runs at 320x240"
for name in fig1_one_ray fig2_all_rays fig3_phase fig4_index_bows fig5_band_weights fig6_chromaticity \
    fig7_phase_by_radius fig8_airy_mie fig9_polarization fig10_spheroid_phi fig11_sunlight; do
    png="$fig/$name.png"
    size=$(iinfo "$png" 2>/dev/null | sed -n 's/.*: *\([0-9]*\) *x *\([0-9]*\),.*/\1x\2/p')
    # Not blank: the luminance varies somewhere (a plot on white has dark lines).
    spread=$(oiiotool "$png" --printstats 2>/dev/null | sed -n 's/.*Stats StdDev: *\([0-9.]*\).*/\1/p')
    check "$name.png is a 320x240 image ($size) that is not blank (std dev $spread)" \
        awk -v s="$size" -v d="$spread" 'BEGIN { exit !(s == "320x240" && d + 0 > 0.01) }'
    check "$name.svg is an SVG" grep -q '<svg' "$fig/$name.svg"
done

# The bows marked in figures 2 and 3 are the middle band's table peaks (argmax of the k1
# and k2 columns of droplet.csv, recomputed here).
nb=$(csv_rows "$TABLES/bands.csv")
lambda=$(csv_value "$TABLES/bands.csv" $((nb / 2)) lambda_nm)
peaks=$(awk -F, -v l="$lambda" 'NR == 1 { for (c = 1; c <= NF; c++) col[$c] = c; next }
    $1 + 0 == l + 0 { r = 180 - 0.5 * ($6 + $7)
        if ($col["k1"] > b1) { b1 = $col["k1"]; a1 = r }
        if ($col["k2"] > b2) { b2 = $col["k2"]; a2 = r } }
    END { printf "%.4f %.4f", a1, a2 }' "$TABLES/droplet.csv")
marks=$(awk -F, 'NR == 2 { printf "%.4f %.4f", $2, $3 }' "$fig/data/marks.csv")
check "marked bows ($marks deg) equal the table peaks at $lambda nm ($peaks)" test "$marks" = "$peaks"
# Figure 1's ray is Descartes' primary ray: cos^2 i = (n^2 - 1) / 3, D = 180 - bow.
check "figure 1's ray obeys Descartes' condition and its deviation is 180 deg minus its bow" \
    awk -F, 'NR == 2 { pi = atan2(0, -1); c = cos($4 * pi / 180)
        exit !(($2 * $2 - 1) / 3 - c * c < 1e-6 && c * c - ($2 * $2 - 1) / 3 < 1e-6 && ($6 + $7 - 180) ^ 2 < 1e-10) }' \
    "$fig/data/ray_angles.csv"
check "figure 5's weights give a white reflector Y = 1" \
    awk -F, 'NR > 1 { y += $6 } END { exit !(y > 0.999999 && y < 1.000001) }' "$fig/data/weights.csv"
check "figure 3 has one curve per band ($nb)" \
    test "$(awk 'NF == 0 { blank++; if (blank == 2) n++ ; next } { blank = 0 } END { print n + 1 }' "$fig/data/phase.dat")" -eq "$nb"
check "figure 6's cut has at least 10 chromaticities inside the xy diagram" \
    awk -F, 'NR > 1 && $2 > 0 && $3 > 0 && $2 + $3 < 1 { n++ } END { exit !(n >= 10) }' "$fig/data/cut.csv"
# Figure 7: the bow moves inwards as drops shrink (the brightest point within 34-44 deg).
bow_of() { awk -v lo=34 -v hi=44 '$2 >= lo && $2 <= hi && $3 > m { m = $3; a = $2 } END { print a }' "$fig/data/$1.dat"; }
b10=$(bow_of mie-10) b100=$(bow_of mie-100) b500=$(bow_of mie-500) bg=$(bow_of geometric)
check "figure 7's primary moves in as drops shrink: $b10 (10 um) < $b100 (0.1 mm) < $b500 (0.5 mm) < $bg deg (geometric)" \
    awk -v a="$b10" -v b="$b100" -v c="$b500" -v d="$bg" 'BEGIN { exit !(a < b && b < c && c < d) }'
# Figure 9: each order's curve reaches Descartes' ray (the end of its lit side), polarized
# there as Fresnel says; Mie's 0.25 mm bow is as strongly polarized.
ends=$(awk '$1 <= 2 { print $1, $2 }' "$fig/data/dop-descartes.dat" | while read -r k bow; do
    awk -v b="$bow" 'NF && (n == 0 || ($1 - b) ^ 2 < best) { best = ($1 - b) ^ 2; r = $1; d = $2; n++ }
        END { printf "%s %s ", r, d }' "$fig/data/dop-k$k.dat"; done)
marks9=$(awk '$1 <= 2 { printf "%s %s ", $2, $3 }' "$fig/data/dop-descartes.dat")
check "figure 9: orders 1 and 2 reach (angle, polarization) $ends next to Fresnel at the Descartes rays $marks9 (0.93, 0.81)" \
    awk -v a="$ends" -v b="$marks9" 'BEGIN { split(a, x, " "); split(b, y, " "); ok = 1
        for (i = 1; i <= 3; i += 2) ok = ok && (x[i] - y[i]) ^ 2 < 0.05 ^ 2 && (x[i + 1] - y[i + 1]) ^ 2 < 0.03 ^ 2
        exit !(ok && y[2] > 0.92 && y[2] < 0.94 && y[4] > 0.8 && y[4] < 0.82) }'
# Figure 10: the spheroid's primary at the top (phi 0) 4-7 deg inside the sphere's, its
# secondary outside; at the side (phi 90) both within 0.1 deg of the sphere's (the
# brightest points within 34-44 and 49-55 deg).
peak() { awk -v lo="$2" -v hi="$3" '$1 >= lo && $1 <= hi && $2 > m { m = $2; a = $1 } END { print a }' "$fig/data/$1.dat"; }
s1=$(peak sphere-phi 34 44) s2=$(peak sphere-phi 49 55) t1=$(peak spheroid-phi0 34 44) t2=$(peak spheroid-phi0 49 55)
d1=$(peak spheroid-phi90 34 44) d2=$(peak spheroid-phi90 49 55)
check "figure 10: at the top the spheroid's bows are at $t1 and $t2 deg (the sphere's $s1, $s2), at the side $d1 and $d2" \
    awk -v s1="$s1" -v s2="$s2" -v t1="$t1" -v t2="$t2" -v d1="$d1" -v d2="$d2" 'BEGIN {
        exit !(s1 - t1 > 4 && s1 - t1 < 7 && t2 > s2 && (d1 - s1) ^ 2 < 0.01 && (d2 - s2) ^ 2 < 0.01) }'
mie9=$(awk '$1 > 40.5 && $1 < 42.5 && $2 > m { m = $2 } END { print m }' "$fig/data/dop-mie-250.dat")
check "figure 9: Mie's 0.25 mm primary is polarized up to $mie9 (> 0.85)" awk -v m="$mie9" 'BEGIN { exit !(m > 0.85) }'
tap_status
