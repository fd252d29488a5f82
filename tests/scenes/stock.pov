// stock.pov — a scene made the way POV-Ray users make theirs, with stock materials and no
// Iris wrappers: T_Stone8 (stones.inc), Jade (textures.inc), a wood pigment with a
// color_map, an image_map PNG beside the scene (stock_texture.png, made by the test), a
// glass sphere and a chrome one (reflection, refraction), an emissive lamp, a puff of
// scattering media, ground fog, radiosity, colors.inc names, a warm Iris_Sun and a bluish
// fill light. The sun, camera, rain curtain and ridge are the default scene's, so its bow
// checks apply. Declare=Stock_No_Rain=1 leaves the rain out, Stock_No_Radiosity=1 the
// radiosity, Stock_No_Fog=1 the ground fog (tests/render/any_scene.sh).
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 6
  #ifndef (Stock_No_Radiosity)
    radiosity { pretrace_start 0.08 pretrace_end 0.04 count 30 nearest_count 5 error_bound 1.8 recursion_limit 1 }
  #end
}
#include "colors.inc"
#include "textures.inc"
#include "stones.inc"
#include "glass.inc"
#include "metals.inc"
#include "iris.inc"

#declare Eye = <0, 2, 0>;
Iris_Sun(<0, 0.3, -1>, rgb <1, 0.8, 0.55>)
Iris_Camera(Eye, <0, 330, 1000>, 100)
light_source { <-30, 40, -20> color rgb <0.12, 0.16, 0.3> shadowless }

#ifndef (Stock_No_Rain)
  Iris_Rain_Map(box { <-2200, 0, 400>, <2200, 900, 800> }, Eye, 0.0025, "rain_curtain.df3")
#end
// The default scene's ridge, out of view behind the camera: its shadow in the rain.
box { <0, -2000, -1300>, <6000, 2000, -1100> rotate 15 * z translate <330, 0, 0> texture { T_Stone8 } }

plane { y, 0 pigment { SeaGreen * 0.5 } finish { diffuse 0.8 } }
sphere { <-3.2, 0.7, 5>, 0.7 texture { Jade } }
box { <-2, 0, 4.5>, <-0.8, 1.2, 5.7> texture { T_Stone8 } }
cylinder { <0.2, 0, 5>, <0.2, 1.5, 5>, 0.5
  pigment { wood turbulence 0.1 scale 0.15 color_map { [0 rgb <0.55, 0.33, 0.14>] [0.7 rgb <0.4, 0.2, 0.08>] [1 rgb <0.3, 0.15, 0.05>] } }
  finish { specular 0.2 } }
box { <1.2, 0, 4.6>, <2.4, 1.2, 4.8> pigment { image_map { png "stock_texture.png" } scale 1.2 translate <1.2, 0, 0> } }
sphere { <3.4, 0.6, 5>, 0.6 texture { T_Glass3 } interior { I_Glass } }
sphere { <-1.2, 0.4, 3.5>, 0.4 texture { T_Chrome_3C } }
sphere { <1.5, 0.3, 3>, 0.15 pigment { Orange } finish { emission 2 diffuse 0 } }
sphere { 0, 0.5 hollow pigment { rgbt 1 }
  interior { media { scattering { 1, rgb 0.8 } density { spherical color_map { [0 rgb 0] [1 rgb 1] } scale 0.5 } } }
  translate <-0.3, 0.5, 3.5> }
#ifndef (Stock_No_Fog)
  fog { fog_type 2 distance 400 color rgb <0.6, 0.65, 0.7> fog_offset 0 fog_alt 3 }
#end
sky_sphere { pigment { gradient y color_map { [0 SkyBlue * 0.5] [1 MidnightBlue * 0.4] } } }
