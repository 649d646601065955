/*---------------------------------------------------------------------------*\
    rbcLbmFoam: membrane force term "localArea"

Description
    Local area conservation (Cimrak et al. 2012, Sect. 3): for each
    triangle ABC of area S and rest area S0,
        F_A = -kal (S - S0)/S w_A        (same for B and C)
    with the balanced direction weights of areaWeights.H.

Usage
    localArea { kal 0.01; }      // force (N, or nN in micro units)

\*---------------------------------------------------------------------------*/
#include "MembraneForce.H"
#include "areaWeights.H"

namespace rbc
{
namespace membrane
{

class localArea : public MembraneForce
{
    //- Modulus (force)
    double kal_;

    //- Rest area of each triangle
    std::vector<double> S0_;

public:

    localArea(const TriMesh& m, const Moduli& k)
    :
        MembraneForce(m),
        kal_(modulus(k, "kal"))
    {
        for (const Triangle& T : m.triangles())
        {
            S0_.push_back(triangleArea(m.points(), T));
        }
    }

    std::string type() const override { return "localArea"; }

    void addForces(const Points& x, Points& F) const override
    {
        const auto& tris = mesh_.triangles();
        for (std::size_t t = 0; t < tris.size(); ++t)
        {
            const double S = triangleArea(x, tris[t]);
            addAreaForce(x, tris[t], -kal_*(S - S0_[t])/S, F);
        }
    }
};

} // End namespace membrane
} // End namespace rbc

RBC_MEMBRANE_REGISTER_FORCE
(
    localArea, "localArea",
    {{"kal", rbc::membrane::ModulusDimension::force, "local area modulus"}}
)
