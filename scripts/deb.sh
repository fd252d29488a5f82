#!/bin/sh
# deb.sh — make deb: Iris as a Debian package, build/iris_VERSION_ARCH.deb.
#
# Built apart (build/deb/build) with Debian's hardening flags (dpkg-buildflags), its
# programs stripped before they make the default table set, so the set's key is theirs and
# the installed iris uses it as shipped; installed with DESTDIR into a staging tree under
# /usr; its shared-library dependencies from dpkg-shlibdeps, with the programs iris runs
# (povray, strace) beside them; built by dpkg-deb with root as owner; checked by lintian,
# whose report is build/deb/lintian.txt.
# usage: VERSION=0.9.0 scripts/deb.sh          (make deb)
set -eu
cd "$(dirname "$0")/.."
root=$(pwd)
version=${VERSION:?VERSION is not set: run make deb}
arch=$(dpkg --print-architecture)
work=$root/build/deb
build=build/deb/build
stage=$work/stage
deb=$root/build/iris_${version}_${arch}.deb
# the maintainer: DEBFULLNAME and DEBEMAIL, as Debian's tools take them
maint="${DEBFULLNAME:-Iris Maintainers} <${DEBEMAIL:-iris@example.org}>"
mkdir -p "$work"

CFLAGS="$(dpkg-buildflags --get CFLAGS | sed 's/ -g / /; s/^-g //') $(dpkg-buildflags --get CPPFLAGS)"
CXXFLAGS="$(dpkg-buildflags --get CXXFLAGS | sed 's/ -g / /; s/^-g //') $(dpkg-buildflags --get CPPFLAGS)"
LDFLAGS=$(dpkg-buildflags --get LDFLAGS)
export CFLAGS CXXFLAGS LDFLAGS
make --no-print-directory BUILD=$build all "$root/$build/bin/iris" >"$work/build.log" 2>&1 ||
    { echo "deb.sh: the build failed (build/deb/build.log)" >&2; exit 1; }
# the plugin first: iris and the compositor, made after it, stay newer (make relinks none)
for p in iris_image_io.so iris tablegen raingen compositor iris_exec; do
    strip --strip-unneeded --remove-section=.comment --remove-section=.note "$root/$build/bin/$p"
done
rm -rf "$stage"
# make install makes the default table set with these (stripped) programs, then installs
make --no-print-directory BUILD=$build DESTDIR="$stage" PREFIX=/usr install >>"$work/build.log" 2>&1 ||
    { echo "deb.sh: make install failed (build/deb/build.log)" >&2; exit 1; }

doc=$stage/usr/share/doc/iris
cat > "$doc/copyright" <<COPY
Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/
Upstream-Name: iris
Source: the Iris project's repository

Files: *
Copyright: 2026 the Iris authors
License: MIT
 Permission is hereby granted, free of charge, to any person obtaining a copy of this
 software and associated documentation files (the "Software"), to deal in the Software
 without restriction, including without limitation the rights to use, copy, modify, merge,
 publish, distribute, sublicense, and/or sell copies of the Software, and to permit persons
 to whom the Software is furnished to do so, subject to the following conditions:
 .
 The above copyright notice and this permission notice shall be included in all copies or
 substantial portions of the Software.
 .
 THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR IMPLIED.

Files: data/*
Copyright: CIE (colour-matching functions, D65), ASTM (G173), NREL (SPECTRL2), the
 authors of the absorption cross-sections named in data/README.md
License: public-data
 Published reference data, copied unchanged with their sources in
 /usr/share/doc/iris/README.md and /usr/share/iris/data/README.md.
COPY
date=$(git log -1 --format=%aD 2>/dev/null || date -R)
printf 'iris (%s) unstable; urgency=medium\n\n  * Release %s.\n\n -- %s  %s\n' \
    "$version" "$version" "$maint" "$date" | gzip -9n > "$doc/changelog.gz"
gzip -9n "$doc/README.md" "$doc"/docs/*.md # Debian's documentation, compressed

# the libraries the programs link (dpkg-shlibdeps reads a debian/control: a minimal one)
sd=$work/shlibs
rm -rf "$sd" && mkdir -p "$sd/debian"
printf 'Source: iris\n\nPackage: iris\nArchitecture: any\n' > "$sd/debian/control"
shlibs=$(cd "$sd" && dpkg-shlibdeps -O -e"$stage/usr/bin/iris" \
    -e"$stage/usr/libexec/iris/tablegen" -e"$stage/usr/libexec/iris/raingen" \
    -e"$stage/usr/libexec/iris/compositor" -e"$stage/usr/libexec/iris/iris_exec" \
    -e"$stage/usr/libexec/iris/iris_image_io.so" 2>"$work/shlibdeps.log" | sed -n 's/^shlibs:Depends=//p')
[ -n "$shlibs" ] || { echo "deb.sh: dpkg-shlibdeps found no libraries (build/deb/shlibdeps.log)" >&2; exit 1; }

mkdir -p "$stage/DEBIAN"
size=$(du -sk --exclude=DEBIAN "$stage" | cut -f1)
cat > "$stage/DEBIAN/control" <<CTRL
Package: iris
Version: $version
Architecture: $arch
Maintainer: $maint
Installed-Size: $size
Depends: $shlibs, povray (>= 1:3.7), povray-includes, strace
Suggests: ffmpeg, slurm-client
Section: graphics
Priority: optional
Description: physically based spectral rainbows for POV-Ray scenes
 iris renders any POV-Ray scene as povray does, with rain whose light is
 computed spectrally from the optics of real drops: the primary and secondary
 bows, supernumeraries, fogbows, glories and coronas, from tables of the
 droplets' phase functions (geometric, Airy and Mie optics, flattened drops,
 size distributions, the sun's disc and natural sunlight), composited into
 sRGB PNG and linear EXR images.
CTRL
find "$stage" -type d -exec chmod 755 {} +
dpkg-deb --root-owner-group -Zxz --build "$stage" "$deb" >/dev/null
if command -v lintian >/dev/null 2>&1; then
    lintian --info "$deb" > "$work/lintian.txt" 2>&1 || true
    echo "deb.sh: lintian: $(grep -c '^[EW]:' "$work/lintian.txt") errors and warnings (build/deb/lintian.txt)"
fi
echo "deb.sh: wrote $deb"
