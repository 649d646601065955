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

    The term is computed cell by cell (no batches of 8 cells).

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

    //- Triangle t at x: the columns f1 = a e1, f2 = b e1 + c e2 of F
    //  (e1 = x1 - x0, e2 = x2 - x0) and its metric Cg = [[c11, c12],
    //  [c12, c22]]
    struct Metric
    {
        Vec3 f1, f2;
        double c11, c22, c12;
    };

    Metric metric(const std::size_t t, const Points& x) const
    {
        const Triangle& T = mesh_.triangles()[t];
        const Vec3 e1 = x[T[1]] - x[T[0]], e2 = x[T[2]] - x[T[0]];
        Metric m;
        m.f1 = a_[t]*e1;
        m.f2 = b_[t]*e1 + c_[t]*e2;
        m.c11 = m.f1.squaredNorm();
        m.c22 = m.f2.squaredNorm();
        m.c12 = m.f1.dot(m.f2);
        return m;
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
        const Points& x = *s.x;
        double* F = sum.points();
        const auto& tri = mesh_.triangles();
        for (std::size_t t = 0; t < tri.size(); ++t)
        {
            const Triangle& T = tri[t];
            const Metric g = metric(t, x);
            const Vec3& f1 = g.f1;
            const Vec3& f2 = g.f2;
            const double c11 = g.c11, c22 = g.c22, c12 = g.c12;
            const double det = c11*c22 - c12*c12;
            const double I1 = c11 + c22 - 2, I2 = det - 1;
            const double W1 = 0.5*Gs_*(I1 + 1);
            const double W2 = 0.5*Gs_*(C_*I2 - 1);
            // S = 2 (W1 I + W2 det Cg^-1), det Cg^-1 = [[c22, -c12], [-c12, c11]]
            const double s11 = 2*(W1 + W2*c22);
            const double s22 = 2*(W1 + W2*c11);
            const double s12 = -2*W2*c12;
            // G = F S, columns g1, g2; dE/dx1 = A0 (a g1 + b g2),
            // dE/dx2 = A0 c g2
            const Vec3 g1 = s11*f1 + s12*f2;
            const Vec3 g2 = s12*f1 + s22*f2;
            const double A0 = A0_[t];
            const Vec3 d1 = A0*(a_[t]*g1 + b_[t]*g2);
            const Vec3 d2 = A0*(c_[t]*g2);
            const Vec4d F1 = {-d1[0], -d1[1], -d1[2], 0};
            const Vec4d F2 = {-d2[0], -d2[1], -d2[2], 0};
            add4(F + 4*T[1], F1);
            add4(F + 4*T[2], F2);
            add4(F + 4*T[0], -(F1 + F2));
        }
    }

    double energy(const Points& x) const override
    {
        double E = 0;
        for (std::size_t t = 0; t < A0_.size(); ++t)
        {
            const Metric g = metric(t, x);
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
