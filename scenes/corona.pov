// corona.pov — a corona: the sun seen through a thin sheet of altocumulus whose drops are
// small and alike (10 um, scenes/corona.tables). Diffraction round each drop spreads the
// sunlight into a bright aureole and coloured rings, red outside blue, the first red ring
// about 3 deg from the sun's centre. The sun's disc is drawn at its true size (0.53 deg)
// and radiance, so it burns out: the exposure is set for the rings.
// Render: make render SCENE=corona EV=-4   (its tables take a few minutes once)
// Units: metres, +y up.
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 5 ambient_light 0 }
#include "iris.inc"

#declare Eye = <0, 2, 0>;
#declare Sun = vrotate(-z, <32, 0, 0>);         // 32 deg high
#declare Sun_Strength = 3;
Iris_Sun(Sun, Sun_Strength)
Iris_Camera(Eye, Eye + 100 * Sun, 24)

// The sun's disc, 0.53 deg across: its radiance is the sun's irradiance over its solid
// angle (a white Iris_Matte card facing the sun shows Sun_Strength, so the irradiance is
// pi Sun_Strength in these units), beyond the cloud, which dims it.
#declare Sun_Radius_Rad = radians(0.53 / 2);
#declare Sun_Distance = 1e6;
sphere { Eye + Sun_Distance * Sun, Sun_Distance * tan(Sun_Radius_Rad)
  pigment { rgb 1 } finish { ambient 0 diffuse 0 emission pi * Sun_Strength / (pi * Sun_Radius_Rad * Sun_Radius_Rad) }
  no_shadow hollow }
// The altocumulus sheet, 3000-3250 m up: thin (optical depth 0.2-0.6), in rolls and
// thinner gaps, so the corona shows through it whole.
#declare Rolls = function { pattern { bozo scale <900, 200, 300> turbulence 0.6 } }
#declare Sheet = function(x, y, z) { 0.35 + 0.65 * Rolls(x, y, z) }
Iris_Rain_Fn(box { <-20000, 3000, -20000>, <20000, 3250, 20000> }, Eye, 0.0012, Sheet)
// The blue sky above it.
sky_sphere { pigment { gradient y color_map { [0.0 Iris_Colour(rgb <0.35, 0.45, 0.62>)] [0.6 Iris_Colour(rgb <0.10, 0.20, 0.45>)] } } }
