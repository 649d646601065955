#include "Lattice.H"
#include "parallelRegion.H"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace rbc
{
namespace lbm
{

Lattice::Lattice
(
    const std::array<int, 3>& n,
    const std::array<bool, 3>& periodic,
    const Storage storage,
    const Scheme scheme
)
:
    n_(n),
    periodic_(periodic)
{
    for (int a = 0; a < 3; ++a)
    {
        if (n[a] < 1)
        {
            throw std::invalid_argument
            (
                "Lattice: number of nodes along axis " + std::to_string(a)
              + " is " + std::to_string(n[a]) + ", must be >= 1"
            );
        }
    }
    blocks_.emplace_back(std::array<int, 3>{0, 0, 0}, n, storage, scheme);
    buildHaloCopies();
}


std::array<int, 3> Lattice::wrap(std::array<int, 3> g) const
{
    for (int a = 0; a < 3; ++a)
    {
        if (periodic_[a])
        {
            g[a] = ((g[a] % n_[a]) + n_[a]) % n_[a];
        }
    }
    return g;
}


bool Lattice::locate
(
    const std::array<int, 3>& g,
    int& b,
    std::size_t& idx
) const
{
    for (int bi = 0; bi < int(blocks_.size()); ++bi)
    {
        const Block& B = blocks_[bi];
        const auto& o = B.origin();
        const auto& n = B.n();
        if
        (
            g[0] >= o[0] && g[0] < o[0] + n[0]
         && g[1] >= o[1] && g[1] < o[1] + n[1]
         && g[2] >= o[2] && g[2] < o[2] + n[2]
        )
        {
            b = bi;
            idx = B.index(g[0] - o[0], g[1] - o[1], g[2] - o[2]);
            return true;
        }
    }
    return false;
}


void Lattice::buildHaloCopies()
{
    haloCopies_.clear();
    for (int bi = 0; bi < int(blocks_.size()); ++bi)
    {
        const Block& B = blocks_[bi];
        const auto& o = B.origin();
        const auto& n = B.n();
        for (int k = -1; k <= n[2]; ++k)
        for (int j = -1; j <= n[1]; ++j)
        for (int i = -1; i <= n[0]; ++i)
        {
            if (!B.isHalo(i, j, k)) continue;

            const auto g = wrap({o[0] + i, o[1] + j, o[2] + k});
            int sb = -1;
            std::size_t sidx = 0;
            if (!locate(g, sb, sidx)) continue;   // ghost outside domain

            HaloCopy* hc = nullptr;
            for (auto& c : haloCopies_)
            {
                if (c.dstBlock == bi && c.srcBlock == sb) hc = &c;
            }
            if (!hc)
            {
                haloCopies_.push_back(HaloCopy{bi, sb, {}, {}, {}});
                hc = &haloCopies_.back();
            }
            hc->dst.push_back(B.index(i, j, k));
            hc->src.push_back(sidx);
            for (int q = 0; q < D3Q19::Q; ++q)
            {
                if
                (
                   !B.isHalo
                    (
                        i + D3Q19::cx[q], j + D3Q19::cy[q], k + D3Q19::cz[q]
                    )
                )
                {
                    // (a run goes on while both indices step by its
                    // stride, set by its second pair)
                    const std::size_t d = B.index(i, j, k);
                    std::vector<HaloCopy::Run>& runs = hc->runsQ[q];
                    HaloCopy::Run* r = runs.empty() ? nullptr : &runs.back();
                    if (r && r->count == 1 && d > r->dst && sidx > r->src
                     && d - r->dst == sidx - r->src)
                    {
                        r->stride = d - r->dst;
                        r->count = 2;
                    }
                    else if
                    (
                        r && r->count > 1
                     && d == r->dst + r->count*r->stride
                     && sidx == r->src + r->count*r->stride
                    )
                    {
                        ++r->count;
                    }
                    else
                    {
                        runs.push_back({d, sidx, 1, 1});
                    }
                }
            }
        }
    }
}


void Lattice::setFlag(int i, int j, int k, NodeType t)
{
    Block& B = blocks_[0];
    B.flags()[B.index(i, j, k)] = t;
}


NodeType Lattice::flag(int i, int j, int k) const
{
    const Block& B = blocks_[0];
    return NodeType(B.flags()[B.index(i, j, k)]);
}


void Lattice::setBoundaryId(int i, int j, int k, int id)
{
    Block& B = blocks_[0];
    B.boundaryIds()[B.index(i, j, k)] = std::int16_t(id);
}


int Lattice::boundaryId(int i, int j, int k) const
{
    const Block& B = blocks_[0];
    return B.boundaryIds()[B.index(i, j, k)];
}


void Lattice::setAllFluid()
{
    for (Block& B : blocks_)
    {
        for (int k = 0; k < B.n()[2]; ++k)
        for (int j = 0; j < B.n()[1]; ++j)
        for (int i = 0; i < B.n()[0]; ++i)
        {
            B.flags()[B.index(i, j, k)] = FLUID;
        }
    }
}


void Lattice::finaliseGeometry()
{
    for (const HaloCopy& c : haloCopies_)
    {
        Block& D = blocks_[c.dstBlock];
        const Block& S = blocks_[c.srcBlock];
        for (std::size_t m = 0; m < c.dst.size(); ++m)
        {
            D.flags()[c.dst[m]] = S.flags()[c.src[m]];
            D.boundaryIds()[c.dst[m]] = S.boundaryIds()[c.src[m]];
        }
    }
}


void Lattice::exchangeHalos()
{
    for (const HaloCopy& c : haloCopies_)
    {
        Block& D = blocks_[c.dstBlock];
        const Block& S = blocks_[c.srcBlock];
        const std::size_t m = c.dst.size();
        // Only the populations an interior node pulls (the others are
        // never read: halo nodes are not collided); stored values are
        // copied as they are
        D.visit
        (
            [&](auto fd)
            {
                using T = std::remove_pointer_t<decltype(fd.p)>;
                const auto fs = S.template populations<T>();
                parallelRegion(m > 4096, [&]()
                {
                    #pragma omp for schedule(dynamic) nowait
                    for (int q = 1; q < D3Q19::Q; ++q)
                    {
                        T* d = fd.raw(q);
                        const T* s = fs.raw(q);
                        for (const HaloCopy::Run& r : c.runsQ[q])
                        {
                            T* dr = d + r.dst;
                            const T* sr = s + r.src;
                            if (r.stride == 1)
                            {
                                std::copy(sr, sr + r.count, dr);
                            }
                            else
                            {
                                for (std::size_t p = 0; p < r.count; ++p)
                                {
                                    dr[p*r.stride] = sr[p*r.stride];
                                }
                            }
                        }
                    }
                });
            }
        );
        // (the per-node force is not copied: the kernel, the boundaries
        // and the coupling read it at interior nodes only)
    }
}


void Lattice::initialise(double rho, const std::array<double, 3>& u)
{
    double feq[D3Q19::Q];
    for (int q = 0; q < D3Q19::Q; ++q)
    {
        feq[q] = D3Q19::equilibrium(q, rho, u[0], u[1], u[2]);
    }
    for (Block& B : blocks_)
    {
        const std::size_t nn = B.nNodes();
        // uniform: every slot of direction q holds f_q, whatever the
        // layout (AA starts before an even step)
        B.resetParity();
        B.visitStorage
        (
            [&](auto f0, auto f1)
            {
                for (int q = 0; q < D3Q19::Q; ++q)
                {
                    for (std::size_t idx = 0; idx < nn; ++idx)
                    {
                        f0.set(q, idx, feq[q]);
                        f1.set(q, idx, feq[q]);
                    }
                }
            }
        );
    }
}


std::size_t Lattice::nFluid() const
{
    std::size_t c = 0;
    for (const Block& B : blocks_) c += B.nFluid();
    return c;
}


namespace
{

// fn(f, idx) for every fluid node of the block, f its populations' view
template<class Fn>
void forEachFluidNode(const Block& B, Fn&& fn)
{
    B.visit
    (
        [&](auto f)
        {
            for (int k = 0; k < B.n()[2]; ++k)
            for (int j = 0; j < B.n()[1]; ++j)
            for (int i = 0; i < B.n()[0]; ++i)
            {
                const std::size_t idx = B.index(i, j, k);
                if (B.flags()[idx] == FLUID) fn(f, idx);
            }
        }
    );
}

} // End anonymous namespace


double Lattice::totalMass() const
{
    // the stored deviations f - w summed, and 1 per node (the weights)
    // added at the end: a running sum of the populations themselves
    // rounds at the size of the total (1e-12 at 100 nodes), this one at
    // the size of the deviations
    double m = 0;
    double nodes = 0;
    for (const Block& B : blocks_)
    {
        forEachFluidNode
        (
            B,
            [&](const auto& f, const std::size_t idx)
            {
                double d = 0;
                for (int q = 0; q < D3Q19::Q; ++q) d += double(f.raw(q)[idx]);
                m += d;
                nodes += 1;
            }
        );
    }
    return nodes + m;
}


std::array<double, 3> Lattice::totalMomentum() const
{
    std::array<double, 3> p{0, 0, 0};
    for (const Block& B : blocks_)
    {
        forEachFluidNode
        (
            B,
            [&](const auto& f, const std::size_t idx)
            {
                for (int q = 0; q < D3Q19::Q; ++q)
                {
                    const double fq = f(q, idx);
                    p[0] += D3Q19::cx[q]*fq;
                    p[1] += D3Q19::cy[q]*fq;
                    p[2] += D3Q19::cz[q]*fq;
                }
            }
        );
    }
    return p;
}

} // End namespace lbm
} // End namespace rbc
