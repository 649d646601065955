/*---------------------------------------------------------------------------*\
    rbcLbmFoam: membrane force term "localAreaSeed"

Description
    Local area conservation in the seed's form (Cimrak et al. 2012,
    Sect. 3; MODEL.md section 4): for each triangle ABC of area S and rest
    area S0
        F_A = -kal (S - S0)/S w_A        (same for B and C)
    with w_A the unit vector from the centroid to A. The same modulus as
    localArea, which weights by (A - T)/t_rms instead: the two agree on an
    equilateral triangle; on a distorted one this form has a net force.

Usage
    localAreaSeed { kal 0.01; }  // force (N, or nN in micro units)

\*---------------------------------------------------------------------------*/
#include "MembraneForce.H"
#include "seedAreaDirections.H"

namespace rbc
{
namespace membrane
{

class localAreaSeed : public MembraneForce
{
    //- Modulus (force)
    double kal_;

    //- Rest area of each triangle
    std::vector<double> S0_;

public:

    localAreaSeed(const TriMesh& m, const Moduli& k)
    :
        MembraneForce(m),
        kal_(modulus(k, "kal"))
    {
        Shape rest;
        rest.measure(m, m.points());
        for (const double a : rest.twoS) S0_.push_back(0.5*a);
    }

    std::string type() const override { return "localAreaSeed"; }

    void add(const Shape& s, ForceSum& F) const override
    {
        addAlongSeedDirections
        (
            mesh_, *s.x,
            [&](const std::size_t t)
            {
                const double S = 0.5*s.twoS[t];
                return -kal_*(S - S0_[t])/S;
            },
            F.points()
        );
    }
};

} // End namespace membrane
} // End namespace rbc

RBC_MEMBRANE_REGISTER_FORCE
(
    localAreaSeed, "localAreaSeed",
    {{"kal", rbc::membrane::ModulusDimension::force,
      "local area modulus (the seed's unit directions)"}}
)
