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

    //- A file of the series: its time (the value of its time directory's
    //  name, as ParaView's .foam reader takes it), the file relative to the
    //  .pvd, and whether this run wrote it
    struct Entry
    {
        scalar time;
        fileName file;
        bool thisRun;
    };

    //- The series in time order: this run's files and an earlier run's
    //  that are still there (as OpenFOAM leaves their time directories)
    std::vector<Entry> entries_;

    //- The start time of this run: its entries after it are the ones
    //  purgeWrite may remove (as OpenFOAM keeps the start time's directory
    //  and an earlier run's)
    scalar startTime_;

    void writeSeries() const;

    //- Add e in time order, or replace the entry of its file
    void add(const Entry& e);

public:

    //- Series <casePath>/membranes.pvd, files in <casePath>/membranes/;
    //  an earlier run's entries whose files are there are kept (also
    //  those after startTime, until this run writes their times again:
    //  their time directories stay as well); a negative startTime starts
    //  a new series
    membraneVtkWriter(const fileName& casePath, const scalar startTime);

    //- Write all cells at a time. toSI: position of lattice point x is
    //  origin + dx x; velocity and force factors to m/s and N. With keep
    //  > 0 (controlDict's purgeWrite) only the last keep files after the
    //  start time stay, as OpenFOAM keeps only the last keep time
    //  directories. The file is named for the time as its time directory
    //  is (timeName: timeFormat and timePrecision of controlDict), and its
    //  time in the series is that name's value. With keepExisting an
    //  existing file of that time is left as it is (a restart's start
    //  time: the run before wrote it, with the forces of its own step)
    fileName write
    (
        const label keep,
        const bool keepExisting,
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
