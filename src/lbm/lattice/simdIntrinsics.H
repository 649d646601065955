/*---------------------------------------------------------------------------*\
    rbcLbmFoam: lattice-Boltzmann core (plain C++17, no OpenFOAM)

Description
    <immintrin.h> where the build machine has AVX, with GCC 12's false
    warnings from it silenced: GCC 12 warns of an uninitialised __Y inside
    its own AVX-512 headers wherever their casts are inlined, some 440
    times a build (its bug 105593, fixed in GCC 13). Include it before
    any header that includes <immintrin.h> itself (Eigen does), or the
    silencing comes too late. The membrane library, which must not include
    the lattice's headers, has the same lines in shapeMeasures.C.

\*---------------------------------------------------------------------------*/
#ifndef rbcLbm_simdIntrinsics_H
#define rbcLbm_simdIntrinsics_H

#if defined(__AVX512F__) || defined(__AVX__) || defined(__FMA__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>
#pragma GCC diagnostic pop
#endif

#endif
