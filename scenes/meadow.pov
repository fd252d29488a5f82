// meadow.pov — a rain-free scene of ordinary colours for the colour round trip: rendered
// spectrally and composited it must look as it does in plain RGB POV-Ray.
// Render: make render SCENE=scenes/meadow.pov      Plain: povray +L povinc +L build/tables
#version 3.7;
global_settings { assumed_gamma 1 }
#include "iris.inc"

#declare Eye = <0, 1.6, -6>;
Iris_Sun(<-0.6, 0.8, -0.7>, 1)
Iris_Camera(Eye, <0, 0.8, 0>, 60)

#macro Card(C, P)
  box { <-0.45, 0, -0.05>, <0.45, 0.9, 0.05> translate P
    pigment { Iris_Colour(C) } finish { Iris_Matte } }
#end

plane { y, 0 pigment { checker Iris_Colour(rgb <0.30, 0.42, 0.16>) Iris_Colour(rgb <0.24, 0.36, 0.12>) scale 2 }
  finish { Iris_Matte } }
// A row of colour cards: greys, then the colours of a meadow, a barn and a sky.
Card(rgb 0.9, <-3, 0, 2>)
Card(rgb 0.5, <-2, 0, 2>)
Card(rgb 0.18, <-1, 0, 2>)
Card(rgb <0.55, 0.12, 0.08>, <0, 0, 2>)
Card(rgb <0.85, 0.65, 0.20>, <1, 0, 2>)
Card(rgb <0.20, 0.45, 0.70>, <2, 0, 2>)
Card(rgb <0.45, 0.25, 0.55>, <3, 0, 2>)
sphere { <-1.5, 0.6, 0>, 0.6 pigment { Iris_Colour(rgb <0.8, 0.3, 0.3>) } finish { Iris_Matte } }
sphere { <0, 0.6, -0.5>, 0.6 pigment { Iris_Colour(rgb <0.3, 0.7, 0.35>) } finish { Iris_Matte } }
sphere { <1.5, 0.6, 0>, 0.6 pigment { Iris_Colour(rgb <0.25, 0.35, 0.85>) } finish { Iris_Matte } }
sky_sphere {
  pigment { gradient y color_map { [0 Iris_Colour(rgb <0.75, 0.85, 1.0>)] [1 Iris_Colour(rgb <0.25, 0.45, 0.85>)] } }
}
