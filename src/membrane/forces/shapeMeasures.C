#include "shapeMeasures.H"
#include "vec4.H"

#include <cmath>

namespace rbc
{
namespace membrane
{

void Shape::measure(const TriMesh& mesh, const Points& xx)
{
    x = &xx;
    const std::size_t nt = mesh.triangles().size();
    mx.resize(nt);
    my.resize(nt);
    mz.resize(nt);
    twoS.resize(nt);
    const int* T = triangleVertices(mesh);
    const double* X = coordinates(xx);
    double* Mx = mx.data();
    double* My = my.data();
    double* Mz = mz.data();
    double* A2 = twoS.data();
    double S = 0, V = 0;
    #pragma omp simd reduction(+:S, V)
    for (std::size_t t = 0; t < nt; ++t)
    {
        const int a = 3*T[3*t], b = 3*T[3*t + 1], c = 3*T[3*t + 2];
        const double ux = X[b] - X[a], uy = X[b + 1] - X[a + 1], uz = X[b + 2] - X[a + 2];
        const double vx = X[c] - X[a], vy = X[c + 1] - X[a + 1], vz = X[c + 2] - X[a + 2];
        const double m0 = uy*vz - uz*vy;
        const double m1 = uz*vx - ux*vz;
        const double m2 = ux*vy - uy*vx;
        Mx[t] = m0;
        My[t] = m1;
        Mz[t] = m2;
        const double l = std::sqrt(m0*m0 + m1*m1 + m2*m2);
        A2[t] = l;
        S += l;
        // A.(B x C) = A.((B - A) x (C - A))
        V += X[a]*m0 + X[a + 1]*m1 + X[a + 2]*m2;
    }
    surface = 0.5*S;
    volume = V/6;

    const std::size_t ne = mesh.edges().size();
    ex.resize(ne);
    ey.resize(ne);
    ez.resize(ne);
    le2.resize(ne);
    const int* E = edgeVertices(mesh);
    double* Ex = ex.data();
    double* Ey = ey.data();
    double* Ez = ez.data();
    double* L2 = le2.data();
    #pragma omp simd
    for (std::size_t e = 0; e < ne; ++e)
    {
        const int a = 3*E[2*e], b = 3*E[2*e + 1];
        const double dx = X[b] - X[a], dy = X[b + 1] - X[a + 1], dz = X[b + 2] - X[a + 2];
        Ex[e] = dx;
        Ey[e] = dy;
        Ez[e] = dz;
        L2[e] = dx*dx + dy*dy + dz*dz;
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

        // c w_k + d m on vertex k, w_k = (x_k - centroid)/rms distance
        #pragma omp simd
        for (std::size_t t = 0; t < nt; ++t)
        {
            const int a = 3*T[3*t], b = 3*T[3*t + 1], e = 3*T[3*t + 2];
            const double tx = (X[a] + X[b] + X[e])*(1.0/3);
            const double ty = (X[a + 1] + X[b + 1] + X[e + 1])*(1.0/3);
            const double tz = (X[a + 2] + X[b + 2] + X[e + 2])*(1.0/3);
            const double d0x = X[a] - tx, d0y = X[a + 1] - ty, d0z = X[a + 2] - tz;
            const double d1x = X[b] - tx, d1y = X[b + 1] - ty, d1z = X[b + 2] - tz;
            const double d2x = X[e] - tx, d2y = X[e + 1] - ty, d2z = X[e + 2] - tz;
            const double q =
                d0x*d0x + d0y*d0y + d0z*d0z + d1x*d1x + d1y*d1y + d1z*d1z
              + d2x*d2x + d2y*d2y + d2z*d2z;
            // (no area term: no weight, and none of 0/0 on a collapsed
            // triangle)
            const double k = c[t] == 0 ? 0.0 : c[t]/std::sqrt(q*(1.0/3));
            const double nx = d[t]*Mx[t], ny = d[t]*My[t], nz = d[t]*Mz[t];
            w[t] = k*d0x + nx;
            w[1*nt + t] = k*d0y + ny;
            w[2*nt + t] = k*d0z + nz;
            w[3*nt + t] = k*d1x + nx;
            w[4*nt + t] = k*d1y + ny;
            w[5*nt + t] = k*d1z + nz;
            w[6*nt + t] = k*d2x + nx;
            w[7*nt + t] = k*d2y + ny;
            w[8*nt + t] = k*d2z + nz;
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

} // End namespace membrane
} // End namespace rbc
