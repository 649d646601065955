/*---------------------------------------------------------------------------*\
    rbcLbmFoam: membrane force term "globalAreaSeed"

Description
    Global area conservation in the seed's form (Cimrak et al. 2012,
    Sect. 3; MODEL.md section 4): with the total surface S and its rest
    value S0, on every vertex A of every triangle
        F_A = -kag (S - S0)/S w_A
    with w_A the unit vector from the triangle's centroid to A. The same
    modulus as globalArea, which weights by (A - T)/t_rms instead.

Usage
    globalAreaSeed { kag 1.0; }  // force (N, or nN in micro units)

\*---------------------------------------------------------------------------*/
#include "MembraneForce.H"
#include "seedAreaDirections.H"

namespace rbc
{
namespace membrane
{

class globalAreaSeed : public MembraneForce
{
    //- Modulus (force)
    double kag_;

    //- Rest surface of the cell
    double S0_;

public:

    globalAreaSeed(const TriMesh& m, const Moduli& k)
    :
        MembraneForce(m),
        kag_(modulus(k, "kag")),
        S0_(0)
    {
        Shape rest;
        rest.measure(m, m.points());
        S0_ = rest.surface;
    }

    std::string type() const override { return "globalAreaSeed"; }

    void add(const Shape& s, ForceSum& F) const override
    {
        const double k = -kag_*(s.surface - S0_)/s.surface;
        addAlongSeedDirections
        (
            mesh_, *s.x, [k](const std::size_t) { return k; }, F.points()
        );
    }
};

} // End namespace membrane
} // End namespace rbc

RBC_MEMBRANE_REGISTER_FORCE
(
    globalAreaSeed, "globalAreaSeed",
    {{"kag", rbc::membrane::ModulusDimension::force,
      "global area modulus (the seed's unit directions)"}}
)
