# scene_info.sh — sourced: what a scene pass recorded of its scene in DIR/iris_scene.txt
# (written by iris.inc's Iris_Sun and Iris_Water when Iris__Write_Info is set):
#   has_water DIR    exit 0 when the scene has Iris_Water with its reflection rainbow
#   sun_colour DIR   the sun's colour as R,G,B (1,1,1 when none was recorded)
#   sun_height DIR   the y of the direction to the sun (the cosine of its zenith angle)
has_water() { [ -f "$1/iris_scene.txt" ] && awk '$1 == "water" && $3 == 1 { w = 1 } END { exit !w }' "$1/iris_scene.txt"; }
sun_colour() {
    local c=""
    [ -f "$1/iris_scene.txt" ] && c=$(awk '$1 == "sun" { printf "%s,%s,%s", $2, $3, $4; exit }' "$1/iris_scene.txt")
    echo "${c:-1,1,1}"
}
sun_height() { awk '$1 == "sun" { print $6; exit }' "$1/iris_scene.txt"; }
#   scene_gamma DIR      the working space POV-Ray wrote the passes through (assumed_gamma;
#                        0 the sRGB curve), 1 when none was recorded (a scene without Iris_Sun)
#   scene_encoding DIR   the rain passes' encoding in it, F,REF_DEG,SIGN (the compositor's
#                        --pass-encoding), empty when none was recorded
scene_gamma() {
    local g=""
    [ -f "$1/iris_scene.txt" ] && g=$(awk '$1 == "gamma" { print $2; exit }' "$1/iris_scene.txt")
    echo "${g:-1}"
}
scene_encoding() { [ -f "$1/iris_scene.txt" ] && awk '$1 == "encoding" { printf "%s,%s,%s", $2, $3, $4; exit }' "$1/iris_scene.txt"; }
