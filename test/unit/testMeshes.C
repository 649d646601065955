// Membrane meshes: generated spheroids and Evans-Fung cells against their
// analytic surface and volume, mesh quality, volume scaling, and the
// surface readers and writers (STL ASCII and binary, OBJ, legacy VTK) with
// the errors they must report.
#include "meshGenerators.H"
#include "surfaceReaders.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>

using namespace rbc::membrane;

namespace
{

std::string tmpFile(const std::string& name)
{
    return ::testing::TempDir() + "rbcTestMeshes_" + name;
}

long eulerCharacteristic(const TriMesh& m)
{
    return long(m.nPoints()) - long(m.edges().size())
        + long(m.triangles().size());
}

// Evans-Fung profile written out independently of the library: theta
// parametrisation, derivatives by hand
void evansFungCurve(double R, double t, double& r, double& z, double& dr,
    double& dz)
{
    const double c0 = 0.207, c1 = 2.002, c2 = -1.122;
    const double s = std::sin(t), c = std::cos(t), u = s*s;
    r = R*s;
    dr = R*c;
    z = 0.5*R*c*(c0 + c1*u + c2*u*u);
    dz = 0.5*R*(-s*(c0 + c1*u + c2*u*u) + c*(c1 + 2*c2*u)*2*s*c);
}

void writeOBJFaces(const std::string& file, const Points& x,
    const std::vector<Triangle>& tris)
{
    std::ofstream os(file);
    os << std::setprecision(17);
    for (const Vec3& p : x) os << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    for (const Triangle& T : tris)
    {
        os << "f " << T[0] + 1 << ' ' << T[1] + 1 << ' ' << T[2] + 1 << '\n';
    }
}

} // End anonymous namespace


// Volume deficit, relative, that no polyhedron with n vertices on the
// spheroid (axial a, transverse b) can beat for large n (Gruber 1993,
// Forum Math. 5:521, best inscribed polytopes in R^3):
//     dV >= del_2/2 (int K^(1/4) dA)^2/n / V,  del_2 = 1/(2 sqrt 3),
// K = k1 k2 the Gauss curvature; with k1 = a b/q^3, k2 = a/(b q),
// q = sqrt(b^2 cos^2 t + a^2 sin^2 t), dA = 2 pi b sin(t) q dt.
// For the sphere, sqrt(3) pi/n (0.87 % at 624 nodes, the equilateral
// triangles of the hexagonal lattice; the 12 or more defects a closed
// mesh needs add to it).
static double inscribedVolumeBound(double a, double b, int n)
{
    const int m = 20000;     // composite Simpson, smooth integrand
    double I = 0;
    for (int i = 0; i <= m; ++i)
    {
        const double t = M_PI*i/m, s = std::sin(t);
        const double q = std::hypot(b*std::cos(t), a*s);
        const double K = a*a/(q*q*q*q);
        const double w = (i == 0 || i == m) ? 1 : (i % 2 ? 4 : 2);
        I += w*std::pow(K, 0.25)*2*M_PI*b*s*q;
    }
    I *= M_PI/m/3;
    return I*I/(4*std::sqrt(3.0)*n)/spheroidVolume(a, b);
}


TEST(Meshes, SpheroidsOfThePaper)
{
    // Spheroids b = 4, a = 2..8 with the paper's node counts. The mesh is a
    // polyhedron inscribed in a convex body, so its surface and volume are
    // below the analytic ones. Its volume deficit is set by the sagitta of
    // the triangles: a triangle of area A on a surface of mean curvature H
    // leaves a gap H A/(2 sqrt 3) on average when equilateral, so a
    // uniform mesh loses about (int H dA) S/(4 sqrt(3) n) (0.87 % for the
    // sphere at 624 nodes, 0.91 % measured). The generator grades the node
    // density with the curvature and aligns edges with the directions of
    // least curvature where they differ (see meshGenerators.H), which
    // lowers it by about 10 % for a = 2 and 8 % for a = 8.
    //
    // For a >= 4 this is within 1 %. For the oblate a = 2 and a = 3 it
    // cannot be: the rim (curvature radius a^2/b, 1 for a = 2) costs much
    // volume and the body holds little, and no polyhedron with all its
    // nodes on the surface does better than inscribedVolumeBound, 1.26 %
    // for a = 2 at 431 nodes and 1.04 % for a = 3 at 524 (asymptotic in
    // n, for the best such polyhedron, whatever its triangle shapes). For
    // them the bound is 1.2 times that (1.52 % and 1.25 %; 1.42 % and
    // 1.09 % measured, 1.57 % and 1.12 % for the near-uniform mesh); a
    // cell that needs its volume is rescaled with scaleToVolume. The
    // surface deficit, a little over half the volume one, is below 1 % for
    // all seven.
    const int nodes[] = {431, 524, 624, 730, 840, 952, 1068};
    const double b = 4;
    std::cout << "   a  nodes   dS/S(%)   dV/V(%) bound(%)  minAngle"
        "  edgeSpread\n";
    for (int i = 0; i < 7; ++i)
    {
        const double a = 2 + i;
        const TriMesh m = spheroid(a, b, nodes[i]);
        ASSERT_EQ(int(m.nPoints()), nodes[i]);
        EXPECT_EQ(eulerCharacteristic(m), 2);

        const double dS = m.surface()/spheroidSurface(a, b) - 1;
        const double dV = m.volume()/spheroidVolume(a, b) - 1;
        const double bound = inscribedVolumeBound(a, b, nodes[i]);
        const MeshQuality q = m.quality();
        std::cout << std::fixed << std::setprecision(4) << std::setw(4) << a
            << std::setw(7) << nodes[i] << std::setw(10) << 100*dS
            << std::setw(10) << 100*dV << std::setw(9) << 100*bound
            << std::setw(10) << q.minAngle << std::setw(12) << q.edgeSpread
            << '\n';

        // Inscribed in a convex body: below it, and no better than the
        // best inscribed polyhedron (with 5 % for the finite n); within
        // 1 % of the surface and of the volume (1.2 times the bound for
        // a = 2, 3, as explained above)
        EXPECT_LT(dS, 0);
        EXPECT_LT(dV, 0);
        EXPECT_GT(std::abs(dV), 0.95*bound) << "a = " << a;
        EXPECT_LT(std::abs(dS), 0.01) << "a = " << a;
        EXPECT_LT(std::abs(dV), std::max(0.01, 1.2*bound)) << "a = " << a;

        // Near-uniform triangles: no angle below 20 degrees (the method
        // gives 36 to 45), edge lengths within 15 % standard deviation
        // (about 10 % on the sphere, up to 13.3 % with the grading)
        EXPECT_GE(q.minAngle, 20);
        EXPECT_LT(q.edgeSpread, 0.15);

        // Every node on the exact surface, to rounding
        for (const Vec3& p : m.points())
        {
            const double F = (p.x()*p.x() + p.y()*p.y())/(b*b)
                + p.z()*p.z()/(a*a);
            ASSERT_NEAR(F, 1, 1e-12);
        }
    }

    // The deficit is O(h^2) = O(1/n): halves with twice the nodes
    const double V2 = spheroidVolume(2, b);
    const double d431 = 1 - spheroid(2, b, 431).volume()/V2;
    const double d862 = 1 - spheroid(2, b, 862).volume()/V2;
    std::cout << "a = 2, 862 nodes: dV/V = " << -100*d862 << " %\n";
    EXPECT_GT(d431/d862, 1.7);
    EXPECT_LT(d431/d862, 2.5);
}


TEST(Meshes, Sphere)
{
    // r = 4, 624 nodes: nodes at distance r to rounding; surface and volume
    // deficits of the inscribed polyhedron 0.5 % and 0.9 % (see above),
    // within 1 %
    const double r = 4;
    const TriMesh m = sphere(r, 624);
    EXPECT_EQ(m.nPoints(), 624u);
    EXPECT_EQ(eulerCharacteristic(m), 2);
    for (const Vec3& p : m.points()) ASSERT_NEAR(p.norm(), r, 1e-12);
    const double S = 4*M_PI*r*r, V = 4*M_PI*r*r*r/3;
    EXPECT_NEAR(spheroidSurface(r, r), S, 1e-12*S);
    EXPECT_NEAR(spheroidVolume(r, r), V, 1e-12*V);
    EXPECT_LT(std::abs(m.surface()/S - 1), 0.01);
    EXPECT_LT(std::abs(m.volume()/V - 1), 0.01);
    EXPECT_GE(m.quality().minAngle, 20);
    EXPECT_LT(m.centroid(m.points()).norm(), 0.01*r);   // evenly spread
}


TEST(Meshes, LargestAreaRatio)
{
    // The rest mesh: every triangle at its rest area (ratio 1 to
    // rounding); scaled by 2 about the origin: every area 4 times; one
    // point moved outward to 3 r: the triangles around it, and only they,
    // grow, by the analytic factor of the one largest
    const double r = 4;
    const TriMesh m = sphere(r, 400);
    int t = -2;
    EXPECT_NEAR(m.largestAreaRatio(m.points(), t), 1, 1e-14);
    EXPECT_GE(t, 0);
    Points x = m.points();
    for (Vec3& p : x) p *= 2;
    EXPECT_NEAR(m.largestAreaRatio(x, t), 4, 1e-12);
    x = m.points();
    const int k = 17;
    x[k] *= 3;
    const double top = m.largestAreaRatio(x, t);
    const Triangle& T = m.triangles()[t];
    EXPECT_TRUE(T[0] == k || T[1] == k || T[2] == k) << "the stretched triangle touches point " << k;
    double expect = 0;
    for (const Triangle& U : m.triangles())
    {
        if (U[0] != k && U[1] != k && U[2] != k) continue;
        const auto area = [&](const Points& y)
        {
            return (y[U[1]] - y[U[0]]).cross(y[U[2]] - y[U[0]]).norm();
        };
        expect = std::max(expect, area(x)/area(m.points()));
    }
    EXPECT_NEAR(top, expect, 1e-12*expect);
    EXPECT_GT(top, 2);      // a blister: the total surface barely grows
    EXPECT_LT(m.surface(x)/m.surface(), 1.1);

    // By hand: the unit tetrahedron with its apex (0 0 1) raised to
    // (0 0 2). Its faces x = 0 and y = 0, right triangles of legs 1 and z,
    // double (1/2 -> 1); the slanted face, 0.5 sqrt(2 z^2 + 1), grows by
    // 3/sqrt(3) = sqrt(3); the base stays
    const TriMesh tet
    (
        {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)},
        {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}
    );
    Points y = tet.points();
    y[3] = Vec3(0, 0, 2);
    EXPECT_NEAR(tet.largestAreaRatio(y, t), 2, 1e-15);
    EXPECT_TRUE(t == 1 || t == 2) << "a face with the apex and two axes, got " << t;
    y[3] = Vec3(0, 0, 1);
    y[1] = Vec3(0.5, 0, 0);     // now every face but the slanted one shrinks
    EXPECT_NEAR(tet.largestAreaRatio(y, t), 1, 1e-15);   // the face x = 0
    EXPECT_EQ(t, 2);
}


TEST(Meshes, SpheroidSurfaceFormulas)
{
    // Oblate, near-spherical and prolate formulas against composite Simpson
    // (20000 intervals, error ~1e-16) of S = int 2 pi b sin(t)
    // sqrt(b^2 cos^2 t + a^2 sin^2 t) dt: 1e-10
    const double b = 4;
    for (double a : {0.5, 2.0, 4*(1 - 1e-7), 4.0, 4*(1 + 1e-7), 6.0, 8.0, 40.0})
    {
        const int n = 20000;
        double S = 0;
        for (int i = 0; i <= n; ++i)
        {
            const double t = M_PI*i/n, s = std::sin(t), c = std::cos(t);
            const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
            S += w*2*M_PI*b*s*std::hypot(b*c, a*s);
        }
        S *= M_PI/n/3;
        EXPECT_NEAR(spheroidSurface(a, b), S, 1e-10*S) << "a = " << a;
        const double V = spheroidVolume(a, b);
        EXPECT_NEAR(V, 4*M_PI*a*b*b/3, 1e-14*V);
    }
    // Flat disc limit: two faces of pi b^2 (no 0 x infinity at e = 1);
    // needle limit pi^2 a b
    EXPECT_NEAR(spheroidSurface(1e-9, b), 2*M_PI*b*b, 1e-6*b*b);
    EXPECT_NEAR(spheroidSurface(1e6, 1)/(M_PI*M_PI*1e6), 1, 1e-5);
}


TEST(Meshes, EvansFungAnalytic)
{
    const double R = 3.91;
    const double S = evansFungSurface(R), V = evansFungVolume(R);
    std::cout << std::setprecision(10) << "Evans-Fung R = 3.91: S = " << S
        << ", V = " << V << '\n';

    // Published values for the 7.82 um cell: 134.1 um^2, 94.1 um^3, quoted
    // to one decimal: within half a unit of it, 0.05 (measured 134.082 and
    // 94.065)
    EXPECT_NEAR(S, 134.1, 0.05);
    EXPECT_NEAR(V, 94.1, 0.05);

    // The volume in closed form, 2 pi R^3 (c0/3 + 2 c1/15 + 8 c2/105)
    // (u = cos theta turns the integral into a polynomial one): rounding
    const double Vexact =
        2*M_PI*R*R*R*(0.207/3 + 2*2.002/15 - 8*1.122/105);
    EXPECT_NEAR(V, Vexact, 1e-12*Vexact);

    // The surface against an independent composite Simpson rule with
    // 20000 intervals (error ~1e-16 for this smooth integrand): 1e-10
    const int n = 20000;
    double Ssimpson = 0;
    for (int i = 0; i <= n; ++i)
    {
        double r, z, dr, dz;
        evansFungCurve(R, M_PI*i/n, r, z, dr, dz);
        const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
        Ssimpson += w*2*M_PI*r*std::hypot(dr, dz);
    }
    Ssimpson *= M_PI/n/3;
    EXPECT_NEAR(S, Ssimpson, 1e-10*S);
}


TEST(Meshes, EvansFungMesh)
{
    // The inscribed polyhedron holds less than the shape; its deficit is
    // O(h^2), so it must shrink with refinement: about 2.0 % of the volume
    // at 400 nodes and 0.7 % at 1000 (bounds 5 % and 2 %; 2.3 % and 0.9 %
    // before the curvature grading)
    const double R = 3.91;
    const double S = evansFungSurface(R), V = evansFungVolume(R);
    double deficit[2];
    int k = 0;
    for (int N : {400, 1000})
    {
        const TriMesh m = evansFung(R, N);
        ASSERT_EQ(int(m.nPoints()), N);
        EXPECT_EQ(eulerCharacteristic(m), 2);
        const double dS = 1 - m.surface()/S, dV = 1 - m.volume()/V;
        const MeshQuality q = m.quality();
        std::cout << std::setprecision(4) << "Evans-Fung " << N
            << " nodes: surface deficit " << 100*dS << " %, volume deficit "
            << 100*dV << " %, min angle " << q.minAngle
            << ", edge spread " << q.edgeSpread << '\n';
        EXPECT_GT(dS, 0);
        EXPECT_GT(dV, 0);
        EXPECT_LT(dV, N == 400 ? 0.05 : 0.02);
        EXPECT_GE(q.minAngle, 20);
        deficit[k++] = dV;

        // Nodes on the exact surface: z^2 = (R/2)^2 (1 - rho^2) f(rho^2)^2
        for (const Vec3& p : m.points())
        {
            const double u = (p.x()*p.x() + p.y()*p.y())/(R*R);
            const double f = 0.207 + 2.002*u - 1.122*u*u;
            ASSERT_NEAR(p.z()*p.z(), 0.25*R*R*(1 - u)*f*f, 1e-12*R*R);
        }
    }
    EXPECT_LT(deficit[1], deficit[0]);
    // O(h^2) = O(1/N): the ratio near 1000/400 = 2.5
    EXPECT_GT(deficit[0]/deficit[1], 2);
}


TEST(Meshes, GenerationIsFast)
{
    // 1000 nodes "well under 1 s": about 0.1 s measured at -O2, 1 s
    // allowed for a loaded machine. Unoptimised Eigen is ~30x slower.
#ifndef __OPTIMIZE__
    GTEST_SKIP() << "timing is meaningful in optimised builds only";
#endif
    const auto t0 = std::chrono::steady_clock::now();
    const TriMesh m = evansFung(3.91, 1000);
    const double dt = std::chrono::duration<double>(
        std::chrono::steady_clock::now() - t0).count();
    std::cout << "Evans-Fung, 1000 nodes: " << dt << " s\n";
    EXPECT_LT(dt, 1.0);
}


TEST(Meshes, AnyNodeCount)
{
    // Coarse, odd and large counts all give valid closed outward meshes
    for (int N : {12, 13, 31, 100, 257, 2000})
    {
        for (const TriMesh& m :
            {sphere(1, N), spheroid(0.5, 2, N), spheroid(3, 1, N),
             evansFung(3.91, N)})
        {
            EXPECT_EQ(int(m.nPoints()), N);
            EXPECT_EQ(eulerCharacteristic(m), 2);
            EXPECT_GT(m.volume(), 0);
        }
    }
    EXPECT_THROW(sphere(1, 11), MeshError);
    EXPECT_THROW(spheroid(-1, 1, 100), MeshError);
    EXPECT_EQ(nodesForRatio(201.06, 0.3222), 624);
    EXPECT_EQ(nodesForRatio(1, 1), 12);
}


TEST(Meshes, ScaleToVolume)
{
    // Uniform scaling about the centroid: volume V to rounding (1e-12),
    // centroid fixed, shape kept (edge ratios)
    TriMesh m = evansFung(3.91, 400);
    const Vec3 c0 = m.centroid(m.points());
    const double V0 = m.volume(), target = evansFungVolume(3.91);
    const double s = scaleToVolume(m, target);
    EXPECT_NEAR(m.volume(), target, 1e-12*target);
    EXPECT_NEAR(s, std::cbrt(target/V0), 1e-14);
    EXPECT_LT((m.centroid(m.points()) - c0).norm(), 1e-12);
    EXPECT_THROW(scaleToVolume(m, -1), MeshError);
}


TEST(Readers, RoundTripSTLAndOBJ)
{
    // Written with 17 digits: read back exactly, so the volume agrees to
    // 1e-9 (rounding only); the STL vertices are merged back to the nodes
    const TriMesh m = sphere(4, 300);
    for (const std::string ext : {"stl", "obj"})
    {
        const std::string f = tmpFile("sphere." + ext);
        if (ext == "stl") writeSTL(f, m, m.points());
        else writeOBJ(f, m, m.points());
        const TriMesh r = readSurface(f);
        EXPECT_EQ(r.nPoints(), m.nPoints()) << ext;
        EXPECT_EQ(r.triangles().size(), m.triangles().size()) << ext;
        EXPECT_NEAR(r.volume(), m.volume(), 1e-9*m.volume()) << ext;
        // Coordinates scaled on reading: volume by scale^3
        const TriMesh r2 = readSurface(f, 1e-6);
        EXPECT_NEAR(r2.volume(), 1e-18*m.volume(), 1e-27*m.volume()) << ext;
    }
}


TEST(Readers, BinarySTL)
{
    // Binary STL by hand: 80-byte header (beginning with "solid", which
    // must not make it ASCII), uint32 count, 50-byte records (normal,
    // 3 vertices as float32, uint16 attribute). Float coordinates: volume
    // to 1e-6 (float rounding, 6e-8 per coordinate)
    const TriMesh m = sphere(4, 200);
    const std::string f = tmpFile("binary.stl");
    {
        std::ofstream os(f, std::ios::binary);
        char header[80] = {};
        std::strcpy(header, "solid written as binary by testMeshes");
        os.write(header, 80);
        const std::uint32_t n = std::uint32_t(m.triangles().size());
        os.write(reinterpret_cast<const char*>(&n), 4);
        for (const Triangle& T : m.triangles())
        {
            float rec[12] = {};
            for (int v = 0; v < 3; ++v)
            {
                for (int c = 0; c < 3; ++c)
                {
                    rec[3*(v + 1) + c] = float(m.points()[T[v]][c]);
                }
            }
            const std::uint16_t attr = 0;
            os.write(reinterpret_cast<const char*>(rec), 48);
            os.write(reinterpret_cast<const char*>(&attr), 2);
        }
    }
    const TriMesh r = readSurface(f);
    EXPECT_EQ(r.nPoints(), m.nPoints());
    EXPECT_NEAR(r.volume(), m.volume(), 1e-6*m.volume());
}


TEST(Readers, OBJPolygonsAndIndexForms)
{
    // Unit cube of quads (fan-triangulated), with v/vt/vn, v//vn and
    // negative (relative) indices: volume 1 exactly, 8 points, 12 triangles
    const std::string f = tmpFile("cube.obj");
    {
        std::ofstream os(f);
        os  << "# cube\no cube\n"
            << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
            << "v 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\nvt 0 0\nvn 0 0 1\n"
            << "f 1/1/1 4/1/1 3/1/1 2/1/1\n"  // bottom, outward -z
            << "f 5//1 6//1 7//1 8//1\n"      // top
            << "f -8 -7 -3 -4\n"              // y = 0: 1 2 6 5
            << "f 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
    }
    const TriMesh m = readSurface(f);
    EXPECT_EQ(m.nPoints(), 8u);
    EXPECT_EQ(m.triangles().size(), 12u);
    EXPECT_NEAR(m.volume(), 1, 1e-15);
    EXPECT_NEAR(m.surface(), 6, 1e-14);
}


TEST(Readers, LegacyVTK)
{
    // The same sphere as POLYDATA, legacy 4.2 (counted cells) and 5.1
    // (OFFSETS and CONNECTIVITY): exact round trip
    const TriMesh m = sphere(2, 100);
    const auto& tris = m.triangles();
    for (const bool v51 : {false, true})
    {
        const std::string f = tmpFile(v51 ? "sphere51.vtk" : "sphere42.vtk");
        {
            std::ofstream os(f);
            os  << std::setprecision(17) << "# vtk DataFile Version "
                << (v51 ? "5.1" : "4.2") << "\nsphere\nASCII\n"
                << "DATASET POLYDATA\nPOINTS " << m.nPoints() << " double\n";
            for (const Vec3& p : m.points())
            {
                os << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
            }
            if (v51)
            {
                os << "POLYGONS " << tris.size() + 1 << ' ' << 3*tris.size()
                   << "\nOFFSETS vtktypeint64\n";
                for (std::size_t t = 0; t <= tris.size(); ++t) os << 3*t << ' ';
                os << "\nCONNECTIVITY vtktypeint64\n";
                for (const Triangle& T : tris)
                {
                    os << T[0] << ' ' << T[1] << ' ' << T[2] << '\n';
                }
            }
            else
            {
                os << "POLYGONS " << tris.size() << ' ' << 4*tris.size() << '\n';
                for (const Triangle& T : tris)
                {
                    os << "3 " << T[0] << ' ' << T[1] << ' ' << T[2] << '\n';
                }
            }
            os << "POINT_DATA " << m.nPoints() << "\n";
        }
        const TriMesh r = readSurface(f);
        EXPECT_EQ(r.nPoints(), m.nPoints());
        EXPECT_NEAR(r.volume(), m.volume(), 1e-12*m.volume());
    }
}


TEST(Readers, BadSurfacesThrow)
{
    const TriMesh m = sphere(4, 100);
    std::vector<Triangle> tris = m.triangles();

    // Open: one triangle removed
    const std::string open = tmpFile("open.obj");
    writeOBJFaces(open, m.points(),
        std::vector<Triangle>(tris.begin() + 1, tris.end()));
    try
    {
        readSurface(open);
        ADD_FAILURE() << "open surface accepted";
    }
    catch (const MeshError& e)
    {
        EXPECT_EQ(std::string(e.what()).rfind(open, 0), 0u) << e.what();
        EXPECT_NE(std::string(e.what()).find("open"), std::string::npos);
    }

    // Inward: every triangle reversed
    for (Triangle& T : tris) std::swap(T[1], T[2]);
    const std::string flipped = tmpFile("flipped.obj");
    writeOBJFaces(flipped, m.points(), tris);
    EXPECT_THROW(readSurface(flipped), MeshError);

    // Unknown extension and missing file: the message starts with the name
    for (const std::string& f :
        {tmpFile("surface.xyz"), tmpFile("doesNotExist.stl")})
    {
        try
        {
            readSurface(f);
            ADD_FAILURE() << f << " accepted";
        }
        catch (const MeshError& e)
        {
            EXPECT_EQ(std::string(e.what()).rfind(f, 0), 0u) << e.what();
        }
    }

    // Garbage STL
    const std::string junk = tmpFile("junk.stl");
    std::ofstream(junk) << "this is not an STL file\n";
    EXPECT_THROW(readSurface(junk), MeshError);
}
