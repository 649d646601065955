/*---------------------------------------------------------------------------*\
    rbcLbmFoam: membrane mechanics (plain C++17 with Eigen, no OpenFOAM)

Description
    The seed's direction of the area forces (Cimrak et al. 2012, Sect. 3):
    on each vertex k of triangle ABC with centroid T, the unit vector from
    T to k, times the triangle's coefficient c_t. Shared by the seed forms
    of localArea and globalArea (localAreaSeed, globalAreaSeed). These
    unit vectors sum to zero only on an equilateral triangle: on a
    distorted cell the term has a net force (shapeMeasures.H gives the
    balanced weights the default terms use).

\*---------------------------------------------------------------------------*/
#ifndef rbcMembrane_seedAreaDirections_H
#define rbcMembrane_seedAreaDirections_H

#include "shapeMeasures.H"

namespace rbc
{
namespace membrane
{

//- Add c(t) (a callable of the triangle index) along the unit vector from
//  each triangle's centroid to each of its vertices to the point forces
//  F (4 doubles a point, ForceSum::points)
template<class Coefficient>
inline void addAlongSeedDirections
(
    const TriMesh& mesh,
    const Points& x,
    const Coefficient& c,
    double* F
)
{
    const int* v = triangleVertices(mesh);
    const std::size_t nt = mesh.triangles().size();
    for (std::size_t t = 0; t < nt; ++t)
    {
        const int i[3] = {v[3*t], v[3*t + 1], v[3*t + 2]};
        const Vec3 T = (x[i[0]] + x[i[1]] + x[i[2]])/3;
        const double ct = c(t);
        for (const int k : i)
        {
            const Vec3 w = (x[k] - T).normalized();
            for (int a = 0; a < 3; ++a) F[4*k + a] += ct*w[a];
        }
    }
}

} // End namespace membrane
} // End namespace rbc

#endif
