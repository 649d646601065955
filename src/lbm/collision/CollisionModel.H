/*---------------------------------------------------------------------------*\
    rbcLbmFoam: lattice-Boltzmann core (plain C++17, no OpenFOAM types)

Description
    Base class of the collision models, selected by name at run time
    (CollisionModel::New("TRT", tau, options)).

    Contract of a model (what a new one must provide):
      - a class with
            inline void collide(double f[19], double rho, const double u[3],
                                const double F[3]) const;
        which relaxes the streamed populations f of one node to their
        post-collision values *including* the Guo forcing term for the total
        force density F (lattice units). u is the half-force velocity
        rho u = sum_i f_i e_i + F/2 (Guo et al. 2002). It must conserve mass
        exactly and change momentum by exactly F.
      - registration with RBC_LBM_REGISTER_COLLISION(Class, "name"), which
        instantiates the fused stream-collide kernel for it.
    Thread safety: collide() is const and called concurrently.

    Options (key, default, meaning):
        tau      (required)  shear relaxation time, > 0.5
        magic    3/16        TRT magic parameter Lambda (TRT only)

SourceFiles
    CollisionModel.C

\*---------------------------------------------------------------------------*/
#ifndef rbcLbm_CollisionModel_H
#define rbcLbm_CollisionModel_H

#include "Block.H"

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace rbc
{
namespace lbm
{

using Options = std::map<std::string, double>;

class CollisionModel
{
protected:

    //- Shear relaxation time (lattice units)
    double tau_;

public:

    using Factory =
        std::function<std::unique_ptr<CollisionModel>(const Options&)>;

    explicit CollisionModel(const Options& opts);

    virtual ~CollisionModel() = default;

    //- Model name as selected
    virtual std::string type() const = 0;

    double tau() const { return tau_; }

    //- Lattice kinematic viscosity (tau - 1/2)/3
    double nu() const { return (tau_ - 0.5)/3.0; }

    //- One fused pull stream + collide step on a block, body-force density
    //  g plus the block's per-node force (if any). Ghost populations must
    //  have been filled by the boundary conditions beforehand.
    virtual void streamCollide
    (
        Block& b,
        const std::array<double, 3>& g
    ) const = 0;

    // Selection

        static std::map<std::string, Factory>& table();

        static bool add(const std::string& name, Factory f);

        static std::vector<std::string> names();

        //- Throws std::invalid_argument for an unknown name or bad options
        static std::unique_ptr<CollisionModel> New
        (
            const std::string& name,
            const Options& opts
        );

        //- Value of an option, or a default
        static double option
        (
            const Options& opts,
            const std::string& key,
            double def
        );

        //- Value of a required option
        static double option(const Options& opts, const std::string& key);
};

//- In-place form of a model's collision, for the models (BGK, TRT) that
//  define collide(f, rho, u, F, out) handing each post-collision
//  population to out(q, value): collide(f, rho, u, F) overwrites f.
//  T: double, or a vector of doubles (the kernel's SIMD lanes).
template<class Model>
struct InPlaceCollision
{
    template<class T>
    inline void collide(T* f, const T rho, const T* u, const T* F) const
    {
        static_cast<const Model&>(*this).collide
        (
            static_cast<const T*>(f), rho, u, F,
            [f](const int q, const T& v) { f[q] = v; }
        );
    }
};


} // End namespace lbm
} // End namespace rbc

#endif
