// fogbow.pov — a fogbow: a low sun behind the camera lights a bank of fog whose droplets
// (20 um, scenes/fogbow.tables) are too small for a rainbow. Diffraction widens the bow
// to a broad white arc about 39 deg from the antisolar point, 2.5 deg inside where a
// rainbow would be, with a faint coloured supernumerary inside it.
// Render: make render SCENE=fogbow
// Units: metres. +z is away from the sun, +y up.
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 5 }
#include "iris.inc"

#declare Eye = <0, 2, 0>;
Iris_Sun(<0, 0.12, -1>, 1.6)                  // elevation 6.8 deg, straight behind the camera
Iris_Camera(Eye, <0, 260, 1000>, 100)

// The fog bank, 150-1500 m away, densest near the ground and thinning upwards, with
// slow billows. Sigma: the droplets' geometric cross-section per metre of fog.
#declare Fog_Billows = function { pattern { bozo scale <300, 120, 300> turbulence 0.4 } }
#declare Fog = function(x, y, z) { exp(-y / 350) * (0.55 + 0.45 * Fog_Billows(x, y, z)) }
Iris_Rain_Fn(box { <-3000, 0, 150>, <3000, 900, 1500> }, Eye, 0.002, Fog)

// Dark moorland under the fog and a ridge behind it.
plane { y, 0
  pigment { bozo turbulence 0.5 scale <30, 1, 10>
    color_map { [0 Iris_Colour(rgb <0.09, 0.10, 0.05>)] [1 Iris_Colour(rgb <0.15, 0.14, 0.07>)] } }
  finish { Iris_Matte } }
sphere { <0, -5400, 7000>, 5800 pigment { Iris_Colour(rgb <0.07, 0.09, 0.06>) } finish { Iris_Matte } }

// A pale overcast sky: emission, not a reflectance.
sky_sphere {
  pigment { gradient y
    color_map { [0.0 Iris_Colour(rgb <0.13, 0.14, 0.16>)] [0.6 Iris_Colour(rgb <0.07, 0.08, 0.10>)] } }
}
