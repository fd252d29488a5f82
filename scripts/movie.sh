#!/bin/bash
# movie.sh — an animation's frames (OUT/NAMEnn.png, POV-Ray's names: the number DIGITS
# wide) encoded by Debian's ffmpeg as OUT/NAME.mp4: H.264, yuv420p (what common players and browsers open), FPS frames
# per second; an odd width or height is padded by one black pixel (4:2:0 needs even
# sizes). Written under a temporary name and renamed when ffmpeg succeeds.
# usage: movie.sh FOLDER NAME FIRST LAST FPS DIGITS
set -euo pipefail
die() { echo "movie: $*" >&2; exit 2; }
[ $# -eq 6 ] || die "usage: movie.sh FOLDER NAME FIRST LAST FPS DIGITS"
dir=$1 name=$2 first=$3 last=$4 fps=$5 digits=$6
command -v ffmpeg >/dev/null || die "ffmpeg is not installed (Debian: apt-get install ffmpeg)"
for ((f = first; f <= last; f++)); do
    [ -f "$(printf "%s/%s%0${digits}d.png" "$dir" "$name" "$f")" ] || die "frame $f is missing in $dir: render it first"
done
tmp="$dir/.$name.mp4.tmp$$.mp4"
trap 'rm -f "$tmp"' EXIT
if ! ffmpeg -nostdin -loglevel error -y -framerate "$fps" -start_number "$first" -i "$dir/${name}%0${digits}d.png" \
    -frames:v $((last - first + 1)) -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -c:v libx264 -pix_fmt yuv420p \
    -movflags +faststart "$tmp" 2>"$dir/.movie.err"; then
    die "ffmpeg failed: $(head -1 "$dir/.movie.err")"
fi
rm -f "$dir/.movie.err"
mv "$tmp" "$dir/$name.mp4"
echo "movie: wrote $dir/$name.mp4 ($((last - first + 1)) frames at $fps fps)"
