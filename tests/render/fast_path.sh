#!/bin/bash
# fast_path.sh — the default fast path (one grey rain pass, the phase function applied per
# pixel by the compositor) against the reference MODE=bands (POV-Ray computes every band),
# on the default, fogbow and supernumerary scenes; its anti-aliasing of the bow against
# supersampling; the bow's place under cameras the scene states itself (a fisheye, a
# rolled camera); and the warning for pixels that mix angles.
. "$(dirname "$0")/../lib/lib.sh"
scratch
export BIN BANDS="$TMP/bands" OUT="$TMP/out"
TABLES=${TABLES:-$ROOT/build/tables}
BUILD=${BUILD_DIR:-$ROOT/build}
SCENES="$ROOT/tests/scenes"

# worst_band VIEW_ARGS A B: "band value" of the band whose profiles differ most, A
# against B (rain.exr files), as a fraction of B's peak; VIEW_ARGS picks bowcheck's
# profile: "--profile VIEW AZ AZ" or "--alpha-profile ALPHA".
worst_band() {
    # shellcheck disable=SC2086
    "$BIN/bowcheck" --worst-band $1 "$2" "$3"
}
# images_check LABEL A.exr B.exr: the final images' CIEDE2000, mean < 0.5 and max < 2.
images_check() {
    read -r _ mean _ max _ _ _ p99 _ < <("$BIN/deltae" "$2" "$3")
    check "$1: final images CIEDE2000 mean $mean < 0.5" awk -v m="$mean" 'BEGIN { exit !(m < 0.5) }'
    check "$1: final images CIEDE2000 max $max < 2 (99th percentile $p99)" awk -v m="$max" 'BEGIN { exit !(m < 2) }'
}

# 1. The fast path's physics against MODE=bands, sampled alike: FOOTPRINT=df3 takes the
# phase function at each sample's angle through the df3's interpolation, as POV-Ray's band
# passes do, so both modes integrate the same samples (SS x SS a pixel; the scene pass
# with anti-aliasing 0.3). Every band's radial profile within 1 % of its peak, the final
# images within CIEDE2000 0.5 / 2. Under the point sun the bow's outer edge is geometric
# optics' caustic, a spike in the last 0.05 deg voxel, where the grey pass's angle (stored
# in half floats: 0.003 deg at the primary) moves a sample's share of the spike by several
# % of it: there SS=4 averages sixteen samples a pixel. At SS=2 the worst band's profile
# differed by 0.81 % with POV-Ray's shadow rays and method 3, by 1.14 % with iris.inc's
# sampled sunlight and by 3.1 % with its midpoint samples as well, the same samples
# weighted otherwise by the rain; 0.75 % at SS=3 (and 0.05 % of the peak per pixel at
# the 99th percentile throughout). With each sample standing for its interval's integral
# (the rain's weights along and across the rays changed again, not the angles): 1.10 %
# at SS=2, 1.04 % at SS=3, 0.76 % at SS=4 (the midpoints: 3.08, 0.75, 0.65 %): noise of
# the spike's quantization, which the samples average.
compare() { # LABEL SCENE TABLES AZ_LO AZ_HI SS
    label=$1 name=$2 t=$3 ss=$6 slug=$(echo "$1" | tr -c 'a-z0-9\n' _)
    for mode in fast bands; do
        if ! TABLES=$t MODE=$mode FOOTPRINT=df3 SS=$ss DECLARES="" OUT="$TMP/out-$mode" \
            BANDS="$TMP/bands-$slug" "$ROOT/tests/lib/render.sh" "$(scene_path "$name")" 96 72 >"$TMP/$name-$mode.log" 2>&1; then
            not_ok "$label renders in MODE=$mode ($(tail -1 "$TMP/$name-$mode.log"))"
            return
        fi
    done
    wf=$(ls -d "$TMP/bands-$slug/$name"-*/96x72-fast-*) wb=$(ls -d "$TMP/bands-$slug/$name"-*/96x72-bands-*)
    read -r at worst < <(worst_band "--profile $wb/iris_view.txt $4 $5" "$wf/rain.exr" "$wb/rain.exr")
    check "$label, fast vs MODE=bands: every band's radial profile within 1 % of its peak (worst: band $at, $worst)" \
        awk -v w="$worst" 'BEGIN { exit !(w < 0.01) }'
    read -r _ _ _ p99 < <("$BIN/bandcmp" "$wf/rain.exr" "$wb/rain.exr" | tail -1 | awk '{ print $1, $2, $3, $5 }')
    echo "# $label: per pixel, the worst band's 99th-percentile difference is $p99 of its peak"
    images_check "$label, fast vs MODE=bands" "$TMP/out-fast/$name.exr" "$TMP/out-bands/$name.exr"
    check "$label: no warning of mixed angles in the fast path" bash -c "! grep -q 'several angles' '$TMP/$name-fast.log'"
}
compare "rainbow (point sun)" rainbow "$TABLES" -60 60 4
# The same scene under the sun's 0.53 deg disc.
"$BIN/tablegen" --sun-deg 0.53 --out "$TMP/disc" --quiet && "$BIN/raingen" --out "$TMP/disc" >/dev/null
compare "rainbow (0.53 deg sun)" rainbow "$TMP/disc" -60 60 1
for name in fogbow supernumerary; do
    own=$("$BIN/iris" --make-tables "$(scene_path "$name")" 15 "$BUILD" 2>/dev/null)
    compare "$name" "$name" "$own" -50 50 1
done

# 2. The bow anti-aliased: the default fast path (one sample a pixel, p averaged over the
# angles the pixel spans, which it takes from how the angle changes to its neighbours)
# against 8 x 8 samples a pixel, each averaged over its own much smaller span, through a
# narrow rolled camera across the primary (cameras.pov, Cam=3: 16 deg over 64 pixels) into
# rain that nothing hides, so only the bow needs anti-aliasing, under the real sun's disc
# (under a point sun the bow's edge is a step in p, which no sampling converges on).
S=$SCENES/cameras.pov
AA=0 DECLARES="Declare=Cam=3 Declare=Calib=1" "$ROOT/tests/lib/render_plain.sh" "$S" 64 64 "$TMP/calib64.exr"
aa_compare() { # LABEL TABLES STRICT
    slug=$(echo "$1" | tr -c 'a-z0-9\n' _)
    if TABLES=$2 AA=0 DECLARES="Declare=Cam=3" BANDS="$TMP/aa-$slug" OUT="$TMP/aa1" "$ROOT/tests/lib/render.sh" "$S" 64 64 >"$TMP/aa.log" 2>&1 &&
        TABLES=$2 AA=0 SS=8 DECLARES="Declare=Cam=3" BANDS="$TMP/aa-$slug" OUT="$TMP/aa8" "$ROOT/tests/lib/render.sh" "$S" 64 64 >>"$TMP/aa.log" 2>&1; then
        w1=$(ls -d "$TMP/aa-$slug"/cameras-*/64x64-fast-aa0-ss1-*) w8=$(ls -d "$TMP/aa-$slug"/cameras-*/64x64-fast-aa0-ss8-*)
        read -r at worst < <(worst_band "--alpha-profile $TMP/calib64.exr" "$w1/rain.exr" "$w8/rain.exr")
        read -r _ mean _ max _ < <("$BIN/deltae" "$TMP/aa1/cameras.exr" "$TMP/aa8/cameras.exr")
        what="anti-aliased bow, $1: 1 vs 64 samples a pixel, every band's radial profile within 1 % of its peak (worst: band $at, $worst; CIEDE2000 mean $mean, max $max)"
        if [ "$3" = 1 ]; then
            check "$what" awk -v w="$worst" -v m="$max" 'BEGIN { exit !(w < 0.01 && m < 2) }'
        else
            echo "# $what"
        fi
    else
        not_ok "cameras.pov renders for the anti-aliasing check ($(tail -1 "$TMP/aa.log"))"
    fi
}
aa_compare "0.53 deg sun" "$TMP/disc" 1

# The bow under the scene's own camera: a fisheye and a rolled perspective camera, no
# Iris_Camera. Each pixel's angle from the antisolar point comes from a render of the same
# camera whose sky encodes that angle (cameras.pov, Calib=1). The bow's outer edge (half
# height, going outwards from the primary's peak) must be where the table has it.
nb=$(csv_rows "$TABLES/bands.csv")
for cam in 1 2; do
    label=$([ $cam = 1 ] && echo "fisheye" || echo "rolled perspective camera")
    if AA=0 DECLARES="Declare=Cam=$cam" "$ROOT/tests/lib/render.sh" "$SCENES/cameras.pov" 160 160 >"$TMP/cam.log" 2>&1 &&
        AA=0 DECLARES="Declare=Cam=$cam Declare=Calib=1" "$ROOT/tests/lib/render_plain.sh" "$SCENES/cameras.pov" 160 160 "$TMP/calib$cam.exr"; then
        w=$(ls -td "$BANDS"/cameras-*/160x160-fast-* | head -1)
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
AA=0 "$ROOT/tests/lib/render.sh" "$SCENES/mirror.pov" 96 72 >"$TMP/mirror.log" 2>&1
check "rain seen in a mirror: the compositor warns ($(grep -o '[0-9]* of [0-9]* rain pixels see the rain at several angles' "$TMP/mirror.log"))" \
    grep -q 'several angles' "$TMP/mirror.log"
tap_status
