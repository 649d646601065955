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
        buildCopies(b, [](const BoundaryLink&) { return 0.0; });
        fillCopies(b);
    }
};

} // End namespace lbm
} // End namespace rbc

RBC_LBM_REGISTER_BOUNDARY(bounceBack, "bounceBack")
