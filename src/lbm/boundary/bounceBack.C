/*---------------------------------------------------------------------------*\
    rbcLbmFoam: lattice-Boltzmann core

Description
    Halfway bounce-back: a no-slip wall at rest, midway between the fluid
    node and the solid node:  f_opp(q)(x, t+1) = f*_q(x, t).

\*---------------------------------------------------------------------------*/
#include "BoundaryCondition.H"

namespace rbc
{
namespace lbm
{

class bounceBack : public BoundaryCondition
{
public:

    using BoundaryCondition::BoundaryCondition;

    std::string type() const override { return "bounceBack"; }

    int priority() const override { return 1; }

    void fill(Block& b, const std::array<double, 3>&) const override
    {
        const std::size_t nn = b.nNodes();
        double* f = b.f();
        const long n = long(links_.size());
        #pragma omp parallel for schedule(static)
        for (long m = 0; m < n; ++m)
        {
            const BoundaryLink& l = links_[m];
            const std::size_t y = l.node + b.offset(l.q);
            f[D3Q19::opp[l.q]*nn + y] = f[l.q*nn + l.node];
        }
    }
};

} // End namespace lbm
} // End namespace rbc

RBC_LBM_REGISTER_BOUNDARY(bounceBack, "bounceBack")
