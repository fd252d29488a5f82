#!/bin/bash
# passdeps.sh — what a POV-Ray pass read, and whether its image is still up to date.
#
# A pass runs under strace (scripts/povray.sh with IRIS_TRACE), which lists every file
# POV-Ray opened — the scene, its includes at any depth, image maps, height fields, df3
# and #read files, fonts, povray.ini and .conf — wherever its path resolution (+L folders,
# names computed in macros) found them, and every path it tried and did not find. As
# gcc -MD does for make, that list becomes the pass's record, but by content:
#   record TRACE PASS START  PASS.deps: the SHA-256 of each file read (sha256sum -z lines;
#                            a file modified after START, the pass's start in epoch
#                            seconds, by its content or its inode's change time, gets no
#                            valid hash, so the pass renders again);
#                            PASS.absent: the paths tried and missing (NUL-separated) (one appearing is a
#                            file found earlier on the search path). PASS is pass_NAME in
#                            the pass folder, which is POV-Ray's working folder.
#   why PASS [SCENE_DIR]     prints why PASS.exr is out of date, in one line, or nothing
#                            (PASS.image: the SHA-256 of the image as POV-Ray wrote it, which
#                            render_pass.sh keeps with the record);
#                            paths below SCENE_DIR are shown relative to it.
# Paths through the pass folder's links (in/, see pov_scene.sh) are recorded as their
# targets; files in the pass folder itself (POV-Ray's outputs, its povray.ini probe) and
# the system's shared libraries and locales are not dependencies (the POV-Ray version is
# in the pass's key, PASS.key).
set -euo pipefail
die() { echo "passdeps: $*" >&2; exit 2; }
# The hash recorded for a file that changed or went away while its pass rendered.
printf -v unknown '%064d' 0

# The opens in an strace -xx log, "read|absent|written \x2f\x74..." per line; a call that
# another thread interrupted comes as "<unfinished ...>" and "<... openat resumed>".
opens() {
    LC_ALL=C awk '
    / <unfinished \.\.\.>$/ { line = $0; sub(/ <unfinished \.\.\.>$/, "", line); pending[$1] = line; next }
    /<\.\.\. (open|openat|creat) resumed>/ { line = $0; sub(/^.*resumed>/, "", line); $0 = pending[$1] line; delete pending[$1] }
    / (open|openat|creat)\(/ && match($0, /"(\\x[0-9a-f][0-9a-f])*"/) {
        path = substr($0, RSTART + 1, RLENGTH - 2); rest = substr($0, RSTART + RLENGTH)
        if (rest ~ /O_DIRECTORY/) next
        if ($0 ~ / creat\(/ || rest ~ /O_WRONLY|O_RDWR|O_CREAT/) how = "written"
        else if (rest ~ /= -1 ENOENT/) how = "absent"
        else if (rest ~ /= [0-9]+$/) how = "read"
        else next
        print how, path
    }' "$1"
}

# Not a dependency: the pass folder, the system's libraries, locales, kernel files.
system_file() {
    case "$1" in
    /proc/* | /sys/* | /dev/* | /etc/ld.so.* | /etc/localtime | /usr/lib/locale/* | /usr/share/locale/* | \
        */gconv/* | *.so | *.so.[0-9]*) return 0 ;;
    esac
    return 1
}

record() {
    [ $# -eq 3 ] || die "usage: passdeps.sh record TRACE PASS START"
    local trace=$1 pass=$2 start=$3 how raw p link rest
    # It runs once per pass, on the render's critical path: few processes (about 5 ms each).
    local work=$PWD
    [[ $pass != */* ]] || work=$(cd "${pass%/*}" && pwd)
    declare -A target=() seen=() written=()
    local names=(scene.pov dir povinc tables) targets=() k
    readarray -t targets < <(readlink -m -- "${names[@]/#/$work/in/}") # one line each, even if missing
    for k in "${!targets[@]}"; do target[${names[$k]}]=${targets[$k]}; done
    local reads=() absent=()
    while read -r how raw; do
        printf -v p '%b' "$raw"
        if [[ $p == in/* ]]; then # through a link of the pass folder: record its target
            rest=${p#in/} link=${rest%%/*}
            [ -n "${target[$link]:-}" ] || continue # not one of the links: in the pass folder
            p=${target[$link]}${rest#"$link"}
        elif [[ $p != /* ]] || [[ $p == "$work"/* ]]; then
            continue
        fi
        system_file "$p" && continue
        [ -n "${seen[$how $p]:-}" ] && continue
        seen[$how $p]=1
        case $how in
        read) reads+=("$p") ;;
        absent) absent+=("$p") ;;
        written) written[$p]=1 ;;
        esac
    done < <(opens "$trace")
    local files=()
    for p in "${reads[@]}"; do [ -n "${written[$p]:-}" ] || files+=("$p"); done
    # A file changed while POV-Ray ran may have been read in either version: its content
    # time, or its inode's change time, which no edit can set back (cp -p, touch -d keep
    # the old content time).
    local changed=()
    if [ ${#files[@]} -gt 0 ]; then
        readarray -d '' changed < <(find "${files[@]}" -maxdepth 0 \( -newermt "@$start" -o -newerct "@$start" \) -print0 2>/dev/null)
    fi
    declare -A late=()
    for p in "${changed[@]}"; do late[$p]=1; done
    # One sha256sum for all (each record is "hash  path\0"); a file changed or gone since
    # the pass began gets a hash of zeros instead.
    local hashed=() rec
    if [ ${#files[@]} -gt 0 ]; then
        readarray -d '' hashed < <(sha256sum -z -- "${files[@]}" 2>/dev/null)
    fi
    declare -A hash_of=()
    for rec in "${hashed[@]}"; do hash_of[${rec:66}]=${rec:0:64}; done
    for p in "${files[@]}"; do
        if [ -n "${late[$p]:-}" ] || [ -z "${hash_of[$p]:-}" ]; then
            printf '%s  %s\0' "$unknown" "$p"
        else
            printf '%s  %s\0' "${hash_of[$p]}" "$p"
        fi
    done >"$pass.deps.tmp"
    printf '%s\0' "${absent[@]}" >"$pass.absent.tmp"
    mv "$pass.deps.tmp" "$pass.deps"
    mv "$pass.absent.tmp" "$pass.absent"
}

why() {
    [ $# -ge 1 ] || die "usage: passdeps.sh why PASS [SCENE_DIR]"
    local pass=$1 dir=${2:-} p rec
    show() { if [ -n "$dir" ] && [[ $1 == "$dir"/* ]]; then echo "${1#"$dir"/}"; else echo "$1"; fi; }
    [ -f "$pass.exr" ] || { echo "not rendered yet"; return; }
    [ -f "$pass.deps" ] && [ -f "$pass.absent" ] && [ -f "$pass.key" ] && [ -f "$pass.image" ] ||
        { echo "no record of the files it read"; return; }
    # The image itself, as POV-Ray wrote it (a truncated or replaced one renders again).
    [ "$(sha256sum <"$pass.exr" | cut -c1-64)" = "$(cat "$pass.image")" ] ||
        { echo "its image is not the one POV-Ray wrote (truncated or changed)"; return; }
    if [ -f "$pass.key.new" ] && ! cmp -s "$pass.key" "$pass.key.new"; then
        # The key's lines are "what value"; name the first that differs.
        local what
        what=$(awk 'NR == FNR { old[FNR] = $0; next } $0 != old[FNR] { print $1; exit }' "$pass.key" "$pass.key.new")
        echo "${what:-options} changed"
        return
    fi
    while IFS= read -r -d '' p; do
        [ -n "$p" ] && [ -e "$p" ] && { echo "$(show "$p") now exists, ahead of the file it read on the search path"; return; }
    done <"$pass.absent"
    local recs=() names=()
    readarray -d '' recs <"$pass.deps"
    for rec in "${recs[@]}"; do names+=("${rec:66}"); done
    # Every pass reads its scene at least: an empty record is a lost one.
    [ ${#names[@]} -gt 0 ] || { echo "its record of the files it read is empty"; return; }
    # One sha256sum for all; only when that differs, the files one by one to name it.
    if sha256sum -z -- "${names[@]}" 2>/dev/null | cmp -s - "$pass.deps"; then return 0; fi
    for rec in "${recs[@]}"; do
        p=${rec:66}
        if [ ! -e "$p" ]; then echo "$(show "$p") is gone"; return; fi
        if [ "${rec:0:64}" = "$unknown" ]; then echo "$(show "$p") changed while it rendered"; return; fi
        [ "$(sha256sum -z -- "$p" 2>/dev/null | tr -d '\0')" = "$rec" ] || { echo "$(show "$p") changed"; return; }
    done
    echo "its record of the files it read is damaged"
}

case "${1:-}" in
record) shift; record "$@" ;;
why) shift; why "$@" ;;
*) die "usage: passdeps.sh record TRACE PASS START | why PASS [SCENE_DIR]" ;;
esac
