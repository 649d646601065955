/*---------------------------------------------------------------------------*\
    rbcLbmFoam: lattice-Boltzmann core (plain C++17, no OpenFOAM types)

Description
    Two-relaxation-time collision (Ginzburg) with Guo forcing split into its
    symmetric and antisymmetric parts:
        f*_i = f_i - w+ (f+_i - f+eq_i) - w- (f-_i - f-eq_i)
                   + (1 - w+/2) S+_i + (1 - w-/2) S-_i
    with w+ = 1/tau (viscosity), w- = 1/tau-, and the magic parameter
    Lambda = (tau - 1/2)(tau- - 1/2). Lambda = 3/16 puts halfway
    bounce-back walls exactly midway between nodes for any tau (MODEL.md
    section 2). BGK is TRT with tau- = tau.

    Options: tau (required), magic (default 3/16, > 0).

\*---------------------------------------------------------------------------*/
#ifndef rbcLbm_TRT_H
#define rbcLbm_TRT_H

#include "CollisionModel.H"

#include <stdexcept>

namespace rbc
{
namespace lbm
{

class TRT
:
    public InPlaceCollision<TRT>
{
    double omegaP_;
    double omegaM_;

public:

    explicit TRT(const Options& o)
    {
        const double tau = CollisionModel::option(o, "tau");
        const double magic = CollisionModel::option(o, "magic", 3.0/16.0);
        if (!(magic > 0))
        {
            throw std::invalid_argument
            (
                "TRT magic parameter must be > 0, got "
              + std::to_string(magic)
            );
        }
        omegaP_ = 1.0/tau;
        omegaM_ = 1.0/(0.5 + magic/(tau - 0.5));
    }

    double omegaPlus() const { return omegaP_; }
    double omegaMinus() const { return omegaM_; }

    //- In place: collide(f, rho, u, F) (InPlaceCollision)
    using InPlaceCollision<TRT>::collide;

    //- Each post-collision population handed to out(q, value) as soon as
    //  it is final (the kernel stores it at once, which keeps fewer values
    //  live); T: double or a vector of doubles
    template<class T, class Out>
    inline void collide
    (
        const T* f,
        const T rho,
        const T* u,
        const T* F,
        Out&& out
    ) const
    {
        using L = D3Q19;
        const T uu = u[0]*u[0] + u[1]*u[1] + u[2]*u[2];
        const T uF = u[0]*F[0] + u[1]*F[1] + u[2]*F[2];
        const double cP = 1.0 - 0.5*omegaP_;
        const double cM = 1.0 - 0.5*omegaM_;

        // Rest population: symmetric only
        {
            const T feq = L::w[0]*rho*(1.0 - 1.5*uu);
            out(0, f[0] + (-omegaP_*(f[0] - feq) + cP*L::w[0]*(-3.0*uF)));
        }

        // Pairs (q, q+1) are opposite directions, unrolled at compile time
        forEachDirection
        (
            std::integer_sequence<int, 1, 3, 5, 7, 9, 11, 13, 15, 17>{},
            [&](auto qc)
            {
                constexpr int q = decltype(qc)::value;
                const T eu = dotE<q>(u);
                const T eF = dotE<q>(F);
                const double w = L::w[q];

                const T fP = 0.5*(f[q] + f[q + 1]);
                const T fM = 0.5*(f[q] - f[q + 1]);
                const T eqP = w*rho*(1.0 + 4.5*eu*eu - 1.5*uu);
                const T eqM = w*rho*3.0*eu;
                const T SP = w*(9.0*eu*eF - 3.0*uF);
                const T SM = w*3.0*eF;

                const T dP = -omegaP_*(fP - eqP) + cP*SP;
                const T dM = -omegaM_*(fM - eqM) + cM*SM;

                out(q, f[q] + (dP + dM));
                out(q + 1, f[q + 1] + (dP - dM));
            }
        );
    }
};

} // End namespace lbm
} // End namespace rbc

#endif
