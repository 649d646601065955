/*---------------------------------------------------------------------------*\
    rbcLbmFoam: OpenFOAM adapter

Class
    Foam::lbmCells

Description
    The immersed cells of a case: reads constant/cellProperties and the
    cell types it uses (constant/cellTypes/<type>, cellTypeReader.H),
    places the cells, advances them with the fluid (coupling's
    ImmersedSystem), writes their membranes (membraneVtk.H) at write
    times and their statistics to
    postProcessing/cells/<startTime>/cellStatistics.dat.

    Nothing crosses silently: points inside a wall are reported at the
    step they occur, and every statisticsInterval steps each pair of cells
    whose bounding boxes meet is checked for points of one inside the
    other (count, cells, time). With two cells or more,
    postProcessing/cells/<startTime>/contact.dat logs at the same interval
    the smallest distance between points of different cells (within the
    largest pair cutoff; -1 beyond) and the points found inside another
    cell.

    Restart: every write time after the start also gets
    <time>/uniform/cellState, each cell's points and point velocities
    (SI). A run started from a time that has one (startFrom latestTime,
    or startTime) takes the cells from it instead of placing them: the
    cells of cellProperties by name, each with its type and point count
    checked; a cell missing from the state (it left through the outlet)
    is not placed. Their forces are recomputed from the restored fluid
    (lbmFluid: equilibrium of the written U and p), so a restart
    continues the run closely, not bit for bit. Passage monitors continue
    from their state in uniform/cellState (outcome, entry and slow times,
    largest elongation); their files go to postProcessing/passage/<startTime>.

    Without constant/cellProperties the case has no cells and this class
    does nothing.

Usage
    constant/cellProperties:
    \verbatim
    cells
    {
        rbc0
        {
            type        RBC;                  // constant/cellTypes/RBC
            position    (20e-6 12e-6 12e-6);  // centroid (m)
            rotation    (0 90 0);             // degrees about x, then y, then z
            velocity    (0 0 0);              // initial (m/s)
            force       (0 0 0);              // optional total external force (N)
            inside      ctc0;                 // optional: a nucleus, placed in
                                              // cell ctc0 (listed before it)
            forceUntil  1e-3;                 // optional: force off from then (s)
            pointForces                       // optional forces on points
            {
                left { points (12 40 41); force (-1e-10 0 0); }   // total (N)
            }
        }
    }
    flowDirection       (1 0 0);    // for the extents along and across
    statisticsInterval  10;         // steps between statistics lines

    contact                         // optional: soft repulsion
    {                               //   F = strength ((cutoff/d)^exponent - 1)
        walls                       // per cell type, from the nearest wall
        {
            RBC { strength 1e-12; cutoff 0.5e-6; exponent 2; }   // N, m
            // optional: floor 0.01; force constant closer than floor*cutoff
        }
        cells                       // per pair of types, between points
        {
            RBC_RBC { types (RBC RBC); strength 1e-12; cutoff 0.5e-6; exponent 2; }
        }
    }

    passage                         // optional: follow a cell through a
    {                               // gap (passageMonitor.H)
        cell            rbc0;           // or cells (rbc0 rbc1 ...);
        gap             (20e-6 30e-6);  // along flowDirection (m)
        blockedSpeed    2.5e-5;         // m/s
        blockedTime     5e-4;           // s
        stopAtOutcome   yes;
    }

    outlet                          // optional: remove cells leaving
    {
        direction   (1 0 0);        // a cell whose centroid passes
        position    44e-6;          // this plane (m) is removed and logged
        reinsert    true;           // place it again where it started
    }
    \endverbatim

    | key                | required | default | unit  |
    |--------------------|----------|---------|-------|
    | cells/NAME/type    | yes      |         |       |
    | cells/NAME/position| yes      |         | m     |
    | cells/NAME/rotation| no       | (0 0 0) | deg   |
    | cells/NAME/velocity| no       | (0 0 0) | m/s   |
    | cells/NAME/force   | no       | (0 0 0) | N     |
    | cells/NAME/forceUntil | no    | end     | s     |
    | flowDirection      | no       | (1 0 0) |       |
    | statisticsInterval | no       | 10      | steps |

SourceFiles
    lbmCells.C

\*---------------------------------------------------------------------------*/
#ifndef lbmCells_H
#define lbmCells_H

#include "lbmFluid.H"
#include "cellTypeReader.H"
#include "membraneVtk.H"
#include "ImmersedSystem.H"
#include "OFstream.H"
#include "wallDistance.H"
#include "contact.H"
#include "passageMonitor.H"

#include <map>
#include <memory>

namespace Foam
{

class lbmCells
{
    lbmFluid& fluid_;
    const Time& runTime_;

    std::map<word, std::unique_ptr<rbc::membrane::CellType>> types_;
    std::vector<std::string> typeNames_;

    std::unique_ptr<rbc::coupling::ImmersedSystem> system_;

    //- Unit vector of the mean flow (extents along and across)
    vector flowDirection_;

    label statisticsInterval_;
    label steps_;

    //- The types' cells feel the fluid (membraneOnly)
    bool coupled_ = true;

    std::unique_ptr<membraneVtkWriter> writer_;
    autoPtr<OFstream> statistics_;

    // Contact and outlet

        std::unique_ptr<rbc::coupling::WallDistance> walls_;
        rbc::coupling::ContactModel contact_;
        bool outletActive_;
        vector outletDirection_;
        scalar outletPosition_;
        bool reinsert_;

        //- Where each cell was placed: (type, position, rotation, velocity)
        struct placement { word type; point position; vector rotation, velocity; };
        std::map<int, placement> placements_;

        //- The cellProperties name of each cell (a re-inserted cell takes
        //  the name of the one it replaces: one live cell per name)
        std::map<int, word> nameOf_;

        //- On a restart: <startTime>/uniform/cellState, the cells as the
        //  earlier run wrote them
        autoPtr<IOdictionary> restartState_;

        //- The cells come from cellProperties: their state is written
        //  (also once every cell has left)
        bool writeState_;

        label removed_;

        //- Cells whose 'force' stops at a time: id -> end time (s)
        std::map<int, scalar> forceUntil_;

        //- Points found inside another cell, over the run
        label penetrations_;

        //- Points inside walls: at the last warning, steps with any, most
        label lastCrossings_, crossingSteps_, maxCrossings_;

        //- Local stretch of the membranes (checkStretch): the largest
        //  ratio of a triangle's area to its rest area seen, with its cell
        //  and time (for the log's end; kept over a restart)
        scalar maxStretch_;
        label stretchCell_;
        scalar stretchTime_;

        //- A tear going on: the cells' largest ratio above stretchTorn at
        //  every check since time 'since' (-1: none), step 'step' of this
        //  run (negative: before a restart), in cell 'cell', where (place,
        //  side of the centroid, wall distance) and whether at a wall; its
        //  largest ratio so far and when. Cleared when the ratio falls
        //  back (a healthy passage's moment at 4 times is no tear at a
        //  later divergence); kept over a restart
        struct tearState
        {
            scalar since = -1;
            label step = 0;
            label cell = -1;
            std::string where;
            bool atWall = false;
            scalar ratio = 0;
            scalar time = 0;
        };
        tearState tear_;

        //- The first time a point was inside a wall in this run (-1: none)
        scalar firstCrossingTime_;

        //- Nuclei: cell id -> id of the cell it lies in
        std::map<int, int> hostOf_;

        //- Optional: the passage of cells through a gap, one monitor per
        //  followed cell
        std::vector<std::unique_ptr<passageMonitor>> passage_;

        //- The monitors were given as a list (cells): the outcome table
        bool severalPassage_;

        //- postProcessing/cells/<t>/contact.dat: closest approach of
        //  points of different cells, points inside other cells
        autoPtr<OFstream> contactStatistics_;

    //- Points of each cell inside another cell (winding number), for the
    //  pairs whose bounding boxes overlap; reported with time and cells.
    //  Returns the number of such points.
    label checkPenetration();

    //- The largest stretch of a membrane triangle over its rest area
    //  (every statisticsInterval steps), for the stop message of a
    //  diverged run and the log's end
    void checkStretch();

    //- A triangle at this many times its rest area, still at the last
    //  check before a divergence: the membrane torn locally, in the stop
    //  message. Not warned about
    //  while the run goes on: healthy passages reach it for a moment at
    //  their rear (the rbcConstriction tutorial's red cell 4.3 times, the
    //  pore study's at 4 um 22 times, both passing), a diverging blister
    //  passes 3 at once on its way to 68
    static constexpr scalar stretchTorn = 3;

    //- A stretch first above stretchTorn fewer steps than this before a
    //  divergence belongs to the divergence (measured: a drag instability
    //  stretched a red cell's triangle 3 times 4 steps before its stop; a
    //  blister grew for 430 steps, a pinch at a wall for 1750)
    static constexpr label stretchSlowSteps = 100;

    void readContact(const dictionary& dict);
    void readOutlet(const dictionary& dict);

    //- Cells past the outlet: removed (and placed again if asked)
    void checkOutlet();

    //- Fatal unless the gap of m lies in the domain and beyond its cell's
    //  start (pd: the passage dictionary, for the message)
    void checkPassageGap(const dictionary& pd, const passageMonitor& m) const;

    //- Warn where the gap of m ends inside the flow's narrowest section
    //  (the layers across flow direction n with the fewest fluid nodes),
    //  or holds none of it
    void checkPassageNarrowest(const passageMonitor& m, const vector& n) const;

    //- Sample the cells the passage monitors follow (unsampledOnly: those
    //  not sampled at this time yet)
    void samplePassage(bool unsampledOnly = false);

    //- The passage dictionary: one monitor per cell named
    void readPassage(const dictionary& dict, const std::map<word, std::pair<int, word>>& placed);

    void readCells(const IOdictionary& dict);

    //- Cell name of cellProperties (type typeName) as the restart state
    //  has it: its points and their velocities; fatal (naming where) if
    //  the state does not fit the type or the lattice
    rbc::membrane::Cell& restoreCell
    (
        const word& name,
        const word& typeName,
        const string& where,
        const int host
    );

    //- <time>/uniform/cellState: every cell's points and velocities (SI,
    //  full precision), for a restart from this time
    void writeState() const;

    //- A cell in messages: its cellProperties name (cell rbc1, id 0),
    //  or its id where it has none
    string cellLabel(const int id) const;

    //- Fatal if x (lattice units) overlaps an existing cell other than
    //  host; with host >= 0, also fatal unless x lies inside cell host
    void checkOverlap
    (
        const rbc::membrane::Points& x,
        const string& where,
        const int host
    ) const;

    //- Number of points of x (lattice units) not in a fluid node's cell;
    //  with deepOnly, of those with no fluid node among the 8 around them
    //  (deeper in a wall than the nodes next to it, or outside the domain)
    label pointsOutsideFluid
    (
        const rbc::membrane::Points& x,
        rbc::membrane::Vec3& first,
        const bool deepOnly = false
    ) const;

    //- Refuse a force (key of d, N) that would drive cell faster than
    //  the run's stop speed in free fluid; warn above maxLatticeVelocity
    void checkDrivingForce
    (
        const dictionary& d,
        const word& key,
        const scalar F,
        const rbc::membrane::Cell& cell
    ) const;


public:

    //- Read constant/cellProperties if present (readCase = false: start
    //  empty, types and cells are added by the caller)
    lbmCells(lbmFluid& fluid, const Time& runTime, bool readCase = true);

    ~lbmCells();

    bool empty() const { return !system_ || system_->cells().empty(); }

    //- The passage monitors have all decided and ask the run to stop
    bool stopRequested() const
    {
        if (passage_.empty()) return false;
        for (const auto& m : passage_) if (!m->stopRequested()) return false;
        return true;
    }

    //- At the end of the run: the passage outcomes (if monitored)
    void finish();

    rbc::coupling::ImmersedSystem& system() { return *system_; }

    //- Type by name, read from constant/cellTypes on first use
    const rbc::membrane::CellType& type
    (
        const word& name,
        const dictionary* namedIn = nullptr
    );

    //- The types read from now on serve membrane-only equilibria, not
    //  cells in the fluid (no drag-stability check)
    void membraneOnly() { coupled_ = false; }

    //- Add (or replace) a type from an edited dictionary
    rbc::membrane::CellType& addType
    (
        const word& name,
        const dictionary& dict,
        bool verbose = true
    );

    //- The rotation of a placed cell: rotation (deg) about x, then y,
    //  then z
    static Eigen::Matrix3d rotationMatrix(const vector& degrees);

    //- Place a cell: centroid (m), rotation (deg), velocity (m/s); fatal
    //  (naming where) if any point is outside the fluid, or the cell
    //  overlaps another. With host >= 0 the cell is a nucleus: it must lie
    //  wholly inside cell host and may not overlap any other.
    rbc::membrane::Cell& addCell
    (
        const word& typeName,
        const point& position,
        const vector& rotationDeg,
        const vector& velocity,
        const string& where,
        const int host = -1
    );

    void clearCells();

    //- Steps of the time loop around the fluid step
    void spreadForces();
    void advance();

    //- One coupled step: spreadForces, the fluid's evolve, advance
    void step();

    //- Membranes at this write time
    void write();

    //- One line per cell in the statistics table
    void writeStatistics();

    // Units

        point toSI(const rbc::membrane::Vec3& x) const;
        rbc::membrane::Vec3 toLattice(const point& p) const;
        scalar velocityToSI() const { return fluid_.units().dx()/fluid_.units().dt(); }
        scalar forceToSI() const;
};

} // End namespace Foam

#endif
