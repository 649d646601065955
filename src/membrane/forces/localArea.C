/*---------------------------------------------------------------------------*\
    rbcLbmFoam: membrane force term "localArea"

Description
    Local area conservation (Cimrak et al. 2012, Sect. 3): for each
    triangle ABC of area S and rest area S0,
        F_A = -kal (S - S0)/S w_A        (same for B and C)
    with the balanced direction weights w_A of shapeMeasures.H, as the
    area coefficient of ForceSum.

Usage
    localArea { kal 0.01; }      // force (N, or nN in micro units)

\*---------------------------------------------------------------------------*/
#include "MembraneForce.H"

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
        Shape rest;
        rest.measure(m, m.points());
        for (const double a : rest.twoS) S0_.push_back(0.5*a);
    }

private:

    //- kal (S - S0)/S of a triangle of area twoS/2
    double coefficient(const double twoS, const double S0) const
    {
        const double S = 0.5*twoS;
        return kal_*(S - S0)/S;
    }

public:

    std::string type() const override { return "localArea"; }

    void add(const Shape& s, ForceSum& F) const override
    {
        const std::size_t nt = S0_.size();
        double* c = F.areaCoefficients(nt);
        const double* twoS = s.twoS.data();
        const double* S0 = S0_.data();
        #pragma omp simd
        for (std::size_t t = 0; t < nt; ++t) c[t] -= coefficient(twoS[t], S0[t]);
    }

    bool batches() const override { return true; }

    RBC_BATCH_VECTORS void addBatch(const ShapeBatch& s, ForceSumBatch& F) const override
    {
        const std::size_t nt = S0_.size();
        double* c = F.areaCoefficients(nt);
        for (std::size_t t = 0; t < nt; ++t)
        {
            double* ct = c + t*batchLanes;
            #pragma omp simd
            for (int l = 0; l < batchLanes; ++l)
            {
                ct[l] -= coefficient(s.twoS[t].v[l], S0_[t]);
            }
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
