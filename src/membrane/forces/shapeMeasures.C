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
    for (std::vector<double>* c : {&ux, &uy, &uz, &vx, &vy, &vz}) c->resize(nt);
    const int* T = triangleVertices(mesh);
    const double* X = coordinates(xx);
    double* Mx = mx.data();
    double* My = my.data();
    double* Mz = mz.data();
    double* A2 = twoS.data();
    double* Ux = ux.data();
    double* Uy = uy.data();
    double* Uz = uz.data();
    double* Wx = vx.data();
    double* Wy = vy.data();
    double* Wz = vz.data();
    double S = 0, V = 0;
    #pragma omp simd reduction(+:S, V)
    for (std::size_t t = 0; t < nt; ++t)
    {
        const int a = 3*T[3*t], b = 3*T[3*t + 1], c = 3*T[3*t + 2];
        const double u0 = X[b] - X[a], u1 = X[b + 1] - X[a + 1], u2 = X[b + 2] - X[a + 2];
        const double v0 = X[c] - X[a], v1 = X[c + 1] - X[a + 1], v2 = X[c + 2] - X[a + 2];
        Ux[t] = u0;
        Uy[t] = u1;
        Uz[t] = u2;
        Wx[t] = v0;
        Wy[t] = v1;
        Wz[t] = v2;
        const double m0 = u1*v2 - u2*v1;
        const double m1 = u2*v0 - u0*v2;
        const double m2 = u0*v1 - u1*v0;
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
        const double* Ux = s.ux.data();
        const double* Uy = s.uy.data();
        const double* Uz = s.uz.data();
        const double* Wx = s.vx.data();
        const double* Wy = s.vy.data();
        const double* Wz = s.vz.data();
        const double* c = area_.data();
        const double* d = normal_.data();
        const double* Mx = s.mx.data();
        const double* My = s.my.data();
        const double* Mz = s.mz.data();
        double* w = work_.data();

        // c w_k + d m on vertex k, w_k = (x_k - centroid)/rms distance;
        // from the sides u = B - A, v = C - A of the shape (no gathers):
        // A - T = -(u + v)/3, B - T = (2u - v)/3, C - T = (2v - u)/3
        #pragma omp simd
        for (std::size_t t = 0; t < nt; ++t)
        {
            constexpr double third = 1.0/3;
            const double d0x = -(Ux[t] + Wx[t])*third;
            const double d0y = -(Uy[t] + Wy[t])*third;
            const double d0z = -(Uz[t] + Wz[t])*third;
            const double d1x = (2*Ux[t] - Wx[t])*third;
            const double d1y = (2*Uy[t] - Wy[t])*third;
            const double d1z = (2*Uz[t] - Wz[t])*third;
            const double d2x = (2*Wx[t] - Ux[t])*third;
            const double d2y = (2*Wy[t] - Uy[t])*third;
            const double d2z = (2*Wz[t] - Uz[t])*third;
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
