#include "BGK.H"
#include "streamCollide.H"

RBC_LBM_REGISTER_COLLISION(BGK, "BGK")
