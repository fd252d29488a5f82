#!/bin/bash
# fast_path.sh — the default fast path (one grey rain pass, the phase function applied per
# pixel by the compositor) against the reference MODE=bands (POV-Ray computes every band),
# on the default, fogbow and supernumerary scenes; the bow's place under cameras the scene
# states itself (a fisheye, a rolled camera); and the warning for pixels that mix angles.
. "$(dirname "$0")/lib.sh"
scratch
export BIN BANDS="$TMP/bands" OUT="$TMP/out"
TABLES=${TABLES:-$ROOT/build/tables}
BUILD=${BUILD_DIR:-$ROOT/build}
SCENES="$ROOT/tests/scenes"

# profile_cmp A B: the largest difference of two "alpha,mean,pixels" profiles, as a
# fraction of B's peak.
profile_cmp() {
    awk -F, 'FNR == 1 { f++; next } f == 1 { a[$1] = $2; next }
        ($1 in a) { d = a[$1] - $2; if (d < 0) d = -d; if (d > worst) worst = d; if ($2 > peak) peak = $2 }
        END { printf "%.5f", (peak > 0 ? worst / peak : 1) }' "$1" "$2"
}

# compare NAME TABLES SS W H AZ_LO AZ_HI STRICT: renders NAME in both modes at SS x SS
# samples per pixel and compares every band's radial profile and the final images. With
# STRICT=0 the largest pixel difference is printed, not checked: under a point sun the
# geometric table's bow is a caustic, a step in p that MODE=bands point-samples (its own
# error at SS=4 is larger than the fast path's, see the README), so only the percentiles
# are checked there.
compare() {
    name=$1 t=$2 ss=$3 w=$4 h=$5 azlo=$6 azhi=$7 strict=${8:-1} label=$1${9:-}
    for mode in fast bands; do
        if ! TABLES=$t MODE=$mode SS=$ss DECLARES="Declare=Iris_Write_View=1" OUT="$TMP/out-$mode" \
            BANDS="$TMP/bands-$label" "$ROOT/scripts/render.sh" "$ROOT/scenes/$name.pov" "$w" "$h" >"$TMP/$name-$mode.log" 2>&1; then
            not_ok "$label renders in MODE=$mode ($(tail -1 "$TMP/$name-$mode.log"))"
            return
        fi
    done
    wf=$(ls -d "$TMP/bands-$label/$name/${w}x$h-fast-"*) wb=$(ls -d "$TMP/bands-$label/$name/${w}x$h-bands-"*)
    nb=$(($(wc -l <"$t/bands.csv") - 1))
    worst=0 at=0
    for ((k = 0; k < nb; k++)); do
        "$BIN/bowcheck" --profile "$wb/iris_view.txt" "$wf/rain.exr:$k" "$azlo" "$azhi" >"$TMP/pf.csv"
        "$BIN/bowcheck" --profile "$wb/iris_view.txt" "$wb/rain.exr:$k" "$azlo" "$azhi" >"$TMP/pb.csv"
        d=$(profile_cmp "$TMP/pf.csv" "$TMP/pb.csv")
        if awk -v d="$d" -v w="$worst" 'BEGIN { exit !(d > w) }'; then worst=$d at=$k; fi
    done
    check "$label, fast vs MODE=bands (SS=$ss): every band's radial profile within 1 % of its peak (worst band $((at + 1)): $worst)" \
        awk -v w="$worst" 'BEGIN { exit !(w < 0.01) }'
    read -r _ _ _ p99 < <("$BIN/bandcmp" "$wf/rain.exr" "$wb/rain.exr" | tail -1 | awk '{ print $1, $2, $3, $5 }')
    echo "# $label: per pixel, the worst band's 99th-percentile difference is $p99 of its peak"
    read -r _ mean _ max _ _ _ p99 _ < <("$BIN/deltae" "$TMP/out-fast/$name.exr" "$TMP/out-bands/$name.exr")
    check "$label, fast vs MODE=bands: final images CIEDE2000 mean $mean < 0.5" awk -v m="$mean" 'BEGIN { exit !(m < 0.5) }'
    if [ "$strict" = 1 ]; then
        check "$label, fast vs MODE=bands: final images CIEDE2000 max $max < 2 (99th percentile $p99)" \
            awk -v m="$max" 'BEGIN { exit !(m < 2) }'
    else
        check "$label, fast vs MODE=bands: final images CIEDE2000 99th percentile $p99 < 2 (max $max, the reference's sampling of the caustic)" \
            awk -v m="$p99" 'BEGIN { exit !(m < 2) }'
    fi
    check "$label: no warning of mixed angles in the fast path" bash -c "! grep -q 'several angles' '$TMP/$name-fast.log'"
}

compare rainbow "$TABLES" 4 96 72 -60 60 0 " (point sun)"
# The same scene under the sun's 0.53 deg disc, the caustic a real sun gives: every check.
"$BIN/tablegen" --sun-deg 0.53 --out "$TMP/disc" --quiet && "$BIN/raingen" --out "$TMP/disc" >/dev/null
compare rainbow "$TMP/disc" 4 96 72 -60 60 1 " (0.53 deg sun)"
for name in fogbow supernumerary; do
    own=$(BIN=$BIN "$ROOT/scripts/scene_tables.sh" "$ROOT/scenes/$name.pov" 15 "$BUILD" 2>/dev/null)
    compare "$name" "$own" 2 96 72 -50 50
done

# The bow under the scene's own camera: a fisheye and a rolled perspective camera, no
# Iris_Camera. Each pixel's angle from the antisolar point comes from a render of the same
# camera whose sky encodes that angle (cameras.pov, Calib=1). The bow's outer edge (half
# height, going outwards from the primary's peak) must be where the table has it.
# edge: the outer half-height crossing of the primary in a profile on stdin (a,v lines).
edge() {
    awk '{ a[NR] = $1; v[NR] = $2 }
        END {
            for (i = 1; i <= NR; i++) if (a[i] > 36 && a[i] < 46 && (p == 0 || v[i] > v[p])) p = i
            half = 0.5 * v[p]
            for (i = p; i < NR && v[i + 1] > half; i++) ;
            printf "%.3f", a[i] + (a[i + 1] - a[i]) * (v[i] - half) / (v[i] - v[i + 1])
        }'
}
table_profile() { # BAND: the table's phase in 0.25 deg bins of alpha
    awk -F, -v lam="$(awk -F, -v k="$1" 'NR == k + 2 { print $2 }' "$TABLES/bands.csv")" '
        NR > 1 && $1 == lam { a = 180 - 0.5 * ($6 + $7); b = int(a / 0.25); s[b] += $5; n[b]++ }
        END { for (b in s) printf "%.3f %.8g\n", (b + 0.5) * 0.25, s[b] / n[b] }' "$TABLES/droplet.csv" | sort -n
}
nb=$(($(wc -l <"$TABLES/bands.csv") - 1))
for cam in 1 2; do
    label=$([ $cam = 1 ] && echo "fisheye" || echo "rolled perspective camera")
    if AA=0 DECLARES="Declare=Cam=$cam" "$ROOT/scripts/render.sh" "$SCENES/cameras.pov" 240 240 >"$TMP/cam.log" 2>&1 &&
        AA=0 DECLARES="Declare=Cam=$cam Declare=Calib=1" "$ROOT/scripts/render_plain.sh" "$SCENES/cameras.pov" 240 240 "$TMP/calib$cam.exr"; then
        w=$(ls -td "$BANDS"/cameras/240x240-fast-* | head -1)
        for k in 0 $((nb / 2)) $((nb - 1)); do
            img=$("$BIN/bowcheck" --alpha-profile "$TMP/calib$cam.exr" "$w/rain.exr:$k" | awk -F, 'NR > 1 { print $1, $2 }' | edge)
            tab=$(table_profile $k | edge)
            check "$label: band $((k + 1))'s primary ends at $img deg in the image, $tab deg in the table (within 0.25 deg)" \
                awk -v a="$img" -v b="$tab" 'BEGIN { d = a - b; exit !(a > 30 && d < 0.25 && d > -0.25) }'
        done
    else
        not_ok "cameras.pov renders with Cam=$cam ($(tail -1 "$TMP/cam.log"))"
    fi
done

# A mirror beside the rain: pixels whose rain is seen reflected mix angles, and the fast
# path says so (the straight line to the camera sets the angle in both modes).
AA=0 "$ROOT/scripts/render.sh" "$SCENES/mirror.pov" 96 72 >"$TMP/mirror.log" 2>&1
check "rain seen in a mirror: the compositor warns ($(grep -o '[0-9]* of [0-9]* rain pixels see the rain at several angles' "$TMP/mirror.log"))" \
    grep -q 'several angles' "$TMP/mirror.log"
tap_status
