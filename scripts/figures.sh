#!/bin/bash
# figures.sh — make figures: every plot drawn from Iris' own outputs (tablegen's tables and
# ray paths, the compositor's band weights, a render of the default scene).
# usage: scripts/figures.sh   env: FIGURES (out/figures), SIZE (800,600 pixels per PNG),
#   W, H (render of the default scene for figure 6; 320x240), TABLES, BIN
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
. "$root/tests/lib/csv.sh"
FIGURES=${FIGURES:-$root/out/figures}
SIZE=${SIZE:-800,600}
W=${W:-320}
H=${H:-240}
TABLES=${TABLES:-$root/build/tables}
BIN=${BIN:-$root/build/bin}
data="$FIGURES/data"
mkdir -p "$data"

# Data, all from Iris' own tools.
"$BIN/tablegen" --ray-paths 48 --out "$data"
"$BIN/compositor" --bands "$TABLES/bands.csv" --weights "$data/weights.csv" --gamut "$data/gamut.csv"
nb=$(csv_rows "$TABLES/bands.csv")
mid=$((nb / 2))
# Figure 3's curves: one gnuplot data block per band, coloured by the band's own sRGB.
awk -F, 'FNR == 1 { next }
    FILENAME ~ /weights/ { col[$2] = int($8 * 255) * 65536 + int($9 * 255) * 256 + int($10 * 255); next }
    { if ($1 != last && last != "") printf "\n\n"; last = $1
      c = 0.5 * ($3 + $4); t = 0.5 * ($6 + $7)
      printf "%s %.8f %.5f %.6e %d\n", $1, c, 180 - t, $5, col[$1] }' \
    "$data/weights.csv" "$TABLES/droplet.csv" >"$data/phase.dat"
# The angles figure 3 marks: the middle band's bows as found in its table.
{ echo "lambda_nm,bow1_deg,bow2_deg"; csv_select "$TABLES/bands.csv" lambda_nm bow1_deg bow2_deg | sed -n "$((mid + 1))p"; } \
    >"$data/marks.csv"
# Figure 2: one polyline per ray and order from the entry point on (linetype = order + 2),
# and the incoming beam once (linetype 6).
awk -F, 'NR > 1 && $4 > 0 { key = $3 " " $1; if (key != last && last != "") printf "\n"; last = key
    print $5, $6, $3 + 2 }
    NR > 1 && $3 == -1 && $4 <= 1 { beam[$1] = beam[$1] sprintf("%s %s 6\n", $5, $6) }
    END { for (r in beam) printf "\n%s", beam[r] }' "$data/ray_paths.csv" >"$data/rays.dat"
# Figure 6: a spectral render of the default scene, its XYZ, and a radial cut on the lit side.
BANDS="$data/bands" OUT="$data" DECLARES="" TABLES="$TABLES" \
    RAIN_OUT=1 "$root/tests/lib/render.sh" "$root/tests/scenes/rainbow.pov" "$W" "$H" >"$data/render.log"
work=$(ls -d "$data"/bands/rainbow-*/"${W}x${H}"-*)
mapfile -t inputs <"$work/bands.txt"
"$BIN/compositor" --quiet --bands "$TABLES/bands.csv" --xyz --exr "$data/xyz.exr" "${inputs[@]}"
"$BIN/radialcut" "$work/iris_view.txt" "$data/xyz.exr" -30 30 60 0.25 >"$data/cut.csv"
# Figures 7 and 8: wave-optics tables at 550 nm by drop radius (narrow gamma distributions,
# 4.5 % spread, so the curves show the bows and not one size's fine ripple), and Airy's
# theory beside Mie. Columns: theta, angle from the antisolar point, p (1/sr), and
# Qsca p, the scattering per unit of the drops' geometric cross-section, which compares
# tables with and without the diffraction peak (Qsca 2 against 1).
table_dat() {
    csv_select "$1/droplet.csv" theta_lo_deg theta_hi_deg phase | awk -F, -v q="$(csv_value "$1/bands.csv" 0 qsca)" '
        { t = 0.5 * ($1 + $2); printf "%.4f %.5f %.6e %.6e\n", t, 180 - t, $3, q * $3 }' | sort -n
}
: >"$data/radii.txt"
for r in 10 20 100 250 500; do
    for model in mie airy; do
        [ "$model" = airy ] && [ "$r" != 100 ] && [ "$r" != 500 ] && continue
        "$BIN/tablegen" --band 550 --model $model --sizes gamma --radius $r --width 0.002 --radii 12 \
            --out "$data/$model-$r" --quiet
        table_dat "$data/$model-$r" >"$data/$model-$r.dat"
    done
    echo "$r" >>"$data/radii.txt"
done
"$BIN/tablegen" --band 550 --bucket-deg 0.02 --coarse-factor 25 --out "$data/geometric" --quiet
table_dat "$data/geometric" >"$data/geometric.dat"
# Figure 9: the degree of polarization (s - p) / (s + p) against the angle from the
# antisolar point, per order (geometric optics at 550 nm, tablegen --order-polarization:
# the tracer's own s and p per order; a blank line where an order sends no light) and of
# the whole table (geometric, and Mie's 0.25 mm drops from figure 7's tables).
"$BIN/tablegen" --band 550 --bucket-deg 0.02 --coarse-factor 25 --order-polarization --out "$data/orders"
for k in 1 2 3; do
    csv_select "$data/orders/droplet_orders.csv" theta_lo_deg theta_hi_deg "k${k}_s" "k${k}_p" | awk -F, '
        { r = 180 - 0.5 * ($1 + $2)
          if ($3 + $4 > 0) { printf "%.4f %.6f\n", r, ($3 - $4) / ($3 + $4); gap = 0 }
          else if (!gap) { print ""; gap = 1 } }' >"$data/dop-k$k.dat"
done
csv_select "$data/orders/descartes.csv" k bow_deg dop | awk -F, '$1 <= 3 { print $1, $2, $3 }' >"$data/dop-descartes.dat"
# table_dop DIR HALF_DEG: s and p averaged over the bins within HALF_DEG of each bin (rows
# run in increasing angle from the antisolar point), then their degree of polarization.
table_dop() {
    csv_select "$1/droplet.csv" theta_lo_deg theta_hi_deg phase_s phase_p | awk -F, -v h="$2" '
        { r[NR] = 180 - 0.5 * ($1 + $2); s[NR] = $3; p[NR] = $4 }
        END { for (i = 1; i <= NR; i++) { a = 0; b = 0
                  for (j = i; j >= 1 && r[i] - r[j] <= h + 1e-9; j--) { a += s[j]; b += p[j] }
                  for (j = i + 1; j <= NR && r[j] - r[i] <= h + 1e-9; j++) { a += s[j]; b += p[j] }
                  printf "%.4f %.6f\n", r[i], (a - b) / (a + b) } }'
}
table_dop "$data/geometric" 0 >"$data/dop-geometric.dat"
# Mie's: over 0.14 deg, which keeps the supernumeraries (0.6-1.1 deg apart) and evens out
# the size distribution's finer ripple (0.06 deg), strong in p where p is faint.
table_dop "$data/mie-250" 0.07 >"$data/dop-mie-250.dat"
# Figure 10: p(theta) of a spheroid of axis ratio 0.95 (a falling 1.6 mm drop) under a sun
# at the horizon, 550 nm, at phi 0 (the bow's top: slice 0-5 deg, folded about 0), 45
# (slices 40-50) and 90 deg (85-95: the side), beside the sphere's (the same tracer's
# rays, 2e6 of them, and the sphere's tracer). Columns: angle from the antisolar point, p.
"$BIN/tablegen" --band 550 --shape spheroid --axis-ratio 0.95 --rays 2000000 --out "$data/spheroid" --quiet
"$BIN/tablegen" --band 550 --rays 2000000 --out "$data/sphere" --quiet
for phi in 0 45 90; do # the slices' first edges: 0 alone, else the two either side
    awk -F, -v phi="$phi" 'NR > 1 && ($2 == phi || (phi > 0 && $2 == phi - 5)) { a = 180 - 0.5 * ($4 + $5); s[a] += $6; n[a]++ }
        END { for (a in s) printf "%.4f %.6e\n", a, s[a] / n[a] }' "$data/spheroid/droplet_phi.csv" | sort -n >"$data/spheroid-phi$phi.dat"
done
csv_select "$data/sphere/droplet.csv" theta_lo_deg theta_hi_deg phase | awk -F, '{ printf "%.4f %.6e\n", 180 - 0.5 * ($1 + $2), $3 }' |
    sort -n >"$data/sphere-phi.dat"
# Figure 11: the direct sun's spectrum at 60, 10, 2 and 0.5 deg elevation in ASTM G-173's air
# (tablegen's default atmosphere), and above the atmosphere; one block per elevation, each
# coloured by the sun's own sRGB there (iris_bands.inc's Iris__Sunlight_Rgb, its brightest
# channel at 0.7), its spectrum also divided by its largest value over 380-780 nm. Columns:
# lambda, W m-2 nm-1, relative, colour, the spectrum above the atmosphere.
"$BIN/tablegen" --sunlight-spectra 60,10,2,0.5 --out "$data/sunlight"
# the sun's linear sRGB at each elevation, its brightest channel 1: "elevation r g b"
awk '/Iris__Sunlight_Rgb = array/ { f = NR; next }
    f && NR > f && /</ { gsub(/[<> ]/, ""); split($0, q, ","); j = NR - f - 1
        m = q[1]; if (q[2] > m) m = q[2]; if (q[3] > m) m = q[3]
        for (k = 1; k <= 4; k++) if (j == int(e[k] * 10 + 0.5)) print e[k], q[1] / m, q[2] / m, q[3] / m }
    BEGIN { split("60 10 2 0.5", e, " ") }' "$TABLES/iris_bands.inc" >"$data/sunlight/linear.txt"
# ... through the sRGB curve (OpenImageIO's) at 0.7: gnuplot's 0xRRGGBB, "elevation colour"
while read -r el r g b; do
    oiiotool --pattern "constant:color=$r,$g,$b" 1x1 3 --colorconvert linear sRGB --printstats 2>/dev/null |
        awk -v el="$el" '/Stats Avg/ { printf "%s %d\n", el, (int(0.7 * $3 * 255) * 256 + int(0.7 * $4 * 255)) * 256 + int(0.7 * $5 * 255) }'
done <"$data/sunlight/linear.txt" >"$data/sunlight/colours.txt"
awk -F, 'FILENAME ~ /colours/ { split($0, w, " "); col[w[1]] = w[2]; next }
    FNR == 1 { next }
    { for (c = 3; c <= 6; c++) { v[c, $1] = $c; if ($1 >= 380 && $1 <= 780 && $c > top[c]) top[c] = $c }; lam[++n] = $1
      etr[$1] = $2 }
    END { split("60 10 2 0.5", e, " ")
        for (c = 3; c <= 6; c++) {
            if (c > 3) printf "\n\n"
            for (i = 1; i <= n; i++) printf "%s %.6g %.6g %d %.6g\n", lam[i], v[c, lam[i]], v[c, lam[i]] / top[c], col[e[c - 2]], etr[lam[i]] } }' \
    FS=',' "$data/sunlight/colours.txt" "$data/sunlight/sunlight_spectra.csv" >"$data/sunlight.dat"
# The spectral locus, closed by the line of purples.
awk -F, 'NR > 1 { s = $2 + $3 + $4; if (s > 0) { printf "%.6f,%.6f\n", $2 / s, $3 / s
    if (!first) first = sprintf("%.6f,%.6f", $2 / s, $3 / s) } } END { print first }' "$root/data/cie1931_2deg_1nm.csv" \
    >"$data/locus.dat"

for gp in "$root"/figures/*.gp; do
    name=$(basename "$gp" .gp)
    for term in png svg; do
        out="$FIGURES/$name.$term"
        gnuplot -e "root='$root'; data='$data'; tables='$TABLES'; out='$out.tmp'; term='$term'; size='$SIZE'" "$gp" ||
            { echo "figures: gnuplot failed on $name.gp" >&2; exit 1; }
        mv "$out.tmp" "$out"
    done
done
echo "figures: wrote $(ls "$FIGURES"/*.png | wc -l) PNG and $(ls "$FIGURES"/*.svg | wc -l) SVG figures in $FIGURES"
