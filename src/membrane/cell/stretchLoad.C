#include "stretchLoad.H"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace rbc
{
namespace membrane
{

StretchPatches patchesByRadius(const Points& x, const Vec3& axis, double radius)
{
    const Vec3 e = axis.normalized();
    std::size_t lo = 0, hi = 0;
    for (std::size_t i = 1; i < x.size(); ++i)
    {
        if (x[i].dot(e) < x[lo].dot(e)) lo = i;
        if (x[i].dot(e) > x[hi].dot(e)) hi = i;
    }
    StretchPatches p;
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        if ((x[i] - x[lo]).norm() <= radius) p.minus.push_back(int(i));
        if ((x[i] - x[hi]).norm() <= radius) p.plus.push_back(int(i));
    }
    return p;
}


StretchPatches patchesByFraction(const Points& x, const Vec3& axis, double fraction)
{
    if (!(fraction > 0 && fraction < 0.5))
    {
        throw std::invalid_argument("patch fraction must be in (0, 0.5)");
    }
    const Vec3 e = axis.normalized();
    std::vector<int> order(x.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b)
    {
        return x[a].dot(e) < x[b].dot(e);
    });
    const std::size_t n =
        std::max<std::size_t>(1, std::size_t(fraction*double(x.size()) + 0.5));
    StretchPatches p;
    p.minus.assign(order.begin(), order.begin() + long(n));
    p.plus.assign(order.end() - long(n), order.end());
    return p;
}


double extent(const Points& x, const Vec3& direction)
{
    const Vec3 e = direction.normalized();
    double lo = 1e300, hi = -1e300;
    for (const Vec3& p : x)
    {
        lo = std::min(lo, p.dot(e));
        hi = std::max(hi, p.dot(e));
    }
    return hi - lo;
}


Points stretchForces
(
    std::size_t nPoints,
    const StretchPatches& p,
    const Vec3& axis,
    double f
)
{
    const Vec3 e = axis.normalized();
    Points F(nPoints, Vec3::Zero());
    for (int i : p.minus) F[i] -= f/double(p.minus.size())*e;
    for (int i : p.plus) F[i] += f/double(p.plus.size())*e;
    return F;
}

} // End namespace membrane
} // End namespace rbc
