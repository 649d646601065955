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
    // The two node coordinates per axis, wrapped once (periodic axes)
    int g[3][2];
    for (int a = 0; a < 3; ++a)
    {
        for (int d = 0; d < 2; ++d)
        {
            int v = i0[a] + d;
            if (L.periodic()[a])
            {
                v %= n[a];
                if (v < 0) v += n[a];
            }
            g[a][d] = v;
        }
    }
    const double wx[2] = {1 - f[0], f[0]};
    const double wy[2] = {1 - f[1], f[1]};
    const double wz[2] = {1 - f[2], f[2]};
    const std::uint8_t* flags = B.flags().data();
    int c = 0;
    for (int dk = 0; dk < 2; ++dk)
    for (int dj = 0; dj < 2; ++dj)
    for (int di = 0; di < 2; ++di, ++c)
    {
        s.node[c] = B.index(g[0][di], g[1][dj], g[2][dk]);
        s.k[c] = g[2][dk];
        s.w[c] = flags[s.node[c]] == lbm::FLUID ? wx[di]*wy[dj]*wz[dk] : 0;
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
