#include "TRT.H"
#include "streamCollide.H"

RBC_LBM_REGISTER_COLLISION(TRT, "TRT")
