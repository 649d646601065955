// Rectangular duct |y| <= a, |z| <= b driven by a body force (pressure
// gradient) against the series solution (White, Viscous Fluid Flow; MODEL.md
// section 2). TRT, Lambda = 3/16, walls halfway.
#include "flowHelpers.H"

#include <gtest/gtest.h>
#include <cstdio>
#include <vector>

using namespace rbcTest;

namespace
{

const double pi = 3.14159265358979323846;

//- Series solution, G/mu = g/nu (rho = 1), |y| <= a, |z| <= b
double ductU(double y, double z, double a, double b, double gOverNu)
{
    double s = 0;
    for (int n = 1; n < 400; n += 2)
    {
        const double sgn = ((n - 1)/2 % 2) ? -1.0 : 1.0;
        s += sgn/(double(n)*n*n)
           *(1.0 - std::cosh(n*pi*z/(2*a))/std::cosh(n*pi*b/(2*a)))
           *std::cos(n*pi*y/(2*a));
    }
    return 16.0*a*a*gOverNu/(pi*pi*pi)*s;
}

struct DuctResult { double centreErr, l2; };

DuctResult duct(int ny, int nz)
{
    Lattice lat({1, ny, nz}, {true, false, false});
    const double tau = 0.9;
    LbmSolver s(lat, CollisionModel::New("TRT", {{"tau", tau}}));
    periodicChannel(lat, s.addBoundary(BoundaryCondition::New("bounceBack", "walls")));
    lat.initialise(1.0, {0, 0, 0});
    s.buildLinks();
    const double nu = (tau - 0.5)/3.0;
    const double a = 0.5*ny, b = 0.5*nz;
    const double g = 0.02*nu/(0.073671*ny*ny);   // u_max about 0.02 (square)
    s.setBodyForce({g, 0, 0});
    auto sumU = [&]
    {
        double su = 0, rho;
        std::array<double, 3> u;
        for (int k = 0; k < nz; ++k)
            for (int j = 0; j < ny; ++j) { s.moments(0, j, k, rho, u); su += u[0]; }
        return su;
    };
    runToSteady(s, sumU, 1e-11);

    double e = 0, n = 0;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
        {
            double rho;
            std::array<double, 3> u;
            s.moments(0, j, k, rho, u);
            const double ua = ductU(j + 0.5 - a, k + 0.5 - b, a, b, g/nu);
            e += (u[0] - ua)*(u[0] - ua);
            n += ua*ua;
        }
    // centreline: even counts have no node on it; average the 4 (or 2)
    double uc = 0, w = 0;
    for (int k = (nz - 1)/2; k <= nz/2; ++k)
        for (int j = (ny - 1)/2; j <= ny/2; ++j)
        {
            double rho;
            std::array<double, 3> u;
            s.moments(0, j, k, rho, u);
            uc += u[0]/ductU(j + 0.5 - a, k + 0.5 - b, a, b, g/nu);
            w += 1;
        }
    return {uc/w - 1.0, std::sqrt(e/n)};
}

}

TEST(Duct, SeriesSolutionCheck)
{
    // The series itself against the square-duct constants of MODEL.md:
    // u_max = 0.073671 G W^2/mu
    const double W = 2.0;
    EXPECT_NEAR(ductU(0, 0, 1, 1, 1.0)/(W*W), 0.073671, 1e-6);
}

// Bounds from the second-order convergence below: the L2 error is about
// 0.26/W^2 for W nodes across the narrower side (4.0e-3 at 8 nodes), so
// 6.4e-4 at 20 and 2.6e-3 at 10; the bounds allow three times that
// (measured: square 5.5e-4, centreline 5.0e-4; 20 x 10 1.0e-3, 6.5e-4).
// They had been 1%, ten times the error.
TEST(Duct, SquareCentrelineAndProfile)
{
    const DuctResult r = duct(20, 20);
    std::printf("square duct 20x20: centreline error %.3e, L2 %.3e\n", r.centreErr, r.l2);
    EXPECT_LT(std::abs(r.centreErr), 2e-3);
    EXPECT_LT(r.l2, 2e-3);
}

TEST(Duct, RectangularCentrelineAndProfile)
{
    const DuctResult r = duct(20, 10);
    std::printf("duct 20x10: centreline error %.3e, L2 %.3e\n", r.centreErr, r.l2);
    EXPECT_LT(std::abs(r.centreErr), 8e-3);
    EXPECT_LT(r.l2, 8e-3);
}

TEST(Duct, ConvergenceOrder)
{
    // TRT 3/16 in a square duct is not exact (the corners): the L2 error
    // falls with order >= 1.9 over 8, 16, 32 nodes across
    std::vector<int> W{8, 16, 32};
    std::vector<double> e;
    for (int w : W) e.push_back(duct(w, w).l2);
    for (std::size_t i = 0; i + 1 < W.size(); ++i)
    {
        const double order = std::log(e[i]/e[i + 1])/std::log(2.0);
        std::printf("duct %d -> %d: L2 %.3e -> %.3e, order %.3f\n",
                    W[i], W[i + 1], e[i], e[i + 1], order);
        EXPECT_GE(order, 1.9);
    }
}
