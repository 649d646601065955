// Body-force driven plane Poiseuille flow between halfway bounce-back walls
// (MODEL.md section 2): u(y) = g y (H - y)/(2 nu), y from the wall, node j
// at y = j + 1/2. With halfway bounce-back the lattice solution is this
// parabola plus a uniform slip u_s = (16 Lambda - 3) g/(24 nu).
#include "flowHelpers.H"

#include <gtest/gtest.h>
#include <cstdio>
#include <vector>

using namespace rbcTest;

namespace
{

struct Result
{
    double l2;      //!< relative L2 error against the no-slip parabola
    double l2Slip;  //!< ... against parabola + predicted slip
    long steps;
};

Result poiseuille
(
    const std::string& model,
    double tau,
    double magic,
    int H,
    Storage storage = Storage::Double,
    Arithmetic arithmetic = Arithmetic::Double
)
{
    // (single arithmetic: with the AA scheme, Block::setArithmetic)
    Lattice lat
    (
        {1, H, 1}, {true, false, true}, storage,
        arithmetic == Arithmetic::Single ? Scheme::AA : Scheme::AB
    );
    lat.setArithmetic(arithmetic);
    Options o{{"tau", tau}};
    if (model == "TRT") o["magic"] = magic;
    LbmSolver s(lat, CollisionModel::New(model, o));
    periodicChannel(lat, s.addBoundary(BoundaryCondition::New("bounceBack", "walls")));
    lat.initialise(1.0, {0, 0, 0});
    s.buildLinks();

    const double nu = (tau - 0.5)/3.0;
    const double uMax = 0.01;
    const double g = 8.0*nu*uMax/(H*H);
    s.setBodyForce({g, 0, 0});

    auto sumU = [&]
    {
        double su = 0, rho;
        std::array<double, 3> u;
        for (int j = 0; j < H; ++j) { s.moments(0, j, 0, rho, u); su += u[0]; }
        return su;
    };
    // single storage: steady to its own rounding (7 digits of f - w)
    Result r
    {
        0, 0,
        runToSteady(s, sumU, storage == Storage::Single ? 1e-9 : 1e-12)
    };

    const double Lam = (model == "TRT") ? magic : (tau - 0.5)*(tau - 0.5);
    const double us = (16.0*Lam - 3.0)*g/(24.0*nu);
    double e = 0, eS = 0, n = 0;
    for (int j = 0; j < H; ++j)
    {
        double rho;
        std::array<double, 3> u;
        s.moments(0, j, 0, rho, u);
        const double y = j + 0.5;
        const double ua = g*y*(H - y)/(2.0*nu);
        e += (u[0] - ua)*(u[0] - ua);
        eS += (u[0] - ua - us)*(u[0] - ua - us);
        n += ua*ua;
    }
    r.l2 = std::sqrt(e/n);
    r.l2Slip = std::sqrt(eS/n);
    return r;
}

}

TEST(Poiseuille, TRTMagicIsExact)
{
    // Lambda = 3/16: walls exactly midway for any tau; the parabola is
    // reproduced to the steady-state tolerance. Asserted below 1e-3 (the
    // issue's bound) and 1e-8 (the magic parameter's exactness); measured
    // values are printed (7e-12 at tau 0.55 to 4e-15 at tau 2).
    for (double tau : {0.55, 0.8, 1.2, 2.0})
    {
        const Result r = poiseuille("TRT", tau, 3.0/16.0, 16);
        std::printf("TRT 3/16 tau %.2f H 16: L2 %.3e (%ld steps)\n", tau, r.l2, r.steps);
        EXPECT_LT(r.l2, 1e-3);
        EXPECT_LT(r.l2, 1e-8);   // exactness of the magic parameter
    }
}

TEST(Poiseuille, BGKSlipAsPredicted)
{
    // BGK: a tau-dependent slip; the profile minus the predicted slip
    // matches the parabola to 1e-8, while the no-slip error is the slip's
    for (double tau : {0.6, 0.8, 1.5})
    {
        const Result r = poiseuille("BGK", tau, 0, 16);
        std::printf("BGK tau %.2f H 16: L2 no-slip %.3e, with slip %.3e\n",
                    tau, r.l2, r.l2Slip);
        EXPECT_LT(r.l2Slip, 1e-8);
    }
    // and tau = 1/2 + sqrt(3)/4 is BGK's own magic value
    EXPECT_LT(poiseuille("BGK", 0.5 + std::sqrt(3.0)/4.0, 0, 16).l2, 1e-8);
}

TEST(Poiseuille, SecondOrderConvergence)
{
    // Diffusive scaling (fixed tau, dt ~ dx^2) at a non-magic TRT
    // parameter (Lambda = 1/4, BGK's value at tau = 1): the error is the
    // wall slip, O(dx^2). Order from three resolutions >= 1.9.
    std::vector<int> Hs{8, 16, 32};
    std::vector<double> err;
    for (int H : Hs) err.push_back(poiseuille("TRT", 1.0, 0.25, H).l2);
    for (std::size_t i = 0; i + 1 < Hs.size(); ++i)
    {
        const double order = std::log(err[i]/err[i + 1])/std::log(2.0);
        std::printf("H %d -> %d: L2 %.3e -> %.3e, order %.3f\n",
                    Hs[i], Hs[i + 1], err[i], err[i + 1], order);
        EXPECT_GE(order, 1.9);
    }
}

TEST(Poiseuille, SingleStorageCost)
{
    // Populations stored in single precision as f - w_q (arithmetic in
    // double): the stored values are of the order of u and the density
    // deviation, so each store keeps about 7 digits of them, not of w_q.
    // In a steady state the roundings repeat at every step and act as a
    // small systematic source over the diffusion time H^2/nu: the error
    // grows like H^2 (measured 4.0e-6 at H 16 and 1.6e-5 at H 32 with
    // u_max 0.01; the double error is below 1e-8). Asserted: L2 below
    // 1e-5 (H/16)^2, 2.5 times the measured values.
    for (int H : {16, 32})
    {
        const Result d = poiseuille("TRT", 0.8, 3.0/16.0, H);
        const Result f = poiseuille("TRT", 0.8, 3.0/16.0, H, Storage::Single);
        std::printf("TRT 3/16 tau 0.80 H %d: L2 double %.3e, single %.3e\n",
                    H, d.l2, f.l2);
        EXPECT_LT(d.l2, 1e-8);
        EXPECT_LT(f.l2, 1e-5*(H/16.0)*(H/16.0));
    }
}

TEST(Poiseuille, SingleArithmeticCost)
{
    // The collision in float as well (Arithmetic::Single, AA). Each of
    // its operations rounds at the storage's relative 6e-8, on terms of
    // the size of f - w, so the steady state carries a few such roundings
    // a step instead of one: measured 1.8e-5 at H 16 and 4.5e-5 at H 32
    // (4.5 and 2.8 times single storage's; 2.1e-5 and 6.5e-5 before the
    // relaxation took the pairs' sums and differences). Asserted: L2
    // below 5e-5 (H/16)^2, 2.8 and 4.4 times the measured values.
    for (int H : {16, 32})
    {
        const Result f = poiseuille("TRT", 0.8, 3.0/16.0, H, Storage::Single);
        const Result a =
            poiseuille("TRT", 0.8, 3.0/16.0, H, Storage::Single, Arithmetic::Single);
        std::printf("TRT 3/16 tau 0.80 H %d: L2 single storage %.3e, single arithmetic %.3e\n",
                    H, f.l2, a.l2);
        EXPECT_LT(a.l2, 5e-5*(H/16.0)*(H/16.0));
    }
}
