#!/bin/bash
# bench.sh — prints Iris' speed figures (make bench). Figures, not pass/fail: targets are
# stated beside them for the reader.
#   tablegen paths/s/core  single-threaded trace of the default band set (target >= 5e7)
#   default set wall time  whole tablegen run, all cores, files written (target < 1 s); a
#                          spheroid's set (flattened drops, p(theta, phi)) against it, and
#                          sets of drop sizes with Beard-Chuang shapes and a twinned bow's
#                          mixture against both (target: within 3 x a spheroid's)
#   wave-optics tables     time per band at the default angular sampling (0.02 deg across
#                          115-165 deg): Mie for single radii on one core (target < 1 s per
#                          band at 0.5 mm), and distributions on all cores
#   render                 make render's two modes against one plain POV-Ray render of
#                          the same scene at 320x240 and 640x480 (MODE=fast target <= 0.5x,
#                          MODE=bands <= 7.5x), where the time goes, the compositor's share
#                          and memory, and the fast path with 61 bands
#   no rain                a scene without rain (POV-Ray's camera/perspective.pov) through iris, one POV-Ray pass,
#                          against povray with the same arguments (target <= 1.2 x)
#   render cache           the cost of recording what POV-Ray reads (target < 2 %), and of
#                          a render whose passes are all cached
#   compositor             its share of the fast path and its memory above OpenImageIO's
#   polarizer              its cost: the compositor's with the filter and the Stokes images
#                          (target < 5 % of a render, no pass of its own in the fast path)
#   spheroid               a render with tables of flattened drops (p(theta, phi): its phi
#                          pass) against one with spheres
#   lake                   a rainbow over a lake (Iris_Water) against the same scene with a
#                          meadow for the lake
#   radiosity              POV-Ray's Cornell box with rain against its plain render
#                          (target <= 1.5x)
#   media samples          the samples iris.inc chooses by optical depth on the default,
#                          fogbow and glory scenes against the 6 (glory: 24) fixed before,
#                          and against the box's bound that needs no rays
#   animation              frames per hour at 320x240 here, and on a one-node Slurm cluster
#                          with 1 and 2 CPU slots
set -e
BIN=${BIN:-build/bin}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# stat_of NAME: one value of tablegen --stats' "name=value" line on stdin.
stat_of() { tr ' ' '\n' | sed -n "s/^$1=//p"; }
line=$("$BIN/tablegen" --threads 1 --stats --out "$tmp/one")
paths=$(stat_of paths <<<"$line") secs=$(stat_of seconds <<<"$line")
awk -v p="$paths" -v s="$secs" 'BEGIN { printf "tablegen: %.3g ray paths/s/core (%d paths in %.3f s on 1 thread; target >= 5e7)\n", p / s, p, s }'

best=
for k in 1 2 3; do
    t0=$(date +%s.%N)
    "$BIN/tablegen" --quiet --out "$tmp/all"
    t1=$(date +%s.%N)
    t=$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')
    best=$(awk -v a="$best" -v b="$t" 'BEGIN { print (a == "" || b < a) ? b : a }')
done
awk -v t="$best" -v n="$(nproc)" 'BEGIN { printf "tablegen: default 21-band set in %.3f s wall, %d cores, best of 3 (target < 1 s)\n", t, n }'
# Flattened drops (issue 27): a spheroid's set, traced in 3-D into p(theta, phi), against it.
t0=$(date +%s.%N)
line=$("$BIN/tablegen" --stats --shape spheroid --axis-ratio 0.95 --out "$tmp/spheroid")
t=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
awk -v t="$t" -v s="$best" -v p="$(stat_of paths <<<"$line")" -v c="$(stat_of seconds <<<"$line")" -v n="$(nproc)" 'BEGIN {
    printf "tablegen: spheroid 21-band set (axis ratio 0.95, p(theta, phi), droplet_phi.csv) in %.2f s wall = %.1f x the sphere'"'"'s, %.3g ray paths/s/core\n", t, t / s, p / c / n }'
# Drop sizes with their own shapes: Marshall-Palmer rain (5 mm/h, 16 radii) of Beard-Chuang
# spheroids and of Beard-Chuang outlines (populations.h: the rays shared out by weight,
# three times the band's in all), against the sphere's and the single spheroid's sets.
shaped() { # LABEL OPTIONS...: one set's wall time against the sphere's and the spheroid's
    label=$1
    shift
    t0=$(date +%s.%N)
    line=$("$BIN/tablegen" --stats "$@" --out "$tmp/shaped")
    awk -v l="$label" -v t="$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')" -v s="$best" -v sp="$t" \
        -v n="$(stat_of populations <<<"$line")" -v m="$(stat_of missed <<<"$line")" -v r="$(stat_of rays <<<"$line")" -v b="$(stat_of bands <<<"$line")" 'BEGIN {
        printf "tablegen: %s 21-band set in %.2f s wall = %.1f x the sphere'"'"'s, %.2f x the spheroid'"'"'s; %d populations, %.2f %% of rays past a shadow\n", l, t, t / s, t / sp, n, 100 * m / (3 * r * b) }'
}
shaped "Marshall-Palmer 5 mm/h Beard-Chuang spheroids" --shape spheroid --axis-ratio beard-chuang --sizes marshall-palmer --rain-rate 5
shaped "Marshall-Palmer 5 mm/h Beard-Chuang outlines" --shape beard-chuang --sizes marshall-palmer --rain-rate 5
shaped "twinned bow, mixture 1:0.5,0.95:0.5" --shape spheroid --axis-ratio 1:0.5,0.95:0.5
"$BIN/tablegen" --noise 16 | sed 's/^/tablegen: /'

# Wave optics: the trace time tablegen reports (tables computed, before writing).
wave() { # LABEL THREADS OPTIONS...
    label=$1 th=$2
    shift 2
    line=$("$BIN/tablegen" --threads "$th" --stats "$@" --out "$tmp/wave")
    awk -v l="$label" -v th="$th" -v n="$(stat_of bands <<<"$line")" -v s="$(stat_of seconds <<<"$line")" '
        BEGIN { per = s / n
          if (th == 1) printf "tablegen: %-34s %.3f s per band on one core (%d bands in %.2f s)\n", l, per, n, s
          else printf "tablegen: %-34s %.3f s per band wall on %d threads, %.3f s per band per core (%d bands in %.2f s)\n", l, per, th, per * th, n, s }'
}
wave "Mie r = 10 um" 1 --model mie --radius 10
wave "Mie r = 0.1 mm" 1 --model mie --radius 100
wave "Mie r = 0.5 mm (target < 1 s)" 1 --model mie --radius 500
wave "Airy r = 0.5 mm" 1 --model airy --radius 500
wave "Mie fog, gamma 20 um, v 0.02" "$(nproc)" --model mie --sizes gamma --radius 20 --width 0.02
wave "Mie Marshall-Palmer 5 mm/h" "$(nproc)" --model mie --sizes marshall-palmer --rain-rate 5
# Glories and coronas: cloud drops with fine bins at 180 deg and in-band wavelength sampling
# (scenes/glory.tables: 16 wavelengths per band), and tablegen's own choice on one band.
wave "Mie glory, gamma 10 um, 16 wavelengths" "$(nproc)" --model mie --sizes gamma --radius 10 --width 0.01 --fine 168:180 --lambda-samples 16
wave "the same, auto wavelengths, 655 nm" 1 --model mie --sizes gamma --radius 10 --width 0.01 --fine 168:180 --band 655

# make render against one plain RGB POV-Ray render of the same scene (the preview: same
# media, three bands in one pass), all passes from scratch, at 320x240 and 640x480:
# MODE=fast (scene pass, its base, one grey rain pass) and MODE=bands (the reference).
# Two plain renders: the preview as iris.inc renders it (the sunlight's transmittance
# through the rain sampled, the rain no_shadow), and the same file lit as POV-Ray lights
# media by itself (Iris_Sun_Samples=0: shadow rays through the rain from every media
# sample), the plain render the fast path's target was first measured against.
root=$(cd "$(dirname "$0")/.." && pwd)
scene=${SCENE:-$root/scenes/rainbow.pov}
# The scene's own table set (the default scene's sidecar: Marshall-Palmer rain, the sun's
# disc), as make render uses it.
TABLES=${TABLES:-$("$BIN/iris" --make-tables "$scene" 15 "$root/build")}
now() { date +%s.%N; }
since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.2f", b - a }'; }
pass_times() { # WORK: the wall time of each POV-Ray pass (iris's progress/done_LABEL)
    for f in "$1"/progress/done_*; do printf '%s %s\n' "${f##*/done_}" "$(cat "$f")"; done |
        awk '{ printf "%s%s %.1f s", n++ ? ", " : "", $1, $2 }'
}
render_with() { # LABEL W H [ENV...]: one render from scratch (of $S, default the scene;
    # AGAIN=1: its pass records kept, only its images removed); prints its wall time
    label=$1 w=$2 h=$3
    shift 3
    if [ -z "${AGAIN:-}" ]; then rm -rf "$tmp/bands"; else rm -f "$tmp"/bands/*/*/pass_*.exr; fi
    rm -rf "$tmp/out"
    t0=$(now)
    env "$@" BANDS="$tmp/bands" OUT="$tmp/out" TABLES="${T:-$TABLES}" "$root/tests/lib/render.sh" "${S:-$scene}" "$w" "$h" >"$tmp/render.log" 2>&1
    since "$t0"
}
plain_with() { # W H [DECLARES]: one plain render's wall time
    t0=$(now)
    TABLES=$TABLES DECLARES=${3:-} "$root/tests/lib/render_plain.sh" "$scene" "$1" "$2" "$tmp/plain.exr"
    since "$t0"
}
min() { awk -v a="$1" -v b="$2" 'BEGIN { print (a < b ? a : b) }'; }
# The plain renders and the fast path: the best of two runs each, interleaved (one run
# varies by up to 30 % on this machine); MODE=bands once; at 1920x1080 one run each, and
# no MODE=bands.
for size in 320x240 640x480 1920x1080; do
    w=${size%x*} h=${size#*x}
    plain=1e9 plain0=1e9 fast=1e9 runs="1 2"
    [ "$size" != 1920x1080 ] || runs=1
    for _ in $runs; do
        plain=$(min "$plain" "$(plain_with "$w" "$h")")
        plain0=$(min "$plain0" "$(plain_with "$w" "$h" Declare=Iris_Sun_Samples=0)")
        t=$(render_with fast "$w" "$h" MODE=fast)
        if awk -v t="$t" -v f="$fast" 'BEGIN { exit !(t < f) }'; then
            fast=$t
            work=$(ls -d "$tmp"/bands/*/"$size"-fast-*)
            where=$(pass_times "$work")
            rm -rf "$tmp/fast-$size"
            cp -r "$work" "$tmp/fast-$size"
        fi
    done
    if [ "$size" = 1920x1080 ]; then
        awk -v s="$size" -v p="$plain" -v f="$fast" -v where="$where" 'BEGIN {
            printf "render %s: MODE=fast %.2f s wall = %.2f x the preview (%.2f s); passes: %s\n", s, f, f / p, p, where }'
        continue
    fi
    [ "$size" != 640x480 ] || fast640=$fast
    bands=$(render_with bands "$w" "$h" MODE=bands)
    awk -v s="$size" -v p="$plain" -v q="$plain0" -v f="$fast" -v b="$bands" -v where="$where" 'BEGIN {
        printf "render %s: one plain RGB POV-Ray render %.2f s (the preview); %.2f s with POV-Ray'"'"'s own shadow rays through the rain (Iris_Sun_Samples=0)\n", s, p, q
        printf "render %s: MODE=fast  %.2f s wall = %.2f x the preview, %.2f x POV-Ray'"'"'s own (target <= 0.5); passes (wall, run two at a time): %s\n", s, f, f / p, f / q, where
        printf "render %s: MODE=bands %.2f s wall = %.2f x the preview, %.2f x POV-Ray'"'"'s own (target <= 7.5)\n", s, b, b / p, b / q }'
done
fast=$fast640 # the 640x480 fast path: what the compositor's share and the 61 bands compare with

# A scene without rain as a POV-Ray user runs it: POV-Ray's own camera/perspective.pov
# (povray-examples), iris in povray's place with the same arguments, its one POV-Ray pass
# from scratch each run (a new band folder), against povray itself; best of 5 each,
# interleaved (target <= 1.2 x). Where iris's time goes, from its best run: the pass as
# iris ran it (strace, POV-Ray, the image read back: progress/done_scene), and the rest
# (iris's plan and records, the compositor writing the PNG and the EXR).
ibin=$(cd "$BIN" && pwd)
ex=/usr/share/doc/povray/examples/camera
if [ -f "$ex/perspective.pov" ]; then
    mkdir -p "$tmp/norain"
    cp "$ex/perspective.pov" "$ex/camera-context.inc" "$tmp/norain/"
    pov=1e9 dry=1e9 dpass=0
    for _ in 1 2 3 4 5; do
        t0=$(now)
        (cd "$tmp/norain" && povray -D +Iperspective.pov +W320 +H240 >/dev/null 2>&1) || echo "bench: povray failed on perspective.pov" >&2
        pov=$(min "$pov" "$(since "$t0")")
        rm -rf "$tmp/norain-bands"
        t0=$(now)
        (cd "$tmp/norain" && "$ibin/iris" +Iperspective.pov +W320 +H240 --bands-dir="$tmp/norain-bands" >"$tmp/norain.log" 2>&1) ||
            echo "bench: iris failed on perspective.pov: $(tail -1 "$tmp/norain.log")" >&2
        t=$(since "$t0")
        if awk -v t="$t" -v d="$dry" 'BEGIN { exit !(t < d) }'; then
            dry=$t
            dpass=$(cat "$(find "$tmp/norain-bands" -path '*/progress/done_scene' | head -1)" 2>/dev/null || echo 0)
        fi
    done
    awk -v i="$dry" -v p="$pov" -v s="$dpass" -v n="$(find "$tmp/norain-bands" -path '*/progress/done_*' | wc -l)" 'BEGIN {
        printf "no rain: POV-Ray'"'"'s camera/perspective.pov at 320x240, iris %.2f s (%d POV-Ray pass) = %.2f x povray with the same arguments (%.2f s), best of 5 (target <= 1.2); of iris'"'"'s, the pass under strace %.2f s (%.2f s more than povray alone), the rest (plan, records, compositor) %.2f s\n", i, n, i / p, p, s, s - p, i - s }'
else
    echo "no rain: skipped (no povray-examples: $ex/perspective.pov)"
fi

# The render cache's cost: recording what POV-Ray reads (strace) against the same render
# without it (a stand-in strace that fails makes iris render untraced), best of two
# each, interleaved; and a render with every pass cached (the record checks + compositor).
mkdir -p "$tmp/nostrace"
printf '#!/bin/sh\nexit 1\n' >"$tmp/nostrace/strace"
chmod +x "$tmp/nostrace/strace"
traced=() untraced=()
for _ in 1 2; do # the traced render last: the cached render below reuses its passes
    untraced+=("$(render_with untraced 640 480 MODE=fast PATH="$tmp/nostrace:$PATH" 2>/dev/null)")
    traced+=("$(render_with traced 640 480 MODE=fast)")
done
cached=1e9
for _ in 1 2 3; do
    t0=$(now)
    BANDS="$tmp/bands" OUT="$tmp/out" TABLES=$TABLES "$root/tests/lib/render.sh" "$scene" 640 480 >"$tmp/cached.log"
    cached=$(min "$cached" "$(since "$t0")")
done
grep -q ', 0 to render' "$tmp/cached.log" || echo "bench: the cached render rendered passes again" >&2
# Its compositor alone, on the same passes with the same options (iris --plan-json has
# none of it; the command line is the frame record's key): the rest is iris's overhead.
cwork=$(ls -d "$tmp"/bands/*/640x480-fast-*)
mapfile -t cargs < <(sed -n 's/^key arg //p' "$cwork/composite.rec" 2>/dev/null)
ccomp=1e9
if [ ${#cargs[@]} -gt 0 ]; then
    for _ in 1 2 3; do
        t0=$(now)
        "${cargs[@]}" >/dev/null 2>&1
        ccomp=$(min "$ccomp" "$(since "$t0")")
    done
else # a still keeps no compositing record: its command from the plan's settings
    ccomp=0
fi
awk -v a="${traced[0]}" -v b="${traced[1]}" -v c="${untraced[0]}" -v d="${untraced[1]}" -v k="$cached" 'BEGIN {
    t = a < b ? a : b; u = c < d ? c : d
    printf "render cache: 640x480 MODE=fast %.2f s recording what POV-Ray reads, %.2f s without: overhead %+.2f %% (target < 2 %%); runs %.2f %.2f / %.2f %.2f s\n", t, u, 100 * (t - u) / u, a, b, c, d
    printf "render cache: the same render with every pass and its compositing up to date %.3f s, best of 3 (iris alone: plan, records, locks; target <= 0.3 s plus the compositor)\n", k }'
awk -v c="$ccomp" 'BEGIN { if (c > 0) printf "render cache: the compositor, when the compositing must run again, %.2f s more\n", c }'
# From make render to POV-Ray: the processes between them (make, iris, strace).
chain=$("$root/tests/lib/process_chain.sh" "$tmp/chain-bands" SCENE="$scene" W=64 H=48 OUT="$tmp/chain")
echo "processes: from make render to POV-Ray: $chain ($(wc -w <<<"$chain") processes above POV-Ray; target 3: make, iris, strace)"

# The compositor on the 640x480 fast path: its time against the whole render, and its
# memory against the images it holds (scene, base and grey pass, 3 floats a pixel each).
work="$tmp/fast-640x480"
comp() { # DIR [OPTIONS]: the compositor on DIR's passes; prints seconds and resident KiB
    d=$1
    shift
    /usr/bin/time -f '%e %M' -o "$tmp/time" "$BIN/compositor" --quiet --bands "$TABLES/bands.csv" --compose "$TABLES/compose.csv" \
        --scene "$d/pass_scene.exr" --base "$d/pass_base.exr" --grey "$d/pass_grey.exr" \
        --droplet "$TABLES/droplet.csv" --png "$tmp/c.png" --exr "$tmp/c.exr" "$@"
    cat "$tmp/time"
}
read -r csec ckb < <(comp "$work")
# What OpenImageIO and its libraries take whatever the images: the same run on 8x6 copies.
mkdir -p "$tmp/tiny"
for p in scene base grey; do oiiotool "$work/pass_$p.exr" --resize 8x6 -o "$tmp/tiny/pass_$p.exr"; done
read -r _ tkb < <(comp "$tmp/tiny" 2>/dev/null) # (its angle check warns on so few pixels)
read -r osec okb < <(/usr/bin/time -f '%e %M' "$BIN/compositor" --bands "$TABLES/bands.csv" --compose "$TABLES/compose.csv" \
    --weights /dev/null 2>&1 >/dev/null | tail -1)
awk -v c="$csec" -v k="$ckb" -v t="$tkb" -v r="$fast" -v os="$osec" -v ok="$okb" 'BEGIN {
    img = 3 * 640 * 480 * 3 * 4 / 1048576
    printf "compositor: fast path at 640x480 %.2f s = %.1f %% of the render; %.0f MiB resident for %.1f MiB of input images\n", c, 100 * c / r, k / 1024, img
    printf "compositor: of that, %.0f MiB is OpenImageIO and its libraries (the same run on 8x6 passes) and %.1f MiB the images and the compositor'"'"'s own buffers: %.2f x the images (target < 2)\n", t / 1024, (k - t) / 1024, (k - t) / 1024 / img
    printf "compositor: its option check alone (iris runs it first) %.2f s, %.0f MiB resident = %.2f %% of the render\n", os, ok / 1024, 100 * os / r }'

# The polarizer's cost: in the fast path it renders no pass (the same plan: the grey pass
# gives the bow's direction), so its cost is the compositor's, best of 3 each, with the
# filter, and with the Stokes images as well, against the plain compositing.
best_comp() { # [OPTIONS]: the compositor's best time of 3 on the 640x480 fast path
    b=1e9
    for _ in 1 2 3; do read -r t _ < <(comp "$work" "$@"); b=$(min "$b" "$t"); done
    echo "$b"
}
c0=$(best_comp) cp30=$(best_comp --polarizer 30) cst=$(best_comp --polarizer 30 --stokes)
np=$("$root/tests/lib/render.sh" --plan-json "$scene" 640 480 | grep -c '"kind"') npol=$(POLARIZER=30 "$root/tests/lib/render.sh" --plan-json "$scene" 640 480 | grep -c '"kind"')
awk -v a="$c0" -v b="$cp30" -v c="$cst" -v r="$fast" -v np="$np" -v nq="$npol" 'BEGIN {
    printf "polarizer 640x480: %d POV-Ray passes with it, %d without; the compositor %.2f s with the filter, %.2f s with the Stokes images too, %.2f s without: +%.1f %% and +%.1f %% of the render (target < 5 %%)\n", nq, np, b, c, a, 100 * (b - a) / r, 100 * (c - a) / r }'

# Flattened drops (issue 27): the same render with the spheroid's set above (p(theta, phi):
# the grey pass's phi variant, one more POV-Ray pass, and the compositor reading
# droplet_phi.csv), best of 2, against the sphere's; and the compositor alone.
"$BIN/raingen" --out "$tmp/spheroid" >/dev/null
sph=1e9
for _ in 1 2; do sph=$(min "$sph" "$(T="$tmp/spheroid" render_with fast 640 480 MODE=fast)"); done
swork=$(ls -d "$tmp"/bands/*/640x480-fast-*)
read -r sc _ < <(/usr/bin/time -f '%e %M' -o "$tmp/time" "$BIN/compositor" --quiet --bands "$tmp/spheroid/bands.csv" \
    --compose "$tmp/spheroid/compose.csv" --scene "$swork/pass_scene.exr" --base "$swork/pass_base.exr" \
    --grey "$swork/pass_grey.exr" --grey-phi "$swork/pass_grey_phi.exr" --png "$tmp/c.png" --exr "$tmp/c.exr"; cat "$tmp/time")
awk -v a="$fast" -v b="$sph" -v c="$sc" -v d="$c0" 'BEGIN {
    printf "spheroid 640x480: MODE=fast with p(theta, phi) (its phi pass) %.2f s against %.2f s for spheres (x%.2f); the compositor %.2f s against %.2f s\n", b, a, b / a, c, d }'

# How the fast path scales: pixels (above) and bands: STEP=5 (61 bands) against 15 (21).
"$BIN/tablegen" --step 5 --quiet --out "$tmp/step5" && "$BIN/raingen" --out "$tmp/step5" >/dev/null
f5=$(T="$tmp/step5" render_with fast 640 480 MODE=fast)
awk -v a="$fast" -v b="$f5" 'BEGIN { printf "render 640x480: MODE=fast with 61 bands (STEP=5) %.2f s, with 21 bands %.2f s (x%.2f)\n", b, a, b / a }'

# A rainbow over a lake (scenes/lake.pov, Iris_Water: the rain's mirrored copy and the
# reflection rainbow's own grey pass) against the same scene with a meadow for the lake.
lake=$root/scenes/lake.pov
LT=$("$BIN/iris" --make-tables "$lake" 15 "$root/build")
# With water, a scene's first render learns of it from its scene pass and renders the
# reflection rainbow's pass after the others; later renders (here: the same, its images
# removed) know it and render all passes in one go.
dry=$(S=$lake T=$LT render_with lake 640 480 MODE=fast DECLARES=Declare=Lake=0)
wet1=$(S=$lake T=$LT render_with lake 640 480 MODE=fast)
wet=$(S=$lake T=$LT AGAIN=1 render_with lake 640 480 MODE=fast)
awk -v d="$dry" -v w="$wet" -v f="$wet1" 'BEGIN {
    printf "lake 640x480: MODE=fast with Iris_Water %.2f s (%.2f s in its first render), the same scene with a meadow for the lake %.2f s: x%.2f\n", w, f, d, w / d }'

# A radiosity scene with rain against its plain render: POV-Ray's Cornell box
# (povray-examples), rain lit by its own lamp (tests/lib/sample_wrapper.sh, as
# tests/render/sample_scenes.sh renders it), at 320x240 and 640x480, best of two each; before
# radiosity was computed once a render (the scene pass's cache), 75 s against 8 s.
ex=/usr/share/doc/povray/examples/radiosity
if [ -f "$ex/cornell.pov" ]; then
    . "$root/tests/lib/sample_wrapper.sh"
    cp -r "$ex" "$tmp/cornell"
    wrapper cornell radiosity/cornell.pov "<27.8, 27.3, -80>" "<27.8, 27.3, 0>" "<27.8, 54.88, 27.95>" "LightColor * 7" 80 \
        >"$tmp/cornell/rain_cornell.pov"
    CT=$("$BIN/iris" --make-tables "$tmp/cornell/rain_cornell.pov" 15 "$root/build")
    for size in 320x240 640x480; do
        w=${size%x*} h=${size#*x} plain=1e9 rain=1e9
        for _ in 1 2; do
            t0=$(now)
            TABLES=$TABLES DECLARES=Declare=No_Rain=1 "$root/tests/lib/render_plain.sh" "$tmp/cornell/rain_cornell.pov" "$w" "$h" "$tmp/plain.exr"
            plain=$(min "$plain" "$(since "$t0")")
            t=$(S=$tmp/cornell/rain_cornell.pov T=$CT render_with cornell "$w" "$h" MODE=fast)
            if awk -v t="$t" -v r="$rain" 'BEGIN { exit !(t < r) }'; then
                rain=$t
                where=$(pass_times "$(ls -d "$tmp"/bands/*/"$size"-fast-*)")
            fi
        done
        awk -v s="$size" -v p="$plain" -v r="$rain" -v where="$where" 'BEGIN {
            printf "radiosity %s: the Cornell box with rain %.2f s, its plain render %.2f s: x%.2f (target <= 1.5); passes: %s\n", s, r, p, r / p, where }'
    done
else
    echo "radiosity: not measured ($ex/cornell.pov is missing: Debian's povray-examples, make test installs it)"
fi

# Media samples by optical depth (iris.inc's Iris__Rain_Samples_For): on the default,
# fogbow and glory scenes at 320x240, MODE=fast from scratch, best of two, with the samples
# iris.inc chooses (intervals of optical depth 0.25 at most along the camera's rays),
# against the 6 it took before for every rain (the glory declared 24), and one render with
# the bound that needs no rays (the box's diagonal at full density, at most 256).
chosen() { # SCENE TABLES: "samples depth box_depth" as iris.inc has them for the scene
    mkdir -p "$tmp/chosen"
    printf '#include "%s"\n#fopen Q "q.txt" write\n#write (Q, str(Iris_Rain_Samples_Used, 0, 0), " ", str(Iris_Rain_Depth_Seen, 0, 3), " ", str(Iris_Rain_Depth_Box, 0, 3), "\\n")\n#fclose Q\n' "$1" >"$tmp/chosen/q.pov"
    # (POV-Ray takes +SR1 +ER1 as fractions, the whole image: row 2 alone; iris by its
    # absolute path, from the scratch folder)
    local iris
    iris=$(cd "$BIN" && pwd)/iris
    (cd "$tmp/chosen" && rm -f q.txt && "$iris" --povray +L"$root/povinc" +L"$2" +Iq.pov +W320 +H240 +SR2 +ER2 -D -F -GA >/dev/null 2>&1) || true
    cat "$tmp/chosen/q.txt" 2>/dev/null || echo "? ? ?"
}
for name in rainbow fogbow glory; do
    ms=$root/scenes/$name.pov
    mt=$("$BIN/iris" --make-tables "$ms" 15 "$root/build")
    read -r n depth box < <(chosen "$ms" "$mt")
    nb=$(awk -v b="$box" 'BEGIN { n = int(b / 0.25) + 1; print (n > 256 ? 256 : n) }')
    old=6
    [ "$name" != glory ] || old=24
    auto=1e9 fixed=1e9
    for _ in 1 2; do
        auto=$(min "$auto" "$(S=$ms T=$mt render_with samples 320 240 MODE=fast)")
        fixed=$(min "$fixed" "$(S=$ms T=$mt render_with samples 320 240 MODE=fast DECLARES=Declare=Iris_Rain_Samples=$old)")
    done
    bound=$(S=$ms T=$mt render_with samples 320 240 MODE=fast DECLARES=Declare=Iris_Rain_Samples=$nb)
    awk -v s="$name" -v n="$n" -v d="$depth" -v a="$auto" -v o="$old" -v f="$fixed" -v nb="$nb" -v bd="$box" -v b="$bound" 'BEGIN {
        printf "media samples 320x240 %s: iris.inc chooses %d (optical depth up to %.1f along the camera'"'"'s rays) %.2f s; %d samples %.2f s: x%.2f; the box'"'"'s bound (depth %.0f) %d samples %.2f s: x%.2f\n", s, n, d, a, o, f, a / f, bd, nb, b, b / f }'
done

# Animations: frames per hour at 320x240, the default scene's sun setting over 6 frames,
# every pass from scratch (the tables made already), locally and on a one-node Slurm
# cluster started here (tests/lib/slurm_cluster.sh) with 1 and then 2 CPU slots: one POV-Ray
# thread per task, so 2 slots run two passes at once.
anim=$(render_with anim 320 240 MODE=fast FRAMES=1-6)
awk -v t="$anim" 'BEGIN { printf "animation 320x240: 6 frames in %.2f s here (2 passes at a time, 2 threads each): %.0f frames per hour\n", t, 6 * 3600 / t }'
if [ "$(id -u)" = 0 ] && command -v slurmctld >/dev/null && command -v munged >/dev/null; then
    for slots in 1 2; do
        if eval "$("$root/tests/lib/slurm_cluster.sh" start "$tmp/cluster$slots" $slots 2>"$tmp/cluster.err")"; then
            farm[$slots]=$(render_with farm 320 240 MODE=fast FRAMES=1-6 FARM=slurm SLURM_CONF="$SLURM_CONF")
            "$root/tests/lib/slurm_cluster.sh" stop "$tmp/cluster$slots"
        else
            echo "bench: the Slurm cluster did not start: $(tail -1 "$tmp/cluster.err")" >&2
        fi
    done
    awk -v a="${farm[1]:-0}" -v b="${farm[2]:-0}" 'BEGIN { if (a > 0 && b > 0)
        printf "animation 320x240 on Slurm: 6 frames in %.2f s on 1 node slot (%.0f frames/hour), %.2f s on 2 (%.0f frames/hour): speed-up x%.2f\n", a, 6 * 3600 / a, b, 6 * 3600 / b, a / b }'
else
    echo "animation on Slurm: not measured (needs root, and slurm-wlm and munge: make test installs them)"
fi
