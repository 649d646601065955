#include "Block.H"

#include <algorithm>
#include <stdexcept>

namespace rbc
{
namespace lbm
{

Scheme schemeFromName(const std::string& name)
{
    if (name == "AB") return Scheme::AB;
    if (name == "AA") return Scheme::AA;
    throw std::invalid_argument
    (
        "unknown propagation scheme '" + name + "', valid: AB AA"
    );
}


Storage storageFromName(const std::string& name)
{
    if (name == "double") return Storage::Double;
    if (name == "single") return Storage::Single;
    throw std::invalid_argument
    (
        "unknown population storage '" + name + "', valid: double single"
    );
}


Arithmetic arithmeticFromName(const std::string& name)
{
    if (name == "double") return Arithmetic::Double;
    if (name == "single") return Arithmetic::Single;
    throw std::invalid_argument
    (
        "unknown arithmetic '" + name + "', valid: double single"
    );
}


void Block::setArithmetic(const Arithmetic a)
{
    if (a == Arithmetic::Single && (storage_ != Storage::Single || scheme_ != Scheme::AA))
    {
        throw std::invalid_argument
        (
            "single arithmetic needs single storage and the AA scheme"
        );
    }
    arithmetic_ = a;
}


// The nodes padded to whole cache lines per direction (8 doubles or 16
// floats), and further by a line at a time so that the 19 direction
// arrays do not start at the same offset in a 4 KiB page (4K aliasing of
// their streams): the arrays' page offsets step by 9 cache lines
std::size_t Block::paddedNodes(const std::size_t n, const std::size_t bytes)
{
    const std::size_t line = 64/bytes;
    std::size_t p = ((n + line - 1)/line)*line;
    while ((p*bytes) % 4096 != 9*64) p += line;
    return p;
}


Block::Block
(
    const std::array<int, 3>& origin,
    const std::array<int, 3>& n,
    const Storage storage,
    const Scheme scheme
)
:
    origin_(origin),
    n_(n),
    N_{((n[0] + 2*halo + xPad + 7)/8)*8, n[1] + 2*halo, n[2] + 2*halo},
    storage_(storage),
    scheme_(scheme),
    parity_(0),
    nNodes_
    (
        paddedNodes
        (
            std::size_t(N_[0])*N_[1]*N_[2],
            storage == Storage::Single ? sizeof(float) : sizeof(double)
        )
    ),
    flag_(nNodes_, SOLID),
    boundaryId_(nNodes_, -1),
    cur_(0),
    shift_{0, 256}
{
    for (int q = 0; q < D3Q19::Q; ++q)
    {
        offset_[q] =
            D3Q19::cx[q]
          + std::ptrdiff_t(D3Q19::cy[q])*N_[0]
          + std::ptrdiff_t(D3Q19::cz[q])*N_[0]*N_[1];
    }
    for (int q = 0; q < D3Q19::Q; ++q)
    {
        base_[0][q] = std::ptrdiff_t(q*nNodes_);
        base_[1][q] = std::ptrdiff_t(q*nNodes_) + offset_[q];
        base_[2][q] = std::ptrdiff_t(D3Q19::opp[q]*nNodes_);
    }
    // Stored as f - w: zero is the fluid at rest. AA: one copy.
    for (int c = 0; c < (scheme_ == Scheme::AA ? 1 : 2); ++c)
    {
        if (storage_ == Storage::Single)
        {
            fs_[c].assign(D3Q19::Q*nNodes_ + 256, 0.0f);
        }
        else
        {
            fd_[c].assign(D3Q19::Q*nNodes_ + 256, 0.0);
        }
    }
}


void Block::enableForce()
{
    if (force_.empty())
    {
        force_.assign(3*nNodes_, 0.0);
        forceRows_.assign(std::size_t(n_[1])*std::size_t(n_[2]), 1);
    }
}


bool Block::recordTaps = true;


int Block::addMomentTap(const std::size_t x)
{
    const auto c = coords(x);
    if (isHalo(c[0], c[1], c[2]) || flag_[x] != FLUID)
    {
        throw std::logic_error("Block: a moment tap on a node that is not interior fluid");
    }
    const auto it = tapSlot_.emplace(x, int(tapSlot_.size()));
    if (it.second)
    {
        tapSums_.resize(tapSlot_.size());
        tapIndexCurrent_ = false;
        tapsFresh_ = false;
    }
    return it.first->second;
}


void Block::indexTaps()
{
    if (tapIndexCurrent_) return;
    const std::size_t nRows = std::size_t(n_[1])*std::size_t(n_[2]);
    std::vector<std::pair<std::size_t, int>> byNode(tapSlot_.begin(), tapSlot_.end());
    std::sort(byNode.begin(), byNode.end());
    tapList_.clear();
    tapRowStart_.assign(nRows + 1, 0);
    for (const auto& t : byNode)
    {
        const auto c = coords(t.first);
        const std::size_t r = std::size_t(c[2])*std::size_t(n_[1]) + std::size_t(c[1]);
        tapList_.push_back({c[0], t.second});
        ++tapRowStart_[r + 1];
    }
    for (std::size_t r = 0; r < nRows; ++r) tapRowStart_[r + 1] += tapRowStart_[r];
    tapIndexCurrent_ = true;
}


void Block::clearForce()
{
    std::fill(force_.begin(), force_.end(), 0.0);
}


std::size_t Block::nFluid() const
{
    std::size_t c = 0;
    for (int k = 0; k < n_[2]; ++k)
        for (int j = 0; j < n_[1]; ++j)
            for (int i = 0; i < n_[0]; ++i)
                c += (flag_[index(i, j, k)] == FLUID);
    return c;
}


double Block::bytesPerNode() const
{
    return
        (scheme_ == Scheme::AA ? 1.0 : 2.0)*D3Q19::Q
       *(storage_ == Storage::Single ? sizeof(float) : sizeof(double))
      + sizeof(std::uint8_t) + sizeof(std::int16_t)
      + (force_.empty() ? 0.0 : 3.0*sizeof(double));
}

} // End namespace lbm
} // End namespace rbc
