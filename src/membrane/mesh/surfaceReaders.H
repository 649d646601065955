/*---------------------------------------------------------------------------*\
    rbcLbmFoam: membrane mechanics (plain C++17 with Eigen, no OpenFOAM)

Description
    Reading and writing closed triangulated surfaces, for cell shapes made
    outside the project.

    Formats, chosen by extension (case-insensitive):
      - .stl  ASCII or binary; binary when the size is 84 + 50 n for the
              facet count n in bytes 80-83 (binary files may also begin
              with "solid"), otherwise ASCII ("solid ... vertex x y z")
      - .obj  "v x y z" and "f i j k ..." lines; index forms i, i/t, i/t/n,
              i//n; negative indices count back from the last vertex read;
              other lines are ignored
      - .vtk  legacy ASCII POLYDATA: POINTS and POLYGONS (TRIANGLE_STRIPS
              also read; VERTICES and LINES skipped)
    Polygons are fan-triangulated. Coincident vertices (an STL file has no
    shared vertices) are merged within 1e-9 times the bounding-box
    diagonal, and vertices no triangle uses are dropped. The surface is
    then checked by TriMesh.

    Every error is a MeshError whose message starts with the file name.

SourceFiles
    surfaceReaders.C

\*---------------------------------------------------------------------------*/
#ifndef rbcMembrane_surfaceReaders_H
#define rbcMembrane_surfaceReaders_H

#include "TriMesh.H"

#include <string>

namespace rbc
{
namespace membrane
{

//- Read a closed triangulated surface (.stl, .obj, .vtk), coordinates
//  multiplied by scale; throws MeshError
TriMesh readSurface(const std::string& fileName, double scale = 1);

//- Write ASCII STL of the triangles of m at coordinates x
void writeSTL(const std::string& fileName, const TriMesh& m, const Points& x);

//- Write OBJ of the triangles of m at coordinates x
void writeOBJ(const std::string& fileName, const TriMesh& m, const Points& x);

} // End namespace membrane
} // End namespace rbc

#endif
