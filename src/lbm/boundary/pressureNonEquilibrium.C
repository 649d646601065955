/*---------------------------------------------------------------------------*\
    rbcLbmFoam: lattice-Boltzmann core

Description
    Pressure (density) boundary by non-equilibrium extrapolation (Guo,
    Zheng and Shi 2002) at the ghost node y = x + e_q, one spacing beyond
    the fluid node x, with the boundary halfway between them:
        rho_y = 2 rho_b - rho_x          (rho_b at the face)
        f_opp(q)(y) = f^eq_opp(q)(rho_y, u_x) + [f*_opp(q)(x) - f^eq_opp(q)(rho_x, u_x)]
    Velocity and the non-equilibrium part (the shear stress) are carried
    over from x (zero gradient), so a developed outflow leaves undisturbed;
    anti-bounce-back (pressureAntiBounceBack) instead forces the symmetric
    non-equilibrium part to zero on diagonal links, which disturbs a sheared
    outflow by a few percent near the outlet. rho_b = 1 + p_b/c_s^2 is held
    in value[0].

\*---------------------------------------------------------------------------*/
#include "BoundaryCondition.H"
#include "parallelRegion.H"

#include <algorithm>
#include <unordered_map>

namespace rbc
{
namespace lbm
{

class pressureNonEquilibrium : public BoundaryCondition
{
    // The moments of each source node once per fill (a node is the source
    // of up to 5 links): the distinct sources, each link's entry, and the
    // moments (rho, u) of the last fill

        mutable std::vector<std::size_t> sources_;
        mutable std::vector<int> linkSource_;
        mutable std::vector<std::array<double, 4>> moments_;
        mutable std::size_t indexedVersion_ = std::size_t(-1);

    // The links in the order they are filled (direction, then node), what
    // the fill needs of each in a row of its own: the fill streams through
    // them (each link read through a permutation of links_ had cost a
    // cache miss: walled duct 96^3, 1 thread, the fill's time 12% -> 6% of
    // the kernel's)

        struct FillLink
        {
            std::size_t node;       //!< the fluid node x
            std::size_t source;     //!< the node whose moments it takes
            int q;                  //!< the link's direction
            int slot;               //!< its source's entry of moments_
            double rhoB2;           //!< 2 rho_b
        };
        mutable std::vector<FillLink> fillLinks_;

    // Each source's moment tap (Block::addMomentTap) in the block that
    // holds them: the AA kernel sums the populations it stores there, so
    // that a fill after a sweep reads 4 sums instead of the 19 cache
    // lines of a source node (the same sums in the same order)

        mutable std::vector<int> tapSlot_;
        mutable const Block* tapped_ = nullptr;
        mutable std::size_t tappedVersion_ = std::size_t(-1);

    void indexSources() const
    {
        std::unordered_map<std::size_t, int> at;
        sources_.clear();
        linkSource_.resize(links_.size());
        for (std::size_t m = 0; m < links_.size(); ++m)
        {
            const auto it = at.emplace(links_[m].source, int(sources_.size()));
            if (it.second) sources_.push_back(links_[m].source);
            linkSource_[m] = it.first->second;
        }
        moments_.resize(sources_.size());
        // Links in direction order (constant strides again, see fill)
        std::vector<std::size_t> order(links_.size());
        for (std::size_t m = 0; m < links_.size(); ++m) order[m] = m;
        std::sort
        (
            order.begin(), order.end(),
            [this](std::size_t a, std::size_t c)
            {
                return
                    links_[a].q < links_[c].q
                 || (links_[a].q == links_[c].q && links_[a].node < links_[c].node);
            }
        );
        fillLinks_.resize(links_.size());
        for (std::size_t k = 0; k < order.size(); ++k)
        {
            const BoundaryLink& l = links_[order[k]];
            fillLinks_[k] =
                {l.node, l.source, l.q, linkSource_[order[k]], 2.0*l.value[0]};
        }
        indexedVersion_ = linksVersion_;
    }

public:

    using BoundaryCondition::BoundaryCondition;

    std::string type() const override { return "pressureNonEquilibrium"; }

    int priority() const override { return 2; }

    void fill(Block& b, const std::array<double, 3>& g) const override
    {
        const std::size_t nn = b.nNodes();
        if (indexedVersion_ != linksVersion_) indexSources();
        if (tapped_ != &b || tappedVersion_ != indexedVersion_)
        {
            tapSlot_.resize(sources_.size());
            for (std::size_t s = 0; s < sources_.size(); ++s)
            {
                tapSlot_[s] = b.addMomentTap(sources_[s]);
            }
            tapped_ = &b;
            tappedVersion_ = indexedVersion_;
        }
        b.visit([&](auto f) { fillWith(b, f, nn, g); });
    }

    template<class Pops>
    void fillWith
    (
        Block& b,
        const Pops& f,
        const std::size_t nn,
        const std::array<double, 3>& g
    ) const
    {
        using L = D3Q19;

        // The moments (as nodeMoments) a direction at a time: the sources
        // of a plane normal to x lie a row apart in every direction's
        // array, a constant stride that the prefetchers follow, where the
        // 19 arrays of one node at a time are 19 cache misses
        const long ns = long(sources_.size());
        const double* force = b.hasForce() ? b.force().data() : nullptr;
        // One region; each thread keeps the same static share of the
        // sources in every loop (same count, same schedule), so the loops
        // need no barrier between them
        std::array<double, 4>* mom = moments_.data();
        const std::size_t* src = sources_.data();
        const bool tapped = b.tapsFresh();
        const int* slot = tapSlot_.data();
        parallelRegion(b.nNodes() >= Block::threadedNodes, [&]()
        {
            #pragma omp for schedule(static) nowait
            for (long s = 0; s < ns; ++s)
            {
                if (tapped) mom[s] = b.tapSums(slot[s]);
                else mom[s] = {0, 0, 0, 0};
            }
            for (int q = 0; q < L::Q && !tapped; ++q)
            {
                const auto* fq = f.raw(q);
                const double wq = L::w[q];
                const double cx = L::cx[q], cy = L::cy[q], cz = L::cz[q];
                #pragma omp for schedule(static) nowait
                for (long s = 0; s < ns; ++s)
                {
                    const double v = fq[src[s]] + wq;
                    mom[s][0] += v;
                    mom[s][1] += cx*v;
                    mom[s][2] += cy*v;
                    mom[s][3] += cz*v;
                }
            }
            #pragma omp for schedule(static) nowait
            for (long s = 0; s < ns; ++s)
            {
                for (int a = 0; a < 3; ++a)
                {
                    const double F =
                        g[a] + (force ? force[a*nn + src[s]] : 0.0);
                    mom[s][1 + a] = (mom[s][1 + a] - 0.5*F)/mom[s][0];
                }
            }
        });

        // The links' sources are a row apart (784 bytes at 96^3), each a
        // line of its own that the sweep has long evicted: fetched 32
        // links ahead (walled duct 96^3, 1 thread, the fill's share of
        // the kernel's time 13.6-14.2% -> 10.4-11.9%; 128 ahead 12.6-13.1%)
        constexpr long ahead = 32;
        const long n = long(fillLinks_.size());
        const FillLink* fl = fillLinks_.data();
        parallelRegion(b.nNodes() >= Block::threadedNodes, [&]()
        {
            #pragma omp for schedule(static) nowait
            for (long k = 0; k < n; ++k)
            {
                if (k + ahead < n)
                {
                    const FillLink& a = fl[k + ahead];
                    __builtin_prefetch(f.raw(L::opp[a.q]) + a.source, 0, 3);
                }
                const FillLink& l = fl[k];
                const int o = L::opp[l.q];
                const std::array<double, 4>& mo = moments_[std::size_t(l.slot)];
                const double rho = mo[0];
                const double rhoY = l.rhoB2 - rho;
                const std::size_t y = l.node + b.offset(l.q);
                f.set
                (
                    o, y,
                    L::equilibrium(o, rhoY, mo[1], mo[2], mo[3])
                  + f(o, l.source) - L::equilibrium(o, rho, mo[1], mo[2], mo[3])
                );
            }
        });
    }
};

} // End namespace lbm
} // End namespace rbc

RBC_LBM_REGISTER_BOUNDARY(pressureNonEquilibrium, "pressureNonEquilibrium")
