/*---------------------------------------------------------------------------*\
    rbcLbmFoam: membrane force term "globalArea"

Description
    Global area conservation (Cimrak et al. 2012, Sect. 3): with the total
    surface S of the whole cell (reduced first) and its rest value S0,
    every triangle's vertices get
        F_A = -kag (S - S0)/S w_A
    with the balanced direction weights w_A of shapeMeasures.H, as the
    area coefficient of ForceSum.

Usage
    globalArea { kag 1.0; }      // force (N, or nN in micro units)

\*---------------------------------------------------------------------------*/
#include "MembraneForce.H"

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
        S0_(0)
    {
        Shape rest;
        rest.measure(m, m.points());
        S0_ = rest.surface;
    }

    std::string type() const override { return "globalArea"; }

    void add(const Shape& s, ForceSum& F) const override
    {
        const std::size_t nt = s.twoS.size();
        double* c = F.areaCoefficients(nt);
        const double k = -kag_*(s.surface - S0_)/s.surface;
        #pragma omp simd
        for (std::size_t t = 0; t < nt; ++t) c[t] += k;
    }

    bool batches() const override { return true; }

    void addBatch(const ShapeBatch& s, ForceSumBatch& F) const override
    {
        const std::size_t nt = s.twoS.size();
        double* c = F.areaCoefficients(nt);
        Lanes k;
        for (int l = 0; l < batchLanes; ++l)
        {
            k.v[l] = -kag_*(s.surface.v[l] - S0_)/s.surface.v[l];
        }
        ForceSumBatch::addToEvery(c, nt, k);
    }
};

} // End namespace membrane
} // End namespace rbc

RBC_MEMBRANE_REGISTER_FORCE
(
    globalArea, "globalArea",
    {{"kag", rbc::membrane::ModulusDimension::force, "global area modulus"}}
)
