// glory.pov — a glory and a Brocken spectre: an observer on a rocky ridge above a sea of
// fog, the sun low behind. The observer's shadow falls on the fog below and ahead,
// and around its head, at the antisolar point, stand the glory's coloured rings: light
// the cloud drops (10 um, scenes/glory.tables) send straight back, a wave effect of small
// drops that ray optics does not know. Its first red ring lies about 1.8 deg from the
// antisolar point; the fogbow, 38 deg out, lies outside this view.
// Render: make render SCENE=glory   (its tables take a few minutes once)
// Units: metres. +z is away from the sun, +y up.
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 5 ambient_light 0 }
// The fog is optically thick: its light comes from the top few metres, where the sunlight
// and the view both fade within about 11 m along a ray. iris.inc gives each ray through
// it as many media samples as its optical depth asks (Iris_Rain_Samples_Used), so the fog
// box ends 25 m below its top, deeper than any light comes from (0.3 % of it against a
// 150 m sea): a deeper box would cost samples and add nothing.
#include "iris.inc"

#declare Eye = <0, 17.9, 0>;                     // the observer's eyes, 10-18 m above the fog
#declare Sun = vrotate(-z, <14, 0, 0>);          // 14 deg high, straight behind
Iris_Sun(Sun, 3)
#declare Anti = -Sun;
Iris_Camera(Eye, Eye + 100 * vrotate(Anti, <-3, 0, 0>), 24)
// Sky light on the rocks (shadowless: it does not light the fog's drops).
light_source { <0, 1000, -300> color rgb <0.06, 0.07, 0.09> shadowless }

// The observer: seen by no camera ray (it stands just behind the camera) but casting its
// shadow into the fog, head, shoulders and raised arm.
union {
  sphere { <0, 1.72, 0>, 0.13 }
  cone { <0, 0.9, 0>, 0.22, <0, 1.5, 0>, 0.25 }
  cylinder { <0, 0, 0>, <0, 0.9, 0>, 0.18 }
  cylinder { <0.25, 1.45, 0>, <0.75, 2.1, 0>, 0.05 }
  translate Eye - <0, 1.72, 0> + 0.15 * Sun
  no_image no_reflection
  pigment { rgb 0.1 }
}
// The ridge the observer stands on: its crest at the observer's feet, a sheer rock face
// below, and a rougher crest running off to either side.
#declare Rock = texture {
  pigment { granite scale 3 color_map { [0 Iris_Colour(rgb <0.16, 0.14, 0.12>)] [1 Iris_Colour(rgb <0.26, 0.24, 0.21>)] } }
  normal { granite 0.4 scale 2 } finish { Iris_Matte } }
box { <-300, -80, -40>, <300, 16.18, 0> texture { Rock } }
#for (K, -6, 6)
  #if (K != 0 & K != 1 & K != -1)
    sphere { <K * 28, 16 - 3 * abs(K), 8 + 3 * abs(K)>, 12 + 2 * abs(K) scale <1, 0.8, 1> texture { Rock } }
  #end
#end
// The fog sea: its top 0-8 m above y = 0, billowing, dense below.
#declare Billows = function { pattern { bozo scale <120, 30, 120> turbulence 0.5 } }
#declare Fog = function(x, y, z) { max(0, min(1, (8 * Billows(x, 0, z) - y) / 6 + 1)) }
Iris_Rain_Fn(box { <-3000, -25, 5>, <3000, 8, 4000> }, Eye, 0.02, Fog)
// Far mountains above the fog, and the sky.
sphere { <-900, -2600, 6000>, 3000 pigment { Iris_Colour(rgb <0.09, 0.10, 0.12>) } finish { Iris_Matte } }
sky_sphere { pigment { gradient y color_map { [0.0 Iris_Colour(rgb <0.32, 0.40, 0.55>)] [0.5 Iris_Colour(rgb <0.12, 0.20, 0.40>)] } } }
