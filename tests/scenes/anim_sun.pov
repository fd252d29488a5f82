// anim_sun.pov — the sun rises through an animation: its elevation is 10 deg + 10 deg x
// clock, due south (-z), over rain all around the eye; the camera looks north, level with
// the horizon. Declare=Calib=1 renders instead a sky whose colour codes each ray's angle
// from the zenith (red, degrees / 180) and its azimuth from north (green, (deg + 180) /
// 360), so a test reads every pixel's direction from POV-Ray itself (tests/render/animation.sh).
// Declare=Fail_Frame=N makes frame N's scene fail to parse; Declare=Fail_Once=1 makes
// each frame's scene pass fail the first time only (it leaves fail_once.txt behind).
#version 3.7;
global_settings { assumed_gamma 1 }
#include "iris.inc"

#declare Elevation = 10 + 10 * clock;
#declare Sun = vrotate(-z, <Elevation, 0, 0>);
Iris_Sun(Sun, 1)
#declare Eye = <0, 2, 0>;
camera { perspective location Eye look_at Eye + vrotate(z, <-27, 0, 0>) angle 40 right x * image_width / image_height up y }
#ifdef (Fail_Frame) #if (frame_number = Fail_Frame) #error "anim_sun.pov: frame set to fail" #end #end
#ifdef (Fail_Once)
  #if (Iris__Write_Info & !file_exists("fail_once.txt"))
    #fopen Mark "fail_once.txt" write #fclose Mark
    #error "anim_sun.pov: the first attempt fails"
  #end
#end
#ifdef (Calib)
  sky_sphere { pigment { average pigment_map {
    [1 function { min(0.9999999, acos(max(-1, min(1, y / sqrt(x * x + y * y + z * z)))) / pi) }
       color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]
    [1 function { min(0.9999999, (atan2(x, z) / pi + 1) / 2) } color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
    [1 rgb 0] } } }
#else
  Iris_Rain(difference { sphere { Eye, 600 } sphere { Eye, 200 } }, Eye, 0.002)
  background { rgb 0 }
#end
