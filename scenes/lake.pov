// lake.pov — a rainbow over a lake: the bow in the calm water, at its true angle (the
// rain seen there is lit for the eye mirrored in the water), and the reflection rainbow
// (sunlight the lake reflects up lights the rain from below: a second bow centred as far
// above the horizon as the antisolar point is below it, crossing the first at the horizon).
// Render: make render SCENE=lake   (DECLARES=Declare=Eye_Height=60: from a high bank;
//         DECLARES=Declare=Lake=0: the same scene with a meadow for the lake)
// Units: metres. +z is away from the sun, +y up; the water at y = 0.
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 6 ambient_light 0 }
#include "functions.inc"   // f_noise3d, for the hills
#include "iris.inc"

#ifndef (Eye_Height) #declare Eye_Height = 2; #end
#ifndef (Lake) #declare Lake = 1; #end
Iris_Sun(<0, 0.36, -1>, 4)                        // elevation 19.8 deg, behind the camera
Iris_Camera(<0, Eye_Height, 0>, <0, Eye_Height + 80, 1000>, 110)
light_source { <0, 1000, -300> color rgb <0.08, 0.10, 0.15> shadowless }   // the blue sky

// The lake: from the shore at the camera's feet to 1.6 km out, 3 km wide.
#if (Lake) Iris_Water(0, box { <-1500, -5, 3>, <1500, 5, 1600> }) #end

// Rain over the far shore, hanging from a cloud base at 900 m (Iris_Eye: the camera's eye).
Iris_Rain_Map(box { <-2500, 0, 1600>, <2500, 900, 2000> }, Iris_Eye, 0.002, "rain_curtain.df3")

// The storm cloud over the rain and beyond, its flat base lit from below (an emission),
// its outline ragged with noise (as in rainbow.pov), clear sky over the lake.
#declare Storm = function(x, z) {
  pow(pow(abs(x) / 9000, 4) + pow(abs(z - 9500) / 8000, 4), 0.25)
  + 0.35 * (f_noise3d(x / 700, 0, z / 900) - 0.5) + 0.15 * (f_noise3d(x / 160, 0, z / 220) - 0.5)
}
#declare Cloud_Base = pigment { bozo turbulence 0.8 scale <500, 200, 300>
  color_map { [0.0 rgb <0.22, 0.23, 0.26>] [0.6 rgb <0.13, 0.14, 0.16>] [1.0 rgb <0.08, 0.085, 0.10>] } }
box { <-20000, 900, 1000>, <20000, 910, 30000>
  pigment { function { max(0, min(1, 1.15 - Storm(x, z))) }
    pigment_map { [0.00 rgbt <0.3, 0.32, 0.36, 1>] [0.10 rgbt <0.3, 0.32, 0.36, 1>]
                  [0.20 rgbt <0.26, 0.27, 0.30, 0>] [0.45 Cloud_Base] [1.00 Cloud_Base] } }
  finish { emission 1 diffuse 0 ambient 0 }
  hollow no_shadow }

// Meadow on the near shore and around the lake; low hills on the far shore.
#declare Grass = texture {
  pigment { bozo turbulence 0.6 scale <40, 1, 12> color_map { [0 rgb <0.12, 0.20, 0.06>] [1 rgb <0.20, 0.28, 0.08>] } }
  finish { diffuse 1 ambient 0 } }
plane { y, -0.2 texture { Grass } }
height_field {
  function 400, 200 { max(0, f_noise3d(x * 9, 0, y * 5) - 0.3) * min(1, (1 - y) * 6) }
  smooth scale <8000, 120, 2000> translate <-4000, -0.5, 1650>
  texture { Grass } }

sky_sphere { pigment { gradient y
  color_map { [0.0 rgb <1.20, 1.40, 1.70>] [0.25 rgb <0.60, 0.90, 1.50>] [1.0 rgb <0.30, 0.50, 1.05>] } } }
