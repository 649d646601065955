#include "LbmSolver.H"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace rbc
{
namespace lbm
{

LbmSolver::LbmSolver
(
    Lattice& lattice,
    std::unique_ptr<CollisionModel> collision
)
:
    lattice_(lattice),
    collision_(std::move(collision)),
    g_{0, 0, 0},
    step_(0),
    prepared_(false)
{}


int LbmSolver::addBoundary(std::unique_ptr<BoundaryCondition> bc)
{
    boundaries_.push_back(std::move(bc));
    return int(boundaries_.size()) - 1;
}


std::size_t LbmSolver::buildLinks()
{
    using L = D3Q19;
    for (auto& bc : boundaries_) bc->clearLinks();

    std::size_t nLinks = 0;
    Block& B = lattice_.blocks()[0];
    const auto& flag = B.flags();
    const auto& id = B.boundaryIds();
    const auto& n = B.n();

    for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
    for (int i = 0; i < n[0]; ++i)
    {
        const std::size_t x = B.index(i, j, k);
        if (flag[x] != FLUID) continue;

        for (int q = 1; q < L::Q; ++q)
        {
            const std::size_t y = x + B.offset(q);
            if (flag[y] == FLUID) continue;

            int bid = id[y];
            std::size_t valueNode = y;
            if (bid < 0)
            {
                // Corner node reached diagonally: take the face neighbours'
                const int c[3] = {L::cx[q], L::cy[q], L::cz[q]};
                int best = -1;
                std::size_t bestNode = y;
                for (int a = 0; a < 3; ++a)
                {
                    if (c[a] == 0) continue;
                    int d[3] = {0, 0, 0};
                    d[a] = c[a];
                    const std::size_t z = B.index(i + d[0], j + d[1], k + d[2]);
                    if (flag[z] == FLUID || id[z] < 0) continue;
                    if
                    (
                        best < 0
                     || boundaries_[id[z]]->priority()
                      < boundaries_[best]->priority()
                    )
                    {
                        best = id[z];
                        bestNode = z;
                    }
                }
                bid = best;
                valueNode = bestNode;   // wall velocity, density of that face
            }
            if (bid < 0 || bid >= int(boundaries_.size()))
            {
                const auto o = B.origin();
                std::ostringstream os;
                os  << "lattice node (" << o[0] + i + L::cx[q] << ' '
                    << o[1] + j + L::cy[q] << ' ' << o[2] + k + L::cz[q]
                    << ") is solid next to fluid node (" << o[0] + i << ' '
                    << o[1] + j << ' ' << o[2] + k
                    << ") but has no boundary condition";
                throw std::runtime_error(os.str());
            }
            // Fluid node facing y across the boundary: y less one axis step
            std::size_t source = x;
            {
                const int c[3] = {L::cx[q], L::cy[q], L::cz[q]};
                int nNonZero = 0;
                for (int a = 0; a < 3; ++a) nNonZero += (c[a] != 0);
                if (nNonZero > 1)
                {
                    for (int a = 0; a < 3; ++a)
                    {
                        if (c[a] == 0) continue;
                        int d[3] = {c[0], c[1], c[2]};
                        d[a] = 0;
                        const std::size_t z = B.index(i + d[0], j + d[1], k + d[2]);
                        if (flag[z] == FLUID) { source = z; break; }
                    }
                }
                // A source in the periodic halo: its image inside (the
                // halo exchange copies only the populations the kernel
                // pulls, the boundaries read all of the source's)
                const auto cs = B.coords(source);
                if (B.isHalo(cs[0], cs[1], cs[2]))
                {
                    const auto o = B.origin();
                    const auto w =
                        lattice_.wrap({o[0] + cs[0], o[1] + cs[1], o[2] + cs[2]});
                    source = B.index(w[0] - o[0], w[1] - o[1], w[2] - o[2]);
                }
            }
            boundaries_[bid]->addLink(x, q, valueNode, source);
            ++nLinks;
        }
    }
    return nLinks;
}


void LbmSolver::prepareStep()
{
    if (prepared_) return;
    lattice_.exchangeHalos();
    for (Block& B : lattice_.blocks())
    {
        for (const auto& bc : boundaries_) bc->fill(B, g_);
    }
    prepared_ = true;
}


void LbmSolver::step()
{
    prepareStep();
    for (Block& B : lattice_.blocks())
    {
        collision_->streamCollide(B, g_);
    }
    prepared_ = false;
    ++step_;
}


void LbmSolver::streamedMoments
(
    std::size_t idx,
    double& rho,
    std::array<double, 3>& m
) const
{
    using L = D3Q19;
    const Block& B = lattice_.blocks()[0];
    rho = 0;
    m = {0, 0, 0};
    B.visit
    (
        [&](auto f)
        {
            for (int q = 0; q < L::Q; ++q)
            {
                const double fq = f(q, idx - B.offset(q));
                rho += fq;
                m[0] += L::cx[q]*fq;
                m[1] += L::cy[q]*fq;
                m[2] += L::cz[q]*fq;
            }
        }
    );
}


std::vector<std::array<double, 3>> LbmSolver::stepWithForces()
{
    std::vector<std::array<double, 3>> F(boundaries_.size(), {0, 0, 0});
    prepareStep();
    for (Block& B : lattice_.blocks())
    {
        for (std::size_t b = 0; b < boundaries_.size(); ++b)
        {
            const auto Fb = boundaries_[b]->force(B);
            for (int a = 0; a < 3; ++a) F[b][a] += Fb[a];
        }
        collision_->streamCollide(B, g_);
    }
    prepared_ = false;
    ++step_;
    return F;
}


void LbmSolver::moments
(
    int i, int j, int k,
    double& rho,
    std::array<double, 3>& u
) const
{
    const Block& B = lattice_.blocks()[0];
    nodeMoments(B, B.index(i, j, k), g_, rho, u);
}


LbmSolver::Health LbmSolver::checkHealth
(
    double rhoLow,
    double rhoHigh,
    double uLimit
) const
{
    Health h{true, std::numeric_limits<double>::max(), 0, 0, {0, 0, 0}, ""};
    const Block& B = lattice_.blocks()[0];
    const auto& n = B.n();

    // Fast pass, a row at a time (vectorised over the row, rows shared by
    // the threads): the density range and the largest |u|^2, plus a sum
    // that is not finite if any node is not. Only a failing lattice goes
    // on to the serial pass below, which names the first bad node.
    {
        using L = D3Q19;
        const std::size_t nn = B.nNodes();
        const double* force = B.hasForce() ? B.force().data() : nullptr;
        const std::uint8_t* flag = B.flags().data();
        const int nx = n[0];
        const long nRows = long(n[1])*n[2];
        double rhoMin = std::numeric_limits<double>::max();
        double rhoMax = -rhoMin, u2Max = 0, sum = 0;
        B.visit([&](auto fv) {
        double rMin = rhoMin, rMax = rhoMax, uMax2 = 0, total = 0;
        #pragma omp parallel reduction(min: rMin) \
            reduction(max: rMax, uMax2) reduction(+: total)
        {
            std::vector<double> r(nx), mx(nx), my(nx), mz(nx);
            #pragma omp for schedule(static)
            for (long row = 0; row < nRows; ++row)
            {
                const std::size_t x0 =
                    B.index(0, int(row % n[1]), int(row/n[1]));
                for (int i = 0; i < nx; ++i)
                {
                    r[i] = fv.raw(0)[x0 + i] + L::w[0];
                    mx[i] = -0.5*g_[0];
                    my[i] = -0.5*g_[1];
                    mz[i] = -0.5*g_[2];
                }
                if (force)
                {
                    for (int i = 0; i < nx; ++i)
                    {
                        mx[i] -= 0.5*force[x0 + i];
                        my[i] -= 0.5*force[nn + x0 + i];
                        mz[i] -= 0.5*force[2*nn + x0 + i];
                    }
                }
                for (int q = 1; q < L::Q; ++q)
                {
                    const auto* fq = fv.raw(q) + x0;
                    const double cx = L::cx[q], cy = L::cy[q], cz = L::cz[q];
                    const double wq = L::w[q];
                    #pragma omp simd
                    for (int i = 0; i < nx; ++i)
                    {
                        const double v = fq[i];
                        r[i] += v + wq;
                        mx[i] += cx*v;    // sum_q w_q e_q = 0
                        my[i] += cy*v;
                        mz[i] += cz*v;
                    }
                }
                for (int i = 0; i < nx; ++i)
                {
                    if (flag[x0 + i] != FLUID) continue;
                    const double u2 =
                        (mx[i]*mx[i] + my[i]*my[i] + mz[i]*mz[i])/(r[i]*r[i]);
                    total += r[i] + u2;
                    rMin = std::min(rMin, r[i]);
                    rMax = std::max(rMax, r[i]);
                    uMax2 = std::max(uMax2, u2);
                }
            }
        }
        rhoMin = rMin; rhoMax = rMax; u2Max = uMax2; sum = total;
        });
        if
        (
            std::isfinite(sum)
         && rhoMin >= rhoLow && rhoMax <= rhoHigh
         && u2Max <= uLimit*uLimit
        )
        {
            h.rhoMin = rhoMin;
            h.rhoMax = rhoMax;
            h.uMax = std::sqrt(u2Max);
            return h;
        }
    }

    for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
    for (int i = 0; i < n[0]; ++i)
    {
        const std::size_t x = B.index(i, j, k);
        if (B.flags()[x] != FLUID) continue;
        double rho;
        std::array<double, 3> u;
        nodeMoments(B, x, g_, rho, u);
        const double um = std::sqrt(u[0]*u[0] + u[1]*u[1] + u[2]*u[2]);
        const std::array<int, 3> g
            {B.origin()[0] + i, B.origin()[1] + j, B.origin()[2] + k};
        if (!std::isfinite(rho) || !std::isfinite(um))
        {
            h.ok = false;
            h.where = g;
            h.reason = "not-a-number in density or velocity";
            return h;
        }
        if (rho < h.rhoMin) h.rhoMin = rho;
        if (rho > h.rhoMax) h.rhoMax = rho;
        if (um > h.uMax) h.uMax = um;
        if (h.ok && (rho < rhoLow || rho > rhoHigh))
        {
            h.ok = false;
            h.where = g;
            std::ostringstream os;
            os  << "lattice density " << rho << " outside ["
                << rhoLow << ", " << rhoHigh << ']';
            h.reason = os.str();
        }
        if (h.ok && um > uLimit)
        {
            h.ok = false;
            h.where = g;
            std::ostringstream os;
            os  << "lattice velocity " << um << " above " << uLimit
                << " (Mach " << um/std::sqrt(D3Q19::cs2) << ')';
            h.reason = os.str();
        }
    }
    return h;
}

} // End namespace lbm
} // End namespace rbc
