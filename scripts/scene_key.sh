# scene_key.sh — sourced: scene_key PATH prints the name Iris keeps a scene's renders and
# table sets under: its file name made safe for make and POV-Ray (letters, digits, . _ -)
# and a hash of its full path, so two scenes of the same name never share them.
scene_key() {
    local safe
    safe=$(basename -- "$1" .pov)
    safe=$(printf '%s' "$safe" | LC_ALL=C tr -c 'A-Za-z0-9._-' '_')
    case "$safe" in [-.]*) safe=_$safe ;; esac
    printf '%s-%s\n' "$safe" "$(printf '%s' "$1" | sha256sum | cut -c1-12)"
}
