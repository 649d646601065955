/*---------------------------------------------------------------------------*\
    rbcLbmFoam: lattice-Boltzmann core (plain C++17, no OpenFOAM types)

Description
    The D3Q19 velocity set: discrete velocities e_i, weights w_i, opposite
    directions, c_s^2 = 1/3 (MODEL.md section 2).

    Ordering: 0 rest; 1-6 faces (+x,-x,+y,-y,+z,-z); 7-18 edges, each
    direction followed by its opposite, so opp(i) = i+1 for odd i >= 1 and
    i-1 for even i >= 2.

\*---------------------------------------------------------------------------*/
#ifndef rbcLbm_D3Q19_H
#define rbcLbm_D3Q19_H

#include <type_traits>
#include <utility>

namespace rbc
{
namespace lbm
{

struct D3Q19
{
    static constexpr int Q = 19;

    static constexpr int cx[Q] =
        {0, 1,-1, 0, 0, 0, 0, 1,-1, 1,-1, 1,-1, 1,-1, 0, 0, 0, 0};
    static constexpr int cy[Q] =
        {0, 0, 0, 1,-1, 0, 0, 1,-1,-1, 1, 0, 0, 0, 0, 1,-1, 1,-1};
    static constexpr int cz[Q] =
        {0, 0, 0, 0, 0, 1,-1, 0, 0, 0, 0, 1,-1,-1, 1, 1,-1,-1, 1};

    static constexpr double w[Q] =
    {
        1.0/3.0,
        1.0/18.0, 1.0/18.0, 1.0/18.0, 1.0/18.0, 1.0/18.0, 1.0/18.0,
        1.0/36.0, 1.0/36.0, 1.0/36.0, 1.0/36.0, 1.0/36.0, 1.0/36.0,
        1.0/36.0, 1.0/36.0, 1.0/36.0, 1.0/36.0, 1.0/36.0, 1.0/36.0
    };

    static constexpr int opp[Q] =
        {0, 2, 1, 4, 3, 6, 5, 8, 7, 10, 9, 12, 11, 14, 13, 16, 15, 18, 17};

    //- Speed of sound squared (lattice units)
    static constexpr double cs2 = 1.0/3.0;

    //- Second-order equilibrium (MODEL.md section 2)
    static inline double equilibrium
    (
        const int i,
        const double rho,
        const double ux,
        const double uy,
        const double uz
    )
    {
        const double eu = cx[i]*ux + cy[i]*uy + cz[i]*uz;
        const double uu = ux*ux + uy*uy + uz*uz;
        return w[i]*rho*(1.0 + 3.0*eu + 4.5*eu*eu - 1.5*uu);
    }
};

//- e_q . v with the zero components of e_q left out at compile time
//  (exact: the same value as the full sum, without its multiplications)
template<int q, class T>
inline T dotE(const T* v)
{
    constexpr int x = D3Q19::cx[q], y = D3Q19::cy[q], z = D3Q19::cz[q];
    auto term = [](const int c, const T& a) -> T { return c > 0 ? a : -a; };
    if constexpr (x != 0 && y != 0) return term(x, v[0]) + term(y, v[1]);
    else if constexpr (x != 0 && z != 0) return term(x, v[0]) + term(z, v[2]);
    else if constexpr (y != 0 && z != 0) return term(y, v[1]) + term(z, v[2]);
    else if constexpr (x != 0) return term(x, v[0]);
    else if constexpr (y != 0) return term(y, v[1]);
    else if constexpr (z != 0) return term(z, v[2]);
    else return 0.0*v[0];
}

//- Call fn(std::integral_constant<int, q>) for each q of the sequence.
//  Always inlined: the kernel's collision is written with it, and GCC
//  otherwise outlines it once the kernel grows (measured: slower, and
//  rounded differently from the other kernels that inline it)
template<class Fn, int... q>
[[gnu::always_inline]] inline void forEachDirection(std::integer_sequence<int, q...>, Fn&& fn)
{
    (fn(std::integral_constant<int, q>{}), ...);
}

} // End namespace lbm
} // End namespace rbc

#endif
