/*---------------------------------------------------------------------------*\
    rbcLbmFoam: fluid-object coupling

Description
    Contact between cells and walls, and between cells (Cimrak et al. 2012,
    Sect. 1; MODEL.md section 6): a soft repulsion on membrane points,
        F(d) = F0 ((dc/d)^n - 1)   for d < dc,   0 beyond,
    d the distance to the wall (WallDistance) along its normal, or between
    points of two different cells along their separation (equal and
    opposite). d is floored at dc/100 so the force stays finite.

    Cell pairs are found with cell lists of spacing dc over all points:
    cost linear in the number of points. Parameters per cell type (walls)
    and per pair of types (cells), lattice units.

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

    double force(double d) const
    {
        if (!(d < cutoff)) return 0;
        const double r = cutoff/std::max(d, 0.01*cutoff);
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

    long wallCrossings() const { return wallCrossings_; }

    //- Id of the first cell with a point in a wall (-1: none)
    int crossingCell() const { return crossingCell_; }

    bool empty() const { return wall_.empty() && pair_.empty(); }
    double minSeparation() const { return minSeparation_; }
};

} // End namespace coupling
} // End namespace rbc

#endif
