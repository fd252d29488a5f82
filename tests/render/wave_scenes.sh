#!/bin/bash
# wave_scenes.sh — the wave-optics scenes through the normal pipeline: each scene's own
# table set from its sidecar (driver/tables.c), a rain-only render, and the bow in
# the image measured against the table it was rendered from (bowcheck --profile).
. "$(dirname "$0")/../lib/lib.sh"
scratch
export BIN BANDS="$TMP/bands" OUT="$TMP/out"
BUILD=${BUILD_DIR:-$ROOT/build}

# Profiles are "alpha value" lines, alpha ascending, 0.25 deg apart.
# table_profile TABLES BAND: the unpolarized phase of one band against alpha.
table_profile() {
    csv_select "$1/droplet.csv" lambda_nm theta_lo_deg theta_hi_deg phase |
        awk -F, -v lam="$(csv_value "$1/bands.csv" "$2" lambda_nm)" '
        $1 == lam { a = 180 - 0.5 * ($2 + $3); b = int(a / 0.25); s[b] += $4; n[b]++ }
        END { for (b in s) printf "%.3f %.8g\n", (b + 0.5) * 0.25, s[b] / n[b] }' | sort -n
}
image_profile() { "$BIN/bowcheck" --profile "$1" "$2" "$3" "$4" | awk -F, 'NR > 1 { print $1, $2 }'; }
# bow_stats: "peak width first_spacing maxima_inside" of a profile on stdin, smoothed over
# three bins. The width is the full width at half height above the darkest point within
# 8 deg inside the peak; maxima inside count local maxima from 0.5 to 6 deg inside.
bow_stats() {
    awk -v lo="$1" -v hi="$2" '
        { a[NR] = $1; v[NR] = $2 }
        END {
            for (i = 2; i < NR; i++) s[i] = (v[i - 1] + v[i] + v[i + 1]) / 3
            for (i = 2; i < NR; i++) if (a[i] >= lo && a[i] <= hi && (p == 0 || s[i] > s[p])) p = i
            base = s[p]
            for (i = 2; i < NR; i++) if (a[i] >= a[p] - 8 && a[i] <= a[p] && s[i] < base) base = s[i]
            half = (s[p] + base) / 2
            for (l = p; l > 2 && s[l] > half; l--) ;
            for (r = p; r < NR - 1 && s[r] > half; r++) ;
            first = 0; count = 0
            for (i = p - 1; i > 2; i--) {
                if (a[i] < a[p] - 6) break
                if (a[i] <= a[p] - 0.5 && s[i] > s[i - 1] && s[i] >= s[i + 1]) { count++; if (!first) first = a[p] - a[i] }
            }
            printf "%.2f %.2f %.2f %d\n", a[p], a[r] - a[l], first, count
        }'
}

render_scene() { # NAME: its tables, then a rain-only render at 160x120 with the view written
    name=$1
    if ! tables=$("$BIN/iris" --make-tables "$(scene_path "$name")" 15 "$BUILD" 2>"$TMP/$name.tables.log"); then
        not_ok "$name: scene tables ($(tail -1 "$TMP/$name.tables.log"))"
        return 1
    fi
    check "$name: its tables come from scenes/$name.tables ($(grep -h '^#declare Iris__Model\|^#declare Iris__Drop_Sizes\|^#declare Iris__Drop_Radius_um' "$tables/iris_bands.inc" | sed 's/#declare //; s/;//' | tr '\n' ' '))" \
        grep -q '^#declare Iris__Model = "mie";' "$tables/iris_bands.inc"
    if ! TABLES=$tables AA=0 DECLARES="" \
        "$ROOT/tests/lib/render.sh" "$(scene_path "$name")" 160 120 >"$TMP/$name.log" 2>&1; then
        not_ok "$name renders ($(tail -1 "$TMP/$name.log"))"
        return 1
    fi
    work=$(ls -d "$BANDS/$name"-*/160x120-*)
    nb=$(csv_rows "$tables/bands.csv")
    mid=$((nb / 2))
    pass() { sed -n "$(($1 + 1))p" "$work/bands.txt"; }
}

# ---- fogbow -------------------------------------------------------------------------
if render_scene fogbow; then
    read -r tp tw _ _ < <(table_profile "$tables" $mid | bow_stats 30 46)
    read -r ip iw _ _ < <(image_profile "$work/iris_view.txt" "$(pass $mid)" -50 50 | bow_stats 30 46)
    read -r p0 _ _ _ < <(image_profile "$work/iris_view.txt" "$(pass 0)" -50 50 | bow_stats 30 46)
    read -r p1 _ _ _ < <(image_profile "$work/iris_view.txt" "$(pass $((nb - 1)))" -50 50 | bow_stats 30 46)
    desc=$(csv_value "$tables/bands.csv" "$mid" descartes1_deg)
    check "fogbow image: the middle band's bow at $ip deg, table $tp deg (within 1 deg), inside Descartes' $desc deg" \
        awk -v a="$ip" -v b="$tp" -v d="$desc" 'BEGIN { exit !(a - b < 1 && b - a < 1 && a < d - 1) }'
    check "fogbow image: broad, $iw deg wide at half height (table $tw deg; within 30 %, and over 2 deg)" \
        awk -v a="$iw" -v b="$tw" 'BEGIN { exit !(a > 2 && a < 1.3 * b && a > 0.7 * b) }'
    check "fogbow image: white, its width $iw deg exceeds twice the spread of the bands' bows ($p0 to $p1 deg)" \
        awk -v w="$iw" -v a="$p0" -v b="$p1" 'BEGIN { d = b - a; if (d < 0) d = -d; exit !(w > 2 * d) }'
fi

# POV-Ray reads the wave tables' 9000-voxel df3 maps back as written.
if [ -n "${tables:-}" ]; then
    bash "$ROOT/tests/render/pov_tables.sh" "$tables" >"$TMP/pov.txt" 2>&1
    adopt "fogbow tables: " "$TMP/pov.txt"
fi

# ---- supernumeraries ---------------------------------------------------------------------
if render_scene supernumerary; then
    read -r tp _ tf tn < <(table_profile "$tables" $mid | bow_stats 38 44)
    read -r ip _ if in < <(image_profile "$work/iris_view.txt" "$(pass $mid)" -15 15 | bow_stats 38 44)
    check "supernumerary image: primary at $ip deg, table $tp deg (within 0.5 deg)" \
        awk -v a="$ip" -v b="$tp" 'BEGIN { exit !(a - b < 0.5 && b - a < 0.5) }'
    check "supernumerary image: $in maxima within 6 deg inside the primary (table: $tn), at least 2" \
        test "$in" -ge 2
    check "supernumerary image: the first is $if deg inside the primary, table $tf deg (within 0.4 deg)" \
        awk -v a="$if" -v b="$tf" 'BEGIN { exit !(a > 0 && a - b < 0.4 && b - a < 0.4) }'
fi

# Radiometry through iris.inc: a slab of rain seen at 120.25 deg from the sun (sun
# strength 1000, black surroundings) must shine pi p Qsca/Qext (1 - exp(-k tau)) / k, with
# tau = Sigma Qext L across it and k = 1 + 1 / |sun.z|: the view and the sunlight both
# dimmed by the rain before each drop (the sun is behind the camera, so the sunlight
# enters by the near face). An optically thin slab with geometric tables (Q = 1) and Mie
# tables (Q = 2, half of it diffraction) alike — a macro that ignored the efficiencies
# would be 50 % off with Mie — and a thick one (tau = 1, k tau = 3), where the light
# falls off 20-fold along the ray inside: POV-Ray's default media sampling (method 3,
# with its shadow rays through the rain), as iris.inc used it before, came out 27 %
# bright there, its midpoints alone 1 % dark; each sample now stands for its interval's
# integral (thicker slabs: tests/render/rain_samples.sh).
cat >"$TMP/slab.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 }
#include "iris.inc"
Iris_Sun(<0, 0.863836, -0.503774>, 1000)
Iris_Camera(<0, 0, 0>, <0, 0, 1>, 0.2)
Iris_Rain(box { <-50, -50, 10>, <50, 50, 10 + Thick> }, <0, 0, 0>, Slab_Sigma)
POV
"$BIN/tablegen" --model mie --sizes gamma --radius 100 --width 0.01 --radii 48 --band 550 --out "$TMP/slab-mie" --quiet
for case in "$ROOT/build/tables 1 0.01" "$TMP/slab-mie 1 0.01" "$ROOT/build/tables 10 0.1"; do
    read -r t thick sigma <<<"$case"
    k=$(csv_select "$t/bands.csv" index lambda_nm | awk -F, '$2 == 550 { print $1 }')
    for mode in bands fast; do
        TABLES=$t MODE=$mode AA=0 BANDS="$TMP/slab-bands" OUT="$TMP/slab-out" DECLARES="Declare=Thick=$thick Declare=Slab_Sigma=$sigma" \
            "$ROOT/tests/lib/render.sh" "$TMP/slab.pov" 8 8 >"$TMP/slab.log" 2>&1
        work=$(ls -td "$TMP"/slab-bands/slab-*/8x8-$mode-* | head -1)
        img=$(oiiotool "$work/rain.exr" --ch "$k" --printstats 2>/dev/null | sed -n 's/.*Stats Avg: *\([0-9.e-]*\) .*/\1/p')
        read -r model ratio expect tau < <({ csv_select "$t/bands.csv" lambda_nm qsca qext model | sed 's/^/band,/'
            csv_select "$t/droplet.csv" lambda_nm theta_lo_deg theta_hi_deg phase; } | awk -F, -v img="$img" -v thick="$thick" -v sigma="$sigma" '
            $1 == "band" { if ($2 == 550) { qs = $3; qe = $4; model = $5 } next }
            $1 == 550 { m = 0.5 * ($2 + $3); if (m >= 120.15 && m <= 120.35) { s += $4; n++ } }
            END { tau = sigma * thick * qe; kk = 1 + 1 / 0.503774
                e = 1000 * 3.14159265 * (s / n) * qs / qe * (1 - exp(-kk * tau)) / kk
                printf "%s %.4f %.5g %.3g\n", model, img / e, e, tau }')
        check "radiometry, $model tables, MODE=$mode: a rain slab of optical depth $tau at 120.25 deg shines $img, expected $expect (ratio $ratio, within 2 %)" \
            awk -v r="$ratio" 'BEGIN { exit !(r > 0.98 && r < 1.02) }'
    done
done

# make render SCENE=fogbow finds scenes/fogbow.pov and renders it with its sidecar's tables.
make -s -C "$ROOT" render TABLES= SCENE=fogbow W=8 H=6 OUT="$TMP/mk" BANDS="$TMP/mkbands" >"$TMP/mk.log" 2>&1
check "make render SCENE=fogbow renders scenes/fogbow.pov with its own table set" \
    grep -q "^key tables .*/tables-fogbow-[0-9a-f]*-step15\$" "$TMP"/mkbands/fogbow-*/8x6-*/pass_scene.rec

# ---- the sidecar's table set is cached, and remade when the options change -------------
out=$("$BIN/iris" --make-tables "$ROOT/scenes/fogbow.pov" 15 "$BUILD" 2>&1 >/dev/null)
check "scene tables unchanged: not made again (stderr: '${out}')" test -z "$out"
mkdir -p "$TMP/own"
cp "$ROOT/scenes/fogbow.pov" "$TMP/own/fog.pov"
printf -- '--model mie --radius 10 --lambda-samples 2\n' >"$TMP/own/fog.tables"
d1=$("$BIN/iris" --make-tables "$TMP/own/fog.pov" 60 "$TMP/build" 2>/dev/null)
check "a user's sidecar (single 10 um drops) makes its own table set" grep -q '^#declare Iris__Drop_Radius_um = 10;' "$d1/iris_bands.inc"
digest=$(tree_digest "$d1")
printf -- '--model mie --radius -3\n' >"$TMP/own/fog.tables"
if "$BIN/iris" --make-tables "$TMP/own/fog.pov" 60 "$TMP/build" >/dev/null 2>"$TMP/bad.err"; then
    not_ok "a sidecar with a bad radius is refused (it succeeded)"
else
    check "a sidecar with a bad radius is refused: $(tail -1 "$TMP/bad.err")" grep -q "radius" "$TMP/bad.err"
fi
check "the failed run left the good table set as it was" test "$(tree_digest "$d1")" = "$digest"
tap_status
