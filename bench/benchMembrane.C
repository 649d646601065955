// rbcBenchMembrane: cost of the immersed cells per membrane point and step.
//
//   rbcBenchMembrane [cells...]     (default 1 100 1000)
//   env: RBC_BENCH_REPS (default 5), RBC_BENCH_THREADS ("1 2")
//
// Red cells (Evans-Fung, 400 points, the five terms; m_ib set for a stable
// step) on a grid in a periodic lattice (AA scheme, double, as the solver
// runs by default) with a slow uniform flow. Per thread count and cell
// count, the median over the repetitions of the nanoseconds per point and
// step of:
//   forces       the five elastic terms (CellType::addElasticForces, in
//                batches of 8 cells as the solver computes them)
//   interpolate  the stencil and the fluid velocity at each point
//   spread       the drag reaction to the lattice (ImmersedSystem::spreadForces)
//   coupled      the whole point update (ImmersedSystem::advance: kick,
//                drift, stencils, forces, interpolation, implicit drag)
// and the fluid step of the same lattice for comparison (ns per point too;
// with the next step's halo exchange and boundary fills, LbmSolver::
// prepareStep, which advance needs done before it reads the velocities);
// the last three timed apart within whole coupled steps.
#include "Lattice.H"
#include "LbmSolver.H"
#include "ImmersedSystem.H"
#include "ibStencil.H"
#include "CellType.H"
#include "meshGenerators.H"

#include <omp.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

using namespace rbc;
#include "benchCommon.H"

using namespace rbcBench;

int main(int argc, char* argv[])
{
    std::vector<int> counts;
    for (int i = 1; i < argc; ++i) counts.push_back(std::atoi(argv[i]));
    if (counts.empty()) counts = {1, 100, 1000};
    const int reps = repetitions();
    const std::vector<int> threads = threadCounts();

    // Red cell of radius 3.91 lattice units (dx = 1 um), 400 points, the
    // seed's friction 1.17 pg/us in lattice units: with tau 1 and water
    // (nu = 1e-6 m^2/s) dt = 1/6 us, xi dt/(rho dx^3) = 0.195 (the solver
    // warns above 1: 1.17, taken as a lattice value, let a lone cell's
    // drag overshoot until it tore)
    const double xi = 1.17e-9*(1.0/6.0*1e-12/1e-6)/(1e3*1e-18);
    membrane::CellType rbcType("RBC", membrane::evansFung(3.91, 400), 1.0, xi);
    rbcType.addForce("stretching", {{"ks", 0.008}});
    rbcType.addForce("bending", {{"kb", 0.0016}});
    rbcType.addForce("localArea", {{"kal", 0.01}});
    rbcType.addForce("globalArea", {{"kag", 1.0}});
    rbcType.addForce("volume", {{"kv", 10.0}});
    const std::size_t np = rbcType.mesh().points().size();
    // stable explicit update: dt sqrt(kMax/m_ib) = 1/2
    rbcType.setMass(std::max(1.0, 4*rbcType.maxStiffness()));

    std::printf("# rbcBenchMembrane: reps %d, %zu points per cell\n", reps, np);
    for (const int nt : threads)
    {
        omp_set_num_threads(nt);
        for (const int nc : counts)
        {
            // cells on a grid 10 apart, in a periodic lattice
            const int side = int(std::ceil(std::cbrt(double(nc))));
            const int n = 10*side;
            // (the solver's default scheme, AA)
            lbm::Lattice lat({n, n, n}, {true, true, true}, lbm::Storage::Double, lbm::Scheme::AA);
            lbm::LbmSolver fluid(lat, lbm::CollisionModel::New("TRT", {{"tau", 1.0}}));
            lat.setAllFluid();
            lat.finaliseGeometry();
            lat.initialise(1.0, {0.001, 0, 0});
            fluid.buildLinks();
            coupling::ImmersedSystem sys(fluid);
            for (int c = 0; c < nc; ++c)
            {
                const int a = c % side, b = (c/side) % side, d = c/(side*side);
                const membrane::Vec3 centre(10*a + 5.0, 10*b + 5.0, 10*d + 5.0);
                membrane::Points x = rbcType.mesh().points();
                // slightly deformed, so that every term works
                for (std::size_t j = 0; j < x.size(); ++j)
                {
                    x[j] = centre + membrane::Vec3(1.05*x[j][0], 0.97*x[j][1], x[j][2]);
                }
                sys.addCell(rbcType, x, membrane::Vec3::Zero());
            }
            const double points = double(nc)*np;
            // (at least 5 steps a repetition: a single step of 1000 cells
            // is one cold pass over 150 MB, and its time scatters)
            const int steps = std::max(5, int(2e5/points));

            std::vector<double> tf, ti, ts, tc, tl, tk, tg;
            membrane::Points F(np);
            for (int r = 0; r < reps; ++r)
            {
                // (in batches of batchLanes cells, as ImmersedSystem::advance
                // computes them)
                const int lanes = membrane::batchLanes;
                const int nb = (nc + lanes - 1)/lanes;
                auto t0 = Clock::now();
                for (int t = 0; t < steps; ++t)
                {
                    #pragma omp parallel for schedule(dynamic)
                    for (int k = 0; k < nb; ++k)
                    {
                        thread_local std::vector<membrane::Points> Fs(lanes, F);
                        const membrane::Points* x[lanes];
                        membrane::Points* f[lanes];
                        const int c0 = k*lanes;
                        const int n = std::min(lanes, nc - c0);
                        for (int i = 0; i < n; ++i)
                        {
                            for (auto& p : Fs[std::size_t(i)]) p.setZero();
                            x[i] = &sys.cells()[std::size_t(c0 + i)].x;
                            f[i] = &Fs[std::size_t(i)];
                        }
                        rbcType.addElasticForces(x, f, n);
                    }
                }
                tf.push_back(1e9*seconds(t0, Clock::now())/(steps*points));

                fluid.prepareStep();
                double sink = 0;
                t0 = Clock::now();
                for (int t = 0; t < steps; ++t)
                {
                    #pragma omp parallel for schedule(dynamic) reduction(+:sink)
                    for (int c = 0; c < nc; ++c)
                    {
                        coupling::Stencil st;
                        for (const membrane::Vec3& X : sys.cells()[c].x)
                        {
                            coupling::ibStencil(lat, X, st);
                            sink += coupling::interpolate(fluid, st)[0];
                        }
                    }
                }
                ti.push_back(1e9*seconds(t0, Clock::now())/(steps*points));
                if (!std::isfinite(sink)) std::printf("# warning: not finite\n");

                // whole coupled steps (ImmersedSystem::step), each part
                // timed: the cells move with the fluid as in a run (timing
                // each part over many calls of its own would step the
                // fluid with a stale force and the cells in a frozen flow)
                // The clock (dependent adds, about 15 ms) right before and
                // right after these steps: their mean turns the update's
                // nanoseconds into the cycles the VM gave it
                const double clock0 = clockReference(50000000);
                double spread = 0, coupled = 0, lattice = 0;
                for (int t = 0; t < steps; ++t)
                {
                    const auto a = Clock::now();
                    sys.spreadForces();
                    const auto b = Clock::now();
                    fluid.step();
                    // (the halo exchange and boundary fills of the next
                    // step, which advance would otherwise start with:
                    // fluid work, with or without cells)
                    fluid.prepareStep();
                    const auto c = Clock::now();
                    sys.advance();
                    const auto d = Clock::now();
                    spread += seconds(a, b);
                    lattice += seconds(b, c);
                    coupled += seconds(c, d);
                }
                ts.push_back(1e9*spread/(steps*points));
                tc.push_back(1e9*coupled/(steps*points));
                tl.push_back(1e9*lattice/(steps*points));
                const double clock1 = clockReference(50000000);
                tk.push_back((ts.back() + tc.back())*0.5*(clock0 + clock1));
                tg.push_back(0.5*(clock0 + clock1));
            }
            std::printf
            (
                "membrane threads %d cells %d points %.0f lattice %d forcesNs %.1f"
                " interpolateNs %.1f spreadNs %.1f coupledNs %.1f fluidNsPerPoint %.1f"
                " clockGHz %.2f updateCycles %.0f updateClockGHz %.2f\n",
                nt, nc, points, n, median(tf), median(ti), median(ts), median(tc), median(tl),
                clockReference(), median(tk), median(tg)
            );
            std::fflush(stdout);
        }
    }
    return 0;
}
