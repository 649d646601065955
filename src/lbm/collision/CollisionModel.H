/*---------------------------------------------------------------------------*\
    rbcLbmFoam: lattice-Boltzmann core (plain C++17, no OpenFOAM types)

Description
    Base class of the collision models, selected by name at run time
    (CollisionModel::New("TRT", tau, options)).

    Contract of a model (what a new one must provide):
      - a class with
            template<class T, class Out>
            inline void collide(const T* p, T dRho, const T* u, const T* F,
                                Out&& out) const;
        which relaxes the streamed populations of one node, given as their
        deviations g_i = f_i - w_i from the rest state (as the lattice
        stores them) in pair form p (toPairs: the sum and the difference of
        each pair of opposite directions, which the moments form anyway),
        to their post-collision values *including* the Guo
        forcing term for the total force density F (lattice units), and
        hands each new deviation f*_i - w_i to out(i, value). dRho =
        rho - 1 = sum_i g_i, u the half-force velocity
        rho u = sum_i f_i e_i + F/2 (Guo et al. 2002). It must conserve
        mass exactly and change momentum by exactly F.
        T: double, or a vector of doubles (the kernel's SIMD lanes).
        Deviations keep the kernel from adding and removing w_i on every
        load and store and let a model fold w_i into its constants; the
        density as rho - 1 keeps its rounding at the size of the
        deviations (1 + dRho - 1 loses the last digits of dRho).
      - InPlaceCollision<Model> as a base gives the in-place form on full
        populations, collide(f, rho, u, F).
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

//- The deviations g of one node (or of the lanes of a vector) in pair
//  form, in place: g_0 kept and, for each pair (q, q + 1) of opposite
//  directions (q odd in D3Q19's order), g_q <- g_q + g_q+1 and
//  g_q+1 <- g_q - g_q+1
template<class T>
[[gnu::always_inline]] inline void toPairs(T* g)
{
    #pragma GCC unroll 9
    for (int q = 1; q < D3Q19::Q; q += 2)
    {
        const T s = g[q] + g[q + 1], d = g[q] - g[q + 1];
        g[q] = s;
        g[q + 1] = d;
    }
}

//- In-place form of a model's collision on full populations, for the
//  models (BGK, TRT) that define collide(p, dRho, u, F, out) on the
//  deviations g = f - w in pair form: collide(f, rho, u, F) overwrites f.
template<class Model>
struct InPlaceCollision
{
    template<class T>
    inline void collide(T* f, const T rho, const T* u, const T* F) const
    {
        T g[D3Q19::Q];
        for (int q = 0; q < D3Q19::Q; ++q) g[q] = f[q] - D3Q19::w[q];
        toPairs(g);
        static_cast<const Model&>(*this).collide
        (
            static_cast<const T*>(g), rho - 1.0, u, F,
            [f](const int q, const T& v) { f[q] = v + D3Q19::w[q]; }
        );
    }
};


} // End namespace lbm
} // End namespace rbc

#endif
