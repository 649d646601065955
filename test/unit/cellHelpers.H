// Test helper: a cell type with all five force terms of the object-in-fluid
// model (MODEL.md section 4), moduli in lattice units
#ifndef rbcTest_cellHelpers_H
#define rbcTest_cellHelpers_H

#include "CellType.H"

namespace rbcTest
{

struct FiveModuli
{
    double ks, kb, kal, kag, kv;
};

inline void addFiveTerms(rbc::membrane::CellType& type, const FiveModuli& k)
{
    type.addForce("stretching", {{"ks", k.ks}});
    type.addForce("bending", {{"kb", k.kb}});
    type.addForce("localArea", {{"kal", k.kal}});
    type.addForce("globalArea", {{"kag", k.kag}});
    type.addForce("volume", {{"kv", k.kv}});
}

} // End namespace rbcTest

#endif
