#!/bin/bash
# render_cache.sh — the render cache knows everything a scene reads (driver/record.c):
# an include two levels down (its name computed in a macro), an image map and a #read
# data file each re-render every pass when edited and the image changes; touch alone
# re-renders nothing and leaves every cached file as it was; an include appearing ahead
# on the search path re-renders; a new W or DECLARES renders anew; two scenes of the same
# name in two folders keep their own passes; scene paths with a space, a quote, $, ü and a
# leading - render (through render.sh and make render), one with a line break is refused.
. "$(dirname "$0")/../lib/lib.sh"
scratch
# A copy of the tables: touching them (below) must not disturb tests running beside this one.
cp -r "${TABLES:-$ROOT/build/tables}" "$TMP/tables"
export BIN BANDS="$TMP/bands" OUT="$TMP/out" TABLES="$TMP/tables"
export AA=0 # the cache's behaviour, cheaply: three passes a render (scene, base, grey)

# scene_in DIR GROUND: a small rain scene in DIR whose ground colour comes from
# lib/colours.inc, included from lib/wrap.inc by a name a macro computes; an image map
# and a #read data file beside it.
scene_in() {
    mkdir -p "$1/lib"
    cat >"$1/scene.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 }
#include "iris.inc"
#include "lib/wrap.inc"
#declare Eye = <0, 1, 0>;
Iris_Sun(<0, 0.5, -1>, 1)
Iris_Camera(Eye, <0, 1.3, 1>, 90)
Iris_Rain(box { <-400, 0, 30>, <400, 300, 60> }, Eye, 0.01)
plane { y, 0 pigment { Ground } }
#fopen Data "height.txt" read
#read (Data, Height)
#fclose Data
box { <-1, 0, 3>, <1, Height, 3.2> pigment { image_map { png "card.png" } scale <2, Height, 1> translate -x } }
sky_sphere { pigment { rgb <0.3, 0.4, 0.6> } }
POV
    printf '#macro Iris_Test_Use(Name) #include concat("lib/", Name, ".inc") #end\nIris_Test_Use("colours")\n' >"$1/lib/wrap.inc"
    printf '#declare Ground = rgb %s;\n' "$2" >"$1/lib/colours.inc"
    printf '1.5,\n' >"$1/height.txt"
    oiiotool --pattern checker:width=4:height=4:color1=0.9,0.2,0.1:color2=0.1,0.3,0.8 16x16 3 -d uint8 -o "$1/card.png"
}
# render LOG SCENE [W]: render.sh at 32x24 (or W x 24)
render() { log=$1; shift; REPORT="$TMP/$log.json" "$ROOT/tests/lib/render.sh" "$1" "${2:-32}" 24 >"$TMP/$log.log" 2>&1; }
passes() { to_render "$TMP/$1.json"; } # passes NAME: how many render NAME had to render
digest() { sha256sum <"$1" | cut -c1-16; }
cached() { find "$BANDS" -name 'pass_*' -type f -print0 | LC_ALL=C sort -z | xargs -0 stat -c '%n %s %Y' | sha256sum; }

S=$TMP/a/scene.pov
scene_in "$TMP/a" "<0.2, 0.5, 0.1>"
if render first "$S"; then
    ok "a scene with includes, an image map and a #read file renders ($(passes first) passes)"
else
    not_ok "a scene with includes, an image map and a #read file renders: $(tail -1 "$TMP/first.log")"
fi
img0=$(digest "$OUT/scene.png")

# Nothing changed: nothing renders, and no cached file is touched.
before=$(cached)
render again "$S"
check "nothing changed: 0 passes to render" test "$(passes again)" = 0
check "nothing changed: every cached pass file (image, record, key, log) as it was" test "$(cached)" = "$before"
check "nothing changed: the same image" test "$(digest "$OUT/scene.png")" = "$img0"

# touch alone changes no content.
touch "$TMP/a/scene.pov" "$TMP/a/lib/"*.inc "$TMP/a/card.png" "$TMP/a/height.txt" "$TABLES/iris_bands.inc"
render touched "$S"
check "touch without a change: 0 passes to render" test "$(passes touched)" = 0

# A render here has 6 passes: scene, base (the scene as the grey pass samples it), grey, the light probe, its
# tint variant and their base.
npass=6
# edit FILE LOG DESCRIPTION: after the edit (already made) every pass renders again, each
# naming FILE as the reason, and the image changes.
edited() {
    file=$1 log=$2 what=$3
    prev=$(digest "$OUT/scene.png")
    render "$log" "$S"
    n=$(grep -c "^pass [a-z_0-9-]*: $file changed$" "$TMP/$log.log")
    check "$what: every pass renders again ($(passes "$log") of $npass), each saying '$file changed' ($n)" \
        test "$(passes "$log")" = $npass -a "$n" = $npass
    check "$what: the image changes" test "$(digest "$OUT/scene.png")" != "$prev"
}
printf '#declare Ground = rgb <0.6, 0.2, 0.1>;\n' >"$TMP/a/lib/colours.inc"
edited lib/colours.inc colours "an include two levels down edited"
oiiotool --pattern checker:width=4:height=4:color1=0.1,0.9,0.1:color2=0.9,0.9,0.1 16x16 3 -d uint8 -o "$TMP/a/card.png"
edited card.png imagemap "the image map edited"
printf '0.7,\n' >"$TMP/a/height.txt"
edited height.txt data "the #read data file edited"

# An include found later on the search path is shadowed by one appearing ahead of it: the
# scene's folder comes before povinc/, where iris.inc was found.
cp "$ROOT/povinc/iris.inc" "$TMP/a/iris.inc"
render shadow "$S"
check "an include appearing ahead on the search path re-renders: $(grep -m1 '^pass' "$TMP/shadow.log")" \
    grep -q '^pass grey: iris.inc now exists' "$TMP/shadow.log"
rm "$TMP/a/iris.inc"
render unshadow "$S"
check "and its removal re-renders: $(grep -m1 '^pass' "$TMP/unshadow.log")" grep -q '^pass grey: iris.inc is gone' "$TMP/unshadow.log"

# New options render anew.
render width "$S" 40
check "a new W renders every pass" test "$(passes width)" = $npass
DECLARES="Declare=Iris_Test_Unused=1" render declares "$S"
check "new DECLARES render every pass" test "$(passes declares)" = $npass
render back "$S"
check "back to the first options: cached (0 to render)" test "$(passes back)" = 0
img_a=$(digest "$OUT/scene.png")

# Two scenes named alike in two folders keep their own passes; out/scene.png is the last.
scene_in "$TMP/b" "<0.1, 0.1, 0.7>"
touch -d '2020-01-01' "$TMP/b/scene.pov" # older than a's: time stamps must not decide
render b "$TMP/b/scene.pov"
img_b=$(digest "$OUT/scene.png")
check "a same-name scene in another folder renders its own passes ($(passes b) of $npass)" test "$(passes b)" = $npass
render a "$S"
check "and the first one is still cached (0 to render), its image back" \
    test "$(passes a)" = 0 -a "$(digest "$OUT/scene.png")" = "$img_a" -a "$img_a" != "$img_b"
check "NAME= names the output" bash -c "NAME=blue '$ROOT/tests/lib/render.sh' '$TMP/b/scene.pov' 32 24 >/dev/null 2>&1 && test \"\$(sha256sum <'$OUT/blue.png' | cut -c1-16)\" = $img_b"
check "NAME= with a '?' names the output (before, every render failed)" bash -c "NAME='blue?' '$ROOT/tests/lib/render.sh' '$TMP/b/scene.pov' 32 24 >/dev/null 2>&1 && test \"\$(sha256sum <'$OUT/blue?.png' | cut -c1-16)\" = $img_b"

# Any path: each renders (POV-Ray reads it through the pass folder's links; a '?', which
# OpenImageIO takes for its options, read through a plain name).
for n in "my rainbow" "it's" 'cost$5' "grün" 'say "hi"' 'what?' 'a*b[1]'; do
    d="$TMP/paths/$n dir"
    scene_in "$d" "<0.5, 0.5, 0.5>"
    mv "$d/scene.pov" "$d/$n.pov"
    if render path "$d/$n.pov" && [ -s "$OUT/$n.png" ]; then
        ok "a scene path '$d/$n.pov' renders: out/$n.png"
    else
        not_ok "a scene path '$d/$n.pov' renders: $(tail -1 "$TMP/path.log")"
    fi
done
d="$TMP/paths/lead"
scene_in "$d" "<0.5, 0.5, 0.5>"
mv "$d/scene.pov" "$d/-lead.pov"
check "a scene file name with a leading - renders (given relative, from its folder)" \
    bash -c "cd '$d' && '$ROOT/tests/lib/render.sh' -lead.pov 32 24 >/dev/null 2>&1 && test -s '$OUT/-lead.png'"
check "make render SCENE= takes a path with a space, a quote and \$" bash -c \
    "cd '$ROOT' && make -s render SCENE=\"\$0\" W=32 H=24 AA=0 OUT='$TMP/viamake' >'$TMP/make.log' 2>&1 && test -s '$TMP/viamake/it'\\''s.png'" \
    "$TMP/paths/it's dir/it's.pov"
check "make render SCENE= takes a path with \$ (not expanded by make)" bash -c \
    "cd '$ROOT' && make -s render SCENE=\"\$0\" W=32 H=24 AA=0 OUT='$TMP/viamake' >'$TMP/make.log' 2>&1 && test -s '$TMP/viamake/cost\$5.png'" \
    "$TMP/paths/cost\$5 dir/cost\$5.pov"
nl="$TMP/paths/line
break.pov"
cp "$S" "$nl"
if "$ROOT/tests/lib/render.sh" "$nl" 32 24 >"$TMP/stdout" 2>"$TMP/stderr"; then
    not_ok "a scene path with a line break is refused (it rendered)"
else
    rc=$?
    check "a scene path with a line break is refused, exit $rc, one line: $(head -1 "$TMP/stderr")" \
        test "$rc" = 2 -a "$(wc -l <"$TMP/stderr")" = 1
fi
# A large include (64 KB and more: its hash is kept between renders in build/hashes)
# edited to the same size with its modification time set back: its change time still
# tells, every pass renders again and the image changes.
scene_in "$TMP/big" "<0.2, 0.5, 0.1>"
head -c 70000 /dev/zero | tr '\0' ' ' >>"$TMP/big/lib/colours.inc"
sleep 1.1 # past the second in which no hash is kept
render big1 "$TMP/big/scene.pov"
prev=$(digest "$OUT/scene.png")
check "a large include's hash is kept between renders" grep -q " $TMP/big/lib/colours.inc\$" "$ROOT/build/hashes"
touch -r "$TMP/big/lib/colours.inc" "$TMP/big/stamp"
sed -i 's/0\.2, 0\.5, 0\.1/0.9, 0.5, 0.1/' "$TMP/big/lib/colours.inc"
touch -r "$TMP/big/stamp" "$TMP/big/lib/colours.inc"
render big2 "$TMP/big/scene.pov"
check "a large include edited to its size and time: every pass renders again ($(passes big2) of $npass)" test "$(passes big2)" = $npass
check "a large include edited to its size and time: the image changes" test "$(digest "$OUT/scene.png")" != "$prev"
# The scene pass's record of the scene (iris_scene.txt), which the later steps read, is one
# of its outputs by content: emptied, cut to its sun line, or one digit of the sun edited,
# the scene pass renders again and the image is the one the scene makes (before, each was
# taken: a sun of 1, 1, 1 or another sun, the image wrong).
scene_in "$TMP/info" "<0.2, 0.5, 0.1>"
render info0 "$TMP/info/scene.pov"
good=$(digest "$OUT/scene.png")
info=$(ls "$BANDS"/scene-*/32x24-*/iris_scene.txt | xargs ls -t | head -1)
for how in emptied cut digit; do
    case $how in
    emptied) : >"$info" ;;
    cut) sed -i '2,$d' "$info" ;;
    digit) sed -i '1s/\(sun [0-9.]* [0-9.]* [0-9.]* [-0-9.]*\)[0-9] /\13 /' "$info" ;;
    esac
    render "info-$how" "$TMP/info/scene.pov"
    check "iris_scene.txt $how: the scene pass renders again ($(grep -c '^pass scene: iris_scene.txt is not the one it wrote' "$TMP/info-$how.log") said so), the image the scene's" \
        bash -c "grep -q '^pass scene: iris_scene.txt is not the one it wrote' '$TMP/info-$how.log' && test \"\$(sha256sum <'$OUT/scene.png' | cut -c1-16)\" = '$good'"
done
# A scene in a folder whose name looks like a shared library's (proj.so.1): its files are
# the scene's, recorded, and an edit renders again (before, every path with ".so.N" in it
# was left out of the records: "up to date" with the old image).
scene_in "$TMP/proj.so.1" "<0.2, 0.5, 0.1>"
render so0 "$TMP/proj.so.1/scene.pov"
before=$(digest "$OUT/scene.png")
printf '#declare Ground = rgb %s;\n' "<0.7, 0.2, 0.1>" >"$TMP/proj.so.1/lib/colours.inc"
render so1 "$TMP/proj.so.1/scene.pov"
check "a scene in a folder named proj.so.1: an edit of its include renders again ($(passes so1) passes) and changes the image" \
    bash -c "[ '$(passes so1)' -gt 0 ] && test \"\$(sha256sum <'$OUT/scene.png' | cut -c1-16)\" != '$before'"
# The compositing's record holds every file the compositor read, as it listed them
# (compositor/readlog.c), by content: the CIE tables and illuminant of data/ among them
# (before, a list kept by hand missed them: an edited data/cie_d65_1nm.csv gave the old
# image with TABLES= given).
rec=$(ls -t "$BANDS"/scene-*/32x24-*/composite.rec | head -1)
for f in cie1931_2deg_1nm.csv cie_d65_1nm.csv; do
    h=$(sha256sum <"$ROOT/data/$f" | cut -d' ' -f1)
    check "the compositing's record has data/$f by its content" grep -qx "read $h $ROOT/data/$f" "$rec"
done
check "... and none of the compositor's own staged outputs" bash -c "! grep -q '/\\.scene\\.[a-z]*\\.tmp' '$rec'"
# An include whose modification time is in the future (a clock set wrong, an archive's
# dates): recorded once, up to date after (before, every pass rendered every time).
scene_in "$TMP/future" "<0.2, 0.5, 0.1>"
touch -d '+2 days' "$TMP/future/lib/colours.inc"
render fut0 "$TMP/future/scene.pov"
render fut1 "$TMP/future/scene.pov"
check "an include dated two days ahead: the next render has nothing to render ($(passes fut1))" test "$(passes fut1)" = 0
tap_status
