/*---------------------------------------------------------------------------*\
    rbcLbmFoam: membrane force term "skalak"

Description
    The Skalak law of red-cell membranes (Skalak et al. 1973), in place of
    the neo-Hookean edge springs: a continuum strain energy per unit rest
    area of each triangle,
        W = Gs/4 (I1^2 + 2 I1 - 2 I2) + C Gs/4 I2^2,
        I1 = lambda1^2 + lambda2^2 - 2,   I2 = lambda1^2 lambda2^2 - 1,
    lambda1, lambda2 the principal stretches of the triangle (linear
    elements: the deformation is constant over each). Gs is the shear
    modulus (a tension, N/m) and C the ratio of the area-dilation modulus
    to it: small strains give shear modulus Gs and area modulus
    Gs (1 + 2 C), and the law stiffens under large stretch (strain
    hardening), where the neo-Hookean springs soften.

    Each triangle: its rest edges X1 - X0, X2 - X0 in its own plane,
    Dm = [[L1, b], [0, h]] (2 x 2), the current edges Ds = [e1 e2] (3 x 2),
    F = Ds Dm^-1, the metric Cg = F^T F (I1 = tr Cg - 2, I2 = det Cg - 1),
    the second Piola-Kirchhoff stress S = 2 dW/dCg
        = 2 (W1 I + W2 det(Cg) Cg^-1),  W1 = Gs/2 (I1 + 1),
                                        W2 = Gs/2 (C I2 - 1),
    and the forces -dE/dx of E = A0 W: on vertices 1 and 2 the columns of
    -A0 F S Dm^-T, on vertex 0 minus their sum. Zero at rest (Cg = I gives
    W1 = -W2), zero net force and torque on any shape (each triangle's
    energy depends only on its shape). The energy is offered (energy()).

    The cells of a type are computed in batches of 8 (addBatch, one cell
    per lane), to the last bit as one by one.

Usage
    skalak { Gs 5.3e-6; C 10; }   // tension (N/m, or nN/um), ratio

\*---------------------------------------------------------------------------*/
#include "MembraneForce.H"
#include "vec4.H"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rbc
{
namespace membrane
{

class skalak : public MembraneForce
{
    //- Shear modulus (tension) and area-dilation ratio
    double Gs_, C_;

    //- Per triangle: the entries of Dm^-1 = [[a, b], [0, c]] and the rest
    //  area A0
    std::vector<double> a_, b_, c_, A0_;

    //- The metric Cg = F^T F = [[c11, c12], [c12, c22]] of the columns
    //  f1 = a e1, f2 = b e1 + c e2 of F (e1 = x1 - x0, e2 = x2 - x0)
    struct Metric
    {
        double f1[3], f2[3];
        double c11, c22, c12;
    };

    static inline Metric metric
    (
        const double e1[3], const double e2[3],
        const double a, const double b, const double c
    )
    {
        Metric m;
        for (int k = 0; k < 3; ++k)
        {
            m.f1[k] = a*e1[k];
            m.f2[k] = std::fma(b, e1[k], c*e2[k]);
        }
        m.c11 = std::fma(m.f1[2], m.f1[2], std::fma(m.f1[1], m.f1[1], m.f1[0]*m.f1[0]));
        m.c22 = std::fma(m.f2[2], m.f2[2], std::fma(m.f2[1], m.f2[1], m.f2[0]*m.f2[0]));
        m.c12 = std::fma(m.f1[2], m.f2[2], std::fma(m.f1[1], m.f2[1], m.f1[0]*m.f2[0]));
        return m;
    }

    //- The forces F1, F2 on vertices 1 and 2 of a triangle of edges e1, e2
    //  (vertex 0 takes -(F1 + F2)): the one arithmetic of add and of
    //  addBatch's lanes, so that a cell's forces are the same bits alone or
    //  in a batch
    inline void triangleForces
    (
        const double e1[3], const double e2[3],
        const double a, const double b, const double c, const double A0,
        double F1[3], double F2[3]
    ) const
    {
        // (every multiply-add written as std::fma: where the compiler
        // contracted a*b + c itself, it did so differently in add's loop
        // and in addBatch's, 1e-14 of the force apart)
        const Metric g = metric(e1, e2, a, b, c);
        const double det = std::fma(g.c11, g.c22, -(g.c12*g.c12));
        const double I1 = g.c11 + g.c22 - 2, I2 = det - 1;
        const double W1 = 0.5*Gs_*(I1 + 1);
        const double W2 = 0.5*Gs_*std::fma(C_, I2, -1.0);
        // S = 2 (W1 I + W2 det Cg^-1), det Cg^-1 = [[c22, -c12], [-c12, c11]]
        const double s11 = 2*std::fma(W2, g.c22, W1);
        const double s22 = 2*std::fma(W2, g.c11, W1);
        const double s12 = -2*W2*g.c12;
        // G = F S, columns g1, g2; dE/dx1 = A0 (a g1 + b g2),
        // dE/dx2 = A0 c g2
        for (int k = 0; k < 3; ++k)
        {
            const double g1 = std::fma(s12, g.f2[k], s11*g.f1[k]);
            const double g2 = std::fma(s22, g.f2[k], s12*g.f1[k]);
            F1[k] = -(A0*std::fma(b, g2, a*g1));
            F2[k] = -(A0*(c*g2));
        }
    }

    double density(const double I1, const double I2) const
    {
        return 0.25*Gs_*(I1*I1 + 2*I1 - 2*I2) + 0.25*C_*Gs_*I2*I2;
    }

public:

    skalak(const TriMesh& m, const Moduli& k)
    :
        MembraneForce(m),
        Gs_(modulus(k, "Gs")),
        C_(modulus(k, "C"))
    {
        if (!(C_ > -0.5))
        {
            throw std::invalid_argument
            (
                "skalak: C must be above -1/2 (area modulus Gs (1 + 2 C) > 0),"
                " got " + std::to_string(C_)
            );
        }
        const Points& X = m.points();
        for (const Triangle& T : m.triangles())
        {
            const Vec3 E1 = X[T[1]] - X[T[0]], E2 = X[T[2]] - X[T[0]];
            const double L1 = E1.norm();
            const Vec3 u = E1/L1;
            const Vec3 n = E1.cross(E2);
            const Vec3 v = n.cross(E1).normalized();
            const double b = E2.dot(u), h = E2.dot(v);
            // Dm = [[L1, b], [0, h]]: Dm^-1 = [[1/L1, -b/(L1 h)], [0, 1/h]]
            a_.push_back(1/L1);
            b_.push_back(-b/(L1*h));
            c_.push_back(1/h);
            A0_.push_back(0.5*L1*h);
        }
    }

    std::string type() const override { return "skalak"; }

    void add(const Shape& s, ForceSum& sum) const override
    {
        // The triangles' forces in one pass, added to the points in a
        // second, one 4-wide vector per vertex (x, y, z, 0): in one pass
        // the compiler may fuse a force's last product into the point's
        // sum, which addBatch rounds apart
        const Points& x = *s.x;
        const auto& tri = mesh_.triangles();
        const std::size_t nt = tri.size();
        thread_local std::vector<double> w;
        w.resize(8*nt);
        double* f = w.data();
        #pragma omp simd
        for (std::size_t t = 0; t < nt; ++t)
        {
            const Triangle& T = tri[t];
            double e1[3], e2[3];
            for (int k = 0; k < 3; ++k)
            {
                e1[k] = x[T[1]][k] - x[T[0]][k];
                e2[k] = x[T[2]][k] - x[T[0]][k];
            }
            triangleForces(e1, e2, a_[t], b_[t], c_[t], A0_[t], f + 8*t, f + 8*t + 4);
            f[8*t + 3] = 0;
            f[8*t + 7] = 0;
        }
        double* F = sum.points();
        for (std::size_t t = 0; t < nt; ++t)
        {
            const Triangle& T = tri[t];
            const Vec4d F1 = load4(f + 8*t), F2 = load4(f + 8*t + 4);
            add4(F + 4*T[1], F1);
            add4(F + 4*T[2], F2);
            add4(F + 4*T[0], -(F1 + F2));
        }
    }

    bool batches() const override { return true; }

    RBC_BATCH_VECTORS void addBatch(const ShapeBatch& s, ForceSumBatch& sum) const override
    {
        // as add, a cell per lane: the forces stored in one pass, added in
        // a second, in add's order
        constexpr int L = batchLanes;
        const auto& tri = mesh_.triangles();
        const std::size_t nt = tri.size();
        thread_local std::vector<Lanes> w;
        w.resize(6*nt);
        Lanes* f = w.data();
        const Lanes* X = s.X.data();
        for (std::size_t t = 0; t < nt; ++t)
        {
            const Triangle& T = tri[t];
            const Lanes* x0 = X + 3*T[0];
            const Lanes* x1 = X + 3*T[1];
            const Lanes* x2 = X + 3*T[2];
            const double a = a_[t], b = b_[t], c = c_[t], A0 = A0_[t];
            Lanes* ft = f + 6*t;
            #pragma omp simd
            for (int l = 0; l < L; ++l)
            {
                double e1[3], e2[3], F1[3], F2[3];
                for (int k = 0; k < 3; ++k)
                {
                    e1[k] = x1[k].v[l] - x0[k].v[l];
                    e2[k] = x2[k].v[l] - x0[k].v[l];
                }
                triangleForces(e1, e2, a, b, c, A0, F1, F2);
                for (int k = 0; k < 3; ++k)
                {
                    ft[k].v[l] = F1[k];
                    ft[3 + k].v[l] = F2[k];
                }
            }
        }
        Lanes* F = reinterpret_cast<Lanes*>(sum.points());
        for (std::size_t t = 0; t < nt; ++t)
        {
            const Triangle& T = tri[t];
            const Lanes* ft = f + 6*t;
            Lanes* F0 = F + 3*T[0];
            Lanes* F1 = F + 3*T[1];
            Lanes* F2 = F + 3*T[2];
            for (int k = 0; k < 3; ++k)
            {
                #pragma omp simd
                for (int l = 0; l < L; ++l)
                {
                    F1[k].v[l] += ft[k].v[l];
                    F2[k].v[l] += ft[3 + k].v[l];
                    F0[k].v[l] += -(ft[k].v[l] + ft[3 + k].v[l]);
                }
            }
        }
    }

    double energy(const Points& x) const override
    {
        double E = 0;
        const auto& tri = mesh_.triangles();
        for (std::size_t t = 0; t < A0_.size(); ++t)
        {
            const Triangle& T = tri[t];
            double e1[3], e2[3];
            for (int k = 0; k < 3; ++k)
            {
                e1[k] = x[T[1]][k] - x[T[0]][k];
                e2[k] = x[T[2]][k] - x[T[0]][k];
            }
            const Metric g = metric(e1, e2, a_[t], b_[t], c_[t]);
            E += A0_[t]*density(g.c11 + g.c22 - 2, g.c11*g.c22 - g.c12*g.c12 - 1);
        }
        return E;
    }
};

} // End namespace membrane
} // End namespace rbc

RBC_MEMBRANE_REGISTER_FORCE
(
    skalak, "skalak",
    {
        {"Gs", rbc::membrane::ModulusDimension::tension, "shear modulus"},
        {"C", rbc::membrane::ModulusDimension::ratio,
         "area-dilation modulus over the shear modulus"}
    }
)
