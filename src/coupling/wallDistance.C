#include "wallDistance.H"
#include "ibStencil.H"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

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

    // The least distance of each cube of 8 nodes, rounded down to 1/16 of
    // a spacing, for farther()
    cubeMin_.assign(B.nNodes(), std::numeric_limits<std::int8_t>::min());
    for (int k = -1; k <= n[2]; ++k)
    for (int j = -1; j <= n[1]; ++j)
    for (int i = -1; i <= n[0]; ++i)
    {
        double m = node(i, j, k);
        for (int c = 1; c < 8; ++c)
        {
            m = std::min(m, node(i + (c & 1), j + ((c >> 1) & 1), k + (c >> 2)));
        }
        const double q = std::floor(16*m);
        cubeMin_[B.index(i, j, k)] = std::int8_t(std::clamp(q, -128.0, 127.0));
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


bool WallDistance::farther(const Vec3& X, const double c) const
{
    // The cube of X's 8 nodes as nodePairs finds it: its node 0
    const auto& n = lattice_.n();
    int w[3];
    for (int a = 0; a < 3; ++a)
    {
        const double fl = std::floor(X[a]);
        if (!(std::abs(fl) < 1e9)) return false;
        w[a] = int(fl);
        if (lattice_.periodic()[a])
        {
            if (w[a] < 0) w[a] += n[a];
            else if (w[a] >= n[a]) w[a] -= n[a];
            if (w[a] < 0 || w[a] >= n[a]) w[a] = ((w[a] % n[a]) + n[a]) % n[a];
        }
        else if (w[a] < -1 || w[a] > n[a])
        {
            return false;
        }
    }
    // (at(X) weighs its 8 values with weights >= 0 that sum to 1 within
    // a few roundings: at least the least of them less 1e-12, for
    // distances of a few spacings)
    const double least = cubeMin_[lattice_.blocks()[0].index(w[0], w[1], w[2])]/16.0;
    return least - 1e-9 > std::max(c, 0.0);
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


int nearestBoundaryId(const lbm::Lattice& lattice, const Vec3& X, const int reach)
{
    const auto& n = lattice.n();
    const lbm::Block& B = lattice.blocks()[0];
    int c[3];
    for (int a = 0; a < 3; ++a)
    {
        const double r = std::round(X[a]);
        if (!(std::abs(r) < 1e9)) return -1;
        c[a] = int(r);
    }
    int best = -1;
    double best2 = 1e300;
    for (int dk = -reach; dk <= reach; ++dk)
    for (int dj = -reach; dj <= reach; ++dj)
    for (int di = -reach; di <= reach; ++di)
    {
        const int u[3] = {c[0] + di, c[1] + dj, c[2] + dk};
        const auto g = lattice.wrap({u[0], u[1], u[2]});
        bool inside = true;
        for (int a = 0; a < 3; ++a) inside = inside && g[a] >= -1 && g[a] <= n[a];
        if (!inside) continue;
        const std::size_t idx = B.index(g[0], g[1], g[2]);
        if (B.flags()[idx] == lbm::FLUID || B.boundaryIds()[idx] < 0) continue;
        const double r2 =
            (u[0] - X[0])*(u[0] - X[0]) + (u[1] - X[1])*(u[1] - X[1])
          + (u[2] - X[2])*(u[2] - X[2]);
        if (r2 < best2)
        {
            best2 = r2;
            best = B.boundaryIds()[idx];
        }
    }
    return best;
}

} // End namespace coupling
} // End namespace rbc
