/*---------------------------------------------------------------------------*\
    rbcLbmFoam: membrane force term "globalArea"

Description
    Global area conservation (Cimrak et al. 2012, Sect. 3): with the total
    surface S of the whole cell (reduced first) and its rest value S0,
    every triangle's vertices get
        F_A = -kag (S - S0)/S w_A
    with the balanced direction weights of areaWeights.H.

Usage
    globalArea { kag 1.0; }      // force (N, or nN in micro units)

\*---------------------------------------------------------------------------*/
#include "MembraneForce.H"
#include "areaWeights.H"

namespace rbc
{
namespace membrane
{

class globalArea : public MembraneForce
{
    //- Modulus (force)
    double kag_;

    //- Rest surface of the cell
    double S0_;

public:

    globalArea(const TriMesh& m, const Moduli& k)
    :
        MembraneForce(m),
        kag_(modulus(k, "kag")),
        S0_(m.surface())
    {}

    std::string type() const override { return "globalArea"; }

    void addForces(const Points& x, Points& F) const override
    {
        const double S = mesh_.surface(x);
        const double c = -kag_*(S - S0_)/S;
        for (const Triangle& T : mesh_.triangles())
        {
            addAreaForce(x, T, c, F);
        }
    }
};

} // End namespace membrane
} // End namespace rbc

RBC_MEMBRANE_REGISTER_FORCE
(
    globalArea, "globalArea",
    {{"kag", rbc::membrane::ModulusDimension::force, "global area modulus"}}
)
