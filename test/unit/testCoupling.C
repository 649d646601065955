// Fluid-object coupling (MODEL.md section 5): trilinear interpolation and
// spreading, momentum conservation, a cell carried by a uniform flow.
#include "ImmersedSystem.H"
#include "meshGenerators.H"
#include "cellHelpers.H"
#include "channelHelper.H"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace rbc;
using membrane::Vec3;
using membrane::Points;

namespace
{

std::unique_ptr<lbm::LbmSolver> periodicBox(lbm::Lattice& lat, double tau)
{
    lat.setAllFluid();
    lat.finaliseGeometry();
    lat.initialise(1.0, {0, 0, 0});
    return std::make_unique<lbm::LbmSolver>
    (
        lat, lbm::CollisionModel::New("TRT", {{"tau", tau}})
    );
}

//- Set the populations so that, streamed, node x holds the equilibrium
//  of u(x): f*_q(y) = feq_q(u(y + e_q)) (no force)
void setVelocityField
(
    lbm::Lattice& lat,
    const std::function<Vec3(int, int, int)>& u
)
{
    using L = lbm::D3Q19;
    lbm::Block& B = lat.blocks()[0];
    const auto n = lat.n();
    for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
    for (int i = 0; i < n[0]; ++i)
    {
        for (int q = 0; q < L::Q; ++q)
        {
            const Vec3 v = u(i + L::cx[q], j + L::cy[q], k + L::cz[q]);
            const double uu = v.squaredNorm();
            const double eu = L::cx[q]*v[0] + L::cy[q]*v[1] + L::cz[q]*v[2];
            B.populations<double>().set
            (
                q, B.index(i, j, k), L::w[q]*(1 + 3*eu + 4.5*eu*eu - 1.5*uu)
            );
        }
    }
}

Points placed(const membrane::TriMesh& m, const Vec3& c)
{
    Points x = m.points();
    for (Vec3& p : x) p += c;
    return x;
}

} // namespace


TEST(Coupling, interpolationExactForLinearField)
{
    lbm::Lattice lat({12, 10, 14}, {true, true, true});
    auto solver = periodicBox(lat, 0.8);
    const Vec3 u0(0.01, -0.02, 0.005);
    Eigen::Matrix3d A;
    A << 1e-3, 2e-4, -3e-4,
         -5e-4, 4e-4, 1e-4,
         2e-4, -1e-4, 6e-4;
    setVelocityField(lat, [&](int i, int j, int k)
    {
        return Vec3(u0 + A*Vec3(i, j, k));
    });
    coupling::ImmersedSystem sys(*solver);

    std::mt19937 gen(3);
    // stencils on nodes 1..n-2: their streamed populations come from
    // nodes 0..n-1, away from the periodic seam where the field jumps
    std::uniform_real_distribution<double> X(1, 9), Y(1, 7), Z(1, 11);
    double maxErr = 0;
    for (int s = 0; s < 200; ++s)
    {
        const Vec3 p(X(gen), Y(gen), Z(gen));
        const Vec3 u = sys.velocity(p);
        maxErr = std::max(maxErr, (u - (u0 + A*p)).norm());
    }
    std::cout << "max interpolation error, linear field: " << maxErr << '\n';
    // rounding of the moments of equilibrium populations: 1e-17 absolute
    EXPECT_LT(maxErr, 1e-15);
}


TEST(Coupling, spreadPlusInterpolationConserveMomentum)
{
    for (int threads : {1, 2})
    {
        #ifdef _OPENMP
        omp_set_num_threads(threads);
        #endif
        lbm::Lattice lat({20, 20, 20}, {true, true, true});
        auto solver = periodicBox(lat, 0.9);

        const membrane::TriMesh mesh = membrane::sphere(4, 300);
        membrane::CellType type("sphere", mesh, 0.05, 0.2);
        rbcTest::addFiveTerms(type, {0.01, 0.002, 0.01, 0.1, 0.02});

        coupling::ImmersedSystem sys(*solver);
        auto& cell = sys.addCell(type, placed(mesh, Vec3(9.3, 10.1, 8.7)),
                                 Vec3(0.02, -0.01, 0.015));
        // deform it and give the points different velocities
        std::mt19937 gen(5);
        std::uniform_real_distribution<double> U(-0.2, 0.2);
        for (std::size_t j = 0; j < cell.size(); ++j)
        {
            cell.x[j] += Vec3(U(gen), U(gen), U(gen));
            cell.v[j] += 0.05*Vec3(U(gen), U(gen), U(gen));
        }
        sys.refreshForces();

        const Vec3 P0 = sys.totalMomentum();
        const auto pf0 = lat.totalMomentum();
        double scale = 0;
        for (const Vec3& v : cell.v) scale += type.mass()*v.norm();
        double maxDev = 0;
        for (int t = 0; t < 300; ++t)
        {
            sys.step();
            maxDev = std::max(maxDev, (sys.totalMomentum() - P0).norm());
        }
        std::cout << threads << " thread(s): momentum drift "
                  << maxDev/scale << " of the points' sum |m v|; centroid "
                  << cell.centroid().transpose() << '\n';
        // 300 steps of sums over 8000 nodes: rounding 1e-13 relative
        EXPECT_LT(maxDev, 1e-11*scale);
        // the exchange happened: the fluid took most of the points'
        // momentum (sum m v - F_d/2 = P - P_fluid)
        const auto pf = lat.totalMomentum();
        const Vec3 dPf(pf[0] - pf0[0], pf[1] - pf0[1], pf[2] - pf0[2]);
        const Vec3 Ppts0 = P0 - Vec3(pf0[0], pf0[1], pf0[2]);
        EXPECT_GT(dPf.norm(), 0.5*Ppts0.norm());

        // (this lattice and cell are small enough to run on one thread
        // either way: sameCellsOnOneAndTwoThreads compares thread counts
        // where they do not)
        static Vec3 c1;
        if (threads == 1) c1 = cell.centroid();
        else EXPECT_EQ((cell.centroid() - c1).norm(), 0.0)
            << "result depends on the number of threads";
    }
}


TEST(Coupling, cellInUniformFlowMovesWithIt)
{
    lbm::Lattice lat({20, 20, 20}, {true, true, true});
    auto solver = periodicBox(lat, 1.5);
    const Vec3 U(0.02, 0.005, -0.01);
    lat.initialise(1.0, {U[0], U[1], U[2]});

    const membrane::TriMesh mesh = membrane::evansFung(3.91, 400);
    membrane::CellType type("rbc", mesh, 1.0, 0.05);
    rbcTest::addFiveTerms(type, {0.02, 0.004, 0.02, 0.2, 0.05});

    // explicit point update stable: dt sqrt(kMax/m) < 2
    ASSERT_LT(std::sqrt(type.maxStiffness()/type.mass()), 1.0);

    coupling::ImmersedSystem sys(*solver);
    auto& cell = sys.addCell(type, placed(mesh, Vec3(10, 10, 10)), Vec3::Zero());

    // Momentum is shared: the final common velocity is P / (M_fluid + M_pts)
    // with P the conserved momentum (ImmersedSystem.H)
    const double Mf = lat.totalMass();
    const double Mp = type.mass()*double(cell.size());
    const Vec3 Ufinal = sys.totalMomentum()/(Mf + Mp);
    const double V0 = cell.volume();
    for (int t = 0; t < 6000; ++t) sys.step();

    const Vec3 v = cell.meanVelocity();
    const Vec3 uc = sys.velocity(cell.centroid());
    std::cout << "cell velocity " << v.transpose() << ", expected "
              << Ufinal.transpose() << ", volume change "
              << cell.volume()/V0 - 1 << '\n';
    // the viscous modes of the box decay fast, (1/3)(2 pi/20)^2 6000 = 197
    // e-folds, and the slip in m/xi = 20 steps; the slowest coupled mode
    // (the cell's shape against the fluid inside it) takes about 1400
    // steps per e-fold, so 6000 steps leave about 1e-6 of U (measured
    // 0.86e-6): bound 3e-6
    EXPECT_LT((v - Ufinal).norm(), 3e-6*U.norm());
    EXPECT_LT((uc - Ufinal).norm(), 3e-6*U.norm());
    EXPECT_LT(std::abs(cell.volume()/V0 - 1), 1e-6);
}


TEST(Coupling, externalForcesAddTheirMomentum)
{
    // A total force on the cell adds exactly t F to the conserved
    // momentum; equal and opposite point forces add none and stretch it
    lbm::Lattice lat({20, 20, 20}, {true, true, true});
    auto solver = periodicBox(lat, 0.9);
    const membrane::TriMesh mesh = membrane::sphere(4, 300);
    membrane::CellType type("sphere", mesh, 0.5, 0.05);
    type.addForce("stretching", {{"ks", 0.01}});
    type.addForce("volume", {{"kv", 0.01}});
    coupling::ImmersedSystem sys(*solver);
    auto& cell = sys.addCell(type, placed(mesh, Vec3(10, 10, 10)), Vec3::Zero());

    const Vec3 F(2e-4, -1e-4, 5e-5);
    cell.cellForce = F;
    // two opposite caps of points, pulled apart along x
    std::vector<int> left, right;
    for (std::size_t j = 0; j < cell.size(); ++j)
    {
        const double x = mesh.points()[j][0];
        if (x < -3.5) left.push_back(int(j));
        if (x > 3.5) right.push_back(int(j));
    }
    ASSERT_FALSE(left.empty());
    ASSERT_FALSE(right.empty());
    cell.addPatchForce(left, Vec3(-1e-3, 0, 0));
    cell.addPatchForce(right, Vec3(1e-3, 0, 0));
    sys.refreshForces();

    auto extent = [&]()
    {
        double lo = 1e9, hi = -1e9;
        for (const Vec3& p : cell.x) { lo = std::min(lo, p[0]); hi = std::max(hi, p[0]); }
        return hi - lo;
    };
    const double d0 = extent();
    const Vec3 P0 = sys.totalMomentum();
    const int steps = 400;
    for (int t = 0; t < steps; ++t) sys.step();
    const Vec3 dP = sys.totalMomentum() - P0;
    std::cout << "momentum gained " << dP.transpose() << " for "
              << (steps*F).transpose() << "; extent " << d0 << " -> "
              << extent() << '\n';
    EXPECT_LT((dP - steps*F).norm(), 1e-12*steps*F.norm());
    EXPECT_GT(extent(), d0*1.001);
}


TEST(Coupling, nodeVelocityCacheMatchesInterpolation)
{
    // The coupled update takes each point's fluid velocity from a cache of
    // node velocities, collected once per step over runs of touched nodes
    // (ImmersedSystem::cacheNodeVelocities); the free interpolate() sums
    // each node's streamed populations afresh. Both are the same sums, so
    // they agree to rounding: for both schemes, on both parities of the
    // AA pattern, in a flow stirred by a cell thrown through the fluid,
    // on 1 and 2 threads (a lone cell in a block this small runs on one
    // either way). The velocity of point j in the update is
    // u_j = v_j + drag_j/xi (F_d = -xi (v - u)); bound 1e-12 of the
    // largest speed (rounding of sums of 19 values: about 1e-15)
    const membrane::TriMesh mesh = membrane::evansFung(3.91, 400);
    membrane::CellType type("rbc", mesh, 1.0, 0.05);
    rbcTest::addFiveTerms(type, {0.02, 0.004, 0.02, 0.2, 0.05});
    for (const lbm::Scheme scheme : {lbm::Scheme::AB, lbm::Scheme::AA})
    for (const int threads : {1, 2})
    {
        #ifdef _OPENMP
        omp_set_num_threads(threads);
        #endif
        lbm::Lattice lat({18, 16, 20}, {true, true, true}, lbm::Storage::Double, scheme);
        auto solver = periodicBox(lat, 0.8);
        coupling::ImmersedSystem sys(*solver);
        // across the periodic boundaries in x and z
        auto& cell = sys.addCell(type, placed(mesh, Vec3(16.5, 8.2, 18.7)), Vec3(0.02, -0.01, 0.015));
        const double xi = type.friction();
        for (int t = 0; t < 12; ++t)
        {
            sys.step();
            double umax = 0, err = 0;
            for (std::size_t j = 0; j < cell.size(); ++j)
            {
                const Vec3 uCache = cell.v[j] + cell.drag[j]/xi;
                const Vec3 u = sys.velocity(cell.x[j]);
                umax = std::max(umax, u.norm());
                err = std::max(err, (uCache - u).norm());
            }
            ASSERT_GT(umax, 1e-4);
            EXPECT_LT(err, 1e-12*umax)
                << (scheme == lbm::Scheme::AA ? "AA" : "AB") << ", "
                << threads << " thread(s), step " << t;
        }
    }
    #ifdef _OPENMP
    omp_set_num_threads(1);
    #endif
}


TEST(Coupling, forceDensityOnlyAtTheStencilsOfItsStep)
{
    // Each spread clears only the nodes the previous spread gave force to
    // (ImmersedSystem::spreadForces), not the whole lattice. A cell thrown
    // through the fluid crosses several nodes; a second cell is added
    // midway (its stencils are not yet in the runs of the last advance).
    // After every spread the force density must be the reaction to this
    // step's drag alone: zero at every node more than one node from every
    // point (per axis), and summing to -sum F_d (to 1e-12 relative; a
    // stale node left from an earlier step breaks both); and every node
    // with force in a row marked for the kernel (Block::forceRows)
    const membrane::TriMesh mesh = membrane::sphere(3, 200);
    membrane::CellType type("sphere", mesh, 1.0, 0.05);
    type.addForce("stretching", {{"ks", 0.01}});
    type.addForce("volume", {{"kv", 0.01}});
    lbm::Lattice lat({24, 16, 16}, {true, true, true});
    auto solver = periodicBox(lat, 0.8);
    coupling::ImmersedSystem sys(*solver);
    sys.addCell(type, placed(mesh, Vec3(6, 8, 8)), Vec3(0.05, 0.01, 0));
    const lbm::Block& B = lat.blocks()[0];
    const std::size_t nn = B.nNodes();
    for (int t = 0; t < 60; ++t)
    {
        if (t == 30) sys.addCell(type, placed(mesh, Vec3(17, 8, 8)), Vec3(0, -0.02, 0.01));
        sys.spreadForces();
        Vec3 sumF = Vec3::Zero(), sumDrag = Vec3::Zero();
        for (const auto& cell : sys.cells())
        {
            for (const Vec3& d : cell.drag) sumDrag += d;
        }
        std::size_t far = 0, unmarked = 0;
        const auto n = lat.n();
        for (int k = 0; k < n[2]; ++k)
        for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
        {
            const std::size_t idx = B.index(i, j, k);
            const Vec3 F(B.force()[idx], B.force()[nn + idx], B.force()[2*nn + idx]);
            if (F.isZero(0)) continue;
            sumF += F;
            // the kernel reads the force of marked rows only
            if (!B.forceRows()[std::size_t(k)*std::size_t(n[1]) + std::size_t(j)]) ++unmarked;
            bool near = false;
            for (const auto& cell : sys.cells())
            {
                for (const Vec3& x : cell.x)
                {
                    bool within = true;
                    const int c[3] = {i, j, k};
                    for (int a = 0; a < 3; ++a)
                    {
                        // periodic distance along axis a
                        double d = std::abs(x[a] - c[a]);
                        d = std::min(d, n[a] - d);
                        within = within && d < 1;
                    }
                    near = near || within;
                }
            }
            if (!near) ++far;
        }
        EXPECT_EQ(far, 0u) << "step " << t;
        EXPECT_EQ(unmarked, 0u) << "step " << t;
        EXPECT_LT((sumF + sumDrag).norm(), 1e-12*sumDrag.norm() + 1e-18) << "step " << t;
        solver->step();
        sys.advance();
    }
}


// The stencils as the coupling stores them (PointStencil) are those of
// the general ibStencil to the last bit: StencilMaker's one by one, its
// compact form expanded (nodes, weights, z indices), and eight's (8
// points as the lanes of vectors, on AVX-512 builds), with every node of
// each marked; eight declines (false) a group with a point outside the
// common case, and fluidBox tells a cell far from walls (its flags need not
// be read) from one near a wall. Random points over a periodic lattice and
// up to one period beyond it either way (wrapping on every axis, compact
// with the wrapped pairs), and a lattice with a solid plane (the stencils
// that reach it full, with weight zero there).
TEST(Coupling, compactStencilsAsTheGeneralOnes)
{
    const int n = 12;
    lbm::Lattice L({n, n + 2, n + 4}, {true, true, true}, lbm::Storage::Double, lbm::Scheme::AA);
    L.setAllFluid();
    L.finaliseGeometry();
    const coupling::StencilMaker S(L);
    std::mt19937 gen(7);
    // (floor(X) from -n to 2n - 1 on each periodic axis: the common case,
    // a period out on either side, wrapped)
    std::uniform_real_distribution<double> U(0, 1);
    std::vector<Vec3> X(8*200);
    for (Vec3& x : X)
    {
        const double a = n, b = n + 2, c = n + 4;
        x = Vec3(-a + 3*a*U(gen), -b + 3*b*U(gen), -c + 3*c*U(gen));
    }
    X[8] = Vec3(2*n - 0.5, 1, 1);
    X[9] = Vec3(-n, 1, 1);
    // (a point exactly on a node plane: weight zero at some nodes)
    X[5] = Vec3(3, 4.5, 6);
    // (every pair wrapped)
    X[6] = Vec3(n - 0.5, n + 1.5, n + 3.5);
    ASSERT_TRUE(S.fluidBox(X.data(), X.size()));
    auto same = [](const coupling::Stencil& a, const coupling::Stencil& b)
    {
        return std::memcmp(a.node, b.node, sizeof a.node) == 0
            && std::memcmp(a.w, b.w, sizeof a.w) == 0
            && a.k[0] == b.k[0] && a.k[1] == b.k[1];
    };
    std::vector<coupling::PointStencil> one(X.size()), eight(X.size());
    std::size_t wrapped = 0;
    for (std::size_t j = 0; j < X.size(); ++j)
    {
        coupling::Stencil general, s, t;
        ASSERT_TRUE(coupling::ibStencil(L, X[j], general));
        ASSERT_TRUE(S(X[j], s));
        EXPECT_TRUE(same(s, general)) << j;
        // all fluid: compact, with or without the flags read
        for (const bool fluid : {false, true})
        {
            ASSERT_TRUE(S(X[j], one[j], t, fluid));
            ASSERT_TRUE(one[j].compact()) << j;
            EXPECT_TRUE(same(S.expand(one[j]), general)) << j;
        }
        wrapped += !one[j].plain();
    }
    // (the periodic seams are crossed: about 1 - (11/12)(13/14)(15/16) of
    // the points)
    EXPECT_GT(wrapped, X.size()/10);
    EXPECT_FALSE(one[6].plain());
    for (int a = 0; a < 3; ++a) EXPECT_TRUE(one[6].wraps(a));

    std::vector<std::uint8_t> marks(L.blocks()[0].nNodes() + 1, 0);
    bool offered = false;
    for (std::size_t j = 0; j < X.size(); j += 8)
    {
        offered = S.eight(X.data() + j, eight.data() + j, marks.data());
        if (!offered) break;
    }
#if defined(__AVX512F__)
    ASSERT_TRUE(offered);
#endif
    if (offered)
    {
        for (std::size_t j = 0; j < X.size(); ++j)
        {
            EXPECT_EQ(0, std::memcmp(&one[j], &eight[j], sizeof one[j])) << j;
            const coupling::Stencil s = S.expand(eight[j]);
            for (int q = 0; q < 8; ++q) EXPECT_EQ(1, marks[s.node[q]]);
        }
        // a point beyond the common case (or not a number) declines its 8
        std::vector<Vec3> Y(X.begin(), X.begin() + 8);
        Y[3] = Vec3(2*n + 0.5, 1, 1);
        EXPECT_FALSE(S.eight(Y.data(), eight.data(), nullptr));
        Y[3] = Vec3(1, std::nan(""), 1);
        EXPECT_FALSE(S.eight(Y.data(), eight.data(), nullptr));
    }

    // a solid plane at y = 5: a box that reaches it is not all fluid, and
    // a stencil with a node there is full, its weight zero
    lbm::Lattice W({n, n, n}, {true, true, true}, lbm::Storage::Double, lbm::Scheme::AA);
    W.setAllFluid();
    for (int i = 0; i < n; ++i)
    {
        for (int k = 0; k < n; ++k) W.setFlag(i, 5, k, lbm::SOLID);
    }
    W.finaliseGeometry();
    const coupling::StencilMaker SW(W);
    std::vector<Vec3> far = {Vec3(1, 1.2, 1), Vec3(3, 3.9, 2)};
    std::vector<Vec3> near = {Vec3(1, 1.2, 1), Vec3(3, 4.1, 2)};
    EXPECT_TRUE(SW.fluidBox(far.data(), far.size()));
    EXPECT_FALSE(SW.fluidBox(near.data(), near.size()));
    // and walls at z = -1 and z = n (the ghost layers of a non-periodic
    // axis): a stencil that reaches one is full
    lbm::Lattice Z({n, n, n}, {true, true, false}, lbm::Storage::Double, lbm::Scheme::AA);
    Z.setAllFluid();
    Z.finaliseGeometry();
    const coupling::StencilMaker SZ(Z);
    for (const double z : {-0.5, 0.25, n - 1.5, n - 0.5})
    {
        const Vec3 x(n - 0.5, 3.5, z);
        coupling::PointStencil p;
        coupling::Stencil s, general;
        ASSERT_TRUE(SZ(x, p, s));
        ASSERT_TRUE(coupling::ibStencil(Z, x, general));
        const bool wall = z < 0 || z > n - 1;
        ASSERT_EQ(p.compact(), !wall) << z;
        EXPECT_TRUE(same(wall ? s : SZ.expand(p), general)) << z;
        if (wall) EXPECT_EQ(general.w[z < 0 ? 0 : 4], 0.0);
    }
    for (const Vec3& x : {far[1], near[1]})
    {
        coupling::PointStencil p;
        coupling::Stencil s, general;
        ASSERT_TRUE(SW(x, p, s));
        ASSERT_TRUE(coupling::ibStencil(W, x, general));
        if (x[1] < 4)
        {
            ASSERT_TRUE(p.compact());
            EXPECT_TRUE(same(SW.expand(p), general));
        }
        else
        {
            ASSERT_FALSE(p.compact());
            EXPECT_TRUE(same(s, general));
            EXPECT_EQ(general.w[2], 0.0);
        }
    }
}


// The coupled step gives the same cells on 1 and 2 threads, to the last
// bit, where both the fluid and the coupling run threaded (a block of
// 16 384 nodes or more, 4000 points or more: below, either runs on one
// thread and a comparison of thread counts tells nothing): 16 red cells
// in two batches of 8 in a channel (walls in y, periodic in x and z),
// some across the periodic seam (compact stencils with a wrapped pair),
// some touching a wall (full stencils), the rest plain; the threaded
// spreading by z slabs against the one-thread one.
TEST(Coupling, sameCellsOnOneAndTwoThreads)
{
    const membrane::TriMesh mesh = membrane::evansFung(3.91, 400);
    membrane::CellType type("rbc", mesh, 1.0, 0.2);
    rbcTest::addFiveTerms(type, {0.02, 0.004, 0.02, 0.2, 0.05});
    type.setMass(std::max(1.0, 4*type.maxStiffness()));
    std::vector<Points> result;
    for (const int threads : {1, 2})
    {
        #ifdef _OPENMP
        omp_set_num_threads(threads);
        #endif
        lbm::Lattice lat({48, 24, 24}, {true, false, true});
        auto solver = rbcTest::channel(lat, {0.01, 0, 0});
        ASSERT_GE(lat.blocks()[0].nNodes(), lbm::Block::threadedNodes);
        coupling::ImmersedSystem sys(*solver);
        std::size_t plain = 0, wrapped = 0, full = 0;
        const coupling::StencilMaker S(lat);
        for (const double x : {1.0, 13.0, 25.0, 37.0})
        for (const double y : {3.6, 16.0})
        for (const double z : {6.0, 18.0})
        {
            const Points X = placed(mesh, Vec3(x, y, z));
            sys.addCell(type, X, Vec3(0.01, 0.004, -0.003));
            for (const Vec3& p : X)
            {
                coupling::PointStencil c;
                coupling::Stencil st;
                ASSERT_TRUE(S(p, c, st));
                plain += c.plain();
                wrapped += c.compact() && !c.plain();
                full += !c.compact();
            }
        }
        ASSERT_GE(sys.nPoints(), 4000u);
        EXPECT_GT(plain, 0u);
        EXPECT_GT(wrapped, 0u);
        EXPECT_GT(full, 0u);
        const Vec3 c0 = sys.cells()[0].centroid();
        for (int t = 0; t < 30; ++t) sys.step();
        // (the cells moved with the flow: about 0.5 in x)
        EXPECT_GT((sys.cells()[0].centroid() - c0).norm(), 0.1);
        result.emplace_back();
        for (const auto& cell : sys.cells())
        {
            result.back().insert(result.back().end(), cell.x.begin(), cell.x.end());
        }
    }
    #ifdef _OPENMP
    omp_set_num_threads(1);
    #endif
    ASSERT_EQ(result[0].size(), result[1].size());
    EXPECT_EQ(0, std::memcmp(result[0].data(), result[1].data(), result[0].size()*sizeof(Vec3)))
        << "the coupled step depends on the number of threads";
}


// A cell that leaves (an outlet removes it) takes its force with it: the
// next spread clears the force density it left, and marks no row for the
// kernel. (Before, the solver skipped the spread without cells, and the
// last cell's reaction stayed in the fluid for the rest of the run.)
TEST(Coupling, noForceOnceTheLastCellIsGone)
{
    const membrane::TriMesh mesh = membrane::sphere(3, 200);
    membrane::CellType type("sphere", mesh, 1.0, 0.05);
    type.addForce("stretching", {{"ks", 0.01}});
    lbm::Lattice lat({16, 16, 16}, {true, true, true});
    auto solver = periodicBox(lat, 0.8);
    coupling::ImmersedSystem sys(*solver);
    sys.addCell(type, placed(mesh, Vec3(8, 8, 8)), Vec3(0.05, 0.01, 0));
    for (int t = 0; t < 5; ++t) sys.step();
    const lbm::Block& B = lat.blocks()[0];
    auto nonzero = [&B]()
    {
        std::size_t n = 0;
        for (const double f : B.force()) n += f != 0;
        return n;
    };
    auto marked = [&B]()
    {
        std::size_t n = 0;
        for (const auto r : B.forceRows()) n += r != 0;
        return n;
    };
    sys.spreadForces();
    ASSERT_GT(nonzero(), 0u);
    ASSERT_GT(marked(), 0u);
    sys.removeCell(0);
    sys.spreadForces();
    EXPECT_EQ(0u, nonzero());
    EXPECT_EQ(0u, marked());
    solver->step();
    sys.spreadForces();
    EXPECT_EQ(0u, nonzero());
}
