// Persistence of Vision Ray Tracer Include File
// File: iris.inc
// Vers: 3.7
// Desc: Iris — physically based spectral rainbows in any POV-Ray scene: sun, rain media.
// Auth: the Iris project
//
// The scene renders as written, in RGB, with every POV-Ray feature; only the light the
// rain scatters is spectral. iris (make render) renders the scene in passes and weights the
// rain's light by the CIE matching functions and the sun's spectrum; without iris (plain
// povray) the scene renders as a preview, the rain's light in the three bands weighing
// most in sRGB. povray finds this file and the default tables by the two Library_Path=
// lines `iris --library-path` prints (installed: PREFIX/share/iris and its tables/).
// Every number about bands, droplets and the passes' encoding comes from the tables
// tablegen writes (iris_bands.inc in the table set: build/tables/, share/iris/tables/).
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
// Then: make render SCENE=/path/to/your.pov   (or iris +Iyour.pov +W640 +H480)
// For real drop sizes (fog, supernumerary bows), put your.tables beside your.pov with the
// tablegen options, e.g. "--model mie --sizes gamma --radius 20 --width 0.02": iris
// builds that table set for it. The macros below read whichever set they are given.
//
// Contents, in the order a scene uses them (each explained where it is defined below; all
// lengths in scene units, angles in degrees):
//   settings       Iris_Sun_Samples, Iris_Rain_Shadows, Iris_Rain_Reflected,
//                  Iris_Rain_Interval_Depth, Iris_Rain_Samples, Iris_Rain_Only,
//                  Iris_Reflection_Rainbow, Iris_Polarizer, Iris_Working_Gamma, Iris_Bow_Sky
//   the sun        Iris_Sun(Direction, Strength)      the parallel sun (Direction towards it)
//                  Iris_Sunlight(Direction)           the direct sun's colour, red at sunset
//                  Iris_Scene_Sun(Location, Colour, Eye)   the scene's own light as the sun
//   the camera     Iris_Camera(Location, Look_At, Angle)   optional: any camera works
//   water          Iris_Water(Height, Region)         still water: the bow seen in it, the
//                                                     reflection rainbow
//   the rain       Iris_Eye                           "the camera's location"
//                  Iris_Rain(Shape, Camera_Pos, Sigma)            uniform rain in Shape
//                  Iris_Rain_Map(Shape, Camera_Pos, Sigma, Df3)   density from a df3
//                  Iris_Rain_Fn(Shape, Camera_Pos, Sigma, Fn)     density Fn(x, y, z)
//                  Iris_Bow_Shell(Eye, Near, Far)     a shape holding just the bows
//   placing it     Iris_Bow_Where(Eye, Look_At, Angle, Sun_Dir)   where the bows fall
//                  Iris_Bow_Sun(Eye, Look_At, Angle)  a sun that puts the primary in view
//   surfaces       Iris_Matte, Iris_Colour(C)
// Iris_Sun and Iris_Scene_Sun declare Iris_Sun_Dir (the direction to the sun, unit).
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
// shadow, which make render's scene pass has. Thick rain: each ray through the rain is
// sampled at N points, N chosen from the optical depth the camera's rays see, and each
// sample's light is its interval's integral, not its midpoint's value: a uniform slab
// comes out within 0.1 % of its closed form at optical depths 0.1 to 10
// (tests/render/rain_samples.sh).

#ifndef (Iris__Inc_Temp)
#declare Iris__Inc_Temp = version;

// ---- names: iris.inc's own (tests/tools/sdlnames.c writes this block: build/bin/sdlnames rename povinc/iris.inc --part povinc/iris_internal.inc) ----
// Every macro parameter, #local, loop variable and function parameter in this file is
// private (Iris__*; a function's parameters Iris__Arg_*, nothing else's name), so a scene's
// names never meet them: POV-Ray refuses a function parameter the scene has declared, and
// a #local the scene has declared as a macro. A scene that declares one is told so here.
#macro Iris__Name_Clash(Iris__Name)
  #error concat("iris.inc: the scene declares ", Iris__Name, ", which iris.inc uses internally: rename it")
#end
// The functions' parameters, checked again at the start of each public macro.
#macro Iris__Check_Names()
  #ifdef (Iris__Arg_D) Iris__Name_Clash("Iris__Arg_D") #end
  #ifdef (Iris__Arg_G) Iris__Name_Clash("Iris__Arg_G") #end
  #ifdef (Iris__Arg_H) Iris__Name_Clash("Iris__Arg_H") #end
  #ifdef (Iris__Arg_M) Iris__Name_Clash("Iris__Arg_M") #end
  #ifdef (Iris__Arg_N) Iris__Name_Clash("Iris__Arg_N") #end
  #ifdef (Iris__Arg_P) Iris__Name_Clash("Iris__Arg_P") #end
  #ifdef (Iris__Arg_T) Iris__Name_Clash("Iris__Arg_T") #end
#end
Iris__Check_Names()
// The macros' parameters, #locals and loop variables.
#ifdef (Iris__A) Iris__Name_Clash("Iris__A") #end
#ifdef (Iris__Aim) Iris__Name_Clash("Iris__Aim") #end
#ifdef (Iris__Along) Iris__Name_Clash("Iris__Along") #end
#ifdef (Iris__Alpha_W) Iris__Name_Clash("Iris__Alpha_W") #end
#ifdef (Iris__Angle) Iris__Name_Clash("Iris__Angle") #end
#ifdef (Iris__Ax) Iris__Name_Clash("Iris__Ax") #end
#ifdef (Iris__Ay) Iris__Name_Clash("Iris__Ay") #end
#ifdef (Iris__Az) Iris__Name_Clash("Iris__Az") #end
#ifdef (Iris__BH_A) Iris__Name_Clash("Iris__BH_A") #end
#ifdef (Iris__BH_Alpha) Iris__Name_Clash("Iris__BH_Alpha") #end
#ifdef (Iris__BH_Ax) Iris__Name_Clash("Iris__BH_Ax") #end
#ifdef (Iris__BH_Ay) Iris__Name_Clash("Iris__BH_Ay") #end
#ifdef (Iris__BH_Az) Iris__Name_Clash("Iris__BH_Az") #end
#ifdef (Iris__BH_Ex) Iris__Name_Clash("Iris__BH_Ex") #end
#ifdef (Iris__BH_Ey) Iris__Name_Clash("Iris__BH_Ey") #end
#ifdef (Iris__BH_Eye) Iris__Name_Clash("Iris__BH_Eye") #end
#ifdef (Iris__BH_Ez) Iris__Name_Clash("Iris__BH_Ez") #end
#ifdef (Iris__BH_F) Iris__Name_Clash("Iris__BH_F") #end
#ifdef (Iris__BH_Far) Iris__Name_Clash("Iris__BH_Far") #end
#ifdef (Iris__BH_Fd) Iris__Name_Clash("Iris__BH_Fd") #end
#ifdef (Iris__BH_H) Iris__Name_Clash("Iris__BH_H") #end
#ifdef (Iris__BH_Hi) Iris__Name_Clash("Iris__BH_Hi") #end
#ifdef (Iris__BH_Hi0) Iris__Name_Clash("Iris__BH_Hi0") #end
#ifdef (Iris__BH_Hi1) Iris__Name_Clash("Iris__BH_Hi1") #end
#ifdef (Iris__BH_K) Iris__Name_Clash("Iris__BH_K") #end
#ifdef (Iris__BH_Lo) Iris__Name_Clash("Iris__BH_Lo") #end
#ifdef (Iris__BH_Lo0) Iris__Name_Clash("Iris__BH_Lo0") #end
#ifdef (Iris__BH_Lo1) Iris__Name_Clash("Iris__BH_Lo1") #end
#ifdef (Iris__BH_N) Iris__Name_Clash("Iris__BH_N") #end
#ifdef (Iris__BH_Near) Iris__Name_Clash("Iris__BH_Near") #end
#ifdef (Iris__BH_R) Iris__Name_Clash("Iris__BH_R") #end
#ifdef (Iris__BH_Shell) Iris__Name_Clash("Iris__BH_Shell") #end
#ifdef (Iris__BH_Step) Iris__Name_Clash("Iris__BH_Step") #end
#ifdef (Iris__BH_Tol) Iris__Name_Clash("Iris__BH_Tol") #end
#ifdef (Iris__BH_W) Iris__Name_Clash("Iris__BH_W") #end
#ifdef (Iris__BS_Angle) Iris__Name_Clash("Iris__BS_Angle") #end
#ifdef (Iris__BS_Eye) Iris__Name_Clash("Iris__BS_Eye") #end
#ifdef (Iris__BS_H) Iris__Name_Clash("Iris__BS_H") #end
#ifdef (Iris__BS_In) Iris__Name_Clash("Iris__BS_In") #end
#ifdef (Iris__BS_Look_At) Iris__Name_Clash("Iris__BS_Look_At") #end
#ifdef (Iris__BS_P) Iris__Name_Clash("Iris__BS_P") #end
#ifdef (Iris__BS_Sun) Iris__Name_Clash("Iris__BS_Sun") #end
#ifdef (Iris__BW_A) Iris__Name_Clash("Iris__BW_A") #end
#ifdef (Iris__BW_Angle) Iris__Name_Clash("Iris__BW_Angle") #end
#ifdef (Iris__BW_Eye) Iris__Name_Clash("Iris__BW_Eye") #end
#ifdef (Iris__BW_Hz) Iris__Name_Clash("Iris__BW_Hz") #end
#ifdef (Iris__BW_In) Iris__Name_Clash("Iris__BW_In") #end
#ifdef (Iris__BW_Look_At) Iris__Name_Clash("Iris__BW_Look_At") #end
#ifdef (Iris__BW_P) Iris__Name_Clash("Iris__BW_P") #end
#ifdef (Iris__BW_Pt) Iris__Name_Clash("Iris__BW_Pt") #end
#ifdef (Iris__BW_Px) Iris__Name_Clash("Iris__BW_Px") #end
#ifdef (Iris__BW_Right) Iris__Name_Clash("Iris__BW_Right") #end
#ifdef (Iris__BW_S) Iris__Name_Clash("Iris__BW_S") #end
#ifdef (Iris__BW_St) Iris__Name_Clash("Iris__BW_St") #end
#ifdef (Iris__BW_Sun) Iris__Name_Clash("Iris__BW_Sun") #end
#ifdef (Iris__BW_T) Iris__Name_Clash("Iris__BW_T") #end
#ifdef (Iris__BW_Up) Iris__Name_Clash("Iris__BW_Up") #end
#ifdef (Iris__BW_Vt) Iris__Name_Clash("Iris__BW_Vt") #end
#ifdef (Iris__BW_Z) Iris__Name_Clash("Iris__BW_Z") #end
#ifdef (Iris__C) Iris__Name_Clash("Iris__C") #end
#ifdef (Iris__C0) Iris__Name_Clash("Iris__C0") #end
#ifdef (Iris__C1) Iris__Name_Clash("Iris__C1") #end
#ifdef (Iris__Ca) Iris__Name_Clash("Iris__Ca") #end
#ifdef (Iris__Camera_Pos) Iris__Name_Clash("Iris__Camera_Pos") #end
#ifdef (Iris__Casts) Iris__Name_Clash("Iris__Casts") #end
#ifdef (Iris__Cc) Iris__Name_Clash("Iris__Cc") #end
#ifdef (Iris__Ce) Iris__Name_Clash("Iris__Ce") #end
#ifdef (Iris__Colour) Iris__Name_Clash("Iris__Colour") #end
#ifdef (Iris__Copy) Iris__Name_Clash("Iris__Copy") #end
#ifdef (Iris__Cs) Iris__Name_Clash("Iris__Cs") #end
#ifdef (Iris__Cx) Iris__Name_Clash("Iris__Cx") #end
#ifdef (Iris__Cy) Iris__Name_Clash("Iris__Cy") #end
#ifdef (Iris__Cz) Iris__Name_Clash("Iris__Cz") #end
#ifdef (Iris__D) Iris__Name_Clash("Iris__D") #end
#ifdef (Iris__D_Max) Iris__Name_Clash("Iris__D_Max") #end
#ifdef (Iris__Da) Iris__Name_Clash("Iris__Da") #end
#ifdef (Iris__Df3) Iris__Name_Clash("Iris__Df3") #end
#ifdef (Iris__Diffuse) Iris__Name_Clash("Iris__Diffuse") #end
#ifdef (Iris__Dir) Iris__Name_Clash("Iris__Dir") #end
#ifdef (Iris__Direction) Iris__Name_Clash("Iris__Direction") #end
#ifdef (Iris__Dt_R) Iris__Name_Clash("Iris__Dt_R") #end
#ifdef (Iris__Dx) Iris__Name_Clash("Iris__Dx") #end
#ifdef (Iris__Dy) Iris__Name_Clash("Iris__Dy") #end
#ifdef (Iris__Dz) Iris__Name_Clash("Iris__Dz") #end
#ifdef (Iris__E) Iris__Name_Clash("Iris__E") #end
#ifdef (Iris__E_M) Iris__Name_Clash("Iris__E_M") #end
#ifdef (Iris__Ea) Iris__Name_Clash("Iris__Ea") #end
#ifdef (Iris__Ex) Iris__Name_Clash("Iris__Ex") #end
#ifdef (Iris__Exit) Iris__Name_Clash("Iris__Exit") #end
#ifdef (Iris__Ext) Iris__Name_Clash("Iris__Ext") #end
#ifdef (Iris__Extinction) Iris__Name_Clash("Iris__Extinction") #end
#ifdef (Iris__Ey) Iris__Name_Clash("Iris__Ey") #end
#ifdef (Iris__Eye) Iris__Name_Clash("Iris__Eye") #end
#ifdef (Iris__Eye_Light) Iris__Name_Clash("Iris__Eye_Light") #end
#ifdef (Iris__Ez) Iris__Name_Clash("Iris__Ez") #end
#ifdef (Iris__F) Iris__Name_Clash("Iris__F") #end
#ifdef (Iris__Far) Iris__Name_Clash("Iris__Far") #end
#ifdef (Iris__Fn) Iris__Name_Clash("Iris__Fn") #end
#ifdef (Iris__Fov) Iris__Name_Clash("Iris__Fov") #end
#ifdef (Iris__Fw) Iris__Name_Clash("Iris__Fw") #end
#ifdef (Iris__G) Iris__Name_Clash("Iris__G") #end
#ifdef (Iris__G0) Iris__Name_Clash("Iris__G0") #end
#ifdef (Iris__G1) Iris__Name_Clash("Iris__G1") #end
#ifdef (Iris__Gain) Iris__Name_Clash("Iris__Gain") #end
#ifdef (Iris__Gains) Iris__Name_Clash("Iris__Gains") #end
#ifdef (Iris__Given) Iris__Name_Clash("Iris__Given") #end
#ifdef (Iris__H) Iris__Name_Clash("Iris__H") #end
#ifdef (Iris__H_Shell) Iris__Name_Clash("Iris__H_Shell") #end
#ifdef (Iris__Ha) Iris__Name_Clash("Iris__Ha") #end
#ifdef (Iris__Half) Iris__Name_Clash("Iris__Half") #end
#ifdef (Iris__Height) Iris__Name_Clash("Iris__Height") #end
#ifdef (Iris__Hi) Iris__Name_Clash("Iris__Hi") #end
#ifdef (Iris__Hi_S) Iris__Name_Clash("Iris__Hi_S") #end
#ifdef (Iris__Hi_V) Iris__Name_Clash("Iris__Hi_V") #end
#ifdef (Iris__I) Iris__Name_Clash("Iris__I") #end
#ifdef (Iris__In) Iris__Name_Clash("Iris__In") #end
#ifdef (Iris__Int_At) Iris__Name_Clash("Iris__Int_At") #end
#ifdef (Iris__Int_Exit) Iris__Name_Clash("Iris__Int_Exit") #end
#ifdef (Iris__Int_Half) Iris__Name_Clash("Iris__Int_Half") #end
#ifdef (Iris__Int_Mean) Iris__Name_Clash("Iris__Int_Mean") #end
#ifdef (Iris__Int_Rain) Iris__Name_Clash("Iris__Int_Rain") #end
#ifdef (Iris__Interval) Iris__Name_Clash("Iris__Interval") #end
#ifdef (Iris__Interval_M) Iris__Name_Clash("Iris__Interval_M") #end
#ifdef (Iris__Inv) Iris__Name_Clash("Iris__Inv") #end
#ifdef (Iris__Ix) Iris__Name_Clash("Iris__Ix") #end
#ifdef (Iris__Iy) Iris__Name_Clash("Iris__Iy") #end
#ifdef (Iris__Iz) Iris__Name_Clash("Iris__Iz") #end
#ifdef (Iris__J) Iris__Name_Clash("Iris__J") #end
#ifdef (Iris__K) Iris__Name_Clash("Iris__K") #end
#ifdef (Iris__K0) Iris__Name_Clash("Iris__K0") #end
#ifdef (Iris__K1) Iris__Name_Clash("Iris__K1") #end
#ifdef (Iris__K2) Iris__Name_Clash("Iris__K2") #end
#ifdef (Iris__Kind) Iris__Name_Clash("Iris__Kind") #end
#ifdef (Iris__Kind_M) Iris__Name_Clash("Iris__Kind_M") #end
#ifdef (Iris__Ks) Iris__Name_Clash("Iris__Ks") #end
#ifdef (Iris__Kv) Iris__Name_Clash("Iris__Kv") #end
#ifdef (Iris__Kv2) Iris__Name_Clash("Iris__Kv2") #end
#ifdef (Iris__L) Iris__Name_Clash("Iris__L") #end
#ifdef (Iris__La) Iris__Name_Clash("Iris__La") #end
#ifdef (Iris__Len) Iris__Name_Clash("Iris__Len") #end
#ifdef (Iris__Light_Pos) Iris__Name_Clash("Iris__Light_Pos") #end
#ifdef (Iris__Lit) Iris__Name_Clash("Iris__Lit") #end
#ifdef (Iris__Lit_From_Water) Iris__Name_Clash("Iris__Lit_From_Water") #end
#ifdef (Iris__Lit_Mirrored) Iris__Name_Clash("Iris__Lit_Mirrored") #end
#ifdef (Iris__Lo) Iris__Name_Clash("Iris__Lo") #end
#ifdef (Iris__Lo_S) Iris__Name_Clash("Iris__Lo_S") #end
#ifdef (Iris__Lo_V) Iris__Name_Clash("Iris__Lo_V") #end
#ifdef (Iris__Location) Iris__Name_Clash("Iris__Location") #end
#ifdef (Iris__Look_At) Iris__Name_Clash("Iris__Look_At") #end
#ifdef (Iris__Lx) Iris__Name_Clash("Iris__Lx") #end
#ifdef (Iris__Ly) Iris__Name_Clash("Iris__Ly") #end
#ifdef (Iris__Lz) Iris__Name_Clash("Iris__Lz") #end
#ifdef (Iris__M) Iris__Name_Clash("Iris__M") #end
#ifdef (Iris__Mask) Iris__Name_Clash("Iris__Mask") #end
#ifdef (Iris__N) Iris__Name_Clash("Iris__N") #end
#ifdef (Iris__Name) Iris__Name_Clash("Iris__Name") #end
#ifdef (Iris__Near) Iris__Name_Clash("Iris__Near") #end
#ifdef (Iris__Nphi) Iris__Name_Clash("Iris__Nphi") #end
#ifdef (Iris__Nu) Iris__Name_Clash("Iris__Nu") #end
#ifdef (Iris__Nv) Iris__Name_Clash("Iris__Nv") #end
#ifdef (Iris__O) Iris__Name_Clash("Iris__O") #end
#ifdef (Iris__P) Iris__Name_Clash("Iris__P") #end
#ifdef (Iris__P0) Iris__Name_Clash("Iris__P0") #end
#ifdef (Iris__P1) Iris__Name_Clash("Iris__P1") #end
#ifdef (Iris__P2) Iris__Name_Clash("Iris__P2") #end
#ifdef (Iris__Per_W) Iris__Name_Clash("Iris__Per_W") #end
#ifdef (Iris__Phi_Q) Iris__Name_Clash("Iris__Phi_Q") #end
#ifdef (Iris__Phi_Y) Iris__Name_Clash("Iris__Phi_Y") #end
#ifdef (Iris__Plane) Iris__Name_Clash("Iris__Plane") #end
#ifdef (Iris__Pos) Iris__Name_Clash("Iris__Pos") #end
#ifdef (Iris__Probe) Iris__Name_Clash("Iris__Probe") #end
#ifdef (Iris__Probe_Lights) Iris__Name_Clash("Iris__Probe_Lights") #end
#ifdef (Iris__Psi) Iris__Name_Clash("Iris__Psi") #end
#ifdef (Iris__Q) Iris__Name_Clash("Iris__Q") #end
#ifdef (Iris__R) Iris__Name_Clash("Iris__R") #end
#ifdef (Iris__R_Eye) Iris__Name_Clash("Iris__R_Eye") #end
#ifdef (Iris__R_F) Iris__Name_Clash("Iris__R_F") #end
#ifdef (Iris__R_Faded) Iris__Name_Clash("Iris__R_Faded") #end
#ifdef (Iris__R_Hi) Iris__Name_Clash("Iris__R_Hi") #end
#ifdef (Iris__R_I) Iris__Name_Clash("Iris__R_I") #end
#ifdef (Iris__R_In) Iris__Name_Clash("Iris__R_In") #end
#ifdef (Iris__R_Lo) Iris__Name_Clash("Iris__R_Lo") #end
#ifdef (Iris__R_P) Iris__Name_Clash("Iris__R_P") #end
#ifdef (Iris__R_Rain) Iris__Name_Clash("Iris__R_Rain") #end
#ifdef (Iris__R_Rain_F) Iris__Name_Clash("Iris__R_Rain_F") #end
#ifdef (Iris__R_Seen) Iris__Name_Clash("Iris__R_Seen") #end
#ifdef (Iris__R_Shape) Iris__Name_Clash("Iris__R_Shape") #end
#ifdef (Iris__R_Sigma) Iris__Name_Clash("Iris__R_Sigma") #end
#ifdef (Iris__Rain_Density) Iris__Name_Clash("Iris__Rain_Density") #end
#ifdef (Iris__Rain_F) Iris__Name_Clash("Iris__Rain_F") #end
#ifdef (Iris__Rain_Fn) Iris__Name_Clash("Iris__Rain_Fn") #end
#ifdef (Iris__Rain_In) Iris__Name_Clash("Iris__Rain_In") #end
#ifdef (Iris__Ref) Iris__Name_Clash("Iris__Ref") #end
#ifdef (Iris__Region) Iris__Name_Clash("Iris__Region") #end
#ifdef (Iris__Rt) Iris__Name_Clash("Iris__Rt") #end
#ifdef (Iris__S) Iris__Name_Clash("Iris__S") #end
#ifdef (Iris__S0) Iris__Name_Clash("Iris__S0") #end
#ifdef (Iris__S1) Iris__Name_Clash("Iris__S1") #end
#ifdef (Iris__S2) Iris__Name_Clash("Iris__S2") #end
#ifdef (Iris__S_Max) Iris__Name_Clash("Iris__S_Max") #end
#ifdef (Iris__Sc) Iris__Name_Clash("Iris__Sc") #end
#ifdef (Iris__Scale) Iris__Name_Clash("Iris__Scale") #end
#ifdef (Iris__Seen) Iris__Name_Clash("Iris__Seen") #end
#ifdef (Iris__Sg) Iris__Name_Clash("Iris__Sg") #end
#ifdef (Iris__Shape) Iris__Name_Clash("Iris__Shape") #end
#ifdef (Iris__Shown) Iris__Name_Clash("Iris__Shown") #end
#ifdef (Iris__Sigma) Iris__Name_Clash("Iris__Sigma") #end
#ifdef (Iris__Size) Iris__Name_Clash("Iris__Size") #end
#ifdef (Iris__Strength) Iris__Name_Clash("Iris__Strength") #end
#ifdef (Iris__Sum) Iris__Name_Clash("Iris__Sum") #end
#ifdef (Iris__Sun) Iris__Name_Clash("Iris__Sun") #end
#ifdef (Iris__Sun_T_Fn) Iris__Name_Clash("Iris__Sun_T_Fn") #end
#ifdef (Iris__Sx) Iris__Name_Clash("Iris__Sx") #end
#ifdef (Iris__Sy) Iris__Name_Clash("Iris__Sy") #end
#ifdef (Iris__Sz) Iris__Name_Clash("Iris__Sz") #end
#ifdef (Iris__T0) Iris__Name_Clash("Iris__T0") #end
#ifdef (Iris__T1) Iris__Name_Clash("Iris__T1") #end
#ifdef (Iris__Tau) Iris__Name_Clash("Iris__Tau") #end
#ifdef (Iris__Th) Iris__Name_Clash("Iris__Th") #end
#ifdef (Iris__Th_H) Iris__Name_Clash("Iris__Th_H") #end
#ifdef (Iris__Th_V) Iris__Name_Clash("Iris__Th_V") #end
#ifdef (Iris__Theta_X) Iris__Name_Clash("Iris__Theta_X") #end
#ifdef (Iris__Tv) Iris__Name_Clash("Iris__Tv") #end
#ifdef (Iris__U) Iris__Name_Clash("Iris__U") #end
#ifdef (Iris__Up) Iris__Name_Clash("Iris__Up") #end
#ifdef (Iris__V) Iris__Name_Clash("Iris__V") #end
#ifdef (Iris__V0) Iris__Name_Clash("Iris__V0") #end
#ifdef (Iris__V1) Iris__Name_Clash("Iris__V1") #end
#ifdef (Iris__Voxels) Iris__Name_Clash("Iris__Voxels") #end
#ifdef (Iris__W0) Iris__Name_Clash("Iris__W0") #end
#ifdef (Iris__W1) Iris__Name_Clash("Iris__W1") #end
#ifdef (Iris__Want) Iris__Name_Clash("Iris__Want") #end
#ifdef (Iris__Water) Iris__Name_Clash("Iris__Water") #end
#ifdef (Iris__Ws_P0) Iris__Name_Clash("Iris__Ws_P0") #end
#ifdef (Iris__Ws_P1) Iris__Name_Clash("Iris__Ws_P1") #end
#ifdef (Iris__Ws_Png) Iris__Name_Clash("Iris__Ws_Png") #end
#ifdef (Iris__Ws_Version) Iris__Name_Clash("Iris__Ws_Version") #end
#ifdef (Iris__X) Iris__Name_Clash("Iris__X") #end
#ifdef (Iris__X_Max) Iris__Name_Clash("Iris__X_Max") #end
#ifdef (Iris__Xc) Iris__Name_Clash("Iris__Xc") #end
#ifdef (Iris__Z) Iris__Name_Clash("Iris__Z") #end
// ---- end of names ----

// ---- settings: declare any of them before including iris.inc to change it ------------
// Iris_Sun_Samples: points at which the sunlight's way through the rain to each media
// sample is sampled, for its transmittance (8); 0: POV-Ray's own shadow rays through the
// rain (slow).
#ifndef (Iris_Sun_Samples) #declare Iris_Sun_Samples = 8; #end
// Iris_Rain_Shadows: the rain shadows the scene's lights (true); with Iris_Sun_Samples > 0
// only where the rain is not lit: the scene pass (iris's base pass sets it false, to match
// the rain passes).
#ifndef (Iris_Rain_Shadows) #declare Iris_Rain_Shadows = true; #end
// Iris_Rain_Reflected: the rain is seen in the scene's mirrors too (true); false: only
// directly (no_reflection), where its angle is exact (mirrors other than Iris_Water see it
// at the direct ray's angle).
#ifndef (Iris_Rain_Reflected) #declare Iris_Rain_Reflected = true; #end
// Iris_Rain_Interval_Depth: the optical depth each of a ray's media intervals through the
// rain may have (0.25), from which each rain macro chooses its samples (Iris_Rain_Samples).
#ifndef (Iris_Rain_Interval_Depth) #declare Iris_Rain_Interval_Depth = 0.25; #end
// Iris_Rain_Samples (no default): media samples per ray through rain, the same in every
// pass. By default each rain macro chooses them from its optical depth along the camera's
// rays (Iris_Camera's view, else every ray from Camera_Pos through the shape's box):
// intervals of at most Iris_Rain_Interval_Depth, at least 6 and at most 256, past which it
// warns. A number 1..256 fixes it (warned of when it leaves intervals over twice that
// depth). Each macro then declares Iris_Rain_Samples_Used, Iris_Rain_Depth_Seen (the
// largest optical depth along those rays) and Iris_Rain_Depth_Box (its box's diagonal at
// full density).
// Iris_Rain_Only: the scene black, the rain's light alone (false; iris's RAIN_ONLY=1).
#ifndef (Iris_Rain_Only) #declare Iris_Rain_Only = false; #end
// Iris_Reflection_Rainbow: the sunlight Iris_Water reflects lights the rain (true).
#ifndef (Iris_Reflection_Rainbow) #declare Iris_Reflection_Rainbow = true; #end
// Iris_Polarizer (no default): a linear polarizer on the camera, its axis in deg
// counter-clockwise from the image's horizontal (clock * 180 turns it in an animation);
// iris's POLARIZER overrides it. The scene pass records it for the compositor, which
// applies it (POV-Ray knows no polarization).
// Iris_Working_Gamma (no default): the scene's working colour space, 0 for sRGB or a
// gamma, when iris.inc's probe of it cannot tell (it says so).
// Iris_Bow_Sky (no default): the camera's sky, for Iris_Bow_Where and Iris_Bow_Sun, when
// it is not +y.

// Everything else of Iris's is in iris_internal.inc (Iris__ names; a scene never uses
// them): the tables, the passes iris renders, the rain's media.
#include "iris_internal.inc"

// ---- the sun -------------------------------------------------------------------------
// Direction: towards the sun (any length). Strength: the sun's irradiance in POV-Ray units
// (1 lights a white Iris_Matte surface facing the sun to 1 in POV-Ray's output, at any
// assumed_gamma), a number or a colour: the surfaces see that RGB colour, the rain that
// colour's spectrum (the compositor upsamples it with tablegen's bases, times the
// illuminant). It lights the scene and the rain; a scene with a sun of its own uses
// Iris_Scene_Sun instead. A Strength that is Iris_Sunlight(Direction) times a number K is
// natural sunlight: the surfaces see its colour, the rain K times its spectrum (whatever
// ILLUMINANT says). With ILLUMINANT=sun every Strength is times Iris_Sunlight(Direction).
#macro Iris_Sun(Iris__Direction, Iris__Strength) Iris__Check_Names()
  #local Iris__Cs = color Iris__Strength; // a number becomes grey; filter and transmit are dropped
  #local Iris__S = <Iris__Cs.red, Iris__Cs.green, Iris__Cs.blue>;
  #local Iris__D = vnormalize(Iris__Direction);
  Iris__Probe_Working_Space()
  #local Iris__K = Iris__Sunlight_Multiple(Iris__D, Iris__S);
  #if (Iris__K >= 0)
    #declare Iris__Sun_Spectrum = <Iris__K, Iris__K, Iris__K>;
    #local Iris__Seen = Iris__S;
  #elseif (Iris__Sunlight)
    #declare Iris__Sun_Spectrum = Iris__S;
    #local Iris__L = Iris_Sunlight(Iris__D);
    #local Iris__Seen = Iris__S * Iris__L;
  #else
    #local Iris__Seen = Iris__S;
  #end
  Iris__Set_Sun(Iris__D, rgb Iris__Seen, Iris__D * Iris__Sun_Distance)
  light_source {
    Iris_Sun_Dir * Iris__Sun_Distance
    Iris__Encode_Colour(Iris__Sun_Colour)
    parallel
    point_at <0, 0, 0>
  }
#end

// Iris_Sunlight(Direction): the direct sun's light arriving from Direction (towards the sun,
// any length), as a linear RGB colour relative to the sun above the atmosphere (luminance
// 1 there; about 0.79 with the sun 60 deg high, 0.13 at 5 deg, 0.01 at 1 deg, red; black
// below the horizon): tablegen's Iris__Sunlight_Rgb for the table set's air
// (atmosphere.csv: --turbidity, --angstrom, --ozone, --water-vapour, --altitude),
// interpolated in elevation. Use it anywhere as a colour; as Iris_Sun's Strength (times a
// number) the rain is lit by the same light's spectrum.
#macro Iris_Sunlight(Iris__Direction) Iris__Check_Names()
  #ifndef (Iris__Sunlight_Rgb)
    #error "iris.inc: these tables have no Iris__Sunlight_Rgb (made by an older tablegen): run make tables"
  #end
  #local Iris__D = vnormalize(Iris__Direction);
  #local Iris__E = degrees(asin(min(1, max(-1, Iris__D.y))));
  #if (Iris__E < 0)
    #local Iris__C = <0, 0, 0>;
  #else
    #local Iris__X = Iris__E * Iris__Sunlight_Steps_Per_Deg;
    #local Iris__J = min(floor(Iris__X), dimension_size(Iris__Sunlight_Rgb, 1) - 2);
    #local Iris__F = Iris__X - Iris__J;
    #local Iris__C = Iris__Sunlight_Rgb[Iris__J] * (1 - Iris__F) + Iris__Sunlight_Rgb[Iris__J + 1] * Iris__F;
  #end
  #declare Iris__Sunlight_Dir = Iris__D;
  #declare Iris__Sunlight_Colour = Iris__C;
  Iris__C
#end

// Iris_Scene_Sun(Location, Colour, Eye): the rain's sun is the scene's own light_source at
// Location with Colour (copy both from it); Eye: where the camera is. It adds no light to
// the scene: the rain alone is lit, by a parallel light from Location's direction as seen
// from Eye, standing at Location, so that what lies beyond the scene's sun (the sky dome
// it sits in, a cloud layer above it) shadows the rain no more than it shadows the scene.
// Colour is taken as POV-Ray takes it in this scene (through its assumed_gamma), so the
// rain is lit as the scene's surfaces are. Iris_Eye then means Eye in the rain macros.
#macro Iris_Scene_Sun(Iris__Location, Iris__Colour, Iris__Eye) Iris__Check_Names()
  #local Iris__Cs = color Iris__Colour;
  #local Iris__Ce = rgb <Iris__Cs.red, Iris__Cs.green, Iris__Cs.blue>;
  #if (vlength(Iris__Location - Iris__Eye) = 0) #error "iris.inc: Iris_Scene_Sun's Location is at its Eye: give the scene's light_source location and the camera's" #end
  #if (Iris__Sunlight)
    #error "iris.inc: ILLUMINANT=sun lights the scene through Iris_Sun, but this scene's sun is Iris_Scene_Sun, the scene's own light_source: give it the colour Iris_Sunlight(Direction) and leave ILLUMINANT out, or use Iris_Sun"
  #end
  #declare Iris__Scene_Eye = Iris__Eye;
  Iris__Probe_Working_Space()
  Iris__Set_Sun(vnormalize(Iris__Location - Iris__Eye), Iris__Decode_Colour(Iris__Ce), Iris__Location)
#end

// ---- the camera ----------------------------------------------------------------------
// Iris_Camera(Location, Look_At, Angle): a perspective camera at Location looking at
// Look_At, its sky +y, Angle its horizontal field of view (deg); declares Iris_Camera_Pos,
// which the rain macros take for Iris_Eye. Optional: any camera statement works (give the
// rain macros its location then).
#macro Iris_Camera(Iris__Location, Iris__Look_At, Iris__Angle) Iris__Check_Names()
  #declare Iris_Camera_Pos = Iris__Location;
  #declare Iris__Camera_Look_At = Iris__Look_At;
  #declare Iris__Camera_Angle = Iris__Angle;
  Iris__Note_View()
  camera {
    perspective
    location Iris__Location
    right x * image_width / image_height
    up y
    angle Iris__Angle
    look_at Iris__Look_At
  }
#end

// ---- water ---------------------------------------------------------------------------
// Iris_Water(Height, Region): still water, its surface at y = Height inside Region (any
// object reaching above and below Height: a box, a cylinder, a prism for a lake's shore).
// Call it after Iris_Sun and before the rain macros. The water mirrors the scene with
// POV-Ray's Fresnel reflection (ior Iris__Water_Ior), and for the rain:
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
#macro Iris_Water(Iris__Height, Iris__Region) Iris__Check_Names()
  #ifndef (Iris_Sun_Dir) #error "iris.inc: call Iris_Sun before Iris_Water" #end
  #ifdef (Iris__Water_Height) #error "iris.inc: Iris_Water is called twice: Iris takes one water plane" #end
  #ifdef (Iris__Rain_Called)
    #error "iris.inc: call Iris_Water before the rain macros: the rain is lit for the water"
  #end
  #if (Iris_Sun_Dir.y <= 0) #error "iris.inc: Iris_Water needs the sun above the horizon" #end
  #declare Iris__Water_Height = Iris__Height;
  #declare Iris__Water_Region = object { Iris__Region };
  intersection {
    plane { y, Iris__Height }
    object { Iris__Region }
    texture {
      pigment { Iris__Water_Body }
      normal { bumps 0 }
      finish { Iris__No_Default_Finish(1) reflection { 0, 1 fresnel on } conserve_energy }
    }
    interior { ior Iris__Water_Ior }
  }
  #if (Iris__Write_Info)
    #fopen Iris__Info "iris_scene.txt" append
    #write (Iris__Info, "water ", str(Iris__Height, 0, 9), " ", str(Iris_Reflection_Rainbow, 0, 0), "\n")
    #fclose Iris__Info
  #end
#end

// ---- the rain ------------------------------------------------------------------------
// Iris_Eye: pass it as a rain macro's Camera_Pos for "the camera's location" (Iris_Camera's).
#declare Iris_Eye = <-1.5e30, 2.5e30, -3.5e30>;

// Iris_Rain(Shape, Camera_Pos, Sigma): fill Shape (any object) with rain; Camera_Pos is
// where the camera is, as the rain's scattering angle is measured from it (Iris_Eye: the
// camera Iris_Camera made, or Iris_Scene_Sun's Eye); Sigma the drops' geometric
// cross-section per unit volume (1/scene unit): the rain's optical depth along a way of
// length L is Sigma * Qext * L, Qext the tables' (1 in geometric optics, about 2 in wave
// optics). Call it after the sun (and Iris_Water); each rain macro may be called often.
#macro Iris_Rain(Iris__Shape, Iris__Camera_Pos, Iris__Sigma) Iris__Check_Names()
  Iris__Rain(Iris__Shape, Iris__Camera_Pos, Iris__Sigma, density { rgb 1 }, function { 1 })
#end

// Df3: a density file (e.g. "rain_curtain.df3" from raingen) stretched over Shape's
// bounding box.
#macro Iris_Rain_Map(Iris__Shape, Iris__Camera_Pos, Iris__Sigma, Iris__Df3) Iris__Check_Names()
  #local Iris__Lo = min_extent(Iris__Shape);
  #local Iris__Size = max_extent(Iris__Shape) - Iris__Lo;
  #local Iris__Rain_F = function { pattern { density_file df3 Iris__Df3 interpolate 1 scale Iris__Size translate Iris__Lo } }
  Iris__Rain(Iris__Shape, Iris__Camera_Pos, Iris__Sigma,
    density { density_file df3 Iris__Df3 interpolate 1 scale Iris__Size translate Iris__Lo }, Iris__Rain_F)
#end

// Fn: the density as a function of world x, y, z in 0..1.
#macro Iris_Rain_Fn(Iris__Shape, Iris__Camera_Pos, Iris__Sigma, Iris__Fn) Iris__Check_Names()
  #local Iris__Rain_Fn = function(x, y, z) { Iris__Fn(x, y, z) }
  Iris__Rain(Iris__Shape, Iris__Camera_Pos, Iris__Sigma, density { function { Iris__Rain_Fn(x, y, z) } }, Iris__Rain_Fn)
#end

// The part of a spherical shell round Eye, Near to Far away, in which the bows are seen:
// full from 4 deg inside the primary to 4 deg outside the secondary of every band (the
// tables' Iris__Band_Bow1_Deg and _Bow2_Deg), round the antisolar point of the sun set
// before it. Rain there shows both bows whole, with Alexander's dark band, and nothing
// elsewhere: Iris_Rain(Iris_Bow_Shell(Eye, 300, 600), Eye, 0.002). Its edges do not show:
// the rain macros give a rain inside it the density Iris__Shell_Fade, falling smoothly
// (6t^5 - 15t^4 + 10t^3, flat at both ends) to 0 over Iris__Shell_Fade_Deg more each way
// and over the first and last Iris__Shell_Fade_Depth / 2 of its depth (its optical depth
// along each ray 1 - Iris__Shell_Fade_Depth / 2 of a full shell's).
#macro Iris_Bow_Shell(Iris__BH_Eye, Iris__BH_Near, Iris__BH_Far) Iris__Check_Names()
  #ifndef (Iris_Sun_Dir) #error "iris.inc: call Iris_Sun (or Iris_Scene_Sun) before Iris_Bow_Shell" #end
  #if (Iris__BH_Near < 0 | Iris__BH_Far <= Iris__BH_Near) #error "iris.inc: Iris_Bow_Shell needs 0 <= Near < Far" #end
  #local Iris__BH_A = -vnormalize(Iris_Sun_Dir);
  #local Iris__BH_Lo = 180; #local Iris__BH_Hi = 0;
  #for (Iris__BH_K, 0, Iris__Band_Count - 1)
    #local Iris__BH_Lo = min(Iris__BH_Lo, Iris__Band_Bow1_Deg[Iris__BH_K]);
    #local Iris__BH_Hi = max(Iris__BH_Hi, Iris__Band_Bow2_Deg[Iris__BH_K]);
  #end
  // Full density from Lo1 to Hi1, none beyond Lo0 and Hi0.
  #local Iris__BH_Lo1 = max(1 + Iris__Shell_Fade_Deg, Iris__BH_Lo - 4); #local Iris__BH_Hi1 = min(89 - Iris__Shell_Fade_Deg, Iris__BH_Hi + 4);
  #local Iris__BH_Lo0 = Iris__BH_Lo1 - Iris__Shell_Fade_Deg; #local Iris__BH_Hi0 = Iris__BH_Hi1 + Iris__Shell_Fade_Deg;
  #local Iris__BH_H = 1.01 * Iris__BH_Far;
  #local Iris__BH_Shell = intersection {
    sphere { Iris__BH_Eye, Iris__BH_Far }
    #if (Iris__BH_Near > 0) sphere { Iris__BH_Eye, Iris__BH_Near inverse } #end
    cone { Iris__BH_Eye, 0, Iris__BH_Eye + Iris__BH_H * Iris__BH_A, Iris__BH_H * tan(radians(Iris__BH_Hi0)) }
    cone { Iris__BH_Eye, 0, Iris__BH_Eye + Iris__BH_H * Iris__BH_A, Iris__BH_H * tan(radians(Iris__BH_Lo0)) inverse }
  }
  // The fade: the angle from the antisolar point (deg) and the distance from the eye.
  #local Iris__BH_Ex = Iris__BH_Eye.x; #local Iris__BH_Ey = Iris__BH_Eye.y; #local Iris__BH_Ez = Iris__BH_Eye.z;
  #local Iris__BH_Ax = Iris__BH_A.x; #local Iris__BH_Ay = Iris__BH_A.y; #local Iris__BH_Az = Iris__BH_A.z;
  #local Iris__BH_W = Iris__Shell_Fade_Depth / 2 * (Iris__BH_Far - Iris__BH_Near);
  #local Iris__BH_N = Iris__BH_Near; #local Iris__BH_F = Iris__BH_Far;
  #local Iris__BH_Fd = Iris__Shell_Fade_Deg;
  #local Iris__BH_R = function(x, y, z) { sqrt(pow(x - Iris__BH_Ex, 2) + pow(y - Iris__BH_Ey, 2) + pow(z - Iris__BH_Ez, 2)) }
  #local Iris__BH_Alpha = function(x, y, z) {
    degrees(acos(max(-1, min(1, ((x - Iris__BH_Ex) * Iris__BH_Ax + (y - Iris__BH_Ey) * Iris__BH_Ay + (z - Iris__BH_Ez) * Iris__BH_Az)
                                / max(1e-30, Iris__BH_R(x, y, z)))))) }
  #local Iris__BH_Step = function(Iris__Arg_T) { pow(max(0, min(1, Iris__Arg_T)), 3) * (10 - 15 * max(0, min(1, Iris__Arg_T)) + 6 * pow(max(0, min(1, Iris__Arg_T)), 2)) }
  // (Redeclared by each Iris_Bow_Shell: the rain macros take the last one's.)
  #ifdef (Iris__Shell_Fade) #undef Iris__Shell_Fade #end
  #ifdef (Iris__Shell_Outside) #undef Iris__Shell_Outside #end
  #declare Iris__Shell_Fade = function(x, y, z) {
    Iris__BH_Step((Iris__BH_Alpha(x, y, z) - Iris__BH_Lo0) / Iris__BH_Fd) * Iris__BH_Step((Iris__BH_Hi0 - Iris__BH_Alpha(x, y, z)) / Iris__BH_Fd)
    * Iris__BH_Step((Iris__BH_R(x, y, z) - Iris__BH_N) / Iris__BH_W) * Iris__BH_Step((Iris__BH_F - Iris__BH_R(x, y, z)) / Iris__BH_W) }
  // Above 0 where a point lies clearly outside the shell (a rain not inside it).
  #local Iris__BH_Tol = 1e-6 * (1 + Iris__BH_Far);
  #declare Iris__Shell_Outside = function(x, y, z) {
    max(Iris__BH_Lo0 - 0.01 - Iris__BH_Alpha(x, y, z), Iris__BH_Alpha(x, y, z) - Iris__BH_Hi0 - 0.01,
        Iris__BH_N - Iris__BH_Tol - Iris__BH_R(x, y, z), Iris__BH_R(x, y, z) - Iris__BH_F - Iris__BH_Tol) }
  // The rain macros know it by its box: each ray from Eye crosses it from Near to Far.
  #declare Iris__Shell_Lo = min_extent(Iris__BH_Shell); #declare Iris__Shell_Hi = max_extent(Iris__BH_Shell);
  #declare Iris__Shell_Eye = Iris__BH_Eye; #declare Iris__Shell_Near = Iris__BH_Near; #declare Iris__Shell_Far = Iris__BH_Far;
  object { Iris__BH_Shell }
#end

// ---- placing the bow -----------------------------------------------------------------
// Iris_Bow_Where(Eye, Look_At, Angle_Deg, Sun_Dir): where the bows fall for a perspective
// camera at Eye looking at Look_At (sky +y) with horizontal field of view Angle_Deg (its
// angle), the image's aspect image_width / image_height, lit by a sun in the direction
// Sun_Dir (towards the sun; for a scene's own light, its location - Eye). Says it in one
// #debug line and declares Iris_Bow_Antisolar (unit), Iris_Bow_Antisolar_Off_Deg (from the
// view's direction), Iris_Bow_Antisolar_X / _Y (the pixel it projects to, as the render's
// bows report counts them; only when in front of the camera), Iris_Bow_Primary_In_View
// and Iris_Bow_Secondary_In_View (the fraction 0..1 of each circle inside the image).
#macro Iris_Bow_Where(Iris__BW_Eye, Iris__BW_Look_At, Iris__BW_Angle, Iris__BW_Sun) Iris__Check_Names()
  #if (vlength(Iris__BW_Sun) = 0) #error "iris.inc: Iris_Bow_Where's Sun_Dir is <0, 0, 0>: give the direction to the sun" #end
  Iris__Bow_Frame(Iris__BW_Eye, Iris__BW_Look_At)
  #declare Iris_Bow_Antisolar = -vnormalize(Iris__BW_Sun);
  #local Iris__BW_A = Iris_Bow_Antisolar;
  #local Iris__BW_Z = vdot(Iris__BW_A, Iris__Bow_V);
  #declare Iris_Bow_Antisolar_Off_Deg = degrees(acos(max(-1, min(1, Iris__BW_Z))));
  #local Iris__BW_Right = degrees(atan2(vdot(Iris__BW_A, Iris__Bow_R), Iris__BW_Z));
  #local Iris__BW_Up = degrees(atan2(vdot(Iris__BW_A, Iris__Bow_U), vlength(<Iris__BW_Z, vdot(Iris__BW_A, Iris__Bow_R), 0>)));
  #local Iris__BW_P = Iris__Bow_Primary_Deg();
  #local Iris__BW_S = Iris__Bow_Secondary_Deg();
  #declare Iris_Bow_Primary_In_View = Iris__Bow_Circle_In_View(Iris__BW_A, Iris__BW_P, Iris__BW_Angle);
  #declare Iris_Bow_Secondary_In_View = Iris__Bow_Circle_In_View(Iris__BW_A, Iris__BW_S, Iris__BW_Angle);
  #if (Iris__BW_Z > 1e-9)
    #local Iris__BW_T = tan(radians(Iris__BW_Angle / 2));
    #declare Iris_Bow_Antisolar_X = (1 + vdot(Iris__BW_A, Iris__Bow_R) / Iris__BW_Z / Iris__BW_T) * image_width / 2;
    #declare Iris_Bow_Antisolar_Y = (1 - vdot(Iris__BW_A, Iris__Bow_U) / Iris__BW_Z / (Iris__BW_T * image_height / image_width)) * image_height / 2;
    #if (Iris_Bow_Antisolar_X >= 0 & Iris_Bow_Antisolar_X <= image_width & Iris_Bow_Antisolar_Y >= 0 & Iris_Bow_Antisolar_Y <= image_height)
      #local Iris__BW_In = " in the view";
    #else
      #local Iris__BW_In = " outside the view";
    #end
    #local Iris__BW_Px = concat(", pixel (", str(Iris_Bow_Antisolar_X, 0, 1), ", ", str(Iris_Bow_Antisolar_Y, 0, 1), ")", Iris__BW_In);
  #else
    #ifdef (Iris_Bow_Antisolar_X) #undef Iris_Bow_Antisolar_X #end
    #ifdef (Iris_Bow_Antisolar_Y) #undef Iris_Bow_Antisolar_Y #end
    #local Iris__BW_Px = ", behind the camera (it looks towards the sun's side)";
  #end
  #if (Iris__BW_Up < 0) #local Iris__BW_Vt = "below"; #else #local Iris__BW_Vt = "above"; #end
  #if (Iris__BW_Right < 0) #local Iris__BW_Hz = "left"; #else #local Iris__BW_Hz = "right"; #end
  #if (Iris_Bow_Primary_In_View > 0)
    #local Iris__BW_Pt = concat("in view, ", str(100 * Iris_Bow_Primary_In_View, 0, 0), " % of its circle");
  #else
    #local Iris__BW_Pt = "not in view";
  #end
  #if (Iris_Bow_Secondary_In_View > 0)
    #local Iris__BW_St = concat("in view, ", str(100 * Iris_Bow_Secondary_In_View, 0, 0), " % of its circle");
  #else
    #local Iris__BW_St = "not in view";
  #end
  // In pieces: POV-Ray cuts a message at about 200 characters; one line all the same.
  // Said once, by the pass at the image's own size (iris's other passes are other sizes).
  #if (Iris__Pass_Kind = Iris__Kind_Scene | Iris__Pass_Kind = Iris__Kind_Preview)
  #debug concat("iris.inc: Iris_Bow_Where: the antisolar point is ", str(abs(Iris__BW_Up), 0, 1), " deg ", Iris__BW_Vt, " and ",
    str(abs(Iris__BW_Right), 0, 1), " deg ", Iris__BW_Hz, " of the view's centre")
  #debug concat(" (", str(Iris_Bow_Antisolar_Off_Deg, 0, 1), " deg from the view's direction", Iris__BW_Px, ")")
  #debug concat("; primary (", str(Iris__BW_P, 0, 1), " deg) ", Iris__BW_Pt)
  #debug concat("; secondary (", str(Iris__BW_S, 0, 1), " deg) ", Iris__BW_St, "\n")
  #end
#end

// Iris_Bow_Sun(Eye, Look_At, Angle_Deg): the direction to the sun (unit) that puts the
// primary across the view of that camera (as Iris_Bow_Where takes it): the antisolar point
// straight below the view's centre by the primary's angle, so the primary's top crosses
// the centre: Iris_Sun(Iris_Bow_Sun(Eye, Look_At, 95), 1). A camera looking up by more than
// the primary's angle would need a sun below the horizon: then the sun just above it
// (Iris__Bow_Sun_Min_Deg) straight behind the camera, the primary low in the view, and a
// #warning if even that leaves it out of view.
#macro Iris_Bow_Sun(Iris__BS_Eye, Iris__BS_Look_At, Iris__BS_Angle) Iris__Check_Names()
  Iris__Bow_Frame(Iris__BS_Eye, Iris__BS_Look_At)
  #local Iris__BS_P = radians(Iris__Bow_Primary_Deg());
  #local Iris__BS_Sun = vnormalize(sin(Iris__BS_P) * Iris__Bow_U - cos(Iris__BS_P) * Iris__Bow_V);
  #if (vdot(Iris__BS_Sun, Iris__Bow_Sky_Dir) < sin(radians(Iris__Bow_Sun_Min_Deg)))
    // The sun on the view's vertical plane, behind the camera, just above the horizon.
    #local Iris__BS_H = vnormalize(Iris__Bow_V - vdot(Iris__Bow_V, Iris__Bow_Sky_Dir) * Iris__Bow_Sky_Dir);
    #local Iris__BS_Sun = vnormalize(-cos(radians(Iris__Bow_Sun_Min_Deg)) * Iris__BS_H + sin(radians(Iris__Bow_Sun_Min_Deg)) * Iris__Bow_Sky_Dir);
    #local Iris__BS_In = Iris__Bow_Circle_In_View(-Iris__BS_Sun, degrees(Iris__BS_P), Iris__BS_Angle);
    #if (Iris__BS_In = 0)
      #warning concat("iris.inc: Iris_Bow_Sun: the camera looks ", str(degrees(asin(vdot(Iris__Bow_V, Iris__Bow_Sky_Dir))), 0, 1), " deg up, over the primary's ",
        str(degrees(Iris__BS_P), 0, 1), " deg + half the view: no sun above the horizon puts the primary in view")
    #end
  #end
  Iris__BS_Sun
#end

// ---- surfaces ------------------------------------------------------------------------
// A Lambertian finish whose radiance is reflectance * sun, as Iris' media assume.
#declare Iris_Matte = finish { ambient 0 emission 0 diffuse 1 specular 0 }

// C: any colour expression, returned as it is (scenes written for the spectral surface
// passes of earlier Iris versions keep working). Iris_Rain_Only blacks them out.
#macro Iris_Colour(Iris__C) Iris__Check_Names()
  #local Iris__Cc = color Iris__C;
  #if (Iris_Rain_Only) rgbft <0, 0, 0, Iris__Cc.filter, Iris__Cc.transmit> #else Iris__Cc #end
#end

#if (!Iris__No_Version) #version Iris__Inc_Temp; #end
#end
