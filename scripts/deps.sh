#!/bin/sh
# deps.sh — checks that Iris' Debian packages are installed and installs what is missing.
# Run by `make test` and `make render`, so a fresh machine needs no other step.
# As root it runs `apt-get update` once and installs; otherwise it names what is missing.
# usage: deps.sh            what make render needs
#        deps.sh movie      that and ffmpeg (make movie)
#        deps.sh deb        that and dpkg-dev, fakeroot, lintian (make deb)
#        deps.sh test       that, ffmpeg, and Slurm, munge, ss and ps for the one-node cluster
#                           tests/render/farm.sh starts, POV-Ray's sample scenes (povray-examples,
#                           tests/render/sample_scenes.sh), make deb's and man (tests/cli/install.sh),
#                           jq (the tests read iris's JSON: --report, --plan-json);
#                           one apt-get update for all
PACKAGES="gcc g++ make pkg-config povray povray-includes openimageio-tools libopenimageio-dev gnuplot-nox clang valgrind time strace libssl-dev libcjson-dev libopenexr-dev libpng-dev"
case "${1:-}" in
"") ;;
movie) PACKAGES="$PACKAGES ffmpeg" ;;
deb) PACKAGES="$PACKAGES dpkg-dev fakeroot lintian" ;;
test) PACKAGES="$PACKAGES ffmpeg slurm-wlm munge iproute2 procps povray-examples dpkg-dev fakeroot lintian man-db util-linux jq" ;;
*) echo "deps.sh: unknown group '$1' (movie, deb, test)" >&2; exit 2 ;;
esac

missing=""
for p in $PACKAGES; do
    status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null)
    case "$status" in
    *" installed") ;;
    *) missing="$missing $p" ;;
    esac
done
[ -z "$missing" ] && exit 0

if [ "$(id -u)" -ne 0 ]; then
    echo "iris: missing Debian packages:$missing; run as root or: sudo apt-get install$missing" >&2
    exit 1
fi
echo "iris: installing$missing" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq >&2 || { echo "iris: apt-get update failed" >&2; exit 1; }
# shellcheck disable=SC2086
apt-get install -y -qq --no-install-recommends $missing >&2 ||
    { echo "iris: apt-get install$missing failed" >&2; exit 1; }
