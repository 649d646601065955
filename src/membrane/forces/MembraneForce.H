/*---------------------------------------------------------------------------*\
    rbcLbmFoam: membrane mechanics (plain C++17 with Eigen, no OpenFOAM)

Description
    Base class of the elastic force terms of the object-in-fluid model
    (Cimrak, Gusenbauer, Schrefl 2012, Sect. 3; forces of Dupin et al.
    2007), one term per file, selected by name:

        stretching   neo-Hookean edge springs          modulus ks (force)
        bending      dihedral angles of edge pairs     modulus kb (force)
        localArea    area of each triangle             modulus kal (force)
        globalArea   total surface                     modulus kag (force)
        volume       enclosed volume                   modulus kv (pressure)

    the later object-in-fluid forms (MODEL.md section 4), whose moduli do
    not scale with the mesh's edge lengths:

        stretchingTension  the neo-Hookean springs without 1/L0   ks (tension, N/m)
        bendingEnergy      the exact gradient of (kb/2) sum (theta - theta0)^2
                                                                  kb (energy, J)

    and, in place of the edge springs, a continuum strain energy of each
    triangle that stiffens under large stretch:

        skalak       the Skalak law            Gs (tension, N/m), C (ratio)

    and the seed's own forms of three of them (MODEL.md section 4), whose
    directions do not balance on a distorted mesh:

        bendingSeed     off-edge normals, half the reaction on each edge vertex
        localAreaSeed   unit vectors from each triangle's centroid
        globalAreaSeed  the same, with the total surface

    Contract of a term:
      - constructed from the rest mesh (its rest lengths, angles, areas,
        volume are taken from TriMesh::points()) and its moduli, in the
        caller's consistent units (the solver passes lattice units);
      - add(shape, F) adds the term's force on every point of a measured
        configuration (shapeMeasures.H: triangle vectors, surface and
        volume reduced once for all terms) to the sum F, on the points or
        as per-triangle coefficients that the sum applies once for all
        terms; addForces(x, F) does the same for one term alone;
      - const and without mutable state: one object serves all cells of
        a type, and different cells may call it from different threads;
      - zero force on the rest shape, zero net force and zero net torque
        on any shape (tested), but for the seed's forms, kept as the seed
        wrote them (their net force is tested as such);
      - optionally, addBatch(shapes, F): add() for a batch of cells of the
        type, one per vector lane, to the last bit as add() gives each
        (tested); the five default terms, their later forms and skalak
        offer it, the seed's forms do not (their cell types compute their
        cells one by one).

    A new term: derive, implement type() and add(), and register
    with RBC_MEMBRANE_REGISTER_FORCE(Class, "name", {parameters}).

SourceFiles
    MembraneForce.C

\*---------------------------------------------------------------------------*/
#ifndef rbcMembrane_MembraneForce_H
#define rbcMembrane_MembraneForce_H

#include "TriMesh.H"
#include "shapeMeasures.H"

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace rbc
{
namespace membrane
{

//- Named moduli of one term
using Moduli = std::map<std::string, double>;

//- Physical dimension of a modulus (for unit conversion by the caller):
//  force (N), pressure (N/m2), tension (N/m), energy (J) or a ratio
//  (dimensionless)
enum class ModulusDimension { force, pressure, tension, energy, ratio };

struct ModulusInfo
{
    std::string name;
    ModulusDimension dimension;
    std::string description;
};

class MembraneForce
{
public:

    using Factory =
        std::function<std::unique_ptr<MembraneForce>
        (const TriMesh&, const Moduli&)>;

    struct Entry
    {
        Factory factory;
        std::vector<ModulusInfo> moduli;
    };

private:

    static std::map<std::string, Entry>& table();

protected:

    const TriMesh& mesh_;

    //- A required modulus (throws std::invalid_argument if absent)
    static double modulus(const Moduli& m, const std::string& name);

public:

    MembraneForce(const TriMesh& mesh) : mesh_(mesh) {}

    virtual ~MembraneForce() = default;

    virtual std::string type() const = 0;

    //- Add the term's force at the measured configuration s to F
    virtual void add(const Shape& s, ForceSum& F) const = 0;

    //- Add the force of configuration x to F, this term alone
    void addForces(const Points& x, Points& F) const;

    //- True where the term offers addBatch (a term that does not makes
    //  its cell type compute its cells one by one)
    virtual bool batches() const { return false; }

    //- As add, for the cells of a batch (shapeMeasures.H), each lane the
    //  same sums in the same order as add's (throws if not offered)
    virtual void addBatch(const ShapeBatch& s, ForceSumBatch& F) const;

    //- Elastic energy is not needed by the dynamics; terms may offer it
    //  for diagnostics (0 when not offered)
    virtual double energy(const Points&) const { return 0; }

    // Selection

        static bool add
        (
            const std::string& name,
            Factory f,
            std::vector<ModulusInfo> moduli
        );

        //- Select by name; throws std::invalid_argument listing the names
        static std::unique_ptr<MembraneForce> New
        (
            const std::string& name,
            const TriMesh& rest,
            const Moduli& moduli
        );

        static bool found(const std::string& name);

        //- The moduli a term reads, with their dimensions
        static const std::vector<ModulusInfo>& moduli(const std::string& name);

        static std::vector<std::string> names();
};

} // End namespace membrane
} // End namespace rbc

#define RBC_MEMBRANE_REGISTER_FORCE(Class, Name, ...)                        \
    namespace                                                               \
    {                                                                       \
        const bool Class##Registered = ::rbc::membrane::MembraneForce::add  \
        (                                                                   \
            Name,                                                           \
            [](const ::rbc::membrane::TriMesh& m,                           \
               const ::rbc::membrane::Moduli& k)                            \
            {                                                               \
                return std::unique_ptr<::rbc::membrane::MembraneForce>      \
                    (new ::rbc::membrane::Class(m, k));                     \
            },                                                              \
            __VA_ARGS__                                                     \
        );                                                                  \
    }

#endif
