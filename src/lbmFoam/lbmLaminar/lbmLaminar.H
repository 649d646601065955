/*---------------------------------------------------------------------------*\
    rbcLbmFoam: OpenFOAM adapter

Class
    Foam::lbmLaminar

Description
    The laminar (Stokes) stress model of the case's
    constant/turbulenceProperties, registered beside U and phi as
    pimpleFoam registers it, so that the function objects that look a
    momentum-transport model up (wallShearStress, forces with its viscous
    part from the model) run during an rbcLbmFoam run. The lattice resolves
    the flow as it is: the model's viscosity is the lattice's nu, and only
    simulationType laminar with the Stokes model is accepted (any other is
    a fatal error naming the file and entry). A case without
    turbulenceProperties gets no model.

SourceFiles
    lbmLaminar.C

\*---------------------------------------------------------------------------*/
#ifndef lbmLaminar_H
#define lbmLaminar_H

#include "fvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"

#include <memory>

namespace Foam
{

class lbmLaminar
{
public:

    //- The dictionary's name, turbulenceProperties
    static word dictName();

    //- Fatal unless the case's constant/turbulenceProperties, if any, asks
    //  for what the lattice resolves (simulationType laminar, the Stokes
    //  model); whether the case has the file
    static bool checkCase(const fvMesh& mesh);

    //- The model of constant/turbulenceProperties (nullptr where the case
    //  has none), on U and phi, with the kinematic viscosity nu
    static std::unique_ptr<lbmLaminar> New
    (
        const volVectorField& U,
        const surfaceScalarField& phi,
        const dimensionedScalar& nu
    );

    virtual ~lbmLaminar() = default;
};

} // End namespace Foam

#endif
