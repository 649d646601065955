/*---------------------------------------------------------------------------*\
    rbcLbmFoam: lattice-Boltzmann core

Description
    Pressure (density) boundary by anti-bounce-back (Ginzburg et al.
    2008), midway between fluid and solid node:
        f_opp(q)(x, t+1) = -f*_q(x, t)
            + 2 w_q rho_b [1 + (e_q.u)^2/(2 c_s^4) - u.u/(2 c_s^2)]
    rho_b = 1 + p_b/c_s^2 (value[0] holds rho_b); u is the velocity of the
    fluid node (zero-gradient outflow velocity).

\*---------------------------------------------------------------------------*/
#include "BoundaryCondition.H"
#include "parallelRegion.H"

namespace rbc
{
namespace lbm
{

class pressureAntiBounceBack : public BoundaryCondition
{
public:

    using BoundaryCondition::BoundaryCondition;

    std::string type() const override { return "pressureAntiBounceBack"; }

    int priority() const override { return 2; }

    void fill(Block& b, const std::array<double, 3>& g) const override
    {
        using L = D3Q19;
        const long n = long(links_.size());
        // All moments first: a node's populations may be overwritten below
        // only in ghost slots, never its own, so this is race-free.
        b.visit
        (
            [&](auto f)
            {
                parallelRegion(b.nNodes() >= Block::threadedNodes, [&]()
                {
                    #pragma omp for schedule(static) nowait
                    for (long m = 0; m < n; ++m)
                    {
                        const BoundaryLink& l = links_[m];
                        const int q = l.q;
                        double rho;
                        std::array<double, 3> u;
                        nodeMoments(b, l.source, g, rho, u);
                        const double eu =
                            L::cx[q]*u[0] + L::cy[q]*u[1] + L::cz[q]*u[2];
                        const double uu = u[0]*u[0] + u[1]*u[1] + u[2]*u[2];
                        const std::size_t y = l.node + b.offset(q);
                        f.set
                        (
                            L::opp[q], y,
                           -f(q, l.node)
                          + 2.0*L::w[q]*l.value[0]*(1.0 + 4.5*eu*eu - 1.5*uu)
                        );
                    }
                });
            }
        );
    }
};

} // End namespace lbm
} // End namespace rbc

RBC_LBM_REGISTER_BOUNDARY(pressureAntiBounceBack, "pressureAntiBounceBack")
