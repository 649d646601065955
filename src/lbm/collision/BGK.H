/*---------------------------------------------------------------------------*\
    rbcLbmFoam: lattice-Boltzmann core (plain C++17, no OpenFOAM types)

Description
    Single-relaxation-time (BGK) collision with Guo forcing, the seed's
    Eq. (1) (MODEL.md section 2):
        f*_i = f_i - (f_i - f_i^eq)/tau + (1 - 1/(2 tau)) S_i
        S_i  = w_i [ 3 (e_i - u) + 9 (e_i.u) e_i ] . F

    Options: tau (required).

\*---------------------------------------------------------------------------*/
#ifndef rbcLbm_BGK_H
#define rbcLbm_BGK_H

#include "TRT.H"

namespace rbc
{
namespace lbm
{

//- TRT with omega- = omega+ = 1/tau is BGK exactly (the even and odd
//  parts relax alike, and the force's by the same 1 - 1/(2 tau)): the
//  pair form of TRT.H, which takes about half the operations of the
//  equation as written above
class BGK
:
    public TRT
{
public:

    explicit BGK(const Options& o)
    :
        TRT
        (
            1.0/CollisionModel::option(o, "tau"),
            1.0/CollisionModel::option(o, "tau")
        )
    {}
};

} // End namespace lbm
} // End namespace rbc

#endif
