/*---------------------------------------------------------------------------*\
    rbcLbmFoam: fluid-object coupling

Description
    Contact between cells and walls, and between cells (Cimrak et al. 2012,
    Sect. 1; MODEL.md section 6): a soft repulsion on membrane points,
        F(d) = F0 ((dc/d)^n - 1)   for d < dc,   0 beyond,
    d the distance to the wall (WallDistance) along its normal, or between
    points of two different cells along their separation (equal and
    opposite). d is floored at f dc (floor f, default 0.01): closer in,
    the force stays at its value there, F0 (f^-n - 1). The default holds a
    rigid bead pressed into a gap by the whole flow. A soft membrane
    squeezed by a jet into a pore's corners can reach the floor, and the
    force there (10^4 F0 at 0.01) shoots a point off through the fluid at
    about half a node per step (a run through a 2 um pore diverged so); a
    floor of 0.1 caps the force at 99 F0 (tutorials/ctcFilter -pore).

    Cell pairs are found with cell lists of spacing dc over the points
    within reach of another cell (inside the box of a cell whose type
    repels theirs, widened by the largest cutoff): cost linear in the
    number of points, and small while the cells are apart. Parameters per
    cell type (walls) and per pair of types (cells), lattice units.

    Crossings are counted, not hidden: a point with d < 0 is inside a wall.

SourceFiles
    contact.C

\*---------------------------------------------------------------------------*/
#ifndef rbcCoupling_contact_H
#define rbcCoupling_contact_H

#include "wallDistance.H"
#include "Cell.H"

#include <deque>
#include <map>
#include <string>

namespace rbc
{
namespace coupling
{

struct SoftRepulsion
{
    double F0 = 0;          //!< force scale
    double cutoff = 0;      //!< dc
    double exponent = 2;    //!< n

    //- The force is constant closer than floor*cutoff
    double floor = 0.01;

    double force(double d) const
    {
        if (!(d < cutoff)) return 0;
        const double r = cutoff/std::max(d, floor*cutoff);
        return F0*(std::pow(r, exponent) - 1);
    }
};

class ContactModel
{
    const WallDistance* walls_;
    std::map<std::string, SoftRepulsion> wall_;
    std::map<std::pair<std::string, std::string>, SoftRepulsion> pair_;

    //- Points inside walls in the last call, and the first cell with one
    long wallCrossings_;
    int crossingCell_;

    //- Smallest distance between points of different cells in the last call
    double minSeparation_;

    const SoftRepulsion* pairFor(const std::string& a, const std::string& b) const;

    //- The wall force on point X of a cell with repulsion s (false: none,
    //  far from the walls); d: X's wall distance
    bool wallForce(const Vec3& X, const SoftRepulsion& s, Vec3& F, double& d) const;

public:

    ContactModel()
    :
        walls_(nullptr), wallCrossings_(0), crossingCell_(-1),
        minSeparation_(1e300)
    {}

    void setWalls(const WallDistance& w) { walls_ = &w; }
    void setWall(const std::string& type, const SoftRepulsion& s) { wall_[type] = s; }
    void setPair(const std::string& a, const std::string& b, const SoftRepulsion& s);

    //- Add contact forces of all cells at their positions to F
    void addForces
    (
        const std::deque<membrane::Cell>& cells,
        std::deque<membrane::Points>& F
    );

    //- The walls' reactions to the cells' wall contact at their positions
    //  (the forces addForces gives, taken back): -F of each point's wall
    //  force added to R[id] for the boundary id of the wall node nearest
    //  to the point (R sized by the caller for every id), or to unassigned
    //  where no wall node with an id is within reach of the point
    //  (cells c with active[c] false skipped: a cell added since the
    //  last addForces has had no contact force yet)
    void addWallReactions
    (
        const std::deque<membrane::Cell>& cells,
        const std::vector<bool>& active,
        std::vector<Vec3>& R,
        Vec3& unassigned
    ) const;

    long wallCrossings() const { return wallCrossings_; }

    //- Id of the first cell with a point in a wall (-1: none)
    int crossingCell() const { return crossingCell_; }

    bool empty() const { return wall_.empty() && pair_.empty(); }

    //- The wall repulsion's cutoff of a type (0: the type has none)
    double wallCutoff(const std::string& type) const
    {
        const auto it = wall_.find(type);
        return it == wall_.end() ? 0 : it->second.cutoff;
    }

    //- A repulsion is set between types a and b
    bool hasPair(const std::string& a, const std::string& b) const
    {
        return pairFor(a, b) != nullptr;
    }
    double minSeparation() const { return minSeparation_; }
};

} // End namespace coupling
} // End namespace rbc

#endif
