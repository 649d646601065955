#include "lbmFluid.H"
#include "Time.H"
#include "CollisionModel.H"
#include "BoundaryCondition.H"

#include <cmath>
#include <stdexcept>

// * * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * //

void Foam::lbmFluid::checkRelaxation() const
{
    const scalar tau = units_.tau(nu_.value());
    const scalar dt = units_.dt();
    const scalar dx = units_.dx();
    const dictionary& controlDict = runTime_.controlDict();

    const scalar minTau =
        lbmProperties_.getOrDefault<scalar>("minTau", 0.501);
    if (!(tau >= minTau) || !std::isfinite(tau))
    {
        FatalIOErrorInFunction(controlDict)
            << "Relaxation time tau = 3 nu deltaT/dx^2 + 1/2 = " << tau
            << " is too close to 0.5: it must be >= minTau = " << minTau
            << " (lbmProperties; the scheme is unstable as tau -> 0.5)" << nl
            << "    (deltaT = " << dt << " s in system/controlDict, nu = "
            << nu_.value() << " m2/s in constant/transportProperties,"
            << " dx = " << dx << " m from the mesh)." << nl
            << "    Allowed: deltaT >= " << units_.dtForTau(minTau, nu_.value())
            << " s; tau = 0.55 needs deltaT = "
            << units_.dtForTau(0.55, nu_.value()) << " s."
            << exit(FatalIOError);
    }
    if (tau < 0.55)
    {
        WarningInFunction
            << "tau = " << tau << " is close to 0.5: the run may be unstable."
            << " deltaT >= " << units_.dtForTau(0.55, nu_.value())
            << " s gives tau >= 0.55." << endl;
    }
}


void Foam::lbmFluid::setBoundaries()
{
    using namespace rbc::lbm;
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    patchKinds_.setSize(pbm.size());
    Lattice& lat = lmesh_.lattice();

    forAll(pbm, patchi)
    {
        patchKinds_[patchi] = classifyPatch(U_, p_, patchi);
        const lbmPatchKind& pk = patchKinds_[patchi];
        if (pk.kind == "periodic") continue;

        const int id = solver_->addBoundary
        (
            BoundaryCondition::New(pk.latticeType, pbm[patchi].name())
        );
        BoundaryCondition& bc = solver_->boundary(id);
        const List<Vector<label>>& ghosts = lmesh_.faceGhost(patchi);
        const labelList& ghostFace = lmesh_.ghostFace(patchi);
        const fvPatchVectorField& Up = U_.boundaryField()[patchi];
        const fvPatchScalarField& pp = p_.boundaryField()[patchi];

        forAll(ghosts, m)
        {
            const Vector<label>& g = ghosts[m];
            const label facei = ghostFace[m];
            lat.setBoundaryId(g.x(), g.y(), g.z(), id);
            if (pk.latticeType == "velocityBounceBack")
            {
                const vector u = units_.uToLattice(Up[facei]);
                bc.setGhostValue(lmesh_.nodeIndex(g), {u.x(), u.y(), u.z()});
            }
            else if (pk.latticeType == "pressureNonEquilibrium")
            {
                bc.setGhostValue
                (
                    lmesh_.nodeIndex(g), {units_.pToRho(pp[facei]), 0, 0}
                );
            }
        }
        if (pk.latticeType == "pressureNonEquilibrium")
        {
            bc.setUniformValue({1, 0, 0});
        }
        Info<< "    patch " << pbm[patchi].name() << ": " << pk.kind
            << " (U " << Up.type() << ", p " << pp.type() << ") -> "
            << pk.latticeType << nl;
    }

    lat.finaliseGeometry();
    try
    {
        const std::size_t nLinks = solver_->buildLinks();
        Info<< "    " << nLinks << " boundary links" << nl;
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "Lattice boundary set-up failed: " << e.what() << nl
            << "    (every solid node next to fluid must be behind a"
            << " boundary face of the mesh)" << exit(FatalError);
    }
}


void Foam::lbmFluid::initialise()
{
    using namespace rbc::lbm;
    // Fluid at rest everywhere, then each cell's node from U and p (a
    // voxelised mesh has nodes that are no cell's nearest node)
    lmesh_.lattice().initialise(1.0, {0, 0, 0});
    Block& B = lmesh_.lattice().blocks()[0];
    const std::size_t nn = B.nNodes();
    const List<Vector<label>>& cn = lmesh_.cellNode();
    for (int s = 0; s < 2; ++s)
    {
        double* f = (s == 0 ? B.f() : B.fNext());
        forAll(cn, celli)
        {
            const std::size_t idx = lmesh_.nodeIndex(cn[celli]);
            const scalar rho = units_.pToRho(p_[celli]);
            const vector u = units_.uToLattice(U_[celli]);
            for (int q = 0; q < D3Q19::Q; ++q)
            {
                f[q*nn + idx] = D3Q19::equilibrium(q, rho, u.x(), u.y(), u.z());
            }
        }
    }
}


void Foam::lbmFluid::reset()
{
    initialise();
    solver_->discardPreparation();
    for (rbc::lbm::Block& B : lmesh_.lattice().blocks())
    {
        if (B.hasForce()) B.clearForce();
    }
    steps_ = 0;
}


void Foam::lbmFluid::checkVelocity() const
{
    scalar uMax = gMax(mag(U_.primitiveField()));
    word where = "internalField";
    forAll(U_.boundaryField(), patchi)
    {
        const fvPatchVectorField& Up = U_.boundaryField()[patchi];
        if (Up.size() && gMax(mag(Up)) > uMax)
        {
            uMax = gMax(mag(Up));
            where = "patch " + Up.patch().name();
        }
    }
    const scalar uLb = uMax*units_.dt()/units_.dx();
    if (uLb > maxLatticeVelocity_)
    {
        FatalIOErrorInField(U_)
            << "Lattice velocity |U| deltaT/dx = " << uLb << " (" << where
            << ", |U| = " << uMax << " m/s) exceeds maxLatticeVelocity "
            << maxLatticeVelocity_ << " (lattice Mach number "
            << uLb/std::sqrt(1.0/3.0) << ")." << nl
            << "    Allowed: deltaT < "
            << maxLatticeVelocity_*units_.dx()/uMax
            << " s in system/controlDict (with tau > 0.5: deltaT > "
            << units_.dtForTau(0.5, nu_.value()) << " s), or a finer mesh."
            << exit(FatalIOError);
    }
    Info<< "    max |U| " << uMax << " m/s, lattice velocity " << uLb
        << " (limit " << maxLatticeVelocity_ << ")" << nl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::lbmFluid::lbmFluid(const fvMesh& mesh, const Time& runTime)
:
    mesh_(mesh),
    runTime_(runTime),
    lbmProperties_
    (
        IOobject
        (
            "lbmProperties",
            runTime.constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    transportProperties_
    (
        IOobject
        (
            "transportProperties",
            runTime.constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    nu_("nu", dimViscosity, transportProperties_),
    rho_("rho", dimDensity, 1000.0, lbmProperties_),
    bodyForce_("bodyForce", dimAcceleration, Zero, lbmProperties_),
    U_
    (
        IOobject
        (
            "U",
            runTime.timeName(),
            mesh,
            IOobject::MUST_READ,
            IOobject::AUTO_WRITE
        ),
        mesh
    ),
    p_
    (
        IOobject
        (
            "p",
            runTime.timeName(),
            mesh,
            IOobject::MUST_READ,
            IOobject::AUTO_WRITE
        ),
        mesh
    ),
    lmesh_(mesh, lbmProperties_),
    units_(lmesh_.dx(), runTime.deltaTValue()),
    checkInterval_(lbmProperties_.getOrDefault<label>("checkInterval", 100)),
    reportInterval_(lbmProperties_.getOrDefault<scalar>("reportInterval", 5)),
    maxLatticeVelocity_
    (
        lbmProperties_.getOrDefault<scalar>("maxLatticeVelocity", 0.1)
    ),
    stepsAtLastReport_(0),
    steps_(0),
    lastWritten_(runTime.timeName())
{
    if (nu_.value() <= 0)
    {
        FatalIOErrorInFunction(transportProperties_)
            << "nu = " << nu_.value() << " m2/s must be > 0"
            << exit(FatalIOError);
    }
    if (checkInterval_ < 1)
    {
        FatalIOErrorInFunction(lbmProperties_)
            << "checkInterval " << checkInterval_ << " must be >= 1"
            << exit(FatalIOError);
    }

    checkRelaxation();

    const word model =
        lbmProperties_.getOrDefault<word>("collisionModel", "TRT");
    const scalar magic =
        lbmProperties_.getOrDefault<scalar>("magic", 3.0/16.0);
    const scalar tau = units_.tau(nu_.value());
    try
    {
        solver_.reset
        (
            new rbc::lbm::LbmSolver
            (
                lmesh_.lattice(),
                rbc::lbm::CollisionModel::New
                (
                    model, {{"tau", tau}, {"magic", magic}}
                )
            )
        );
    }
    catch (const std::invalid_argument& e)
    {
        FatalIOErrorInFunction(lbmProperties_)
            << "collisionModel: " << e.what() << exit(FatalIOError);
    }

    const vector g = units_.gToLattice(bodyForce_.value());
    solver_->setBodyForce({g.x(), g.y(), g.z()});

    Info<< "Lattice Boltzmann: D3Q19 " << model;
    if (model == "TRT") Info<< " (magic " << magic << ")";
    Info<< ", tau " << tau << ", dx " << units_.dx() << " m, dt "
        << units_.dt() << " s, nu_lb " << units_.nuToLattice(nu_.value())
        << nl;
    if (mag(g) > 0)
    {
        Info<< "    body force " << bodyForce_.value() << " m/s2 = " << g
            << " (lattice)" << nl;
    }

    setBoundaries();
    checkVelocity();
    initialise();

    Info<< "    memory " << lmesh_.lattice().blocks()[0].bytesPerNode()
        << " bytes per node" << nl << endl;

    start_ = lastReport_ = std::chrono::steady_clock::now();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::lbmFluid::evolve()
{
    solver_->step();
    ++steps_;
    if (steps_ % checkInterval_ == 0)
    {
        checkHealth();
    }
}


void Foam::lbmFluid::checkHealth() const
{
    const auto h = solver_->checkHealth(0.5, 1.5, 0.4);
    if (!h.ok)
    {
        const Vector<label> g(h.where[0], h.where[1], h.where[2]);
        FatalErrorInFunction
            << "The lattice-Boltzmann run diverged at time "
            << runTime_.timeName() << " s (step " << steps_ << "): "
            << h.reason.c_str() << nl
            << "    at lattice node " << g << ", position "
            << lmesh_.nodePosition(g) << " m." << nl
            << "    The last written time, " << lastWritten_
            << ", is kept. Lower the velocity (lattice velocity now up to "
            << h.uMax << ") or deltaT, or raise tau." << exit(FatalError);
    }
}


void Foam::lbmFluid::updateFields()
{
    checkHealth();
    const List<Vector<label>>& cn = lmesh_.cellNode();
    vectorField& U = U_.primitiveFieldRef();
    scalarField& p = p_.primitiveFieldRef();
    forAll(cn, celli)
    {
        double rho;
        std::array<double, 3> u;
        solver_->moments(cn[celli].x(), cn[celli].y(), cn[celli].z(), rho, u);
        U[celli] = units_.uToSI(vector(u[0], u[1], u[2]));
        p[celli] = units_.rhoToP(rho);
    }
    U_.correctBoundaryConditions();
    p_.correctBoundaryConditions();
    lastWritten_ = runTime_.timeName();
}


void Foam::lbmFluid::report(bool force)
{
    const auto now = std::chrono::steady_clock::now();
    const scalar since =
        std::chrono::duration<scalar>(now - lastReport_).count();
    if (!force && since < reportInterval_) return;

    const scalar rate = (steps_ - stepsAtLastReport_)/max(since, SMALL);
    const scalar mlups = rate*lmesh_.lattice().nFluid()/1e6;
    const scalar left =
        (runTime_.endTime().value() - runTime_.value())/units_.dt();
    Info<< "Time = " << runTime_.timeName() << "  step " << steps_
        << "  " << label(rate) << " steps/s  " << mlups << " MLUPS  ETA "
        << (rate > 0 ? left/rate : 0) << " s" << endl;
    lastReport_ = now;
    stepsAtLastReport_ = steps_;
}


Foam::scalar Foam::lbmFluid::MLUPS() const
{
    const scalar t = std::chrono::duration<scalar>
        (std::chrono::steady_clock::now() - start_).count();
    return steps_*scalar(lmesh_.lattice().nFluid())/max(t, SMALL)/1e6;
}

// ************************************************************************* //
