# scene_key.sh — sourced: how Iris names a scene wherever it is given from.
#   full_path PATH   its full path, through the folder's real (physical) location
#   scene_key PATH   the name its renders and table sets are kept under: its file name
#                    made safe for make and POV-Ray (letters, digits, . _ -) and a hash of
#                    its full path, so two scenes of the same name never share them
full_path() { printf '%s/%s\n' "$(cd -P -- "$(dirname -- "$1")" && pwd)" "$(basename -- "$1")"; }
scene_key() {
    local safe full
    full=$(full_path "$1")
    safe=$(basename -- "$full" .pov)
    safe=$(printf '%s' "$safe" | LC_ALL=C tr -c 'A-Za-z0-9._-' '_')
    case "$safe" in [-.]*) safe=_$safe ;; esac
    printf '%s-%s\n' "$safe" "$(printf '%s' "$full" | sha256sum | cut -c1-12)"
}
