// Persistence of Vision Ray Tracer Include File
// File: iris.inc
// Vers: 3.7
// Desc: Iris — physically based spectral rainbows in any POV-Ray scene: sun, rain media.
// Auth: the Iris project
//
// The scene renders as written, in RGB, with every POV-Ray feature; only the light the
// rain scatters is spectral. scripts/render.sh (make render) renders the scene file in
// passes, each told what it is by Declare=Iris_Pass_Kind=K on the command line:
//   0 scene   the scene as written; the rain only dims what lies behind it (extinction)
//   1 grey    the scene, plus the rain's in-scattered light S of a grey sun of 1 encoded
//             as S, S*u, S*u^2 (u: the scattering angle, see Iris_Alpha_Ref_Deg) times
//             Iris_Grey_Gain: the compositor applies each band's phase function per pixel
//   2 bands   the scene, plus the rain's light in bands Iris_Pass .. + Iris_Pass_Bands - 1
//             (one per channel) times Iris_Band_Rain_Gain: the reference mode (MODE=bands)
// The compositor takes each rain pass minus a scene pass sampled the same way, so only
// the rain's light is left, and adds it, weighted by the CIE matching functions and the
// sun's spectrum, to the scene pass. Without Iris_Pass_Kind (a plain povray run) the scene
// renders as a preview: the rain's light in the three bands weighing most in sRGB.
// Every number about bands, droplets and the passes' encoding comes from tablegen's
// iris_bands.inc (in build/tables/), never from this file.
//
// Usage — any scene; add the sun and the rain:
//
//   #version 3.7;
//   global_settings { assumed_gamma 1 }
//   #include "iris.inc"
//   #declare Eye = <0, 2, 0>;
//   camera { location Eye look_at <0, 60, 500> angle 95 }  // any camera, at Eye
//   Iris_Sun(<0.3, 0.3, -1>, 1)                          // direction TO the sun, strength or colour
//   Iris_Rain_Map(box { <-1500, 0, 300>, <1500, 600, 600> }, Eye, 0.001, "rain_curtain.df3")
//   plane { y, 0 pigment { rgb <0.25, 0.35, 0.12> } }   // anything POV-Ray renders
//   sky_sphere { pigment { rgb <0.35, 0.5, 0.8> } }
//
// Then: make render SCENE=/path/to/your.pov   (or scripts/render.sh your.pov)
// For real drop sizes (fog, supernumerary bows), put your.tables beside your.pov with the
// tablegen options, e.g. "--model mie --sizes gamma --radius 20 --width 0.02": make render
// builds that table set for it. The macros below read whichever set they are given.
//
// Macros (all lengths in scene units, angles in degrees):
//   Iris_Camera(Location, Look_At, Angle)   perspective camera; declares Iris_Camera_Pos
//                                           (optional: any camera statement works). With
//                                           Declare=Iris_Write_View=1 it records the view
//                                           for the image tests: call Iris_Sun before it
//   Iris_Sun(Direction, Strength)           the parallel sun; Direction points to the sun;
//                                           Strength a number or a colour (rgb <1, 0.8, 0.55>)
//   Iris_Colour(C)                          C itself (kept for older scenes)
//   Iris_Rain(Shape, Camera_Pos, Sigma)     fill Shape with rain: Sigma = the drops' geometric
//                                           cross-section per unit volume (1/unit)
//   Iris_Rain_Map(Shape, Camera_Pos, Sigma, Df3)   same, density from a df3 over Shape's box
//   Iris_Rain_Fn(Shape, Camera_Pos, Sigma, Fn)     same, density Fn(x,y,z) in 0..1 (world)
//   Iris_Water(Height, Region)              still water at y = Height inside Region: the bow
//                                           seen in it, the reflection rainbow (call it
//                                           after Iris_Sun, before the rain macros)
// Camera_Pos is where the camera is: the rain's scattering angle is measured from it.
// Iris_Eye as Camera_Pos means Iris_Camera's location; another point is warned of.
// Settings (declare before including to change):
//   Iris_Rain_Samples       media samples per ray through rain, fixed, the same in every pass (6);
//                           more for optically thick rain (one per extinction length or so)
//   Iris_Sun_Samples        points at which the sunlight's way through the rain to each media
//                           sample is sampled, for its transmittance (8; see "the sunlight's
//                           way" below); 0: POV-Ray's own shadow rays through the rain (slow)
//   Iris_Rain_Shadows       the rain shadows the scene's lights (true); with Iris_Sun_Samples
//                           > 0 only where the rain is not lit: the scene pass (render.sh's
//                           base pass sets it false, to match the rain passes)
//   Iris_Reflection_Rainbow the sunlight Iris_Water reflects lights the rain (true)
//
// Physics: in-scattered radiance is sigma_s * p(theta, lambda) * sun, theta the angle
// between the sunlight and the direction to the camera; sigma_s = Sigma * Qsca and the
// extinction Sigma * Qext (a separate absorption medium), with tablegen's efficiencies:
// 1 in geometric optics, about 2 for wave-optics tables (Mie, Airy), whose phase function
// then holds the forward diffraction peak as well. The rain is lit by the Iris sun alone
// (a light_group of its own), so other lights of the scene light the scene, not the rain.
// Rain the sun cannot reach (shadow of terrain or cloud) gets no sunlight and so no bow:
// POV-Ray traces shadow rays from every media sample. The rain dims the sunlight on its
// way to each sample by exp(-Sigma * Qext * the rain along the way), sampled at
// Iris_Sun_Samples points; the rain itself then casts no shadow wherever it is lit (the
// preview and the rain passes), so a preview's ground under the rain lacks the rain's
// shadow, which make render's scene pass has.

#ifndef (Iris_Inc_Temp)
#declare Iris_Inc_Temp = version;
#version 3.7;

#include "iris_bands.inc"

// The table format this file reads (tablegen's IRIS_TABLE_FORMAT): tables written by an
// older or newer tablegen are refused rather than misread.
#declare Iris__Table_Format = 4;
#ifndef (Iris_Table_Format)
  #error "iris.inc: iris_bands.inc has no Iris_Table_Format: tables from an old tablegen, run make tables"
#end
#if (Iris_Table_Format != Iris__Table_Format)
  #error concat("iris.inc: tables are format ", str(Iris_Table_Format, 0, 0), " but this iris.inc reads format ",
                str(Iris__Table_Format, 0, 0), ": run make tables")
#end

#ifndef (Iris_Rain_Samples) #declare Iris_Rain_Samples = 6; #end
#ifndef (Iris_Sun_Samples) #declare Iris_Sun_Samples = 8; #end
#ifndef (Iris_Rain_Shadows) #declare Iris_Rain_Shadows = true; #end
// POV-Ray stops with "internal nesting limit" somewhere between 256 and 400 intervals.
#if (Iris_Rain_Samples < 1 | Iris_Rain_Samples > 256 | Iris_Rain_Samples != int(Iris_Rain_Samples))
  #error concat("iris.inc: Iris_Rain_Samples=", str(Iris_Rain_Samples, 0, -1), " is not a whole number 1..256")
#end
#if (Iris_Sun_Samples < 0 | Iris_Sun_Samples != int(Iris_Sun_Samples))
  #error concat("iris.inc: Iris_Sun_Samples=", str(Iris_Sun_Samples, 0, -1), " is not a whole number >= 0")
#end
#ifndef (Iris_Rain_Only) #declare Iris_Rain_Only = false; #end
#ifndef (Iris_Reflection_Rainbow) #declare Iris_Reflection_Rainbow = true; #end
// Iris_Light: which light lights the rain in this pass, 0 the sun, 1 the sunlight the
// water reflects onto it (Iris_Water): a grey pass keeps one angle per pixel, and POV-Ray
// lights overlapping media with one object's lights, so each light has passes of its own
// (a preview shows the sun's light only).
#ifndef (Iris_Light) #declare Iris_Light = 0; #end
// Iris_Eye: pass it as a rain macro's Camera_Pos for "the camera's location" (Iris_Camera's).
#declare Iris_Eye = <-1.5e30, 2.5e30, -3.5e30>;
// Media are sampled at fixed points, never adaptively: a rain pass is recovered as its
// difference from the scene pass, so both must put their samples at the same points
// whatever light the rain adds. Fixed samples do that: POV-Ray's method 2, one sample at
// the middle of each of Iris_Rain_Samples equal intervals of a ray's way through the
// rain, each dimmed by the rain before it. Its default, method 3, puts 3 trapezoids of 6
// samples' ends over the whole way: where the light a drop sends falls off along the ray
// (the sunlight and the view both dimmed deeper in), the trapezoids overshoot, by 28 % on
// the default scene's rain, 52 % on the fogbow's and 3.2x on the glory's fog sea, against
// 200 samples; at 6 midpoints the same rains come out 1.6 % and 5.2 % low (the glory's
// scene takes 24), for fewer density evaluations.
#macro Iris__Media_Sampling()
  method 2 intervals Iris_Rain_Samples samples 1 jitter 0
#end
#declare Iris_Sun_Distance = 1e7;

// ---- which pass this render is ------------------------------------------------------
#declare Iris_Kind_Preview = -1;
#declare Iris_Kind_Scene = 0;
#declare Iris_Kind_Grey = 1;
#declare Iris_Kind_Bands = 2;
#ifndef (Iris_Pass_Kind)
  #ifdef (Iris_Pass) #declare Iris_Pass_Kind = Iris_Kind_Bands;
  #else #declare Iris_Pass_Kind = Iris_Kind_Preview;
  #end
#end
#if (Iris_Pass_Kind != Iris_Kind_Preview & Iris_Pass_Kind != Iris_Kind_Scene &
     Iris_Pass_Kind != Iris_Kind_Grey & Iris_Pass_Kind != Iris_Kind_Bands)
  #error concat("iris.inc: Iris_Pass_Kind=", str(Iris_Pass_Kind, 0, -1), " is not 0 (scene), 1 (grey) or 2 (bands)")
#end
#declare Iris_Channel_Band = array[3];
#if (Iris_Pass_Kind = Iris_Kind_Bands)
  #ifndef (Iris_Pass) #error "iris.inc: a bands pass (Iris_Pass_Kind=2) needs Declare=Iris_Pass=K" #end
  #ifndef (Iris_Pass_Bands) #declare Iris_Pass_Bands = 3; #end
  #if (Iris_Pass < 0 | Iris_Pass >= Iris_Band_Count | Iris_Pass != int(Iris_Pass))
    #error concat("iris.inc: Iris_Pass=", str(Iris_Pass, 0, -1), " is not a band index 0..",
                  str(Iris_Band_Count - 1, 0, 0))
  #end
  #if (Iris_Pass_Bands < 1 | Iris_Pass_Bands > 3)
    #error "iris.inc: Iris_Pass_Bands must be 1, 2 or 3"
  #end
  #for (Iris_C, 0, 2)
    // Channels past the pass's last band repeat it; the compositor ignores them.
    #declare Iris_Channel_Band[Iris_C] = min(Iris_Pass + min(Iris_C, Iris_Pass_Bands - 1), Iris_Band_Count - 1);
  #end
#else
  #for (Iris_C, 0, 2)
    #declare Iris_Channel_Band[Iris_C] = Iris_Preview_Band[Iris_C];
  #end
#end
// Iris_Write_Info: this pass records the sun (iris_scene.txt) and, with Iris_Camera,
// the view (iris_view.txt) in its folder; render.sh asks one pass for it.
#ifndef (Iris_Write_Info) #declare Iris_Write_Info = false; #end

// C: any colour expression, returned as it is (scenes written for the spectral surface
// passes of earlier Iris versions keep working). Iris_Rain_Only blacks them out.
#macro Iris_Colour(C)
  #local Cc = color C;
  #if (Iris_Rain_Only) rgbft <0, 0, 0, Cc.filter, Cc.transmit> #else Cc #end
#end

// A Lambertian finish whose radiance is reflectance * sun, as Iris' media assume.
#declare Iris_Matte = finish { ambient 0 emission 0 diffuse 1 specular 0 }

// ---- camera and sun ------------------------------------------------------------------
// Angle: horizontal field of view, degrees. With Declare=Iris_Write_View=1 the view is
// written to iris_view.txt (used by the image tests to map pixels to angles).
#macro Iris_Camera(Location, Look_At, Angle)
  #declare Iris_Camera_Pos = Location;
  #declare Iris_Camera_Look_At = Look_At;
  #declare Iris_Camera_Angle = Angle;
  #ifdef (Iris_Write_View) #if (Iris_Write_Info) Iris__Write_View() #end #end
  camera {
    perspective
    location Location
    right x * image_width / image_height
    up y
    angle Angle
    look_at Look_At
  }
#end

// Direction: towards the sun (any length). Strength: the sun's irradiance in POV-Ray units
// (1 lights a white Iris_Matte surface facing the sun to 1), a number or a colour: the
// surfaces see that RGB colour, the rain that colour's spectrum (the compositor upsamples
// it with tablegen's bases, times the illuminant).
#macro Iris_Sun(Direction, Strength)
  #ifdef (Iris_Sun_Dir)
    #error "iris.inc: Iris_Sun is called twice: Iris' rain is lit by one sun"
  #end
  #declare Iris_Sun_Dir = vnormalize(Direction);
  #local Cs = color Strength; // a number becomes grey; filter and transmit are dropped
  #declare Iris_Sun_Colour = rgb <Cs.red, Cs.green, Cs.blue>;
  light_source {
    Iris_Sun_Dir * Iris_Sun_Distance
    color Iris_Sun_Colour
    parallel
    point_at <0, 0, 0>
  }
  #if (Iris_Write_Info)
    #local Sc = Iris_Sun_Colour;
    #fopen Iris__Info "iris_scene.txt" write
    #write (Iris__Info, "sun ", str(Sc.red, 0, 9), " ", str(Sc.green, 0, 9), " ", str(Sc.blue, 0, 9), " ",
            vstr(3, Iris_Sun_Dir, " ", 0, 12), "\n")
    #fclose Iris__Info
  #end
#end

#macro Iris__Write_View()
  #ifndef (Iris_Sun_Dir) #error "iris.inc: call Iris_Sun before Iris_Camera to write the view" #end
  #fopen Iris__View "iris_view.txt" write
  #write (Iris__View, "width ", str(image_width, 0, 0), "\nheight ", str(image_height, 0, 0),
          "\nlocation ", vstr(3, Iris_Camera_Pos, " ", 0, 9),
          "\nlook_at ", vstr(3, Iris_Camera_Look_At, " ", 0, 9),
          "\nangle ", str(Iris_Camera_Angle, 0, 9),
          "\nsun ", vstr(3, Iris_Sun_Dir, " ", 0, 12), "\n")
  #fclose Iris__View
#end

// ---- water ---------------------------------------------------------------------------
// Iris_Water(Height, Region): still water, its surface at y = Height inside Region (any
// object reaching above and below Height: a box, a cylinder, a prism for a lake's shore).
// Call it after Iris_Sun and before the rain macros. The water mirrors the scene with
// POV-Ray's Fresnel reflection (ior Iris_Water_Ior), and for the rain:
//   - the rain seen in the water is lit for the eye mirrored in the water plane: the bow
//     in the water stands at its true angle (a second copy of the rain, seen only in
//     reflections, while the first is seen only directly);
//   - the sunlight the water reflects lights the rain from below (the reflection rainbow,
//     centred as far above the horizon as the antisolar point is below it), with the
//     water's reflectance at the sun's incidence; where the rain's ray back towards the
//     water meets the surface inside Region. Declare Iris_Reflection_Rainbow = false
//     before including iris.inc to leave it out.
// Not handled: curved or tilted mirrors, refraction through glass, several cameras; the
// reflected sunlight is not shadowed on its way (a cliff's shadow on the water).
#declare Iris__Water_Body = rgb <0.015, 0.025, 0.03>;
#macro Iris_Water(Height, Region)
  #ifndef (Iris_Sun_Dir) #error "iris.inc: call Iris_Sun before Iris_Water" #end
  #ifdef (Iris_Water_Height) #error "iris.inc: Iris_Water is called twice: Iris takes one water plane" #end
  #ifdef (Iris__Rain_Called)
    #error "iris.inc: call Iris_Water before the rain macros: the rain is lit for the water"
  #end
  #if (Iris_Sun_Dir.y <= 0) #error "iris.inc: Iris_Water needs the sun above the horizon" #end
  #declare Iris_Water_Height = Height;
  #declare Iris_Water_Region = object { Region };
  intersection {
    plane { y, Height }
    object { Region }
    texture {
      pigment { Iris__Water_Body }
      finish { ambient 0 emission 0 diffuse 1 specular 0 reflection { 0, 1 fresnel on } conserve_energy }
    }
    interior { ior Iris_Water_Ior }
  }
  #if (Iris_Write_Info)
    #fopen Iris__Info "iris_scene.txt" append
    #write (Iris__Info, "water ", str(Height, 0, 9), " ", str(Iris_Reflection_Rainbow, 0, 0), "\n")
    #fclose Iris__Info
  #end
#end

// ---- rain ----------------------------------------------------------------------------
// Every media sample of the rain evaluates its densities, and the sunlight's way to it
// (Iris__Sun_T) evaluates the rain's density at Iris_Sun_Samples more points. So the
// densities are built from POV-Ray's own patterns where they can be, not from function
// VM code: the angle from a spherical warp, the rain map from density_file.

// Iris__Light_Frame(L, Cx, Cy, Cz): a transform putting pattern space's +y along L (towards
// the light) and its origin at the camera, so that a spherical warp's latitude value is
// 1 - theta / 180 deg = alpha / 180 deg (theta: the angle between the light and the
// direction to the camera).
#macro Iris__Light_Frame(L, Cx, Cy, Cz)
  #local S = vnormalize(L);
  #local U = vnormalize(vcross(S, (abs(S.y) < 0.9 ? y : x)));
  #local V = vcross(U, S);
  matrix <U.x, U.y, U.z, S.x, S.y, S.z, V.x, V.y, V.z, Cx, Cy, Cz>
#end

// Phase function of band K as a pattern function of the df3 x coordinate.
#macro Iris__Phase_Pattern(K)
  function { pattern { density_file df3 Iris_Band_Df3[K] interpolate 1 } }
#end

// The in-scattering medium of a rain pass (or the preview): density Rain times the pass's
// angular encoding. Light arrives along -sun and leaves towards the camera.
#macro Iris__Scattering(L, Cx, Cy, Cz, Sigma, Rain, Mask, Sun, Gains)
  // alpha / 180 deg, from 0 at the antisolar point to 1 at the sun (a value of 1 would
  // wrap to 0: only the one ray straight at the sun's centre)
  #local Alpha_W = function { pattern { gradient y warp { spherical } Iris__Light_Frame(L, Cx, Cy, Cz) } }
  media {
    Iris__Media_Sampling()
    #if (Iris_Pass_Kind = Iris_Kind_Grey)
      // Channels S, S u, S u^2 with u = alpha / 180 deg - Ref: "average" of three entries
      // weighted x3; u itself is the warp's pattern value, mapped linearly.
      #local Ref = Iris_Alpha_Ref_Deg / 180;
      scattering { 1, rgb Sigma * Iris_Grey_Gain extinction 0 }
      density {
        average
        density_map {
          [1 function { 0 } color_map { [0 rgb <3, 0, 0>] [1 rgb <3, 0, 0>] }]
          [1 gradient y color_map { [0 rgb <0, -3 * Ref, 0>] [1 rgb <0, 3 * (1 - Ref), 0>] }
             warp { spherical } Iris__Light_Frame(L, Cx, Cy, Cz)]
          [1 function { pow(Alpha_W(x, y, z) - Ref, 2) } color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
        }
      }
    #else
      // One band per channel: "average" of three channel-coloured densities (each
      // weighted x3) gives density (p0, p1, p2) / S_Max per channel.
      // df3 voxel v holds theta in [v, v+1) voxels; interpolate 1 puts voxel v's value at
      // x = v / N, so theta (rad) maps to x = theta / (N * voxel) - 0.5 / N, clamped to the
      // table (trilinear lookups wrap round at its last voxel).
      #local N = Iris_Phase_Df3_Voxels;
      #local Per_W = 180 / (N * Iris_Phase_Deg_Per_Voxel);
      #local Half = 0.5 / N;
      #local X_Max = (N - 1) / N;
      #local Theta_X = function(x, y, z) { max(0, min(X_Max, (1 - Alpha_W(x, y, z)) * Per_W - Half)) }
      #local K0 = Iris_Channel_Band[0]; #local K1 = Iris_Channel_Band[1]; #local K2 = Iris_Channel_Band[2];
      #local P0 = Iris__Phase_Pattern(K0);
      #local P1 = Iris__Phase_Pattern(K1);
      #local P2 = Iris__Phase_Pattern(K2);
      #local S0 = Iris_Band_Phase_Scale_Pov[K0] * Iris_Band_Qsca[K0];
      #local S1 = Iris_Band_Phase_Scale_Pov[K1] * Iris_Band_Qsca[K1];
      #local S2 = Iris_Band_Phase_Scale_Pov[K2] * Iris_Band_Qsca[K2];
      #local S_Max = max(S0, max(S1, S2));
      #if (Iris_Pass_Kind = Iris_Kind_Bands)
        #local Gain = <Iris_Band_Rain_Gain[K0], Iris_Band_Rain_Gain[K1], Iris_Band_Rain_Gain[K2]> * Gains;
      #else
        #local Gain = Gains;
      #end
      scattering { 1, rgb Sigma * S_Max * Gain extinction 0 }
      density {
        average
        density_map {
          [1 function { P0(Theta_X(x, y, z), 0.5, 0.5) } color_map { [0 rgb 0] [1 rgb <3 * S0 / S_Max, 0, 0>] }]
          [1 function { P1(Theta_X(x, y, z), 0.5, 0.5) } color_map { [0 rgb 0] [1 rgb <0, 3 * S1 / S_Max, 0>] }]
          [1 function { P2(Theta_X(x, y, z), 0.5, 0.5) } color_map { [0 rgb 0] [1 rgb <0, 0, 3 * S2 / S_Max>] }]
        }
      }
    #end
    density { Rain }
    density { Mask }
    density { Sun }
  }
#end

// One copy of the rain, seen from one eye, with its extinction Ext and, when Lit, the
// light of this pass scattered: L towards the light, Light_Pos where the parallel light
// stands (its shadow rays test what lies between; POV-Ray lights no media with a
// shadowless light), Colour, Gains (per channel; a bands pass' band gains multiply them),
// Mask (a density: where that light reaches), Sun (a density: the light's transmittance
// through the rain). Casts: whether it dims the shadow rays of its own light and the
// scene's; Seen: 0 by every ray, 1 by camera rays only, 2 in reflections only. One container
// holds all the media a ray meets there: POV-Ray lights a ray's media with the lights of
// the object the ray leaves, so overlapping copies lit by different lights cannot work.
#macro Iris__Rain_Copy(Shape, Eye, Lit, L, Light_Pos, Colour, Gains, Sigma, Rain, Mask, Sun, Ext, Casts, Seen)
  #local Cx = Eye.x; #local Cy = Eye.y; #local Cz = Eye.z;
  #local Copy = object {
    Shape
    hollow
    pigment { rgbt 1 }
    interior {
      #if (Lit) Iris__Scattering(L, Cx, Cy, Cz, Sigma, Rain, Mask, Sun, Gains) #end
      media { Ext }
    }
    #if (Seen = 1) no_reflection #end
    #if (Seen = 2) no_image #end
    #if (!Casts) no_shadow #end
  }
  #if (Lit)
    // The rain is lit by its own light, no other light of the scene; objects outside the
    // group still cast their shadows on it.
    light_group {
      light_source { Light_Pos color Colour parallel point_at Light_Pos - vnormalize(L) }
      object { Copy }
      global_lights off
    }
  #else
    object { Copy }
  #end
#end

// The water's unpolarized reflectance for sunlight in band K (tablegen's table, at the
// sun's incidence on the level water).
#macro Iris__Water_R(K)
  #local I = degrees(acos(min(1, max(0, Iris_Sun_Dir.y)))) * Iris_Water_R_Steps / 90;
  #local J = min(Iris_Water_R_Steps - 1, floor(I));
  (Iris_Band_Water_R[K][J] + (I - J) * (Iris_Band_Water_R[K][J + 1] - Iris_Band_Water_R[K][J]))
#end

// The sunlight's way through the rain. POV-Ray would dim the light reaching a media
// sample by tracing a shadow ray through the rain and integrating every medium of its
// container along it at Iris_Rain_Samples points, the scattering medium's density
// included: three quarters of a rain pass (measured on the default scene), and its few
// samples dim the sunlight there by 5 % too much. So the rain is no_shadow wherever it is
// lit, other objects still shadow it, and each sample's density carries the transmittance
// instead: exp(-K * the density's integral along L), by the midpoint rule at
// Iris_Sun_Samples points from the sample to where the ray leaves the box Lo..Hi. At 8
// points the default scene's rain light is within 0.06 % of 64 points' (median; 0.2 % at
// the 99th percentile), and the transmittance within 2 % at any point of its curtain
// (tests/sun_transmittance.sh); a hollow or curved rain's edges cost up to half a step's
// depth each. Rain_F: the density in 0..1, zero outside the rain; L: unit vector towards
// the light; K: extinction per unit length at density 1. Returns a function of x, y, z.
#macro Iris__Sun_T(Lo, Hi, L, K, Rain_F)
  #local N = Iris_Sun_Samples;
  #local Lx = L.x; #local Ly = L.y; #local Lz = L.z;
  // The box's face the ray leaves by, per axis, and 1 / L along it (no face where L is
  // across that axis).
  #local Ax = (Lx > 0 ? Hi.x : Lo.x); #local Ay = (Ly > 0 ? Hi.y : Lo.y); #local Az = (Lz > 0 ? Hi.z : Lo.z);
  #local Ix = 0; #local Iy = 0; #local Iz = 0;
  #if (Lx != 0) #local Ix = 1 / Lx; #end
  #if (Ly != 0) #local Iy = 1 / Ly; #end
  #if (Lz != 0) #local Iz = 1 / Lz; #end
  #local Far = 1e30;
  #local Exit = function(x, y, z) {
    max(0, min(select(Ix, (Ax - x) * Ix, Far, (Ax - x) * Ix),
           min(select(Iy, (Ay - y) * Iy, Far, (Ay - y) * Iy), select(Iz, (Az - z) * Iz, Far, (Az - z) * Iz)))) }
  #local Along = function(x, y, z, D) {
    exp(-K * D / N * (0
      #for (I, 0, N - 1)
        + Rain_F(x + (I + 0.5) / N * D * Lx, y + (I + 0.5) / N * D * Ly, z + (I + 0.5) / N * D * Lz)
      #end
    )) }
  function { Along(x, y, z, Exit(x, y, z)) }
#end

// Rain: a density block (the drops' density in 0..1 over world space). The rain is drawn
// as copies, each lit by one light and seen from one eye: with Iris_Water, the rain seen
// in the water is lit for the eye mirrored in it, and the sunlight the water reflects up
// lights the rain too (the reflection rainbow), as two more copies.
#macro Iris__Rain(Shape, Camera_Pos, Sigma, Rain, Rain_F)
  #ifndef (Iris_Sun_Dir) #error "iris.inc: call Iris_Sun before any Iris_Rain macro" #end
  #declare Iris__Rain_Called = true;
  #local E = Iris__Rain_Eye(Camera_Pos);
  // Extinction: the band mean in every pass, so that the scene behind the rain is dimmed
  // identically in the scene pass and in the rain passes it is subtracted from.
  #local Extinction = media {
    Iris__Media_Sampling()
    absorption rgb Sigma * Iris_Qext_Mean
    density { Rain }
  }
  #local Lit = (Iris_Pass_Kind != Iris_Kind_Scene);
  #local Lo = min_extent(Shape); #local Hi = max_extent(Shape);
  #ifdef (Iris_Water_Height) #local Water = true; #local H = Iris_Water_Height; #else #local Water = false; #end
  #if (Iris_Light = 0)
    // The sun.
    #local L = Iris_Sun_Dir;
    #local Pos = Iris_Sun_Dir * Iris_Sun_Distance;
    #if (Iris_Pass_Kind = Iris_Kind_Preview) #local C = Iris_Sun_Colour; #else #local C = rgb 1; #end
    #local G = <1, 1, 1>;
    #local Mask = density { rgb 1 }
  #else
    // Sunlight reflected by the water, coming up from below: it reaches rain whose ray
    // back along it meets the water surface inside the region, with the water's
    // reflectance at the sun's incidence (in the bands passes' gains; the compositor gives
    // it to the grey pass per band).
    #if (!Water | !Iris_Reflection_Rainbow)
      #error "iris.inc: Iris_Light=1 (the sunlight the water reflects) needs Iris_Water and Iris_Reflection_Rainbow"
    #end
    #local Sx = Iris_Sun_Dir.x; #local Sy = Iris_Sun_Dir.y; #local Sz = Iris_Sun_Dir.z;
    #local L = <Sx, -Sy, Sz>;
    #local Region = function { pattern { object { Iris_Water_Region } } }
    #local Lit_From_Water = function(x, y, z) {
      select(y - H, 0, 0, Region(x + Sx * (y - H) / Sy, H, z + Sz * (y - H) / Sy)) }
    #local Mask = density { function { Lit_From_Water(x, y, z) } }
    // The light's shadow rays must stop short of the water (else the lake bed and the
    // ground under the water shadow it): its plane, across the light, is put where every
    // ray from the rain's bounding box meets it before the water surface. So terrain
    // between the water and the rain does not shadow this light either.
    #local Plane = 1e30;
    #for (I, 0, 7)
      #local P = <select(mod(I, 2) - 0.5, Lo.x, Hi.x), select(mod(div(I, 2), 2) - 0.5, Lo.y, Hi.y),
                  select(div(I, 4) - 0.5, Lo.z, Hi.z)>;
      #local Plane = min(Plane, P.y * (1 / Sy - Sy) + Sx * P.x + Sz * P.z - H / Sy);
    #end
    #local Pos = (Plane - 1) * L;
    #local C = rgb 1;
    #if (Iris_Pass_Kind = Iris_Kind_Bands)
      #local G = <Iris__Water_R(Iris_Channel_Band[0]), Iris__Water_R(Iris_Channel_Band[1]), Iris__Water_R(Iris_Channel_Band[2])>;
    #else
      #local G = <1, 1, 1>;
    #end
  #end
  // The light's way through the rain: to Shape's box, or to the water coming up from it.
  #if (Iris_Light = 1) #local Lo = <Lo.x, max(Lo.y, H), Lo.z>; #end
  #if (Iris_Sun_Samples > 0)
    #local In = function { pattern { object { Shape } } }
    #local Sun_T = Iris__Sun_T(Lo, Hi, L, Sigma * Iris_Qext_Mean, function { In(x, y, z) * Rain_F(x, y, z) })
    #local Sun = density { function { Sun_T(x, y, z) } }
    #local Casts = (!Lit & Iris_Rain_Shadows);
  #else
    #local Sun = density { rgb 1 }
    #local Casts = true;
  #end
  #if (!Water)
    Iris__Rain_Copy(Shape, E, Lit, L, Pos, C, G, Sigma, Rain, Mask, Sun, Extinction, Casts, 0)
  #else
    // The rain seen directly, and the rain seen in the water, lit for the mirrored eye.
    Iris__Rain_Copy(Shape, E, Lit, L, Pos, C, G, Sigma, Rain, Mask, Sun, Extinction, Casts, 1)
    Iris__Rain_Copy(Shape, <E.x, 2 * H - E.y, E.z>, Lit, L, Pos, C, G, Sigma, Rain, Mask, Sun, Extinction, false, 2)
  #end
#end

// The eye a rain macro was given: Iris_Eye means Iris_Camera's location; an eye away from
// Iris_Camera's is warned of (the bows would be drawn for a viewer who is not there).
#macro Iris__Rain_Eye(Camera_Pos)
  #local Given = Camera_Pos;
  #if (vlength(Given - Iris_Eye) = 0)
    #ifndef (Iris_Camera_Pos)
      #error "iris.inc: a rain macro was given Iris_Eye but Iris_Camera has not been called: call it first, or give the camera's location"
    #end
    #local Eye = Iris_Camera_Pos;
  #else
    #local Eye = Given;
    #ifdef (Iris_Camera_Pos)
      #if (vlength(Eye - Iris_Camera_Pos) > 1e-6 * (1 + vlength(Iris_Camera_Pos)))
        #warning concat("iris.inc: the rain is lit for an eye at <", vstr(3, Eye, ", ", 0, 3), "> but Iris_Camera is at <",
                        vstr(3, Iris_Camera_Pos, ", ", 0, 3), ">: the bows are drawn for a viewer who is not at the camera (pass Iris_Eye)")
      #end
    #end
  #end
  Eye
#end

// Fn: the density as a function of world x, y, z in 0..1.
#macro Iris_Rain_Fn(Shape, Camera_Pos, Sigma, Fn)
  #local Rain_Fn = function(x, y, z) { Fn(x, y, z) }
  Iris__Rain(Shape, Camera_Pos, Sigma, density { function { Rain_Fn(x, y, z) } }, Rain_Fn)
#end

#macro Iris_Rain(Shape, Camera_Pos, Sigma)
  Iris__Rain(Shape, Camera_Pos, Sigma, density { rgb 1 }, function { 1 })
#end

// Df3: a density file (e.g. "rain_curtain.df3" from raingen) stretched over Shape's
// bounding box.
#macro Iris_Rain_Map(Shape, Camera_Pos, Sigma, Df3)
  #local Lo = min_extent(Shape);
  #local Size = max_extent(Shape) - Lo;
  #local Rain_F = function { pattern { density_file df3 Df3 interpolate 1 scale Size translate Lo } }
  Iris__Rain(Shape, Camera_Pos, Sigma,
    density { density_file df3 Df3 interpolate 1 scale Size translate Lo }, Rain_F)
#end

#version Iris_Inc_Temp;
#end
