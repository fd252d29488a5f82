#!/bin/bash
# deb.sh — make deb builds a Debian package: dpkg-deb -I lists its dependencies (the
# libraries dpkg-shlibdeps found, POV-Ray, strace), its files are where make install puts
# them under /usr, lintian reports no error or warning, and the package unpacked
# (dpkg-deb -x) into a folder of its own renders a scene with the checkout out of reach,
# its image equal to make render's.
. "$(dirname "$0")/../lib/lib.sh"
scratch
make -s -C "$ROOT" deb >"$TMP/deb.log" 2>&1
deb=$ROOT/build/iris_$(cat "$ROOT/VERSION")_$(dpkg --print-architecture).deb
check_log "$TMP/deb.log" "make deb builds $(basename "$deb")" test -s "$deb"
dpkg-deb -I "$deb" >"$TMP/info.txt" 2>&1
dep=$(sed -n 's/^ Depends: //p' "$TMP/info.txt")
for d in povray strace libopenimageio libopenexr libpng16 libcjson1 libssl3 libc6; do
    check "dpkg-deb -I lists its dependency $d (Depends: $dep)" grep -q "\\b$d" <<<"$dep"
done
dpkg-deb -c "$deb" | awk '{ print $6 }' >"$TMP/files.txt"
missing=""
for f in ./usr/bin/iris ./usr/libexec/iris/tablegen ./usr/libexec/iris/compositor ./usr/share/iris/iris.inc ./usr/share/iris/iris_internal.inc \
    ./usr/share/iris/tables/iris_bands.inc ./usr/share/man/man1/iris.1.gz ./usr/share/doc/iris/copyright; do
    grep -qx "$f" "$TMP/files.txt" || missing+=" $f"
done
check "its files are under /usr where make install puts them${missing:+ (missing:$missing)}" test -z "$missing"
L=$ROOT/build/deb/lintian.txt
tags=none
[ -f "$L" ] && tags=$(grep -c '^[EW]: ' "$L")
check "lintian: no error or warning ($tags: $(grep '^[EW]: ' "$L" 2>/dev/null | head -3 | tr '\n' ' '))" test "$tags" = 0

dpkg-deb -x "$deb" "$TMP/x"
mkdir -p "$TMP/ref" "$TMP/third" "$TMP/home"
cp "$(scene_path rainbow)" "$TMP/ref/scene.pov"
cp "$(scene_path rainbow)" "$TMP/third/scene.pov"
make -s -C "$ROOT" render SCENE="$TMP/ref/scene.pov" W=160 H=120 AA=0 OUT="$TMP/ref" TABLES= RAIN_OUT=0 >"$TMP/ref.log" 2>&1
cat >"$TMP/inner.sh" <<INNER
mount -t tmpfs none "$ROOT" || exit 9
export HOME="$TMP/home" PATH=/usr/bin:/bin
unset XDG_CACHE_HOME TABLES JOBS RAIN_OUT IRIS_HOME
cd "$TMP/third" && "$TMP/x/usr/bin/iris" +Iscene.pov +W160 +H120 >cli.log 2>&1; echo "rc \$?"
INNER
unshare -m bash "$TMP/inner.sh" >"$TMP/inner.log" 2>&1
check_log "$TMP/third/cli.log" "the unpacked package renders the scene with the checkout hidden" \
    bash -c "grep -qx 'rc 0' '$TMP/inner.log' && test -s '$TMP/third/scene.png'"
check "... with its shipped default tables (no tablegen ran)" bash -c "! grep -q tablegen '$TMP/third/cli.log'"
for f in scene.png scene.exr; do
    check "... and its $f equals make render's" bash -c "idiff -fail 0 -failpercent 0 '$TMP/third/$f' '$TMP/ref/$f' >/dev/null"
done
tap_status
