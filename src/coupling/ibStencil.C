// (first: before Eigen includes <immintrin.h> itself)
#include "simdIntrinsics.H"
#include "ibStencil.H"

#include <cmath>
#include <algorithm>
#include <cstdint>
#include <cstring>


namespace rbc
{
namespace coupling
{

bool ibStencil(const lbm::Lattice& L, const Vec3& X, Stencil& s)
{
    // Non-periodic axes: nodes -1 and n are the ghost layer (solid), so a
    // point anywhere in [-1, n] has a stencil; its ghost weights are zero
    NodePairs p;
    if (!nodePairs(L, X, p)) return false;
    for (int a = 0; a < 3; ++a)
    {
        if (!p.within[a][0] || !p.within[a][1]) return false;
    }
    fillStencil(p.f, p.part, p.v[2][0], p.v[2][1], L.blocks()[0].flags().data(), s);
    return true;
}


StencilMaker::StencilMaker(const lbm::Lattice& L)
:
    L_(L),
    flags_(L.blocks()[0].flags().data())
{
    const lbm::Block& B = L.blocks()[0];
    const std::size_t stride[3] =
        {1, std::size_t(B.N()[0]), std::size_t(B.N()[0])*std::size_t(B.N()[1])};
    for (int a = 0; a < 3; ++a)
    {
        n_[a] = L.n()[a];
        lo_[a] = L.periodic()[a] ? -n_[a] : -1;
        hi_[a] = L.periodic()[a] ? 2*n_[a] - 1 : n_[a] - 1;
        periodic_[a] = L.periodic()[a];
        stride_[a] = stride[a];
        shift_[a] = lbm::Block::halo + (a == 0 ? lbm::Block::xPad : 0);
    }
}


bool StencilMaker::operator()
(
    const Vec3& X,
    PointStencil& p,
    Stencil& s,
    const bool fluid
) const
{
    // the common case (operator()'s first steps): compact where its 8
    // nodes are fluid
    bool compact = true;
    std::size_t node = 0;
    int k = 0;
    for (int a = 0; a < 3; ++a)
    {
        const double fl = std::floor(X[a]);
        // (false for NaN)
        if (!(fl >= lo_[a] && fl <= hi_[a]))
        {
            compact = false;
            break;
        }
        p.f[a] = X[a] - fl;
        int i0 = int(fl);
        if (periodic_[a])
        {
            if (i0 < 0) i0 += n_[a];
            else if (i0 >= n_[a]) i0 -= n_[a];
            if (i0 == n_[a] - 1) k |= 1 << (PointStencil::wrapShift + a);
        }
        else if (i0 < 0)
        {
            // (node -1 is the ghost layer of a wall)
            compact = false;
            break;
        }
        node += std::size_t(i0 + shift_[a])*stride_[a];
        if (a == 2) k |= i0;
    }
    if (compact)
    {
        p.node = std::uint32_t(node);
        p.k = k;
        if (!fluid)
        {
            std::uint32_t nd[8];
            nodes(p, nd);
            for (int c = 0; c < 8; ++c) compact = compact && flags_[nd[c]] == lbm::FLUID;
        }
        if (compact) return true;
    }
    p.k = -1;
    return (*this)(X, s);
}


bool StencilMaker::fluidBox(const Vec3* X, const std::size_t n) const
{
    if (n == 0) return true;
    // the bounds of the coordinates, 24 doubles (8 points) at a time: lane
    // t of the 24 always holds axis t mod 3
    const double* x = X[0].data();
    double lo24[24], up24[24];
    for (int t = 0; t < 24; ++t) lo24[t] = up24[t] = x[t % 3];
    const std::size_t m = 3*n - (3*n) % 24;
    for (std::size_t i = 0; i < m; i += 24)
    {
        #pragma omp simd
        for (int t = 0; t < 24; ++t)
        {
            lo24[t] = std::min(lo24[t], x[i + std::size_t(t)]);
            up24[t] = std::max(up24[t], x[i + std::size_t(t)]);
        }
    }
    for (std::size_t i = m; i < 3*n; ++i)
    {
        lo24[i % 3] = std::min(lo24[i % 3], x[i]);
        up24[i % 3] = std::max(up24[i % 3], x[i]);
    }
    double lo[3] = {lo24[0], lo24[1], lo24[2]};
    double up[3] = {up24[0], up24[1], up24[2]};
    for (int t = 3; t < 24; ++t)
    {
        lo[t % 3] = std::min(lo[t % 3], lo24[t]);
        up[t % 3] = std::max(up[t % 3], up24[t]);
    }
    // (a NaN anywhere: the common case fails for its point, and eight()
    // finds it)
    int i0[3], i1[3];
    for (int a = 0; a < 3; ++a)
    {
        const double fl = std::floor(lo[a]), fu = std::floor(up[a]);
        // (NaN, or beyond the common case: not known here)
        if (!(fl >= lo_[a] && fu <= hi_[a])) return false;
        i0[a] = int(fl);
        i1[a] = int(fu) + 1;
    }
    // (a box of far more nodes than the points have stencil nodes, as of
    // a torn cell: the flags of each stencil instead)
    const double box =
        double(i1[0] - i0[0] + 1)*double(i1[1] - i0[1] + 1)*double(i1[2] - i0[2] + 1);
    if (box > 64.0*double(n)) return false;
    // (a box index lies from -n to 2n on a periodic axis: wrapped by at
    // most two steps)
    auto wrap = [this](int i, const int a)
    {
        if (periodic_[a])
        {
            if (i < 0) i += n_[a];
            if (i >= n_[a]) i -= n_[a];
            if (i >= n_[a]) i -= n_[a];
        }
        return i;
    };
    unsigned bad = 0;
    for (int k = i0[2]; k <= i1[2]; ++k)
    {
        const int kk = wrap(k, 2);
        for (int j = i0[1]; j <= i1[1]; ++j)
        {
            const std::size_t row =
                std::size_t(wrap(j, 1) + shift_[1])*stride_[1]
              + std::size_t(kk + shift_[2])*stride_[2];
            for (int i = i0[0]; i <= i1[0]; ++i)
            {
                bad |= unsigned(flags_[row + std::size_t(wrap(i, 0) + shift_[0])] != lbm::FLUID);
            }
        }
    }
    return bad == 0;
}


bool StencilMaker::eight
(
    const Vec3* X,
    PointStencil* s,
    std::uint8_t* marks
) const
{
#ifdef __AVX512F__
    static_assert(sizeof(Vec3) == 3*sizeof(double), "Vec3 is 3 doubles");
    // the coordinates of the 8 points by axis, from their 24 doubles
    const double* x = X[0].data();
    const __m512d a0 = _mm512_loadu_pd(x);
    const __m512d a1 = _mm512_loadu_pd(x + 8);
    const __m512d a2 = _mm512_loadu_pd(x + 16);
    __m512d Xa[3];
    {
        // axis a: doubles a, a + 3, ..., a + 21; the first six from a0 and
        // a1, the rest from a2
        const __m512i i0 = _mm512_set_epi64(0, 0, 15, 12, 9, 6, 3, 0);
        const __m512i i1 = _mm512_set_epi64(0, 0, 0, 13, 10, 7, 4, 1);
        const __m512i i2 = _mm512_set_epi64(0, 0, 0, 14, 11, 8, 5, 2);
        const __m512i j0 = _mm512_set_epi64(13, 10, 5, 4, 3, 2, 1, 0);
        const __m512i j1 = _mm512_set_epi64(14, 11, 8, 4, 3, 2, 1, 0);
        const __m512i j2 = _mm512_set_epi64(15, 12, 9, 4, 3, 2, 1, 0);
        Xa[0] = _mm512_permutex2var_pd(_mm512_permutex2var_pd(a0, i0, a1), j0, a2);
        Xa[1] = _mm512_permutex2var_pd(_mm512_permutex2var_pd(a0, i1, a1), j1, a2);
        Xa[2] = _mm512_permutex2var_pd(_mm512_permutex2var_pd(a0, i2, a1), j2, a2);
    }
    // per axis as operator(): the fraction and the two index parts
    __m512d f[3];
    __m256i part[3], k;
    __mmask8 wrap[3] = {0, 0, 0};
    for (int a = 0; a < 3; ++a)
    {
        const __m512d fl =
            _mm512_roundscale_pd(Xa[a], _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
        // (false for NaN)
        const __mmask8 in =
            _mm512_cmp_pd_mask(fl, _mm512_set1_pd(lo_[a]), _CMP_GE_OQ)
          & _mm512_cmp_pd_mask(fl, _mm512_set1_pd(hi_[a]), _CMP_LE_OQ);
        if (in != 0xff) return false;
        f[a] = _mm512_sub_pd(Xa[a], fl);
        __m256i i0 = _mm512_cvtpd_epi32(fl);
        if (periodic_[a])
        {
            const __m256i n = _mm256_set1_epi32(n_[a]);
            i0 = _mm256_mask_add_epi32
            (
                i0, _mm256_cmpgt_epi32_mask(_mm256_setzero_si256(), i0), i0, n
            );
            i0 = _mm256_mask_sub_epi32
            (
                i0, _mm256_cmpge_epi32_mask(i0, n), i0, n
            );
            // (a pair wrapped round the axis: its bit in k)
            wrap[a] = _mm256_cmpeq_epi32_mask(i0, _mm256_set1_epi32(n_[a] - 1));
        }
        // (32-bit: a block holds fewer than 2^32 nodes, and a stencil's
        // node index is its 32-bit part)
        const __m256i shift = _mm256_set1_epi32(shift_[a]);
        const __m256i stride = _mm256_set1_epi32(int(std::uint32_t(stride_[a])));
        part[a] = _mm256_mullo_epi32(_mm256_add_epi32(i0, shift), stride);
        if (a == 2) k = i0;
    }
    // the compact stencils: the fractions, node 0 and its z index
    alignas(64) double fa[3][8];
    alignas(32) std::uint32_t nd[8];
    alignas(32) std::int32_t kk[8];
    for (int a = 0; a < 3; ++a) _mm512_store_pd(fa[a], f[a]);
    _mm256_store_si256
    (
        reinterpret_cast<__m256i*>(nd),
        _mm256_add_epi32(_mm256_add_epi32(part[0], part[1]), part[2])
    );
    for (int a = 0; a < 3; ++a)
    {
        k = _mm256_mask_or_epi32
        (
            k, wrap[a], k, _mm256_set1_epi32(1 << (PointStencil::wrapShift + a))
        );
    }
    _mm256_store_si256(reinterpret_cast<__m256i*>(kk), k);
    for (int p = 0; p < 8; ++p)
    {
        PointStencil& sp = s[p];
        sp.f[0] = fa[0][p];
        sp.f[1] = fa[1][p];
        sp.f[2] = fa[2][p];
        sp.node = nd[p];
        sp.k = kk[p];
    }
    if (marks)
    {
        // every node, the two of an x pair by one store (neighbours in
        // memory); a node of weight zero (a point on a node plane) needs
        // no velocity, and one computed costs nothing else
        const std::uint16_t both = 0x0101;
        const std::size_t sy = stride_[1], sz = stride_[2];
        for (int p = 0; p < 8; ++p)
        {
            if (s[p].plain())
            {
                std::uint8_t* m = marks + nd[p];
                std::memcpy(m, &both, 2);
                std::memcpy(m + sy, &both, 2);
                std::memcpy(m + sz, &both, 2);
                std::memcpy(m + sy + sz, &both, 2);
                continue;
            }
            std::uint32_t node[8];
            nodes(s[p], node);
            for (int c = 0; c < 8; ++c) marks[node[c]] = 1;
        }
    }
    return true;
#else
    (void)X; (void)s; (void)marks;
    return false;
#endif
}


Vec3 interpolate(const lbm::LbmSolver& fluid, const Stencil& s)
{
    const lbm::Block& B = fluid.lattice().blocks()[0];
    const std::size_t nn = B.nNodes();
    const auto& g = fluid.bodyForce();
    const double* F = B.hasForce() ? B.force().data() : nullptr;
    Vec3 u = Vec3::Zero();
    for (int c = 0; c < 8; ++c)
    {
        if (s.w[c] == 0) continue;
        double rho;
        std::array<double, 3> m;
        fluid.streamedMoments(s.node[c], rho, m);
        for (int a = 0; a < 3; ++a)
        {
            const double Fa = g[a] + (F ? F[a*nn + s.node[c]] : 0);
            u[a] += s.w[c]*(m[a] + 0.5*Fa)/rho;
        }
    }
    return u;
}


void spread(lbm::Block& B, const Stencil& s, const Vec3& F)
{
    const std::size_t nn = B.nNodes();
    double* f = B.force().data();
    for (int c = 0; c < 8; ++c)
    {
        if (s.w[c] == 0) continue;
        for (int a = 0; a < 3; ++a) f[a*nn + s.node[c]] += s.w[c]*F[a];
    }
}

} // End namespace coupling
} // End namespace rbc
