/*---------------------------------------------------------------------------*\
    rbcLbmFoam: membrane mechanics

Description
    Direction weights of the area terms: for triangle ABC with centroid T
    the seed (Cimrak et al. 2012, Sect. 3) pushes each vertex along the
    unit vector w_A from T to A. Unit vectors from the centroid do not sum
    to zero unless the triangle is equilateral, so a term built on them
    pushes a distorted cell around. Here
        w_A = (A - T)/t,   t = sqrt((|A-T|^2 + |B-T|^2 + |C-T|^2)/3)
    which is the seed's unit vector on an equilateral triangle, sums to
    zero on any triangle and is parallel to A - T (no torque).

\*---------------------------------------------------------------------------*/
#ifndef rbcMembrane_areaWeights_H
#define rbcMembrane_areaWeights_H

#include "TriMesh.H"

#include <cmath>

namespace rbc
{
namespace membrane
{

//- Add c w_k to F at the three vertices of triangle T
inline void addAreaForce
(
    const Points& x,
    const Triangle& T,
    const double c,
    Points& F
)
{
    const Vec3 t = (x[T[0]] + x[T[1]] + x[T[2]])*(1.0/3);
    const Vec3 d0 = x[T[0]] - t;
    const Vec3 d1 = x[T[1]] - t;
    const Vec3 d2 = x[T[2]] - t;
    const double s =
        c/std::sqrt((d0.squaredNorm() + d1.squaredNorm() + d2.squaredNorm())*(1.0/3));
    F[T[0]] += s*d0;
    F[T[1]] += s*d1;
    F[T[2]] += s*d2;
}

inline double triangleArea(const Points& x, const Triangle& T)
{
    return 0.5*(x[T[1]] - x[T[0]]).cross(x[T[2]] - x[T[0]]).norm();
}

} // End namespace membrane
} // End namespace rbc

#endif
