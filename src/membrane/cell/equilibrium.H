/*---------------------------------------------------------------------------*\
    rbcLbmFoam: membrane mechanics (plain C++17 with Eigen, no OpenFOAM)

Description
    Membrane-only equilibrium: the shape where the elastic forces balance
    given external forces, F_el(x) + F_ext = 0, without a fluid. At rest
    the fluid exerts no force on the membrane (the drag -xi (v - u)
    vanishes when both are at rest), so this is the final shape of a run
    with the fluid, reached by FIRE (Bitzek et al., Phys. Rev. Lett. 97,
    170201, 2006: damped dynamics that drops the velocity when it points
    uphill) in a small fraction of the time.

    Converged when the largest residual force on a point is below
    forceTolerance (absolute, the caller's units); stopped as diverged
    as soon as a force is not finite (it had counted a NaN residual as
    converged).

SourceFiles
    equilibrium.C

\*---------------------------------------------------------------------------*/
#ifndef rbcMembrane_equilibrium_H
#define rbcMembrane_equilibrium_H

#include "CellType.H"
#include "stretchLoad.H"

namespace rbc
{
namespace membrane
{

struct EquilibriumResult
{
    bool converged;
    long iterations;
    double maxResidual;     //!< largest |F_el + F_ext| on a point
    //- A force or a position not finite: the relaxation blew up (a load
    //  far beyond what the moduli hold; the shape is then meaningless)
    bool diverged = false;
};

//- Relax x (in place) under the elastic forces of type and Fext
EquilibriumResult relaxToEquilibrium
(
    const CellType& type,
    const Points& Fext,
    Points& x,
    double forceTolerance,
    long maxIterations = 200000
);

//- One equilibrium of the stretching test
struct StretchState
{
    double force;           //!< total force on each patch
    double axial;           //!< extent along the axis
    double transverse;      //!< extent along the transverse direction
    double volume, surface;
    EquilibriumResult relax;
    Points x;               //!< the shape
};

//- Equilibria of x0 under forces (each total, pulling the patches apart
//  along axis), converged to a largest residual force of relTol times the
//  force on one patch point. Each starts from start[i] when given, else
//  from the previous equilibrium (continuation, forces in the given order)
std::vector<StretchState> stretchEquilibria
(
    const CellType& type,
    const Points& x0,
    const StretchPatches& patches,
    const Vec3& axis,
    const Vec3& transverse,
    const std::vector<double>& forces,
    double relTol,
    const std::vector<Points>* start = nullptr
);

} // End namespace membrane
} // End namespace rbc

#endif
