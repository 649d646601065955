/*---------------------------------------------------------------------------*\
    rbcLbmFoam: membrane force term "bendingSeed"

Description
    Bending in the seed's form (Cimrak et al. 2012, Sect. 3; Dupin et al.
    2007; MODEL.md section 4): for each pair of triangles t1 = (a, b, c)
    and t2 = (b, a, d) sharing the edge ab, with theta the dihedral angle
    measured inside the body (pi when flat) and theta0 its rest value,
        F_c = -kb (theta - theta0)/theta0 n1,   F_d = the same with n2,
        F_a = F_b = -(F_c + F_d)/2
    (n1, n2 the outward unit normals of t1 and t2), which drives theta
    back to theta0. The same modulus as bending, whose force on c is this
    times hbar/h1 along the exact gradient of theta, with the reaction
    shared by projection: this form has no net force, but a net torque
    on a distorted mesh.

Usage
    bendingSeed { kb 0.0016; }   // force (N, or nN in micro units)

\*---------------------------------------------------------------------------*/
#include "MembraneForce.H"

namespace rbc
{
namespace membrane
{

class bendingSeed : public MembraneForce
{
    //- Modulus (force)
    double kb_;

    //- Rest dihedral angle of each hinge (rad)
    std::vector<double> theta0_;

public:

    bendingSeed(const TriMesh& m, const Moduli& k)
    :
        MembraneForce(m),
        kb_(modulus(k, "kb"))
    {
        for (const Hinge& h : m.hinges())
        {
            theta0_.push_back(dihedralAngle(m.points(), h));
        }
    }

    std::string type() const override { return "bendingSeed"; }

    void add(const Shape& s, ForceSum& sum) const override
    {
        double* F = sum.points();
        const auto normal = [&s](const int t) -> Vec3
        {
            return Vec3(s.mx[t], s.my[t], s.mz[t])/s.twoS[t];
        };
        const auto add = [F](const int p, const Vec3& f)
        {
            for (int a = 0; a < 3; ++a) F[4*p + a] += f[a];
        };
        const std::vector<Hinge>& hinges = mesh_.hinges();
        for (std::size_t i = 0; i < hinges.size(); ++i)
        {
            const Hinge& h = hinges[i];
            const double k =
                -kb_*(dihedralAngle(*s.x, h) - theta0_[i])/theta0_[i];
            const Vec3 Fc = k*normal(h.t1);
            const Vec3 Fd = k*normal(h.t2);
            add(h.c, Fc);
            add(h.d, Fd);
            add(h.a, -0.5*(Fc + Fd));
            add(h.b, -0.5*(Fc + Fd));
        }
    }
};

} // End namespace membrane
} // End namespace rbc

RBC_MEMBRANE_REGISTER_FORCE
(
    bendingSeed, "bendingSeed",
    {{"kb", rbc::membrane::ModulusDimension::force,
      "bending modulus (the seed's normals, half the reaction on each edge vertex)"}}
)
