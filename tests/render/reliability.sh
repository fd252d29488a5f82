#!/bin/bash
# reliability.sh — bad input across tablegen, the compositor and the render driver, each
# with its exact behaviour: documented exit status, one line on stderr naming the tool
# and the problem, nothing created or clobbered. Then interrupted renders, two renders at
# once, valgrind on the C tools, and a short fuzz run of every parser.
. "$(dirname "$0")/../lib/lib.sh"
scratch
export TABLES=${TABLES:-$ROOT/build/tables} BIN BANDS="$TMP/bands"
TG="$BIN/tablegen" CO="$BIN/compositor" RD="$ROOT/tests/lib/render.sh"
mkdir -p "$TMP/cwd" "$TMP/outc" "$TMP/imgs"
"$TG" --rays 2000 --out "$TMP/good" --quiet
good=$(tree_digest "$TMP/good")
touch "$TMP/afile" "$TMP/empty.csv"
printf 'wavelength,x,y,z\n500,zero,1,1\n' >"$TMP/garbage.csv"
for k in $(seq 0 21); do oiiotool --pattern constant:color=0.5 8x4 1 -d half -o "$TMP/imgs/b$k.exr"; done
oiiotool --pattern constant:color=0.5 9x4 1 -d half -o "$TMP/imgs/wide.exr"
oiiotool --pattern constant:color=0.5 8x4 1 -d half -o "$TMP/imgs/ok.png"
: >"$TMP/imgs/empty.exr"
head -c 200 "$TMP/imgs/b0.exr" >"$TMP/imgs/cut.exr"
printf 'P3\n' >"$TMP/imgs/text.exr"
bands21() { for k in $(seq 0 20); do echo "$TMP/imgs/b$k.exr"; done; }
with_band5() { bands21 | sed "6s|.*|$1|"; }
cp -r "$TABLES" "$TMP/oldtables"
sed -i 's/^#declare Iris__Table_Format = .*/#declare Iris__Table_Format = 0;/' "$TMP/oldtables/iris_bands.inc"
mkdir -p "$TMP/nopov"
for f in /usr/bin/* /bin/*; do
    n=$(basename "$f")
    [ "$n" = povray ] || [ -e "$TMP/nopov/$n" ] || ln -s "$f" "$TMP/nopov/$n"
done

# expect TOOL STATUS DESCRIPTION -- COMMAND...: exit STATUS, exactly one stderr line
# starting "TOOL: ", no new outputs ($TMP/new, $TMP/outc/*), $TMP/good unchanged.
expect() {
    tool=$1 want=$2 what=$3
    shift 4
    rm -rf "$TMP/new" "$TMP/outc"/* "$TMP/outc"/.[!.]*
    (cd "$TMP/cwd" && "$@") >"$TMP/stdout" 2>"$TMP/stderr"
    rc=$?
    lines=$(wc -l <"$TMP/stderr")
    msg=$(head -c 300 "$TMP/stderr" | tr '\n' ' ')
    if [ "$rc" -eq "$want" ] && [ "$lines" -eq 1 ] && grep -q "^$tool: " "$TMP/stderr" &&
        [ ! -e "$TMP/new" ] && [ -z "$(ls -A "$TMP/outc")" ] && [ -z "$(ls -A "$TMP/cwd")" ] &&
        [ "$(tree_digest "$TMP/good")" = "$good" ]; then
        ok "$tool exits $want on $what: $msg"
    else
        not_ok "$tool on $what: exit $rc (want $want), $lines stderr lines: $msg"
    fi
}

# tablegen: exit 2 for bad input, 1 when a write fails.
n="--out $TMP/new"
expect tablegen 2 "--lambda-min not a number" -- "$TG" --lambda-min abc $n
expect tablegen 2 "--lambda-min negative" -- "$TG" --lambda-min -5 $n
expect tablegen 2 "--lambda-max NaN" -- "$TG" --lambda-max nan $n
expect tablegen 2 "--step zero" -- "$TG" --step 0 $n
expect tablegen 2 "--step infinite (1e400)" -- "$TG" --step 1e400 $n
expect tablegen 2 "--band zero" -- "$TG" --band 0 $n
expect tablegen 2 "--rays zero" -- "$TG" --rays 0 $n
expect tablegen 2 "--rays fractional" -- "$TG" --rays 2.5 $n
expect tablegen 2 "--rays above 1e10" -- "$TG" --rays 1e11 $n
expect tablegen 2 "--seed negative" -- "$TG" --seed -1 $n
expect tablegen 2 "--seed with trailing junk" -- "$TG" --seed 12x $n
expect tablegen 2 "--orders below 2" -- "$TG" --orders 1 $n
expect tablegen 2 "--orders above 64" -- "$TG" --orders 65 $n
expect tablegen 2 "--bucket-deg above 1" -- "$TG" --bucket-deg 2 $n
expect tablegen 2 "--coarse-factor zero" -- "$TG" --coarse-factor 0 $n
expect tablegen 2 "--threads zero" -- "$TG" --threads 0 $n
expect tablegen 2 "--threads above 256" -- "$TG" --threads 300 $n
expect tablegen 2 "--noise with one seed" -- "$TG" --noise 1 $n
expect tablegen 2 "--ray-paths zero" -- "$TG" --ray-paths 0 $n
expect tablegen 2 "lambda outside the CIE data" -- "$TG" --lambda-max 900 $n
expect tablegen 2 "an option without its value" -- "$TG" --rays
expect tablegen 2 "an unwritable --out (/proc)" -- "$TG" --rays 100 --out /proc/iris-tables
expect tablegen 2 "--out below a file" -- "$TG" --rays 100 --out "$TMP/afile/sub"
expect tablegen 2 "an empty CIE table" -- "$TG" --cie "$TMP/empty.csv" $n
expect tablegen 2 "a CIE table with a non-number" -- "$TG" --cie "$TMP/garbage.csv" $n
expect tablegen 2 "an unknown --model" -- "$TG" --model wave $n
expect tablegen 2 "--model mie without a radius" -- "$TG" --model mie $n
expect tablegen 2 "a radius for the geometric model" -- "$TG" --radius 100 $n
expect tablegen 2 "--radius zero" -- "$TG" --model mie --radius 0 $n
expect tablegen 2 "--radius above 5 mm" -- "$TG" --model mie --radius 6000 $n
expect tablegen 2 "an unknown --sizes" -- "$TG" --model mie --sizes normal --radius 10 $n
expect tablegen 2 "a gamma variance of 1/3 or more" -- "$TG" --model mie --sizes gamma --radius 10 --width 0.4 $n
expect tablegen 2 "Marshall-Palmer without a rain rate" -- "$TG" --model airy --sizes marshall-palmer $n
expect tablegen 2 "a rain rate of zero" -- "$TG" --model airy --sizes marshall-palmer --rain-rate 0 $n
expect tablegen 2 "--radius-min above --radius-max" -- "$TG" --model mie --sizes gamma --radius 10 --radius-min 20 --radius-max 5 $n
expect tablegen 2 "a radius range without drops" -- "$TG" --model mie --sizes gamma --radius 10 --width 0.01 --radius-min 1000 --radius-max 2000 $n
expect tablegen 2 "--radii one" -- "$TG" --model mie --sizes gamma --radius 10 --radii 1 $n
expect tablegen 2 "--nodes-per-ripple below 1" -- "$TG" --model mie --radius 10 --nodes-per-ripple 0.5 $n
expect tablegen 2 "--sun-deg above 5" -- "$TG" --sun-deg 6 $n
expect tablegen 2 "--noise with a wave model" -- "$TG" --model mie --radius 10 --noise 4 $n
expect tablegen 2 "--fine backwards" -- "$TG" --model mie --radius 10 --fine 10:5 $n
expect tablegen 2 "--fine beyond 180 deg" -- "$TG" --model mie --radius 10 --fine 170:200 $n
expect tablegen 2 "--fine not on the bins' grid" -- "$TG" --model mie --radius 10 --fine 0:8.01 $n
expect tablegen 2 "--lambda-samples zero" -- "$TG" --model mie --radius 10 --lambda-samples 0 $n
expect tablegen 1 "a full disk on stdout (/dev/full)" -- bash -c "'$TG' --noise 2 --rays 1000 >/dev/full"

# raingen: exit 2 for bad input.
RG="$BIN/raingen"
expect raingen 2 "--size not a number" -- "$RG" --size big $n
expect raingen 2 "--size above 512" -- "$RG" --size 1000 $n
expect raingen 2 "--seed negative" -- "$RG" --seed -3 $n
expect raingen 2 "--edge above 0.5" -- "$RG" --edge 0.9 $n
expect raingen 2 "an unknown option" -- "$RG" --fog $n
expect raingen 2 "an unwritable --out (/proc)" -- "$RG" --out /proc/iris-rain

# compositor: exit 2 for bad input, 1 when a write fails.
c="$CO --bands $TABLES/bands.csv --png $TMP/outc/x.png --exr $TMP/outc/x.exr"
expect compositor 2 "--exposure out of range" -- $c --exposure 99 $(bands21)
expect compositor 2 "--exposure not a number" -- $c --exposure bright $(bands21)
expect compositor 2 "a missing band" -- $c $(bands21 | head -20)
expect compositor 2 "an extra band" -- $c $(bands21) "$TMP/imgs/b21.exr"
expect compositor 2 "an empty band image" -- $c $(with_band5 "$TMP/imgs/empty.exr")
expect compositor 2 "a truncated band image" -- $c $(with_band5 "$TMP/imgs/cut.exr")
expect compositor 2 "a band image in the wrong format" -- $c $(with_band5 "$TMP/imgs/text.exr")
expect compositor 2 "a band image of the wrong size" -- $c $(with_band5 "$TMP/imgs/wide.exr")
expect compositor 2 "a channel the band image lacks" -- $c $(with_band5 "$TMP/imgs/b5.exr:1")
expect compositor 2 "a channel number that overflows an int" -- $c $(with_band5 "$TMP/imgs/b5.exr:99999999999")
expect compositor 2 "a missing bands.csv" -- "$CO" --bands "$TMP/none.csv" --png "$TMP/outc/x.png" $(bands21)
# The fast path's inputs: a grey pass and a scene pass (8x4, 3 channels).
oiiotool --pattern constant:color=0.5,0.1,0.02 8x4 3 -d half -o "$TMP/imgs/grey.exr"
oiiotool --pattern constant:color=0.2,0.2,0.2 8x4 3 -d half -o "$TMP/imgs/scene.exr"
oiiotool --pattern constant:color=0.2,0.2,0.2 16x8 3 -d half -o "$TMP/imgs/scene2.exr"
f="$c --compose $TABLES/compose.csv --scene $TMP/imgs/scene.exr"
expect compositor 2 "--grey without --compose" -- $c --scene "$TMP/imgs/scene.exr" --grey "$TMP/imgs/grey.exr"
expect compositor 2 "--grey and band images together" -- $f --grey "$TMP/imgs/grey.exr" $(bands21)
expect compositor 2 "--sun that is not three numbers" -- $f --sun 1,0.8 --grey "$TMP/imgs/grey.exr"
expect compositor 2 "--sun negative" -- $f --sun 1,-1,1 --grey "$TMP/imgs/grey.exr"
expect compositor 2 "a coloured --sun without --compose" -- $c --sun 1,0.8,0.5 $(bands21)
expect compositor 2 "--supersample 9" -- $f --supersample 9 --base "$TMP/imgs/grey.exr" --grey "$TMP/imgs/grey.exr"
expect compositor 2 "--supersample without --base" -- $f --supersample 2 --grey "$TMP/imgs/grey.exr"
expect compositor 2 "a grey pass of another size than the scene" -- $c --compose "$TABLES/compose.csv" --scene "$TMP/imgs/scene2.exr" --grey "$TMP/imgs/grey.exr"
expect compositor 2 "a grey pass with one channel" -- $f --grey "$TMP/imgs/b0.exr" --base "$TMP/imgs/b1.exr"
expect compositor 2 "a missing droplet.csv" -- $f --grey "$TMP/imgs/grey.exr" --droplet "$TMP/none.csv"
"$TG" --rays 2000 --step 30 --out "$TMP/step30" --quiet
expect compositor 2 "a droplet.csv of other bands" -- $f --grey "$TMP/imgs/grey.exr" --droplet "$TMP/step30/droplet.csv"
expect compositor 2 "a compose.csv that is not one" -- $c --compose "$TMP/garbage.csv" $(bands21)
expect compositor 2 "--rain-only with no rain" -- $c --scene "$TMP/imgs/scene.exr" --rain-only
# The direct sun as the illuminant: its elevation and the table set's air.
air="--atmosphere $TABLES/atmosphere.csv"
expect compositor 2 "--illuminant sun without --sun-elevation" -- $f --illuminant sun $air --grey "$TMP/imgs/grey.exr"
expect compositor 2 "--sun-elevation 95" -- $f --illuminant sun --sun-elevation 95 $air --grey "$TMP/imgs/grey.exr"
expect compositor 2 "--sun-elevation without --illuminant sun" -- $f --sun-elevation 5 --grey "$TMP/imgs/grey.exr"
printf 'turbidity,angstrom,ozone_cm,water_cm,altitude_km\n0.1,1.3,9,1,0\n' >"$TMP/air9.csv"
expect compositor 2 "an atmosphere of 9 cm of ozone" -- $f --illuminant sun --sun-elevation 5 --atmosphere "$TMP/air9.csv" --grey "$TMP/imgs/grey.exr"
expect compositor 1 "a full disk (--weights /dev/full)" -- "$CO" --bands "$TABLES/bands.csv" --weights /dev/full
expect compositor 1 "an unwritable output folder" -- "$CO" --bands "$TABLES/bands.csv" --png /proc/iris.png $(bands21)

# render.sh: exit 2 for every refusal, before or after POV-Ray ran.
r="env OUT=$TMP/new AA=0 $RD"
printf '#version 3.7;\n#include "iris.inc"\nsphere { 0 1\n' >"$TMP/broken.pov"
expect render 2 "a scene that does not exist" -- $r "$TMP/none.pov" 16 12
expect render 2 "a scene that does not parse" -- $r "$TMP/broken.pov" 16 12
expect render 2 "a zero width" -- $r "$ROOT/scenes/meadow.pov" 0 12
expect render 2 "a height that is not a number" -- $r "$ROOT/scenes/meadow.pov" 16 tall
expect render 2 "PACK=4" -- env PACK=4 $r "$ROOT/scenes/meadow.pov" 16 12
expect render 2 "EV out of range (checked before rendering)" -- env EV=100 $r "$ROOT/scenes/meadow.pov" 16 12
expect render 2 "an illuminant file that does not exist" -- env ILLUMINANT="$TMP/none.csv" $r "$ROOT/scenes/meadow.pov" 16 12
# The compositor's check of its options is kept for the same arguments and files
# (setup.c's check_key): an illuminant file damaged after a render that checked it is
# refused before rendering again, not taken as checked.
cp "$ROOT/data/cie_d65_1nm.csv" "$TMP/ill.csv"
env OUT="$TMP/illok" AA=0 ILLUMINANT="$TMP/ill.csv" "$RD" "$ROOT/scenes/meadow.pov" 16 12 >/dev/null 2>&1
printf 'wavelength,x\n500,zero\n' >"$TMP/ill.csv"
expect render 2 "an illuminant file damaged after a render that checked it" -- env ILLUMINANT="$TMP/ill.csv" $r "$ROOT/scenes/meadow.pov" 16 12
expect render 2 "MODE=slow" -- env MODE=slow $r "$ROOT/scenes/meadow.pov" 16 12
expect render 2 "SS=9" -- env SS=9 $r "$ROOT/scenes/meadow.pov" 16 12
expect render 2 "RAIN_ONLY=maybe" -- env RAIN_ONLY=maybe $r "$ROOT/scenes/meadow.pov" 16 12
expect render 2 "JOBS zero" -- env JOBS=0 $r "$ROOT/scenes/meadow.pov" 16 12
expect render 2 "AA not a number" -- env AA=fine OUT="$TMP/new" "$RD" "$ROOT/scenes/meadow.pov" 16 12
printf 'Width=\001\002\033[31mred\n' >"$TMP/binary.ini"
expect render 2 "an INI file of control bytes" -- env OUT="$TMP/new" "$BIN/iris" "$TMP/binary.ini" +I"$ROOT/scenes/meadow.pov"
check "... its bytes shown escaped, none sent to the terminal ($(cat -v "$TMP/stderr" | cut -c1-100))" \
    bash -c "grep -q 'x1b\\[31mred' '$TMP/stderr' && ! LC_ALL=C grep -q \$'[\\x01-\\x08\\x0b-\\x1f]' '$TMP/stderr'"
expect render 2 "POV-Ray not installed (PATH without povray)" -- env PATH="$TMP/nopov" $r "$ROOT/scenes/meadow.pov" 16 12
expect render 2 "an unwritable output folder" -- env OUT=/proc/iris-out AA=0 "$RD" "$ROOT/scenes/meadow.pov" 16 12
expect render 2 "tables from an older tablegen (format 0)" -- env TABLES="$TMP/oldtables" $r "$ROOT/scenes/meadow.pov" 16 12
expect render 2 "a tables folder without tables" -- env TABLES="$TMP/afile" $r "$ROOT/scenes/meadow.pov" 16 12

# Interrupted renders leave no half-written band or image, and the next run resumes.
# MODE=bands: the scene pass, its base, the light probe, its tint variant and their base,
# and 7 band passes.
total=12
interrupt() { # SIGNAL: start a render, stop it once a pass is done, check, resume
    sig=$1
    out="$TMP/int-$sig" bands="$TMP/int-bands-$sig"
    mkdir -p "$out"
    # Job control on: the render gets its own process group and, as from a terminal,
    # SIGINT is not ignored in it.
    set -m
    env MODE=bands OUT="$out" BANDS="$bands" "$RD" "$ROOT/tests/scenes/rainbow.pov" 160 120 >"$TMP/int.log" 2>&1 &
    pid=$!
    set +m
    for _ in $(seq 1 600); do
        [ -n "$(find "$bands" -name 'pass_*.exr' 2>/dev/null)" ] && break
        sleep 0.1
    done
    echo "# SIG$sig after: $(cd "$bands" 2>/dev/null && find . -name 'pass_*.exr' | tr '\n' ' ')"
    if [ "$sig" = INT ]; then kill -INT -- -"$pid"; else kill -TERM "$pid"; fi
    wait "$pid"
    rc=$?
    work=$(ls -d "$bands"/rainbow-*/*)
    kept=$(find "$work" -name 'pass_*.exr' | wc -l)
    junk=$(find "$work" "$out" -name '*.tmp*' | wc -l)
    valid=0
    for f in "$work"/pass_*.exr; do iinfo "$f" >/dev/null 2>&1 && valid=$((valid + 1)); done
    check "SIG$sig stops the render (exit $rc): $kept passes kept, all whole ($valid), no temporary files ($junk), no output image" \
        test "$rc" -ne 0 -a "$kept" -ge 1 -a "$kept" -lt "$total" -a "$valid" -eq "$kept" -a "$junk" -eq 0 -a ! -e "$out/rainbow.png"
    left=0
    for p in $(pgrep -x povray); do
        case "$(readlink "/proc/$p/cwd")" in "$work"*) left=$((left + 1)) ;; esac
    done
    check "no POV-Ray of that render is left running after SIG$sig ($left)" test "$left" -eq 0
    MODE=bands OUT="$out" BANDS="$bands" REPORT="$TMP/int2.json" "$RD" "$ROOT/tests/scenes/rainbow.pov" 160 120 >"$TMP/int2.log" 2>&1
    check "after SIG$sig the next render does only the $((total - kept)) missing passes and finishes" \
        bash -c "[ '$(to_render "$TMP/int2.json")' = $((total - kept)) ] && test -s '$out/rainbow.png'"
}
interrupt TERM
interrupt INT

# An interrupted tablegen leaves neither its staging folder nor the folder it made.
"$TG" --rays 30000000 --out "$TMP/tg-int/tables" --quiet &
tg=$!
sleep 0.5
kill -TERM "$tg"
wait "$tg"
rc=$?
check "SIGTERM during tablegen (exit $rc): no output folder, no staging files left" \
    test "$rc" -eq 130 -a ! -e "$TMP/tg-int"

# POV-Ray's front end gives up when its render threads are slow to start (a busy machine:
# "Timed out waiting for worker thread startup", nothing parsed): iris starts that pass
# again, says so, and the picture is the one an undisturbed render makes. A povray that
# does that on its first two starts (counted by mkdir, which one start alone wins: passes
# started at once on a busy machine read a count file alike, and three failed).
mkdir -p "$TMP/slowpov"
cat >"$TMP/slowpov/povray" <<EOF
#!/bin/sh
if mkdir "$TMP/slowpov/start1" 2>/dev/null || mkdir "$TMP/slowpov/start2" 2>/dev/null; then
    echo "Timed out waiting for worker thread startup" >&2; exit 1
fi
exec $(command -v povray) "\$@"
EOF
chmod +x "$TMP/slowpov/povray"
PATH="$TMP/slowpov:$PATH" OUT="$TMP/slow" BANDS="$TMP/slow-bands" AA=0 "$RD" "$ROOT/tests/scenes/rainbow.pov" 48 36 >"$TMP/slow.log" 2>&1
rc=$?
check "a pass whose POV-Ray timed out starting its threads is started again (exit $rc, $(grep -c 'started again' "$TMP/slow.log") said)" \
    test "$rc" -eq 0 -a "$(grep -c 'timed out starting its threads.*started again' "$TMP/slow.log")" -eq 2

# Someone who can write to the output folder cannot make a render write elsewhere: the
# compositor's temporary names were predictable (.NAME.png.tmpPID.png) and followed
# through symlinks, so symlinks planted for every PID overwrote their target. Now it
# writes in a folder of its own (mkdtemp), and replaces only a regular file of the user's.
mkdir -p "$TMP/farm" "$TMP/farm2"
echo precious >"$TMP/victim"
p0=$(sh -c 'echo $$')
for i in $(seq "$p0" $((p0 + 3000))); do
    ln -s "$TMP/victim" "$TMP/farm/.rainbow.png.tmp$i.png"
    ln -s "$TMP/victim" "$TMP/farm/.rainbow.exr.tmp$i.exr"
done
OUT="$TMP/farm" BANDS="$TMP/farm-bands" AA=0 "$RD" "$ROOT/tests/scenes/rainbow.pov" 48 36 >"$TMP/farm.log" 2>&1
rc=$?
check "symlinks planted for every PID in the output folder: the render finishes (exit $rc), its PNG a regular file, the target untouched ($(head -c 40 "$TMP/victim"))" \
    bash -c "test $rc -eq 0 -a -f '$TMP/farm/rainbow.png' -a ! -L '$TMP/farm/rainbow.png' && test \"\$(cat '$TMP/victim')\" = precious"
ln -s "$TMP/victim" "$TMP/farm2/rainbow.png"
OUT="$TMP/farm2" BANDS="$TMP/farm-bands" AA=0 "$RD" "$ROOT/tests/scenes/rainbow.pov" 48 36 >"$TMP/farm2.log" 2>&1
rc=$?
check "the output itself a symlink: refused, iris's last line the compositor's error (exit $rc: $(tail -1 "$TMP/farm2.log" | cut -c1-120)), nothing replaced, the target untouched" \
    bash -c "test $rc -ne 0 -a -L '$TMP/farm2/rainbow.png' -a ! -e '$TMP/farm2/rainbow.exr' && test \"\$(cat '$TMP/victim')\" = precious && tail -1 '$TMP/farm2.log' | grep -q '^render: compositor: .*is a symlink'"

# A compositor that exits 0 having written nothing: iris does not say "wrote" (it did,
# and exited 0). iris beside a stand-in compositor that checks its options as the real one
# does and writes nothing when asked to composite.
mkdir -p "$TMP/fakebin"
for f in "$BIN"/*; do ln -s "$f" "$TMP/fakebin/"; done
rm "$TMP/fakebin/compositor" "$TMP/fakebin/iris"
cp "$BIN/iris" "$TMP/fakebin/iris"
cat >"$TMP/fakebin/compositor" <<SH
#!/bin/sh
case "\$*" in *--png=*) exit 0 ;; esac
exec "$BIN/compositor" "\$@"
SH
chmod +x "$TMP/fakebin/compositor"
rm -rf "$TMP/nowrite"
IRIS_HOME="$ROOT" BIN="$TMP/fakebin" OUT="$TMP/nowrite" BANDS="$TMP/nowrite-bands" AA=0 "$RD" "$ROOT/scenes/meadow.pov" 32 24 >"$TMP/nowrite.log" 2>&1
rc=$?
check "a compositor that writes nothing: iris fails (exit $rc), never says it wrote, its last line says why ($(tail -1 "$TMP/nowrite.log" | cut -c1-100))" \
    bash -c "test $rc -ne 0 && ! grep -q 'wrote' '$TMP/nowrite.log' && tail -1 '$TMP/nowrite.log' | grep -q 'is not a whole image'"

# Two renders of different scenes at once do not interfere.
( OUT="$TMP/two" BANDS="$TMP/two-bands" AA=0 "$RD" "$ROOT/tests/scenes/rainbow.pov" 48 36 >/dev/null 2>&1; echo $? >"$TMP/two-a" ) &
( OUT="$TMP/two" BANDS="$TMP/two-bands" AA=0 "$RD" "$ROOT/scenes/meadow.pov" 48 36 >/dev/null 2>&1; echo $? >"$TMP/two-b" ) &
wait
OUT="$TMP/one" BANDS="$TMP/one-bands" AA=0 "$RD" "$ROOT/scenes/meadow.pov" 48 36 >/dev/null 2>&1
check "two renders at once both finish" test "$(cat "$TMP/two-a")$(cat "$TMP/two-b")" = 00
check "a render made beside another equals one made alone" idiff -q -fail 0 "$TMP/two/meadow.exr" "$TMP/one/meadow.exr"
OUT="$TMP/unslow" BANDS="$TMP/unslow-bands" AA=0 "$RD" "$ROOT/tests/scenes/rainbow.pov" 48 36 >/dev/null 2>&1
check "the render whose POV-Ray was started again equals one made undisturbed" idiff -q -fail 0 "$TMP/slow/rainbow.exr" "$TMP/unslow/rainbow.exr"

# A full disk while the compositor writes: exit 1, the output named, the good one kept,
# no temporary file left (OpenImageIO's PNG writer does not report it: before, exit 0 and
# an empty PNG in place of the good one). A tmpfs filled to its last byte.
if [ "$(id -u)" = 0 ] && mkdir -p "$TMP/full" && mount -t tmpfs -o size=64k tmpfs "$TMP/full" 2>/dev/null; then
    for ext in png exr; do
        echo good >"$TMP/full/out.$ext"
        dd if=/dev/zero of="$TMP/full/fill" bs=1k 2>/dev/null
        readarray -t bandv < <(bands21)
        "$CO" --quiet --bands "$TABLES/bands.csv" --"$ext" "$TMP/full/out.$ext" "${bandv[@]}" >/dev/null 2>"$TMP/full.err"
        rc=$?
        check "disk full writing the $ext (exit $rc): exit 1, '$(grep -o "compositor: .* is not written, the old one is kept" "$TMP/full.err" | head -1)'" \
            bash -c "[ $rc = 1 ] && grep -q \"^compositor: '$TMP/full/out.$ext' is not written, the old one is kept: .*free on its disk\" '$TMP/full.err'"
        check "disk full writing the $ext: the good one kept, no temporary file left ($(ls -A "$TMP/full" | tr '\n' ' '))" \
            bash -c "[ \"\$(cat '$TMP/full/out.$ext')\" = good ] && [ \"\$(ls -A '$TMP/full' | sort | tr '\n' ' ')\" = 'fill out.$ext ' ]"
        rm -f "$TMP/full/fill" "$TMP/full/out.$ext"
    done
    # A full disk under the band folder: named as one, with its free space (before, POV-Ray's
    # "Frontend halted render", or "strace cannot trace" when its log could not be written).
    dd if=/dev/zero of="$TMP/full/fill" bs=1k 2>/dev/null
    OUT="$TMP/fullout" BANDS="$TMP/full" AA=0 "$RD" "$ROOT/tests/scenes/rainbow.pov" 48 36 >"$TMP/fullb.log" 2>&1
    rc=$?
    check "a full disk under the band folder (exit $rc): iris's last line says so, with its free space ($(tail -1 "$TMP/fullb.log" | cut -c1-110))" \
        bash -c "[ $rc != 0 ] && tail -1 '$TMP/fullb.log' | grep -q \"the band folder's disk is full ([0-9]* KiB free on it\" && ! grep -q 'strace cannot trace' '$TMP/fullb.log'"
    rm -rf "$TMP/full"/*
    umount "$TMP/full"
else
    skip "disk full while the compositor writes" "mounting a tmpfs needs root (and a kernel that lets this container mount)"
fi

# Memory: valgrind memcheck on tablegen and the compositor (plain builds: valgrind and
# ASan do not mix, so under SANITIZE=1 these come from build/bin).
VB=${VALGRIND_BIN:-$BIN}
vg="valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite"
check "valgrind: tablegen runs clean" bash -c "$vg '$VB/tablegen' --rays 2000 --quiet --out '$TMP/vg' 2>'$TMP/vg1.log'"
check "valgrind: tablegen runs clean on Mie and Airy tables (a gamma distribution)" bash -c "$vg '$VB/tablegen' --model mie --sizes gamma --radius 5 --radii 3 --step 60 --lambda-samples 2 --quiet --out '$TMP/vgm' 2>'$TMP/vg3.log' && $vg '$VB/tablegen' --model airy --sizes gamma --radius 300 --radii 3 --rays 2000 --step 60 --quiet --out '$TMP/vga' 2>>'$TMP/vg3.log'"
# OpenImageIO may not start under valgrind 3.19: on CPUs with AVX-512 (AMD EPYC here) a
# library it loads (libhwy, via libjxl) runs an instruction valgrind cannot emulate in its
# start-up code, and valgrind stops the process with SIGILL as the compositor opens its
# image plugin (iris_image_io.so). That is told apart from a memory error (exit 99), and
# the compositor's own code is also checked without OpenImageIO: its table-only run does
# not open the plugin, and test_rain links the fast path's code alone.
check "valgrind: the compositor's option check and band weights run clean (no image library opened)" \
    bash -c "$vg '$VB/compositor' --bands '$TABLES/bands.csv' --compose '$TABLES/compose.csv' --sun 1,0.8,0.5 --weights '$TMP/vgw.csv' --gamut '$TMP/vgg.csv' 2>'$TMP/vg5.log'"
$vg "$VB/compositor" --quiet --bands "$TABLES/bands.csv" --png "$TMP/vg.png" --exr "$TMP/vg.exr" $(bands21) 2>"$TMP/vg2.log"
rc=$?
if [ $rc -eq 132 ] && why=$(runtime_refuses "$TMP/vg2.log"); then
    skip "valgrind: the compositor with OpenImageIO runs clean" "$why"
else
    check "valgrind: the compositor with OpenImageIO runs clean (exit $rc)" test $rc -eq 0
fi
check "valgrind: the compositor's own code runs clean (test_rain: phase, compose, grey decoding; no OpenImageIO)" \
    bash -c "TABLES='$TABLES' $vg '$VB/test_rain' >'$TMP/vg4.txt' 2>'$TMP/vg4.log' && ! grep -q '^not ok' '$TMP/vg4.txt'"

# Fuzzing: a short bounded run of every target (make fuzz runs them longer).
"$ROOT/build/fuzz/fuzz_view" -runs=0 >/dev/null 2>"$TMP/fuzzprobe.err"
probe=$?
if [ -x "$ROOT/build/fuzz/fuzz_view" ] && [ $probe -ne 0 ] && why=$(runtime_refuses "$TMP/fuzzprobe.err"); then
    skip "fuzz: a short run of every parser" "$why"
elif [ -x "$ROOT/build/fuzz/fuzz_view" ]; then
    while read -r line; do
        case "$line" in *"nothing found"*) ok "$line" ;; fuzz*) not_ok "$line" ;; esac
    done < <(FUZZ="$ROOT/build/fuzz" FUZZ_SECONDS="${FUZZ_SMOKE_SECONDS:-2}" "$ROOT/scripts/fuzz.sh" \
    $(make -s -C "$ROOT" --no-print-directory fuzz-targets))
else
    not_ok "fuzz targets are built (make fuzz builds them)"
fi
tap_status
