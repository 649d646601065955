/*---------------------------------------------------------------------------*\
    rbcLbmFoam: membrane force terms "stretching" and "stretchingTension"

Description
    Neo-Hookean edge springs (Cimrak et al. 2012, Sect. 3; Dupin et al.
    2007). For each edge AB with rest length L0 and length L, lambda = L/L0,
        kappa(lambda) = (lambda^0.5 + lambda^-2.5)/(lambda + lambda^-3)
        F_A = ks kappa(lambda) (L - L0)/L0 n_AB,   F_B = -F_A
    n_AB the unit vector from A to B. kappa(1) = 1: small strains give a
    linear spring of stiffness ks/L0.

    stretchingTension is the later object-in-fluid form (MODEL.md
    section 4), without the 1/L0:
        F_A = ks kappa(lambda) (L - L0) n_AB
    ks is then a tension (N/m), the stiffness of every spring, whatever its
    rest length. A triangulated membrane of springs of stiffness k has a
    shear modulus of about sqrt(3)/4 k on a regular mesh, so with this
    form the membrane's stiffness does not change when its mesh is
    refined; with the seed's form (ks/L0) it grows as 1/L0, about as the
    square root of the number of points. For the same springs on a mesh
    of mean edge length Lm, ks (tension) = ks (force)/Lm.

Usage
    stretching { ks 0.008; }            // force (N, or nN in micro units)
    stretchingTension { ks 0.008; }     // tension (N/m, or nN/um)

\*---------------------------------------------------------------------------*/
#include "MembraneForce.H"
#include "vec4.H"

#include <cmath>

namespace rbc
{
namespace membrane
{

//- Tension: the later form (ks a tension, no 1/L0)
template<bool Tension>
class stretchingForm : public MembraneForce
{
    //- Modulus (force, or tension)
    double ks_;

    //- End points of each edge, and its inverse rest length
    std::vector<int> a_, b_;
    std::vector<double> invL0_;

    //- The edge force over the edge vector, of the length le
    __attribute__((always_inline)) double coefficient
    (
        const double le,
        const double invL0
    ) const
    {
        const double lambda = le*invL0;
        // ks kappa(lambda) (lambda - 1)/L with L = L0 lambda and
        // kappa = sqrt(lambda) (lambda^3 + 1)/(lambda^4 + 1) (the form
        // above times lambda^3/lambda^3), in one division:
        // ks/L0 (lambda^3 + 1)(lambda - 1)/((lambda^4 + 1) sqrt(lambda))
        // (the tension form: ks (lambda^3 + 1)(lambda - 1)/(...))
        const double l2 = lambda*lambda;
        const double k = Tension ? ks_ : ks_*invL0;
        return
            k*(l2*lambda + 1)*(lambda - 1)
           /((l2*l2 + 1)*std::sqrt(lambda));
    }

public:

    stretchingForm(const TriMesh& m, const Moduli& k)
    :
        MembraneForce(m),
        ks_(modulus(k, "ks"))
    {
        for (const auto& e : m.edges())
        {
            a_.push_back(e[0]);
            b_.push_back(e[1]);
            invL0_.push_back(1/(m.points()[e[1]] - m.points()[e[0]]).norm());
        }
    }

    std::string type() const override
    {
        return Tension ? "stretchingTension" : "stretching";
    }

    void add(const Shape& s, ForceSum& sum) const override
    {
        // The edge forces in one vectorised pass over the shape's edge
        // vectors (one division and two square roots per edge, 1/L0
        // held), then added to the points,
        // one 4-wide vector per end (x, y, z, 0)
        const std::size_t ne = invL0_.size();
        thread_local std::vector<double> w;
        w.resize(4*ne);
        double* f = w.data();
        const int* A = a_.data();
        const int* B = b_.data();
        const double* invL0 = invL0_.data();
        const double* Ex = s.ex.data();
        const double* Ey = s.ey.data();
        const double* Ez = s.ez.data();
        const double* Le = s.le.data();
        #pragma omp simd
        for (std::size_t e = 0; e < ne; ++e)
        {
            const double k = coefficient(Le[e], invL0[e]);
            f[4*e] = k*Ex[e];
            f[4*e + 1] = k*Ey[e];
            f[4*e + 2] = k*Ez[e];
            f[4*e + 3] = 0;
        }
        double* F = sum.points();
        for (std::size_t e = 0; e < ne; ++e)
        {
            const Vec4d fe = load4(f + 4*e);
            add4(F + 4*A[e], fe);
            add4(F + 4*B[e], -fe);
        }
    }

    bool batches() const override { return true; }

    RBC_BATCH_VECTORS void addBatch(const ShapeBatch& s, ForceSumBatch& sum) const override
    {
        // as add: the edge forces stored in one pass, added in a second
        // (in one pass the compiler would fuse each product into the
        // point's sum, which add rounds apart)
        constexpr int L = batchLanes;
        const std::size_t ne = invL0_.size();
        thread_local std::vector<Lanes> w;
        w.resize(3*ne);
        Lanes* f = w.data();
        for (std::size_t e = 0; e < ne; ++e)
        {
            const double invL0 = invL0_[e];
            #pragma omp simd
            for (int l = 0; l < L; ++l)
            {
                const double k = coefficient(s.le[e].v[l], invL0);
                f[3*e].v[l] = k*s.ex[e].v[l];
                f[3*e + 1].v[l] = k*s.ey[e].v[l];
                f[3*e + 2].v[l] = k*s.ez[e].v[l];
            }
        }
        Lanes* F = reinterpret_cast<Lanes*>(sum.points());
        for (std::size_t e = 0; e < ne; ++e)
        {
            Lanes* Fa = F + 3*a_[e];
            Lanes* Fb = F + 3*b_[e];
            for (int a = 0; a < 3; ++a)
            {
                #pragma omp simd
                for (int l = 0; l < L; ++l)
                {
                    Fa[a].v[l] += f[3*e + a].v[l];
                    Fb[a].v[l] -= f[3*e + a].v[l];
                }
            }
        }
    }
};

using stretching = stretchingForm<false>;
using stretchingTension = stretchingForm<true>;

} // End namespace membrane
} // End namespace rbc

RBC_MEMBRANE_REGISTER_FORCE
(
    stretching, "stretching",
    {{"ks", rbc::membrane::ModulusDimension::force, "stretching modulus"}}
)

RBC_MEMBRANE_REGISTER_FORCE
(
    stretchingTension, "stretchingTension",
    {{"ks", rbc::membrane::ModulusDimension::tension,
      "stretching modulus (the spring stiffness, a tension)"}}
)
