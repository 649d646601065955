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

    //- g the deviations f - w of the streamed populations, dRho = rho - 1;
    //  each new deviation handed to out(q, value) as soon as it is final
    //  (the kernel stores it at once, which keeps fewer values live); T:
    //  double or a vector of doubles. For the pair (q, q') of opposite
    //  directions, with s = g_q + g_q', d = g_q - g_q' (sums the moments
    //  use too) and w, eu = e_q.u, eF = e_q.F:
    //      f+ - eq+ = s/2 + w - w rho (1 + 4.5 eu^2 - 1.5 u.u)
    //      f- - eq- = d/2 - 3 w rho eu
    //      S+ = w (9 eu eF - 3 u.F),   S- = 3 w eF
    //  so that, with the per-node factors of each weight
    //      a_w = w (omega+ (rho - 1 - 1.5 rho u.u) - 3 c+ u.F)
    //      b_w = 4.5 omega+ w rho,   m_w = 3 omega- w rho
    //  and c+- = 1 - omega+-/2,
    //      dP = -omega+ s/2 + a_w + eu (b_w eu + 9 c+ w eF)
    //      dM = -omega- d/2 + m_w eu + 3 c- w eF
    //      g*_q = g_q + dP + dM,   g*_q' = g_q' + dP - dM:
    //  the relaxation of the Description in about half its operations.
    //  Always inlined: as a call, the 19 vectors of the kernel go through
    //  the stack (measured: 97 -> 148 MLUPS per core in cache with both)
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
        const double cP = 1.0 - 0.5*omegaP_;
        const double cM = 1.0 - 0.5*omegaM_;
        const double hP = -0.5*omegaP_;
        const double hM = -0.5*omegaM_;

        // omega+ (rho (1 - 1.5 u.u) - 1) - 3 c+ u.F, the rest direction's
        // relaxation with w0 and the pairs' a_w with theirs (rho - 1 as
        // dRho: the mass is kept to the rounding of the deviations)
        const T rho = 1.0 + dRho;
        const T base = omegaP_*(dRho - 1.5*(rho*uu)) - (3.0*cP)*uF;
        out(0, (1.0 - omegaP_)*g[0] + L::w[0]*base);

        const T bRho = (4.5*omegaP_)*rho;
        const T mRho = (3.0*omegaM_)*rho;
        // the two weights of the pairs: axes (1/18) and diagonals (1/36)
        const T a1 = L::w[1]*base, a2 = L::w[7]*base;
        const T b1 = L::w[1]*bRho, b2 = L::w[7]*bRho;
        const T m1 = L::w[1]*mRho, m2 = L::w[7]*mRho;

        forEachDirection
        (
            std::integer_sequence<int, 1, 3, 5, 7, 9, 11, 13, 15, 17>{},
            [&](auto qc)
            {
                constexpr int q = decltype(qc)::value;
                constexpr bool axis = q < 7;
                static_assert(L::w[q] == (axis ? L::w[1] : L::w[7]), "weights");
                constexpr double c9 = 9.0*L::w[q];
                constexpr double c3 = 3.0*L::w[q];
                const T& a = axis ? a1 : a2;
                const T& b = axis ? b1 : b2;
                const T& m = axis ? m1 : m2;
                const T eu = dotE<q>(u);
                const T eF = dotE<q>(F);

                const T sum = g[q] + g[q + 1];
                const T dif = g[q] - g[q + 1];
                const T dP = hP*sum + (a + eu*(b*eu + (c9*cP)*eF));
                const T dM = hM*dif + (m*eu + (c3*cM)*eF);

                out(q, g[q] + (dP + dM));
                out(q + 1, g[q + 1] + (dP - dM));
            }
        );
    }
};

} // End namespace lbm
} // End namespace rbc

#endif
