#!/bin/bash
# install.sh — Iris installs like any POV-Ray tool: make install with DESTDIR and PREFIX
# puts its files where GNU's conventions have them; no installed file holds the build
# folder's path; the installed tree, copied elsewhere with the checkout out of reach (a
# tmpfs mounted over it in a mount namespace of its own), renders a scene in a third folder
# from +Iscene.pov and from an INI file, with its shipped default tables and its cache in
# ~/.cache/iris (or $XDG_CACHE_HOME/iris), and the images equal make render's; plain povray
# renders the scene with iris --library-path's lines; the manual page shows with man -l and
# its options are iris --help's; make uninstall removes it all.
. "$(dirname "$0")/../lib/lib.sh"
scratch
D=$TMP/dest
make -s -C "$ROOT" install DESTDIR="$D" PREFIX=/usr/local >"$TMP/install.log" 2>&1
check_log "$TMP/install.log" "make install DESTDIR PREFIX=/usr/local" test -x "$D/usr/local/bin/iris"
P=$D/usr/local
missing=""
for f in bin/iris libexec/iris/tablegen libexec/iris/raingen libexec/iris/compositor libexec/iris/iris_exec \
    libexec/iris/iris_image_io.so libexec/iris/movie.sh share/iris/iris.inc share/iris/iris_internal.inc share/iris/data/cie1931_2deg_1nm.csv \
    share/iris/scenes/rainbow.pov share/iris/scenes/rainbow.tables share/iris/tables/iris_bands.inc \
    share/iris/tables/.tables-key share/man/man1/iris.1.gz share/doc/iris/README.md; do
    [ -e "$P/$f" ] || missing+=" $f"
done
check "each file in its place: bin/, libexec/iris/, share/iris/, share/man/man1/, share/doc/iris/${missing:+ (missing:$missing)}" test -z "$missing"
held=""
for f in $(find "$D" -type f); do
    if file -b "$f" | grep -q ELF; then strings -a "$f" | grep -qF "$ROOT" && held+=" ${f#$D}"
    else grep -qF "$ROOT" "$f" && held+=" ${f#$D}"; fi
done
check "no installed file holds the build folder's path ($ROOT)${held:+:$held}" test -z "$held"
nelf=$(find "$D" -type f -exec file -b {} + | grep -c ELF)
check "... strings read all $nelf installed programs and libraries" test "$nelf" -ge 6

# The reference: make render of the scene, with iris's own defaults (make's W, H, AA, OUT set).
mkdir -p "$TMP/ref" "$TMP/third" "$TMP/home"
cp "$(scene_path rainbow)" "$TMP/ref/scene.pov"
cp "$(scene_path rainbow)" "$TMP/third/scene.pov"
printf 'Input_File_Name=scene.pov\nWidth=160\nHeight=120\nOutput_File_Name=from_ini.png\n' >"$TMP/third/render.ini"
make -s -C "$ROOT" render SCENE="$TMP/ref/scene.pov" W=160 H=120 AA=0 OUT="$TMP/ref" TABLES= RAIN_OUT=0 \
    >"$TMP/ref.log" 2>&1
check_log "$TMP/ref.log" "make render of the scene (the reference)" test -s "$TMP/ref/scene.png"

# The installed tree moved, the first copy removed, the checkout hidden.
cp -a "$P" "$TMP/moved" && rm -rf "$D"
cat >"$TMP/inner.sh" <<INNER
mount -t tmpfs none "$ROOT" || { echo "cannot hide the checkout"; exit 9; }
echo "checkout holds: \$(ls -A "$ROOT" | wc -l) files"
export HOME="$TMP/home" PATH="/usr/bin:/bin"
unset XDG_CACHE_HOME TABLES JOBS RAIN_OUT IRIS_HOME
cd "$TMP/third"
"$TMP/moved/bin/iris" +Iscene.pov +W160 +H120 >cli.log 2>&1; echo "cli rc \$?"
"$TMP/moved/bin/iris" render.ini >ini.log 2>&1; echo "ini rc \$?"
"$TMP/moved/bin/iris" --cache >cache.txt 2>&1
XDG_CACHE_HOME="$TMP/xdg" "$TMP/moved/bin/iris" --cache >xdg.txt 2>&1
"$TMP/moved/bin/iris" --version >version.txt 2>&1
"$TMP/moved/bin/iris" --library-path >libpath.ini 2>&1
povray +Iscene.pov +W80 +H60 -D +Oplain.png libpath.ini >plain.log 2>&1; echo "plain rc \$?"
MANWIDTH=200 man -l "$TMP/moved/share/man/man1/iris.1.gz" >man.txt 2>man.err; echo "man rc \$?"
"$TMP/moved/bin/iris" --help >help.txt 2>&1
IRIS_HOME="$TMP/moved/share/iris" "$TMP/moved/bin/iris" +Iscene.pov +W80 +H60 +Ohome_ok.png >home_ok.log 2>&1; echo "home_ok rc \$?"
IRIS_HOME=/nonexistent "$TMP/moved/bin/iris" +Iscene.pov +W80 +H60 +Ohome_bad.png >home_bad.log 2>&1; echo "home_bad rc \$?"
mkdir lone && cp "$TMP/moved/bin/iris" lone/ && lone/iris +Iscene.pov +W80 +H60 +Olone.png >lone.log 2>&1; echo "lone rc \$?"
INNER
unshare -m bash "$TMP/inner.sh" >"$TMP/inner.log" 2>&1
T=$TMP/third
check_log "$TMP/inner.log" "the checkout is out of reach while the moved tree runs" grep -q '^checkout holds: 0 files' "$TMP/inner.log"
check_log "$T/cli.log" "iris +Iscene.pov +W160 +H120 renders in a third folder" \
    bash -c "grep -q '^cli rc 0' '$TMP/inner.log' && test -s '$T/scene.png' && test -s '$T/scene.exr'"
check_log "$T/ini.log" "iris render.ini renders (Input_File_Name, Width, Height, Output_File_Name)" \
    bash -c "grep -q '^ini rc 0' '$TMP/inner.log' && test -s '$T/from_ini.png'"
check "... with the shipped default tables: no tablegen ran" bash -c "! grep -q tablegen '$T/cli.log' '$T/ini.log'"
for f in scene.png scene.exr; do
    check "the installed iris's $f equals make render's (idiff: $(idiff "$T/$f" "$TMP/ref/$f" 2>&1 | tail -1))" \
        bash -c "idiff -fail 0 -failpercent 0 '$T/$f' '$TMP/ref/$f' >/dev/null"
done
check "... and the INI file's render equals it too" bash -c "idiff -fail 0 -failpercent 0 '$T/from_ini.png' '$TMP/ref/scene.png' >/dev/null"
check "its cache is ~/.cache/iris ($(head -1 "$T/cache.txt"))" grep -qx "folder $TMP/home/.cache/iris" "$T/cache.txt"
check "... with the band folder it rendered in" grep -q '^entry .* bands/scene-' "$T/cache.txt"
check "... or \$XDG_CACHE_HOME/iris ($(head -1 "$T/xdg.txt"))" grep -qx "folder $TMP/xdg/iris" "$T/xdg.txt"
check "iris --version names iris's and POV-Ray's ($(tr '\n' ' ' <"$T/version.txt"))" \
    bash -c "grep -qx 'iris $(cat "$ROOT/VERSION")' '$T/version.txt' && grep -q '^POV-Ray 3\.7' '$T/version.txt'"
check "iris --library-path names the moved tree's iris.inc and tables ($(tr '\n' ' ' <"$T/libpath.ini"))" \
    bash -c "grep -qx 'Library_Path=$TMP/moved/share/iris' '$T/libpath.ini' && grep -qx 'Library_Path=$TMP/moved/share/iris/tables' '$T/libpath.ini'"
check_log "$T/plain.log" "plain povray renders the scene with those lines (iris.inc's RGB rain)" \
    bash -c "grep -q '^plain rc 0' '$TMP/inner.log' && test -s '$T/plain.png'"
for f in "$T/scene.exr" "$T/scene.png"; do
    m=$TMP/$(basename "$f").meta
    oiiotool --info -v "$f" >"$m" 2>&1
    check "$(basename "$f") says how it was made: iris's version, the tables' key and options, POV-Ray's version" \
        bash -c "grep -q 'iris:version: \"$(cat "$ROOT/VERSION")\"' '$m' && grep -q 'iris:tables: \"tablegen [0-9a-f]*, raingen [0-9a-f]*, data [0-9a-f]*\"' '$m' && grep -q 'iris:tables_options: \".*--step 15' '$m' && grep -q 'iris:povray: \"POV-Ray 3\.7' '$m'"
    check "... and names Iris's own D65 by its name, no folder ($(grep -o 'iris:illuminant: .*' "$m"))" \
        grep -q "iris:illuminant: \"CIE D65 (Iris's data/cie_d65_1nm.csv)\"" "$m"
done

check_log "$T/home_ok.log" "IRIS_HOME naming the moved share/iris renders too" bash -c "grep -q '^home_ok rc 0' '$TMP/inner.log' && test -s '$T/home_ok.png'"
check_log "$T/home_bad.log" "IRIS_HOME naming no share/iris: exit 2, one line that names it, no image" \
    bash -c "grep -q '^home_bad rc 2' '$TMP/inner.log' && grep -q \"IRIS_HOME='/nonexistent' holds no iris.inc\" '$T/home_bad.log' && [ \$(wc -l <'$T/home_bad.log') -eq 1 ] && ! test -e '$T/home_bad.png'"
check_log "$T/lone.log" "iris copied alone, without its tree: exit 2, saying to install it or set IRIS_HOME, no image" \
    bash -c "grep -q '^lone rc 2' '$TMP/inner.log' && grep -q 'cannot find Iris.s files.*make install.*IRIS_HOME' '$T/lone.log' && ! test -e '$T/lone.png'"

# The manual page: man -l shows it, and its options are iris --help's.
check_log "$T/man.err" "man -l shows the manual page" bash -c "grep -q '^man rc 0' '$TMP/inner.log' && grep -q 'EXIT STATUS' '$T/man.txt'"
opts() { grep -o -- '--[a-z][a-z-]*[a-z]' "$1" | LC_ALL=C sort -u; }
opts "$T/help.txt" >"$TMP/help.opts"
opts "$T/man.txt" >"$TMP/man.opts"
check "the manual page names each of iris --help's $(wc -l <"$TMP/help.opts") options and no other ($(diff "$TMP/help.opts" "$TMP/man.opts" | grep '^[<>]' | tr '\n' ' '))" \
    cmp -s "$TMP/help.opts" "$TMP/man.opts"
nset=$("$BIN/iris" --make-vars | wc -l)
check "... with a row for every setting and its INI key (Iris_...: $(grep -c 'INI key Iris_' "$T/man.txt") of $(grep -c '^' <("$BIN/iris" --readme-table | tail -n +3)))" \
    test "$(grep -c 'INI key Iris_' "$T/man.txt")" -eq "$("$BIN/iris" --readme-table | tail -n +3 | wc -l)"
for s in ENVIRONMENT FILES 'EXIT STATUS' 'POV-RAY OPTIONS'; do
    check "... and its section $s" grep -q "^$s" "$T/man.txt"
done

# make uninstall removes every file make install wrote.
make -s -C "$ROOT" install DESTDIR="$TMP/u" PREFIX=/usr >/dev/null 2>&1
make -s -C "$ROOT" uninstall DESTDIR="$TMP/u" PREFIX=/usr >"$TMP/uninstall.log" 2>&1
check_log "$TMP/uninstall.log" "make uninstall leaves no file ($(find "$TMP/u" -type f | wc -l) left)" test -z "$(find "$TMP/u" -type f)"
tap_status
