// glory.pov (test) — cloud drops all around the eye (tests/scenes/glory.tables: 10 um
// drops, fine bins 168-180 deg), seen through a narrow camera on the antisolar point: the
// glory's rings. Declare=Calib=1 renders, instead of the cloud, a sky whose colour is each
// ray's angle from the antisolar point (degrees / 180), so a test reads every pixel's
// angle from POV-Ray itself (tests/render/glory_render.sh).
#version 3.7;
global_settings { assumed_gamma 1 }
#include "iris.inc"

#declare Eye = <0, 2, 0>;
#declare Sun = vnormalize(<0.1, 0.3, -1>);
Iris_Sun(Sun, 1)
#declare Anti = -Sun;
camera { perspective location Eye look_at Eye + Anti angle 14 right x * image_width / image_height up y }
#ifdef (Calib)
  #declare Ax = Anti.x; #declare Ay = Anti.y; #declare Az = Anti.z;
  sky_sphere { pigment {
    function { min(0.9999999, acos(max(-1, min(1, (Ax * x + Ay * y + Az * z) / sqrt(x * x + y * y + z * z)))) / pi) }
    color_map { [0 rgb 0] [1 rgb 1] } } }
#else
  Iris_Rain(difference { sphere { Eye, 600 } sphere { Eye, 200 } }, Eye, 0.002)
  background { rgb 0 }
#end
