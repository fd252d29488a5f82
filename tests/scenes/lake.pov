// lake.pov (tests) — still water to the horizon and rain in a shell around the eye (400 m
// deep in every direction above it, thin enough that it hardly shadows itself), under a sun
// 19.8 deg high, seen through a 150 deg fisheye looking away from the sun: the bow in the water,
// the reflection rainbow, and the calibration renders that give each pixel its angle:
//   Declare=Calib=1  every ray sees a sky coding its angle from the antisolar point
//                    (R = deg / 180), rays reflected by the water (a mirror) after it
//   Declare=Calib=4  1 on the water's pixels, 0 elsewhere
//   Declare=Calib=2  direct rays see a sky coding their angle from the mirrored antisolar
//                    point (R = deg / 180, G = azimuth around it from up, (deg + 180) / 360)
//   Declare=Calib=3  direct rays: angle from the antisolar point, as Calib=2
// Declare=Eye_Height=H (2 or 60 m); Declare=Wrong_Eye=1 gives the rain an eye 10 m off.
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 5 }
#include "iris.inc"

#ifndef (Eye_Height) #declare Eye_Height = 2; #end
#ifndef (Calib) #declare Calib = 0; #end
#declare Sun = vnormalize(<0, 0.36, -1>);
#declare Eye = <0, Eye_Height, 0>;
Iris_Sun(Sun, 1)
#declare Iris_Camera_Pos = Eye;
camera { fisheye location Eye look_at Eye + z angle 150 right x up y }

#include "angle_sky.inc"

#if (Calib = 0)
  Iris_Water(0, box { <-1e5, -10, -1e5>, <1e5, 10, 1e5> })
  #ifdef (Wrong_Eye) #declare Rain_Eye = Eye + <10, 0, 0>; #else #declare Rain_Eye = Iris_Eye; #end
  // above the eye only, so that no rain stands between the eye and the water
  Iris_Rain(intersection { difference { sphere { Eye, 600 } sphere { Eye, 200 } } plane { -y, -Eye_Height } }, Rain_Eye, 3e-5)
  background { rgb 0 }
#elseif (Calib = 1)
  plane { y, 0 pigment { rgb 0 } finish { ambient 0 diffuse 0 reflection 1 } }
  Angle_Sky(-Sun, false)
#elseif (Calib = 4)
  plane { y, 0 pigment { rgb 1 } finish { ambient 0 diffuse 0 emission 1 } }
  background { rgb 0 }
#else
  plane { y, 0 pigment { rgb 0 } finish { ambient 0 diffuse 0 } }
  #if (Calib = 2) Angle_Sky(<-Sun.x, Sun.y, -Sun.z>, true) #else Angle_Sky(-Sun, true) #end
#end
