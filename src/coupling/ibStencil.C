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
    const auto& n = L.n();
    const lbm::Block& B = L.blocks()[0];
    int i0[3];
    double f[3];
    for (int a = 0; a < 3; ++a)
    {
        const double fl = std::floor(X[a]);
        if (!std::isfinite(fl)) return false;
        i0[a] = int(fl);
        f[a] = X[a] - fl;
        if (!L.periodic()[a] && (i0[a] < -1 || i0[a] + 1 > n[a])) return false;
    }
    // The two node coordinates per axis, wrapped (periodic axes: a point
    // is rarely more than a period out, so one add or subtract), and their
    // parts of the node index, x fastest
    std::size_t part[3][2];
    const std::size_t stride[3] =
        {1, std::size_t(B.N()[0]), std::size_t(B.N()[0])*std::size_t(B.N()[1])};
    int kz[2];
    for (int a = 0; a < 3; ++a)
    {
        int v[2] = {i0[a], i0[a] + 1};
        if (L.periodic()[a])
        {
            for (int& w : v)
            {
                if (w < 0) w += n[a];
                else if (w >= n[a]) w -= n[a];
                if (w < 0 || w >= n[a]) w = ((w % n[a]) + n[a]) % n[a];
            }
        }
        const int shift = lbm::Block::halo + (a == 0 ? lbm::Block::xPad : 0);
        for (int d = 0; d < 2; ++d) part[a][d] = std::size_t(v[d] + shift)*stride[a];
        if (a == 2) { kz[0] = v[0]; kz[1] = v[1]; }
    }
    const double wx[2] = {1 - f[0], f[0]};
    const double wyz[4] =
        {(1 - f[1])*(1 - f[2]), f[1]*(1 - f[2]), (1 - f[1])*f[2], f[1]*f[2]};
    const std::uint8_t* flags = B.flags().data();
    int c = 0;
    for (int dk = 0; dk < 2; ++dk)
    for (int dj = 0; dj < 2; ++dj)
    {
        const std::size_t row = part[2][dk] + part[1][dj];
        const double w = wyz[2*dk + dj];
        for (int di = 0; di < 2; ++di, ++c)
        {
            const std::size_t node = row + part[0][di];
            s.node[c] = node;
            s.k[c] = kz[dk];
            s.w[c] = flags[node] == lbm::FLUID ? wx[di]*w : 0;
        }
    }
    return true;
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
