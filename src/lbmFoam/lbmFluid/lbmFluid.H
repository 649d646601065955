/*---------------------------------------------------------------------------*\
    rbcLbmFoam: OpenFOAM adapter

Class
    Foam::lbmFluid

Description
    The lattice-Boltzmann fluid of an OpenFOAM case: builds the lattice from
    the mesh (latticeMesh), the conditions from 0/U and 0/p (lbmPatches),
    steps the core solver and writes U (m/s) and p (m2/s2, kinematic, as
    pimpleFoam) at the write times: on a lattice mesh each cell is its
    node; on a voxelised mesh U and p are interpolated trilinearly at the
    cell centres (walls halfway between fluid and solid nodes).

    The lattice time step is controlDict's deltaT; the spacing is the mesh
    cell size. tau = 3 nu deltaT/dx^2 + 1/2.

Usage
    constant/lbmProperties:
    \verbatim
    collisionModel  TRT;            // TRT or BGK
    magic           0.1875;         // TRT magic parameter (default 3/16)
    storage         double;         // populations stored in double or single
    arithmetic      double;         // collision in double or single (single:
                                    // storage single and scheme AA only)
    scheme          AA;             // AA (one copy, in place) or AB (two)
    rho             [1 -3 0 0 0 0 0] 1025;   // fluid density (forces)
    bodyForce       [0 1 -2 0 0 0 0] (0 0 0); // force per mass, e.g. -grad p
    checkInterval   100;            // steps between divergence checks
    forces                          // force on patches (momentum exchange)
    {
        patches     (post "wall.*");    // names or regular expressions
        writeInterval 100;          // steps between samples
    }
    reportInterval  5;              // seconds (wall) between progress lines
    maxLatticeVelocity 0.1;         // lattice Mach guard |u| dt/dx
    minTau          0.501;          // smallest accepted relaxation time
    \endverbatim

    | key            | required | default | unit   |
    |----------------|----------|---------|--------|
    | collisionModel | no       | TRT     |        |
    | magic          | no       | 0.1875  |        |
    | storage        | no       | double  | double or single |
    | arithmetic     | no       | double  | double or single |
    | scheme         | no       | AA      | AA or AB |
    | rho            | no       | 1000    | kg/m3  |
    | bodyForce      | no       | (0 0 0) | m/s2   |
    | checkInterval  | no       | 100     | steps  |
    | reportInterval | no       | 5       | s      |
    | maxLatticeVelocity | no   | 0.1     |        |
    | minTau         | no       | 0.501   |        |
    | maxTau         | no       | 10      |        |
    | latticeSpacing | no       | the mesh's cells | m (a voxelised mesh) |
    | writePhi       | no       | no      | write phi with U and p |
    | forces         | no       |         |        |

    The forces go to postProcessing/forces/<startTime>/force.dat: time (s),
    the total force (N) on the listed patches (as the total of OpenFOAM's
    forces function object), then its parts: the fluid's (momentum
    exchange) and the immersed cells' own (their wall contact's reaction
    and the drag share spread onto solid nodes); with several patches also
    force_<patch>.dat for each.

    constant/transportProperties: nu [0 2 -1 0 0 0 0] (m2/s).

    constant/turbulenceProperties (optional, as for pimpleFoam):
    simulationType laminar (the Stokes model, lbmLaminar), registered for
    function objects such as wallShearStress.

SourceFiles
    lbmFluid.C

\*---------------------------------------------------------------------------*/
#ifndef lbmFluid_H
#define lbmFluid_H

#include "fvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "IOdictionary.H"
#include "OFstream.H"
#include "latticeMesh.H"
#include "lbmUnits.H"
#include "lbmPatches.H"
#include "LbmSolver.H"
#include "lbmLaminar.H"

#include <array>
#include <chrono>
#include <functional>
#include <memory>
#include <vector>
#include <unordered_map>

namespace Foam
{

class lbmFluid
{
    const fvMesh& mesh_;
    const Time& runTime_;
    const bool dryRun_;

    IOdictionary lbmProperties_;
    IOdictionary transportProperties_;

    //- Kinematic viscosity (m2/s)
    dimensionedScalar nu_;

    //- Density (kg/m3)
    dimensionedScalar rho_;

    //- Body force per unit mass (m/s2)
    dimensionedVector bodyForce_;

    volVectorField U_;
    volScalarField p_;

    //- Volumetric face flux of U (m3/s), kept with the written U for the
    //  open-boundary conditions that read it (inletOutlet,
    //  pressureInletOutletVelocity, totalPressure); written only with
    //  writePhi yes
    surfaceScalarField phi_;

    //- Whether a patch condition reads phi (setBoundaries)
    bool phiRead_ = true;

    latticeMesh lmesh_;
    lbmUnits units_;

    std::unique_ptr<rbc::lbm::LbmSolver> solver_;

    List<lbmPatchKind> patchKinds_;

    //- Lattice boundary id of each patch (-1: periodic)
    labelList patchBoundary_;

    //- Voxelised mesh: the boundary value behind each ghost node (solid
    //  next to fluid), for the fields at cell centres: a velocity (walls,
    //  moving walls, inlets; lattice units) or, where pressure is set, a
    //  density. Ghosts without one are walls at rest
    struct GhostValue
    {
        bool pressure;
        vector value;   // u, or (rho 0 0)
    };
    std::unordered_map<std::size_t, GhostValue> ghostValue_;

    // Forces on patches (optional 'forces' sub-dictionary)

        //- Lattice boundary ids summed, and their patch names
        labelList forceBoundaries_;
        wordList forcePatches_;

        //- Steps between force samples (0: off)
        label forceInterval_;

        //- Last sampled force (N)
        vector force_;

        autoPtr<OFstream> forceFile_;

        //- One file per patch when several are listed
        PtrList<OFstream> patchForceFiles_;

        //- The force on the boundaries from outside the fluid (lattice
        //  units, by boundary id; the immersed cells' wall contact and
        //  their force spread onto solid nodes), with what found no
        //  boundary; empty: none
        std::function
        <
            std::vector<std::array<double, 3>>(std::array<double, 3>&)
        > wallForceSource_;

        //- The part found for no boundary was warned about
        bool unassignedWarned_ = false;

    void setForces();

    //- A line of a force file: time, total, fluid and cells (lattice
    //  units in, N out)
    void writeForce(OFstream& os, const vector& fluid, const vector& cells) const;

    label checkInterval_;
    scalar reportInterval_;
    scalar maxLatticeVelocity_;

    //- The largest lattice velocity of the checks so far, and the largest
    //  one warned about (above maxLatticeVelocity)
    mutable scalar uMaxSeen_ = 0;
    mutable scalar uWarned_ = 0;

    //- The modification times of transportProperties, lbmProperties and
    //  turbulenceProperties as the run started, and whether their change
    //  was warned about
    double editTimes_[3] = {0, 0, 0};
    bool editTimesKept_ = false;
    bool editsWarned_[3] = {false, false, false};

    //- Warn once for each of the two files edited during the run
    void checkEdits();

    // Progress
    std::chrono::steady_clock::time_point start_;
    std::chrono::steady_clock::time_point lastReport_;
    label stepsAtLastReport_;
    label steps_;
    word lastWritten_;

    //- The laminar model of constant/turbulenceProperties, for function
    //  objects (declared after U and phi: it holds them)
    std::unique_ptr<lbmLaminar> laminar_;

    //- Voxelised mesh: the state of the fluid nodes of the start time
    //  (uniform/latticeState: the lattice's n and dx, then rho - 1 and u
    //  per node, lattice units), if it was written there; initialise()
    //  starts from it (offset 4), reset() too
    scalarField startNodes_;

    void checkRelaxation() const;
    void setBoundaries();
    void initialise();

    //- Voxelised mesh: read the start time's uniform/latticeState
    //  (startNodes_), or say why the nodes start from U and p
    void readNodeState();

    //- Voxelised mesh: write uniform/latticeState at a write time (the
    //  written U and p are the lattice's at the cell centres, fewer than
    //  the nodes: a restart from them alone loses the flow between them)
    void writeNodeState() const;
    void checkInitialFields() const;

    //- Fatal error where no patch sets the pressure and the velocity
    //  patches let in a net flux (the closed domain would fill)
    void checkContinuity() const;

    //- The smallest tau allowed (lbmProperties minTau, default 0.501)
    scalar minTau() const;

    //- Density and velocity (lattice units) at a cell centre: the node on
    //  a lattice mesh, interpolated on a voxelised one
    void cellValue(const label celli, scalar& rho, vector& u) const;

public:

    //- dryRun: the case read and checked, no output file opened (a dry
    //  run over a finished run leaves its postProcessing as it was)
    lbmFluid(const fvMesh& mesh, const Time& runTime, bool dryRun = false);

    bool dryRun() const { return dryRun_; }

    //- Fatal unless the case's system/controlDict has a writeInterval > 0
    //  (before the Time is made: OpenFOAM's Time divides by it)
    static void checkControlDict(const fileName& caseDir);

    const lbmUnits& units() const { return units_; }

    //- The time last written (the one a stopped run keeps)
    const word& lastWritten() const { return lastWritten_; }

    //- The largest lattice velocity |u| deltaT/dx allowed
    scalar maxLatticeVelocity() const { return maxLatticeVelocity_; }

    //- The lattice velocity at which the divergence checks stop the run
    static constexpr scalar stopLatticeVelocity = 0.4;

    //- The largest lattice velocity the divergence checks saw
    scalar maxLatticeVelocitySeen() const { return uMaxSeen_; }

    //- Fluid density (kg/m3)
    scalar rho() const { return rho_.value(); }

    //- Kinematic viscosity (m2/s)
    scalar nu() const { return nu_.value(); }

    //- Back to the initial state (fluid at the initial conditions)
    void reset();
    const rbc::lbm::LbmSolver& solver() const { return *solver_; }
    rbc::lbm::LbmSolver& solver() { return *solver_; }
    const latticeMesh& lattice() const { return lmesh_; }

    const volVectorField& U() const { return U_; }
    const volScalarField& p() const { return p_; }

    //- One lattice step (= deltaT), with the periodic health check
    void evolve();

    //- Stop with a FatalError if the state is not finite or out of range
    void checkHealth() const;

    //- Copy the lattice state into U and p (checks health first); at a
    //  write time, or where written says the fields are written now (a
    //  run that ends on a decided passage, writeAndEnd), also the time's
    //  uniform/latticeState (voxelised meshes)
    void updateFields(bool written = false);

    //- True where a function object of controlDict may execute or write
    //  between write times (an executeControl or writeControl other than
    //  writeTime, the default being every step): U and p must then be
    //  formed every step, or it reads the last write's
    bool functionObjectsBetweenWrites() const;

    //- True where a function object of controlDict executes or writes at
    //  this step, by its executeControl/writeControl and their intervals
    //  as OpenFOAM's timeControl decides (timeStep: the time index a
    //  multiple of the interval; runTime, adjustableRunTime: the step
    //  that crosses a multiple of it; onEnd: the step reaching endTime;
    //  clockTime, cpuTime: any step), unless disabled (enabled false) or
    //  outside timeStart to timeEnd
    bool functionObjectsActNow() const;

    //- The step the logs name: the case's time index (which a restart
    //  continues, as uniform/time and foamToVTK count), or the steps made
    //  where the caller does not advance the time (the utilities)
    label stepIndex() const { return max(label(runTime_.timeIndex()), steps_); }

    //- Progress line every reportInterval seconds (force: now, at the end
    //  of the run, with a last look for edits of the constant files): the
    //  time, the step, steps/s, MLUPS and the ETA, of the steps to endTime
    //  or of stepsLeft where given (>= 0), followed by etaNote
    void report(bool force = false, scalar stepsLeft = -1, const char* etaNote = "");

    //- Force (N) on the 'forces' patches at the last sample
    const vector& force() const { return force_; }

    //- Add the force of f on the boundaries (lattice units, by boundary
    //  id; the second argument takes the part found for no boundary) to
    //  the forces on patches from now on: the immersed cells' share,
    //  which the fluid's momentum exchange does not carry
    void setWallForceSource
    (
        std::function
        <
            std::vector<std::array<double, 3>>(std::array<double, 3>&)
        > f
    )
    {
        wallForceSource_ = std::move(f);
    }

    //- The forces on patches are sampled
    bool forcesOn() const { return forceInterval_ > 0; }

    //- Lattice updates per second (millions) since the start
    scalar MLUPS() const;
};

} // End namespace Foam

#endif
