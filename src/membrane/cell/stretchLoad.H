/*---------------------------------------------------------------------------*\
    rbcLbmFoam: membrane mechanics (plain C++17 with Eigen, no OpenFOAM)

Description
    The optical-tweezers load of Cimrak et al. 2012, Sect. 4.2 (Mills et
    al. 2004): equal and opposite forces on two small contact patches at
    the opposite ends of the cell along an axis, and the diameters the
    experiment measures.

    A patch is either the points within a radius of the end point (the
    point furthest along -axis or +axis; default radius 1 um, the 2 um
    bead contact) or a fraction of all points, those furthest along the
    axis.

SourceFiles
    stretchLoad.C

\*---------------------------------------------------------------------------*/
#ifndef rbcMembrane_stretchLoad_H
#define rbcMembrane_stretchLoad_H

#include "TriMesh.H"

#include <vector>

namespace rbc
{
namespace membrane
{

struct StretchPatches
{
    std::vector<int> minus;     //!< patch at the -axis end (pulled along -axis)
    std::vector<int> plus;      //!< patch at the +axis end (pulled along +axis)
};

//- Patches of the points within radius of the two end points
StretchPatches patchesByRadius(const Points& x, const Vec3& axis, double radius);

//- Patches of the given fraction of the points at each end
StretchPatches patchesByFraction(const Points& x, const Vec3& axis, double fraction);

//- Extent of x along a unit direction (max - min of the projections)
double extent(const Points& x, const Vec3& direction);

//- Per-point external force for a total force f pulling the patches apart
//  (f/|minus| on each point of minus along -axis, f/|plus| on plus)
Points stretchForces
(
    std::size_t nPoints,
    const StretchPatches& p,
    const Vec3& axis,
    double f
);

} // End namespace membrane
} // End namespace rbc

#endif
