/*---------------------------------------------------------------------------*\
    rbcLbmFoam: lattice-Boltzmann core (plain C++17, no OpenFOAM types)

Description
    mulAdd(a, b, c) = a b + c in one rounding where the machine has FMA,
    for a double or a vector of 4 or 8 doubles (GCC vector types). Written
    out so that it never depends on how GCC contracts a b + c: the force
    free and the forced TRT kernel must round alike (ForceFreeRows test),
    and the single-storage moments rely on a 1 + b being a + b to the bit.

\*---------------------------------------------------------------------------*/
#ifndef rbcLbm_mulAdd_H
#define rbcLbm_mulAdd_H

#include <cmath>
#include <type_traits>
#include "simdIntrinsics.H"

namespace rbc
{
namespace lbm
{

template<class T>
[[gnu::always_inline]] inline T mulAdd(const T& a, const T& b, const T& c)
{
#if defined(__FMA__)
    if constexpr (std::is_same<T, double>::value)
    {
        return std::fma(a, b, c);
    }
#if defined(__AVX512F__)
    else if constexpr (sizeof(T) == 64)
    {
        const __m512d r = _mm512_fmadd_pd
        (
            reinterpret_cast<const __m512d&>(a),
            reinterpret_cast<const __m512d&>(b),
            reinterpret_cast<const __m512d&>(c)
        );
        return reinterpret_cast<const T&>(r);
    }
#endif
    else if constexpr (sizeof(T) == 32)
    {
        const __m256d r = _mm256_fmadd_pd
        (
            reinterpret_cast<const __m256d&>(a),
            reinterpret_cast<const __m256d&>(b),
            reinterpret_cast<const __m256d&>(c)
        );
        return reinterpret_cast<const T&>(r);
    }
    else
#endif
    {
        return a*b + c;
    }
}

} // End namespace lbm
} // End namespace rbc

#endif
