/*---------------------------------------------------------------------------*\
    rbcLbmFoam: fluid-object coupling (plain C++17, joins src/lbm and
    src/membrane; neither includes the other)

Description
    The narrow interface between the lattice and the membranes (Cimrak et
    al. 2012, Sect. 2.3): velocity at a point and force at a point, by
    trilinear weights over the 8 lattice nodes around it. The weight of a
    node is the volume of the cuboid between the point and the opposite
    node, so the weights sum to one and a linear velocity field is
    interpolated exactly. Spreading uses the same weights, so the force
    taken from the points is given to the fluid in full.

    Positions are in lattice units: node (i, j, k) sits at (i, j, k).
    Periodic directions wrap; solid nodes carry zero velocity and receive
    no force (a point there is a contact failure, reported elsewhere).

SourceFiles
    ibStencil.C

\*---------------------------------------------------------------------------*/
#ifndef rbcCoupling_ibStencil_H
#define rbcCoupling_ibStencil_H

#include "LbmSolver.H"
#include "TriMesh.H"

#include <cstddef>

namespace rbc
{
namespace coupling
{

using membrane::Vec3;

struct Stencil
{
    std::size_t node[8];    //!< node index in the block
    double w[8];            //!< trilinear weight (0 for solid nodes)
    int k[8];               //!< z index of the node (for race-free spreading)
};

//- The nodes around a point, per axis: the two lattice coordinates
//  floor(X) and floor(X) + 1 (wrapped on periodic axes: a point is rarely
//  more than a period out, so one add or subtract), the fraction
//  X - floor(X), and each coordinate's part of block 0's node index (the
//  three parts add up to Block::index; 0 for a coordinate beyond the
//  ghost layer of a non-periodic axis, which inside() tells)
struct NodePairs
{
    int v[3][2];
    std::size_t part[3][2];
    double f[3];
    bool within[3][2];      //!< -1 <= v <= n

    bool inside(int di, int dj, int dk) const
    {
        return within[0][di] && within[1][dj] && within[2][dk];
    }

    std::size_t node(int di, int dj, int dk) const
    {
        return part[0][di] + part[1][dj] + part[2][dk];
    }
};

//- The node pairs around X; false if X is not finite
bool nodePairs(const lbm::Lattice& L, const Vec3& X, NodePairs& p);

//- Stencil of position X; false if X is outside a non-periodic lattice
bool ibStencil(const lbm::Lattice& L, const Vec3& X, Stencil& s);

//- Fluid velocity interpolated at s: at each node the populations about
//  to collide (streamed, LbmSolver::streamedMoments, so call
//  LbmSolver::prepareStep first) with half the force density of the last
//  step, (sum_i e_i f_i + (g + F)/2)/rho: the Guo velocity of the coming
//  collision with the force predicted by the last one
Vec3 interpolate(const lbm::LbmSolver& fluid, const Stencil& s);

//- Add the force F (lattice units) to the block's per-node force
void spread(lbm::Block& B, const Stencil& s, const Vec3& F);

} // End namespace coupling
} // End namespace rbc

#endif
