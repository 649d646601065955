// Contact (MODEL.md section 6): the wall distance field, a cell pushed into
// a wall, two cells pushed together.
#include "ImmersedSystem.H"
#include "meshGenerators.H"
#include "cellHelpers.H"
#include "channelHelper.H"

#include <gtest/gtest.h>

#include <cmath>

using namespace rbc;
using membrane::Vec3;
using membrane::Points;

namespace
{

using rbcTest::channel;

Points placed(const membrane::TriMesh& m, const Vec3& c)
{
    Points x = m.points();
    for (Vec3& p : x) p += c;
    return x;
}

} // namespace


TEST(Contact, wallDistanceOfAChannel)
{
    lbm::Lattice lat({8, 12, 6}, {true, false, true});
    auto solver = channel(lat);
    coupling::WallDistance wd(lat, 3.0);
    // nodes: halfway walls at y = -0.5 and 11.5
    for (int j = -1; j <= 12; ++j)
    {
        const double exact = std::min(j + 0.5, 11.5 - j);
        EXPECT_DOUBLE_EQ(wd.node(3, j, 2), std::max(-3.0, std::min(exact, 3.0)))
            << "node j = " << j;
    }
    // points below node 2 (nodes above reach the cap of 3): d = y + 0.5,
    // normal +y
    // (trilinear interpolation of a linear field: exact to rounding)
    for (double y : {-0.5, -0.2, 0.0, 0.3, 1.7, 1.95})
    {
        Vec3 g;
        const double d = wd.at(Vec3(2.3, y, 4.6), g);
        EXPECT_NEAR(d, y + 0.5, 1e-14) << "y = " << y;
        EXPECT_NEAR((g - Vec3(0, 1, 0)).norm(), 0, 1e-14);
    }
}


// WallDistance::farther, the look-up that lets the wall contact skip the
// interpolation: where it says a point is farther than c, the distance
// interpolated there is above c and above 0 (the contact then gives no
// force and counts no crossing); and it does say so away from the walls
TEST(Contact, fartherOnlyWhereTheInterpolatedDistanceIsAbove)
{
    // a channel in y (periodic x and z) with a post, so that the field
    // has corners and oblique distances
    lbm::Lattice lat({10, 12, 8}, {true, false, true});
    lat.setAllFluid();
    for (int k = -1; k <= 8; ++k)
    for (int i = -1; i <= 10; ++i)
    {
        lat.setFlag(i, -1, k, lbm::SOLID);
        lat.setFlag(i, 12, k, lbm::SOLID);
    }
    for (int k = 2; k <= 4; ++k)
    for (int j = 0; j <= 4; ++j)
    for (int i = 3; i <= 5; ++i)
    {
        lat.setFlag(i, j, k, lbm::SOLID);
    }
    coupling::WallDistance wd(lat, 3.0);

    // points over the whole box, periodic images and the ghost layer
    // included, from a fixed sequence
    std::uint64_t r = 12345;
    auto uniform = [&](double a, double b)
    {
        r = r*6364136223846793005ULL + 1442695040888963407ULL;
        return a + (b - a)*double(r >> 11)/double(1ULL << 53);
    };
    int farthers = 0, clearlyFar = 0, clearlyFarFound = 0;
    for (int m = 0; m < 20000; ++m)
    {
        const Vec3 X(uniform(-12, 22), uniform(-1.5, 12.5), uniform(-9, 17));
        for (const double c : {0.0, 0.5, 1.0, 1.7})
        {
            Vec3 g;
            const double d = wd.at(X, g);
            const bool far = wd.farther(X, c);
            if (far)
            {
                ++farthers;
                ASSERT_GT(d, c) << "X = " << X.transpose() << ", c = " << c;
                ASSERT_GT(d, 0.0);
            }
            // the node distances change by at most a spacing per spacing
            // (nearest-node distances less 1/2, of opposite sign across a
            // wall), so within a cube by at most sqrt(3): a point more
            // than that (and the 1/16 of the rounding) above the cutoff
            // is found
            if (d > c + std::sqrt(3.0) + 1.0/16 + 1e-6)
            {
                ++clearlyFar;
                if (far) ++clearlyFarFound;
            }
        }
    }
    EXPECT_GT(farthers, 10000);
    EXPECT_GT(clearlyFar, 1000);
    EXPECT_EQ(clearlyFarFound, clearlyFar);
    // near a wall, and beyond the lattice: never
    EXPECT_FALSE(wd.farther(Vec3(8.2, 0.3, 7.1), 0.5));
    EXPECT_FALSE(wd.farther(Vec3(8.2, 13.5, 7.1), 0.0));
    EXPECT_FALSE(wd.farther(Vec3(8.2, std::nan(""), 7.1), 0.0));
}


TEST(Contact, cellPushedIntoAWallStopsOutsideIt)
{
    lbm::Lattice lat({20, 16, 20}, {true, false, true});
    auto solver = channel(lat);
    coupling::WallDistance wd(lat, 3.0);

    const membrane::TriMesh mesh = membrane::sphere(3, 250);
    membrane::CellType type("bead", mesh, 1.0, 0.05);
    rbcTest::addFiveTerms(type, {0.02, 0.004, 0.02, 0.2, 0.05});

    coupling::ContactModel contact;
    contact.setWalls(wd);
    contact.setWall("bead", {2e-4, 1.0, 2});
    coupling::ImmersedSystem sys(*solver);
    sys.setContact(contact);
    auto& cell = sys.addCell(type, placed(mesh, Vec3(10, 5, 10)), Vec3::Zero());
    cell.cellForce = Vec3(0, -0.02, 0);     // towards the lower wall
    sys.refreshForces();

    double minD = 1e300;
    long crossings = 0;
    for (int t = 0; t < 4000; ++t)
    {
        sys.step();
        crossings += contact.wallCrossings();
        for (const Vec3& p : cell.x)
        {
            Vec3 g;
            minD = std::min(minD, wd.at(p, g));
        }
    }
    std::cout << "closest point to the wall " << minD << ", centroid y "
              << cell.centroid()[1] << ", speed " << cell.meanVelocity().norm()
              << '\n';
    EXPECT_EQ(crossings, 0);
    EXPECT_GT(minD, 0.0);
    // it did reach the wall's contact range and stopped there
    EXPECT_LT(minD, 1.0);
    EXPECT_LT(cell.meanVelocity().norm(), 1e-4);
}


TEST(Contact, cellsPushedTogetherSeparateWithoutOverlap)
{
    lbm::Lattice lat({28, 14, 14}, {true, true, true});
    lat.setAllFluid();
    lat.finaliseGeometry();
    lat.initialise(1.0, {0, 0, 0});
    lbm::LbmSolver solver(lat, lbm::CollisionModel::New("TRT", {{"tau", 0.8}}));

    const membrane::TriMesh mesh = membrane::sphere(3, 250);
    membrane::CellType type("cell", mesh, 1.0, 0.05);
    rbcTest::addFiveTerms(type, {0.02, 0.004, 0.02, 0.2, 0.05});

    coupling::ContactModel contact;
    contact.setPair("cell", "cell", {2e-4, 1.0, 2});
    coupling::ImmersedSystem sys(solver);
    sys.setContact(contact);
    auto& a = sys.addCell(type, placed(mesh, Vec3(9, 7, 7)), Vec3::Zero());
    auto& b = sys.addCell(type, placed(mesh, Vec3(19, 7, 7)), Vec3::Zero());
    a.cellForce = Vec3(0.01, 0, 0);
    b.cellForce = Vec3(-0.01, 0, 0);
    sys.refreshForces();
    const Vec3 P0 = sys.totalMomentum();

    double minSep = 1e300;
    for (int t = 0; t < 3000; ++t)
    {
        sys.step();
        minSep = std::min(minSep, contact.minSeparation());
    }
    const double pushed = contact.minSeparation();
    a.cellForce.setZero();
    b.cellForce.setZero();
    for (int t = 0; t < 3000; ++t)
    {
        sys.step();
        minSep = std::min(minSep, contact.minSeparation());
    }
    const double released = contact.minSeparation();
    const double gap = b.centroid()[0] - a.centroid()[0];
    std::cout << "closest points: " << minSep << " (pushed " << pushed
              << ", released " << released << "), centroid distance " << gap
              << ", momentum change " << (sys.totalMomentum() - P0).norm() << '\n';
    // the repulsion range is 1: pushed they meet inside it, never closer
    // than a fifth of it, and let go they move apart again
    EXPECT_LT(pushed, 1.0);
    EXPECT_GT(minSep, 0.2);
    EXPECT_GT(released, pushed);
    EXPECT_GT(gap, 6.0);    // two radii: no overlap of the bodies
    // equal and opposite pair forces: momentum conserved to rounding
    EXPECT_LT((sys.totalMomentum() - P0).norm(), 1e-10);
}


// The pair forces against the plain sum over every pair of points of
// different cells: the culling to points within reach of another cell and
// both binnings (the dense grid for one close pair, the hash once a second
// pair far away makes the points' box large) leave out no pair within the
// cutoff. Agreement to rounding (1e-12 of the largest force).
TEST(Contact, pairForcesEqualTheSumOverAllPairs)
{
    const membrane::TriMesh mesh = membrane::sphere(3, 250);
    membrane::CellType type("cell", mesh, 1.0, 0.05);
    membrane::CellType other("other", mesh, 1.0, 0.05);
    const coupling::SoftRepulsion s{2e-4, 1.0, 2};
    coupling::ContactModel contact;
    contact.setPair("cell", "cell", s);
    contact.setPair("cell", "other", s);

    for (const bool farPair : {false, true})
    {
        std::deque<membrane::Cell> cells;
        auto add = [&](const membrane::CellType& t, const Vec3& c)
        {
            cells.emplace_back(int(cells.size()), t, placed(mesh, c), Vec3::Zero());
        };
        add(type, Vec3(10, 10, 10));
        add(type, Vec3(16.6, 10.3, 9.8));       // 0.6 apart at the closest
        add(other, Vec3(10.2, 16.5, 10.1));
        add(type, Vec3(40, 40, 40));            // alone: no force
        if (farPair)
        {
            add(type, Vec3(500, 300, 200));
            add(other, Vec3(500, 306.7, 200.2));
        }
        std::deque<Points> F(cells.size()), R(cells.size());
        for (std::size_t c = 0; c < cells.size(); ++c)
        {
            F[c].assign(cells[c].size(), Vec3::Zero());
            R[c].assign(cells[c].size(), Vec3::Zero());
        }
        contact.addForces(cells, F);

        double fmax = 0;
        long pairs = 0;
        for (std::size_t c = 0; c < cells.size(); ++c)
        for (std::size_t d = c + 1; d < cells.size(); ++d)
        for (std::size_t i = 0; i < cells[c].size(); ++i)
        for (std::size_t j = 0; j < cells[d].size(); ++j)
        {
            const Vec3 r = cells[c].x[i] - cells[d].x[j];
            const double dist = r.norm();
            if (dist < s.cutoff && dist > 0)
            {
                const Vec3 f = s.force(dist)*(r/dist);
                R[c][i] += f;
                R[d][j] -= f;
                fmax = std::max(fmax, f.norm());
                ++pairs;
            }
        }
        ASSERT_GT(pairs, 0);
        double err = 0;
        for (std::size_t c = 0; c < cells.size(); ++c)
        for (std::size_t i = 0; i < cells[c].size(); ++i)
        {
            err = std::max(err, (F[c][i] - R[c][i]).norm());
        }
        std::cout << (farPair ? "with" : "without") << " the far pair: "
                  << pairs << " pairs within the cutoff, largest difference "
                  << err << " of " << fmax << '\n';
        EXPECT_LE(err, 1e-12*fmax);
        for (const Vec3& f : F[3]) EXPECT_EQ(f.norm(), 0.0);
    }
}


namespace
{

//- One coupled step taken apart as the solver's forces output takes it:
//  the cells' force on the walls (after the spread), the fluid's momentum
//  exchange (its step), then the points' update. Returns the change of
//  the conserved momentum P less what the external force F put in, plus
//  what the walls took: zero to rounding where the books balance
Vec3 stepResidual
(
    coupling::ImmersedSystem& sys,
    lbm::LbmSolver& solver,
    const Vec3& Fext,
    Vec3& W
)
{
    const Vec3 P0 = sys.totalMomentum();
    sys.spreadForces();
    Vec3 unassigned;
    W = sys.wallForces(solver.boundaries().size(), unassigned)[0];
    EXPECT_EQ(unassigned.norm(), 0.0);
    const auto Fm = solver.stepWithForces();
    sys.advance();
    return sys.totalMomentum() - P0 - Fext + Vec3(Fm[0][0], Fm[0][1], Fm[0][2]) + W;
}

} // namespace


TEST(Contact, wallsTakeTheDragSpreadOntoThem)
{
    // A bead sliding along the lower wall of a channel (no contact
    // model), its lowest points within half a spacing of the wall: their
    // stencils reach the wall's ghost nodes, which get none of the spread
    // force. The fluid's momentum exchange misses that share; with the
    // cells' wallForces the momentum books of every step balance:
    // Delta P = F_ext - (momentum exchange + cells' share), where the
    // conserved P (fluid and points, ImmersedSystem.H) changes by exactly
    // what enters and leaves. Tolerance 1e-11 of |F_ext| a step, 2e-14:
    // the rounding of P, a sum over 3456 nodes' 19 populations and the
    // points (measured 2.1e-12 of |F_ext|; the share itself is 0.9% of
    // |F_ext| a step)
    lbm::Lattice lat({24, 12, 12}, {true, false, true});
    auto solver = rbcTest::channel(lat);
    const membrane::TriMesh mesh = membrane::sphere(3, 250);
    membrane::CellType type("bead", mesh, 1.0, 0.05);
    rbcTest::addFiveTerms(type, {0.02, 0.004, 0.02, 0.2, 0.05});
    coupling::ImmersedSystem sys(*solver);
    auto& cell = sys.addCell(type, placed(mesh, Vec3(12, 2.7, 6)), Vec3::Zero());
    const Vec3 F(2e-3, 0, 0);
    cell.cellForce = F;
    sys.refreshForces();

    double worst = 0, share = 0;
    const int steps = 300;
    for (int t = 0; t < steps; ++t)
    {
        Vec3 W;
        const Vec3 r = stepResidual(sys, *solver, F, W);
        worst = std::max(worst, r.norm());
        share += W.norm();
    }
    std::cout << "largest residual of a step " << worst/F.norm()
              << " of |F|; the cells' share on the wall " << share/steps/F.norm()
              << " of |F| a step\n";
    EXPECT_LT(worst, 1e-11*F.norm());
    // the share is there to be missed: without it the books would be off
    // by that much
    EXPECT_GT(share, 1e-3*steps*F.norm());
}


TEST(Contact, wallsTakeTheCellsContactReaction)
{
    // A bead pushed into the lower wall by F_ext until it rests on its
    // contact: the walls then take F_ext through the contact's reaction.
    // The contact force acts on the points as the mean of its values at
    // X^n and X^{n+1} (velocity Verlet), and wallForces gives the walls
    // its value at X^n; the conserved P holds the other half
    // (-F_c/2, ImmersedSystem.H), so the books balance in every step,
    // the contact's approach included. Tolerance 1e-11 of |F_ext| a
    // step, as for the drag share (wallsTakeTheDragSpreadOntoThem): the
    // rounding of P over 6400 nodes and the points. Without the half in
    // P the sum over the run was off by half a step's contact, 1.67e-4 of
    // N |F_ext|: the residual's sum must stay far below that
    lbm::Lattice lat({20, 16, 20}, {true, false, true});
    auto solver = rbcTest::channel(lat);
    coupling::WallDistance wd(lat, 3.0);
    const membrane::TriMesh mesh = membrane::sphere(3, 250);
    membrane::CellType type("bead", mesh, 1.0, 0.05);
    rbcTest::addFiveTerms(type, {0.02, 0.004, 0.02, 0.2, 0.05});
    coupling::ContactModel contact;
    contact.setWalls(wd);
    contact.setWall("bead", {2e-4, 1.0, 2});
    coupling::ImmersedSystem sys(*solver);
    sys.setContact(contact);
    auto& cell = sys.addCell(type, placed(mesh, Vec3(10, 5, 10)), Vec3::Zero());
    const Vec3 F(0, -0.02, 0);
    cell.cellForce = F;
    sys.refreshForces();

    Vec3 sum = Vec3::Zero(), W = Vec3::Zero();
    double worst = 0, largestWall = 0;
    const int steps = 3000;
    for (int t = 0; t < steps; ++t)
    {
        const Vec3 r = stepResidual(sys, *solver, F, W);
        sum += r;
        worst = std::max(worst, r.norm());
        largestWall = std::max(largestWall, W.norm());
    }
    std::cout << "largest residual of a step " << worst/F.norm() << " of |F|, over the"
              << " run " << sum.norm()/(steps*F.norm()) << " of N |F|; the walls' share"
              << " from the cell at rest " << W.transpose() << " (F_ext " << F.transpose()
              << "), speed " << cell.meanVelocity().norm() << '\n';
    EXPECT_LT(cell.meanVelocity().norm(), 1e-4);
    // the contact is there: the walls took the push
    EXPECT_GT(largestWall, 0.5*F.norm());
    EXPECT_LT(worst, 1e-11*F.norm());
    EXPECT_LT(sum.norm(), 1e-9*steps*F.norm());
    // at rest the fluid carries nothing: the contact's reaction is F_ext
    // (within 1%: the bead's last creep)
    EXPECT_LT((W - F).norm(), 1e-2*F.norm());
}


TEST(Contact, cornerShareGoesWhereTheLinksGo)
{
    // A duct, periodic in x, with walls of two kinds: y = -1 and ny a
    // velocityBounceBack at rest (priority 0), z = -1 and nz a bounceBack
    // (priority 1); the edge nodes where they meet have no patch, and the
    // fluid's links into them take the patch of higher priority
    // (LbmSolver::buildLinks). A small bead crowded into an edge spreads
    // onto those edge nodes: their share must go where the links go. The
    // same run with the edges given that patch is the reference (the same
    // flow to the last bit: both walls are at rest), per patch and step;
    // given the other patch, the shares differ (the edge share is there)
    const int nx = 24, ny = 10, nz = 10;
    auto run = [&](const int edgeId)
    {
        lbm::Lattice lat({nx, ny, nz}, {true, false, false});
        lat.setAllFluid();
        lbm::LbmSolver s(lat, lbm::CollisionModel::New("TRT", {{"tau", 0.8}}));
        const int yWall = s.addBoundary(lbm::BoundaryCondition::New("velocityBounceBack", "yWalls"));
        const int zWall = s.addBoundary(lbm::BoundaryCondition::New("bounceBack", "zWalls"));
        s.boundary(yWall).setUniformValue({0, 0, 0});
        for (int k = -1; k <= nz; ++k)
        for (int j = -1; j <= ny; ++j)
        for (int i = -1; i <= nx; ++i)
        {
            const bool yOut = j < 0 || j >= ny, zOut = k < 0 || k >= nz;
            if (!yOut && !zOut) continue;
            lat.setFlag(i, j, k, lbm::SOLID);
            lat.setBoundaryId(i, j, k, yOut && zOut ? edgeId : (yOut ? yWall : zWall));
        }
        lat.finaliseGeometry();
        lat.initialise(1.0, {0, 0, 0});
        s.buildLinks();
        const membrane::TriMesh mesh = membrane::sphere(1.5, 100);
        membrane::CellType type("bead", mesh, 1.0, 0.05);
        rbcTest::addFiveTerms(type, {0.02, 0.004, 0.02, 0.2, 0.05});
        coupling::ImmersedSystem sys(s);
        auto& cell = sys.addCell(type, placed(mesh, Vec3(12, 0.9, 0.9)), Vec3::Zero());
        cell.cellForce = Vec3(2e-3, 0, 0);
        sys.refreshForces();
        std::vector<Vec3> W;
        for (int t = 0; t < 40; ++t)
        {
            sys.spreadForces();
            Vec3 u;
            const auto R = sys.wallForces(2, u);
            EXPECT_EQ(u.norm(), 0.0);
            W.insert(W.end(), R.begin(), R.end());
            s.step();
            sys.advance();
        }
        return W;
    };
    const auto none = run(-1), winner = run(0), other = run(1);
    double same = 0, apart = 0, size = 0;
    for (std::size_t m = 0; m < none.size(); ++m)
    {
        same = std::max(same, (none[m] - winner[m]).norm());
        apart = std::max(apart, (none[m] - other[m]).norm());
        size = std::max(size, none[m].norm());
    }
    std::cout << "edge share as its patch's: " << same << "; as the other's: " << apart
              << " (largest wall force " << size << ")\n";
    EXPECT_EQ(same, 0.0);
    EXPECT_GT(apart, 1e-3*size);
}
