/*---------------------------------------------------------------------------*\
    rbcLbmFoam: lattice-Boltzmann core (plain C++17, no OpenFOAM)

Description
    parallelRegion(threaded, body): body() in an OpenMP parallel region
    where that region would have more than one thread, and called directly
    by the calling thread where it would have one (threaded false, or one
    thread allowed). Its worksharing loops (omp for) and barriers then bind
    to no team and run as plain loops.

    A region costs libgomp a futex system call at its closing barrier even
    for a team of one: 1.3 us each on the benchmark machine (a VM), where
    a step of a lone 400-point cell has eight regions, about 25 ns per
    membrane point. An `if` clause does not save it (the team of one is
    still made and closed).

    Inside a region that is already running, body() gets a region of its
    own as an `if (threaded)` clause would give it (the nested team,
    inactive unless nesting is on), so that its worksharing never binds to
    the enclosing team.

\*---------------------------------------------------------------------------*/
#ifndef rbcLbm_parallelRegion_H
#define rbcLbm_parallelRegion_H

#ifdef _OPENMP
#include <omp.h>
#endif

namespace rbc
{

//- Whether a parallel region asked for with threaded would run body() on
//  more than one thread, or inside another region
inline bool parallelTeam(const bool threaded = true)
{
#ifdef _OPENMP
    return omp_in_parallel() || (threaded && omp_get_max_threads() > 1);
#else
    (void)threaded;
    return false;
#endif
}

//- body() in a parallel region if threaded, on the calling thread alone
//  where that region's team would be one thread
template<class Body>
inline void parallelRegion(const bool threaded, Body&& body)
{
    if (parallelTeam(threaded))
    {
        #pragma omp parallel if (threaded)
        body();
    }
    else
    {
        body();
    }
}

} // End namespace rbc

#endif
