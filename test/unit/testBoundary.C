// Boundary conditions: conservation by bounce-back walls, link building,
// moving-wall momentum, steady mass balance of inlet and outlet.
#include "Lattice.H"
#include "LbmSolver.H"

#include <gtest/gtest.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include <cmath>
#include <algorithm>
#include <random>
#include <string>

using namespace rbc::lbm;

namespace
{

// Box of n^3 fluid nodes enclosed by one wall patch in the ghost layer
void closedBox(Lattice& lat, int wallId)
{
    const auto n = lat.n();
    for (int k = -1; k <= n[2]; ++k)
    for (int j = -1; j <= n[1]; ++j)
    for (int i = -1; i <= n[0]; ++i)
    {
        const bool inside =
            i >= 0 && j >= 0 && k >= 0 && i < n[0] && j < n[1] && k < n[2];
        lat.setFlag(i, j, k, inside ? FLUID : SOLID);
        if (!inside) lat.setBoundaryId(i, j, k, wallId);
    }
    lat.finaliseGeometry();
}

}

TEST(Boundary, BounceBackConservesMass)
{
    // Closed box, random initial state, with and without a body force:
    // mass is conserved to rounding for any number of steps
    for (const char* model : {"BGK", "TRT"})
    {
        Lattice lat({7, 6, 5});
        LbmSolver s(lat, CollisionModel::New(model, {{"tau", 0.6}}));
        const int wall = s.addBoundary(BoundaryCondition::New("bounceBack", "walls"));
        closedBox(lat, wall);
        lat.initialise(1.0, {0, 0, 0});
        std::mt19937 gen(1);
        std::uniform_real_distribution<double> d(-1e-3, 1e-3);
        Block& B = lat.blocks()[0];
        const auto f = B.populations<double>();
        for (int q = 0; q < D3Q19::Q; ++q)
            for (std::size_t m = 0; m < B.nNodes(); ++m)
                f.set(q, m, f(q, m) + 0.02*d(gen));
        EXPECT_GT(s.buildLinks(), 0u);
        s.setBodyForce({1e-5, 0, -1e-5});
        const double m0 = lat.totalMass();
        for (int n = 0; n < 500; ++n) s.step();
        EXPECT_NEAR(lat.totalMass()/m0, 1.0, 1e-13) << model;
        const auto h = s.checkHealth();
        EXPECT_TRUE(h.ok) << h.reason;
    }
}

TEST(Boundary, WallAtRestHoldsFluidAtRest)
{
    // A closed box at rest stays at rest exactly (no spurious currents)
    Lattice lat({5, 5, 5});
    LbmSolver s(lat, CollisionModel::New("TRT", {{"tau", 0.9}}));
    closedBox(lat, s.addBoundary(BoundaryCondition::New("bounceBack", "walls")));
    lat.initialise(1.0, {0, 0, 0});
    s.buildLinks();
    for (int n = 0; n < 100; ++n) s.step();
    double rho;
    std::array<double, 3> u;
    for (int k = 0; k < 5; ++k)
        for (int i = 0; i < 5; ++i)
        {
            s.moments(i, 2, k, rho, u);
            EXPECT_NEAR(rho, 1.0, 1e-14);
            EXPECT_NEAR(std::abs(u[0]) + std::abs(u[1]) + std::abs(u[2]), 0, 1e-15);
        }
}

TEST(Boundary, MovingLidDrivesFlowAndLinksAreComplete)
{
    // Lid-driven box: all links assigned (corner nodes resolved by
    // priority: the moving lid owns its edges), the fluid next to the lid
    // moves with it, and the lid feels a drag opposing its motion.
    const int n = 8;
    Lattice lat({n, n, n});
    LbmSolver s(lat, CollisionModel::New("TRT", {{"tau", 0.8}}));
    const int wall = s.addBoundary(BoundaryCondition::New("bounceBack", "walls"));
    const int lid = s.addBoundary(BoundaryCondition::New("velocityBounceBack", "lid"));
    s.boundary(lid).setUniformValue({0.05, 0, 0});
    for (int k = -1; k <= n; ++k)
    for (int j = -1; j <= n; ++j)
    for (int i = -1; i <= n; ++i)
    {
        const bool inside = i >= 0 && j >= 0 && k >= 0 && i < n && j < n && k < n;
        lat.setFlag(i, j, k, inside ? FLUID : SOLID);
        // face ghosts only: edges and corners left unassigned on purpose
        const int nOut = (i < 0 || i >= n) + (j < 0 || j >= n) + (k < 0 || k >= n);
        if (nOut == 1) lat.setBoundaryId(i, j, k, (j == n) ? lid : wall);
    }
    lat.finaliseGeometry();
    lat.initialise(1.0, {0, 0, 0});
    const std::size_t nLinks = s.buildLinks();
    EXPECT_EQ(nLinks, s.boundary(wall).links().size() + s.boundary(lid).links().size());
    // Every upward link of the top layer belongs to the lid, diagonal
    // ones into its edges included (n^2 nodes, 5 upward links each)
    for (const auto& l : s.boundary(lid).links())
    {
        EXPECT_EQ(D3Q19::cy[l.q], 1);
    }
    EXPECT_EQ(s.boundary(lid).links().size(), std::size_t(5*n*n));
    std::vector<std::array<double, 3>> F;
    for (int t = 0; t < 3000; ++t) F = s.stepWithForces();
    double rho;
    std::array<double, 3> u;
    s.moments(n/2, n - 1, n/2, rho, u);
    EXPECT_GT(u[0], 0.02);     // node half a spacing below the lid
    EXPECT_LT(u[0], 0.05);
    EXPECT_LT(F[lid][0], 0);   // drag on the lid opposes its motion
    // Steady state: the walls take the lid's momentum (force balance, 1%)
    EXPECT_NEAR(F[lid][0] + F[wall][0], 0, 0.01*std::abs(F[lid][0]));
}

TEST(Boundary, CouetteFlowIsLinear)
{
    // Plane Couette flow, periodic in x and z: a wall at rest below y = 0
    // and one moving at U above y = ny, both halfway between nodes. The
    // steady profile u(y) = U (j + 1/2)/ny is a solution of the lattice
    // equations with bounce-back for any tau (linear: no second-order
    // error), so the nodes hold it to round-off (1e-10 of U after the
    // decay of the start, e^-t/T with T = ny^2/(pi^2 nu), some 26 T);
    // the shear stress on the moving wall is nu U/ny (force per node of
    // area, 1e-8 relative). TRT and BGK at two relaxation times.
    const int ny = 12;
    const double U = 0.02;
    for (const auto& [model, tau] :
         {std::pair<const char*, double>{"TRT", 0.8}, {"BGK", 1.7}})
    {
        Lattice lat({2, ny, 2}, {true, false, true});
        LbmSolver s(lat, CollisionModel::New(model, {{"tau", tau}}));
        const int wall = s.addBoundary(BoundaryCondition::New("bounceBack", "bottom"));
        const int top = s.addBoundary(BoundaryCondition::New("velocityBounceBack", "top"));
        s.boundary(top).setUniformValue({U, 0, 0});
        for (int k = -1; k <= 2; ++k)
        for (int j = -1; j <= ny; ++j)
        for (int i = -1; i <= 2; ++i)
        {
            const bool fluid = j >= 0 && j < ny;
            lat.setFlag(i, j, k, fluid ? FLUID : SOLID);
            if (!fluid) lat.setBoundaryId(i, j, k, j < 0 ? wall : top);
        }
        lat.finaliseGeometry();
        lat.initialise(1.0, {0, 0, 0});
        s.buildLinks();
        const double nu = (tau - 0.5)/3;
        const int steps = int(26*ny*ny/(M_PI*M_PI*nu)) + 1;
        std::vector<std::array<double, 3>> F;
        for (int t = 0; t < steps; ++t) F = s.stepWithForces();
        double err = 0;
        for (int j = 0; j < ny; ++j)
        {
            double rho;
            std::array<double, 3> u;
            s.moments(1, j, 1, rho, u);
            err = std::max(err, std::abs(u[0] - U*(j + 0.5)/ny));
            EXPECT_NEAR(u[1], 0, 1e-12);
        }
        EXPECT_LT(err, 1e-10*U) << model;
        // 4 nodes of the top layer, each one spacing square
        const double stress = -F[top][0]/4;
        EXPECT_NEAR(stress/(nu*U/ny), 1, 1e-8) << model;
        std::printf("%s tau %.2f: Couette profile error %.2e of U, wall stress %.10f of nu U/ny\n",
                    model, tau, err/U, stress/(nu*U/ny));
    }
}

TEST(Boundary, WallForceIsGaugePressure)
{
    // Fluid at rest at density 1 + d in a closed box: the momentum exchange
    // on the top face (an open patch: the other walls are another patch)
    // is the gauge pressure d/3 times its area n^2, along +y, to rounding.
    // The closed box as a whole feels nothing.
    const int n = 6;
    const double d = 0.01;
    Lattice lat({n, n, n});
    LbmSolver s(lat, CollisionModel::New("TRT", {{"tau", 0.9}}));
    const int wall = s.addBoundary(BoundaryCondition::New("bounceBack", "walls"));
    const int top = s.addBoundary(BoundaryCondition::New("bounceBack", "top"));
    for (int k = -1; k <= n; ++k)
    for (int j = -1; j <= n; ++j)
    for (int i = -1; i <= n; ++i)
    {
        const bool inside = i >= 0 && j >= 0 && k >= 0 && i < n && j < n && k < n;
        lat.setFlag(i, j, k, inside ? FLUID : SOLID);
        if (!inside) lat.setBoundaryId(i, j, k, j == n ? top : wall);
    }
    lat.finaliseGeometry();
    lat.initialise(1.0 + d, {0, 0, 0});
    s.buildLinks();
    const auto F = s.stepWithForces();
    EXPECT_NEAR(F[top][1], d/3*n*n, 1e-13);
    EXPECT_NEAR(F[top][0], 0, 1e-13);
    EXPECT_NEAR(F[top][2], 0, 1e-13);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(F[top][a] + F[wall][a], 0, 1e-13);
}

TEST(Boundary, WallForceBalancesBodyForce)
{
    // Duct periodic along x, driven by a body force density g: in the
    // steady state the walls take exactly what the force puts in,
    // sum F_wall = g N_fluid (1e-6: the residual transient after 4000
    // steps, about 10 viscous times of the 8-node duct at tau 1)
    const int nx = 3, n = 8;
    const double g = 1e-6;
    for (const char* model : {"BGK", "TRT"})
    {
        Lattice lat({nx, n, n}, {true, false, false});
        LbmSolver s(lat, CollisionModel::New(model, {{"tau", 1.0}}));
        const int wall = s.addBoundary(BoundaryCondition::New("bounceBack", "walls"));
        for (int k = -1; k <= n; ++k)
        for (int j = -1; j <= n; ++j)
        for (int i = 0; i < nx; ++i)
        {
            const bool inside = j >= 0 && k >= 0 && j < n && k < n;
            lat.setFlag(i, j, k, inside ? FLUID : SOLID);
            if (!inside) lat.setBoundaryId(i, j, k, wall);
        }
        lat.finaliseGeometry();
        lat.initialise(1.0, {0, 0, 0});
        s.buildLinks();
        s.setBodyForce({g, 0, 0});
        for (int t = 0; t < 4000; ++t) s.step();
        const auto F = s.stepWithForces();
        const double input = g*nx*n*n;
        EXPECT_NEAR(F[wall][0], input, 1e-6*input) << model;
        // across: zero to the rounding of ~10^3 link terms of order 0.1
        EXPECT_NEAR(F[wall][1], 0, 1e-13) << model;
        EXPECT_NEAR(F[wall][2], 0, 1e-13) << model;
    }
}

TEST(Boundary, MissingBoundaryIsAnError)
{
    Lattice lat({4, 4, 4});
    LbmSolver s(lat, CollisionModel::New("BGK", {{"tau", 0.8}}));
    lat.setAllFluid();
    lat.finaliseGeometry();
    EXPECT_THROW(s.buildLinks(), std::runtime_error);
    EXPECT_THROW(BoundaryCondition::New("slip", "top"), std::invalid_argument);
}

TEST(Boundary, InletOutletMassBalance)
{
    // Duct with velocity inlet (x = 0) and pressure outlet (x = L): in the
    // steady state the mass flux through every cross section equals the
    // inlet's, to 1e-6 of it. The run stops once the mid-section flux
    // changes by less than 1e-9 of itself in 500 steps, far below that, and
    // must get there within 40000 steps (a flow still developing would
    // leave the sections' fluxes apart by more than the tolerance).
    const int nx = 24, ny = 8, nz = 8;
    Lattice lat({nx, ny, nz});
    LbmSolver s(lat, CollisionModel::New("TRT", {{"tau", 0.8}}));
    const int wall = s.addBoundary(BoundaryCondition::New("bounceBack", "walls"));
    const int in = s.addBoundary(BoundaryCondition::New("velocityBounceBack", "inlet"));
    const int out = s.addBoundary(BoundaryCondition::New("pressureAntiBounceBack", "outlet"));
    const double U = 0.01;
    s.boundary(in).setUniformValue({U, 0, 0});
    s.boundary(out).setUniformValue({1.0, 0, 0});
    for (int k = -1; k <= nz; ++k)
    for (int j = -1; j <= ny; ++j)
    for (int i = -1; i <= nx; ++i)
    {
        const bool inside = i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz;
        lat.setFlag(i, j, k, inside ? FLUID : SOLID);
        if (inside) continue;
        // face ghosts carry their patch; edges are resolved by priority
        const bool endX = i < 0 || i >= nx;
        const bool side = j < 0 || j >= ny || k < 0 || k >= nz;
        if (endX && side) continue;
        lat.setBoundaryId(i, j, k, side ? wall : (i < 0 ? in : out));
    }
    lat.finaliseGeometry();
    lat.initialise(1.0, {0, 0, 0});
    s.buildLinks();

    auto flux = [&](int i)
    {
        double q = 0, rho;
        std::array<double, 3> u;
        for (int k = 0; k < nz; ++k)
            for (int j = 0; j < ny; ++j)
            {
                s.moments(i, j, k, rho, u);
                q += rho*u[0];
            }
        return q;
    };
    double prev = 0;
    bool steady = false;
    for (int t = 0; t < 40000 && !steady; ++t)
    {
        s.step();
        if (t % 500 == 0)
        {
            const double q = flux(nx/2);
            steady = std::abs(q - prev) < 1e-9*std::abs(q);
            prev = q;
        }
    }
    EXPECT_TRUE(steady) << "no steady state within 40000 steps";
    const double qIn = U*ny*nz;
    for (int i : {0, nx/2, nx - 1})
    {
        EXPECT_NEAR(flux(i)/qIn, 1.0, 1e-6) << "section " << i;
    }
}

TEST(Boundary, DevelopedOutflowIsUndisturbed)
{
    // Plane channel (periodic in z) fed with the developed parabola: with
    // the non-equilibrium-extrapolation outlet the profile at the last node
    // equals the one mid-channel (1e-3) and the pressure falls linearly to
    // p_b = 0 at the outlet face (the last node holds half a gradient step,
    // 2%). Anti-bounce-back, for comparison, disturbs the last nodes by a
    // few percent (printed).
    for (const char* outlet : {"pressureNonEquilibrium", "pressureAntiBounceBack"})
    {
        const int nx = 48, ny = 16;
        Lattice lat({nx, ny, 1}, {false, false, true});
        LbmSolver s(lat, CollisionModel::New("TRT", {{"tau", 0.95}}));
        const int wall = s.addBoundary(BoundaryCondition::New("bounceBack", "walls"));
        const int in = s.addBoundary(BoundaryCondition::New("velocityBounceBack", "inlet"));
        const int out = s.addBoundary(BoundaryCondition::New(outlet, "outlet"));
        s.boundary(out).setUniformValue({1.0, 0, 0});
        const double U = 1e-3;
        for (int k = -1; k <= 1; ++k)
        for (int j = -1; j <= ny; ++j)
        for (int i = -1; i <= nx; ++i)
        {
            const bool inside = i >= 0 && j >= 0 && i < nx && j < ny;
            lat.setFlag(i, j, k, inside && k == 0 ? FLUID : SOLID);
            if (inside) continue;
            const bool endX = i < 0 || i >= nx, side = j < 0 || j >= ny;
            if (endX && side) continue;
            const int id = side ? wall : (i < 0 ? in : out);
            lat.setBoundaryId(i, j, k, id);
            if (id == in)
            {
                const double y = j + 0.5;
                s.boundary(in).setGhostValue
                (
                    lat.blocks()[0].index(i, j, k),
                    {1.5*U*4*y*(ny - y)/(ny*ny), 0, 0}
                );
            }
        }
        lat.finaliseGeometry();
        lat.initialise(1.0, {0, 0, 0});
        s.buildLinks();
        for (int t = 0; t < 20000; ++t) s.step();

        double maxDev = 0, rho;
        std::array<double, 3> u, um;
        for (int j = 0; j < ny; ++j)
        {
            s.moments(nx - 1, j, 0, rho, u);
            s.moments(nx/2, j, 0, rho, um);
            maxDev = std::max(maxDev, std::abs(u[0] - um[0])/(1.5*U));
        }
        double r1, r2, rL;
        s.moments(nx/2 - 6, ny/2, 0, r1, u);
        s.moments(nx/2 + 6, ny/2, 0, r2, u);
        s.moments(nx - 1, ny/2, 0, rL, u);
        const double grad = (r1 - r2)/3.0/12.0;      // dp/dx per node
        const double pLast = (rL - 1.0)/3.0;         // expected grad/2
        std::printf("%s: outlet profile deviation %.3e, last-node p %.4e vs %.4e\n",
                    outlet, maxDev, pLast, 0.5*grad);
        // the flow arrived: mid-channel, the inlet's parabola (1.5 U at the
        // centre line, y = 8.5 here), within 1% (20000 steps are some 12
        // diffusion times across the channel, and TRT's magic 3/16 holds
        // the parabola exactly)
        {
            const double y = ny/2 + 0.5;
            s.moments(nx/2, ny/2, 0, rho, um);
            EXPECT_NEAR(um[0], 1.5*U*4*y*(ny - y)/(ny*ny), 0.01*1.5*U) << outlet;
        }
        if (std::string(outlet) == "pressureNonEquilibrium")
        {
            EXPECT_LT(maxDev, 1e-3);
            EXPECT_NEAR(pLast, 0.5*grad, 0.02*grad);
        }
    }
}

namespace
{

// A developing channel with every boundary kind (velocity inlet, the
// given pressure outlet, bounce-back walls), periodic in z (two nodes
// deep), a body force and a per-node force: the velocity and density of
// every node after `steps` steps. rows 0: the per-node force everywhere;
// 1: only in the rows j = 1, 2, every row marked as forced; 2: the same,
// only those rows marked (Block::forceRows); 3: everywhere, only those
// rows marked. nz: the depth (nodes)
std::vector<double> channelState
(
    Storage st, Scheme sc, const char* outlet, int steps, int rows = 0,
    int nz = 2, Arithmetic ar = Arithmetic::Double
)
{
    const int nx = 20, ny = 7;
    Lattice lat({nx, ny, nz}, {false, false, true}, st, sc);
    lat.setArithmetic(ar);
    LbmSolver s(lat, CollisionModel::New("TRT", {{"tau", 0.7}}));
    const int wall = s.addBoundary(BoundaryCondition::New("bounceBack", "walls"));
    const int in = s.addBoundary(BoundaryCondition::New("velocityBounceBack", "inlet"));
    const int out = s.addBoundary(BoundaryCondition::New(outlet, "outlet"));
    s.boundary(in).setUniformValue({2e-3, 1e-4, 0});
    s.boundary(out).setUniformValue({1.0, 0, 0});
    for (int k = -1; k <= nz; ++k)
    for (int j = -1; j <= ny; ++j)
    for (int i = -1; i <= nx; ++i)
    {
        const bool inside = i >= 0 && j >= 0 && i < nx && j < ny;
        const bool kIn = k >= 0 && k < nz;
        // a one-node post inside: a solid node surrounded by fluid
        const bool post = i == 8 && j == 3;
        lat.setFlag(i, j, k, inside && kIn && !post ? FLUID : SOLID);
        if (inside && !post) continue;
        const bool endX = i < 0 || i >= nx, side = j < 0 || j >= ny;
        if (endX && side) continue;
        lat.setBoundaryId(i, j, k, side || post ? wall : (i < 0 ? in : out));
    }
    lat.finaliseGeometry();
    lat.initialise(1.0, {0, 0, 0});
    s.buildLinks();
    s.setBodyForce({1e-7, 0, 0});
    Block& B = lat.blocks()[0];
    B.enableForce();
    for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
    {
        const bool forced = rows == 0 || rows == 3 || j == 1 || j == 2;
        if (rows >= 2) B.forceRows()[std::size_t(k*ny + j)] = j == 1 || j == 2;
        if (!forced) continue;
        for (int i = 0; i < nx; ++i)
        {
            B.force()[B.index(i, j, k)] = 1e-7*std::sin(0.3*i + j);
            B.force()[B.nNodes() + B.index(i, j, k)] = 1e-7*std::cos(0.2*j + k);
        }
    }
    for (int t = 0; t < steps; ++t) s.step();
    s.prepareStep();    // the streamed moments read the halo and ghosts
    std::vector<double> r;
    for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
    {
        if (lat.flag(i, j, k) != FLUID) continue;
        double rho, rs;
        std::array<double, 3> u, m;
        s.moments(i, j, k, rho, u);
        s.streamedMoments(B.index(i, j, k), rs, m);
        r.insert(r.end(), {rho, u[0], u[1], u[2], rs, m[0], m[1], m[2]});
    }
    r.push_back(lat.totalMass());
    return r;
}

}

// "To the last bit" holds on the AVX-512 builds this project is measured
// on, where every node of a row goes through the same vector code. On
// other builds the row ends of A-B take the portable loop, and GCC may
// contract a*b + c into fused multiply-adds differently in each inlined
// copy of the collision, so the variants agree to rounding there (seen:
// 2e-16 in rho after 301 steps, AVX2)
#if defined(__AVX512F__)
constexpr double sameBits = 0.0;
#else
constexpr double sameBits = 1e-13;
#endif

TEST(Boundary, AAPatternEqualsAB)
{
    // The AA pattern (one copy, in place) is the same algorithm as the
    // two-copy pull: every population meets the same arithmetic in the
    // same order, so the states agree to the last bit, after an even and
    // after an odd number of steps (the two layouts of the AA slots), in
    // double and in single storage, with both pressure outlets; the
    // post-collision and the streamed moments are compared.
    for (const Storage st : {Storage::Double, Storage::Single})
    for (const char* outlet : {"pressureNonEquilibrium", "pressureAntiBounceBack"})
    for (const int steps : {600, 601})
    {
        const auto ab = channelState(st, Scheme::AB, outlet, steps);
        const auto aa = channelState(st, Scheme::AA, outlet, steps);
        ASSERT_EQ(ab.size(), aa.size());
        double d = 0;
        for (std::size_t m = 0; m < ab.size(); ++m)
        {
            d = std::max(d, std::abs(ab[m] - aa[m]));
        }
        EXPECT_LE(d, sameBits)
            << outlet << (st == Storage::Single ? " single" : " double")
            << " after " << steps << " steps";
        EXPECT_GT(std::abs(ab[1]), 1e-4);   // the flow is going
    }
}

TEST(Boundary, SameStateOnOneAndTwoThreads)
{
    // Every node's update, every fill and every copy is the same
    // arithmetic whichever thread does it, so the channel (128 deep: 17920
    // nodes, enough for the kernel's and the wall copies' parallel
    // regions) ends in the same state to the last bit on one thread,
    // where the regions are left out (parallelRegion.H), and on two
    for (const Storage st : {Storage::Double, Storage::Single})
    for (const Scheme sc : {Scheme::AB, Scheme::AA})
    for (const char* outlet : {"pressureNonEquilibrium", "pressureAntiBounceBack"})
    {
        std::vector<double> state[2];
        for (const int threads : {1, 2})
        {
            #ifdef _OPENMP
            omp_set_num_threads(threads);
            #endif
            state[threads - 1] = channelState(st, sc, outlet, 41, 0, 128);
        }
        #ifdef _OPENMP
        omp_set_num_threads(1);
        #endif
        ASSERT_EQ(state[0].size(), state[1].size());
        EXPECT_GT(std::abs(state[0][1]), 1e-4);   // the flow is going
        std::size_t differ = 0;
        for (std::size_t m = 0; m < state[0].size(); ++m)
        {
            differ += state[0][m] != state[1][m];
        }
        EXPECT_EQ(differ, 0u)
            << outlet << (st == Storage::Single ? " single" : " double")
            << (sc == Scheme::AA ? " AA" : " AB");
    }
}

TEST(Boundary, WideCopyIndicesAsNarrow)
{
    // The bounce-back copies index the populations in 32 bits where the
    // block allows, in 64 bits beyond (some 226 million nodes): both give
    // the same state to the last bit (walls, a velocity inlet with adds,
    // AA and A-B). A lattice large enough for the 64-bit path does not fit
    // here: the limit is lowered instead.
    for (const Scheme sc : {Scheme::AB, Scheme::AA})
    {
        const auto narrow = channelState(Storage::Double, sc, "pressureNonEquilibrium", 301);
        const std::size_t limit = BoundaryCondition::narrowIndexLimit;
        BoundaryCondition::narrowIndexLimit = 0;
        const auto wide = channelState(Storage::Double, sc, "pressureNonEquilibrium", 301);
        BoundaryCondition::narrowIndexLimit = limit;
        ASSERT_EQ(narrow.size(), wide.size());
        double d = 0;
        for (std::size_t m = 0; m < narrow.size(); ++m)
        {
            d = std::max(d, std::abs(narrow[m] - wide[m]));
        }
        EXPECT_EQ(d, 0.0);
        EXPECT_GT(std::abs(narrow[1]), 1e-4);   // the flow is going
    }
}

TEST(Boundary, CopyRunsAsOneByOne)
{
    // The bounce-back copies of a wall's links that are consecutive in
    // both indices run as runs (BoundaryCondition::minCopyRun): the same
    // state to the last bit as every copy one by one (walls, a velocity
    // inlet with adds, AA and A-B, both storages), and the channel has
    // runs (its walls are 20 nodes long)
    for (const Storage st : {Storage::Double, Storage::Single})
    for (const Scheme sc : {Scheme::AB, Scheme::AA})
    {
        const auto runs = channelState(st, sc, "pressureNonEquilibrium", 301);
        const std::size_t minRun = BoundaryCondition::minCopyRun;
        BoundaryCondition::minCopyRun = std::size_t(-1);
        const auto single = channelState(st, sc, "pressureNonEquilibrium", 301);
        BoundaryCondition::minCopyRun = minRun;
        ASSERT_EQ(runs.size(), single.size());
        std::size_t differ = 0;
        for (std::size_t m = 0; m < runs.size(); ++m) differ += runs[m] != single[m];
        EXPECT_EQ(differ, 0u) << (sc == Scheme::AA ? "AA" : "AB");
        EXPECT_GT(std::abs(runs[1]), 1e-4);   // the flow is going
    }
    // (and a wall has runs: a closed box's links in runs of its side)
    Lattice lat({12, 12, 12});
    LbmSolver s(lat, CollisionModel::New("BGK", {{"tau", 0.8}}));
    const int wall = s.addBoundary(BoundaryCondition::New("bounceBack", "walls"));
    closedBox(lat, wall);
    lat.initialise(1.0, {0, 0, 0});
    s.buildLinks();
    s.step();
    EXPECT_GT(s.boundary(wall).copyRuns(), 0u);
}

TEST(Boundary, ForceFreeRowsAsForcedWithZeroForce)
{
    // A row marked as holding no per-node force runs the kernel without
    // it (body force only); with zero force there the result is the same
    // to the last bit as running it with the force, in both schemes and
    // storages. Marking a forced row as free changes the result (the
    // marks are read).
    for (const Storage st : {Storage::Double, Storage::Single})
    for (const Scheme sc : {Scheme::AB, Scheme::AA})
    {
        const auto all = channelState(st, sc, "pressureNonEquilibrium", 301, 1);
        const auto marked = channelState(st, sc, "pressureNonEquilibrium", 301, 2);
        ASSERT_EQ(all.size(), marked.size());
        double d = 0;
        for (std::size_t m = 0; m < all.size(); ++m)
        {
            d = std::max(d, std::abs(all[m] - marked[m]));
        }
        EXPECT_LE(d, sameBits);
    }
    // (and in single arithmetic, whose uniform force terms are formed in
    // float as the forced rows form them)
    {
        const auto all = channelState(Storage::Single, Scheme::AA, "pressureNonEquilibrium", 301, 1, 2, Arithmetic::Single);
        const auto marked = channelState(Storage::Single, Scheme::AA, "pressureNonEquilibrium", 301, 2, 2, Arithmetic::Single);
        double d = 0;
        for (std::size_t m = 0; m < all.size(); ++m) d = std::max(d, std::abs(all[m] - marked[m]));
        EXPECT_LE(d, sameBits);
    }
    {
        const auto full = channelState(Storage::Double, Scheme::AA, "pressureNonEquilibrium", 301, 0);
        const auto part = channelState(Storage::Double, Scheme::AA, "pressureNonEquilibrium", 301, 3);
        double d = 0;
        for (std::size_t m = 0; m < full.size(); ++m) d = std::max(d, std::abs(full[m] - part[m]));
        EXPECT_GT(d, 1e3*sameBits);
    }
}


TEST(Boundary, PressureFillFromKernelSumsAsFromPopulations)
{
    // With AA the kernel sums the populations it stores at the sources of
    // the pressure fills (Block::addMomentTap), and the fill takes those
    // sums instead of reading the 19 cache lines of each source: the
    // same sums in the same order, so the same state to the last bit as
    // with the fill reading, after even and odd step counts, in both
    // storages
    for (const Storage st : {Storage::Double, Storage::Single})
    for (const int steps : {300, 301})
    {
        const auto summed = channelState(st, Scheme::AA, "pressureNonEquilibrium", steps);
        Block::recordTaps = false;
        const auto read = channelState(st, Scheme::AA, "pressureNonEquilibrium", steps);
        Block::recordTaps = true;
        ASSERT_EQ(summed.size(), read.size());
        double d = 0;
        for (std::size_t m = 0; m < summed.size(); ++m)
        {
            d = std::max(d, std::abs(summed[m] - read[m]));
        }
        EXPECT_EQ(d, 0.0)
            << (st == Storage::Single ? "single" : "double") << " after " << steps;
    }

    // The sums are used only when they are those of the populations now:
    // after an AA sweep, not after A-B (streamed stores are not read
    // back), not after the populations were set again
    for (const Scheme sc : {Scheme::AA, Scheme::AB})
    {
        Lattice lat({8, 4, 2}, {false, true, true}, Storage::Double, sc);
        LbmSolver s(lat, CollisionModel::New("TRT", {{"tau", 0.8}}));
        const int in = s.addBoundary(BoundaryCondition::New("pressureNonEquilibrium", "in"));
        const int out = s.addBoundary(BoundaryCondition::New("pressureNonEquilibrium", "out"));
        s.boundary(in).setUniformValue({1.001, 0, 0});
        s.boundary(out).setUniformValue({1.0, 0, 0});
        for (int k = -1; k <= 2; ++k)
        for (int j = -1; j <= 4; ++j)
        for (int i = -1; i <= 8; ++i)
        {
            const bool inside = i >= 0 && i < 8;
            lat.setFlag(i, j, k, inside ? FLUID : SOLID);
            if (!inside) lat.setBoundaryId(i, j, k, i < 0 ? in : out);
        }
        lat.finaliseGeometry();
        lat.initialise(1.0, {0, 0, 0});
        s.buildLinks();
        Block& B = lat.blocks()[0];
        s.step();
        s.step();
        EXPECT_EQ(B.tapsFresh(), sc == Scheme::AA);
        lat.initialise(1.0, {0, 0, 0});
        EXPECT_FALSE(B.tapsFresh());
        s.step();
        s.step();
        EXPECT_EQ(B.tapsFresh(), sc == Scheme::AA);
        B.populations<double>();
        EXPECT_FALSE(B.tapsFresh());
    }
}


TEST(Boundary, SingleStorageFollowsDouble)
{
    // The same channel (every boundary kind, body and node forces) with
    // populations stored in double and in single: every boundary fill and
    // the kernel go through the storage. After 3000 steps the velocities
    // agree to 1e-5 of the inlet velocity (float keeps 7 digits of f - w,
    // of order u; the difference measured is printed, about 1e-7), and
    // the single run conserves the same mass to 1e-6.
    const auto d = channelState(Storage::Double, Scheme::AA, "pressureNonEquilibrium", 3000);
    const auto f = channelState(Storage::Single, Scheme::AA, "pressureNonEquilibrium", 3000);
    ASSERT_EQ(d.size(), f.size());
    const double U = 2e-3;
    double du = 0;
    for (std::size_t m = 0; m + 1 < d.size(); ++m)
    {
        if (m % 8 >= 1 && m % 8 <= 3) du = std::max(du, std::abs(f[m] - d[m]));
    }
    std::printf("single vs double storage: max |du| %.3e of the inlet velocity\n", du/U);
    EXPECT_LT(du, 1e-5*U);
    EXPECT_NEAR(f.back()/d.back(), 1.0, 1e-6);
    EXPECT_GT(std::abs(d[1]), 1e-4);    // the flow is going
}


TEST(Boundary, SingleArithmeticFollowsDouble)
{
    // The channel of SingleStorageFollowsDouble with the collision in
    // float too (Arithmetic::Single): float arithmetic on the deviations
    // f - w rounds at the same relative 6e-8 as their storage, a few
    // times a step instead of once (measured 1.2e-6 of the inlet velocity,
    // 7 times single storage's 1.8e-7, both printed). Asserted: the
    // bounds of single storage, velocities to 1e-5 of the inlet velocity
    // and mass to 1e-6. Bad combinations are refused.
    const auto d = channelState(Storage::Double, Scheme::AA, "pressureNonEquilibrium", 3000);
    const auto f = channelState(Storage::Single, Scheme::AA, "pressureNonEquilibrium", 3000);
    const auto a = channelState(Storage::Single, Scheme::AA, "pressureNonEquilibrium", 3000, 0, 2, Arithmetic::Single);
    ASSERT_EQ(d.size(), a.size());
    const double U = 2e-3;
    double du = 0, dus = 0, dfa = 0;
    for (std::size_t m = 0; m + 1 < d.size(); ++m)
    {
        if (m % 8 >= 1 && m % 8 <= 3)
        {
            du = std::max(du, std::abs(a[m] - d[m]));
            dus = std::max(dus, std::abs(f[m] - d[m]));
            dfa = std::max(dfa, std::abs(a[m] - f[m]));
        }
    }
    std::printf
    (
        "single arithmetic vs double: max |du| %.3e of the inlet velocity"
        " (single storage, double arithmetic: %.3e; the two singles: %.3e)\n",
        du/U, dus/U, dfa/U
    );
    EXPECT_LT(du, 1e-5*U);
    EXPECT_GT(dfa, 0.0);    // the float kernel ran
    EXPECT_NEAR(a.back()/d.back(), 1.0, 1e-6);
    EXPECT_GT(std::abs(a[1]), 1e-4);

    Lattice dbl({4, 4, 4}, {true, true, true}, Storage::Double, Scheme::AA);
    EXPECT_THROW(dbl.setArithmetic(Arithmetic::Single), std::invalid_argument);
    Lattice ab({4, 4, 4}, {true, true, true}, Storage::Single, Scheme::AB);
    EXPECT_THROW(ab.setArithmetic(Arithmetic::Single), std::invalid_argument);
    EXPECT_THROW(arithmeticFromName("half"), std::invalid_argument);
    EXPECT_EQ(arithmeticFromName("single"), Arithmetic::Single);
}
