#include "meshGenerators.H"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

namespace rbc
{
namespace membrane
{

namespace
{

// Evans-Fung coefficients
constexpr double c0 = 0.207, c1 = 2.002, c2 = -1.122;

// Point of a profile curve and its first and second theta derivatives
struct Curve
{
    double r, z, r1, z1, r2, z2;
};

// Profile curve (r(theta), z(theta)) of a surface of revolution
struct Profile
{
    bool evansFung;
    double a, b;    // spheroid: axial a, transverse b; Evans-Fung: R = b

    Curve operator()(double t) const
    {
        const double s = std::sin(t), c = std::cos(t);
        if (!evansFung) return {b*s, a*c, b*c, -a*s, -b*s, -a*c};

        // z = 0.5 R c g, g = f(s^2), f(u) = c0 + c1 u + c2 u^2
        const double u = s*s, s2 = 2*s*c, c2t = c*c - s*s;
        const double g = c0 + c1*u + c2*u*u;
        const double fu = c1 + 2*c2*u;
        const double g1 = fu*s2;
        const double g2 = 2*c2*s2*s2 + 2*fu*c2t;
        return {b*s, 0.5*b*c*g, b*c, 0.5*b*(-s*g + c*g1), -b*s,
            0.5*b*(-c*g - 2*s*g1 + c*g2)};
    }
};

// 5-point Gauss-Legendre on [-1, 1]
constexpr double glX[5] =
    {-0.9061798459386640, -0.5384693101056831, 0, 0.5384693101056831,
      0.9061798459386640};
constexpr double glW[5] =
    {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
     0.4786286704993665, 0.2369268850561891};

// Surface and volume of the part theta in [t0, t1]: integrals of
// dA = 2 pi r |P'| and dV = -pi r^2 z' over n Gauss-Legendre panels. The
// integrands are analytic: 400 panels over [0, pi] reach rounding.
std::array<double, 2> integrate(const Profile& p, double t0, double t1, int n)
{
    std::array<double, 2> SV{0, 0};
    const double h = 0.5*(t1 - t0)/n;
    for (int i = 0; i < n; ++i)
    {
        for (int q = 0; q < 5; ++q)
        {
            const Curve C = p(t0 + (2*i + 1 + glX[q])*h);
            SV[0] += glW[q]*h*2*M_PI*C.r*std::hypot(C.r1, C.z1);
            SV[1] -= glW[q]*h*M_PI*C.r*C.r*C.z1;
        }
    }
    return SV;
}

// Principal curvatures of the surface at theta t, positive where convex
// (outward normal along P_theta x P_phi): meridional
// k1 = (z' r'' - r' z'')/|P'|^3 and parallel k2 = -z'/(r |P'|), which
// tends to k1 at the poles (t is kept off them)
std::array<double, 2> curvatures(const Profile& p, double t)
{
    t = std::clamp(t, 1e-6, M_PI - 1e-6);
    const Curve C = p(t);
    const double v = std::hypot(C.r1, C.z1);
    return {(C.z1*C.r2 - C.r1*C.z2)/(v*v*v), -C.z1/(C.r*v)};
}

Vec3 pointAt(const Profile& p, double t, double phi)
{
    const Curve C = p(t);
    return Vec3(C.r*std::cos(phi), C.r*std::sin(phi), C.z);
}

// Outward unit normal of the surface at x (theta t): along P_theta x P_phi
Vec3 normalAt(const Profile& p, const Vec3& x, double t)
{
    const Curve C = p(t);
    const double phi = std::atan2(x.y(), x.x());
    return Vec3(-C.z1*std::cos(phi), -C.z1*std::sin(phi), C.r1).normalized();
}

// Project x onto the surface: phi = atan2(y, x) exactly, theta by Newton
// on the squared distance to the profile starting from t
Vec3 project(const Profile& p, const Vec3& x, double& t)
{
    const double rho = std::hypot(x.x(), x.y());
    for (int it = 0; it < 20; ++it)
    {
        const Curve C = p(t);
        const double dr = C.r - rho, dz = C.z - x.z();
        const double g = dr*C.r1 + dz*C.z1;
        const double gn = C.r1*C.r1 + C.z1*C.z1;
        double H = gn + dr*C.r2 + dz*C.z2;
        if (H < 0.1*gn) H = gn;     // Gauss-Newton where not convex
        const double step = std::clamp(-g/H, -0.1, 0.1);
        const double tn = std::clamp(t + step, 0.0, M_PI);   // poles on axis
        const bool done = std::abs(tn - t) < 1e-14;
        t = tn;
        if (done) break;
    }
    return pointAt(p, t, std::atan2(x.y(), x.x()));
}

// Convex hull of points in convex position (on a sphere), outward
std::vector<Triangle> convexHull(const Points& p)
{
    const int n = int(p.size());
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::mt19937 gen(20240607u);    // random insertion: no sliver cascades
    for (int i = n - 1; i > 0; --i) std::swap(order[i], order[gen() % (i + 1)]);

    // Initial tetrahedron of extreme points
    const auto farthest = [&](auto dist)
    {
        int arg = -1;
        double best = -1;
        for (int i : order)
        {
            const double d = dist(p[i]);
            if (d > best) { best = d; arg = i; }
        }
        return arg;
    };
    const int i0 = order[0];
    int i1 = farthest([&](const Vec3& q) { return (q - p[i0]).norm(); });
    const Vec3 e = (p[i1] - p[i0]).normalized();
    int i2 = farthest([&](const Vec3& q) { return (q - p[i0]).cross(e).norm(); });
    const Vec3 nrm = (p[i1] - p[i0]).cross(p[i2] - p[i0]);
    const int i3 =
        farthest([&](const Vec3& q) { return std::abs(nrm.dot(q - p[i0])); });
    const double best = std::abs(nrm.dot(p[i3] - p[i0]));
    if (!(best > 0)) throw MeshError("convex hull: coplanar points");
    if (nrm.dot(p[i3] - p[i0]) > 0) std::swap(i1, i2);

    const auto orient = [&](const Triangle& f, const Vec3& q)
    {
        return (p[f[1]] - p[f[0]]).cross(p[f[2]] - p[f[0]]).dot(q - p[f[0]]);
    };

    std::vector<Triangle> faces
        {{i0, i1, i2}, {i0, i3, i1}, {i1, i3, i2}, {i2, i3, i0}};
    std::vector<char> alive(4, 1);
    std::vector<int> visible;
    std::unordered_set<long long> vEdges;
    for (int i : order)
    {
        if (i == i0 || i == i1 || i == i2 || i == i3) continue;
        visible.clear();
        vEdges.clear();
        for (std::size_t f = 0; f < faces.size(); ++f)
        {
            if (alive[f] && orient(faces[f], p[i]) > 1e-14)
            {
                visible.push_back(int(f));
                for (int k = 0; k < 3; ++k)
                {
                    vEdges.insert(
                        static_cast<long long>(faces[f][k])*n + faces[f][(k + 1) % 3]);
                }
            }
        }
        if (visible.empty())
        {
            throw MeshError("convex hull: a point is not on the hull");
        }
        for (int f : visible)
        {
            alive[f] = 0;
            const Triangle F = faces[f];
            for (int k = 0; k < 3; ++k)
            {
                const int a = F[k], b = F[(k + 1) % 3];
                if (!vEdges.count(static_cast<long long>(b)*n + a))   // horizon edge
                {
                    faces.push_back({a, b, i});
                    alive.push_back(1);
                }
            }
        }
    }
    std::vector<Triangle> hull;
    for (std::size_t f = 0; f < faces.size(); ++f)
    {
        if (alive[f]) hull.push_back(faces[f]);
    }
    return hull;
}

inline long long edgeKey(int a, int b, int n)
{
    return a < b ? static_cast<long long>(a)*n + b : static_cast<long long>(b)*n + a;
}

double angleAt(const Vec3& c, const Vec3& a, const Vec3& b)
{
    const Vec3 u = a - c, v = b - c;
    return std::atan2(u.cross(v).norm(), u.dot(v));
}

// Distance from the midpoint of edge (a, b) to the surface: the chord
// sagitta, about kappa L^2/8 for a chord of length L along a normal
// section of curvature kappa
double sagitta(const Profile& p, const Points& x,
    const std::vector<double>& theta, int a, int b)
{
    const Vec3 m = 0.5*(x[a] + x[b]);
    double t = 0.5*(theta[a] + theta[b]);
    return (project(p, m, t) - m).norm();
}

double minAngle(const Vec3& a, const Vec3& b, const Vec3& c)
{
    return std::min({angleAt(a, b, c), angleAt(b, c, a), angleAt(c, a, b)});
}

// One pass of edge flips, each triangle flipped at most once; returns the
// number of flips. Of the two diagonals of the quad (a, c, b, d) around
// edge (a, b), the one kept is
//   - where both choices have all angles >= goodAngle: the one with the
//     smaller sagitta, which lies closer to the surface (on a convex part
//     the convex choice, on a concave one the concave choice). Where the
//     curvature is anisotropic (the rim of an oblate cell: meridional
//     curvature b/a^2, parallel 1/b) this aligns the edges with the
//     directions of least curvature, which the inscribed polyhedron
//     follows more closely;
//   - otherwise: the one with the larger smallest angle (max-min, as a
//     Delaunay flip).
// A flip is skipped if the new edge exists already (non-manifold) or a
// new triangle would fold against the old mean normal.
int flipPass(const Profile& p, const Points& x,
    const std::vector<double>& theta, std::vector<Triangle>& tris,
    double goodAngle)
{
    const int n = int(x.size());
    std::unordered_map<long long, std::array<int, 2>> emap;
    emap.reserve(3*tris.size());
    for (std::size_t t = 0; t < tris.size(); ++t)
    {
        for (int k = 0; k < 3; ++k)
        {
            auto ins = emap.try_emplace(
                edgeKey(tris[t][k], tris[t][(k + 1) % 3], n),
                std::array<int, 2>{int(t), -1});
            if (!ins.second) ins.first->second[1] = int(t);
        }
    }

    std::vector<char> touched(tris.size(), 0);
    int nFlips = 0;
    for (std::size_t t = 0; t < tris.size(); ++t)
    {
        for (int k = 0; k < 3 && !touched[t]; ++k)
        {
            const int a = tris[t][k], b = tris[t][(k + 1) % 3];
            const int c = tris[t][(k + 2) % 3];
            const auto& tt = emap.at(edgeKey(a, b, n));
            const int t2 = tt[0] == int(t) ? tt[1] : tt[0];
            if (t2 < int(t) || touched[t2]) continue;
            int d = -1;
            for (int v : tris[t2]) if (v != a && v != b) d = v;

            const double oldMin =
                std::min(minAngle(x[a], x[b], x[c]), minAngle(x[b], x[a], x[d]));
            const double newMin =
                std::min(minAngle(x[c], x[a], x[d]), minAngle(x[d], x[b], x[c]));
            const bool flip = oldMin >= goodAngle && newMin >= goodAngle
                ? sagitta(p, x, theta, c, d) < sagitta(p, x, theta, a, b)
                : newMin > oldMin + 1e-12;
            if (!flip) continue;
            if (emap.count(edgeKey(c, d, n))) continue;    // would duplicate

            // No folding: new normals along the old mean normal
            const Vec3 nOld =
                (x[b] - x[a]).cross(x[c] - x[a]).normalized()
              + (x[a] - x[b]).cross(x[d] - x[b]).normalized();
            const Vec3 n1 = (x[a] - x[c]).cross(x[d] - x[c]);
            const Vec3 n2 = (x[b] - x[d]).cross(x[c] - x[d]);
            if (n1.dot(nOld) <= 0 || n2.dot(nOld) <= 0) continue;

            tris[t] = {c, a, d};
            tris[t2] = {d, b, c};
            touched[t] = touched[t2] = 1;
            // Only touched triangles, which are not looked up again in
            // this pass, use the edges changed
            emap.erase(edgeKey(a, b, n));
            emap.emplace(edgeKey(c, d, n), std::array<int, 2>{int(t), t2});
            ++nFlips;
        }
    }
    return nFlips;
}


// Node density per unit area, relative: w = (kappa/kappaMean)^P with
// kappa^2 = (k1^2 + k2^2)/2 (never 0, unlike the mean or Gauss curvature
// on the Evans-Fung shape), kappaMean its area mean, clamped to
// [1/2, 2] (edge lengths within a factor 2 on very flat shapes);
// tabulated in theta, linear in between
struct Density
{
    std::vector<double> w;      // at theta = pi i/(w.size() - 1)

    Density(const Profile& prof, int nt, double P)
    :
        w(nt + 1)
    {
        std::vector<double> kappa(nt + 1);
        for (int i = 0; i <= nt; ++i)
        {
            const auto k = curvatures(prof, M_PI*i/nt);
            kappa[i] = std::sqrt(0.5*(k[0]*k[0] + k[1]*k[1]));
        }
        // Area mean by the trapezoidal rule on the grid
        double kS = 0, S = 0;
        for (int i = 0; i < nt; ++i)
        {
            const double t = M_PI*(i + 0.5)/nt;
            const Curve C = prof(t);
            const double dA = C.r*std::hypot(C.r1, C.z1);
            kS += 0.5*(kappa[i] + kappa[i + 1])*dA;
            S += dA;
        }
        for (int i = 0; i <= nt; ++i)
        {
            w[i] = std::clamp(std::pow(kappa[i]/(kS/S), P), 0.5, 2.0);
        }
    }

    double operator()(double t) const
    {
        const int nt = int(w.size()) - 1;
        const double u = std::clamp(t/M_PI*nt, 0.0, double(nt));
        const int i = std::min(int(u), nt - 1);
        return w[i] + (u - i)*(w[i + 1] - w[i]);
    }
};


// One Jacobi sweep of tangential Laplacian smoothing: each point moves
// half-way to the weighted mean of its one-ring triangle centroids,
// weights the triangle area times the node density w there (the mean of
// w at its corners), then back onto the surface. With w = 1 this is a
// mean of the neighbours weighted by the areas they share with the point,
// which evens the areas better than the plain mean; with w it makes the
// triangle areas about proportional to 1/w, keeping the density the nodes
// were placed with. Moves that would turn a triangle against the surface
// normal are undone. Returns the largest displacement.
double smooth(const Profile& p, const Density& rho, Points& x,
    std::vector<double>& theta, const std::vector<Triangle>& tris)
{
    const int n = int(x.size());
    Points sum(n, Vec3::Zero());
    std::vector<double> wSum(n, 0), wv(n);
    for (int i = 0; i < n; ++i) wv[i] = rho(theta[i]);
    for (const Triangle& T : tris)
    {
        const Vec3 c = (x[T[0]] + x[T[1]] + x[T[2]])/3;
        const double m =
            0.5*(x[T[1]] - x[T[0]]).cross(x[T[2]] - x[T[0]]).norm()
           *(wv[T[0]] + wv[T[1]] + wv[T[2]])/3;
        for (int v : T)
        {
            sum[v] += m*c;
            wSum[v] += m;
        }
    }
    const Points x0 = x;
    const std::vector<double> theta0 = theta;
    for (int i = 0; i < n; ++i)
    {
        x[i] = project(p, 0.5*(x[i] + sum[i]/wSum[i]), theta[i]);
    }
    for (bool undone = true; undone;)
    {
        undone = false;
        for (const Triangle& T : tris)
        {
            Vec3 ns = Vec3::Zero();
            for (int v : T) ns += normalAt(p, x[v], theta[v]);
            if ((x[T[1]] - x[T[0]]).cross(x[T[2]] - x[T[0]]).dot(ns) > 0)
            {
                continue;
            }
            for (int v : T)
            {
                undone = undone || x[v] != x0[v];
                x[v] = x0[v];
                theta[v] = theta0[v];
            }
        }
    }
    double moved = 0;
    for (int i = 0; i < n; ++i) moved = std::max(moved, (x[i] - x0[i]).norm());
    return moved;
}

TriMesh generate(const Profile& p, int nPoints)
{
    if (nPoints < 12)
    {
        std::ostringstream os;
        os  << "mesh generation: " << nPoints
            << " nodes, at least 12 needed";
        throw MeshError(os.str());
    }
    if (!(p.b > 0) || !(p.evansFung || p.a > 0))
    {
        std::ostringstream os;
        os  << "mesh generation: radii " << p.a << ' ' << p.b
            << " must be positive";
        throw MeshError(os.str());
    }
    // Tuning (b = 4, a = 2..8 at the paper's node counts, Evans-Fung at
    // 400 and 1000): the volume deficit of an equilateral mesh is least
    // for a node density ~ H^(1/2) (mean curvature H; for anisotropic
    // triangles Gruber's K^(1/4)); kappa^0.375, a little less graded,
    // keeps the edge spread below 0.14 at the cost of about 1 % (relative)
    // more deficit than kappa^0.5.
    // Flips toward the closer chord need both choices at 37.5 degrees or
    // more, which keeps the smallest angles above 35 (35 degrees gives 1 %
    // less volume deficit, but a larger surface deficit for a = 3).
    const double P = 0.375, goodAngle = 37.5*M_PI/180;

    // 1. Cumulative node density (w dA) on a fine theta grid
    const int nt = 4096;
    const Density rho(p, nt, P);
    std::vector<double> cum(nt + 1, 0);
    double S = 0;
    for (int i = 0; i < nt; ++i)
    {
        const double h = 0.5*M_PI/nt;
        double W = 0;
        for (int q = 0; q < 5; ++q)
        {
            const double t = (2*i + 1 + glX[q])*h;
            const Curve C = p(t);
            const double dA = glW[q]*h*2*M_PI*C.r*std::hypot(C.r1, C.z1);
            S += dA;
            W += dA*rho(t);
        }
        cum[i + 1] = cum[i] + W;
    }

    const double golden = M_PI*(3 - std::sqrt(5.0));
    Points x(nPoints), s(nPoints);
    std::vector<double> theta(nPoints);
    for (int k = 0; k < nPoints; ++k)
    {
        const double f = (k + 0.5)/nPoints;
        const double target = f*cum[nt];
        const int j = int(std::upper_bound(cum.begin(), cum.end(), target)
            - cum.begin()) - 1;
        const int jj = std::clamp(j, 0, nt - 1);
        const double w = (target - cum[jj])/(cum[jj + 1] - cum[jj]);
        theta[k] = M_PI*(jj + w)/nt;
        const double phi = golden*k;
        x[k] = pointAt(p, theta[k], phi);
        const double zs = 1 - 2*f, rs = std::sqrt(std::max(0.0, 1 - zs*zs));
        s[k] = Vec3(rs*std::cos(phi), rs*std::sin(phi), zs);
    }

    // 2. Connectivity of the sphere points (orientation carries over: the
    //    map to the real surface keeps theta order and phi)
    std::vector<Triangle> tris = convexHull(s);

    // 3. Smoothing and flips on the real surface
    const double h = std::sqrt(4*S/(std::sqrt(3.0)*2*nPoints));  // edge
    // The shape quality settles in about 30 sweeps; later ones only trade
    // area uniformity for edge uniformity, slowly
    for (int it = 0; it < 40; ++it)
    {
        int flips = 0;
        for (int pass = 0; pass < 20; ++pass)
        {
            const int f = flipPass(p, x, theta, tris, goodAngle);
            flips += f;
            if (!f) break;
        }
        const double moved = smooth(p, rho, x, theta, tris);
        if (it >= 10 && flips == 0 && moved < 1e-3*h) break;
    }
    for (int pass = 0; pass < 20 && flipPass(p, x, theta, tris, goodAngle);
        ++pass) {}

    // 4. Checked mesh
    return TriMesh(std::move(x), std::move(tris));
}

} // End anonymous namespace


int nodesForRatio(double surface, double surfacePerNode)
{
    if (!(surface > 0) || !(surfacePerNode > 0) || !(surface/surfacePerNode < 1e8))
    {
        throw MeshError("nodesForRatio: positive surface and ratio required");
    }
    return std::max(12, int(std::lround(surface/surfacePerNode)));
}


double spheroidSurface(double a, double b)
{
    if (a == b) return 4*M_PI*b*b;
    if (a < b)
    {
        // (1 - e^2) atanh(e)/e, with 1 - e = q/(1 + e) for flat discs
        const double q = (a*a)/(b*b), e = std::sqrt(1 - q);
        const double t = e < 0.5 ? std::atanh(e)/e
            : 0.5*(std::log1p(e) - std::log(q/(1 + e)))/e;
        return 2*M_PI*b*b*(1 + q*t);
    }
    const double e = std::sqrt(1 - (b*b)/(a*a));
    return 2*M_PI*b*b*(1 + a/(b*e)*std::asin(e));
}


double spheroidVolume(double a, double b)
{
    return 4*M_PI*a*b*b/3;
}


double evansFungSurface(double R)
{
    return integrate(Profile{true, 0, R}, 0, M_PI, 400)[0];
}


double evansFungVolume(double R)
{
    return integrate(Profile{true, 0, R}, 0, M_PI, 400)[1];
}


TriMesh sphere(double r, int nPoints)
{
    return generate(Profile{false, r, r}, nPoints);
}


TriMesh spheroid(double a, double b, int nPoints)
{
    return generate(Profile{false, a, b}, nPoints);
}


TriMesh evansFung(double R, int nPoints)
{
    return generate(Profile{true, 0, R}, nPoints);
}


double scaleToVolume(TriMesh& m, double V)
{
    const double V0 = m.volume();
    if (!(V > 0) || !(V0 > 0))
    {
        std::ostringstream os;
        os  << "scaleToVolume: volumes must be positive (target " << V
            << ", mesh " << V0 << ')';
        throw MeshError(os.str());
    }
    const double s = std::cbrt(V/V0);
    const Vec3 c = m.centroid(m.points());
    m.transform(s, Eigen::Matrix3d::Identity(), (1 - s)*c);
    return s;
}

} // End namespace membrane
} // End namespace rbc
