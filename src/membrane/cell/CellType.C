#include "CellType.H"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace rbc
{
namespace membrane
{

CellType::CellType
(
    std::string name,
    TriMesh mesh,
    double mass,
    double friction
)
:
    name_(std::move(name)),
    mesh_(std::move(mesh)),
    mass_(mass),
    friction_(friction)
{}


void CellType::addForce(const std::string& term, const Moduli& moduli)
{
    forces_.push_back(MembraneForce::New(term, mesh_, moduli));
}


void CellType::addElasticForces(const Points& x, Points& F) const
{
    if (forces_.empty()) return;
    // One measure of x and one walk of the triangles for all terms; the
    // scratch is per thread (cells of a type run on several threads)
    thread_local Shape s;
    thread_local ForceSum sum;
    s.measure(mesh_, x);
    sum.reset(F);
    for (const auto& f : forces_) f->add(s, sum);
    sum.apply(mesh_, s);
}


bool CellType::batches() const
{
    for (const auto& f : forces_)
    {
        if (!f->batches()) return false;
    }
    return !forces_.empty();
}


void CellType::addElasticForces
(
    const Points* const x[],
    Points* const F[],
    const int n
) const
{
    if (n < 1 || n > batchLanes)
    {
        throw std::invalid_argument
        (
            "CellType::addElasticForces: a batch of " + std::to_string(n)
          + " cells (1 to " + std::to_string(batchLanes) + ")"
        );
    }
    // (a batch costs about what 4 cells cost one by one)
    if (!batches() || n < minBatch)
    {
        for (int i = 0; i < n; ++i) addElasticForces(*x[i], *F[i]);
        return;
    }
    thread_local ShapeBatch s;
    thread_local ForceSumBatch sum;
    s.measure(mesh_, x, n);
    sum.reset(mesh_.points().size());
    for (const auto& f : forces_) f->addBatch(s, sum);
    sum.apply(mesh_, s, F);
}


double CellType::maxStiffness(int iterations) const
{
    const Points& x0 = mesh_.points();
    const std::size_t n = x0.size();
    if (forces_.empty() || n == 0) return 0;

    const double h = 1e-6*std::cbrt(std::abs(mesh_.volume()));

    std::mt19937 gen(12345);
    std::normal_distribution<double> N(0, 1);
    Points v(n);
    for (Vec3& p : v) p = Vec3(N(gen), N(gen), N(gen));

    auto norm = [](const Points& a)
    {
        double s = 0;
        for (const Vec3& p : a) s += p.squaredNorm();
        return std::sqrt(s);
    };

    double lambda = 0;
    Points xp(n), xm(n), Fp(n), Fm(n), Kv(n);
    for (int it = 0; it < iterations; ++it)
    {
        const double vn = norm(v);
        // (moduli all zero give K v = 0: no stiffness, where the next
        // normalisation had divided by zero and returned not-a-number)
        if (!(vn > 0)) return 0;
        for (std::size_t i = 0; i < n; ++i)
        {
            v[i] /= vn;
            xp[i] = x0[i] + h*v[i];
            xm[i] = x0[i] - h*v[i];
            Fp[i].setZero();
            Fm[i].setZero();
        }
        addElasticForces(xp, Fp);
        addElasticForces(xm, Fm);
        // K v = -dF/dx v
        for (std::size_t i = 0; i < n; ++i) Kv[i] = -(Fp[i] - Fm[i])/(2*h);
        lambda = norm(Kv);
        v = Kv;
    }
    return lambda;
}

} // End namespace membrane
} // End namespace rbc
