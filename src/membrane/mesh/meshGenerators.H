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
      1. Fibonacci spiral equal in the cumulative measure W(theta) of
         w dA on the real surface (Gonzalez 2010, Math. Geosci. 42:49):
         node k at W(theta_k) = (k + 1/2)/N W(pi), phi_k = k pi (3 - sqrt 5).
         w, the node density, grows with the curvature:
         w = (kappa/kappaMean)^0.375, kappa^2 = (k1^2 + k2^2)/2 (k1, k2
         principal curvatures), within [1/2, 2]; w = 1 on a sphere. The
         inscribed polyhedron's volume deficit per area goes as
         H x (triangle area) (H the mean curvature), so putting more nodes where the surface is
         more curved (the rim of an oblate cell) lowers it at a given N.
      2. Connectivity: the convex hull of the nodes mapped to the unit
         sphere (z' = 1 - 2 W/W(pi), same phi; the map makes the density
         uniform, so the hull is the spherical Delaunay triangulation of
         a uniform set).
      3. Up to 40 sweeps of tangential Laplacian smoothing alternated with
         edge flips. Smoothing: each node moves half-way to the mean of
         its one-ring triangle centroids weighted by the triangle areas
         times w (with w = 1 a mean of its neighbours weighted by the
         areas, which evens them better than the plain mean; with w it
         keeps the areas ~ 1/w), then back onto the exact surface
         (phi = atan2(y, x), theta by Newton on the distance to the
         profile); a move that would turn a triangle against the surface
         normal is undone. Flips: of the two diagonals of a quad, the
         one whose midpoint is closer to the surface where both choices
         have all angles of 37.5 degrees or more (this aligns edges with
         the directions of least curvature where the curvature is
         anisotropic, as on an oblate rim, which the polyhedron then
         follows more closely), else the one with the larger smallest
         angle (Delaunay); never one that duplicates an edge or folds a
         triangle. Stops when no flip is left and the largest move is
         below 1e-3 edge lengths.
      4. TriMesh construction, which checks the result.
    Every node is on the analytic surface (to rounding); the volume is
    below the analytic one by the chords' sagitta, O(1/N): for b = 4 at
    the paper's node counts 1.42 % (a = 2, 431 nodes), 1.09 % (a = 3),
    0.91 % (sphere, 624) down to 0.56 % (a = 8, 1068). No polyhedron with
    its nodes on the surface can get a = 2 or a = 3 within 1 %: the best
    possible, asymptotically (Gruber 1993, Forum Math. 5:521), is 1.26 %
    and 1.04 %. scaleToVolume restores the volume where it matters.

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
