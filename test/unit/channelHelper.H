// Test helper: a lattice channel, periodic in x and z, with bounce-back
// walls in the ghost layer below and above y (halfway walls at y = -0.5
// and n_y - 0.5), TRT with tau 0.8, the fluid at rest or moving with u0
#ifndef rbcTest_channelHelper_H
#define rbcTest_channelHelper_H

#include "LbmSolver.H"

#include <array>
#include <memory>

namespace rbcTest
{

inline std::unique_ptr<rbc::lbm::LbmSolver> channel
(
    rbc::lbm::Lattice& lat,
    const std::array<double, 3>& u0 = {0, 0, 0}
)
{
    namespace lbm = rbc::lbm;
    const auto n = lat.n();
    lat.setAllFluid();
    auto s = std::make_unique<lbm::LbmSolver>
    (
        lat, lbm::CollisionModel::New("TRT", {{"tau", 0.8}})
    );
    const int wall = s->addBoundary(lbm::BoundaryCondition::New("bounceBack", "walls"));
    for (int k = -1; k <= n[2]; ++k)
    for (int i = -1; i <= n[0]; ++i)
    for (int j : {-1, n[1]})
    {
        lat.setFlag(i, j, k, lbm::SOLID);
        lat.setBoundaryId(i, j, k, wall);
    }
    lat.finaliseGeometry();
    lat.initialise(1.0, u0);
    s->buildLinks();
    return s;
}

} // End namespace rbcTest

#endif
