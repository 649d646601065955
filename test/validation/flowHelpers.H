// Helpers for the analytic-flow validations: channel and duct set-up,
// stepping to a steady state.
#ifndef rbcTest_flowHelpers_H
#define rbcTest_flowHelpers_H

#include "Lattice.H"
#include "LbmSolver.H"

#include <cmath>
#include <functional>

namespace rbcTest
{

using namespace rbc::lbm;

//- Step until the summed velocity changes by less than tol (relative)
//  over `every` steps; returns the number of steps taken
inline long runToSteady
(
    LbmSolver& s,
    const std::function<double()>& measure,
    double tol = 1e-11,
    int every = 200,
    long maxSteps = 400000
)
{
    double prev = measure();
    for (long t = 1; t <= maxSteps; ++t)
    {
        s.step();
        if (t % every == 0)
        {
            const double m = measure();
            if (std::abs(m - prev) <= tol*std::abs(m)) return t;
            prev = m;
        }
    }
    return maxSteps;
}

//- Walls in the ghost layer around the y and z extent (periodic in x;
//  wallsZ false: periodic in z too)
inline void periodicChannel(Lattice& lat, int wallId)
{
    const auto n = lat.n();
    lat.setAllFluid();
    for (int k = -1; k <= n[2]; ++k)
    for (int j = -1; j <= n[1]; ++j)
    for (int i = -1; i <= n[0]; ++i)
    {
        const bool out =
            (!lat.periodic()[1] && (j < 0 || j >= n[1]))
         || (!lat.periodic()[2] && (k < 0 || k >= n[2]));
        if (out)
        {
            lat.setFlag(i, j, k, SOLID);
            lat.setBoundaryId(i, j, k, wallId);
        }
    }
    lat.finaliseGeometry();
}

} // End namespace rbcTest

#endif
