#include "ibStencil.H"

#include <cmath>
#include <algorithm>
#include <cstdint>
#include <cstring>

#ifdef __AVX512F__
#include <immintrin.h>
#endif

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
    Stencil* s,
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
    __m256i part[3][2], k[2];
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
        __m256i i1;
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
            i1 = _mm256_add_epi32(i0, _mm256_set1_epi32(1));
            i1 = _mm256_mask_mov_epi32
            (
                i1, _mm256_cmpeq_epi32_mask(i1, n), _mm256_setzero_si256()
            );
        }
        else
        {
            i1 = _mm256_add_epi32(i0, _mm256_set1_epi32(1));
        }
        // (32-bit: a block holds fewer than 2^32 nodes, and a stencil's
        // node index is its 32-bit part)
        const __m256i shift = _mm256_set1_epi32(shift_[a]);
        const __m256i stride = _mm256_set1_epi32(int(std::uint32_t(stride_[a])));
        part[a][0] = _mm256_mullo_epi32(_mm256_add_epi32(i0, shift), stride);
        part[a][1] = _mm256_mullo_epi32(_mm256_add_epi32(i1, shift), stride);
        if (a == 2)
        {
            k[0] = i0;
            k[1] = i1;
        }
    }
    // fillStencil's weights and nodes, node c of every point as a vector
    const __m512d one = _mm512_set1_pd(1);
    const __m512d wx[2] = {_mm512_sub_pd(one, f[0]), f[0]};
    const __m512d wy[2] = {_mm512_sub_pd(one, f[1]), f[1]};
    const __m512d wz[2] = {_mm512_sub_pd(one, f[2]), f[2]};
    __m512d W[8];
    __m256i N[8];
    int c = 0;
    for (int dk = 0; dk < 2; ++dk)
    for (int dj = 0; dj < 2; ++dj)
    {
        const __m512d w = _mm512_mul_pd(wy[dj], wz[dk]);
        for (int di = 0; di < 2; ++di, ++c)
        {
            N[c] = _mm256_add_epi32
            (
                _mm256_add_epi32(part[0][di], part[1][dj]), part[2][dk]
            );
            W[c] = _mm512_mul_pd(wx[di], w);
        }
    }
    // the points' weights and nodes as rows: 8 x 8 transposes
    __m512d wr[8];
    {
        __m512d b[8];
        for (int l = 0; l < 8; l += 2)
        {
            b[l] = _mm512_unpacklo_pd(W[l], W[l + 1]);
            b[l + 1] = _mm512_unpackhi_pd(W[l], W[l + 1]);
        }
        const __m512i lo = _mm512_set_epi64(13, 12, 5, 4, 9, 8, 1, 0);
        const __m512i hi = _mm512_set_epi64(15, 14, 7, 6, 11, 10, 3, 2);
        __m512d t[8];
        for (int q = 0; q < 8; q += 4)
        {
            for (int o = 0; o < 2; ++o)
            {
                t[q + o] = _mm512_permutex2var_pd(b[q + o], lo, b[q + 2 + o]);
                t[q + 2 + o] = _mm512_permutex2var_pd(b[q + o], hi, b[q + 2 + o]);
            }
        }
        for (int j = 0; j < 4; ++j)
        {
            wr[j] = _mm512_shuffle_f64x2(t[j], t[4 + j], 0x44);
            wr[4 + j] = _mm512_shuffle_f64x2(t[j], t[4 + j], 0xEE);
        }
    }
    __m256i nr[8];
    {
        __m256i t[8], u[8];
        for (int l = 0; l < 8; l += 2)
        {
            t[l] = _mm256_unpacklo_epi32(N[l], N[l + 1]);
            t[l + 1] = _mm256_unpackhi_epi32(N[l], N[l + 1]);
        }
        for (int q = 0; q < 8; q += 4)
        {
            u[q] = _mm256_unpacklo_epi64(t[q], t[q + 2]);
            u[q + 1] = _mm256_unpackhi_epi64(t[q], t[q + 2]);
            u[q + 2] = _mm256_unpacklo_epi64(t[q + 1], t[q + 3]);
            u[q + 3] = _mm256_unpackhi_epi64(t[q + 1], t[q + 3]);
        }
        for (int j = 0; j < 4; ++j)
        {
            nr[j] = _mm256_permute2x128_si256(u[j], u[4 + j], 0x20);
            nr[4 + j] = _mm256_permute2x128_si256(u[j], u[4 + j], 0x31);
        }
    }
    alignas(32) int k0[8], k1[8];
    _mm256_store_si256(reinterpret_cast<__m256i*>(k0), k[0]);
    _mm256_store_si256(reinterpret_cast<__m256i*>(k1), k[1]);
    // (every node fluid: the weights as they are)
    for (int p = 0; p < 8; ++p)
    {
        Stencil& sp = s[p];
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(sp.node), nr[p]);
        _mm512_storeu_pd(sp.w, wr[p]);
        sp.k[0] = k0[p];
        sp.k[1] = k1[p];
    }
    if (marks)
    {
        // every node, the two of an x pair by one store where they are
        // neighbours in memory (all but a pair wrapped round a periodic
        // x); a node of weight zero (a point on a node plane) needs no
        // velocity, and one computed costs nothing else
        for (int p = 0; p < 8; ++p)
        {
            const std::uint32_t* nd = s[p].node;
            for (int q = 0; q < 8; q += 2)
            {
                if (nd[q + 1] == nd[q] + 1)
                {
                    const std::uint16_t both = 0x0101;
                    std::memcpy(marks + nd[q], &both, 2);
                }
                else
                {
                    marks[nd[q]] = 1;
                    marks[nd[q + 1]] = 1;
                }
            }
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
