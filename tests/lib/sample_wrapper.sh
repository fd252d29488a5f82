#!/bin/bash
# sample_wrapper.sh — rain appended to one of POV-Ray's sample scenes, the original
# included unedited: the wrapper tests/render/sample_scenes.sh renders and make bench times (the
# Cornell box). Source it; then: wrapper NAME FILE EYE LOOK SUN COLOUR SIZE [ABOVE] > rain_NAME.pov
# beside a copy of the sample's folder (ABOVE, optional: the rain only above that height). Declares: No_Rain (the original alone), Far_Sun
# (Iris_Sun 1e7 away), Bow_Sun (a sun putting the primary across the view), Calib=1..3
# (calibration renders: each ray's angle, the rain's mask).
# The wrapper's first line is the scene's own first #version directive (none if it has
# none): POV-Ray 3.7 warns of "other declarations preceding the first #version directive"
# when a scene's first token is not a #version (the wrapper's #include would be), and the
# scene's own #version then sets the version it is read at, as without the wrapper.
# scene_version FILE: that line, as the scene writes it (its comment dropped), or nothing.
scene_version() { sed -n 's|//.*||; /^[[:space:]]*#[[:space:]]*version\b/ { s/[[:space:]]*$//; p; q }' "$1"; }
# wrapper NAME FILE EYE LOOK SUN COLOUR SIZE [ABOVE]: the wrapper file, written beside the
# copy (FILE relative to EX, POV-Ray's sample scenes).
wrapper() {
    local above="" version
    [ -z "${8:-}" ] || above="  plane { -y, -($8) }  // above the scene's water, not seen through it"$'\n'
    version=$(scene_version "${EX:-/usr/share/doc/povray/examples}/$2")
    [ -z "$version" ] || echo "$version"
    cat <<EOF
// Rain appended to POV-Ray's $2, included unedited (the line above: its own #version).
#include "$(basename "$2")"
#ifndef (No_Rain)
#ifndef (Far_Sun) #declare Far_Sun = 0; #end
#include "iris.inc"
#declare S_Eye = $3;
#declare S_View = vnormalize($4 - S_Eye);
#declare S_Across = vnormalize(vcross(y, S_View));
#declare S_Size = $7;
#ifdef (Bow_Sun)
  // Iris_Bow_Sun: the antisolar point the primary's angle below the view, so the primary
  // crosses its centre (the field of view matters only to a camera looking up past it).
  Iris_Scene_Sun(S_Eye + S_Size * Iris_Bow_Sun(S_Eye, $4, 60), rgb 1, S_Eye)
#elseif (Far_Sun)
  // Iris' own sun, 1e7 away in the scene's sun's direction: what a sky object or a room
  // holding the scene's sun stands between.
  Iris_Sun($5 - S_Eye, 1)
#else
  Iris_Scene_Sun($5, $6, S_Eye)
#end
// Rain from 0.3 to 0.7 of the scene's size around the eye, on the view's left.
#declare S_Rain = intersection {
  difference { sphere { S_Eye, 0.7 * S_Size } sphere { S_Eye, 0.3 * S_Size } }
  plane { S_Across, 0 translate S_Eye }
$above}
#ifndef (Calib)
  Iris_Rain(S_Rain, (Far_Sun ? S_Eye : Iris_Eye), 0.6 / S_Size)  // Iris_Sun gives no eye
#elseif (Calib = 1)
  // Every ray's angle from the antisolar point / 180 deg, on a sphere round the eye,
  // encoded so that POV-Ray writes it linearly whatever the scene's assumed_gamma.
  #declare Ax = -Iris_Sun_Dir.x; #declare Ay = -Iris_Sun_Dir.y; #declare Az = -Iris_Sun_Dir.z;
  #declare Ex = S_Eye.x; #declare Ey = S_Eye.y; #declare Ez = S_Eye.z;
  #declare Alpha = function(x, y, z) { acos(max(-1, min(1, ((x - Ex) * Ax + (y - Ey) * Ay + (z - Ez) * Az) /
                     max(1e-30, sqrt((x - Ex) * (x - Ex) + (y - Ey) * (y - Ey) + (z - Ez) * (z - Ez)))))) / pi }
  #declare Gm = Iris_Working_Gamma;
  sphere { S_Eye, 1e-3 * S_Size hollow no_shadow
    pigment { function { select(Gm, 0, select(Alpha(x, y, z) - 0.0031308, 12.92 * Alpha(x, y, z),
                12.92 * Alpha(x, y, z), 1.055 * pow(Alpha(x, y, z), 1 / 2.4) - 0.055), pow(Alpha(x, y, z), 1 / max(Gm, 1e-6))) }
              color_map { [0 rgb 0] [1 rgb 1] } }
    finish { ambient 0 diffuse 0 emission 1 } }
#else
  // The rain's shape itself, white (Calib=2) or black (3): where they differ, the rain.
  object { S_Rain no_shadow pigment { rgb (Calib = 2 ? 1 : 0) } finish { ambient 0 diffuse 0 emission 1 } }
#end
#end
EOF
}
