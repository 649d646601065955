/*---------------------------------------------------------------------------*\
    rbcLbmFoam: membrane force terms "bending" and "bendingEnergy"

Description
    Bending of each pair of triangles sharing an edge (Cimrak et al. 2012,
    Sect. 3; Dupin et al. 2007). theta is the dihedral angle measured inside
    the body (pi when flat), theta0 its rest value. The seed's form puts
        F_c = -kb (theta - theta0)/theta0 n1
    on the vertex c off the common edge (n1 the outward unit normal of its
    triangle), the same on the other off-edge vertex d with n2, and half
    the opposite on each edge vertex. Here the scale is kept and the
    direction is the exact gradient of theta (the magnitude on c is the
    seed's times hbar/h1):
        F_i = -kb (theta - theta0)/theta0 hbar grad_i theta
    with grad_c theta = n1/h1 (h1 the distance of c from the edge line),
    grad_d theta = n2/h2 and hbar = (h1 + h2)/2. Where c and d project to
    the middle of the edge and h1 = h2 this is exactly the seed's force;
    elsewhere the edge vertices share the reaction by the projections of c
    and d on the edge, which makes net force and net torque vanish on any
    shape (the seed's half-and-half split leaves a torque).

    bendingEnergy is the later object-in-fluid form (MODEL.md section 4):
    the exact gradient of the energy (kb/2) sum (theta - theta0)^2,
        F_i = -kb (theta - theta0) grad_i theta
    without 1/theta0 and hbar; kb is then an energy (J). The bending
    rigidity of a surface bent uniformly is about sqrt(3)/2 kb for
    theta0 near pi on a regular mesh (Gompper and Kroll 1996), whatever the
    mesh's size; with the form above kb hbar/theta0 plays that part, and
    hbar shrinks as the mesh is refined. For the same stiffness on a mesh
    of mean hinge height hbar and rest angle near pi,
    kb (energy) = kb (force) hbar/pi.

Usage
    bending { kb 0.0016; }       // force (N, or nN in micro units)
    bendingEnergy { kb 4e-19; }  // energy (J, or nN um)

\*---------------------------------------------------------------------------*/
#include "MembraneForce.H"
#include "vec4.H"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

namespace rbc
{
namespace membrane
{

//- Energy: the later form (kb an energy, the exact gradient of
//  (kb/2) sum (theta - theta0)^2)
template<bool Energy>
class bendingForm : public MembraneForce
{
    //- Modulus (force, or energy)
    double kb_;

    //- Vertices (a, b common edge; c, d off it) and triangles of each hinge
    std::vector<int> a_, b_, c_, d_, t1_, t2_;

    //- The edges ac, bc, ad and bd of each hinge (indices into
    //  TriMesh::edges(); hinge i's own edge ab is edge i)
    std::vector<int> ac_, bc_, ad_, bd_;

    //- Rest dihedral angle of each hinge (rad), and the cosine and sine of
    //  its normal angle phi0 = pi - theta0
    std::vector<double> theta0_, cos0_, sin0_;

    //- kb/theta0 of each hinge (kb for the energy form)
    std::vector<double> kbOverTheta0_;

    //- atan(t): the odd series to t^13, for |t| <= 0.2 (error below
    //  0.2^15/15 = 2e-12 rad)
    static double atanSmall(const double t)
    {
        const double t2 = t*t;
        return t*(1 + t2*(-1.0/3 + t2*(1.0/5 + t2*(-1.0/7 + t2*(1.0/9
             + t2*(-1.0/11 + t2*(1.0/13)))))));
    }

    //- The hinge of edge e = b - a (length le, squared le2) between the
    //  triangle vectors m1 (length a1) and m2 (length a2), with the
    //  squared lengths of its edges ac, bc, ad and bd: the forces on c
    //  and d over the deviation (gc, gd), the projections of c and d on
    //  the edge (al1, al2), the deviation from rest where the series
    //  serves it (NaN where not) and the rotated normal angle's
    //  coordinates (xr, yr) for atan2 there
    __attribute__((always_inline)) static void hinge
    (
        const double ex, const double ey, const double ez,
        const double le2, const double le,
        const double m1x, const double m1y, const double m1z,
        const double m2x, const double m2y, const double m2z,
        const double a1, const double a2,
        const double cos0, const double sin0, const double k0,
        const double L2ac, const double L2bc, const double L2ad, const double L2bd,
        double& gcx, double& gcy, double& gcz,
        double& gdx, double& gdy, double& gdz,
        double& al1, double& al2, double& dev, double& Xr, double& Yr
    )
    {
        // (the mark of a hinge bent beyond the series: NaN fails every test)
        const double wide = std::numeric_limits<double>::quiet_NaN();
        const double q1 = a1*a1, q2 = a2*a2;
        // 1/(le q1 q2) gives 1/le, 1/q1 and 1/q2 by products
        const double r = 1/(le*q1*q2);
        const double invLe = r*q1*q2;
        const double invLe2 = invLe*invLe;
        const double invQ1 = r*le*q2;
        const double invQ2 = r*le*q1;

        // theta - theta0 = -(phi - phi0), phi = atan2(S, C) the angle
        // of dihedralAngle(x, h) between the normals at hand: rotated
        // by -phi0, the deviation is a small angle (exactly zero at
        // rest) and needs no atan2 unless the hinge bends far
        const double S =
            ((m1y*m2z - m1z*m2y)*ex + (m1z*m2x - m1x*m2z)*ey
           + (m1x*m2y - m1y*m2x)*ez)*invLe;
        const double C = m1x*m2x + m1y*m2y + m1z*m2z;
        const double xr = C*cos0 + S*sin0;
        const double yr = S*cos0 - C*sin0;
        // atan2(yr, xr) = 2 atan(yr/(xr + |(xr, yr)|)): the series
        // serves |dev| up to 2 atan(0.2) = 22.6 degrees
        const double v = yr/(xr + std::sqrt(xr*xr + yr*yr));
        Xr = xr;
        Yr = yr;
        dev = std::abs(v) <= 0.2 ? 2*atanSmall(v) : wide;

        // h_k = a_k/le, grad_c theta = n1/h1 = m1 le/q1: the force on c
        // kb/theta0 dev hbar grad_c theta = kb/theta0 dev (a1 + a2)/2 m1/q1
        // (the energy form: kb dev grad_c theta = kb dev le m1/q1)
        const double k = Energy ? k0*le : k0*0.5*(a1 + a2);
        gcx = k*invQ1*m1x;
        gcy = k*invQ1*m1y;
        gcz = k*invQ1*m1z;
        gdx = k*invQ2*m2x;
        gdy = k*invQ2*m2y;
        gdz = k*invQ2*m2z;
        // the projections of c and d on the edge, ac.e/|e|^2 and
        // ad.e/|e|^2, from the squared edge lengths:
        // 2 ac.e = |ac|^2 + |e|^2 - |bc|^2
        al1 = 0.5*(L2ac + le2 - L2bc)*invLe2;
        al2 = 0.5*(L2ad + le2 - L2bd)*invLe2;
    }

public:

    bendingForm(const TriMesh& m, const Moduli& k)
    :
        MembraneForce(m),
        kb_(modulus(k, "kb"))
    {
        std::map<std::pair<int, int>, int> edge;
        for (std::size_t e = 0; e < m.edges().size(); ++e)
        {
            edge[{m.edges()[e][0], m.edges()[e][1]}] = int(e);
        }
        auto edgeOf = [&edge](int p, int q)
        {
            return edge.at({std::min(p, q), std::max(p, q)});
        };
        for (std::size_t i = 0; i < m.hinges().size(); ++i)
        {
            const Hinge& h = m.hinges()[i];
            if (edgeOf(h.a, h.b) != int(i) || h.a != m.edges()[i][0])
            {
                throw std::logic_error("bending: hinges not in edge order");
            }
            ac_.push_back(edgeOf(h.a, h.c));
            bc_.push_back(edgeOf(h.b, h.c));
            ad_.push_back(edgeOf(h.a, h.d));
            bd_.push_back(edgeOf(h.b, h.d));
            a_.push_back(h.a);
            b_.push_back(h.b);
            c_.push_back(h.c);
            d_.push_back(h.d);
            t1_.push_back(h.t1);
            t2_.push_back(h.t2);
            theta0_.push_back(dihedralAngle(m.points(), h));
            cos0_.push_back(std::cos(M_PI - theta0_.back()));
            sin0_.push_back(std::sin(M_PI - theta0_.back()));
            kbOverTheta0_.push_back(Energy ? kb_ : kb_/theta0_.back());
        }
    }

    std::string type() const override
    {
        return Energy ? "bendingEnergy" : "bending";
    }

    void add(const Shape& s, ForceSum& sum) const override
    {
        // One vectorised pass over the hinges (structure of arrays; the
        // triangle vectors m1 = 2 A1 n1 and m2 = 2 A2 n2 and their lengths
        // come from the shape), per hinge two square roots and two
        // divisions; the few hinges bent beyond the series' range (22.6
        // degrees from rest) get atan2 after; then the forces are added to the points.
        const std::size_t nh = a_.size();
        thread_local std::vector<double> w;
        w.resize(11*nh);
        double* gcx = w.data();
        double* gcy = gcx + nh;
        double* gcz = gcy + nh;
        double* gdx = gcz + nh;
        double* gdy = gdx + nh;
        double* gdz = gdy + nh;
        double* al1 = gdz + nh;
        double* al2 = al1 + nh;
        double* dev = al2 + nh;
        double* Xr = dev + nh;
        double* Yr = Xr + nh;

        const double* Ex = s.ex.data();
        const double* Ey = s.ey.data();
        const double* Ez = s.ez.data();
        const double* L2 = s.le2.data();
        const double* Le = s.le.data();
        const double* Mx = s.mx.data();
        const double* My = s.my.data();
        const double* Mz = s.mz.data();
        const double* A2 = s.twoS.data();
        const int* ia = a_.data();
        const int* ib = b_.data();
        const int* ic = c_.data();
        const int* id = d_.data();
        const int* iac = ac_.data();
        const int* ibc = bc_.data();
        const int* iad = ad_.data();
        const int* ibd = bd_.data();
        const int* it1 = t1_.data();
        const int* it2 = t2_.data();
        const double* cos0 = cos0_.data();
        const double* sin0 = sin0_.data();
        const double* k0 = kbOverTheta0_.data();
        #pragma omp simd
        for (std::size_t i = 0; i < nh; ++i)
        {
            const int t1 = it1[i], t2 = it2[i];
            hinge
            (
                Ex[i], Ey[i], Ez[i], L2[i], Le[i],
                Mx[t1], My[t1], Mz[t1], Mx[t2], My[t2], Mz[t2], A2[t1], A2[t2],
                cos0[i], sin0[i], k0[i],
                L2[iac[i]], L2[ibc[i]], L2[iad[i]], L2[ibd[i]],
                gcx[i], gcy[i], gcz[i], gdx[i], gdy[i], gdz[i],
                al1[i], al2[i], dev[i], Xr[i], Yr[i]
            );
        }

        double* F = sum.points();
        for (std::size_t i = 0; i < nh; ++i)
        {
            const double t =
                std::isnan(dev[i]) ? std::atan2(Yr[i], Xr[i]) : dev[i];
            const Vec4d fc = {t*gcx[i], t*gcy[i], t*gcz[i], 0};
            const Vec4d fd = {t*gdx[i], t*gdy[i], t*gdz[i], 0};
            const double l1 = al1[i], l2 = al2[i];
            add4(F + 4*ic[i], fc);
            add4(F + 4*id[i], fd);
            add4(F + 4*ia[i], -((1 - l1)*fc + (1 - l2)*fd));
            add4(F + 4*ib[i], -(l1*fc + l2*fd));
        }
    }

    bool batches() const override { return true; }

    RBC_BATCH_VECTORS void addBatch(const ShapeBatch& s, ForceSumBatch& sum) const override
    {
        // As add, hinge by hinge, each a vector over the cells: its values
        // are contiguous lanes (no gathers), its forces are added to the
        // points at once (the same order as add's)
        constexpr int L = batchLanes;
        const std::size_t nh = a_.size();
        Lanes* F = reinterpret_cast<Lanes*>(sum.points());
        for (std::size_t i = 0; i < nh; ++i)
        {
            const Lanes* e = s.ex.data() + i;
            const std::size_t t1 = std::size_t(t1_[i]), t2 = std::size_t(t2_[i]);
            const Lanes& L2ac = s.le2[std::size_t(ac_[i])];
            const Lanes& L2bc = s.le2[std::size_t(bc_[i])];
            const Lanes& L2ad = s.le2[std::size_t(ad_[i])];
            const Lanes& L2bd = s.le2[std::size_t(bd_[i])];
            const double cos0 = cos0_[i], sin0 = sin0_[i], k0 = kbOverTheta0_[i];
            Lanes gc[3], gd[3], al1, al2, dev, xr, yr;
            #pragma omp simd
            for (int l = 0; l < L; ++l)
            {
                hinge
                (
                    e->v[l], s.ey[i].v[l], s.ez[i].v[l], s.le2[i].v[l], s.le[i].v[l],
                    s.mx[t1].v[l], s.my[t1].v[l], s.mz[t1].v[l],
                    s.mx[t2].v[l], s.my[t2].v[l], s.mz[t2].v[l],
                    s.twoS[t1].v[l], s.twoS[t2].v[l], cos0, sin0, k0,
                    L2ac.v[l], L2bc.v[l], L2ad.v[l], L2bd.v[l],
                    gc[0].v[l], gc[1].v[l], gc[2].v[l],
                    gd[0].v[l], gd[1].v[l], gd[2].v[l],
                    al1.v[l], al2.v[l], dev.v[l], xr.v[l], yr.v[l]
                );
            }
            int wide = 0;
            #pragma omp simd reduction(|:wide)
            for (int l = 0; l < L; ++l) wide |= int(dev.v[l] != dev.v[l]);
            if (wide)
            {
                for (int l = 0; l < L; ++l)
                {
                    if (std::isnan(dev.v[l])) dev.v[l] = std::atan2(yr.v[l], xr.v[l]);
                }
            }
            Lanes* Fa = F + 3*a_[i];
            Lanes* Fb = F + 3*b_[i];
            Lanes* Fc = F + 3*c_[i];
            Lanes* Fd = F + 3*d_[i];
            for (int a = 0; a < 3; ++a)
            {
                #pragma omp simd
                for (int l = 0; l < L; ++l)
                {
                    const double t = dev.v[l];
                    const double fc = t*gc[a].v[l], fd = t*gd[a].v[l];
                    const double l1 = al1.v[l], l2 = al2.v[l];
                    Fc[a].v[l] += fc;
                    Fd[a].v[l] += fd;
                    Fa[a].v[l] += -((1 - l1)*fc + (1 - l2)*fd);
                    Fb[a].v[l] += -(l1*fc + l2*fd);
                }
            }
        }
    }
};

using bending = bendingForm<false>;
using bendingEnergy = bendingForm<true>;

} // End namespace membrane
} // End namespace rbc

RBC_MEMBRANE_REGISTER_FORCE
(
    bending, "bending",
    {{"kb", rbc::membrane::ModulusDimension::force, "bending modulus"}}
)

RBC_MEMBRANE_REGISTER_FORCE
(
    bendingEnergy, "bendingEnergy",
    {{"kb", rbc::membrane::ModulusDimension::energy,
      "bending modulus (an energy)"}}
)
