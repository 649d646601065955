#include "lbmCells.H"
#include "laterThanFirstTime.H"
#include "fatalExit.H"
#include "OSspecific.H"
#include "IFstream.H"

#include <cmath>
#include <set>

namespace mb = rbc::membrane;

Foam::lbmCells::lbmCells(lbmFluid& fluid, const Time& runTime, bool readCase)
:
    fluid_(fluid),
    runTime_(runTime),
    system_(new rbc::coupling::ImmersedSystem(fluid.solver())),
    flowDirection_(1, 0, 0),
    statisticsInterval_(10),
    steps_(0),
    outletActive_(false),
    outletDirection_(1, 0, 0),
    outletPosition_(0),
    reinsert_(false),
    writeState_(false),
    removed_(0),
    penetrations_(0),
    lastCrossings_(0),
    crossingSteps_(0),
    maxCrossings_(0),
    maxStretch_(0),
    stretchCell_(-1),
    stretchTime_(0),
    firstCrossingTime_(-1),
    severalPassage_(false)
{
    IOobject io
    (
        "cellProperties",
        runTime.constant(),
        runTime,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    );
    if (readCase && io.typeHeaderOk<IOdictionary>(false))
    {
        IOobject state
        (
            "cellState",
            runTime.timeName(),
            "uniform",
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        );
        if (state.typeHeaderOk<IOdictionary>(false))
        {
            restartState_.reset(new IOdictionary(state));
            Info<< "Restart: cells from " << restartState_().objectPath()
                << nl;
        }
        else if (isFile(state.objectPath()))
        {
            // (an empty or cut state had placed the cells anew, silently)
            FatalErrorInFunction
                << state.objectPath() << " is there but not an OpenFOAM"
                << " dictionary (empty, or without its FoamFile header): the"
                << " cells of this time cannot be restored. Restart from"
                << " another written time, or remove the file to place the"
                << " cells as " << io.objectPath() << " says"
                << exit(FatalError);
        }
        else
        {
            // a later time without a state: a run written without cells
            // (a fluid run first), or the state removed
            if (laterThanFirstTime(runTime))
            {
                WarningInFunction
                    << "no " << state.objectPath() << ": the cells are"
                    << " placed as " << io.objectPath() << " says, at time "
                    << runTime.timeName() << " (the run that wrote this time"
                    << " had no cells, or its state was removed)" << endl;
            }
        }
        readCells(IOdictionary(io));
    }
    else if (readCase && isFile(io.objectPath()))
    {
        // an empty file, or one without its header, is not "no cells"
        FatalErrorInFunction
            << io.objectPath() << " is there but not an OpenFOAM dictionary"
            << " (empty, or without its FoamFile header); remove it for a"
            << " run without cells" << exit(FatalError);
    }

    // The cells' own force on the walls joins the fluid's in the forces
    // on patches (a cell held against a post pushes it through its
    // contact, which no momentum exchange sees)
    if (fluid_.forcesOn())
    {
        fluid_.setWallForceSource
        (
            [this](std::array<double, 3>& unassigned)
            {
                const std::size_t nIds = fluid_.solver().boundaries().size();
                rbc::membrane::Vec3 u;
                const std::vector<rbc::membrane::Vec3> R =
                    system_->wallForces(nIds, u);
                unassigned = {u[0], u[1], u[2]};
                std::vector<std::array<double, 3>> F(nIds);
                for (std::size_t i = 0; i < nIds; ++i)
                {
                    F[i] = {R[i][0], R[i][1], R[i][2]};
                }
                return F;
            }
        );
    }
}


Foam::lbmCells::~lbmCells()
{
    fluid_.setWallForceSource(nullptr);
}


namespace
{

// The name of a cell given twice in the cells dictionary of a
// cellProperties file (empty if none): OpenFOAM's reader merges the two
// entries into one cell without a word, so the file's tokens are read
// here, the keyword before each block directly inside 'cells'
Foam::word repeatedCellName(const Foam::fileName& file)
{
    using namespace Foam;
    IFstream is(file);
    wordHashSet names;
    label depth = 0, cellsDepth = -1;
    word last;
    token t;
    while (is.good() && !is.read(t).bad() && t.good())
    {
        if (t.isPunctuation() && t.pToken() == token::BEGIN_BLOCK)
        {
            if (depth == 0 && last == "cells") cellsDepth = 1;
            else if (depth == cellsDepth && !last.empty())
            {
                if (!names.insert(last)) return last;
            }
            ++depth;
        }
        else if (t.isPunctuation() && t.pToken() == token::END_BLOCK)
        {
            if (--depth < cellsDepth) cellsDepth = -1;
        }
        last = t.isWord() ? t.wordToken() : word();
    }
    return word();
}

}


void Foam::lbmCells::readCells(const IOdictionary& dict)
{
    writeState_ = true;
    const word twice = repeatedCellName(dict.objectPath());
    if (!twice.empty())
    {
        FatalIOErrorInFunction(dict)
            << "cells/" << twice << " is given twice: each cell needs its own"
            << " name (OpenFOAM would merge the two into one cell)"
            << exit(FatalIOError);
    }
    rbcFatal::onlyEntries
    (
        dict,
        {"cells", "flowDirection", "statisticsInterval", "passage", "contact", "outlet"}
    );
    flowDirection_ = dict.getOrDefault<vector>("flowDirection", vector(1, 0, 0));
    if (mag(flowDirection_) < SMALL)
    {
        FatalIOErrorInFunction(dict)
            << "flowDirection must not be zero" << exit(FatalIOError);
    }
    flowDirection_ /= mag(flowDirection_);
    statisticsInterval_ = dict.getOrDefault<label>("statisticsInterval", 10);
    if (statisticsInterval_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "statisticsInterval " << statisticsInterval_ << " must be >= 1"
            << exit(FatalIOError);
    }

    const dictionary& cd = dict.subDict("cells");
    std::map<word, std::pair<int, word>> placed;    // name -> id, type
    for (const entry& e : cd)
    {
        if (!e.isDict()) continue;
        const dictionary& c = e.dict();
        rbcFatal::onlyEntries
        (
            c,
            {
                "type", "position", "rotation", "velocity", "inside",
                "force", "forceUntil", "pointForces"
            }
        );
        int host = -1;
        if (c.found("inside"))
        {
            const word h = c.get<word>("inside");
            const auto it = placed.find(h);
            if (it == placed.end())
            {
                FatalIOErrorInFunction(c)
                    << "inside " << h << ": no cell " << h << " is placed"
                    << " before " << e.keyword() << " in " << cd.name()
                    << " (list the host cell first)" << exit(FatalIOError);
            }
            host = it->second.first;
        }
        if
        (
            restartState_.valid()
        && !restartState_().subDict("cells").found(e.keyword())
        )
        {
            Info<< "Cell " << e.keyword() << " is not in "
                << restartState_().objectPath()
                << " (it left the domain): not placed" << nl;
            continue;
        }
        mb::Cell& cell = restartState_.valid()
          ? restoreCell(e.keyword(), c.get<word>("type"), c.name(), host)
          : addCell
            (
                c.get<word>("type"),
                c.get<point>("position"),
                c.getOrDefault<vector>("rotation", Zero),
                c.getOrDefault<vector>("velocity", Zero),
                c.name(),
                host
            );
        if (restartState_.valid())
        {
            // re-inserted from where cellProperties places it
            placements_[cell.id] = placement
            {
                c.get<word>("type"), c.get<point>("position"),
                c.getOrDefault<vector>("rotation", Zero),
                c.getOrDefault<vector>("velocity", Zero)
            };
        }
        nameOf_[cell.id] = e.keyword();
        placed[e.keyword()] = {cell.id, c.get<word>("type")};
        const vector F = c.getOrDefault<vector>("force", Zero);
        cell.cellForce = mb::Vec3(F.x(), F.y(), F.z())/forceToSI();
        checkDrivingForce(c, "force", mag(F), cell);
        if (c.found("forceUntil"))
        {
            const scalar until = c.get<scalar>("forceUntil");
            forceUntil_[cell.id] = until;
            // (a force that ends before the run starts had been taken
            // without a word)
            if (!(until > runTime_.value()))
            {
                WarningInFunction
                    << c.name() << ": forceUntil " << until << " s is not"
                    << " after the start time " << runTime_.value() << " s:"
                    << " the cell's force is never applied" << endl;
            }
        }

        // Forces on chosen points: { points (i j ...); force (N); }
        if (c.found("pointForces"))
        {
            const dictionary& pf = c.subDict("pointForces");
            for (const entry& pe : pf)
            {
                const dictionary& d = pe.dict();
                rbcFatal::onlyEntries(d, {"points", "force"});
                const labelList idx = d.get<labelList>("points");
                const vector f = d.get<vector>("force");
                // (an empty list had been skipped without a word)
                if (idx.empty())
                {
                    FatalIOErrorInFunction(d)
                        << "points (): no point to apply the force " << f
                        << " N to; give the points' indices (0.."
                        << label(cell.size()) - 1 << " of cell type "
                        << cell.type->name().c_str() << ')'
                        << exit(FatalIOError);
                }
                checkDrivingForce(d, "force", mag(f), cell);
                std::vector<int> pts;
                for (const label i : idx)
                {
                    if (i < 0 || i >= label(cell.size()))
                    {
                        FatalIOErrorInFunction(d)
                            << "point " << i << " outside 0.."
                            << label(cell.size()) - 1 << " of cell type "
                            << cell.type->name().c_str() << exit(FatalIOError);
                    }
                    pts.push_back(int(i));
                }
                if (pts.empty()) continue;
                cell.addPatchForce
                (
                    pts, mb::Vec3(f.x(), f.y(), f.z())/forceToSI()
                );
                // Each loaded point against its own drag: a force on one
                // point well within the cell's Stokes limit had torn it
                // off in four steps ("outside the lattice")
                const scalar slip =
                    mag(f)/forceToSI()/pts.size()/cell.type->friction();
                if (slip > fluid_.maxLatticeVelocity())
                {
                    WarningInFunction
                        << d.name() << ": force " << mag(f) << " N shared by "
                        << pts.size() << " point(s) pulls each with "
                        << mag(f)/pts.size() << " N, which against the point's"
                        << " friction alone is a slip of " << slip
                        << " lattice spacings per step through the fluid"
                        << " (above maxLatticeVelocity "
                        << fluid_.maxLatticeVelocity() << "): unless the"
                        << " membrane holds them, the loaded points are torn"
                        << " off. Share the force over more points (each"
                        << " below " << fluid_.maxLatticeVelocity()
                        *cell.type->friction()*forceToSI()
                        << " N) or lower it" << endl;
                }
            }
        }
    }
    // (a cell of the state no longer in cellProperties had been dropped
    // without a word)
    if (restartState_.valid())
    {
        system_->setNextId
        (
            max(system_->nextId(), int(restartState_().getOrDefault<label>("nextId", 0)))
        );
        if (restartState_().isDict("stretch"))
        {
            const dictionary& sd = restartState_().subDict("stretch");
            maxStretch_ = sd.get<scalar>("largest");
            stretchTime_ = sd.get<scalar>("time");
            stretchCell_ = sd.get<label>("cell");
            if (sd.isDict("tear"))
            {
                const dictionary& td = sd.subDict("tear");
                tear_.since = td.get<scalar>("since");
                tear_.step = -td.get<label>("steps");
                tear_.cell = td.get<label>("cell");
                tear_.where = td.get<string>("where");
                tear_.atWall = td.get<Switch>("atWall");
                tear_.ratio = td.get<scalar>("ratio");
                tear_.time = td.get<scalar>("time");
            }
        }
        for (const entry& e : restartState_().subDict("cells"))
        {
            if (!cd.found(e.keyword()))
            {
                WarningInFunction
                    << "cell " << e.keyword() << " of "
                    << restartState_().objectPath() << " is not in "
                    << dict.objectPath() << ": not restored" << endl;
            }
        }
    }
    if (dict.found("passage")) readPassage(dict.subDict("passage"), placed);
    if (dict.found("contact")) readContact(dict.subDict("contact"));
    for (auto& m : passage_)
    {
        m->setReach(contact_.wallCutoff(m->typeName())*fluid_.lattice().dx());
    }
    if (!walls_ && system_ && !system_->cells().empty())
    {
        // a domain with walls (an axis that is not periodic, or solid
        // nodes) and cells that nothing keeps off them
        const rbc::lbm::Lattice& L = fluid_.lattice().lattice();
        const auto& per = L.periodic();
        const bool walled =
            !(per[0] && per[1] && per[2])
         || L.nFluid() < std::size_t(L.n()[0])*L.n()[1]*L.n()[2];
        if (walled)
        {
            Info<< "Contact: no contact/walls in " << dict.name() << ": the"
                << " cells get no wall repulsion, and points that reach a"
                << " wall are neither held off nor reported (contact { walls"
                << " { <type> { strength ...; cutoff ...; } } })" << nl;
        }
    }
    // A nucleus is kept inside its cell by the repulsion between the two
    // membranes only
    for (const auto& hn : hostOf_)
    {
        const mb::Cell* n = nullptr;
        const mb::Cell* h = nullptr;
        for (const mb::Cell& c : system_->cells())
        {
            if (c.id == hn.first) n = &c;
            if (c.id == hn.second) h = &c;
        }
        const std::string a = n->type->name(), b = h->type->name();
        if (!contact_.hasPair(a, b))
        {
            FatalIOErrorInFunction(dict)
                << cellLabel(n->id).c_str() << ", type " << a.c_str()
                << ", lies inside " << cellLabel(h->id).c_str() << ", type "
                << b.c_str() << ", but contact/cells has no"
                << " repulsion between types " << a.c_str() << " and "
                << b.c_str() << ": the nucleus would pass through the"
                << " membrane. Add e.g. " << b.c_str() << '_' << a.c_str()
                << " { types (" << b.c_str() << ' ' << a.c_str()
                << "); strength 1e-12; cutoff 1e-6; exponent 2; }"
                << exit(FatalIOError);
        }
    }
    if (dict.found("outlet")) readOutlet(dict.subDict("outlet"));
    system_->refreshForces();
    Info<< system_->cells().size() << " cell(s), " << system_->nPoints()
        << " immersed-boundary points" << nl << endl;

    // (a dry run opens no file: a finished run's stay as they are)
    if (fluid_.dryRun()) return;
    writer_.reset(new membraneVtkWriter(runTime_.path(), runTime_.value()));
    if (!empty())
    {
        const fileName dir =
            runTime_.globalPath()/"postProcessing"/"cells"/runTime_.timeName();
        mkDir(dir);
        statistics_.reset(new OFstream(dir/"cellStatistics.dat"));
        statistics_().precision(10);
        // (the ids had been named nowhere but in the log's removals)
        statistics_() << "# cells (id = cellProperties name):";
        for (const mb::Cell& c : system_->cells())
        {
            const auto it = nameOf_.find(c.id);
            if (it != nameOf_.end()) statistics_() << ' ' << c.id << " = " << it->second;
        }
        statistics_() << nl
            << "# time cell type cx cy cz vx vy vz volume surface"
            << " dAlong dAcross1 dAcross2   (SI: s, m, m/s, m3, m2)" << nl;
        writeStatistics();
        // the passage from the start too: the rest extent the elongation
        // is measured against is the placed cell's (it had been the one of
        // the first sample, statisticsInterval steps later)
        samplePassage();
    }
}


const rbc::membrane::CellType& Foam::lbmCells::type
(
    const word& name,
    const dictionary* namedIn
)
{
    const auto it = types_.find(name);
    if (it != types_.end()) return *it->second;
    const IOdictionary dict = readCellTypeDict(runTime_, name, namedIn);
    return addType(name, dict);
}


rbc::membrane::CellType& Foam::lbmCells::addType
(
    const word& name,
    const dictionary& dict,
    bool verbose
)
{
    auto t = buildCellType
    (
        name, dict, runTime_, fluid_.units(), fluid_.rho(), verbose, coupled_
    );
    mb::CellType& ref = *t;
    types_[name] = std::move(t);
    if (std::find(typeNames_.begin(), typeNames_.end(), name) == typeNames_.end())
    {
        typeNames_.push_back(name);
    }
    return ref;
}


Foam::label Foam::lbmCells::pointsOutsideFluid
(
    const mb::Points& x,
    mb::Vec3& first,
    const bool deepOnly
) const
{
    const rbc::lbm::Lattice& L = fluid_.lattice().lattice();
    // is node g (unwrapped) in the domain and fluid
    auto fluidNode = [&L](std::array<int, 3> g)
    {
        g = L.wrap(g);
        for (int a = 0; a < 3; ++a)
        {
            if (g[a] < 0 || g[a] >= L.n()[a]) return false;
        }
        return L.flag(g[0], g[1], g[2]) == rbc::lbm::FLUID;
    };
    label n = 0;
    for (const mb::Vec3& p : x)
    {
        bool ok = p.allFinite() && p.cwiseAbs().maxCoeff() < 1e9;
        if (ok && !deepOnly)
        {
            ok = fluidNode
            ({
                int(std::lround(p[0])), int(std::lround(p[1])),
                int(std::lround(p[2]))
            });
        }
        else if (ok)
        {
            const std::array<int, 3> g0
            {
                int(std::floor(p[0])), int(std::floor(p[1])),
                int(std::floor(p[2]))
            };
            ok = false;
            for (int c = 0; c < 8 && !ok; ++c)
            {
                ok = fluidNode
                ({
                    g0[0] + (c & 1), g0[1] + ((c >> 1) & 1),
                    g0[2] + ((c >> 2) & 1)
                });
            }
        }
        if (!ok)
        {
            if (n == 0) first = p;
            ++n;
        }
    }
    return n;
}


void Foam::lbmCells::checkDrivingForce
(
    const dictionary& d,
    const word& key,
    const scalar F,
    const mb::Cell& cell
) const
{
    // The speed the force gives the cell in free fluid (Stokes, the sphere
    // of the cell's volume): a force of 1 N had passed the start and thrown
    // a point 1e6 spacings out in the first step. Above the speed at which
    // the run stops (0.4 spacings per step) it is refused, above
    // maxLatticeVelocity warned about (walls and other cells slow it).
    if (!(F > 0)) return;
    const scalar dx = fluid_.units().dx();
    const scalar V = std::abs(cell.type->mesh().volume())*pow3(dx);
    const scalar R = std::cbrt(3*V/(4*M_PI));
    const scalar drag = 6*M_PI*fluid_.rho()*fluid_.nu()*R;     // N per m/s
    const scalar u = F/drag/velocityToSI();
    const scalar stopVelocity = lbmFluid::stopLatticeVelocity;
    if (!(u <= stopVelocity))
    {
        FatalIOErrorInFunction(d)
            << key << " of " << F << " N on a cell of type "
            << cell.type->name().c_str() << " would drive it at about "
            << u << " lattice spacings per step (6 pi rho nu R, R = " << R
            << " m the radius of its volume), where the run stops as"
            << " diverged at " << stopVelocity << '.' << nl
            << "    Allowed: |" << key << "| below "
            << stopVelocity*drag*velocityToSI() << " N, and below "
            << fluid_.maxLatticeVelocity()*drag*velocityToSI()
            << " N to stay under maxLatticeVelocity "
            << fluid_.maxLatticeVelocity() << " (constant/lbmProperties)"
            << exit(FatalIOError);
    }
    if (u > fluid_.maxLatticeVelocity())
    {
        WarningInFunction
            << d.name() << ": " << key << " of " << F << " N would drive the"
            << " cell at about " << u << " lattice spacings per step in free"
            << " fluid, above maxLatticeVelocity "
            << fluid_.maxLatticeVelocity() << " (|" << key << "| below "
            << fluid_.maxLatticeVelocity()*drag*velocityToSI()
            << " N keeps it under)" << endl;
    }
}


Eigen::Matrix3d Foam::lbmCells::rotationMatrix(const vector& degrees)
{
    const vector r = degrees*M_PI/180;
    return
        (
            Eigen::AngleAxisd(r.z(), mb::Vec3::UnitZ())
           *Eigen::AngleAxisd(r.y(), mb::Vec3::UnitY())
           *Eigen::AngleAxisd(r.x(), mb::Vec3::UnitX())
        ).toRotationMatrix();
}


rbc::membrane::Cell& Foam::lbmCells::addCell
(
    const word& typeName,
    const point& position,
    const vector& rotationDeg,
    const vector& velocity,
    const string& where,
    const int host
)
{
    const mb::CellType& t = type(typeName);
    {
        // the centroid inside the domain (a periodic axis would wrap a
        // position given in the wrong units into a valid one)
        const boundBox domain(fluid_.lattice().domain());
        for (direction a = 0; a < 3; ++a)
        {
            // (rounding of the origin's half spacing had printed
            // -6.9e-22 for 0)
            const scalar dx = fluid_.lattice().dx();
            auto clean = [dx](const scalar v) { return mag(v) < 1e-9*dx ? 0 : v; };
            const scalar lo = clean(domain.min()[a]);
            const scalar hi = clean(domain.max()[a]);
            if (!(position[a] >= lo && position[a] <= hi))
            {
                FatalErrorInFunction
                    << where << ": position " << position << " m lies outside"
                    << " the domain along " << vector::componentNames[a]
                    << ": allowed " << lo << " to " << hi << " m."
                    << exit(FatalError);
            }
        }
    }
    // (1e30 degrees had been taken, every digit of the angle lost)
    for (direction a = 0; a < 3; ++a)
    {
        if (!(mag(rotationDeg[a]) <= 360))
        {
            FatalErrorInFunction
                << where << ": rotation " << rotationDeg << " (degrees about"
                << " x, y and z): each angle must lie in [-360, 360]"
                << exit(FatalError);
        }
    }
    const Eigen::Matrix3d R = rotationMatrix(rotationDeg);
    const mb::Vec3 c = toLattice(position);
    mb::Points x = t.mesh().points();
    for (mb::Vec3& p : x) p = R*p + c;

    mb::Vec3 first;
    const label out = pointsOutsideFluid(x, first);
    if (out)
    {
        // (a cell wider than the domain had been told to move)
        mb::Vec3 lo = x[0], hi = x[0];
        for (const mb::Vec3& p : x)
        {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
        const boundBox domain = fluid_.lattice().domain();
        OStringStream wider;
        for (direction a = 0; a < 3; ++a)
        {
            const scalar size = (hi[a] - lo[a])*fluid_.units().dx();
            if (size > domain.span()[a])
            {
                wider << (wider.str().empty() ? " " : "; ")
                    << vector::componentNames[a] << ' ' << size
                    << " m against " << domain.span()[a] << " m";
            }
        }
        FatalErrorInFunction
            << where << ": the cell of type " << typeName << " at " << position
            << " m has " << out << " of its " << label(x.size())
            << " points outside the fluid (in a wall or outside the domain),"
            << " the first at " << toSI(first) << " m." << nl
            << (wider.str().empty()
              ? "    Move it (entry position) so that the whole membrane lies"
                " in the fluid."
              : "    The cell is larger than the domain (along")
            << (wider.str().empty() ? "" : wider.str().c_str())
            << (wider.str().empty() ? "" : "): no position fits it. Use a"
                " smaller cell (its type's mesh radius) or a larger domain.")
            << exit(FatalError);
    }
    checkOverlap(x, where, host);
    const vector vl = velocity/velocityToSI();
    if (mag(vl) > fluid_.maxLatticeVelocity())
    {
        FatalErrorInFunction
            << where << ": the cell's velocity " << velocity << " m/s is "
            << mag(vl) << " lattice spacings per step, above"
            << " maxLatticeVelocity " << fluid_.maxLatticeVelocity()
            << " (constant/lbmProperties)." << nl
            << "    Allowed: |velocity| <= "
            << fluid_.maxLatticeVelocity()*velocityToSI() << " m/s with"
            << " this deltaT and lattice spacing." << exit(FatalError);
    }
    mb::Cell& cell = system_->addCell(t, x, mb::Vec3(vl.x(), vl.y(), vl.z()));
    if (host >= 0) hostOf_[cell.id] = host;
    placements_[cell.id] = placement{typeName, position, rotationDeg, velocity};
    return cell;
}


rbc::membrane::Cell& Foam::lbmCells::restoreCell
(
    const word& name,
    const word& typeName,
    const string& where,
    const int host
)
{
    const mb::CellType& t = type(typeName);
    const dictionary& d = restartState_().subDict("cells").subDict(name);
    const word saved = d.get<word>("type");
    if (saved != typeName)
    {
        FatalIOErrorInFunction(d)
            << "cell " << name << " is of type " << saved << " in "
            << restartState_().objectPath() << " but of type " << typeName
            << " in " << where << ": restart from a state of the same cells,"
            << " or start from 0" << exit(FatalIOError);
    }
    const List<vector> P = d.get<List<vector>>("points");
    const List<vector> V = d.get<List<vector>>("velocities");
    const label np = label(t.mesh().points().size());
    if (P.size() != np || V.size() != np)
    {
        FatalIOErrorInFunction(d)
            << "cell " << name << " has " << P.size() << " points and "
            << V.size() << " velocities, type " << typeName << " has " << np
            << " points: the state was written for another mesh of the type"
            << exit(FatalIOError);
    }
    mb::Points x(P.size());
    forAll(P, i) x[i] = toLattice(P[i]);
    // The run that wrote the state may have left points in a wall beside
    // the fluid (the wall contact's monitor takes the interpolated
    // distance, which at a post's corner can stay positive where the
    // nearest node is solid): only points deeper than that, or outside the
    // domain, say the state is not of this geometry
    mb::Vec3 first;
    const label out = pointsOutsideFluid(x, first, true);
    if (out)
    {
        FatalIOErrorInFunction(d)
            << "cell " << name << " has " << out << " of its " << np
            << " points outside the domain or in a wall with no fluid node"
            << " among the 8 around them, the first at " << toSI(first)
            << " m:"
            << " the state was written for another geometry"
            << exit(FatalIOError);
    }
    const label shallow = pointsOutsideFluid(x, first);
    if (shallow)
    {
        WarningInFunction
            << "cell " << name << ": " << shallow << " of its " << np
            << " points restart in a wall, beside a fluid node (the first"
            << " at " << toSI(first) << " m), as the run left them; the"
            << " wall contact, if set, pushes them out" << endl;
    }
    // (a point at 1e5 m/s had been taken and thrown out of the lattice in
    // the first step, the message not naming the state. The points move
    // with the fluid through their drag, and the divergence checks stop a
    // run whose fluid passes 0.4 spacings per step: a point faster than
    // that is not of a run that went on)
    const scalar stopVelocity = lbmFluid::stopLatticeVelocity;
    forAll(V, i)
    {
        const scalar v = mag(V[i])/velocityToSI();
        if (!(v <= stopVelocity))
        {
            FatalIOErrorInFunction(d)
                << "cell " << name << ": the velocity " << V[i] << " m/s of"
                << " point " << i << " in " << restartState_().objectPath()
                << " is " << v << " lattice spacings per step, above the "
                << stopVelocity << " at which the divergence checks stop a"
                << " run's fluid:"
                << " allowed |velocity| <= " << stopVelocity*velocityToSI()
                << " m/s. The state is not of a run that went on; restart"
                << " from an earlier time or from 0" << exit(FatalIOError);
        }
    }
    mb::Cell& cell = system_->addCell(t, x, mb::Vec3::Zero());
    forAll(V, i)
    {
        const vector v = V[i]/velocityToSI();
        cell.v[i] = mb::Vec3(v.x(), v.y(), v.z());
    }
    // the id the run before gave it (a cell listed before it that left
    // through the outlet had shifted it by one in the files after a
    // restart); a state without ids numbers the cells as placed
    const label id = d.getOrDefault<label>("id", cell.id);
    if (id < 0 || std::any_of(system_->cells().begin(), system_->cells().end() - 1,
                              [id](const mb::Cell& o) { return o.id == id; }))
    {
        FatalIOErrorInFunction(d)
            << "cell " << name << ": id " << id << " in "
            << restartState_().objectPath() << " is negative or another"
            << " cell's" << exit(FatalIOError);
    }
    cell.id = int(id);
    system_->setNextId(max(system_->nextId(), cell.id + 1));
    if (host >= 0) hostOf_[cell.id] = host;
    return cell;
}


void Foam::lbmCells::writeState() const
{
    const fileName dir = runTime_.timePath()/"uniform";
    mkDir(dir);
    OFstream os(dir/"cellState");
    os.precision(17);
    IOobject io("cellState", runTime_.timeName(), "uniform", runTime_);
    io.writeHeader(os, "dictionary");
    os  << "// The cells at time " << runTime_.timeName() << " s (SI): a run"
        << " started from this time continues from them" << nl << nl;
    // the next id a cell added would get: ids of cells that have left are
    // not given again
    os.writeEntry("nextId", system_->nextId());
    os.beginBlock("cells");
    for (const mb::Cell& c : system_->cells())
    {
        const auto it = nameOf_.find(c.id);
        if (it == nameOf_.end()) continue;
        List<vector> P(label(c.size())), V(label(c.size()));
        const scalar u = velocityToSI();
        for (std::size_t j = 0; j < c.size(); ++j)
        {
            P[label(j)] = toSI(c.x[j]);
            V[label(j)] = u*vector(c.v[j][0], c.v[j][1], c.v[j][2]);
        }
        os.beginBlock(it->second);
        os.writeEntry("id", c.id);
        os.writeEntry("type", word(c.type->name()));
        os.writeEntry("points", P);
        os.writeEntry("velocities", V);
        os.endBlock();
    }
    os.endBlock();
    // the membranes' largest stretch and a tear going on (a blister that
    // began before a restart and diverged soon after it had been called
    // the divergence's own stretch)
    os.beginBlock("stretch");
    os.writeEntry("largest", maxStretch_);
    os.writeEntry("time", stretchTime_);
    os.writeEntry("cell", stretchCell_);
    if (tear_.since >= 0)
    {
        os.beginBlock("tear");
        os.writeEntry("since", tear_.since);
        os.writeEntry("steps", steps_ - tear_.step);
        os.writeEntry("cell", tear_.cell);
        os.writeEntry("where", string(tear_.where));
        os.writeEntry("atWall", Switch(tear_.atWall));
        os.writeEntry("ratio", tear_.ratio);
        os.writeEntry("time", tear_.time);
        os.endBlock();
    }
    os.endBlock();
    // the passage monitors, so that a restart goes on measuring from the
    // first start (rest extent, entry time, largest elongation, outcome)
    if (!passage_.empty())
    {
        os.beginBlock("passage");
        for (const auto& m : passage_) m->writeState(os);
        os.endBlock();
    }
}


Foam::string Foam::lbmCells::cellLabel(const int id) const
{
    const auto it = nameOf_.find(id);
    return it == nameOf_.end()
        ? "cell " + std::to_string(id)
        : "cell " + std::string(it->second) + " (id " + std::to_string(id) + ")";
}


void Foam::lbmCells::checkOverlap
(
    const mb::Points& x,
    const string& where,
    const int host
) const
{
    auto box = [](const mb::Points& p, mb::Vec3& lo, mb::Vec3& hi)
    {
        lo = hi = p[0];
        for (const mb::Vec3& q : p) { lo = lo.cwiseMin(q); hi = hi.cwiseMax(q); }
    };
    mb::Vec3 lo, hi;
    box(x, lo, hi);
    for (const mb::Cell& c : system_->cells())
    {
        if (c.id == host)
        {
            label outside = 0;
            for (const mb::Vec3& p : x)
            {
                if (!(c.type->mesh().windingNumber(c.x, p) > 0.5)) ++outside;
            }
            if (outside)
            {
                FatalErrorInFunction
                    << where << ": the nucleus must lie inside "
                    << cellLabel(c.id).c_str() << " (type "
                    << c.type->name().c_str() << " at "
                    << toSI(c.centroid()) << " m), but " << outside << " of its "
                    << label(x.size()) << " points are outside it. Move it"
                    << " (entry position) or make it smaller." << exit(FatalError);
            }
            continue;
        }
        mb::Vec3 clo, chi;
        box(c.x, clo, chi);
        if ((lo.array() > chi.array()).any() || (clo.array() > hi.array()).any())
        {
            continue;
        }
        // a point of one inside the other (winding number above one half)
        label inside = 0;
        for (const mb::Vec3& p : x)
        {
            if (c.type->mesh().windingNumber(c.x, p) > 0.5) ++inside;
        }
        if (inside)
        {
            FatalErrorInFunction
                << where << ": the cell overlaps " << cellLabel(c.id).c_str()
                << " (type "
                << c.type->name().c_str() << " at " << toSI(c.centroid())
                << " m): " << inside << " of its " << label(x.size())
                << " points lie inside it. Move it (entry position)."
                << exit(FatalError);
        }
    }
}


Foam::label Foam::lbmCells::checkPenetration()
{
    const auto& cells = system_->cells();
    const label n = cells.size();
    if (n < 2) return 0;
    std::vector<mb::Vec3> lo(n), hi(n);
    for (label i = 0; i < n; ++i)
    {
        lo[i] = hi[i] = cells[i].x[0];
        for (const mb::Vec3& p : cells[i].x)
        {
            lo[i] = lo[i].cwiseMin(p);
            hi[i] = hi[i].cwiseMax(p);
        }
    }
    label total = 0;
    for (label a = 0; a < n; ++a)
    for (label b = 0; b < n; ++b)
    {
        if (a == b) continue;
        // a nucleus lies inside its cell by design: its points outside
        // the cell are the penetration
        const auto h = hostOf_.find(cells[a].id);
        if (h != hostOf_.end() && h->second == cells[b].id)
        {
            const mb::Cell& N = cells[a];
            const mb::Cell& H = cells[b];
            label outside = 0;
            for (const mb::Vec3& p : N.x)
            {
                if
                (
                    (p.array() < lo[b].array()).any() || (p.array() > hi[b].array()).any()
                 || !(H.type->mesh().windingNumber(H.x, p) > 0.5)
                )
                {
                    ++outside;
                }
            }
            if (outside)
            {
                WarningInFunction
                    << "time " << runTime_.timeName() << ": " << outside
                    << " point(s) of nucleus " << N.id << " ("
                    << N.type->name().c_str() << ") outside its cell " << H.id
                    << " (" << H.type->name().c_str() << ") (raise the"
                    << " cells' contact strength or cutoff)" << endl;
                total += outside;
            }
            continue;
        }
        if ((lo[a].array() > hi[b].array()).any()
         || (lo[b].array() > hi[a].array()).any())
        {
            continue;
        }
        const mb::Cell& A = cells[a];
        const mb::Cell& B = cells[b];
        label inside = 0;
        for (const mb::Vec3& p : A.x)
        {
            if ((p.array() < lo[b].array()).any() || (p.array() > hi[b].array()).any())
            {
                continue;
            }
            if (B.type->mesh().windingNumber(B.x, p) > 0.5) ++inside;
        }
        if (inside)
        {
            WarningInFunction
                << "time " << runTime_.timeName() << ": " << inside
                << " point(s) of cell " << A.id << " (" << A.type->name().c_str()
                << ") inside cell " << B.id << " (" << B.type->name().c_str()
                << ") (raise the cells' contact strength or cutoff)" << endl;
            total += inside;
        }
    }
    penetrations_ += total;
    return total;
}


void Foam::lbmCells::readContact(const dictionary& cd)
{
    namespace cp = rbc::coupling;
    const scalar dx = fluid_.lattice().dx();
    rbcFatal::onlyEntries(cd, {"walls", "cells"});
    // (a misspelled floor or exponent had left the default in force)
    auto repulsion = [&](const dictionary& d, const bool pair)
    {
        wordList keys({"strength", "cutoff", "exponent", "floor"});
        if (pair) keys.append("types");
        rbcFatal::onlyEntries(d, keys);
        cp::SoftRepulsion s;
        s.F0 = d.get<scalar>("strength")/forceToSI();
        s.cutoff = d.get<scalar>("cutoff")/dx;
        s.exponent = d.getOrDefault<scalar>("exponent", 2);
        s.floor = d.getOrDefault<scalar>("floor", 0.01);
        // (one message for the three had named none of them)
        rbcFatal::require
        (
            d, "strength", d.get<scalar>("strength"), s.F0 > 0,
            "> 0 (N: the force scale F0 of F0 ((cutoff/d)^exponent - 1))"
        );
        rbcFatal::require
        (
            d, "cutoff", d.get<scalar>("cutoff"), s.cutoff > 0,
            "> 0 (m: the distance within which the repulsion acts)"
        );
        // (400 had been refused as unstable for a strength "below
        // 3.7e-252 N", with no word of the exponent)
        rbcFatal::require
        (
            d, "exponent", s.exponent, s.exponent > 0 && s.exponent <= 12,
            "in (0, 12] (the power of (cutoff/d)^exponent - 1; 2 in the"
            " tutorials, 12 a Lennard-Jones wall)"
        );
        if (!(s.floor > 0) || !(s.floor < 1))
        {
            FatalIOErrorInFunction(d)
                << "floor " << s.floor << " (the distance, as a fraction of"
                << " the cutoff, below which the force stays constant) must"
                << " lie in (0, 1)" << exit(FatalIOError);
        }
        // (a cutoff typed in um, 0.5 for 0.5e-6, had hung the wall
        // distance's set-up, which searches the cutoff around every node;
        // a cell pair's had pressed every point of the two cells apart at
        // the capped force)
        const scalar cutoffSI = d.get<scalar>("cutoff");
        constexpr scalar maxCutoff = 1e-5;
        if (!(cutoffSI <= maxCutoff))
        {
            FatalIOErrorInFunction(d)
                << "cutoff " << cutoffSI << " m (" << s.cutoff << " lattice"
                << " spacings). Allowed: at most " << maxCutoff << " m: the"
                << " contact is a short-range repulsion (the tutorials' 0.5"
                << " to 1.5 um); the cutoff is in m" << exit(FatalIOError);
        }
        if (!pair && s.cutoff > 16)
        {
            WarningInFunction
                << "wall cutoff " << cutoffSI << " m is " << s.cutoff
                << " lattice spacings: the wall distance, searched that far"
                << " around every node, takes long to set up" << endl;
        }
        return s;
    };
    // Explicit update of the points: stable while dt sqrt(k/m_ib) < 2,
    // with k the contact stiffness at a quarter of the cutoff
    auto checkStable = [&](const dictionary& d, const cp::SoftRepulsion& s, const word& t)
    {
        const scalar k = s.F0*s.exponent*std::pow(4.0, s.exponent + 1)/s.cutoff;
        const scalar w = std::sqrt(k/type(t).mass());
        if (!(w < 2))
        {
            FatalIOErrorInFunction(d)
                << "contact with " << t << " is unstable at deltaT = "
                << fluid_.units().dt() << " s: deltaT sqrt(k/m_ib) = " << w
                << " at a quarter of the cutoff (must be below 2)."
                << " Lower strength below " << d.get<scalar>("strength")*3.2/(w*w)
                << " N, the exponent " << s.exponent << " (the stiffness"
                << " grows as exponent 4^exponent) or deltaT."
                << exit(FatalIOError);
        }
    };
    if (cd.found("walls"))
    {
        const scalar range = 3;   // lattice units
        scalar maxCut = 0;
        for (const entry& e : cd.subDict("walls"))
        {
            const cp::SoftRepulsion s = repulsion(e.dict(), false);
            // (an unknown type here had been reported without saying
            // where it was named)
            type(e.keyword(), &cd.subDict("walls"));
            checkStable(e.dict(), s, e.keyword());
            contact_.setWall(e.keyword(), s);
            maxCut = max(maxCut, s.cutoff);
        }
        walls_.reset(new cp::WallDistance(fluid_.lattice().lattice(), max(range, maxCut + 1)));
        contact_.setWalls(*walls_);
        // a misnamed type repels nothing, and the cells it was meant for
        // feel no walls
        // (a nucleus stays inside its host and needs no walls)
        std::set<std::string> used, free;
        for (const mb::Cell& c : system_->cells())
        {
            used.insert(c.type->name());
            if (!hostOf_.count(c.id)) free.insert(c.type->name());
            // a cell placed within its wall cutoff of a wall starts with a
            // push (it had not been said; a restart's cells are where the
            // run left them)
            const scalar cut = contact_.wallCutoff(c.type->name());
            if (restartState_.valid() || hostOf_.count(c.id) || !(cut > 0)) continue;
            label n = 0;
            scalar dMin = GREAT;
            for (const mb::Vec3& x : c.x)
            {
                mb::Vec3 g;
                const scalar d = walls_->at(x, g);
                if (d < cut) ++n;
                dMin = min(dMin, d);
            }
            if (n)
            {
                Info<< "Contact: " << cellLabel(c.id).c_str() << ", of type "
                    << c.type->name().c_str() << ", starts with " << n
                    << " point(s) within its wall cutoff " << cut*dx
                    << " m of a wall (the nearest " << dMin*dx << " m): the"
                    << " contact pushes them off in the first steps" << nl;
            }
        }
        for (const entry& e : cd.subDict("walls"))
        {
            if (!used.count(e.keyword()))
            {
                // (a note: a study's shared dictionary may list types
                // that one run does not use)
                Info<< "Contact: walls/" << e.keyword() << ": no cell of"
                    << " type " << e.keyword() << " in this case" << nl;
            }
        }
        for (const std::string& t : free)
        {
            if (!cd.subDict("walls").found(word(t)))
            {
                WarningInFunction
                    << cd.subDict("walls").name() << ": no entry for cell"
                    << " type " << t.c_str() << ", whose cells get no wall"
                    << " repulsion." << endl;
            }
        }
        // (objects inside a cell had passed without a word, where
        // rbcGapStudy asks for their entry)
        for (const std::string& t : used)
        {
            if (!free.count(t) && !cd.subDict("walls").found(word(t)))
            {
                Info<< "Contact: walls: no entry for " << t.c_str() << ","
                    << " which is inside other cells: should it be pressed"
                    << " out through their membrane it feels no walls"
                    << " (rbcGapStudy asks for an entry)" << nl;
            }
        }
    }
    if (cd.found("cells"))
    {
        for (const entry& e : cd.subDict("cells"))
        {
            const cp::SoftRepulsion s = repulsion(e.dict(), true);
            const wordList t = e.dict().get<wordList>("types");
            if (t.size() != 2)
            {
                FatalIOErrorInFunction(e.dict()) << "types needs two cell types"
                    << exit(FatalIOError);
            }
            for (const word& ti : t) type(ti, &e.dict());
            checkStable(e.dict(), s, t[0]);
            checkStable(e.dict(), s, t[1]);
            // Point-to-point repulsion holds a membrane only where its
            // reach covers the gaps between the other's points: below the
            // mean edge length points slip through between them
            for (const word& ti : t)
            {
                const scalar edge = type(ti).mesh().quality().edgeMean;
                if (s.cutoff < edge)
                {
                    FatalIOErrorInFunction(e.dict())
                        << "cutoff " << s.cutoff*dx << " m is shorter than the"
                        << " mean edge " << edge*dx << " m of cell type " << ti
                        << ": points of another cell pass between its points"
                        << " unrepelled. Allowed: cutoff >= " << edge*dx
                        << " m (or a finer mesh of " << ti << ")."
                        << exit(FatalIOError);
                }
            }
            contact_.setPair(t[0], t[1], s);
        }
    }
    if (!contact_.empty())
    {
        system_->setContact(contact_);
        Info<< "Contact: " << (walls_ ? "walls (distance field computed)" : "no walls")
            << ", " << (cd.found("cells") ? "between cells" : "not between cells")
            << nl;
    }
}


void Foam::lbmCells::readOutlet(const dictionary& od)
{
    rbcFatal::onlyEntries(od, {"direction", "position", "reinsert"});
    outletDirection_ = od.get<vector>("direction");
    if (mag(outletDirection_) < SMALL)
    {
        FatalIOErrorInFunction(od) << "direction must not be zero"
            << exit(FatalIOError);
    }
    outletDirection_ /= mag(outletDirection_);
    outletPosition_ = od.get<scalar>("position");
    // The plane within the domain (the lattice's, as for the cells'
    // positions) and downstream of every placed cell's centroid (one
    // upstream of a cell had removed it at the first step; one beyond the
    // domain never acts). A restart takes the plane as it is: cells
    // restored beyond it leave at the first step, logged
    {
        scalar lo, hi;
        fluid_.lattice().extentAlong(outletDirection_, lo, hi);
        if (!(outletPosition_ > lo && outletPosition_ < hi))
        {
            FatalIOErrorInFunction(od)
                << "position " << outletPosition_ << " m lies outside the"
                << " domain along direction " << outletDirection_
                << ": allowed (" << lo << ", " << hi << ") m"
                << exit(FatalIOError);
        }
        for (const mb::Cell& c : system_->cells())
        {
            if (restartState_.valid()) break;
            const scalar s = toSI(c.centroid()) & outletDirection_;
            if (!(s < outletPosition_))
            {
                FatalIOErrorInFunction(od)
                    << "position " << outletPosition_ << " m: "
                    << cellLabel(c.id).c_str() << " starts beyond it (its"
                    << " centroid at " << s << " m along " << outletDirection_
                    << ") and would be removed at the first step. Allowed:"
                    << " position > " << s << " m (and below " << hi << ")"
                    << exit(FatalIOError);
            }
        }
    }
    reinsert_ = od.getOrDefault<bool>("reinsert", false);
    if (reinsert_ && !hostOf_.empty())
    {
        FatalIOErrorInFunction(od)
            << "reinsert is not supported with nuclei (cells placed inside"
            << " another with 'inside'): a cell and its nucleus would come"
            << " back one at a time. Set reinsert false." << exit(FatalIOError);
    }
    outletActive_ = true;
}


void Foam::lbmCells::checkOutlet()
{
    auto& cs = system_->cells();
    for (std::size_t i = 0; i < cs.size(); ++i)
    {
        const point c = toSI(cs[i].centroid());
        if ((c & outletDirection_) < outletPosition_) continue;
        const int id = cs[i].id;
        // (by its name, as the passage monitor names it: "Cell 0" beside
        // "cell rbc0" had left the reader to match them)
        Info<< "Outlet: " << cellLabel(id).c_str() << ", "
            << cs[i].type->name().c_str()
            << ", left through the outlet at time " << runTime_.timeName()
            << ", centroid " << c << " m" << endl;
        for (const auto& m : passage_)
        {
            if (m->cellId() == id) m->cellRemoved(c);
        }
        system_->removeCell(i);
        hostOf_.erase(id);
        const word name = nameOf_.count(id) ? nameOf_[id] : word();
        nameOf_.erase(id);
        ++removed_;
        const auto it = placements_.find(id);
        if (reinsert_ && it != placements_.end())
        {
            const placement p = it->second;
            mb::Cell& n = addCell
            (
                p.type, p.position, p.rotation, p.velocity,
                "re-inserted cell " + Foam::name(id)
            );
            if (!name.empty()) nameOf_[n.id] = name;
            Info<< "    re-inserted at " << p.position << " m as cell " << n.id
                << endl;
        }
        --i;
    }
}


void Foam::lbmCells::clearCells()
{
    while (!system_->cells().empty()) system_->removeCell(0);
    placements_.clear();
    hostOf_.clear();
    nameOf_.clear();
}


void Foam::lbmCells::spreadForces()
{
    // (also once the last cell is gone: that clears its force density)
    if (system_) system_->spreadForces();
}


void Foam::lbmCells::advance()
{
    if (empty()) return;
    try
    {
        system_->advance();
    }
    catch (const rbc::coupling::CouplingError& e)
    {
        OStringStream names;
        for (const auto& kv : nameOf_)
        {
            names << ' ' << kv.first << " = " << kv.second.c_str();
        }
        // A membrane torn locally before (a blister, a pinch at a wall):
        // named, and walls entered only after a blister away from them as
        // its consequence (a WBC squeezed between posts, whose rear had
        // inflated far from any wall, had been told to raise its wall
        // contact)
        OStringStream stretch;
        // (a stretch that came with the divergence itself, a few steps
        // before it, is its symptom: a drag instability had been called a
        // blister; the failing step is steps_ + 1)
        const bool torn = tear_.since >= 0;
        const label tornSteps = steps_ + 1 - tear_.step;
        const bool slow = torn && tornSteps >= stretchSlowSteps;
        if (torn && !slow)
        {
            stretch
                << nl << "    " << cellLabel(tear_.cell).c_str() << " had a"
                << " membrane triangle at " << tear_.ratio << " times its rest"
                << " area at time " << tear_.time << " s, above "
                << stretchTorn << " times only from " << tornSteps
                << " step(s) before the stop (checked every "
                << statisticsInterval_ << "): the divergence's own stretch,"
                << " not its cause.";
        }
        else if (slow)
        {
            stretch
                << nl << "    " << cellLabel(tear_.cell).c_str() << " had a"
                << " membrane triangle at " << tear_.ratio << " times its rest"
                << " area at time " << tear_.time << " s (above "
                << stretchTorn << " times at every check from time "
                << tear_.since << " s, " << tornSteps << " steps before the"
                << " stop, first at " << tear_.where.c_str() << "): the"
                << " membrane tore locally before it diverged. ";
            if (tear_.atWall)
            {
                stretch
                    << "At a wall, a pinch: the wall contact held points"
                    << " while the flow drew their neighbours on (past a"
                    << " corner, into a slit)"
                    << (maxCrossings_ > 0 ? "; see the wall contact below." : ".");
            }
            else
            {
                stretch
                    << "Its local terms, stretching (ks) and localArea"
                    << " (kal), held its triangles too weakly for the forces"
                    << " on them (a red cell's membrane tears at a few per"
                    << " cent more area): raise kal, or take a law that keeps"
                    << " the area (RBCskalak's skalak); where the type holds"
                    << " its volume and total area firmly (kv, kag) as it is"
                    << " squeezed, lowering those relieves the pressure on"
                    << " them.";
            }
        }
        // Points that had entered walls before: the likeliest cause is the
        // wall contact, not the moduli (unless they entered only after a
        // tear away from the walls)
        OStringStream walls;
        if
        (
            maxCrossings_ > 0 && slow && !tear_.atWall
         && firstCrossingTime_ >= tear_.since
        )
        {
            walls
                << nl << "    Points of the cells entered walls only after"
                << " that stretch, from time " << firstCrossingTime_
                << " s, in " << crossingSteps_ << " step(s) (up to "
                << maxCrossings_ << " at once): the torn membrane's points,"
                << " likely its consequence, not its cause.";
        }
        else if (maxCrossings_ > 0)
        {
            walls
                << nl << "    Points of the cells had entered walls in "
                << crossingSteps_ << " step(s) of this run (up to "
                << maxCrossings_ << " at once): the wall contact is likely"
                << " too abrupt or too weak for this flow, and the flow"
                << " through the wall carried a point off. Raise the floor"
                << " of contact/walls in constant/cellProperties (the"
                << " fraction of the cutoff below which the force is capped:"
                << " the default 0.01 caps it at 10^4 times the strength, a"
                << " kick the explicit update cannot take; 0.1 in the pore"
                << " study), then its strength or cutoff; see the README on"
                << " the pore study.";
        }
        // Loads on few points tear them off sooner than the moduli fail
        OStringStream loads;
        for (const mb::Cell& c : system_->cells())
        {
            if (c.pointForce.empty()) continue;
            scalar top = 0;
            for (const mb::Vec3& f : c.pointForce) top = max(top, f.norm());
            if (!(top > 0)) continue;
            loads
                << nl << "    Cell " << c.id << " carries pointForces"
                << " (constant/cellProperties), up to " << top*forceToSI()
                << " N on a point, a slip of " << top/c.type->friction()
                << " lattice spacings per step against its friction alone:"
                << " a force on few points can tear them off; share it over"
                << " more points.";
        }
        FatalErrorInFunction
            << "at time " << runTime_.timeName() << ": " << e.what() << nl
            << "    (cells by id:" << names.str().c_str() << ")" << nl
            << "    The last written time, " << fluid_.lastWritten()
            << ", is kept." << nl
            << "    A point far outside or with a non-finite position:"
            << " the membrane diverged (moduli too stiff for its mass and"
            << " deltaT, or a drag coupling near its limit: the log's"
            << " 'drag stability' of the cell type), or a force or the flow"
            << " carried it out of the"
            << " domain (a cell leaving through the outlet needs the"
            << " outlet entry of constant/cellProperties)."
            << stretch.str().c_str() << walls.str().c_str()
            << loads.str().c_str()
            << exit(FatalError);
    }
    ++steps_;
    // Points inside walls: a warning when their number changes (not every
    // step while it stays), the totals at the end (finish)
    const label crossing = contact_.wallCrossings();
    if (crossing)
    {
        if (!crossingSteps_) firstCrossingTime_ = runTime_.value();
        ++crossingSteps_;
        maxCrossings_ = max(maxCrossings_, crossing);
    }
    if (crossing != lastCrossings_)
    {
        if (crossing)
        {
            // (a cell carried against the end of the domain, with no
            // outlet entry to remove it, had been told to raise its wall
            // contact)
            std::string where = " (raise the wall strength or cutoff)";
            if (!outletActive_ && mag(flowDirection_) > SMALL)
            {
                const vector d = flowDirection_/mag(flowDirection_);
                scalar lo, hi, front = -GREAT;
                fluid_.lattice().extentAlong(d, lo, hi);
                for (const mb::Cell& c : system_->cells())
                {
                    if (c.id != contact_.crossingCell()) continue;
                    for (const mb::Vec3& x : c.x) front = max(front, toSI(x) & d);
                }
                if (front > hi - 2*fluid_.lattice().dx())
                {
                    where =
                        ": the cell has reached the downstream end of the"
                        " domain, where without an outlet entry in"
                        " constant/cellProperties (outlet { direction;"
                        " position; }) it is not removed and stays against"
                        " the boundary";
                }
            }
            WarningInFunction
                << "time " << runTime_.timeName() << ": " << crossing
                << " point(s) inside walls, first in cell "
                << contact_.crossingCell() << where.c_str() << endl;
        }
        else
        {
            Info<< "Time " << runTime_.timeName() << ": no point inside walls"
                << endl;
        }
        lastCrossings_ = crossing;
    }
    for (auto it = forceUntil_.begin(); it != forceUntil_.end(); )
    {
        if (runTime_.value() < it->second - 0.5*runTime_.deltaTValue())
        {
            ++it;
            continue;
        }
        for (mb::Cell& c : system_->cells())
        {
            if (c.id != it->first) continue;
            c.cellForce.setZero();
            Info<< "Time " << runTime_.timeName() << ": force on cell "
                << c.id << " off" << endl;
        }
        it = forceUntil_.erase(it);
    }
    if (outletActive_) checkOutlet();
    if (steps_ % statisticsInterval_ == 0)
    {
        const label inside = checkPenetration();
        checkStretch();
        if (statistics_.valid()) writeStatistics();
        if (!passage_.empty()) samplePassage();
        if (system_->cells().size() > 1)
        {
            if (!contactStatistics_.valid())
            {
                const fileName dir =
                    runTime_.globalPath()/"postProcessing"/"cells"
                   /Time::timeName(runTime_.startTime().value());
                mkDir(dir);
                contactStatistics_.reset(new OFstream(dir/"contact.dat"));
                contactStatistics_().precision(8);
                contactStatistics_()
                    << "# time minSeparation(m, -1: beyond the cutoff)"
                    << " pointsInsideOtherCells" << nl;
            }
            const scalar d = contact_.minSeparation();
            contactStatistics_()
                << runTime_.value() << ' '
                << (d < 1e299 ? d*fluid_.lattice().dx() : -1) << ' '
                << inside << endl;
        }
    }
}


void Foam::lbmCells::readPassage
(
    const dictionary& pd,
    const std::map<word, std::pair<int, word>>& placed
)
{
    rbcFatal::onlyEntries
    (
        pd,
        {"cell", "cells", "gap", "blockedSpeed", "blockedTime", "stopAtOutcome"}
    );
    const bool several = pd.found("cells");
    severalPassage_ = several;
    if (several == pd.found("cell"))
    {
        FatalIOErrorInFunction(pd)
            << "passage needs either cell (the one cell followed) or cells"
            << " (a list of cells), not " << (several ? "both" : "neither")
            << exit(FatalIOError);
    }
    const wordList names =
        several ? pd.get<wordList>("cells") : wordList(1, pd.get<word>("cell"));
    if (names.empty())
    {
        FatalIOErrorInFunction(pd)
            << "cells lists no cell" << exit(FatalIOError);
    }
    for (const word& n : names)
    {
        const auto it = placed.find(n);
        if
        (
            it == placed.end() && restartState_.valid()
         && !restartState_().subDict("cells").found(n)
        )
        {
            Info<< "passage: cell " << n << " left the domain before the"
                << " restart time; not followed" << nl;
            continue;
        }
        if (it == placed.end())
        {
            FatalIOErrorInFunction(pd)
                << "cell " << n << " is not one of the cells placed in "
                << pd.name() << exit(FatalIOError);
        }
        passage_.emplace_back
        (
            new passageMonitor
            (
                pd, runTime_, flowDirection_, n, several, !fluid_.dryRun()
            )
        );
        passage_.back()->setCell(it->second.first, it->second.second);
        checkPassageGap(pd, *passage_.back());
        if
        (
            restartState_.valid()
         && restartState_().isDict("passage")
         && restartState_().subDict("passage").isDict(n)
        )
        {
            passage_.back()->readState
            (
                restartState_().subDict("passage").subDict(n)
            );
        }
    }
}


void Foam::lbmCells::checkPassageGap
(
    const dictionary& pd,
    const passageMonitor& m
) const
{
    // The gap within the domain, and beyond the followed cell's start (a
    // gap behind the cell had given "passed" at the first sample, with a
    // transit of 0 s; one beyond the domain never decides). A restart
    // takes the gap as it is: its cell may have gone through already
    const vector n = flowDirection_/mag(flowDirection_);
    scalar lo, hi;
    fluid_.lattice().extentAlong(n, lo, hi);
    if (!(m.gapStart() >= lo && m.gapEnd() <= hi))
    {
        FatalIOErrorInFunction(pd)
            << "gap (" << m.gapStart() << ' ' << m.gapEnd() << ") m lies"
            << " outside the domain along flowDirection " << n
            << ": allowed within (" << lo << ' ' << hi << ") m"
            << exit(FatalIOError);
    }
    checkPassageNarrowest(m, n);
    if (restartState_.valid()) return;
    for (const mb::Cell& c : system_->cells())
    {
        if (c.id != m.cellId()) continue;
        const scalar s = toSI(c.centroid()) & n;
        if (!(s < m.gapEnd()))
        {
            FatalIOErrorInFunction(pd)
                << "gap (" << m.gapStart() << ' ' << m.gapEnd() << ") m: cell "
                << m.cellName() << " starts beyond its end (centroid at " << s
                << " m along " << n << ") and would pass at once. Allowed: a"
                << " gap that ends beyond " << s << " m"
                << exit(FatalIOError);
        }
    }
}


void Foam::lbmCells::checkPassageNarrowest
(
    const passageMonitor& m,
    const vector& n
) const
{
    // The gap region against the lattice: the layers across the flow with
    // the fewest fluid nodes are the narrowest section. A region that ends
    // inside it (posts made 10 um long where the region stayed 6) had
    // declared cells passed while still squeezed between the posts, with
    // transit times of 6 of the 10 um; one that misses it entirely
    // follows the wrong place. Axis-aligned flows only
    const direction a = findMax(cmptMag(n));
    if (mag(n[a]) < 1 - 1e-9) return;
    const rbc::lbm::Lattice& L = fluid_.lattice().lattice();
    const std::array<int, 3>& N = L.n();
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    std::vector<label> A(N[a], 0);
    int g[3];
    for (g[a] = 0; g[a] < N[a]; ++g[a])
    {
        for (g[b] = 0; g[b] < N[b]; ++g[b])
        {
            for (g[c] = 0; g[c] < N[c]; ++g[c])
            {
                if (L.flag(g[0], g[1], g[2]) == rbc::lbm::FLUID) ++A[g[a]];
            }
        }
    }
    label lo = labelMax, hi = 0;
    for (const label x : A)
    {
        if (x > 0) lo = min(lo, x);
        hi = max(hi, x);
    }
    if (!(lo < hi)) return;     // no narrowing: nothing to compare
    const scalar dx = fluid_.lattice().dx();
    const scalar o = fluid_.lattice().origin()[a];
    // the region along +a (a flow along -a reverses it)
    const scalar s0 = n[a] > 0 ? m.gapStart() : -m.gapEnd();
    const scalar s1 = n[a] > 0 ? m.gapEnd() : -m.gapStart();
    bool inside = false;
    for (int i = 0; i < N[a]; )
    {
        if (A[i] != lo) { ++i; continue; }
        int j = i;
        while (j + 1 < N[a] && A[j + 1] == lo) ++j;
        // the run's faces, half a spacing beyond its first and last nodes
        const scalar r0 = o + (i - 0.5)*dx, r1 = o + (j + 0.5)*dx;
        i = j + 1;
        if (r1 <= s0 + 0.5*dx || r0 >= s1 - 0.5*dx) continue;    // apart
        inside = true;
        if (r0 < s0 - 0.5*dx || r1 > s1 + 0.5*dx)
        {
            WarningInFunction
                << "passage gap region of cell " << m.cellName().c_str()
                << ", " << m.gapStart() << " to " << m.gapEnd() << " m, ends"
                << " inside the narrowest section of the flow (the fewest"
                << " fluid nodes across it), " << r0
                << " to " << r1 << " m along " << vector::componentNames[a]
                << ": a cell counts as passed once its"
                << " centroid leaves the region, still in the section. Set"
                << " the passage entry's gap to the section" << endl;
        }
    }
    if (!inside)
    {
        WarningInFunction
            << "passage gap region of cell " << m.cellName().c_str() << ", "
            << m.gapStart() << " to " << m.gapEnd() << " m, holds none of the"
            << " narrowest section of the flow (the fewest fluid nodes across"
            << " it): the monitor follows another place than the narrowest"
            << endl;
    }
}


void Foam::lbmCells::samplePassage(const bool unsampledOnly)
{
    for (const auto& m : passage_)
    {
        if (unsampledOnly && m->sampledNow()) continue;
        const mb::Cell* found = nullptr;
        for (const mb::Cell& c : system_->cells())
        {
            if (c.id == m->cellId()) { found = &c; break; }
        }
        if (!found)
        {
            continue;   // (removed by the outlet: told then)
        }
        std::vector<point> pts;
        pts.reserve(found->size());
        for (const mb::Vec3& p : found->x) pts.push_back(toSI(p));
        const mb::Vec3 v = velocityToSI()*found->meanVelocity();
        m->sample(pts, toSI(found->centroid()), vector(v[0], v[1], v[2]));
    }
}


void Foam::lbmCells::checkStretch()
{
    // the cells' largest stretch now
    scalar top = 0;
    const mb::Cell* worst = nullptr;
    int worstTriangle = -1;
    for (const mb::Cell& c : system_->cells())
    {
        int t = -1;
        const scalar r = c.type->mesh().largestAreaRatio(c.x, t);
        if (t >= 0 && r > top)
        {
            top = r;
            worst = &c;
            worstTriangle = t;
        }
    }
    if (worst && top > maxStretch_)
    {
        maxStretch_ = top;
        stretchCell_ = worst->id;
        stretchTime_ = runTime_.value();
    }
    if (!(top > stretchTorn))
    {
        tear_ = tearState();
        return;
    }
    if (top > tear_.ratio)
    {
        tear_.ratio = top;
        tear_.time = runTime_.value();
    }
    if (tear_.since >= 0) return;
    // A tear begins: where on the cell, along the flow, and how far from
    // the walls: a blister away from them (the rear of a WBC squeezed
    // between posts, kag too firm), or a pinch at one (a red cell drawn
    // into a slit of two lattice spacings past its corner)
    const mb::Cell& c = *worst;
    const mb::Triangle& T = c.type->mesh().triangles()[worstTriangle];
    const mb::Vec3 X = (c.x[T[0]] + c.x[T[1]] + c.x[T[2]])/3;
    const point at = toSI(X);
    const scalar dx = fluid_.lattice().dx();
    OStringStream where;
    where << at << " m";
    if (mag(flowDirection_) > SMALL)
    {
        const scalar s =
            (at - toSI(c.centroid())) & (flowDirection_/mag(flowDirection_));
        where
            << ", " << mag(s) << " m " << (s < 0 ? "behind" : "ahead of")
            << " its centroid along the flow";
    }
    bool atWall = false;
    if (walls_)
    {
        mb::Vec3 g;
        const scalar d = walls_->at(X, g);
        atWall = d < 1;
        if (!(d > 0))
        {
            where << ", inside a wall";
        }
        else if (d < walls_->range())
        {
            where << ", " << d*dx << " m from a wall";
        }
        else
        {
            where << ", more than " << walls_->range()*dx << " m from any wall";
        }
    }
    tear_.since = runTime_.value();
    tear_.step = steps_;
    tear_.cell = c.id;
    tear_.where = where.str();
    tear_.atWall = atWall;
}


void Foam::lbmCells::finish()
{
    if (crossingSteps_)
    {
        Info<< "Points inside walls in " << crossingSteps_ << " of " << steps_
            << " steps, at most " << maxCrossings_ << " at once" << endl;
    }
    if (maxStretch_ > 0)
    {
        Info<< "Largest membrane stretch: a triangle at " << maxStretch_
            << " times its rest area (" << cellLabel(stretchCell_).c_str()
            << ", time " << stretchTime_ << " s)" << endl;
    }
    // the final state sampled too where the run ended between samples (or
    // before the first): the outcome and its reason are the end's
    bool unsampled = false;
    for (const auto& m : passage_)
    {
        unsampled = unsampled || !m->sampledNow();
    }
    if (unsampled) samplePassage(true);
    for (const auto& m : passage_) m->finish();
    if (!severalPassage_) return;
    // The table of all outcomes, beside the cells' folders
    const fileName dir =
        runTime_.globalPath()/"postProcessing"/"passage"
       /Time::timeName(runTime_.startTime().value());
    OFstream os(dir/"outcomes.dat");
    os.precision(6);
    os  << "# cell type outcome time(s) transitTime(s, -1: none)"
        << " maxElongation" << nl;
    Info<< "Passage outcomes:" << nl;
    for (const auto& m : passage_)
    {
        os  << m->cellName() << ' ' << m->typeName() << ' '
            << passageMonitor::name(m->outcome()) << ' ' << m->outcomeTime()
            << ' ' << m->transitTime() << ' ' << m->maxElongation() << nl;
        Info<< "    " << m->cellName() << " (" << m->typeName() << "): "
            << passageMonitor::name(m->outcome()) << nl;
    }
    Info<< "Written " << os.name() << endl;
}


void Foam::lbmCells::step()
{
    spreadForces();
    fluid_.evolve();
    advance();
}


void Foam::lbmCells::write()
{
    // the state to restart from, at every write time after the start
    if (writeState_ && runTime_.value() > runTime_.startTime().value())
    {
        writeState();
    }
    // Once cells have been written (in this run or in the one restarted
    // from), every write time gets its file, empty when no cell is left:
    // the series had ended at the last time with a cell, and ParaView
    // kept showing a cell removed at the outlet as parked there
    if
    (
        empty() && !writer_
     && !(system_ && isFile(runTime_.path()/"membranes.pvd"))
    )
    {
        return;
    }
    if (!writer_)
    {
        writer_.reset(new membraneVtkWriter(runTime_.path(), runTime_.startTime().value()));
    }
    // (the start time's file named as its directory: with timeFormat
    // fixed, timeName() is 0.00000 where the case's directory is 0)
    word timeName = runTime_.timeName();
    if (!isDir(runTime_.path()/timeName))
    {
        for (const instant& t : runTime_.times())
        {
            if (t.equal(runTime_.value())) timeName = t.name();
        }
    }
    // (a restart had rewritten its start time's file, with the forces
    // recomputed from the restored fluid where the run before had written
    // those of its own step; OpenFOAM leaves that time's directory alone)
    const bool restartStart =
        restartState_.valid()
     && runTime_.timeIndex() == runTime_.startTimeIndex();
    const fileName f = writer_->write
    (
        runTime_.controlDict().getOrDefault<label>("purgeWrite", 0),
        restartStart, timeName, system_->cells(), typeNames_,
        fluid_.lattice().origin(), fluid_.lattice().dx(),
        velocityToSI(), forceToSI()
    );
    Info<< "Writing membranes to " << f << endl;
}


void Foam::lbmCells::writeStatistics()
{
    if (!statistics_.valid()) return;
    const vector e1 = flowDirection_;
    vector e2 = (mag(e1 ^ vector(0, 0, 1)) > 0.1)
        ? vector(0, 0, 1) ^ e1 : vector(0, 1, 0) ^ e1;
    e2 /= mag(e2);
    const vector e3 = e1 ^ e2;
    const scalar dx = fluid_.lattice().dx();
    OFstream& os = statistics_();
    for (const mb::Cell& c : system_->cells())
    {
        scalar lo[3] = {GREAT, GREAT, GREAT}, hi[3] = {-GREAT, -GREAT, -GREAT};
        for (const mb::Vec3& p : c.x)
        {
            const vector v(p[0], p[1], p[2]);
            const scalar s[3] = {v & e1, v & e2, v & e3};
            for (int a = 0; a < 3; ++a)
            {
                lo[a] = min(lo[a], s[a]);
                hi[a] = max(hi[a], s[a]);
            }
        }
        const point cen = toSI(c.centroid());
        const mb::Vec3 v = velocityToSI()*c.meanVelocity();
        os  << runTime_.value() << ' ' << c.id << ' ' << c.type->name().c_str() << ' '
            << cen.x() << ' ' << cen.y() << ' ' << cen.z() << ' '
            << v[0] << ' ' << v[1] << ' ' << v[2] << ' '
            << c.volume()*dx*dx*dx << ' ' << c.surface()*dx*dx << ' '
            << (hi[0] - lo[0])*dx << ' ' << (hi[1] - lo[1])*dx << ' '
            << (hi[2] - lo[2])*dx << nl;
    }
    os.flush();
}


Foam::point Foam::lbmCells::toSI(const mb::Vec3& x) const
{
    return fluid_.lattice().origin() + fluid_.lattice().dx()*vector(x[0], x[1], x[2]);
}


rbc::membrane::Vec3 Foam::lbmCells::toLattice(const point& p) const
{
    const vector d = (p - fluid_.lattice().origin())/fluid_.lattice().dx();
    return mb::Vec3(d.x(), d.y(), d.z());
}


Foam::scalar Foam::lbmCells::forceToSI() const
{
    return fluid_.units().forceToSI(vector(1, 0, 0), fluid_.rho()).x();
}
