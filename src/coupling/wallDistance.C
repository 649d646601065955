#include "wallDistance.H"
#include "ibStencil.H"

#include <algorithm>
#include <cmath>

namespace rbc
{
namespace coupling
{

WallDistance::WallDistance(const lbm::Lattice& lattice, double range)
:
    lattice_(lattice),
    range_(range)
{
    const lbm::Block& B = lattice.blocks()[0];
    const auto& n = lattice.n();
    d_.assign(B.nNodes(), range_);
    const int R = int(std::ceil(range_ + 0.5));

    // Brute force within the range: each node against the nodes of the
    // other kind in a (2R+1)^3 box (periodic directions wrap)
    for (int k = -1; k <= n[2]; ++k)
    for (int j = -1; j <= n[1]; ++j)
    for (int i = -1; i <= n[0]; ++i)
    {
        const bool fluid = lattice.flag(i, j, k) == lbm::FLUID;
        double best2 = 1e300;
        for (int c = -R; c <= R; ++c)
        for (int b = -R; b <= R; ++b)
        for (int a = -R; a <= R; ++a)
        {
            const double r2 = double(a*a + b*b + c*c);
            if (r2 >= best2) continue;
            std::array<int, 3> g = lattice.wrap({i + a, j + b, k + c});
            bool inside = true;
            for (int q = 0; q < 3; ++q) inside = inside && g[q] >= -1 && g[q] <= n[q];
            // beyond the ghost layer: solid (outside the domain)
            const bool otherFluid =
                inside && lattice.flag(g[0], g[1], g[2]) == lbm::FLUID;
            if (otherFluid != fluid) best2 = r2;
        }
        const double dist =
            best2 < 1e299 ? std::sqrt(best2) - 0.5 : range_;
        d_[B.index(i, j, k)] =
            fluid ? std::min(dist, range_) : -std::min(dist, range_);
    }
}


double WallDistance::node(int i, int j, int k) const
{
    const auto g = lattice_.wrap({i, j, k});
    const auto& n = lattice_.n();
    for (int q = 0; q < 3; ++q)
    {
        if (g[q] < -1 || g[q] > n[q]) return -range_;
    }
    return d_[lattice_.blocks()[0].index(g[0], g[1], g[2])];
}


double WallDistance::at(const Vec3& X, Vec3& gradient) const
{
    // The 8 nodes around X as the coupling's stencils find them; beyond
    // the ghost layer of a non-periodic axis: solid, -range
    NodePairs p;
    gradient.setZero();
    if (!nodePairs(lattice_, X, p)) return -range_;
    const double* f = p.f;
    double d = 0;
    for (int dk = 0; dk < 2; ++dk)
    for (int dj = 0; dj < 2; ++dj)
    for (int di = 0; di < 2; ++di)
    {
        const double v = p.inside(di, dj, dk) ? d_[p.node(di, dj, dk)] : -range_;
        const double wx = di ? f[0] : 1 - f[0];
        const double wy = dj ? f[1] : 1 - f[1];
        const double wz = dk ? f[2] : 1 - f[2];
        d += wx*wy*wz*v;
        gradient[0] += (di ? 1 : -1)*wy*wz*v;
        gradient[1] += (dj ? 1 : -1)*wx*wz*v;
        gradient[2] += (dk ? 1 : -1)*wx*wy*v;
    }
    return d;
}

} // End namespace coupling
} // End namespace rbc
