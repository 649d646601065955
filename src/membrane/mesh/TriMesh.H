/*---------------------------------------------------------------------------*\
    rbcLbmFoam: membrane mechanics (plain C++17 with Eigen, no OpenFOAM)

Description
    A closed, consistently oriented triangulated surface: the topology of
    an immersed object (points are immersed-boundary nodes) with its rest
    coordinates. The topology is shared by all cells of one type; the
    geometry functions take the current coordinates.

    Derived topology, built once:
      - edges   unique vertex pairs (a < b)
      - hinges  for each edge the two triangles sharing it: the edge (a, b)
                as it runs in the first triangle (a, b, c), and d the vertex
                of the second triangle (b, a, d) off the edge

    The constructor checks that the surface is usable as a membrane and
    throws MeshError naming the problem: degenerate triangles, an edge
    shared by other than two triangles (open or non-manifold), triangles
    oriented inconsistently, or inward orientation (negative volume).

SourceFiles
    TriMesh.C

\*---------------------------------------------------------------------------*/
#ifndef rbcMembrane_TriMesh_H
#define rbcMembrane_TriMesh_H

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace rbc
{
namespace membrane
{

using Vec3 = Eigen::Vector3d;
using Points = std::vector<Vec3>;
using Triangle = std::array<int, 3>;

//- A surface that cannot be a membrane
class MeshError : public std::runtime_error
{
public:
    explicit MeshError(const std::string& m) : std::runtime_error(m) {}
};

struct Hinge
{
    int a, b;   //!< common edge, as it runs in triangle t1 = (a, b, c)
    int c, d;   //!< off-edge vertices of t1 and of t2 = (b, a, d)
    int t1, t2; //!< the two triangles (indices into triangles())
};

//- Mesh quality figures
struct MeshQuality
{
    double minAngle;        //!< smallest triangle angle (degrees)
    double maxAngle;        //!< largest triangle angle (degrees)
    double edgeMin, edgeMax, edgeMean;
    double edgeSpread;      //!< standard deviation / mean of edge lengths
    double areaSpread;      //!< standard deviation / mean of triangle areas
};

class TriMesh
{
    Points points_;
    std::vector<Triangle> triangles_;
    std::vector<std::array<int, 2>> edges_;
    std::vector<Hinge> hinges_;

    void buildTopology();

public:

    TriMesh() = default;

    //- Construct and check (throws MeshError)
    TriMesh(Points points, std::vector<Triangle> triangles);

    const Points& points() const { return points_; }
    const std::vector<Triangle>& triangles() const { return triangles_; }
    const std::vector<std::array<int, 2>>& edges() const { return edges_; }
    const std::vector<Hinge>& hinges() const { return hinges_; }

    std::size_t nPoints() const { return points_.size(); }

    // Geometry of a configuration x (same numbering as points())

        //- Total surface
        double surface(const Points& x) const;

        //- Enclosed volume, sum of S n.x_centroid/3 (positive if outward)
        double volume(const Points& x) const;

        //- Mean of the points
        Vec3 centroid(const Points& x) const;

        MeshQuality quality(const Points& x) const;

        //- The largest ratio of a triangle's area in x to its rest area,
        //  and that triangle (index into triangles()): a membrane
        //  stretched locally, as a blister, shows here long before its
        //  total surface does
        double largestAreaRatio(const Points& x, int& triangle) const;

        //- Generalised winding number of point p about the surface x:
        //  1 inside, 0 outside (solid angles summed over the triangles,
        //  van Oosterom and Strackee 1983)
        double windingNumber(const Points& x, const Vec3& p) const;

        double surface() const { return surface(points_); }
        double volume() const { return volume(points_); }
        MeshQuality quality() const { return quality(points_); }

    // Edit

        //- Scale, rotate and move the rest coordinates (x' = R s x + t)
        void transform(double scale, const Eigen::Matrix3d& R, const Vec3& t);
};

//- Dihedral angle at a hinge, measured inside the body, in (0, 2 pi):
//  pi for a flat pair, below pi where the surface is convex
double dihedralAngle(const Points& x, const Hinge& h);

} // End namespace membrane
} // End namespace rbc

#endif
