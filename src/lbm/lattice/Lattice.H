/*---------------------------------------------------------------------------*\
    rbcLbmFoam: lattice-Boltzmann core (plain C++17, no OpenFOAM types)

Description
    A D3Q19 lattice of nx x ny x nz nodes made of blocks with halo layers,
    with optional periodic directions. Global node coordinates run from 0 to
    n-1; -1 and n address the ghost layer outside the domain.

    Today one block covers the domain; halo exchange is written for any
    set of blocks (a list of copy pairs built once), which is what an MPI
    decomposition needs.

SourceFiles
    Lattice.C

\*---------------------------------------------------------------------------*/
#ifndef rbcLbm_Lattice_H
#define rbcLbm_Lattice_H

#include "Block.H"

#include <array>
#include <vector>

namespace rbc
{
namespace lbm
{

class Lattice
{
public:

    struct HaloCopy
    {
        int dstBlock;
        int srcBlock;
        std::vector<std::size_t> dst;
        std::vector<std::size_t> src;
        //- count (dst, src) pairs dst + m stride <- src + m stride
        struct Run
        {
            std::size_t dst, src, count, stride;
        };

        //- Per direction, the pairs whose population q is pulled by an
        //  interior node (dst + e_q inside the block: 5 of the 19 on a
        //  face, fewer on edges and corners), as runs: a row of a face
        //  normal to y or z is one run of stride 1, a face normal to x
        //  one run of stride one row per plane
        std::array<std::vector<Run>, D3Q19::Q> runsQ;
    };

private:

    std::array<int, 3> n_;
    std::array<bool, 3> periodic_;
    std::vector<Block> blocks_;
    std::vector<HaloCopy> haloCopies_;

    void buildHaloCopies();

    //- Block and local index of a global node inside the domain
    bool locate(const std::array<int, 3>& g, int& b, std::size_t& idx) const;

public:

    Lattice
    (
        const std::array<int, 3>& n,
        const std::array<bool, 3>& periodic = {false, false, false},
        const Storage storage = Storage::Double,
        const Scheme scheme = Scheme::AB
    );

    const std::array<int, 3>& n() const { return n_; }
    Storage storage() const { return blocks_[0].storage(); }
    Scheme scheme() const { return blocks_[0].scheme(); }
    Arithmetic arithmetic() const { return blocks_[0].arithmetic(); }

    //- The kernel's arithmetic on every block (Block::setArithmetic)
    void setArithmetic(const Arithmetic a)
    {
        for (Block& B : blocks_) B.setArithmetic(a);
    }

    const std::array<bool, 3>& periodic() const { return periodic_; }

    std::vector<Block>& blocks() { return blocks_; }
    const std::vector<Block>& blocks() const { return blocks_; }

    //- Wrap a global coordinate along periodic directions
    std::array<int, 3> wrap(std::array<int, 3> g) const;

    //- Set node kind (global coordinates, ghost layer allowed)
    void setFlag(int i, int j, int k, NodeType t);

    NodeType flag(int i, int j, int k) const;

    //- Patch index of a solid node (-1: none)
    void setBoundaryId(int i, int j, int k, int id);

    int boundaryId(int i, int j, int k) const;

    //- Mark every interior node fluid
    void setAllFluid();

    //- Copy flags and boundary ids into halo layers (periodic and
    //  inter-block); call once the geometry is set
    void finaliseGeometry();

    //- Copy populations into halo layers (before each step)
    void exchangeHalos();

    //- Set every fluid node to equilibrium at rho, u
    void initialise(double rho, const std::array<double, 3>& u);

    std::size_t nFluid() const;

    //- Sum of all populations over fluid nodes (mass)
    double totalMass() const;

    //- Sum of e_i f_i over fluid nodes (post-collision momentum)
    std::array<double, 3> totalMomentum() const;
};

} // End namespace lbm
} // End namespace rbc

#endif
