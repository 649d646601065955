#include "BoundaryCondition.H"
#include "parallelRegion.H"

#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace rbc
{
namespace lbm
{

std::size_t BoundaryCondition::narrowIndexLimit = UINT32_MAX;
std::size_t BoundaryCondition::minCopyRun = 4;


BoundaryCondition::BoundaryCondition(const std::string& name)
:
    name_(name),
    uniformValue_{0, 0, 0}
{}


void BoundaryCondition::addLink
(
    std::size_t node,
    int q,
    std::size_t valueGhost,
    std::size_t source
)
{
    ++linksVersion_;
    auto it = ghostValue_.find(valueGhost);
    links_.push_back
    (
        BoundaryLink
        {
            node, q, it == ghostValue_.end() ? uniformValue_ : it->second,
            source
        }
    );
}


namespace
{

// The copies of c: its runs, then its copies one by one (index arrays I),
// f[to] = f[from] + add, or f[to] = f[from] where c has no adds; all on
// the threads of one region (no copy reads another's target)
template<class T, class I, class Copies>
void copyPopulations
(
    T* f, const Copies& c, const I* from, const I* to, const long ns,
    const bool threaded
)
{
    const double* add = c.add.empty() ? nullptr : c.add.data();
    const long nr = long(c.runs.size());
    // (the adds of the copies one by one follow those of the runs)
    const std::size_t addSingles = c.n - std::size_t(ns);
    parallelRegion(threaded && c.n > 2048, [&]()
    {
        #pragma omp for schedule(static) nowait
        for (long r = 0; r < nr; ++r)
        {
            const auto& run = c.runs[std::size_t(r)];
            T* d = f + run.to;
            const T* s = f + run.from;
            if (add)
            {
                const double* a = add + run.add;
                #pragma omp simd
                for (std::size_t p = 0; p < run.count; ++p) d[p] = T(s[p] + a[p]);
            }
            else
            {
                #pragma omp simd
                for (std::size_t p = 0; p < run.count; ++p) d[p] = s[p];
            }
        }
        #pragma omp for schedule(static) nowait
        for (long m = 0; m < ns; ++m)
        {
            f[to[m]] = add ? T(f[from[m]] + add[addSingles + std::size_t(m)]) : f[from[m]];
        }
    });
}

}


void BoundaryCondition::fillCopies(Block& b) const
{
    // Stored values copied as they are: the stored shift w_q is the same
    // for q and opp(q)
    const Copies& c = copies_[b.layout()];
    // (a block the kernel sweeps on one thread is filled on one: split
    // between the cores, its lines would then sit in two caches)
    const bool threaded = b.nNodes() >= Block::threadedNodes;
    b.visit
    (
        [&](auto fv)
        {
            if (c.from64.empty())
            {
                copyPopulations(fv.p, c, c.from32.data(), c.to32.data(), long(c.to32.size()), threaded);
            }
            else
            {
                copyPopulations(fv.p, c, c.from64.data(), c.to64.data(), long(c.to64.size()), threaded);
            }
        }
    );
}


std::array<double, 3> BoundaryCondition::force(const Block& b) const
{
    // Momentum exchange: per link the wall receives e_q (f*_q(x) + f_opp(y)),
    // less the share 2 w_q rho0 of the reference state (rho0 = 1, at rest):
    // the force of the gauge pressure p - p0, as OpenFOAM's kinematic p. On
    // a closed body the reference sums to zero; on a patch that is open
    // (a post ending on the channel walls) it would add the reference
    // pressure times the patch's projected area.
    using L = D3Q19;
    std::array<double, 3> F{0, 0, 0};
    b.visit
    (
        [&](auto f)
        {
            for (const BoundaryLink& l : links_)
            {
                const int q = l.q;
                const std::size_t y = l.node + b.offset(q);
                const double m = f(q, l.node) + f(L::opp[q], y) - 2*L::w[q];
                F[0] += L::cx[q]*m;
                F[1] += L::cy[q]*m;
                F[2] += L::cz[q]*m;
            }
        }
    );
    return F;
}


std::map<std::string, BoundaryCondition::Factory>& BoundaryCondition::table()
{
    static std::map<std::string, Factory> t;
    return t;
}


bool BoundaryCondition::add(const std::string& type, Factory f)
{
    table()[type] = std::move(f);
    return true;
}


std::unique_ptr<BoundaryCondition> BoundaryCondition::New
(
    const std::string& type,
    const std::string& name
)
{
    auto it = table().find(type);
    if (it == table().end())
    {
        std::ostringstream os;
        os  << "unknown lattice boundary kind '" << type << "' for patch '"
            << name << "', valid kinds:";
        for (const auto& kv : table()) os << ' ' << kv.first;
        throw std::invalid_argument(os.str());
    }
    return it->second(name);
}


void nodeMoments
(
    const Block& b,
    std::size_t idx,
    const std::array<double, 3>& g,
    double& rho,
    std::array<double, 3>& u
)
{
    using L = D3Q19;
    const std::size_t nn = b.nNodes();
    rho = 0;
    double m[3] = {0, 0, 0};
    b.visit
    (
        [&](auto f)
        {
            for (int q = 0; q < L::Q; ++q)
            {
                const double fq = f(q, idx);
                rho += fq;
                m[0] += L::cx[q]*fq;
                m[1] += L::cy[q]*fq;
                m[2] += L::cz[q]*fq;
            }
        }
    );
    double F[3] = {g[0], g[1], g[2]};
    if (b.hasForce())
    {
        for (int a = 0; a < 3; ++a) F[a] += b.force()[a*nn + idx];
    }
    for (int a = 0; a < 3; ++a) u[a] = (m[a] - 0.5*F[a])/rho;
}

} // End namespace lbm
} // End namespace rbc
