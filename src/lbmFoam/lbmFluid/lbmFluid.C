#include "lbmFluid.H"
#include "interpolationCellPoint.H"
#include "IOField.H"
#include "laterThanFirstTime.H"
#include "stringOps.H"
#include "Time.H"
#include "CollisionModel.H"
#include "BoundaryCondition.H"
#include "fvcFlux.H"
#include "IFstream.H"
#include "totalPressureFvPatchScalarField.H"
#include "fatalExit.H"

#include <cmath>
#include <stdexcept>

// * * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * //

namespace
{

//- What to change after a divergence, by tau
const char* divergenceAdvice(const double tau)
{
    if (tau < 0.55)
    {
        return "tau is close to 0.5; a larger deltaT or a coarser mesh raises"
            " it (and the lattice velocity with it).";
    }
    if (tau > 2)
    {
        return "tau is large; a smaller deltaT lowers it, and the lattice"
            " velocity with it.";
    }
    return "lower the lattice velocity: a smaller deltaT, or a weaker"
        " drive or inflow.";
}

//- dict, after a fatal error on any entry the solver does not read
const Foam::dictionary& knownEntries(const Foam::dictionary& dict)
{
    Foam::rbcFatal::onlyEntries
    (
        dict,
        {
            "collisionModel", "magic", "storage", "arithmetic", "scheme",
            "rho", "bodyForce", "checkInterval", "reportInterval",
            "maxLatticeVelocity", "minTau", "maxTau", "latticeSpacing",
            "forces", "writePhi"
        }
    );
    return dict;
}

}


void Foam::lbmFluid::checkControlDict(const fileName& caseDir)
{
    const fileName f = caseDir/"system"/"controlDict";
    IFstream is(f);
    if (!is.good()) return;     // Time names the missing file itself
    // (without them OpenFOAM said only "cannot find file": the case is a
    // pimpleFoam case, whose schemes the adapter's fields are made with)
    for (const word n : {"fvSchemes", "fvSolution"})
    {
        if (!isFile(caseDir/"system"/n))
        {
            FatalErrorInFunction
                << "system/" << n << " is missing in " << caseDir << ":"
                << " rbcLbmFoam reads the case as pimpleFoam does (its fields"
                << " and function objects use the case's fvSchemes and"
                << " fvSolution). Copy them from a tutorial, e.g."
                << " $RBC_PROJECT_DIR/tutorials/channel/system/" << n
                << exit(FatalError);
        }
    }
    const dictionary d(is);
    scalar w = 0;
    if (d.readIfPresent("writeInterval", w) && !(w > 0))
    {
        FatalIOErrorInFunction(d)
            << "writeInterval " << w << " must be > 0 (in "
            << d.getOrDefault<word>("writeControl", "timeStep")
            << " units)" << exit(FatalIOError);
    }
}


Foam::scalar Foam::lbmFluid::minTau() const
{
    const scalar minTau = lbmProperties_.getOrDefault<scalar>("minTau", 0.501);
    // (minTau 0 had let tau = 0.500045 run with only a warning)
    rbcFatal::require
    (
        lbmProperties_, "minTau", minTau, minTau > 0.5 && std::isfinite(minTau),
        "> 0.5 (the smallest tau accepted; default 0.501: the scheme is"
        " unstable as tau -> 0.5)"
    );
    return minTau;
}


void Foam::lbmFluid::checkRelaxation() const
{
    const scalar tau = units_.tau(nu_.value());
    const scalar dt = units_.dt();
    const scalar dx = units_.dx();
    const dictionary& controlDict = runTime_.controlDict();

    if (!(dt > 0))
    {
        FatalIOErrorInFunction(controlDict)
            << "deltaT = " << dt << " s must be > 0 (the lattice time step)"
            << exit(FatalIOError);
    }
    const scalar minTau = this->minTau();
    // A tau of hundreds is a unit slip more often than a choice (a dynamic
    // viscosity typed for nu, or nu in mm2/s): it had run on with density
    // errors of 50% until the divergence check. (maxTau checked against
    // minTau first: minTau 5 with maxTau 1 had said tau 0.95 is too close
    // to 0.5)
    const scalar maxTau = lbmProperties_.getOrDefault<scalar>("maxTau", 10);
    rbcFatal::require
    (
        lbmProperties_, "maxTau", maxTau, maxTau > minTau,
        "above minTau (the largest tau accepted; default 10)"
    );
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
    if (!(tau <= maxTau))
    {
        FatalIOErrorInFunction(controlDict)
            << "Relaxation time tau = 3 nu deltaT/dx^2 + 1/2 = " << tau
            << " is above maxTau = " << maxTau << " (lbmProperties): the"
            << " lattice is far from its accurate range (tau about 1)." << nl
            << "    (deltaT = " << dt << " s in system/controlDict, nu = "
            << nu_.value() << " m2/s in constant/transportProperties,"
            << " dx = " << dx << " m from the mesh.) nu is the kinematic"
            << " viscosity, mu/rho in m2/s (plasma: 1.2e-3 Pa s / 1025 kg/m3"
            << " = 1.2e-6 m2/s); a dynamic viscosity or another unit typed"
            << " for it gives such a tau." << nl
            << "    Allowed: deltaT <= " << units_.dtForTau(maxTau, nu_.value())
            << " s; tau = 1 needs deltaT = " << units_.dtForTau(1.0, nu_.value())
            << " s." << exit(FatalIOError);
    }
    if (tau > 2)
    {
        WarningInFunction
            << "tau = " << tau << " is large: the lattice loses accuracy and"
            << " the run may be unstable. deltaT = "
            << units_.dtForTau(1.0, nu_.value()) << " s gives tau = 1." << endl;
    }
}


void Foam::lbmFluid::setBoundaries()
{
    using namespace rbc::lbm;
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    patchKinds_.setSize(pbm.size());
    patchBoundary_.setSize(pbm.size(), -1);
    Lattice& lat = lmesh_.lattice();

    // (of the conditions classifyPatch accepts, these read phi)
    const wordList UreadPhi{"inletOutlet", "pressureInletOutletVelocity"};
    const wordList preadPhi{"totalPressure"};
    phiRead_ = false;
    forAll(pbm, patchi)
    {
        phiRead_ =
            phiRead_
         || UreadPhi.found(U_.boundaryField()[patchi].type())
         || preadPhi.found(p_.boundaryField()[patchi].type());
    }

    forAll(pbm, patchi)
    {
        patchKinds_[patchi] = classifyPatch(U_, p_, patchi);
        const lbmPatchKind& pk = patchKinds_[patchi];
        if (pk.kind == "periodic") continue;

        const int id = solver_->addBoundary
        (
            BoundaryCondition::New(pk.latticeType, pbm[patchi].name())
        );
        patchBoundary_[patchi] = id;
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
                if (lmesh_.voxelised())
                {
                    ghostValue_[lmesh_.nodeIndex(g)] = {false, u};
                }
            }
            else if (pk.latticeType == "pressureNonEquilibrium")
            {
                // totalPressure: its p0 (the lattice holds a static
                // pressure; the dynamic pressure |U|^2/2 is left out)
                const scalar pb = isA<totalPressureFvPatchScalarField>(pp)
                  ? refCast<const totalPressureFvPatchScalarField>(pp).p0()[facei]
                  : pp[facei];
                bc.setGhostValue
                (
                    lmesh_.nodeIndex(g), {units_.pToRho(pb), 0, 0}
                );
                if (lmesh_.voxelised())
                {
                    ghostValue_[lmesh_.nodeIndex(g)] =
                        {true, vector(units_.pToRho(pb), 0, 0)};
                }
            }
        }
        if (pk.latticeType == "pressureNonEquilibrium")
        {
            bc.setUniformValue({1, 0, 0});
        }
        Info<< "    patch " << pbm[patchi].name() << ": " << pk.kind
            << " (U " << Up.type() << ", p " << pp.type() << ") -> "
            << pk.latticeType << nl;
        if (isA<totalPressureFvPatchScalarField>(pp))
        {
            Info<< "        p0 held as the static pressure on the lattice"
                << " (the dynamic pressure |U|^2/2 is left out, small at"
                << " low Reynolds number)" << nl;
        }
    }

    checkContinuity();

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


void Foam::lbmFluid::checkContinuity() const
{
    // Where no patch sets the pressure, the velocity patches must let out
    // what they let in (pimpleFoam stops there too: "continuity error
    // cannot be removed by adjusting the outflow"); the lattice had run on
    // with its density climbing until it diverged, advised to lower the
    // velocity
    scalar net = 0, through = 0;
    forAll(patchKinds_, patchi)
    {
        const word& kind = patchKinds_[patchi].kind;
        if (kind == "fixedPressure") return;
        if (kind != "velocityInlet") continue;
        const scalarField phip
        (
            U_.boundaryField()[patchi] & mesh_.Sf().boundaryField()[patchi]
        );
        net += gSum(phip);
        through += gSum(mag(phip));
    }
    if (through > 0 && mag(net) > 1e-6*through)
    {
        string patches;
        forAll(patchKinds_, patchi)
        {
            if (patchKinds_[patchi].kind != "velocityInlet") continue;
            patches += (patches.empty() ? "" : " ") + mesh_.boundaryMesh()[patchi].name();
        }
        FatalIOErrorInField(U_)
            << "No patch sets the pressure (U zeroGradient, inletOutlet or"
            << " pressureInletOutletVelocity with p fixedValue or"
            << " totalPressure), and the patches that set the velocity ("
            << patches.c_str() << ") let " << (net < 0 ? "in " : "out ")
            << mag(net) << " m3/s net of " << through << " through them:"
            << " the fluid cannot " << (net < 0 ? "leave" : "enter")
            << " the closed domain (continuity)." << nl
            << "    Allowed: a net flux of zero through the velocity"
            << " patches, or an outlet that sets the pressure, in 0/U and"
            << " 0/p" << exit(FatalIOError);
    }
}


void Foam::lbmFluid::initialise()
{
    using namespace rbc::lbm;
    // Fluid at rest everywhere, then the equilibrium of U and p at every
    // fluid node: on a uniform hex mesh each cell's own node; on a
    // voxelised mesh every node, U and p interpolated (cell to point,
    // OpenFOAM's cellPoint) at it in the cell that holds it (only each
    // cell's nearest node had been set: on the micropost's O-grid 87% of
    // the nodes restarted at rest, and the flow two steps after a restart
    // was 88% off the uninterrupted run's)
    lmesh_.lattice().initialise(1.0, {0, 0, 0});
    Block& B = lmesh_.lattice().blocks()[0];
    // (lattice units)
    auto setEquilibrium = [](auto& f0, auto& f1, const std::size_t idx, const double rho, const double* u)
    {
        for (int q = 0; q < D3Q19::Q; ++q)
        {
            const double feq = D3Q19::equilibrium(q, rho, u[0], u[1], u[2]);
            f0.set(q, idx, feq);
            f1.set(q, idx, feq);
        }
    };
    // (SI)
    auto setNode = [&](auto& f0, auto& f1, const std::size_t idx, const scalar p, const vector& U)
    {
        const vector u = units_.uToLattice(U);
        const double uu[3] = {u.x(), u.y(), u.z()};
        setEquilibrium(f0, f1, idx, units_.pToRho(p), uu);
    };
    if (!lmesh_.voxelised())
    {
        const List<Vector<label>>& cn = lmesh_.cellNode();
        B.visitBoth
        (
            [&](auto f0, auto f1)
            {
                forAll(cn, celli)
                {
                    setNode(f0, f1, lmesh_.nodeIndex(cn[celli]), p_[celli], U_[celli]);
                }
            }
        );
        return;
    }
    const Vector<label>& n = lmesh_.n();
    if (startNodes_.size())
    {
        // (the state written with the start time: the nodes as they were)
        B.visitBoth
        (
            [&](auto f0, auto f1)
            {
                label at = 0;
                for (label k = 0; k < n.z(); ++k)
                for (label j = 0; j < n.y(); ++j)
                for (label i = 0; i < n.x(); ++i)
                {
                    const Vector<label> g(i, j, k);
                    if (lmesh_.nodeCell(g) < 0) continue;
                    const scalar* v = startNodes_.cdata() + 4 + 4*at++;
                    setEquilibrium(f0, f1, lmesh_.nodeIndex(g), 1 + v[0], v + 1);
                }
            }
        );
        return;
    }
    const interpolationCellPoint<vector> iU(U_);
    const interpolationCellPoint<scalar> ip(p_);
    B.visitBoth
    (
        [&](auto f0, auto f1)
        {
            for (label k = 0; k < n.z(); ++k)
            for (label j = 0; j < n.y(); ++j)
            for (label i = 0; i < n.x(); ++i)
            {
                const Vector<label> g(i, j, k);
                const label celli = lmesh_.nodeCell(g);
                if (celli < 0) continue;
                // (one set of weights for both fields)
                const cellPointWeight w(mesh_, lmesh_.nodePosition(g), celli);
                setNode
                (
                    f0, f1, lmesh_.nodeIndex(g), ip.interpolate(w), iU.interpolate(w)
                );
            }
        }
    );
}


void Foam::lbmFluid::setForces()
{
    if (!lbmProperties_.found("forces")) return;
    const dictionary& d = lbmProperties_.subDict("forces");
    rbcFatal::onlyEntries(d, {"patches", "writeInterval"});
    const wordRes patches(d.get<wordRes>("patches"));
    forceInterval_ = d.getOrDefault<label>("writeInterval", 100);
    if (forceInterval_ < 1)
    {
        FatalIOErrorInFunction(d)
            << "forces/writeInterval " << forceInterval_
            << " must be >= 1 (steps)" << exit(FatalIOError);
    }
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    const labelHashSet ids(pbm.patchSet(patches, false, true));
    Info<< "    forces on";
    for (const label patchi : ids.sortedToc())
    {
        if (patchBoundary_[patchi] < 0) continue;
        forceBoundaries_.append(patchBoundary_[patchi]);
        forcePatches_.append(pbm[patchi].name());
        Info<< ' ' << pbm[patchi].name();
    }
    if (forceBoundaries_.empty())
    {
        FatalIOErrorInFunction(d)
            << "forces/patches " << patches << " match no wall or open patch"
            << " of the mesh; patches are " << pbm.names()
            << exit(FatalIOError);
    }
    Info<< " every " << forceInterval_ << " steps -> postProcessing/forces/"
        << runTime_.timeName() << "/force.dat" << nl;
    if (dryRun_) return;
    const fileName dir =
        runTime_.path()/"postProcessing"/"forces"/runTime_.timeName();
    mkDir(dir);
    const char* fluidNote =
        "# fluid: the fluid's, by momentum exchange over the patch's links"
        " (gauge pressure, as OpenFOAM's kinematic p)";
    const char* cellsNote =
        "# cells: the immersed cells' own (their wall contact's reaction,"
        " and their force spread onto the patch's solid nodes)";
    const char* columns =
        "# Time total_x total_y total_z fluid_x fluid_y fluid_z"
        " cells_x cells_y cells_z";
    forceFile_.reset(new OFstream(dir/"force.dat"));
    forceFile_()
        << "# Force (N) on " << forcePatches_.size()
        << " patch(es) (" << rbcFatal::joined(forcePatches_).c_str()
        << "): total = fluid + cells" << nl
        << fluidNote << nl << cellsNote << nl;
    forceFile_().precision(9);
    forceFile_() << columns << nl;
    if (forcePatches_.size() > 1)
    {
        patchForceFiles_.setSize(forcePatches_.size());
        forAll(forcePatches_, i)
        {
            patchForceFiles_.set
            (
                i, new OFstream(dir/("force_" + forcePatches_[i] + ".dat"))
            );
            patchForceFiles_[i]
                << "# Force (N) on patch " << forcePatches_[i]
                << ": total = fluid + cells" << nl
                << fluidNote << nl << cellsNote << nl << columns << nl;
            patchForceFiles_[i].precision(9);
        }
    }
}


void Foam::lbmFluid::writeForce
(
    OFstream& os,
    const vector& fluid,
    const vector& cells
) const
{
    const vector f = units_.forceToSI(fluid, rho_.value());
    const vector c = units_.forceToSI(cells, rho_.value());
    const vector t = f + c;
    os  << runTime_.timeName()
        << ' ' << t.x() << ' ' << t.y() << ' ' << t.z()
        << ' ' << f.x() << ' ' << f.y() << ' ' << f.z()
        << ' ' << c.x() << ' ' << c.y() << ' ' << c.z() << endl;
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
    // (the progress line's rate had counted the time before the reset:
    // rbcStretch's fluid mode after its membrane mode showed 6000 steps/s
    // where it ran 9000)
    lastReport_ = std::chrono::steady_clock::now();
    stepsAtLastReport_ = 0;
}


namespace
{
    //- The lattice density's largest deviation from 1 the divergence
    //  checks accept (checkHealth below)
    constexpr Foam::scalar maxDensityDeviation = 0.5;


//- The largest magnitude of a field, internal and on its patches, and
//  where it is ("internalField" or "patch <name>")
template<class Type>
Foam::scalar largestMagnitude
(
    const Foam::GeometricField<Type, Foam::fvPatchField, Foam::volMesh>& f,
    Foam::word& where
)
{
    using namespace Foam;
    scalar m = gMax(mag(f.primitiveField()));
    where = "internalField";
    forAll(f.boundaryField(), patchi)
    {
        const fvPatchField<Type>& fp = f.boundaryField()[patchi];
        if (fp.size() && gMax(mag(fp)) > m)
        {
            m = gMax(mag(fp));
            where = "patch " + fp.patch().name();
        }
    }
    return m;
}

}


void Foam::lbmFluid::checkInitialFields() const
{
    word where;
    const scalar uMax = largestMagnitude(U_, where);
    const scalar uLb = uMax*units_.dt()/units_.dx();
    const scalar minTau = this->minTau();
    if (uLb > maxLatticeVelocity_)
    {
        FatalIOErrorInField(U_)
            << "Lattice velocity |U| deltaT/dx = " << uLb << " (" << where
            << ", |U| = " << uMax << " m/s) exceeds maxLatticeVelocity "
            << maxLatticeVelocity_ << " (lattice Mach number "
            << uLb/std::sqrt(1.0/3.0) << ")." << nl
            << "    Allowed: deltaT < "
            << maxLatticeVelocity_*units_.dx()/uMax
            << " s in system/controlDict (with tau >= minTau = " << minTau
            << ": deltaT >= " << units_.dtForTau(minTau, nu_.value())
            << " s), or a finer mesh."
            << exit(FatalIOError);
    }
    Info<< "    max |U| " << uMax << " m/s, lattice velocity " << uLb
        << " (limit " << maxLatticeVelocity_ << ")" << nl;
    // (U typed in mm/s, which a small deltaT lets through, had shown only
    // as advice about deltaT, then as cells thrown out)
    if (uMax >= 1)
    {
        WarningInFunction
            << "|U| = " << uMax << " m/s (" << where << ") is fast for a"
            << " microfluidic device: U is in m/s (5 mm/s is 5e-3)" << endl;
    }

    // The pressure: p is the lattice's density, rho = 1 + 3 p dt^2/dx^2,
    // which the divergence checks hold within [0.5, 1.5] (a value typed in
    // Pa, or as an absolute pressure, had run on to "lattice density
    // -5.9e+93" or thrown the cells out, with advice about the velocity)
    scalar pMax = largestMagnitude(p_, where);
    // (a totalPressure patch's value is not what the lattice holds, its p0
    // is: a p0 of 1e4 m2/s2 had passed and diverged at the first check)
    forAll(p_.boundaryField(), patchi)
    {
        const fvPatchScalarField& pp = p_.boundaryField()[patchi];
        if (!isA<totalPressureFvPatchScalarField>(pp) || !pp.size()) continue;
        const scalar p0 =
            gMax(mag(refCast<const totalPressureFvPatchScalarField>(pp).p0()));
        if (!(p0 <= pMax))
        {
            pMax = p0;
            where = "patch " + pp.patch().name() + ", p0";
        }
    }
    const scalar dRho = units_.pToRho(pMax) - 1;
    if (!(dRho < maxDensityDeviation))
    {
        FatalIOErrorInField(p_)
            << "|p| = " << pMax << " m2/s2 (" << where << ") is a lattice"
            << " density 1 + 3 |p| deltaT^2/dx^2 = " << 1 + dRho
            << ": allowed |p| < " << maxDensityDeviation/(3*sqr(units_.dt()/units_.dx()))
            << " m2/s2 at this deltaT and mesh (lattice density within 1 +- "
            << maxDensityDeviation << ", as the run's divergence checks hold"
            << " it)." << nl
            << "    p is the kinematic gauge pressure, Pa divided by rho"
            << " (as for pimpleFoam), not absolute"
            << exit(FatalIOError);
    }
    if (pMax > 0)
    {
        Info<< "    max |p| " << pMax << " m2/s2, lattice density within 1 +- "
            << dRho << nl;
    }
    // (a pressure typed in Pa passes the density check where deltaT is
    // small, and the run had then failed with advice about the cells)
    if (pMax > 10)
    {
        WarningInFunction
            << "|p| = " << pMax << " m2/s2 (" << where << ") is "
            << pMax*rho_.value() << " Pa at rho " << rho_.value()
            << " kg/m3: p is the kinematic pressure, Pa divided by rho"
            << " (as for pimpleFoam); if it was typed in Pa, divide it by"
            << " rho" << endl;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::lbmFluid::lbmFluid
(
    const fvMesh& mesh,
    const Time& runTime,
    const bool dryRun
)
:
    mesh_(mesh),
    runTime_(runTime),
    dryRun_(dryRun),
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
    phi_
    (
        IOobject
        (
            "phi",
            runTime.timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        fvc::flux(U_)
    ),
    lmesh_(mesh, knownEntries(lbmProperties_)),
    units_(lmesh_.dx(), runTime.deltaTValue()),
    forceInterval_(0),
    force_(Zero),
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
    // phi written with U and p, as pimpleFoam writes it, for the standard
    // post-processing (postProcess -func flowRatePatch); off by default:
    // forming it was a third of a write's update on the 96^3 duct
    if (lbmProperties_.getOrDefault<bool>("writePhi", false))
    {
        phi_.writeOpt() = IOobject::AUTO_WRITE;
    }
    // (pimpleFoam reads transportModel; the lattice is Newtonian: another
    // model had been ignored without a word)
    const word transportModel =
        transportProperties_.getOrDefault<word>("transportModel", "Newtonian");
    if (transportModel != "Newtonian")
    {
        FatalIOErrorInFunction(transportProperties_)
            << "transportModel " << transportModel << " is not allowed:"
            << " Newtonian (the lattice's viscosity is the one nu; a"
            << " non-Newtonian plasma is not modelled)"
            << exit(FatalIOError);
    }
    // (before the lattice is built: a RAS case is refused at once; the
    // model itself is made once U and phi hold the lattice's state)
    lbmLaminar::checkCase(mesh_);
    if (nu_.value() <= 0)
    {
        FatalIOErrorInFunction(transportProperties_)
            << "nu = " << nu_.value() << " m2/s must be > 0"
            << exit(FatalIOError);
    }
    if (!(rho_.value() > 0))
    {
        FatalIOErrorInFunction(lbmProperties_)
            << "rho = " << rho_.value() << " kg/m3 must be > 0 (the fluid's"
            << " density: forces and cell masses scale with it)"
            << exit(FatalIOError);
    }
    if (!(maxLatticeVelocity_ > 0 && maxLatticeVelocity_ <= 0.3))
    {
        FatalIOErrorInFunction(lbmProperties_)
            << "maxLatticeVelocity " << maxLatticeVelocity_ << " must be in"
            << " (0, 0.3] (|u| deltaT/dx; the lattice Mach number is"
            << " sqrt(3) times it, and the scheme fails as it nears 1)"
            << exit(FatalIOError);
    }
    if (U_.dimensions() != dimVelocity)
    {
        FatalIOErrorInField(U_)
            << "dimensions " << U_.dimensions() << " must be those of a"
            << " velocity, " << dimVelocity << " (m/s)" << exit(FatalIOError);
    }
    if (p_.dimensions() != dimPressure/dimDensity)
    {
        FatalIOErrorInField(p_)
            << "dimensions " << p_.dimensions() << " must be those of the"
            << " kinematic pressure p/rho, " << dimPressure/dimDensity
            << " (m2/s2), as pimpleFoam reads it" << exit(FatalIOError);
    }
    if (checkInterval_ < 1)
    {
        FatalIOErrorInFunction(lbmProperties_)
            << "checkInterval " << checkInterval_ << " must be >= 1"
            << exit(FatalIOError);
    }

    rbcFatal::require
    (
        lbmProperties_, "reportInterval", reportInterval_, reportInterval_ >= 0,
        ">= 0 (wall-clock seconds between progress lines; 0: every step)"
    );

    checkRelaxation();

    const word model =
        lbmProperties_.getOrDefault<word>("collisionModel", "TRT");
    const scalar magic =
        lbmProperties_.getOrDefault<scalar>("magic", 3.0/16.0);
    rbcFatal::require
    (
        lbmProperties_, "magic", magic, magic > 0 && magic <= 1,
        "in (0, 1] (TRT's magic parameter Lambda = (tau+ - 1/2)(tau- - 1/2);"
        " the default 3/16 puts the bounce-back walls exactly on the mesh"
        " faces, and above it they slip by (16 Lambda - 3)/(3 H^2) of the"
        " centre-line speed of a channel H nodes wide: at 1, 48% for H = 3;"
        " 1e6 had run without a word, its flow far from the channel's)"
    );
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
    if (!(mag(g) < maxLatticeVelocity_))
    {
        // (from rest the lattice velocity grows by |g| a step)
        FatalIOErrorInFunction(lbmProperties_)
            << "bodyForce " << bodyForce_.value() << " m/s2 is " << mag(g)
            << " in lattice units (|g| deltaT^2/dx): from rest the flow"
            << " would pass maxLatticeVelocity " << maxLatticeVelocity_
            << " within one step. Allowed: |bodyForce| < "
            << maxLatticeVelocity_*units_.dx()/sqr(units_.dt()) << " m/s2"
            << " at this deltaT and mesh (the lattice value falls with"
            << " deltaT^2)" << exit(FatalIOError);
    }
    solver_->setBodyForce({g.x(), g.y(), g.z()});

    Info<< "Lattice Boltzmann: D3Q19 " << model;
    if (model == "TRT") Info<< " (magic " << magic << ")";
    Info<< ", tau " << tau << ", dx " << units_.dx() << " m, dt "
        << units_.dt() << " s, nu_lb " << units_.nuToLattice(nu_.value())
        << ", "
        << (lmesh_.lattice().storage() == rbc::lbm::Storage::Single
            ? "single" : "double")
        << " storage, "
        << (lmesh_.lattice().arithmetic() == rbc::lbm::Arithmetic::Single
            ? "single" : "double")
        << " arithmetic, "
        << (lmesh_.lattice().scheme() == rbc::lbm::Scheme::AA ? "AA" : "AB")
        << " propagation" << nl;
    // (rho is used only for forces and pressures in Pa; a missing one
    // had fallen back to 1000 without a word)
    Info<< "    rho " << rho_.value() << " kg/m3"
        << (lbmProperties_.found("rho") ? "" : " (default: no rho in constant/lbmProperties)")
        << ", nu " << nu_.value() << " m2/s" << nl;
    if (mag(g) > 0)
    {
        Info<< "    body force " << bodyForce_.value() << " m/s2 = " << g
            << " (lattice)" << nl;
    }
    // (adjustTimeStep had been ignored without a word: the same case
    // runs with pimpleFoam, which reads it)
    if (runTime_.controlDict().getOrDefault<bool>("adjustTimeStep", false))
    {
        WarningInFunction
            << "adjustTimeStep yes in " << runTime_.controlDict().name()
            << " is ignored: the lattice steps with the fixed deltaT "
            << units_.dt() << " s (maxCo and maxDeltaT are pimpleFoam's)"
            << endl;
    }

    setBoundaries();
    setForces();
    checkInitialFields();
    readNodeState();
    initialise();
    laminar_ = lbmLaminar::New(U_, phi_, nu_);

    Info<< "    memory " << lmesh_.lattice().blocks()[0].bytesPerNode()
        << " bytes per node" << nl << endl;

    start_ = lastReport_ = std::chrono::steady_clock::now();
    checkEdits();   // (the first call keeps the two files as read)
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::lbmFluid::evolve()
{
    // deltaT is the lattice time step, fixed when the run starts (tau, the
    // lattice velocities, the cells' stability): a deltaT changed in
    // controlDict while the run goes (runTimeModifiable) would put the
    // lattice's steps at wrong times
    if (mag(runTime_.deltaTValue() - units_.dt()) > 1e-9*units_.dt())
    {
        FatalIOErrorInFunction(runTime_.controlDict())
            << "deltaT changed during the run, from " << units_.dt()
            << " to " << runTime_.deltaTValue() << " s: deltaT is the"
            << " lattice time step, set when the run starts (tau, the"
            << " lattice velocities and the cells' stability follow from"
            << " it)." << nl
            << "    The last written time, " << lastWritten_ << ", is kept:"
            << " restart from it (startFrom latestTime) with the new deltaT."
            << exit(FatalIOError);
    }
    if (forceInterval_ > 0 && (steps_ + 1) % forceInterval_ == 0)
    {
        // Momentum exchange over the links of this step (t -> t + dt)
        // (the cells' share first: of the state that the fluid's step
        // takes, X^n and the force spread from it)
        std::vector<std::array<double, 3>> C;
        if (wallForceSource_)
        {
            std::array<double, 3> u{0, 0, 0};
            C = wallForceSource_(u);
            if (!unassignedWarned_ && (u[0] != 0 || u[1] != 0 || u[2] != 0))
            {
                unassignedWarned_ = true;
                WarningInFunction
                    << "a part of the cells' force on the walls, "
                    << units_.forceToSI(vector(u[0], u[1], u[2]), rho_.value())
                    << " N at time " << runTime_.timeName() << ", found no"
                    << " wall node with a patch within reach: it is in no"
                    << " patch's force (warned once)" << endl;
            }
        }
        const auto F = solver_->stepWithForces();
        vector sumFluid(Zero), sumCells(Zero);
        forAll(forceBoundaries_, i)
        {
            const label id = forceBoundaries_[i];
            const vector Fi(F[id][0], F[id][1], F[id][2]);
            const vector Ci =
                std::size_t(id) < C.size()
              ? vector(C[id][0], C[id][1], C[id][2]) : vector(Zero);
            sumFluid += Fi;
            sumCells += Ci;
            if (patchForceFiles_.size())
            {
                writeForce(patchForceFiles_[i], Fi, Ci);
            }
        }
        force_ = units_.forceToSI(sumFluid + sumCells, rho_.value());
        writeForce(forceFile_(), sumFluid, sumCells);
    }
    else
    {
        solver_->step();
    }
    ++steps_;
    if (steps_ % checkInterval_ == 0)
    {
        checkHealth();
        checkEdits();
    }
}


void Foam::lbmFluid::checkEdits()
{
    // The lattice took nu and lbmProperties when the run started (tau, the
    // collision, the storage), and the laminar model its turbulenceProperties;
    // an edit of any of them during the run is said once for each, and the
    // run goes on with its values. The lattice's files are not read again
    // (a half-saved or broken file must not stop a run that would not use
    // it): their modification times tell
    const fileName files[3] =
    {
        transportProperties_.objectPath(), lbmProperties_.objectPath(),
        runTime_.path()/runTime_.constant()/lbmLaminar::dictName()
    };
    if (!editTimesKept_)
    {
        for (int i = 0; i < 3; ++i) editTimes_[i] = highResLastModified(files[i]);
        editTimesKept_ = true;
        return;
    }
    for (int i = 0; i < 3; ++i)
    {
        if (editsWarned_[i] || highResLastModified(files[i]) == editTimes_[i])
        {
            continue;
        }
        const string kept =
            i == 0
          ? "the lattice keeps nu = " + Foam::name(nu_.value())
            + " m2/s (its tau " + Foam::name(units_.tau(nu_.value()))
            + " is set when the run starts)."
          : i == 1
          ? string("its entries are taken when the run starts, and this run"
            " goes on with those.")
          : string("the laminar model is chosen when the run starts, and"
            " this run goes on with it.");
        WarningInFunction
            << "time " << runTime_.timeName() << ": " << files[i]
            << " changed during the run; " << kept.c_str()
            << " Restart from a written time (startFrom latestTime) to take"
            << " the change." << endl;
        editsWarned_[i] = true;
    }
}


void Foam::lbmFluid::checkHealth() const
{
    const auto h = solver_->checkHealth
    (
        1 - maxDensityDeviation, 1 + maxDensityDeviation, stopLatticeVelocity
    );
    if (!h.ok)
    {
        const Vector<label> g(h.where[0], h.where[1], h.where[2]);
        FatalErrorInFunction
            << "The lattice-Boltzmann run diverged at time "
            << runTime_.timeName() << " s (step " << stepIndex() << "): "
            << h.reason.c_str() << nl
            << "    at lattice node " << g << ", position "
            << lmesh_.nodePosition(g) << " m." << nl
            << "    The last written time, " << lastWritten_
            << ", is kept. Lattice velocity now up to " << h.uMax
            << " (maxLatticeVelocity " << maxLatticeVelocity_ << "), tau "
            << units_.tau(nu_.value()) << ": "
            << divergenceAdvice(units_.tau(nu_.value())) << exit(FatalError);
    }
    uMaxSeen_ = max(uMaxSeen_, h.uMax);
    // The flow can outgrow the guard the inputs passed (a pressure drive,
    // a flow that develops): said when it first does, and again each time
    // it grows by another 10%
    if (h.uMax > maxLatticeVelocity_ && h.uMax > 1.1*uWarned_)
    {
        const scalar uSI = h.uMax*units_.dx()/units_.dt();
        WarningInFunction
            << "time " << runTime_.timeName() << " s (step " << stepIndex()
            << "): the flow reaches lattice velocity " << h.uMax << " (|U| "
            << uSI << " m/s, lattice Mach number "
            << h.uMax/std::sqrt(1.0/3.0) << "), above maxLatticeVelocity "
            << maxLatticeVelocity_ << " (constant/lbmProperties): the"
            << " compressibility error grows with its square. deltaT < "
            << units_.dt()*maxLatticeVelocity_/h.uMax << " s in"
            << " system/controlDict, a weaker drive or a finer mesh keep"
            << " it below (the run stops at " << stopLatticeVelocity << ")" << endl;
        uWarned_ = h.uMax;
    }
}


void Foam::lbmFluid::cellValue
(
    const label celli,
    scalar& rho,
    vector& u
) const
{
    using namespace rbc::lbm;
    const Vector<label>& cn = lmesh_.cellNode()[celli];
    if (!lmesh_.voxelised())
    {
        std::array<double, 3> uu;
        double r;
        solver_->moments(cn.x(), cn.y(), cn.z(), r, uu);
        rho = r;
        u = vector(uu[0], uu[1], uu[2]);
        return;
    }

    // Trilinear interpolation of the 8 nodes around the cell centre. A
    // solid corner takes the linear profile through the halfway boundary
    // from the mean of its fluid face neighbours in the stencil: where
    // the velocity is set (walls, inlets) twice the boundary's velocity
    // minus theirs and their density, where the pressure is set their
    // velocity and twice the boundary's density minus theirs; solid
    // corners without a fluid face neighbour carry no weight. Without any
    // fluid corner: the nearest fluid node. (Every ghost had been a wall
    // at rest: on a mesh twice as fine as the lattice the outlet's flux
    // from the written U was half the inlet's, and a moving wall's
    // cells held half its velocity.)
    const Lattice& lat = lmesh_.lattice();
    const vector r = (mesh_.C()[celli] - lmesh_.origin())/lmesh_.dx();
    const Vector<label> i0
    (
        label(std::floor(r.x())), label(std::floor(r.y())), label(std::floor(r.z()))
    );
    const vector t(r.x() - i0.x(), r.y() - i0.y(), r.z() - i0.z());
    bool fluid[8];
    double rc[8];
    vector uc[8];
    const GhostValue* gv[8];
    for (int c = 0; c < 8; ++c)
    {
        std::array<int, 3> g
            {int(i0.x() + (c & 1)), int(i0.y() + ((c >> 1) & 1)), int(i0.z() + ((c >> 2) & 1))};
        bool inside = true, inHalo = true;
        for (int a = 0; a < 3; ++a)
        {
            if (lat.periodic()[a]) g = lat.wrap(g);
            else if (g[a] < 0 || g[a] >= lmesh_.n()[a])
            {
                inside = false;
                inHalo = inHalo && g[a] >= -1 && g[a] <= lmesh_.n()[a];
            }
        }
        fluid[c] = inside && lat.flag(g[0], g[1], g[2]) == FLUID;
        gv[c] = nullptr;
        if (!fluid[c] && inHalo && ghostValue_.size())
        {
            const auto it =
                ghostValue_.find(lmesh_.nodeIndex(Vector<label>(g[0], g[1], g[2])));
            if (it != ghostValue_.end()) gv[c] = &it->second;
        }
        if (fluid[c])
        {
            std::array<double, 3> uu;
            solver_->moments(g[0], g[1], g[2], rc[c], uu);
            uc[c] = vector(uu[0], uu[1], uu[2]);
        }
    }
    scalar w = 0, rs = 0;
    vector us(Zero);
    for (int c = 0; c < 8; ++c)
    {
        const scalar wc =
            ((c & 1) ? t.x() : 1 - t.x())
           *(((c >> 1) & 1) ? t.y() : 1 - t.y())
           *(((c >> 2) & 1) ? t.z() : 1 - t.z());
        if (fluid[c])
        {
            w += wc; rs += wc*rc[c]; us += wc*uc[c];
            continue;
        }
        label nf = 0;
        scalar rm = 0;
        vector um(Zero);
        for (int a = 0; a < 3; ++a)
        {
            const int d = c ^ (1 << a);
            if (fluid[d]) { ++nf; rm += rc[d]; um += uc[d]; }
        }
        if (nf)
        {
            rm /= nf;
            um /= nf;
            w += wc;
            if (!gv[c])
            {
                rs += wc*rm;
                us -= wc*um;
            }
            else if (gv[c]->pressure)
            {
                rs += wc*(2*gv[c]->value.x() - rm);
                us += wc*um;
            }
            else
            {
                rs += wc*rm;
                us += wc*(2*gv[c]->value - um);
            }
        }
    }
    if (w > SMALL)
    {
        rho = rs/w;
        u = us/w;
    }
    else
    {
        std::array<double, 3> uu;
        double rr;
        solver_->moments(cn.x(), cn.y(), cn.z(), rr, uu);
        rho = rr;
        u = vector(uu[0], uu[1], uu[2]);
    }
}


void Foam::lbmFluid::updateFields(const bool written)
{
    checkHealth();
    vectorField& U = U_.primitiveFieldRef();
    scalarField& p = p_.primitiveFieldRef();
    (void)mesh_.C();    // built here, not by the threads below
    const label nCells = U.size();
    #pragma omp parallel for schedule(static)
    for (label celli = 0; celli < nCells; ++celli)
    {
        scalar rho;
        vector u;
        cellValue(celli, rho, u);
        U[celli] = units_.uToSI(u);
        p[celli] = units_.rhoToP(rho);
    }
    // (the flux first: inletOutlet and its kind decide by its sign. It is
    // formed only where a patch condition or a function object may read
    // it: on the walled 96^3 duct it was a third of the update and the
    // binary write, 75 of 210 ms). Formed again once U's patches are
    // corrected, for p's conditions and the function objects: the first
    // flux holds the last correction's patch values (a surfaceFieldValue
    // of phi on the outlet had read the previous write's flux)
    if (phiRead_)
    {
        phi_ = fvc::flux(U_);
    }
    U_.correctBoundaryConditions();
    if
    (
        phiRead_ || runTime_.functionObjects().size()
     || phi_.writeOpt() == IOobject::AUTO_WRITE
    )
    {
        phi_ = fvc::flux(U_);
    }
    p_.correctBoundaryConditions();
    // (formed every step for function objects too: only a write time is
    // a written one)
    if (written || runTime_.writeTime())
    {
        lastWritten_ = runTime_.timeName();
        writeNodeState();
    }
}


void Foam::lbmFluid::writeNodeState() const
{
    if (!lmesh_.voxelised()) return;
    // n.x, n.y, n.z and dx (m) of the lattice, then rho - 1, ux, uy, uz of
    // each fluid node (lattice units), i fastest, then j, k; binary, 32
    // bytes a node, whatever the case's writeFormat
    const Vector<label>& n = lmesh_.n();
    scalarField v(4 + 4*lmesh_.nFluid());
    v[0] = n.x();
    v[1] = n.y();
    v[2] = n.z();
    v[3] = lmesh_.dx();
    label at = 4;
    for (label k = 0; k < n.z(); ++k)
    for (label j = 0; j < n.y(); ++j)
    for (label i = 0; i < n.x(); ++i)
    {
        if (lmesh_.nodeCell(Vector<label>(i, j, k)) < 0) continue;
        std::array<double, 3> uu;
        double r;
        solver_->moments(i, j, k, r, uu);
        v[at++] = r - 1;
        v[at++] = uu[0];
        v[at++] = uu[1];
        v[at++] = uu[2];
    }
    mkDir(runTime_.timePath()/"uniform");
    const IOField<scalar> f
    (
        IOobject
        (
            "latticeState", runTime_.timeName(), "uniform", runTime_,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        ),
        std::move(v)
    );
    f.writeObject(IOstream::BINARY, IOstream::currentVersion, IOstream::UNCOMPRESSED, true);
}


void Foam::lbmFluid::readNodeState()
{
    if (!lmesh_.voxelised()) return;
    IOobject io
    (
        "latticeState", runTime_.timeName(), "uniform", runTime_,
        IOobject::MUST_READ, IOobject::NO_WRITE, false
    );
    if (!io.typeHeaderOk<IOField<scalar>>(false))
    {
        // (at the case's first time there is none: said only later)
        if (laterThanFirstTime(runTime_))
        {
            Info<< "    no " << io.objectPath() << ": the nodes start"
                << " from U and p, interpolated (cellPoint) at them" << nl;
        }
        return;
    }
    // (a file cut short, by a run killed while it wrote, is no reason to
    // stop: the nodes start from U and p)
    scalarField values;
    try
    {
        IOField<scalar> f(io);
        values.transfer(f);     // (not copied: the peak is one field)
    }
    catch (const Foam::error& e)
    {
        string why(e.message());
        why.replaceAll("\n", " ");
        WarningInFunction
            << io.objectPath() << " cannot be read (" << stringOps::trim(why).c_str()
            << "): the nodes start from U and p, interpolated (cellPoint)"
            << " at them" << endl;
        return;
    }
    const label nFluid = lmesh_.nFluid();
    const Vector<label>& m = lmesh_.n();
    const bool same = values.size() == 4 + 4*nFluid
     && values[0] == m.x() && values[1] == m.y() && values[2] == m.z()
     && mag(values[3] - lmesh_.dx()) <= 1e-9*lmesh_.dx();
    if (!same)
    {
        WarningInFunction
            << io.objectPath() << " is of another lattice (not "
            << m << " nodes of " << lmesh_.dx() << " m with " << nFluid
            << " fluid nodes): the nodes start from U and p" << endl;
        return;
    }
    startNodes_.transfer(values);
    Info<< "    restart: the fluid nodes from " << io.objectPath()
        << " (the written state of every node; U and p of this time are"
        << " not read into the lattice)" << nl;
}


bool Foam::lbmFluid::functionObjectsBetweenWrites() const
{
    // (-noFunctionObjects; the list itself is read at the first step)
    if (!runTime_.functionObjects().status()) return false;
    const dictionary* fd = runTime_.controlDict().findDict("functions");
    if (!fd) return false;
    for (const entry& e : *fd)
    {
        if (!e.isDict()) continue;
        for (const word c : {"executeControl", "writeControl"})
        {
            // (onEnd acts at endTime, which need not be a write time)
            const word v = e.dict().getOrDefault<word>(c, "timeStep");
            if (v != "writeTime" && v != "outputTime" && v != "none")
            {
                return true;
            }
        }
    }
    return false;
}


bool Foam::lbmFluid::functionObjectsActNow() const
{
    if (!runTime_.functionObjects().status()) return false;
    const dictionary* fd = runTime_.controlDict().findDict("functions");
    if (!fd) return false;
    const label k = runTime_.timeIndex();
    const scalar dt = runTime_.deltaTValue();
    const scalar t = runTime_.value() - runTime_.startTime().value();
    // (onEnd: the step that reaches endTime, which need not be a write
    // time; a function object disabled or outside timeStart to timeEnd
    // does not act)
    const bool last =
        runTime_.value() > runTime_.endTime().value() - 0.5*dt;
    for (const entry& e : *fd)
    {
        if (!e.isDict()) continue;
        const dictionary& d = e.dict();
        if (!d.getOrDefault<bool>("enabled", true)) continue;
        if
        (
            runTime_.value() < d.getOrDefault<scalar>("timeStart", -GREAT) - 0.5*dt
         || runTime_.value() > d.getOrDefault<scalar>("timeEnd", GREAT) + 0.5*dt
        )
        {
            continue;
        }
        for (const word c : {"execute", "write"})
        {
            const word v = d.getOrDefault<word>(c + "Control", "timeStep");
            if (v == "onEnd")
            {
                if (last) return true;
                continue;
            }
            if (v == "writeTime" || v == "outputTime" || v == "none")
            {
                continue;
            }
            if (v == "timeStep")
            {
                const label n = d.getOrDefault<label>(c + "Interval", 1);
                if (n <= 1 || k % n == 0) return true;
            }
            else if (v == "runTime" || v == "adjustableRunTime")
            {
                const scalar T = d.getOrDefault<scalar>(c + "Interval", 0);
                if (!(T > 0)) return true;
                if (label((t + 0.5*dt)/T) > label((t - 0.5*dt)/T)) return true;
            }
            else
            {
                return true;
            }
        }
    }
    return false;
}


void Foam::lbmFluid::report(bool force, scalar stepsLeft, const char* etaNote)
{
    // (at the end too: a run stopped by stopAt writeNow, or ending, within
    // checkInterval steps of an edit had not said it)
    if (force) checkEdits();
    const auto now = std::chrono::steady_clock::now();
    const scalar since =
        std::chrono::duration<scalar>(now - lastReport_).count();
    if (!force && since < reportInterval_) return;
    if (steps_ == stepsAtLastReport_) return;  // nothing new since the last

    const scalar rate = (steps_ - stepsAtLastReport_)/max(since, SMALL);
    const scalar mlups = rate*lmesh_.lattice().nFluid()/1e6;
    // steps to endTime (0 at the end: the difference of two times rounds),
    // or as the caller counts them
    scalar left = stepsLeft >= 0 ? stepsLeft
      : std::round((runTime_.endTime().value() - runTime_.value())/units_.dt());
    if (!(left > 0)) left = 0;
    // ETA in whole seconds, with minutes and hours where it is long
    const long eta = std::lround(rate > 0 ? left/rate : 0);
    OStringStream etaStr;
    if (eta >= 3600)
    {
        etaStr << eta/3600 << " h " << (eta % 3600)/60 << " min";
    }
    else if (eta >= 60)
    {
        etaStr << eta/60 << " min " << eta % 60 << " s";
    }
    else
    {
        etaStr << eta << " s";
    }
    Info<< "Time = " << runTime_.timeName() << "  step " << stepIndex()
        << "  " << label(rate) << " steps/s  "
        << std::round(mlups*100)/100 << " MLUPS  ETA "
        << etaStr.str().c_str() << (stepsLeft >= 0 ? "" : " to endTime")
        << etaNote << endl;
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
