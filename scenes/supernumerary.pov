// supernumerary.pov — the top of a rainbow in a shower of small, uniform drops (0.2 mm,
// scenes/supernumerary.tables): pink and green supernumerary bands stacked inside the
// primary, Alexander's dark band, and the secondary above. Geometric optics has no
// supernumeraries; they are interference, and come from the Mie tables.
// Render: make render SCENE=supernumerary
// Units: metres. +z is away from the sun, +y up.
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 5 }
#include "iris.inc"

#declare Eye = <0, 2, 0>;
Iris_Sun(<0, 0.36, -1>, 1)                   // elevation 19.8 deg, straight behind the camera
// The bow's top is 42 - 20 = 22 deg up; a 50 deg lens frames both bows.
Iris_Camera(Eye, <0, 360, 1000>, 50)

// A sunlit shower 500-900 m away, soft-edged and streaky (raingen's rain_curtain.df3).
Iris_Rain_Map(box { <-1200, 0, 500>, <1200, 1200, 900> }, Eye, 0.0025, "rain_curtain.df3")

// Dark storm cloud behind the shower: emission, not a reflectance.
sky_sphere {
  pigment { gradient y
    color_map { [0.0 Iris_Colour(rgb <0.16, 0.17, 0.20>)] [0.4 Iris_Colour(rgb <0.08, 0.085, 0.10>)]
                [1.0 Iris_Colour(rgb <0.05, 0.05, 0.06>)] } }
}
// Far hills along the bottom edge.
sphere { <0, -3000, 5200>, 3250 pigment { Iris_Colour(rgb <0.08, 0.13, 0.06>) } finish { Iris_Matte } }
plane { y, 0 pigment { Iris_Colour(rgb <0.15, 0.22, 0.08>) } finish { Iris_Matte } }
