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
    taken from the points is given to the fluid in full where the 8 nodes
    are fluid.

    Positions are in lattice units: node (i, j, k) sits at (i, j, k).
    Periodic directions wrap; solid nodes carry zero velocity and receive
    no force: within a spacing of a wall their share of a point's force
    goes to the wall, and the interpolation is first-order accurate there
    (the weights are not renormalised; the wall contact keeps points
    about a cutoff away, and a point inside a wall is reported elsewhere).

SourceFiles
    ibStencil.C

\*---------------------------------------------------------------------------*/
#ifndef rbcCoupling_ibStencil_H
#define rbcCoupling_ibStencil_H

#include "LbmSolver.H"
#include "TriMesh.H"

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace rbc
{
namespace coupling
{

using membrane::Vec3;

//- The 8 nodes around a point, x fastest: node c = di + 2 dj + 4 dk.
//  104 bytes: 32-bit node indices (ImmersedSystem refuses a block of more
//  nodes) and one z index per layer of 4. The coupling stores it only for
//  points with a node that is not fluid (PointStencil).
struct Stencil
{
    std::uint32_t node[8];  //!< node index in the block
    double w[8];            //!< trilinear weight (0 for solid nodes)
    int k[2];               //!< z index of nodes 0-3 and of nodes 4-7 (for
                            //!< race-free spreading)
};

//- A stencil as the coupling stores it for every point: 32 bytes (it is
//  written once and read twice every step, and the 104 bytes of a
//  Stencil for each of 1000 cells' points, 42 MB, went to memory and back
//  three times a step). Where all 8 nodes are fluid (a cell away from
//  walls) it is compact: the fractions f, node 0 and its z index, with
//  the nodes node + {0, dx} + {0, dy} + {0, dz} (the block's strides, or
//  on an axis that wraps round a periodic one, back to its coordinate 0)
//  and the weights fillStencil's from f, the same to the last bit
//  (StencilMaker::expand). Elsewhere the point keeps a full Stencil,
//  which k points to.
struct alignas(32) PointStencil
{
    double f[3];            //!< X - floor(X) per axis
    std::uint32_t node;     //!< node 0, floor(X) (wrapped) in the block
    //- >= 0: compact, its bits 0-27 the z index of nodes 0-3 and bits
    //  28, 29, 30 set where the x, y, z pair wraps round a periodic axis;
    //  < 0: the full Stencil -1 - k of the cell's list. (A block of fewer
    //  than 2^32 nodes has fewer than 2^28 planes: a plane holds at least
    //  16 x 3 nodes, padding and halo included.)
    std::int32_t k;

    static constexpr int wrapShift = 28;

    bool compact() const { return k >= 0; }

    //- Compact and wrapped round no axis: the nodes are node + {0, 1} +
    //  {0, sy} + {0, sz}
    bool plain() const { return std::uint32_t(k) < (1u << wrapShift); }

    //- Of a compact stencil: the z index of nodes 0-3
    int z() const { return k & ((1 << wrapShift) - 1); }

    //- Of a compact stencil: the pair of axis a wraps
    bool wraps(int a) const { return (k >> (wrapShift + a)) & 1; }
};

//- The trilinear weights of a compact stencil, node c = di + 2 dj + 4 dk,
//  rounded as fillStencil rounds them
inline void compactWeights(const PointStencil& p, double w[8])
{
    const double wx[2] = {1 - p.f[0], p.f[0]};
    const double wy[2] = {1 - p.f[1], p.f[1]};
    const double wz[2] = {1 - p.f[2], p.f[2]};
    int c = 0;
    for (int dk = 0; dk < 2; ++dk)
    for (int dj = 0; dj < 2; ++dj)
    {
        const double wyz = wy[dj]*wz[dk];
        for (int di = 0; di < 2; ++di, ++c) w[c] = wx[di]*wyz;
    }
}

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

//- The node pairs around X; false if X is not finite (inline: once per
//  point and step)
inline bool nodePairs(const lbm::Lattice& L, const Vec3& X, NodePairs& p)
{
    const auto& n = L.n();
    const lbm::Block& B = L.blocks()[0];
    const std::size_t stride[3] =
        {1, std::size_t(B.N()[0]), std::size_t(B.N()[0])*std::size_t(B.N()[1])};
    for (int a = 0; a < 3; ++a)
    {
        const double fl = std::floor(X[a]);
        if (!std::isfinite(fl)) return false;
        p.f[a] = X[a] - fl;
        const int shift = lbm::Block::halo + (a == 0 ? lbm::Block::xPad : 0);
        for (int d = 0; d < 2; ++d)
        {
            int w = int(fl) + d;
            if (L.periodic()[a])
            {
                if (w < 0) w += n[a];
                else if (w >= n[a]) w -= n[a];
                if (w < 0 || w >= n[a]) w = ((w % n[a]) + n[a]) % n[a];
            }
            p.v[a][d] = w;
            p.within[a][d] = w >= -1 && w <= n[a];
            p.part[a][d] = p.within[a][d] ? std::size_t(w + shift)*stride[a] : 0;
        }
    }
    return true;
}

//- Stencil of position X; false if X is outside a non-periodic lattice
bool ibStencil(const lbm::Lattice& L, const Vec3& X, Stencil& s);

//- The stencil from each axis's fractions f, the two parts of the node
//  index (NodePairs::part) and the two z indices: trilinear weights, 0 at
//  nodes that are not fluid
inline void fillStencil
(
    const double f[3],
    const std::size_t part[3][2],
    const int k0,
    const int k1,
    const std::uint8_t* flags,
    Stencil& s
)
{
    const double wx[2] = {1 - f[0], f[0]};
    const double wy[2] = {1 - f[1], f[1]};
    const double wz[2] = {1 - f[2], f[2]};
    int c = 0;
    for (int dk = 0; dk < 2; ++dk)
    for (int dj = 0; dj < 2; ++dj)
    {
        const double w = wy[dj]*wz[dk];
        for (int di = 0; di < 2; ++di, ++c)
        {
            const std::size_t node = part[0][di] + part[1][dj] + part[2][dk];
            s.node[c] = std::uint32_t(node);
            s.w[c] = flags[node] == lbm::FLUID ? wx[di]*w : 0;
        }
    }
    s.k[0] = k0;
    s.k[1] = k1;
}

//- ibStencil for many points of one lattice: its constants held, and the
//  common case (floor(X) within [-1, n - 1] on every axis, [-n, 2n - 1] on
//  a periodic one: one wrap at most) inline; the rest goes to ibStencil
class StencilMaker
{
    const lbm::Lattice& L_;
    //- The range of floor(X) of the common case: -1 to n - 1, and on a
    //  periodic axis -n to 2n - 1 (one period out either way, one add or
    //  subtract)
    double lo_[3], hi_[3];
    int n_[3];
    bool periodic_[3];
    std::size_t stride_[3];
    int shift_[3];              //!< halo (and padding) before coordinate 0
    const std::uint8_t* flags_;

public:

    explicit StencilMaker(const lbm::Lattice& L);

    bool operator()(const Vec3& X, Stencil& s) const
    {
        double f[3];
        std::size_t part[3][2];
        int k[2] = {0, 0};
        for (int a = 0; a < 3; ++a)
        {
            const double fl = std::floor(X[a]);
            // (false for NaN)
            if (!(fl >= lo_[a] && fl <= hi_[a])) return ibStencil(L_, X, s);
            f[a] = X[a] - fl;
            int i0 = int(fl);
            if (periodic_[a])
            {
                if (i0 < 0) i0 += n_[a];
                else if (i0 >= n_[a]) i0 -= n_[a];
            }
            int i1 = i0 + 1;
            if (periodic_[a] && i1 == n_[a]) i1 = 0;
            part[a][0] = std::size_t(i0 + shift_[a])*stride_[a];
            part[a][1] = std::size_t(i1 + shift_[a])*stride_[a];
            if (a == 2)
            {
                k[0] = i0;
                k[1] = i1;
            }
        }
        fillStencil(f, part, k[0], k[1], flags_, s);
        return true;
    }

    //- The stencil of X as the coupling stores it: p compact where it can
    //  be (PointStencil; s not written), else the full stencil in s and
    //  p.k = -1; false if X is outside the lattice (as operator()). With
    //  fluid, the caller knows every node X can touch to be fluid
    //  (fluidBox), and no flag is read for a compact one
    bool operator()(const Vec3& X, PointStencil& p, Stencil& s, bool fluid = false) const;

    //- The compact stencils of the 8 points X[0 .. 8) at once (AVX-512:
    //  one point per vector lane), for points whose every stencil node is
    //  fluid (fluidBox): where all 8 are operator()'s common case, the
    //  stencils of operator() to the last bit, and with marks, all 8 nodes
    //  of each marked. False, and nothing written, where one is not (and
    //  on builds without AVX-512): then operator() serves them one by one
    bool eight(const Vec3* X, PointStencil* p, std::uint8_t* marks) const;

    //- The block's strides in y and z (the nodes of a plain stencil)
    std::size_t sy() const { return stride_[1]; }
    std::size_t sz() const { return stride_[2]; }

    //- The 8 nodes of a compact stencil
    void nodes(const PointStencil& p, std::uint32_t node[8]) const
    {
        std::size_t d[3];
        for (int a = 0; a < 3; ++a)
        {
            // (a wrapped pair: from coordinate n - 1 back to 0, modulo
            // 2^64)
            d[a] = p.wraps(a) ? stride_[a] - std::size_t(n_[a])*stride_[a] : stride_[a];
        }
        for (int c = 0; c < 8; ++c)
        {
            node[c] = std::uint32_t
            (
                p.node + (c & 1 ? d[0] : 0) + (c & 2 ? d[1] : 0) + (c & 4 ? d[2] : 0)
            );
        }
    }

    //- The Stencil of a compact stencil, as operator() gives it
    Stencil expand(const PointStencil& p) const
    {
        Stencil s;
        compactWeights(p, s.w);
        nodes(p, s.node);
        s.k[0] = p.z();
        s.k[1] = p.wraps(2) ? 0 : p.z() + 1;
        return s;
    }

    //- True if every node of every stencil of the n points X can touch
    //  (the box of their floor(X) to floor(X) + 1, wrapped on periodic
    //  axes) is fluid: one pass over the box's flags instead of 8 flags
    //  per point
    bool fluidBox(const Vec3* X, std::size_t n) const;
};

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
