#include "latticeMesh.H"
#include "cyclicPolyPatch.H"
#include "emptyPolyPatch.H"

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
            why =
                "cell " + Foam::name(celli) + " is not an axis-aligned cube"
                " of side " + Foam::name(dx_);
            return false;
        }
    }
    return dx_ > 0;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::latticeMesh::latticeMesh(const fvMesh& mesh, const dictionary& dict)
:
    mesh_(mesh),
    dx_(-1),
    origin_(Zero),
    n_(Zero),
    cellNode_(mesh.nCells()),
    faceGhost_(mesh.boundaryMesh().size())
{
    word why;
    if (!checkUniform(why))
    {
        if (dict.found("latticeSpacing"))
        {
            FatalIOErrorInFunction(dict)
                << "The mesh is not a uniform hex mesh (" << why << ")."
                << nl << "    Voxelising a general mesh on the given"
                << " latticeSpacing is not supported yet: use a uniform"
                << " blockMesh hex mesh whose cells are the lattice."
                << exit(FatalIOError);
        }
        FatalIOErrorInFunction(dict)
            << "The mesh is not a uniform hex mesh: " << why << nl
            << "    A uniform, axis-aligned blockMesh hex mesh is the lattice;"
            << " other meshes need the entry 'latticeSpacing' (m)."
            << exit(FatalIOError);
    }

    const boundBox bb(mesh.points(), false);
    origin_ = bb.min() + 0.5*dx_*vector::one;
    for (direction a = 0; a < 3; ++a)
    {
        n_[a] = label(std::round(bb.span()[a]/dx_));
    }

    // Periodic directions from cyclic patches
    std::array<bool, 3> periodic{false, false, false};
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();
    forAll(pbm, patchi)
    {
        const polyPatch& pp = pbm[patchi];
        if (isA<emptyPolyPatch>(pp))
        {
            FatalIOErrorInFunction(dict)
                << "Patch '" << pp.name() << "' is of type empty: 2-D cases"
                << " are not supported by the D3Q19 lattice." << nl
                << "    Make the case 3-D (a few cells deep, cyclic in that"
                << " direction)." << exit(FatalIOError);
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
            periodic[a] = true;
        }
    }

    lattice_.reset
    (
        new rbc::lbm::Lattice({int(n_.x()), int(n_.y()), int(n_.z())}, periodic)
    );

    // Fluid nodes: the cells
    const vectorField& C = mesh.C().primitiveField();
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
    forAll(pbm, patchi)
    {
        const polyPatch& pp = pbm[patchi];
        if (isA<cyclicPolyPatch>(pp)) continue;

        List<Vector<label>>& ghosts = faceGhost_[patchi];
        ghosts.setSize(pp.size());
        const labelUList& owner = pp.faceCells();
        const vectorField& Sf = pp.faceAreas();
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
