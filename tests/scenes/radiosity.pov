// radiosity.pov — a small radiosity scene with rain on the view's left only, for
// tests/render/radiosity.sh: the right third of the view sees no rain.
#version 3.7;
global_settings {
  assumed_gamma 1
  radiosity { pretrace_start 0.08 pretrace_end 0.02 count 60 nearest_count 5 error_bound 0.6 recursion_limit 2 }
}
#include "iris.inc"
#declare Eye = <0, 1.5, -6>;
camera { location Eye look_at <0, 1.5, 0> angle 60 }
Iris_Sun(<0.4, 0.5, -1>, 1)
Iris_Rain(box { <-40, 0, 20>, <-2, 30, 40> }, Eye, 0.05)
plane { y, 0 pigment { rgb <0.5, 0.45, 0.3> } finish { diffuse 0.8 ambient 0 } }
#for (I, 0, 4)
  box { <-1, 0, -1>, <1, 1.5 + I / 2, 1> rotate 30 * I * y translate <3 * I - 6, 0, 6>
        pigment { rgb <0.9, 0.3 + I / 8, 0.2> } finish { diffuse 0.8 ambient 0 } }
#end
sky_sphere { pigment { rgb <0.4, 0.55, 0.85> } }
