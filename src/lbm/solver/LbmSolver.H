/*---------------------------------------------------------------------------*\
    rbcLbmFoam: lattice-Boltzmann core (plain C++17, no OpenFOAM types)

Description
    The fluid solver: a lattice, a collision model, the boundary conditions
    (one per patch id stored in solid nodes) and a uniform body-force
    density. One step:
        1. exchange halos (periodic images, other blocks)
        2. boundary conditions fill the ghost populations of their links
           (1 and 2 may be done ahead by prepareStep)
        3. fused pull stream + collide with Guo forcing (body force plus the
           per-node force of the coupling, if any)
    All quantities in lattice units (dx = dt = rho0 = 1).

SourceFiles
    LbmSolver.C

\*---------------------------------------------------------------------------*/
#ifndef rbcLbm_LbmSolver_H
#define rbcLbm_LbmSolver_H

#include "Lattice.H"
#include "CollisionModel.H"
#include "BoundaryCondition.H"

#include <memory>
#include <string>
#include <vector>

namespace rbc
{
namespace lbm
{

class LbmSolver
{
    Lattice& lattice_;
    std::unique_ptr<CollisionModel> collision_;
    std::vector<std::unique_ptr<BoundaryCondition>> boundaries_;
    std::array<double, 3> g_;
    long step_;

    //- Halos exchanged and ghosts filled for the next step already
    bool prepared_;

public:

    struct Health
    {
        bool ok;
        double rhoMin, rhoMax, uMax;
        std::array<int, 3> where;   //!< global node of the worst value
        std::string reason;
    };

    LbmSolver(Lattice& lattice, std::unique_ptr<CollisionModel> collision);

    Lattice& lattice() { return lattice_; }
    const Lattice& lattice() const { return lattice_; }

    const CollisionModel& collision() const { return *collision_; }

    //- Add a boundary condition; returns its id (store it in solid nodes)
    int addBoundary(std::unique_ptr<BoundaryCondition> bc);

    BoundaryCondition& boundary(int id) { return *boundaries_[id]; }

    const std::vector<std::unique_ptr<BoundaryCondition>>& boundaries() const
    {
        return boundaries_;
    }

    void setBodyForce(const std::array<double, 3>& g) { g_ = g; }

    const std::array<double, 3>& bodyForce() const { return g_; }

    //- Build the boundary links from the geometry. A solid node without a
    //  boundary id reached by a link takes the id of its face neighbours
    //  along the link's axes (lowest priority value wins: inlets,
    //  then walls, then outlets); throws if none.
    //  Returns the number of links.
    std::size_t buildLinks();

    //- Steps 1 and 2 of the next time step (halos and ghost populations
    //  from the current state), once: the immersed-boundary coupling calls
    //  it to read the streamed populations before they collide
    void prepareStep();

    //- Forget a preparation (after populations were set by hand)
    void discardPreparation() { prepared_ = false; }

    //- One time step (steps 1 and 2 unless prepared already, then 3)
    void step();

    //- Force on each boundary (lattice units) by momentum exchange in the
    //  next step: runs the fill, measures, then completes the step
    std::vector<std::array<double, 3>> stepWithForces();

    long timeIndex() const { return step_; }

    //- Density and momentum sum_i e_i f_i of the populations node idx
    //  of block 0 will collide next (pulled from its neighbours; needs
    //  prepareStep for nodes next to halos and walls)
    void streamedMoments
    (
        std::size_t idx,
        double& rho,
        std::array<double, 3>& m
    ) const;

    //- Density and velocity of a node (global coordinates)
    void moments
    (
        int i, int j, int k,
        double& rho,
        std::array<double, 3>& u
    ) const;

    //- NaN, density range [rhoLow, rhoHigh] and lattice Mach number check
    Health checkHealth
    (
        double rhoLow = 0.5,
        double rhoHigh = 2.0,
        double uLimit = 0.4
    ) const;
};

} // End namespace lbm
} // End namespace rbc

#endif
