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

    //- Rest length of each edge of the mesh
    std::vector<double> L0_;

public:

    stretching(const TriMesh& m, const Moduli& k)
    :
        MembraneForce(m),
        ks_(modulus(k, "ks"))
    {
        for (const auto& e : m.edges())
        {
            L0_.push_back((m.points()[e[1]] - m.points()[e[0]]).norm());
        }
    }

    std::string type() const override { return "stretching"; }

    static double kappa(double lambda)
    {
        // (lambda^0.5 + lambda^-2.5)/(lambda + lambda^-3), without pow
        const double s = std::sqrt(lambda);
        const double l3 = lambda*lambda*lambda;
        return (s + 1/(lambda*lambda*s))/(lambda + 1/l3);
    }

    void addForces(const Points& x, Points& F) const override
    {
        const auto& edges = mesh_.edges();
        for (std::size_t e = 0; e < edges.size(); ++e)
        {
            const int a = edges[e][0];
            const int b = edges[e][1];
            const Vec3 d = x[b] - x[a];
            const double L = d.norm();
            const double L0 = L0_[e];
            const Vec3 f = ks_*kappa(L/L0)*(L - L0)/L0*(d/L);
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
