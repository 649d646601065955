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

#include "CollisionModel.H"

namespace rbc
{
namespace lbm
{

class BGK
{
    double omega_;

public:

    explicit BGK(const Options& o)
    :
        omega_(1.0/CollisionModel::option(o, "tau"))
    {}

    inline void collide
    (
        double* f,
        const double rho,
        const double* u,
        const double* F
    ) const
    {
        using L = D3Q19;
        const double uu = u[0]*u[0] + u[1]*u[1] + u[2]*u[2];
        const double uF = u[0]*F[0] + u[1]*F[1] + u[2]*F[2];
        const double cf = 1.0 - 0.5*omega_;
        for (int q = 0; q < L::Q; ++q)
        {
            const double eu = L::cx[q]*u[0] + L::cy[q]*u[1] + L::cz[q]*u[2];
            const double eF = L::cx[q]*F[0] + L::cy[q]*F[1] + L::cz[q]*F[2];
            const double feq =
                L::w[q]*rho*(1.0 + 3.0*eu + 4.5*eu*eu - 1.5*uu);
            const double S = L::w[q]*(3.0*(eF - uF) + 9.0*eu*eF);
            f[q] += -omega_*(f[q] - feq) + cf*S;
        }
    }
};

} // End namespace lbm
} // End namespace rbc

#endif
