// (first: before Eigen includes <immintrin.h> itself)
#include "simdIntrinsics.H"
#include "ImmersedSystem.H"
#include "parallelRegion.H"

#include <sstream>
#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <type_traits>

#ifdef _OPENMP
#include <omp.h>
#endif


namespace rbc
{
namespace coupling
{

ImmersedSystem::ImmersedSystem(lbm::LbmSolver& fluid)
:
    fluid_(fluid),
    nextId_(0),
    contact_(nullptr)
{
    if (fluid.lattice().blocks()[0].nNodes() > std::numeric_limits<std::uint32_t>::max())
    {
        throw CouplingError
        (
            "a lattice block of more than 2^32 nodes: the immersed-boundary "
            "stencils hold 32-bit node indices"
        );
    }
}


void ImmersedSystem::updateStencils(std::size_t c, std::uint8_t* marks)
{
    const membrane::Cell& cell = cells_[c];
    std::vector<PointStencil>& st = stencils_[c];
    std::vector<Stencil>& full = fullStencils_[c];
    const std::size_t np = cell.size();
    st.resize(np);
    full.clear();
    const StencilMaker stencil(fluid_.lattice());
    const std::size_t spare = fluid_.lattice().blocks()[0].nNodes();
    // (the arrays held in pointers: a byte store may alias anything, and
    // the compiler would load them again after each mark)
    const Vec3* x = cell.x.data();
    PointStencil* sp = st.data();
    // 8 points at a time where every node they can touch is fluid
    // (StencilMaker::eight: no flags read), the rest, the uncommon and
    // the wrapped one by one
    const bool box = np >= 8 && stencil.fluidBox(x, np);
    for (std::size_t j0 = 0; j0 < np; j0 += 8)
    {
        const std::size_t j1 = std::min(np, j0 + 8);
        if (box && j1 == j0 + 8 && stencil.eight(x + j0, sp + j0, marks)) continue;
        for (std::size_t j = j0; j < j1; ++j)
        {
            Stencil s;
            if (!stencil(x[j], sp[j], s, box))
            {
                std::ostringstream os;
                os  << "point " << j << " of cell " << cell.id << " ("
                    << cell.type->name() << ") at lattice position ("
                    << x[j].transpose() << ") is outside the lattice "
                    << fluid_.lattice().n()[0] << " x " << fluid_.lattice().n()[1]
                    << " x " << fluid_.lattice().n()[2];
                throw CouplingError(os.str());
            }
            if (sp[j].compact())
            {
                // every node (its readers take all 8)
                if (marks)
                {
                    std::uint32_t nd[8];
                    stencil.nodes(sp[j], nd);
                    for (int k = 0; k < 8; ++k) marks[nd[k]] = 1;
                }
                continue;
            }
            sp[j].k = -1 - std::int32_t(full.size());
            full.push_back(s);
            if (marks)
            {
                // plain stores (no read-modify-write chains); a node of
                // weight zero marks the spare byte past the end
                for (int k = 0; k < 8; ++k) marks[s.w[k] != 0 ? s.node[k] : spare] = 1;
            }
        }
    }
}


Stencil ImmersedSystem::stencil
(
    std::size_t c,
    std::size_t j,
    const StencilMaker& maker
) const
{
    const PointStencil& p = stencils_[c][j];
    return p.compact() ? maker.expand(p) : fullStencils_[c][std::size_t(-1 - p.k)];
}


void ImmersedSystem::elasticForces(std::size_t c)
{
    membrane::Cell& cell = cells_[c];
    for (Vec3& f : cell.F) f.setZero();
    cell.type->addElasticForces(cell.x, cell.F);
}


const Vec3* ImmersedSystem::contactForceOf(const std::size_t c) const
{
    const bool contact =
        contact_ && c < contactForce_.size()
     && contactForce_[c].size() == cells_[c].size();
    return contact ? contactForce_[c].data() : nullptr;
}


void ImmersedSystem::addExternalForces(std::size_t c)
{
    membrane::Cell& cell = cells_[c];
    const double nInv = 1.0/double(cell.size());
    const Vec3* Fcontact = contactForceOf(c);
    for (std::size_t j = 0; j < cell.size(); ++j)
    {
        if (Fcontact) cell.F[j] += Fcontact[j];
        cell.F[j] += cell.cellForce*nInv;
        if (!cell.pointForce.empty()) cell.F[j] += cell.pointForce[j];
    }
}


void ImmersedSystem::nonDragForces(std::size_t c)
{
    elasticForces(c);
    addExternalForces(c);
}


void ImmersedSystem::explicitForces(std::size_t c)
{
    membrane::Cell& cell = cells_[c];
    const double xi = cell.type->friction();

    nonDragForces(c);
    const StencilMaker maker(fluid_.lattice());
    for (std::size_t j = 0; j < cell.size(); ++j)
    {
        const Vec3 u = interpolate(fluid_, stencil(c, j, maker));
        cell.drag[j] = -xi*(cell.v[j] - u);
        cell.F[j] += cell.drag[j];
    }
}


membrane::Cell& ImmersedSystem::addCell
(
    const membrane::CellType& type,
    const membrane::Points& x0,
    const Vec3& v0
)
{
    // The per-node force density, from the first cell on: a lattice
    // without cells streams 24 bytes per node less
    for (lbm::Block& B : fluid_.lattice().blocks())
    {
        if (!B.hasForce()) B.enableForce();
    }
    fluid_.prepareStep();
    cells_.emplace_back(nextId_++, type, x0, v0);
    stencils_.emplace_back();
    fullStencils_.emplace_back();
    runsCover_ = false;
    const std::size_t c = cells_.size() - 1;
    try
    {
        updateStencils(c);
    }
    catch (...)
    {
        cells_.pop_back();
        stencils_.pop_back();
        fullStencils_.pop_back();
        throw;
    }
    explicitForces(c);
    return cells_.back();
}


void ImmersedSystem::removeCell(std::size_t i)
{
    cells_.erase(cells_.begin() + long(i));
    stencils_.erase(stencils_.begin() + long(i));
    fullStencils_.erase(fullStencils_.begin() + long(i));
    if (i < contactForce_.size()) contactForce_.erase(contactForce_.begin() + long(i));
}


void ImmersedSystem::computeContact()
{
    contactForce_.resize(cells_.size());
    for (std::size_t c = 0; c < cells_.size(); ++c)
    {
        contactForce_[c].assign(cells_[c].size(), Vec3::Zero());
    }
    if (contact_) contact_->addForces(cells_, contactForce_);
}


void ImmersedSystem::refreshForces()
{
    fluid_.prepareStep();
    computeContact();
    for (std::size_t c = 0; c < cells_.size(); ++c) explicitForces(c);
}


void ImmersedSystem::spreadForces()
{
    lbm::Block& B = fluid_.lattice().blocks()[0];
    const bool threaded = this->threaded();
    // (no cell ever: no force density; the last cell gone: its force
    // cleared below, then none; the runs of no cell are none)
    if (!B.hasForce()) return;
    if (cells_.empty())
    {
        runs_.clear();
        runsCover_ = true;
    }
    if (spreadRunsValid_)
    {
        double* f = B.force().data();
        const std::size_t nn = B.nNodes();
        const long nRuns = long(spreadRuns_.size());
        parallelRegion(threaded, [&]()
        {
            #pragma omp for schedule(dynamic, 64) nowait
            for (long r = 0; r < nRuns; ++r)
            {
                const auto& run = spreadRuns_[std::size_t(r)];
                for (int a = 0; a < 3; ++a)
                {
                    std::fill(f + a*nn + run.first, f + a*nn + run.second, 0.0);
                }
            }
        });
    }
    else
    {
        B.clearForce();
    }
    spreadRuns_ = runs_;
    spreadRunsValid_ = runsCover_;

    // The rows that get force now, for the kernel (all of them while the
    // runs do not cover the stencils)
    {
        std::vector<std::uint8_t>& rows = B.forceRows();
        std::fill(rows.begin(), rows.end(), std::uint8_t(!runsCover_));
        if (runsCover_)
        {
            const std::size_t ny = std::size_t(B.n()[1]);
            for (const auto& run : runs_)
            {
                const auto a = B.coords(run.first), b = B.coords(run.second - 1);
                for (int k = a[2]; k <= b[2]; ++k)
                {
                    for (int j = (k == a[2] ? a[1] : 0); j <= (k == b[2] ? b[1] : B.n()[1] - 1); ++j)
                    {
                        rows[std::size_t(k)*ny + std::size_t(j)] = 1;
                    }
                }
            }
        }
    }
    const int nz = fluid_.lattice().n()[2];
    const StencilMaker maker(fluid_.lattice());

    parallelRegion(threaded, [&]()
    {
        int nth = 1, tid = 0;
        #ifdef _OPENMP
        nth = omp_get_num_threads();
        tid = omp_get_thread_num();
        #endif
        const int k0 = int((long(nz)*tid)/nth);
        const int k1 = int((long(nz)*(tid + 1))/nth);
        const std::size_t nn = B.nNodes();
        double* f = B.force().data();

        if (nth == 1)
        {
            // (one thread: every plane its own, no slab test)
            double* fx = f;
            double* fy = f + nn;
            double* fz = f + 2*nn;
            const std::size_t sy = maker.sy(), sz = maker.sz();
            // the force F with the weights w on the x pair of neighbours
            // from node i, as two-wide vectors
            typedef double D2 __attribute__((vector_size(16)));
            auto addPair = [fx, fy, fz]
            (
                const std::size_t i, const D2 w,
                const double Fx, const double Fy, const double Fz
            )
            {
                D2 a, b, c;
                std::memcpy(&a, fx + i, 16);
                std::memcpy(&b, fy + i, 16);
                std::memcpy(&c, fz + i, 16);
                a += w*Fx;
                b += w*Fy;
                c += w*Fz;
                std::memcpy(fx + i, &a, 16);
                std::memcpy(fy + i, &b, 16);
                std::memcpy(fz + i, &c, 16);
            };
            for (std::size_t c = 0; c < cells_.size(); ++c)
            {
                const PointStencil* st = stencils_[c].data();
                const Stencil* full = fullStencils_[c].data();
                const Vec3* drag = cells_[c].drag.data();
                const std::size_t np = cells_[c].size();
                for (std::size_t j = 0; j < np; ++j)
                {
                    const double Fx = -drag[j][0], Fy = -drag[j][1], Fz = -drag[j][2];
                    const PointStencil& p = st[j];
                    if (p.plain())
                    {
                        // four x pairs of neighbours, each as two-wide
                        // vectors (a weight zero adds a zero: the sums are
                        // those of the nodes taken one by one)
                        const D2 wx = {1 - p.f[0], p.f[0]};
                        const double wy[2] = {1 - p.f[1], p.f[1]};
                        const double wz[2] = {1 - p.f[2], p.f[2]};
                        for (int dk = 0; dk < 2; ++dk)
                        for (int dj = 0; dj < 2; ++dj)
                        {
                            addPair
                            (
                                p.node + std::size_t(dj)*sy + std::size_t(dk)*sz,
                                wx*(wy[dj]*wz[dk]), Fx, Fy, Fz
                            );
                        }
                        continue;
                    }
                    const Stencil s = p.compact() ? maker.expand(p) : full[-1 - p.k];
                    for (int q = 0; q < 8; q += 2)
                    {
                        const double w0 = s.w[q], w1 = s.w[q + 1];
                        const std::size_t i = s.node[q];
                        if (s.node[q + 1] == i + 1 && w0 != 0 && w1 != 0)
                        {
                            // (an x pair of neighbours)
                            addPair(i, D2{w0, w1}, Fx, Fy, Fz);
                            continue;
                        }
                        for (int r = q; r < q + 2; ++r)
                        {
                            const double w = s.w[r];
                            if (w == 0) continue;
                            const std::size_t n = s.node[r];
                            fx[n] += w*Fx;
                            fy[n] += w*Fy;
                            fz[n] += w*Fz;
                        }
                    }
                }
            }
        }
        else for (std::size_t c = 0; c < cells_.size(); ++c)
        {
            const membrane::Cell& cell = cells_[c];
            const PointStencil* st = stencils_[c].data();
            const std::size_t sy = maker.sy(), sz = maker.sz();
            for (std::size_t j = 0; j < cell.size(); ++j)
            {
                const Vec3 F = -cell.drag[j];
                const PointStencil& p = st[j];
                if (p.plain())
                {
                    // the layers of the thread's planes, as the one-thread
                    // loop does them
                    const double wx[2] = {1 - p.f[0], p.f[0]};
                    const double wy[2] = {1 - p.f[1], p.f[1]};
                    const double wz[2] = {1 - p.f[2], p.f[2]};
                    for (int dk = 0; dk < 2; ++dk)
                    {
                        const int z = p.z() + dk;
                        if (z < k0 || z >= k1) continue;
                        for (int dj = 0; dj < 2; ++dj)
                        {
                            const double w = wy[dj]*wz[dk];
                            const double w0 = wx[0]*w, w1 = wx[1]*w;
                            const std::size_t i =
                                p.node + std::size_t(dj)*sy + std::size_t(dk)*sz;
                            for (int a = 0; a < 3; ++a)
                            {
                                f[a*nn + i] += w0*F[a];
                                f[a*nn + i + 1] += w1*F[a];
                            }
                        }
                    }
                    continue;
                }
                const Stencil s = stencil(c, j, maker);
                for (int q = 0; q < 8; ++q)
                {
                    if (s.w[q] == 0 || s.k[q >> 2] < k0 || s.k[q >> 2] >= k1) continue;
                    for (int a = 0; a < 3; ++a)
                    {
                        f[a*nn + s.node[q]] += s.w[q]*F[a];
                    }
                }
            }
        }
    });
}


void ImmersedSystem::cacheNodeVelocities()
{
    const lbm::Block& B = fluid_.lattice().blocks()[0];
    const bool threaded = this->threaded();
    const std::size_t nn = B.nNodes();
    if (nodeVelocity_.size() != nn) nodeVelocity_.assign(nn, Vec3::Zero());
    const std::size_t nWords = (nn + 63)/64;

    // The fluid nodes of every stencil, as updateStencils marked them
    // (solid and ghost nodes have weight zero and are never read),
    // collected in memory order as runs, bridging gaps of up to 3 nodes: a
    // membrane crosses a row of nodes in a few neighbours, so the runs are
    // some 10 nodes long and the 19 direction arrays are read as contiguous
    // vectors. Every node of a run lies between two fluid nodes, so its 19
    // sources are inside the block; the bridged nodes get a velocity
    // nobody reads.
    constexpr std::size_t bridge = 3;
    runs_.clear();
    std::size_t first = 0, last = 0;    // the open run [first, last)
    for (std::size_t w = 0; w < nWords; ++w)
    {
        // the word of nodes 64 w to 64 w + 63 from the threads' marks
        // (cleared as read): most of the lattice is unmarked, 8 bytes at
        // a time
        const std::size_t n0 = 64*w, n1 = std::min(nn, n0 + 64);
        std::uint64_t b = 0;
        for (std::vector<std::uint8_t>& marks : touchedMarks_)
        {
            std::uint8_t* m = marks.data();
            if (n1 - n0 == 64)
            {
                // the 64 marks (each byte 0 or 1) as the bits of a word:
                // one test of 64 bytes with AVX-512BW, else 8 bytes at a
                // time, their low bits gathered into the top byte by one
                // multiplication
                std::uint64_t bits = 0;
                #ifdef __AVX512BW__
                const __m512i v = _mm512_loadu_si512(m + n0);
                bits = _mm512_test_epi8_mask(v, v);
                #else
                for (int k = 0; k < 8; ++k)
                {
                    std::uint64_t q;
                    std::memcpy(&q, m + n0 + 8*k, 8);
                    bits |=
                        (((q & 0x0101010101010101ull)*0x0102040810204080ull) >> 56)
                     << (8*k);
                }
                #endif
                if (bits)
                {
                    std::memset(m + n0, 0, 64);
                    b |= bits;
                }
                continue;
            }
            for (std::size_t i = n0; i < n1; ++i)
            {
                b |= std::uint64_t(m[i] != 0) << (i - n0);
                m[i] = 0;
            }
        }
        while (b)
        {
            const std::size_t n = 64*w + std::size_t(__builtin_ctzll(b));
            b &= b - 1;
            if (last != 0 && n <= last + bridge)
            {
                last = n + 1;
            }
            else
            {
                if (last != 0) runs_.emplace_back(first, last);
                first = n;
                last = n + 1;
            }
        }
    }
    if (last != 0) runs_.emplace_back(first, last);

    const auto& g = fluid_.bodyForce();
    const double* F = B.hasForce() ? B.force().data() : nullptr;
    const long nRuns = long(runs_.size());
    B.visit
    (
        [&](auto f)
        {
            using L = lbm::D3Q19;
            // direction q's streamed values: the stored deviations f - w
            // of the nodes it comes from (the moments as
            // LbmSolver::streamedMoments, with rho = 1 + sum of deviations
            // and the momentum of w_q zero)
            using T = std::remove_const_t<std::remove_pointer_t<decltype(f.p)>>;
            const T* src[L::Q];
            for (int q = 0; q < L::Q; ++q) src[q] = f.raw(q) - B.offset(q);
            double* U = nodeVelocity_.front().data();
            const double g0 = g[0], g1 = g[1], g2 = g[2];
            // the velocities of nodes n0 .. n0 + W - 1, direction by
            // direction (each a contiguous vector load when W = 8; the
            // zero components of e_q add nothing and are left out)
            auto nodes = [&](const std::size_t n0, auto width)
            {
                constexpr int W = decltype(width)::value;
                double rho[W], mx[W], my[W], mz[W];
                for (int t = 0; t < W; ++t)
                {
                    rho[t] = 1; mx[t] = 0; my[t] = 0; mz[t] = 0;
                }
                #pragma GCC unroll 19
                for (int q = 0; q < L::Q; ++q)
                {
                    const T* sq = src[q] + n0;
                    const double ex = L::cx[q], ey = L::cy[q], ez = L::cz[q];
                    #pragma omp simd
                    for (int t = 0; t < W; ++t)
                    {
                        const double d = double(sq[t]);
                        rho[t] += d;
                        if (ex != 0) mx[t] += ex*d;
                        if (ey != 0) my[t] += ey*d;
                        if (ez != 0) mz[t] += ez*d;
                    }
                }
                for (int t = 0; t < W; ++t)
                {
                    const std::size_t n = n0 + std::size_t(t);
                    const double invRho = 1/rho[t];
                    const double Fx = g0 + (F ? F[n] : 0);
                    const double Fy = g1 + (F ? F[nn + n] : 0);
                    const double Fz = g2 + (F ? F[2*nn + n] : 0);
                    U[3*n] = (mx[t] + 0.5*Fx)*invRho;
                    U[3*n + 1] = (my[t] + 0.5*Fy)*invRho;
                    U[3*n + 2] = (mz[t] + 0.5*Fz)*invRho;
                }
            };
            parallelRegion(threaded, [&]()
            {
                #pragma omp for schedule(dynamic, 16) nowait
                for (long r = 0; r < nRuns; ++r)
                {
                    // blocks of 8 nodes, then the rest one by one
                    const std::size_t end = runs_[std::size_t(r)].second;
                    std::size_t n0 = runs_[std::size_t(r)].first;
                    for (; n0 + 8 <= end; n0 += 8) nodes(n0, std::integral_constant<int, 8>());
                    for (; n0 < end; ++n0) nodes(n0, std::integral_constant<int, 1>());
                }
            });
        }
    );
}


void ImmersedSystem::makeBatches()
{
    // the cells of each type in order, cut into batches of batchLanes
    // (CellType takes a batch of fewer than CellType::minBatch one by one)
    batchCells_.clear();
    batches_.assign(1, 0);
    std::vector<const membrane::CellType*> types;
    for (const membrane::Cell& cell : cells_)
    {
        if (std::find(types.begin(), types.end(), cell.type) == types.end())
        {
            types.push_back(cell.type);
        }
    }
    std::vector<std::size_t> same;
    for (const membrane::CellType* type : types)
    {
        same.clear();
        for (std::size_t c = 0; c < cells_.size(); ++c)
        {
            if (cells_[c].type == type) same.push_back(c);
        }
        const std::size_t lanes = type->batches() ? membrane::batchLanes : 1;
        for (std::size_t i = 0; i < same.size();)
        {
            const std::size_t n = std::min(lanes, same.size() - i);
            batchCells_.insert(batchCells_.end(), same.begin() + long(i), same.begin() + long(i + n));
            batches_.push_back(batchCells_.size());
            i += n;
        }
    }
}


void ImmersedSystem::advance()
{
    // Streamed populations of the coming collision, read by interpolate
    fluid_.prepareStep();
    const bool threaded = this->threaded();
    std::string error;
    // (the stencils change from here until the runs are collected)
    runsCover_ = false;

    // The node marks of the velocity cache, one set per thread
    {
        int nThreads = 1;
        #ifdef _OPENMP
        nThreads = omp_get_max_threads();
        #endif
        const std::size_t nNodes = fluid_.lattice().blocks()[0].nNodes();
        touchedMarks_.resize(std::size_t(nThreads));
        for (std::vector<std::uint8_t>& marks : touchedMarks_)
        {
            // (and the spare byte of updateStencils)
            if (marks.size() != nNodes + 1) marks.assign(nNodes + 1, 0);
        }
    }

    // Kick and drift every cell first (contact needs all new positions),
    // and its elastic forces while its points are at hand: the cells of
    // a type in batches of up to membrane::batchLanes, one cell per vector
    // lane (CellType::addElasticForces; the same forces as cell by cell)
    makeBatches();
    const long nBatches = long(batches_.size()) - 1;
    parallelRegion(threaded, [&]()
    {
        #pragma omp for schedule(dynamic) nowait
        for (long k = 0; k < nBatches; ++k)
        {
            int thread = 0;
            #ifdef _OPENMP
            thread = omp_get_thread_num();
            #endif
            const std::size_t* b = batchCells_.data() + batches_[std::size_t(k)];
            const int n = int(batches_[std::size_t(k) + 1] - batches_[std::size_t(k)]);
            const membrane::Points* x[membrane::batchLanes];
            membrane::Points* F[membrane::batchLanes];
            try
            {
                for (int i = 0; i < n; ++i)
                {
                    membrane::Cell& cell = cells_[b[i]];
                    const double h = 0.5/cell.type->mass();
                    double* xc = cell.x.front().data();
                    double* v = cell.v.front().data();
                    const double* Fc = cell.F.front().data();
                    const std::size_t n3 = 3*cell.size();
                    #pragma omp simd
                    for (std::size_t j = 0; j < n3; ++j)
                    {
                        v[j] += h*Fc[j];
                        xc[j] += v[j];
                    }
                    updateStencils(b[i], touchedMarks_[std::size_t(thread)].data());
                    for (Vec3& f : cell.F) f.setZero();
                    x[i] = &cell.x;
                    F[i] = &cell.F;
                }
                cells_[b[0]].type->addElasticForces(x, F, n);
            }
            catch (const CouplingError& e)
            {
                #pragma omp critical
                error = e.what();
            }
        }
    });
    if (!error.empty())
    {
        for (std::vector<std::uint8_t>& marks : touchedMarks_)
        {
            std::fill(marks.begin(), marks.end(), 0);
        }
        throw CouplingError(error);
    }
    if (contact_) computeContact();
    cacheNodeVelocities();
    runsCover_ = true;
    const StencilMaker maker(fluid_.lattice());

    parallelRegion(threaded, [&]()
    {
        #pragma omp for schedule(dynamic) nowait
        for (std::size_t c = 0; c < cells_.size(); ++c)
        {
            membrane::Cell& cell = cells_[c];
            const double m = cell.type->mass();
            const double xi = cell.type->friction();
            const double h = 0.5/m;

            // the elastic forces (of the first loop), contact and external
            // forces (added as addExternalForces adds them, in this loop), and
            // the drag, implicit
            const Vec3* Fcontact = contactForceOf(c);
            const Vec3* Fpoint = cell.pointForce.empty() ? nullptr : cell.pointForce.data();
            const Vec3 Fcell = cell.cellForce*(1.0/double(cell.size()));
            const double denom = 1.0/(1 + xi*h);
            const PointStencil* st = stencils_[c].data();
            const Stencil* full = fullStencils_[c].data();
            const std::size_t sy = maker.sy(), sz = maker.sz();
            const Vec3* U = nodeVelocity_.data();
            Vec3* v = cell.v.data();
            Vec3* drag = cell.drag.data();
            Vec3* F = cell.F.data();
            const std::size_t np = cell.size();
            for (std::size_t j = 0; j < np; ++j)
            {
                const PointStencil& p = st[j];
                Vec3 u = Vec3::Zero();
                if (p.plain())
                {
                    // the 8 nodes in order, x pairs of neighbours (a weight
                    // zero adds a zero: the sum of the nodes of nonzero weight)
                    const double wx[2] = {1 - p.f[0], p.f[0]};
                    const double wy[2] = {1 - p.f[1], p.f[1]};
                    const double wz[2] = {1 - p.f[2], p.f[2]};
                    for (int dk = 0; dk < 2; ++dk)
                    for (int dj = 0; dj < 2; ++dj)
                    {
                        const double w = wy[dj]*wz[dk];
                        const Vec3* Ur = U + p.node + std::size_t(dj)*sy + std::size_t(dk)*sz;
                        u += (wx[0]*w)*Ur[0];
                        u += (wx[1]*w)*Ur[1];
                    }
                }
                else
                {
                    const Stencil s = p.compact() ? maker.expand(p) : full[-1 - p.k];
                    for (int k = 0; k < 8; ++k)
                    {
                        if (s.w[k] != 0) u += s.w[k]*U[s.node[k]];
                    }
                }
                Vec3 Fo = F[j];
                if (Fcontact) Fo += Fcontact[j];
                Fo += Fcell;
                if (Fpoint) Fo += Fpoint[j];
                v[j] = (v[j] + h*(Fo + xi*u))*denom;
                drag[j] = -xi*(v[j] - u);
                F[j] = Fo + drag[j];
            }
        }
    });
    if (!error.empty()) throw CouplingError(error);
}


void ImmersedSystem::step()
{
    spreadForces();
    fluid_.step();
    advance();
}


Vec3 ImmersedSystem::velocity(const Vec3& X)
{
    Stencil s;
    if (!ibStencil(fluid_.lattice(), X, s))
    {
        throw CouplingError("velocity requested outside the lattice");
    }
    fluid_.prepareStep();
    return interpolate(fluid_, s);
}


std::vector<Vec3> ImmersedSystem::wallForces
(
    const std::size_t nIds,
    Vec3& unassigned
) const
{
    std::vector<Vec3> R(nIds, Vec3::Zero());
    unassigned.setZero();
    const lbm::Lattice& L = fluid_.lattice();
    const lbm::Block& B = L.blocks()[0];
    auto add = [&](const int id, const Vec3& F)
    {
        if (id >= 0 && std::size_t(id) < nIds) R[std::size_t(id)] += F;
        else unassigned += F;
    };

    // The drag reaction's share on nodes that are not fluid (only points
    // with a full stencil have one)
    for (std::size_t c = 0; c < cells_.size(); ++c)
    {
        const membrane::Cell& cell = cells_[c];
        for (std::size_t j = 0; j < cell.size(); ++j)
        {
            if (stencils_[c][j].compact()) continue;
            NodePairs p;
            if (!nodePairs(L, cell.x[j], p)) continue;
            const Vec3 F = -cell.drag[j];
            for (int dk = 0; dk < 2; ++dk)
            for (int dj = 0; dj < 2; ++dj)
            for (int di = 0; di < 2; ++di)
            {
                const double w =
                    (di ? p.f[0] : 1 - p.f[0])*(dj ? p.f[1] : 1 - p.f[1])
                   *(dk ? p.f[2] : 1 - p.f[2]);
                if (w == 0) continue;
                int id = -1;
                if (p.inside(di, dj, dk))
                {
                    const std::size_t n = p.node(di, dj, dk);
                    if (B.flags()[n] == lbm::FLUID) continue;
                    id = B.boundaryIds()[n];
                }
                if (id < 0 && p.inside(di, dj, dk))
                {
                    // a corner node (inside two walls): as the fluid's
                    // links into it take their patch (LbmSolver::
                    // buildLinks), the patch of its neighbour towards the
                    // point along one axis, the boundary of highest
                    // priority among them, the first axis on a tie
                    const int c[3] = {di, dj, dk};
                    for (int a = 0; a < 3; ++a)
                    {
                        int e[3] = {c[0], c[1], c[2]};
                        e[a] = 1 - e[a];
                        if (!p.inside(e[0], e[1], e[2])) continue;
                        const std::size_t z = p.node(e[0], e[1], e[2]);
                        const int iz = B.boundaryIds()[z];
                        if (B.flags()[z] == lbm::FLUID || iz < 0 || std::size_t(iz) >= nIds)
                        {
                            continue;
                        }
                        if
                        (
                            id < 0
                         || fluid_.boundaries()[std::size_t(iz)]->priority()
                          < fluid_.boundaries()[std::size_t(id)]->priority()
                        )
                        {
                            id = iz;
                        }
                    }
                }
                if (id < 0)
                {
                    // (beyond the ghost layer, or no neighbour with a
                    // patch: the nearest node with one)
                    const Vec3 X
                    (
                        std::floor(cell.x[j][0]) + di,
                        std::floor(cell.x[j][1]) + dj,
                        std::floor(cell.x[j][2]) + dk
                    );
                    id = nearestBoundaryId(L, X, 1);
                }
                add(id, w*F);
            }
        }
    }

    // The walls' reaction to the contact
    if (contact_)
    {
        // (the cells whose contact forces acted in this step: one added
        // since has none yet)
        std::vector<bool> active(cells_.size());
        for (std::size_t c = 0; c < cells_.size(); ++c)
        {
            active[c] = contactForceOf(c) != nullptr;
        }
        Vec3 u = Vec3::Zero();
        contact_->addWallReactions(cells_, active, R, u);
        unassigned += u;
    }
    return R;
}


Vec3 ImmersedSystem::totalMomentum() const
{
    const auto pf = fluid_.lattice().totalMomentum();
    Vec3 P(pf[0], pf[1], pf[2]);
    for (std::size_t c = 0; c < cells_.size(); ++c)
    {
        const membrane::Cell& cell = cells_[c];
        const double m = cell.type->mass();
        const Vec3* Fc = contactForceOf(c);
        for (std::size_t j = 0; j < cell.size(); ++j)
        {
            P += m*cell.v[j] - 0.5*cell.drag[j];
            if (Fc) P -= 0.5*Fc[j];
        }
    }
    return P;
}


std::size_t ImmersedSystem::nPoints() const
{
    std::size_t n = 0;
    for (const auto& c : cells_) n += c.size();
    return n;
}

} // End namespace coupling
} // End namespace rbc
