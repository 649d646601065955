/*---------------------------------------------------------------------------*\
    rbcLbmFoam: lattice-Boltzmann core (plain C++17, no OpenFOAM types)

Description
    The fused pull stream-collide kernel, templated on the collision model
    (the only template in the core: it keeps the hot loop free of virtual
    calls). For every fluid node x:
        f_i = f*_i(x - e_i)                 (pull; ghosts pre-filled)
        rho = sum f_i, rho u = sum f_i e_i + F/2
        f*_i(x) = collide(f, rho, u, F)     (written to the other copy)
    F = g + per-node force. OpenMP over z-y lines.

\*---------------------------------------------------------------------------*/
#ifndef rbcLbm_streamCollide_H
#define rbcLbm_streamCollide_H

#include "CollisionModel.H"

namespace rbc
{
namespace lbm
{

template<class Model>
void streamCollideKernel
(
    const Model& model,
    Block& B,
    const std::array<double, 3>& g
)
{
    using L = D3Q19;
    constexpr int Q = L::Q;

    const std::size_t nn = B.nNodes();
    const double* __restrict src = B.f();
    double* __restrict dst = B.fNext();
    const std::uint8_t* __restrict flag = B.flags().data();
    const double* __restrict Fn = B.hasForce() ? B.force().data() : nullptr;

    std::ptrdiff_t off[Q];
    for (int q = 0; q < Q; ++q) off[q] = B.offset(q);

    const int nx = B.n()[0];
    const int ny = B.n()[1];
    const int nz = B.n()[2];

    #pragma omp parallel for collapse(2) schedule(static)
    for (int k = 0; k < nz; ++k)
    {
        for (int j = 0; j < ny; ++j)
        {
            const std::size_t row = B.index(0, j, k);
            for (int i = 0; i < nx; ++i)
            {
                const std::size_t idx = row + i;
                if (flag[idx] != FLUID) continue;

                double f[Q];
                for (int q = 0; q < Q; ++q)
                {
                    f[q] = src[q*nn + idx - off[q]];
                }

                double F[3] = {g[0], g[1], g[2]};
                if (Fn)
                {
                    F[0] += Fn[idx];
                    F[1] += Fn[nn + idx];
                    F[2] += Fn[2*nn + idx];
                }

                double rho = 0, mx = 0, my = 0, mz = 0;
                for (int q = 0; q < Q; ++q)
                {
                    rho += f[q];
                    mx += L::cx[q]*f[q];
                    my += L::cy[q]*f[q];
                    mz += L::cz[q]*f[q];
                }
                const double rinv = 1.0/rho;
                const double u[3] =
                {
                    (mx + 0.5*F[0])*rinv,
                    (my + 0.5*F[1])*rinv,
                    (mz + 0.5*F[2])*rinv
                };

                model.collide(f, rho, u, F);

                for (int q = 0; q < Q; ++q)
                {
                    dst[q*nn + idx] = f[q];
                }
            }
        }
    }
    B.swap();
}

} // End namespace lbm
} // End namespace rbc


//- Register a collision model class under a name, with its kernel
#define RBC_LBM_REGISTER_COLLISION(Class, Name)                              \
    namespace                                                               \
    {                                                                       \
        class Class##Selected : public ::rbc::lbm::CollisionModel           \
        {                                                                   \
            ::rbc::lbm::Class model_;                                                 \
        public:                                                             \
            explicit Class##Selected(const ::rbc::lbm::Options& o)          \
            : CollisionModel(o), model_(o) {}                               \
            std::string type() const override { return Name; }              \
            void streamCollide                                              \
            (                                                               \
                ::rbc::lbm::Block& b,                                       \
                const std::array<double, 3>& g                              \
            ) const override                                                \
            {                                                               \
                ::rbc::lbm::streamCollideKernel(model_, b, g);              \
            }                                                               \
        };                                                                  \
        const bool Class##Registered = ::rbc::lbm::CollisionModel::add      \
        (                                                                   \
            Name,                                                           \
            [](const ::rbc::lbm::Options& o)                                \
            {                                                               \
                return std::unique_ptr<::rbc::lbm::CollisionModel>          \
                (new Class##Selected(o));                                   \
            }                                                               \
        );                                                                  \
    }

#endif
