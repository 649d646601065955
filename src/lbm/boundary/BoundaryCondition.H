/*---------------------------------------------------------------------------*\
    rbcLbmFoam: lattice-Boltzmann core (plain C++17, no OpenFOAM types)

Description
    Base class of the link-wise boundary conditions, selected by name
    (BoundaryCondition::New("bounceBack", patchName)).

    A boundary link joins a fluid node x to a solid (ghost, wall or
    obstacle) node y = x + e_q; the wall sits halfway between them. Before
    each fused pull step the condition writes the population that x will
    pull from y, i.e. slot (opp(q), y) of the current populations, from the
    post-collision populations of x. The slot is read by x alone, so the
    fill is race-free and the bulk kernel needs no branches.

    Contract of a condition:
      - type(): its name; priority(): which condition owns an edge or
        corner node reached only by a diagonal link (lower wins: inlets and
        moving walls 0, walls at rest 1, outlets 2). An inlet owns its edges
        so that a velocity U over a face of area A carries exactly U A, as a
        finite-volume fixedValue does; a wall owns its edges with an outlet,
        which is exact for a developed outflow;
      - fill(block, g): write the ghost slots of its links; g is the body
        force density (some conditions need the node velocity);
      - per-link values (wall or inlet velocity, boundary density) given
        per ghost node, or uniform.
    Thread safety: fill() runs its links in parallel.

SourceFiles
    BoundaryCondition.C

\*---------------------------------------------------------------------------*/
#ifndef rbcLbm_BoundaryCondition_H
#define rbcLbm_BoundaryCondition_H

#include "Block.H"

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace rbc
{
namespace lbm
{

struct BoundaryLink
{
    std::size_t node;       //!< fluid node (block-local index)
    int q;                  //!< direction from the fluid node to the wall
    std::array<double, 3> value;    //!< velocity (or density in [0])

    //- Fluid node facing the solid node across the boundary (the solid
    //  node minus its normal step); equals `node` for links normal to the
    //  boundary. Open boundaries extrapolate its state: for a diagonal
    //  link `node` is one spacing off sideways, which on a sheared outflow
    //  is a first-order error of several percent near the walls.
    std::size_t source;
};

class BoundaryCondition
{
protected:

    std::string name_;

    //- Value used where no per-ghost value is given
    std::array<double, 3> uniformValue_;

    //- Per ghost node (block-local index) values
    std::unordered_map<std::size_t, std::array<double, 3>> ghostValue_;

    std::vector<BoundaryLink> links_;

    //- Changes with every change of the links (for conditions that index
    //  them)
    std::size_t linksVersion_ = 0;

    // The links as flat copies f[to] = f[from] + add (population indices
    // into the block's current copy), sorted by `to`: bounce-back kinds
    // fill through these, streaming through memory a direction at a time.
    // The indices are 32-bit where the block's populations allow (8 bytes
    // a copy instead of 16), and a kind whose adds are all zero keeps none
    // (x + 0 is x, but for the sign of a zero)

        //- count copies f[to + p] = f[from + p] + add[add + p]: a wall's
        //  links in one direction along a row are consecutive in both
        //  indices, and copied as one run (no index read per copy)
        struct CopyRun
        {
            std::size_t from, to, count, add;
        };

        struct Copies
        {
            //- Runs of at least minCopyRun copies
            std::vector<CopyRun> runs;
            //- The other copies, one by one
            std::vector<std::uint32_t> from32, to32;
            std::vector<std::size_t> from64, to64;
            //- Of the runs, then of the copies one by one; empty when
            //  every add is zero
            std::vector<double> add;
            //- Copies in all
            std::size_t n = 0;
            std::size_t version = std::size_t(-1);
            std::size_t nodes = 0;
        };

        //- One set per layout of the block (A-B, AA before an even and
        //  before an odd step: the slots differ)
        mutable Copies copies_[3];

    //- (Re)build the copies if the links or the block changed; add(link)
    //  is the term added to the reflected population
    template<class AddFn>
    void buildCopies(const Block& b, AddFn add) const;

    //- f[to] = f[from] + add over the copies
    void fillCopies(Block& b) const;

public:

    //- The largest population index the copies store in 32 bits
    //  (UINT32_MAX; a test lowers it to run the 64-bit path)
    static std::size_t narrowIndexLimit;

    //- The shortest run of copies kept as a run (4: a shorter one costs
    //  more as a run than as single copies; a test raises it to copy one
    //  by one)
    static std::size_t minCopyRun;

    using Factory =
        std::function<std::unique_ptr<BoundaryCondition>(const std::string&)>;

    explicit BoundaryCondition(const std::string& name);

    virtual ~BoundaryCondition() = default;

    virtual std::string type() const = 0;

    virtual int priority() const = 0;

    const std::string& name() const { return name_; }

    void setUniformValue(const std::array<double, 3>& v) { uniformValue_ = v; }

    const std::array<double, 3>& uniformValue() const { return uniformValue_; }

    void setGhostValue(std::size_t ghost, const std::array<double, 3>& v)
    {
        ghostValue_[ghost] = v;
    }

    void clearLinks() { links_.clear(); ++linksVersion_; }

    //- Add the link from fluid node `node` along q; its value is that of
    //  ghost node `valueGhost` (the solid node or, for an edge reached
    //  diagonally, the face neighbour it was resolved from)
    void addLink
    (
        std::size_t node,
        int q,
        std::size_t valueGhost,
        std::size_t source
    );

    const std::vector<BoundaryLink>& links() const { return links_; }

    //- The runs of the copies built so far, all layouts (the tests)
    std::size_t copyRuns() const
    {
        return copies_[0].runs.size() + copies_[1].runs.size() + copies_[2].runs.size();
    }

    //- Fill the ghost slots of the links
    virtual void fill(Block& b, const std::array<double, 3>& g) const = 0;

    //- Force on the patch (lattice units) by momentum exchange over its
    //  links; valid after fill() and before the stream-collide step
    std::array<double, 3> force(const Block& b) const;

    // Selection

        static std::map<std::string, Factory>& table();

        static bool add(const std::string& type, Factory f);

        static std::unique_ptr<BoundaryCondition> New
        (
            const std::string& type,
            const std::string& name
        );
};


//- Density and half-force velocity of a node from its post-collision
//  populations (rho u = sum f* e - F/2; F = g + node force)
void nodeMoments
(
    const Block& b,
    std::size_t idx,
    const std::array<double, 3>& g,
    double& rho,
    std::array<double, 3>& u
);

template<class AddFn>
void BoundaryCondition::buildCopies(const Block& b, AddFn add) const
{
    const std::size_t nn = b.nNodes();
    Copies& c = copies_[b.layout()];
    if (c.version == linksVersion_ && c.nodes == nn) return;
    // the view's slots: from = post-collision q of the fluid node, to =
    // the population opp(q) the ghost sends back
    const std::ptrdiff_t* base = b.visit([](auto f) { return f.base; });
    const std::size_t n = links_.size();
    // the copies' targets and sources, from their links
    const auto toOf = [&](const BoundaryLink& l)
    {
        return std::size_t(base[D3Q19::opp[l.q]] + std::ptrdiff_t(l.node + b.offset(l.q)));
    };
    const auto fromOf = [&](const BoundaryLink& l)
    {
        return std::size_t(base[l.q] + std::ptrdiff_t(l.node));
    };
    // The links in target order. The targets of one direction lie in one
    // array, apart from those of the others: the links placed by
    // direction (stable, the arrays in the order of their bases), then
    // each direction's put in order where they do not come so already.
    // (A sort of all the links through an index had cost 26 ms for the
    // 183 552 of a walled 96^3 duct, and records of their targets and
    // sources 15 ms: fresh memory costs 2.7 ms a megabyte on the VM
    // measured. 32-bit indices placed: about 3 ms)
    if (n > std::size_t(UINT32_MAX))
    {
        throw std::length_error("boundary '" + name_ + "': more than 2^32 links");
    }
    int byBase[D3Q19::Q];
    for (int d = 0; d < D3Q19::Q; ++d) byBase[d] = d;
    std::sort
    (
        byBase, byBase + D3Q19::Q,
        [&](const int x, const int y) { return base[x] < base[y]; }
    );
    std::size_t count[D3Q19::Q] = {}, start[D3Q19::Q], end[D3Q19::Q];
    for (const BoundaryLink& l : links_) ++count[D3Q19::opp[l.q]];
    for (std::size_t at = 0, r = 0; r < std::size_t(D3Q19::Q); ++r)
    {
        start[byBase[r]] = end[byBase[r]] = at;
        at += count[byBase[r]];
    }
    std::vector<std::uint32_t> order(n);
    for (std::size_t m = 0; m < n; ++m)
    {
        order[end[D3Q19::opp[links_[m].q]]++] = std::uint32_t(m);
    }
    const auto byTarget = [&](const std::uint32_t x, const std::uint32_t y)
    {
        return toOf(links_[x]) < toOf(links_[y]);
    };
    for (int d = 0; d < D3Q19::Q; ++d)
    {
        const auto b0 = order.begin() + std::ptrdiff_t(start[d]);
        const auto b1 = order.begin() + std::ptrdiff_t(end[d]);
        if (!std::is_sorted(b0, b1, byTarget)) std::sort(b0, b1, byTarget);
    }
    // 32-bit indices if every population index of the block fits
    std::ptrdiff_t last = 0;
    for (int q = 0; q < D3Q19::Q; ++q)
    {
        last = std::max(last, base[q] + std::ptrdiff_t(b.nNodes()));
    }
    const bool narrow = std::size_t(last) <= narrowIndexLimit;
    c.runs.clear();
    c.from32.clear(); c.to32.clear(); c.from64.clear(); c.to64.clear();
    c.add.clear();
    c.n = n;
    // (the copies run in any order and on any thread: no copy may read
    // the target of another; the targets marked in a bit per population
    // index, a binary search per copy had cost a third of the build)
    {
        std::size_t top = 0;
        for (const BoundaryLink& l : links_) top = std::max({top, toOf(l), fromOf(l)});
        std::vector<std::uint64_t> isTarget(top/64 + 1, 0);
        for (const BoundaryLink& l : links_)
        {
            const std::size_t t = toOf(l);
            isTarget[t/64] |= std::uint64_t(1) << (t % 64);
        }
        for (const BoundaryLink& l : links_)
        {
            const std::size_t f = fromOf(l);
            if (isTarget[f/64] >> (f % 64) & 1)
            {
                throw std::logic_error
                (
                    "boundary '" + name_ + "': a copy reads the target of another"
                );
            }
        }
    }
    // the runs first (their adds in copy order), then the single copies
    c.add.reserve(n);
    std::vector<std::size_t> single;
    for (std::size_t m0 = 0; m0 < n;)
    {
        std::size_t m1 = m0 + 1;
        while
        (
            m1 < n
         && fromOf(links_[order[m1]]) == fromOf(links_[order[m1 - 1]]) + 1
         && toOf(links_[order[m1]]) == toOf(links_[order[m1 - 1]]) + 1
        )
        {
            ++m1;
        }
        if (m1 - m0 >= minCopyRun)
        {
            const BoundaryLink& l0 = links_[order[m0]];
            c.runs.push_back({fromOf(l0), toOf(l0), m1 - m0, c.add.size()});
            for (std::size_t m = m0; m < m1; ++m) c.add.push_back(add(links_[order[m]]));
        }
        else
        {
            for (std::size_t m = m0; m < m1; ++m) single.push_back(m);
        }
        m0 = m1;
    }
    for (const std::size_t m : single)
    {
        const BoundaryLink& l = links_[order[m]];
        if (narrow)
        {
            c.from32.push_back(std::uint32_t(fromOf(l)));
            c.to32.push_back(std::uint32_t(toOf(l)));
        }
        else
        {
            c.from64.push_back(fromOf(l));
            c.to64.push_back(toOf(l));
        }
        c.add.push_back(add(l));
    }
    if (std::all_of(c.add.begin(), c.add.end(), [](double a) { return a == 0; }))
    {
        c.add = {};     // (its memory too)
    }
    c.version = linksVersion_;
    c.nodes = nn;
}

} // End namespace lbm
} // End namespace rbc


#define RBC_LBM_REGISTER_BOUNDARY(Class, Name)                               \
    namespace                                                               \
    {                                                                       \
        const bool Class##Registered = ::rbc::lbm::BoundaryCondition::add   \
        (                                                                   \
            Name,                                                           \
            [](const std::string& n)                                        \
            {                                                               \
                return std::unique_ptr<::rbc::lbm::BoundaryCondition>       \
                (new ::rbc::lbm::Class(n));                                             \
            }                                                               \
        );                                                                  \
    }

#endif
