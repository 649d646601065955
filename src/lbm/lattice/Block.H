/*---------------------------------------------------------------------------*\
    rbcLbmFoam: lattice-Boltzmann core (plain C++17, no OpenFOAM types)

Description
    One rectangular block of lattice nodes with a halo layer of width 1.

    Storage is structure-of-arrays: slot i of node n is f[i*nNodes() + n],
    in double or single precision (Storage), in two copies (A-B: source
    and destination of the fused stream-collide step) or one (AA pattern,
    Scheme). Where a node's post-collision population lies depends on the
    scheme and the step; Populations (visit()) finds it. Nodes are
    numbered x fastest, then y, then z, over the block including its halo.

    Halo nodes hold either copies of nodes of another block or of the
    periodic image (refreshed by Lattice::exchangeHalos), or solid "ghost"
    nodes outside the domain whose populations are filled by the boundary
    conditions before each step. The same layout lets a domain be split
    into blocks (one per MPI rank later) without a rewrite.

\*---------------------------------------------------------------------------*/
#ifndef rbcLbm_Block_H
#define rbcLbm_Block_H

#include "D3Q19.H"

#include <array>
#include <cstdint>
#include <cstddef>
#include <utility>
#include <vector>
#include <cstdlib>
#include <new>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <unordered_map>
#ifdef __linux__
#include <sys/mman.h>
#endif

namespace rbc
{
namespace lbm
{

//- Node kinds
enum NodeType : std::uint8_t
{
    SOLID = 0,  //!< wall, obstacle or outside the domain
    FLUID = 1
};

//- 64-byte aligned storage (the kernel streams whole cache lines)
template<class T>
struct AlignedAllocator
{
    using value_type = T;
    AlignedAllocator() = default;
    template<class U> AlignedAllocator(const AlignedAllocator<U>&) {}
    T* allocate(std::size_t n)
    {
        // Large arrays on 2 MiB boundaries and, on Linux, marked for
        // transparent huge pages: the kernel's 19 streams and the
        // boundaries' strided accesses then miss the TLB far less
        constexpr std::size_t huge = std::size_t(2) << 20;
        const std::size_t align = n*sizeof(T) >= 2*huge ? huge : 64;
        const std::size_t bytes = ((n*sizeof(T) + align - 1)/align)*align;
        void* p = std::aligned_alloc(align, bytes);
        if (!p) throw std::bad_alloc();
        #ifdef MADV_HUGEPAGE
        if (align == huge) madvise(p, bytes, MADV_HUGEPAGE);
        #endif
        return static_cast<T*>(p);
    }
    void deallocate(T* p, std::size_t) { std::free(p); }
    template<class U> bool operator==(const AlignedAllocator<U>&) const { return true; }
    template<class U> bool operator!=(const AlignedAllocator<U>&) const { return false; }
};

//- Storage type of the populations (the arithmetic: Arithmetic)
enum class Storage { Double, Single };

//- Storage from its name: "double" or "single" (throws on anything else)
Storage storageFromName(const std::string& name);

//- Precision of the stream-collide arithmetic: double (the default, for
//  either storage), or single, with single storage and the AA scheme only
//  (the kernel's vectors then hold twice the nodes and convert nothing;
//  builds without AVX run their scalar rows in float)
enum class Arithmetic { Double, Single };

//- Arithmetic from its name: "double" or "single" (throws on anything else)
Arithmetic arithmeticFromName(const std::string& name);

//- Propagation scheme: two copies (fused pull, A-B), or one copy updated
//  in place (the AA pattern, Bailey et al. 2009): an even step reads and
//  writes a node's own slots (swapped to the opposite directions), an odd
//  step reads the neighbours' slots and writes them back (pull and push).
//  Each node touches only its own 19 slots either way, so the update is
//  free of races and half the memory.
enum class Scheme { AB, AA };

//- Scheme from its name: "AB" or "AA" (throws on anything else)
Scheme schemeFromName(const std::string& name);

//- The populations of one copy, stored as their deviation from the rest
//  state, f_q - w_q, in T (double or float): the stored values are of the
//  order of the velocity and density deviation, so single storage keeps
//  about 7 digits of them, not of w_q. Every read and write of
//  populations outside the kernel goes through this view. The shift is
//  invariant under bounce-back (w_q = w_opp(q)) and cancels in the
//  non-equilibrium extrapolation, so copies of stored values stay valid.
//
//  The view addresses the post-collision population q of node x (for a
//  ghost node: the population q it sends into the fluid) at
//  p[base[q] + x], where the scheme and the step put it:
//      A-B               slot q of x in the current copy
//      AA, after an odd step (even next)    slot q of x + e_q
//      AA, after an even step (odd next)    slot opp(q) of x
template<class T>
struct Populations
{
    T* p;
    const std::ptrdiff_t* base;     //!< 19 entries, held by the block

    //- f_q at node idx
    double operator()(const int q, const std::size_t idx) const
    {
        return double(p[base[q] + std::ptrdiff_t(idx)]) + D3Q19::w[q];
    }

    //- Set f_q at node idx
    void set(const int q, const std::size_t idx, const double v) const
    {
        p[base[q] + std::ptrdiff_t(idx)] = T(v - D3Q19::w[q]);
    }

    //- Direction q's values, indexed by node: raw(q)[x] is the stored
    //  post-collision f_q - w_q of node x
    T* raw(const int q) const { return p + base[q]; }
};

class Block
{
public:

    static constexpr int halo = 1;

    //- Unused nodes before the low x halo of every row, so that node
    //  i = 0 of each row starts a cache line in double storage (the
    //  kernel's vectors are then all aligned; rows are padded to a
    //  multiple of 8 nodes)
    static constexpr int xPad = 7;

    //- Nodes (halo and padding included) from which the kernel's sweep
    //  runs on every thread; a smaller block runs on one (measured, AA
    //  TRT double, solver step on 1 and 2 threads: 12^3 86 and 58 MLUPS,
    //  16^3 101 and 78, 24^3 87 and 111)
    static constexpr std::size_t threadedNodes = 16384;

private:

    std::array<int, 3> origin_;   //!< global index of first interior node
    std::array<int, 3> n_;        //!< interior nodes per direction
    std::array<int, 3> N_;        //!< nodes per direction with halo
    Storage storage_;
    Scheme scheme_;
    Arithmetic arithmetic_ = Arithmetic::Double;
    //- AA: 0 before an even step (as after an odd one, and at the start),
    //  1 before an odd step
    int parity_;
    std::size_t nNodes_;
    std::array<std::ptrdiff_t, D3Q19::Q> offset_;

    std::vector<std::uint8_t> flag_;
    std::vector<std::int16_t> boundaryId_;

    //- The two copies, in double or in single storage (one pair empty)
    std::vector<double, AlignedAllocator<double>> fd_[2];
    std::vector<float, AlignedAllocator<float>> fs_[2];
    int cur_;

    //- Start of each copy in its storage (elements): the second copy is
    //  shifted by 256 elements, so that a node's slot in the two copies
    //  does not share its 4 KiB page offset (loads of one copy would wait
    //  on stores to the other: 4K aliasing)
    std::size_t shift_[2];

    //- Per-node force (lattice units), SoA x,y,z; empty when unused
    std::vector<double> force_;

    //- Per row (j, k) of the interior, at k n[1] + j: 1 if the row may
    //  hold a nonzero per-node force, 0 if it holds none (the kernel then
    //  reads no force there)
    std::vector<std::uint8_t> forceRows_;

public:

    //- A node whose moments the kernel records: its x index in the row
    //  and its slot
    struct MomentTap { int i; int slot; };

private:

    //- The moment taps (addMomentTap): the slot of each node, the sums of
    //  the last sweep per slot, and for the kernel the taps sorted by row
    //  and x, with the first tap of each interior row (k n[1] + j)
    std::unordered_map<std::size_t, int> tapSlot_;
    std::vector<std::array<double, 4>> tapSums_;
    std::vector<MomentTap> tapList_;
    std::vector<std::uint32_t> tapRowStart_;
    bool tapIndexCurrent_ = true;
    bool tapsFresh_ = false;

    static std::size_t paddedNodes(const std::size_t n, const std::size_t bytes);

    template<class T> T* copy(const int c);
    template<class T> const T* copy(const int c) const;

    //- fn(current, destination) with the given bases (visitBoth,
    //  visitStorage)
    template<class Fn>
    decltype(auto) visitPair(Fn&& fn, const std::ptrdiff_t* base)
    {
        const int other = scheme_ == Scheme::AA ? cur_ : 1 - cur_;
        if (storage_ == Storage::Single)
        {
            return fn
            (
                Populations<float>{copy<float>(cur_), base},
                Populations<float>{copy<float>(other), base}
            );
        }
        return fn
        (
            Populations<double>{copy<double>(cur_), base},
            Populations<double>{copy<double>(other), base}
        );
    }

    //- Where the views find each direction (Populations::base) in each
    //  layout: 0 plain (A-B: direction q's array at q*nNodes), 1 AA
    //  before an even step, 2 AA before an odd step
    std::array<std::ptrdiff_t, D3Q19::Q> base_[3];

    //- The bases of the current layout, and of the plain one
    const std::ptrdiff_t* bases() const { return base_[layout()].data(); }
    const std::ptrdiff_t* plainBases() const { return base_[0].data(); }

public:

    Block
    (
        const std::array<int, 3>& origin,
        const std::array<int, 3>& n,
        const Storage storage = Storage::Double,
        const Scheme scheme = Scheme::AB
    );

    // Access

        const std::array<int, 3>& origin() const { return origin_; }
        const std::array<int, 3>& n() const { return n_; }
        const std::array<int, 3>& N() const { return N_; }
        Storage storage() const { return storage_; }
        Scheme scheme() const { return scheme_; }
        Arithmetic arithmetic() const { return arithmetic_; }

        //- The precision of the kernel's arithmetic (single: throws
        //  std::invalid_argument unless storage single and scheme AA)
        void setArithmetic(Arithmetic a);

        //- AA: 0 before an even step, 1 before an odd one; A-B: 0
        int parity() const { return parity_; }
        //- The layout the views have now (0: A-B; AA: 1 + parity), for
        //  the conditions that index it
        int layout() const { return scheme_ == Scheme::AB ? 0 : 1 + parity_; }
        //- Nodes of the storage: the nodes with halo, padded to a multiple
        //  of 8 (the padding is solid) so that every direction's array
        //  starts on a cache line
        std::size_t nNodes() const { return nNodes_; }

        //- Node index from local coordinates, -1 <= i <= n
        std::size_t index(int i, int j, int k) const
        {
            return
                (std::size_t(k + halo)*N_[1] + std::size_t(j + halo))*N_[0]
              + std::size_t(i + halo + xPad);
        }

        //- Local coordinates from node index
        std::array<int, 3> coords(std::size_t idx) const
        {
            const int i = int(idx % N_[0]) - xPad;
            const int j = int((idx/N_[0]) % N_[1]);
            const int k = int(idx/(std::size_t(N_[0])*N_[1]));
            return {i - halo, j - halo, k - halo};
        }

        //- True for the halo layer
        bool isHalo(int i, int j, int k) const
        {
            return
                i < 0 || j < 0 || k < 0
             || i >= n_[0] || j >= n_[1] || k >= n_[2];
        }

        std::ptrdiff_t offset(int q) const { return offset_[q]; }

        std::vector<std::uint8_t>& flags() { return flag_; }
        const std::vector<std::uint8_t>& flags() const { return flag_; }

        std::vector<std::int16_t>& boundaryIds() { return boundaryId_; }
        const std::vector<std::int16_t>& boundaryIds() const
        {
            return boundaryId_;
        }

        //- Call fn with the current populations (post-collision of the
        //  last step) as Populations<double> or Populations<float>
        template<class Fn> decltype(auto) visit(Fn&& fn)
        {
            if (storage_ == Storage::Single)
            {
                return fn(Populations<float>{copy<float>(cur_), bases()});
            }
            return fn(Populations<double>{copy<double>(cur_), bases()});
        }
        template<class Fn> decltype(auto) visit(Fn&& fn) const
        {
            if (storage_ == Storage::Single)
            {
                return fn
                (
                    Populations<const float>{copy<float>(cur_), bases()}
                );
            }
            return fn(Populations<const double>{copy<double>(cur_), bases()});
        }

        //- Call fn with the current populations and the destination of
        //  the next step (A-B: the other copy; AA: the same view twice)
        template<class Fn> decltype(auto) visitBoth(Fn&& fn)
        {
            tapsFresh_ = false;
            return visitPair(std::forward<Fn>(fn), bases());
        }

        //- Call fn with the stored arrays in the plain layout (direction
        //  q at q*nNodes: raw(q)[x] is slot q of node x) and the
        //  destination copy (A-B) or the same (AA); for the kernel and for
        //  a uniform initial state
        template<class Fn> decltype(auto) visitStorage(Fn&& fn)
        {
            return visitPair(std::forward<Fn>(fn), plainBases());
        }

        //- The current populations in storage T (which must be the
        //  block's: throws otherwise)
        template<class T> Populations<T> populations();
        template<class T> Populations<const T> populations() const;

        //- After a step: A-B swaps the copies, AA the parity
        void swap()
        {
            if (scheme_ == Scheme::AA) parity_ = 1 - parity_;
            else cur_ = 1 - cur_;
        }

        //- AA: back to the even parity (before a new uniform state)
        void resetParity() { parity_ = 0; tapsFresh_ = false; }

        // Moment taps: the AA kernel sums, for chosen nodes, the
        // populations it stores, as a pressure fill sums them (f as
        // stored, w_q added, in direction order: rho, and e_q f in x, y
        // and z), so that the fill need not read the 19 cache lines of
        // each source node again

            //- Ask for the sums of interior fluid node x; its slot (the
            //  same slot for a node asked again)
            int addMomentTap(std::size_t x);

            //- The last kernel sweep recorded every tap and no population
            //  was written since other than by the ghost fills (visitBoth,
            //  populations() and resetParity clear the mark): tapSums are
            //  the sums of the populations a fill reads now
            bool tapsFresh() const { return tapsFresh_; }

            const std::array<double, 4>& tapSums(int slot) const
            {
                return tapSums_[std::size_t(slot)];
            }

            //- For the kernel: the taps of interior row r (k n[1] + j) in
            //  x order as [begin, end), where their sums go, and the mark
            //  that the sweep recorded them (or did not)
            bool hasTaps() const { return !tapSlot_.empty(); }
            void indexTaps();
            const MomentTap* rowTapsBegin(std::size_t r) const
            {
                return tapList_.data() + tapRowStart_[r];
            }
            const MomentTap* rowTapsEnd(std::size_t r) const
            {
                return tapList_.data() + tapRowStart_[r + 1];
            }
            std::array<double, 4>* tapSumsData() { return tapSums_.data(); }
            void setTapsFresh(const bool f) { tapsFresh_ = f; }

            //- Whether the kernel records taps (a test switches it off to
            //  compare the fills from the sums with the fills that read)
            static bool recordTaps;

        bool hasForce() const { return !force_.empty(); }
        std::vector<double>& force() { return force_; }
        const std::vector<double>& force() const { return force_; }

        //- Allocate (zeroed) per-node force storage, every row marked as
        //  possibly forced
        void enableForce();

        //- The rows that may hold a nonzero per-node force (1) and those
        //  that hold none (0), at k n[1] + j: the kernel skips the force
        //  of the latter (24 bytes per node and step). Every row is marked
        //  by enableForce; a writer of the force that clears a row's mark
        //  answers for it (ImmersedSystem keeps the marks to the rows it
        //  spreads to)
        std::vector<std::uint8_t>& forceRows() { return forceRows_; }
        const std::vector<std::uint8_t>& forceRows() const { return forceRows_; }

        //- Zero the per-node force
        void clearForce();

        std::size_t nFluid() const;

        //- Bytes held per node (populations, flags, ids, forces)
        double bytesPerNode() const;
};


template<> inline double* Block::copy<double>(const int c)
{
    return fd_[c].data() + shift_[c];
}
template<> inline float* Block::copy<float>(const int c)
{
    return fs_[c].data() + shift_[c];
}
template<> inline const double* Block::copy<double>(const int c) const
{
    return fd_[c].data() + shift_[c];
}
template<> inline const float* Block::copy<float>(const int c) const
{
    return fs_[c].data() + shift_[c];
}

template<class T>
Populations<T> Block::populations()
{
    if ((storage_ == Storage::Single) != std::is_same<T, float>::value)
    {
        throw std::logic_error("Block: populations of the wrong storage type");
    }
    tapsFresh_ = false;     // (a writer: the recorded sums may be stale)
    return Populations<T>{copy<T>(cur_), bases()};
}

template<class T>
Populations<const T> Block::populations() const
{
    if ((storage_ == Storage::Single) != std::is_same<T, float>::value)
    {
        throw std::logic_error("Block: populations of the wrong storage type");
    }
    return Populations<const T>{copy<T>(cur_), bases()};
}

} // End namespace lbm
} // End namespace rbc

#endif
