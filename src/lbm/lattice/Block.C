#include "Block.H"

#include <algorithm>

namespace rbc
{
namespace lbm
{

// The nodes padded to a multiple of 8 (whole cache lines per direction),
// and further by whole lines so that the 19 direction arrays do not start
// at the same offset in a 4 KiB page (4K aliasing of their streams): the
// arrays' page offsets step by 9 cache lines
std::size_t Block::paddedNodes(const std::size_t n)
{
    std::size_t p = ((n + 7)/8)*8;
    while ((p*sizeof(double)) % 4096 != 9*64) p += 8;
    return p;
}


Block::Block(const std::array<int, 3>& origin, const std::array<int, 3>& n)
:
    origin_(origin),
    n_(n),
    N_{((n[0] + 2*halo + xPad + 7)/8)*8, n[1] + 2*halo, n[2] + 2*halo},
    nNodes_(paddedNodes(std::size_t(N_[0])*N_[1]*N_[2])),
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
    for (auto& f : f_)
    {
        f.assign(D3Q19::Q*nNodes_ + 256, 0.0);
    }
}


void Block::enableForce()
{
    if (force_.empty())
    {
        force_.assign(3*nNodes_, 0.0);
    }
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
        2.0*D3Q19::Q*sizeof(double)
      + sizeof(std::uint8_t) + sizeof(std::int16_t)
      + (force_.empty() ? 0.0 : 3.0*sizeof(double));
}

} // End namespace lbm
} // End namespace rbc
