#!/bin/bash
# animation.sh — make render's animations (FRAMES=..., or POV-Ray's own +KFI/+KFF): a
# 3-frame animation of a rising sun (tests/scenes/anim_sun.pov) gets POV-Ray's clock in
# every frame and its bow's centre moves down the image with the antisolar point, by the
# sun's rise; frames are cached and an interrupted animation resumes with only the missing
# passes; bad animation options are refused in one line; make movie writes an MP4 that
# ffprobe reads. Pixel directions come from POV-Ray itself (a calibration render, Calib=1).
. "$(dirname "$0")/../lib/lib.sh"
scratch
export BIN BANDS="$TMP/bands" OUT="$TMP/out"
TABLES=${TABLES:-$ROOT/build/tables}
SCENE="$ROOT/tests/scenes/anim_sun.pov"
RD="$ROOT/tests/lib/render.sh"
nb=$(csv_rows "$TABLES/bands.csv")
mid=$((nb / 2))
W=240 H=180
frame_dir() { ls -d "$BANDS"/anim_sun-*/${W}x$H-fast-*/frame_000"$1"; }

# 1. Three frames, the sun at 10 + 10 x clock deg: clock 0, 0.5, 1 as POV-Ray sets it.
if AA=0 FRAMES=1-3 "$RD" "$SCENE" $W $H >"$TMP/anim.log" 2>&1; then
    n=0
    for f in 1 2 3; do [ -s "$OUT/anim_sun$f.png" ] && [ -s "$OUT/anim_sun$f.exr" ] && n=$((n + 1)); done
    others=$(find "$OUT" -type f ! -name 'anim_sun[123].png' ! -name 'anim_sun[123].exr' | wc -l)
    check "FRAMES=1-3 writes out/anim_sun1..3.png and .exr, POV-Ray's frame names ($n of 3, $others other files)" \
        test $n -eq 3 -a "$others" -eq 0
    check "the progress gives passes, frames done and an ETA" \
        grep -q '^pass [0-9]* of 18 .*ETA [0-9.]* s  frames done [0-9] of 3$' "$TMP/anim.log"
    # Each frame's scene pass recorded its sun: its elevation is POV-Ray's clock at work.
    elev() { awk '$1 == "sun" { printf "%.4f", atan2($6, sqrt($5 * $5 + $7 * $7)) * 45 / atan2(1, 1) }' "$(frame_dir "$1")/iris_scene.txt"; }
    e1=$(elev 1) e2=$(elev 2) e3=$(elev 3)
    check "the sun's elevation in frames 1, 2, 3 is $e1, $e2, $e3 deg: clock 0, 0.5, 1 (10 + 10 x clock)" \
        awk -v a="$e1" -v b="$e2" -v c="$e3" 'BEGIN { exit !(a == 10 && b == 15 && c == 20) }'
    # The rain's light along the meridian through the antisolar point (azimuth 0 +- 2 deg),
    # against the angle from the zenith; the bow's top is its outer edge there.
    if AA=0 DECLARES="Declare=Calib=1" "$ROOT/tests/lib/render_plain.sh" "$SCENE" $W $H "$TMP/calib.exr" >/dev/null 2>&1; then
        tab=$(table_profile $mid | edge)
        top() { # FRAME ELEVATION: the zenith angle of the bow's outer edge on the meridian
            "$BIN/bowcheck" --alpha-profile "$TMP/calib.exr:0" "$(frame_dir "$1")/rain.exr:$mid" 1 -2 2 |
                awk -F, -v e="$2" 'NR > 1 { printf "%.4f %s\n", 90 + e - $1, $2 }' | sort -n | edge |
                awk -v e="$2" '{ printf "%.3f", 90 + e - $1 }'
        }
        z1=$(top 1 "$e1") z2=$(top 2 "$e2") z3=$(top 3 "$e3")
        for f in 1 2 3; do
            z=$(eval echo "\$z$f") e=$(eval echo "\$e$f")
            r=$(awk -v z="$z" -v e="$e" 'BEGIN { printf "%.3f", 90 + e - z }')
            check "frame $f: the bow's top is $z deg from the zenith, $r deg above the antisolar point at -$e deg; the table's edge $tab deg (within 0.25 deg)" \
                awk -v r="$r" -v t="$tab" 'BEGIN { exit !(r > 30 && r - t < 0.25 && t - r < 0.25) }'
        done
        for f in 2 3; do
            z=$(eval echo "\$z$f") e=$(eval echo "\$e$f")
            check "frames 1 to $f: the bow moved $(awk -v a="$z" -v b="$z1" 'BEGIN { printf "%.3f", a - b }') deg down the sky, the sun rose $(awk -v a="$e" -v b="$e1" 'BEGIN { printf "%.3f", a - b }') deg (within 0.1 deg)" \
                awk -v a="$z" -v b="$z1" -v e="$e" -v e1="$e1" 'BEGIN { d = (a - b) - (e - e1); exit !(a > 0 && d < 0.1 && d > -0.1) }'
        done
    else
        not_ok "the calibration render of anim_sun.pov"
    fi
    # The same animation again: nothing to render, no frame composited again.
    AA=0 FRAMES=1-3 REPORT="$TMP/again.json" "$RD" "$SCENE" $W $H >"$TMP/again.log" 2>&1
    check_log "$TMP/again.log" "the same animation again: 0 passes to render, the 3 frames up to date (exit, composited, frames: $(outcome "$TMP/again.json"))" \
        bash -c "[ '$(to_render "$TMP/again.json")' = 0 ] && [ '$(outcome "$TMP/again.json")' = '0 0 3' ]"
    # POV-Ray's own options, as a POV-Ray user gives them, are the same animation.
    AA=0 DECLARES="+KFI1 +KFF3" REPORT="$TMP/kfi.json" "$RD" "$SCENE" $W $H >"$TMP/kfi.log" 2>&1
    check "DECLARES='+KFI1 +KFF3' is FRAMES=1-3: exit 0, its passes cached ($(to_render "$TMP/kfi.json") to render)" \
        bash -c "[ '$(to_render "$TMP/kfi.json")' = 0 ] && [ '$(outcome "$TMP/kfi.json" | cut -d' ' -f1,3)' = '0 3' ]"
    AA=0 FRAMES=1-3 SUBSET=2-2 REPORT="$TMP/subset.json" "$RD" "$SCENE" $W $H >"$TMP/subset.log" 2>&1
    check "SUBSET=2-2 renders frame 2 alone with its clock of the whole animation: cached ($(to_render "$TMP/subset.json") to render)" \
        bash -c "[ '$(to_render "$TMP/subset.json")' = 0 ] && [ '$(outcome "$TMP/subset.json" | cut -d' ' -f1,3)' = '0 1' ] && [ '$(jq -r '.frames[0].number' "$TMP/subset.json")' = 2 ]"
    rm -f "$(frame_dir 2)/pass_scene.exr"
    AA=0 FRAMES=1-3 REPORT="$TMP/one.json" "$RD" "$SCENE" $W $H >"$TMP/one.log" 2>&1
    check_log "$TMP/one.log" "one frame's pass deleted: only it renders again and only that frame is composited again" \
        bash -c "[ '$(to_render "$TMP/one.json")' = 1 ] && [ '$(jq -r '[.frames[] | select(any(.passes[]; .stale)) | .number] | join(" ")' "$TMP/one.json")' = 2 ] && [ '$(outcome "$TMP/one.json")' = '0 1 3' ]"
else
    not_ok "FRAMES=1-3 renders ($(tail -1 "$TMP/anim.log"))"
fi

# 2. An interrupted animation resumes with only the missing passes (3 frames of 6 passes:
# scene, base, grey, light probe, its tint variant and their base).
total=18
b2="$TMP/int-bands"
set -m
env AA=0 FRAMES=1-3 BANDS="$b2" OUT="$TMP/int" "$RD" "$SCENE" 160 120 >"$TMP/int.log" 2>&1 &
pid=$!
set +m
for _ in $(seq 1 600); do
    [ "$(find "$b2" -name 'pass_*.exr' 2>/dev/null | wc -l)" -ge 3 ] && break
    sleep 0.1
done
kill -INT -- -"$pid"
wait "$pid"
rc=$?
kept=$(find "$b2" -name 'pass_*.exr' | wc -l)
junk=$(find "$b2" "$TMP/int" -name '*.tmp*' 2>/dev/null | wc -l)
before=$(find "$b2" -name 'pass_*.exr' -printf '%p %T@\n' | sort)
env AA=0 FRAMES=1-3 BANDS="$b2" OUT="$TMP/int" REPORT="$TMP/int2.json" "$RD" "$SCENE" 160 120 >"$TMP/int2.log" 2>&1
after=$(find "$b2" -name 'pass_*.exr' -printf '%p %T@\n' | sort | grep -Fxf <(echo "$before") | wc -l)
check "SIGINT stops the animation (exit $rc) with $kept of $total passes kept and no temporary files ($junk)" \
    test "$rc" -eq 130 -a "$kept" -ge 1 -a "$kept" -lt $total -a "$junk" -eq 0
check "the next render does only the $((total - kept)) missing passes ($(to_render "$TMP/int2.json")), the $kept kept untouched ($after), and writes every frame" \
    bash -c "[ '$(to_render "$TMP/int2.json")' = $((total - kept)) ] && [ $after = $kept ] && [ '$(outcome "$TMP/int2.json" | cut -d' ' -f1,3)' = '0 3' ]"

# 3. Bad animation options: exit 2, one line, nothing rendered or written.
refuse() { # DESCRIPTION ENV...: render.sh refuses with one line, before any pass
    what=$1
    shift
    rm -rf "$TMP/bad" "$TMP/badout"
    env BANDS="$TMP/bad" OUT="$TMP/badout" "$@" "$RD" "$SCENE" 16 12 >/dev/null 2>"$TMP/bad.err"
    rc=$?
    check "$what is refused: exit $rc, one line: $(head -c 200 "$TMP/bad.err")" \
        bash -c "[ $rc = 2 ] && [ \$(wc -l <'$TMP/bad.err') = 1 ] && grep -q '^render: ' '$TMP/bad.err' && [ ! -e '$TMP/badout' ] && [ -z \"\$(find '$TMP/bad' -name 'pass_*' 2>/dev/null)\" ]"
}
refuse "FRAMES=abc" FRAMES=abc
refuse "FRAMES=3-1 (backwards)" FRAMES=3-1
refuse "FRAMES=5-5 (one frame)" FRAMES=5-5
refuse "FRAMES=1-3.5" FRAMES=1-3.5
refuse "SUBSET=2-9 beyond FRAMES=1-3" FRAMES=1-3 SUBSET=2-9
refuse "SUBSET without FRAMES" SUBSET=1-2
refuse "CLOCK=0-one" FRAMES=1-3 CLOCK=0-one
refuse "CYCLIC=2" FRAMES=1-3 CYCLIC=2
refuse "FRAMES and +KFI/+KFF both" FRAMES=1-3 DECLARES="+KFI1 +KFF9"
refuse "MOVIE=1 on a still" MOVIE=1
refuse "FPS=0" FRAMES=1-3 FPS=0
refuse "FARM=cloud" FARM=cloud

# 4. make movie: an MP4 of the frames that ffprobe reads, H.264 in yuv420p.
if make -s -C "$ROOT" movie SCENE="$SCENE" FRAMES=1-3 W=160 H=120 FPS=12 OUT="$TMP/movie" BANDS="$b2" AA=0 >"$TMP/movie.log" 2>&1; then
    mp4="$TMP/movie/anim_sun.mp4"
    probe=$(ffprobe -v error -count_frames -select_streams v:0 \
        -show_entries stream=codec_name,pix_fmt,width,height,nb_read_frames,r_frame_rate -of csv=p=0 "$mp4" 2>&1)
    check "make movie writes anim_sun.mp4 that ffprobe reads: $probe (h264, yuv420p, 160x120, 12 fps, 3 frames)" \
        test "$probe" = "h264,160,120,yuv420p,12/1,3"
else
    not_ok "make movie ($(tail -1 "$TMP/movie.log"))"
fi
tap_status
