/*---------------------------------------------------------------------------*\
    rbcLbmFoam: OpenFOAM adapter

Description
    Reads a cell type, constant/cellTypes/<name>, into a membrane::CellType
    in lattice units, and logs every value in the dictionary's units, in SI
    and in lattice units.

Usage
    constant/cellTypes/RBC:
    \verbatim
    units       micro;      // micro: um, us, pg (force nN, pressure nN/um2,
                            // tension nN/um, energy nN um, friction pg/us);
                            // or SI (m, s, kg, N, N/m2, N/m, J)
    mesh
    {
        shape       evansFung;   // sphere | spheroid | evansFung | file
        radius      3.91;        // sphere, evansFung
        // axialRadius 4;  transverseRadius 4;   // spheroid, axis = body z
        // file "constant/geometry/cell.stl"; scale 1;  // .stl .obj .vtk .vtp
        surfacePerNode 0.322;    // or: nodes 400;
        scaleToVolume  94.1;     // optional: rescale the rest shape
    }
    mass        1;          // m_ib, mass of each point
    friction    1.17;       // xi, drag coefficient of each point
    forces                  // any of the terms of src/membrane/forces
    {
        stretching  { ks  0.008; }   // force
        bending     { kb  0.0016; }  // force
        localArea   { kal 0.01; }    // force
        globalArea  { kag 1.0; }     // force
        volume      { kv  10.0; }    // pressure
        // the later object-in-fluid forms, moduli per spring and hinge
        // whatever their size (RBClaterForms of tutorials/rbcStretching):
        // stretchingTension { ks 0.01276; } // tension, instead of stretching
        // bendingEnergy     { kb 2.82e-4; } // energy, instead of bending
        // the Skalak law (etc/cellTypes/RBCskalak):
        // skalak { Gs 0.0055; C 400; }      // tension and ratio, instead of
        //                                   // stretching and the area terms
    }
    \endverbatim

    | key            | required | default          | unit          |
    |----------------|----------|------------------|---------------|
    | units          | no       | SI               | SI or micro   |
    | mesh/shape     | yes      |                  |               |
    | mesh/nodes     | no       | from surfacePerNode |            |
    | mesh/surfacePerNode | no  | 0.322 um2        | area          |
    | mesh/scaleToVolume | no   | none             | volume        |
    | mass           | yes      |                  | mass          |
    | friction       | yes      |                  | mass/time     |
    | forces         | yes      |                  |               |

    Body axes: the symmetry axis of spheroids and of the Evans-Fung shape
    is the body z axis; a cell's rotation turns it (lbmCells).

SourceFiles
    cellTypeReader.C

\*---------------------------------------------------------------------------*/
#ifndef cellTypeReader_H
#define cellTypeReader_H

#include "IOdictionary.H"
#include "Time.H"
#include "lbmUnits.H"
#include "CellType.H"

#include <memory>

namespace Foam
{

//- Units of a cell-type dictionary, as SI factors
struct cellUnits
{
    word name;
    scalar length, mass, time;

    scalar area() const { return length*length; }
    scalar volume() const { return length*length*length; }
    scalar force() const { return mass*length/(time*time); }
    scalar pressure() const { return force()/area(); }
    scalar tension() const { return force()/length; }
    scalar energy() const { return force()*length; }
    scalar friction() const { return mass/time; }

    word lengthName() const { return name == "micro" ? "um" : "m"; }
    word forceName() const { return name == "micro" ? "nN" : "N"; }
    word pressureName() const { return name == "micro" ? "nN/um2" : "N/m2"; }
    word tensionName() const { return name == "micro" ? "nN/um" : "N/m"; }
    word energyName() const { return name == "micro" ? "nN*um" : "J"; }
    word massName() const { return name == "micro" ? "pg" : "kg"; }
    word frictionName() const { return name == "micro" ? "pg/us" : "kg/s"; }

    //- From the "units" entry (fatal if not SI or micro)
    static cellUnits New(const dictionary& dict);
};

//- The dictionary constant/cellTypes/<name> (fatal if missing)
//- The library of ready cell types: $RBC_PROJECT_DIR/etc/cellTypes
fileName cellTypeLibrary();

//- constant/cellTypes/<name> of the case or, if the case has none, the
//  library's ready type of that name
IOdictionary readCellTypeDict
(
    const Time& runTime,
    const word& name,
    const dictionary* namedIn = nullptr
);

//- Build the type in lattice units (fatal on bad input, naming the file
//  and entry). dict may be an edited copy of the file's dictionary.
//  coupled: its cells will feel the fluid (the drag's stability is
//  checked); false for membrane-only equilibria
std::unique_ptr<rbc::membrane::CellType> buildCellType
(
    const word& name,
    const dictionary& dict,
    const Time& runTime,
    const lbmUnits& units,
    const scalar rho,
    const bool verbose = true,
    const bool coupled = true
);

} // End namespace Foam

#endif
