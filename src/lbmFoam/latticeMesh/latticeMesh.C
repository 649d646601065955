#include "latticeMesh.H"
#include "cyclicPolyPatch.H"
#include "emptyPolyPatch.H"
#include "meshSearch.H"
#include "indexedOctree.H"
#include "treeDataFace.H"

#include <chrono>
#include <stdexcept>
#include <unistd.h>

// * * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * //

bool Foam::latticeMesh::checkUniform(word& why)
{
    const pointField& pts = mesh_.points();
    const labelListList& cellPts = mesh_.cellPoints();
    const scalar tol = 1e-6;

    dx_ = -1;
    forAll(cellPts, celli)
    {
        const labelList& cp = cellPts[celli];
        if (cp.size() != 8)
        {
            why = "cell " + Foam::name(celli) + " is not a hexahedron";
            return false;
        }
        boundBox bb(pts, cp, false);
        const vector s = bb.span();
        if (dx_ < 0) dx_ = s.x();
        if
        (
            mag(s.x() - dx_) > tol*dx_
         || mag(s.y() - dx_) > tol*dx_
         || mag(s.z() - dx_) > tol*dx_
         || mag(mesh_.V()[celli] - pow3(dx_)) > 1e-4*pow3(dx_)
        )
        {
            // (the side alone had read as the cell's size: a rotated
            // mesh's cell is a cube whose box is wider)
            const scalar V = mesh_.V()[celli];
            const bool boxed = mag(V - s.x()*s.y()*s.z()) <= 1e-4*V;
            why =
                "cell " + Foam::name(celli) + " is not an axis-aligned cube"
                " of side " + Foam::name(dx_) + " m (the x extent of cell 0):"
                " its bounding box spans (" + Foam::name(s.x()) + ' '
              + Foam::name(s.y()) + ' ' + Foam::name(s.z()) + ") m and its"
                " volume is " + Foam::name(V) + " m3"
              + (boxed ? "" : " (its box's is larger: a cell rotated or"
                " skewed against the axes)");
            return false;
        }
    }
    return dx_ > 0;
}


namespace
{

// A word entry that must be one of the allowed (the first is the default)
Foam::word choice
(
    const Foam::dictionary& dict,
    const Foam::word& key,
    const Foam::wordList& allowed,
    const char* what
)
{
    using namespace Foam;
    const word w = dict.getOrDefault<word>(key, allowed[0]);
    if (!allowed.found(w))
    {
        FatalIOErrorInFunction(dict)
            << key << " '" << w << "' unknown: " << what << exit(FatalIOError);
    }
    return w;
}

} // End anonymous namespace


rbc::lbm::Storage Foam::latticeMesh::storage(const dictionary& dict) const
{
    return rbc::lbm::storageFromName
    (
        choice
        (
            dict, "storage", {"double", "single"},
            "the populations are stored in 'double' (default) or 'single'"
            " (half the memory and bandwidth, arithmetic in double)."
        )
    );
}


void Foam::latticeMesh::setArithmetic(const dictionary& dict)
{
    const word a = choice
    (
        dict, "arithmetic", {"double", "single"},
        "the collision computes in 'double' (default) or 'single' (with"
        " storage single and scheme AA: about twice as fast, at a larger"
        " rounding error than single storage's alone)."
    );
    try
    {
        lattice_->setArithmetic(rbc::lbm::arithmeticFromName(a));
    }
    catch (const std::invalid_argument&)
    {
        FatalIOErrorInFunction(dict)
            << "arithmetic '" << a << "' needs storage single and scheme AA"
            << " (here storage "
            << (lattice_->storage() == rbc::lbm::Storage::Single ? "single" : "double")
            << ", scheme "
            << (lattice_->scheme() == rbc::lbm::Scheme::AA ? "AA" : "AB")
            << "): set both, or arithmetic double" << exit(FatalIOError);
    }
}


rbc::lbm::Scheme Foam::latticeMesh::scheme(const dictionary& dict) const
{
    return rbc::lbm::schemeFromName
    (
        choice
        (
            dict, "scheme", {"AA", "AB"},
            "the populations propagate by 'AA' (one copy updated in place,"
            " half the memory; default) or 'AB' (two copies)."
        )
    );
}


std::array<bool, 3> Foam::latticeMesh::periodicDirections
(
    const dictionary& dict
) const
{
    std::array<bool, 3> periodic{false, false, false};
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    forAll(pbm, patchi)
    {
        const polyPatch& pp = pbm[patchi];
        if (isA<emptyPolyPatch>(pp))
        {
            FatalErrorInFunction
                << "Patch '" << pp.name() << "' of " << pbm.objectPath()
                << " is of type empty: 2-D cases are not supported by the"
                << " D3Q19 lattice." << nl
                << "    Make the case 3-D (a few cells deep, cyclic in that"
                << " direction; the patch type in system/blockMeshDict)."
                << exit(FatalError);
        }
        if (isA<cyclicPolyPatch>(pp) && pp.size())
        {
            const vector nf = pp.faceAreas()[0]/mag(pp.faceAreas()[0]);
            const direction a = findMax(cmptMag(nf));
            if (mag(nf[a]) < 1 - 1e-6)
            {
                FatalIOErrorInFunction(dict)
                    << "Cyclic patch '" << pp.name() << "' is not normal to"
                    << " a coordinate axis (normal " << nf << ")."
                    << exit(FatalIOError);
            }
            checkCyclic(refCast<const cyclicPolyPatch>(pp), a);
            periodic[a] = true;
        }
    }
    checkPeriodicFaces(periodic);
    return periodic;
}


void Foam::latticeMesh::checkCyclic
(
    const cyclicPolyPatch& pp,
    const direction a
) const
{
    // The lattice is periodic by translation across the whole bounding box
    // along a: a rotational pair, or one between other planes than the
    // box's two faces, would be read as that (walls between ignored)
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    const boundBox bb(mesh_.points(), false);
    const scalar tol = 1e-6*bb.mag();
    const char* axis[] = {"x", "y", "z"};
    if (pp.transform() == coupledPolyPatch::ROTATIONAL || !pp.parallel())
    {
        FatalErrorInFunction
            << "Cyclic patch '" << pp.name() << "' of " << pbm.objectPath()
            << " is rotational: the lattice is periodic by translation"
            << " only, between the opposite faces of the mesh's bounding box."
            << nl << "    Use a translational cyclic pair on two opposite"
            << " faces (transform translational, or none)."
            << exit(FatalError);
    }
    const vectorField Sf(pp.faceAreas());
    const vectorField Cf(pp.faceCentres());
    forAll(Cf, facei)
    {
        const vector nf = Sf[facei]/mag(Sf[facei]);
        const scalar d = min(mag(Cf[facei][a] - bb.min()[a]), mag(Cf[facei][a] - bb.max()[a]));
        if (mag(nf[a]) < 1 - 1e-6 || d > 1e-6*bb.span()[a])
        {
            FatalErrorInFunction
                << "Cyclic patch '" << pp.name() << "' of " << pbm.objectPath()
                << ": face " << facei << " (centre " << Cf[facei]
                << ", normal " << nf << ") is not on the " << axis[a]
                << " = " << bb.min()[a] << " or " << axis[a] << " = "
                << bb.max()[a] << " m face of the mesh's bounding box."
                << nl << "    The lattice is periodic between those two"
                << " faces only: a cyclic pair must lie on them."
                << exit(FatalError);
        }
    }
    for (const vector& sep : pp.separation())
    {
        if (mag(mag(sep[a]) - bb.span()[a]) > tol || mag(sep) - mag(sep[a]) > tol)
        {
            FatalErrorInFunction
                << "Cyclic patch '" << pp.name() << "' of " << pbm.objectPath()
                << " is separated from its neighbour by " << sep
                << " m, not by the mesh's span " << bb.span()[a]
                << " m along " << axis[a] << ": the lattice is periodic by"
                << " that span only." << exit(FatalError);
        }
    }
}


void Foam::latticeMesh::checkPeriodicFaces
(
    const std::array<bool, 3>& periodic
) const
{
    // A periodic axis wraps the whole face of the bounding box: a wall (or
    // any other patch) on that face would be ignored
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    const boundBox bb(mesh_.points(), false);
    const char* axis[] = {"x", "y", "z"};
    forAll(pbm, patchi)
    {
        const polyPatch& pp = pbm[patchi];
        if (isA<cyclicPolyPatch>(pp) || pp.empty()) continue;
        const vectorField Sf(pp.faceAreas());
        const vectorField Cf(pp.faceCentres());
        forAll(Cf, facei)
        {
            const vector nf = Sf[facei]/mag(Sf[facei]);
            for (direction a = 0; a < 3; ++a)
            {
                if (!periodic[a] || mag(nf[a]) < 1 - 1e-6) continue;
                const scalar d = min(mag(Cf[facei][a] - bb.min()[a]), mag(Cf[facei][a] - bb.max()[a]));
                if (d > 1e-6*bb.span()[a]) continue;
                FatalErrorInFunction
                    << "Patch '" << pp.name() << "' of " << pbm.objectPath()
                    << " has face " << facei << " (centre " << Cf[facei]
                    << ") on the " << axis[a] << " = "
                    << (mag(Cf[facei][a] - bb.min()[a]) <= d ? bb.min()[a] : bb.max()[a])
                    << " m face of the mesh's bounding box, along which the"
                    << " cyclic patches make the lattice periodic." << nl
                    << "    The lattice is periodic across that whole face:"
                    << " make all of it cyclic, or none (a cyclic pair that"
                    << " covers part of a face is not supported)."
                    << exit(FatalError);
            }
        }
    }
}


void Foam::latticeMesh::buildFromCells(const dictionary& dict)
{
    const boundBox bb(mesh_.points(), false);
    origin_ = bb.min() + 0.5*dx_*vector::one;
    for (direction a = 0; a < 3; ++a)
    {
        n_[a] = label(std::round(bb.span()[a]/dx_));
    }
    const std::array<bool, 3> periodic = periodicDirections(dict);
    lattice_.reset
    (
        new rbc::lbm::Lattice
        (
            {int(n_.x()), int(n_.y()), int(n_.z())}, periodic, storage(dict),
            scheme(dict)
        )
    );
    setArithmetic(dict);

    // Fluid nodes: the cells
    const vectorField& C = mesh_.C().primitiveField();
    forAll(C, celli)
    {
        const vector r = (C[celli] - origin_)/dx_;
        Vector<label> g;
        for (direction a = 0; a < 3; ++a)
        {
            g[a] = label(std::round(r[a]));
        }
        cellNode_[celli] = g;
        lattice_->setFlag(g.x(), g.y(), g.z(), rbc::lbm::FLUID);
    }

    // Ghost node across each boundary face
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    forAll(pbm, patchi)
    {
        const polyPatch& pp = pbm[patchi];
        if (isA<cyclicPolyPatch>(pp)) continue;

        List<Vector<label>>& ghosts = faceGhost_[patchi];
        ghosts.setSize(pp.size());
        ghostFace_[patchi] = identity(pp.size());
        const labelUList& owner = pp.faceCells();
        const vectorField Sf(pp.faceAreas());   // a copy: faceAreas() is a temporary
        forAll(pp, facei)
        {
            const vector nf = Sf[facei]/mag(Sf[facei]);
            const direction a = findMax(cmptMag(nf));
            Vector<label> g = cellNode_[owner[facei]];
            g[a] += (nf[a] > 0 ? 1 : -1);
            if
            (
                lattice_->flag(g.x(), g.y(), g.z()) == rbc::lbm::FLUID
             && !periodic[a]
            )
            {
                FatalIOErrorInFunction(dict)
                    << "Face " << facei << " of patch '" << pp.name()
                    << "' lies between two cells (a baffle); baffles are not"
                    << " supported." << exit(FatalIOError);
            }
            ghosts[facei] = g;
        }
    }
}


void Foam::latticeMesh::checkNarrowGaps
(
    const dictionary& dict,
    const meshSearch& ms
) const
{
    using namespace rbc::lbm;
    // A fluid node with solid on both sides along an axis is a passage one
    // node wide, which halfway bounce-back makes dx wide: measure the
    // mesh's width there (boundary faces hit along the axis). A node that
    // also has, along another axis, on one side only, one of the two
    // walls that pinch it sits in the wedge of a corner (a duct not
    // aligned with the axes), which narrows to nothing whatever the
    // spacing: its staircase is the lattice's wall, not a closed passage,
    // and it is counted apart (a duct rotated by 30 degrees had been
    // refused at every spacing down to a quarter of its walls' resolution)
    scalar worst = GREAT;
    point where(Zero);
    direction axis = 0;
    label nNarrow = 0, nCorner = 0;
    const auto solid = [&](Vector<label> g, const direction b, const int s)
    {
        g[b] += s;
        return lattice_->flag(g.x(), g.y(), g.z()) != FLUID;
    };
    for (label k = 0; k < n_.z(); ++k)
    for (label j = 0; j < n_.y(); ++j)
    for (label i = 0; i < n_.x(); ++i)
    {
        if (lattice_->flag(i, j, k) != FLUID) continue;
        for (direction a = 0; a < 3; ++a)
        {
            if (lattice_->periodic()[a]) continue;
            Vector<label> m(i, j, k), p(i, j, k);
            m[a] -= 1;
            p[a] += 1;
            if (lattice_->flag(m.x(), m.y(), m.z()) == FLUID) continue;
            if (lattice_->flag(p.x(), p.y(), p.z()) == FLUID) continue;
            const point x = nodePosition(Vector<label>(i, j, k));
            vector e(Zero);
            e[a] = dx_;
            const pointIndexHit hp = ms.intersection(x, x + e);
            const pointIndexHit hm = ms.intersection(x, x - e);
            if (!hp.hit() || !hm.hit()) continue;
            const scalar w = mag(hp.hitPoint() - hm.hitPoint());
            if (!(w < (1 - 1e-6)*dx_)) continue;
            // (the wall beside it must be one of the two that pinch it,
            // the same plane: a floor under a narrow gap is not, and a
            // gap in a channel two nodes deep had passed as corners)
            const vectorField& Sf = mesh_.faceAreas();
            const auto samePlane = [&](const pointIndexHit& h, const pointIndexHit& w)
            {
                const vector n = Sf[w.index()]/mag(Sf[w.index()]);
                const vector m = Sf[h.index()]/mag(Sf[h.index()]);
                return mag(n & m) > 0.99
                    && mag((h.hitPoint() - w.hitPoint()) & n) < 0.05*dx_;
            };
            bool corner = false;
            for (direction b = 0; b < 3 && !corner; ++b)
            {
                const Vector<label> g(i, j, k);
                if (b == a || lattice_->periodic()[b]) continue;
                const bool lo = solid(g, b, -1), hi = solid(g, b, 1);
                if (lo == hi) continue;
                vector eb(Zero);
                eb[b] = hi ? dx_ : -dx_;
                const pointIndexHit hb = ms.intersection(x, x + eb);
                corner = hb.hit() && (samePlane(hb, hp) || samePlane(hb, hm));
            }
            if (corner)
            {
                ++nCorner;
                continue;
            }
            ++nNarrow;
            if (w < worst) { worst = w; where = x; axis = a; }
        }
    }
    if (nCorner)
    {
        Info<< "    " << nCorner << " fluid node(s) in corners of two walls"
            << " narrower than latticeSpacing along an axis: the lattice's"
            << " staircase wall there" << nl;
    }
    if (nNarrow)
    {
        FatalIOErrorInFunction(dict)
            << nNarrow << " lattice node(s) lie in gaps of the mesh narrower"
            << " than latticeSpacing " << dx_ << " m; the narrowest is "
            << worst << " m wide along " << "xyz"[axis] << " at " << where
            << " m. The lattice would make it " << dx_ << " m wide." << nl
            << "    Allowed: latticeSpacing at most the narrowest gap ("
            << worst << " m), better a few nodes across it, in"
            << " constant/lbmProperties." << exit(FatalIOError);
    }
}


void Foam::latticeMesh::buildByVoxelising(const dictionary& dict)
{
    using namespace rbc::lbm;
    const boundBox bb(mesh_.points(), false);
    // (a spacing in um typed as m had been refused as wider than "the
    // narrowest gap, 0 m"; a slab one spacing thick, one node across, is
    // a lattice)
    if (!(dx_ <= 2*cmptMin(bb.span())))
    {
        FatalIOErrorInFunction(dict)
            << "latticeSpacing " << dx_ << " m is larger than the mesh,"
            << " whose bounding box spans " << bb.span() << " m. Allowed:"
            << " latticeSpacing at most " << 2*cmptMin(bb.span()) << " m"
            << " (one node across the thinnest direction), better a few"
            << " nodes across the narrowest gap (m, not um)"
            << exit(FatalIOError);
    }
    // The lattice must fit the memory (a spacing typed a thousand times
    // too fine had ended in a bare "new cannot satisfy memory request"):
    // populations, flags, the cells' force density and the cell of each
    // node (nodeCell_), the node state written at each write time (4
    // doubles a node, formed in a buffer) and on a restart the one read
    // that lbmFluid keeps (4 more), against the machine's physical memory
    {
        double nodes = 1;
        for (direction a = 0; a < 3; ++a)
        {
            nodes *= std::max(1.0, std::round(bb.span()[a]/dx_) + 2);
        }
        const Time& t = mesh_.time();
        const bool nodeState =
            isFile(t.path()/t.timeName()/"uniform"/"latticeState");
        const double bytesPerNode =
            19*(storage(dict) == Storage::Single ? 4 : 8)
           *(scheme(dict) == Scheme::AB ? 2 : 1) + 3 + 24 + sizeof(label)
          + 4*sizeof(scalar) + (nodeState ? 4*sizeof(scalar) : 0);
        const double need = nodes*bytesPerNode;
        const double have =
            double(::sysconf(_SC_PHYS_PAGES))*double(::sysconf(_SC_PAGESIZE));
        if (have > 0 && need > 0.9*have)
        {
            FatalIOErrorInFunction(dict)
                << "latticeSpacing " << dx_ << " m makes about " << nodes
                << " lattice nodes over the mesh's " << bb.span() << " m,"
                << " some " << need/1e9 << " GB (" << bytesPerNode
                << " bytes a node with this scheme and storage"
                << ", the written node state"
                << (nodeState ? " and the restart's" : "") << " included"
                << "), more than"
                << " this machine's " << have/1e9 << " GB of memory." << nl
                << "    Allowed: latticeSpacing >= "
                << dx_*std::cbrt(need/(0.9*have)) << " m, for 90% of the"
                << " memory." << exit(FatalIOError);
        }
    }
    for (direction a = 0; a < 3; ++a)
    {
        n_[a] = max(label(1), label(std::round(bb.span()[a]/dx_)));
    }
    // Centred: a span that is a multiple of dx puts faces halfway
    origin_ = bb.min() + 0.5*(bb.span() - dx_*vector(n_.x() - 1, n_.y() - 1, n_.z() - 1));

    const std::array<bool, 3> periodic = periodicDirections(dict);
    // A periodic direction's period is n dx: where the span is not a
    // multiple of the spacing, the period changes (it had, silently). The
    // advice is a spacing near dx that every periodic span is a multiple
    // of (the spacing is shared by the axes), if there is one
    {
        const auto fits = [&](const scalar h, const direction a)
        {
            const scalar L = bb.span()[a];
            return mag(std::round(L/h)*h - L) <= 1e-6*L;
        };
        OStringStream changed;
        scalar best = -1;
        for (direction a = 0; a < 3; ++a)
        {
            if (!periodic[a]) continue;
            const scalar L = bb.span()[a];
            if (!fits(dx_, a))
            {
                changed << ' ' << "xyz"[a] << ": " << n_[a] << " spacings, "
                    << n_[a]*dx_ << " m for " << L << " m ("
                    << 100*(n_[a]*dx_ - L)/L << "%)";
            }
            for (label m = max(label(1), n_[a] - 3); m <= n_[a] + 3; ++m)
            {
                const scalar h = L/m;
                bool all = true;
                for (direction b = 0; b < 3; ++b)
                {
                    all = all && (!periodic[b] || fits(h, b));
                }
                if (all && (best < 0 || mag(h - dx_) < mag(best - dx_))) best = h;
            }
        }
        if (!changed.str().empty())
        {
            OStringStream advice;
            if (best > 0)
            {
                advice << "latticeSpacing " << best << " m keeps every period";
            }
            else
            {
                advice << "no spacing within 3 nodes of it keeps every"
                    << " period: make the periodic spans multiples of one"
                    << " spacing";
            }
            WarningInFunction
                << "latticeSpacing " << dx_ << " m changes the period of the"
                << " mesh's cyclic patches along" << changed.str().c_str()
                << ". " << advice.str().c_str() << " (constant/lbmProperties)"
                << endl;
        }
    }

    lattice_.reset
    (
        new Lattice
        (
            {int(n_.x()), int(n_.y()), int(n_.z())}, periodic, storage(dict),
            scheme(dict)
        )
    );
    setArithmetic(dict);

    meshSearch ms(mesh_);
    label nFluid = 0;
    // (kept: the fields are set on every node from the cell holding it)
    nodeCell_.setSize(n_.x()*n_.y()*n_.z(), -1);
    // (progress every 10 s: a spacing typed too fine had sat silent for
    // minutes)
    const auto start = std::chrono::steady_clock::now();
    auto lastReport = start;
    for (label k = 0; k < n_.z(); ++k)
    {
        const auto now = std::chrono::steady_clock::now();
        if (k && std::chrono::duration<double>(now - lastReport).count() > 10)
        {
            const double s = std::chrono::duration<double>(now - start).count();
            Info<< "    voxelising: plane " << k << " of " << n_.z() << ", "
                << label(s) << " s, ETA " << label(s*(n_.z() - k)/k) << " s"
                << endl;
            lastReport = now;
        }
        for (label j = 0; j < n_.y(); ++j)
        for (label i = 0; i < n_.x(); ++i)
        {
            const label c = ms.findCell(nodePosition(Vector<label>(i, j, k)));
            if (c >= 0)
            {
                lattice_->setFlag(i, j, k, FLUID);
                nodeCell_[i + n_.x()*(j + n_.y()*k)] = c;
                ++nFluid;
            }
        }
    }
    nNodeCells_ = nFluid;
    if (nFluid == 0)
    {
        FatalIOErrorInFunction(dict)
            << "latticeSpacing " << dx_ << " m leaves no lattice node inside"
            << " the mesh (bounding box " << bb << ")" << exit(FatalIOError);
    }

    // Each cell from its nearest fluid node; a cell without a fluid node
    // around it lies in a passage the lattice does not resolve
    const vectorField& C = mesh_.C().primitiveField();
    label nUnresolved = 0, firstUnresolved = -1;
    forAll(C, celli)
    {
        const vector r = (C[celli] - origin_)/dx_;
        Vector<label> g;
        for (direction a = 0; a < 3; ++a)
        {
            g[a] = min(max(label(std::round(r[a])), label(0)), n_[a] - 1);
        }
        if (lattice_->flag(g.x(), g.y(), g.z()) != FLUID)
        {
            scalar best = GREAT;
            Vector<label> gb = g;
            for (int q = 1; q < D3Q19::Q; ++q)
            {
                const Vector<label> h
                    (g.x() + D3Q19::cx[q], g.y() + D3Q19::cy[q], g.z() + D3Q19::cz[q]);
                if (lattice_->flag(h.x(), h.y(), h.z()) != FLUID) continue;
                const scalar d = magSqr(nodePosition(h) - C[celli]);
                if (d < best) { best = d; gb = h; }
            }
            if (best == GREAT)
            {
                ++nUnresolved;
                if (firstUnresolved < 0) firstUnresolved = celli;
            }
            g = gb;
        }
        cellNode_[celli] = g;
    }
    if (nUnresolved)
    {
        FatalIOErrorInFunction(dict)
            << nUnresolved << " mesh cell(s), the first at "
            << C[firstUnresolved] << " m, have no fluid lattice node within"
            << " one latticeSpacing (" << dx_ << " m): a gap or channel of"
            << " the mesh is narrower than the lattice spacing and the"
            << " lattice closes it." << nl
            << "    Allowed: latticeSpacing below the narrowest gap; halve"
            << " latticeSpacing in constant/lbmProperties or widen the gap."
            << exit(FatalIOError);
    }
    checkNarrowGaps(dict, ms);

    // Solid nodes next to fluid: patch of the nearest boundary face
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    List<DynamicList<Vector<label>>> ghosts(pbm.size());
    List<DynamicList<label>> faces(pbm.size());
    std::vector<bool> done(lattice_->blocks()[0].nNodes(), false);
    for (label k = 0; k < n_.z(); ++k)
    for (label j = 0; j < n_.y(); ++j)
    for (label i = 0; i < n_.x(); ++i)
    {
        if (lattice_->flag(i, j, k) != FLUID) continue;
        for (int q = 1; q < D3Q19::Q; ++q)
        {
            const Vector<label> y
                (i + D3Q19::cx[q], j + D3Q19::cy[q], k + D3Q19::cz[q]);
            bool periodicImage = false;
            for (direction a = 0; a < 3; ++a)
            {
                periodicImage =
                    periodicImage
                 || (periodic[a] && (y[a] < 0 || y[a] >= n_[a]));
            }
            if (periodicImage) continue;
            if (lattice_->flag(y.x(), y.y(), y.z()) == FLUID) continue;
            const std::size_t idx = nodeIndex(y);
            if (done[idx]) continue;
            done[idx] = true;
            const label f = nearestBoundaryFace(ms, nodePosition(y));
            const label patchi = pbm.whichPatch(f);
            if (patchi < 0 || isA<cyclicPolyPatch>(pbm[patchi])) continue;
            ghosts[patchi].append(y);
            faces[patchi].append(f - pbm[patchi].start());
        }
    }
    forAll(pbm, patchi)
    {
        faceGhost_[patchi].transfer(ghosts[patchi]);
        ghostFace_[patchi].transfer(faces[patchi]);
    }
}


Foam::label Foam::latticeMesh::nearestBoundaryFace
(
    const meshSearch& ms,
    const point& x
) const
{
    // The nearest boundary face, ties broken by the lower patch index: a
    // ghost node below a post's foot is as near the post's side as the
    // floor beside it (both faces meet at the foot's edge), and the
    // octree's own choice differed between mirror-image nodes (on the
    // micropost the force on the post had F_y = -F_z exactly, 4e-4 of
    // F_x, where both vanish by symmetry)
    const label f0 = ms.findNearestBoundaryFace(x);
    if (f0 < 0) return f0;
    const faceList& F = mesh_.faces();
    const pointField& P = mesh_.points();
    const scalar d0 = F[f0].nearestPoint(x, P).distance();
    const scalar tol = 1e-9*dx_;
    const indexedOctree<treeDataFace>& tree = ms.boundaryTree();
    const vector r((d0 + tol)*vector::one);
    const labelList near(tree.findBox(treeBoundBox(x - r, x + r)));
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    label best = f0, bestPatch = pbm.whichPatch(f0);
    for (const label s : near)
    {
        const label f = tree.shapes().faceLabels()[s];
        const label patchi = pbm.whichPatch(f);
        if (patchi >= bestPatch) continue;
        if (F[f].nearestPoint(x, P).distance() <= d0 + tol)
        {
            best = f;
            bestPatch = patchi;
        }
    }
    return best;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::latticeMesh::latticeMesh(const fvMesh& mesh, const dictionary& dict)
:
    mesh_(mesh),
    dx_(-1),
    origin_(Zero),
    n_(Zero),
    cellNode_(mesh.nCells()),
    voxelised_(false),
    faceGhost_(mesh.boundaryMesh().size()),
    ghostFace_(mesh.boundaryMesh().size())
{
    word why;
    const bool uniform = checkUniform(why);
    if (dict.found("latticeSpacing"))
    {
        dx_ = dimensionedScalar("latticeSpacing", dimLength, dict).value();
        if (!(dx_ > 0))
        {
            FatalIOErrorInFunction(dict)
                << "latticeSpacing " << dx_ << " m must be > 0"
                << exit(FatalIOError);
        }
        Info<< "Voxelising the mesh on latticeSpacing " << dx_ << " m"
            << (uniform ? " (the mesh is uniform: cells are not nodes)" : "")
            << nl;
        voxelised_ = true;
        buildByVoxelising(dict);
    }
    else if (uniform)
    {
        buildFromCells(dict);
    }
    else
    {
        FatalIOErrorInFunction(dict)
            << "The mesh is not a uniform hex mesh: " << why << nl
            << "    A uniform, axis-aligned blockMesh hex mesh is the lattice;"
            << " other meshes need the entry 'latticeSpacing' (m) in"
            << " constant/lbmProperties." << exit(FatalIOError);
    }

    const auto& periodic = lattice_->periodic();
    Info<< "Lattice: " << n_.x() << " x " << n_.y() << " x " << n_.z()
        << " nodes, spacing " << dx_ << " m, "
        << lattice_->nFluid() << " fluid";
    if (periodic[0] || periodic[1] || periodic[2])
    {
        Info<< ", periodic in";
        for (direction a = 0; a < 3; ++a)
        {
            if (periodic[a]) Info<< ' ' << "xyz"[a];
        }
    }
    Info<< nl;
}

// ************************************************************************* //
