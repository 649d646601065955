// Identities of the D3Q19 velocity set and its equilibrium, to rounding;
// the halo exchange of a periodic lattice; parallelRegion's contract.
#include "D3Q19.H"
#include "Lattice.H"
#include "parallelRegion.H"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>
#ifdef _OPENMP
#include <omp.h>
#endif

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


// parallelRegion (parallelRegion.H): where the region's team would be one
// thread, the body runs on the calling thread outside any region, and its
// worksharing loop still covers every index once; with two threads it
// runs in a region of two; inside a running region it gets a team of its
// own, so its loop never binds to the enclosing team's

namespace
{
// Run a worksharing loop of n indices through parallelRegion(threaded):
// how many times each index ran, the team size seen and whether the body
// ran inside a region
struct RegionRun
{
    std::vector<int> count;
    int team = 0;
    bool inRegion = false;
};

void runRegion(const bool threaded, const int n, RegionRun& r)
{
    rbc::parallelRegion(threaded, [&]()
    {
        #pragma omp for schedule(dynamic) nowait
        for (int i = 0; i < n; ++i)
        {
            #pragma omp atomic
            ++r.count[std::size_t(i)];
        }
        #ifdef _OPENMP
        #pragma omp critical
        {
            r.team = std::max(r.team, omp_get_num_threads());
            r.inRegion = r.inRegion || omp_in_parallel();
        }
        #endif
    });
}
}

TEST(ParallelRegion, OneThreadNoRegionEveryIndexOnce)
{
    const int n = 1000;
    for (const bool threaded : {true, false})
    {
        #ifdef _OPENMP
        omp_set_num_threads(threaded ? 1 : 2);
        #endif
        RegionRun r;
        r.count.assign(n, 0);
        runRegion(threaded, n, r);
        EXPECT_EQ(std::count(r.count.begin(), r.count.end(), 1), n);
        EXPECT_EQ(r.team, 1);
        EXPECT_FALSE(r.inRegion);
    }
    #ifdef _OPENMP
    omp_set_num_threads(1);
    #endif
}

#ifdef _OPENMP
TEST(ParallelRegion, TwoThreadsShareTheLoop)
{
    const int n = 1000;
    omp_set_num_threads(2);
    RegionRun r;
    r.count.assign(n, 0);
    runRegion(true, n, r);
    omp_set_num_threads(1);
    EXPECT_EQ(std::count(r.count.begin(), r.count.end(), 1), n);
    EXPECT_EQ(r.team, 2);
    EXPECT_TRUE(r.inRegion);
}

TEST(ParallelRegion, InsideARegionEachCallerRunsTheWholeLoop)
{
    // (nesting off, the default: each enclosing thread gets a team of one
    // and runs every index, as `#pragma omp parallel` inside would)
    const int n = 1000;
    omp_set_num_threads(2);
    RegionRun r;
    r.count.assign(n, 0);
    int outer = 0;
    #pragma omp parallel reduction(+: outer)
    {
        outer += 1;
        runRegion(true, n, r);
    }
    omp_set_num_threads(1);
    EXPECT_EQ(outer, 2);
    EXPECT_EQ(std::count(r.count.begin(), r.count.end(), outer), n);
}
#endif


// The halo exchange (Lattice::exchangeHalos, its copies as runs of a
// stride): after it, every halo node holds, in each direction an interior
// node pulls from it, the stored value of its periodic image, faces,
// edges and corners alike, in both schemes and storages; the directions
// no interior node pulls are left as they were
TEST(Lattice, HaloHoldsThePeriodicImageOfEveryPulledPopulation)
{
    using namespace rbc::lbm;
    using L = D3Q19;
    const std::array<int, 3> n = {9, 5, 6};
    const std::array<std::array<bool, 3>, 4> periodic =
        {{{true, false, false}, {false, true, true}, {true, true, false}, {true, true, true}}};
    for (const auto& per : periodic)
    for (const Scheme sc : {Scheme::AB, Scheme::AA})
    for (const Storage st : {Storage::Double, Storage::Single})
    {
        Lattice lat(n, per, st, sc);
        lat.setAllFluid();
        lat.finaliseGeometry();
        Block& B = lat.blocks()[0];
        // a value of its own for every stored slot (exact in single),
        // and a mark in the halo
        auto value = [&](int q, int i, int j, int k)
        {
            return double(((q*16 + i)*16 + j)*16 + k);
        };
        B.visit([&](auto f)
        {
            for (int k = -1; k <= n[2]; ++k)
            for (int j = -1; j <= n[1]; ++j)
            for (int i = -1; i <= n[0]; ++i)
            for (int q = 0; q < L::Q; ++q)
            {
                using T = std::remove_pointer_t<decltype(f.p)>;
                f.raw(q)[B.index(i, j, k)] =
                    B.isHalo(i, j, k) ? T(-1) : T(value(q, i, j, k));
            }
        });
        lat.exchangeHalos();
        std::size_t copied = 0, bad = 0;
        B.visit([&](auto f)
        {
            for (int k = -1; k <= n[2]; ++k)
            for (int j = -1; j <= n[1]; ++j)
            for (int i = -1; i <= n[0]; ++i)
            {
                if (!B.isHalo(i, j, k)) continue;
                const int c[3] = {i, j, k};
                int w[3];
                bool image = true;
                for (int a = 0; a < 3; ++a)
                {
                    w[a] = c[a];
                    if (c[a] < 0 || c[a] >= n[a])
                    {
                        image = image && per[a];
                        w[a] = (c[a] + n[a]) % n[a];
                    }
                }
                for (int q = 0; q < L::Q; ++q)
                {
                    const bool pulled = !B.isHalo(i + L::cx[q], j + L::cy[q], k + L::cz[q]);
                    const double expect =
                        image && pulled ? value(q, w[0], w[1], w[2]) : -1.0;
                    const double got = double(f.raw(q)[B.index(i, j, k)]);
                    copied += image && pulled;
                    bad += got != expect;
                }
            }
        });
        EXPECT_EQ(bad, 0u)
            << "periodic " << per[0] << per[1] << per[2]
            << (sc == Scheme::AA ? " AA" : " AB") << (st == Storage::Single ? " single" : " double");
        EXPECT_GT(copied, 0u);
    }
}
