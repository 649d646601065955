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
:
    public InPlaceCollision<BGK>
{
    double omega_;

public:

    explicit BGK(const Options& o)
    :
        omega_(1.0/CollisionModel::option(o, "tau"))
    {}

    //- In place: collide(f, rho, u, F) (InPlaceCollision)
    using InPlaceCollision<BGK>::collide;

    //- Each post-collision deviation handed to out(q, value) as soon as it
    //  is final (the kernel stores it at once, which keeps fewer values
    //  live); g the deviations f - w; T: double or a vector of doubles
    template<class T, class Out>
    [[gnu::always_inline]] inline void collide
    (
        const T* g,
        const T dRho,
        const T* u,
        const T* F,
        Out&& out
    ) const
    {
        using L = D3Q19;
        const T uu = u[0]*u[0] + u[1]*u[1] + u[2]*u[2];
        const T uF = u[0]*F[0] + u[1]*F[1] + u[2]*F[2];
        const double cf = 1.0 - 0.5*omega_;
        const T rho = 1.0 + dRho;
        // Every direction, unrolled at compile time
        forEachDirection
        (
            std::make_integer_sequence<int, L::Q>{},
            [&](auto qc)
            {
                constexpr int q = decltype(qc)::value;
                const T eu = dotE<q>(u);
                const T eF = dotE<q>(F);
                const T feq =
                    L::w[q]*rho*(1.0 + 3.0*eu + 4.5*eu*eu - 1.5*uu);
                const T S = L::w[q]*(3.0*(eF - uF) + 9.0*eu*eF);
                const T f = g[q] + L::w[q];
                out(q, (f + (-omega_*(f - feq) + cf*S)) - L::w[q]);
            }
        );
    }
};

} // End namespace lbm
} // End namespace rbc

#endif
