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

// f[to] = f[from] + add, or f[to] = f[from] without adds
template<class T, class I>
void copyPopulations
(
    T* f,
    const I* from,
    const I* to,
    const double* add,
    const long n
)
{
    if (add)
    {
        parallelRegion(n > 2048, [&]()
        {
            #pragma omp for schedule(static) nowait
            for (long m = 0; m < n; ++m) f[to[m]] = T(f[from[m]] + add[m]);
        });
    }
    else
    {
        parallelRegion(n > 2048, [&]()
        {
            #pragma omp for schedule(static) nowait
            for (long m = 0; m < n; ++m) f[to[m]] = f[from[m]];
        });
    }
}

}


void BoundaryCondition::fillCopies(Block& b) const
{
    // Stored values copied as they are: the stored shift w_q is the same
    // for q and opp(q)
    const Copies& c = copies_[b.layout()];
    const double* add = c.add.empty() ? nullptr : c.add.data();
    b.visit
    (
        [&](auto fv)
        {
            if (!c.to32.empty())
            {
                copyPopulations
                (
                    fv.p, c.from32.data(), c.to32.data(), add,
                    long(c.to32.size())
                );
            }
            else if (!c.to64.empty())
            {
                copyPopulations
                (
                    fv.p, c.from64.data(), c.to64.data(), add,
                    long(c.to64.size())
                );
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
