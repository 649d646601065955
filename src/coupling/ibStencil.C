#include "ibStencil.H"

#include <cmath>
#include <cstdint>

namespace rbc
{
namespace coupling
{

bool ibStencil(const lbm::Lattice& L, const Vec3& X, Stencil& s)
{
    // Non-periodic axes: nodes -1 and n are the ghost layer (solid), so a
    // point anywhere in [-1, n] has a stencil; its ghost weights are zero
    NodePairs p;
    if (!nodePairs(L, X, p)) return false;
    for (int a = 0; a < 3; ++a)
    {
        if (!p.within[a][0] || !p.within[a][1]) return false;
    }
    fillStencil(p.f, p.part, p.v[2][0], p.v[2][1], L.blocks()[0].flags().data(), s);
    return true;
}


StencilMaker::StencilMaker(const lbm::Lattice& L)
:
    L_(L),
    flags_(L.blocks()[0].flags().data())
{
    const lbm::Block& B = L.blocks()[0];
    const std::size_t stride[3] =
        {1, std::size_t(B.N()[0]), std::size_t(B.N()[0])*std::size_t(B.N()[1])};
    for (int a = 0; a < 3; ++a)
    {
        n_[a] = L.n()[a];
        hi_[a] = n_[a] - 1;
        periodic_[a] = L.periodic()[a];
        stride_[a] = stride[a];
        shift_[a] = lbm::Block::halo + (a == 0 ? lbm::Block::xPad : 0);
    }
}


Vec3 interpolate(const lbm::LbmSolver& fluid, const Stencil& s)
{
    const lbm::Block& B = fluid.lattice().blocks()[0];
    const std::size_t nn = B.nNodes();
    const auto& g = fluid.bodyForce();
    const double* F = B.hasForce() ? B.force().data() : nullptr;
    Vec3 u = Vec3::Zero();
    for (int c = 0; c < 8; ++c)
    {
        if (s.w[c] == 0) continue;
        double rho;
        std::array<double, 3> m;
        fluid.streamedMoments(s.node[c], rho, m);
        for (int a = 0; a < 3; ++a)
        {
            const double Fa = g[a] + (F ? F[a*nn + s.node[c]] : 0);
            u[a] += s.w[c]*(m[a] + 0.5*Fa)/rho;
        }
    }
    return u;
}


void spread(lbm::Block& B, const Stencil& s, const Vec3& F)
{
    const std::size_t nn = B.nNodes();
    double* f = B.force().data();
    for (int c = 0; c < 8; ++c)
    {
        if (s.w[c] == 0) continue;
        for (int a = 0; a < 3; ++a) f[a*nn + s.node[c]] += s.w[c]*F[a];
    }
}

} // End namespace coupling
} // End namespace rbc
