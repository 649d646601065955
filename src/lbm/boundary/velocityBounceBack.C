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
        buildCopies
        (
            b,
            [](const BoundaryLink& l)
            {
                const int q = l.q;
                const double eu =
                    L::cx[q]*l.value[0] + L::cy[q]*l.value[1]
                  + L::cz[q]*l.value[2];
                return -6.0*L::w[q]*eu;
            }
        );
        fillCopies(b);
    }
};

} // End namespace lbm
} // End namespace rbc

RBC_LBM_REGISTER_BOUNDARY(velocityBounceBack, "velocityBounceBack")
