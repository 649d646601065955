/*---------------------------------------------------------------------------*\
    rbcLbmFoam: membrane mechanics (plain C++17 with Eigen, no OpenFOAM)

Description
    Closed, outward, near-uniform triangulations of the rest shapes of the
    immersed cells, and their analytic surface and volume.

    All shapes are surfaces of revolution about z,
        P(theta, phi) = (r(theta) cos phi, r(theta) sin phi, z(theta)),
    theta in [0, pi]:
      - spheroid, axial radius a (along z), transverse radius b:
            r = b sin(theta),  z = a cos(theta)
        V = 4/3 pi a b^2;  S = 4 pi b^2 (a = b),
        S = 2 pi b^2 [1 + (1 - e^2)/e atanh(e)],  e^2 = 1 - a^2/b^2 (a < b),
        S = 2 pi b^2 [1 + a/(b e) asin(e)],       e^2 = 1 - b^2/a^2 (a > b)
      - Evans-Fung biconcave disc of radius R (Evans & Fung 1972,
        Microvasc. Res. 4:335), rho = r/R:
            z(rho) = +-0.5 R sqrt(1 - rho^2) (c0 + c1 rho^2 + c2 rho^4),
            c0 = 0.207, c1 = 2.002, c2 = -1.122,
        parametrised without the sqrt singularity at the rim by rho = sin:
            r = R sin(theta), z = 0.5 R cos(theta) (c0 + c1 s + c2 s^2),
            s = sin^2(theta);
        S = int 2 pi r |dP/dtheta| dtheta,  V = -int pi r^2 dz/dtheta dtheta,
        by composite 5-point Gauss-Legendre quadrature (smooth integrands,
        accurate to rounding).

    Mesh generation, for any number of nodes N >= 12:
      1. Fibonacci spiral equal in the cumulative area A(theta) of the real
         surface (Gonzalez 2010, Math. Geosci. 42:49): node k at
         A(theta_k) = (k + 1/2)/N S, phi_k = k pi (3 - sqrt 5).
      2. Connectivity: the convex hull of the nodes mapped to the unit
         sphere (z' = 1 - 2 A/S, same phi; the map keeps areas, so the
         hull is the spherical Delaunay triangulation of a uniform set).
      3. Up to 40 sweeps of tangential Laplacian smoothing alternated with
         Delaunay edge flips. Smoothing: each node moves half-way to the
         area-weighted mean of its one-ring triangle centroids (a mean of
         its neighbours weighted by the triangle areas, which evens the
         areas better than the plain mean), then back onto the exact
         surface (phi = atan2(y, x), theta by Newton on the distance to the
         profile); a move that would turn a triangle against the surface
         normal is undone. Flips: an edge whose two opposite angles sum to
         more than pi, unless the new edge exists already (non-manifold)
         or a new triangle would fold. Stops when no flip is left and the
         largest move is below 1e-3 edge lengths.
      4. TriMesh construction, which checks the result.

SourceFiles
    meshGenerators.C

\*---------------------------------------------------------------------------*/
#ifndef rbcMembrane_meshGenerators_H
#define rbcMembrane_meshGenerators_H

#include "TriMesh.H"

namespace rbc
{
namespace membrane
{

//- Node count for a surface and a surface-per-node ratio (rounded, >= 12)
int nodesForRatio(double surface, double surfacePerNode);

//- Analytic surface and volume of a spheroid: axial radius a along z,
//  transverse radius b in x and y (oblate a < b, sphere, prolate a > b)
double spheroidSurface(double a, double b);
double spheroidVolume(double a, double b);

//- Surface and volume of the Evans-Fung shape of radius R (quadrature)
double evansFungSurface(double R);
double evansFungVolume(double R);

//- Triangulated sphere of radius r about the origin
TriMesh sphere(double r, int nPoints);

//- Triangulated spheroid (axial a along z, transverse b) about the origin
TriMesh spheroid(double a, double b, int nPoints);

//- Triangulated Evans-Fung shape of radius R, axis z, about the origin
TriMesh evansFung(double R, int nPoints);

//- Scale the rest shape uniformly about its centroid so that its volume
//  is V; returns the scale factor
double scaleToVolume(TriMesh& m, double V);

} // End namespace membrane
} // End namespace rbc

#endif
