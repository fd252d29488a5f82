# scene_info.sh — sourced: what a scene pass recorded of its scene in DIR/iris_scene.txt
# (written by iris.inc's Iris_Sun and Iris_Water when Iris__Write_Info is set):
#   has_water DIR    exit 0 when the scene has Iris_Water with its reflection rainbow
#   sun_colour DIR   the sun's colour as R,G,B (1,1,1 when none was recorded)
#   sun_height DIR   the y of the direction to the sun (the cosine of its zenith angle)
#   scene_gamma DIR      the working space POV-Ray wrote the passes through (assumed_gamma;
#                        0 the sRGB curve), 1 when none was recorded (a scene without Iris_Sun)
#   scene_encoding DIR   the rain passes' encoding in it, F,REF_DEG,SIGN (the compositor's
#                        --pass-encoding), empty when none was recorded
#   scene_info_ok DIR    exit 0 when DIR/iris_scene.txt is missing or as iris.inc writes it:
#                        known lines, each with its count of numbers (sun: a colour >= 0 and
#                        a direction not 0), or none (a scene without Iris_Sun); a damaged
#                        one (garbage) is not read for a sun of 1
# scene_line DIR KEY FIELDS DEFAULT: fields FIELDS (e.g. "2 3 4") of the first line KEY,
# joined by commas, or DEFAULT when there is none.
scene_line() {
    local v=""
    [ -f "$1/iris_scene.txt" ] && v=$(awk -v key="$2" -v fields="$3" '$1 == key {
        n = split(fields, f, " "); for (i = 1; i <= n; i++) printf "%s%s", (i > 1 ? "," : ""), $f[i]; exit }' "$1/iris_scene.txt")
    echo "${v:-$4}"
}
has_water() { [ -f "$1/iris_scene.txt" ] && awk '$1 == "water" && $3 == 1 { w = 1 } END { exit !w }' "$1/iris_scene.txt"; }
sun_colour() { scene_line "$1" sun "2 3 4" 1,1,1; }
sun_height() { scene_line "$1" sun 6 ""; }
scene_gamma() { scene_line "$1" gamma 2 1; }
scene_encoding() { scene_line "$1" encoding "2 3 4" ""; }
scene_info_ok() {
    [ ! -e "$1/iris_scene.txt" ] || LC_ALL=C awk '
        function num(s) { return s ~ /^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/ }
        BEGIN { want["sun"] = 7; want["gamma"] = 2; want["encoding"] = 4; want["water"] = 3 }
        { if (!($1 in want) || NF != want[$1]) { bad = 1; exit }
          for (i = 2; i <= NF; i++) if (!num($i)) { bad = 1; exit }
          if ($1 == "sun" && ($2 < 0 || $3 < 0 || $4 < 0 || $5 * $5 + $6 * $6 + $7 * $7 == 0)) { bad = 1; exit } }
        END { exit bad }' "$1/iris_scene.txt"
}
