// Collision models: exact mass conservation, momentum change equal to the
// force (Guo), force moments, selection and bad input.
#include "BGK.H"
#include "TRT.H"
#include "Lattice.H"
#include "LbmSolver.H"

#include <gtest/gtest.h>
#include <random>

using namespace rbc::lbm;

namespace
{

template<class Model>
void checkConservation(const Model& m)
{
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> d(-0.01, 0.01);
    for (int trial = 0; trial < 50; ++trial)
    {
        double f[19];
        const double u0[3] = {d(gen), d(gen), d(gen)};
        for (int q = 0; q < 19; ++q)
        {
            f[q] = D3Q19::equilibrium(q, 1.0 + d(gen), u0[0], u0[1], u0[2])
                 + 0.01*D3Q19::w[q]*d(gen);
        }
        const double F[3] = {d(gen)*0.1, d(gen)*0.1, d(gen)*0.1};
        double rho = 0, mom[3] = {0, 0, 0};
        for (int q = 0; q < 19; ++q)
        {
            rho += f[q];
            mom[0] += D3Q19::cx[q]*f[q];
            mom[1] += D3Q19::cy[q]*f[q];
            mom[2] += D3Q19::cz[q]*f[q];
        }
        const double u[3] =
            {(mom[0] + 0.5*F[0])/rho, (mom[1] + 0.5*F[1])/rho, (mom[2] + 0.5*F[2])/rho};
        m.collide(f, rho, u, F);
        double rho2 = 0, mom2[3] = {0, 0, 0};
        for (int q = 0; q < 19; ++q)
        {
            rho2 += f[q];
            mom2[0] += D3Q19::cx[q]*f[q];
            mom2[1] += D3Q19::cy[q]*f[q];
            mom2[2] += D3Q19::cz[q]*f[q];
        }
        // Mass: exactly; momentum changes by exactly F (Guo). Rounding of
        // 19 O(1) terms: 1e-15.
        EXPECT_NEAR(rho2, rho, 2e-15);
        for (int a = 0; a < 3; ++a) EXPECT_NEAR(mom2[a] - mom[a], F[a], 2e-15);
    }
}

template<class Model>
void checkEquilibriumFixedPoint(const Model& m)
{
    // At F = 0, the equilibrium is a fixed point of the collision
    const double u[3] = {0.02, 0.01, -0.03};
    double f[19], f0[19];
    for (int q = 0; q < 19; ++q)
        f[q] = f0[q] = D3Q19::equilibrium(q, 1.01, u[0], u[1], u[2]);
    const double F[3] = {0, 0, 0};
    m.collide(f, 1.01, u, F);
    for (int q = 0; q < 19; ++q) EXPECT_NEAR(f[q], f0[q], 1e-16);
}

}

TEST(Collision, BGKConservesMassAndMomentum)
{
    for (double tau : {0.51, 0.8, 1.0, 2.5})
    {
        BGK m({{"tau", tau}});
        checkConservation(m);
        checkEquilibriumFixedPoint(m);
    }
}

TEST(Collision, TRTConservesMassAndMomentum)
{
    for (double tau : {0.51, 0.8, 1.0, 2.5})
    {
        for (double magic : {3.0/16.0, 0.25, 1.0/12.0})
        {
            TRT m({{"tau", tau}, {"magic", magic}});
            checkConservation(m);
            checkEquilibriumFixedPoint(m);
        }
    }
}

TEST(Collision, TRTWithSymmetricMagicIsBGK)
{
    // Lambda = (tau - 1/2)^2 gives tau- = tau: TRT reduces to BGK
    const double tau = 0.8;
    TRT t({{"tau", tau}, {"magic", (tau - 0.5)*(tau - 0.5)}});
    BGK b({{"tau", tau}});
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> d(0.0, 0.1);
    double f1[19], f2[19];
    for (int q = 0; q < 19; ++q) f1[q] = f2[q] = d(gen);
    const double u[3] = {0.01, 0.02, 0.03}, F[3] = {1e-3, -2e-3, 5e-4};
    t.collide(f1, 1.0, u, F);
    b.collide(f2, 1.0, u, F);
    for (int q = 0; q < 19; ++q) EXPECT_NEAR(f1[q], f2[q], 1e-15);
}

TEST(Collision, BGKIsTheSeedsEquation1)
{
    // BGK runs TRT's pair form with omega- = omega+; against the seed's
    // Eq. (1) written out term by term,
    //     f* = f - (f - feq)/tau + (1 - 1/(2 tau)) w [3 (e - u) + 9 (e.u) e].F,
    // on random populations, for several tau, with a force: the two
    // orders of the arithmetic agree to rounding (values of order 0.1,
    // a dozen operations: 2e-15)
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> d(0.0, 0.1);
    for (const double tau : {0.55, 0.8, 1.0, 2.5})
    {
        BGK b({{"tau", tau}});
        double f[19], ref[19];
        double rho = 0;
        for (int q = 0; q < 19; ++q) { f[q] = d(gen); rho += f[q]; }
        const double u[3] = {0.02, -0.01, 0.03}, F[3] = {1e-3, -2e-3, 5e-4};
        const double uu = u[0]*u[0] + u[1]*u[1] + u[2]*u[2];
        for (int q = 0; q < 19; ++q)
        {
            const double e[3] = {double(D3Q19::cx[q]), double(D3Q19::cy[q]), double(D3Q19::cz[q])};
            const double eu = e[0]*u[0] + e[1]*u[1] + e[2]*u[2];
            const double feq = D3Q19::w[q]*rho*(1 + 3*eu + 4.5*eu*eu - 1.5*uu);
            double S = 0;
            for (int a = 0; a < 3; ++a) S += (3*(e[a] - u[a]) + 9*eu*e[a])*F[a];
            S *= D3Q19::w[q];
            ref[q] = f[q] - (f[q] - feq)/tau + (1 - 0.5/tau)*S;
        }
        b.collide(f, rho, u, F);
        for (int q = 0; q < 19; ++q) EXPECT_NEAR(f[q], ref[q], 2e-15) << "tau " << tau << " q " << q;
    }
}

namespace
{

template<class Model>
void checkForceMoments(const Model& m, const double omegaPlus, const double omegaMinus)
{
    // The force's share of the models' collision, Delta = collide(f, F) -
    // collide(f, 0) at the same f, rho and u: the Guo source
    // S = w[3(e - u) + 9(e.u)e].F relaxed as TRT relaxes, its even part by
    // 1 - w+/2 and its odd part by 1 - w-/2 (BGK: both 1/tau). Moments
    // (Guo et al. 2002, Eq. 20): zeroth 0, first (1 - w-/2) F, second
    // (1 - w+/2)(u F + F u). Values of order 1e-3, rounding 1e-17: 1e-15.
    // A model without the 9(e.u)e term misses the second moment by u F + F u
    // (about 1e-3).
    const double u[3] = {0.05, -0.03, 0.02}, F[3] = {0.01, 0.02, -0.015};
    const double zero[3] = {0, 0, 0};
    const double rho = 1.02;
    double f[19], g[19];
    for (int q = 0; q < 19; ++q)
    {
        f[q] = g[q] = D3Q19::equilibrium(q, rho, u[0], u[1], u[2])
                    + 1e-3*D3Q19::w[q]*((q*7) % 5 - 2);
    }
    m.collide(f, rho, u, F);
    m.collide(g, rho, u, zero);
    double m0 = 0, m1[3] = {0, 0, 0}, m2[3][3] = {};
    const int* cc[3] = {D3Q19::cx, D3Q19::cy, D3Q19::cz};
    for (int q = 0; q < 19; ++q)
    {
        const double S = f[q] - g[q];
        m0 += S;
        for (int a = 0; a < 3; ++a)
        {
            m1[a] += S*cc[a][q];
            for (int b = 0; b < 3; ++b) m2[a][b] += S*cc[a][q]*cc[b][q];
        }
    }
    EXPECT_NEAR(m0, 0, 1e-15);
    for (int a = 0; a < 3; ++a)
    {
        EXPECT_NEAR(m1[a], (1 - 0.5*omegaMinus)*F[a], 1e-15);
        for (int b = 0; b < 3; ++b)
        {
            EXPECT_NEAR
            (
                m2[a][b], (1 - 0.5*omegaPlus)*(u[a]*F[b] + F[a]*u[b]), 1e-15
            ) << "second moment " << a << b;
        }
    }
}

}

TEST(Collision, GuoForceMoments)
{
    for (double tau : {0.51, 0.8, 1.0, 2.5})
    {
        checkForceMoments(BGK({{"tau", tau}}), 1/tau, 1/tau);
        for (double magic : {3.0/16.0, 0.25})
        {
            const TRT t({{"tau", tau}, {"magic", magic}});
            // w- from the magic parameter (tau- - 1/2)(tau - 1/2) = magic
            const double omegaMinus = 1/(0.5 + magic/(tau - 0.5));
            EXPECT_NEAR(t.omegaMinus(), omegaMinus, 1e-15);
            checkForceMoments(t, 1/tau, omegaMinus);
        }
    }
}


TEST(Collision, SelectionAndBadInput)
{
    auto m = CollisionModel::New("TRT", {{"tau", 0.9}});
    EXPECT_EQ(m->type(), "TRT");
    EXPECT_NEAR(m->nu(), 0.4/3.0, 1e-15);
    EXPECT_EQ(CollisionModel::New("BGK", {{"tau", 0.9}})->type(), "BGK");
    EXPECT_THROW(CollisionModel::New("MRT", {{"tau", 0.9}}), std::invalid_argument);
    EXPECT_THROW(CollisionModel::New("BGK", {{"tau", 0.5}}), std::invalid_argument);
    EXPECT_THROW(CollisionModel::New("TRT", {{"tau", 0.49}}), std::invalid_argument);
    EXPECT_THROW(CollisionModel::New("TRT", {}), std::invalid_argument);
    EXPECT_THROW(CollisionModel::New("TRT", {{"tau", 0.8}, {"magic", -1.0}}),
                 std::invalid_argument);
}

TEST(Collision, PeriodicBoxBodyForceMomentum)
{
    // Fully periodic box: each step adds exactly N g of momentum and keeps
    // the mass; uniform flow stays uniform.
    Lattice lat({6, 5, 4}, {true, true, true});
    lat.setAllFluid();
    lat.finaliseGeometry();
    lat.initialise(1.0, {0.01, 0.0, -0.005});
    LbmSolver s(lat, CollisionModel::New("TRT", {{"tau", 0.7}}));
    const std::array<double, 3> g{1e-5, 2e-6, 0};
    s.setBodyForce(g);
    const double N = 6*5*4;
    const auto p0 = lat.totalMomentum();
    const double m0 = lat.totalMass();
    for (int n = 0; n < 100; ++n) s.step();
    const auto p1 = lat.totalMomentum();
    EXPECT_NEAR(lat.totalMass(), m0, 1e-12);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(p1[a] - p0[a], 100*N*g[a], 1e-12);
    double rho;
    std::array<double, 3> u, u2;
    s.moments(0, 0, 0, rho, u);
    s.moments(5, 4, 3, rho, u2);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(u[a], u2[a], 1e-15);
    // Half-force velocity after 100 steps: u0 + 99.5 g (rho = 1)
    EXPECT_NEAR(u[0], 0.01 + 99.5*g[0], 1e-13);
}
