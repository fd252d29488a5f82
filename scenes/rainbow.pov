// rainbow.pov — Iris' default scene: a rainbow day. A low sun behind the camera lights
// rolling meadows; a storm cloud stands over them, and rain hangs from its base in
// soft-edged shafts, slanted by the wind; the bows stand in the rain against the dark
// cloud, brighter rain inside the primary, Alexander's dark band, and clear sky beyond
// the storm. A cliff behind the camera's right shoulder keeps the sun off the right part
// of the rain: no bow there.
// Render: make render                 (640x480; W=1280 H=720 for docs/rainbow.png)
// Tables: rainbow.tables beside it — Marshall-Palmer drops at 5 mm/h, the sun's disc.
// Units: metres. +z is away from the sun, +y up.
//
// Brightness, in one scale: the sun of strength 4 lights a white surface facing it with 4.
// It stands 16.7 deg high, so sunlit meadow of albedo 0.16-0.24 shows 0.19-0.28, with the
// sky light; the storm cloud's base, lit only by the ground and the sky below it, a half to
// a third of that (0.08-0.2); the clear sky several times brighter near the horizon.
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 5 ambient_light 0 }
#include "functions.inc"   // f_noise3d, for the hills
#include "iris.inc"

#declare Eye = <0, 2, 0>;
Iris_Sun(<0, 0.3, -1>, 4)                    // elevation 16.7 deg, straight behind the camera
Iris_Camera(Eye, <0, 330, 1000>, 100)
// Sky light: the blue sky above and behind the camera, on everything (shadowless).
light_source { <0, 1000, -300> color rgb <0.08, 0.10, 0.15> shadowless }

// Rain from the cloud base (950 m) down, 400-800 m away: raingen's curtain, streaks of
// heavier rain with soft edges, thinning towards the curtain's ends, so the bows stand in
// shafts hanging from the cloud.
Iris_Rain_Map(box { <-2200, 0, 400>, <2200, 950, 800> }, Eye, 0.0025, "rain_curtain.df3")

// The storm cloud: its dark base over the rain and far beyond, lit only by the sky and
// the ground below it (an emission), a ragged front edge; no_shadow, so that the sun,
// low behind the camera, still reaches the rain beneath its front.
box { <-3800, 950, 380>, <2900, 2600, 14000>
  pigment { bozo turbulence 0.8 scale <500, 200, 300>
    color_map { [0.0 rgb <0.20, 0.21, 0.24>] [0.6 rgb <0.12, 0.13, 0.15>] [1.0 rgb <0.08, 0.085, 0.10>] } }
  finish { emission 1 diffuse 0 ambient 0 }
  no_shadow }

// The cliff that shades the right part of the rain. It stands behind the camera, out of
// view; only its shadow shows, in the rain: from about x = 180 m at the rain's foot to
// 120 m at the height of the bow.
box { <0, -2000, -1300>, <6000, 2000, -1100> rotate 15 * z translate <330, 0, 0>
  pigment { rgb 0.2 } }

// Meadows: a flat field in front, then rolling hills (a height field of two noise
// octaves) from 120 m on, in front of the rain and under it.
#declare Grass = texture {
  pigment { bozo turbulence 0.6 scale <40, 1, 12>
    color_map { [0 rgb <0.12, 0.20, 0.06>] [1 rgb <0.20, 0.28, 0.08>] } }
  finish { diffuse 1 ambient 0 } }
plane { y, 0 texture { Grass } }
height_field {
  // rising from the field at its near edge (z = 0 is the function's y = 1; a height field
  // has no side walls)
  function 400, 400 { (0.65 * f_noise3d(x * 7, 0, y * 5) + 0.35 * f_noise3d(x * 23, 0, y * 17)) * min(1, (1 - y) * 4) }
  smooth
  scale <9000, 110, 3000> translate <-4500, -8, 120>
  texture { Grass }
}

// Clear sky beyond the storm: pale at the horizon, deeper blue above.
sky_sphere {
  pigment { gradient y
    color_map { [0.0 rgb <1.20, 1.40, 1.70>] [0.25 rgb <0.60, 0.90, 1.50>] [1.0 rgb <0.30, 0.50, 1.05>] } }
}
