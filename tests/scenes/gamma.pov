// gamma.pov — tests/scenes/rainbow.pov under another assumed_gamma (Declare=Scene_Gamma=G):
// POV-Ray keeps the first assumed_gamma it reads, so rainbow.pov's own is ignored.
#ifndef (Scene_Gamma) #declare Scene_Gamma = 1; #end
global_settings { assumed_gamma Scene_Gamma }
#include "rainbow.pov"
