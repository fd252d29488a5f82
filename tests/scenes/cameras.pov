// cameras.pov — rain all around the eye, seen through a camera statement of the scene's
// own instead of Iris_Camera: Declare=Cam=1 a fisheye, Cam=2 a rolled perspective camera
// looking past the antisolar point, Cam=3 a narrow rolled camera on the primary bow. Declare=Calib=1 renders, instead of the rain, a sky
// whose colour is each ray's angle from the antisolar point (degrees / 180), so a test
// can read every pixel's angle from POV-Ray itself (tests/fast_path.sh).
#version 3.7;
global_settings { assumed_gamma 1 }
#include "iris.inc"

#declare Eye = <0, 2, 0>;
#declare Sun = vnormalize(<0.2, 0.35, -1>);
Iris_Sun(Sun, 1)
#declare Anti = -Sun;
#ifndef (Cam) #declare Cam = 1; #end
#if (Cam = 1)
  camera { fisheye location Eye look_at Eye + Anti angle 120 right x * image_width / image_height up y }
#elseif (Cam = 2)
  camera { perspective location Eye look_at Eye + vaxis_rotate(Anti, x, -12) sky <0.45, 1, 0>
    angle 110 right x * image_width / image_height up y }
#else
  camera { perspective location Eye look_at Eye + vaxis_rotate(Anti, x, -42) sky <0.3, 1, 0>
    angle 16 right x * image_width / image_height up y }
#end
#ifdef (Calib)
  #declare Ax = Anti.x; #declare Ay = Anti.y; #declare Az = Anti.z;
  sky_sphere { pigment {
    function { min(0.9999999, acos(max(-1, min(1, (Ax * x + Ay * y + Az * z) / sqrt(x * x + y * y + z * z)))) / pi) }
    color_map { [0 rgb 0] [1 rgb 1] } } }
#else
  Iris_Rain(difference { sphere { Eye, 600 } sphere { Eye, 200 } }, Eye, 0.002)
  background { rgb 0 }
#end
