#include "ImmersedSystem.H"

#include <sstream>
#include <algorithm>
#include <cstdlib>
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
    contact_(nullptr),
    stamp_(0)
{}


void ImmersedSystem::updateStencils(std::size_t c)
{
    const membrane::Cell& cell = cells_[c];
    std::vector<Stencil>& st = stencils_[c];
    st.resize(cell.size());
    for (std::size_t j = 0; j < cell.size(); ++j)
    {
        if (!ibStencil(fluid_.lattice(), cell.x[j], st[j]))
        {
            std::ostringstream os;
            os  << "point " << j << " of cell " << cell.id << " ("
                << cell.type->name() << ") at lattice position ("
                << cell.x[j].transpose() << ") is outside the lattice "
                << fluid_.lattice().n()[0] << " x " << fluid_.lattice().n()[1]
                << " x " << fluid_.lattice().n()[2];
            throw CouplingError(os.str());
        }
    }
}


void ImmersedSystem::nonDragForces(std::size_t c)
{
    membrane::Cell& cell = cells_[c];
    const double nInv = 1.0/double(cell.size());
    for (Vec3& f : cell.F) f.setZero();
    cell.type->addElasticForces(cell.x, cell.F);
    const bool contact =
        contact_ && c < contactForce_.size()
     && contactForce_[c].size() == cell.size();
    for (std::size_t j = 0; j < cell.size(); ++j)
    {
        if (contact) cell.F[j] += contactForce_[c][j];
        cell.F[j] += cell.cellForce*nInv;
        if (!cell.pointForce.empty()) cell.F[j] += cell.pointForce[j];
    }
}


void ImmersedSystem::explicitForces(std::size_t c)
{
    membrane::Cell& cell = cells_[c];
    const double xi = cell.type->friction();

    nonDragForces(c);
    for (std::size_t j = 0; j < cell.size(); ++j)
    {
        const Vec3 u = interpolate(fluid_, stencils_[c][j]);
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
    const std::size_t c = cells_.size() - 1;
    try
    {
        updateStencils(c);
    }
    catch (...)
    {
        cells_.pop_back();
        stencils_.pop_back();
        throw;
    }
    explicitForces(c);
    return cells_.back();
}


void ImmersedSystem::removeCell(std::size_t i)
{
    cells_.erase(cells_.begin() + long(i));
    stencils_.erase(stencils_.begin() + long(i));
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
    B.clearForce();
    const int nz = fluid_.lattice().n()[2];

    #pragma omp parallel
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

        for (std::size_t c = 0; c < cells_.size(); ++c)
        {
            const membrane::Cell& cell = cells_[c];
            const std::vector<Stencil>& st = stencils_[c];
            for (std::size_t j = 0; j < cell.size(); ++j)
            {
                const Vec3 F = -cell.drag[j];
                const Stencil& s = st[j];
                for (int q = 0; q < 8; ++q)
                {
                    if (s.w[q] == 0 || s.k[q] < k0 || s.k[q] >= k1) continue;
                    for (int a = 0; a < 3; ++a)
                    {
                        f[a*nn + s.node[q]] += s.w[q]*F[a];
                    }
                }
            }
        }
    }
}


void ImmersedSystem::cacheNodeVelocities()
{
    const lbm::Block& B = fluid_.lattice().blocks()[0];
    const std::size_t nn = B.nNodes();
    if (nodeStamp_.size() != nn)
    {
        nodeStamp_.assign(nn, 0);
        nodeVelocity_.assign(nn, Vec3::Zero());
        stamp_ = 0;
    }
    if (++stamp_ == 0)
    {
        std::fill(nodeStamp_.begin(), nodeStamp_.end(), 0);
        stamp_ = 1;
    }
    // The touched nodes in memory order: their rows marked while the
    // stencils are walked, the rows sorted, each row's stamps scanned.
    // Neighbouring nodes then share the cache lines of the 19 direction
    // arrays, where stencil order fetches up to 19 lines per node.
    const std::size_t N0 = std::size_t(B.N()[0]);
    const std::size_t nRows = (nn + N0 - 1)/N0;
    if (rowStamp_.size() != nRows) rowStamp_.assign(nRows, 0);
    if (stamp_ == 1) std::fill(rowStamp_.begin(), rowStamp_.end(), 0);
    touchedRows_.clear();
    for (const std::vector<Stencil>& st : stencils_)
    {
        for (const Stencil& s : st)
        {
            for (int c = 0; c < 8; ++c)
            {
                const std::size_t n = s.node[c];
                if (s.w[c] != 0 && nodeStamp_[n] != stamp_)
                {
                    nodeStamp_[n] = stamp_;
                    const std::size_t r = n/N0;
                    if (rowStamp_[r] != stamp_)
                    {
                        rowStamp_[r] = stamp_;
                        touchedRows_.push_back(r);
                    }
                }
            }
        }
    }
    std::sort(touchedRows_.begin(), touchedRows_.end());
    touched_.clear();
    for (const std::size_t r : touchedRows_)
    {
        const std::size_t end = std::min(nn, (r + 1)*N0);
        for (std::size_t n = r*N0; n < end; ++n)
        {
            if (nodeStamp_[n] == stamp_) touched_.push_back(n);
        }
    }

    const auto& g = fluid_.bodyForce();
    const double* F = B.hasForce() ? B.force().data() : nullptr;
    const long m = long(touched_.size());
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
            const std::size_t* node = touched_.data();
            double* U = nodeVelocity_.front().data();
            #pragma omp parallel for simd schedule(static)
            for (long t = 0; t < m; ++t)
            {
                const std::size_t n = node[t];
                double d[L::Q];
                for (int q = 0; q < L::Q; ++q) d[q] = double(src[q][n]);
                double rho = 1, mom[3] = {0, 0, 0};
                for (int q = 0; q < L::Q; ++q)
                {
                    rho += d[q];
                    mom[0] += L::cx[q]*d[q];
                    mom[1] += L::cy[q]*d[q];
                    mom[2] += L::cz[q]*d[q];
                }
                const double invRho = 1/rho;
                for (int a = 0; a < 3; ++a)
                {
                    const double Fa = g[a] + (F ? F[a*nn + n] : 0);
                    U[3*n + a] = (mom[a] + 0.5*Fa)*invRho;
                }
            }
        }
    );
}


void ImmersedSystem::advance()
{
    // Streamed populations of the coming collision, read by interpolate
    fluid_.prepareStep();
    std::string error;

    // Kick and drift every cell first: contact needs all new positions
    #pragma omp parallel for schedule(dynamic)
    for (std::size_t c = 0; c < cells_.size(); ++c)
    {
        membrane::Cell& cell = cells_[c];
        const double h = 0.5/cell.type->mass();
        for (std::size_t j = 0; j < cell.size(); ++j)
        {
            cell.v[j] += h*cell.F[j];
            cell.x[j] += cell.v[j];
        }
        try
        {
            updateStencils(c);
        }
        catch (const CouplingError& e)
        {
            #pragma omp critical
            error = e.what();
        }
    }
    if (!error.empty()) throw CouplingError(error);
    if (contact_) computeContact();
    cacheNodeVelocities();

    #pragma omp parallel for schedule(dynamic)
    for (std::size_t c = 0; c < cells_.size(); ++c)
    {
        membrane::Cell& cell = cells_[c];
        const double m = cell.type->mass();
        const double xi = cell.type->friction();
        const double h = 0.5/m;

        nonDragForces(c);

        const double denom = 1.0/(1 + xi*h);
        for (std::size_t j = 0; j < cell.size(); ++j)
        {
            const Stencil& st = stencils_[c][j];
            Vec3 u = Vec3::Zero();
            for (int k = 0; k < 8; ++k)
            {
                if (st.w[k] != 0) u += st.w[k]*nodeVelocity_[st.node[k]];
            }
            const Vec3 Fo = cell.F[j];
            cell.v[j] = (cell.v[j] + h*(Fo + xi*u))*denom;
            cell.drag[j] = -xi*(cell.v[j] - u);
            cell.F[j] = Fo + cell.drag[j];
        }
    }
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


Vec3 ImmersedSystem::totalMomentum() const
{
    const auto pf = fluid_.lattice().totalMomentum();
    Vec3 P(pf[0], pf[1], pf[2]);
    for (const membrane::Cell& cell : cells_)
    {
        const double m = cell.type->mass();
        for (std::size_t j = 0; j < cell.size(); ++j)
        {
            P += m*cell.v[j] - 0.5*cell.drag[j];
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
