/*---------------------------------------------------------------------------*\
    rbcLbmFoam: membrane force term "stretching"

Description
    Neo-Hookean edge springs (Cimrak et al. 2012, Sect. 3; Dupin et al.
    2007). For each edge AB with rest length L0 and length L, lambda = L/L0,
        kappa(lambda) = (lambda^0.5 + lambda^-2.5)/(lambda + lambda^-3)
        F_A = ks kappa(lambda) (L - L0)/L0 n_AB,   F_B = -F_A
    n_AB the unit vector from A to B. kappa(1) = 1: small strains give a
    linear spring of stiffness ks/L0.

Usage
    stretching { ks 0.008; }     // force (N, or nN in micro units)

\*---------------------------------------------------------------------------*/
#include "MembraneForce.H"

#include <cmath>

namespace rbc
{
namespace membrane
{

class stretching : public MembraneForce
{
    //- Modulus (force)
    double ks_;

    //- Inverse rest length of each edge of the mesh
    std::vector<double> invL0_;

public:

    stretching(const TriMesh& m, const Moduli& k)
    :
        MembraneForce(m),
        ks_(modulus(k, "ks"))
    {
        for (const auto& e : m.edges())
        {
            invL0_.push_back(1/(m.points()[e[1]] - m.points()[e[0]]).norm());
        }
    }

    std::string type() const override { return "stretching"; }

    static double kappa(double lambda)
    {
        // (lambda^0.5 + lambda^-2.5)/(lambda + lambda^-3), both multiplied
        // by lambda^3: sqrt(lambda) (lambda^3 + 1)/(lambda^4 + 1)
        const double l2 = lambda*lambda;
        return std::sqrt(lambda)*(l2*lambda + 1)/(l2*l2 + 1);
    }

    void addForces(const Points& x, Points& F) const override
    {
        // one division and two square roots per edge (1/L0 held)
        const auto& edges = mesh_.edges();
        for (std::size_t e = 0; e < edges.size(); ++e)
        {
            const int a = edges[e][0];
            const int b = edges[e][1];
            const Vec3 d = x[b] - x[a];
            const double L = d.norm();
            const double lambda = L*invL0_[e];
            const Vec3 f = (ks_*kappa(lambda)*(lambda - 1)/L)*d;
            F[a] += f;
            F[b] -= f;
        }
    }
};

} // End namespace membrane
} // End namespace rbc

RBC_MEMBRANE_REGISTER_FORCE
(
    stretching, "stretching",
    {{"ks", rbc::membrane::ModulusDimension::force, "stretching modulus"}}
)
