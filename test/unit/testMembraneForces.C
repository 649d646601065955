// Membrane force terms (MODEL.md section 4): identities to rounding.
//  - zero force on the rest shape
//  - zero net force and zero net torque on any deformed shape
//  - stretching against kappa(lambda) by hand; the area and volume terms
//    and the seed's forms (bendingSeed, localAreaSeed, globalAreaSeed) by
//    hand from positions alone
//  - bending along the exact gradient of the dihedral angle;
//    bendingEnergy the exact gradient of its energy
//  - stretchingTension by hand, and its isotropic tension the same on
//    meshes of 300 to 4800 points (the seed's stretching's grows)
//  - skalak the exact gradient of its strain energy (from edge lengths
//    and areas), and the law itself under a uniform stretch
//  - the volume term (and all terms together) restore a compressed cell
//  - the membrane-only equilibrium (FIRE) converges under a moderate
//    pull and stops as diverged, not converged, under an absurd one
#include "CellType.H"
#include "equilibrium.H"
#include "meshGenerators.H"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace rbc::membrane;

namespace
{

const char* terms[] =
{
    "stretching", "bending", "localArea", "globalArea", "volume",
    "stretchingTension", "bendingEnergy", "skalak"
};

Moduli modulusFor(const std::string& t)
{
    Moduli k;
    for (const ModulusInfo& info : MembraneForce::moduli(t)) k[info.name] = 1.0;
    return k;
}

//- A strongly deformed, randomly perturbed copy of the rest shape
Points deform(const Points& x0, unsigned seed, double amplitude)
{
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> U(-amplitude, amplitude);
    Eigen::Matrix3d A;
    A << 1.3, 0.2, -0.1,
         0.05, 0.8, 0.3,
         -0.2, 0.1, 1.1;
    Points x(x0.size());
    for (std::size_t i = 0; i < x0.size(); ++i)
    {
        x[i] = A*x0[i] + Vec3(U(gen), U(gen), U(gen)) + Vec3(3, -2, 1);
    }
    return x;
}

//- Minus the gradient of energy at point i of x, by central differences
//  with step eps
template<class E>
Vec3 minusGradient(const E& energy, const Points& x, const std::size_t i, const double eps)
{
    Vec3 g;
    for (int a = 0; a < 3; ++a)
    {
        Points xp = x, xm = x;
        xp[i][a] += eps;
        xm[i][a] -= eps;
        g[a] = -(energy(xp) - energy(xm))/(2*eps);
    }
    return g;
}

std::vector<TriMesh> testMeshes()
{
    return {evansFung(3.91, 400), spheroid(8, 4, 1068), sphere(4, 624)};
}

} // namespace


TEST(MembraneForces, zeroOnRestShape)
{
    for (const TriMesh& m : testMeshes())
    {
        for (const char* t : terms)
        {
            auto f = MembraneForce::New(t, m, modulusFor(t));
            Points F(m.nPoints(), Vec3::Zero());
            f->addForces(m.points(), F);
            double maxF = 0;
            for (const Vec3& p : F) maxF = std::max(maxF, p.norm());
            // Rest quantities are recomputed from the same floating-point
            // expressions: only rounding of O(1e-16) relative remains
            EXPECT_LT(maxF, 1e-12) << t;
        }
    }
}


TEST(MembraneForces, noNetForceOrTorque)
{
    for (const TriMesh& m : testMeshes())
    {
        const Points x = deform(m.points(), 7, 0.15);
        for (const char* t : terms)
        {
            auto f = MembraneForce::New(t, m, modulusFor(t));
            Points F(m.nPoints(), Vec3::Zero());
            f->addForces(x, F);
            Vec3 net = Vec3::Zero(), torque = Vec3::Zero();
            double scale = 0, tscale = 0;
            for (std::size_t i = 0; i < x.size(); ++i)
            {
                net += F[i];
                torque += x[i].cross(F[i]);
                scale += F[i].norm();
                tscale += x[i].norm()*F[i].norm();
            }
            ASSERT_GT(scale, 1e-3) << t << ": the deformation must load it";
            // Sums of O(N) terms of size |F|: rounding 1e-16 * N relative
            EXPECT_LT(net.norm(), 1e-12*scale) << t;
            EXPECT_LT(torque.norm(), 1e-12*tscale) << t;
            std::cout << t << ": |sum F|/sum|F| = " << net.norm()/scale
                      << ", |sum x x F|/sum|x||F| = "
                      << torque.norm()/tscale << '\n';
        }
    }
}


TEST(MembraneForces, stretchingAgainstKappaByHand)
{
    // kappa(lambda) = (lambda^0.5 + lambda^-2.5)/(lambda + lambda^-3)
    auto kappa = [](double l)
    {
        return (std::sqrt(l) + 1/(l*l*std::sqrt(l)))/(l + 1/(l*l*l));
    };
    EXPECT_DOUBLE_EQ(kappa(1), 1);

    const TriMesh m = sphere(4, 200);
    const double ks = 0.37;
    auto f = MembraneForce::New("stretching", m, {{"ks", ks}});
    for (double lambda : {0.7, 1.0 + 1e-3, 1.5, 2.5})
    {
        Points x = m.points();
        for (Vec3& p : x) p *= lambda;
        Points F(x.size(), Vec3::Zero());
        f->addForces(x, F);

        // Point 0 by hand: every edge from it has L = lambda L0
        Vec3 expect = Vec3::Zero();
        for (const auto& e : m.edges())
        {
            if (e[0] != 0 && e[1] != 0) continue;
            const int o = e[0] == 0 ? e[1] : e[0];
            const Vec3 d = x[o] - x[0];
            expect += ks*kappa(lambda)*(lambda - 1)*d.normalized();
        }
        EXPECT_LT((F[0] - expect).norm(), 1e-12*std::max(1.0, expect.norm()))
            << "lambda " << lambda;

        // the tension form: ks kappa (L - L0) on each edge, no 1/L0
        Points FT(x.size(), Vec3::Zero());
        MembraneForce::New("stretchingTension", m, {{"ks", ks}})->addForces(x, FT);
        Vec3 expectT = Vec3::Zero();
        for (const auto& e : m.edges())
        {
            if (e[0] != 0 && e[1] != 0) continue;
            const int o = e[0] == 0 ? e[1] : e[0];
            const double L0 = (m.points()[o] - m.points()[0]).norm();
            const Vec3 d = x[o] - x[0];
            expectT += ks*kappa(lambda)*(lambda - 1)*L0*d.normalized();
        }
        EXPECT_LT((FT[0] - expectT).norm(), 1e-12*std::max(1.0, expectT.norm()))
            << "tension form, lambda " << lambda;
    }
}


TEST(MembraneForces, stretchingTensionIsTheSameOnAnyMesh)
{
    // A sphere of radius R stretched uniformly by lambda. A network of
    // springs of stiffness k (the tension form's ks) on a regular
    // triangular mesh of edge a = lambda L0 carries the isotropic tension
    // tau = sqrt(3) f/a, f = ks kappa(lambda) (lambda - 1) L0 (the virial
    // of 3 bonds per vertex of area sqrt(3)/2 a^2), whatever L0: the
    // membrane pulls inwards with a total of
    //     sum_i F_i . (-x_i/|x_i|) = 2 tau/(lambda R) 4 pi (lambda R)^2
    //                              = 8 sqrt(3) pi R ks kappa (lambda - 1).
    // The sphere meshes have 12 five-fold vertices and uneven edges:
    // measured 1.010, 1.036 and 1.036 times that on 300, 1200 and 4800
    // points (asserted within 5%, and within 4% of each other). The
    // seed's form (ks/L0 per spring), given ks times the mean edge of the
    // 300-point mesh so that both agree there, grows as 1/L0: 1.00, 2.03
    // and 4.07 times (asserted: 3.5 to 4.5 from 300 to 4800 points)
    const double R = 4, lambda = 1.05, ks = 0.01;
    const double kappa =
        (std::sqrt(lambda) + 1/(lambda*lambda*std::sqrt(lambda)))
       /(lambda + 1/(lambda*lambda*lambda));
    const double expect = 8*std::sqrt(3.0)*M_PI*R*ks*kappa*(lambda - 1);
    auto inward = [&](const char* term, const TriMesh& m, const double k)
    {
        Points x = m.points();
        for (Vec3& p : x) p *= lambda;
        Points F(x.size(), Vec3::Zero());
        MembraneForce::New(term, m, {{"ks", k}})->addForces(x, F);
        double sum = 0;
        for (std::size_t i = 0; i < x.size(); ++i) sum -= F[i].dot(x[i].normalized());
        return sum;
    };
    auto meanEdge = [](const TriMesh& m)
    {
        double s = 0;
        for (const auto& e : m.edges()) s += (m.points()[e[1]] - m.points()[e[0]]).norm();
        return s/double(m.edges().size());
    };
    const double L300 = meanEdge(sphere(R, 300));
    std::vector<double> tension, seed;
    for (const int n : {300, 1200, 4800})
    {
        const TriMesh m = sphere(R, n);
        tension.push_back(inward("stretchingTension", m, ks));
        seed.push_back(inward("stretching", m, ks*L300));
        std::cout << n << " points (mean edge " << meanEdge(m) << "): tension form "
                  << tension.back()/expect << " of the regular network's, seed's form "
                  << seed.back()/expect << '\n';
        EXPECT_NEAR(tension.back()/expect, 1.0, 0.05) << n << " points";
    }
    const auto range = std::minmax_element(tension.begin(), tension.end());
    EXPECT_LT(*range.second/ *range.first - 1, 0.04);
    EXPECT_GT(seed.back()/seed.front(), 3.5);
    EXPECT_LT(seed.back()/seed.front(), 4.5);
}


TEST(MembraneForces, bendingIsTheAngleGradient)
{
    // One hinge of a tetrahedron, deformed: the force of each hinge is
    // -kb (theta - theta0)/theta0 hbar grad theta; check grad by central
    // differences of dihedralAngle over all hinges summed.
    Points p0 =
    {
        Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.3, 1, 0), Vec3(0.4, 0.3, 1)
    };
    std::vector<Triangle> tri = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
    const TriMesh m(p0, tri);
    const double kb = 0.9;
    auto f = MembraneForce::New("bending", m, {{"kb", kb}});

    Points x = {Vec3(0.05, -0.1, 0), Vec3(1.2, 0.1, -0.05),
                Vec3(0.2, 0.9, 0.1), Vec3(0.5, 0.4, 1.3)};
    Points F(4, Vec3::Zero());
    f->addForces(x, F);

    Points expect(4, Vec3::Zero());
    const double eps = 1e-6;
    for (const Hinge& h : m.hinges())
    {
        const double th0 = dihedralAngle(p0, h);
        const double th = dihedralAngle(x, h);
        const Vec3 e = x[h.b] - x[h.a];
        const double h1 = e.cross(x[h.c] - x[h.a]).norm()/e.norm();
        const double h2 = e.cross(x[h.d] - x[h.a]).norm()/e.norm();
        const double s = -kb*(th - th0)/th0*0.5*(h1 + h2);
        for (int i = 0; i < 4; ++i)
        for (int a = 0; a < 3; ++a)
        {
            Points xp = x, xm = x;
            xp[i][a] += eps;
            xm[i][a] -= eps;
            expect[i][a] +=
                s*(dihedralAngle(xp, h) - dihedralAngle(xm, h))/(2*eps);
        }
    }
    for (int i = 0; i < 4; ++i)
    {
        // central differences: error O(eps^2) ~ 1e-12, rounding 1e-10
        EXPECT_LT((F[i] - expect[i]).norm(), 1e-9) << "point " << i;
    }
}


TEST(MembraneForces, bendingEnergyIsTheEnergyGradient)
{
    // bendingEnergy: F = -grad E with E = (kb/2) sum (theta - theta0)^2
    // over the hinges, by central differences of E (dihedralAngle, not
    // the term's arithmetic) on a strongly deformed red cell and sphere.
    // Central differences with step eps have an error of order eps^2 and
    // a rounding of order 1e-16 E/eps: with eps = 4e-5 (1e-5 of the
    // size), 1e-7 of the largest force covers both (measured below)
    for (const TriMesh& m : {evansFung(3.91, 400), sphere(4, 300)})
    {
        const double kb = 0.7;
        auto f = MembraneForce::New("bendingEnergy", m, {{"kb", kb}});
        const Points x = deform(m.points(), 11, 0.15);
        Points F(x.size(), Vec3::Zero());
        f->addForces(x, F);
        std::vector<double> th0;
        for (const Hinge& h : m.hinges()) th0.push_back(dihedralAngle(m.points(), h));
        auto energy = [&](const Points& y)
        {
            double E = 0;
            for (std::size_t i = 0; i < m.hinges().size(); ++i)
            {
                const double d = dihedralAngle(y, m.hinges()[i]) - th0[i];
                E += 0.5*kb*d*d;
            }
            return E;
        };
        const double eps = 4e-5;
        double worst = 0, largest = 0;
        for (std::size_t i = 0; i < x.size(); i += 7)
        {
            const Vec3 g = minusGradient(energy, x, i, eps);
            worst = std::max(worst, (F[i] - g).norm());
            largest = std::max(largest, F[i].norm());
        }
        std::cout << m.nPoints() << " points: largest difference from -grad E "
                  << worst/largest << " of the largest force " << largest << '\n';
        ASSERT_GT(largest, 1e-2*kb);
        EXPECT_LT(worst, 1e-7*largest);
    }
}


namespace
{

//- The Skalak energy of x from the triangles' edge lengths and areas
//  alone (not the term's frames): tr Cg = sum_i l_i^2 (L_j^2 + L_k^2 -
//  L_i^2)/(8 A0^2) over the edges opposite each vertex (l current, L
//  rest), det Cg = (A/A0)^2
double skalakEnergyByHand
(
    const TriMesh& m, const Points& x, const double Gs, const double C
)
{
    double E = 0;
    for (const Triangle& T : m.triangles())
    {
        double L2[3], l2[3];
        for (int i = 0; i < 3; ++i)
        {
            const int j = T[(i + 1) % 3], k = T[(i + 2) % 3];
            L2[i] = (m.points()[k] - m.points()[j]).squaredNorm();
            l2[i] = (x[k] - x[j]).squaredNorm();
        }
        const auto area = [&](const Points& p)
        {
            return 0.5*(p[T[1]] - p[T[0]]).cross(p[T[2]] - p[T[0]]).norm();
        };
        const double A0 = area(m.points()), A = area(x);
        double tr = 0;
        for (int i = 0; i < 3; ++i)
        {
            tr += l2[i]*(L2[(i + 1) % 3] + L2[(i + 2) % 3] - L2[i]);
        }
        tr /= 8*A0*A0;
        const double I1 = tr - 2, I2 = (A/A0)*(A/A0) - 1;
        E += A0*(0.25*Gs*(I1*I1 + 2*I1 - 2*I2) + 0.25*C*Gs*I2*I2);
    }
    return E;
}

} // namespace


TEST(MembraneForces, skalakIsTheEnergyGradient)
{
    // skalak: F = -grad E of its strain energy, E computed here from edge
    // lengths and areas alone, by central differences on strongly
    // deformed meshes (with a stretch of 1.3 and shears, where the law is
    // far from linear); the term's own energy() is that E to rounding.
    // Central differences with eps = 1e-5 of the size: error of order
    // eps^2, rounding of order 1e-16 E/eps; 1e-7 of the largest force
    // covers both (measured below)
    const double Gs = 0.8, C = 10;
    for (const TriMesh& m : testMeshes())
    {
        auto f = MembraneForce::New("skalak", m, {{"Gs", Gs}, {"C", C}});
        const Points x = deform(m.points(), 23, 0.1);
        Points F(x.size(), Vec3::Zero());
        f->addForces(x, F);
        const double E = skalakEnergyByHand(m, x, Gs, C);
        EXPECT_NEAR(f->energy(x), E, 1e-12*E);
        const double eps = 4e-5;
        double worst = 0, largest = 0;
        const auto energy = [&](const Points& y) { return skalakEnergyByHand(m, y, Gs, C); };
        for (std::size_t i = 0; i < x.size(); i += 11)
        {
            const Vec3 g = minusGradient(energy, x, i, eps);
            worst = std::max(worst, (F[i] - g).norm());
            largest = std::max(largest, F[i].norm());
        }
        std::cout << m.nPoints() << " points: energy " << E << ", largest difference from"
                  << " -grad E " << worst/largest << " of the largest force " << largest << '\n';
        ASSERT_GT(largest, 1e-2*Gs);
        EXPECT_LT(worst, 1e-7*largest);
    }
}


TEST(MembraneForces, skalakUniformStretchIsTheLaw)
{
    // Every point scaled by lambda: every triangle's metric is lambda^2 I,
    // so E(lambda) = S0 W(lambda) exactly (S0 the rest mesh's surface) and
    // the inward pull sum_i F_i . (-X_i) = dE/dlambda = S0 W'(lambda), with
    // I1 = 2 lambda^2 - 2, I2 = lambda^4 - 1; on any mesh, to rounding.
    // At small stretch the law is linear with the area modulus
    // K = Gs (1 + 2 C): W = 2 K (lambda - 1)^2 to first order, so
    // W' = 4 K (lambda - 1); at large stretch it stiffens beyond that
    const double Gs = 0.5, C = 3;
    for (const TriMesh& m : testMeshes())
    {
        auto f = MembraneForce::New("skalak", m, {{"Gs", Gs}, {"C", C}});
        const double S0 = m.surface(m.points());
        for (const double lambda : {1.0 + 1e-4, 1.1, 1.5})
        {
            Points x = m.points();
            for (Vec3& p : x) p *= lambda;
            Points F(x.size(), Vec3::Zero());
            f->addForces(x, F);
            double pull = 0;
            for (std::size_t i = 0; i < x.size(); ++i) pull -= F[i].dot(m.points()[i]);
            const double I1 = 2*lambda*lambda - 2, I2 = std::pow(lambda, 4) - 1;
            const double dI1 = 4*lambda, dI2 = 4*lambda*lambda*lambda;
            const double Wp =
                0.25*Gs*(2*I1*dI1 + 2*dI1 - 2*dI2) + 0.25*C*Gs*2*I2*dI2;
            EXPECT_NEAR(pull, S0*Wp, 1e-12*S0*std::abs(Wp)) << "lambda " << lambda;
            const double linear = S0*4*Gs*(1 + 2*C)*(lambda - 1);
            std::cout << m.nPoints() << " points, lambda " << lambda << ": pull "
                      << pull/linear << " of the linear law's\n";
            if (lambda < 1.001) EXPECT_NEAR(pull/linear, 1.0, 1e-3);
            else EXPECT_GT(pull/linear, 1.0);
        }
    }
}


TEST(MembraneForces, volumeRestoresCompressedCell)
{
    // Membrane-only damped dynamics from a cell compressed to 0.9 of its
    // size (volume -27%): the volume term alone brings the volume back
    const TriMesh m = sphere(4, 400);
    const double V0 = m.volume();
    for (bool allTerms : {false, true})
    {
        CellType type("test", m, 1.0, 0.0);
        type.addForce("volume", {{"kv", 0.5}});
        if (allTerms)
        {
            type.addForce("stretching", {{"ks", 0.05}});
            type.addForce("bending", {{"kb", 0.01}});
            type.addForce("localArea", {{"kal", 0.05}});
            type.addForce("globalArea", {{"kag", 0.5}});
        }
        Points x = m.points();
        for (Vec3& p : x) p *= 0.9;
        Points v(x.size(), Vec3::Zero()), F(x.size());
        const double dt = 0.2, gamma = 0.5;
        for (int it = 0; it < 20000; ++it)
        {
            for (Vec3& f : F) f.setZero();
            type.addElasticForces(x, F);
            for (std::size_t i = 0; i < x.size(); ++i)
            {
                v[i] = (v[i] + dt*F[i])/(1 + gamma*dt);
                x[i] += dt*v[i];
            }
        }
        const double V = m.volume(x);
        std::cout << (allTerms ? "all terms" : "volume only")
                  << ": V/V0 = " << V/V0 << '\n';
        // Damped to rest: the volume error left is the residual motion
        EXPECT_NEAR(V/V0, 1.0, 1e-4);
        if (allTerms)
        {
            double maxDev = 0;
            const Vec3 c = m.centroid(x);
            for (std::size_t i = 0; i < x.size(); ++i)
            {
                maxDev = std::max(maxDev, std::abs((x[i] - c).norm() - 4));
            }
            // with all terms the rest shape itself comes back (r = 4),
            // up to a rigid rotation
            EXPECT_LT(maxDev, 1e-3);
        }
    }
}


TEST(MembraneForces, equilibriumConvergesOrSaysItDiverged)
{
    // A red cell pulled at its rims (the stretching test, lattice units of
    // the tutorial's moduli scale): a pull of the order of the moduli
    // converges to a stretched shape; a pull 1e13 times larger (pN typed
    // as N) overflows, and a NaN residual had been taken as converged
    const TriMesh m = evansFung(3.91, 400);
    CellType type("rbc", m, 1.0, 0.0);
    type.addForce("stretching", {{"ks", 0.005}});
    type.addForce("bending", {{"kb", 0.0005}});
    type.addForce("localArea", {{"kal", 0.01}});
    type.addForce("globalArea", {{"kag", 0.5}});
    type.addForce("volume", {{"kv", 0.5}});
    const Vec3 axis(1, 0, 0);
    const StretchPatches P = patchesByFraction(m.points(), axis, 0.02);
    for (const double f : {0.01, 1e11})
    {
        Points x = m.points();
        const EquilibriumResult r =
            relaxToEquilibrium(type, stretchForces(x.size(), P, axis, f), x, 3e-4*f/P.plus.size());
        std::cout << "pull " << f << ": converged " << r.converged << ", diverged "
                  << r.diverged << ", " << r.iterations << " iterations, axial "
                  << extent(x, axis) << '\n';
        if (f < 1)
        {
            EXPECT_TRUE(r.converged);
            EXPECT_FALSE(r.diverged);
            // stretched along the pull: longer than the rest diameter 7.82
            EXPECT_GT(extent(x, axis), extent(m.points(), axis) + 0.1);
        }
        else
        {
            EXPECT_FALSE(r.converged);
            EXPECT_TRUE(r.diverged);
        }
    }
}


TEST(MembraneForces, stiffnessEstimate)
{
    // A single term: stretching on a sphere, small strains: the largest
    // eigenvalue of the edge-spring Laplacian lies between a third of the
    // largest vertex stiffness sum (ks/L0 per edge; the trace over 3 of that
    // vertex's 3 x 3 diagonal block, a Rayleigh quotient) and twice it
    // (Gershgorin)
    const TriMesh m = sphere(4, 300);
    CellType type("s", m, 1.0, 0.0);
    const double ks = 2.0;
    type.addForce("stretching", {{"ks", ks}});
    double maxRow = 0;
    std::vector<double> row(m.nPoints(), 0);
    for (const auto& e : m.edges())
    {
        const double k = ks/(m.points()[e[1]] - m.points()[e[0]]).norm();
        row[e[0]] += k;
        row[e[1]] += k;
    }
    for (double r : row) maxRow = std::max(maxRow, r);
    const double kMax = type.maxStiffness();
    std::cout << "kMax " << kMax << ", largest row sum " << maxRow << '\n';
    EXPECT_GT(kMax, maxRow/3);   // diagonal block trace/3
    EXPECT_LT(kMax, 2.0*maxRow*1.0001);
}


TEST(MembraneForces, zeroModuliHaveZeroStiffness)
{
    // A term whose modulus is zero has no stiffness: the power iteration
    // finds K v = 0 and must return 0 (it had normalised the zero vector
    // and returned not-a-number, which the solver then printed as its
    // stability number); with a nonzero term beside it, that term's value
    const TriMesh m = sphere(4, 300);
    CellType zero("z", m, 1.0, 0.0);
    zero.addForce("stretching", {{"ks", 0.0}});
    EXPECT_EQ(zero.maxStiffness(), 0.0);
    CellType both("b", m, 1.0, 0.0), one("o", m, 1.0, 0.0);
    both.addForce("stretching", {{"ks", 0.0}});
    both.addForce("bending", {{"kb", 0.01}});
    one.addForce("bending", {{"kb", 0.01}});
    EXPECT_TRUE(std::isfinite(both.maxStiffness()));
    EXPECT_NEAR(both.maxStiffness(), one.maxStiffness(), 1e-9*one.maxStiffness());
}


TEST(MembraneForces, unknownTermNamesTheValidOnes)
{
    const TriMesh m = sphere(4, 100);
    try
    {
        MembraneForce::New("stretchin", m, {{"ks", 1}});
        FAIL() << "no exception";
    }
    catch (const std::invalid_argument& e)
    {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("stretchin"), std::string::npos);
        EXPECT_NE(msg.find("localArea"), std::string::npos);
    }
    EXPECT_THROW(MembraneForce::New("stretching", m, {{"kb", 1}}),
                 std::invalid_argument);
}


// The cells of a type in one batch (CellType::addElasticForces of up to
// batchLanes cells, one per vector lane; ImmersedSystem::advance computes
// them so) get the forces each gets alone, to the last bit on AVX-512
// builds: the per-element arithmetic is the same inline code, summed in
// the same order. Elsewhere GCC may contract multiply-adds differently in
// the scalar ends of the one-cell loops, so 1e-13 of the largest force
// (rounding is 1e-16 of it). The batches hold cells of different
// deformation, one bent past the bending series' range (atan2 in some
// lanes), and 8, 5 and 3 cells (the lanes past them unused); with the
// seed's stretching and bending, with their later forms, and with the
// Skalak law in place of the springs and area terms (as RBCskalak).
TEST(MembraneForces, batchedAsOneByOne)
{
#if defined(__AVX512F__)
    constexpr double sameBits = 0.0;
#else
    constexpr double sameBits = 1e-13;
#endif
    for (const int form : {0, 1, 2})
    for (const TriMesh& m : testMeshes())
    {
        // (1: the later forms of stretching and bending; 2: skalak with
        // the later bending and the volume)
        const bool later = form > 0;
        CellType type("cell", m, 1.0, 1.0);
        if (form == 2)
        {
            type.addForce("skalak", {{"Gs", 1.0}, {"C", 40.0}});
        }
        else
        {
            type.addForce(later ? "stretchingTension" : "stretching", {{"ks", 1.0}});
        }
        type.addForce(later ? "bendingEnergy" : "bending", {{"kb", 0.3}});
        if (form < 2)
        {
            type.addForce("localArea", {{"kal", 2.0}});
            type.addForce("globalArea", {{"kag", 5.0}});
        }
        type.addForce("volume", {{"kv", 7.0}});
        ASSERT_TRUE(type.batches());

        std::vector<Points> x, alone;
        for (int c = 0; c < batchLanes; ++c)
        {
            const double amplitude = c == 2 ? 0.6 : 0.02*(c + 1);
            x.push_back(deform(m.points(), 100 + unsigned(c), amplitude));
            alone.emplace_back(m.nPoints(), Vec3(0.5, -1, 2));
            type.addElasticForces(x.back(), alone.back());
        }
        double scale = 0;
        for (const Points& F : alone)
        {
            for (const Vec3& f : F) scale = std::max(scale, (f - Vec3(0.5, -1, 2)).norm());
        }
        ASSERT_GT(scale, 0);

        for (const int n : {batchLanes, 5, CellType::minBatch})
        {
            std::vector<Points> batched(std::size_t(n), Points(m.nPoints(), Vec3(0.5, -1, 2)));
            const Points* xs[batchLanes];
            Points* Fs[batchLanes];
            for (int c = 0; c < n; ++c)
            {
                xs[c] = &x[std::size_t(c)];
                Fs[c] = &batched[std::size_t(c)];
            }
            type.addElasticForces(xs, Fs, n);
            double d = 0;
            for (int c = 0; c < n; ++c)
            {
                for (std::size_t j = 0; j < m.nPoints(); ++j)
                {
                    d = std::max(d, (batched[std::size_t(c)][j] - alone[std::size_t(c)][j]).norm());
                }
            }
            EXPECT_LE(d, sameBits*scale)
                << m.nPoints() << " points, " << n << " cells"
                << (form == 2 ? ", skalak" : later ? ", later forms" : "");
        }
    }
}


// The seed's own forms (MODEL.md section 4), offered by name beside the
// balanced defaults: bendingSeed, localAreaSeed, globalAreaSeed. Each by
// hand from positions alone (cross products and dihedralAngle, not the
// Shape the terms read), zero at rest, and with the properties the seed's
// forms have: bending has no net force (a torque where the mesh is
// distorted), the area terms a net force unless the triangles are
// equilateral, where they equal the balanced terms.
namespace
{

//- Unit outward normal of triangle t of mesh m at x
Vec3 unitNormal(const TriMesh& m, const Points& x, const int t)
{
    const Triangle& T = m.triangles()[std::size_t(t)];
    return (x[T[1]] - x[T[0]]).cross(x[T[2]] - x[T[0]]).normalized();
}

Points seedBendingByHand(const TriMesh& m, const Points& x, const double kb)
{
    Points F(x.size(), Vec3::Zero());
    for (const Hinge& h : m.hinges())
    {
        const double th0 = dihedralAngle(m.points(), h);
        const double k = -kb*(dihedralAngle(x, h) - th0)/th0;
        const Vec3 Fc = k*unitNormal(m, x, h.t1), Fd = k*unitNormal(m, x, h.t2);
        F[h.c] += Fc;
        F[h.d] += Fd;
        F[h.a] -= 0.5*(Fc + Fd);
        F[h.b] -= 0.5*(Fc + Fd);
    }
    return F;
}

double area(const TriMesh& m, const Points& x, const Triangle& T)
{
    return 0.5*(x[T[1]] - x[T[0]]).cross(x[T[2]] - x[T[0]]).norm();
}

//- The seed's area force: coefficient(t) along centroid -> vertex
template<class C>
Points seedAreaByHand(const TriMesh& m, const Points& x, const C& coefficient)
{
    Points F(x.size(), Vec3::Zero());
    for (std::size_t t = 0; t < m.triangles().size(); ++t)
    {
        const Triangle& T = m.triangles()[t];
        const Vec3 c = (x[T[0]] + x[T[1]] + x[T[2]])/3;
        for (const int k : T) F[k] += coefficient(t)*(x[k] - c).normalized();
    }
    return F;
}

double maxDifference(const Points& a, const Points& b)
{
    double d = 0;
    for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).norm());
    return d;
}

double maxNorm(const Points& a)
{
    double d = 0;
    for (const Vec3& v : a) d = std::max(d, v.norm());
    return d;
}

Points forcesOf(const char* term, const TriMesh& m, const Points& x, const Moduli& k)
{
    Points F(x.size(), Vec3::Zero());
    MembraneForce::New(term, m, k)->addForces(x, F);
    return F;
}

} // namespace


TEST(MembraneForces, seedFormsByHand)
{
    for (const TriMesh& m : testMeshes())
    {
        const Points x = deform(m.points(), 11, 0.1);
        std::vector<double> S0;
        double S0tot = 0, Stot = 0;
        for (const Triangle& T : m.triangles())
        {
            S0.push_back(area(m, m.points(), T));
            S0tot += S0.back();
            Stot += area(m, x, T);
        }
        const double kb = 0.7, kal = 1.3, kag = 2.1;

        const Points Fb = forcesOf("bendingSeed", m, x, {{"kb", kb}});
        const Points Eb = seedBendingByHand(m, x, kb);
        const Points Fl = forcesOf("localAreaSeed", m, x, {{"kal", kal}});
        const Points El = seedAreaByHand(m, x, [&](std::size_t t)
        {
            const double S = area(m, x, m.triangles()[t]);
            return -kal*(S - S0[t])/S;
        });
        const Points Fg = forcesOf("globalAreaSeed", m, x, {{"kag", kag}});
        const Points Eg = seedAreaByHand(m, x, [&](std::size_t)
        {
            return -kag*(Stot - S0tot)/Stot;
        });
        // The same sums in another order: rounding, 1e-12 of the largest
        for (const auto& [name, F, E] :
             {std::tuple<const char*, const Points&, const Points&>{"bendingSeed", Fb, Eb},
              {"localAreaSeed", Fl, El}, {"globalAreaSeed", Fg, Eg}})
        {
            ASSERT_GT(maxNorm(E), 1e-3) << name << ": the deformation must load it";
            EXPECT_LT(maxDifference(F, E), 1e-12*maxNorm(E)) << name;
            EXPECT_LT(maxNorm(forcesOf(name, m, m.points(), modulusFor(name))), 1e-12)
                << name << " at rest";
        }

        // Net force: none for bending (each hinge's reaction is its
        // action); the area terms' unit vectors do not sum to zero on a
        // distorted triangle (measured 1e-3 to 1e-2 of sum|F| here)
        const auto net = [](const Points& F)
        {
            Vec3 s = Vec3::Zero();
            double a = 0;
            for (const Vec3& f : F) { s += f; a += f.norm(); }
            return s.norm()/a;
        };
        EXPECT_LT(net(Fb), 1e-13);
        EXPECT_GT(net(Fl), 1e-5);
        std::cout << m.nPoints() << " points: |sum F|/sum|F| bendingSeed "
                  << net(Fb) << ", localAreaSeed " << net(Fl)
                  << ", globalAreaSeed " << net(Fg) << '\n';
    }
}


TEST(MembraneForces, seedAreaFormsAreTheBalancedOnEquilateralTriangles)
{
    // A regular tetrahedron scaled by 1.2: every triangle equilateral, so
    // the seed's unit vectors are the balanced weights (A - T)/t_rms
    const double s = 1/std::sqrt(2.0);
    const Points p0 =
        {Vec3(1, 0, -s), Vec3(-1, 0, -s), Vec3(0, 1, s), Vec3(0, -1, s)};
    std::vector<Triangle> tri = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
    const TriMesh m(p0, tri);
    Points x = p0;
    for (Vec3& p : x) p *= 1.2;
    for (const auto& [seed, balanced, k] :
         {std::tuple<const char*, const char*, const char*>
             {"localAreaSeed", "localArea", "kal"}, {"globalAreaSeed", "globalArea", "kag"}})
    {
        const Points a = forcesOf(seed, m, x, {{k, 1.0}});
        const Points b = forcesOf(balanced, m, x, {{k, 1.0}});
        ASSERT_GT(maxNorm(b), 0.1) << balanced;
        EXPECT_LT(maxDifference(a, b), 1e-13*maxNorm(b)) << seed;
    }
}


TEST(MembraneForces, seedBendingRestoresTheAngle)
{
    // The tetrahedron of bendingIsTheAngleGradient with its apex moved:
    // each hinge's force on its off-edge vertices points along -dev times
    // their outward normal, so that moving the points a little along the
    // forces brings every dihedral angle towards rest
    Points p0 =
    {
        Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.3, 1, 0), Vec3(0.4, 0.3, 1)
    };
    std::vector<Triangle> tri = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
    const TriMesh m(p0, tri);
    Points x = p0;
    x[3] += Vec3(0.1, -0.05, 0.3);
    const Points F = forcesOf("bendingSeed", m, x, {{"kb", 1.0}});
    double dev = 0, devAfter = 0;
    Points y = x;
    for (std::size_t i = 0; i < x.size(); ++i) y[i] += 1e-4*F[i];
    for (const Hinge& h : m.hinges())
    {
        const double th0 = dihedralAngle(p0, h);
        dev += std::pow(dihedralAngle(x, h) - th0, 2)/th0;
        devAfter += std::pow(dihedralAngle(y, h) - th0, 2)/th0;
    }
    ASSERT_GT(dev, 1e-4);
    EXPECT_LT(devAfter, dev);
}


// The default area and volume terms by hand, from positions alone: a
// modulus off by a factor, or a weight off its length, fails here (the
// identities above hold for any scale)
TEST(MembraneForces, areaAndVolumeTermsByHand)
{
    for (const TriMesh& m : testMeshes())
    {
        const Points x = deform(m.points(), 13, 0.1);
        std::vector<double> S0;
        double S0tot = 0, Stot = 0, V0 = 0, V = 0;
        const auto volumeOf = [&m](const Points& p)
        {
            double v = 0;
            for (const Triangle& T : m.triangles())
            {
                v += p[T[0]].dot(p[T[1]].cross(p[T[2]]))/6;
            }
            return v;
        };
        for (const Triangle& T : m.triangles())
        {
            S0.push_back(area(m, m.points(), T));
            S0tot += S0.back();
            Stot += area(m, x, T);
        }
        V0 = volumeOf(m.points());
        V = volumeOf(x);
        const double kal = 1.3, kag = 2.1, kv = 0.9;

        // balanced weights: w_k = (X_k - T)/t_rms, t_rms^2 the mean of the
        // three squared centroid distances
        const auto balanced = [&](const auto& coefficient)
        {
            Points F(x.size(), Vec3::Zero());
            for (std::size_t t = 0; t < m.triangles().size(); ++t)
            {
                const Triangle& T = m.triangles()[t];
                const Vec3 c = (x[T[0]] + x[T[1]] + x[T[2]])/3;
                double t2 = 0;
                for (const int k : T) t2 += (x[k] - c).squaredNorm()/3;
                for (const int k : T) F[k] += coefficient(t)*(x[k] - c)/std::sqrt(t2);
            }
            return F;
        };
        const Points El = balanced([&](std::size_t t)
        {
            const double S = area(m, x, m.triangles()[t]);
            return -kal*(S - S0[t])/S;
        });
        const Points Eg = balanced([&](std::size_t)
        {
            return -kag*(Stot - S0tot)/Stot;
        });
        Points Ev(x.size(), Vec3::Zero());
        for (const Triangle& T : m.triangles())
        {
            // S n = (B - A) x (C - A)/2, a third on each vertex
            const Vec3 Sn = 0.5*(x[T[1]] - x[T[0]]).cross(x[T[2]] - x[T[0]]);
            for (const int k : T) Ev[k] += -kv*(V - V0)/V0*Sn/3;
        }
        for (const auto& [name, k, E] :
             {std::tuple<const char*, Moduli, const Points&>{"localArea", {{"kal", kal}}, El},
              {"globalArea", {{"kag", kag}}, Eg}, {"volume", {{"kv", kv}}, Ev}})
        {
            const Points F = forcesOf(name, m, x, k);
            ASSERT_GT(maxNorm(E), 1e-3) << name << ": the deformation must load it";
            EXPECT_LT(maxDifference(F, E), 1e-12*maxNorm(E)) << name;
        }
    }
}
