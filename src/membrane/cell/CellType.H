/*---------------------------------------------------------------------------*\
    rbcLbmFoam: membrane mechanics (plain C++17 with Eigen, no OpenFOAM)

Description
    A kind of immersed object: its rest mesh (centred on the origin), its
    elastic force terms, the mass of its immersed-boundary points and its
    friction coefficient with the fluid (Cimrak et al. 2012, Eqs. 2-3).
    All values in one consistent unit system (the solver uses lattice
    units: dx = dt = rho0 = 1).

SourceFiles
    CellType.C

\*---------------------------------------------------------------------------*/
#ifndef rbcMembrane_CellType_H
#define rbcMembrane_CellType_H

#include "MembraneForce.H"

#include <memory>
#include <string>
#include <vector>

namespace rbc
{
namespace membrane
{

class CellType
{
    std::string name_;
    TriMesh mesh_;
    std::vector<std::unique_ptr<MembraneForce>> forces_;

    //- Mass of each immersed-boundary point, m_ib
    double mass_;

    //- Friction coefficient of the drag coupling, xi
    double friction_;

public:

    CellType
    (
        std::string name,
        TriMesh mesh,
        double mass,
        double friction
    );

    CellType(const CellType&) = delete;
    CellType& operator=(const CellType&) = delete;

    const std::string& name() const { return name_; }
    const TriMesh& mesh() const { return mesh_; }
    double mass() const { return mass_; }
    double friction() const { return friction_; }

    void setMass(double m) { mass_ = m; }

    //- Add a force term by name (MembraneForce::New)
    void addForce(const std::string& term, const Moduli& moduli);

    const std::vector<std::unique_ptr<MembraneForce>>& forces() const
    {
        return forces_;
    }

    //- Sum of all elastic terms at configuration x, added to F
    void addElasticForces(const Points& x, Points& F) const;

    //- True where every term has a batched form (MembraneForce::addBatch)
    bool batches() const;

    //- Fewer cells than this go one by one: a batch costs the same for
    //  any number of cells up to batchLanes, about what 4 cells cost
    //  alone (measured, 400 points: 102 us a batch, 26 us a cell)
    static constexpr int minBatch = 4;

    //- addElasticForces for n cells at once (n up to batchLanes; one
    //  cell per vector lane where the type batches() and n >= minBatch,
    //  one by one where not): F[i] gets to the last bit what
    //  addElasticForces(*x[i], *F[i]) adds
    void addElasticForces(const Points* const x[], Points* const F[], int n) const;

    //- Largest eigenvalue of the elastic stiffness matrix at the rest
    //  shape (force per length), by power iteration on finite differences
    //  of the forces. An explicit point update of step dt is stable while
    //  dt sqrt(kMax/m_ib) < 2.
    double maxStiffness(int iterations = 60) const;
};

} // End namespace membrane
} // End namespace rbc

#endif
