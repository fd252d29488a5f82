// warm_sun.pov — a coloured sun lights a white card and a rain curtain: away from the
// bows the rain's light must have the card's colour (tests/render/any_scene.sh). Declare=Sun_Elev=E
// puts the sun E deg high; Declare=Sunlight=K makes it K times natural sunlight
// (Iris_Sunlight: tests/render/sunlight.sh).
#version 3.7;
global_settings { assumed_gamma 1 }
#include "transforms.inc"
#include "iris.inc"

#declare Eye = <0, 2, 0>;
#ifdef (Sun_Elev) #declare Sun = <0, tan(radians(Sun_Elev)), -1>; #else #declare Sun = <0, 0.3, -1>; #end
#ifdef (Sunlight)
  Iris_Sun(Sun, Sunlight * Iris_Sunlight(Sun))
#else
  #ifndef (White_Sun) Iris_Sun(Sun, rgb <1, 0.8, 0.55>) #else Iris_Sun(Sun, 1) #end
#end
Iris_Camera(Eye, <0, 330, 1000>, 100)
Iris_Rain(box { <-2200, 0, 400>, <2200, 900, 800> }, Eye, 0.0025)
// The card faces the sun, low on the left, in front of the rain.
box { <-0.5, -0.5, 0>, <0.5, 0.5, 0.02> pigment { rgb 1 } finish { Iris_Matte }
  Reorient_Trans(-z, vnormalize(Sun)) translate <-2.2, 1.6, 4> }
background { rgb 0 }
