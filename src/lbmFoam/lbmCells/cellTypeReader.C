#include "cellTypeReader.H"
#include "meshGenerators.H"
#include "surfaceReaders.H"
#include "membraneVtk.H"
#include "fatalExit.H"
#include "IFstream.H"
#include "OSspecific.H"

#include <algorithm>
#include <cmath>

Foam::cellUnits Foam::cellUnits::New(const dictionary& dict)
{
    const word u = dict.getOrDefault<word>("units", "SI");
    if (u == "SI") return cellUnits{u, 1, 1, 1};
    if (u == "micro") return cellUnits{u, 1e-6, 1e-15, 1e-6};
    FatalIOErrorInFunction(dict)
        << "units " << u << " unknown; valid: SI (m, s, kg) or micro"
        << " (um, us, pg, as the paper prints its values)"
        << exit(FatalIOError);
    return cellUnits{u, 1, 1, 1};
}


Foam::fileName Foam::cellTypeLibrary()
{
    const fileName root = getEnv("RBC_PROJECT_DIR");
    return root.empty() ? fileName() : root/"etc"/"cellTypes";
}


Foam::IOdictionary Foam::readCellTypeDict
(
    const Time& runTime,
    const word& name,
    const dictionary* namedIn
)
{
    IOobject io
    (
        name,
        runTime.constant(),
        "cellTypes",
        runTime,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    );
    if (io.typeHeaderOk<IOdictionary>(false))
    {
        return IOdictionary(io);
    }

    // Not in the case: the ready types of the library
    const fileName lib = cellTypeLibrary();
    if (!lib.empty() && isFile(lib/name))
    {
        IFstream is(lib/name);
        const dictionary d(is);
        Info<< "Cell type " << name << " from the library: " << lib/name
            << nl;
        io.readOpt() = IOobject::NO_READ;
        return IOdictionary(io, d);
    }
    if (isFile(io.objectPath()))
    {
        FatalErrorInFunction
            << "cell type " << name << ": " << io.objectPath() << " is there"
            << " but not an OpenFOAM dictionary (empty, or without its"
            << " FoamFile header)" << exit(FatalError);
    }
    fileNameList ready;
    if (!lib.empty()) ready = readDir(lib, fileName::FILE);
    // where the name was given: " (named in contact/walls of <file>)"
    std::string where;
    if (namedIn)
    {
        const std::string top = namedIn->topDict().name();
        std::string scope = namedIn->name();
        if (scope.compare(0, top.size(), top) == 0) scope.erase(0, top.size() + 1);
        std::replace(scope.begin(), scope.end(), '.', '/');
        where = " (named in " + scope + " of " + top + ")";
    }
    FatalErrorInFunction
        << "cell type " << name << where.c_str()
        << " not found: expected the dictionary "
        << io.objectPath() << " or a ready type of the library "
        << lib << " (there: " << rbcFatal::joined(ready).c_str() << ')'
        << exit(FatalError);
    return IOdictionary(io);
}


namespace
{

using namespace Foam;

//- Friction x points per lattice area (drag stability): refused above the
//  first, warned about above the second
constexpr double maxDragRate = 1.5;
constexpr double safeDragRate = 0.9;

rbc::membrane::TriMesh makeMesh
(
    const dictionary& md,
    const cellUnits& cu,
    const Time& runTime
)
{
    namespace mb = rbc::membrane;
    const word shape = md.get<word>("shape");
    const scalar ratio =
        md.getOrDefault<scalar>("surfacePerNode", 0.322e-12/cu.area());

    // (200 000 nodes had run on for minutes without a word; 20 000 take
    // about 6 s to generate)
    constexpr label maxNodes = 20000;
    auto nodes = [&](const scalar surface)
    {
        if (md.found("nodes") && md.found("surfacePerNode"))
        {
            // (one of the two had been ignored without a word)
            FatalIOErrorInFunction(md)
                << "nodes and surfacePerNode both given: give one (nodes, the"
                << " number of points; or surfacePerNode, the surface per"
                << " point, from which the number follows)"
                << exit(FatalIOError);
        }
        if (md.found("nodes"))
        {
            const label n = md.get<label>("nodes");
            if (n < 12)
            {
                FatalIOErrorInFunction(md)
                    << "nodes " << n << " out of range: a generated membrane"
                    << " needs at least 12 nodes (about 400 for a red cell)"
                    << exit(FatalIOError);
            }
            if (n > maxNodes)
            {
                FatalIOErrorInFunction(md)
                    << "nodes " << n << " out of range: allowed 12 to "
                    << maxNodes << " for a generated membrane (about 400 for"
                    << " a red cell; a finer one can be read from a file,"
                    << " shape file)" << exit(FatalIOError);
            }
            return n;
        }
        if (ratio <= 0)
        {
            FatalIOErrorInFunction(md)
                << "surfacePerNode " << ratio << " must be positive"
                << exit(FatalIOError);
        }
        const double n = surface/ratio;
        if (!(n <= maxNodes))
        {
            FatalIOErrorInFunction(md)
                << "surfacePerNode " << ratio << " gives " << std::lround(n) << " nodes"
                << " on a surface of " << surface << ' ' << cu.lengthName()
                << "2: allowed up to " << maxNodes << " for a generated"
                << " membrane, surfacePerNode >= " << surface/maxNodes
                << " here (a finer one can be read from a file, shape file)"
                << exit(FatalIOError);
        }
        return label(mb::nodesForRatio(surface, ratio));
    };
    auto positive = [&](const word& key)
    {
        const scalar v = md.get<scalar>(key);
        if (!(v > 0))
        {
            FatalIOErrorInFunction(md)
                << key << ' ' << v << " must be positive"
                << exit(FatalIOError);
        }
        return v;
    };

    try
    {
        if (shape == "sphere")
        {
            const scalar r = positive("radius");
            return mb::sphere(r, nodes(4*M_PI*r*r));
        }
        if (shape == "spheroid")
        {
            const scalar a = positive("axialRadius");
            const scalar b = positive("transverseRadius");
            return mb::spheroid(a, b, nodes(mb::spheroidSurface(a, b)));
        }
        if (shape == "evansFung")
        {
            const scalar R = positive("radius");
            return mb::evansFung(R, nodes(mb::evansFungSurface(R)));
        }
        if (shape == "file")
        {
            fileName f = md.get<fileName>("file");
            f.expand();
            if (!f.isAbsolute()) f = runTime.path()/f;
            const scalar s = md.getOrDefault<scalar>("scale", 1);
            if (f.hasExt("vtp")) return readVtpSurface(f, s);
            return mb::readSurface(f, s);
        }
    }
    catch (const mb::MeshError& e)
    {
        FatalIOErrorInFunction(md)
            << "mesh of shape " << shape << " is not a usable membrane: "
            << e.what() << exit(FatalIOError);
    }
    FatalIOErrorInFunction(md)
        << "shape " << shape << " unknown; valid: sphere spheroid"
        << " evansFung file" << exit(FatalIOError);
    return mb::TriMesh();
}

} // namespace


std::unique_ptr<rbc::membrane::CellType> Foam::buildCellType
(
    const word& name,
    const dictionary& dict,
    const Time& runTime,
    const lbmUnits& units,
    const scalar rho,
    const bool verbose,
    const bool coupled
)
{
    namespace mb = rbc::membrane;
    rbcFatal::onlyEntries(dict, {"units", "mesh", "mass", "friction", "forces"});
    const cellUnits cu = cellUnits::New(dict);
    const dictionary& md = dict.subDict("mesh");
    rbcFatal::onlyEntries
    (
        md,
        {
            "shape", "nodes", "surfacePerNode", "radius", "axialRadius",
            "transverseRadius", "file", "scale", "scaleToVolume"
        }
    );

    mb::TriMesh mesh = makeMesh(md, cu, runTime);
    if (md.found("scaleToVolume"))
    {
        const scalar V = md.get<scalar>("scaleToVolume");
        rbcFatal::require
        (
            md, "scaleToVolume", V, V > 0 && std::isfinite(V),
            "> 0 (the rest volume the mesh is scaled to, in the type's"
            " units cubed)"
        );
        const scalar V0 = mesh.volume();
        const scalar s = mb::scaleToVolume(mesh, V);
        if (verbose)
        {
            Info<< "    rest shape scaled by " << s << " from volume " << V0
                << " to " << V << ' ' << cu.lengthName() << '3' << nl;
        }
    }
    const mb::MeshQuality q = mesh.quality();
    const scalar S = mesh.surface();
    const scalar V = mesh.volume();

    // Centred on the origin, in lattice units
    const scalar toLattice = units.lengthToLattice(cu.length);
    mesh.transform(1, Eigen::Matrix3d::Identity(), -mesh.centroid(mesh.points()));
    mesh.transform(toLattice, Eigen::Matrix3d::Identity(), mb::Vec3::Zero());

    auto positive = [&](const word& key)
    {
        const scalar v = dict.get<scalar>(key);
        if (!(v > 0))
        {
            FatalIOErrorInFunction(dict)
                << key << ' ' << v << " must be positive" << exit(FatalIOError);
        }
        return v;
    };
    const scalar mass = positive("mass");
    const scalar friction = positive("friction");
    const scalar massLat = units.massToLattice(mass*cu.mass, rho);
    const scalar frictionLat = units.frictionToLattice(friction*cu.friction(), rho);

    auto type = std::make_unique<mb::CellType>(name, mesh, massLat, frictionLat);

    if (verbose)
    {
        Info<< "Cell type " << name << " (" << dict.name() << ", units "
            << cu.name << ")" << nl
            << "    mesh " << md.get<word>("shape") << ": " << mesh.nPoints()
            << " points, " << mesh.triangles().size() << " triangles, surface "
            << S << ' ' << cu.lengthName() << "2, volume " << V << ' '
            << cu.lengthName() << "3, surface/points "
            << S/mesh.nPoints() << nl
            << "    quality: angles " << q.minAngle << " to " << q.maxAngle
            << " deg, edges " << q.edgeMin << " to " << q.edgeMax
            << " (mean " << q.edgeMean << ", spread " << q.edgeSpread << ")"
            << ' ' << cu.lengthName() << nl
            << "    mass     " << mass << ' ' << cu.massName() << " = "
            << mass*cu.mass << " kg = " << massLat << " (lattice)" << nl
            << "    friction " << friction << ' ' << cu.frictionName() << " = "
            << friction*cu.friction() << " kg/s = " << frictionLat
            << " (lattice)" << nl;
    }

    // A cell within about one lattice spacing is not resolved: a file
    // mesh in um with units micro and scale 1e-6 as well (1e-12 m) had been
    // refused only as a drag instability, with a deltaT of 7e-18 s advised
    if (coupled)
    {
        mb::Vec3 lo = mesh.points()[0], hi = lo;
        for (const mb::Vec3& p : mesh.points())
        {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
        const scalar span = (hi - lo).maxCoeff();     // lattice spacings
        if (!(span >= 1))
        {
            FatalIOErrorInFunction(dict)
                << "cell type " << name << ": its mesh spans only "
                << span*units.dx() << " m, " << span << " lattice spacings"
                << " (latticeSpacing " << units.dx() << " m): the lattice"
                << " does not resolve it." << nl
                << "    Allowed: a cell spanning at least one spacing (a red"
                << " cell spans about 8 at 1 um). Check the mesh's size and"
                << " units: with 'units micro' lengths are in um already, and"
                << " a mesh file's 'scale' multiplies them again"
                << exit(FatalIOError);
        }
    }

    // Immersed-boundary points further apart than about a lattice spacing
    // let the fluid through the membrane between them
    {
        const scalar edge = q.edgeMean*cu.length/units.dx();
        if (edge > 2)
        {
            WarningInFunction
                << "cell type " << name << ": the mean edge of its mesh, "
                << q.edgeMean*cu.length << " m, is " << edge << " lattice"
                << " spacings: fluid passes between its points. Give the mesh"
                << " more nodes (or a smaller surfacePerNode) for edges of"
                << " about one spacing, " << units.dx() << " m." << endl;
        }
    }

    const dictionary& fd = dict.subDict("forces");
    for (const entry& e : fd)
    {
        const word term = e.keyword();
        if (!e.isDict() || !mb::MembraneForce::found(term))
        {
            std::string valid;
            for (const auto& n : mb::MembraneForce::names()) valid += ' ' + n;
            FatalIOErrorInFunction(fd)
                << "force term " << term << " unknown (or not a dictionary);"
                << " valid:" << valid.c_str() << exit(FatalIOError);
        }
        const dictionary& td = e.dict();
        {
            wordList names;
            for (const mb::ModulusInfo& info : mb::MembraneForce::moduli(term))
            {
                names.append(word(info.name));
            }
            rbcFatal::onlyEntries(td, names);
        }
        mb::Moduli k;
        for (const mb::ModulusInfo& info : mb::MembraneForce::moduli(term))
        {
            const scalar v = td.get<scalar>(info.name);
            if (v < 0)
            {
                FatalIOErrorInFunction(td)
                    << info.name << ' ' << v << " must not be negative"
                    << exit(FatalIOError);
            }
            // the modulus in SI and in lattice units, by its dimension
            scalar si = 0, lat = 0;
            word unit, siUnit;
            switch (info.dimension)
            {
                case mb::ModulusDimension::force:
                    si = v*cu.force();
                    lat = units.forceToLattice(si, rho);
                    unit = cu.forceName();
                    siUnit = "N";
                    break;
                case mb::ModulusDimension::pressure:
                    si = v*cu.pressure();
                    lat = units.pressureToLattice(si, rho);
                    unit = cu.pressureName();
                    siUnit = "N/m2";
                    break;
                case mb::ModulusDimension::tension:
                    si = v*cu.tension();
                    lat = units.tensionToLattice(si, rho);
                    unit = cu.tensionName();
                    siUnit = "N/m";
                    break;
                case mb::ModulusDimension::energy:
                    si = v*cu.energy();
                    lat = units.energyToLattice(si, rho);
                    unit = cu.energyName();
                    siUnit = "J";
                    break;
                case mb::ModulusDimension::ratio:
                    si = lat = v;
                    unit = siUnit = "(ratio)";
                    break;
            }
            k[info.name] = lat;
            if (verbose)
            {
                Info<< "    " << term << ' ' << info.name.c_str() << ' ' << v << ' '
                    << unit << " = " << si << ' ' << siUnit << " = " << lat
                    << " (lattice)" << nl;
            }
        }
        type->addForce(term, k);
    }

    // Explicit point update: stable while dt sqrt(kMax/m_ib) < 2
    const scalar omegaDt = std::sqrt(type->maxStiffness()/massLat);
    if (verbose)
    {
        Info<< "    elastic stability: deltaT sqrt(kMax/m_ib) = " << omegaDt
            << " (must stay below 2)" << nl;
    }
    if (!(omegaDt < 2))
    {
        FatalIOErrorInFunction(dict)
            << "cell type " << name << ": its elastic forces are unstable at"
            << " deltaT = " << units.dt() << " s: deltaT sqrt(kMax/m_ib) = "
            << omegaDt << " (stiffest mode kMax from the moduli, m_ib = mass)"
            << " must be below 2." << nl
            << "    Lower deltaT below " << 1.8/omegaDt*units.dt()
            << " s, lower the moduli or raise the mass."
            << exit(FatalIOError);
    }
    // The drag's reaction relaxes the fluid nodes the membrane crosses
    // towards its points' velocity, explicitly, at a rate of about the
    // friction (lattice) times the points per lattice area. Measured with
    // the red cell of rbcConstriction (4 um gap, deltaT changed): 0.69
    // and 0.86 cross the gap, 1.03 to 1.38 diverge as the cell leaves it
    // (its membrane crumpled), 1.55 and above within 100 to 1500 steps;
    // a sphere in a periodic box diverged at 1.9, not at 1.5. (Not where
    // the membrane alone is relaxed: rbcStretch -mode membrane on a finer
    // membrane mesh, rbcCalibrate)
    if (coupled)
    {
        const scalar density =
            mesh.nPoints()/(S*sqr(cu.length/units.dx()));
        const scalar r = frictionLat*density;
        if (verbose)
        {
            Info<< "    drag stability: friction x points per lattice area"
                << " = " << r << " (refused above " << maxDragRate
                << ", warned about above " << safeDragRate << ")" << nl;
        }
        if (!(r <= maxDragRate) || r > safeDragRate)
        {
            const bool fatal = !(r <= maxDragRate);
            OStringStream why;
            why << "cell type " << name << ": friction " << frictionLat
                << " (lattice) x " << density << " points per lattice area"
                << " = " << r << " at deltaT " << units.dt() << " s and"
                << " latticeSpacing " << units.dx() << " m ("
                << (fatal ? "allowed at most " : "above ")
                << (fatal ? maxDragRate : safeDragRate)
                << "): the drag's reaction overshoots the fluid's velocity"
                << " at the membrane's nodes, and "
                << (fatal ? "the coupling diverges (measured from 1.55)"
                          : "a crumpled membrane diverges (measured from 1.03)")
                << ". A deltaT below " << 0.8/r*units.dt() << " s gives"
                << " 0.8; so would a finer latticeSpacing at the same tau"
                << " (the product falls with the spacing), fewer mesh nodes"
                << " or a lower friction";
            if (fatal)
            {
                FatalIOErrorInFunction(dict)
                    << why.str().c_str() << '.' << exit(FatalIOError);
            }
            WarningInFunction << why.str().c_str() << '.' << endl;
        }
    }
    return type;
}
