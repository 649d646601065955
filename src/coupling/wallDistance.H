/*---------------------------------------------------------------------------*\
    rbcLbmFoam: fluid-object coupling

Description
    Signed distance to the walls of the lattice geometry, computed once
    (for object-wall contact, Cimrak et al. 2012, Sect. 1 and 4.2 outlook).
    Walls lie halfway between fluid and solid nodes (bounce-back), so a
    node's distance is the distance to the nearest node of the other kind
    less one half: positive in the fluid, negative in walls, zero on the
    wall. Values are exact for walls normal to a lattice axis and within
    half a spacing elsewhere, and capped at +-range.

    At a point the distance is interpolated trilinearly from the 8 nodes
    around it and the wall normal is the gradient of that interpolant.

SourceFiles
    wallDistance.C

\*---------------------------------------------------------------------------*/
#ifndef rbcCoupling_wallDistance_H
#define rbcCoupling_wallDistance_H

#include "Lattice.H"
#include "TriMesh.H"

#include <cstdint>
#include <vector>

namespace rbc
{
namespace coupling
{

using membrane::Vec3;

class WallDistance
{
    const lbm::Lattice& lattice_;
    double range_;

    //- Distance per node of block 0 (halo included), lattice units
    std::vector<double> d_;

    //- Per node (i, j, k) of block 0: the least distance of the cube of
    //  nodes i..i+1, j..j+1, k..k+1 (wrapped on periodic axes, beyond the
    //  ghost layer -range), rounded down to 1/16 of a spacing
    std::vector<std::int8_t> cubeMin_;

public:

    //- Compute from the geometry; distances beyond range are capped
    WallDistance(const lbm::Lattice& lattice, double range);

    double range() const { return range_; }

    const lbm::Lattice& lattice() const { return lattice_; }

    //- Distance of node (i, j, k) (global, ghost layer allowed)
    double node(int i, int j, int k) const;

    //- Distance at a point and its gradient (unit-ish wall normal)
    double at(const Vec3& X, Vec3& gradient) const;

    //- True only where at(X) is certainly above c and above 0: a look-up
    //  of X's cube of nodes, without the interpolation (false where it
    //  cannot tell)
    bool farther(const Vec3& X, double c) const;
};


//- The boundary id of the solid node nearest to X (lattice units) among
//  those with one, within reach spacings along each axis of the node
//  nearest to X (periodic axes wrapped; the ghost layer included); -1 if
//  there is none. Ties go to the first in x-fastest order. For the force
//  a cell puts on a wall: which patch takes it
int nearestBoundaryId(const lbm::Lattice& lattice, const Vec3& X, int reach);

} // End namespace coupling
} // End namespace rbc

#endif
