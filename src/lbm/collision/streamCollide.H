/*---------------------------------------------------------------------------*\
    rbcLbmFoam: lattice-Boltzmann core (plain C++17, no OpenFOAM types)

Description
    The fused stream-collide kernel, templated on the collision model and
    the storage type (double or float; the arithmetic is double, or with
    AA in single storage float where the block asks, Arithmetic::Single:
    vectors of twice the lanes, no conversions). For
    every fluid node x:
        f_i = f*_i(x - e_i)                 (pull; ghosts pre-filled)
        rho = sum f_i, rho u = sum f_i e_i + F/2
        f*_i(x) = collide(f, rho, u, F)
    F = g + per-node force. Populations are stored as f - w_i, and the
    models work on these deviations directly (CollisionModel.H). With two
    copies (A-B) the result goes to the other copy by streaming stores;
    with one (AA pattern, Block.H) an even step reads and writes a node's
    own slots and an odd step its neighbours', by cached masked stores.
    OpenMP over z-y rows, each row vectorised along x, every direction's
    line fetched 512 bytes ahead in software (prefetchAhead); with AA in
    single storage each vector's moments are formed one vector ahead of
    its relaxation (software pipelining). Rows without cells
    take the body force's terms formed once (BodyForce); with AA the
    kernel also sums the populations of the pressure fills' source nodes
    (Block::addMomentTap).

\*---------------------------------------------------------------------------*/
#ifndef rbcLbm_streamCollide_H
#define rbcLbm_streamCollide_H

#include "CollisionModel.H"
#include "parallelRegion.H"

#include <cstdint>
#include <cstring>
#include <algorithm>
#include <type_traits>
#include "simdIntrinsics.H"
#include "mulAdd.H"

namespace rbc
{
namespace lbm
{

//- The body force of a sweep, and for models that form them (a type
//  UniformForce and uniformForce(g)) its products with the directions,
//  formed once: rows without cells read them instead of forming them on
//  every node
struct NoUniformForce {};

template<class Model, class = void>
struct UniformForceOf
{
    typedef NoUniformForce type;
    static constexpr bool value = false;
    static type make(const Model&, const std::array<double, 3>&) { return {}; }
};

template<class Model>
struct UniformForceOf<Model, std::void_t<typename Model::UniformForce>>
{
    typedef typename Model::UniformForce type;
    static constexpr bool value = true;
    static type make(const Model& m, const std::array<double, 3>& g)
    {
        return m.uniformForce(g);
    }
};

template<class Model>
struct BodyForce
{
    double g[3];
    //- g rounded to float (single arithmetic)
    float gf[3];
    typename UniformForceOf<Model>::type uniform;

    BodyForce(const Model& m, const std::array<double, 3>& a)
    :
        g{a[0], a[1], a[2]},
        gf{float(a[0]), float(a[1]), float(a[2])},
        uniform(UniformForceOf<Model>::make(m, a))
    {}

    //- g in the precision E
    template<class E>
    const E* of() const
    {
        if constexpr (std::is_same<E, float>::value) return gf;
        else return g;
    }
};


//- One z-y row of the block: unit-stride loads per direction, the lanes
//  of the i loop vectorised (omp simd), stores masked to fluid nodes (a
//  solid node keeps its populations: only boundary fills write them).
//  Solid lanes are computed with rho = 1 so that nothing traps. A: the
//  arithmetic's type (float: Arithmetic::Single).
template<class Model, bool withForce, class T, class A = double>
inline void streamCollideRow
(
    const Model& model,
    const T* const* s,
    T* const* d,
    const std::uint8_t* __restrict fl,
    const double* __restrict Fx,
    const double* __restrict Fy,
    const double* __restrict Fz,
    const BodyForce<Model>& body,
    const int nx
)
{
    using L = D3Q19;
    constexpr int Q = L::Q;
    #pragma omp simd
    for (int i = 0; i < nx; ++i)
    {
        // the stored deviations g = f - w
        A f[Q];
        #pragma GCC unroll 19
        for (int q = 0; q < Q; ++q) f[q] = A(s[q][i]);

        const A* g = body.template of<A>();
        A F[3] = {g[0], g[1], g[2]};
        if (withForce)
        {
            F[0] += A(Fx[i]);
            F[1] += A(Fy[i]);
            F[2] += A(Fz[i]);
        }

        A dRho = 0, mx = 0, my = 0, mz = 0;
        #pragma GCC unroll 19
        for (int q = 0; q < Q; ++q)
        {
            dRho += f[q];
            mx += L::cx[q]*f[q];
            my += L::cy[q]*f[q];
            mz += L::cz[q]*f[q];
        }
        const bool fluid = (fl[i] == FLUID);
        dRho = fluid ? dRho : A(0);
        const A rinv = A(1)/(A(1) + dRho);
        const A u[3] =
        {
            (mx + A(0.5)*F[0])*rinv,
            (my + A(0.5)*F[1])*rinv,
            (mz + A(0.5)*F[2])*rinv
        };

        toPairs(f);
        A out[Q];
        auto put = [&out](const int q, const A v) { out[q] = v; };
        // (the uniform force's terms as the vector path takes them: both
        // paths round alike, which keeps A-B, whose row ends come here
        // without AVX-512, equal to AA)
        if constexpr (!withForce && UniformForceOf<Model>::value)
        {
            model.collide(static_cast<const A*>(f), dRho, u, F, body.uniform, put);
        }
        else
        {
            model.collide(static_cast<const A*>(f), dRho, u, F, put);
        }

        if (fluid)
        {
            #pragma GCC unroll 19
            for (int q = 0; q < Q; ++q) d[q][i] = T(out[q]);
        }
    }
}


#if defined(__AVX512F__) || defined(__AVX__)

//- SIMD lanes of the build machine (GCC vector extensions) and their
//  non-temporal store: populations are written once per step and not read
//  again before the next, so streaming them past the cache saves the
//  write-allocate read (a third of the traffic of an update). Every
//  streaming store writes a whole cache line of one direction: 8 doubles,
//  or in single storage (AVX) 16 floats from two vectors of 8 lanes (the
//  first half waits in a small buffer), since half-line streaming stores
//  to 19 lines at a time do not combine in the write buffers and go to
//  memory as partial writes. With AVX-512 single storage stores each
//  vector through the cache instead: the buffer of 19 halves cost more
//  than the write-allocate reads (A-B single 128^3, 1 thread: 62-66 ->
//  76-84 MLUPS).
#if defined(__AVX512F__)
constexpr int simdWidth = 8;
typedef double simdDouble __attribute__((vector_size(64)));
typedef float simdFloat __attribute__((vector_size(32)));
inline simdFloat toFloat(const simdDouble& v)
{
    const __m256 h = _mm512_cvtpd_ps(reinterpret_cast<const __m512d&>(v));
    return reinterpret_cast<const simdFloat&>(h);
}
inline void streamStore(double* p, const simdDouble& v)
{
    _mm512_stream_pd(p, reinterpret_cast<const __m512d&>(v));
}
//- Lanes set in mask only (the ends of a row), through the cache
inline void maskedStore(double* p, const simdDouble& v, const unsigned mask)
{
    _mm512_mask_storeu_pd(p, __mmask8(mask), reinterpret_cast<const __m512d&>(v));
}
//- Two halves of a line of floats, streamed or (ends of a row) masked
inline void storeLine
(
    float* p, const simdFloat& lo, const simdFloat& hi,
    const bool masked, const unsigned mask
)
{
    const __m512 v = _mm512_castpd_ps
    (
        _mm512_insertf64x4
        (
            _mm512_castpd256_pd512(_mm256_castps_pd(reinterpret_cast<const __m256&>(lo))),
            _mm256_castps_pd(reinterpret_cast<const __m256&>(hi)),
            1
        )
    );
    if (masked) _mm512_mask_storeu_ps(p, __mmask16(mask), v);
    else _mm512_stream_ps(p, v);
}
#define RBC_LBM_MASKED_STORE 1
//- AA: lanes set in mask stored through the cache, unaligned
inline void storeLanes(double* p, const simdDouble& v, const unsigned mask)
{
    _mm512_mask_storeu_pd(p, __mmask8(mask), reinterpret_cast<const __m512d&>(v));
}
inline void storeLanes(float* p, const simdDouble& v, const unsigned mask)
{
    const simdFloat h = toFloat(v);
#if defined(__AVX512VL__)
    _mm256_mask_storeu_ps(p, __mmask8(mask), reinterpret_cast<const __m256&>(h));
#else
    for (int l = 0; l < simdWidth; ++l) if (mask & (1u << l)) p[l] = h[l];
#endif
}
#else
constexpr int simdWidth = 4;
typedef double simdDouble __attribute__((vector_size(32)));
typedef float simdFloat __attribute__((vector_size(16)));
inline simdFloat toFloat(const simdDouble& v)
{
    const __m128 h = _mm256_cvtpd_ps(reinterpret_cast<const __m256d&>(v));
    return reinterpret_cast<const simdFloat&>(h);
}
inline void streamStore(double* p, const simdDouble& v)
{
    _mm256_stream_pd(p, reinterpret_cast<const __m256d&>(v));
}
inline void storeLine
(
    float* p, const simdFloat& lo, const simdFloat& hi,
    const bool, const unsigned
)
{
    _mm256_stream_ps
    (
        p,
        _mm256_set_m128
        (
            reinterpret_cast<const __m128&>(hi), reinterpret_cast<const __m128&>(lo)
        )
    );
}
#endif

#if !defined(__AVX512F__)
//- AA: lanes set in mask stored through the cache, unaligned
inline void storeLanes(double* p, const simdDouble& v, const unsigned mask)
{
    typedef long long M __attribute__((vector_size(32)));
    M m;
    for (int l = 0; l < simdWidth; ++l) m[l] = (mask >> l) & 1 ? -1 : 0;
    _mm256_maskstore_pd
    (
        p, reinterpret_cast<const __m256i&>(m), reinterpret_cast<const __m256d&>(v)
    );
}
inline void storeLanes(float* p, const simdDouble& v, const unsigned mask)
{
    typedef int M __attribute__((vector_size(16)));
    M m;
    for (int l = 0; l < simdWidth; ++l) m[l] = (mask >> l) & 1 ? -1 : 0;
    const simdFloat h = toFloat(v);
    _mm_maskstore_ps
    (
        p, reinterpret_cast<const __m128i&>(m), reinterpret_cast<const __m128&>(h)
    );
}
#endif

//- Nodes per vector step of a row: one vector in double storage, two in
//  single (a whole line of floats)
template<class T>
constexpr int lanesOf() { return std::is_same<T, float>::value ? 2*simdWidth : simdWidth; }

//- Software prefetch of the line of every direction prefetchBytes ahead
//  of node i, into all cache levels. A row reads 19 streams (and AA
//  writes them back), more than the hardware prefetchers of some machines
//  follow: there the loads waited on memory. Measured, AMD EPYC (Zen 5),
//  128^3 TRT, MLUPS without -> with, 1 and 2 threads, median of 3:
//      AA double  129 -> 161-169,  245 -> 326-330
//      AB double   71 ->  86,      106 -> 165
//      AA single  125 -> 148,      213 -> 281-294
//      AB single   47 ->  70-74,    98 -> 153
//  (256, 512 and 1024 bytes ahead tried: 512 is best in double and
//  within the noise of 256 in single; 1024 loses 5%.)
constexpr int prefetchBytes = 512;

template<class T>
[[gnu::always_inline]] inline void prefetchAhead(const T* const* s, const int i)
{
    constexpr int ahead = prefetchBytes/int(sizeof(T));
    #pragma GCC unroll 19
    for (int q = 0; q < D3Q19::Q; ++q) __builtin_prefetch(s[q] + i + ahead, 0, 3);
}

//- The lanes of V from p as they are, unaligned
template<class V, class T>
inline V loadRaw(const T* p)
{
    V v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

inline simdDouble loadU(const double* p) { return loadRaw<simdDouble>(p); }

//- Float lanes widened to double (and back, toFloat) by one instruction
//  each: GCC's __builtin_convertvector splits an 8-lane conversion into
//  two halves joined by inserts and extracts (measured: single storage
//  in cache 100 -> 121 MLUPS on 1 thread)
inline simdDouble loadU(const float* p)
{
#if defined(__AVX512F__)
    const __m512d v = _mm512_cvtps_pd(_mm256_loadu_ps(p));
#else
    const __m256d v = _mm256_cvtps_pd(_mm_loadu_ps(p));
#endif
    return reinterpret_cast<const simdDouble&>(v);
}

//- The fluid lanes of fl[0, simdWidth) as the comparison type of
//  simdDouble (all bits set where fluid): the bytes widened as integers
//  by one instruction, not converted lane by lane to double
typedef long long simdLong __attribute__((vector_size(sizeof(simdDouble))));
inline simdLong fluidLanes(const std::uint8_t* fl)
{
#if defined(__AVX512F__)
    std::uint64_t b;
    std::memcpy(&b, fl, sizeof b);
    const __m512i w = _mm512_cvtepu8_epi64(_mm_cvtsi64_si128(b));
#elif defined(__AVX2__)
    std::uint32_t b;
    std::memcpy(&b, fl, sizeof b);
    const __m256i w = _mm256_cvtepu8_epi64(_mm_cvtsi32_si128(b));
#else
    simdLong v;
    for (int l = 0; l < simdWidth; ++l) v[l] = fl[l];
    const simdLong& w = v;
#endif
    return reinterpret_cast<const simdLong&>(w) == (simdLong{} + static_cast<long long>(FLUID));
}

//- The same as bits, lane l in bit l
inline unsigned fluidBits(const std::uint8_t* fl)
{
    const simdLong f = fluidLanes(fl);
#if defined(__AVX512F__)
    const __m512i m = reinterpret_cast<const __m512i&>(f);
    return _mm512_test_epi64_mask(m, m);
#else
    return unsigned(_mm256_movemask_pd(reinterpret_cast<const __m256d&>(f)));
#endif
}

//- Single arithmetic (Arithmetic::Single): vectors of floats of the same
//  size, twice the lanes, loaded and stored as they are
typedef float simdFloats __attribute__((vector_size(sizeof(simdDouble))));
typedef int simdInt __attribute__((vector_size(sizeof(simdDouble))));

//- What the kernel needs of its vector type V: loads of the stored
//  populations and of the node force, the fluid lanes (as V's comparison
//  type and as bits) and the masked store of V's lanes
template<class V>
struct LaneOps;

template<>
struct LaneOps<simdDouble>
{
    typedef simdLong Mask;
    static constexpr int width = simdWidth;
    template<class T>
    static simdDouble load(const T* p) { return loadU(p); }
    static Mask fluid(const std::uint8_t* fl) { return fluidLanes(fl); }
    static unsigned bits(const std::uint8_t* fl) { return fluidBits(fl); }
    template<class T>
    static void store(T* p, const simdDouble& v, const unsigned mask)
    {
        storeLanes(p, v, mask);
    }
};

template<>
struct LaneOps<simdFloats>
{
    typedef simdInt Mask;
    static constexpr int width = 2*simdWidth;
    static simdFloats load(const float* p) { return loadRaw<simdFloats>(p); }
    //- The node force, rounded to float
    static simdFloats load(const double* p)
    {
#if defined(__AVX512F__)
        const __m256 lo = _mm512_cvtpd_ps(_mm512_loadu_pd(p));
        const __m256 hi = _mm512_cvtpd_ps(_mm512_loadu_pd(p + 8));
        const __m512 v = _mm512_castpd_ps
        (
            _mm512_insertf64x4
            (
                _mm512_castpd256_pd512(_mm256_castps_pd(lo)), _mm256_castps_pd(hi), 1
            )
        );
#else
        const __m256 v = _mm256_set_m128
        (
            _mm256_cvtpd_ps(_mm256_loadu_pd(p + 4)), _mm256_cvtpd_ps(_mm256_loadu_pd(p))
        );
#endif
        return reinterpret_cast<const simdFloats&>(v);
    }
    static Mask fluid(const std::uint8_t* fl)
    {
#if defined(__AVX512F__)
        const __m512i w =
            _mm512_cvtepu8_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(fl)));
#else
        const __m256i w =
            _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(fl)));
#endif
        simdInt b;
        std::memcpy(&b, &w, sizeof b);
        return b == (simdInt{} + int(FLUID));
    }
    static unsigned bits(const std::uint8_t* fl)
    {
        const simdInt f = fluid(fl);
#if defined(__AVX512F__)
        const __m512i m = reinterpret_cast<const __m512i&>(f);
        return _mm512_test_epi32_mask(m, m);
#else
        return unsigned(_mm256_movemask_ps(reinterpret_cast<const __m256&>(f)));
#endif
    }
    static void store(float* p, const simdFloats& v, const unsigned mask)
    {
#if defined(__AVX512F__)
        _mm512_mask_storeu_ps(p, __mmask16(mask), reinterpret_cast<const __m512&>(v));
#else
        simdInt m;
        for (int l = 0; l < width; ++l) m[l] = (mask >> l) & 1 ? -1 : 0;
        _mm256_maskstore_ps
        (
            p, reinterpret_cast<const __m256i&>(m), reinterpret_cast<const __m256&>(v)
        );
#endif
    }
};

//- The moments of the lanes of V from node i on: rho - 1 and u (solid
//  lanes as rho = 1), and the fluid lanes
template<class V = simdDouble>
struct LaneMoments
{
    V dRho;
    V u[3];
    typename LaneOps<V>::Mask fluid;
};

//- The body force, plus the per-node force of the lanes from i on
template<class Model, bool withForce, class V>
[[gnu::always_inline]] inline void laneForce
(
    const double* __restrict Fx,
    const double* __restrict Fy,
    const double* __restrict Fz,
    const BodyForce<Model>& body,
    const int i,
    V* F
)
{
    const auto* g = body.template of<typename ElementOf<V>::type>();
    F[0] = g[0] - V{};
    F[1] = g[1] - V{};
    F[2] = g[2] - V{};
    if (withForce)
    {
        F[0] += LaneOps<V>::load(Fx + i);
        F[1] += LaneOps<V>::load(Fy + i);
        F[2] += LaneOps<V>::load(Fz + i);
    }
}

//- The stored deviations g = f - w of the lanes of V from node i on (as
//  doubles, or as the floats they are): the model takes them as they are
template<class T, class V>
[[gnu::always_inline]] inline void loadLanes
(
    const T* const* s,
    const int i,
    V* f
)
{
    #pragma GCC unroll 19
    for (int q = 0; q < D3Q19::Q; ++q) f[q] = LaneOps<V>::load(s[q] + i);
}

//- The moments of the lanes of V from node i on, their deviations f given
//  and left in pair form (toPairs: the model relaxes the pairs' sums and
//  differences the moments form). pairsOnFma: those sums and differences
//  as fused multiply-adds by 1 and -1, on AVX-512 (elsewhere as
//  additions). Zen 5 converts float to double and back on the adder
//  pipes, so in single storage those are the busier and the multiply-add
//  pipes have room
//  (measured, AA single 128^3, alternating builds: 2 threads 374 -> 416
//  MLUPS, medians of 4; 1 thread 195 -> 199; a block in the second-level
//  cache about 4%); in double, without conversions, the multiply-add pipes
//  are the busier and it lost (in cache 204 -> 162)
template<class Model, bool withForce, bool pairsOnFma = false, class V>
[[gnu::always_inline]] inline LaneMoments<V> laneMoments
(
    V* f,
    const std::uint8_t* __restrict fl,
    const double* __restrict Fx,
    const double* __restrict Fy,
    const double* __restrict Fz,
    const BodyForce<Model>& body,
    const int i
)
{
    using L = D3Q19;
    constexpr int Q = L::Q;
    V F[3];
    laneForce<Model, withForce>(Fx, Fy, Fz, body, i, F);
    // Moments from the sums and differences of opposite pairs (q, q+1),
    // as balanced trees: 39 operations, at most 4 deep (a running sum
    // over the 19 is 18 deep, and its latency, not the arithmetic, bounds
    // the step once the populations are single)
    static_assert
    (
        L::cx[1] == 1 && L::cy[3] == 1 && L::cz[5] == 1
     && L::cx[7] == 1 && L::cy[7] == 1 && L::cx[9] == 1 && L::cy[9] == -1
     && L::cx[11] == 1 && L::cz[11] == 1 && L::cx[13] == 1 && L::cz[13] == -1
     && L::cy[15] == 1 && L::cz[15] == 1 && L::cy[17] == 1 && L::cz[17] == -1,
        "D3Q19 ordering assumed by the moment trees"
    );
    // f in pair form, in place: f[q] = s, f[q + 1] = d of each pair
#if defined(__AVX512F__)
    if constexpr (pairsOnFma)
    {
        // a 1 + b and a (-1) + b, rounded once as a + b: the same bits.
        // The asm hides the ones from GCC, which would fold them back.
        V one = V{} + 1.0, minusOne = V{} - 1.0;
        __asm__("" : "+v"(one), "+v"(minusOne));
        #pragma GCC unroll 9
        for (int q = 1; q < Q; q += 2)
        {
            const V s = mulAdd(f[q], one, f[q + 1]);
            const V d = mulAdd(f[q + 1], minusOne, f[q]);
            f[q] = s;
            f[q + 1] = d;
        }
    }
    else
#endif
    {
        toPairs(f);
    }
    const V* sp = f;        // sp[q]: the sum of pair q (q odd)
    const V* dm = f + 1;    // dm[q]: its difference
    LaneMoments<V> m;
    // rho - 1 = the sum of the deviations (the weights sum to 1; the
    // momentum of the weights is zero)
    V dRho =
        ((f[0] + sp[1]) + (sp[3] + sp[5]))
      + (((sp[7] + sp[9]) + (sp[11] + sp[13])) + (sp[15] + sp[17]));
    const V mx = ((dm[1] + dm[7]) + (dm[9] + dm[11])) + dm[13];
    const V my = ((dm[3] + dm[7]) + (dm[15] + dm[17])) - dm[9];
    const V mz = ((dm[5] + dm[11]) + dm[15]) - (dm[13] + dm[17]);
    m.fluid = LaneOps<V>::fluid(fl + i);
    const V one = V{} + 1.0;
    m.dRho = m.fluid ? dRho : V{};
    const V rinv = one/(one + m.dRho);
    m.u[0] = (mx + 0.5*F[0])*rinv;
    m.u[1] = (my + 0.5*F[1])*rinv;
    m.u[2] = (mz + 0.5*F[2])*rinv;
    return m;
}

//- The relaxation of simdWidth nodes from i on, their deviations f (in
//  pair form, as laneMoments leaves them) and moments given: each stored
//  deviation handed to store(q, f_q - w_q), solid lanes as the rest
//  state 0 (only the boundary fills write, and read, solid nodes)
template<class Model, bool withForce, class V, class Store>
[[gnu::always_inline]] inline void relaxLanes
(
    const Model& model,
    const V* f,
    const double* __restrict Fx,
    const double* __restrict Fy,
    const double* __restrict Fz,
    const BodyForce<Model>& body,
    const int i,
    const LaneMoments<V>& m,
    Store&& store
)
{
    // The force formed again rather than carried in LaneMoments: three
    // more vectors to copy with each pipelined vector's moments cost more
    // (AA single 128^3, alternating builds, 6 rounds: 220 -> 203 MLUPS on
    // 1 thread, 384 -> 380 on 2)
    V F[3];
    laneForce<Model, withForce>(Fx, Fy, Fz, body, i, F);

    auto keep = [&](const int q, const V& v) { store(q, m.fluid ? v : V{}); };
    if constexpr (!withForce && UniformForceOf<Model>::value)
    {
        model.collide(f, m.dRho, m.u, F, body.uniform, keep);
    }
    else
    {
        model.collide(f, m.dRho, m.u, F, keep);
    }
}

//- The lanes of V from node i on: their moments, then their relaxation
template<class Model, bool withForce, class V = simdDouble, class T, class Store>
[[gnu::always_inline]] inline void collideLanes
(
    const Model& model,
    const T* const* s,
    const std::uint8_t* __restrict fl,
    const double* __restrict Fx,
    const double* __restrict Fy,
    const double* __restrict Fz,
    const BodyForce<Model>& body,
    const int i,
    Store&& store
)
{
    V f[D3Q19::Q];
    loadLanes(s, i, f);
    const LaneMoments<V> m =
        laneMoments<Model, withForce>(f, fl, Fx, Fy, Fz, body, i);
    relaxLanes<Model, withForce>(model, f, Fx, Fy, Fz, body, i, m, store);
}

//- lanesOf<T>() nodes from i on, d[q] + i aligned to a line (or, masked,
//  only the lanes set in mask stored, through the cache)
template<class Model, bool withForce, bool masked = false, class T = double>
inline void streamCollideVector
(
    const Model& model,
    const T* const* s,
    T* const* d,
    const std::uint8_t* __restrict fl,
    const double* __restrict Fx,
    const double* __restrict Fy,
    const double* __restrict Fz,
    const BodyForce<Model>& body,
    const int i,
    const unsigned mask = 0
)
{
    if constexpr (std::is_same<T, double>::value)
    {
        collideLanes<Model, withForce>
        (
            model, s, fl, Fx, Fy, Fz, body, i,
            [&](const int q, const simdDouble& sv)
            {
#ifdef RBC_LBM_MASKED_STORE
                if (masked)
                {
                    maskedStore(d[q] + i, sv, mask);
                    return;
                }
#endif
                streamStore(d[q] + i, sv);
            }
        );
    }
    else
    {
#if defined(__AVX512F__)
        const unsigned m0 = masked ? (mask & 0xFFu) : 0xFFu;
        const unsigned m1 = masked ? ((mask >> 8) & 0xFFu) : 0xFFu;
        // both vectors' moments first, then their relaxations (as the AA
        // rows in single storage: the second division overlaps the first
        // relaxation)
        simdDouble f[D3Q19::Q];
        loadLanes(s, i, f);
        const LaneMoments<> mom0 =
            laneMoments<Model, withForce>(f, fl, Fx, Fy, Fz, body, i);
        loadLanes(s, i + simdWidth, f);
        const LaneMoments<> mom1 =
            laneMoments<Model, withForce>(f, fl, Fx, Fy, Fz, body, i + simdWidth);
        // (loaded again, and paired as laneMoments pairs them)
        loadLanes(s, i, f);
        toPairs(f);
        relaxLanes<Model, withForce>
        (
            model, f, Fx, Fy, Fz, body, i, mom0,
            [&](const int q, const simdDouble& sv) { storeLanes(d[q] + i, sv, m0); }
        );
        loadLanes(s, i + simdWidth, f);
        toPairs(f);
        relaxLanes<Model, withForce>
        (
            model, f, Fx, Fy, Fz, body, i + simdWidth, mom1,
            [&](const int q, const simdDouble& sv) { storeLanes(d[q] + i + simdWidth, sv, m1); }
        );
#else
        simdFloat lo[D3Q19::Q];
        collideLanes<Model, withForce>
        (
            model, s, fl, Fx, Fy, Fz, body, i,
            [&](const int q, const simdDouble& sv)
            {
                lo[q] = toFloat(sv);
            }
        );
        collideLanes<Model, withForce>
        (
            model, s, fl, Fx, Fy, Fz, body, i + simdWidth,
            [&](const int q, const simdDouble& sv)
            {
                storeLine
                (
                    d[q] + i, lo[q], toFloat(sv),
                    masked, mask
                );
            }
        );
#endif
    }
}

#endif


//- A whole row: SIMD lanes from the first cache-line boundary of the
//  destination, the two ends as masked vectors (AVX-512) or scalar lanes
template<class Model, bool withForce, class T>
inline void streamCollideFullRow
(
    const Model& model,
    const T* const* s,
    T* const* d,
    const std::uint8_t* fl,
    const double* Fx,
    const double* Fy,
    const double* Fz,
    const BodyForce<Model>& body,
    const int nx
)
{
#if defined(__AVX512F__) || defined(__AVX__)
    constexpr int W = lanesOf<T>();
    int i0 = 0;
    while
    (
        i0 < nx
     && reinterpret_cast<std::uintptr_t>(d[0] + i0) % (W*sizeof(T))
    )
    {
        ++i0;
    }
#ifdef RBC_LBM_MASKED_STORE
    // The ends of the row as vectors too, storing only the row's lanes
    // (lanes outside it read neighbouring rows, inside the allocation)
    if (i0 > 0)
    {
        unsigned mask = 0;
        for (int l = W - i0; l < W; ++l)
        {
            if (i0 - W + l < nx) mask |= 1u << l;
        }
        streamCollideVector<Model, withForce, true, T>
        (
            model, s, d, fl, Fx, Fy, Fz, body, i0 - W, mask
        );
    }
    int i = i0;
    for (; i + W <= nx; i += W)
    {
        prefetchAhead(s, i);
        streamCollideVector<Model, withForce, false, T>
        (
            model, s, d, fl, Fx, Fy, Fz, body, i
        );
    }
    if (i < nx)
    {
        const unsigned mask = (1u << (nx - i)) - 1;
        streamCollideVector<Model, withForce, true, T>
        (
            model, s, d, fl, Fx, Fy, Fz, body, i, mask
        );
    }
#else
    // AVX without masked stores: the ends of the row as scalar lanes
    constexpr int Q = D3Q19::Q;
    auto scalarPart = [&](const int a, const int b)
    {
        if (b <= a) return;
        const T* sa[Q];
        T* da[Q];
        for (int q = 0; q < Q; ++q) { sa[q] = s[q] + a; da[q] = d[q] + a; }
        streamCollideRow<Model, withForce, T>
        (
            model, sa, da, fl + a,
            withForce ? Fx + a : nullptr, withForce ? Fy + a : nullptr,
            withForce ? Fz + a : nullptr, body, b - a
        );
    };
    scalarPart(0, std::min(i0, nx));
    int i = i0;
    for (; i + W <= nx; i += W)
    {
        streamCollideVector<Model, withForce, false, T>
        (
            model, s, d, fl, Fx, Fy, Fz, body, i
        );
    }
    scalarPart(std::max(i, i0), nx);
#endif
#else
    streamCollideRow<Model, withForce, T>(model, s, d, fl, Fx, Fy, Fz, body, nx);
#endif
}


//- A whole row of the AA pattern: s[q] + i and d[q] + i are node i's
//  read and write slots (the same set of slots, so in place). Vectors
//  from i = 0, fluid lanes stored through the cache (the lines were just
//  read), solid lanes not at all. singleArith (single storage only): the
//  arithmetic in float (Arithmetic::Single).
template<class Model, bool withForce, class T, bool singleArith = false>
inline void streamCollideRowAA
(
    const Model& model,
    const T* const* s,
    T* const* d,
    const std::uint8_t* fl,
    const double* Fx,
    const double* Fy,
    const double* Fz,
    const BodyForce<Model>& body,
    const int nx
)
{
#if defined(__AVX512F__) || defined(__AVX__)
    // The lanes: doubles, or with single arithmetic the floats as they are
    // stored, twice as many (Arithmetic::Single)
    static_assert(!singleArith || std::is_same<T, float>::value, "single arithmetic in single storage");
    typedef std::conditional_t<singleArith, simdFloats, simdDouble> V;
    constexpr int W = LaneOps<V>::width;
    // the fluid lanes of the vector at i that lie in the row
    auto mask = [&](const int i)
    {
        return
            LaneOps<V>::bits(fl + i)
          & (i + W <= nx ? (1u << W) - 1 : (1u << (nx - i)) - 1);
    };
    if constexpr (std::is_same<T, float>::value && !singleArith)
    {
        // The deviations the moments converted (in pair form, as the
        // moments leave them), kept for the relaxation of the step after
        // (two sets, used in turn), instead of loaded
        // and converted again: 19 conversions fewer per vector, for 19
        // stores and loads of the first-level cache (measured with
        // pairsOnFma below, AA single 128^3, alternating builds, 2
        // threads: 374 -> 416 MLUPS, medians of 4; in cache about 5% of
        // it)
        alignas(64) simdDouble held[2][D3Q19::Q];
        // (the two steps always inlined: as calls, the kernel's vectors
        // go through the stack)
        auto relax =
            [&](const int i, const unsigned m, const LaneMoments<>& mom, const simdDouble* f)
            __attribute__((always_inline))
        {
            relaxLanes<Model, withForce>
            (
                model, f, Fx, Fy, Fz, body, i, mom,
                [&](const int q, const simdDouble& sv)
                {
                    storeLanes(d[q] + i, sv, m);
                }
            );
        };
        auto moments = [&](const int i, simdDouble* f) __attribute__((always_inline))
        {
            loadLanes(s, i, f);
            return laneMoments<Model, withForce, true>(f, fl, Fx, Fy, Fz, body, i);
        };
        // Single storage, software-pipelined: the moments of the next
        // vector (its loads, conversions and division) come before the
        // relaxation of this one.
        // Measured, 128^3 AA TRT, alternating builds, 4 rounds: 165-170
        // -> 192-205 MLUPS on 1 thread, 325-337 -> 378-394 on 2; in
        // double it lost on 2 threads (271-284 -> 224-254) and gained
        // nothing on 1, so double takes one vector at a time.
        if (nx <= 0) return;
        LaneMoments<> mom = moments(0, held[0]);
        int i = 0, h = 0;
        for (; i + simdWidth < nx; i += simdWidth)
        {
            const unsigned m = mask(i);
            if (i % (2*simdWidth) == 0) prefetchAhead(s, i);
            const LaneMoments<> next = moments(i + simdWidth, held[h ^ 1]);
            if (m) relax(i, m, mom, held[h]);
            mom = next;
            h ^= 1;
        }
        const unsigned m = mask(i);
        if (i % (2*simdWidth) == 0) prefetchAhead(s, i);
        if (m) relax(i, m, mom, held[h]);
    }
    else
    {
        // One vector at a time: double storage, and single arithmetic,
        // whose floats need no conversions and half the operations per
        // node (measured, 128^3 TRT: 1 thread 282-290 MLUPS against
        // 208-214 with double arithmetic and 145-150 in double storage; 2
        // threads 540-557 against 409-427 and 275-285). Pipelined as the
        // double-arithmetic single rows above, single arithmetic lost
        // (alternating builds, 128^3 1 thread 269-290 -> 257-262, in cache
        // 246-277 -> 206-227)
        for (int i = 0; i < nx; i += W)
        {
            const unsigned m = mask(i);
            prefetchAhead(s, i);
            if (!m) continue;
            collideLanes<Model, withForce, V>
            (
                model, s, fl, Fx, Fy, Fz, body, i,
                [&](const int q, const V& sv)
                {
                    LaneOps<V>::store(d[q] + i, sv, m);
                }
            );
        }
    }
#else
    typedef std::conditional_t<singleArith, float, double> A;
    streamCollideRow<Model, withForce, T, A>(model, s, d, fl, Fx, Fy, Fz, body, nx);
#endif
}


//- The step over the rows; aa: 0 (A-B: stream-collide src -> dst with
//  streaming stores), 1 (AA even step, dst == src: each node's own slots,
//  written to the opposite directions), 2 (AA odd step: read from the
//  neighbours' opposite slots, written to the neighbours)
template<class Model, class T>
void streamCollideKernel
(
    const Model& model,
    Block& B,
    const T* src,
    T* dst,
    const std::array<double, 3>& g,
    const int aa = 0
)
{
    using L = D3Q19;
    constexpr int Q = L::Q;

    const std::size_t nn = B.nNodes();
    const std::uint8_t* flag = B.flags().data();
    const double* Fn = B.hasForce() ? B.force().data() : nullptr;
    const std::uint8_t* forced = B.hasForce() ? B.forceRows().data() : nullptr;

    std::ptrdiff_t off[Q];
    for (int q = 0; q < Q; ++q) off[q] = B.offset(q);

    const int nx = B.n()[0];
    const int ny = B.n()[1];
    const int nz = B.n()[2];
    const BodyForce<Model> body(model, g);

    // The moment taps (Block::addMomentTap): with AA the populations a
    // row stores go through the cache, so after the next row the 19 of
    // each tap are read back from the first-level cache and summed as a
    // fill sums them (the stored values, w_q added, in direction order;
    // no other node writes those slots in the sweep). A-B streams its
    // stores past the cache: there the fills read the populations
    const bool taps = aa != 0 && Block::recordTaps && B.hasTaps();
    // (single arithmetic: AA in single storage, Block::setArithmetic)
    const bool singleArith =
        std::is_same<T, float>::value && aa != 0 && B.arithmetic() == Arithmetic::Single;
    if (taps) B.indexTaps();
    std::array<double, 4>* tapSums = taps ? B.tapSumsData() : nullptr;

    // (a small block on one thread: split between cores, its step costs
    // more than the work it shares, and its lines then sit in two caches)
    // (the region's futex call saved on one thread: parallelRegion.H)
    parallelRegion(nn >= Block::threadedNodes, [&]()
    {
    struct PendingTaps
    {
        const Block::MomentTap* begin = nullptr;
        const Block::MomentTap* end = nullptr;
        T* d[Q];
    } pending;
    auto sumTaps = [&](const PendingTaps& p)
    {
        for (const Block::MomentTap* t = p.begin; t != p.end; ++t)
        {
            double m[4] = {0, 0, 0, 0};
            #pragma GCC unroll 19
            for (int q = 0; q < Q; ++q)
            {
                const double v = double(p.d[q][t->i]) + L::w[q];
                m[0] += v;
                m[1] += L::cx[q]*v;
                m[2] += L::cy[q]*v;
                m[3] += L::cz[q]*v;
            }
            tapSums[t->slot] = {m[0], m[1], m[2], m[3]};
        }
    };
    #pragma omp for collapse(2) schedule(static) nowait
    for (int k = 0; k < nz; ++k)
    {
        for (int j = 0; j < ny; ++j)
        {
            const std::size_t row = B.index(0, j, k);
            const T* s[Q];
            T* d[Q];
            for (int q = 0; q < Q; ++q)
            {
                const int o = L::opp[q];
                if (aa == 0)
                {
                    s[q] = src + q*nn + row - off[q];
                    d[q] = dst + q*nn + row;
                }
                else if (aa == 1)
                {
                    s[q] = src + q*nn + row;
                    d[q] = dst + o*nn + row;
                }
                else
                {
                    s[q] = src + o*nn + row - off[q];
                    d[q] = dst + q*nn + row + off[q];
                }
            }
            // (the force of a row that holds none is not read)
            const bool withForce = Fn && forced[std::size_t(k)*std::size_t(ny) + std::size_t(j)];
            const double* fx = withForce ? Fn + row : nullptr;
            const double* fy = withForce ? Fn + nn + row : nullptr;
            const double* fz = withForce ? Fn + 2*nn + row : nullptr;
            if (aa == 0)
            {
                if (withForce)
                {
                    streamCollideFullRow<Model, true, T>
                    (
                        model, s, d, flag + row, fx, fy, fz,
                        body, nx
                    );
                }
                else
                {
                    streamCollideFullRow<Model, false, T>
                    (
                        model, s, d, flag + row, fx, fy, fz,
                        body, nx
                    );
                }
            }
            else if (singleArith)
            {
                if constexpr (std::is_same<T, float>::value)
                {
                    if (withForce)
                    {
                        streamCollideRowAA<Model, true, T, true>
                        (
                            model, s, d, flag + row, fx, fy, fz, body, nx
                        );
                    }
                    else
                    {
                        streamCollideRowAA<Model, false, T, true>
                        (
                            model, s, d, flag + row, fx, fy, fz, body, nx
                        );
                    }
                }
            }
            else if (withForce)
            {
                streamCollideRowAA<Model, true, T>
                (
                    model, s, d, flag + row, fx, fy, fz, body, nx
                );
            }
            else
            {
                streamCollideRowAA<Model, false, T>
                (
                    model, s, d, flag + row, fx, fy, fz, body, nx
                );
            }
            if (taps)
            {
                // the previous row's taps: read back right after their
                // own row, one tap per row cost a quarter of the sweep
                // (128^3, 1 thread; loads of lanes that masked stores
                // have just written wait for those stores)
                sumTaps(pending);
                const std::size_t r = std::size_t(k)*std::size_t(ny) + std::size_t(j);
                pending.begin = B.rowTapsBegin(r);
                pending.end = B.rowTapsEnd(r);
                for (int q = 0; q < Q; ++q) pending.d[q] = d[q];
            }
        }
    }
    sumTaps(pending);
    #pragma omp barrier
#if defined(__AVX512F__) || defined(__AVX__)
    _mm_sfence();   // the streamed stores are visible before the next step
#endif
    });
    B.setTapsFresh(taps);
}


//- The step on a block in its storage (double or single), then the swap
template<class Model>
void streamCollideKernel
(
    const Model& model,
    Block& B,
    const std::array<double, 3>& g
)
{
    const int aa = B.scheme() == Scheme::AA ? 1 + B.parity() : 0;
    B.visitStorage
    (
        [&](auto cur, auto next)
        {
            streamCollideKernel(model, B, cur.p, next.p, g, aa);
        }
    );
    B.swap();
}

} // End namespace lbm
} // End namespace rbc


//- Register a collision model class under a name, with its kernel
#define RBC_LBM_REGISTER_COLLISION(Class, Name)                              \
    namespace                                                               \
    {                                                                       \
        class Class##Selected : public ::rbc::lbm::CollisionModel           \
        {                                                                   \
            ::rbc::lbm::Class model_;                                                 \
        public:                                                             \
            explicit Class##Selected(const ::rbc::lbm::Options& o)          \
            : CollisionModel(o), model_(o) {}                               \
            std::string type() const override { return Name; }              \
            void streamCollide                                              \
            (                                                               \
                ::rbc::lbm::Block& b,                                       \
                const std::array<double, 3>& g                              \
            ) const override                                                \
            {                                                               \
                ::rbc::lbm::streamCollideKernel(model_, b, g);              \
            }                                                               \
        };                                                                  \
        const bool Class##Registered = ::rbc::lbm::CollisionModel::add      \
        (                                                                   \
            Name,                                                           \
            [](const ::rbc::lbm::Options& o)                                \
            {                                                               \
                return std::unique_ptr<::rbc::lbm::CollisionModel>          \
                (new Class##Selected(o));                                   \
            }                                                               \
        );                                                                  \
    }

#endif
