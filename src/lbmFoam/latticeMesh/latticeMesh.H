/*---------------------------------------------------------------------------*\
    rbcLbmFoam: OpenFOAM adapter

Class
    Foam::latticeMesh

Description
    The lattice of an fvMesh. A uniform, axis-aligned hex mesh (blockMesh)
    is the lattice itself: cell centres are nodes, boundary faces lie
    halfway between a node and a ghost node, so halfway bounce-back puts
    walls exactly on the mesh faces. Nodes of the bounding box that no cell
    covers (holes, posts cut out by blocks) are solid.

    Any other mesh (graded, unstructured, snappyHexMesh) is voxelised on
    the spacing given as latticeSpacing in constant/lbmProperties: nodes
    of a lattice centred in the bounding box are fluid where inside a mesh
    cell (meshSearch::findCell), each solid node next to fluid takes the
    patch of its nearest boundary face (walls are then staircases at the
    lattice resolution); lbmFluid writes each cell interpolated from the
    nodes around it. A gap of the mesh narrower than the spacing is fatal:
    either no fluid node lies near its cells (the lattice closes it) or
    it is one node wide while the mesh is thinner (the lattice widens it);
    nodes in the wedge of a corner of two walls are only counted in the
    log.

    Cyclic patch pairs on opposite faces of the bounding box make that
    direction periodic.

    For every other boundary face the ghost node across it is tagged with
    the patch index; lbmFluid turns patches into lattice conditions.

SourceFiles
    latticeMesh.C

\*---------------------------------------------------------------------------*/
#ifndef latticeMesh_H
#define latticeMesh_H

#include "fvMesh.H"
#include "boundBox.H"
#include "meshSearch.H"
#include "volFields.H"
#include "Lattice.H"

#include <memory>

namespace Foam
{

class cyclicPolyPatch;

class latticeMesh
{
    const fvMesh& mesh_;

    //- Lattice spacing (m)
    scalar dx_;

    //- Position of node (0 0 0) (m)
    point origin_;

    Vector<label> n_;

    //- Global node coordinates of each cell
    List<Vector<label>> cellNode_;

    //- Voxelised mesh: the cell holding each node (-1: none), nodes in
    //  the order i + n.x (j + n.y k), and the number of those nodes
    labelList nodeCell_;
    label nNodeCells_ = 0;

    std::unique_ptr<rbc::lbm::Lattice> lattice_;

    //- Nodes are not cell centres (the mesh was voxelised)
    bool voxelised_;

    //- Ghost nodes of each patch, and the patch face each belongs to
    List<List<Vector<label>>> faceGhost_;
    List<labelList> ghostFace_;

    //- The boundary face nearest x, of the lowest patch index where
    //  faces of several patches are as near
    label nearestBoundaryFace(const meshSearch& ms, const point& x) const;

    //- Is the mesh a uniform hex mesh of spacing dx; sets dx_
    bool checkUniform(word& why);

    //- Population storage from the dictionary's 'storage' entry
    rbc::lbm::Storage storage(const dictionary& dict) const;

    //- Propagation scheme from the dictionary's 'scheme' entry
    rbc::lbm::Scheme scheme(const dictionary& dict) const;

    //- The new lattice's arithmetic from the dictionary's 'arithmetic'
    //  entry (fatal unless storage single and scheme AA where single)
    void setArithmetic(const dictionary& dict);

    //- Periodic directions from cyclic patches
    std::array<bool, 3> periodicDirections(const dictionary& dict) const;

    //- A cyclic patch normal to axis a: translational, on the bounding
    //  box's faces, separated by its span (fatal otherwise)
    void checkCyclic(const cyclicPolyPatch& pp, const direction a) const;

    //- No other patch on a face of the bounding box that a periodic axis
    //  wraps (fatal otherwise)
    void checkPeriodicFaces(const std::array<bool, 3>& periodic) const;

    //- Uniform hex mesh: cells are nodes, faces lie halfway
    void buildFromCells(const dictionary& dict);

    //- Any mesh: nodes on the spacing dx_, fluid inside a cell, each solid
    //  node next to fluid tagged with the patch of its nearest boundary face
    void buildByVoxelising(const dictionary& dict);

    //- Fatal error where a passage one node wide is narrower in the mesh
    //  than the lattice spacing
    void checkNarrowGaps(const dictionary& dict, const meshSearch& ms) const;

public:

    //- Build from a mesh; dict is constant/lbmProperties for messages
    latticeMesh(const fvMesh& mesh, const dictionary& dict);

    scalar dx() const { return dx_; }
    const point& origin() const { return origin_; }
    const Vector<label>& n() const { return n_; }

    //- The domain the lattice covers (m): each node's cube of side dx
    boundBox domain() const
    {
        const point lo = origin_ - 0.5*dx_*vector::one;
        return boundBox(lo, lo + dx_*vector(n_.x(), n_.y(), n_.z()));
    }

    //- The domain's extent (m) along the unit direction d: lo to hi
    void extentAlong(const vector& d, scalar& lo, scalar& hi) const
    {
        lo = GREAT;
        hi = -GREAT;
        const pointField corners(domain().points());  // (held: a tmp)
        for (const point& c : corners)
        {
            lo = min(lo, c & d);
            hi = max(hi, c & d);
        }
    }

    rbc::lbm::Lattice& lattice() { return *lattice_; }
    const rbc::lbm::Lattice& lattice() const { return *lattice_; }

    const List<Vector<label>>& cellNode() const { return cellNode_; }

    //- Voxelised mesh: the mesh cell holding node g, -1 where none (a
    //  uniform hex mesh: each cell is its node, cellNode)
    label nodeCell(const Vector<label>& g) const
    {
        return nodeCell_[g.x() + n_.x()*(g.y() + n_.y()*g.z())];
    }

    //- Voxelised mesh: the nodes inside a cell (nodeCell >= 0)
    label nFluid() const { return nNodeCells_; }

    //- Was the mesh voxelised (cells are not nodes)
    bool voxelised() const { return voxelised_; }

    //- Ghost nodes of patch i
    const List<Vector<label>>& faceGhost(label patchi) const
    {
        return faceGhost_[patchi];
    }

    //- Patch face (local index) of each ghost node of patch i
    const labelList& ghostFace(label patchi) const
    {
        return ghostFace_[patchi];
    }

    //- Position of a node (m)
    point nodePosition(const Vector<label>& g) const
    {
        return origin_ + dx_*vector(g.x(), g.y(), g.z());
    }

    //- Block-local index of a node
    std::size_t nodeIndex(const Vector<label>& g) const
    {
        return lattice_->blocks()[0].index(g.x(), g.y(), g.z());
    }
};

} // End namespace Foam

#endif
