/*---------------------------------------------------------------------------*\
    rbcLbmFoam: lattice-Boltzmann core

Description
    Moving-wall (Ladd) bounce-back: a wall or inlet moving with velocity
    u_w, midway between fluid and solid node (MODEL.md section 2):
        f_opp(q)(x, t+1) = f*_q(x, t) - 2 w_q rho0 (e_q . u_w)/c_s^2
    with rho0 = 1. A moving wall (tangential u_w) and a velocity inlet
    (normal u_w, uniform or per link) are the same condition.

\*---------------------------------------------------------------------------*/
#include "BoundaryCondition.H"

namespace rbc
{
namespace lbm
{

class velocityBounceBack : public BoundaryCondition
{
public:

    using BoundaryCondition::BoundaryCondition;

    std::string type() const override { return "velocityBounceBack"; }

    int priority() const override { return 0; }

    void fill(Block& b, const std::array<double, 3>&) const override
    {
        using L = D3Q19;
        const std::size_t nn = b.nNodes();
        double* f = b.f();
        const long n = long(links_.size());
        #pragma omp parallel for schedule(static)
        for (long m = 0; m < n; ++m)
        {
            const BoundaryLink& l = links_[m];
            const int q = l.q;
            const std::size_t y = l.node + b.offset(q);
            const double eu =
                L::cx[q]*l.value[0] + L::cy[q]*l.value[1] + L::cz[q]*l.value[2];
            f[L::opp[q]*nn + y] = f[q*nn + l.node] - 6.0*L::w[q]*eu;
        }
    }
};

} // End namespace lbm
} // End namespace rbc

RBC_LBM_REGISTER_BOUNDARY(velocityBounceBack, "velocityBounceBack")
