/*---------------------------------------------------------------------------*\
    rbcLbmFoam: membrane force term "bending"

Description
    Bending of each pair of triangles sharing an edge (Cimrak et al. 2012,
    Sect. 3; Dupin et al. 2007). theta is the dihedral angle measured inside
    the body (pi when flat), theta0 its rest value. The seed's form puts
        F_c = -kb (theta - theta0)/theta0 n1
    on the vertex c off the common edge (n1 the outward unit normal of its
    triangle), the same on the other off-edge vertex d with n2, and half
    the opposite on each edge vertex. Here the same magnitude is kept but
    the direction is the exact gradient of theta:
        F_i = -kb (theta - theta0)/theta0 hbar grad_i theta
    with grad_c theta = n1/h1 (h1 the distance of c from the edge line),
    grad_d theta = n2/h2 and hbar = (h1 + h2)/2. Where c and d project to
    the middle of the edge and h1 = h2 this is exactly the seed's force;
    elsewhere the edge vertices share the reaction by the projections of c
    and d on the edge, which makes net force and net torque vanish on any
    shape (the seed's half-and-half split leaves a torque).

Usage
    bending { kb 0.0016; }       // force (N, or nN in micro units)

\*---------------------------------------------------------------------------*/
#include "MembraneForce.H"

#include <cmath>

namespace rbc
{
namespace membrane
{

class bending : public MembraneForce
{
    //- Modulus (force)
    double kb_;

    //- Rest dihedral angle of each hinge (rad), and the cosine and sine of
    //  its normal angle phi0 = pi - theta0
    std::vector<double> theta0_, cos0_, sin0_;

    //- kb/theta0 of each hinge
    std::vector<double> kbOverTheta0_;

    //- atan(t): the odd series to t^13 for |t| <= 0.2 (error below
    //  0.2^15/15 = 2e-12 rad), std::atan beyond
    static double atanSmall(const double t)
    {
        if (std::abs(t) > 0.2) return std::atan(t);
        const double t2 = t*t;
        return t*(1 + t2*(-1.0/3 + t2*(1.0/5 + t2*(-1.0/7 + t2*(1.0/9
             + t2*(-1.0/11 + t2*(1.0/13)))))));
    }

public:

    bending(const TriMesh& m, const Moduli& k)
    :
        MembraneForce(m),
        kb_(modulus(k, "kb"))
    {
        for (const Hinge& h : m.hinges())
        {
            theta0_.push_back(dihedralAngle(m.points(), h));
            cos0_.push_back(std::cos(M_PI - theta0_.back()));
            sin0_.push_back(std::sin(M_PI - theta0_.back()));
            kbOverTheta0_.push_back(kb_/theta0_.back());
        }
    }

    std::string type() const override { return "bending"; }

    void addForces(const Points& x, Points& F) const override
    {
        // Per hinge three square roots and three divisions (Eigen's vector
        // / scalar divides each component): reciprocals multiplied
        const auto& hinges = mesh_.hinges();
        for (std::size_t i = 0; i < hinges.size(); ++i)
        {
            const Hinge& h = hinges[i];
            const Vec3 e = x[h.b] - x[h.a];
            const Vec3 ac = x[h.c] - x[h.a];
            const Vec3 ad = x[h.d] - x[h.a];
            const double le2 = e.squaredNorm();
            const double le = std::sqrt(le2);
            const Vec3 m1 = e.cross(ac);                  // 2 A1 n1
            const Vec3 m2 = (x[h.d] - x[h.b]).cross(e);   // 2 A2 n2
            const double q1 = m1.squaredNorm();
            const double q2 = m2.squaredNorm();
            const double a1 = std::sqrt(q1);
            const double a2 = std::sqrt(q2);
            // 1/(le2 q1 q2) gives 1/le2, 1/q1 and 1/q2 by products
            const double r = 1/(le2*q1*q2);
            const double invLe2 = r*q1*q2;
            const double invQ1 = r*le2*q2;
            const double invQ2 = r*le2*q1;

            // theta - theta0 = -(phi - phi0), phi = atan2(S, C) the angle
            // of dihedralAngle(x, h) between the normals at hand: rotated
            // by -phi0, the deviation is a small angle (exactly zero at
            // rest) and needs no atan2 unless the hinge bends far
            const double S = m1.cross(m2).dot(e)*(le*invLe2);
            const double C = m1.dot(m2);
            const double X = C*cos0_[i] + S*sin0_[i];
            const double Y = S*cos0_[i] - C*sin0_[i];
            const double dev =
                (X > 0 && std::abs(Y) <= 0.2*X)
              ? atanSmall(Y/X) : std::atan2(Y, X);
            // h_k = a_k/le; grad_c theta = n1/h1 = m1 le/q1
            const double s = kbOverTheta0_[i]*dev*0.5*(a1 + a2)*(le*invLe2);

            const Vec3 gc = (le*invQ1)*m1;
            const Vec3 gd = (le*invQ2)*m2;
            const double al1 = ac.dot(e)*invLe2;
            const double al2 = ad.dot(e)*invLe2;

            F[h.c] += s*gc;
            F[h.d] += s*gd;
            F[h.a] -= s*((1 - al1)*gc + (1 - al2)*gd);
            F[h.b] -= s*(al1*gc + al2*gd);
        }
    }
};

} // End namespace membrane
} // End namespace rbc

RBC_MEMBRANE_REGISTER_FORCE
(
    bending, "bending",
    {{"kb", rbc::membrane::ModulusDimension::force, "bending modulus"}}
)
