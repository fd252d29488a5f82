#!/bin/bash
# pov_tables.sh — POV-Ray itself parses tablegen's includes and samples its df3 maps; the
# values must match droplet.csv within the include's stated quantization step.
. "$(dirname "$0")/../lib/lib.sh"
scratch
TABLES=${1:-${TABLES:-$ROOT/build/tables}}
count=$(csv_rows "$TABLES/bands.csv")

# sample BAND: writes "theta,phase,quantum" lines sampled by POV-Ray for one band.
sample() {
    cat >"$TMP/sample.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1 }
#include "iris_bands.inc"
#include Iris__Band_Include[$1]
#declare Phase = function { pattern { density_file df3 Iris__Phase_Df3 interpolate 0 } }
#declare Span = Iris__Phase_Df3_Voxels * Iris__Phase_Deg_Per_Voxel;
#declare Half = Iris__Phase_Deg_Per_Voxel / 2;
// Voxel centres across the table, plus the bows the include says it found.
#declare Thetas = array[10] { Half, 10 + Half, 45 + Half, 90 + Half, 125 + Half,
    180 - Iris__Bow2_Deg, 180 - Iris__Bow1_Deg, 141 + Half, 160 + Half, 180 - Half }
#fopen Out "samples.txt" write
#write (Out, "count,", Iris__Band_Count, "\n", "lambda,", str(Iris__Lambda_nm, 0, 6), "\n")
#for (K, 0, 9)
  #write (Out, str(Thetas[K], 0, 6), ",", str(Phase(Thetas[K] / Span, 0.5, 0.5) * Iris__Phase_Scale, 0, 16),
         ",", str(Iris__Phase_Quantum * 1e12, 0, 6), "\n")
#end
#fclose Out
POV
    (cd "$TMP" && rm -f samples.txt && "$BIN/iris" --povray +L"$TABLES" +Isample.pov +W1 +H1 -D -F -GA 2>"$TMP/pov.log")
}

for band in 0 $((count / 2)) $((count - 1)); do
    if ! sample $band || [ ! -s "$TMP/samples.txt" ]; then
        not_ok "POV-Ray parses band $band's include and samples its df3 ($(tail -3 "$TMP/pov.log"))"
        continue
    fi
    lambda=$(sed -n 's/^lambda,//p' "$TMP/samples.txt")
    n=$(sed -n 's/^count,//p' "$TMP/samples.txt")
    check "band $band: POV-Ray reads Iris__Band_Count = $n from iris_bands.inc (bands.csv has $count)" \
        test "$n" = "$count"
    # Each sampled theta falls in exactly one CSV bin of this band.
    report=$(awk -F, -v lambda="$lambda" '
        FNR == NR { if ($0 !~ /^(count|lambda),/) { th[++m] = $1; pov[m] = $2; q = $3 * 1e-12 } next }
        FNR > 1 && $1 + 0 == lambda + 0 {
            for (k = 1; k <= m; k++) if (th[k] >= $6 && th[k] < $7) { csv[k] = $5; seen[k] = 1 } }
        END {
            bad = 0; worst = 0
            for (k = 1; k <= m; k++) {
                if (!seen[k]) { bad++; continue }
                d = pov[k] - csv[k]; if (d < 0) d = -d
                tol = q + 1e-10 * csv[k]
                if (d > tol) bad++
                if (d / q > worst) worst = d / q
            }
            printf "%d %d %.3f\n", m, bad, worst
        }' "$TMP/samples.txt" "$TABLES/droplet.csv")
    set -- $report
    check "band $band ($lambda nm): $1 POV-Ray df3 samples match droplet.csv within the quantum (worst $3 quanta)" \
        test "$1" -eq 10 -a "$2" -eq 0
done
tap_status
