// cameras.pov — rain all around the eye, seen through a camera statement of the scene's
// own instead of Iris_Camera: Declare=Cam=1 a fisheye, Cam=2 a rolled perspective camera
// looking past the antisolar point, Cam=3 a narrow rolled camera on the primary bow, Cam=4
// an upright perspective camera centred on the antisolar point (both bows whole), Cam=5
// the same rolled by Roll deg (30; the image turns clockwise by it), Cam=6 a narrow upright
// camera on the bows' top (Cam_Angle 24 deg wide, its centre Cam_Centre 46.5 deg above the
// antisolar point). Declare=Calib=1 renders, instead of the rain, a sky whose
// colour is each ray's angle from the antisolar point (degrees / 180), so a test can read
// every pixel's angle from POV-Ray itself (tests/render/fast_path.sh); Calib=2 adds its azimuth
// round the antisolar point in G (angle_sky.inc: 0 the bows' top). Declare=Pol_Clock=1
// declares Iris_Polarizer = clock * 90. Declare=Sun_Elev=E puts the sun E deg high;
// Declare=Sunlight=K makes it K times natural sunlight (Iris_Sunlight).
#version 3.7;
global_settings { assumed_gamma 1 }
#include "iris.inc"

#declare Eye = <0, 2, 0>;
// Declare=Sun_Elev=E: the sun E deg above the horizon, ahead and a little to the right
#ifdef (Sun_Elev)
  #declare Sun = cos(radians(Sun_Elev)) * vnormalize(<0.2, 0, -1>) + sin(radians(Sun_Elev)) * y;
#else
  #declare Sun = vnormalize(<0.2, 0.35, -1>);
#end
#ifdef (Sunlight) Iris_Sun(Sun, Sunlight * Iris_Sunlight(Sun)) #else Iris_Sun(Sun, 1) #end
#declare Anti = -Sun;
#ifndef (Cam) #declare Cam = 1; #end
#if (Cam = 1)
  camera { fisheye location Eye look_at Eye + Anti angle 120 right x * image_width / image_height up y }
#elseif (Cam = 2)
  camera { perspective location Eye look_at Eye + vaxis_rotate(Anti, x, -12) sky <0.45, 1, 0>
    angle 110 right x * image_width / image_height up y }
#elseif (Cam = 3)
  camera { perspective location Eye look_at Eye + vaxis_rotate(Anti, x, -42) sky <0.3, 1, 0>
    angle 16 right x * image_width / image_height up y }
#else
  // looking along D, its image's right R and up U (left-handed: R = U x D), the camera
  // turned counter-clockwise by Roll, so that the scene turns clockwise in the image
  #ifndef (Roll) #declare Roll = 30; #end
  #declare Cam_U0 = vnormalize(y - vdot(y, Anti) * Anti);
  #ifndef (Cam_Angle) #declare Cam_Angle = 24; #end
  #ifndef (Cam_Centre) #declare Cam_Centre = 46.5; #end
  #declare Cam_D = (Cam = 6 ? vnormalize(cos(radians(Cam_Centre)) * Anti + sin(radians(Cam_Centre)) * Cam_U0) : Anti);
  #declare Cam_U1 = vnormalize(y - vdot(y, Cam_D) * Cam_D);
  #declare Cam_R1 = vcross(Cam_U1, Cam_D);
  #declare Cam_A = (Cam = 5 ? radians(Roll) : 0);
  camera { perspective location Eye direction Cam_D
    right (cos(Cam_A) * Cam_R1 + sin(Cam_A) * Cam_U1) * image_width / image_height
    up -sin(Cam_A) * Cam_R1 + cos(Cam_A) * Cam_U1
    angle (Cam = 6 ? Cam_Angle : 120) }
#end
#ifdef (Calib) #if (Calib = 2)
  #include "angle_sky.inc"
  Angle_Sky(Anti, true)
#else
  #declare Ax = Anti.x; #declare Ay = Anti.y; #declare Az = Anti.z;
  sky_sphere { pigment {
    function { min(0.9999999, acos(max(-1, min(1, (Ax * x + Ay * y + Az * z) / sqrt(x * x + y * y + z * z)))) / pi) }
    color_map { [0 rgb 0] [1 rgb 1] } } }
#end #else
  // Declare=Pol_Clock=1: the scene turns a polarizer with the clock (0 to 90 deg)
  #ifdef (Pol_Clock) #declare Iris_Polarizer = clock * 90; #end
  Iris_Rain(difference { sphere { Eye, 600 } sphere { Eye, 200 } }, Eye, 0.002)
  background { rgb 0 }
#end
