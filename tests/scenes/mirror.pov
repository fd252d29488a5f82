// mirror.pov — a thick rain curtain and a large vertical mirror beside the camera: the
// rain seen in the mirror is lit for the straight line from each drop to the camera, not
// for the reflected ray (a limit of Iris' rain, both modes), and one pixel's media samples
// then see many scattering angles. The compositor must say so (tests/render/fast_path.sh).
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 5 }
#include "iris.inc"

#declare Eye = <0, 2, 0>;
Iris_Sun(<0, 0.3, -1>, 1)
Iris_Camera(Eye, <0, 330, 1000>, 100)
Iris_Rain(box { <-2200, 0, 300>, <2200, 900, 1500> }, Eye, 0.002)
box { <-60, -10, 0>, <-59, 400, 3000> pigment { rgb 1 } finish { ambient 0 diffuse 0 reflection 1 } }
plane { y, 0 pigment { rgb 0.2 } finish { Iris_Matte } }
