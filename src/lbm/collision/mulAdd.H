/*---------------------------------------------------------------------------*\
    rbcLbmFoam: lattice-Boltzmann core (plain C++17, no OpenFOAM types)

Description
    mulAdd(a, b, c) = a b + c in one rounding where the machine has FMA,
    for a double or a float, or a GCC vector of them (32 or 64 bytes).
    Written out so that it never depends on how GCC contracts a b + c:
    the force free and the forced TRT kernel must round alike
    (ForceFreeRows test), and the single-storage moments rely on a 1 + b
    being a + b to the bit.

\*---------------------------------------------------------------------------*/
#ifndef rbcLbm_mulAdd_H
#define rbcLbm_mulAdd_H

#include <cmath>
#include <type_traits>
#include <utility>
#include "simdIntrinsics.H"

namespace rbc
{
namespace lbm
{

//- The element type of T: T itself for a scalar, the lanes' type for a
//  GCC vector
template<class T, class = void>
struct ElementOf
{
    typedef T type;
};

template<class T>
struct ElementOf<T, std::void_t<decltype(std::declval<T>()[0])>>
{
    typedef std::decay_t<decltype(std::declval<T>()[0])> type;
};

//- An intrinsic of the vector type V applied to a, b and c as V
template<class V, class Fn, class T>
[[gnu::always_inline]] inline T fmaAs(Fn&& fn, const T& a, const T& b, const T& c)
{
    const V r =
        fn
        (
            reinterpret_cast<const V&>(a),
            reinterpret_cast<const V&>(b),
            reinterpret_cast<const V&>(c)
        );
    return reinterpret_cast<const T&>(r);
}

template<class T>
[[gnu::always_inline]] inline T mulAdd(const T& a, const T& b, const T& c)
{
#if defined(__FMA__)
    constexpr bool dbl = std::is_same<typename ElementOf<T>::type, double>::value;
    if constexpr (std::is_same<T, double>::value || std::is_same<T, float>::value)
    {
        return std::fma(a, b, c);
    }
#if defined(__AVX512F__)
    else if constexpr (sizeof(T) == 64 && dbl)
    {
        return fmaAs<__m512d>([](auto x, auto y, auto z) { return _mm512_fmadd_pd(x, y, z); }, a, b, c);
    }
    else if constexpr (sizeof(T) == 64)
    {
        return fmaAs<__m512>([](auto x, auto y, auto z) { return _mm512_fmadd_ps(x, y, z); }, a, b, c);
    }
#endif
    else if constexpr (sizeof(T) == 32 && dbl)
    {
        return fmaAs<__m256d>([](auto x, auto y, auto z) { return _mm256_fmadd_pd(x, y, z); }, a, b, c);
    }
    else if constexpr (sizeof(T) == 32)
    {
        return fmaAs<__m256>([](auto x, auto y, auto z) { return _mm256_fmadd_ps(x, y, z); }, a, b, c);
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
