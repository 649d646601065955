/*---------------------------------------------------------------------------*\
    rbcLbmFoam: OpenFOAM adapter

Description
    Which lattice condition a patch gets, from its U and p conditions as
    pimpleFoam reads them in 0/U and 0/p:

    | U                                  | p                  | lattice        |
    |------------------------------------|--------------------|----------------|
    | noSlip, fixedValue zero            | zeroGradient, ...  | bounceBack     |
    | fixedValue tangential, movingWall- | zeroGradient, ...  | velocityBB     |
    |   Velocity                         |                    |  (moving wall) |
    | fixedValue with inflow             | zeroGradient, ...  | velocityBB     |
    |                                    |                    |  (inlet)       |
    | zeroGradient, inletOutlet,         | fixedValue,        | pressureNEQ    |
    |   pressureInletOutletVelocity      |   totalPressure    |  (outlet)      |
    | cyclic                             | cyclic             | periodic       |

    Anything else is a fatal error naming the file, the patch and its type.

\*---------------------------------------------------------------------------*/
#ifndef lbmPatches_H
#define lbmPatches_H

#include "volFields.H"

//- FatalIOError naming a field's file (e.g. 0/U)
#define FatalIOErrorInField(fld)                                             \
    ::Foam::FatalIOError                                                    \
    (                                                                       \
        FUNCTION_NAME, __FILE__, __LINE__, (fld).objectPath(), -1, -1       \
    )

namespace Foam
{

struct lbmPatchKind
{
    //- wall, movingWall, velocityInlet, fixedPressure (inlet or outlet), periodic
    word kind;

    //- Name of the lattice condition (src/lbm/boundary)
    word latticeType;
};

//- Classify patch i from the U and p fields; fatal on unsupported input
lbmPatchKind classifyPatch
(
    const volVectorField& U,
    const volScalarField& p,
    const label patchi
);

} // End namespace Foam

#endif
