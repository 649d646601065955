/*---------------------------------------------------------------------------*\
    rbcLbmFoam

Application
    rbcCompareCases

Description
    Compares U and p of this case with those of a reference case on the
    same mesh (e.g. rbcLbmFoam against pimpleFoam), at cell centres:
      - relative L2 difference of U, ||U - Uref||/||Uref||, volume-weighted
        (the integral over the domain)
      - pressure drop between two cross sections normal to the flow axis
        (area-weighted mean p of the cells cut by each), and its relative
        difference
    and writes them to postProcessing/rbcCompareCases/<time>/compare.dat.
    The two meshes must be the same: the same cells at the same centres
    (within 1e-6 of the domain's extent), else a fatal error (cell by cell
    on two different meshes compares the flow at different places).
    With -tolU / -tolDp it exits with status 1 when a difference is larger.

Usage
    rbcCompareCases -reference ../pimple [-time 0.0006] [-axis x]
        [-sections "(12e-6 36e-6)"] [-tolU 0.02] [-tolDp 0.03]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "fatalExit.H"
#include "IFstream.H"
#include "OFstream.H"

using namespace Foam;

template<class Type>
Field<Type> readInternal(const Time& runTime, const fileName& file, const label n)
{
    IFstream is(file);
    if (!is.good())
    {
        FatalErrorInFunction
            << "Cannot read " << file << exit(FatalError);
    }
    // the header first: it sets the stream's format (ascii or binary)
    IOobject io(file.name(), runTime.timeName(), runTime);
    if (!io.readHeader(is))
    {
        FatalErrorInFunction
            << file << " is not an OpenFOAM field (no FoamFile header)"
            << exit(FatalError);
    }
    const dictionary d(is);
    return Field<Type>("internalField", d, n);
}


scalar sectionMean
(
    const fvMesh& mesh,
    const scalarField& p,
    const direction a,
    const scalar x
)
{
    // Cells whose extent along the axis contains x (cell centre within
    // half a cell); volume-weighted mean
    scalar s = 0, w = 0;
    const scalar h = Foam::cbrt(gAverage(mesh.V().field()));
    forAll(p, celli)
    {
        if (mag(mesh.C()[celli][a] - x) <= 0.5*h*(1 + 1e-9))
        {
            s += p[celli]*mesh.V()[celli];
            w += mesh.V()[celli];
        }
    }
    if (w <= 0)
    {
        FatalErrorInFunction
            << "No cells at section " << x << " along axis " << label(a)
            << exit(FatalError);
    }
    return s/w;
}


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Compare U and p with a reference case on the same mesh"
        " (velocity L2 difference, pressure drop)"
    );
    argList::noParallel();
    argList::addOption("reference", "dir", "Reference case directory");
    argList::addOption("time", "value", "Time to compare (default latest)");
    argList::addOption("axis", "x|y|z", "Flow axis (default x)");
    argList::addOption
    (
        "sections", "(x1 x2)",
        "Positions (m) of the two sections of the pressure drop"
        " (default: 1/4 and 3/4 of the domain)"
    );
    argList::addOption("tolU", "value", "Fail above this relative U L2 difference (0.02: 2%)");
    argList::addOption("tolDp", "value", "Fail above this relative pressure-drop difference (0.03: 3%)");

    #include "setRootCase.H"

    // every fatal error ends the run with its message and status 1
    // (fatalExit.H); no floating-point traps (-tolDp nan had ended in a
    // floating-point exception while its value was read)
    rbcFatal::throwing();
    rbcFatal::untrapFloatingPoint();
    try
    {
        #include "createTime.H"

        // A number given to an option, > 0 where positive (-tolU -1 had
        // failed every comparison, 'abc' had said "General error parsing")
        auto number = [&](const word& opt, const bool positive)
        {
            scalar v = 0;
            if (!readScalar(args[opt], v) || !std::isfinite(v) || (positive && !(v > 0)))
            {
                FatalErrorInFunction
                    << '-' << opt << ' ' << args[opt].c_str() << ": must be a "
                    << (positive ? "positive " : "") << "finite number"
                    << exit(FatalError);
            }
            return v;
        };
        const scalar tolU = args.found("tolU") ? number("tolU", true) : 0;
        const scalar tolDp = args.found("tolDp") ? number("tolDp", true) : 0;

        if (!args.found("reference"))
        {
            FatalErrorInFunction
                << "Option -reference <case> is required" << exit(FatalError);
        }
        const fileName refCase = args.get<fileName>("reference");

        instantList times = runTime.times();
        word timeName = times.last().name();
        if (args.found("time"))
        {
            timeName = Time::timeName(number("time", false));
        }
        runTime.setTime(instant(readScalar(IStringStream(timeName)())), 0);

        #include "createMesh.H"

        const label n = mesh.nCells();
        {
            // The reference case's own mesh, as its solver read it
            const fileName ref = refCase.isAbsolute() ? refCase : cwd()/refCase;
            if (!isDir(ref/"constant"/"polyMesh"))
            {
                FatalErrorInFunction
                    << "-reference " << refCase << ": "
                    << (isDir(ref) ? "no mesh in it (constant/polyMesh)" : "no such case")
                    << ". The reference is a case on the same mesh, with its"
                    << " results" << exit(FatalError);
            }
            Time refTime(ref.path(), ref.name(), "system", "constant", false, false);
            const polyMesh refMesh
            (
                IOobject
                (
                    polyMesh::defaultRegion,
                    refTime.constant(),
                    refTime,
                    IOobject::MUST_READ
                )
            );
            const scalar span = mag(mesh.bounds().span());
            scalar dMax = 0;
            if (refMesh.nCells() == n)
            {
                dMax = gMax(mag(refMesh.cellCentres() - mesh.C().primitiveField()));
            }
            if (refMesh.nCells() != n || !(dMax <= 1e-6*span))
            {
                FatalErrorInFunction
                    << "the reference case " << refCase << " has another mesh: "
                    << refMesh.nCells() << " cells against " << n;
                if (refMesh.nCells() == n)
                {
                    FatalError
                        << ", cell centres up to " << dMax << " m apart"
                        << " (allowed " << 1e-6*span << " m, 1e-6 of the"
                        << " domain's extent)";
                }
                FatalError
                    << ". The comparison is cell by cell: mesh both cases"
                    << " with the same blockMeshDict" << exit(FatalError);
            }
        }
        const fileName here = runTime.path()/timeName;
        const fileName there = refCase/timeName;

        const vectorField U(readInternal<vector>(runTime, here/"U", n));
        const vectorField Uref(readInternal<vector>(runTime, there/"U", n));
        const scalarField p(readInternal<scalar>(runTime, here/"p", n));
        const scalarField pref(readInternal<scalar>(runTime, there/"p", n));

        // Volume-weighted, so that a mesh refined near a post compares the
        // same flow as a uniform one (on a uniform mesh: the plain cell sum)
        const scalarField& V = mesh.V().field();
        if (!(gMax(mag(Uref)) > 0))
        {
            FatalErrorInFunction
                << "the reference velocity is zero everywhere at time "
                << timeName << " (" << there/"U" << "): the differences are"
                << " relative to it. Compare a time with flow (-time)"
                << exit(FatalError);
        }
        const scalar l2U =
            Foam::sqrt(gSum(V*magSqr(U - Uref))/gSum(V*magSqr(Uref)));
        const scalar maxU = gMax(mag(U - Uref))/gMax(mag(Uref));

        const word axisName = args.getOrDefault<word>("axis", "x");
        if (axisName != "x" && axisName != "y" && axisName != "z")
        {
            FatalErrorInFunction
                << "-axis " << axisName << ": the flow axis is x, y or z"
                << exit(FatalError);
        }
        const direction a = (axisName == "y" ? 1 : axisName == "z" ? 2 : 0);
        const boundBox& bb = mesh.bounds();
        scalarList sections
        {
            bb.min()[a] + 0.25*bb.span()[a],
            bb.min()[a] + 0.75*bb.span()[a]
        };
        if (args.found("sections"))
        {
            sections = args.get<scalarList>("sections");
            if (sections.size() != 2)
            {
                FatalErrorInFunction
                    << "-sections " << sections << ": two positions (m)"
                    << " along " << axisName << ", e.g. '(1e-5 4e-5)'"
                    << exit(FatalError);
            }
        }
        // (reversed sections had given a negative drop without a word, and
        // one outside the mesh "No cells at section", naming no option)
        if
        (
            !(sections[0] <= sections[1])
         || !(sections[0] >= bb.min()[a]) || !(sections[1] <= bb.max()[a])
        )
        {
            FatalErrorInFunction
                << "-sections " << sections << ": two positions (m) along "
                << axisName << ", upstream first, within " << bb.min()[a]
                << " to " << bb.max()[a] << " m" << exit(FatalError);
        }
        // Snap to the nearest cell centre layer
        const scalar h = Foam::cbrt(gAverage(mesh.V().field()));
        for (scalar& x : sections)
        {
            x = bb.min()[a] + h*(std::floor((x - bb.min()[a])/h) + 0.5);
        }
        if (sections[0] == sections[1])
        {
            FatalErrorInFunction
                << "-sections: both lie in the cell layer at " << axisName
                << " = " << sections[0] << " m: no pressure drop between"
                << " them. Give two positions at least a cell ("
                << h << " m) apart, inside " << bb.min()[a] << " to "
                << bb.max()[a] << " m" << exit(FatalError);
        }

        const scalar dp =
            sectionMean(mesh, p, a, sections[0]) - sectionMean(mesh, p, a, sections[1]);
        const scalar dpRef =
            sectionMean(mesh, pref, a, sections[0])
          - sectionMean(mesh, pref, a, sections[1]);
        if (!(mag(dpRef) > 0))
        {
            FatalErrorInFunction
                << "the reference pressure drop between " << axisName << " = "
                << sections[0] << " and " << sections[1] << " m is zero at"
                << " time " << timeName << ": the difference is relative to"
                << " it" << exit(FatalError);
        }
        const scalar dpErr = mag(dp - dpRef)/mag(dpRef);

        Info<< "Comparing " << runTime.path() << " with " << refCase
            << " at time " << timeName << nl
            << "    U: relative L2 difference " << l2U
            << ", max difference " << maxU << " of max |Uref|" << nl
            << "    pressure drop between " << axisName << " = " << sections[0]
            << " and " << sections[1] << " m: " << dp << " vs " << dpRef
            << " m2/s2 (reference), relative difference " << dpErr << nl;

        const fileName outDir =
            runTime.path()/"postProcessing"/"rbcCompareCases"/timeName;
        mkDir(outDir);
        OFstream os(outDir/"compare.dat");
        os  << "# reference " << refCase << nl
            << "# L2U maxU dp dpRef dpRelDiff" << nl
            << l2U << ' ' << maxU << ' ' << dp << ' ' << dpRef << ' ' << dpErr
            << nl;

        bool ok = true;
        if (args.found("tolU") && !(l2U <= tolU))
        {
            Info<< "FAILED: U L2 difference " << l2U << " > tolerance "
                << tolU << nl;
            ok = false;
        }
        if (args.found("tolDp") && !(dpErr <= tolDp))
        {
            Info<< "FAILED: pressure drop difference " << dpErr << " > tolerance "
                << tolDp << nl;
            ok = false;
        }
        if (!ok)
        {
            // (a FatalError's exit, status 1: a status returned from main is
            // lost, the argList's destructor ends the process with 0)
            FatalErrorInFunction
                << "the cases differ by more than the tolerances"
                << exit(FatalError);
        }
        if (args.found("tolU") || args.found("tolDp"))
        {
            Info<< "PASSED: within tolerances" << nl;
        }

        Info<< "End\n" << endl;
    }
    catch (const error& e)
    {
        rbcFatal::exit(e);
    }

    return 0;
}

// ************************************************************************* //
