#include "TriMesh.H"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace rbc
{
namespace membrane
{

TriMesh::TriMesh(Points points, std::vector<Triangle> triangles)
:
    points_(std::move(points)),
    triangles_(std::move(triangles))
{
    buildTopology();
}


void TriMesh::buildTopology()
{
    const int np = int(points_.size());
    if (np < 3 || triangles_.empty())
    {
        throw MeshError("no triangles: not a surface");
    }

    // Directed edge -> triangle; every directed edge once, its reverse once
    std::map<std::pair<int, int>, int> directed;
    for (std::size_t t = 0; t < triangles_.size(); ++t)
    {
        const Triangle& T = triangles_[t];
        for (int v : T)
        {
            if (v < 0 || v >= np)
            {
                std::ostringstream os;
                os  << "triangle " << t << " refers to point " << v
                    << " of " << np;
                throw MeshError(os.str());
            }
        }
        if (T[0] == T[1] || T[1] == T[2] || T[0] == T[2])
        {
            std::ostringstream os;
            os  << "triangle " << t << " is degenerate (repeated vertex)";
            throw MeshError(os.str());
        }
        const Vec3 n =
            (points_[T[1]] - points_[T[0]]).cross(points_[T[2]] - points_[T[0]]);
        if (!(n.norm() > 0))
        {
            std::ostringstream os;
            os  << "triangle " << t << " has zero area";
            throw MeshError(os.str());
        }
        for (int e = 0; e < 3; ++e)
        {
            const std::pair<int, int> key{T[e], T[(e + 1) % 3]};
            if (!directed.emplace(key, int(t)).second)
            {
                std::ostringstream os;
                os  << "edge (" << key.first << ' ' << key.second
                    << ") is used twice in the same direction (triangles "
                    << directed[key] << " and " << t
                    << "): inconsistent orientation or non-manifold edge";
                throw MeshError(os.str());
            }
        }
    }

    edges_.clear();
    hinges_.clear();
    for (const auto& de : directed)
    {
        const int a = de.first.first;
        const int b = de.first.second;
        const auto rev = directed.find({b, a});
        if (rev == directed.end())
        {
            std::ostringstream os;
            os  << "edge (" << a << ' ' << b << ") of triangle " << de.second
                << " has no neighbour: the surface is open";
            throw MeshError(os.str());
        }
        if (a > b) continue;

        edges_.push_back({a, b});
        const Triangle& t1 = triangles_[de.second];
        const Triangle& t2 = triangles_[rev->second];
        Hinge h{a, b, -1, -1, de.second, rev->second};
        for (int v : t1) if (v != a && v != b) h.c = v;
        for (int v : t2) if (v != a && v != b) h.d = v;
        hinges_.push_back(h);
    }

    // Every point used
    std::vector<char> used(np, 0);
    for (const Triangle& T : triangles_) for (int v : T) used[v] = 1;
    const auto unused = std::count(used.begin(), used.end(), 0);
    if (unused)
    {
        std::ostringstream os;
        os  << unused << " point(s) belong to no triangle";
        throw MeshError(os.str());
    }

    // Euler characteristic of a closed genus-0 surface
    const long chi =
        long(np) - long(edges_.size()) + long(triangles_.size());
    if (chi != 2)
    {
        std::ostringstream os;
        os  << "Euler characteristic V - E + F = " << chi
            << " (2 for a closed surface without holes or handles):"
            << " several pieces or a non-manifold vertex";
        throw MeshError(os.str());
    }

    const double V = volume(points_);
    if (!(V > 0))
    {
        std::ostringstream os;
        os  << "enclosed volume " << V
            << " is not positive: the triangles point inward"
               " (reverse their orientation)";
        throw MeshError(os.str());
    }
}


double TriMesh::surface(const Points& x) const
{
    double S = 0;
    for (const Triangle& T : triangles_)
    {
        S += 0.5*(x[T[1]] - x[T[0]]).cross(x[T[2]] - x[T[0]]).norm();
    }
    return S;
}


double TriMesh::largestAreaRatio(const Points& x, int& triangle) const
{
    double top = 0;
    triangle = -1;
    for (std::size_t t = 0; t < triangles_.size(); ++t)
    {
        const Triangle& T = triangles_[t];
        const double a = (x[T[1]] - x[T[0]]).cross(x[T[2]] - x[T[0]]).norm();
        const double a0 =
            (points_[T[1]] - points_[T[0]]).cross(points_[T[2]] - points_[T[0]]).norm();
        // (a0 > 0: the constructor refuses degenerate triangles)
        if (a > top*a0)
        {
            top = a/a0;
            triangle = int(t);
        }
    }
    return top;
}


double TriMesh::volume(const Points& x) const
{
    double V = 0;
    for (const Triangle& T : triangles_)
    {
        V += x[T[0]].dot(x[T[1]].cross(x[T[2]]));
    }
    return V/6;
}


Vec3 TriMesh::centroid(const Points& x) const
{
    Vec3 c = Vec3::Zero();
    for (const Vec3& p : x) c += p;
    return c/double(x.size());
}


MeshQuality TriMesh::quality(const Points& x) const
{
    MeshQuality q{180, 0, 1e300, 0, 0, 0, 0};
    double sum = 0, sum2 = 0;
    for (const auto& e : edges_)
    {
        const double L = (x[e[1]] - x[e[0]]).norm();
        q.edgeMin = std::min(q.edgeMin, L);
        q.edgeMax = std::max(q.edgeMax, L);
        sum += L;
        sum2 += L*L;
    }
    const double ne = double(edges_.size());
    q.edgeMean = sum/ne;
    q.edgeSpread = std::sqrt(std::max(0.0, sum2/ne - q.edgeMean*q.edgeMean))/q.edgeMean;

    double aSum = 0, aSum2 = 0;
    for (const Triangle& T : triangles_)
    {
        for (int k = 0; k < 3; ++k)
        {
            const Vec3 u = x[T[(k + 1) % 3]] - x[T[k]];
            const Vec3 v = x[T[(k + 2) % 3]] - x[T[k]];
            const double ang =
                std::atan2(u.cross(v).norm(), u.dot(v))*180/M_PI;
            q.minAngle = std::min(q.minAngle, ang);
            q.maxAngle = std::max(q.maxAngle, ang);
        }
        const double A =
            0.5*(x[T[1]] - x[T[0]]).cross(x[T[2]] - x[T[0]]).norm();
        aSum += A;
        aSum2 += A*A;
    }
    const double nt = double(triangles_.size());
    const double aMean = aSum/nt;
    q.areaSpread = std::sqrt(std::max(0.0, aSum2/nt - aMean*aMean))/aMean;
    return q;
}


double TriMesh::windingNumber(const Points& x, const Vec3& p) const
{
    double omega = 0;
    for (const Triangle& T : triangles_)
    {
        const Vec3 a = x[T[0]] - p, b = x[T[1]] - p, c = x[T[2]] - p;
        const double la = a.norm(), lb = b.norm(), lc = c.norm();
        const double num = a.dot(b.cross(c));
        const double den =
            la*lb*lc + a.dot(b)*lc + b.dot(c)*la + c.dot(a)*lb;
        omega += 2*std::atan2(num, den);
    }
    return omega/(4*M_PI);
}


void TriMesh::transform(double scale, const Eigen::Matrix3d& R, const Vec3& t)
{
    for (Vec3& p : points_) p = R*(scale*p) + t;
}


double dihedralAngle(const Points& x, const Hinge& h)
{
    const Vec3 e = x[h.b] - x[h.a];
    const Vec3 n1 = e.cross(x[h.c] - x[h.a]);
    const Vec3 n2 = (-e).cross(x[h.d] - x[h.b]);
    // Bending angle between the outward normals, positive where convex
    const double phi = std::atan2(n1.cross(n2).dot(e)/e.norm(), n1.dot(n2));
    return M_PI - phi;
}

} // End namespace membrane
} // End namespace rbc
