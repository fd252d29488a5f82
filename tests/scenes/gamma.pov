// gamma.pov — tests/scenes/rainbow.pov under another assumed_gamma (Declare=Scene_Gamma=G;
// 0: a #version 3.6 scene without assumed_gamma, which POV-Ray renders with gamma
// correction off). The first assumed_gamma POV-Ray reads is the one it keeps.
#ifndef (Scene_Gamma) #declare Scene_Gamma = 1; #end
#if (Scene_Gamma = 0)
  #version 3.6;
#else
  global_settings { assumed_gamma Scene_Gamma }
#end
#include "rainbow.pov"
