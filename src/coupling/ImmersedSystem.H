/*---------------------------------------------------------------------------*\
    rbcLbmFoam: fluid-object coupling

Description
    The lattice-Boltzmann fluid and the immersed cells, advanced together
    (Cimrak et al. 2012, Eqs. 1-3). Each point j of a cell feels
        m_ib dv_j/dt = F_el,j + F_ext,j + F_d,j,   F_d,j = -xi (v_j - u(X_j))
    and the fluid receives -F_d,j at the same 8 nodes with the same
    weights (ibStencil.H). Lattice units, dt = 1.

    One step, from the state (fluid after collision n-1, X^n, v^n, F^n):
        1. spreadForces  lattice force = -F_d^n spread from X^n
        2. fluid step    stream + collide with Guo forcing (step n)
        3. advance       v^{n+1/2} = v^n + F^n/(2m)
                         X^{n+1}   = X^n + v^{n+1/2}
                         u         = fluid velocity at X^{n+1}: of the
                                     populations streamed for step n+1
                                     (LbmSolver::prepareStep), with half
                                     the force of step n
                         F_el, F_ext at X^{n+1}
                         v^{n+1}   = v^{n+1/2} + F^{n+1}/(2m), with the
                                     drag in F^{n+1} taken implicitly:
                         v^{n+1} = (v^{n+1/2} + (F_el + F_ext + xi u)/(2m))
                                   /(1 + xi/(2m))
                         F_d^{n+1} = -xi (v^{n+1} - u)
    Velocity Verlet for the points (second order) with an implicit drag
    half-kick (stable for any xi/m). The fluid velocity must be the
    streamed one: the velocity of the last collision is a step older, and
    that delay in the drag feedback makes a slow instability grow
    (measured: e-folding in about 1000 steps for 400 points of an RBC
    with xi = 0.05, in 100 steps at 1600 points; decaying with the
    streamed velocity).

    Momentum: the fluid gains exactly -sum F_d^n in step n, the points
    sum (F_d^n + F_d^{n+1})/2, so
        P = sum_nodes sum_i e_i f_i + sum_points (m v - F_d/2 - F_c/2)
    is conserved to rounding in a periodic box without body force
    (elastic forces sum to zero). F_c is a point's contact force at X^n:
    the pair forces sum to zero, and a wall contact acts on the points
    as (F_c^n + F_c^{n+1})/2 in step n, so P changes by exactly sum
    F_c^n, what wallForces gives the walls (their reaction) at step n:
    with the half of F_c in P the books balance in every step, also while
    the contact changes.

    Threads: forces and updates in parallel over cells; spreading in
    parallel over slabs of z-planes, each thread adding all contributions
    to its own planes in point order: race-free and the same result for
    any number of threads.

SourceFiles
    ImmersedSystem.C

\*---------------------------------------------------------------------------*/
#ifndef rbcCoupling_ImmersedSystem_H
#define rbcCoupling_ImmersedSystem_H

#include "LbmSolver.H"
#include "Cell.H"
#include "ibStencil.H"
#include "contact.H"

#include <cstdint>
#include <deque>
#include <utility>
#include <stdexcept>

namespace rbc
{
namespace coupling
{

//- A point left the lattice
class CouplingError : public std::runtime_error
{
public:
    explicit CouplingError(const std::string& m) : std::runtime_error(m) {}
};

class ImmersedSystem
{
    lbm::LbmSolver& fluid_;

    //- Cells (a deque: references stay valid when cells are added)
    std::deque<membrane::Cell> cells_;

    //- Stencil of every point of every cell at its current position
    //  (compact where it can be), and each cell's full stencils of the
    //  points where not (a node not fluid: near walls)
    std::deque<std::vector<PointStencil>> stencils_;
    std::deque<std::vector<Stencil>> fullStencils_;

    //- The Stencil of point j of cell c (maker: of the fluid's lattice)
    Stencil stencil(std::size_t c, std::size_t j, const StencilMaker& maker) const;

    int nextId_;

    //- Contact model (none: no contact forces) and its force buffers
    ContactModel* contact_;
    std::deque<membrane::Points> contactForce_;

    // Fluid velocity of the nodes the stencils touch, once per step: a
    // node is shared by many points, and its streamed moments cost 19
    // scattered loads

        std::vector<Vec3> nodeVelocity_;
        //- One byte per node and thread (and a spare): touched by a
        //  stencil this step (marked by each thread as it updates its
        //  cells' stencils, cleared as the runs are collected; bytes, as
        //  bits would chain each point's 8 marks through read-modify-
        //  writes of the same words)
        std::vector<std::vector<std::uint8_t>> touchedMarks_;
        //- The touched nodes as runs [first, last) in memory order, short
        //  gaps included: each run is one contiguous, vectorised loop over
        //  the 19 direction arrays
        std::vector<std::pair<std::size_t, std::size_t>> runs_;

        //- Fill nodeVelocity_ for every node marked by updateStencils
        void cacheNodeVelocities();

        //- True while runs_ hold the nodes of every stencil (from the last
        //  advance until a cell is added)
        bool runsCover_ = false;

    // The per-node force density is nonzero only at the nodes of the
    // stencils it was spread from: the next spread clears those, not the
    // whole lattice (24 bytes per node and step)

        //- The runs of the nodes given force by the last spreadForces
        std::vector<std::pair<std::size_t, std::size_t>> spreadRuns_;
        //- False until spreadRuns_ are known to hold them all
        bool spreadRunsValid_ = false;

    // The cells of a type in batches of membrane::batchLanes for their
    // elastic forces

        //- Cell indices, batch by batch
        std::vector<std::size_t> batchCells_;
        //- Batch k is batchCells_[batches_[k] .. batches_[k + 1])
        std::vector<std::size_t> batches_;

        void makeBatches();

    //- Points below which the coupling runs on one thread: a lone cell
    //  or a few are served faster by one core than split between cores
    //  (measured: a lone cell's update and spreading 116 ns per point on
    //  one thread, 165 on two)
    static constexpr std::size_t threadedPoints = 4000;

    //- True if the coupling's loops run on every thread
    bool threaded() const { return nPoints() >= threadedPoints; }

    void computeContact();

    //- The stencils of cell c's points; with marks, their fluid nodes
    //  marked there too (one byte per node, touchedMarks_)
    void updateStencils(std::size_t c, std::uint8_t* marks = nullptr);

    //- The elastic forces of cell c at its positions, as its F
    void elasticForces(std::size_t c);

    //- The contact forces of cell c's points (null without contact)
    const Vec3* contactForceOf(std::size_t c) const;

    //- Add the contact and external forces of cell c to its F
    void addExternalForces(std::size_t c);

    //- Elastic, contact and external forces of cell c as its F
    void nonDragForces(std::size_t c);

    //- Forces on cell c at its positions with fluid velocity of its
    //  stencils; drag explicit with the current v (initial state)
    void explicitForces(std::size_t c);

public:

    explicit ImmersedSystem(lbm::LbmSolver& fluid);

    lbm::LbmSolver& fluid() { return fluid_; }

    //- Add a cell at positions x0 (lattice units) with velocity v0;
    //  forces are computed from the fluid as it is now
    membrane::Cell& addCell
    (
        const membrane::CellType& type,
        const membrane::Points& x0,
        const Vec3& v0
    );

    //- The id the next cell added gets (the last added's + 1)
    int nextId() const { return nextId_; }

    //- Ids from id on for the cells added from now (a restart: the ids the
    //  run before gave, so that no id is given twice)
    void setNextId(const int id) { nextId_ = id; }

    //- Add the contact forces of a model (walls, cells) from now on
    void setContact(ContactModel& m) { contact_ = &m; }

    //- Remove cell i (for outlets)
    void removeCell(std::size_t i);

    std::deque<membrane::Cell>& cells() { return cells_; }
    const std::deque<membrane::Cell>& cells() const { return cells_; }

    //- Recompute all forces for the current state (after changing
    //  external forces or velocities by hand)
    void refreshForces();

    //- Step 1: the drag reaction into the lattice's per-node force
    void spreadForces();

    //- Step 3: move the points and compute their new forces
    void advance();

    //- One complete step (1, fluid step, 3)
    void step();

    //- Fluid velocity at a position (lattice units)
    Vec3 velocity(const Vec3& X);

    //- The conserved momentum P (see Description)
    Vec3 totalMomentum() const;

    //- The force of the cells on the walls in the current step (lattice
    //  units), by the walls' boundary id (nIds of them), beside the
    //  fluid's: the reaction of their wall contact at X^n, and the share
    //  of the drag reaction -F_d^n spread from X^n that falls on solid
    //  nodes (their weights the trilinear ones: spreadForces gives those
    //  nodes nothing, so the fluid does not carry that share to the
    //  wall). Each share goes to the nearest node with a boundary id (the
    //  solid node itself where it has one); what finds none within reach
    //  goes to unassigned. Call between spreadForces and advance
    std::vector<Vec3> wallForces(std::size_t nIds, Vec3& unassigned) const;

    std::size_t nPoints() const;
};

} // End namespace coupling
} // End namespace rbc

#endif
