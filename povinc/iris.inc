// Persistence of Vision Ray Tracer Include File
// File: iris.inc
// Vers: 3.7
// Desc: Iris — physically based spectral rainbows: sun, rain media, spectral colours.
// Auth: the Iris project
//
// Iris renders a scene once per wavelength band (scripts/render.sh, `make render`).
// Each render sees the bands it carries through Iris_Pass (first band) and
// Iris_Pass_Bands (1..3) given on the command line as Declare=..., and stores band
// Iris_Pass + c in colour channel c. Without Iris_Pass the scene renders as a plain RGB
// preview: channels R, G, B then carry the bands weighing most in sRGB R, G, B.
// Every number below about bands and droplets comes from tablegen's includes
// (iris_bands.inc, iris_spectra.inc in build/tables/), never from this file.
//
// Usage — paste into your scene and edit:
//
//   #version 3.7;
//   global_settings { assumed_gamma 1 }
//   #include "iris.inc"
//   #declare Eye = <0, 2, 0>;
//   Iris_Camera(Eye, <0, 60, 500>, 95)                 // location, look_at, horizontal angle (deg)
//   Iris_Sun(<0.3, 0.3, -1>, 1)                         // direction TO the sun, strength
//   Iris_Rain_Map(box { <-1500, 0, 300>, <1500, 600, 600> }, Eye, 0.001, "rain_curtain.df3")
//   plane { y, 0 pigment { Iris_Colour(rgb <0.25, 0.35, 0.12>) } finish { Iris_Matte } }
//   sky_sphere { pigment { Iris_Colour(rgb <0.35, 0.5, 0.8>) } }
//
// Then: make render SCENE=/path/to/your.pov   (or scripts/render.sh your.pov)
// For real drop sizes (fog, supernumerary bows), put your.tables beside your.pov with the
// tablegen options, e.g. "--model mie --sizes gamma --radius 20 --width 0.02": make render
// builds that table set for it. The macros below read whichever set they are given.
//
// Macros (all lengths in scene units, angles in degrees):
//   Iris_Camera(Location, Look_At, Angle)   perspective camera; declares Iris_Camera_Pos
//   Iris_Sun(Direction, Strength)           parallel sun light; Direction points to the sun
//   Iris_Colour(C)                          an rgb colour as this pass's band reflectances
//   Iris_Rain(Shape, Camera_Pos, Sigma)     fill Shape with rain: Sigma = the drops' geometric
//                                           cross-section per unit volume (1/unit)
//   Iris_Rain_Map(Shape, Camera_Pos, Sigma, Df3)   same, density from a df3 over Shape's box
//   Iris_Rain_Fn(Shape, Camera_Pos, Sigma, Fn)     same, density Fn(x,y,z) in 0..1 (world)
// Settings (declare before including to change):
//   Iris_Rain_Samples  media samples per ray through rain, fixed, the same in every band (6)
//   Iris_Rain_Only     true: every Iris_Colour is black, leaving only light from the rain
//
// Physics: in-scattered radiance is sigma_s * p(theta, lambda) * sun, theta the angle
// between the sunlight and the direction to the camera; sigma_s = Sigma * Qsca and the
// extinction Sigma * Qext (a separate absorption medium), with tablegen's efficiencies
// Iris_Band_Qsca/Qext: 1 in geometric optics, about 2 for wave-optics tables (Mie, Airy),
// whose phase function then holds the forward diffraction peak as well.
// Rain the sun cannot reach (shadow of terrain or cloud) gets no sunlight and so no bow:
// POV-Ray traces shadow rays from every media sample.

#ifndef (Iris_Inc_Temp)
#declare Iris_Inc_Temp = version;
#version 3.7;

#include "iris_bands.inc"
#include "iris_spectra.inc"

// The table format this file reads (tablegen's IRIS_TABLE_FORMAT): tables written by an
// older or newer tablegen are refused rather than misread.
#declare Iris__Table_Format = 2;
#ifndef (Iris_Table_Format)
  #error "iris.inc: iris_bands.inc has no Iris_Table_Format: tables from an old tablegen, run make tables"
#end
#if (Iris_Table_Format != Iris__Table_Format)
  #error concat("iris.inc: tables are format ", str(Iris_Table_Format, 0, 0), " but this iris.inc reads format ",
                str(Iris__Table_Format, 0, 0), ": run make tables")
#end

#ifndef (Iris_Rain_Samples) #declare Iris_Rain_Samples = 6; #end
#ifndef (Iris_Rain_Only) #declare Iris_Rain_Only = false; #end
// Media are sampled at fixed points, never adaptively: POV-Ray's adaptive media sampling
// decides on the whole pixel colour, so renders carrying different bands would place
// their samples differently and the bands would disagree (band-dependent noise shows as
// colour noise). Fixed samples give every band the same integration points.
#declare Iris__No_Media_AA = 1e9;
#declare Iris_Sun_Distance = 1e7;

// ---- which bands this render carries --------------------------------------------
#declare Iris_Channel_Band = array[3];
#ifdef (Iris_Pass)
  #declare Iris_Spectral = true;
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
  #declare Iris_Spectral = false;
  #for (Iris_C, 0, 2)
    #declare Iris_Channel_Band[Iris_C] = Iris_Preview_Band[Iris_C];
  #end
#end

// ---- spectral colours (Smits 1999 decomposition over tablegen's bases) ---------------
// Reflectance in band K of the colour (R, G, B).
#macro Iris_Reflectance(R, G, B, K)
  #if (R <= G & R <= B)
    #if (G <= B) #local V = (G - R) * Iris_Basis_Cyan[K] + (B - G) * Iris_Basis_Blue[K];
    #else        #local V = (B - R) * Iris_Basis_Cyan[K] + (G - B) * Iris_Basis_Green[K];
    #end
    #local V = V + R * Iris_Basis_White[K];
  #elseif (G <= R & G <= B)
    #if (R <= B) #local V = (R - G) * Iris_Basis_Magenta[K] + (B - R) * Iris_Basis_Blue[K];
    #else        #local V = (B - G) * Iris_Basis_Magenta[K] + (R - B) * Iris_Basis_Red[K];
    #end
    #local V = V + G * Iris_Basis_White[K];
  #else
    #if (R <= G) #local V = (R - B) * Iris_Basis_Yellow[K] + (G - R) * Iris_Basis_Green[K];
    #else        #local V = (G - B) * Iris_Basis_Yellow[K] + (R - G) * Iris_Basis_Red[K];
    #end
    #local V = V + B * Iris_Basis_White[K];
  #end
  V
#end

// C: any colour expression. Returns it unchanged in a plain RGB render; in a spectral
// render the reflectance (or emission) of C in each channel's band. Filter/transmit kept.
#macro Iris_Colour(C)
  #local Cc = color C;
  #if (Iris_Rain_Only)
    rgbft <0, 0, 0, Cc.filter, Cc.transmit>
  #elseif (Iris_Spectral)
    rgbft <Iris_Reflectance(Cc.red, Cc.green, Cc.blue, Iris_Channel_Band[0]),
           Iris_Reflectance(Cc.red, Cc.green, Cc.blue, Iris_Channel_Band[1]),
           Iris_Reflectance(Cc.red, Cc.green, Cc.blue, Iris_Channel_Band[2]),
           Cc.filter, Cc.transmit>
  #else
    Cc
  #end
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
  #ifdef (Iris_Write_View)
    // Spectral passes render at once: the first pass alone writes the view.
    #if (!Iris_Spectral) Iris__Write_View() #elseif (Iris_Pass = 0) Iris__Write_View() #end
  #end
  camera {
    perspective
    location Location
    right x * image_width / image_height
    up y
    angle Angle
    look_at Look_At
  }
#end

// Direction: towards the sun (any length). Strength: sun irradiance in POV-Ray units
// (1 lights a white Iris_Matte surface facing the sun to 1).
#macro Iris_Sun(Direction, Strength)
  #declare Iris_Sun_Dir = vnormalize(Direction);
  light_source {
    Iris_Sun_Dir * Iris_Sun_Distance
    color rgb Strength
    parallel
    point_at <0, 0, 0>
  }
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

// ---- rain ----------------------------------------------------------------------------
// Phase function of band K as a pattern function of the df3 x coordinate.
#macro Iris__Phase_Pattern(K)
  function { pattern { density_file df3 Iris_Band_Df3[K] interpolate 1 } }
#end

#macro Iris_Rain_Fn(Shape, Camera_Pos, Sigma, Fn)
  #ifndef (Iris_Sun_Dir) #error "iris.inc: call Iris_Sun before any Iris_Rain macro" #end
  #local Cv = Camera_Pos;
  #local Cx = Cv.x; #local Cy = Cv.y; #local Cz = Cv.z;
  #local Sx = Iris_Sun_Dir.x; #local Sy = Iris_Sun_Dir.y; #local Sz = Iris_Sun_Dir.z;
  // df3 voxel v holds theta in [v, v+1) voxels; interpolate 1 puts voxel v's value at
  // x = v / N, so theta (rad) maps to x = theta / (N * voxel) - 0.5 / N.
  #local N = Iris_Phase_Df3_Voxels;
  #local Per_Rad = 180 / (pi * N * Iris_Phase_Deg_Per_Voxel);
  #local Half = 0.5 / N;
  #local X_Max = (N - 1) / N;
  // cos theta = sun . (p - camera) / |p - camera|: light arrives along -sun and
  // leaves towards the camera.
  #local Theta_X = function(x, y, z) {
    max(0, min(X_Max, acos(max(-1, min(1,
      (Sx * (x - Cx) + Sy * (y - Cy) + Sz * (z - Cz)) /
      max(1e-9, sqrt((x - Cx) * (x - Cx) + (y - Cy) * (y - Cy) + (z - Cz) * (z - Cz))))))
      * Per_Rad - Half))
  }
  #local K0 = Iris_Channel_Band[0]; #local K1 = Iris_Channel_Band[1]; #local K2 = Iris_Channel_Band[2];
  #local P0 = Iris__Phase_Pattern(K0);
  #local P1 = Iris__Phase_Pattern(K1);
  #local P2 = Iris__Phase_Pattern(K2);
  #local S0 = Iris_Band_Phase_Scale_Pov[K0] * Iris_Band_Qsca[K0];
  #local S1 = Iris_Band_Phase_Scale_Pov[K1] * Iris_Band_Qsca[K1];
  #local S2 = Iris_Band_Phase_Scale_Pov[K2] * Iris_Band_Qsca[K2];
  #local S_Max = max(S0, max(S1, S2));
  #local Rain = function(x, y, z) { Fn(x, y, z) }
  object {
    Shape
    hollow
    pigment { rgbt 1 }
    interior {
      // In-scattering: one medium, three bands. "average" of three channel-coloured
      // densities (each weighted x3) gives density (p0, p1, p2) / S_Max per channel.
      media {
        method 3 intervals 1 samples Iris_Rain_Samples aa_level 1 aa_threshold Iris__No_Media_AA
        scattering { 1, rgb Sigma * S_Max extinction 0 }
        density {
          average
          density_map {
            [1 function { P0(Theta_X(x, y, z), 0.5, 0.5) } color_map { [0 rgb 0] [1 rgb <3 * S0 / S_Max, 0, 0>] }]
            [1 function { P1(Theta_X(x, y, z), 0.5, 0.5) } color_map { [0 rgb 0] [1 rgb <0, 3 * S1 / S_Max, 0>] }]
            [1 function { P2(Theta_X(x, y, z), 0.5, 0.5) } color_map { [0 rgb 0] [1 rgb <0, 0, 3 * S2 / S_Max>] }]
          }
        }
        density { function { Rain(x, y, z) } }
      }
      // Extinction, per channel's band (the same in every band in geometric optics).
      media {
        method 3 intervals 1 samples Iris_Rain_Samples aa_level 1 aa_threshold Iris__No_Media_AA
        absorption rgb Sigma * <Iris_Band_Qext[K0], Iris_Band_Qext[K1], Iris_Band_Qext[K2]>
        density { function { Rain(x, y, z) } }
      }
    }
  }
#end

#macro Iris_Rain(Shape, Camera_Pos, Sigma)
  Iris_Rain_Fn(Shape, Camera_Pos, Sigma, function { 1 })
#end

// Df3: a density file (e.g. "rain_curtain.df3" from raingen) stretched over Shape's
// bounding box.
#macro Iris_Rain_Map(Shape, Camera_Pos, Sigma, Df3)
  #local Lo = min_extent(Shape);
  #local Size = max_extent(Shape) - Lo;
  #local Lx = Lo.x; #local Ly = Lo.y; #local Lz = Lo.z;
  #local Wx = Size.x; #local Wy = Size.y; #local Wz = Size.z;
  #local Map = function { pattern { density_file df3 Df3 interpolate 1 } }
  Iris_Rain_Fn(Shape, Camera_Pos, Sigma,
    function(x, y, z) { Map((x - Lx) / Wx, (y - Ly) / Wy, (z - Lz) / Wz) })
#end

#version Iris_Inc_Temp;
#end
