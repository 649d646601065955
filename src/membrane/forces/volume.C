/*---------------------------------------------------------------------------*\
    rbcLbmFoam: membrane force term "volume"

Description
    Volume conservation (Cimrak et al. 2012, Sect. 3): with the enclosed
    volume V of the whole cell (reduced first) and its rest value V0, each
    triangle of area S and outward unit normal n gets
        F = -kv (V - V0)/V0 S n,  a third on each of its vertices.
    Sum of S n over a closed surface vanishes, and so does the torque
    (sum of centroid x S n), exactly for a polyhedron.

Usage
    volume { kv 10.0; }          // pressure (N/m2, or nN/um2 in micro units)

\*---------------------------------------------------------------------------*/
#include "MembraneForce.H"

namespace rbc
{
namespace membrane
{

class volume : public MembraneForce
{
    //- Modulus (pressure)
    double kv_;

    //- Rest volume of the cell
    double V0_;

public:

    volume(const TriMesh& m, const Moduli& k)
    :
        MembraneForce(m),
        kv_(modulus(k, "kv")),
        V0_(0)
    {
        // the rest volume summed as add() sums it: zero force at rest
        Shape rest;
        rest.measure(m, m.points());
        V0_ = rest.volume;
    }

    std::string type() const override { return "volume"; }

    void add(const Shape& s, ForceSum& F) const override
    {
        const std::size_t nt = s.twoS.size();
        double* d = F.normalCoefficients(nt);
        const double k = -kv_*(s.volume - V0_)/V0_/6;  // S n = m/2, a third each
        #pragma omp simd
        for (std::size_t t = 0; t < nt; ++t) d[t] += k;
    }

    bool batches() const override { return true; }

    void addBatch(const ShapeBatch& s, ForceSumBatch& F) const override
    {
        const std::size_t nt = s.twoS.size();
        double* d = F.normalCoefficients(nt);
        Lanes k;
        for (int l = 0; l < batchLanes; ++l)
        {
            k.v[l] = -kv_*(s.volume.v[l] - V0_)/V0_/6;
        }
        ForceSumBatch::addToEvery(d, nt, k);
    }
};

} // End namespace membrane
} // End namespace rbc

RBC_MEMBRANE_REGISTER_FORCE
(
    volume, "volume",
    {{"kv", rbc::membrane::ModulusDimension::pressure, "volume modulus"}}
)
