#include "equilibrium.H"

#include <cmath>

namespace rbc
{
namespace membrane
{

EquilibriumResult relaxToEquilibrium
(
    const CellType& type,
    const Points& Fext,
    Points& x,
    double forceTolerance,
    long maxIterations
)
{
    // FIRE with unit masses; time step from the stiffest mode
    const double kMax = type.maxStiffness();
    const double dt0 = 1/std::sqrt(kMax > 0 ? kMax : 1.0);
    const double dtMax = 10*dt0;
    const double fInc = 1.1, fDec = 0.5, alpha0 = 0.1, fAlpha = 0.99;
    const int nMin = 5;

    const std::size_t n = x.size();
    Points v(n, Vec3::Zero()), F(n);
    double dt = dt0, alpha = alpha0;
    int sinceUphill = 0;

    EquilibriumResult r{false, 0, 0, false};
    for (long it = 0; it < maxIterations; ++it)
    {
        for (std::size_t i = 0; i < n; ++i) F[i] = Fext.empty() ? Vec3::Zero() : Fext[i];
        type.addElasticForces(x, F);

        double P = 0, vn = 0, fn = 0, fMax = 0;
        for (std::size_t i = 0; i < n; ++i)
        {
            P += F[i].dot(v[i]);
            vn += v[i].squaredNorm();
            const double f2 = F[i].squaredNorm();
            fn += f2;
            fMax = std::max(fMax, f2);
        }
        r.iterations = it;
        r.maxResidual = std::sqrt(fMax);
        // (std::max drops a NaN: the sum does not)
        if (!std::isfinite(fn))
        {
            r.maxResidual = fn;
            r.diverged = true;
            return r;
        }
        if (r.maxResidual < forceTolerance)
        {
            r.converged = true;
            return r;
        }
        vn = std::sqrt(vn);
        fn = std::sqrt(fn);

        if (P > 0)
        {
            for (std::size_t i = 0; i < n; ++i)
            {
                v[i] = (1 - alpha)*v[i] + alpha*vn/fn*F[i];
            }
            if (++sinceUphill > nMin)
            {
                dt = std::min(dt*fInc, dtMax);
                alpha *= fAlpha;
            }
        }
        else
        {
            for (Vec3& w : v) w.setZero();
            dt *= fDec;
            alpha = alpha0;
            sinceUphill = 0;
        }
        for (std::size_t i = 0; i < n; ++i)
        {
            v[i] += dt*F[i];
            x[i] += dt*v[i];
        }
    }
    // (every iteration made: it had said one fewer)
    r.iterations = maxIterations;
    return r;
}

std::vector<StretchState> stretchEquilibria
(
    const CellType& type,
    const Points& x0,
    const StretchPatches& patches,
    const Vec3& axis,
    const Vec3& transverse,
    const std::vector<double>& forces,
    double relTol,
    const std::vector<Points>* start
)
{
    std::vector<StretchState> out;
    Points x = x0;
    const std::size_t nPatch =
        std::max(patches.minus.size(), patches.plus.size());
    for (std::size_t i = 0; i < forces.size(); ++i)
    {
        if (start && i < start->size() && !(*start)[i].empty()) x = (*start)[i];
        const double f = forces[i];
        const Points Fext = stretchForces(x.size(), patches, axis, f);
        const double tol =
            relTol*std::max(std::abs(f)/double(nPatch), 1e-12);
        StretchState s;
        s.force = f;
        s.relax = relaxToEquilibrium(type, Fext, x, tol);
        s.axial = extent(x, axis);
        s.transverse = extent(x, transverse);
        s.volume = type.mesh().volume(x);
        s.surface = type.mesh().surface(x);
        s.x = x;
        out.push_back(std::move(s));
    }
    return out;
}

} // End namespace membrane
} // End namespace rbc
