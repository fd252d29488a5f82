// Persistence of Vision Ray Tracer Include File
// File: iris_internal.inc
// Vers: 3.7
// Desc: Iris — iris.inc's internals: the tables, the passes iris renders, the rain's media.
// Auth: the Iris project
//
// A scene includes iris.inc, never this file: every name here is private (Iris__*) and
// may change with any version. iris.inc includes it after its settings and before its
// public macros, which call what it defines.
//
// iris renders a scene that includes iris.inc in passes, each told what it is by Declare=Iris__Pass_Kind=K on the command line:
//   0 scene   the scene as written; the rain only dims what lies behind it (extinction)
//   1 grey    the scene, plus the rain's in-scattered light S of a grey sun of 1 encoded
//             as S, S*u, S*u^2 (u: the scattering angle, see Iris__Alpha_Ref_Deg) times
//             Iris__Grey_Gain: the compositor applies each band's phase function per pixel;
//             with Declare=Iris__Pass_Phi=1 the same encoding of phi / 180 deg, the azimuth
//             round the antisolar point (drops that are not spheres: p(theta, phi));
//             with Declare=Iris__Pass_Fine=1 (a working space other than linear) S u+,
//             S u-, S u^2 about tablegen's reference, u+ and u- u's parts above and below 0
//   2 bands   the scene, plus the rain's light in bands Iris__Pass .. + Iris__Pass_Bands - 1
//             (one per channel) times Iris__Band_Rain_Gain: the reference mode (MODE=bands)
//   3 base    the scene as the rain passes render it, the rain unlit: subtracted from them
//             (with Declare=Iris__Pass_Probe_Base=1 the light probe's, lit as it is)
//   4 light   the light probe: the rain lit as rendered (red) and by a light at its eye
//             (green), and the azimuth round the antisolar point (blue / green); the rain
//             seen directly only (no_reflection), not in mirrors or water; with
//             Declare=Iris__Pass_Tint=1 the tint probe: the same rain lit by a white light
//             at its eye alone, alike in every channel, so what reaches the camera of it per
//             channel is how the scene colours the rain's light on its way (a fog's filter,
//             coloured media or glass)
// With Declare=Iris__Radiosity_Cache=1 (iris, when the scene pass left radiosity's
// cache for the pass to load) the pass does no radiosity pretrace of its own.
// The compositor takes each rain pass minus a scene pass sampled the same way, so only
// the rain's light is left, and adds it, weighted by the CIE matching functions and the
// sun's spectrum, to the scene pass. Without Iris__Pass_Kind (a plain povray run) the scene renders as a preview.

#ifndef (Iris__Inc_Temp)
  #error "iris_internal.inc is iris.inc's own: #include \"iris.inc\" instead"
#end

#include "iris_gamma.inc"
#ifndef (Iris__Gamma_Probe_Tga)
  #error "iris.inc: iris_gamma.inc has no gamma probes iris_gamma.png and iris_gamma.tga (an older tablegen): run make tables"
#end
// iris.inc reads itself at #version 3.7: a scene below it gets its own #version back at
// iris.inc's end; a scene at 3.7 or above, or with none, reads iris.inc as it is, and
// iris.inc and the includes tablegen writes set no #version (Iris__No_Version). A scene
// with none POV-Ray takes as 3.62 (gamma handling off without assumed_gamma) although
// `version` reads 3.7, and any #version, iris.inc's too, would change that (and make
// POV-Ray warn of declarations preceding the first #version). Such a scene
// (Iris__Versionless) is told by tablegen's TGA probe, which POV-Ray reads as it is before
// 3.7 and through the sRGB curve at 3.7 (into the working space): read as it is while
// `version` says 3.7, unless the working space is sRGB itself (the PGM probe says so): a
// scene with no #version and assumed_gamma srgb reads every probe as a #version 3.7 one
// does, and needs nothing the probes would tell: gamma handling is on with the sRGB curve.
#declare Iris__Versionless = false;
#if (Iris__Inc_Temp >= 3.7)
  #declare Iris__Ws_Tga = function { pigment { image_map { tga Iris__Gamma_Probe_Tga } } }
  #declare Iris__Ws_Pgm = function { pigment { image_map { pgm Iris__Gamma_Probe_File gamma 1.0 } } }
  #declare Iris__Versionless = (abs(Iris__Ws_Tga(0.25, 0.5, 0).red - Iris__Gamma_Probe_Tga_Values[0]) < 1e-4
                                & abs(Iris__Ws_Tga(0.75, 0.5, 0).red - Iris__Gamma_Probe_Tga_Values[1]) < 1e-4
                                & abs(Iris__Ws_Pgm(0.25, 0.5, 0).red
                                      - (Iris__Srgb_Scale * pow(Iris__Gamma_Probe_Values[0], 1 / Iris__Srgb_Power)
                                         - Iris__Srgb_Offset)) > 1e-4);
  #undef Iris__Ws_Tga
  #undef Iris__Ws_Pgm
#end
#declare Iris__No_Version = (Iris__Inc_Temp >= 3.7);
#if (!Iris__No_Version) #version 3.7; #end

#include "iris_bands.inc"

// The table format this file reads (tablegen's IRIS_TABLE_FORMAT): tables written by an
// older or newer tablegen are refused rather than misread.
#declare Iris__Table_Format_Read = 7;
#ifndef (Iris__Table_Format)
  #error "iris.inc: iris_bands.inc has no Iris__Table_Format: tables from an old tablegen, run make tables"
#end
#if (Iris__Table_Format != Iris__Table_Format_Read)
  #error concat("iris.inc: tables are format ", str(Iris__Table_Format, 0, 0), " but this iris.inc reads format ",
                str(Iris__Table_Format_Read, 0, 0), ": run make tables")
#end

// POV-Ray stops with "internal nesting limit" somewhere between 256 and 400 intervals.
#declare Iris__Rain_Samples_Cap = 256;
// Fewer than 6 never: thin rain keeps the samples it always had (its density's shafts).
#declare Iris__Rain_Samples_Floor = 6;
#ifdef (Iris_Rain_Samples)
  #if (Iris_Rain_Samples < 1 | Iris_Rain_Samples > Iris__Rain_Samples_Cap | Iris_Rain_Samples != int(Iris_Rain_Samples))
    #error concat("iris.inc: Iris_Rain_Samples=", str(Iris_Rain_Samples, 0, -1), " is not a whole number 1..256")
  #end
#end
#if (Iris_Rain_Interval_Depth <= 0)
  #error concat("iris.inc: Iris_Rain_Interval_Depth=", str(Iris_Rain_Interval_Depth, 0, -1), " is not an optical depth > 0")
#end
#if (Iris_Sun_Samples < 0 | Iris_Sun_Samples != int(Iris_Sun_Samples))
  #error concat("iris.inc: Iris_Sun_Samples=", str(Iris_Sun_Samples, 0, -1), " is not a whole number >= 0")
#end
// Iris__Sunlight: iris's ILLUMINANT=sun (Declare=Iris__Sunlight=1): Iris_Sun's Strength is
// times the direct sun's light at its elevation (Iris_Sunlight).
#ifndef (Iris__Sunlight) #declare Iris__Sunlight = false; #end
// Iris__Light: which light lights the rain in this pass, 0 the sun, 1 the sunlight the
// water reflects onto it (Iris_Water): a grey pass keeps one angle per pixel, and POV-Ray
// lights overlapping media with one object's lights, so each light has passes of its own
// (a preview shows the sun's light only).
#ifndef (Iris__Light) #declare Iris__Light = 0; #end
// Media are sampled at fixed points, never adaptively: a rain pass is recovered as its
// difference from the scene pass, so both must put their samples at the same points
// whatever light the rain adds. Fixed samples do that: POV-Ray's method 2, one sample at
// the middle of each of N equal intervals of a ray's way through the rain's container,
// each dimmed by the rain before it. Its default, method 3, puts 3 trapezoids of 6
// samples' ends over the whole way: where the light a drop sends falls off along the ray
// (the sunlight and the view both dimmed deeper in), the trapezoids overshoot, by 28 % on
// the default scene's rain, 52 % on the fogbow's and 3.2x on the glory's fog sea, against
// 200 samples. N is one number for every ray through a rain (POV-Ray's intervals), so it
// is chosen for the ray that needs most (Iris__Rain_Samples_For, below), and the rest
// of the midpoint rule's error is taken out analytically (Iris__Interval_Fn).
#macro Iris__Media_Sampling(Iris__N)
  method 2 intervals Iris__N samples 1 jitter 0
#end
#declare Iris__Sun_Distance = 1e7;

// ---- the scene's working colour space -------------------------------------------------
// POV-Ray computes every colour of a scene linearly in its working space, set by
// assumed_gamma, and writes an EXR through that space's curve: each pixel is
// Decode(working value), pow(v, assumed_gamma) for a power law (POV-Ray clips negative
// values there to 0), the sRGB curve for `assumed_gamma srgb`. POV-Ray 3.7's rule (its
// parser, parse.cpp): gamma handling is on whenever the scene gives assumed_gamma, at any
// #version; a scene that gives none is taken as assumed_gamma 1 at #version 3.7 and has
// gamma handling off below 3.7 (and with no #version at all, which POV-Ray takes as
// 3.62). With it off, POV-Ray converts neither colours nor images and writes its PNG
// as the working values are and its EXR through its display gamma, sRGB unless
// Display_Gamma says otherwise (frontend/renderfrontend.h): Iris then takes the working
// space as sRGB, which is what POV-Ray's own PNG shows (POV-Ray's own EXR of an rgb 0.5
// card: 0.2140 then and with srgb, 0.5 at gamma 1, 0.2177 at 2.2; tests/render/working_space.sh).
// (Display_Gamma, or +MV3.7 on the command line, which turns gamma handling on for the
// output alone, change that EXR in a way no probe sees: declare Iris_Working_Gamma then.)
// Taken as they come, the rain passes' encoded light would come out bent (a bow 7 deg off
// at 1.3) or overflow half floats (at 2.2). Iris keeps its numbers physical in every space
// instead:
//   - the rain passes store their light as always, in working values; the compositor
//     takes each pixel back through Encode before it subtracts and decodes (iris_scene.txt
//     records the curve), with gains scaled by Encode(Iris__Pass_Ceiling) / ceiling so the
//     decoded pixels stay below what a half float holds, and the grey pass's angle
//     channel kept >= 0 (measured from 0 or 180 deg, whichever is nearer the reference),
//     and iris renders its fine variant (Declare=Iris__Pass_Fine=1), which places the
//     angle about the reference in parts that are never negative;
//   - Iris_Sun's Strength is linear, the irradiance the surfaces see in POV-Ray's output
//     (its light_source gets Encode(Strength)); Iris_Scene_Sun's colour is the scene's own,
//     which POV-Ray decodes, and the rain is lit by that decoded colour;
//   - the scene pass dims what lies behind the rain by exp(-tau) in the output (the working
//     extinction is tau / gamma; for the sRGB curve tau / 2.2, which it approximates).
// No SDL expression tells the working space or whether gamma handling is on; POV-Ray's
// image reading does (parstxtr.cpp's Parse_Image), so tablegen's probes are read back
// through it: a linear PGM of two known levels, read with `gamma 1.0`, comes back as
// Encode(level), which gives the curve; it comes back unchanged both at assumed_gamma 1
// and with gamma handling off, and then a PNG of the same levels whose gAMA chunk says
// decoding gamma 2 tells them apart: POV-Ray decodes it (the levels squared) with gamma
// handling on and reads it as it is with it off. (A PNG read with no gamma keyword in a
// pre-3.7 scene makes POV-Ray warn that PNG gamma handling has changed; the #version 3.7
// between the file's name and the closing brace is read after the file's gamma handling
// is settled and before that warning is considered, and the scene's version is restored
// straight after.) The probe must run after the scene's global_settings, so Iris_Sun and
// Iris_Scene_Sun call it. Iris_Working_Gamma, declared before, overrides it (0 = sRGB).
#macro Iris__Probe_Working_Space()
  #ifndef (Iris_Working_Gamma)
    #local Iris__Probe = function { pigment { image_map { pgm Iris__Gamma_Probe_File gamma 1.0 } } }
    #local Iris__C0 = Iris__Probe(0.25, 0.5, 0); #local Iris__C1 = Iris__Probe(0.75, 0.5, 0);
    #local Iris__W0 = Iris__C0.red; #local Iris__W1 = Iris__C1.red;
    #local Iris__V0 = Iris__Gamma_Probe_Values[0]; #local Iris__V1 = Iris__Gamma_Probe_Values[1];
    #local Iris__G0 = ln(Iris__V0) / ln(Iris__W0); #local Iris__G1 = ln(Iris__V1) / ln(Iris__W1);
    #if (abs(Iris__W0 - Iris__V0) < 1e-4 & abs(Iris__W1 - Iris__V1) < 1e-4)
      // No conversion: assumed_gamma 1, or gamma handling off; the PNG probe tells which.
      #if (Iris__No_Version)
        // No #version to restore: read as it is (POV-Ray warns only with gamma handling on).
        #local Iris__Ws_Png = function { pigment { image_map { png Iris__Gamma_Probe_Png } } }
      #else
        #local Iris__Ws_Version = version;
        #local Iris__Ws_Png = function { pigment { image_map { png Iris__Gamma_Probe_Png #version 3.7; } } }
        #version Iris__Ws_Version;
      #end
      #local Iris__Ws_P0 = Iris__Ws_Png(0.25, 0.5, 0).red; #local Iris__Ws_P1 = Iris__Ws_Png(0.75, 0.5, 0).red;
      #if (abs(Iris__Ws_P0 - Iris__V0) < 1e-4 & abs(Iris__Ws_P1 - Iris__V1) < 1e-4)
        // Gamma handling off (#version < 3.7, no assumed_gamma): POV-Ray writes its EXR
        // through the display gamma, sRGB unless the render's Display_Gamma says otherwise.
        #declare Iris_Working_Gamma = 0;
      #elseif (abs(Iris__Ws_P0 - pow(Iris__V0, Iris__Gamma_Probe_Png_Gamma)) < 1e-4
               & abs(Iris__Ws_P1 - pow(Iris__V1, Iris__Gamma_Probe_Png_Gamma)) < 1e-4)
        #declare Iris_Working_Gamma = 1;
        #if (Iris__Versionless)
          #warning concat("iris.inc: POV-Ray's warning above that PNG input gamma handling has changed is iris.inc's ",
                          "working-space probe reading ", Iris__Gamma_Probe_Png, " in a scene with no #version ",
                          "(nothing of the scene's changes): a #version line first in the scene removes it")
        #end
      #else
        #error concat("iris.inc: POV-Ray read the gamma probe ", Iris__Gamma_Probe_Png, " as ", str(Iris__Ws_P0, 0, 6), ", ",
                      str(Iris__Ws_P1, 0, 6), ", neither as written nor decoded, so whether the scene's gamma handling is on",
                      " cannot be told: declare Iris_Working_Gamma (1 = assumed_gamma 1, 0 = sRGB or gamma handling off)",
                      " before including iris.inc")
      #end
    #elseif (abs(Iris__G0 - Iris__G1) < 0.002 * Iris__G0)
      // assumed_gamma as written (the probe's levels give it to about 1e-7)
      #declare Iris_Working_Gamma = floor(0.5 * (Iris__G0 + Iris__G1) * 1e5 + 0.5) / 1e5;
    #elseif (abs(Iris__W0 - Iris__Srgb_Encode(Iris__V0)) < 1e-4 & abs(Iris__W1 - Iris__Srgb_Encode(Iris__V1)) < 1e-4)
      #declare Iris_Working_Gamma = 0;
    #else
      #error concat("iris.inc: the scene's working colour space (assumed_gamma) is neither a power law nor sRGB (probe ",
                    str(Iris__W0, 0, 6), ", ", str(Iris__W1, 0, 6), "): declare Iris_Working_Gamma (0 = sRGB) before including iris.inc")
    #end
  #end
  #if (Iris_Working_Gamma < 0)
    #error concat("iris.inc: Iris_Working_Gamma=", str(Iris_Working_Gamma, 0, -1), " must be 0 (sRGB) or a gamma > 0")
  #end
  #declare Iris__Linear = (abs(Iris_Working_Gamma - 1) < 1e-6);
  // The extinction's exponent in working values, and the passes' gain factor.
  #declare Iris__Ext_Gamma = (Iris_Working_Gamma = 0 ? 2.2 : Iris_Working_Gamma);
  #declare Iris__Gain_Factor = min(1, Iris__Encode(Iris__Pass_Ceiling) / Iris__Pass_Ceiling);
#end
// The sRGB curve, its constants iris_gamma.inc's (common/colour.h).
#macro Iris__Srgb_Encode(Iris__X)
  (Iris__X <= Iris__Srgb_Linear_Knee ? Iris__Srgb_Slope * Iris__X
                                     : Iris__Srgb_Scale * pow(Iris__X, 1 / Iris__Srgb_Power) - Iris__Srgb_Offset)
#end
#macro Iris__Srgb_Decode(Iris__X)
  (Iris__X < Iris__Srgb_Encoded_Knee ? Iris__X / Iris__Srgb_Slope
                                     : pow((Iris__X + Iris__Srgb_Offset) / Iris__Srgb_Scale, Iris__Srgb_Power))
#end
// Encode: a linear value as the working value POV-Ray writes back as it; Decode: back.
#macro Iris__Encode(Iris__X)
  #local Iris__Xc = max(0, Iris__X);
  #if (Iris_Working_Gamma = 0) Iris__Srgb_Encode(Iris__Xc) #else pow(Iris__Xc, 1 / Iris_Working_Gamma) #end
#end
#macro Iris__Decode(Iris__X)
  #local Iris__Xc = max(0, Iris__X);
  #if (Iris_Working_Gamma = 0) Iris__Srgb_Decode(Iris__Xc) #else pow(Iris__Xc, Iris_Working_Gamma) #end
#end
#macro Iris__Encode_Colour(Iris__C)
  #local Iris__Cc = color Iris__C;
  rgb <Iris__Encode(Iris__Cc.red), Iris__Encode(Iris__Cc.green), Iris__Encode(Iris__Cc.blue)>
#end
#macro Iris__Decode_Colour(Iris__C)
  #local Iris__Cc = color Iris__C;
  rgb <Iris__Decode(Iris__Cc.red), Iris__Decode(Iris__Cc.green), Iris__Decode(Iris__Cc.blue)>
#end

// ---- which pass this render is ------------------------------------------------------
// The kinds, Iris__Kind_Scene..., are iris_bands.inc's (tablegen writes them from the C
// header iris reads them from: common/passes.h).
#ifndef (Iris__Pass_Kind)
  #ifdef (Iris__Pass) #declare Iris__Pass_Kind = Iris__Kind_Bands;
  #else #declare Iris__Pass_Kind = Iris__Kind_Preview;
  #end
#end
#if (Iris__Pass_Kind != Iris__Kind_Preview & Iris__Pass_Kind != Iris__Kind_Scene & Iris__Pass_Kind != Iris__Kind_Grey &
     Iris__Pass_Kind != Iris__Kind_Bands & Iris__Pass_Kind != Iris__Kind_Base & Iris__Pass_Kind != Iris__Kind_Light)
  #error concat("iris.inc: Iris__Pass_Kind=", str(Iris__Pass_Kind, 0, -1), " is not ",
                str(Iris__Kind_Scene, 0, 0), " (scene), ", str(Iris__Kind_Grey, 0, 0), " (grey), ",
                str(Iris__Kind_Bands, 0, 0), " (bands), ", str(Iris__Kind_Base, 0, 0), " (base) or ",
                str(Iris__Kind_Light, 0, 0), " (light)")
#end
#declare Iris__Channel_Band = array[3];
#if (Iris__Pass_Kind = Iris__Kind_Bands)
  #ifndef (Iris__Pass)
    #error concat("iris.inc: a bands pass (Iris__Pass_Kind=", str(Iris__Kind_Bands, 0, 0), ") needs Declare=Iris__Pass=K")
  #end
  #ifndef (Iris__Pass_Bands) #declare Iris__Pass_Bands = 3; #end
  #if (Iris__Pass < 0 | Iris__Pass >= Iris__Band_Count | Iris__Pass != int(Iris__Pass))
    #error concat("iris.inc: Iris__Pass=", str(Iris__Pass, 0, -1), " is not a band index 0..",
                  str(Iris__Band_Count - 1, 0, 0))
  #end
  #if (Iris__Pass_Bands < 1 | Iris__Pass_Bands > 3)
    #error "iris.inc: Iris__Pass_Bands must be 1, 2 or 3"
  #end
  #for (Iris__C, 0, 2)
    // Channels past the pass's last band repeat it; the compositor ignores them.
    #declare Iris__Channel_Band[Iris__C] = min(Iris__Pass + min(Iris__C, Iris__Pass_Bands - 1), Iris__Band_Count - 1);
  #end
#else
  #for (Iris__C, 0, 2)
    #declare Iris__Channel_Band[Iris__C] = Iris__Preview_Band[Iris__C];
  #end
#end
// Iris__Write_Info: this pass records the sun (iris_scene.txt) and, with Iris_Camera,
// the view (iris_view.txt) in its folder; iris asks one pass for it
// (Declare=Iris__Write_Info=1).
#ifndef (Iris__Write_Info) #declare Iris__Write_Info = false; #end

// A finish's items, every one given, so that no #default of the scene's reaches iris.inc's
// own surfaces: diffuse Iris__Diffuse (0 or 1), no ambient, emission, highlights,
// reflection or iridescence.
#macro Iris__No_Default_Finish(Iris__Diffuse)
  ambient 0 emission 0 diffuse Iris__Diffuse brilliance 1 crand 0 phong 0 specular 0 reflection 0
#end

// K >= 0 when S (a colour as a vector) is K times the last colour Iris_Sunlight returned,
// for the direction D (a unit vector); else -1.
#macro Iris__Sunlight_Multiple(Iris__D, Iris__S)
  #local Iris__K = -1;
  #ifdef (Iris__Sunlight_Colour)
    #if (vlength(Iris__D - Iris__Sunlight_Dir) < 1e-9)
      #local Iris__L = Iris__Sunlight_Colour;
      #if (vdot(Iris__L, Iris__L) > 0)
        #local Iris__Q = vdot(Iris__S, Iris__L) / vdot(Iris__L, Iris__L);
        #if (Iris__Q >= 0 & vlength(Iris__S - Iris__Q * Iris__L) <= 1e-6 * vlength(Iris__S)) #local Iris__K = Iris__Q; #end
      #elseif (vlength(Iris__S) = 0)
        #local Iris__K = 0;
      #end
    #end
  #end
  Iris__K
#end

// The sun both macros set, after probing the working space: direction Dir (unit), linear
// colour C, and where the rain's light stands (Pos: its shadow test sees what lies
// between a drop and the plane through Pos across the light).
#macro Iris__Set_Sun(Iris__Dir, Iris__C, Iris__Pos)
  #ifdef (Iris_Sun_Dir)
    #error "iris.inc: Iris_Sun or Iris_Scene_Sun is called twice: Iris' rain is lit by one sun"
  #end
  #declare Iris_Sun_Dir = Iris__Dir;
  #declare Iris__Sun_Colour = Iris__C;
  #declare Iris__Sun_Pos = Iris__Pos;
  #if (Iris__Write_Info)
    // The rain's sun: the colour its spectrum is upsampled from; with natural sunlight
    // (Iris__Sun_Spectrum, set by Iris_Sun) the multiplier of the direct sun's light at
    // the elevation on the "sunlight" line.
    #ifdef (Iris__Sun_Spectrum) #local Iris__Sc = color Iris__Sun_Spectrum; #else #local Iris__Sc = Iris__Sun_Colour; #end
    #fopen Iris__Info "iris_scene.txt" write
    #write (Iris__Info, "sun ", str(Iris__Sc.red, 0, 9), " ", str(Iris__Sc.green, 0, 9), " ", str(Iris__Sc.blue, 0, 9), " ",
            vstr(3, Iris_Sun_Dir, " ", 0, 12), "\n")
    #ifdef (Iris__Sun_Spectrum)
      #write (Iris__Info, "sunlight ", str(degrees(asin(min(1, max(-1, Iris_Sun_Dir.y)))), 0, 9), "\n")
    #end
    // The working space POV-Ray writes the passes through (0: the sRGB curve), and the
    // grey pass's encoding in it: the gains' factor, the angle's reference (deg) and sign.
    #write (Iris__Info, "gamma ", str(Iris_Working_Gamma, 0, 9), "\n")
    #write (Iris__Info, "encoding ", str(Iris__Gain_Factor, 0, 12), " ", str(Iris__Grey_Ref() * 180, 0, 9), " ",
            str(Iris__Grey_Sign(), 0, 0), "\n")
    #fclose Iris__Info
  #end
  Iris__Note_Polarizer()
  Iris__Note_View()
#end

// The scene's Iris_Polarizer, recorded once for the compositor (iris_scene.txt).
#macro Iris__Note_Polarizer()
  #ifdef (Iris_Polarizer) #ifndef (Iris__Polarizer_Noted) #if (Iris__Write_Info)
    #fopen Iris__Info "iris_scene.txt" append
    #write (Iris__Info, "polarizer ", str(Iris_Polarizer, 0, 9), "\n")
    #fclose Iris__Info
    #declare Iris__Polarizer_Noted = true;
  #end #end #end
#end

// The grey pass's angle channel stores S * Sign * (alpha / 180 deg - Ref): in a linear
// space Ref is tablegen's reference and Sign 1; elsewhere POV-Ray would clip negative
// values, so Ref is 0 or 1 (180 deg), whichever is nearer, and Sign keeps it >= 0 (the
// fine variant, Iris__Pass_Fine, then gives the angle its precision back).
#macro Iris__Grey_Ref() (Iris__Linear ? Iris__Alpha_Ref_Deg / 180 : (Iris__Alpha_Ref_Deg < 90 ? 0 : 1)) #end
#macro Iris__Grey_Sign() (Iris__Linear | Iris__Alpha_Ref_Deg < 90 ? 1 : -1) #end

// The view, recorded once the camera (Iris_Camera) and the sun are both known, whichever
// comes first (iris_view.txt): the camera's pixels as viewing rays, for tools that map an
// image to angles from the antisolar point (common/view.c).
#macro Iris__Note_View()
  #if (Iris__Write_Info) #ifdef (Iris__Camera_Angle) #ifdef (Iris_Sun_Dir) #ifndef (Iris__View_Noted)
    #fopen Iris__View "iris_view.txt" write
    #write (Iris__View, "width ", str(image_width, 0, 0), "\nheight ", str(image_height, 0, 0),
            "\nlocation ", vstr(3, Iris_Camera_Pos, " ", 0, 9),
            "\nlook_at ", vstr(3, Iris__Camera_Look_At, " ", 0, 9),
            "\nangle ", str(Iris__Camera_Angle, 0, 9),
            "\nsun ", vstr(3, Iris_Sun_Dir, " ", 0, 12), "\n")
    #fclose Iris__View
    #declare Iris__View_Noted = true;
  #end #end #end #end
#end

#declare Iris__Water_Body = rgb <0.015, 0.025, 0.03>;

// ---- rain ----------------------------------------------------------------------------
// Every media sample of the rain evaluates its densities, and the sunlight's way to it
// (Iris__Sun_T) evaluates the rain's density at Iris_Sun_Samples more points. So the
// densities are built from POV-Ray's own patterns where they can be, not from function
// VM code: the angle from a spherical warp, the rain map from density_file.

// Iris__Light_Frame(L, Cx, Cy, Cz): a transform putting pattern space's +y along L (towards
// the light) and its origin at the camera, so that a spherical warp's latitude value is
// 1 - theta / 180 deg = alpha / 180 deg (theta: the angle between the light and the
// direction to the camera).
#macro Iris__Light_Frame(Iris__L, Iris__Cx, Iris__Cy, Iris__Cz)
  #local Iris__S = vnormalize(Iris__L);
  #local Iris__U = vnormalize(vcross(Iris__S, (abs(Iris__S.y) < 0.9 ? y : x)));
  #local Iris__V = vcross(Iris__U, Iris__S);
  matrix <Iris__U.x, Iris__U.y, Iris__U.z, Iris__S.x, Iris__S.y, Iris__S.z, Iris__V.x, Iris__V.y, Iris__V.z, Iris__Cx, Iris__Cy, Iris__Cz>
#end

// Phase function of band K as a pattern function of the df3 x coordinate: of all the
// light, or with Declare=Iris__Pass_Pol=1 of the light polarized along the bow alone (the
// s light, half of phase_s, on the same scale), =2 across it (the p light).
#ifndef (Iris__Pass_Pol) #declare Iris__Pass_Pol = 0; #end
// Declare=Iris__Pass_Phi=1: the grey pass encodes phi (Iris__Phi_Fn) instead of alpha.
#ifndef (Iris__Pass_Phi) #declare Iris__Pass_Phi = 0; #end
// Declare=Iris__Pass_Fine=1: the grey pass's fine variant, for a working space other
// than linear (alpha about tablegen's reference, in parts that are never negative).
#ifndef (Iris__Pass_Fine) #declare Iris__Pass_Fine = 0; #end
// Declare=Iris__Pass_Tint=1: the light probe's tint variant (white light at the eye alone).
#ifndef (Iris__Pass_Tint) #declare Iris__Pass_Tint = 0; #end
// Declare=Iris__Pass_Probe_Base=1: a base pass (kind 3) that is the light probe's.
#ifndef (Iris__Pass_Probe_Base) #declare Iris__Pass_Probe_Base = 0; #end
#if (Iris__Pass_Pol != 0 & Iris__Pass_Pol != 1 & Iris__Pass_Pol != 2)
  #error "iris.inc: Iris__Pass_Pol must be 0 (all the light), 1 (along the bow) or 2 (across it)"
#end
#if (Iris__Pass_Pol) #ifndef (Iris__Band_Df3_P)
  #error "iris.inc: these tables have no df3 maps of the polarized light (Iris__Band_Df3_P): make them again"
#end #end
#macro Iris__Phase_Pattern(Iris__K)
  #switch (Iris__Pass_Pol)
    #case (1) #local Iris__F = Iris__Band_Df3_S[Iris__K]; #break
    #case (2) #local Iris__F = Iris__Band_Df3_P[Iris__K]; #break
    #else #local Iris__F = Iris__Band_Df3[Iris__K];
  #end
  function { pattern { density_file df3 Iris__F interpolate 1 } }
#end

// phi / 180 deg at world point (x, y, z): phi is the azimuth round the antisolar direction
// of where the camera at C sees the light, from above the antisolar point (0, the bow's
// top: the light leaves the drop downwards) by its sides (90) to below it (180), left and
// right alike, as tablegen's droplet_phi.csv has it. In the plane across the light's
// direction S the light leaves along -(P - C) and down is -D, D = y - S.y S. A light from
// below (the water's reflection of the sun, L.y < 0) is the sun's mirror image: the same
// drops under it scatter to phi as the sun's do to 180 - phi.
#macro Iris__Phi_Fn(Iris__L, Iris__Cx, Iris__Cy, Iris__Cz)
  #local Iris__S = vnormalize(Iris__L);
  #local Iris__D = (y - Iris__S.y * Iris__S) / max(1e-12, vlength(y - Iris__S.y * Iris__S)) * (Iris__L.y < 0 ? -1 : 1);
  #local Iris__Dx = Iris__D.x; #local Iris__Dy = Iris__D.y; #local Iris__Dz = Iris__D.z;
  #local Iris__Sx = Iris__S.x; #local Iris__Sy = Iris__S.y; #local Iris__Sz = Iris__S.z;
  function(x, y, z) {
    acos(max(-1, min(1, ((x - Iris__Cx) * Iris__Dx + (y - Iris__Cy) * Iris__Dy + (z - Iris__Cz) * Iris__Dz) /
      max(1e-30, sqrt(max(0, pow(x - Iris__Cx, 2) + pow(y - Iris__Cy, 2) + pow(z - Iris__Cz, 2) -
                             pow((x - Iris__Cx) * Iris__Sx + (y - Iris__Cy) * Iris__Sy + (z - Iris__Cz) * Iris__Sz, 2))))))) / pi
  }
#end

// The in-scattering medium of a rain pass (or the preview): the rain's density, as its
// intervals' light has it (Interval, a function of the point and the eye:
// Iris__Interval_Fn), sampled at N intervals, times the pass's angular encoding. Light
// arrives along -sun and leaves towards the camera.
#macro Iris__Scattering(Iris__L, Iris__Cx, Iris__Cy, Iris__Cz, Iris__Sigma, Iris__Mask, Iris__Sun, Iris__Gains, Iris__N, Iris__Interval)
  // alpha / 180 deg, from 0 at the antisolar point to 1 at the sun (a value of 1 would
  // wrap to 0: only the one ray straight at the sun's centre)
  #local Iris__Alpha_W = function { pattern { gradient y warp { spherical } Iris__Light_Frame(Iris__L, Iris__Cx, Iris__Cy, Iris__Cz) } }
  media {
    Iris__Media_Sampling(Iris__N)
    #if (Iris__Pass_Kind = Iris__Kind_Light)
      // The light probe: isotropic, each light in a channel of its own (Iris__Rain_Copy),
      // lifted above the scene's light by the grey pass's gain (its base is subtracted).
      // Blue: the green light times the azimuth around the antisolar point / 360 deg
      // (0 right, 90 the bows' top, for a viewer facing away from the sun), from which
      // the compositor tells how much of each bow is in view and where the point lies.
      // The tint probe (Iris__Pass_Tint): density 1 in every channel.
      scattering { 1, rgb Iris__Sigma * Iris__Grey_Gain * Iris__Gain_Factor extinction 0 }
      density {
        #if (Iris__Pass_Tint)
          rgb 1
        #else
          gradient x color_map { [0 rgb <1, 1, 0>] [1 rgb <1, 1, 1>] }
          warp { spherical } Iris__Light_Frame(Iris__L, Iris__Cx, Iris__Cy, Iris__Cz)
        #end
      }
    #elseif (Iris__Pass_Kind = Iris__Kind_Grey & Iris__Pass_Phi)
      // The grey pass's phi variant (drops that are not spheres): channels S, S q, S q^2
      // with q = phi / 180 deg, as the grey pass encodes its angle.
      scattering { 1, rgb Iris__Sigma * Iris__Grey_Gain * Iris__Gain_Factor extinction 0 }
      #local Iris__Q = Iris__Phi_Fn(Iris__L, Iris__Cx, Iris__Cy, Iris__Cz);
      density {
        average
        density_map {
          [1 function { 0 } color_map { [0 rgb <3, 0, 0>] [1 rgb <3, 0, 0>] }]
          [1 function { Iris__Q(x, y, z) } color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]
          [1 function { pow(Iris__Q(x, y, z), 2) } color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
        }
      }
    #elseif (Iris__Pass_Kind = Iris__Kind_Grey & Iris__Pass_Fine)
      // The grey pass's fine variant, where the grey pass cannot centre its angle (a
      // working space other than linear, whose curve POV-Ray cannot take below 0):
      // channels S u+, S u-, S u^2 with u = alpha / 180 deg - tablegen's reference and
      // u+, u- its parts above and below 0. Each is >= 0 and 0 at the reference, near the
      // bows, where half floats keep the most digits; S is the grey pass's.
      #local Iris__R = Iris__Alpha_Ref_Deg / 180;
      scattering { 1, rgb Iris__Sigma * Iris__Grey_Gain * Iris__Gain_Factor extinction 0 }
      density {
        average
        density_map {
          [1 gradient y color_map { [0 rgb 0] [Iris__R rgb 0] [1 rgb <3 * (1 - Iris__R), 0, 0>] }
             warp { spherical } Iris__Light_Frame(Iris__L, Iris__Cx, Iris__Cy, Iris__Cz)]
          [1 gradient y color_map { [0 rgb <0, 3 * Iris__R, 0>] [Iris__R rgb 0] [1 rgb 0] }
             warp { spherical } Iris__Light_Frame(Iris__L, Iris__Cx, Iris__Cy, Iris__Cz)]
          [1 function { pow(Iris__Alpha_W(x, y, z) - Iris__R, 2) } color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
        }
      }
    #elseif (Iris__Pass_Kind = Iris__Kind_Grey)
      // Channels S, S u, S u^2 with u = alpha / 180 deg - Ref: "average" of three entries
      // weighted x3; u itself is the warp's pattern value, mapped linearly.
      // In a working space other than linear: Ref 0 or 1 and Sign such that all is >= 0.
      #local Iris__Ref = Iris__Grey_Ref();
      #local Iris__Sg = Iris__Grey_Sign();
      scattering { 1, rgb Iris__Sigma * Iris__Grey_Gain * Iris__Gain_Factor extinction 0 }
      density {
        average
        density_map {
          [1 function { 0 } color_map { [0 rgb <3, 0, 0>] [1 rgb <3, 0, 0>] }]
          [1 gradient y color_map { [0 rgb <0, -3 * Iris__Sg * Iris__Ref, 0>] [1 rgb <0, 3 * Iris__Sg * (1 - Iris__Ref), 0>] }
             warp { spherical } Iris__Light_Frame(Iris__L, Iris__Cx, Iris__Cy, Iris__Cz)]
          [1 function { pow(Iris__Alpha_W(x, y, z) - Iris__Ref, 2) } color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]
        }
      }
    #else
      // One band per channel: "average" of three channel-coloured densities (each
      // weighted x3) gives density (p0, p1, p2) / S_Max per channel.
      // df3 voxel v holds theta in [v, v+1) voxels; interpolate 1 puts voxel v's value at
      // x = v / N, so theta (rad) maps to x = theta / (N * voxel) - 0.5 / N, clamped to the
      // table (trilinear lookups wrap round at its last voxel).
      // (Voxels, not N: a macro's parameter is its caller's variable, and N is the media
      // samples the caller passes on to the rain's next copy)
      #local Iris__Voxels = Iris__Phase_Df3_Voxels;
      #local Iris__Per_W = 180 / (Iris__Voxels * Iris__Phase_Deg_Per_Voxel);
      #local Iris__Half = 0.5 / Iris__Voxels;
      #local Iris__X_Max = (Iris__Voxels - 1) / Iris__Voxels;
      #local Iris__Theta_X = function(x, y, z) { max(0, min(Iris__X_Max, (1 - Iris__Alpha_W(x, y, z)) * Iris__Per_W - Iris__Half)) }
      // Drops that are not spheres: the df3's y axis holds Iris__Phi_Bins slices of phi
      // (slice j's value at y = j / Nphi, as along x), phi from Iris__Phi_Fn.
      #ifdef (Iris__Phi_Bins)
        #local Iris__Nphi = Iris__Phi_Bins;
        #local Iris__Phi_Q = Iris__Phi_Fn(Iris__L, Iris__Cx, Iris__Cy, Iris__Cz);
        #local Iris__Phi_Y = function(x, y, z) { max(0, min((Iris__Nphi - 1) / Iris__Nphi, Iris__Phi_Q(x, y, z) - 0.5 / Iris__Nphi)) }
      #else
        #local Iris__Phi_Y = function(x, y, z) { 0.5 }
      #end
      #local Iris__K0 = Iris__Channel_Band[0]; #local Iris__K1 = Iris__Channel_Band[1]; #local Iris__K2 = Iris__Channel_Band[2];
      #local Iris__P0 = Iris__Phase_Pattern(Iris__K0);
      #local Iris__P1 = Iris__Phase_Pattern(Iris__K1);
      #local Iris__P2 = Iris__Phase_Pattern(Iris__K2);
      #local Iris__S0 = Iris__Band_Phase_Scale_Pov[Iris__K0] * Iris__Band_Qsca[Iris__K0];
      #local Iris__S1 = Iris__Band_Phase_Scale_Pov[Iris__K1] * Iris__Band_Qsca[Iris__K1];
      #local Iris__S2 = Iris__Band_Phase_Scale_Pov[Iris__K2] * Iris__Band_Qsca[Iris__K2];
      #local Iris__S_Max = max(Iris__S0, max(Iris__S1, Iris__S2));
      #if (Iris__Pass_Kind = Iris__Kind_Bands)
        #local Iris__Gain = <Iris__Band_Rain_Gain[Iris__K0], Iris__Band_Rain_Gain[Iris__K1], Iris__Band_Rain_Gain[Iris__K2]> * Iris__Gains * Iris__Gain_Factor;
      #else
        #local Iris__Gain = Iris__Gains;
      #end
      scattering { 1, rgb Iris__Sigma * Iris__S_Max * Iris__Gain extinction 0 }
      density {
        average
        density_map {
          [1 function { Iris__P0(Iris__Theta_X(x, y, z), Iris__Phi_Y(x, y, z), 0.5) } color_map { [0 rgb 0] [1 rgb <3 * Iris__S0 / Iris__S_Max, 0, 0>] }]
          [1 function { Iris__P1(Iris__Theta_X(x, y, z), Iris__Phi_Y(x, y, z), 0.5) } color_map { [0 rgb 0] [1 rgb <0, 3 * Iris__S1 / Iris__S_Max, 0>] }]
          [1 function { Iris__P2(Iris__Theta_X(x, y, z), Iris__Phi_Y(x, y, z), 0.5) } color_map { [0 rgb 0] [1 rgb <0, 0, 3 * Iris__S2 / Iris__S_Max>] }]
        }
      }
    #end
    density { function { Iris__Interval(x, y, z) } color_map { [0 rgb 0] [1 rgb Iris__Interval_Max] } }
    density { Iris__Mask }
    density { Iris__Sun }
  }
#end

// Corner I (0..7) of the box Lo..Hi.
#macro Iris__Box_Corner(Iris__Lo, Iris__Hi, Iris__I)
  <select(mod(Iris__I, 2) - 0.5, Iris__Lo.x, Iris__Hi.x), select(mod(div(Iris__I, 2), 2) - 0.5, Iris__Lo.y, Iris__Hi.y), select(div(Iris__I, 4) - 0.5, Iris__Lo.z, Iris__Hi.z)>
#end

// One copy of the rain, seen from one eye, with its extinction Ext and, when Lit, the
// light of this pass scattered: L towards the light, Light_Pos where the parallel light
// stands (its shadow rays test what lies between; POV-Ray lights no media with a
// shadowless light), Colour, Gains (per channel; a bands pass' band gains multiply them),
// Mask (a density: where that light reaches), Sun (a density: the light's transmittance
// through the rain), N (media samples) and Interval (the rain's density, Iris__Scattering).
// Casts: whether it dims the shadow rays of its own light and the scene's; Seen: 0 by
// every ray, 1 by camera rays only, 2 in reflections only. One container holds all the
// media a ray meets there: POV-Ray lights a ray's media with the lights of the object the
// ray leaves, so overlapping copies lit by different lights cannot work.
#macro Iris__Rain_Copy(Iris__Shape, Iris__Eye, Iris__Lit, Iris__L, Iris__Light_Pos, Iris__Colour, Iris__Gains, Iris__Sigma, Iris__Mask, Iris__Sun, Iris__N, Iris__Interval, Iris__Ext, Iris__Casts, Iris__Seen)
  #local Iris__Cx = Iris__Eye.x; #local Iris__Cy = Iris__Eye.y; #local Iris__Cz = Iris__Eye.z;
  #local Iris__Copy = object {
    Iris__Shape
    hollow
    // Every part of its surface's texture given: a scene's #default (a normal's bump_size
    // alone, a finish's reflection or highlights) would make it an error or a mirror.
    texture { pigment { rgbt 1 } normal { bumps 0 } finish { Iris__No_Default_Finish(0) } }
    interior {
      #if (Iris__Lit) Iris__Scattering(Iris__L, Iris__Cx, Iris__Cy, Iris__Cz, Iris__Sigma, Iris__Mask, Iris__Sun, Iris__Gains, Iris__N, Iris__Interval) #end
      media { Iris__Ext }
    }
    #if (Iris__Seen = 1) no_reflection #end
    #if (Iris__Seen = 2) no_image #end
    #if (!Iris__Casts) no_shadow #end
    // Radiosity's rays pass through the rain: the scene's indirect light is the same in
    // every pass (so their differences are the rain's light alone), and the rain's media
    // are not sampled by the many rays of each radiosity sample.
    no_radiosity
  }
  // The base passes put the container in the same light group, lit as the passes they are
  // the base of (no rain in it to scatter): a scene's own media inside the container are lit
  // by the group's lights alone (POV-Ray lights a ray's media by the lights of the object it
  // leaves), so they must be lit alike in a pass and its base, or their difference holds
  // them too (advanced/abyss.pov's sea, media2.pov's air: the bows off, the air darkened).
  // The light probe's base (Iris__Pass_Probe_Base) is lit as the probe is.
  #local Iris__Probe_Lights = (Iris__Pass_Kind = Iris__Kind_Light | (Iris__Pass_Kind = Iris__Kind_Base & Iris__Pass_Probe_Base));
  #if (Iris__Lit | Iris__Pass_Kind = Iris__Kind_Base)
    // The rain is lit by its own light, no other light of the scene; objects outside the
    // group still cast their shadows on it.
    light_group {
      #if (Iris__Probe_Lights)
        // The light probe (iris's pass_light): red, the sunlight as every rain pass
        // lights the rain; green, a light of the same strength at the rain's eye, which
        // nothing can shadow where the probe sees the rain (it sees only what the eye
        // sees directly: an object between them would hide that rain), walls that cut
        // through the rain's box included. The rain scatters both alike (isotropically):
        // their ratio says how much of the sunlight the scene's objects (a sky dome, a
        // cloud layer, a room) take from the rain.
        // (the tint probe: the light at the eye alone, white). The light stands a millionth
        // of the rain's box off the eye, towards the sun: a scene's media round the camera
        // have a sample at the eye itself, where a light there has no direction (POV-Ray
        // gives NaN: advanced/abyss.pov).
        #local Iris__Eye_Light = Iris__Eye + 1e-6 * vlength(max_extent(Iris__Shape) - min_extent(Iris__Shape)) * vnormalize(Iris__L);
        #if (!Iris__Pass_Tint)
          light_source { Iris__Light_Pos color rgb <1, 0, 0> parallel point_at Iris__Light_Pos - vnormalize(Iris__L) }
        #end
        #if (Iris__Pass_Tint)
          light_source { Iris__Eye_Light color rgb 1 }
        #else
          light_source { Iris__Eye_Light color rgb <0, 1, 1> }
        #end
      #else
        light_source { Iris__Light_Pos color Iris__Colour parallel point_at Iris__Light_Pos - vnormalize(Iris__L) }
      #end
      object { Iris__Copy }
      global_lights off
    }
  #else
    object { Iris__Copy }
  #end
#end

// The water's unpolarized reflectance for sunlight in band K (tablegen's table, at the
// sun's incidence on the level water).
#macro Iris__Water_R(Iris__K)
  #local Iris__I = degrees(acos(min(1, max(0, Iris_Sun_Dir.y)))) * Iris__Water_R_Steps / 90;
  #local Iris__J = min(Iris__Water_R_Steps - 1, floor(Iris__I));
  (Iris__Band_Water_R[Iris__K][Iris__J] + (Iris__I - Iris__J) * (Iris__Band_Water_R[Iris__K][Iris__J + 1] - Iris__Band_Water_R[Iris__K][Iris__J]))
#end

// The sunlight's way through the rain. POV-Ray would dim the light reaching a media
// sample by tracing a shadow ray through the rain and integrating every medium of its
// container along it at its media samples, the scattering medium's density
// included: three quarters of a rain pass (measured on the default scene), and its few
// samples dim the sunlight there by 5 % too much. So the rain is no_shadow wherever it is
// lit, other objects still shadow it, and each sample's density carries the transmittance
// instead: exp(-K * the density's integral along L), by the midpoint rule at
// Iris_Sun_Samples points from the sample to where the ray leaves the box Lo..Hi. At 8
// points the default scene's rain light is within 0.06 % of 64 points' (median; 0.2 % at
// the 99th percentile), and the transmittance within 2 % at any point of its curtain
// (tests/render/sun_transmittance.sh); a hollow or curved rain's edges cost up to half a step's
// depth each. Rain_F: the density in 0..1, zero outside the rain; L: unit vector towards
// the light; K: extinction per unit length at density 1. Returns a function of x, y, z.
// The way from a point towards L (a unit vector) to where it leaves the box Lo..Hi, as a
// function of the point (0 outside the box).
#macro Iris__Box_Exit(Iris__Lo, Iris__Hi, Iris__L)
  // The box's face the ray leaves by, per axis, and 1 / L along it (no face where L is
  // across that axis).
  #local Iris__Ax = (Iris__L.x > 0 ? Iris__Hi.x : Iris__Lo.x); #local Iris__Ay = (Iris__L.y > 0 ? Iris__Hi.y : Iris__Lo.y); #local Iris__Az = (Iris__L.z > 0 ? Iris__Hi.z : Iris__Lo.z);
  #local Iris__Ix = 0; #local Iris__Iy = 0; #local Iris__Iz = 0;
  #if (Iris__L.x != 0) #local Iris__Ix = 1 / Iris__L.x; #end
  #if (Iris__L.y != 0) #local Iris__Iy = 1 / Iris__L.y; #end
  #if (Iris__L.z != 0) #local Iris__Iz = 1 / Iris__L.z; #end
  #local Iris__Far = 1e30;
  function(x, y, z) {
    max(0, min(select(Iris__Ix, (Iris__Ax - x) * Iris__Ix, Iris__Far, (Iris__Ax - x) * Iris__Ix),
           min(select(Iris__Iy, (Iris__Ay - y) * Iris__Iy, Iris__Far, (Iris__Ay - y) * Iris__Iy), select(Iris__Iz, (Iris__Az - z) * Iris__Iz, Iris__Far, (Iris__Az - z) * Iris__Iz)))) }
#end

#macro Iris__Sun_T(Iris__Lo, Iris__Hi, Iris__L, Iris__K, Iris__Rain_F)
  #local Iris__N = Iris_Sun_Samples;
  #local Iris__Lx = Iris__L.x; #local Iris__Ly = Iris__L.y; #local Iris__Lz = Iris__L.z;
  #local Iris__Exit = Iris__Box_Exit(Iris__Lo, Iris__Hi, Iris__L)
  #local Iris__Along = function(x, y, z, Iris__Arg_D) {
    exp(-Iris__K * Iris__Arg_D / Iris__N * (0
      #for (Iris__I, 0, Iris__N - 1)
        + Iris__Rain_F(x + (Iris__I + 0.5) / Iris__N * Iris__Arg_D * Iris__Lx, y + (Iris__I + 0.5) / Iris__N * Iris__Arg_D * Iris__Ly, z + (Iris__I + 0.5) / Iris__N * Iris__Arg_D * Iris__Lz)
      #end
    )) }
  function { Iris__Along(x, y, z, Iris__Exit(x, y, z)) }
#end

// ---- media samples by optical depth ----------------------------------------------------
// POV-Ray's method 2 splits every ray's way through a rain's container into the same N
// intervals and takes each interval's light as its middle's, dimmed by the rain before
// that middle. Into rain the light a drop sends falls off along the ray: the view fades
// by the rain before the drop, and the sunlight reaching the drop by the rain it crossed,
// more deeply in. Across an interval the light goes nearly as exp(-X t), t from -1/2 to
// 1/2, X the interval's decay (its optical depth along the ray plus the change of the
// sunlight's along it); the midpoint rule gives it as 1, the integral is
// sinh(X / 2) / (X / 2): 1 % low at X = 0.5, 8.7 % at X = 1.5 (a slab of optical depth 3
// in 6 samples, the sun 120 deg from the view), 58 % at X = 5 (optical depth 10).
// So two things, both the same in every pass:
//   - the samples: N, when the scene does not declare Iris_Rain_Samples, such that no
//     interval of the camera's rays through the rain has an optical depth above
//     Iris_Rain_Interval_Depth (0.25), at least 6 and at most 256 (Iris__Rain_Depth
//     measures the rays, Iris__Rain_Samples_For chooses);
//   - the exponential: each media sample takes, for its light, the density its whole
//     interval's light asks (Iris__Interval_Fn), exact for rain whose density is linear
//     along the interval at any optical depth, where the container is a box or
//     Iris_Bow_Shell's shell; in other containers the midpoint rule stays as it is.

// The part t0 < t < t1 (t >= 0) of the line E + t D inside the box Lo..Hi, as <t0, t1>:
// t1 <= t0 when the line misses the box.
#macro Iris__Box_Span(Iris__E, Iris__D, Iris__Lo, Iris__Hi)
  #local Iris__Ea = array[3] { Iris__E.x, Iris__E.y, Iris__E.z };
  #local Iris__Da = array[3] { Iris__D.x, Iris__D.y, Iris__D.z };
  #local Iris__La = array[3] { Iris__Lo.x, Iris__Lo.y, Iris__Lo.z };
  #local Iris__Ha = array[3] { Iris__Hi.x, Iris__Hi.y, Iris__Hi.z };
  #local Iris__T0 = 0; #local Iris__T1 = 1e30;
  #for (Iris__A, 0, 2)
    #if (Iris__Da[Iris__A] = 0)
      #if (Iris__Ea[Iris__A] < Iris__La[Iris__A] | Iris__Ea[Iris__A] > Iris__Ha[Iris__A]) #local Iris__T1 = -1; #end
    #else
      #local Iris__U = (Iris__La[Iris__A] - Iris__Ea[Iris__A]) / Iris__Da[Iris__A]; #local Iris__V = (Iris__Ha[Iris__A] - Iris__Ea[Iris__A]) / Iris__Da[Iris__A];
      #local Iris__T0 = max(Iris__T0, min(Iris__U, Iris__V)); #local Iris__T1 = min(Iris__T1, max(Iris__U, Iris__V));
    #end
  #end
  <Iris__T0, Iris__T1>
#end

// The optical depth K * the integral of F along the ray E + t D (D a unit vector) through
// the box Lo..Hi, by the midpoint rule in 64 steps.
#macro Iris__Ray_Depth(Iris__E, Iris__D, Iris__Lo, Iris__Hi, Iris__K, Iris__F)
  #local Iris__S = Iris__Box_Span(Iris__E, Iris__D, Iris__Lo, Iris__Hi);
  #local Iris__Tau = 0;
  #if (Iris__S.v > Iris__S.u)
    #local Iris__M = 64;
    #local Iris__Len = Iris__S.v - Iris__S.u;
    #local Iris__Sum = 0;
    #for (Iris__J, 0, Iris__M - 1)
      #local Iris__P = Iris__E + (Iris__S.u + (Iris__J + 0.5) / Iris__M * Iris__Len) * Iris__D;
      #local Iris__Sum = Iris__Sum + Iris__F(Iris__P.x, Iris__P.y, Iris__P.z);
    #end
    #local Iris__Tau = Iris__K * Iris__Len / Iris__M * Iris__Sum;
  #end
  Iris__Tau
#end

// The largest optical depth a camera ray sees through the rain F (its density, zero
// outside it) in the box Lo..Hi, K the extinction per unit length at density 1. With
// Iris_Camera, over its view (16 x 12 rays from its corners in), and with Water (the
// water's height H) the same rays mirrored in the water, as the rain seen in it; without,
// over rays from the eye E to 6 x 6 x 6 points through the box. From its 64 steps a ray
// a step wide (1.5 % of its length) may be missed, and a dense streak between the rays.
#macro Iris__Rain_Depth(Iris__Lo, Iris__Hi, Iris__E, Iris__K, Iris__F, Iris__Water, Iris__H)
  #local Iris__Tau = 0;
  // Iris_Camera's view (a scene may declare Iris_Camera_Pos alone, for its own camera)
  #ifdef (Iris__Camera_Look_At)
    #local Iris__O = Iris_Camera_Pos;
    #local Iris__Fw = vnormalize(Iris__Camera_Look_At - Iris__O);
    #local Iris__Rt = vnormalize(vcross((abs(Iris__Fw.y) < 0.999 ? y : z), Iris__Fw));
    #local Iris__Up = vcross(Iris__Fw, Iris__Rt);
    #local Iris__Th = tan(radians(Iris__Camera_Angle / 2));
    #local Iris__Tv = Iris__Th * image_height / image_width;
    #local Iris__Nu = 16; #local Iris__Nv = 12;
    #for (Iris__I, 0, Iris__Nu - 1)
      #for (Iris__J, 0, Iris__Nv - 1)
        #local Iris__D = vnormalize(Iris__Fw + (2 * Iris__I / (Iris__Nu - 1) - 1) * Iris__Th * Iris__Rt + (2 * Iris__J / (Iris__Nv - 1) - 1) * Iris__Tv * Iris__Up);
        #local Iris__Tau = max(Iris__Tau, Iris__Ray_Depth(Iris__O, Iris__D, Iris__Lo, Iris__Hi, Iris__K, Iris__F));
        #if (Iris__Water & Iris__D.y < 0)
          #local Iris__Tau = max(Iris__Tau, Iris__Ray_Depth(<Iris__O.x, 2 * Iris__H - Iris__O.y, Iris__O.z>, <Iris__D.x, -Iris__D.y, Iris__D.z>, Iris__Lo, Iris__Hi, Iris__K, Iris__F));
        #end
      #end
    #end
  #else
    #for (Iris__I, 0, 215)
      #local Iris__P = Iris__Lo + (Iris__Hi - Iris__Lo) * <mod(Iris__I, 6), mod(div(Iris__I, 6), 6), div(Iris__I, 36)> / 5;
      #if (vlength(Iris__P - Iris__E) > 0)
        #local Iris__Tau = max(Iris__Tau, Iris__Ray_Depth(Iris__E, vnormalize(Iris__P - Iris__E), Iris__Lo, Iris__Hi, Iris__K, Iris__F));
      #end
    #end
  #end
  Iris__Tau
#end

// The media samples of a rain whose camera rays see optical depths up to Tau: the
// scene's Iris_Rain_Samples, or enough for intervals of Iris_Rain_Interval_Depth at most,
// 6 to 256; a warning when the intervals come out more than twice that deep.
#macro Iris__Rain_Samples_For(Iris__Tau)
  #local Iris__Aim = Iris_Rain_Interval_Depth;
  #local Iris__Want = max(Iris__Rain_Samples_Floor, ceil(Iris__Tau / Iris__Aim - 1e-9));
  #ifdef (Iris_Rain_Samples)
    #local Iris__N = Iris_Rain_Samples;
    #if (Iris__Tau / Iris__N > 2 * Iris__Aim)
      #warning concat("iris.inc: Iris_Rain_Samples=", str(Iris__N, 0, 0), " leaves this rain's intervals an optical depth of up to ",
                      str(Iris__Tau / Iris__N, 0, 2), " along the camera's rays (without it iris.inc takes ", str(min(Iris__Want, Iris__Rain_Samples_Cap), 0, 0),
                      ", ", str(Iris__Aim, 0, 2), " each): its light is off where its density changes along them")
    #end
  #else
    #local Iris__N = min(Iris__Want, Iris__Rain_Samples_Cap);
    #if (Iris__Want > Iris__Rain_Samples_Cap)
      #warning concat("iris.inc: this rain's optical depth along the camera's rays reaches ", str(Iris__Tau, 0, 1), ": its ",
                      str(Iris__Rain_Samples_Cap, 0, 0), " media samples, the most POV-Ray takes, leave intervals of up to ",
                      str(Iris__Tau / Iris__N, 0, 2), " (aim ", str(Iris__Aim, 0, 2), "), and its light is off where its density changes along them: ",
                      "end its box where its light comes from, or thin it")
    #end
  #end
  Iris__N
#end

// The density, over Iris__Interval_Max (a function in 0..1 of x, y, z), that a media sample
// of a ray from the eye E takes for the light of its whole interval. POV-Ray takes the
// interval's light as its middle's, dimmed to the middle. Against the middle, a point t
// along the interval (-ds/2..ds/2) has density rho(t), and its light is dimmed by
// exp(-a A(t)) more, A the density's integral from the middle to t along the ray:
// a = Kv + Ks s, the view's extinction per unit length at density 1 (Kv) and the
// sunlight's (Ks) times s, how much the sunlight's way to the point (through the box
// Lo_S..Hi_S towards L, as Iris__Sun_T) lengthens per unit along the ray. The interval's
// light is then that of a density
//   (1 / ds) integral rho(t) exp(-a A(t)) dt = (exp(a A-) - exp(-a A+)) / (a ds)
// (A+ and A- the density's integrals over the two halves, by the trapezoid rule from
// Rain_F at the middle and the two ends), times exp(Kv (rho(0) ds / 2 - A-)): POV-Ray
// dims the middle by the middle's own density over the first half. Exact for a density
// linear along the interval, at any optical depth; for thin rain the mean of the
// midpoint and trapezoid rules. Kind: what the container is (Iris__Container_Kind). In
// a box Lo..Hi the interval is the N-th part of the line's way through it from the eye
// on; in Iris_Bow_Shell's shell (Near to Far round E), of Far - Near, and the sunlight's
// part of the decay is left out (its way through the shell is not the box's: about a
// quarter of the view's for the shell's rays, which the sunlight leaves by the cone
// outside the secondary); elsewhere the density is Rain_F, the midpoint rule. A ray that
// ends on something inside the box is corrected for a longer interval's exponential,
// and its density averaged over a longer way: at most X^2 / 24 too bright, X the deepest
// interval's decay, which Iris_Rain_Interval_Depth keeps small. A density that changes
// across the sunlight's way is not followed.
#declare Iris__Interval_Max = 2;
// The token x, y or z (axis A) in a function's code.
#macro Iris__Axis_Token(Iris__A) #switch (Iris__A) #case (0) x #break #case (1) y #break #else z #end #end
#macro Iris__Interval_Fn(Iris__E, Iris__Kind, Iris__Lo, Iris__Hi, Iris__Near, Iris__Far, Iris__N, Iris__Kv, Iris__L, Iris__Lo_S, Iris__Hi_S, Iris__Ks, Iris__Rain_F)
  // The line from the eye through the sample, E + t (P - E), P at t = 1, crosses the box
  // Lo..Hi from t0 to t1: per axis (e: the eye, q = P - E), at (lo - e) / q and
  // (hi - e) / q, which is which fixed by the side of the slab the eye is on. Dt = t1 -
  // max(0, t0): the way in units of |P - E|, its N-th part an interval. Dt_R takes 1 / q.
  #local Iris__Ea = array[3] { Iris__E.x, Iris__E.y, Iris__E.z };
  #local Iris__Ca = array[3] { Iris__Lo.x - Iris__E.x, Iris__Lo.y - Iris__E.y, Iris__Lo.z - Iris__E.z };
  #local Iris__Da = array[3] { Iris__Hi.x - Iris__E.x, Iris__Hi.y - Iris__E.y, Iris__Hi.z - Iris__E.z };
  #local Iris__Dt_R = function(x, y, z) {
    min(1e30, 1e30
      #for (Iris__A, 0, 2)
        #if (Iris__Ca[Iris__A] > 0) , Iris__Da[Iris__A] * Iris__Axis_Token(Iris__A)
        #elseif (Iris__Da[Iris__A] < 0) , Iris__Ca[Iris__A] * Iris__Axis_Token(Iris__A)
        #else , select(Iris__Axis_Token(Iris__A), Iris__Ca[Iris__A] * Iris__Axis_Token(Iris__A), 1e30, Iris__Da[Iris__A] * Iris__Axis_Token(Iris__A))
        #end
      #end
    ) - max(0, 0
      #for (Iris__A, 0, 2)
        #if (Iris__Ca[Iris__A] > 0) , Iris__Ca[Iris__A] * Iris__Axis_Token(Iris__A)
        #elseif (Iris__Da[Iris__A] < 0) , Iris__Da[Iris__A] * Iris__Axis_Token(Iris__A)
        #end
      #end
    ) }
  #local Iris__Ex = Iris__Ea[0]; #local Iris__Ey = Iris__Ea[1]; #local Iris__Ez = Iris__Ea[2];
  // The sunlight's way from a point towards L to where it leaves the box Lo_S..Hi_S (as
  // Iris__Sun_T has it): its change across the interval, at the end minus at the start.
  #local Iris__Int_Exit = Iris__Box_Exit(Iris__Lo_S, Iris__Hi_S, Iris__L)
  // Int_Mean: H half an interval's length, G = a H, the decay over it; M the density at
  // the sample, N and P at the interval's ends.
  #local Iris__D_Max = Iris__Interval_Max;
  #local Iris__Kv2 = 0.5 * Iris__Kv;
  #local Iris__Int_Mean = function(Iris__Arg_H, Iris__Arg_G, Iris__Arg_M, Iris__Arg_N, Iris__Arg_P) {
    min(Iris__D_Max, select(abs(Iris__Arg_G) * (Iris__Arg_N + 2 * Iris__Arg_M + Iris__Arg_P) - 1e-6,
                      exp(Iris__Kv2 * Iris__Arg_H * (Iris__Arg_M - Iris__Arg_N)) * 0.25 * (Iris__Arg_N + 2 * Iris__Arg_M + Iris__Arg_P),
      (exp(min(30, Iris__Kv2 * Iris__Arg_H * (Iris__Arg_M - Iris__Arg_N) + 0.5 * Iris__Arg_G * (Iris__Arg_M + Iris__Arg_N)))
       - exp(max(-60, min(30, Iris__Kv2 * Iris__Arg_H * (Iris__Arg_M - Iris__Arg_N) - 0.5 * Iris__Arg_G * (Iris__Arg_M + Iris__Arg_P))))) / (2 * Iris__Arg_G))) / Iris__D_Max }
  // Int_Rain: Int_Mean with the density at the sample and at the interval's ends, D
  // (half an interval in t) either side of it; Int_Half: with the decay of the view and
  // the sunlight's change across the interval.
  #local Iris__Int_Rain = function(x, y, z, Iris__Arg_D, Iris__Arg_H, Iris__Arg_G) {
    Iris__Int_Mean(Iris__Arg_H, Iris__Arg_G, Iris__Rain_F(x, y, z),
         Iris__Rain_F(x - Iris__Arg_D * (x - Iris__Ex), y - Iris__Arg_D * (y - Iris__Ey), z - Iris__Arg_D * (z - Iris__Ez)),
         Iris__Rain_F(x + Iris__Arg_D * (x - Iris__Ex), y + Iris__Arg_D * (y - Iris__Ey), z + Iris__Arg_D * (z - Iris__Ez))) }
  #local Iris__Int_Half = function(x, y, z, Iris__Arg_D, Iris__Arg_H) {
    Iris__Int_Rain(x, y, z, Iris__Arg_D, Iris__Arg_H,
             Iris__Kv * Iris__Arg_H + 0.5 * Iris__Ks * (Iris__Int_Exit(x + Iris__Arg_D * (x - Iris__Ex), y + Iris__Arg_D * (y - Iris__Ey), z + Iris__Arg_D * (z - Iris__Ez))
                                      - Iris__Int_Exit(x - Iris__Arg_D * (x - Iris__Ex), y - Iris__Arg_D * (y - Iris__Ey), z - Iris__Arg_D * (z - Iris__Ez)))) }
  #local Iris__Int_At = function(x, y, z, Iris__Arg_D) { Iris__Int_Half(x, y, z, Iris__Arg_D, Iris__Arg_D * sqrt(pow(x - Iris__Ex, 2) + pow(y - Iris__Ey, 2) + pow(z - Iris__Ez, 2))) }
  #local Iris__Inv = 0.5 / Iris__N;
  #switch (Iris__Kind)
    #case (Iris__Container_Box)
      function { Iris__Int_At(x, y, z, Iris__Inv * max(0, Iris__Dt_R(1 / (x - Iris__Ex), 1 / (y - Iris__Ey), 1 / (z - Iris__Ez)))) }
    #break
    #case (Iris__Container_Shell)
      // Half an interval is (Far - Near) / 2N long; the view's decay alone.
      #local Iris__H_Shell = Iris__Inv * (Iris__Far - Iris__Near);
      function { Iris__Int_Rain(x, y, z, Iris__H_Shell / max(1e-30, sqrt(pow(x - Iris__Ex, 2) + pow(y - Iris__Ey, 2) + pow(z - Iris__Ez, 2))), Iris__H_Shell, Iris__Kv * Iris__H_Shell) }
    #break
    #else
      // The midpoint rule as POV-Ray has it.
      function { Iris__Rain_F(x, y, z) / Iris__D_Max }
  #end
#end

// What a rain's container is for the rays from eye E, as Iris__Interval_Fn takes it: a
// box (its inside, In, fills its bounding box Lo..Hi at 6 x 6 x 6 points), the Iris_Bow_Shell
// last made (its box, and E its eye), or neither.
#declare Iris__Container_Other = 0;
#declare Iris__Container_Box = 1;
#declare Iris__Container_Shell = 2;
#macro Iris__Container_Kind(Iris__E, Iris__In, Iris__Lo, Iris__Hi)
  #local Iris__Kind = Iris__Container_Box;
  #for (Iris__I, 0, 215)
    #local Iris__P = Iris__Lo + (Iris__Hi - Iris__Lo) * (<mod(Iris__I, 6), mod(div(Iris__I, 6), 6), div(Iris__I, 36)> + 0.5) / 6;
    #if (Iris__In(Iris__P.x, Iris__P.y, Iris__P.z) < 0.5) #local Iris__Kind = Iris__Container_Other; #end
  #end
  #ifdef (Iris__Shell_Eye)
    #local Iris__Scale = 1e-9 * (1 + vlength(Iris__Hi - Iris__Lo) + vlength(Iris__Lo));
    #if (Iris__Kind = Iris__Container_Other & vlength(Iris__Lo - Iris__Shell_Lo) < Iris__Scale & vlength(Iris__Hi - Iris__Shell_Hi) < Iris__Scale &
         vlength(Iris__E - Iris__Shell_Eye) < Iris__Scale)
      #local Iris__Kind = Iris__Container_Shell;
    #end
  #end
  Iris__Kind
#end

// Rain: a density block (the drops' density in 0..1 over world space). The rain is drawn
// as copies, each lit by one light and seen from one eye: with Iris_Water, the rain seen
// in the water is lit for the eye mirrored in it, and the sunlight the water reflects up
// lights the rain too (the reflection rainbow), as two more copies.
#macro Iris__Rain_Body(Iris__Shape, Iris__Camera_Pos, Iris__Sigma, Iris__Rain_Density, Iris__Rain_F)
  #ifndef (Iris_Sun_Dir) #error "iris.inc: call Iris_Sun before any Iris_Rain macro" #end
  Iris__Note_Polarizer()
  // The scene has rain (iris_scene.txt's "rain 1"): without it iris renders the scene pass alone.
  #if (Iris__Write_Info) #ifndef (Iris__Rain_Called)
    #fopen Iris__Info "iris_scene.txt" append
    #write (Iris__Info, "rain 1\n")
    #fclose Iris__Info
  #end #end
  #ifdef (Iris__Radiosity_Cache) #ifndef (Iris__Rain_Called)
    // A pass after the scene pass, its radiosity cache loaded (render_pass.sh): no
    // pretrace of its own, cached samples reused (the scene's radiosity block came first).
    global_settings { radiosity { pretrace_start 1 pretrace_end 1 always_sample off } }
  #end #end
  #declare Iris__Rain_Called = true;
  #local Iris__E = Iris__Rain_Eye(Iris__Camera_Pos);
  #local Iris__Lo = min_extent(Iris__Shape); #local Iris__Hi = max_extent(Iris__Shape);
  #ifdef (Iris__Water_Height) #local Iris__Water = true; #local Iris__H = Iris__Water_Height; #else #local Iris__Water = false; #local Iris__H = 0; #end
  // The media samples, from the optical depth the camera's rays see (the same in every
  // pass): Iris_Rain_Samples_Used and Iris_Rain_Depth_Seen tell the scene what was chosen.
  #local Iris__K = Iris__Sigma * Iris__Qext_Mean;
  #local Iris__In = function { pattern { object { Iris__Shape } } }
  #local Iris__Rain_In = function { Iris__In(x, y, z) * Iris__Rain_F(x, y, z) }
  #declare Iris_Rain_Depth_Seen = Iris__Rain_Depth(Iris__Lo, Iris__Hi, Iris__E, Iris__K, Iris__Rain_In, Iris__Water, Iris__H);
  // The bound that needs no rays: the box's diagonal at density 1 (make bench's cost of it).
  #declare Iris_Rain_Depth_Box = Iris__K * vlength(Iris__Hi - Iris__Lo);
  #declare Iris_Rain_Samples_Used = Iris__Rain_Samples_For(Iris_Rain_Depth_Seen);
  #local Iris__N = Iris_Rain_Samples_Used;
  // Extinction: the band mean in every pass, so that the scene behind the rain is dimmed
  // identically in the scene pass and in the rain passes it is subtracted from.
  // What POV-Ray shows (the scene pass, a preview) is dimmed by exp(-tau) in its output:
  // tau / gamma in working values. The passes the compositor decodes keep tau itself.
  #local Iris__Shown = (Iris__Pass_Kind = Iris__Kind_Scene | Iris__Pass_Kind = Iris__Kind_Preview);
  #local Iris__Kv = Iris__K / (Iris__Shown ? Iris__Ext_Gamma : 1);
  #local Iris__Extinction = media {
    Iris__Media_Sampling(Iris__N)
    absorption rgb Iris__Kv
    density { Iris__Rain_Density }
  }
  #local Iris__Lit = (Iris__Pass_Kind != Iris__Kind_Scene & Iris__Pass_Kind != Iris__Kind_Base);
  // The rays' way through the rain, for the midpoint rule's correction: above the water.
  #local Iris__Lo_V = <Iris__Lo.x, (Iris__Water ? max(Iris__Lo.y, Iris__H) : Iris__Lo.y), Iris__Lo.z>; #local Iris__Hi_V = Iris__Hi;
  #if (Iris__Light = 0)
    // The sun.
    #local Iris__L = Iris_Sun_Dir;
    #local Iris__Pos = Iris__Sun_Pos;
    #if (Iris__Pass_Kind = Iris__Kind_Preview) #local Iris__C = Iris__Sun_Colour; #else #local Iris__C = rgb 1; #end
    #local Iris__G = <1, 1, 1>;
    #local Iris__Mask = density { rgb 1 }
  #else
    // Sunlight reflected by the water, coming up from below: it reaches rain whose ray
    // back along it meets the water surface inside the region, with the water's
    // reflectance at the sun's incidence (in the bands passes' gains; the compositor gives
    // it to the grey pass per band).
    #if (!Iris__Water | !Iris_Reflection_Rainbow)
      #error "iris.inc: Iris__Light=1 (the sunlight the water reflects) needs Iris_Water and Iris_Reflection_Rainbow"
    #end
    #local Iris__Sx = Iris_Sun_Dir.x; #local Iris__Sy = Iris_Sun_Dir.y; #local Iris__Sz = Iris_Sun_Dir.z;
    #local Iris__L = <Iris__Sx, -Iris__Sy, Iris__Sz>;
    #local Iris__Region = function { pattern { object { Iris__Water_Region } } }
    #local Iris__Lit_From_Water = function(x, y, z) {
      select(y - Iris__H, 0, 0, Iris__Region(x + Iris__Sx * (y - Iris__H) / Iris__Sy, Iris__H, z + Iris__Sz * (y - Iris__H) / Iris__Sy)) }
    #local Iris__Mask = density { function { Iris__Lit_From_Water(x, y, z) } }
    // The light's shadow rays must stop short of the water (else the lake bed and the
    // ground under the water shadow it): its plane, across the light, is put where every
    // ray from the rain's bounding box meets it before the water surface. So terrain
    // between the water and the rain does not shadow this light either.
    #local Iris__Plane = 1e30;
    #for (Iris__I, 0, 7)
      #local Iris__P = Iris__Box_Corner(Iris__Lo, Iris__Hi, Iris__I);
      #local Iris__Plane = min(Iris__Plane, Iris__P.y * (1 / Iris__Sy - Iris__Sy) + Iris__Sx * Iris__P.x + Iris__Sz * Iris__P.z - Iris__H / Iris__Sy);
    #end
    #local Iris__Pos = (Iris__Plane - 1) * Iris__L;
    #local Iris__C = rgb 1;
    #if (Iris__Pass_Kind = Iris__Kind_Bands)
      #local Iris__G = <Iris__Water_R(Iris__Channel_Band[0]), Iris__Water_R(Iris__Channel_Band[1]), Iris__Water_R(Iris__Channel_Band[2])>;
    #else
      #local Iris__G = <1, 1, 1>;
    #end
  #end
  // The light's way through the rain: to Shape's box, or to the water coming up from it.
  #if (Iris__Light = 1) #local Iris__Lo = <Iris__Lo.x, max(Iris__Lo.y, Iris__H), Iris__Lo.z>; #end
  #if (Iris_Sun_Samples > 0)
    #local Iris__Sun_T_Fn = Iris__Sun_T(Iris__Lo, Iris__Hi, Iris__L, Iris__K, Iris__Rain_In)
    #local Iris__Sun = density { function { Iris__Sun_T_Fn(x, y, z) } }
    #local Iris__Casts = (Iris__Pass_Kind = Iris__Kind_Scene & Iris_Rain_Shadows);
    #local Iris__Ks = Iris__K;
  #else
    // POV-Ray's shadow rays through the extinction medium.
    #local Iris__Sun = density { rgb 1 }
    #local Iris__Casts = true;
    #local Iris__Ks = Iris__Kv;
  #end
  #local Iris__Kind = Iris__Container_Kind(Iris__E, Iris__In, Iris__Lo_V, Iris__Hi_V);
  #local Iris__Near = 0; #local Iris__Far = 0;
  #if (Iris__Kind = Iris__Container_Shell) #local Iris__Near = Iris__Shell_Near; #local Iris__Far = Iris__Shell_Far; #end
  #local Iris__Interval = Iris__Interval_Fn(Iris__E, Iris__Kind, Iris__Lo_V, Iris__Hi_V, Iris__Near, Iris__Far, Iris__N, Iris__Kv, Iris__L, Iris__Lo, Iris__Hi, Iris__Ks, Iris__Rain_F)
  #if (!Iris__Water)
    // The light probe sees the rain directly only (the bows' report counts that rain).
    Iris__Rain_Copy(Iris__Shape, Iris__E, Iris__Lit, Iris__L, Iris__Pos, Iris__C, Iris__G, Iris__Sigma, Iris__Mask, Iris__Sun, Iris__N, Iris__Interval, Iris__Extinction, Iris__Casts,
                    (Iris_Rain_Reflected & Iris__Pass_Kind != Iris__Kind_Light ? 0 : 1))
  #else
    // Seen in the water, from the mirrored eye: a shell round the eye is no shell round it.
    #local Iris__E_M = <Iris__E.x, 2 * Iris__H - Iris__E.y, Iris__E.z>;
    #local Iris__Kind_M = (Iris__Kind = Iris__Container_Shell ? Iris__Container_Other : Iris__Kind);
    #local Iris__Interval_M = Iris__Interval_Fn(Iris__E_M, Iris__Kind_M, Iris__Lo_V, Iris__Hi_V, 0, 0, Iris__N, Iris__Kv, Iris__L, Iris__Lo, Iris__Hi, Iris__Ks, Iris__Rain_F)
    // The rain seen directly, and the rain seen in the water, lit for the mirrored eye
    // (not in the light probe: its azimuths are the direct view's, for the bows' report).
    #local Iris__Lit_Mirrored = (Iris__Lit & Iris__Pass_Kind != Iris__Kind_Light);
    Iris__Rain_Copy(Iris__Shape, Iris__E, Iris__Lit, Iris__L, Iris__Pos, Iris__C, Iris__G, Iris__Sigma, Iris__Mask, Iris__Sun, Iris__N, Iris__Interval, Iris__Extinction, Iris__Casts, 1)
    Iris__Rain_Copy(Iris__Shape, Iris__E_M, Iris__Lit_Mirrored, Iris__L, Iris__Pos, Iris__C, Iris__G, Iris__Sigma, Iris__Mask, Iris__Sun, Iris__N, Iris__Interval_M, Iris__Extinction, false, 2)
  #end
#end

// A rain inside the Iris_Bow_Shell last made (its every point at 10 x 10 x 10 points over
// its box within the shell) takes the shell's fade (Iris__Shell_Fade) times its density,
// so that the shell's edges do not show; any other rain its density as given.
#macro Iris__Rain(Iris__R_Shape, Iris__R_Eye, Iris__R_Sigma, Iris__R_Rain, Iris__R_Rain_F)
  #local Iris__R_Faded = false;
  #ifdef (Iris__Shell_Fade)
    #local Iris__R_In = function { pattern { object { Iris__R_Shape } } }
    #local Iris__R_Lo = min_extent(Iris__R_Shape); #local Iris__R_Hi = max_extent(Iris__R_Shape);
    #local Iris__R_Faded = true; #local Iris__R_Seen = 0;
    #for (Iris__R_I, 0, 999)
      #local Iris__R_P = Iris__R_Lo + (Iris__R_Hi - Iris__R_Lo) * (<mod(Iris__R_I, 10), mod(div(Iris__R_I, 10), 10), div(Iris__R_I, 100)> + 0.5) / 10;
      #if (Iris__R_In(Iris__R_P.x, Iris__R_P.y, Iris__R_P.z) > 0.5)
        #local Iris__R_Seen = Iris__R_Seen + 1;
        #if (Iris__Shell_Outside(Iris__R_P.x, Iris__R_P.y, Iris__R_P.z) > 0) #local Iris__R_Faded = false; #end
      #end
    #end
    #if (Iris__R_Seen = 0) #local Iris__R_Faded = false; #end
  #end
  #if (Iris__R_Faded)
    #local Iris__R_F = function { Iris__Shell_Fade(x, y, z) * Iris__R_Rain_F(x, y, z) }
    Iris__Rain_Body(Iris__R_Shape, Iris__R_Eye, Iris__R_Sigma, density { function { Iris__R_F(x, y, z) } }, Iris__R_F)
  #else
    Iris__Rain_Body(Iris__R_Shape, Iris__R_Eye, Iris__R_Sigma, Iris__R_Rain, Iris__R_Rain_F)
  #end
#end

// The eye a rain macro was given: Iris_Eye means Iris_Camera's location; an eye away from
// Iris_Camera's is warned of (the bows would be drawn for a viewer who is not there).
#macro Iris__Rain_Eye(Iris__Camera_Pos)
  #local Iris__Given = Iris__Camera_Pos;
  #if (vlength(Iris__Given - Iris_Eye) = 0)
    #ifdef (Iris_Camera_Pos)
      #local Iris__Eye = Iris_Camera_Pos;
    #else
      #ifndef (Iris__Scene_Eye)
        #error "iris.inc: a rain macro was given Iris_Eye but neither Iris_Camera nor Iris_Scene_Sun has been called: call one first, or give the camera's location"
      #end
      #local Iris__Eye = Iris__Scene_Eye;
    #end
  #else
    #local Iris__Eye = Iris__Given;
    #ifdef (Iris_Camera_Pos)
      #if (vlength(Iris__Eye - Iris_Camera_Pos) > 1e-6 * (1 + vlength(Iris_Camera_Pos)))
        #warning concat("iris.inc: the rain is lit for an eye at <", vstr(3, Iris__Eye, ", ", 0, 3), "> but Iris_Camera is at <",
                        vstr(3, Iris_Camera_Pos, ", ", 0, 3), ">: the bows are drawn for a viewer who is not at the camera (pass Iris_Eye)")
      #end
    #end
  #end
  Iris__Eye
#end

#declare Iris__Shell_Fade_Deg = 4;
#declare Iris__Shell_Fade_Depth = 0.1;

// ---- placing the bow -----------------------------------------------------------------
// The bows' radii are the tables' (the middle band's, as the render's bows report takes
// them): tablegen writes the physics, this file none of it.
#macro Iris__Bow_Primary_Deg() Iris__Band_Bow1_Deg[div(Iris__Band_Count, 2)] #end
#macro Iris__Bow_Secondary_Deg() Iris__Band_Bow2_Deg[div(Iris__Band_Count, 2)] #end

// The frame of a perspective camera at Iris__E looking at Iris__L, its sky +y (or the
// scene's Iris_Bow_Sky, declared for a camera whose sky is another, as POV-Ray's sky):
// Iris__Bow_Sky_Dir (unit), Iris__Bow_V (the view's direction), _R (the image's right),
// _U (its up), all unit, as POV-Ray makes them from look_at and sky.
#macro Iris__Bow_Frame(Iris__E, Iris__L)
  #ifdef (Iris_Bow_Sky) #declare Iris__Bow_Sky_Dir = vnormalize(Iris_Bow_Sky); #else #declare Iris__Bow_Sky_Dir = y; #end
  #if (vlength(Iris__L - Iris__E) = 0) #error "iris.inc: Iris_Bow_Where / Iris_Bow_Sun: Look_At is at Eye" #end
  #declare Iris__Bow_V = vnormalize(Iris__L - Iris__E);
  #if (vlength(vcross(Iris__Bow_Sky_Dir, Iris__Bow_V)) < 1e-9)
    // Looking straight along the sky, POV-Ray keeps the camera's right vector as it was
    // (its default x, and says so): the image's up is then the view's direction times x.
    #if (vlength(vcross(x, Iris__Bow_V)) < 1e-9)
      #error "iris.inc: Iris_Bow_Where / Iris_Bow_Sun: the camera looks straight along its sky (Iris_Bow_Sky) and along x, which gives the image no up: give it another Look_At"
    #end
    #warning "iris.inc: Iris_Bow_Where / Iris_Bow_Sun: the camera looks straight along its sky; the image's right is taken as x, as POV-Ray takes its right vector then (a camera with another right: its bows fall elsewhere)"
    #declare Iris__Bow_R = vnormalize(x - vdot(x, Iris__Bow_V) * Iris__Bow_V);
  #else
    #declare Iris__Bow_R = vnormalize(vcross(Iris__Bow_Sky_Dir, Iris__Bow_V));
  #end
  #declare Iris__Bow_U = vcross(Iris__Bow_V, Iris__Bow_R);
#end

// The fraction of the circle Iris__Th deg round the unit direction Iris__A that lies inside
// the image of the frame Iris__Bow_Frame set, horizontal field of view Iris__Fov deg,
// aspect image_width / image_height (720 points round it).
#macro Iris__Bow_Circle_In_View(Iris__A, Iris__Th, Iris__Fov)
  #local Iris__Th_H = tan(radians(Iris__Fov / 2));
  #local Iris__Th_V = Iris__Th_H * image_height / image_width;
  #local Iris__P = vcross(Iris__A, (abs(Iris__A.y) < 0.9 ? y : x));
  #local Iris__P = vnormalize(Iris__P);
  #local Iris__Q = vcross(Iris__A, Iris__P);
  #local Iris__Seen = 0;
  #for (Iris__I, 0, 719)
    #local Iris__Psi = radians((Iris__I + 0.5) / 2);
    #local Iris__D = cos(radians(Iris__Th)) * Iris__A + sin(radians(Iris__Th)) * (cos(Iris__Psi) * Iris__P + sin(Iris__Psi) * Iris__Q);
    #local Iris__Z = vdot(Iris__D, Iris__Bow_V);
    #if (Iris__Z > 0)
      #if (abs(vdot(Iris__D, Iris__Bow_R)) <= Iris__Th_H * Iris__Z & abs(vdot(Iris__D, Iris__Bow_U)) <= Iris__Th_V * Iris__Z)
        #local Iris__Seen = Iris__Seen + 1;
      #end
    #end
  #end
  (Iris__Seen / 720)
#end

#declare Iris__Bow_Sun_Min_Deg = 1;
