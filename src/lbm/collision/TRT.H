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

#include <cmath>
#include <stdexcept>
#include <type_traits>
#include "mulAdd.H"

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

    //- The products of the rates the collision uses, formed once here:
    //  as members the kernel's multiplications take them as broadcast
    //  memory operands; formed in the kernel, GCC kept them as scalars
    //  and broadcast them into vectors on every node (the same products,
    //  so the same roundings). In double, and rounded to float for the
    //  single arithmetic (converted in the kernel, they cost a conversion
    //  and a broadcast each on every vector)
    template<class E>
    struct RatesOf
    {
        E omegaP;           // omega+
        E restKeep;         // 1 - omega+
        E base3cP;          // 3 c+
        E bRho;             // 4.5 omega+
        E mRho;             // 3 omega-
        E keepP, keepM;     // (1 - omega+)/2, (1 - omega-)/2
        E eP[2], eM[2];     // 9 w c+, 3 w c- (axes, diagonals)
    };
    RatesOf<double> r_;
    RatesOf<float> rf_;

    template<class E>
    const RatesOf<E>& rates() const
    {
        if constexpr (std::is_same<E, float>::value) return rf_;
        else return r_;
    }

    void setRates()
    {
        r_.omegaP = omegaP_;
        const double cP = 1.0 - 0.5*omegaP_;
        const double cM = 1.0 - 0.5*omegaM_;
        r_.restKeep = 1.0 - omegaP_;
        r_.base3cP = 3.0*cP;
        r_.bRho = 4.5*omegaP_;
        r_.mRho = 3.0*omegaM_;
        r_.keepP = 0.5*(1.0 - omegaP_);
        r_.keepM = 0.5*(1.0 - omegaM_);
        for (int k = 0; k < 2; ++k)
        {
            const double w = D3Q19::w[k == 0 ? 1 : 7];
            r_.eP[k] = (9.0*w)*cP;
            r_.eM[k] = (3.0*w)*cM;
        }
        const RatesOf<double>& d = r_;
        rf_ =
        {
            float(d.omegaP), float(d.restKeep), float(d.base3cP), float(d.bRho),
            float(d.mRho), float(d.keepP), float(d.keepM),
            {float(d.eP[0]), float(d.eP[1])}, {float(d.eM[0]), float(d.eM[1])}
        };
    }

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
        setRates();
    }

protected:

    //- Both rates given (BGK: omega- = omega+ = 1/tau)
    TRT(const double omegaPlus, const double omegaMinus)
    :
        omegaP_(omegaPlus),
        omegaM_(omegaMinus)
    {
        setRates();
    }

public:

    //- A force the same on every node of a sweep (the body force, on
    //  rows without cells): its terms of each pair, r.eP eF and r.eM eF
    //  with eF = e_q.F, formed once instead of on every node (the same
    //  products, so the same roundings), and in float
    struct UniformForce
    {
        double eP[D3Q19::Q];
        double eM[D3Q19::Q];
        float ePf[D3Q19::Q];
        float eMf[D3Q19::Q];
    };

    UniformForce uniformForce(const std::array<double, 3>& F) const
    {
        UniformForce U{};
        // (in float as the kernel forms them, from F rounded: the same bits)
        const float Ff[3] = {float(F[0]), float(F[1]), float(F[2])};
        forEachDirection
        (
            std::make_integer_sequence<int, D3Q19::Q>{},
            [&](auto qc)
            {
                constexpr int q = decltype(qc)::value;
                const int k = q < 7 ? 0 : 1;
                const double eF = dotE<q>(F.data());
                U.eP[q] = r_.eP[k]*eF;
                U.eM[q] = r_.eM[k]*eF;
                const float eFf = dotE<q>(Ff);
                U.ePf[q] = rf_.eP[k]*eFf;
                U.eMf[q] = rf_.eM[k]*eFf;
            }
        );
        return U;
    }

    double omegaPlus() const { return omegaP_; }
    double omegaMinus() const { return omegaM_; }

    //- In place: collide(f, rho, u, F) (InPlaceCollision)
    using InPlaceCollision<TRT>::collide;

    //- p the deviations f - w of the streamed populations in pair form
    //  (toPairs: p_0 = g_0 and, for each pair (q, q' = q + 1) of opposite
    //  directions, p_q = s = g_q + g_q', p_q' = d = g_q - g_q', the sums
    //  the moments use too), dRho = rho - 1; each new deviation handed to
    //  out(q, value) as soon as it is final (the kernel stores it at once,
    //  which keeps fewer values live); T: double or a vector of doubles,
    //  or of floats (Arithmetic::Single: the rates rounded to float, the
    //  operations the same). With w, eu = e_q.u and eF = e_q.F of the pair:
    //      f+ - eq+ = s/2 + w - w rho (1 + 4.5 eu^2 - 1.5 u.u)
    //      f- - eq- = d/2 - 3 w rho eu
    //      S+ = w (9 eu eF - 3 u.F),   S- = 3 w eF
    //  so that, with the per-node factors of each weight
    //      a_w = w (omega+ (rho - 1 - 1.5 rho u.u) - 3 c+ u.F)
    //      b_w = 4.5 omega+ w rho,   m_w = 3 omega- w rho
    //  and c+- = 1 - omega+-/2, the symmetric and antisymmetric halves of
    //  the new pair are
    //      P = (1 - omega+)/2 s + a_w + eu (b_w eu + 9 c+ w eF)
    //      M = (1 - omega-)/2 d + m_w eu + 3 c- w eF
    //      g*_q = P + M,   g*_q' = P - M:
    //  the relaxation of the Description in three fused multiply-adds for
    //  P, two for M and two additions, 7 operations a pair (9 from the
    //  populations themselves, k g_q + (x g_q' + (Y + Z)) and its mirror;
    //  11-12 as written).
    //  Always inlined: as a call, the 19 vectors of the kernel go through
    //  the stack (measured: 97 -> 148 MLUPS per core in cache with both)
    template<class T, class Out>
    [[gnu::always_inline]] inline void collide
    (
        const T* p,
        const T dRho,
        const T* u,
        const T* F,
        Out&& out
    ) const
    {
        collide<false>(p, dRho, u, F, nullptr, out);
    }

    //- The same with F the same on every node and its terms in U
    template<class T, class Out>
    [[gnu::always_inline]] inline void collide
    (
        const T* p,
        const T dRho,
        const T* u,
        const T* F,
        const UniformForce& U,
        Out&& out
    ) const
    {
        collide<true>(p, dRho, u, F, &U, out);
    }

private:

    template<bool uniform, class T, class Out>
    [[gnu::always_inline]] inline void collide
    (
        const T* p,
        const T dRho,
        const T* u,
        const T* F,
        const UniformForce* U,
        Out&& out
    ) const
    {
        using L = D3Q19;
        // the scalars in the lanes' precision (double: as they are)
        typedef typename ElementOf<T>::type E;
        const T uu = u[0]*u[0] + u[1]*u[1] + u[2]*u[2];
        const T uF = u[0]*F[0] + u[1]*F[1] + u[2]*F[2];
        const RatesOf<E>& r = rates<E>();

        // omega+ (rho (1 - 1.5 u.u) - 1) - 3 c+ u.F, the rest direction's
        // relaxation with w0 and the pairs' a_w with theirs (rho - 1 as
        // dRho: the mass is kept to the rounding of the deviations)
        const T rho = E(1) + dRho;
        const T base = r.omegaP*(dRho - E(1.5)*(rho*uu)) - r.base3cP*uF;
        out(0, r.restKeep*p[0] + E(L::w[0])*base);

        const T bRho = r.bRho*rho;
        const T mRho = r.mRho*rho;
        // the two weights of the pairs: axes (1/18) and diagonals (1/36)
        const T a1 = E(L::w[1])*base, a2 = E(L::w[7])*base;
        const T b1 = E(L::w[1])*bRho, b2 = E(L::w[7])*bRho;
        const T m1 = E(L::w[1])*mRho, m2 = E(L::w[7])*mRho;
        const T keepP = r.keepP + T{}, keepM = r.keepM + T{};

        forEachDirection
        (
            std::integer_sequence<int, 1, 3, 5, 7, 9, 11, 13, 15, 17>{},
            [&](auto qc)
            {
                constexpr int q = decltype(qc)::value;
                constexpr bool axis = q < 7;
                static_assert(L::w[q] == (axis ? L::w[1] : L::w[7]), "weights");
                constexpr int k = axis ? 0 : 1;
                const T& a = axis ? a1 : a2;
                const T& b = axis ? b1 : b2;
                const T& m = axis ? m1 : m2;
                const T eu = dotE<q>(u);
                T fP, fM;
                if constexpr (uniform)
                {
                    // a broadcast (T{} + x adds a zero)
                    if constexpr (std::is_same<E, float>::value)
                    {
                        fP = U->ePf[q] - T{};
                        fM = U->eMf[q] - T{};
                    }
                    else
                    {
                        fP = U->eP[q] - T{};
                        fM = U->eM[q] - T{};
                    }
                }
                else
                {
                    const T eF = dotE<q>(F);
                    fP = r.eP[k]*eF;
                    fM = r.eM[k]*eF;
                }

                const T P = mulAdd(eu, mulAdd(b, eu, fP), mulAdd(keepP, p[q], a));
                const T M = mulAdd(keepM, p[q + 1], mulAdd(m, eu, fM));
                out(q, P + M);
                out(q + 1, P - M);
            }
        );
    }
};

} // End namespace lbm
} // End namespace rbc

#endif
