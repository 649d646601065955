/*---------------------------------------------------------------------------*\
    rbcLbmFoam: OpenFOAM adapter
\*---------------------------------------------------------------------------*/
#include "lbmLaminar.H"

#include "IOdictionary.H"
#include "fileOperation.H"
#include "turbulentTransportModel.H"

namespace
{

using namespace Foam;

//- The lattice's viscosity as an incompressible transport model (the case's
//  transportProperties is the lattice's; it is not read a second time)
class lbmTransport
:
    public transportModel
{
    const fvMesh& mesh_;
    const dimensionedScalar nu_;

public:

    lbmTransport(const fvMesh& mesh, const dimensionedScalar& nu)
    :
        mesh_(mesh),
        nu_(nu)
    {}

    tmp<volScalarField> nu() const override
    {
        return tmp<volScalarField>::New
        (
            IOobject
            (
                "nu",
                mesh_.time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh_,
            nu_
        );
    }

    tmp<scalarField> nu(const label patchi) const override
    {
        return tmp<scalarField>::New
        (
            mesh_.boundary()[patchi].size(),
            nu_.value()
        );
    }

    void correct() override {}

    bool read() override { return true; }
};


class laminarStokes
:
    public lbmLaminar
{
    lbmTransport transport_;
    autoPtr<incompressible::turbulenceModel> model_;

public:

    laminarStokes
    (
        const volVectorField& U,
        const surfaceScalarField& phi,
        const dimensionedScalar& nu
    )
    :
        transport_(U.mesh(), nu),
        model_(incompressible::turbulenceModel::New(U, phi, transport_))
    {
        model_->validate();
        // Not re-read during the run (runTimeModifiable): the model is the
        // lattice's, chosen at the start; an edit is warned about instead
        // (lbmFluid::checkEdits), and a half-saved file cannot stop the run
        labelList& watches = model_->watchIndices();
        forAllReverse(watches, i)
        {
            fileHandler().removeWatch(watches[i]);
        }
        watches.clear();
    }
};

} // End anonymous namespace


Foam::word Foam::lbmLaminar::dictName()
{
    return turbulenceModel::propertiesName;
}


bool Foam::lbmLaminar::checkCase(const fvMesh& mesh)
{
    IOobject io
    (
        turbulenceModel::propertiesName,
        mesh.time().constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        return false;
    }
    {
        const IOdictionary dict(io);
        const word type(dict.get<word>("simulationType"));
        if (type != "laminar")
        {
            FatalIOErrorInFunction(dict)
                << "simulationType " << type << " is not allowed: laminar."
                << nl << "    rbcLbmFoam resolves the flow on the lattice"
                << " (no turbulence model); for pimpleFoam on the same case"
                << " the flow of a microchannel is laminar too"
                << exit(FatalIOError);
        }
        // (checked before the model is made: another laminar model would
        // first ask for its own fields, such as Maxwell's 0/sigma)
        const dictionary* laminar = dict.findDict("laminar");
        if (laminar && laminar->found("laminarModel"))
        {
            const word model(laminar->get<word>("laminarModel"));
            if (model != "Stokes")
            {
                FatalIOErrorInFunction(*laminar)
                    << "laminarModel " << model << " is not allowed: Stokes"
                    << " (the Newtonian fluid the lattice resolves). Set"
                    << " 'laminar { laminarModel Stokes; }' or leave the"
                    << " 'laminar' sub-dictionary out"
                    << exit(FatalIOError);
            }
        }
    }
    return true;
}


std::unique_ptr<Foam::lbmLaminar> Foam::lbmLaminar::New
(
    const volVectorField& U,
    const surfaceScalarField& phi,
    const dimensionedScalar& nu
)
{
    if (!checkCase(U.mesh())) return nullptr;
    return std::unique_ptr<lbmLaminar>(new laminarStokes(U, phi, nu));
}
