// (first, before Eigen includes it: GCC 12's false warnings from its own
// AVX-512 headers silenced, as the lattice's simdIntrinsics.H does, which
// this library must not include)
#ifdef __AVX512F__
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>
#pragma GCC diagnostic pop
#endif
#include "shapeMeasures.H"
#include "vec4.H"

#include <cmath>


namespace rbc
{
namespace membrane
{

namespace
{

#define RBC_INLINE __attribute__((always_inline)) inline

//- Resize each array to n
template<class... V>
void resizeAll(const std::size_t n, V&... v)
{
    (v.resize(n), ...);
}

//- Triangle ABC: m = (B - A) x (C - A), |m| and A.m
RBC_INLINE void triangleMeasure
(
    const double ax, const double ay, const double az,
    const double bx, const double by, const double bz,
    const double cx, const double cy, const double cz,
    double& m0, double& m1, double& m2, double& l, double& v
)
{
    const double ux = bx - ax, uy = by - ay, uz = bz - az;
    const double vx = cx - ax, vy = cy - ay, vz = cz - az;
    m0 = uy*vz - uz*vy;
    m1 = uz*vx - ux*vz;
    m2 = ux*vy - uy*vx;
    l = std::sqrt(m0*m0 + m1*m1 + m2*m2);
    // A.(B x C) = A.((B - A) x (C - A))
    v = ax*m0 + ay*m1 + az*m2;
}

//- Edge AB: B - A, its squared length and its length
RBC_INLINE void edgeMeasure
(
    const double ax, const double ay, const double az,
    const double bx, const double by, const double bz,
    double& dx, double& dy, double& dz, double& l2, double& l
)
{
    dx = bx - ax;
    dy = by - ay;
    dz = bz - az;
    l2 = dx*dx + dy*dy + dz*dz;
    l = std::sqrt(l2);
}

//- The vertex forces of triangle ABC with area coefficient c, normal
//  coefficient d and triangle vector m: c w_k + d m on vertex k,
//  w_k = (x_k - centroid)/rms distance; w_(3 k + a)
RBC_INLINE void triangleForces
(
    const double ax, const double ay, const double az,
    const double bx, const double by, const double bz,
    const double cx, const double cy, const double cz,
    const double c, const double d,
    const double mx, const double my, const double mz,
    double& w0, double& w1, double& w2, double& w3, double& w4,
    double& w5, double& w6, double& w7, double& w8
)
{
    const double tx = (ax + bx + cx)*(1.0/3);
    const double ty = (ay + by + cy)*(1.0/3);
    const double tz = (az + bz + cz)*(1.0/3);
    const double d0x = ax - tx, d0y = ay - ty, d0z = az - tz;
    const double d1x = bx - tx, d1y = by - ty, d1z = bz - tz;
    const double d2x = cx - tx, d2y = cy - ty, d2z = cz - tz;
    const double q =
        d0x*d0x + d0y*d0y + d0z*d0z + d1x*d1x + d1y*d1y + d1z*d1z
      + d2x*d2x + d2y*d2y + d2z*d2z;
    // (no area term: no weight, and none of 0/0 on a collapsed triangle)
    const double k = c == 0 ? 0.0 : c/std::sqrt(q*(1.0/3));
    const double nx = d*mx, ny = d*my, nz = d*mz;
    w0 = k*d0x + nx;
    w1 = k*d0y + ny;
    w2 = k*d0z + nz;
    w3 = k*d1x + nx;
    w4 = k*d1y + ny;
    w5 = k*d1z + nz;
    w6 = k*d2x + nx;
    w7 = k*d2y + ny;
    w8 = k*d2z + nz;
}

//- The 8 x 8 doubles r[l][0..8) as columns: c[j].v[l] = r[l][j] (the
//  lanes of a batch from its cells' arrays, and back)
RBC_BATCH_VECTORS inline void transpose8(const double* const r[8], Lanes c[8])
{
#ifdef __AVX512F__
    __m512d a[8], b[8];
    for (int l = 0; l < 8; ++l) a[l] = _mm512_loadu_pd(r[l]);
    // pairs of rows interleaved, then pairs of pairs, then the halves
    for (int l = 0; l < 8; l += 2)
    {
        b[l] = _mm512_unpacklo_pd(a[l], a[l + 1]);
        b[l + 1] = _mm512_unpackhi_pd(a[l], a[l + 1]);
    }
    const __m512i lo = _mm512_set_epi64(13, 12, 5, 4, 9, 8, 1, 0);
    const __m512i hi = _mm512_set_epi64(15, 14, 7, 6, 11, 10, 3, 2);
    for (int q = 0; q < 8; q += 4)
    {
        for (int o = 0; o < 2; ++o)
        {
            a[q + o] = _mm512_permutex2var_pd(b[q + o], lo, b[q + 2 + o]);
            a[q + 2 + o] = _mm512_permutex2var_pd(b[q + o], hi, b[q + 2 + o]);
        }
    }
    // a[0]: column 0 (rows 0-3) and 4 (rows 0-3); a[1]: 1 and 5; a[2]: 2
    // and 6; a[3]: 3 and 7; a[4..7] the same of rows 4-7
    for (int j = 0; j < 4; ++j)
    {
        _mm512_store_pd(c[j].v, _mm512_shuffle_f64x2(a[j], a[4 + j], 0x44));
        _mm512_store_pd(c[4 + j].v, _mm512_shuffle_f64x2(a[j], a[4 + j], 0xEE));
    }
#else
    for (int j = 0; j < 8; ++j)
    {
        for (int l = 0; l < 8; ++l) c[j].v[l] = r[l][j];
    }
#endif
}

} // End unnamed namespace


void Shape::measure(const TriMesh& mesh, const Points& xx)
{
    x = &xx;
    const std::size_t nt = mesh.triangles().size();
    resizeAll(nt, mx, my, mz, twoS);
    const int* T = triangleVertices(mesh);
    const double* X = coordinates(xx);
    double* Mx = mx.data();
    double* My = my.data();
    double* Mz = mz.data();
    double* A2 = twoS.data();
    // (S and V in 8 partial sums, t mod 8, the last nt mod 8 triangles
    // added to the first, then the 8 added in order: the order GCC gave
    // the vectorised reduction this replaces, spelled out so that the
    // batched measure sums alike)
    double Sp[8] = {0, 0, 0, 0, 0, 0, 0, 0}, Vp[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    const std::size_t nt8 = nt - nt % 8;
    auto triangle = [&](const std::size_t t, double& Sl, double& Vl)
    {
        const int a = 3*T[3*t], b = 3*T[3*t + 1], c = 3*T[3*t + 2];
        double l, v;
        triangleMeasure
        (
            X[a], X[a + 1], X[a + 2], X[b], X[b + 1], X[b + 2],
            X[c], X[c + 1], X[c + 2], Mx[t], My[t], Mz[t], l, v
        );
        A2[t] = l;
        Sl += l;
        Vl += v;
    };
    for (std::size_t t0 = 0; t0 < nt8; t0 += 8)
    {
        #pragma omp simd
        for (int l = 0; l < 8; ++l) triangle(t0 + std::size_t(l), Sp[l], Vp[l]);
    }
    for (std::size_t t = nt8; t < nt; ++t) triangle(t, Sp[0], Vp[0]);
    double S = 0, V = 0;
    for (int l = 0; l < 8; ++l)
    {
        S += Sp[l];
        V += Vp[l];
    }
    surface = 0.5*S;
    volume = V/6;

    const std::size_t ne = mesh.edges().size();
    resizeAll(ne, ex, ey, ez, le2, le);
    const int* E = edgeVertices(mesh);
    double* Ex = ex.data();
    double* Ey = ey.data();
    double* Ez = ez.data();
    double* L2 = le2.data();
    double* L1 = le.data();
    #pragma omp simd
    for (std::size_t e = 0; e < ne; ++e)
    {
        const int a = 3*E[2*e], b = 3*E[2*e + 1];
        edgeMeasure
        (
            X[a], X[a + 1], X[a + 2], X[b], X[b + 1], X[b + 2],
            Ex[e], Ey[e], Ez[e], L2[e], L1[e]
        );
    }
}


double* ForceSum::areaCoefficients(const std::size_t nt)
{
    if (!hasArea_) area_.assign(nt, 0.0);
    hasArea_ = true;
    return area_.data();
}


double* ForceSum::normalCoefficients(const std::size_t nt)
{
    if (!hasNormal_) normal_.assign(nt, 0.0);
    hasNormal_ = true;
    return normal_.data();
}


void ForceSum::apply(const TriMesh& mesh, const Shape& s)
{
    double* P = acc_.data();
    if (hasArea_ || hasNormal_)
    {
        const std::size_t nt = mesh.triangles().size();
        if (!hasArea_) area_.assign(nt, 0.0);
        if (!hasNormal_) normal_.assign(nt, 0.0);
        work_.resize(9*nt);
        const int* T = triangleVertices(mesh);
        const double* X = coordinates(*s.x);
        const double* c = area_.data();
        const double* d = normal_.data();
        const double* Mx = s.mx.data();
        const double* My = s.my.data();
        const double* Mz = s.mz.data();
        double* w = work_.data();

        #pragma omp simd
        for (std::size_t t = 0; t < nt; ++t)
        {
            const int a = 3*T[3*t], b = 3*T[3*t + 1], e = 3*T[3*t + 2];
            triangleForces
            (
                X[a], X[a + 1], X[a + 2], X[b], X[b + 1], X[b + 2],
                X[e], X[e + 1], X[e + 2], c[t], d[t], Mx[t], My[t], Mz[t],
                w[t], w[nt + t], w[2*nt + t], w[3*nt + t], w[4*nt + t],
                w[5*nt + t], w[6*nt + t], w[7*nt + t], w[8*nt + t]
            );
        }
        for (std::size_t t = 0; t < nt; ++t)
        {
            for (int v = 0; v < 3; ++v)
            {
                const Vec4d f =
                    {w[(3*v)*nt + t], w[(3*v + 1)*nt + t], w[(3*v + 2)*nt + t], 0};
                add4(P + 4*T[3*t + v], f);
            }
        }
    }
    double* F = F_->front().data();
    const std::size_t np = F_->size();
    for (std::size_t p = 0; p < np; ++p)
    {
        F[3*p] += P[4*p];
        F[3*p + 1] += P[4*p + 1];
        F[3*p + 2] += P[4*p + 2];
    }
}


// * * * * * * * * * * * * * * * * Batches  * * * * * * * * * * * * * * * //

RBC_BATCH_VECTORS void ShapeBatch::measure(const TriMesh& mesh, const Points* const x[], const int nc)
{
    constexpr int L = batchLanes;
    n = nc;
    const std::size_t np = x[0]->size();
    X.resize(3*np);
    {
        const double* xl[L];
        for (int l = 0; l < L; ++l) xl[l] = coordinates(*x[l < nc ? l : 0]);
        std::size_t i = 0;
        for (; i + 8 <= 3*np; i += 8)
        {
            const double* r[8];
            for (int l = 0; l < 8; ++l) r[l] = xl[l] + i;
            transpose8(r, X.data() + i);
        }
        for (; i < 3*np; ++i)
        {
            for (int l = 0; l < L; ++l) X[i].v[l] = xl[l][i];
        }
    }

    const std::size_t nt = mesh.triangles().size();
    resizeAll(nt, mx, my, mz, twoS);
    const int* T = triangleVertices(mesh);
    const Lanes* P = X.data();
    Lanes Sp[8] = {}, Vp[8] = {};
    const std::size_t nt8 = nt - nt % 8;
    for (std::size_t t = 0; t < nt; ++t)
    {
        const Lanes* A = P + 3*T[3*t];
        const Lanes* B = P + 3*T[3*t + 1];
        const Lanes* C = P + 3*T[3*t + 2];
        Lanes& Sl = Sp[t < nt8 ? t % 8 : 0];
        Lanes& Vl = Vp[t < nt8 ? t % 8 : 0];
        #pragma omp simd
        for (int l = 0; l < L; ++l)
        {
            double len, v;
            triangleMeasure
            (
                A[0].v[l], A[1].v[l], A[2].v[l], B[0].v[l], B[1].v[l], B[2].v[l],
                C[0].v[l], C[1].v[l], C[2].v[l],
                mx[t].v[l], my[t].v[l], mz[t].v[l], len, v
            );
            twoS[t].v[l] = len;
            Sl.v[l] += len;
            Vl.v[l] += v;
        }
    }
    for (int l = 0; l < L; ++l)
    {
        double S = 0, V = 0;
        for (int k = 0; k < 8; ++k)
        {
            S += Sp[k].v[l];
            V += Vp[k].v[l];
        }
        surface.v[l] = 0.5*S;
        volume.v[l] = V/6;
    }

    const std::size_t ne = mesh.edges().size();
    resizeAll(ne, ex, ey, ez, le2, le);
    const int* E = edgeVertices(mesh);
    for (std::size_t e = 0; e < ne; ++e)
    {
        const Lanes* A = P + 3*E[2*e];
        const Lanes* B = P + 3*E[2*e + 1];
        #pragma omp simd
        for (int l = 0; l < L; ++l)
        {
            edgeMeasure
            (
                A[0].v[l], A[1].v[l], A[2].v[l], B[0].v[l], B[1].v[l], B[2].v[l],
                ex[e].v[l], ey[e].v[l], ez[e].v[l], le2[e].v[l], le[e].v[l]
            );
        }
    }
}


void ForceSumBatch::reset(const std::size_t nPoints)
{
    hasArea_ = hasNormal_ = false;
    acc_.assign(3*nPoints, Lanes{});
}


double* ForceSumBatch::areaCoefficients(const std::size_t nt)
{
    if (!hasArea_) area_.assign(nt, Lanes{});
    hasArea_ = true;
    return area_.front().v;
}


double* ForceSumBatch::normalCoefficients(const std::size_t nt)
{
    if (!hasNormal_) normal_.assign(nt, Lanes{});
    hasNormal_ = true;
    return normal_.front().v;
}


RBC_BATCH_VECTORS void ForceSumBatch::addToEvery
(
    double* c,
    const std::size_t nt,
    const Lanes& k
)
{
    for (std::size_t t = 0; t < nt; ++t)
    {
        #pragma omp simd
        for (int l = 0; l < batchLanes; ++l) c[t*batchLanes + l] += k.v[l];
    }
}


RBC_BATCH_VECTORS void ForceSumBatch::apply(const TriMesh& mesh, const ShapeBatch& s, Points* const F[])
{
    constexpr int L = batchLanes;
    Lanes* P = acc_.data();
    if (hasArea_ || hasNormal_)
    {
        const std::size_t nt = mesh.triangles().size();
        if (!hasArea_) area_.assign(nt, Lanes{});
        if (!hasNormal_) normal_.assign(nt, Lanes{});
        const int* T = triangleVertices(mesh);
        const Lanes* X = s.X.data();
        for (std::size_t t = 0; t < nt; ++t)
        {
            const int ia = 3*T[3*t], ib = 3*T[3*t + 1], ic = 3*T[3*t + 2];
            const Lanes* A = X + ia;
            const Lanes* B = X + ib;
            const Lanes* C = X + ic;
            Lanes* Pa = P + ia;
            Lanes* Pb = P + ib;
            Lanes* Pc = P + ic;
            const Lanes& c = area_[t];
            const Lanes& d = normal_[t];
            #pragma omp simd
            for (int l = 0; l < L; ++l)
            {
                double w[9];
                triangleForces
                (
                    A[0].v[l], A[1].v[l], A[2].v[l], B[0].v[l], B[1].v[l], B[2].v[l],
                    C[0].v[l], C[1].v[l], C[2].v[l], c.v[l], d.v[l],
                    s.mx[t].v[l], s.my[t].v[l], s.mz[t].v[l],
                    w[0], w[1], w[2], w[3], w[4], w[5], w[6], w[7], w[8]
                );
                for (int k = 0; k < 3; ++k)
                {
                    Pa[k].v[l] += w[k];
                    Pb[k].v[l] += w[3 + k];
                    Pc[k].v[l] += w[6 + k];
                }
            }
        }
    }
    const std::size_t n3 = acc_.size();
    double* f[L];
    for (int l = 0; l < L; ++l) f[l] = F[l < s.n ? l : 0]->front().data();
    std::size_t i = 0;
    for (; i + 8 <= n3; i += 8)
    {
        // the 8 lanes' forces of values i .. i + 7, as rows
        const double* r[8];
        for (int k = 0; k < 8; ++k) r[k] = P[i + std::size_t(k)].v;
        Lanes row[8];
        transpose8(r, row);
        for (int l = 0; l < s.n; ++l)
        {
            #pragma omp simd
            for (int k = 0; k < 8; ++k) f[l][i + std::size_t(k)] += row[l].v[k];
        }
    }
    for (; i < n3; ++i)
    {
        for (int l = 0; l < s.n; ++l) f[l][i] += P[i].v[l];
    }
}

} // End namespace membrane
} // End namespace rbc
