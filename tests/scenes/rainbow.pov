// rainbow.pov — the classic test scene (Iris' first default scene, the geometry the image
// checks are written for: tests/tools/bowcheck.c): a low sun behind the camera, a rain curtain
// over a meadow, primary and secondary bows with Alexander's dark band between them, and
// a mountain behind the camera's right shoulder whose shadow keeps the sun off the right
// part of the rain (no bow there). Rendered with the default geometric tables.
// Render: make render SCENE=tests/scenes/rainbow.pov
// Units: metres. +z is away from the sun, +y up.
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 5 }
#include "iris.inc"
// Declare=Test_Midpoint=1 (tests/render/rain_samples.sh): the midpoint rule in every container,
// as before each interval's integral: iris_internal.inc's container kind taken as "other".
#ifdef (Test_Midpoint) #if (Test_Midpoint)
  #macro Iris__Container_Kind(Iris__E, Iris__In, Iris__Lo, Iris__Hi) Iris__Container_Other #end
#end #end

#declare Eye = <0, 2, 0>;
Iris_Sun(<0, 0.3, -1>, 1)                    // elevation 16.7 deg, straight behind the camera
Iris_Camera(Eye, <0, 330, 1000>, 100)

// Rain curtain 400-800 m away, soft-edged and streaky (raingen's rain_curtain.df3).
Iris_Rain_Map(box { <-2200, 0, 400>, <2200, 900, 800> }, Eye, 0.0025, "rain_curtain.df3")

// The ridge that shades the right part of the curtain. It stands behind the camera,
// out of view; only its shadow shows, in the rain.
// A leaning cliff face: the shadow edge in the rain runs from about x = 180 m at the
// curtain's foot to 120 m at the height of the bow.
box { <0, -2000, -1300>, <6000, 2000, -1100> rotate 15 * z translate <330, 0, 0>
  pigment { Iris_Colour(rgb 0.2) } finish { Iris_Matte } }

// Meadow with a gentle swell, and the far hills.
plane { y, 0
  pigment { bozo turbulence 0.6 scale <40, 1, 12>
    color_map { [0 Iris_Colour(rgb <0.13, 0.22, 0.06>)] [1 Iris_Colour(rgb <0.22, 0.30, 0.09>)] } }
  finish { Iris_Matte } }
sphere { <-1400, -2600, 2600>, 2760 pigment { Iris_Colour(rgb <0.12, 0.2, 0.07>) } finish { Iris_Matte } }
sphere { <1800, -3000, 3200>, 3150 pigment { Iris_Colour(rgb <0.1, 0.17, 0.07>) } finish { Iris_Matte } }

// Grey rain-cloud sky darkening upwards: light from the sky is not sunlight, so it
// is an emission, not a reflectance.
sky_sphere {
  pigment {
    gradient y
    color_map {
      [0.0 Iris_Colour(rgb <0.22, 0.24, 0.28>)]
      [0.5 Iris_Colour(rgb <0.12, 0.13, 0.16>)]
      [1.0 Iris_Colour(rgb <0.07, 0.07, 0.09>)]
    }
  }
}
