/*---------------------------------------------------------------------------*\
    rbcLbmFoam: membrane mechanics (plain C++17 with Eigen, no OpenFOAM)

Description
    Four doubles as one vector, for the point forces of ForceSum (x, y, z
    and a zero pad per point): GCC's vector extension, one AVX register
    where the build machine has AVX, two SSE2 registers where not.

    Private to the force terms (included by their .C files only): the
    libraries around them are built with other instruction sets, and a
    vector type in a shared header would give its inline functions two
    calling conventions. The unnamed namespace keeps each file's copy its
    own.

\*---------------------------------------------------------------------------*/
#ifndef rbcMembrane_vec4_H
#define rbcMembrane_vec4_H

#include <cstring>

// Without AVX GCC notes that a 32-byte vector by value changes the calling
// convention, wherever one is passed: these functions are inlined and
// file-local, so no such call crosses a library boundary (the note is off
// for the rest of the three files that include this header)
#pragma GCC diagnostic ignored "-Wpsabi"

namespace rbc
{
namespace membrane
{
namespace
{

typedef double Vec4d __attribute__((vector_size(32)));

inline Vec4d load4(const double* p)
{
    Vec4d v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

inline void store4(double* p, const Vec4d& v)
{
    std::memcpy(p, &v, sizeof v);
}

//- p[0..3] += v
inline void add4(double* p, const Vec4d& v)
{
    store4(p, load4(p) + v);
}

} // End unnamed namespace
} // End namespace membrane
} // End namespace rbc

#endif
