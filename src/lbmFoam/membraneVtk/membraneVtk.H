/*---------------------------------------------------------------------------*\
    rbcLbmFoam: OpenFOAM adapter

Description
    Membranes for ParaView, written with the VTK library:
      - one PolyData file (.vtp) per write time with every cell's surface,
        points in metres, point data velocity (m/s), force (N) and cellId,
        triangle data cellId and typeId;
      - a series file <case>/membranes.pvd listing them with their times,
        which ParaView opens beside the case's .foam file.
    And the reader of .vtp surfaces for cell meshes.

SourceFiles
    membraneVtk.C

\*---------------------------------------------------------------------------*/
#ifndef membraneVtk_H
#define membraneVtk_H

#include "fileName.H"
#include "scalar.H"
#include "point.H"
#include "TriMesh.H"

#include <deque>
#include <utility>
#include <vector>

namespace rbc { namespace membrane { struct Cell; } }

namespace Foam
{

//- Read a closed triangulated .vtp surface (coordinates times scale)
rbc::membrane::TriMesh readVtpSurface(const fileName& file, const scalar scale);

class membraneVtkWriter
{
    //- The series file
    fileName pvd_;

    //- Directory of the .vtp files
    fileName dir_;

    //- (time, file relative to the .pvd) written so far
    std::vector<std::pair<scalar, fileName>> entries_;

    //- The start time of this run: its entries after it are the ones
    //  purgeWrite may remove (as OpenFOAM keeps the start time's directory
    //  and an earlier run's)
    scalar startTime_;

    void writeSeries() const;

public:

    //- Series <casePath>/membranes.pvd, files in <casePath>/membranes/;
    //  entries of earlier runs at times before startTime are kept
    membraneVtkWriter(const fileName& casePath, const scalar startTime);

    //- Write all cells at a time. toSI: position of lattice point x is
    //  origin + dx x; velocity and force factors to m/s and N. With keep
    //  > 0 (controlDict's purgeWrite) only the last keep files after the
    //  start time stay, as OpenFOAM keeps only the last keep time
    //  directories. The file is named for the time as its time directory
    //  is (timeName: timeFormat and timePrecision of controlDict)
    fileName write
    (
        const label keep,
        const scalar time,
        const word& timeName,
        const std::deque<rbc::membrane::Cell>& cells,
        const std::vector<std::string>& typeNames,
        const point& origin,
        const scalar dx,
        const scalar velocityToSI,
        const scalar forceToSI
    );
};

} // End namespace Foam

#endif
