// Identities of the D3Q19 velocity set and its equilibrium, to rounding.
#include "D3Q19.H"

#include <gtest/gtest.h>
#include <cmath>

using rbc::lbm::D3Q19;

namespace
{
int c(int q, int a)
{
    return a == 0 ? D3Q19::cx[q] : a == 1 ? D3Q19::cy[q] : D3Q19::cz[q];
}
}

TEST(D3Q19, WeightsAndIsotropy)
{
    double s = 0;
    for (int q = 0; q < D3Q19::Q; ++q) s += D3Q19::w[q];
    EXPECT_NEAR(s, 1.0, 1e-15);

    for (int a = 0; a < 3; ++a)
    {
        double m1 = 0;
        for (int q = 0; q < D3Q19::Q; ++q) m1 += D3Q19::w[q]*c(q, a);
        EXPECT_NEAR(m1, 0.0, 1e-15);
        for (int b = 0; b < 3; ++b)
        {
            double m2 = 0;
            for (int q = 0; q < D3Q19::Q; ++q) m2 += D3Q19::w[q]*c(q, a)*c(q, b);
            EXPECT_NEAR(m2, a == b ? D3Q19::cs2 : 0.0, 1e-15);
            for (int g = 0; g < 3; ++g)
            {
                double m3 = 0;
                for (int q = 0; q < D3Q19::Q; ++q)
                    m3 += D3Q19::w[q]*c(q, a)*c(q, b)*c(q, g);
                EXPECT_NEAR(m3, 0.0, 1e-15);
                for (int d = 0; d < 3; ++d)
                {
                    double m4 = 0;
                    for (int q = 0; q < D3Q19::Q; ++q)
                        m4 += D3Q19::w[q]*c(q, a)*c(q, b)*c(q, g)*c(q, d);
                    const double ex = D3Q19::cs2*D3Q19::cs2*
                        ((a == b)*(g == d) + (a == g)*(b == d) + (a == d)*(b == g));
                    EXPECT_NEAR(m4, ex, 1e-15) << a << b << g << d;
                }
            }
        }
    }
}

TEST(D3Q19, Opposites)
{
    for (int q = 0; q < D3Q19::Q; ++q)
    {
        const int o = D3Q19::opp[q];
        EXPECT_EQ(D3Q19::cx[o], -D3Q19::cx[q]);
        EXPECT_EQ(D3Q19::cy[o], -D3Q19::cy[q]);
        EXPECT_EQ(D3Q19::cz[o], -D3Q19::cz[q]);
        EXPECT_EQ(D3Q19::opp[o], q);
    }
}

TEST(D3Q19, EquilibriumMoments)
{
    const double rho = 1.07, u[3] = {0.03, -0.02, 0.011};
    double m0 = 0, m1[3] = {0, 0, 0}, m2[3][3] = {};
    for (int q = 0; q < D3Q19::Q; ++q)
    {
        const double f = D3Q19::equilibrium(q, rho, u[0], u[1], u[2]);
        m0 += f;
        for (int a = 0; a < 3; ++a)
        {
            m1[a] += f*c(q, a);
            for (int b = 0; b < 3; ++b) m2[a][b] += f*c(q, a)*c(q, b);
        }
    }
    EXPECT_NEAR(m0, rho, 1e-14);
    for (int a = 0; a < 3; ++a)
    {
        EXPECT_NEAR(m1[a], rho*u[a], 1e-15);
        for (int b = 0; b < 3; ++b)
        {
            // rho (c_s^2 delta + u u): exact for the second-order equilibrium
            EXPECT_NEAR(m2[a][b], rho*((a == b)*D3Q19::cs2 + u[a]*u[b]), 1e-15);
        }
    }
}
