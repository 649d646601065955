/*---------------------------------------------------------------------------*\
    rbcLbmFoam: membrane mechanics (plain C++17 with Eigen, no OpenFOAM)

Description
    What the force terms share, so that a configuration is measured once
    and the triangles are walked once for all terms together:

      Shape     the measures of a configuration x: per triangle ABC the
                vector m = (B - A) x (C - A) = 2 S n and its length 2 S,
                per edge AB the vector B - A and its squared length
                (structure of arrays, one vectorised pass each), the total
                surface and the enclosed volume sum A.m/6;
      ForceSum  where the terms put their forces: on the points directly,
                or as a coefficient per triangle of one of two shapes,
                applied to the points once for all terms (apply):
                  area    c_t: c_t w_k on each vertex k
                  normal  d_t: d_t m_t on each vertex.

    Direction weights of the area terms: for triangle ABC with centroid T
    the seed (Cimrak et al. 2012, Sect. 3) pushes each vertex along the
    unit vector from T to A. Unit vectors from the centroid do not sum to
    zero unless the triangle is equilateral, so a term built on them
    pushes a distorted cell around. Here
        w_A = (A - T)/t,   t = sqrt((|A-T|^2 + |B-T|^2 + |C-T|^2)/3)
    which is the seed's unit vector on an equilateral triangle, sums to
    zero on any triangle and is parallel to A - T (no torque).

    localArea, globalArea and volume are such triangle coefficients;
    stretching and bending add to the points.

    ShapeBatch and ForceSumBatch do the same for up to batchLanes cells of
    one type at once, one cell per lane of a vector: the cells share the
    mesh, so each element's vertex indices serve all lanes, its values
    are contiguous vectors (element-major, lane-minor) and adding them to
    the points is one vector add per component, with no gathers. Each lane
    gets the sums of Shape and ForceSum, in the same order (the per-element
    arithmetic is shared, inline, by the two), so a cell's forces are the
    same to the last bit alone or in a batch.

SourceFiles
    shapeMeasures.C

\*---------------------------------------------------------------------------*/
#ifndef rbcMembrane_shapeMeasures_H
#define rbcMembrane_shapeMeasures_H

#include "TriMesh.H"

#include <vector>

namespace rbc
{
namespace membrane
{

//- Flat vertex indices of the triangles (3 per triangle)
inline const int* triangleVertices(const TriMesh& mesh)
{
    static_assert(sizeof(Triangle) == 3*sizeof(int), "Triangle is 3 ints");
    return mesh.triangles().front().data();
}

//- Flat vertex indices of the edges (2 per edge)
inline const int* edgeVertices(const TriMesh& mesh)
{
    static_assert(sizeof(std::array<int, 2>) == 2*sizeof(int), "edge is 2 ints");
    return mesh.edges().front().data();
}

//- Flat coordinates of the points (3 per point)
inline const double* coordinates(const Points& x)
{
    static_assert(sizeof(Vec3) == 3*sizeof(double), "Vec3 is 3 doubles");
    return x.front().data();
}


struct Shape
{
    const Points* x = nullptr;

    //- m = (B - A) x (C - A) of each triangle, by component
    std::vector<double> mx, my, mz;

    //- |m| = twice the triangle's area
    std::vector<double> twoS;

    //- Per edge AB (TriMesh::edges() order, which is the hinges' order
    //  too): e = B - A by component, |e|^2 and |e| (stretching and bending
    //  both need it)
    std::vector<double> ex, ey, ez, le2, le;

    //- Total surface and enclosed volume
    double surface = 0, volume = 0;

    //- Measure configuration x of mesh (same numbering)
    void measure(const TriMesh& mesh, const Points& x);
};


class ForceSum
{
    Points* F_ = nullptr;
    std::vector<double> area_, normal_;
    bool hasArea_ = false, hasNormal_ = false;

    //- The point forces of the terms, 4 per point (x, y, z, 0): a term's
    //  share of a point is one vector add (add4 of vec4.H), where 3
    //  separate additions to a Vec3 cost 3 loads, adds and stores
    std::vector<double> acc_;

    //- Per-triangle vertex forces of apply (9 per triangle)
    std::vector<double> work_;

public:

    //- Start a sum that adds to F
    void reset(Points& F)
    {
        F_ = &F;
        hasArea_ = hasNormal_ = false;
        acc_.assign(4*F.size(), 0.0);
    }

    //- The point forces, 4 doubles per point (x, y, z, 0), to add to
    double* points() { return acc_.data(); }

    //- The area coefficients c_t (zero on first use), to add to
    double* areaCoefficients(std::size_t nTriangles);

    //- The normal coefficients d_t (zero on first use), to add to
    double* normalCoefficients(std::size_t nTriangles);

    //- Add the triangle coefficients' forces and the point forces to
    //  the F of reset
    void apply(const TriMesh& mesh, const Shape& s);
};


//- Cells in one batch: the 8 doubles of an AVX-512 vector
constexpr int batchLanes = 8;

//- The batched loops in whole 512-bit vectors where the build machine has
//  them (GCC prefers 256-bit vectors on most AVX-512 machines, which would
//  take two instructions for every operation on the 8 lanes)
#ifdef __AVX512F__
#define RBC_BATCH_VECTORS __attribute__((target("prefer-vector-width=512")))
#else
#define RBC_BATCH_VECTORS
#endif

//- One value per lane, aligned to a cache line (a vector load)
struct alignas(64) Lanes
{
    double v[batchLanes];
};


struct ShapeBatch
{
    //- Cells in use (the lanes past them repeat the first cell)
    int n = 0;

    //- The points of the cells, lane-minor: point p's coordinate a of the
    //  cell in lane l is X[3 p + a].v[l]
    std::vector<Lanes> X;

    //- As Shape, per element one Lanes
    std::vector<Lanes> mx, my, mz, twoS;
    std::vector<Lanes> ex, ey, ez, le2, le;
    Lanes surface, volume;

    //- Measure the n cells x[0..n) (n from 1 to batchLanes) of mesh
    void measure(const TriMesh& mesh, const Points* const x[], int n);
};


class ForceSumBatch
{
    //- The point forces, lane-minor: acc_[3 p + a] (no pad: each
    //  component is a vector of its own)
    std::vector<Lanes> acc_;
    std::vector<Lanes> area_, normal_;
    bool hasArea_ = false, hasNormal_ = false;

public:

    //- Start a sum for cells of nPoints points
    void reset(std::size_t nPoints);

    //- The point forces, as doubles: [(3 p + a) batchLanes + l], to add to
    double* points() { return acc_.front().v; }

    //- The coefficients c_t and d_t, [t batchLanes + l], to add to
    double* areaCoefficients(std::size_t nTriangles);
    double* normalCoefficients(std::size_t nTriangles);

    //- Add lane l's k to every triangle's coefficient of lane l (a term
    //  of the whole cell, as globalArea and volume are)
    static void addToEvery(double* coefficients, std::size_t nTriangles, const Lanes& k);

    //- Add the triangle coefficients' forces and the point forces of each
    //  lane l < s.n to F[l]
    void apply(const TriMesh& mesh, const ShapeBatch& s, Points* const F[]);
};

} // End namespace membrane
} // End namespace rbc

#endif
